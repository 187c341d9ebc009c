//! Desired end-effector motion: a periodic time law s(t) and a geometric
//! path p(s), combined into p_d(t) with analytic velocity and acceleration.

mod orientation;
mod path;
pub mod retime;
mod spline;
mod time_law;

pub use orientation::{OrientationError, OrientationPath};
pub use path::{Path, PathError};
pub use spline::{CubicSpline, SplineError};
pub use time_law::QuinticPeriodic;

use crate::math::{Rot3, Vec3};

/// Desired position, velocity and acceleration of the end-effector at one
/// time, and its orientation with angular velocity and acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesiredState {
    /// Position [m].
    pub position: Vec3,
    /// Velocity [m/s].
    pub velocity: Vec3,
    /// Acceleration [m/s^2].
    pub acceleration: Vec3,
    /// Orientation R_d (identity when the path has none).
    pub rotation: Rot3,
    /// Angular velocity [rad/s] (world axes).
    pub angular_velocity: Vec3,
    /// Angular acceleration [rad/s^2] (world axes).
    pub angular_acceleration: Vec3,
}

impl DesiredState {
    /// A translation-only state (identity orientation, no rotation).
    pub fn translation(position: Vec3, velocity: Vec3, acceleration: Vec3) -> Self {
        Self {
            position,
            velocity,
            acceleration,
            rotation: Rot3::identity(),
            angular_velocity: Vec3::zeros(),
            angular_acceleration: Vec3::zeros(),
        }
    }
}

/// A path followed with a time law: p_d(t) = p(s(t)).
#[derive(Clone, Debug)]
pub struct Trajectory {
    /// The geometric path.
    pub path: Path,
    /// The time law.
    pub law: QuinticPeriodic,
    /// Orientation keyframes along the same path parameter (None: identity).
    pub orientation: Option<OrientationPath>,
}

impl Trajectory {
    /// Desired state at time-law time `t` [s].
    pub fn desired(&self, t: f64) -> DesiredState {
        let (s, s_dot, s_ddot) = self.law.eval(t);
        let (p, dp_ds) = self.path.eval(s);
        let mut d = DesiredState::translation(
            p,
            dp_ds * s_dot,
            // d2p/ds2 = 0 inside each straight piece.
            dp_ds * s_ddot,
        );
        if let Some(o) = &self.orientation {
            let (r, rate) = o.eval(s);
            d.rotation = r;
            d.angular_velocity = rate * s_dot;
            d.angular_acceleration = rate * s_ddot;
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn velocity_and_acceleration_are_derivatives_of_position() {
        let traj = Trajectory {
            path: Path::line(Vec3::new(0.617, -0.2, 0.199), Vec3::new(0.617, 0.2, 0.199)).unwrap(),
            law: QuinticPeriodic::new(20.0).unwrap(),
            orientation: None,
        };
        let h = 1e-5;
        for k in 0..200 {
            let t = 0.37 * k as f64 + 0.01;
            let d = traj.desired(t);
            let fd_v = (traj.desired(t + h).position - traj.desired(t - h).position) / (2.0 * h);
            let fd_a = (traj.desired(t + h).velocity - traj.desired(t - h).velocity) / (2.0 * h);
            assert_relative_eq!(d.velocity, fd_v, epsilon = 1e-9);
            assert_relative_eq!(d.acceleration, fd_a, epsilon = 1e-9);
        }
    }
}
