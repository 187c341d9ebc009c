//! Output samples and the run report, and the accumulator that builds them
//! step by step.

use serde::Serialize;

use crate::control::{ClearanceEval, IkResult, StepOutput};
use crate::geometry::{Counterpart, World};
use crate::math::VecN;
use crate::task::Task;
use crate::trajectory::DesiredState;

/// A link-obstacle pair by name.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PairName {
    /// Link name.
    pub link: String,
    /// Name of what is on the other side: an obstacle, or another link for
    /// a self-collision pair (then `self_collision` is true).
    pub obstacle: String,
    /// True for a link-link pair.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub self_collision: bool,
}

/// Names of a pair: its link and its counterpart (obstacle or link).
pub(crate) fn pair_name(
    robot: &crate::robot::Robot,
    world: &World,
    capsule: usize,
    other: Counterpart,
) -> PairName {
    let (obstacle, self_collision) = match other {
        Counterpart::Obstacle(o) => (world.name(o).to_string(), false),
        Counterpart::Link(c) => (robot.capsules[c].link.clone(), true),
    };
    PairName {
        link: robot.capsules[capsule].link.clone(),
        obstacle,
        self_collision,
    }
}

/// One output sample.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Sample {
    /// Run time [s] (0 at the start; the time law is at t_start + t).
    pub t: f64,
    /// Joint angles [rad].
    pub q: Vec<f64>,
    /// Joint velocities [rad/s].
    pub q_dot: Vec<f64>,
    /// End-effector position [m].
    pub p: [f64; 3],
    /// End-effector velocity J q_dot [m/s].
    pub p_dot: [f64; 3],
    /// Desired position [m].
    pub p_desired: [f64; 3],
    /// Desired velocity [m/s] (analytic).
    pub p_desired_dot: [f64; 3],
    /// Desired acceleration [m/s^2] (analytic).
    pub p_desired_ddot: [f64; 3],
    /// Task error p_desired - p [m].
    pub error: [f64; 3],
    /// |error| [m].
    pub error_m: f64,
    /// Manipulability sqrt(det J J^T) [m^3].
    pub manipulability: f64,
    /// Smallest clearance V [m] (null without obstacles).
    pub clearance: Option<f64>,
    /// The closest pair.
    pub closest: Option<PairName>,
    /// Smallest clearance of each link capsule [m], in `report.links` order.
    pub link_clearance: Vec<Option<f64>>,
    /// Tool orientation as a unit quaternion [x, y, z, w] (world), for tasks
    /// with orientation rows (absent for `position`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rotation: Option<[f64; 4]>,
    /// Desired tool orientation, unit quaternion [x, y, z, w] (world).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rotation_desired: Option<[f64; 4]>,
    /// Orientation error |log(R_d R^T)| [rad] (for `position_axis`: the
    /// angle between the tool z axis and the desired one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub orientation_error_rad: Option<f64>,
    /// Weighted task error norm sqrt(|e_p|^2 + L^2 |e_o|^2) [m].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub task_error_m: Option<f64>,
}

/// How the start configuration was obtained.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct StartReport {
    /// "exact" or "ik".
    pub method: &'static str,
    /// IK converged (always true for exact).
    pub converged: bool,
    /// IK residual [m] (0 for exact).
    pub residual_m: f64,
    /// IK iterations.
    pub iterations: usize,
    /// The start configuration [rad].
    pub q: Vec<f64>,
}

impl StartReport {
    pub(crate) fn exact(q: &[f64]) -> Self {
        Self {
            method: "exact",
            converged: true,
            residual_m: 0.0,
            iterations: 0,
            q: q.to_vec(),
        }
    }

    pub(crate) fn ik(r: &IkResult) -> Self {
        Self {
            method: "ik",
            converged: r.converged,
            residual_m: r.residual_m,
            iterations: r.iterations,
            q: r.q.clone(),
        }
    }
}

/// Tracking error figures over every control step.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct TrackingReport {
    /// Largest |e| [m].
    pub max_error_m: f64,
    /// Run time of the largest |e| [s].
    pub max_error_t_s: f64,
    /// Mean |e| [m].
    pub mean_error_m: f64,
    /// RMS |e| [m].
    pub rms_error_m: f64,
    /// Loss of tracking: when |e| first exceeded [`TRACKING_FAILURE_M`]
    /// (null while it stays within).
    pub failure: Option<TrackingFailure>,
    /// Orientation tracking, for tasks with orientation rows.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub orientation: Option<OrientationTracking>,
}

/// Orientation tracking figures over every control step.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct OrientationTracking {
    /// Task kind (`pose`, `position_axis`, `orientation`).
    pub task: &'static str,
    /// Largest orientation error [rad].
    pub max_error_rad: f64,
    /// Run time of the largest orientation error [s].
    pub max_error_t_s: f64,
    /// Mean orientation error [rad].
    pub mean_error_rad: f64,
    /// Largest weighted task error norm [m].
    pub max_task_error_m: f64,
}

/// |e| above which the tracking counts as lost [m].
pub const TRACKING_FAILURE_M: f64 = 0.01;

/// When and for how long |e| exceeded the tracking-failure threshold.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct TrackingFailure {
    /// The threshold on |e| [m].
    pub threshold_m: f64,
    /// Run time of the first step above it [s].
    pub t_s: f64,
    /// Total time above it [s].
    pub time_over_s: f64,
}

/// Minimum clearance of one link over the samples.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct LinkMin {
    /// Link name.
    pub link: String,
    /// Smallest clearance at the output samples [m].
    pub min_m: Option<f64>,
    /// When [s].
    pub t_s: Option<f64>,
    /// Against which obstacle (or other link, then `self_collision`).
    pub obstacle: Option<String>,
    /// True when that minimum is against another link.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub self_collision: bool,
}

/// An interval with clearance below the safety margin.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct BelowMargin {
    /// Start [s].
    pub t_start_s: f64,
    /// End [s].
    pub t_end_s: f64,
    /// Smallest clearance inside [m].
    pub min_m: f64,
}

/// Most intervals below the margin listed in a report (the count and the
/// total time cover all of them): keeps a report's size bounded.
pub const MAX_BELOW_MARGIN_INTERVALS: usize = 1000;

/// Clearance figures.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct ClearanceReport {
    /// Smallest clearance over every control step [m] (null without obstacles).
    pub min_m: Option<f64>,
    /// When [s].
    pub min_t_s: Option<f64>,
    /// The pair.
    pub min_pair: Option<PairName>,
    /// Per-link minima (at the output samples).
    pub per_link: Vec<LinkMin>,
    /// The safety margin [m].
    pub safety_margin_m: f64,
    /// Intervals below the margin: the first [`MAX_BELOW_MARGIN_INTERVALS`]
    /// (a chattering clearance can cross the margin every step).
    pub below_margin: Vec<BelowMargin>,
    /// Number of intervals below the margin, listed or not.
    pub below_margin_count: u64,
    /// Total time below the margin [s].
    pub time_below_margin_s: f64,
    /// True when any clearance was negative (penetration).
    pub collision: bool,
    /// Number of changes of the closest pair.
    pub closest_pair_switches: u64,
}

/// Per-joint figures.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct JointReport {
    /// Joint name.
    pub name: String,
    /// Smallest angle [rad].
    pub min_rad: f64,
    /// Largest angle [rad].
    pub max_rad: f64,
    /// Largest |q_dot| [rad/s].
    pub max_abs_velocity_rad_s: f64,
    /// Position limits [rad].
    pub limits_rad: [Option<f64>; 2],
    /// Velocity limit [rad/s].
    pub velocity_limit_rad_s: Option<f64>,
    /// The position limits were crossed.
    pub position_limit_violated: bool,
    /// The velocity limit was exceeded.
    pub velocity_limit_exceeded: bool,
    /// When the position limits were first crossed and by how much.
    pub position_violation: Option<LimitViolation>,
    /// When the velocity limit was first exceeded and by how much.
    pub velocity_violation: Option<LimitViolation>,
}

/// A limit crossing: first time and largest excess.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct LimitViolation {
    /// First time [s].
    pub first_t_s: f64,
    /// Largest excess over the limit [rad or rad/s].
    pub max_excess: f64,
}

/// Smoothness of the joint motion.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct SmoothnessReport {
    /// Total variation of q_dot per second of run, sum_k |q_dot_k+1 - q_dot_k|_2 / duration [rad/s^2].
    pub q_dot_variation_rad_s2: f64,
    /// Closest-pair changes per second [1/s].
    pub pair_switches_per_s: f64,
    /// Smallest manipulability over the run [m^3].
    pub min_manipulability: f64,
    /// Steps in which the QP's dampers had to be dropped (`qp` mode).
    pub qp_relaxed_steps: u64,
}

/// Timing figures.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct TimingReport {
    /// Control steps integrated.
    pub steps: u64,
    /// Control step [s].
    pub dt_s: f64,
    /// Run length [s].
    pub duration_s: f64,
    /// Output interval [s].
    pub sample_dt_s: f64,
    /// Wall time of the loop [s].
    pub compute_s: f64,
    /// Wall time per control step [us] (loop incl. sampling).
    pub us_per_step: f64,
}

/// The run report.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Report {
    /// Scenario name.
    pub scenario: String,
    /// Robot name.
    pub robot: String,
    /// Joint names.
    pub joint_names: Vec<String>,
    /// Link capsule names, in `link_clearance` order.
    pub links: Vec<String>,
    /// The start.
    pub start: StartReport,
    /// Tracking.
    pub tracking: TrackingReport,
    /// Clearance.
    pub clearance: ClearanceReport,
    /// Joints.
    pub joints: Vec<JointReport>,
    /// Control law used.
    pub mode: &'static str,
    /// Smoothness figures.
    pub smoothness: SmoothnessReport,
    /// Timing.
    pub timing: TimingReport,
    /// Third level: the posture objective's figures (with `posture`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub posture: Option<crate::control::PostureReport>,
    /// The retimed motion (with `retime`): duration, limits, binding
    /// constraints; the samples are then the retimed ones, the figures
    /// above those of the controller's run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub retime: Option<super::retimed::RetimeReport>,
}

fn arr(v: &crate::math::Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn opt_limit(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// Builds the report incrementally (no allocation per step).
pub(crate) struct Accumulator<'a> {
    task: &'a Task,
    start: StartReport,
    count: u64,
    err_sum: f64,
    err_sq_sum: f64,
    err_max: (f64, f64),
    failure: Option<TrackingFailure>,
    min: Option<(f64, f64, usize, Counterpart)>,
    last_pair: Option<(usize, Counterpart)>,
    switches: u64,
    below: Vec<BelowMargin>,
    below_count: u64,
    time_below: f64,
    open_below: Option<BelowMargin>,
    collision: bool,
    q_min: Vec<f64>,
    q_max: Vec<f64>,
    qd_max: Vec<f64>,
    link_min: Vec<(Option<f64>, f64, Option<Counterpart>)>,
    dt: f64,
    prev_q_dot: Vec<f64>,
    have_prev: bool,
    variation: f64,
    min_manipulability: f64,
    qp_relaxed: u64,
    pos_violation: Vec<Option<LimitViolation>>,
    vel_violation: Vec<Option<LimitViolation>>,
    /// Orientation error: max (value, t), sum; weighted task error max.
    rot_max: (f64, f64),
    rot_sum: f64,
    task_err_max: f64,
    /// Posture distance |q - q_ref|: first, last, sum, max.
    posture: (f64, f64, f64, f64),
}

fn note_violation(slot: &mut Option<LimitViolation>, t: f64, excess: f64) {
    if excess > 0.0 {
        match slot {
            Some(v) => v.max_excess = v.max_excess.max(excess),
            None => {
                *slot = Some(LimitViolation {
                    first_t_s: t,
                    max_excess: excess,
                })
            }
        }
    }
}

impl<'a> Accumulator<'a> {
    pub(crate) fn new(task: &'a Task, start: StartReport) -> Self {
        let n = task.robot.dof();
        Self {
            task,
            start,
            count: 0,
            err_sum: 0.0,
            err_sq_sum: 0.0,
            err_max: (0.0, 0.0),
            failure: None,
            min: None,
            last_pair: None,
            switches: 0,
            below: Vec::new(),
            below_count: 0,
            time_below: 0.0,
            open_below: None,
            collision: false,
            q_min: vec![f64::INFINITY; n],
            q_max: vec![f64::NEG_INFINITY; n],
            qd_max: vec![0.0; n],
            link_min: vec![(None, 0.0, None); task.robot.capsules.len()],
            dt: task.control.dt,
            prev_q_dot: vec![0.0; n],
            have_prev: false,
            variation: 0.0,
            min_manipulability: f64::INFINITY,
            qp_relaxed: 0,
            pos_violation: vec![None; n],
            vel_violation: vec![None; n],
            rot_max: (0.0, 0.0),
            rot_sum: 0.0,
            task_err_max: 0.0,
            posture: (f64::NAN, 0.0, 0.0, 0.0),
        }
    }

    pub(crate) fn step(&mut self, t: f64, q: &[f64], q_dot: &VecN, out: &StepOutput) {
        if let Some(eo) = out.orientation_error {
            let r = eo.norm();
            self.rot_sum += r;
            if r > self.rot_max.0 {
                self.rot_max = (r, t);
            }
            self.task_err_max = self.task_err_max.max(out.task_error_m);
        }
        if let Some(p) = &self.task.posture {
            let d = q
                .iter()
                .zip(&p.reference)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt();
            if self.posture.0.is_nan() {
                self.posture.0 = d;
            }
            self.posture.1 = d;
            self.posture.2 += d;
            self.posture.3 = self.posture.3.max(d);
        }
        let e = out.error.norm();
        self.count += 1;
        self.err_sum += e;
        self.err_sq_sum += e * e;
        if e > self.err_max.0 {
            self.err_max = (e, t);
        }
        if e > TRACKING_FAILURE_M {
            let f = self.failure.get_or_insert(TrackingFailure {
                threshold_m: TRACKING_FAILURE_M,
                t_s: t,
                time_over_s: 0.0,
            });
            f.time_over_s += self.dt;
        }
        let mut dv2 = 0.0;
        for (i, joint) in self.task.robot.joints.iter().enumerate() {
            self.q_min[i] = self.q_min[i].min(q[i]);
            self.q_max[i] = self.q_max[i].max(q[i]);
            self.qd_max[i] = self.qd_max[i].max(q_dot[i].abs());
            note_violation(
                &mut self.pos_violation[i],
                t,
                (joint.lower - q[i]).max(q[i] - joint.upper),
            );
            note_violation(
                &mut self.vel_violation[i],
                t,
                q_dot[i].abs() - joint.velocity_limit,
            );
            dv2 += (q_dot[i] - self.prev_q_dot[i]).powi(2);
            self.prev_q_dot[i] = q_dot[i];
        }
        if self.have_prev {
            self.variation += dv2.sqrt();
        }
        self.have_prev = true;
        self.min_manipulability = self.min_manipulability.min(out.manipulability);
        if out.qp_relaxed {
            self.qp_relaxed += 1;
        }
        if let Some(pair) = &out.closest {
            let d = pair.proximity.distance;
            let key = (pair.capsule, pair.other);
            if self.last_pair.is_some_and(|p| p != key) {
                self.switches += 1;
            }
            self.last_pair = Some(key);
            if self.min.is_none_or(|m| d < m.0) {
                self.min = Some((d, t, pair.capsule, pair.other));
            }
            if d < 0.0 {
                self.collision = true;
            }
            if d < self.task.safety_margin {
                match &mut self.open_below {
                    Some(b) => {
                        b.t_end_s = t;
                        b.min_m = b.min_m.min(d);
                    }
                    None => {
                        self.open_below = Some(BelowMargin {
                            t_start_s: t,
                            t_end_s: t,
                            min_m: d,
                        })
                    }
                }
            } else if let Some(b) = self.open_below.take() {
                self.close_below(b);
            }
        }
    }

    fn close_below(&mut self, b: BelowMargin) {
        self.below_count += 1;
        self.time_below += b.t_end_s - b.t_start_s + self.dt;
        if self.below.len() < MAX_BELOW_MARGIN_INTERVALS {
            self.below.push(b);
        }
    }

    pub(crate) fn pair_name(&self, capsule: usize, other: Counterpart) -> PairName {
        pair_name(&self.task.robot, &self.task.world, capsule, other)
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn sample(
        &mut self,
        t: f64,
        q: &[f64],
        q_dot: &VecN,
        desired: &DesiredState,
        out: &StepOutput,
        eval: &ClearanceEval,
        world: &World,
    ) -> Sample {
        let per = eval.per_capsule(world);
        for (slot, m) in self.link_min.iter_mut().zip(&per) {
            if let Some((d, o)) = m {
                if slot.0.is_none_or(|best| *d < best) {
                    *slot = (Some(*d), t, Some(*o));
                }
            }
        }
        let robot = &self.task.robot;
        let mut jac = crate::math::Jac3::zeros(robot.dof());
        // The tool point's velocity (the tip origin for the default tool).
        robot.point_jacobian_into(&eval.poses_w, robot.dof(), &out.position, &mut jac);
        let p_dot = jac * q_dot;
        let quat = |r: &crate::math::Rot3| {
            let u = nalgebra::UnitQuaternion::from_rotation_matrix(r);
            [u.i, u.j, u.k, u.w]
        };
        let oriented = out.orientation_error.is_some();
        Sample {
            t,
            q: q.to_vec(),
            q_dot: q_dot.iter().copied().collect(),
            p: arr(&out.position),
            p_dot: arr(&p_dot),
            p_desired: arr(&desired.position),
            p_desired_dot: arr(&desired.velocity),
            p_desired_ddot: arr(&desired.acceleration),
            error: arr(&out.error),
            error_m: out.error.norm(),
            manipulability: out.manipulability,
            clearance: out.closest.map(|c| c.proximity.distance),
            closest: out.closest.map(|c| self.pair_name(c.capsule, c.other)),
            link_clearance: per.iter().map(|m| m.map(|(d, _)| d)).collect(),
            rotation: oriented.then(|| quat(&out.rotation)),
            rotation_desired: oriented.then(|| quat(&desired.rotation)),
            orientation_error_rad: out.orientation_error.map(|e| e.norm()),
            task_error_m: oriented.then_some(out.task_error_m),
        }
    }

    pub(crate) fn finish(mut self, compute_s: f64) -> Report {
        if let Some(b) = self.open_below.take() {
            self.close_below(b);
        }
        let task = self.task;
        let robot = &task.robot;
        let count = self.count.max(1) as f64;
        let time_below = self.time_below;
        let per_link = robot
            .capsules
            .iter()
            .zip(&self.link_min)
            .map(|(c, (m, t, o))| LinkMin {
                link: c.link.clone(),
                min_m: *m,
                t_s: m.map(|_| *t),
                obstacle: o.map(|o| pair_name(robot, &task.world, 0, o).obstacle),
                self_collision: matches!(o, Some(Counterpart::Link(_))),
            })
            .collect();
        let joints = robot
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| JointReport {
                name: j.name.clone(),
                min_rad: self.q_min[i],
                max_rad: self.q_max[i],
                max_abs_velocity_rad_s: self.qd_max[i],
                limits_rad: [opt_limit(j.lower), opt_limit(j.upper)],
                velocity_limit_rad_s: opt_limit(j.velocity_limit),
                position_limit_violated: self.q_min[i] < j.lower || self.q_max[i] > j.upper,
                velocity_limit_exceeded: self.qd_max[i] > j.velocity_limit,
                position_violation: self.pos_violation[i].clone(),
                velocity_violation: self.vel_violation[i].clone(),
            })
            .collect();
        Report {
            scenario: task.name.clone(),
            robot: robot.name.clone(),
            joint_names: robot.joint_names(),
            links: robot.capsules.iter().map(|c| c.link.clone()).collect(),
            start: self.start.clone(),
            tracking: TrackingReport {
                max_error_m: self.err_max.0,
                max_error_t_s: self.err_max.1,
                failure: self.failure.clone(),
                mean_error_m: self.err_sum / count,
                rms_error_m: (self.err_sq_sum / count).sqrt(),
                orientation: task.control_task.kind.has_orientation().then(|| {
                    OrientationTracking {
                        task: task.control_task.kind.name(),
                        max_error_rad: self.rot_max.0,
                        max_error_t_s: self.rot_max.1,
                        mean_error_rad: self.rot_sum / count,
                        max_task_error_m: self.task_err_max,
                    }
                }),
            },
            clearance: ClearanceReport {
                min_m: self.min.map(|m| m.0),
                min_t_s: self.min.map(|m| m.1),
                min_pair: self.min.map(|m| self.pair_name(m.2, m.3)),
                per_link,
                safety_margin_m: task.safety_margin,
                below_margin: self.below.clone(),
                below_margin_count: self.below_count,
                time_below_margin_s: time_below,
                collision: self.collision,
                closest_pair_switches: self.switches,
            },
            joints,
            mode: task.control.mode.name(),
            smoothness: SmoothnessReport {
                q_dot_variation_rad_s2: self.variation / (task.steps as f64 * task.control.dt),
                pair_switches_per_s: self.switches as f64 / (task.steps as f64 * task.control.dt),
                min_manipulability: self.min_manipulability,
                qp_relaxed_steps: self.qp_relaxed,
            },
            timing: TimingReport {
                steps: task.steps,
                dt_s: task.control.dt,
                duration_s: task.steps as f64 * task.control.dt,
                sample_dt_s: task.sample_dt(),
                compute_s,
                us_per_step: compute_s * 1e6 / task.steps.max(1) as f64,
            },
            posture: task
                .posture
                .as_ref()
                .map(|_| crate::control::PostureReport {
                    initial_rad: self.posture.0,
                    final_rad: self.posture.1,
                    mean_rad: self.posture.2 / count,
                    max_rad: self.posture.3,
                }),
            retime: None,
        }
    }
}
