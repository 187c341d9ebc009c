//! Damped-least-squares position IK (Wampler 1986; Nakamura & Hanafusa 1986).

use serde::{Deserialize, Serialize};

use crate::math::{Jac3, Mat3, Pose, Vec3};
use crate::robot::Robot;

/// Options of the position IK.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct IkOptions {
    /// Damping lambda [m] of the least-squares step.
    pub damping: f64,
    /// Iteration cap.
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
}
