//! Robot versus world on the links' real collision solids (their URDF
//! `<collision>` elements, [`crate::robot::LinkSolid`]): the exact signed
//! distance of every link to the obstacles, with witnesses and normals.
//! The capsules stay the bounds the planner certifies with; this is the
//! answer they bound.

use crate::geometry::solid::SolidProximity;
use crate::geometry::{ObstacleId, World};
use crate::robot::{KinematicsError, Robot};

/// A link's smallest distance to the obstacles, on its real solids.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkDistance {
    /// The link.
    pub link: String,
    /// The nearest obstacle.
    pub obstacle: ObstacleId,
    /// Signed distance [m] (negative: penetration depth), witnesses and
    /// normal of the nearest solid-obstacle pair.
    pub proximity: SolidProximity,
}

/// For every link with collision solids, its nearest obstacle at `q`
/// [rad] (obstacles at their spec poses), in the order of `robot.links`.
///
/// # Errors
/// `q` has the wrong length or a value that is not finite.
pub fn link_distances(
    robot: &Robot,
    world: &World,
    q: &[f64],
) -> Result<Vec<LinkDistance>, KinematicsError> {
    let frames = robot.forward_kinematics(q)?;
    let mut out: Vec<LinkDistance> = Vec::new();
    for s in &robot.solids {
        let pose_w_link = frames[s.frame] * s.pose_frame_link;
        for (o, obstacle) in world.obstacles().iter().enumerate() {
            let p = s.solid.proximity_to(&pose_w_link, obstacle);
            match out.iter_mut().find(|d| d.link == s.link) {
                Some(d) if p.distance < d.proximity.distance => {
                    d.obstacle = ObstacleId(o);
                    d.proximity = p;
                }
                Some(_) => {}
                None => out.push(LinkDistance {
                    link: s.link.clone(),
                    obstacle: ObstacleId(o),
                    proximity: p,
                }),
            }
        }
    }
    Ok(out)
}
