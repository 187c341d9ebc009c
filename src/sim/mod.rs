//! The stepping loop: start (exact or IK), control steps with explicit
//! Euler integration, output samples and the run report.

pub mod benchmark;
mod csv;
mod gradcheck;
pub mod planned;
mod report;
mod retimed;
mod size;

pub(crate) use report::pair_name;

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use serde::Serialize;

pub use csv::{samples_to_csv, write_csv};
pub use gradcheck::{gradcheck, GradcheckOptions, GradcheckOutcome, GradcheckReport};
pub use planned::{run_goal, run_goal_with, PlannedReport, PlannedRun};
pub use report::{
    BelowMargin, ClearanceReport, JointReport, LimitViolation, LinkMin, OrientationTracking,
    PairName, Report, Sample, SmoothnessReport, StartReport, TimingReport, TrackingReport,
};
pub use report::{TrackingFailure, MAX_BELOW_MARGIN_INTERVALS, TRACKING_FAILURE_M};
pub use retimed::{RetimeBinding, RetimeReport, MAX_RETIMED_SAMPLE_FACTOR};
pub use size::{OutputFormat, SizeBound};

use crate::control::{solve_task_ik, ClearanceEval, Controller, ControllerError};
use crate::math::VecN;
use crate::task::{Start, Task};

/// Errors of a run. Each names the spec field it concerns, if any.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum SimError {
    /// The IK did not reach p_d(t_start).
    #[error("IK could not reach the path start: residual {residual_m:.3e} m after {iterations} iterations")]
    IkFailed {
        /// Remaining distance [m].
        residual_m: f64,
        /// Iterations used.
        iterations: usize,
    },
    /// The start configuration is outside the joint limits.
    #[error("start: joint {joint} = {value} rad is outside [{min}, {max}] rad")]
    JointLimit {
        /// Joint name.
        joint: String,
        /// Its value [rad].
        value: f64,
        /// Lower limit [rad].
        min: f64,
        /// Upper limit [rad].
        max: f64,
    },
    /// The start configuration is in collision.
    #[error("the start configuration is in collision: link {link} and {} {obstacle} at {distance_m:.4} m",
        if *self_collision { "link" } else { "obstacle" })]
    StartInCollision {
        /// Link name.
        link: String,
        /// Obstacle name, or the other link's for a self-collision.
        obstacle: String,
        /// True when `obstacle` is another link.
        self_collision: bool,
        /// Signed distance [m] (negative = penetration depth).
        distance_m: f64,
    },
    /// The pseudo-inverse failed.
    #[error("at t = {t_s} s: {source}")]
    Controller {
        /// Run time [s].
        t_s: f64,
        /// The cause.
        source: ControllerError,
    },
    /// A NaN or infinity appeared, or a value beyond [`MAX_MAGNITUDE`]
    /// (where the report's sums of squares would overflow).
    #[error("at t = {t_s} s: {what} is not finite (or beyond 1e100)")]
    NonFinite {
        /// Run time [s].
        t_s: f64,
        /// What went non-finite.
        what: &'static str,
    },
    /// The joint path could not be retimed (`retime`).
    #[error("retiming the joint path: {source}")]
    Retime {
        /// The retimer's error.
        source: crate::trajectory::retime::RetimeError,
    },
    /// The retimed motion is too long to sample (more than
    /// [`MAX_RETIMED_SAMPLE_FACTOR`] times the run's samples).
    #[error("the retimed motion lasts {duration_s:.3} s against the run's {run_duration_s} s: too many samples; raise retime.vel_scale / retime.acc_scale")]
    RetimeTooLong {
        /// Retimed duration [s].
        duration_s: f64,
        /// The run's duration [s].
        run_duration_s: f64,
    },
    /// The run was cancelled from outside (time limit, client gone).
    #[error("cancelled at t = {t_s} s")]
    Cancelled {
        /// Run time reached [s].
        t_s: f64,
    },
}

impl SimError {
    /// The spec field the error concerns ("" if none).
    pub fn field(&self) -> &'static str {
        match self {
            SimError::IkFailed { .. }
            | SimError::JointLimit { .. }
            | SimError::StartInCollision { .. } => "start",
            SimError::Controller { .. } => "control.damping",
            SimError::Retime { .. } | SimError::RetimeTooLong { .. } => "retime",
            _ => "",
        }
    }
}

/// Largest |q_dot_i| [rad/s] and |p_i|, |e_i| [m] a run accepts: far beyond
/// anything physical, small enough that squares summed over every step stay
/// finite. (`abs() < MAX_MAGNITUDE` is also false for NaN.)
pub const MAX_MAGNITUDE: f64 = 1e100;

/// A whole run: samples and report.
#[derive(Clone, Debug, Serialize, utoipa::ToSchema)]
pub struct RunOutput {
    /// Output samples, every `report.timing.sample_dt_s`.
    pub samples: Vec<Sample>,
    /// The report.
    pub report: Report,
}

/// Run a task to the end.
pub fn run(task: &Task) -> Result<RunOutput, SimError> {
    run_with(task, None, &mut |_, _| {})
}

/// Run a task; `cancel` is polled every 1000 steps, `progress(step, steps)`
/// is called at the same rate.
pub fn run_with(
    task: &Task,
    cancel: Option<&AtomicBool>,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<RunOutput, SimError> {
    let robot = &task.robot;
    // Moving obstacles need a scene of their own, placed at each step's time.
    let mut moving_world = task.world.is_moving().then(|| task.world.clone());
    if let Some(w) = moving_world.as_mut() {
        w.set_time(0.0);
    }
    let n = robot.dof();
    let dt = task.control.dt;

    // Start: exact or IK onto p_d(t_start).
    let target = task.trajectory.desired(task.t_start);
    let (mut q, start_report) = match &task.start {
        Start::Exact(q) => (q.clone(), StartReport::exact(q)),
        Start::Seed(seed, ik) => {
            let r = solve_task_ik(robot, seed, &task.control_task, &target, ik);
            if !r.converged {
                return Err(SimError::IkFailed {
                    residual_m: r.residual_m,
                    iterations: r.iterations,
                });
            }
            let rep = StartReport::ik(&r);
            (r.q, rep)
        }
    };
    // NaN would pass the limit check below.
    if !q.iter().all(|v| v.is_finite()) {
        return Err(SimError::NonFinite {
            t_s: 0.0,
            what: "q",
        });
    }
    for (joint, value) in robot.joints.iter().zip(&q) {
        if *value < joint.lower || *value > joint.upper {
            return Err(SimError::JointLimit {
                joint: joint.name.clone(),
                value: *value,
                min: joint.lower,
                max: joint.upper,
            });
        }
    }
    let mut eval = ClearanceEval::new(robot);
    eval.update(robot, &q);
    if let Some(pair) = eval.closest(moving_world.as_ref().unwrap_or(&task.world), None) {
        if pair.proximity.distance < 0.0 {
            return Err(SimError::StartInCollision {
                link: robot.capsules[pair.capsule].link.clone(),
                obstacle: report::pair_name(robot, &task.world, pair.capsule, pair.other).obstacle,
                self_collision: matches!(pair.other, crate::geometry::Counterpart::Link(_)),
                distance_m: pair.proximity.distance,
            });
        }
    }

    let mut controller =
        Controller::with_task(robot, task.control, task.control_task, task.posture.clone());
    let mut q_dot = VecN::zeros(n);
    let mut acc = report::Accumulator::new(task, start_report);
    let capacity = (task.steps / task.sample_every + 1) as usize;
    let mut samples = Vec::with_capacity(capacity);
    let started = Instant::now();
    for k in 0..=task.steps {
        let t = k as f64 * dt;
        if k % 1000 == 0 {
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(SimError::Cancelled { t_s: t });
            }
            progress(k, task.steps);
        }
        let desired = task.trajectory.desired(task.t_start + t);
        if let Some(w) = moving_world.as_mut() {
            w.set_time(t);
        }
        let world = moving_world.as_ref().unwrap_or(&task.world);
        let out = controller
            .step(robot, world, &q, &desired, &mut q_dot)
            .map_err(|source| SimError::Controller { t_s: t, source })?;
        if !q_dot.iter().all(|v| v.abs() < MAX_MAGNITUDE) {
            return Err(SimError::NonFinite {
                t_s: t,
                what: "q_dot",
            });
        }
        if !(out.position.iter().chain(out.error.iter())).all(|v| v.abs() < MAX_MAGNITUDE) {
            return Err(SimError::NonFinite { t_s: t, what: "p" });
        }
        acc.step(t, &q, &q_dot, &out);
        if k % task.sample_every == 0 {
            let sample = acc.sample(t, &q, &q_dot, &desired, &out, controller.eval(), world);
            // J q_dot can overflow where q_dot itself is finite.
            if !sample.p_dot.iter().all(|v| v.is_finite()) {
                return Err(SimError::NonFinite {
                    t_s: t,
                    what: "p_dot",
                });
            }
            samples.push(sample);
        }
        if k < task.steps {
            for (qi, vi) in q.iter_mut().zip(q_dot.iter()) {
                *qi += dt * vi;
            }
            if !q.iter().all(|v| v.is_finite()) {
                return Err(SimError::NonFinite {
                    t_s: t + dt,
                    what: "q",
                });
            }
        }
    }
    let elapsed = started.elapsed().as_secs_f64();
    progress(task.steps, task.steps);
    let mut output = RunOutput {
        report: acc.finish(elapsed),
        samples,
    };
    if let Some(settings) = &task.retime {
        retimed::retime_run(task, settings, &mut output)?;
    }
    Ok(output)
}
