//! The MoveIt benchmark: every `sceneNNNN.yaml` / `requestNNNN.yaml` pair
//! of some folders (MotionBenchMaker's layout, one family per folder),
//! planned one after the other on one thread, with the statistics the
//! published tables use (solved / valid / total; min, median, mean, p95,
//! max of the planning, simplification and total times; path lengths
//! before and after simplification).

use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::Serialize;

use crate::plan::{PlanOutcome, PlanProfile, PlannerOptions};
use crate::robot::Robot;
use crate::task::moveit::MoveitProblem;

/// One problem of a benchmark folder.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchmarkProblem {
    /// Family: the folder's name.
    pub family: String,
    /// Problem name (`0001`).
    pub name: String,
    /// The scene file.
    pub scene: PathBuf,
    /// The request file.
    pub request: PathBuf,
}

/// Errors listing a benchmark folder.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BenchmarkError {
    /// A folder cannot be read.
    #[error("{path}: {message}")]
    Folder {
        /// The folder.
        path: String,
        /// Why.
        message: String,
    },
    /// A folder holds no scene/request pair.
    #[error("{path}: no sceneNNNN.yaml with a requestNNNN.yaml")]
    Empty {
        /// The folder.
        path: String,
    },
}

/// The problems of `dir`, sorted by name: each `sceneX.yaml` with its
/// `requestX.yaml`.
pub fn problems_in(dir: &Path) -> Result<Vec<BenchmarkProblem>, BenchmarkError> {
    let read = std::fs::read_dir(dir).map_err(|e| BenchmarkError::Folder {
        path: dir.display().to_string(),
        message: e.to_string(),
    })?;
    let family = dir
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_else(|| dir.display().to_string());
    let mut out = Vec::new();
    for entry in read.flatten() {
        let file = entry.file_name().to_string_lossy().into_owned();
        let Some(name) = file
            .strip_prefix("scene")
            .and_then(|r| r.strip_suffix(".yaml").or_else(|| r.strip_suffix(".json")))
        else {
            continue;
        };
        let ext = if file.ends_with(".json") {
            "json"
        } else {
            "yaml"
        };
        let request = dir.join(format!("request{name}.{ext}"));
        if request.is_file() {
            out.push(BenchmarkProblem {
                family: family.clone(),
                name: name.to_string(),
                scene: entry.path(),
                request,
            });
        }
    }
    if out.is_empty() {
        return Err(BenchmarkError::Empty {
            path: dir.display().to_string(),
        });
    }
    out.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(out)
}

/// The record of one problem.
#[derive(Clone, Debug, Serialize)]
pub struct ProblemRecord {
    /// Family.
    pub family: String,
    /// Problem name.
    pub name: String,
    /// True when the start and goal are valid for the capsule model (and
    /// the files parse).
    pub valid: bool,
    /// Why not valid.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub invalid: Option<String>,
    /// The plan (valid problems).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plan: Option<PlanOutcome>,
    /// Where the time went (valid problems).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProblemProfile>,
}

/// Wall-clock time [us] of every phase of one problem, from reading its
/// files to the clearance report.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ProblemProfile {
    /// Reading the two files [us].
    pub read_us: f64,
    /// Parsing the YAML, building the world and the allowed-collision
    /// matrix, the start state [us].
    pub parse_us: f64,
    /// The goal configuration (IK for a workspace goal) [us].
    pub goal_us: f64,
    /// The phases of the plan itself.
    pub solve: PlanProfile,
    /// Everything: read, parse, goal and solve [us].
    pub end_to_end_us: f64,
}

impl ProblemRecord {
    /// True when solved.
    pub fn solved(&self) -> bool {
        self.plan.as_ref().is_some_and(|p| p.solved)
    }
}

/// Plan one problem.
pub fn run_problem(
    robot: &Robot,
    problem: &BenchmarkProblem,
    options: &PlannerOptions,
) -> ProblemRecord {
    let record = |invalid: String| ProblemRecord {
        family: problem.family.clone(),
        name: problem.name.clone(),
        valid: false,
        invalid: Some(invalid),
        plan: None,
        profile: None,
    };
    let began = Instant::now();
    let read = |p: &Path| std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()));
    let (scene, request) = match (read(&problem.scene), read(&problem.request)) {
        (Ok(s), Ok(r)) => (s, r),
        (Err(e), _) | (_, Err(e)) => return record(e),
    };
    let read_done = Instant::now();
    let parsed = match MoveitProblem::from_yaml(robot, &scene, &request) {
        Ok(p) => p,
        Err(e) => return record(e.to_string()),
    };
    let parse_done = Instant::now();
    let goal = match parsed.goal_configuration(options) {
        Ok(g) => g,
        Err(e) => return record(e.to_string()),
    };
    let goal_done = Instant::now();
    match parsed.solve_to(&goal, options) {
        Ok(plan) => {
            let us = |a: Instant, b: Instant| (b - a).as_secs_f64() * 1e6;
            let profile = ProblemProfile {
                read_us: us(began, read_done),
                parse_us: us(read_done, parse_done),
                goal_us: us(parse_done, goal_done),
                solve: plan.profile,
                end_to_end_us: us(began, Instant::now()),
            };
            ProblemRecord {
                family: problem.family.clone(),
                name: problem.name.clone(),
                valid: true,
                invalid: None,
                plan: Some(plan),
                profile: Some(profile),
            }
        }
        Err(e) => record(e.to_string()),
    }
}

/// Plan one problem `repeat` times (at least once) and keep the run of the
/// smallest total time: the search is deterministic for a seed, so the runs
/// differ only by the machine's noise (other processes on its cores).
pub fn run_problem_best_of(
    robot: &Robot,
    problem: &BenchmarkProblem,
    options: &PlannerOptions,
    repeat: usize,
) -> ProblemRecord {
    let mut best = run_problem(robot, problem, options);
    for _ in 1..repeat {
        let next = run_problem(robot, problem, options);
        let total =
            |r: &ProblemRecord| r.plan.as_ref().map_or(f64::INFINITY, |p| p.timing.total_us);
        if total(&next) < total(&best) {
            best = next;
        }
    }
    best
}

/// min, median, mean, p95, max of some values.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Stats {
    /// Smallest.
    pub min: f64,
    /// Median (mean of the two middle values for an even count).
    pub median: f64,
    /// Mean.
    pub mean: f64,
    /// 95th percentile (nearest rank).
    pub p95: f64,
    /// Largest.
    pub max: f64,
}

impl Stats {
    /// Statistics of `values` (all zero when empty).
    pub fn of(values: &[f64]) -> Self {
        if values.is_empty() {
            return Self::default();
        }
        let mut v = values.to_vec();
        v.sort_by(f64::total_cmp);
        let n = v.len();
        let median = if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        };
        let rank = ((0.95 * n as f64).ceil() as usize).clamp(1, n);
        Self {
            min: v[0],
            median,
            mean: v.iter().sum::<f64>() / n as f64,
            p95: v[rank - 1],
            max: v[n - 1],
        }
    }
}

/// The summary of a set of records (a family, or all).
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// Family, or `all`.
    pub family: String,
    /// Solved problems.
    pub solved: usize,
    /// Problems whose start and goal are valid for the capsule model.
    pub valid: usize,
    /// Problems.
    pub total: usize,
    /// Certified solutions (every segment re-checked).
    pub certified: usize,
    /// Search times of the solved problems [us].
    pub planning_us: Stats,
    /// Simplification times [us].
    pub simplification_us: Stats,
    /// Total times [us].
    pub total_us: Stats,
    /// CPU times of the calling thread over what `total_us` times [us]
    /// (on a shared machine: the wall-clock time less the waits for a core).
    pub total_cpu_us: Stats,
    /// Joint-space path lengths before simplification [rad].
    pub raw_length_rad: Stats,
    /// Joint-space path lengths after simplification [rad].
    pub length_rad: Stats,
}

/// Summaries per family (in first-seen order) and over all records.
pub fn summarize(records: &[ProblemRecord]) -> Vec<Summary> {
    let mut families: Vec<&str> = Vec::new();
    for r in records {
        if !families.contains(&r.family.as_str()) {
            families.push(&r.family);
        }
    }
    let one = |family: &str, rs: Vec<&ProblemRecord>| {
        let solved: Vec<&PlanOutcome> = rs
            .iter()
            .filter_map(|r| r.plan.as_ref())
            .filter(|p| p.solved)
            .collect();
        let stat = |f: &dyn Fn(&PlanOutcome) -> f64| {
            Stats::of(&solved.iter().map(|p| f(p)).collect::<Vec<_>>())
        };
        Summary {
            family: family.to_string(),
            solved: solved.len(),
            valid: rs.iter().filter(|r| r.valid).count(),
            total: rs.len(),
            certified: solved.iter().filter(|p| p.certified).count(),
            planning_us: stat(&|p| p.timing.planning_us),
            simplification_us: stat(&|p| p.timing.simplification_us),
            total_us: stat(&|p| p.timing.total_us),
            total_cpu_us: stat(&|p| p.profile.total_cpu_us()),
            raw_length_rad: stat(&|p| p.raw_length_rad),
            length_rad: stat(&|p| p.length_rad),
        }
    };
    let mut out: Vec<Summary> = families
        .iter()
        .map(|f| one(f, records.iter().filter(|r| r.family == *f).collect()))
        .collect();
    out.push(one("all", records.iter().collect()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_of_known_values() {
        let s = Stats::of(&[5.0, 1.0, 3.0, 2.0, 4.0]);
        assert_eq!(
            (s.min, s.median, s.mean, s.p95, s.max),
            (1.0, 3.0, 3.0, 5.0, 5.0)
        );
        let v: Vec<f64> = (1..=40).map(f64::from).collect();
        let s = Stats::of(&v);
        assert_eq!((s.median, s.p95), (20.5, 38.0));
    }
}
