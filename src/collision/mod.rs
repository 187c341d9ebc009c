//! Robot versus world on the links' real collision solids (their URDF
//! `<collision>` elements, [`crate::robot::LinkSolid`]): the exact signed
//! distance of every link to the obstacles, with witnesses and normals.
//! The capsules stay the bounds the planner certifies with; this is the
//! answer they bound.

pub mod exact;

pub use exact::SolidDistances;

/// Which geometry the planner certifies with (the task spec's
/// `planner.collision_model`, `--collision-model` on the CLI).
#[derive(
    Clone,
    Copy,
    Debug,
    Default,
    PartialEq,
    Eq,
    serde::Serialize,
    serde::Deserialize,
    utoipa::ToSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum CollisionModel {
    /// The links' real solids (their URDF `<collision>` elements), the
    /// capsules only as bounds; a robot without solids (a capsule file,
    /// as the xArm 7 study's) has its capsules.
    #[default]
    Exact,
    /// The links' bounding capsules alone (conservative: they contain the
    /// solids), kept for comparison.
    Capsules,
}

impl CollisionModel {
    /// Its name in the spec and on the CLI.
    pub fn name(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Capsules => "capsules",
        }
    }
}

impl std::str::FromStr for CollisionModel {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "exact" => Ok(Self::Exact),
            "capsules" => Ok(Self::Capsules),
            other => Err(format!(
                "unknown collision model '{other}' (exact or capsules)"
            )),
        }
    }
}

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

/// A link pair's distance on their solids.
#[derive(Clone, Debug, PartialEq)]
pub struct PairDistance {
    /// One link (index into `robot.links`).
    pub link_a: usize,
    /// The other link.
    pub link_b: usize,
    /// Signed distance [m], witnesses and normal of the nearest solid pair
    /// (the normal from `link_b` towards `link_a`).
    pub proximity: SolidProximity,
}

/// The link pairs (a < b, indices into `robot.links`) checked for
/// self-collision on the solids: both links have solids and the pair is
/// not disabled (`robot.disabled_pairs`: the SRDF's, else sampled).
pub fn checked_link_pairs(robot: &Robot) -> Vec<(usize, usize)> {
    let has: Vec<bool> = (0..robot.links.len())
        .map(|l| robot.solids.iter().any(|s| s.link_index == l))
        .collect();
    let disabled = |a: &str, b: &str| {
        robot
            .disabled_pairs
            .iter()
            .any(|p| (p.link1 == a && p.link2 == b) || (p.link1 == b && p.link2 == a))
    };
    let mut out = Vec::new();
    for a in 0..robot.links.len() {
        for b in a + 1..robot.links.len() {
            if has[a] && has[b] && !disabled(&robot.links[a].name, &robot.links[b].name) {
                out.push((a, b));
            }
        }
    }
    out
}

/// Every pair of `pairs` (link indices) at `q` [rad]: its distance on the
/// links' solids.
///
/// # Errors
/// `q` has the wrong length or a value that is not finite.
pub fn pair_distances(
    robot: &Robot,
    pairs: &[(usize, usize)],
    q: &[f64],
) -> Result<Vec<PairDistance>, KinematicsError> {
    let frames = robot.forward_kinematics(q)?;
    let solids_of = |l: usize| robot.solids.iter().filter(move |s| s.link_index == l);
    Ok(pairs
        .iter()
        .filter_map(|&(a, b)| {
            let mut best: Option<SolidProximity> = None;
            for sa in solids_of(a) {
                let pa = frames[sa.frame] * sa.pose_frame_link;
                for sb in solids_of(b) {
                    let pb = frames[sb.frame] * sb.pose_frame_link;
                    let p = sa.solid.proximity_to_solid(&pa, &sb.solid, &pb);
                    if best.is_none_or(|x| p.distance < x.distance) {
                        best = Some(p);
                    }
                }
            }
            best.map(|proximity| PairDistance {
                link_a: a,
                link_b: b,
                proximity,
            })
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{NoMeshes, RobotDescription};
    use crate::task::spec::ObstacleSpec;

    fn fixture(name: &str) -> std::path::PathBuf {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/coal")
            .join(name)
    }

    /// A chain of boxes and cylinders (tests/fixtures/coal) against Coal
    /// 3.0.3 on the same shapes, at q = 0 and 300 random configurations:
    /// every non-adjacent link pair's and every link-obstacle signed
    /// distance, and which configurations are free.
    #[test]
    fn primitive_chain_distances_and_free_configurations_equal_coal() {
        let urdf = std::fs::read_to_string(fixture("primitive_chain.urdf")).unwrap();
        let data: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(fixture("primitive_chain_coal.json")).unwrap(),
        )
        .unwrap();
        let robot = Robot::load(&RobotDescription::new(&urdf, "base", "l6"), &NoMeshes).unwrap();
        let specs: Vec<ObstacleSpec> = serde_json::from_value(data["obstacles"].clone()).unwrap();
        let world = crate::task::world_from_specs(&specs, &crate::task::Limits::default()).unwrap();
        let index = |name: &str| robot.links.iter().position(|l| l.name == name).unwrap();
        let pairs: Vec<(usize, usize)> = data["checked_pairs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| (index(p[0].as_str().unwrap()), index(p[1].as_str().unwrap())))
            .collect();
        let (mut apart, mut deep) = (0.0_f64, 0.0_f64);
        let (mut free_ours, mut free_coal, mut agree) = (0, 0, 0);
        let capsule_model = crate::plan::ValidatorOptions {
            collision_model: CollisionModel::Capsules,
            ..Default::default()
        };
        let mut capsules = crate::plan::MotionValidator::new(&robot, &world, capsule_model);
        let mut exact = crate::plan::MotionValidator::new(&robot, &world, Default::default());
        let mut free_exact = 0;
        let mut free_capsules = 0;
        let configurations = data["configurations"].as_array().unwrap();
        for c in configurations {
            let q: Vec<f64> = c["q"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let mut free = true;
            for d in pair_distances(&robot, &pairs, &q).unwrap() {
                let key = format!(
                    "{}/{}",
                    robot.links[d.link_a].name, robot.links[d.link_b].name
                );
                let coal = c["pair_distance"][&key].as_f64().unwrap();
                let diff = (d.proximity.distance - coal).abs();
                if coal > 0.0 {
                    apart = apart.max(diff)
                } else {
                    deep = deep.max(diff)
                }
                free &= d.proximity.distance > 0.0;
            }
            for d in link_distances(&robot, &world, &q).unwrap() {
                for o in 0..world.len() {
                    let key = format!("{}/{}", d.link, world.name(ObstacleId(o)));
                    let coal = c["obstacle_distance"][&key].as_f64().unwrap();
                    let s = robot.solids.iter().filter(|s| s.link == d.link);
                    let frames = robot.forward_kinematics(&q).unwrap();
                    let ours = s
                        .map(|s| {
                            s.solid
                                .proximity_to(
                                    &(frames[s.frame] * s.pose_frame_link),
                                    &world.obstacles()[o],
                                )
                                .distance
                        })
                        .fold(f64::INFINITY, f64::min);
                    let diff = (ours - coal).abs();
                    if coal > 0.0 {
                        apart = apart.max(diff)
                    } else {
                        deep = deep.max(diff)
                    }
                    free &= ours > 0.0;
                }
            }
            let coal_free = c["free"].as_bool().unwrap();
            // The capsules bound the solids: free for them is free.
            let capsule_free = capsules.clearance(&q) > 0.0;
            assert!(
                !capsule_free || coal_free,
                "capsules free where the shapes touch: {q:?}"
            );
            free_capsules += usize::from(capsule_free);
            // The validator's exact model: the same verdict as Coal, but for
            // a configuration within the error bound of a contact.
            let exact_free = exact.clearance(&q) > 0.0;
            assert!(
                !exact_free || coal_free,
                "exact free where the shapes touch: {q:?}"
            );
            free_exact += usize::from(exact_free);
            free_ours += usize::from(free);
            free_coal += usize::from(coal_free);
            agree += usize::from(free == coal_free);
        }
        println!(
            "{} configurations: free {free_ours} (Coal {free_coal}, the validator's exact model {free_exact}, the capsules {free_capsules}), the same verdict in {agree}; |ours - Coal| <= {apart:.1e} m apart, {deep:.1e} m penetrating",
            configurations.len()
        );
        assert_eq!(agree, configurations.len());
        assert_eq!(free_exact, free_coal);
        // parry's GJK on a cylinder (a curved support map) stops about 1e-5 m
        // from the exact distance; Coal's default tolerance is 1.4e-6 m.
        assert!(apart <= 2e-5, "{apart}");
        assert!(deep <= 1e-4, "{deep}");
        // q = 0, whose shapes are apart, is free.
        assert!(configurations[0]["free"].as_bool().unwrap());
        // The pairs nullpath disables itself (adjacent, and never or always
        // in contact, sampled on the shapes): only the adjacent ones here.
        assert!(robot.disabled_pairs.iter().all(|p| p.reason == "Adjacent"));
        println!(
            "disabled pairs sampled on the shapes: {:?}",
            robot
                .disabled_pairs
                .iter()
                .map(|p| format!("{}/{} {}", p.link1, p.link2, p.reason))
                .collect::<Vec<_>>()
        );
    }
}
