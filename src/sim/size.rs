//! Bounds on the memory a run takes and the size of its output, known at
//! validation (before the run), so that a service can refuse or queue a
//! request whose answer would not fit its memory budget.
//!
//! The bounds are upper bounds, not estimates: every number is counted at
//! the longest text a double can print as (24 characters,
//! `-1.2345678901234567e-308`), names at their full length, and the heap
//! of a sample at its capacity plus the allocator's overhead. Typical
//! answers are about 1.5 times smaller (the study's JSON: 918 bytes a
//! sample against a bound of 1,423).

use super::report::{Sample, MAX_BELOW_MARGIN_INTERVALS};
use crate::geometry::World;
use crate::robot::Robot;
use crate::task::Task;

/// The longest text of one f64 in JSON or CSV, with its separator.
const NUMBER: u64 = 25;
/// Bytes of malloc bookkeeping counted per heap allocation.
const ALLOC_OVERHEAD: u64 = 16;

/// What a run is turned into.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum OutputFormat {
    /// `{"samples": [...], "report": {...}}`.
    Json,
    /// JSON with each sample's geometry (`?include=geometry`).
    JsonGeometry,
    /// The samples as CSV.
    Csv,
    /// A figure (decimated: its size does not grow with the samples).
    Plot,
}

/// Upper bounds [bytes] for one run of a task.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SizeBound {
    /// Number of output samples.
    pub samples: u64,
    /// The response body.
    pub response_bytes: u64,
    /// The samples held in memory during the run (the report, the model and
    /// the scene are apart: bounded by the request body).
    pub samples_bytes: u64,
    /// The response's bytes per sample (its part that grows with the run).
    pub response_per_sample: u64,
    /// The samples' memory per sample.
    pub memory_per_sample: u64,
}

impl SizeBound {
    /// The bounds of `task` rendered as `format`.
    pub fn of(task: &Task, format: OutputFormat) -> Self {
        let n = task.robot.dof() as u64;
        let links = task.robot.capsules.len() as u64;
        let samples = task.steps / task.sample_every + 1;
        let link_name = task
            .robot
            .capsules
            .iter()
            .map(|c| c.link.len())
            .max()
            .unwrap_or(0) as u64;
        let obstacle_name = task
            .world
            .obstacles()
            .iter()
            .map(|o| o.name.len())
            .max()
            .unwrap_or(0) as u64;
        // A name in JSON: every byte may need a 6-byte \u escape.
        let names = 6 * (link_name + obstacle_name);
        // t, q, q_dot, 6 vectors of 3, error_m, manipulability, clearance,
        // link_clearance: numbers; then the keys and punctuation.
        // Tasks with orientation rows: two quaternions, the orientation and
        // the task error, and their keys.
        let oriented = task.control_task.kind.has_orientation();
        let numbers = 1 + 2 * n + 18 + 3 + links + if oriented { 10 } else { 0 };
        let json_sample = numbers * NUMBER + 260 + names + if oriented { 90 } else { 0 };
        let per_sample = match format {
            OutputFormat::Json => json_sample,
            OutputFormat::JsonGeometry => {
                let moving = if task.world.is_moving() {
                    task.world.len() as u64
                } else {
                    0
                };
                // segments (6 per link), closest_points (9), offsets (3 per
                // obstacle of a moving scene), rounded to 1 um (<= 16 chars).
                json_sample + (6 * links + 9 + 3 * moving) * 17 + 120
            }
            OutputFormat::Csv => numbers * NUMBER + 2 * (link_name + obstacle_name) + 8,
            OutputFormat::Plot => 0,
        };
        let report = 4096
            + (n + links) * (20 * NUMBER + 64)
            + links * (link_name + obstacle_name) * 6
            + MAX_BELOW_MARGIN_INTERVALS as u64 * (3 * NUMBER + 48);
        let response_bytes = match format {
            // The figures are decimated to a fixed number of points.
            OutputFormat::Plot => 4 << 20,
            OutputFormat::Csv => per_sample * samples + 64 * (numbers + 8),
            _ => per_sample * samples + report,
        };
        let heap = std::mem::size_of::<Sample>() as u64
            // q, q_dot, link_clearance
            + 3 * ALLOC_OVERHEAD
            + 16 * n
            + 16 * links
            // the closest pair's two names
            + 2 * ALLOC_OVERHEAD
            + link_name
            + obstacle_name;
        Self {
            samples,
            response_bytes,
            samples_bytes: samples * heap,
            response_per_sample: per_sample,
            memory_per_sample: heap,
        }
    }

    /// The most samples whose response stays within `max_response` and whose
    /// peak memory stays within `max_peak` [bytes].
    pub fn max_samples(&self, max_response: u64, max_peak: u64) -> u64 {
        let fixed = self.response_bytes - self.response_per_sample * self.samples;
        let by_response = max_response
            .saturating_sub(fixed)
            .checked_div(self.response_per_sample)
            .unwrap_or(u64::MAX);
        let by_peak = max_peak
            .saturating_sub(fixed)
            .checked_div(self.response_per_sample + self.memory_per_sample)
            .unwrap_or(u64::MAX);
        by_response.min(by_peak)
    }

    /// The bounds of a planned run (`{"samples", "report"}` of a goal task
    /// or a MoveIt problem) of `samples` samples for `robot` in `world`;
    /// `geometry` adds each sample's drawing (`?include=geometry`). The
    /// report holds the waypoints: at most `waypoints` of them.
    pub fn of_planned(
        robot: &Robot,
        world: &World,
        samples: u64,
        waypoints: u64,
        geometry: bool,
    ) -> Self {
        let n = robot.dof() as u64;
        let links = robot.capsules.len() as u64;
        let link_name = robot
            .capsules
            .iter()
            .map(|c| c.link.len())
            .max()
            .unwrap_or(0) as u64;
        let obstacle_name = world
            .obstacles()
            .iter()
            .map(|o| o.name.len())
            .max()
            .unwrap_or(0) as u64;
        let names = 6 * (link_name.max(obstacle_name) + link_name);
        // t, q, q_dot and the keys.
        let mut per_sample = (1 + 2 * n) * NUMBER + 40;
        if geometry {
            // p, clearance, segments (6 per link), closest_points (9),
            // rounded to 1 um (<= 17 chars), the closest pair's names.
            per_sample += (3 + 1 + 6 * links + 9) * 17 + names + 160;
        }
        let report =
            4096 + (waypoints + 2) * n * NUMBER + links * (6 * link_name + NUMBER + 4) + 2 * names;
        let heap =
            std::mem::size_of::<crate::plan::PlanSample>() as u64 + 2 * ALLOC_OVERHEAD + 16 * n;
        Self {
            samples,
            response_bytes: per_sample * samples + report,
            samples_bytes: samples * heap,
            response_per_sample: per_sample,
            memory_per_sample: heap,
        }
    }

    /// The bound of an answer already made, of `bytes` (no samples).
    pub fn of_bytes(bytes: u64) -> Self {
        Self {
            samples: 0,
            response_bytes: bytes,
            samples_bytes: 0,
            response_per_sample: 0,
            memory_per_sample: 0,
        }
    }

    /// Everything a request holds at its peak: the samples and the response
    /// being written.
    pub fn peak_bytes(&self) -> u64 {
        self.samples_bytes.saturating_add(self.response_bytes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::{Limits, TaskSpec};

    fn study(duration: f64) -> Task {
        let mut spec = TaskSpec::from_json(crate::task::scenario("study").unwrap()).unwrap();
        if let Some(timing) = spec.timing.as_mut() {
            timing.duration = duration;
        }
        Task::from_spec(&spec, &Limits::default()).unwrap()
    }

    #[test]
    fn bounds_hold_for_every_format_of_a_run() {
        let task = study(2.0);
        let out = crate::sim::run(&task).unwrap();
        let json = serde_json::to_vec(&out).unwrap().len() as u64;
        let csv = crate::sim::samples_to_csv(&out.report, &out.samples).len() as u64;
        let b = SizeBound::of(&task, OutputFormat::Json);
        eprintln!(
            "study JSON: {} bytes a sample, bound {}",
            json / b.samples,
            b.response_per_sample
        );
        assert_eq!(b.samples, out.samples.len() as u64);
        assert!(json <= b.response_bytes, "{json} > {}", b.response_bytes);
        // A bound, but not a wild one.
        assert!(
            b.response_bytes < 6 * json,
            "{} vs {json}",
            b.response_bytes
        );
        assert!(csv <= SizeBound::of(&task, OutputFormat::Csv).response_bytes);
    }

    #[test]
    fn planned_bounds_hold_for_a_planned_run() {
        let spec = TaskSpec::from_json(
            r#"{"name": "post", "robot": "panda",
                "start": {"q": [-2.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]},
                "goal": {"q": [2.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]},
                "obstacles": [{"name": "post", "shape": "box", "center": [0.35, 0.0, 0.4],
                               "half_extents": [0.05, 0.05, 0.4]}],
                "planner": {"seed": 1}}"#,
        )
        .unwrap();
        let task = crate::task::GoalTask::from_spec(&spec, &Limits::default()).unwrap();
        let run = crate::sim::run_goal(&task).unwrap();
        assert!(run.report.solved);
        let json = serde_json::to_vec(&run).unwrap().len() as u64;
        let n = run.samples.len() as u64;
        let b = SizeBound::of_planned(&task.robot, &task.world, n, 256, false);
        assert!(json <= b.response_bytes, "{json} > {}", b.response_bytes);
        assert!(
            b.response_bytes < 6 * json,
            "{} vs {json}",
            b.response_bytes
        );
        let g = SizeBound::of_planned(&task.robot, &task.world, n, 256, true);
        assert!(g.response_per_sample > b.response_per_sample);
        assert!(b.samples_bytes >= n * std::mem::size_of::<crate::plan::PlanSample>() as u64);
    }

    #[test]
    fn bounds_grow_with_the_samples() {
        let a = SizeBound::of(&study(1.0), OutputFormat::Json);
        let b = SizeBound::of(&study(10.0), OutputFormat::Json);
        assert_eq!((a.samples, b.samples), (101, 1001));
        assert_eq!(
            b.response_bytes - a.response_bytes,
            900 * a.response_per_sample
        );
        assert!(b.samples_bytes >= 1001 * std::mem::size_of::<Sample>() as u64);
        // The largest run under a cap: its bound fits, one more sample does not.
        let cap = 10 << 20;
        let n = b.max_samples(cap, u64::MAX);
        let fixed = b.response_bytes - b.response_per_sample * b.samples;
        assert!(fixed + n * b.response_per_sample <= cap);
        assert!(fixed + (n + 1) * b.response_per_sample > cap);
    }
}
