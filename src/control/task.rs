//! Task kinds as values: each knows its dimension m, its error at a
//! configuration and its m x n Jacobian rows, so the controller, the qp mode
//! and the IK stack whatever task they are given.
//!
//! | kind | m | rows |
//! |---|---|---|
//! | `position` | 3 | the tool point's position (the default; the study) |
//! | `pose` | 6 | position, then L times the orientation error log(R_d R^T) |
//! | `position_axis` | 5 | position, then the two components perpendicular to the tool z axis of L times the rotation vector carrying z onto the desired axis (free about z) |
//! | `orientation` | 3 | L times log(R_d R^T) |
//!
//! The rotation rows are scaled by the length L = `rotation_weight_m` [m]:
//! an angular error of 1 rad weighs as much as a position error of L metres
//! in the pseudo-inverse, the damping lambda [m] and the task error norm
//! (`|e|_L = sqrt(|e_p|^2 + L^2 |e_o|^2)` [m]). L = 0.1 m (about the size of a
//! tool) by default. The orientation error is the rotation vector
//! (axis times angle, world axes) of R_d R^T: R = exp([e_o]) R_d^T ... so that
//! R_dot = [omega] R drives it at e_o_dot = omega_d - omega near e_o = 0
//! (Siciliano et al. 2009, sec. 3.7.3).

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, Dyn, OMatrix, OVector, U1};
use serde::{Deserialize, Serialize};

use crate::math::{Jac3, Pose, Rot3, Vec3};
use crate::robot::{JointKind, Robot};
use crate::trajectory::DesiredState;

/// Which quantity of the tool frame the task controls.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum TaskKind {
    /// Tool point position (3 rows): the study's task.
    #[default]
    Position,
    /// Position and orientation (6 rows).
    Pose,
    /// Position and the tool z axis along a desired direction (5 rows).
    PositionAxis,
    /// Orientation only (3 rows).
    Orientation,
}

impl TaskKind {
    /// Task dimension m (rows of the task Jacobian).
    pub fn dim(&self) -> usize {
        match self {
            TaskKind::Position | TaskKind::Orientation => 3,
            TaskKind::PositionAxis => 5,
            TaskKind::Pose => 6,
        }
    }

    /// True when the task has position rows.
    pub fn has_position(&self) -> bool {
        !matches!(self, TaskKind::Orientation)
    }

    /// True when the task has orientation rows.
    pub fn has_orientation(&self) -> bool {
        !matches!(self, TaskKind::Position)
    }

    /// The spec name.
    pub fn name(&self) -> &'static str {
        match self {
            TaskKind::Position => "position",
            TaskKind::Pose => "pose",
            TaskKind::PositionAxis => "position_axis",
            TaskKind::Orientation => "orientation",
        }
    }
}

/// A task: its kind, the tool frame on the tip link, the weight of its
/// rotation rows and the orientation gains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlTask {
    /// Kind.
    pub kind: TaskKind,
    /// Tool (TCP) frame in the tip link's frame: `pose_tip_tcp`.
    pub pose_tip_tcp: Pose,
    /// L [m]: rotation rows are scaled by L (1 rad weighs as L metres).
    pub rotation_weight_m: f64,
    /// Orientation gain K_o per world axis [1/s].
    pub k_rotation: Vec3,
}

impl Default for ControlTask {
    fn default() -> Self {
        Self {
            kind: TaskKind::Position,
            pose_tip_tcp: Pose::identity(),
            rotation_weight_m: 0.1,
            k_rotation: Vec3::repeat(0.1),
        }
    }
}

/// The task's state at a configuration: the tool pose and the errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskState {
    /// Tool point position p [m].
    pub position: Vec3,
    /// Tool orientation R.
    pub rotation: Rot3,
    /// Position error p_d - p [m] (zero for `orientation`).
    pub position_error: Vec3,
    /// Orientation error log(R_d R^T) [rad], world axes (for
    /// `position_axis`: the rotation vector carrying the tool z axis onto
    /// the desired one); zero for `position`.
    pub orientation_error: Vec3,
}

impl TaskState {
    /// The weighted task error norm sqrt(|e_p|^2 + L^2 |e_o|^2) [m] of `task`.
    pub fn error_norm(&self, task: &ControlTask) -> f64 {
        let l = task.rotation_weight_m;
        (self.position_error.norm_squared() + l * l * self.orientation_error.norm_squared()).sqrt()
    }
}

/// Two unit vectors completing `z` (unit) to an orthonormal basis.
pub(crate) fn perpendicular_basis(z: &Vec3) -> (Vec3, Vec3) {
    let helper = if z.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let b1 = z.cross(&helper).normalize();
    let b2 = z.cross(&b1);
    (b1, b2)
}

/// The rotation vector [rad] carrying unit `from` onto unit `to`
/// (perpendicular to both; zero when they coincide, pi about a
/// perpendicular axis when opposite).
pub(crate) fn axis_error(from: &Vec3, to: &Vec3) -> Vec3 {
    let c = from.cross(to);
    let s = c.norm();
    let cos = from.dot(to).clamp(-1.0, 1.0);
    let angle = s.atan2(cos);
    if s > 1e-15 {
        c * (angle / s)
    } else if cos > 0.0 {
        Vec3::zeros()
    } else {
        perpendicular_basis(from).0 * std::f64::consts::PI
    }
}

impl ControlTask {
    /// Task dimension m.
    pub fn dim(&self) -> usize {
        self.kind.dim()
    }

    /// The tool frame in the world, from the chain's frames.
    pub fn tool_pose(&self, robot: &Robot, poses_w: &[Pose]) -> Pose {
        poses_w[robot.dof()] * robot.pose_n_tip * self.pose_tip_tcp
    }

    /// The tool pose and the errors against `target`.
    pub fn state(&self, robot: &Robot, poses_w: &[Pose], target: &DesiredState) -> TaskState {
        self.state_at(&self.tool_pose(robot, poses_w), target)
    }

    /// The errors against `target` at the tool pose `pose` (world frame).
    pub fn state_at(&self, pose: &Pose, target: &DesiredState) -> TaskState {
        let position = pose.translation.vector;
        let rotation = pose.rotation;
        let position_error = if self.kind.has_position() {
            target.position - position
        } else {
            Vec3::zeros()
        };
        let orientation_error = match self.kind {
            TaskKind::Position => Vec3::zeros(),
            TaskKind::Pose | TaskKind::Orientation => {
                crate::math::log_rot(&(target.rotation * rotation.transpose()))
            }
            TaskKind::PositionAxis => axis_error(
                &rotation.matrix().column(2).into_owned(),
                &target.rotation.matrix().column(2).into_owned(),
            ),
        };
        TaskState {
            position,
            rotation,
            position_error,
            orientation_error,
        }
    }

    /// Feed-forward plus feedback: the tool point's velocity v_p [m/s] and
    /// the angular velocity w [rad/s] the task asks for (unweighted).
    fn rates(&self, s: &TaskState, target: &DesiredState, k_position: &Vec3) -> (Vec3, Vec3) {
        let v_p = target.velocity + k_position.component_mul(&s.position_error);
        let w = target.angular_velocity + self.k_rotation.component_mul(&s.orientation_error);
        (v_p, w)
    }

    /// The task velocity v (m rows, weighted) = feed-forward + K e, for the
    /// state `s` at `target`, written to `v`.
    ///
    /// `D` is the row count: `Dyn`, or the fixed `U3` / `U5` / `U6` of the
    /// kind (the controller's allocation-free step). A vector of the wrong
    /// length is resized (a fixed `D` must match the kind's dimension).
    pub fn velocity_into<D: Dim>(
        &self,
        s: &TaskState,
        target: &DesiredState,
        k_position: &Vec3,
        v: &mut OVector<f64, D>,
    ) where
        DefaultAllocator: Allocator<D>,
    {
        let l = self.rotation_weight_m;
        let (v_p, w) = self.rates(s, target, k_position);
        if v.len() != self.dim() {
            *v = OVector::zeros_generic(D::from_usize(self.dim()), U1);
        }
        match self.kind {
            TaskKind::Position => v.fixed_rows_mut::<3>(0).copy_from(&v_p),
            TaskKind::Pose => {
                v.fixed_rows_mut::<3>(0).copy_from(&v_p);
                v.fixed_rows_mut::<3>(3).copy_from(&(w * l));
            }
            TaskKind::Orientation => v.fixed_rows_mut::<3>(0).copy_from(&(w * l)),
            TaskKind::PositionAxis => {
                let (b1, b2) = perpendicular_basis(&s.rotation.matrix().column(2).into_owned());
                v.fixed_rows_mut::<3>(0).copy_from(&v_p);
                v[3] = l * b1.dot(&w);
                v[4] = l * b2.dot(&w);
            }
        }
    }

    /// The m x n task Jacobian (weighted rows) at the chain's frames
    /// `poses_w`, written to `jac`; `lin` is scratch for the 3 x n position
    /// Jacobian of the tool point. `D` as in [`ControlTask::velocity_into`].
    pub fn jacobian_into<D: Dim>(
        &self,
        robot: &Robot,
        poses_w: &[Pose],
        lin: &mut Jac3,
        jac: &mut OMatrix<f64, D, Dyn>,
    ) where
        DefaultAllocator: Allocator<D, Dyn>,
    {
        let n = robot.dof();
        let m = self.dim();
        if jac.nrows() != m || jac.ncols() != n {
            *jac = OMatrix::zeros_generic(D::from_usize(m), Dyn(n));
        }
        let pose = self.tool_pose(robot, poses_w);
        let p = pose.translation.vector;
        robot.point_jacobian_into(poses_w, n, &p, lin);
        let l = self.rotation_weight_m;
        let (b1, b2) = if self.kind == TaskKind::PositionAxis {
            perpendicular_basis(&pose.rotation.matrix().column(2).into_owned())
        } else {
            (Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 0.0))
        };
        for j in 0..n {
            let omega = robot.angular_column(poses_w, j);
            let lin_j = lin.column(j).into_owned();
            let mut col = jac.column_mut(j);
            match self.kind {
                TaskKind::Position => col.fixed_rows_mut::<3>(0).copy_from(&lin_j),
                TaskKind::Pose => {
                    col.fixed_rows_mut::<3>(0).copy_from(&lin_j);
                    col.fixed_rows_mut::<3>(3).copy_from(&(omega * l));
                }
                TaskKind::Orientation => col.fixed_rows_mut::<3>(0).copy_from(&(omega * l)),
                TaskKind::PositionAxis => {
                    col.fixed_rows_mut::<3>(0).copy_from(&lin_j);
                    col[3] = l * b1.dot(&omega);
                    col[4] = l * b2.dot(&omega);
                }
            }
        }
    }
}

impl ControlTask {
    /// [`ControlTask::state`] and [`ControlTask::jacobian_into`] in one pass
    /// at the tool pose `pose_w_tcp` (the caller's `poses_w[n] * pose_n_tcp`,
    /// with the tool frame on the last link composed once): each joint's
    /// world axis is taken once for its position and angular rows, written
    /// straight into `jac` (no 3 x n scratch). `D` as in
    /// [`ControlTask::velocity_into`].
    pub fn state_and_jacobian_at<D: Dim>(
        &self,
        robot: &Robot,
        poses_w: &[Pose],
        pose_w_tcp: &Pose,
        target: &DesiredState,
        jac: &mut OMatrix<f64, D, Dyn>,
    ) -> TaskState
    where
        DefaultAllocator: Allocator<D, Dyn>,
    {
        let state = self.state_at(pose_w_tcp, target);
        let n = robot.dof();
        let m = self.dim();
        if jac.nrows() != m || jac.ncols() != n {
            *jac = OMatrix::zeros_generic(D::from_usize(m), Dyn(n));
        }
        self.columns_into(robot, poses_w, pose_w_tcp, jac.as_mut_slice());
        state
    }

    /// The task Jacobian's columns (m rows each, column-major) at the tool
    /// pose `pose_w_tcp` into `data` (m n values); not generic, so that the
    /// fixed-size 3-vector algebra needs no allocator bounds.
    fn columns_into(&self, robot: &Robot, poses_w: &[Pose], pose_w_tcp: &Pose, data: &mut [f64]) {
        let m = self.dim();
        let p = pose_w_tcp.translation.vector;
        let l = self.rotation_weight_m;
        let (b1, b2) = if self.kind == TaskKind::PositionAxis {
            perpendicular_basis(&pose_w_tcp.rotation.matrix().column(2).into_owned())
        } else {
            (Vec3::zeros(), Vec3::zeros())
        };
        let frames = robot.joints.iter().zip(&poses_w[1..]);
        for (col, (joint, pose)) in data.chunks_exact_mut(m).zip(frames) {
            // The joint's axis in the world (the frame after the joint).
            let axis_w = if joint.axis_is_z {
                pose.rotation.matrix().column(2).into_owned()
            } else {
                pose.rotation * joint.axis.into_inner()
            };
            let (lin, omega) = match joint.kind {
                JointKind::Revolute => (axis_w.cross(&(p - pose.translation.vector)), axis_w),
                JointKind::Prismatic => (axis_w, Vec3::zeros()),
            };
            match self.kind {
                TaskKind::Position => col.copy_from_slice(lin.as_slice()),
                TaskKind::Pose => {
                    col[..3].copy_from_slice(lin.as_slice());
                    col[3..].copy_from_slice((omega * l).as_slice());
                }
                TaskKind::Orientation => col.copy_from_slice((omega * l).as_slice()),
                TaskKind::PositionAxis => {
                    col[..3].copy_from_slice(lin.as_slice());
                    col[3] = l * b1.dot(&omega);
                    col[4] = l * b2.dot(&omega);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rot_from_rpy;
    use crate::robot::{embedded, xarm7_ready_pose};

    fn tool() -> ControlTask {
        ControlTask {
            kind: TaskKind::Pose,
            pose_tip_tcp: Pose::from_parts(
                Vec3::new(0.01, -0.02, 0.12).into(),
                rot_from_rpy(0.3, -0.2, 0.5),
            ),
            rotation_weight_m: 1.0,
            k_rotation: Vec3::repeat(1.0),
        }
    }

    /// The pose Jacobian's rows are the derivatives of the tool pose:
    /// position rows against central differences of the tool point, angular
    /// rows against log(R(q + h e_j) R(q - h e_j)^T) / 2h.
    #[test]
    fn pose_jacobian_rows_match_central_differences() {
        for name in ["xarm7", "panda"] {
            let robot = embedded(name).unwrap();
            let task = tool();
            let mut rng = crate::math::Lcg::new(3);
            let mut worst: f64 = 0.0;
            for _ in 0..20 {
                let q: Vec<f64> = if name == "xarm7" {
                    xarm7_ready_pose()
                        .iter()
                        .map(|v| v + rng.uniform(-0.5, 0.5))
                        .collect()
                } else {
                    (0..robot.dof()).map(|_| rng.uniform(-1.0, 1.0)).collect()
                };
                let poses = robot.forward_kinematics(&q).unwrap();
                let mut lin = Jac3::zeros(0);
                let mut jac = nalgebra::DMatrix::zeros(0, 0);
                task.jacobian_into(&robot, &poses, &mut lin, &mut jac);
                let h = 1e-6;
                for j in 0..robot.dof() {
                    let at = |d: f64| {
                        let mut qq = q.clone();
                        qq[j] += d;
                        task.tool_pose(&robot, &robot.forward_kinematics(&qq).unwrap())
                    };
                    let (a, b) = (at(h), at(-h));
                    let dp = (a.translation.vector - b.translation.vector) / (2.0 * h);
                    let dw =
                        crate::math::log_rot(&(a.rotation * b.rotation.transpose())) / (2.0 * h);
                    for r in 0..3 {
                        worst = worst.max((jac[(r, j)] - dp[r]).abs());
                        worst = worst.max((jac[(r + 3, j)] - dw[r]).abs());
                    }
                }
            }
            assert!(worst < 1e-7, "{name}: {worst}");
        }
    }

    /// The position_axis rows: the error's rate along b_i equals the
    /// angular rows times q_dot (central differences of the axis error).
    #[test]
    fn position_axis_rows_drive_the_axis_error() {
        let robot = embedded("xarm7").unwrap();
        let task = ControlTask {
            kind: TaskKind::PositionAxis,
            ..tool()
        };
        let q: Vec<f64> = xarm7_ready_pose().to_vec();
        let target = DesiredState {
            rotation: rot_from_rpy(std::f64::consts::PI, 0.1, 0.0),
            ..DesiredState::translation(Vec3::zeros(), Vec3::zeros(), Vec3::zeros())
        };
        let poses = robot.forward_kinematics(&q).unwrap();
        let mut lin = Jac3::zeros(0);
        let mut jac = nalgebra::DMatrix::zeros(0, 0);
        task.jacobian_into(&robot, &poses, &mut lin, &mut jac);
        let s0 = task.state(&robot, &poses, &target);
        let z = s0.rotation.matrix().column(2).into_owned();
        let (b1, b2) = perpendicular_basis(&z);
        let h = 1e-6;
        for j in 0..7 {
            let at = |d: f64| {
                let mut qq = q.clone();
                qq[j] += d;
                task.state(&robot, &robot.forward_kinematics(&qq).unwrap(), &target)
                    .orientation_error
            };
            // e = angle-axis from z to a: de/dt = -omega_perp near small
            // errors only; check instead that z moves as omega x z.
            let zp = |d: f64| {
                let mut qq = q.clone();
                qq[j] += d;
                task.tool_pose(&robot, &robot.forward_kinematics(&qq).unwrap())
                    .rotation
                    .matrix()
                    .column(2)
                    .into_owned()
            };
            let dz = (zp(h) - zp(-h)) / (2.0 * h);
            let omega_perp = b1 * jac[(3, j)] + b2 * jac[(4, j)];
            assert!((omega_perp.cross(&z) - dz).norm() < 1e-7, "joint {j}");
            assert!(at(0.0).dot(&z).abs() < 1e-12);
        }
    }

    /// The one-pass state and Jacobian (the controller's) equal
    /// [`ControlTask::state`] and [`ControlTask::jacobian_into`], which the
    /// tests above check against central differences, for every kind, on
    /// the xArm 7 and the Panda, fixed-size and dynamic.
    #[test]
    fn one_pass_state_and_jacobian_match_the_separate_ones() {
        for name in ["xarm7", "panda"] {
            let robot = embedded(name).unwrap();
            let mut rng = crate::math::Lcg::new(5);
            let pose_n_tcp = robot.pose_n_tip * tool().pose_tip_tcp;
            for kind in [
                TaskKind::Position,
                TaskKind::Pose,
                TaskKind::PositionAxis,
                TaskKind::Orientation,
            ] {
                let task = ControlTask { kind, ..tool() };
                let q: Vec<f64> = (0..robot.dof()).map(|_| rng.uniform(-1.0, 1.0)).collect();
                let poses = robot.forward_kinematics(&q).unwrap();
                let target = DesiredState {
                    rotation: rot_from_rpy(3.0, 0.2, -0.4),
                    ..DesiredState::translation(
                        Vec3::new(0.4, 0.1, 0.3),
                        Vec3::zeros(),
                        Vec3::zeros(),
                    )
                };
                let mut lin = Jac3::zeros(0);
                let mut jac = nalgebra::DMatrix::zeros(0, 0);
                task.jacobian_into(&robot, &poses, &mut lin, &mut jac);
                let state = task.state(&robot, &poses, &target);
                let pose = poses[robot.dof()] * pose_n_tcp;
                let mut one = nalgebra::DMatrix::zeros(0, 0);
                let s1 = task.state_and_jacobian_at(&robot, &poses, &pose, &target, &mut one);
                assert_eq!(one.shape(), (kind.dim(), robot.dof()));
                assert!((&one - &jac).amax() < 1e-14, "{name} {kind:?}");
                let mut fixed = OMatrix::<f64, nalgebra::U6, Dyn>::zeros(robot.dof());
                if kind == TaskKind::Pose {
                    task.state_and_jacobian_at(&robot, &poses, &pose, &target, &mut fixed);
                    assert_eq!(fixed.as_slice(), one.as_slice());
                }
                assert!((s1.position - state.position).norm() < 1e-14);
                assert!((s1.orientation_error - state.orientation_error).norm() < 1e-13);
                assert!((s1.rotation.matrix() - state.rotation.matrix()).amax() < 1e-14);
            }
        }
    }

    #[test]
    fn axis_error_is_axis_times_angle() {
        let e = axis_error(&Vec3::z(), &Vec3::x());
        assert!((e - Vec3::y() * std::f64::consts::FRAC_PI_2).norm() < 1e-15);
        assert_eq!(axis_error(&Vec3::z(), &Vec3::z()), Vec3::zeros());
        let opposite = axis_error(&Vec3::z(), &-Vec3::z());
        assert!((opposite.norm() - std::f64::consts::PI).abs() < 1e-15);
        assert!(opposite.dot(&Vec3::z()).abs() < 1e-15);
    }
}
