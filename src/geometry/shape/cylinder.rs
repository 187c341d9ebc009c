//! Cylinder obstacles: a solid cylinder core (distance to a capsule by a
//! converged 1-D convex minimisation in [`crate::geometry::exact`]).

use parry3d_f64::shape::{Cylinder, SharedShape};

use super::{
    in_domain, positive, unit_vector, Collider, GeometryError, ObstacleShape, Outline, Placed,
};
use crate::geometry::exact::Core;
use crate::math::{Rot3, Vec3};

/// Points on each rim of the outline.
const RIM_POINTS: usize = 72;

/// Checked cylinder; the axis is normalised once here.
pub(super) fn validated(
    index: usize,
    center: &Vec3,
    axis: &Vec3,
    radius: f64,
    height: f64,
) -> Result<ObstacleShape, GeometryError> {
    let bad_size = |what| Err(GeometryError::BadSize { index, what });
    if !in_domain(center) {
        return Err(GeometryError::BadVector {
            index,
            what: "center",
        });
    }
    let Some(unit) = unit_vector(axis) else {
        return Err(GeometryError::BadVector {
            index,
            what: "axis",
        });
    };
    if !positive(radius) {
        return bad_size("radius");
    }
    if !positive(height) {
        return bad_size("height");
    }
    Ok(ObstacleShape::Cylinder {
        center: *center,
        axis: unit,
        radius,
        height,
    })
}

/// The placed geometry: a solid core, radius 0.
pub(super) fn placed(center: &Vec3, axis: &Vec3, radius: f64, height: f64) -> Placed {
    Placed::Core(
        Core::Cylinder {
            center: *center,
            axis: *axis,
            radius,
            half_height: height / 2.0,
        },
        0.0,
    )
}

/// parry cylinder (it runs along its local y axis) rotated onto the axis.
pub(super) fn collider(center: &Vec3, axis: &Vec3, radius: f64, height: f64) -> Collider {
    let rot = Rot3::rotation_between(&Vec3::y(), axis)
        .unwrap_or_else(|| Rot3::from_axis_angle(&Vec3::x_axis(), std::f64::consts::PI));
    (
        SharedShape::new(Cylinder::new(height / 2.0, radius)),
        rot,
        *center,
    )
}

/// Kind tag and parameters for the canonical order.
pub(super) fn bits(
    center: &Vec3,
    axis: &Vec3,
    radius: f64,
    height: f64,
    put: &mut impl FnMut(u64, &[f64]),
) {
    put(
        0,
        &[
            center.x, center.y, center.z, axis.x, axis.y, axis.z, radius, height,
        ],
    );
}

/// Ball around the cylinder.
pub(super) fn bounding_ball(center: &Vec3, radius: f64, height: f64) -> (Vec3, f64) {
    (*center, radius.hypot(height / 2.0))
}

/// Outline: the two rims (their projected hull is the silhouette).
pub(super) fn outline(center: &Vec3, axis: &Vec3, radius: f64, height: f64) -> Outline {
    let n = axis.norm();
    let axis = if n > 1e-12 { axis / n } else { Vec3::z() };
    let (u, v) = super::basis(&axis);
    let mut points = Vec::with_capacity(2 * RIM_POINTS);
    for end in [-0.5, 0.5] {
        let c = center + axis * (end * height);
        for k in 0..RIM_POINTS {
            let th = std::f64::consts::TAU * k as f64 / RIM_POINTS as f64;
            points.push(c + (u * th.cos() + v * th.sin()) * radius);
        }
    }
    Outline::Hull(points)
}
