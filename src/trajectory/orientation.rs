//! Orientation along the path: keyframes R_i at path parameters s_i,
//! interpolated by slerp (constant angular velocity between keyframes in
//! s): R(s) = exp(((s - s_i) / (s_{i+1} - s_i)) [phi_i]) R_i with
//! phi_i = log(R_{i+1} R_i^T) (world axes), so
//! omega = phi_i / (s_{i+1} - s_i) * s_dot and
//! omega_dot = phi_i / (s_{i+1} - s_i) * s_ddot (Shoemake 1985).

use crate::math::{Rot3, Vec3};

/// Errors of an orientation track.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum OrientationError {
    /// No keyframe.
    #[error("at least one orientation keyframe is needed")]
    Empty,
    /// Keyframe parameters not strictly increasing within [0, 1].
    #[error("keyframe {index}: s must increase strictly within [0, 1]")]
    NotIncreasing {
        /// Index of the keyframe.
        index: usize,
    },
}

/// Orientation keyframes along the path parameter s in [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub struct OrientationPath {
    s_at: Vec<f64>,
    rotations: Vec<Rot3>,
    /// phi_i / (s_{i+1} - s_i): angular velocity per unit s [rad] of piece i.
    rates: Vec<Vec3>,
}

impl OrientationPath {
    /// A constant orientation.
    pub fn fixed(rotation: Rot3) -> Self {
        Self {
            s_at: vec![0.0],
            rotations: vec![rotation],
            rates: Vec::new(),
        }
    }

    /// Keyframes `(s_i, R_i)`, s strictly increasing within [0, 1]; before
    /// the first and after the last keyframe the orientation is held.
    pub fn keyframes(frames: Vec<(f64, Rot3)>) -> Result<Self, OrientationError> {
        if frames.is_empty() {
            return Err(OrientationError::Empty);
        }
        for (i, (s, _)) in frames.iter().enumerate() {
            let ok = s.is_finite() && (0.0..=1.0).contains(s) && (i == 0 || *s > frames[i - 1].0);
            if !ok {
                return Err(OrientationError::NotIncreasing { index: i });
            }
        }
        let rates = frames
            .windows(2)
            .map(|w| crate::math::log_rot(&(w[1].1 * w[0].1.transpose())) / (w[1].0 - w[0].0))
            .collect();
        let (s_at, rotations) = frames.into_iter().unzip();
        Ok(Self {
            s_at,
            rotations,
            rates,
        })
    }

    /// (R(s), dR/ds as an angular rate per unit s [rad]) at `s`.
    pub fn eval(&self, s: f64) -> (Rot3, Vec3) {
        let last = self.s_at.len() - 1;
        if s <= self.s_at[0] || last == 0 {
            return (self.rotations[0], Vec3::zeros());
        }
        if s >= self.s_at[last] {
            return (self.rotations[last], Vec3::zeros());
        }
        let i = self.s_at.partition_point(|x| *x <= s) - 1;
        let rate = self.rates[i];
        let r = Rot3::from_scaled_axis(rate * (s - self.s_at[i])) * self.rotations[i];
        (r, rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rot_from_rpy;

    #[test]
    fn slerp_hits_keyframes_and_its_rate_is_the_derivative() {
        let a = rot_from_rpy(0.1, 0.2, 0.3);
        let b = rot_from_rpy(3.0, -0.4, 1.0);
        let c = rot_from_rpy(-1.0, 0.5, -2.0);
        let path = OrientationPath::keyframes(vec![(0.0, a), (0.4, b), (1.0, c)]).unwrap();
        assert!((path.eval(0.0).0.matrix() - a.matrix()).amax() < 1e-15);
        assert!((path.eval(0.4).0.matrix() - b.matrix()).amax() < 1e-12);
        assert!((path.eval(1.0).0.matrix() - c.matrix()).amax() < 1e-12);
        let h = 1e-6;
        for k in 1..50 {
            let s = k as f64 / 50.0 + 1e-3;
            let (_, rate) = path.eval(s);
            let fd = crate::math::log_rot(&(path.eval(s + h).0 * path.eval(s - h).0.transpose()))
                / (2.0 * h);
            assert!((rate - fd).norm() < 1e-7, "s = {s}: {rate} vs {fd}");
        }
        // The geodesic: the angle grows linearly between keyframes.
        let mid = path.eval(0.2).0;
        let half = (mid * a.transpose()).angle();
        assert!((half - 0.5 * (b * a.transpose()).angle()).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_keyframes() {
        assert_eq!(
            OrientationPath::keyframes(vec![]),
            Err(OrientationError::Empty)
        );
        let r = Rot3::identity();
        assert_eq!(
            OrientationPath::keyframes(vec![(0.5, r), (0.5, r)]),
            Err(OrientationError::NotIncreasing { index: 1 })
        );
    }
}
