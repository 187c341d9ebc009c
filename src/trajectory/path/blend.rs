//! The blended polyline: straight pieces with each corner replaced by a
//! circular arc of the blend radius R tangent to both segments, so the
//! tangent (and the velocity) is continuous; the curvature jumps from 0 to
//! 1/R at the joins. A corner turning by alpha is cut R tan(alpha / 2)
//! before and after its point, which must fit in half of each adjacent
//! segment. s is the normalised arc length (|dp/ds| = length everywhere).

use super::{Arc, PathError, PathPoint, MIN_SEGMENT_M};
use crate::math::Vec3;

/// Corners turning by less than this are straight through, unblended [rad].
const MIN_TURN_RAD: f64 = 1e-9;

/// Shorter straight pieces (between blends that touch, up to rounding) are
/// left out [m].
const MIN_PIECE_M: f64 = 1e-12;

#[derive(Clone, Debug, PartialEq)]
enum Piece {
    /// From `from` along the unit `direction`.
    Line { from: Vec3, direction: Vec3 },
    /// A corner blend.
    Arc(Arc),
}

/// A polyline with circular-arc corner blends, by normalised arc length.
#[derive(Clone, Debug, PartialEq)]
pub struct Blended {
    pieces: Vec<Piece>,
    /// Arc length at the start of each piece [m].
    starts: Vec<f64>,
    length: f64,
    blend_radius: f64,
}

impl Blended {
    /// The polyline through `points` [m] with corners blended by arcs of
    /// radius `blend_radius` [m] (> 0). Consecutive points must be at least
    /// [`MIN_SEGMENT_M`] apart; each corner's tangent length R tan(alpha / 2)
    /// at most half of both adjacent segments.
    pub fn new(points: Vec<Vec3>, blend_radius: f64) -> Result<Self, PathError> {
        if points.len() < 2 {
            return Err(PathError::TooFewPoints { got: points.len() });
        }
        if let Some(index) = points.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
            return Err(PathError::NotFinite { index });
        }
        if !(blend_radius.is_finite() && blend_radius >= 0.0) {
            return Err(PathError::BadBlendRadius);
        }
        let mut lengths = Vec::with_capacity(points.len() - 1);
        for (i, w) in points.windows(2).enumerate() {
            let l = (w[1] - w[0]).norm();
            if !(l.is_finite() && l >= MIN_SEGMENT_M) {
                return Err(PathError::Coincident { index: i + 1 });
            }
            lengths.push(l);
        }
        let dir = |i: usize| (points[i + 1] - points[i]) / lengths[i];
        let mut pieces = Vec::new();
        let mut starts = Vec::new();
        let mut length = 0.0;
        let mut push = |piece: Piece, l: f64, pieces: &mut Vec<Piece>| {
            // Lines between blends that touch have zero length (up to
            // rounding): left out.
            if l > MIN_PIECE_M {
                starts.push(length);
                pieces.push(piece);
                length += l;
            }
        };
        let mut from = points[0];
        for corner in 1..points.len() - 1 {
            let (d_in, d_out) = (dir(corner - 1), dir(corner));
            let alpha = d_in.dot(&d_out).clamp(-1.0, 1.0).acos();
            if alpha < MIN_TURN_RAD {
                continue;
            }
            let tangent_m = blend_radius * (0.5 * alpha).tan();
            let half_segment_m = 0.5 * lengths[corner - 1].min(lengths[corner]);
            if tangent_m.is_nan() || tangent_m > half_segment_m {
                return Err(PathError::BlendTooLarge {
                    corner,
                    tangent_m,
                    half_segment_m,
                });
            }
            let p = points[corner];
            let (t_in, t_out) = (p - d_in * tangent_m, p + d_out * tangent_m);
            push(
                Piece::Line {
                    from,
                    direction: d_in,
                },
                (t_in - from).norm(),
                &mut pieces,
            );
            // The centre lies on the bisector, R / cos(alpha / 2) from the corner.
            let bisector = (d_out - d_in).normalize();
            let center = p + bisector * (blend_radius / (0.5 * alpha).cos());
            let radial = t_in - center;
            let u = (radial - d_in * radial.dot(&d_in)).normalize();
            let arc = Arc::from_parts(center, u, d_in, blend_radius, alpha);
            push(Piece::Arc(arc), blend_radius * alpha, &mut pieces);
            from = t_out;
        }
        let last = points[points.len() - 1];
        let tail = last - from;
        push(
            Piece::Line {
                from,
                direction: tail.normalize(),
            },
            tail.norm(),
            &mut pieces,
        );
        if pieces.is_empty() || length.is_nan() || length < MIN_SEGMENT_M {
            return Err(PathError::ZeroLength);
        }
        Ok(Self {
            pieces,
            starts,
            length,
            blend_radius,
        })
    }

    /// Total length [m].
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The blend radius R [m].
    pub fn blend_radius(&self) -> f64 {
        self.blend_radius
    }

    /// The path parameters of the joins between pieces (line to arc and
    /// back), increasing, in (0, 1).
    pub fn joins(&self) -> Vec<f64> {
        self.starts[1..].iter().map(|x| x / self.length).collect()
    }

    /// p(s), dp/ds and d2p/ds2 at `s`, clamped to [0, 1].
    pub fn point(&self, s: f64) -> PathPoint {
        let sigma = s.clamp(0.0, 1.0) * self.length;
        let i = self
            .starts
            .partition_point(|x| *x <= sigma)
            .saturating_sub(1);
        let local = sigma - self.starts[i];
        let l = self.length;
        match &self.pieces[i] {
            Piece::Line { from, direction } => PathPoint {
                position: from + direction * local,
                tangent: direction * l,
                second: super::polyline::STRAIGHT,
            },
            Piece::Arc(arc) => {
                let k = l / arc.radius();
                let (p, dp, ddp) = arc.at_angle(local / arc.radius());
                PathPoint {
                    position: p,
                    tangent: dp * k,
                    second: ddp * (k * k),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{tests::fd_error, Path};
    use super::*;

    fn zigzag() -> Vec<Vec3> {
        vec![
            Vec3::new(0.3, -0.2, 0.2),
            Vec3::new(0.5, 0.0, 0.25),
            Vec3::new(0.4, 0.2, 0.3),
            Vec3::new(0.6, 0.3, 0.2),
            Vec3::new(0.6, 0.3, 0.5),
        ]
    }

    #[test]
    fn right_angle_corner_matches_its_closed_form() {
        let pts = vec![Vec3::zeros(), Vec3::x(), Vec3::new(1.0, 1.0, 0.0)];
        let path = Path::blended(pts, 0.2).unwrap();
        let quarter = std::f64::consts::FRAC_PI_2 * 0.2;
        let l = 2.0 * 0.8 + quarter;
        assert!((path.length() - l).abs() < 1e-15);
        let at = |sigma: f64| path.point(sigma / l).position;
        assert!((at(0.8) - Vec3::new(0.8, 0.0, 0.0)).norm() < 1e-15);
        assert!((at(0.8 + quarter) - Vec3::new(1.0, 0.2, 0.0)).norm() < 1e-14);
        // Middle of the blend: on the circle around (0.8, 0.2) at 45 degrees.
        let mid = at(0.8 + 0.5 * quarter);
        let c = Vec3::new(0.8, 0.2, 0.0);
        assert!(((mid - c).norm() - 0.2).abs() < 1e-15);
        assert!(((mid - c).normalize() - Vec3::new(1.0, -1.0, 0.0).normalize()).norm() < 1e-15);
        assert!((path.point(1.0).position - Vec3::new(1.0, 1.0, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn velocity_is_continuous_at_the_joins_and_speed_constant() {
        let path = Blended::new(zigzag(), 0.03).unwrap();
        let joins = path.joins();
        assert_eq!(joins.len(), 6, "three corners: six joins");
        let l = path.length();
        for &s in &joins {
            let (a, b) = (path.point(s - 1e-12), path.point(s + 1e-12));
            assert!((a.position - b.position).norm() < 1e-9, "{s}");
            assert!((a.tangent - b.tangent).norm() < 1e-9, "dp/ds jumps at {s}");
            // The curvature jumps by l^2 / R (0 on the line, 1/R on the arc).
            let jump = (a.second - b.second).norm();
            assert!((jump - l * l / 0.03).abs() < 1e-6 * jump, "{jump}");
        }
        for k in 0..=500 {
            let p = path.point(k as f64 / 500.0);
            assert!((p.tangent.norm() - l).abs() < 1e-12);
        }
        let whole = Path::Blended(path.clone());
        let near_join = |s: f64| joins.iter().any(|j| (s - j).abs() < 1e-5);
        let (e1, e2) = fd_error(&whole, 1000, &near_join);
        assert!(e1 < 1e-7 && e2 < 1e-5 * l * l / 0.03, "{e1} {e2}");
        // Ends at the waypoints' ends.
        let pts = zigzag();
        assert!((path.point(0.0).position - pts[0]).norm() < 1e-15);
        assert!((path.point(1.0).position - pts[4]).norm() < 1e-14);
    }

    #[test]
    fn blends_that_touch_and_straight_corners() {
        // Both corners of a 1 m middle segment cut 0.5 m: the middle line
        // vanishes.
        let pts = vec![
            Vec3::zeros(),
            Vec3::x(),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(2.0, 1.0, 0.0),
        ];
        let path = Blended::new(pts, 0.5).unwrap();
        assert_eq!(path.joins().len(), 3);
        // A straight-through corner is not blended.
        let straight = vec![Vec3::zeros(), Vec3::x(), Vec3::x() * 2.0];
        assert_eq!(Blended::new(straight, 0.3).unwrap().joins().len(), 0);
    }

    #[test]
    fn rejects_radii_that_do_not_fit_and_coincident_points() {
        let pts = vec![Vec3::zeros(), Vec3::x(), Vec3::new(1.0, 0.4, 0.0)];
        match Blended::new(pts.clone(), 0.25) {
            Err(PathError::BlendTooLarge {
                corner,
                tangent_m,
                half_segment_m,
            }) => {
                assert_eq!(corner, 1);
                assert!((tangent_m - 0.25).abs() < 1e-12 && (half_segment_m - 0.2).abs() < 1e-15);
            }
            other => panic!("{other:?}"),
        }
        assert!(Blended::new(pts.clone(), 0.2).is_ok());
        let dup = vec![Vec3::zeros(), Vec3::x(), Vec3::x(), Vec3::y()];
        assert_eq!(
            Blended::new(dup, 0.1),
            Err(PathError::Coincident { index: 2 })
        );
        assert_eq!(
            Blended::new(pts.clone(), f64::NAN),
            Err(PathError::BadBlendRadius)
        );
        assert_eq!(Blended::new(pts, -1.0), Err(PathError::BadBlendRadius));
        // A reversal cannot be blended by any radius.
        let back = vec![Vec3::zeros(), Vec3::x(), Vec3::zeros()];
        assert!(matches!(
            Blended::new(back, 1e-6),
            Err(PathError::BlendTooLarge { .. })
        ));
    }
}
