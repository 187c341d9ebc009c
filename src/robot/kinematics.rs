//! Forward kinematics of every frame and the analytic position Jacobian of
//! any point fixed on any link (revolute and prismatic joints), and the
//! 6 x n Jacobian (linear and angular rows) of a point.

use crate::math::{Jac3, Pose, Rot3, Vec3};

use super::{JointKind, Robot};

/// A 6 x n Jacobian: rows vx, vy, vz, wx, wy, wz in world axes.
pub type Jac6 = nalgebra::Matrix6xX<f64>;

/// Errors of kinematic queries.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum KinematicsError {
    /// q has the wrong number of joints.
    #[error("q has {got} values, the robot has {expected} joints")]
    WrongLength {
        /// Values given.
        got: usize,
        /// Joints of the robot.
        expected: usize,
    },
}

/// Rotation about a unit axis by `angle` [rad], with a fast path for +z.
#[inline]
fn joint_rotation(axis_is_z: bool, axis: &nalgebra::Unit<Vec3>, angle: f64) -> Rot3 {
    if axis_is_z {
        let (s, c) = angle.sin_cos();
        Rot3::from_matrix_unchecked(nalgebra::Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0))
    } else {
        Rot3::from_axis_angle(axis, angle)
    }
}

impl Robot {
    /// World poses of frames 0..=n (`poses_w[i]` = pose of frame i in the
    /// world, frame 0 = base) for joint angles `q` [rad], written into
    /// `poses_w` (resized to n + 1; no allocation once it has that length).
    ///
    /// `q` must have [`Robot::dof`] values; extra values are ignored and
    /// missing ones panic, so check with [`Robot::check_q`] at the edge.
    pub fn forward_kinematics_into(&self, q: &[f64], poses_w: &mut Vec<Pose>) {
        poses_w.resize(self.dof() + 1, Pose::identity());
        poses_w[0] = Pose::identity();
        for (i, joint) in self.joints.iter().enumerate() {
            if joint.axis_is_z {
                // (R_w_prev R_prev_joint) Rz(q): the last product only mixes
                // two columns (12 multiplications instead of 27).
                let (s, c) = q[i].sin_cos();
                let pose_w_prev = &poses_w[i];
                let a = pose_w_prev.rotation.matrix() * joint.pose_prev_joint.rotation.matrix();
                let (a0, a1) = (a.column(0), a.column(1));
                let r = nalgebra::Matrix3::from_columns(&[
                    a0 * c + a1 * s,
                    a1 * c - a0 * s,
                    a.column(2).into_owned(),
                ]);
                let t =
                    pose_w_prev * nalgebra::Point3::from(joint.pose_prev_joint.translation.vector);
                poses_w[i + 1] = Pose::from_parts(t.into(), Rot3::from_matrix_unchecked(r));
                continue;
            }
            let pose_prev_i = match joint.kind {
                JointKind::Revolute => Pose::from_parts(
                    joint.pose_prev_joint.translation,
                    joint.pose_prev_joint.rotation * joint_rotation(false, &joint.axis, q[i]),
                ),
                JointKind::Prismatic => Pose::from_parts(
                    (joint.pose_prev_joint.translation.vector
                        + joint.pose_prev_joint.rotation * (joint.axis.into_inner() * q[i]))
                        .into(),
                    joint.pose_prev_joint.rotation,
                ),
            };
            poses_w[i + 1] = poses_w[i] * pose_prev_i;
        }
    }

    /// World poses of frames 0..=n for `q` [rad].
    pub fn forward_kinematics(&self, q: &[f64]) -> Result<Vec<Pose>, KinematicsError> {
        self.check_q(q)?;
        let mut poses_w = Vec::with_capacity(self.dof() + 1);
        self.forward_kinematics_into(q, &mut poses_w);
        Ok(poses_w)
    }

    /// Check that `q` has one value per joint.
    pub fn check_q(&self, q: &[f64]) -> Result<(), KinematicsError> {
        if q.len() == self.dof() {
            Ok(())
        } else {
            Err(KinematicsError::WrongLength {
                got: q.len(),
                expected: self.dof(),
            })
        }
    }

    /// End-effector point (origin of the tip link) in the world [m].
    pub fn ee_position(&self, poses_w: &[Pose]) -> Vec3 {
        let pose_w_n = &poses_w[self.dof()];
        pose_w_n.rotation * self.pose_n_tip.translation.vector + pose_w_n.translation.vector
    }

    /// Position Jacobian (3xn, world axes) of the point `p_w` [m] taken as
    /// fixed on frame `frame`: column j is axis_w_j x (p_w - o_w_j) for the
    /// revolute joints that move that frame (j <= frame), axis_w_j for the
    /// prismatic ones, zero for the others.
    /// Written into `jac` (no allocation when it is 3xn already).
    pub fn point_jacobian_into(&self, poses_w: &[Pose], frame: usize, p_w: &Vec3, jac: &mut Jac3) {
        let n = self.dof();
        if jac.ncols() != n {
            *jac = Jac3::zeros(n);
        }
        for j in 0..n {
            let col = if j < frame {
                let pose = &poses_w[j + 1];
                let joint = &self.joints[j];
                let axis_w = if joint.axis_is_z {
                    pose.rotation.matrix().column(2).into_owned()
                } else {
                    pose.rotation * joint.axis.into_inner()
                };
                match joint.kind {
                    JointKind::Revolute => axis_w.cross(&(p_w - pose.translation.vector)),
                    JointKind::Prismatic => axis_w,
                }
            } else {
                Vec3::zeros()
            };
            jac.set_column(j, &col);
        }
    }

    /// 6 x n Jacobian of the point `p_w` [m] fixed on frame `frame`: the
    /// position rows of [`Robot::point_jacobian_into`] over the angular
    /// rows (axis_w_j for revolute joints moving the frame, 0 otherwise).
    pub fn point_jacobian6(&self, poses_w: &[Pose], frame: usize, p_w: &Vec3) -> Jac6 {
        let n = self.dof();
        let mut lin = Jac3::zeros(n);
        self.point_jacobian_into(poses_w, frame, p_w, &mut lin);
        let mut jac = Jac6::zeros(n);
        for j in 0..n {
            jac.fixed_view_mut::<3, 1>(0, j).copy_from(&lin.column(j));
            if j < frame && self.joints[j].kind == JointKind::Revolute {
                let axis_w = poses_w[j + 1].rotation * self.joints[j].axis.into_inner();
                jac.fixed_view_mut::<3, 1>(3, j).copy_from(&axis_w);
            }
        }
        jac
    }

    /// Angular column j [rad/s per rad] of any frame the chain carries
    /// (world axes): the joint axis for a revolute joint, zero for a
    /// prismatic one.
    pub fn angular_column(&self, poses_w: &[Pose], j: usize) -> Vec3 {
        match self.joints[j].kind {
            JointKind::Revolute => poses_w[j + 1].rotation * self.joints[j].axis.into_inner(),
            JointKind::Prismatic => Vec3::zeros(),
        }
    }

    /// 6 x n Jacobian of the end-effector point (the tip link's origin).
    pub fn ee_jacobian6(&self, poses_w: &[Pose]) -> Jac6 {
        let p = self.ee_position(poses_w);
        self.point_jacobian6(poses_w, self.dof(), &p)
    }

    /// World pose of every carried link (in `Robot::links` order).
    pub fn link_poses(&self, poses_w: &[Pose]) -> Vec<Pose> {
        self.links
            .iter()
            .map(|l| poses_w[l.frame] * l.pose_frame_link)
            .collect()
    }

    /// Position Jacobian of the end-effector point (3xn).
    pub fn ee_jacobian_into(&self, poses_w: &[Pose], jac: &mut Jac3) {
        let p = self.ee_position(poses_w);
        self.point_jacobian_into(poses_w, self.dof(), &p, jac);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{embedded, xarm7_ready_pose, XARM7_URDF};
    use approx::assert_relative_eq;
    use serde_json::Value;

    use crate::test_support::{json_f64s as qvec, json_vec3 as vec3};

    fn reference() -> Value {
        crate::test_support::read_json(&crate::test_support::reference_path(
            "xarm7_fk_pinocchio.json",
        ))
    }

    /// Modified DH transform: Rx(alpha) Tx(a) Rz(q) Tz(d) (SEED.md table).
    fn mdh_chain(q: &[f64]) -> Vec<Pose> {
        use std::f64::consts::FRAC_PI_2 as H;
        let table = [
            (0.267, 0.0, 0.0),
            (0.0, -H, 0.0),
            (0.293, H, 0.0),
            (0.0, H, 0.0525),
            (0.3425, H, 0.0775),
            (0.0, H, 0.0),
            (0.097, -H, 0.076),
        ];
        let mut out = vec![Pose::identity()];
        for (i, (d, alpha, a)) in table.iter().enumerate() {
            let rx = Pose::from_parts(
                Vec3::zeros().into(),
                Rot3::from_axis_angle(&Vec3::x_axis(), *alpha),
            );
            let tx = Pose::translation(*a, 0.0, 0.0);
            let rz = Pose::from_parts(
                Vec3::zeros().into(),
                Rot3::from_axis_angle(&Vec3::z_axis(), q[i]),
            );
            let tz = Pose::translation(0.0, 0.0, *d);
            let prev = *out.last().unwrap();
            out.push(prev * rx * tx * rz * tz);
        }
        out
    }

    #[test]
    fn xarm7_chain_matches_modified_dh() {
        let robot = embedded("xarm7").unwrap();
        let mut rng = crate::test_support::Lcg::new(7);
        let mut qs = vec![vec![0.0; 7], xarm7_ready_pose().to_vec()];
        for _ in 0..20 {
            qs.push((0..7).map(|_| rng.uniform(-3.0, 3.0)).collect());
        }
        for q in qs {
            let frames = robot.forward_kinematics(&q).unwrap();
            let mdh = mdh_chain(&q);
            for i in 1..=7 {
                assert_relative_eq!(
                    frames[i].translation.vector,
                    mdh[i].translation.vector,
                    epsilon = 1e-12
                );
                assert_relative_eq!(
                    frames[i].rotation.matrix(),
                    mdh[i].rotation.matrix(),
                    epsilon = 1e-12
                );
            }
            assert_relative_eq!(
                robot.ee_position(&frames),
                mdh[7].translation.vector,
                epsilon = 1e-12
            );
        }
    }

    #[test]
    fn xarm7_matches_pinocchio_frames_and_jacobian() {
        let data = reference();
        let robot = embedded("xarm7").unwrap();
        let mut jac = Jac3::zeros(7);
        let mut worst = (0.0_f64, 0.0_f64, 0.0_f64);
        for s in data["samples"].as_array().unwrap() {
            let q = qvec(&s["q"]);
            let frames = robot.forward_kinematics(&q).unwrap();
            for i in 0..7 {
                let p = vec3(&s["joint_positions"][i]);
                worst.0 = worst.0.max((frames[i + 1].translation.vector - p).amax());
                let r = &s["joint_rotations"][i];
                for row in 0..3 {
                    for col in 0..3 {
                        let want = r[row][col].as_f64().unwrap();
                        worst.1 = worst
                            .1
                            .max((frames[i + 1].rotation[(row, col)] - want).abs());
                    }
                }
            }
            robot.ee_jacobian_into(&frames, &mut jac);
            for row in 0..3 {
                for col in 0..7 {
                    let want = s["flange_jacobian_position"][row][col].as_f64().unwrap();
                    worst.2 = worst.2.max((jac[(row, col)] - want).abs());
                }
            }
            assert_relative_eq!(
                robot.ee_position(&frames),
                vec3(&s["flange_position"]),
                epsilon = 1e-12
            );
        }
        println!(
            "max abs diff vs Pinocchio: position {:.1e} m, rotation {:.1e}, jacobian {:.1e}",
            worst.0, worst.1, worst.2
        );
        assert!(
            worst.0 < 1e-12 && worst.1 < 1e-12 && worst.2 < 1e-12,
            "{worst:?}"
        );
    }

    #[test]
    fn official_urdf_with_1_5708_matches_its_own_fixture() {
        let official = XARM7_URDF.replace("1.5707963267948966", "1.5708");
        let robot = Robot::from_urdf(&official, "link_base", "link7").unwrap();
        let data = reference();
        let mut worst = 0.0_f64;
        for s in data["samples"].as_array().unwrap() {
            let q = qvec(&s["q"]);
            let frames = robot.forward_kinematics(&q).unwrap();
            let want = vec3(&s["flange_position_urdf_1_5708"]);
            worst = worst.max((robot.ee_position(&frames) - want).amax());
        }
        assert!(worst < 1e-12, "official-URDF flange off by {worst:e} m");
    }

    #[test]
    fn point_jacobian_matches_central_differences() {
        let robot = embedded("xarm7").unwrap();
        let mut rng = crate::test_support::Lcg::new(11);
        let h = 1e-6;
        let mut jac = Jac3::zeros(7);
        for _ in 0..50 {
            let q: Vec<f64> = (0..7).map(|_| rng.uniform(-2.0, 2.0)).collect();
            let frame = 1 + (rng.next_u64() % 7) as usize;
            let p_frame = Vec3::new(
                rng.uniform(-0.2, 0.2),
                rng.uniform(-0.2, 0.2),
                rng.uniform(-0.2, 0.2),
            );
            let frames = robot.forward_kinematics(&q).unwrap();
            let p_w = frames[frame] * nalgebra::Point3::from(p_frame);
            robot.point_jacobian_into(&frames, frame, &p_w.coords, &mut jac);
            for j in 0..7 {
                let mut qp = q.clone();
                let mut qm = q.clone();
                qp[j] += h;
                qm[j] -= h;
                let fp =
                    robot.forward_kinematics(&qp).unwrap()[frame] * nalgebra::Point3::from(p_frame);
                let fm =
                    robot.forward_kinematics(&qm).unwrap()[frame] * nalgebra::Point3::from(p_frame);
                let fd = (fp - fm) / (2.0 * h);
                assert_relative_eq!(jac.column(j).into_owned(), fd, epsilon = 1e-7);
            }
        }
    }

    #[test]
    fn wrong_length_q_is_an_error() {
        let robot = embedded("xarm7").unwrap();
        assert_eq!(
            robot.forward_kinematics(&[0.0; 6]).unwrap_err(),
            KinematicsError::WrongLength {
                got: 6,
                expected: 7
            }
        );
    }

    #[test]
    fn generic_chain_with_fixed_joints_and_tilted_axes() {
        // Two revolute joints about x and a tilted axis, a fixed tool joint.
        let urdf = r#"<robot name="toy">
          <link name="base"/><link name="a"/><link name="b"/><link name="tool"/>
          <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
            <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" velocity="2"/></joint>
          <joint name="j2" type="continuous"><parent link="a"/><child link="b"/>
            <origin xyz="0 0.3 0" rpy="0.1 0.2 0.3"/><axis xyz="0 1 1"/></joint>
          <joint name="fix" type="fixed"><parent link="b"/><child link="tool"/>
            <origin xyz="0.1 0 0" rpy="0 0 0"/></joint>
        </robot>"#;
        let robot = Robot::from_urdf(urdf, "base", "tool").unwrap();
        assert_eq!(robot.dof(), 2);
        assert_eq!(robot.joints[1].lower, f64::NEG_INFINITY);
        let q = [0.4, -0.7];
        let frames = robot.forward_kinematics(&q).unwrap();
        let mut jac = Jac3::zeros(2);
        robot.ee_jacobian_into(&frames, &mut jac);
        let h = 1e-6;
        for j in 0..2 {
            let mut qp = q;
            let mut qm = q;
            qp[j] += h;
            qm[j] -= h;
            let fd = (robot.ee_position(&robot.forward_kinematics(&qp).unwrap())
                - robot.ee_position(&robot.forward_kinematics(&qm).unwrap()))
                / (2.0 * h);
            assert_relative_eq!(jac.column(j).into_owned(), fd, epsilon = 1e-8);
        }
        // Default capsules: base->j1 origin, a->j2 origin, b->tool.
        assert_eq!(robot.capsules.len(), 3);
        assert!(matches!(
            Robot::from_urdf(urdf, "tool", "base"),
            Err(crate::robot::RobotError::NoChain { .. })
        ));
    }

    #[test]
    fn embedded_capsules_follow_the_default_rule() {
        let robot = embedded("xarm7").unwrap();
        let rule = robot.default_capsules(0.063);
        assert_eq!(robot.capsules, rule);
    }
}

#[cfg(test)]
mod prismatic_tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Revolute, prismatic (tilted axis), revolute; a flange through a fixed
    /// joint, a camera hanging off link a, a gripper finger on an off-chain
    /// prismatic joint (held at 0 clamped into its limits).
    const URDF: &str = r#"<robot name="rpr">
      <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="flange"/>
      <link name="camera"/><link name="finger"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 0.3"/>
        <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
      <joint name="j2" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="0.1 0 0" rpy="0.2 0.1 0"/>
        <axis xyz="1 0 1"/><limit lower="-0.2" upper="0.5" velocity="0.3" effort="1"/></joint>
      <joint name="j3" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0 0.2 0"/>
        <axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
      <joint name="fl" type="fixed"><parent link="c"/><child link="flange"/><origin xyz="0.15 0 0"/></joint>
      <joint name="cam" type="fixed"><parent link="a"/><child link="camera"/><origin xyz="0 0.05 0.1"/></joint>
      <joint name="fing" type="prismatic"><parent link="flange"/><child link="finger"/><origin xyz="0.02 0 0"/>
        <axis xyz="0 1 0"/><limit lower="0.01" upper="0.04" velocity="1" effort="1"/></joint>
    </robot>"#;

    #[test]
    fn prismatic_columns_and_6xn_jacobian_match_finite_differences() {
        let robot = Robot::from_urdf(URDF, "base", "flange").unwrap();
        assert_eq!(robot.dof(), 3);
        assert_eq!(robot.joints[1].kind, JointKind::Prismatic);
        let names: Vec<&str> = robot.links.iter().map(|l| l.name.as_str()).collect();
        for l in ["base", "a", "b", "c", "flange", "camera", "finger"] {
            assert!(names.contains(&l), "{l} carried");
        }
        let q = [0.4, 0.25, -0.7];
        let frames = robot.forward_kinematics(&q).unwrap();
        let jac = robot.ee_jacobian6(&frames);
        let h = 1e-6;
        let rot = |q: &[f64]| *robot.forward_kinematics(q).unwrap()[3].rotation.matrix();
        for j in 0..3 {
            let (mut qp, mut qm) = (q, q);
            qp[j] += h;
            qm[j] -= h;
            let fp = robot.forward_kinematics(&qp).unwrap();
            let fm = robot.forward_kinematics(&qm).unwrap();
            let v = (robot.ee_position(&fp) - robot.ee_position(&fm)) / (2.0 * h);
            assert_relative_eq!(jac.fixed_view::<3, 1>(0, j).into_owned(), v, epsilon = 1e-8);
            // Angular velocity: the axial vector of dR/dq R^T.
            let dr = (rot(&qp) - rot(&qm)) / (2.0 * h);
            let w = dr * rot(&q).transpose();
            let omega = Vec3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
            assert_relative_eq!(
                jac.fixed_view::<3, 1>(3, j).into_owned(),
                omega,
                epsilon = 1e-8
            );
        }
        // The prismatic column: the joint axis in world axes, no angular part.
        let axis_w = frames[2].rotation * robot.joints[1].axis.into_inner();
        assert_relative_eq!(
            jac.fixed_view::<3, 1>(0, 1).into_owned(),
            axis_w,
            epsilon = 1e-15
        );
        assert_eq!(jac.fixed_view::<3, 1>(3, 1).amax(), 0.0);
        // The finger is held at 0.01 (0 clamped into [0.01, 0.04]).
        let poses = robot.link_poses(&frames);
        let i = names.iter().position(|n| *n == "finger").unwrap();
        let f = names.iter().position(|n| *n == "flange").unwrap();
        let rel = poses[f].inverse() * poses[i];
        assert_relative_eq!(
            rel.translation.vector,
            Vec3::new(0.02, 0.01, 0.0),
            epsilon = 1e-15
        );
    }
}
