//! Type aliases and the one frame/naming convention of the crate.
//!
//! # Conventions
//! - All quantities are `f64` and SI: metres [m], radians [rad], seconds [s].
//! - A pose is named `pose_<to>_<from>`: `pose_w_ee` maps end-effector
//!   coordinates to world coordinates, so `pose_w_2 = pose_w_1 * pose_1_2`
//!   and `p_w = pose_w_ee * p_ee`.
//! - Points and vectors carry the frame they are expressed in as a suffix:
//!   `center_w` (world), `b_link` (in its link's frame).
//! - Frame 0 is the robot base (the world). Frame i (1..=n) is the child link
//!   frame of joint i, *after* the joint rotation q_i.
//! - Robot math is nalgebra; the glam types of parry/rapier appear only in
//!   `geometry::convert`.

/// A 3-vector [m] or direction (unitless), f64.
pub type Vec3 = nalgebra::Vector3<f64>;
/// A 3x3 matrix, f64.
pub type Mat3 = nalgebra::Matrix3<f64>;
/// A rigid transform stored as rotation matrix + translation.
pub type Pose = nalgebra::IsometryMatrix3<f64>;
/// A rotation matrix.
pub type Rot3 = nalgebra::Rotation3<f64>;
/// A column vector of joint values (dynamic length n).
pub type VecN = nalgebra::DVector<f64>;
/// A 3xn position Jacobian.
pub type Jac3 = nalgebra::Matrix3xX<f64>;

/// Rotation from URDF roll-pitch-yaw angles [rad]: R = Rz(yaw) Ry(pitch) Rx(roll).
pub fn rot_from_rpy(roll: f64, pitch: f64, yaw: f64) -> Rot3 {
    Rot3::from_euler_angles(roll, pitch, yaw)
}

/// The rotation vector (axis times angle [rad], the logarithm) of `r`,
/// accurate for small angles too: sin(theta) axis from the skew part,
/// theta = atan2(|sin|, cos) (nalgebra's acos-based angle loses half the
/// digits near 0); near pi, nalgebra's axis extraction.
pub fn log_rot(r: &Rot3) -> Vec3 {
    let m = r.matrix();
    let v = Vec3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    ) * 0.5;
    let sin = v.norm();
    let cos = ((m.trace() - 1.0) * 0.5).clamp(-1.0, 1.0);
    let angle = sin.atan2(cos);
    if cos > -0.9 {
        if sin < 1e-300 {
            Vec3::zeros()
        } else {
            v * (angle / sin)
        }
    } else {
        r.scaled_axis()
    }
}

/// True when every component is finite.
pub fn all_finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// The length [m] and unit direction of `v`, exact down to the smallest
/// subnormal: the components are scaled by the largest before squaring, so
/// a vector of length 1e-160 (whose squares underflow) still gives a unit
/// direction. None for the zero vector or a non-finite one.
pub fn length_and_unit(v: &Vec3) -> Option<(f64, Vec3)> {
    let scale = v.amax();
    if !(scale > 0.0 && scale.is_finite()) || v.iter().any(|x| x.is_nan()) {
        return None;
    }
    let w = v / scale;
    let n = w.norm();
    Some((n * scale, w / n))
}

/// A small deterministic random generator (64-bit LCG, Knuth's MMIX
/// constants), for reproducible random configurations and scenes.
#[derive(Clone, Debug)]
pub struct Lcg(u64);

impl Lcg {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(
            seed.wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407),
        )
    }

    /// Next 53 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 11
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() as f64 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn length_and_unit_survives_underflow_and_refuses_zero() {
        use super::{length_and_unit, Vec3};
        for scale in [1.0, 1e-160, 1e-300, 1e-320, 1e300] {
            let v = Vec3::new(-3.0, 4.0, 0.0) * scale;
            let (len, unit) = length_and_unit(&v).expect("non-zero");
            assert!((unit.norm() - 1.0).abs() < 1e-15, "{scale}: {unit}");
            if scale >= 1e-300 {
                assert!((len / (5.0 * scale) - 1.0).abs() < 1e-15, "{scale}: {len}");
            }
        }
        assert!(length_and_unit(&Vec3::zeros()).is_none());
        assert!(length_and_unit(&Vec3::new(f64::NAN, 0.0, 1.0)).is_none());
    }

    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn log_rot_is_exact_for_small_and_large_angles() {
        for (angle, axis) in [
            (1e-9, Vec3::new(1.0, 2.0, -0.5)),
            (1e-5, Vec3::new(0.0, 1.0, 0.0)),
            (0.7, Vec3::new(-1.0, 0.2, 0.3)),
            (3.1, Vec3::new(0.3, -0.4, 1.0)),
        ] {
            let w = axis.normalize() * angle;
            let got = log_rot(&Rot3::from_scaled_axis(w));
            assert!(
                (got - w).norm() < 1e-15 + 1e-12 * angle,
                "{angle}: {got} vs {w}"
            );
        }
    }

    #[test]
    fn rpy_matches_urdf_convention() {
        let r = rot_from_rpy(0.3, -0.2, 0.7);
        let rx = Rot3::from_axis_angle(&Vec3::x_axis(), 0.3);
        let ry = Rot3::from_axis_angle(&Vec3::y_axis(), -0.2);
        let rz = Rot3::from_axis_angle(&Vec3::z_axis(), 0.7);
        assert_relative_eq!(r.matrix(), (rz * ry * rx).matrix(), epsilon = 1e-15);
    }
}
