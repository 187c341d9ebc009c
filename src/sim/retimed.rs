//! Retimed runs (`retime` in the spec): the controller's joint path, taken
//! at its output samples, retimed by TOPP-RA within the joint velocity and
//! acceleration limits ([`crate::trajectory::retime::topp_ra`]); the run's
//! samples are rebuilt at the retimed times and the report gains `retime`.
//!
//! A retimed sample's desired state is the path's at the corresponding run
//! time: the run time is mapped to the path parameter s (joint-space arc
//! length) linearly between waypoints, so p_desired_dot = v_d r and
//! p_desired_ddot = a_d r^2 + v_d r_dot with r = (dt_run / ds) s_dot and
//! r_dot = (dt_run / ds) s_ddot on each waypoint interval.

use serde::Serialize;

use super::report::Accumulator;
use super::{RunOutput, SimError};
use crate::control::{ClearanceEval, StepOutput};
use crate::math::{Jac3, VecN};
use crate::robot::limits::AccelerationSource;
use crate::task::retime::RetimeSettings;
use crate::task::Task;
use crate::trajectory::retime::{topp_ra, LimitKind, RetimeOptions};

/// Retimed runs may have at most this many times the samples of the
/// controller's run (a retimed run is normally much shorter).
pub const MAX_RETIMED_SAMPLE_FACTOR: usize = 4;

/// Waypoints closer than this to the last one kept are skipped [rad].
const MIN_WAYPOINT_SPACING_RAD: f64 = 1e-6;

/// A constraint that binds on the retimed path.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct RetimeBinding {
    /// Joint name.
    pub joint: String,
    /// `velocity` or `acceleration`.
    pub kind: LimitKind,
    /// Share of the retimer's grid points where it binds, in [0, 1].
    pub share: f64,
    /// Where it binds: intervals [from, to] of the path fraction (joint-space
    /// arc length over the path length, 0 at the start, 1 at the end).
    pub path_intervals: Vec<[f64; 2]>,
    /// Number of such intervals, listed or not (at most 32 are listed).
    pub interval_count: usize,
}

/// The report's `retime` section.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct RetimeReport {
    /// Duration of the retimed motion [s] (the samples' span).
    pub duration_s: f64,
    /// Duration of the controller's run it retimes [s].
    pub run_duration_s: f64,
    /// Waypoints of the joint path (the run's samples, those closer than
    /// 1e-6 rad to the previous one skipped).
    pub waypoints: usize,
    /// Joint-space length of the path [rad].
    pub path_length_rad: f64,
    /// Velocity limits used [rad/s] (m/s for a prismatic joint).
    pub velocity_limits_rad_s: Vec<f64>,
    /// Acceleration limits used [rad/s^2] (m/s^2 for a prismatic joint).
    pub acceleration_limits_rad_s2: Vec<f64>,
    /// Where each acceleration limit comes from.
    pub acceleration_sources: Vec<AccelerationSource>,
    /// The binding constraints, most frequent first.
    pub binding: Vec<RetimeBinding>,
    /// Largest |q_dot_j| / v_j over the output samples (central finite
    /// differences of q).
    pub max_velocity_ratio: f64,
    /// Largest |q_ddot_j| / a_j over the output samples (finite differences).
    pub max_acceleration_ratio: f64,
    /// Tightening rounds of the retimer (0: the first solution held).
    pub rounds: usize,
    /// Smallest clearance over the retimed samples [m] (null without obstacles).
    pub min_clearance_m: Option<f64>,
    /// Largest position error |p_d - p| over the retimed samples [m].
    pub max_error_m: f64,
    /// Largest orientation error over the retimed samples [rad] (tasks with
    /// orientation rows).
    pub max_orientation_error_rad: Option<f64>,
}

/// Replace `out`'s samples by the retimed ones and add the report's
/// `retime` section.
pub(crate) fn retime_run(
    task: &Task,
    settings: &RetimeSettings,
    out: &mut RunOutput,
) -> Result<(), SimError> {
    let robot = &task.robot;
    let n = robot.dof();
    // The joint path: the run's samples, without repeats.
    let mut path: Vec<VecN> = Vec::with_capacity(out.samples.len());
    let mut run_t: Vec<f64> = Vec::with_capacity(out.samples.len());
    for s in &out.samples {
        let q = VecN::from_column_slice(&s.q);
        let far = path
            .last()
            .is_none_or(|l| (&q - l).norm() > MIN_WAYPOINT_SPACING_RAD);
        if far {
            path.push(q);
            run_t.push(s.t);
        }
    }
    let options = RetimeOptions {
        sample_dt: task.sample_dt(),
        ..RetimeOptions::default()
    };
    let r = topp_ra(
        &path,
        &settings.velocity_limits,
        &settings.acceleration_limits,
        &options,
    )
    .map_err(|source| SimError::Retime { source })?;
    let max_samples = MAX_RETIMED_SAMPLE_FACTOR * out.samples.len() + 1000;
    if r.samples.len() > max_samples {
        return Err(SimError::RetimeTooLong {
            duration_s: r.duration_s,
            run_duration_s: task.duration,
        });
    }
    let knots = r.waypoint_s();
    let mut acc = Accumulator::new(task, out.report.start.clone());
    let mut eval = ClearanceEval::new(robot);
    let mut lin = Jac3::zeros(n);
    let mut jac = nalgebra::DMatrix::zeros(task.control_task.dim(), n);
    let mut samples = Vec::with_capacity(r.samples.len());
    let (mut min_clearance, mut max_error, mut max_rot): (Option<f64>, f64, Option<f64>) =
        (None, 0.0, None);
    for rs in &r.samples {
        let (s, s_dot, s_ddot) = r.path_state(rs.t);
        // The run time at s, linear between waypoints.
        let i = knots
            .partition_point(|x| *x <= s)
            .saturating_sub(1)
            .min(knots.len() - 2);
        let dt_ds = (run_t[i + 1] - run_t[i]) / (knots[i + 1] - knots[i]);
        let t_run = run_t[i] + (s - knots[i]) * dt_ds;
        let mut desired = task.trajectory.desired(task.t_start + t_run);
        let (rate, rate_dot) = (dt_ds * s_dot, dt_ds * s_ddot);
        desired.acceleration = desired.acceleration * (rate * rate) + desired.velocity * rate_dot;
        desired.velocity *= rate;
        desired.angular_acceleration =
            desired.angular_acceleration * (rate * rate) + desired.angular_velocity * rate_dot;
        desired.angular_velocity *= rate;
        eval.update(robot, rs.q);
        let state = task.control_task.state(robot, &eval.poses_w, &desired);
        task.control_task
            .jacobian_into(robot, &eval.poses_w, &mut lin, &mut jac);
        let closest = eval.closest(&task.world, None);
        let oriented = task.control_task.kind.has_orientation();
        let step = StepOutput {
            position: state.position,
            error: state.position_error,
            rotation: state.rotation,
            orientation_error: oriented.then_some(state.orientation_error),
            task_error_m: state.error_norm(&task.control_task),
            closest,
            manipulability: (&jac * jac.transpose()).determinant().max(0.0).sqrt(),
            damping: 0.0,
            qp_relaxed: false,
        };
        let q_dot = VecN::from_column_slice(rs.q_dot);
        let sample = acc.sample(rs.t, rs.q, &q_dot, &desired, &step, &eval, &task.world);
        if let Some(c) = sample.clearance {
            min_clearance = Some(min_clearance.map_or(c, |m: f64| m.min(c)));
        }
        max_error = max_error.max(sample.error_m);
        if let Some(e) = sample.orientation_error_rad {
            max_rot = Some(max_rot.map_or(e, |m: f64| m.max(e)));
        }
        samples.push(sample);
    }
    let binding = r
        .binding
        .iter()
        .map(|b| RetimeBinding {
            joint: robot.joints[b.joint].name.clone(),
            kind: b.kind,
            share: b.fraction,
            path_intervals: b.path_intervals.clone(),
            interval_count: b.interval_count,
        })
        .collect();
    out.report.retime = Some(RetimeReport {
        duration_s: r.duration_s,
        run_duration_s: task.duration,
        waypoints: path.len(),
        path_length_rad: knots[knots.len() - 1],
        velocity_limits_rad_s: settings.velocity_limits.clone(),
        acceleration_limits_rad_s2: settings.acceleration_limits.clone(),
        acceleration_sources: settings.acceleration_sources.clone(),
        binding,
        max_velocity_ratio: r.max_velocity_ratio,
        max_acceleration_ratio: r.max_acceleration_ratio,
        rounds: r.rounds,
        min_clearance_m: min_clearance,
        max_error_m: max_error,
        max_orientation_error_rad: max_rot,
    });
    out.samples = samples;
    Ok(())
}
