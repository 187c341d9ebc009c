//! The circular arc: centre c, radius r, in-plane unit axes u (towards the
//! start) and v (the start's direction of travel), turning angle theta > 0:
//! p(s) = c + r (cos(theta s) u + sin(theta s) v), so
//! dp/ds = r theta (-sin u + cos v) and d2p/ds2 = -theta^2 (p - c); s is the
//! normalised arc length.

use super::{PathError, PathPoint, MIN_SEGMENT_M};
use crate::math::Vec3;

/// Relative tolerance of `start - center` against the plane normal to
/// `normal` (|n . (start - c)| <= this * r); within it the start point is
/// projected onto the plane.
const PLANE_TOLERANCE: f64 = 1e-6;

/// A circular arc parameterised by normalised arc length s in [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub struct Arc {
    center: Vec3,
    /// Unit vector from the centre to the start.
    u: Vec3,
    /// Unit tangent at the start (direction of travel).
    v: Vec3,
    radius: f64,
    /// Turning angle, > 0 [rad].
    angle: f64,
}

impl Arc {
    /// The arc around `center` [m] from `start` [m], turning by `angle`
    /// [rad] about `normal` (right hand; a negative angle turns the other
    /// way), 0 < |angle| <= 2 pi. `start - center` must be perpendicular to
    /// `normal` (relative tolerance 1e-6; within it the start is projected).
    pub fn new(center: Vec3, start: Vec3, normal: Vec3, angle: f64) -> Result<Self, PathError> {
        for (index, p) in [center, start, normal].iter().enumerate() {
            if !p.iter().all(|x| x.is_finite()) {
                return Err(PathError::NotFinite { index });
            }
        }
        if !(angle.is_finite() && angle != 0.0 && angle.abs() <= std::f64::consts::TAU) {
            return Err(PathError::BadAngle);
        }
        let n_norm = normal.norm();
        if !(n_norm > 1e-12 && n_norm.is_finite()) {
            return Err(PathError::BadNormal);
        }
        let n = normal / n_norm;
        let d = start - center;
        let off_plane = n.dot(&d);
        let in_plane = d - n * off_plane;
        let radius = in_plane.norm();
        if !(radius.is_finite() && radius >= MIN_SEGMENT_M) {
            return Err(PathError::ZeroRadius);
        }
        if off_plane.abs() > PLANE_TOLERANCE * radius {
            return Err(PathError::NotPerpendicular);
        }
        let u = in_plane / radius;
        let v = n.cross(&u) * angle.signum();
        let arc = Self {
            center,
            u,
            v,
            radius,
            angle: angle.abs(),
        };
        if arc.length().is_nan() || arc.length() < MIN_SEGMENT_M {
            return Err(PathError::ZeroLength);
        }
        Ok(arc)
    }

    /// The arc from `p0` through `p1` to `p2` [m] (on the circle through
    /// the three; Bowyer & Woodwark 1983 for the circumcentre).
    pub fn through(p0: Vec3, p1: Vec3, p2: Vec3) -> Result<Self, PathError> {
        for (index, p) in [p0, p1, p2].iter().enumerate() {
            if !p.iter().all(|x| x.is_finite()) {
                return Err(PathError::NotFinite { index });
            }
        }
        let (a, b) = (p0 - p2, p1 - p2);
        let cross = a.cross(&b);
        let (la, lb, lc) = (a.norm(), b.norm(), (p1 - p0).norm());
        if la.min(lb).min(lc) < MIN_SEGMENT_M || cross.norm() <= 1e-9 * la * lb {
            return Err(PathError::Collinear);
        }
        // Circumcentre: p2 + ((|a|^2 b - |b|^2 a) x (a x b)) / (2 |a x b|^2).
        let center = p2
            + (b * a.norm_squared() - a * b.norm_squared()).cross(&cross)
                / (2.0 * cross.norm_squared());
        // (p0 - p2) x (p1 - p2) = (p1 - p0) x (p2 - p0): the normal about
        // which p0 -> p1 -> p2 runs counter-clockwise.
        let n = cross / cross.norm();
        let (d0, d2) = (p0 - center, p2 - center);
        let mut angle = n.dot(&d0.cross(&d2)).atan2(d0.dot(&d2));
        if angle <= 0.0 {
            angle += std::f64::consts::TAU;
        }
        Self::new(center, p0, n, angle)
    }

    /// Centre [m].
    pub fn center(&self) -> Vec3 {
        self.center
    }

    /// Radius [m].
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Turning angle, > 0 [rad].
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// Unit normal about which the arc turns positively.
    pub fn normal(&self) -> Vec3 {
        self.u.cross(&self.v)
    }

    /// Length r theta [m].
    pub fn length(&self) -> f64 {
        self.radius * self.angle
    }

    /// (p, dp/dphi, d2p/dphi2) at the angle `phi` [rad] from the start.
    pub(super) fn at_angle(&self, phi: f64) -> (Vec3, Vec3, Vec3) {
        let (sin, cos) = phi.sin_cos();
        let radial = (self.u * cos + self.v * sin) * self.radius;
        let tangent = (self.v * cos - self.u * sin) * self.radius;
        (self.center + radial, tangent, -radial)
    }

    /// An arc from its parts (for blends): `u`, `v` orthonormal, `radius`
    /// and `angle` > 0.
    pub(super) fn from_parts(center: Vec3, u: Vec3, v: Vec3, radius: f64, angle: f64) -> Self {
        Self {
            center,
            u,
            v,
            radius,
            angle,
        }
    }

    /// p(s), dp/ds and d2p/ds2 at `s`, clamped to [0, 1].
    pub fn point(&self, s: f64) -> PathPoint {
        let s = s.clamp(0.0, 1.0);
        let th = self.angle;
        let (p, dp, ddp) = self.at_angle(th * s);
        PathPoint {
            position: p,
            tangent: dp * th,
            second: ddp * (th * th),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{tests::fd_error, Path};
    use super::*;
    use crate::math::Rot3;

    #[test]
    fn matches_its_closed_form() {
        let c = Vec3::new(0.5, 0.1, 0.3);
        let start = Vec3::new(0.5, 0.1, 0.3) + Vec3::new(0.0, 0.15, 0.0);
        let n = Vec3::new(3.0, 0.0, 0.0);
        for angle in [1.3, -2.0, std::f64::consts::TAU] {
            let path = Path::arc(c, start, n, angle).unwrap();
            let Path::Arc(arc) = &path else { panic!() };
            assert!((arc.radius() - 0.15).abs() < 1e-15);
            assert!((path.length() - 0.15 * angle.abs()).abs() < 1e-15);
            assert!((arc.normal() - Vec3::x() * angle.signum()).norm() < 1e-15);
            for k in 0..=100 {
                let s = k as f64 / 100.0;
                let p = path.point(s);
                // On the circle, in its plane, at the rotated start.
                assert!(((p.position - c).norm() - 0.15).abs() < 1e-15);
                assert!((p.position - c).dot(&Vec3::x()).abs() < 1e-15);
                let rot = Rot3::from_axis_angle(&Vec3::x_axis(), angle * s);
                assert!((p.position - (c + rot * (start - c))).norm() < 1e-15);
                // Speed r |theta|, centripetal acceleration r theta^2.
                assert!((p.tangent.norm() - path.length()).abs() < 1e-14);
                let expect = -(p.position - c) * angle * angle;
                assert!((p.second - expect).norm() < 1e-14);
            }
            let (e1, e2) = fd_error(&path, 400, &|_| false);
            assert!(e1 < 1e-8 && e2 < 1e-7, "{e1} {e2}");
        }
    }

    #[test]
    fn through_three_points_finds_the_circle() {
        let c = Vec3::new(0.4, -0.1, 0.25);
        let r = 0.12;
        // Three points on a tilted circle, p1 between p0 and p2.
        let rot = crate::math::rot_from_rpy(0.3, -0.5, 1.1);
        let on = |phi: f64| c + rot * Vec3::new(r * phi.cos(), r * phi.sin(), 0.0);
        for (a0, a1, a2) in [(0.0, 0.7, 2.0), (0.2, 3.0, 5.5), (1.0, 0.5, -1.5)] {
            let path = Path::arc_through(on(a0), on(a1), on(a2)).unwrap();
            let Path::Arc(arc) = &path else { panic!() };
            assert!((arc.center() - c).norm() < 1e-12);
            assert!((arc.radius() - r).abs() < 1e-12);
            // a1 lies between a0 and a2, so the arc turns by |a2 - a0|.
            assert!((arc.angle() - (a2 - a0).abs()).abs() < 1e-12);
            assert!((path.point(0.0).position - on(a0)).norm() < 1e-12);
            assert!((path.point(1.0).position - on(a2)).norm() < 1e-12);
            // p1 lies on the arc: at s = angle(p0 -> p1) / angle.
            let s1 = (a1 - a0).abs() / arc.angle();
            assert!((path.point(s1).position - on(a1)).norm() < 1e-12, "{a1}");
        }
    }

    #[test]
    fn rejects_degenerate_arcs() {
        let (c, s, n) = (Vec3::zeros(), Vec3::x(), Vec3::z());
        assert_eq!(Arc::new(c, s, n, 0.0), Err(PathError::BadAngle));
        assert_eq!(Arc::new(c, s, n, 7.0), Err(PathError::BadAngle));
        assert_eq!(Arc::new(c, s, n, f64::NAN), Err(PathError::BadAngle));
        assert_eq!(Arc::new(c, c, n, 1.0), Err(PathError::ZeroRadius));
        assert_eq!(
            Arc::new(c, s, Vec3::zeros(), 1.0),
            Err(PathError::BadNormal)
        );
        assert_eq!(Arc::new(c, s, Vec3::x(), 1.0), Err(PathError::ZeroRadius));
        assert_eq!(
            Arc::new(c, Vec3::new(1.0, 0.0, 0.1), n, 1.0),
            Err(PathError::NotPerpendicular)
        );
        assert_eq!(
            Arc::new(Vec3::new(f64::NAN, 0.0, 0.0), s, n, 1.0),
            Err(PathError::NotFinite { index: 0 })
        );
        let y = Vec3::y();
        assert_eq!(Arc::through(c, s, s * 2.0), Err(PathError::Collinear));
        assert_eq!(Arc::through(c, c, y), Err(PathError::Collinear));
        assert_eq!(Arc::through(s, y, s), Err(PathError::Collinear));
    }
}
