//! Capsule obstacles: a segment core inflated by the radius (closed-form
//! segment-segment distance in [`crate::geometry::exact`]).

use parry3d_f64::shape::{Capsule, SharedShape};

use super::{in_domain, positive, Collider, GeometryError, ObstacleShape, Outline, Placed};
use crate::geometry::convert::to_glam;
use crate::geometry::exact::Core;
use crate::math::{Rot3, Vec3};

/// Checked capsule (axis endpoints [m], radius [m]).
pub(super) fn validated(
    index: usize,
    from: &Vec3,
    to: &Vec3,
    radius: f64,
) -> Result<ObstacleShape, GeometryError> {
    let bad_vec = |what| Err(GeometryError::BadVector { index, what });
    if !in_domain(from) {
        return bad_vec("from");
    }
    if !in_domain(to) {
        return bad_vec("to");
    }
    if !positive(radius) {
        return Err(GeometryError::BadSize {
            index,
            what: "radius",
        });
    }
    Ok(ObstacleShape::Capsule {
        from: *from,
        to: *to,
        radius,
    })
}

/// The placed geometry: a segment core with the capsule's radius.
pub(super) fn placed(from: &Vec3, to: &Vec3, radius: f64) -> Placed {
    Placed::Core(Core::Segment { a: *from, b: *to }, radius)
}

/// parry capsule in world coordinates (identity pose).
pub(super) fn collider(from: &Vec3, to: &Vec3, radius: f64) -> Collider {
    (
        SharedShape::new(Capsule::new(to_glam(from), to_glam(to), radius)),
        Rot3::identity(),
        Vec3::zeros(),
    )
}

/// Kind tag and parameters for the canonical order.
pub(super) fn bits(from: &Vec3, to: &Vec3, radius: f64, put: &mut impl FnMut(u64, &[f64])) {
    put(2, &[from.x, from.y, from.z, to.x, to.y, to.z, radius]);
}

/// Ball around the capsule.
pub(super) fn bounding_ball(from: &Vec3, to: &Vec3, radius: f64) -> (Vec3, f64) {
    ((from + to) / 2.0, (to - from).norm() / 2.0 + radius)
}

/// Outline: a stadium in every view.
pub(super) fn outline(from: &Vec3, to: &Vec3, radius: f64) -> Outline {
    Outline::Capsule {
        from: *from,
        to: *to,
        radius,
    }
}
