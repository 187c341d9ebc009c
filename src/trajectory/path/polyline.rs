//! The polyline: straight pieces by normalised arc length, sharp corners
//! (a straight segment is the two-point case).

use super::{PathError, PathPoint};
use crate::math::Vec3;

/// d2p/ds2 of a straight piece: negative zeros, because x + (-0) is x for
/// every x (x + (+0) turns -0 into +0), so adding the centripetal term
/// p'' s_dot^2 (s_dot^2 >= 0) leaves a straight path's acceleration bit for
/// bit as it was.
pub(super) const STRAIGHT: Vec3 = Vec3::new(-0.0, -0.0, -0.0);

/// A polyline parameterised by normalised arc length s in [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    points: Vec<Vec3>,
    /// Cumulative arc length at each point, normalised to end at 1.
    s_at: Vec<f64>,
    length: f64,
}

impl Polyline {
    /// The polyline through `points` [m]; repeated points are allowed but the
    /// total length must be > 0.
    pub fn new(points: Vec<Vec3>) -> Result<Self, PathError> {
        if points.len() < 2 {
            return Err(PathError::TooFewPoints { got: points.len() });
        }
        if let Some(index) = points.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
            return Err(PathError::NotFinite { index });
        }
        let mut s_at = vec![0.0];
        let mut acc = 0.0;
        for w in points.windows(2) {
            acc += (w[1] - w[0]).norm();
            s_at.push(acc);
        }
        if acc.is_nan() || acc <= 1e-12 || !acc.is_finite() {
            return Err(PathError::ZeroLength);
        }
        for v in &mut s_at {
            *v /= acc;
        }
        Ok(Self {
            points,
            s_at,
            length: acc,
        })
    }

    /// Total length [m].
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The polyline's points [m].
    pub fn points(&self) -> &[Vec3] {
        &self.points
    }

    /// p(s), dp/ds and d2p/ds2 (zero: straight pieces) at `s`, clamped to
    /// [0, 1]. At an interior vertex the tangent of the following piece is
    /// returned.
    pub fn point(&self, s: f64) -> PathPoint {
        let s = s.clamp(0.0, 1.0);
        let last = self.points.len() - 2;
        // Pieces are few; a linear scan of the (monotone) breakpoints is cheapest.
        let mut i = 0;
        while i < last && s >= self.s_at[i + 1] {
            i += 1;
        }
        // Skip zero-length pieces.
        let mut ds = self.s_at[i + 1] - self.s_at[i];
        while ds <= 0.0 && i < last {
            i += 1;
            ds = self.s_at[i + 1] - self.s_at[i];
        }
        let (a, b) = (self.points[i], self.points[i + 1]);
        let dp_ds = (b - a) / ds;
        PathPoint {
            position: a + dp_ds * (s - self.s_at[i]),
            tangent: dp_ds,
            second: STRAIGHT,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::Path;
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn line_endpoints_and_tangent() {
        let p = Path::line(Vec3::new(0.0, -0.2, 0.0), Vec3::new(0.0, 0.2, 0.0)).unwrap();
        assert_relative_eq!(p.eval(0.0).0, Vec3::new(0.0, -0.2, 0.0));
        assert_relative_eq!(p.eval(1.0).0, Vec3::new(0.0, 0.2, 0.0));
        assert_relative_eq!(p.eval(0.5).1, Vec3::new(0.0, 0.4, 0.0));
        assert_eq!(p.point(0.5).second, Vec3::zeros());
        assert!(p.point(0.5).second.iter().all(|x| x.is_sign_negative()));
        assert_relative_eq!(p.length(), 0.4, epsilon = 1e-15);
    }

    #[test]
    fn polyline_is_arc_length_parameterised() {
        let pts = vec![
            Vec3::zeros(),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(1.0, 3.0, 0.0),
        ];
        let p = Path::polyline(pts).unwrap();
        assert_relative_eq!(p.eval(0.25).0, Vec3::new(1.0, 0.0, 0.0), epsilon = 1e-15);
        assert_relative_eq!(p.eval(0.5).0, Vec3::new(1.0, 1.0, 0.0), epsilon = 1e-15);
        // |dp/ds| equals the total length everywhere.
        for k in 0..=20 {
            assert_relative_eq!(p.eval(k as f64 / 20.0).1.norm(), 4.0, epsilon = 1e-12);
        }
        // dp/ds matches a central difference inside each piece.
        for s in [0.1, 0.2, 0.4, 0.9] {
            let h = 1e-7;
            let fd = (p.eval(s + h).0 - p.eval(s - h).0) / (2.0 * h);
            assert_relative_eq!(p.eval(s).1, fd, epsilon = 1e-6);
        }
    }

    #[test]
    fn rejects_degenerate_paths() {
        assert_eq!(
            Path::polyline(vec![Vec3::zeros()]),
            Err(PathError::TooFewPoints { got: 1 })
        );
        assert_eq!(
            Path::line(Vec3::zeros(), Vec3::zeros()),
            Err(PathError::ZeroLength)
        );
        assert_eq!(
            Path::line(Vec3::zeros(), Vec3::new(f64::NAN, 0.0, 0.0)),
            Err(PathError::NotFinite { index: 1 })
        );
    }
}
