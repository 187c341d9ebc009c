//! Goals given in the workspace: a position (or a full pose) of a link,
//! turned into a collision-free goal configuration by damped-least-squares
//! IK (Wampler 1986) from several seeds, keeping the first solution whose
//! clearance exceeds the floor.

use crate::math::{Lcg, Mat3, Pose, Rot3, Vec3};
use crate::robot::Robot;

use super::validator::MotionValidator;

/// A workspace goal for one link.
#[derive(Clone, Debug, PartialEq)]
pub struct WorkspaceGoal {
    /// Frame the link moves with (0..=n).
    pub frame: usize,
    /// Pose of the link in that frame.
    pub pose_frame_link: Pose,
    /// Target position of the link origin (world) [m].
    pub position_w: Vec3,
    /// Target orientation of the link (world), if constrained.
    pub rotation_w: Option<Rot3>,
    /// Position tolerance [m].
    pub position_tolerance_m: f64,
    /// Orientation tolerance [rad] (angle of the residual rotation).
    pub orientation_tolerance_rad: f64,
}

/// Why no goal configuration was found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GoalError {
    /// No seed converged to the target.
    #[error("the goal is unreachable: residual {position_m:.3e} m, {angle_rad:.3e} rad after {seeds} seeds")]
    Unreachable {
        /// Best position residual [m].
        position_m: f64,
        /// Orientation residual at that solution [rad].
        angle_rad: f64,
        /// Seeds tried.
        seeds: usize,
    },
    /// Every converged solution was in collision.
    #[error(
        "every IK solution of the goal is in collision ({solutions} solutions from {seeds} seeds)"
    )]
    InCollision {
        /// Converged solutions.
        solutions: usize,
        /// Seeds tried.
        seeds: usize,
    },
}

/// Options of the goal IK.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GoalIkOptions {
    /// Seeds tried (the first is the caller's, the others random) .
    pub seeds: usize,
    /// Iterations per seed.
    pub max_iters: usize,
    /// Damping lambda of the least-squares step.
    pub damping: f64,
    /// Random seed of the extra seeds.
    pub seed: u64,
}

impl Default for GoalIkOptions {
    fn default() -> Self {
        Self {
            seeds: 64,
            max_iters: 200,
            damping: 1e-3,
            seed: 1,
        }
    }
}

/// Residuals [m], [rad] of `q` for the goal (0 rad without an orientation).
pub fn goal_residual(robot: &Robot, goal: &WorkspaceGoal, q: &[f64]) -> (f64, f64) {
    let poses = robot.forward_kinematics(q).unwrap_or_default();
    let Some(frame) = poses.get(goal.frame) else {
        return (f64::INFINITY, f64::INFINITY);
    };
    let pose = frame * goal.pose_frame_link;
    let pos = (goal.position_w - pose.translation.vector).norm();
    let ang = goal
        .rotation_w
        .map_or(0.0, |r| (r * pose.rotation.inverse()).angle());
    (pos, ang)
}

/// One DLS IK descent from `q`; returns the residuals at the end.
fn descend(
    robot: &Robot,
    goal: &WorkspaceGoal,
    q: &mut [f64],
    options: &GoalIkOptions,
) -> (f64, f64) {
    let n = robot.dof();
    let mut poses = Vec::with_capacity(n + 1);
    let lambda2 = options.damping * options.damping;
    for _ in 0..options.max_iters {
        robot.forward_kinematics_into(q, &mut poses);
        let pose = poses[goal.frame] * goal.pose_frame_link;
        let p = pose.translation.vector;
        let e_p = goal.position_w - p;
        let e_r = goal
            .rotation_w
            .map(|r| (r * pose.rotation.inverse()).scaled_axis())
            .unwrap_or_else(Vec3::zeros);
        if e_p.norm() <= goal.position_tolerance_m && e_r.norm() <= goal.orientation_tolerance_rad {
            break;
        }
        let jac = robot.point_jacobian6(&poses, goal.frame, &p);
        // Clamp the step so the linearisation holds.
        let scale = |v: Vec3, max: f64| {
            if v.norm() > max {
                v * (max / v.norm())
            } else {
                v
            }
        };
        let (e_p, e_r) = (scale(e_p, 0.1), scale(e_r, 0.3));
        let dq = if goal.rotation_w.is_some() {
            let e = nalgebra::Vector6::new(e_p.x, e_p.y, e_p.z, e_r.x, e_r.y, e_r.z);
            let m = &jac * jac.transpose() + nalgebra::Matrix6::identity() * lambda2;
            let Some(w) = m.cholesky().map(|c| c.solve(&e)) else {
                break;
            };
            jac.transpose() * w
        } else {
            let jp = jac.fixed_rows::<3>(0).into_owned();
            let m: Mat3 = &jp * jp.transpose() + Mat3::identity() * lambda2;
            let Some(w) = m.cholesky().map(|c| c.solve(&e_p)) else {
                break;
            };
            jp.transpose() * w
        };
        for (i, joint) in robot.joints.iter().enumerate() {
            q[i] = (q[i] + dq[i]).clamp(joint.lower, joint.upper);
        }
    }
    goal_residual(robot, goal, q)
}

/// A collision-free configuration reaching `goal`, from `seed` first, then
/// from random seeds within the joint limits.
pub fn solve_goal(
    validator: &mut MotionValidator<'_>,
    goal: &WorkspaceGoal,
    seed: &[f64],
    options: &GoalIkOptions,
) -> Result<Vec<f64>, GoalError> {
    let robot = validator.robot().clone();
    let mut rng = Lcg::new(options.seed);
    let mut best = (f64::INFINITY, f64::INFINITY);
    let mut solutions = 0;
    for k in 0..options.seeds.max(1) {
        let mut q: Vec<f64> = if k == 0 {
            seed.to_vec()
        } else {
            robot
                .joints
                .iter()
                .map(|j| rng.uniform(j.lower.max(-3.2), j.upper.min(3.2)))
                .collect()
        };
        let (pos, ang) = descend(&robot, goal, &mut q, options);
        if pos <= goal.position_tolerance_m && ang <= goal.orientation_tolerance_rad {
            solutions += 1;
            if validator.is_state_valid(&q) {
                return Ok(q);
            }
        } else if pos < best.0 {
            best = (pos, ang);
        }
    }
    if solutions > 0 {
        Err(GoalError::InCollision {
            solutions,
            seeds: options.seeds.max(1),
        })
    } else {
        Err(GoalError::Unreachable {
            position_m: best.0,
            angle_rad: best.1,
            seeds: options.seeds.max(1),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::World;
    use crate::plan::ValidatorOptions;
    use crate::robot::builtin;

    fn goal_of(robot: &Robot, q: &[f64], orientation: bool) -> WorkspaceGoal {
        let poses = robot.forward_kinematics(q).unwrap();
        let pose = poses[robot.dof()] * robot.pose_n_tip;
        WorkspaceGoal {
            frame: robot.dof(),
            pose_frame_link: robot.pose_n_tip,
            position_w: pose.translation.vector,
            rotation_w: orientation.then_some(pose.rotation),
            position_tolerance_m: 1e-6,
            orientation_tolerance_rad: 1e-6,
        }
    }

    #[test]
    fn pose_and_position_goals_are_reached_collision_free() {
        let robot = builtin("panda").unwrap();
        let world = World::new(&[]).unwrap();
        let mut v = MotionValidator::new(&robot, &world, ValidatorOptions::default());
        let target = [0.3, -0.5, 0.2, -2.0, 0.1, 1.8, 0.5];
        let ready = robot.named_state("ready").unwrap().to_vec();
        for orientation in [false, true] {
            let goal = goal_of(&robot, &target, orientation);
            let q = solve_goal(&mut v, &goal, &ready, &GoalIkOptions::default()).unwrap();
            let (pos, ang) = goal_residual(&robot, &goal, &q);
            assert!(pos <= 1e-6 && ang <= 1e-6, "{pos} {ang}");
            assert!(v.is_state_valid(&q));
        }
    }

    #[test]
    fn an_unreachable_goal_says_so() {
        let robot = builtin("panda").unwrap();
        let world = World::new(&[]).unwrap();
        let mut v = MotionValidator::new(&robot, &world, ValidatorOptions::default());
        let mut goal = goal_of(&robot, &[0.0; 7], false);
        goal.position_w = Vec3::new(3.0, 0.0, 0.5);
        let options = GoalIkOptions {
            seeds: 4,
            ..GoalIkOptions::default()
        };
        let err = solve_goal(&mut v, &goal, &[0.0; 7], &options).unwrap_err();
        match err {
            GoalError::Unreachable { position_m, .. } => assert!(position_m > 1.5),
            other => panic!("{other:?}"),
        }
    }
}
