//! Exact signed distances between a link capsule and an obstacle.
//!
//! A link is a capsule: the axis segment `a`-`b` swept by a ball of radius `link_radius`.
//! Every obstacle is a convex [`Core`] swept by a ball of radius `core_radius`: a sphere is a
//! point core, a capsule a segment core, while cylinders and boxes are solid cores with radius 0.
//! Parry's generic GJK is only accurate to about 1e-5 m; the routines here are exact to about
//! 1e-12 m and allocate nothing.
//!
//! Conventions (the same as the reference data in `tests/fixtures/reference/clearance_cases.json`):
//! - SI units (metres); the signed distance is > 0 when separated and minus the penetration
//!   depth when penetrating. It equals the distance between the link axis and the core minus both
//!   radii, which is exact whenever the axis stays outside the core.
//! - The normal is a unit vector from the obstacle towards the link; it is the gradient of the
//!   signed distance with respect to a translation of the link.
//! - When the link axis touches or enters the core the depth has no simple closed form and
//!   [`distance_capsule_core`] returns `None`: the caller falls back to a GJK/EPA query.
//!
//! Point and segment cores use closed forms (segment-segment after Ericson, *Real-Time Collision
//! Detection*, 5.1.9). For cylinder and box cores the distance f(t) from a + t (b - a) to the
//! solid core is convex and C1 where positive, so its minimum is the root of the monotone
//! derivative f'(t), found by Brent's method to about 1e-15 in t: about 9 point-to-core
//! evaluations when the minimum is interior, 1 or 2 when it is at an endpoint.

use nalgebra::{Matrix3, Vector3};

type V3 = Vector3<f64>;

/// Core distances at or below this [m] count as contact (the `None` path).
pub(crate) const CONTACT_TOL: f64 = 1e-12;
/// Absolute tolerance on the root of f'(t) (t is dimensionless in [0, 1]).
const T_TOL: f64 = 1e-15;
/// Squared length [m^2] below which a segment is treated as a point.
const DEGENERATE_SQ: f64 = 1e-30;
/// Safety margin [m] subtracted by [`lower_bound_capsule_core`] against rounding.
const LB_MARGIN: f64 = 1e-12;
/// Iteration cap of the root finder (bisection alone would need about 55).
const MAX_ITER: usize = 200;

/// Convex core of an obstacle, to be inflated by a radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Core {
    /// A single point (a sphere when inflated) [m].
    Point(Vector3<f64>),
    /// The segment from `a` to `b` (a capsule when inflated) [m].
    Segment {
        /// First endpoint [m].
        a: Vector3<f64>,
        /// Second endpoint [m].
        b: Vector3<f64>,
    },
    /// Solid finite cylinder: axis unit vector, runs from center - half_height*axis to center + half_height*axis.
    Cylinder {
        /// Centre of the axis [m].
        center: Vector3<f64>,
        /// Axis direction, of unit length: the queries rely on it and do not
        /// normalise it again on every call ([`super::World`] normalises it once).
        axis: Vector3<f64>,
        /// Radius [m].
        radius: f64,
        /// Half of the length along the axis [m].
        half_height: f64,
    },
    /// Solid box: p_world = rotation * p_local + center, |p_local_i| <= half_extents_i.
    Cuboid {
        /// Centre [m].
        center: Vector3<f64>,
        /// Orthonormal rotation from box to world coordinates.
        rotation: Matrix3<f64>,
        /// Half extents along the local axes [m].
        half_extents: Vector3<f64>,
    },
}

/// Result of an exact link-obstacle distance query.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Proximity {
    /// Signed distance [m]: > 0 separated, < 0 penetrating (minus the depth).
    pub distance: f64,
    /// Witness point on the capsule surface (deepest point along the normal when penetrating) [m].
    pub point_on_link: Vector3<f64>,
    /// Witness point on the obstacle surface [m].
    pub point_on_obstacle: Vector3<f64>,
    /// Unit normal from the obstacle towards the link: moving the link along it increases the distance at rate 1.
    pub normal: Vector3<f64>,
    /// Parameter t in [0,1] of the witness on the link axis, a + t (b - a).
    pub link_param: f64,
}

/// Distance from a point to a solid core and its gradient (zero inside the core).
#[derive(Clone, Copy, Debug)]
struct CoreProj {
    dist: f64,
    normal: V3,
}

const INSIDE: CoreProj = CoreProj {
    dist: 0.0,
    normal: V3::new(0.0, 0.0, 0.0),
};

/// Exact distance from `p` to the solid cylinder (unit `axis`) with its gradient.
fn point_cylinder(p: &V3, center: &V3, axis: &V3, radius: f64, half_height: f64) -> CoreProj {
    let rel = p - center;
    let z = rel.dot(axis);
    let radial = rel - axis * z;
    let rho = radial.norm();
    // Excess beyond the caps and beyond the side wall; rho > 0 whenever drho > 0.
    let (dz, drho) = (z.abs() - half_height, rho - radius);
    let (dist, normal) = match (dz > 0.0, drho > 0.0) {
        (false, false) => return INSIDE,
        (false, true) => (drho, radial / rho),
        (true, false) => (dz, axis * 1f64.copysign(z)),
        (true, true) => {
            // hypot (slow in libm) only where the squares could overflow.
            let dist = if dz < 1e150 && drho < 1e150 {
                (dz * dz + drho * drho).sqrt()
            } else {
                dz.hypot(drho)
            };
            (dist, (axis * dz.copysign(z) + radial * (drho / rho)) / dist)
        }
    };
    CoreProj { dist, normal }
}

/// Exact distance from `p` to the solid box with its gradient, by clamping in box coordinates.
fn point_cuboid(p: &V3, center: &V3, rotation: &Matrix3<f64>, half: &V3) -> CoreProj {
    let local = rotation.tr_mul(&(p - center));
    let excess = V3::from_fn(|i, _| (local[i].abs() - half[i]).max(0.0).copysign(local[i]));
    let dist = excess.norm();
    if dist == 0.0 {
        return INSIDE;
    }
    let normal = rotation * excess / dist;
    CoreProj { dist, normal }
}

/// Closest points between two segments (Ericson, Real-Time Collision Detection 5.1.9): returns (s, t, p1, p2).
///
/// `p1 = a1 + s (b1 - a1)` and `p2 = a2 + t (b2 - a2)` with s, t in [0, 1]. Zero-length segments
/// are treated as points (which gives the closed-form point-segment distance); for parallel
/// segments one of the (non-unique) closest pairs is returned.
pub fn closest_points_segment_segment(
    a1: &Vector3<f64>,
    b1: &Vector3<f64>,
    a2: &Vector3<f64>,
    b2: &Vector3<f64>,
) -> (f64, f64, Vector3<f64>, Vector3<f64>) {
    let (d1, d2, r) = (b1 - a1, b2 - a2, a1 - a2);
    let (a, e, f) = (d1.norm_squared(), d2.norm_squared(), d2.dot(&r));
    let (s, t) = if a <= DEGENERATE_SQ && e <= DEGENERATE_SQ {
        (0.0, 0.0)
    } else if a <= DEGENERATE_SQ {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else if e <= DEGENERATE_SQ {
        ((-d1.dot(&r) / a).clamp(0.0, 1.0), 0.0)
    } else {
        let (b, c) = (d1.dot(&d2), d1.dot(&r));
        let denom = a * e - b * b;
        // Parallel segments (denom == 0): every s has a closest t, pick s = 0.
        let s = if denom > 0.0 {
            ((b * f - c * e) / denom).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let t = (b * s + f) / e;
        if t < 0.0 {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else if t > 1.0 {
            (((b - c) / a).clamp(0.0, 1.0), 1.0)
        } else {
            (s, t)
        }
    };
    (s, t, a1 + d1 * s, a2 + d2 * t)
}

/// Brent's root finder (zeroin) for `f` on [0, 1], given f(0) < 0 < f(1).
/// Returns the root and the number of evaluations of `f`.
fn brent_root<F: FnMut(f64) -> f64>(mut f: F, f0: f64, f1: f64) -> (f64, usize) {
    let (mut a, mut b, mut fa, mut fb) = (0.0_f64, 1.0_f64, f0, f1);
    let (mut c, mut fc, mut d, mut e) = (a, fa, b - a, b - a);
    let mut evals = 0;
    for _ in 0..MAX_ITER {
        if fc.abs() < fb.abs() {
            (a, b, c, fa, fb, fc) = (b, c, b, fb, fc, fb);
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * T_TOL;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol || fb == 0.0 {
            break;
        }
        let mut bisect = true;
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // Secant (a == c) or inverse quadratic interpolation.
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * xm * s, 1.0 - s)
            } else {
                let (q, r) = (fa / fc, fb / fc);
                let p = s * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0));
                (p, (q - 1.0) * (r - 1.0) * (s - 1.0))
            };
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            if 2.0 * p < 3.0 * xm * q - (tol * q).abs() && p < (0.5 * e * q).abs() {
                (e, d) = (d, p / q);
                bisect = false;
            }
        }
        if bisect {
            (d, e) = (xm, xm);
        }
        (a, fa) = (b, fb);
        b += if d.abs() > tol { d } else { tol.copysign(xm) };
        fb = f(b);
        evals += 1;
        if (fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0) {
            (c, fc, d, e) = (a, fa, b - a, b - a);
        }
    }
    (b, evals)
}

/// Minimises the convex point-to-core distance `proj` along a-b: returns the minimiser t and the
/// projection there (`None` when the segment touches or enters the core), and the evaluation count.
fn minimize_along<F>(a: &V3, b: &V3, proj: F) -> (Option<(f64, CoreProj)>, usize)
where
    F: Fn(&V3) -> CoreProj,
{
    let d = b - a;
    let at = |t: f64| proj(&(a + d * t));
    let e0 = at(0.0);
    let g0 = e0.normal.dot(&d);
    if e0.dist <= CONTACT_TOL || g0 >= 0.0 {
        return ((e0.dist > CONTACT_TOL).then_some((0.0, e0)), 1);
    }
    let e1 = at(1.0);
    let g1 = e1.normal.dot(&d);
    if e1.dist <= CONTACT_TOL || g1 <= 0.0 {
        return ((e1.dist > CONTACT_TOL).then_some((1.0, e1)), 2);
    }
    // f'(t) = grad . d is monotone; it is exactly 0 inside the core, where the minimum is 0.
    let (t, evals) = brent_root(|t| at(t).normal.dot(&d), g0, g1);
    let e = at(t);
    ((e.dist > CONTACT_TOL).then_some((t, e)), evals + 3)
}

/// Distance between the segment a-b (radius link_radius) and the core (radius core_radius).
/// Returns None only when the segment touches or enters the core (core distance <= 1e-12 or so), where the
/// penetration depth has no simple exact form: the caller then falls back to a GJK/EPA query.
pub fn distance_capsule_core(
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    link_radius: f64,
    core: &Core,
    core_radius: f64,
) -> Option<Proximity> {
    distance_capsule_core_counted(a, b, link_radius, core, core_radius).0
}

/// [`distance_capsule_core`] plus the number of point-to-core evaluations it used.
fn distance_capsule_core_counted(
    a: &V3,
    b: &V3,
    link_radius: f64,
    core: &Core,
    core_radius: f64,
) -> (Option<Proximity>, usize) {
    // Result from the axis parameter t, the core distance and the unit normal there.
    let finish = |t: f64, core_dist: f64, normal: V3| {
        let p = a + (b - a) * t;
        Proximity {
            distance: core_dist - link_radius - core_radius,
            point_on_link: p - normal * link_radius,
            point_on_obstacle: p - normal * (core_dist - core_radius),
            normal,
            link_param: t,
        }
    };
    // Point and segment cores: closed form (a point is a zero-length segment).
    let closed_form = |c: &V3, d: &V3| {
        let (t, _, p, q) = closest_points_segment_segment(a, b, c, d);
        let dist = (p - q).norm();
        (dist > CONTACT_TOL).then(|| finish(t, dist, (p - q) / dist))
    };
    let (found, evals) = match core {
        Core::Point(c) => return (closed_form(c, c), 1),
        Core::Segment { a: c, b: d } => return (closed_form(c, d), 1),
        Core::Cylinder {
            center,
            axis,
            radius,
            half_height,
        } => {
            debug_assert!(
                (axis.norm_squared() - 1.0).abs() < 1e-12,
                "unit cylinder axis"
            );
            minimize_along(a, b, |p| {
                point_cylinder(p, center, axis, *radius, *half_height)
            })
        }
        Core::Cuboid {
            center,
            rotation,
            half_extents,
        } => minimize_along(a, b, |p| point_cuboid(p, center, rotation, half_extents)),
    };
    (found.map(|(t, e)| finish(t, e.dist, e.normal)), evals)
}

/// A cheap lower bound [m] on the signed distance of [`distance_capsule_core`], also valid
/// (<= minus the penetration depth) where that returns `None`.
///
/// Point and segment cores use the closed-form core distance; a cylinder is bounded by the
/// capsule around its axis segment, a box by the capsule around its longest local axis. A margin
/// of 1e-12 m plus 1e-11 of the scale absorbs rounding.
pub fn lower_bound_capsule_core(
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    link_radius: f64,
    core: &Core,
    core_radius: f64,
) -> f64 {
    let seg_dist = |c: V3, d: V3| {
        let (_, _, p, q) = closest_points_segment_segment(a, b, &c, &d);
        (p - q).norm()
    };
    let core_lb = match core {
        Core::Point(c) => seg_dist(*c, *c),
        Core::Segment { a: c, b: d } => seg_dist(*c, *d),
        Core::Cylinder {
            center,
            axis,
            radius,
            half_height,
        } => {
            let h = axis * *half_height;
            seg_dist(center - h, center + h) - radius
        }
        Core::Cuboid {
            center,
            rotation,
            half_extents: he,
        } => {
            let i = he.imax();
            let h = rotation.column(i) * he[i];
            // From the two other extents, not |he|^2 - he_i^2: that loses
            // them entirely when he_i is 1e9 times larger.
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let others = he[j].hypot(he[k]);
            seg_dist(center - h, center + h) - others
        }
    };
    core_lb - link_radius - core_radius - lb_margin(a, b, core)
}

/// The rounding margin of [`lower_bound_capsule_core`] [m]: 1e-12 m plus
/// 1e-11 of the largest magnitude involved (a coordinate or an extent of
/// the core). The closest points of a short link and a 1e6 m axis carry
/// errors near 1e-13 of that scale (found by the property test over the
/// whole domain: 8.5e-8 m at 4e5 m), far above a fixed 1e-12 m.
#[inline]
fn lb_margin(a: &V3, b: &V3, core: &Core) -> f64 {
    let core_scale = match core {
        Core::Point(c) => c.amax(),
        Core::Segment { a, b } => a.amax().max(b.amax()),
        Core::Cylinder {
            center,
            half_height,
            radius,
            ..
        } => center.amax() + half_height + radius,
        Core::Cuboid {
            center,
            half_extents,
            ..
        } => center.amax() + half_extents.amax(),
    };
    LB_MARGIN + 1e-11 * a.amax().max(b.amax()).max(core_scale)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;
    use serde_json::Value;

    const KINDS: [&str; 3] = ["capsule_cylinder", "capsule_capsule", "capsule_sphere"];
    const SQRT2: f64 = std::f64::consts::SQRT_2;

    /// A box 1e9 times longer than wide (found by the property test over
    /// the whole domain): its lower bound stays below the exact distance.
    /// It took its width from |he|^2 - he_max^2, which was 0 there.
    #[test]
    fn box_lower_bound_holds_for_needle_boxes() {
        let rotation = Rotation3::from_euler_angles(0.3, -1.1, 2.0).into_inner();
        let core = Core::Cuboid {
            center: V3::new(0.4, 0.0, 0.4),
            rotation,
            half_extents: V3::new(4.2e-4, 1.1e-5, 4.07e5),
        };
        let mut rng = crate::math::Lcg::new(3);
        for _ in 0..2000 {
            let a = V3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(0.0, 1.0),
            );
            let b = a + V3::new(
                rng.uniform(-0.3, 0.3),
                rng.uniform(-0.3, 0.3),
                rng.uniform(-0.3, 0.3),
            );
            let lb = lower_bound_capsule_core(&a, &b, 0.063, &core, 0.0);
            if let Some(p) = distance_capsule_core(&a, &b, 0.063, &core, 0.0) {
                assert!(lb <= p.distance, "{lb} > {}", p.distance);
            }
        }
    }

    use crate::test_support::json_vec3 as v3;

    fn reference() -> Value {
        crate::test_support::read_json(&crate::test_support::reference_path("clearance_cases.json"))
    }

    fn num(v: &Value) -> f64 {
        v.as_f64().unwrap()
    }

    fn cylinder(center: V3, axis: V3, radius: f64, half_height: f64) -> Core {
        Core::Cylinder {
            center,
            axis: axis.normalize(),
            radius,
            half_height,
        }
    }

    fn cuboid(center: V3, rotation: Matrix3<f64>, half_extents: V3) -> Core {
        Core::Cuboid {
            center,
            rotation,
            half_extents,
        }
    }

    /// (a, b, link radius, core, core radius) of one oracle case.
    fn case(c: &Value) -> (V3, V3, f64, Core, f64) {
        let (cy, c2, sp) = (&c["cylinder"], &c["capsule2"], &c["sphere"]);
        let (core, rc) = if cy.is_object() {
            let (r, h) = (num(&cy["radius"]), num(&cy["half_height"]));
            (cylinder(v3(&cy["center"]), v3(&cy["axis"]), r, h), 0.0)
        } else if c2.is_object() {
            let (a, b) = (v3(&c2["a"]), v3(&c2["b"]));
            (Core::Segment { a, b }, num(&c2["radius"]))
        } else {
            (Core::Point(v3(&sp["center"])), num(&sp["radius"]))
        };
        let cap = &c["capsule"];
        (v3(&cap["a"]), v3(&cap["b"]), num(&cap["radius"]), core, rc)
    }

    #[test]
    fn oracle_distances_normals_and_witnesses() {
        let data = reference();
        for kind in KINDS {
            let mut err = [0.0f64; 4]; // distance, normal, witness points, link_param
            let (mut checked, mut wrongly_none) = (0, 0);
            for c in data[kind].as_array().unwrap() {
                let (a, b, r, core, rc) = case(c);
                let got = distance_capsule_core(&a, &b, r, &core, rc);
                if !c["exact"].as_bool().unwrap() {
                    assert!(got.is_none(), "{}: the axis enters the core", c["id"]);
                    continue;
                }
                let Some(p) = got else {
                    wrongly_none += usize::from(num(&c["distance"]) + r + rc > 0.0);
                    continue;
                };
                checked += 1;
                err[0] = err[0].max((p.distance - num(&c["distance"])).abs());
                err[1] = err[1].max((p.normal - v3(&c["normal"])).amax());
                assert!((p.normal.norm() - 1.0).abs() < 1e-14);
                let gap = p.point_on_link - p.point_on_obstacle - p.normal * p.distance;
                assert!(gap.amax() < 1e-14);
                if c["witness_unique"].as_bool().unwrap() {
                    let on_link = (p.point_on_link - v3(&c["point_on_capsule"])).amax();
                    let on_obstacle = (p.point_on_obstacle - v3(&c["point_on_other"])).amax();
                    err[2] = err[2].max(on_link).max(on_obstacle);
                    err[3] = err[3].max((p.link_param - num(&c["capsule_param"])).abs());
                }
            }
            println!(
                "{kind}: {checked} checked; max abs error: distance {:.2e}, normal {:.2e}, \
                 witness {:.2e}, link_param {:.2e}",
                err[0], err[1], err[2], err[3]
            );
            assert_eq!(
                wrongly_none, 0,
                "{kind}: None with a positive core distance"
            );
            assert!(err[0] <= 1e-9 && err[1] <= 1e-9 && err[2] <= 1e-9 && err[3] <= 1e-7);
        }
    }

    #[test]
    fn oracle_lower_bound_and_evaluation_count() {
        let data = reference();
        for kind in KINDS {
            for c in data[kind].as_array().unwrap() {
                let (a, b, r, core, rc) = case(c);
                let lb = lower_bound_capsule_core(&a, &b, r, &core, rc);
                let want = c["distance"].as_f64().or(c["distance_numeric"].as_f64());
                assert!(lb <= want.unwrap(), "{}: bound {lb} > {want:?}", c["id"]);
                let got = distance_capsule_core(&a, &b, r, &core, rc);
                assert!(got.is_none_or(|p| lb <= p.distance), "{}", c["id"]);
            }
        }
        let cases = data["capsule_cylinder"].as_array().unwrap();
        let (mut evals, mut worst, mut interior) = (0, 0, [0; 2]);
        for c in cases {
            let (a, b, r, core, rc) = case(c);
            let n = distance_capsule_core_counted(&a, &b, r, &core, rc).1;
            (evals, worst) = (evals + n, worst.max(n));
            if n > 2 {
                interior = [interior[0] + 1, interior[1] + n];
            }
        }
        let mean = evals as f64 / cases.len() as f64;
        let mean_interior = interior[1] as f64 / interior[0] as f64;
        println!(
            "capsule_cylinder: mean {mean:.2} point-core evaluations (max {worst}); \
             {mean_interior:.2} over the {} cases that ran the root finder",
            interior[0]
        );
        assert!(mean <= 30.0 && mean_interior <= 30.0);
    }

    /// Small deterministic LCG (Knuth's MMIX constants).
    struct Lcg(u64);

    impl Lcg {
        fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            const MUL: u64 = 6364136223846793005;
            const INC: u64 = 1442695040888963407;
            self.0 = self.0.wrapping_mul(MUL).wrapping_add(INC);
            lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
        }
        fn vec(&mut self, lo: f64, hi: f64) -> V3 {
            V3::from_fn(|_, _| self.uniform(lo, hi))
        }
        /// A random box: (center, rotation, half extents).
        fn cuboid(&mut self) -> (V3, Matrix3<f64>, V3) {
            let (center, scaled_axis) = (self.vec(-0.5, 0.5), self.vec(-3.0, 3.0));
            let rotation = Rotation3::from_scaled_axis(scaled_axis).into_inner();
            (center, rotation, self.vec(0.02, 0.3))
        }
        /// A random link (a, b, radius) and a random core of the given kind with its radius.
        fn case(&mut self, kind: usize) -> (V3, V3, f64, Core, f64) {
            let a = self.vec(-0.5, 0.5);
            let b = a + self.vec(-0.4, 0.4);
            let r = self.uniform(0.01, 0.06);
            let c = self.vec(-0.5, 0.5);
            let core = match kind {
                0 => Core::Point(c),
                1 => {
                    let d = c + self.vec(-0.4, 0.4);
                    Core::Segment { a: c, b: d }
                }
                2 => {
                    let axis = self.vec(-1.0, 1.0).normalize();
                    let (radius, h) = (self.uniform(0.02, 0.2), self.uniform(0.05, 0.5));
                    cylinder(c, axis, radius, h)
                }
                _ => {
                    let (center, rotation, half) = self.cuboid();
                    cuboid(center, rotation, half)
                }
            };
            (a, b, r, core, if kind < 2 { 0.03 } else { 0.0 })
        }
    }

    #[test]
    fn normal_is_gradient_and_bound_holds() {
        let (mut rng, h) = (Lcg(12345), 1e-6);
        let (mut checked, mut worst) = ([0; 4], 0.0f64);
        for i in 0..1600 {
            let kind = i % 4;
            let (a, b, r, core, rc) = rng.case(kind);
            let lb = lower_bound_capsule_core(&a, &b, r, &core, rc);
            let Some(p) = distance_capsule_core(&a, &b, r, &core, rc) else {
                assert!(lb <= -r - rc);
                continue;
            };
            assert!(lb <= p.distance);
            if checked[kind] >= 100 || p.distance + r + rc < 1e-3 {
                continue;
            }
            checked[kind] += 1;
            for k in 0..3 {
                let e = V3::ith(k, h);
                let dist = |s: f64| {
                    let moved = distance_capsule_core(&(a + e * s), &(b + e * s), r, &core, rc);
                    moved.unwrap().distance
                };
                worst = worst.max(((dist(1.0) - dist(-1.0)) / (2.0 * h) - p.normal[k]).abs());
            }
        }
        println!("central differences: cases per core {checked:?}, max |fd - normal| {worst:.2e}");
        assert!(checked.iter().all(|&n| n == 100) && worst <= 1e-6);
    }

    #[test]
    fn cuboid_matches_dense_sampling() {
        let mut rng = Lcg(777);
        let n = 20_000;
        let (mut some, mut none, mut worst) = (0, 0, 0.0f64);
        for _ in 0..200 {
            let (a, b) = (rng.vec(-0.5, 0.5), rng.vec(-0.5, 0.5));
            let (c, rot, half) = rng.cuboid();
            let core = cuboid(c, rot, half);
            // Point-box distance written independently: projections on the box's axes.
            let point_box = |p: V3| {
                let excess = |i: usize| (rot.column(i).dot(&(p - c)).abs() - half[i]).max(0.0);
                (0..3).map(|i| excess(i).powi(2)).sum::<f64>().sqrt()
            };
            let sampled = (0..=n)
                .map(|i| point_box(a + (b - a) * (i as f64 / n as f64)))
                .fold(f64::INFINITY, f64::min);
            if let Some(p) = distance_capsule_core(&a, &b, 0.0, &core, 0.0) {
                assert!(p.distance <= sampled + 1e-12, "{} > {sampled}", p.distance);
                (some, worst) = (some + 1, worst.max(sampled - p.distance));
            } else {
                assert!(sampled <= (b - a).norm() / n as f64);
                none += 1;
            }
        }
        println!("cuboid vs sampling: {some} separated, {none} None, max gap {worst:.2e}");
        assert!(worst <= 1e-6 && some > 50 && none > 5);
    }

    /// Query for a link of radius 0.1 along [a, b]; `None` when its axis enters the core.
    fn link(core: &Core, [a, b]: [[f64; 3]; 2]) -> Option<Proximity> {
        distance_capsule_core(&a.into(), &b.into(), 0.1, core, 0.0)
    }

    /// Asserts the distance and the normal (normalised here) of a separated case.
    fn expect(p: Option<Proximity>, dist: f64, n: [f64; 3]) -> Proximity {
        let p = p.expect("separated");
        let normal_err = (p.normal - V3::from(n).normalize()).amax();
        let ok = (p.distance - dist).abs() < 1e-14 && normal_err < 1e-14;
        assert!(ok, "{p:?}: expected {dist}, {n:?}");
        p
    }

    /// Asserts the link parameter and the witness on the obstacle.
    fn witness(p: Proximity, t: f64, q: [f64; 3]) {
        let q_err = (p.point_on_obstacle - V3::from(q)).amax();
        let ok = (p.link_param - t).abs() < 1e-12 && q_err < 1e-14;
        assert!(ok, "{p:?}: expected t = {t}, {q:?}");
    }

    #[test]
    fn cuboid_hand_cases() {
        let (id, one, z) = (Matrix3::identity(), V3::repeat(1.0), [0.0, 0.0, 1.0]);
        let slab = cuboid(V3::zeros(), id, V3::new(1.0, 2.0, 3.0));
        // Parallel above the top face (an interval of minimisers), then tilted above it.
        expect(link(&slab, [[-5.0, 0.5, 4.0], [5.0, 0.5, 4.0]]), 0.9, z);
        let p = link(&slab, [[0.5, 0.0, 3.5], [0.0, 0.0, 5.0]]);
        witness(expect(p, 0.4, z), 0.0, [0.5, 0.0, 3.0]);
        // Parallel to an edge; near a corner from an endpoint and from the interior.
        let cube = cuboid(V3::zeros(), id, one);
        let p = link(&cube, [[2.0, 2.0, -0.5], [2.0, 2.0, 0.5]]);
        expect(p, SQRT2 - 0.1, [1.0, 1.0, 0.0]);
        let d3 = 3f64.sqrt() - 0.1;
        let p = link(&cube, [[2.0, 2.0, 2.0], [3.0, 3.0, 5.0]]);
        witness(expect(p, d3, [1.0; 3]), 0.0, [1.0; 3]);
        let p = link(&cube, [[3.0, 1.0, 2.0], [1.0, 3.0, 2.0]]);
        witness(expect(p, d3, [1.0; 3]), 0.5, [1.0; 3]);
        // Rotated by 45 degrees about z: the vertical edge at x = sqrt(2) faces the link.
        let rot = Rotation3::from_axis_angle(&V3::z_axis(), std::f64::consts::FRAC_PI_4);
        let diamond = cuboid(V3::zeros(), rot.into_inner(), one);
        let p = link(&diamond, [[3.0, -1.0, 0.0], [3.0, 1.0, 0.0]]);
        let p = expect(p, 2.9 - SQRT2, [1.0, 0.0, 0.0]);
        witness(p, 0.5, [SQRT2, 0.0, 0.0]);
        // Through the box, and starting inside it.
        assert!(link(&cube, [[-2.0, 0.1, 0.2], [2.0, 0.3, 0.1]]).is_none());
        assert!(link(&cube, [[0.5, 0.5, 0.5], [3.0, 3.0, 3.0]]).is_none());
    }

    #[test]
    fn cylinder_and_degenerate_hand_cases() {
        let cyl = cylinder(V3::zeros(), V3::z(), 0.5, 1.0);
        let (x, z) = ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
        // Parallel to the axis beside the side wall (longer than the cylinder), parallel to a cap.
        expect(link(&cyl, [[2.0, 0.0, -3.0], [2.0, 0.0, 3.0]]), 1.4, x);
        expect(link(&cyl, [[-0.3, -5.0, 1.5], [0.2, 5.0, 1.5]]), 0.4, z);
        // A zero-length link near the rim; points on the axis inside the cylinder.
        let p = link(&cyl, [[1.5, 0.0, 2.0], [1.5, 0.0, 2.0]]);
        let p = expect(p, SQRT2 - 0.1, [1.0, 0.0, 1.0]);
        witness(p, 0.0, [0.5, 0.0, 1.0]);
        assert!(link(&cyl, [[0.0, 0.0, 0.3], [0.0, 0.0, 0.3]]).is_none());
        assert!(link(&cyl, [[0.0, 0.0, -3.0], [0.0, 0.0, 3.0]]).is_none());
        // Degenerate point and segment cores, and parallel segments.
        let point = Core::Point(V3::new(0.0, 3.0, 4.0));
        expect(link(&point, [[0.0; 3], [0.0; 3]]), 4.9, [0.0, -0.6, -0.8]);
        let (a, b) = (V3::x(), V3::x());
        let p = link(&Core::Segment { a, b }, [[0.0, -1.0, 0.0], [0.0, 1.0, 0.0]]);
        witness(expect(p, 0.9, [-1.0, 0.0, 0.0]), 0.5, [1.0, 0.0, 0.0]);
        let (a, b) = (V3::new(1.0, 0.0, 0.5), V3::new(1.0, 0.0, 5.0));
        let p = link(&Core::Segment { a, b }, [[0.0; 3], [0.0, 0.0, 2.0]]);
        expect(p, 0.9, [-1.0, 0.0, 0.0]);
    }
}
