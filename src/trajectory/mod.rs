//! Desired end-effector motion: a time law s(t) and a geometric path p(s),
//! combined into p_d(t) with analytic velocity and acceleration
//! (p_d_dot = p' s_dot, p_d_ddot = p' s_ddot + p'' s_dot^2).

mod orientation;
mod path;
pub mod retime;
mod spline;
mod time_law;

pub use orientation::{OrientationError, OrientationPath};
pub use path::{Arc, Blended, Path, PathError, PathPoint, Polyline, SplinePath, MIN_SEGMENT_M};
pub use spline::{CubicSpline, SplineError};
pub use time_law::{Quintic, QuinticPeriodic, TimeLaw, Trapezoidal};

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
    pub law: TimeLaw,
    /// Orientation keyframes along the same path parameter (None: identity).
    pub orientation: Option<OrientationPath>,
}

impl Trajectory {
    /// Desired state at time-law time `t` [s].
    pub fn desired(&self, t: f64) -> DesiredState {
        let (s, s_dot, s_ddot) = self.law.eval(t);
        let p = self.path.point(s);
        let mut d = DesiredState::translation(
            p.position,
            p.tangent * s_dot,
            p.tangent * s_ddot + p.second * (s_dot * s_dot),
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
            law: QuinticPeriodic::new(20.0).unwrap().into(),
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

    /// p_d_ddot = p' s_ddot + p'' s_dot^2 on curved paths, for every time
    /// law: velocity and acceleration against central differences.
    #[test]
    fn curved_paths_carry_the_centripetal_term() {
        let pts = vec![
            Vec3::new(0.3, -0.2, 0.2),
            Vec3::new(0.5, 0.0, 0.25),
            Vec3::new(0.4, 0.2, 0.3),
        ];
        let paths = [
            Path::arc(
                Vec3::new(0.4, 0.0, 0.3),
                Vec3::new(0.6, 0.0, 0.3),
                Vec3::z(),
                2.0,
            )
            .unwrap(),
            Path::spline(pts.clone()).unwrap(),
            Path::blended(pts, 0.05).unwrap(),
        ];
        let laws: [TimeLaw; 3] = [
            QuinticPeriodic::new(2.0).unwrap().into(),
            TimeLaw::Quintic(Quintic::new(3.0).unwrap()),
            TimeLaw::Trapezoidal(Trapezoidal::with_cruise_fraction(3.0, 0.5).unwrap()),
        ];
        let h = 1e-6;
        for path in &paths {
            let joins = match path {
                Path::Blended(b) => b.joins(),
                _ => Vec::new(),
            };
            for law in laws {
                let traj = Trajectory {
                    path: path.clone(),
                    law,
                    orientation: None,
                };
                let (mut worst_v, mut worst_a) = (0.0f64, 0.0f64);
                for k in 0..300 {
                    let t = 0.01 * k as f64 + 0.0037;
                    // Skip the law's switches (trapezoid) and the blend joins,
                    // where the acceleration jumps.
                    let near = |x: f64, list: &[f64]| list.iter().any(|w| (x - w).abs() < 1e-4);
                    let (s, _, _) = traj.law.eval(t);
                    if near(t, &[0.75, 2.25, 3.0]) || near(s, &joins) {
                        continue;
                    }
                    let d = traj.desired(t);
                    let fd_v =
                        (traj.desired(t + h).position - traj.desired(t - h).position) / (2.0 * h);
                    let fd_a =
                        (traj.desired(t + h).velocity - traj.desired(t - h).velocity) / (2.0 * h);
                    worst_v = worst_v.max((d.velocity - fd_v).norm());
                    worst_a = worst_a.max((d.acceleration - fd_a).norm());
                }
                assert!(
                    worst_v < 1e-8 && worst_a < 1e-6,
                    "{path:?} {law:?}: {worst_v} {worst_a}"
                );
            }
        }
    }
}
