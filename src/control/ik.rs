//! Damped-least-squares IK (Wampler 1986; Nakamura & Hanafusa 1986): the
//! position task on fixed-size 3-row matrices (the study's start), and any
//! task of [`super::task`] through its m x n weighted Jacobian.

use serde::{Deserialize, Serialize};

use super::task::{ControlTask, TaskKind};
use crate::math::{Jac3, Mat3, Pose, Vec3, VecN};
use crate::robot::Robot;
use crate::trajectory::DesiredState;

/// Options of the position IK.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct IkOptions {
    /// Damping lambda [m] of the least-squares step.
    pub damping: f64,
    /// Iteration cap.
    #[serde(deserialize_with = "crate::wire::uint")]
    pub max_iters: usize,
    /// Position tolerance [m].
    pub tolerance: f64,
    /// Largest step per iteration [m] (the error is clamped to it).
    pub max_step: f64,
}

impl Default for IkOptions {
    fn default() -> Self {
        Self {
            damping: 1e-3,
            max_iters: 500,
            tolerance: 1e-10,
            max_step: 0.05,
        }
    }
}

/// Outcome of the IK.
#[derive(Clone, Debug, PartialEq)]
pub struct IkResult {
    /// Joint angles reached [rad].
    pub q: Vec<f64>,
    /// Final |p_target - p(q)| [m].
    pub residual_m: f64,
    /// Iterations used.
    pub iterations: usize,
    /// True when the residual is within the tolerance.
    pub converged: bool,
}

/// Move `seed` until the end-effector reaches `target_w` [m]. The minimal-
/// norm steps keep the solution close to the seed in the null space. Joint
/// limits are enforced by clamping after each step.
pub fn solve_position_ik(
    robot: &Robot,
    seed: &[f64],
    target_w: &Vec3,
    options: &IkOptions,
) -> IkResult {
    let n = robot.dof();
    let mut q = seed.to_vec();
    let mut poses: Vec<Pose> = Vec::with_capacity(n + 1);
    let mut jac = Jac3::zeros(n);
    let lambda2 = options.damping * options.damping;
    let mut residual = f64::INFINITY;
    for iter in 0..=options.max_iters {
        robot.forward_kinematics_into(&q, &mut poses);
        let e = target_w - robot.ee_position(&poses);
        residual = e.norm();
        if !residual.is_finite() {
            return IkResult {
                q,
                residual_m: residual,
                iterations: iter,
                converged: false,
            };
        }
        if residual <= options.tolerance {
            return IkResult {
                q,
                residual_m: residual,
                iterations: iter,
                converged: true,
            };
        }
        if iter == options.max_iters {
            break;
        }
        let step = if residual > options.max_step {
            e * (options.max_step / residual)
        } else {
            e
        };
        robot.ee_jacobian_into(&poses, &mut jac);
        // Damping fades out near the target so the final steps are Newton steps.
        let damp = if residual < 1e-4 { 0.0 } else { lambda2 };
        let m: Mat3 = &jac * jac.transpose() + Mat3::identity() * damp;
        let Some(w) = m.cholesky().map(|c| c.solve(&step)) else {
            let m_damped: Mat3 = &jac * jac.transpose() + Mat3::identity() * lambda2.max(1e-6);
            let Some(w) = m_damped.cholesky().map(|c| c.solve(&step)) else {
                break;
            };
            apply(robot, &mut q, &jac, &w);
            continue;
        };
        apply(robot, &mut q, &jac, &w);
    }
    IkResult {
        q,
        residual_m: residual,
        iterations: options.max_iters,
        converged: false,
    }
}

/// Move `seed` until the tool frame of `task` reaches `target` (position
/// and orientation as the task kind controls them); the residual is the
/// weighted task error norm [m] (see [`super::task`]). The position task at
/// the tip origin is [`solve_position_ik`] exactly.
pub fn solve_task_ik(
    robot: &Robot,
    seed: &[f64],
    task: &ControlTask,
    target: &DesiredState,
    options: &IkOptions,
) -> IkResult {
    if task.kind == TaskKind::Position && task.pose_tip_tcp == Pose::identity() {
        return solve_position_ik(robot, seed, &target.position, options);
    }
    let n = robot.dof();
    let m = task.dim();
    let mut q = seed.to_vec();
    let mut poses: Vec<Pose> = Vec::with_capacity(n + 1);
    let mut lin = Jac3::zeros(n);
    let mut jac = nalgebra::DMatrix::zeros(m, n);
    let mut e = VecN::zeros(m);
    // Pure error rows: no feed-forward, unit gains.
    let at_rest = DesiredState {
        velocity: Vec3::zeros(),
        angular_velocity: Vec3::zeros(),
        ..*target
    };
    let unit = ControlTask {
        k_rotation: Vec3::repeat(1.0),
        ..*task
    };
    let lambda2 = options.damping * options.damping;
    let mut residual = f64::INFINITY;
    for iter in 0..=options.max_iters {
        robot.forward_kinematics_into(&q, &mut poses);
        let state = unit.state(robot, &poses, &at_rest);
        residual = state.error_norm(&unit);
        if !residual.is_finite() || residual <= options.tolerance {
            return IkResult {
                q,
                residual_m: residual,
                iterations: iter,
                converged: residual.is_finite(),
            };
        }
        if iter == options.max_iters {
            break;
        }
        unit.velocity_into(&state, &at_rest, &Vec3::repeat(1.0), &mut e);
        let norm = e.norm();
        if norm > options.max_step {
            e *= options.max_step / norm;
        }
        unit.jacobian_into(robot, &poses, &mut lin, &mut jac);
        let damp = if residual < 1e-4 { 0.0 } else { lambda2 };
        let jjt = &jac * jac.transpose();
        let solve = |d: f64| {
            let mut mat = jjt.clone();
            for i in 0..m {
                mat[(i, i)] += d;
            }
            mat.cholesky().map(|c| c.solve(&e))
        };
        let Some(w) = solve(damp).or_else(|| solve(lambda2.max(1e-6))) else {
            break;
        };
        let dq = jac.transpose() * w;
        for (i, joint) in robot.joints.iter().enumerate() {
            q[i] = (q[i] + dq[i]).clamp(joint.lower, joint.upper);
        }
    }
    IkResult {
        q,
        residual_m: residual,
        iterations: options.max_iters,
        converged: false,
    }
}

fn apply(robot: &Robot, q: &mut [f64], jac: &Jac3, w: &Vec3) {
    let dq = jac.transpose() * w;
    for (i, joint) in robot.joints.iter().enumerate() {
        q[i] = (q[i] + dq[i]).clamp(joint.lower, joint.upper);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{embedded, xarm7_ready_pose};

    #[test]
    fn ready_pose_reaches_the_study_path_middle() {
        let robot = embedded("xarm7").unwrap();
        let seed = xarm7_ready_pose();
        let target = Vec3::new(0.617, 0.0, 0.199);
        let r = solve_position_ik(&robot, &seed, &target, &IkOptions::default());
        assert!(r.converged, "{r:?}");
        assert!(r.residual_m < 1e-10);
        let dq: f64 =
            r.q.iter()
                .zip(seed)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt();
        assert!(dq < 1e-2, "IK moved far from the seed: {dq}");
    }

    #[test]
    fn unreachable_target_reports_failure() {
        let robot = embedded("xarm7").unwrap();
        let r = solve_position_ik(
            &robot,
            &xarm7_ready_pose(),
            &Vec3::new(3.0, 0.0, 0.2),
            &IkOptions::default(),
        );
        assert!(!r.converged);
        assert!(r.residual_m > 1.0 && r.residual_m.is_finite());
    }

    #[test]
    fn pose_ik_reaches_a_tool_pointing_down() {
        let robot = embedded("xarm7").unwrap();
        let task = ControlTask {
            kind: TaskKind::Pose,
            ..ControlTask::default()
        };
        let down = crate::math::rot_from_rpy(std::f64::consts::PI, 0.0, 0.0);
        let target = DesiredState {
            rotation: down,
            ..DesiredState::translation(Vec3::new(0.5, 0.1, 0.25), Vec3::zeros(), Vec3::zeros())
        };
        let r = solve_task_ik(
            &robot,
            &xarm7_ready_pose(),
            &task,
            &target,
            &IkOptions::default(),
        );
        assert!(r.converged, "{r:?}");
        let poses = robot.forward_kinematics(&r.q).unwrap();
        let pose = task.tool_pose(&robot, &poses);
        assert!((pose.translation.vector - target.position).norm() < 1e-9);
        assert!((pose.rotation * down.transpose()).angle() < 1e-8);
    }
}
