//! The spline path: the natural cubic spline (C2) through waypoints, knots
//! at their cumulative chord lengths normalised to [0, 1]. s is this chord
//! parameter, not the arc length (which has no closed form for a cubic):
//! |dp/ds| is near the chord length along a piece and varies, and the time
//! law acts on s, so the velocity is p_dot = dp/ds * s_dot exactly.

use super::{PathError, PathPoint, MIN_SEGMENT_M};
use crate::math::Vec3;
use crate::trajectory::CubicSpline;

/// Gauss-Legendre nodes on [0, 1] and weights (5 points, exact for
/// polynomials of degree 9).
const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668, 0.118_463_442_528_094_5),
    (0.230_765_344_947_158_5, 0.239_314_335_249_683_2),
    (0.5, 0.284_444_444_444_444_4),
    (0.769_234_655_052_841_5, 0.239_314_335_249_683_2),
    (0.953_089_922_969_332, 0.118_463_442_528_094_5),
];

/// Parts of each piece in the length quadrature.
const LENGTH_PARTS: usize = 16;

/// A natural cubic spline through waypoints, by normalised chord length.
#[derive(Clone, Debug, PartialEq)]
pub struct SplinePath {
    spline: CubicSpline,
    length: f64,
}

impl SplinePath {
    /// The spline through `points` [m] (at least two, consecutive points at
    /// least [`MIN_SEGMENT_M`] apart).
    pub fn new(points: Vec<Vec3>) -> Result<Self, PathError> {
        if points.len() < 2 {
            return Err(PathError::TooFewPoints { got: points.len() });
        }
        if let Some(index) = points.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
            return Err(PathError::NotFinite { index });
        }
        let mut knots = vec![0.0];
        for (i, w) in points.windows(2).enumerate() {
            let l = (w[1] - w[0]).norm();
            if !(l.is_finite() && l >= MIN_SEGMENT_M) {
                return Err(PathError::Coincident { index: i + 1 });
            }
            knots.push(knots[i] + l);
        }
        let chord = knots[knots.len() - 1];
        if !chord.is_finite() {
            return Err(PathError::ZeroLength);
        }
        for k in &mut knots {
            *k /= chord;
        }
        let values: Vec<&[f64]> = points.iter().map(|p| p.as_slice()).collect();
        let spline = CubicSpline::natural(&knots, &values).map_err(|e| match e {
            crate::trajectory::SplineError::NotIncreasing { index } => {
                PathError::Coincident { index }
            }
            _ => PathError::ZeroLength,
        })?;
        let mut path = Self {
            spline,
            length: 0.0,
        };
        // Arc length: Gauss-Legendre on 16 parts of each piece (|dp/ds| is
        // smooth there but can dip where the curve bends sharply).
        let mut length = 0.0;
        for (i, w) in path.spline.knots().windows(2).enumerate() {
            let h = (w[1] - w[0]) / LENGTH_PARTS as f64;
            for part in 0..LENGTH_PARTS {
                let s0 = w[0] + part as f64 * h;
                for (x, weight) in GAUSS5 {
                    length += weight * h * path.piece_point(i, s0 + x * h).tangent.norm();
                }
            }
        }
        path.length = length;
        Ok(path)
    }

    /// Arc length [m] (Gauss-Legendre, 5 points on each of 16 parts of a piece).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The knots: the waypoints' path parameters, 0 to 1.
    pub fn knots(&self) -> &[f64] {
        self.spline.knots()
    }

    /// p(s), dp/ds and d2p/ds2 at `s`, clamped to [0, 1].
    pub fn point(&self, s: f64) -> PathPoint {
        let s = s.clamp(0.0, 1.0);
        self.piece_point(self.spline.piece(s), s)
    }

    /// The cubic of piece `i` (waypoints i and i + 1) at `s`.
    pub fn piece_point(&self, i: usize, s: f64) -> PathPoint {
        let (mut y, mut dy, mut ddy) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        self.spline.eval_piece_into(i, s, &mut y, &mut dy, &mut ddy);
        PathPoint {
            position: Vec3::from(y),
            tangent: Vec3::from(dy),
            second: Vec3::from(ddy),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{tests::fd_error, Path};
    use super::*;

    fn waypoints() -> Vec<Vec3> {
        vec![
            Vec3::new(0.3, -0.2, 0.2),
            Vec3::new(0.5, 0.0, 0.25),
            Vec3::new(0.4, 0.2, 0.3),
            Vec3::new(0.6, 0.3, 0.2),
            Vec3::new(0.55, 0.35, 0.45),
        ]
    }

    #[test]
    fn passes_through_the_waypoints_and_is_c2_at_the_joins() {
        let pts = waypoints();
        let path = SplinePath::new(pts.clone()).unwrap();
        let knots = path.knots().to_vec();
        for (k, &s) in knots.iter().enumerate() {
            assert!((path.point(s).position - pts[k]).norm() < 1e-15, "{k}");
            if k == 0 || k + 1 == knots.len() {
                // Natural ends: no curvature.
                assert!(path.point(s).second.norm() < 1e-12);
                continue;
            }
            // Both cubics meeting at knot k, evaluated at the knot itself.
            let (a, b) = (path.piece_point(k - 1, s), path.piece_point(k, s));
            assert!((a.position - b.position).norm() < 1e-9, "C0 at {k}");
            assert!((a.tangent - b.tangent).norm() < 1e-9, "C1 at {k}");
            assert!((a.second - b.second).norm() < 1e-9, "C2 at {k}");
        }
    }

    #[test]
    fn derivatives_match_central_differences() {
        let path = Path::spline(waypoints()).unwrap();
        let (e1, e2) = fd_error(&path, 1000, &|_| false);
        assert!(e1 < 1e-8 && e2 < 1e-6, "{e1} {e2}");
    }

    #[test]
    fn length_is_the_arc_length() {
        // Collinear waypoints, unequally spaced: the knots are the chord
        // lengths, so the spline is the straight line, uniform in s.
        let pts = vec![Vec3::zeros(), Vec3::x() * 0.1, Vec3::x() * 0.7, Vec3::x()];
        let path = SplinePath::new(pts).unwrap();
        assert!((path.length() - 1.0).abs() < 1e-12, "{}", path.length());
        // A curved one against a fine polyline of its points.
        let path = SplinePath::new(waypoints()).unwrap();
        let n = 200_000;
        let fine: f64 = (0..n)
            .map(|k| {
                let (a, b) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
                (path.point(b).position - path.point(a).position).norm()
            })
            .sum();
        assert!(
            (path.length() - fine).abs() < 1e-7 * fine,
            "{} {fine}",
            path.length()
        );
    }

    #[test]
    fn rejects_coincident_waypoints() {
        let mut pts = waypoints();
        pts[3] = pts[2];
        assert_eq!(
            SplinePath::new(pts),
            Err(PathError::Coincident { index: 3 })
        );
        assert_eq!(
            SplinePath::new(vec![Vec3::zeros()]),
            Err(PathError::TooFewPoints { got: 1 })
        );
    }
}
