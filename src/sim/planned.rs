//! Planned runs: the answer to a goal task (`goal` instead of `path`), in
//! the shape of a path run's (`{"samples", "report"}`): the timed samples
//! of the certified motion, and a report with the plan's outcome, its
//! clearance and its timing.

use serde::Serialize;

use crate::plan::{PlanClearance, PlanOutcome, PlanSample, PlanTiming};
use crate::task::{GoalTask, SpecError};

/// The report of a planned run.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PlannedReport {
    /// Scenario name.
    pub name: String,
    /// Always `plan` (a path run's report has no `kind`).
    pub kind: &'static str,
    /// True when a certified motion was found.
    pub solved: bool,
    /// Why not (`no solution within the time limit`), when not solved.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
    /// True when every segment of `waypoints` is certified free.
    pub certified: bool,
    /// Start configuration [rad].
    pub start_q: Vec<f64>,
    /// Goal configuration [rad] (the IK solution of a workspace goal).
    pub goal_q: Vec<f64>,
    /// The certified joint-space path after simplification [rad].
    pub waypoints: Vec<Vec<f64>>,
    /// Joint-space L2 length before simplification [rad].
    pub raw_length_rad: f64,
    /// Joint-space L2 length after simplification [rad].
    pub length_rad: f64,
    /// Closest pair over the waypoints and the samples.
    pub clearance: Option<PlanClearance>,
    /// Planning times [us].
    pub timing: PlanTiming,
    /// Duration of the timed motion [s].
    pub duration_s: f64,
    /// Clearance evaluations of the search and simplification.
    pub evaluations: u64,
    /// Nodes of both search trees.
    pub nodes: usize,
    /// The link of each capsule, in the order of a geometry sample's
    /// `segments` (`?include=geometry`).
    pub links: Vec<String>,
    /// Radius of each capsule [m], in `links` order.
    pub link_radii_m: Vec<f64>,
}

/// Samples and report of a planned run.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PlannedRun {
    /// The timed motion (empty when not solved).
    pub samples: Vec<PlanSample>,
    /// The outcome.
    pub report: PlannedReport,
}

impl PlannedRun {
    /// Assemble a run from a task's plan.
    pub fn new(task: &GoalTask, goal_q: Vec<f64>, out: PlanOutcome) -> Self {
        Self {
            report: PlannedReport {
                name: task.name.clone(),
                kind: "plan",
                solved: out.solved,
                failure: out.failure,
                certified: out.certified,
                start_q: task.start.clone(),
                goal_q,
                waypoints: out.waypoints,
                raw_length_rad: out.raw_length_rad,
                length_rad: out.length_rad,
                clearance: out.clearance,
                timing: out.timing,
                duration_s: out.duration_s,
                evaluations: out.evaluations,
                nodes: out.nodes,
                links: task.robot.capsules.iter().map(|c| c.link.clone()).collect(),
                link_radii_m: task.robot.capsules.iter().map(|c| c.radius).collect(),
            },
            samples: out.samples,
        }
    }

    /// One-paragraph summary for the terminal.
    pub fn summary(&self) -> String {
        let r = &self.report;
        let mut s = format!("{}: ", r.name);
        if r.solved {
            s.push_str(&format!(
                "solved, certified {}; {} waypoints, {:.3} rad (before simplification {:.3} rad), {:.3} s, {} samples\n",
                r.certified,
                r.waypoints.len(),
                r.length_rad,
                r.raw_length_rad,
                r.duration_s,
                self.samples.len()
            ));
        } else {
            s.push_str(&format!(
                "not solved: {}\n",
                r.failure.as_deref().unwrap_or("no solution")
            ));
        }
        if let Some(c) = &r.clearance {
            s.push_str(&format!(
                "clearance: min {:.4} m ({} - {}{})\n",
                c.min_m,
                c.link,
                c.obstacle,
                if c.self_collision { ", self" } else { "" }
            ));
        }
        s.push_str(&format!(
            "time: planning {:.0} us, simplification {:.0} us, total {:.0} us; {} clearance evaluations, {} nodes",
            r.timing.planning_us, r.timing.simplification_us, r.timing.total_us, r.evaluations, r.nodes
        ));
        s
    }
}

/// Plan a goal task: goal configuration, certified motion, samples and
/// report. Errors name the field (a start or goal in collision, an
/// unreachable goal); no solution in time is a run with `solved: false`.
pub fn run_goal(task: &GoalTask) -> Result<PlannedRun, SpecError> {
    run_goal_with(task, None)
}

/// [`run_goal`], stopping soon after `cancel` is set.
pub fn run_goal_with(
    task: &GoalTask,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<PlannedRun, SpecError> {
    let (goal_q, out) = task.solve_with(cancel)?;
    Ok(PlannedRun::new(task, goal_q, out))
}
