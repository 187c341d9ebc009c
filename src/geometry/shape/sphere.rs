//! Sphere obstacles: a point core inflated by the radius (closed-form
//! distance to a capsule in [`crate::geometry::exact`]).

use parry3d_f64::shape::{Ball, SharedShape};

use super::{in_domain, positive, Collider, GeometryError, ObstacleShape, Outline, Placed};
use crate::geometry::exact::Core;
use crate::math::{Rot3, Vec3};

/// Checked sphere (centre [m], radius [m]).
pub(super) fn validated(
    index: usize,
    center: &Vec3,
    radius: f64,
) -> Result<ObstacleShape, GeometryError> {
    if !in_domain(center) {
        return Err(GeometryError::BadVector {
            index,
            what: "center",
        });
    }
    if !positive(radius) {
        return Err(GeometryError::BadSize {
            index,
            what: "radius",
        });
    }
    Ok(ObstacleShape::Sphere {
        center: *center,
        radius,
    })
}

/// The placed geometry: a point core with the sphere's radius.
pub(super) fn placed(center: &Vec3, radius: f64) -> Placed {
    Placed::Core(Core::Point(*center), radius)
}

/// parry ball at the centre.
pub(super) fn collider(center: &Vec3, radius: f64) -> Collider {
    (
        SharedShape::new(Ball::new(radius)),
        Rot3::identity(),
        *center,
    )
}

/// Kind tag and parameters for the canonical order.
pub(super) fn bits(center: &Vec3, radius: f64, put: &mut impl FnMut(u64, &[f64])) {
    put(1, &[center.x, center.y, center.z, radius]);
}

/// Ball around the sphere: itself.
pub(super) fn bounding_ball(center: &Vec3, radius: f64) -> (Vec3, f64) {
    (*center, radius)
}

/// Outline: a circle in every view.
pub(super) fn outline(center: &Vec3, radius: f64) -> Outline {
    Outline::Ball {
        center: *center,
        radius,
    }
}
