//! Geometric paths p(s), s in [0, 1], one file per kind behind the [`Path`]
//! enum: a polyline (a straight segment is its two-point case), a polyline
//! with circular-arc corner blends, a circular arc, and a natural cubic
//! spline through waypoints. Each gives p(s), dp/ds and d2p/ds2 in closed
//! form ([`PathPoint`]).
//!
//! s is the normalised arc length for the polyline, the blended polyline and
//! the arc; for the spline it is the normalised chord length of its knots
//! (arc length has no closed form there), so |dp/ds| varies along a spline
//! and the velocity p_dot = dp/ds * s_dot is exact either way.

mod arc;
mod blend;
mod polyline;
mod spline;

pub use arc::Arc;
pub use blend::Blended;
pub use polyline::Polyline;
pub use spline::SplinePath;

use crate::math::Vec3;

/// Shortest segment between consecutive points of a blended polyline or a
/// spline, and smallest arc radius [m].
pub const MIN_SEGMENT_M: f64 = 1e-9;

/// Errors when building a path.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum PathError {
    /// Fewer than two points.
    #[error("a path needs at least two points, got {got}")]
    TooFewPoints {
        /// Points given.
        got: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("point {index} is not finite")]
    NotFinite {
        /// Index of the point.
        index: usize,
    },
    /// The path has zero length.
    #[error("the path has zero length")]
    ZeroLength,
    /// Two consecutive waypoints coincide (within [`MIN_SEGMENT_M`]).
    #[error("waypoint {index} coincides with the previous one")]
    Coincident {
        /// Index of the second of the two points.
        index: usize,
    },
    /// A corner's blend does not fit: its tangent length R tan(alpha / 2)
    /// exceeds half of an adjacent segment.
    #[error(
        "the blend radius is too large at corner {corner}: its tangent length is {tangent_m} m, \
         more than half of an adjacent segment ({half_segment_m} m)"
    )]
    BlendTooLarge {
        /// Index of the corner point.
        corner: usize,
        /// R tan(alpha / 2) [m].
        tangent_m: f64,
        /// Half the shorter adjacent segment [m].
        half_segment_m: f64,
    },
    /// The blend radius is not finite or negative.
    #[error("the blend radius must be finite and >= 0 [m]")]
    BadBlendRadius,
    /// The arc's radius is zero (start point at the centre).
    #[error("the arc's radius is zero (start point at the centre)")]
    ZeroRadius,
    /// The arc's angle is zero or beyond one full turn.
    #[error("the arc's angle must be non-zero and within one turn, |angle| <= 2 pi [rad]")]
    BadAngle,
    /// The arc's normal is zero or not finite.
    #[error("the arc's normal must be a non-zero vector")]
    BadNormal,
    /// The arc's start point does not lie in the plane through the centre
    /// normal to `normal`.
    #[error("start - center must be perpendicular to the normal")]
    NotPerpendicular,
    /// The three points of an arc are collinear (or two coincide).
    #[error("the three points are collinear or coincide: no circle passes through them")]
    Collinear,
}

/// A point of a path with its first two derivatives w.r.t. s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPoint {
    /// p(s) [m].
    pub position: Vec3,
    /// dp/ds [m].
    pub tangent: Vec3,
    /// d2p/ds2 [m].
    pub second: Vec3,
}

/// A geometric path p(s), s in [0, 1] (clamped outside).
#[derive(Clone, Debug, PartialEq)]
pub enum Path {
    /// Straight pieces, sharp corners.
    Polyline(Polyline),
    /// Straight pieces with circular-arc corner blends.
    Blended(Blended),
    /// A circular arc.
    Arc(Arc),
    /// A natural cubic spline through waypoints.
    Spline(SplinePath),
}

impl Path {
    /// The straight segment from `from` to `to` [m].
    pub fn line(from: Vec3, to: Vec3) -> Result<Self, PathError> {
        Polyline::new(vec![from, to]).map(Path::Polyline)
    }

    /// The polyline through `points` [m]; repeated points are allowed but the
    /// total length must be > 0.
    pub fn polyline(points: Vec<Vec3>) -> Result<Self, PathError> {
        Polyline::new(points).map(Path::Polyline)
    }

    /// The polyline through `points` [m] with every corner replaced by a
    /// circular arc of radius `blend_radius` [m] tangent to both segments;
    /// a radius of 0 gives the sharp polyline.
    pub fn blended(points: Vec<Vec3>, blend_radius: f64) -> Result<Self, PathError> {
        if blend_radius == 0.0 {
            return Self::polyline(points);
        }
        Blended::new(points, blend_radius).map(Path::Blended)
    }

    /// The arc around `center` [m] from `start` [m], turning by `angle`
    /// [rad] about `normal` (right hand; negative turns the other way).
    pub fn arc(center: Vec3, start: Vec3, normal: Vec3, angle: f64) -> Result<Self, PathError> {
        Arc::new(center, start, normal, angle).map(Path::Arc)
    }

    /// The arc from `p0` through `p1` to `p2` [m].
    pub fn arc_through(p0: Vec3, p1: Vec3, p2: Vec3) -> Result<Self, PathError> {
        Arc::through(p0, p1, p2).map(Path::Arc)
    }

    /// The natural cubic spline through `points` [m], knots at their
    /// normalised chord lengths.
    pub fn spline(points: Vec<Vec3>) -> Result<Self, PathError> {
        SplinePath::new(points).map(Path::Spline)
    }

    /// Total arc length [m] (the spline's by Gauss-Legendre quadrature).
    pub fn length(&self) -> f64 {
        match self {
            Path::Polyline(p) => p.length(),
            Path::Blended(p) => p.length(),
            Path::Arc(p) => p.length(),
            Path::Spline(p) => p.length(),
        }
    }

    /// (p(s) [m], dp/ds [m]) at `s`, clamped to [0, 1].
    pub fn eval(&self, s: f64) -> (Vec3, Vec3) {
        let p = self.point(s);
        (p.position, p.tangent)
    }

    /// p(s), dp/ds and d2p/ds2 at `s`, clamped to [0, 1]. At a sharp
    /// polyline vertex the tangent of the following piece is returned.
    pub fn point(&self, s: f64) -> PathPoint {
        match self {
            Path::Polyline(p) => p.point(s),
            Path::Blended(p) => p.point(s),
            Path::Arc(p) => p.point(s),
            Path::Spline(p) => p.point(s),
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Largest deviation of dp/ds and d2p/ds2 from central differences of
    /// p and dp/ds over `samples` interior points, skipping `skip` (joins
    /// where a one-sided derivative jumps).
    pub(crate) fn fd_error(path: &Path, samples: usize, skip: &dyn Fn(f64) -> bool) -> (f64, f64) {
        let h = 1e-6;
        let (mut e1, mut e2) = (0.0f64, 0.0f64);
        for k in 1..samples {
            let s = k as f64 / samples as f64 + 1.234e-4;
            if s + h >= 1.0 || skip(s) {
                continue;
            }
            let (a, b, c) = (path.point(s - h), path.point(s), path.point(s + h));
            e1 = e1.max(((c.position - a.position) / (2.0 * h) - b.tangent).norm());
            e2 = e2.max(((c.tangent - a.tangent) / (2.0 * h) - b.second).norm());
        }
        (e1, e2)
    }

    #[test]
    fn constructors_dispatch_to_their_kinds() {
        let a = Vec3::zeros();
        let b = Vec3::new(1.0, 0.0, 0.0);
        let c = Vec3::new(1.0, 1.0, 0.0);
        assert!(matches!(Path::line(a, b), Ok(Path::Polyline(_))));
        assert!(matches!(
            Path::blended(vec![a, b, c], 0.0),
            Ok(Path::Polyline(_))
        ));
        assert!(matches!(
            Path::blended(vec![a, b, c], 0.1),
            Ok(Path::Blended(_))
        ));
        assert!(matches!(Path::arc_through(a, b, c), Ok(Path::Arc(_))));
        assert!(matches!(Path::spline(vec![a, b, c]), Ok(Path::Spline(_))));
    }
}
