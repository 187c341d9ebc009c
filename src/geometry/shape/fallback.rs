//! The generic parry fallback for a shape case without an exact routine.

use parry3d_f64::math::Pose;
use parry3d_f64::shape::{Capsule, Shape};

use crate::geometry::convert::{from_glam, to_glam};
use crate::geometry::exact::Proximity;
use crate::math::Vec3;

/// The generic fallback: signed distance, witnesses and normal between the
/// capsule (axis a_w-b_w, `radius` [m]) and any parry `shape` at `pose`,
/// from parry's contact query (GJK when separated, EPA when penetrating).
///
/// Accuracy: GJK/EPA converge to about 1e-5 m on curved shapes (the
/// cylinder; measured against the numeric oracle in the world tests and
/// against the exact routines in this module's tests); exact routines are
/// used wherever they exist. The penetration depth is at least the capsule
/// radius here, since the callers only come here when the axis touches the
/// shape's core.
pub(crate) fn proximity_parry(
    a_w: &Vec3,
    b_w: &Vec3,
    radius: f64,
    pose: &Pose,
    shape: &dyn Shape,
) -> Proximity {
    let capsule = Capsule::new(to_glam(a_w), to_glam(b_w), radius);
    let identity = parry3d_f64::math::Pose::IDENTITY;
    let contact = parry3d_f64::query::contact(&identity, &capsule, pose, shape, 0.0)
        .ok()
        .flatten();
    match contact {
        Some(c) => {
            let point_on_link = from_glam(c.point1);
            let axis = b_w - a_w;
            let len2 = axis.norm_squared();
            let link_param = if len2 > 0.0 {
                ((point_on_link - a_w).dot(&axis) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            Proximity {
                // The axis touches the core, so the depth is at least the
                // capsule radius; EPA can return 0 in symmetric cases.
                distance: c.dist.min(-radius),
                point_on_link,
                point_on_obstacle: from_glam(c.point2),
                // parry's normal1 points from the capsule to the obstacle.
                normal: -from_glam(c.normal1),
                link_param,
            }
        }
        // Unreachable for supported shapes (they penetrate, so parry
        // reports a contact); keep a conservative answer anyway.
        None => Proximity {
            distance: -radius,
            point_on_link: *a_w,
            point_on_obstacle: *a_w,
            normal: Vec3::z(),
            link_param: 0.0,
        },
    }
}
