//! Box obstacles: a solid oriented box core (distance to a capsule by a
//! converged 1-D convex minimisation in [`crate::geometry::exact`]).

use parry3d_f64::shape::{Cuboid, SharedShape};

use super::{in_domain, positive, Collider, GeometryError, ObstacleShape, Outline, Placed};
use crate::geometry::convert::to_glam;
use crate::geometry::exact::Core;
use crate::math::{Rot3, Vec3};

/// Checked box (centre [m], half extents [m], rotation box -> world).
pub(super) fn validated(
    index: usize,
    center: &Vec3,
    half_extents: &Vec3,
    rotation: &Rot3,
) -> Result<ObstacleShape, GeometryError> {
    if !in_domain(center) {
        return Err(GeometryError::BadVector {
            index,
            what: "center",
        });
    }
    if !half_extents.iter().all(|h| positive(*h)) {
        return Err(GeometryError::BadSize {
            index,
            what: "half_extents",
        });
    }
    if !rotation.matrix().iter().all(|v| v.is_finite()) {
        return Err(GeometryError::BadVector { index, what: "rpy" });
    }
    Ok(ObstacleShape::Box {
        center: *center,
        half_extents: *half_extents,
        rotation: *rotation,
    })
}

/// The placed geometry: a solid core, radius 0.
pub(super) fn placed(center: &Vec3, half_extents: &Vec3, rotation: &Rot3) -> Placed {
    Placed::Core(
        Core::Cuboid {
            center: *center,
            rotation: *rotation.matrix(),
            half_extents: *half_extents,
        },
        0.0,
    )
}

/// parry cuboid at the box's pose.
pub(super) fn collider(center: &Vec3, half_extents: &Vec3, rotation: &Rot3) -> Collider {
    (
        SharedShape::new(Cuboid::new(to_glam(half_extents))),
        *rotation,
        *center,
    )
}

/// Kind tag and parameters for the canonical order.
pub(super) fn bits(
    center: &Vec3,
    half_extents: &Vec3,
    rotation: &Rot3,
    put: &mut impl FnMut(u64, &[f64]),
) {
    put(3, &[center.x, center.y, center.z]);
    put(3, half_extents.as_slice());
    put(3, rotation.matrix().as_slice());
}

/// Ball around the box.
pub(super) fn bounding_ball(center: &Vec3, half_extents: &Vec3) -> (Vec3, f64) {
    (*center, half_extents.norm())
}

/// The eight corners (their projected hull is the silhouette).
pub(super) fn corners(center: &Vec3, half_extents: &Vec3, rotation: &Rot3) -> Vec<Vec3> {
    let mut points = Vec::with_capacity(8);
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0, 1.0] {
                let local = Vec3::new(
                    sx * half_extents.x,
                    sy * half_extents.y,
                    sz * half_extents.z,
                );
                points.push(rotation * local + center);
            }
        }
    }
    points
}

/// Outline: the corners' hull.
pub(super) fn outline(center: &Vec3, half_extents: &Vec3, rotation: &Rot3) -> Outline {
    Outline::Hull(corners(center, half_extents, rotation))
}
