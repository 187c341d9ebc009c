//! Obstacle motion: a translation offset o(t) with analytic velocity, as in
//! the original course where obstacles were pushed around while the arm
//! worked.

use crate::math::Vec3;

/// How an obstacle moves (a pure translation of its shape).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Motion {
    /// It does not move.
    #[default]
    Static,
    /// Constant velocity [m/s]: o(t) = v t.
    Linear {
        /// Velocity [m/s].
        velocity: Vec3,
    },
    /// o(t) = axis * amplitude * sin(2 pi t / period + phase).
    Sine {
        /// Unit direction.
        axis: Vec3,
        /// Amplitude [m].
        amplitude: f64,
        /// Period [s] (> 0).
        period: f64,
        /// Phase [rad].
        phase: f64,
    },
}

impl Motion {
    /// Offset o(t) [m] from the obstacle's spec position at run time `t` [s].
    pub fn offset(&self, t: f64) -> Vec3 {
        match self {
            Motion::Static => Vec3::zeros(),
            Motion::Linear { velocity } => velocity * t,
            Motion::Sine {
                axis,
                amplitude,
                period,
                phase,
            } => axis * (amplitude * (std::f64::consts::TAU * t / period + phase).sin()),
        }
    }

    /// Velocity o_dot(t) [m/s].
    pub fn velocity(&self, t: f64) -> Vec3 {
        match self {
            Motion::Static => Vec3::zeros(),
            Motion::Linear { velocity } => *velocity,
            Motion::Sine {
                axis,
                amplitude,
                period,
                phase,
            } => {
                let w = std::f64::consts::TAU / period;
                axis * (amplitude * w * (w * t + phase).cos())
            }
        }
    }

    /// True for [`Motion::Static`].
    pub fn is_static(&self) -> bool {
        matches!(self, Motion::Static)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn velocity_is_the_derivative_of_offset() {
        let motions = [
            Motion::Linear {
                velocity: Vec3::new(0.1, -0.2, 0.3),
            },
            Motion::Sine {
                axis: Vec3::y(),
                amplitude: 0.1,
                period: 8.0,
                phase: 0.3,
            },
        ];
        let h = 1e-6;
        for m in motions {
            for k in 0..50 {
                let t = 0.37 * k as f64;
                let fd = (m.offset(t + h) - m.offset(t - h)) / (2.0 * h);
                assert_relative_eq!(m.velocity(t), fd, epsilon = 1e-8);
            }
        }
        assert_eq!(Motion::Static.offset(3.0), Vec3::zeros());
    }
}
