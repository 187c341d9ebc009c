//! The built-in robots, each built once on first use and shared (`Arc`):
//! `xarm7` (bare chain, capsule file, sampled disabled pairs) and `panda`
//! (URDF + SRDF + collision meshes, capsules fitted to the meshes); the
//! registry of robots registered at run time under a content-derived id;
//! and [`RobotResolver`], how a `robot` name or id is looked up.

use std::collections::{BTreeMap, HashMap};
use std::sync::{Arc, OnceLock, RwLock};

use super::collision::MeshMap;
use super::{Robot, RobotDescription};

/// The embedded UFACTORY xArm 7 URDF (bare chain, exact right angles).
pub const XARM7_URDF: &str = include_str!("../../assets/robots/xarm7.urdf");
/// The embedded xArm 7 link capsules (data file beside the URDF).
pub const XARM7_CAPSULES: &str = include_str!("../../assets/robots/xarm7.capsules.json");
/// The embedded Franka Emika Panda URDF (assets/robots/panda, Apache-2.0).
pub const PANDA_URDF: &str = include_str!("../../assets/robots/panda/panda.urdf");
/// The Panda's SRDF (disabled pairs, named states).
pub const PANDA_SRDF: &str = include_str!("../../assets/robots/panda/panda.srdf");

macro_rules! panda_meshes {
    ($($name:literal),*) => {
        &[$((concat!("meshes/collision/", $name), include_bytes!(concat!("../../assets/robots/panda/meshes/collision/", $name)) as &[u8])),*]
    };
}

/// The Panda's collision meshes, by their URDF filename.
const PANDA_MESHES: &[(&str, &[u8])] = panda_meshes!(
    "link0.obj",
    "link1.obj",
    "link2.obj",
    "link3.obj",
    "link4.obj",
    "link5.obj",
    "link6.obj",
    "link7.obj",
    "hand.obj",
    "finger.obj"
);

/// Names of the built-in robots, for `robot: "<name>"` in a task spec.
pub const BUILTIN_ROBOTS: &[&str] = &["xarm7", "panda"];

/// The xArm 7 ready pose of the study [rad]: (0, 0.7, 0, pi/2, 0, pi/2 - 0.7, 0).
pub fn xarm7_ready_pose() -> [f64; 7] {
    let h = std::f64::consts::FRAC_PI_2;
    [0.0, 0.7, 0.0, h, 0.0, h - 0.7, 0.0]
}

fn build_xarm7() -> Robot {
    let mut robot = Robot::load(
        &RobotDescription {
            capsules_json: Some(XARM7_CAPSULES),
            ..RobotDescription::new(XARM7_URDF, "link_base", "link7")
        },
        &super::NoMeshes,
    )
    .expect("the embedded xArm 7 model is valid (tested)");
    robot.named_states = vec![("ready".into(), xarm7_ready_pose().to_vec())];
    robot
}

fn build_panda() -> Robot {
    let meshes = MeshMap(
        PANDA_MESHES
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_vec()))
            .collect::<HashMap<_, _>>(),
    );
    Robot::load(
        &RobotDescription {
            srdf: Some(PANDA_SRDF),
            ..RobotDescription::new(PANDA_URDF, "panda_link0", "panda_link8")
        },
        &meshes,
    )
    .expect("the embedded Panda model is valid (tested)")
}

/// A built-in robot by name, built on first use and shared.
pub fn builtin(name: &str) -> Option<Arc<Robot>> {
    static XARM7: OnceLock<Arc<Robot>> = OnceLock::new();
    static PANDA: OnceLock<Arc<Robot>> = OnceLock::new();
    match name {
        "xarm7" => Some(XARM7.get_or_init(|| Arc::new(build_xarm7())).clone()),
        "panda" => Some(PANDA.get_or_init(|| Arc::new(build_panda())).clone()),
        _ => None,
    }
}

/// Looks up a robot by built-in name or registered id.
pub trait RobotResolver {
    /// The robot called `name`, if there is one.
    fn named(&self, name: &str) -> Option<Arc<Robot>>;
    /// The robot built from `source` (an inline robot); a resolver may
    /// keep recent ones so that the same content is built once.
    fn inline(&self, source: &RobotSource) -> Result<Arc<Robot>, super::RobotError> {
        source.build().map(Arc::new)
    }
}

/// The built-in robots only.
#[derive(Clone, Copy, Debug, Default)]
pub struct BuiltIns;

impl RobotResolver for BuiltIns {
    fn named(&self, name: &str) -> Option<Arc<Robot>> {
        builtin(name)
    }
}

/// What a robot is registered from; its id is derived from this content.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RobotSource {
    /// URDF XML.
    pub urdf: String,
    /// SRDF XML.
    pub srdf: Option<String>,
    /// Base link.
    pub base_link: Option<String>,
    /// Tip link.
    pub tip_link: Option<String>,
    /// Mesh files by name.
    pub meshes: BTreeMap<String, Vec<u8>>,
    /// Capsule file JSON.
    pub capsules: Option<String>,
}

/// FNV-1a, 64 bits (Fowler, Noll, Vo), over length-prefixed fields.
fn fnv1a(fields: &[&[u8]]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for b in bytes {
            h ^= u64::from(*b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for f in fields {
        eat(&(f.len() as u64).to_le_bytes());
        eat(f);
    }
    h
}

impl RobotSource {
    /// The content-derived id: `r` + 16 hex digits of a 64-bit FNV-1a hash
    /// of every field (the same content gives the same id).
    pub fn id(&self) -> String {
        let opt = |o: &Option<String>| o.as_deref().unwrap_or("\u{0}").as_bytes().to_vec();
        let mut fields: Vec<Vec<u8>> = vec![
            self.urdf.as_bytes().to_vec(),
            opt(&self.srdf),
            opt(&self.base_link),
            opt(&self.tip_link),
            opt(&self.capsules),
        ];
        for (k, v) in &self.meshes {
            fields.push(k.as_bytes().to_vec());
            fields.push(v.clone());
        }
        let refs: Vec<&[u8]> = fields.iter().map(|f| f.as_slice()).collect();
        // Two passes with different seeds make the id 128 bits wide.
        let a = fnv1a(&refs);
        let mut salted = vec![&b"nullpath"[..]];
        salted.extend(refs);
        format!("r{a:016x}{:016x}", fnv1a(&salted))
    }

    /// Build the robot (meshes from the map).
    pub fn build(&self) -> Result<Robot, super::RobotError> {
        self.build_with(None)
    }

    /// Build the robot; stops with [`super::RobotError::Cancelled`] soon
    /// after `cancel` is set.
    pub fn build_with(
        &self,
        cancel: Option<&std::sync::atomic::AtomicBool>,
    ) -> Result<Robot, super::RobotError> {
        let meshes = MeshMap(self.meshes.clone().into_iter().collect());
        Robot::load(
            &RobotDescription {
                urdf: &self.urdf,
                base_link: self.base_link.as_deref(),
                tip_link: self.tip_link.as_deref(),
                srdf: self.srdf.as_deref(),
                capsules_json: self.capsules.as_deref(),
                fit: Default::default(),
                acm: Default::default(),
                cancel,
            },
            &meshes,
        )
    }
}

/// Robots registered at run time (in memory), by id, plus the built-ins.
#[derive(Debug)]
pub struct Registry {
    robots: RwLock<BTreeMap<String, Arc<Robot>>>,
    capacity: usize,
    /// Inline robots built recently, by content id, most recent last.
    inline: std::sync::Mutex<Vec<(String, Arc<Robot>)>>,
}

/// The registry holds [`Registry::capacity`] robots already.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
#[error("the registry is full ({capacity} robots); delete one first")]
pub struct RegistryFull {
    /// Most robots it holds.
    pub capacity: usize,
}

impl Default for Registry {
    fn default() -> Self {
        Self::new()
    }
}

impl Registry {
    /// Default capacity of [`Registry::new`].
    pub const DEFAULT_CAPACITY: usize = 64;

    /// An empty registry of [`Registry::DEFAULT_CAPACITY`] robots.
    pub fn new() -> Self {
        Self::with_capacity(Self::DEFAULT_CAPACITY)
    }

    /// An empty registry holding at most `capacity` robots.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            robots: RwLock::new(BTreeMap::new()),
            capacity,
            inline: std::sync::Mutex::new(Vec::new()),
        }
    }

    /// Most robots it holds.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Register a built robot under `id`; returns the shared robot (the
    /// one already there when the id is known).
    pub fn insert(&self, id: String, robot: Robot) -> Result<Arc<Robot>, RegistryFull> {
        let mut map = self.robots.write().unwrap_or_else(|e| e.into_inner());
        if !map.contains_key(&id) && map.len() >= self.capacity {
            return Err(RegistryFull {
                capacity: self.capacity,
            });
        }
        Ok(map.entry(id).or_insert_with(|| Arc::new(robot)).clone())
    }

    /// A registered robot by id.
    pub fn get(&self, id: &str) -> Option<Arc<Robot>> {
        let map = self.robots.read().unwrap_or_else(|e| e.into_inner());
        map.get(id).cloned()
    }

    /// Forget a registered robot; false when the id is unknown.
    pub fn remove(&self, id: &str) -> bool {
        let mut map = self.robots.write().unwrap_or_else(|e| e.into_inner());
        map.remove(id).is_some()
    }

    /// Every registered robot, by id.
    pub fn list(&self) -> Vec<(String, Arc<Robot>)> {
        let map = self.robots.read().unwrap_or_else(|e| e.into_inner());
        map.iter().map(|(k, v)| (k.clone(), v.clone())).collect()
    }
}

/// Inline robots a [`Registry`] keeps built (least recently used dropped).
const INLINE_CACHE: usize = 8;

impl RobotResolver for Registry {
    fn named(&self, name: &str) -> Option<Arc<Robot>> {
        builtin(name).or_else(|| self.get(name))
    }
    fn inline(&self, source: &RobotSource) -> Result<Arc<Robot>, super::RobotError> {
        self.inline_with(source, None)
    }
}

impl Registry {
    /// [`RobotResolver::inline`] whose build stops soon after `cancel` is
    /// set (a cancelled build is not cached).
    pub fn inline_with(
        &self,
        source: &RobotSource,
        cancel: Option<&std::sync::atomic::AtomicBool>,
    ) -> Result<Arc<Robot>, super::RobotError> {
        let id = source.id();
        if let Some(r) = self.get(&id) {
            return Ok(r);
        }
        {
            let mut cache = self.inline.lock().unwrap_or_else(|e| e.into_inner());
            if let Some(i) = cache.iter().position(|(k, _)| *k == id) {
                let hit = cache.remove(i);
                let robot = hit.1.clone();
                cache.push(hit);
                return Ok(robot);
            }
        }
        // Built outside the lock: other requests go on meanwhile.
        let robot = Arc::new(source.build_with(cancel)?);
        let mut cache = self.inline.lock().unwrap_or_else(|e| e.into_inner());
        if cache.len() >= INLINE_CACHE {
            cache.remove(0);
        }
        cache.push((id, robot.clone()));
        Ok(robot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Obstacle, ObstacleShape, World};
    use crate::math::rot_from_rpy;
    use nalgebra::Point3;

    use crate::test_support::{json_f64s as qvec, json_vec3 as v3, read_json as json};

    /// An MBM scene converted by tests/fixtures/mbm/convert.py.
    pub(crate) fn mbm_obstacles(file: &str) -> Vec<Obstacle> {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/mbm")
            .join(file);
        json(&path)["obstacles"]
            .as_array()
            .unwrap()
            .iter()
            .map(|o| {
                let shape = match o["shape"].as_str().unwrap() {
                    "box" => {
                        let rpy = v3(&o["rpy"]);
                        ObstacleShape::Box {
                            center: v3(&o["center"]),
                            half_extents: v3(&o["half_extents"]),
                            rotation: rot_from_rpy(rpy.x, rpy.y, rpy.z),
                        }
                    }
                    "cylinder" => ObstacleShape::Cylinder {
                        center: v3(&o["center"]),
                        axis: v3(&o["axis"]),
                        radius: o["radius"].as_f64().unwrap(),
                        height: o["height"].as_f64().unwrap(),
                    },
                    other => panic!("shape {other}"),
                };
                Obstacle {
                    name: o["name"].as_str().unwrap().to_string(),
                    shape,
                }
            })
            .collect()
    }

    #[test]
    fn panda_links_and_flange_jacobian_match_pinocchio() {
        let data = json(&crate::test_support::reference_path(
            "panda_fk_pinocchio.json",
        ));
        let robot = builtin("panda").unwrap();
        assert_eq!(robot.dof(), 7);
        let (mut pos, mut rot, mut jac_err) = (0.0_f64, 0.0_f64, 0.0_f64);
        let mut checked = 0;
        for s in data["samples"].as_array().unwrap() {
            let q = qvec(&s["q"]);
            let frames = robot.forward_kinematics(&q).unwrap();
            let links = robot.link_poses(&frames);
            for (name, p) in s["link_positions"].as_object().unwrap() {
                let i = robot
                    .links
                    .iter()
                    .position(|l| &l.name == name)
                    .unwrap_or_else(|| panic!("link {name} carried"));
                pos = pos.max((links[i].translation.vector - v3(p)).amax());
                let r = &s["link_rotations"][name];
                for row in 0..3 {
                    for col in 0..3 {
                        let want = r[row][col].as_f64().unwrap();
                        rot = rot.max((links[i].rotation[(row, col)] - want).abs());
                    }
                }
                checked += 1;
            }
            let jac = robot.ee_jacobian6(&frames);
            for row in 0..6 {
                for col in 0..7 {
                    let want = s["flange_jacobian"][row][col].as_f64().unwrap();
                    jac_err = jac_err.max((jac[(row, col)] - want).abs());
                }
            }
            pos = pos.max((robot.ee_position(&frames) - v3(&s["flange_position"])).amax());
        }
        println!(
            "Panda vs Pinocchio over {checked} link frames: position {pos:.1e} m, rotation {rot:.1e}, 6x7 Jacobian {jac_err:.1e}"
        );
        assert!(
            pos < 1e-12 && rot < 1e-12 && jac_err < 1e-12,
            "{pos} {rot} {jac_err}"
        );
    }

    #[test]
    fn panda_capsules_contain_every_mesh_vertex() {
        let robot = builtin("panda").unwrap();
        let urdf = urdf_rs::read_from_string(PANDA_URDF).unwrap();
        let meshes = MeshMap(
            PANDA_MESHES
                .iter()
                .map(|(k, v)| (k.to_string(), v.to_vec()))
                .collect(),
        );
        let mut worst = f64::NEG_INFINITY;
        for l in &robot.links {
            let link = urdf.links.iter().find(|u| u.name == l.name).unwrap();
            let points = super::super::collision::link_points(link, &meshes)
                .unwrap()
                .points;
            let caps: Vec<_> = robot.capsules.iter().filter(|c| c.link == l.name).collect();
            assert_eq!(caps.is_empty(), points.is_empty(), "{}", l.name);
            for p in &points {
                let p_frame = (l.pose_frame_link * Point3::from(*p)).coords;
                let excess = caps
                    .iter()
                    .map(|c| {
                        let (_, _, q, _) = crate::geometry::exact::closest_points_segment_segment(
                            &c.a_frame, &c.b_frame, &p_frame, &p_frame,
                        );
                        (q - p_frame).norm() - c.radius
                    })
                    .fold(f64::INFINITY, f64::min);
                worst = worst.max(excess);
            }
        }
        for f in &robot.fits {
            println!(
                "{:18} {} capsule(s) volume ratio {:.2} ({} points)",
                f.link,
                f.capsules,
                f.volume_ratio.unwrap_or(f64::NAN),
                f.points
            );
        }
        println!("largest excess of a vertex over its link's capsules: {worst:.2e} m");
        assert!(worst <= 0.0, "a vertex is outside by {worst} m");
    }

    /// The scenes of panda_mesh_clearance.json, by its scene names.
    fn mesh_oracle_worlds() -> HashMap<&'static str, World> {
        [
            (
                "table_pick_panda/scene0001.yaml",
                "table_pick_scene0001.obstacles.json",
            ),
            ("box_panda/scene0001.yaml", "box_scene0001.obstacles.json"),
        ]
        .into_iter()
        .map(|(k, f)| (k, World::new(&mbm_obstacles(f)).unwrap()))
        .collect()
    }

    #[test]
    fn panda_capsule_clearance_is_below_the_mesh_clearance() {
        let data = json(&crate::test_support::reference_path(
            "panda_mesh_clearance.json",
        ));
        let robot = builtin("panda").unwrap();
        let worlds = mesh_oracle_worlds();
        let mut gaps = Vec::new();
        let mut separated = Vec::new();
        let mut per_link: std::collections::BTreeMap<String, f64> = Default::default();
        let mut worst_violation = f64::NEG_INFINITY;
        for case in data["cases"].as_array().unwrap() {
            let world = &worlds[case["scene"].as_str().unwrap()];
            let q = qvec(&case["q"]);
            let frames = robot.forward_kinematics(&q).unwrap();
            for (link, v) in case["per_link"].as_object().unwrap() {
                let mesh = v["distance"].as_f64().unwrap();
                let capsule = robot
                    .capsules
                    .iter()
                    .filter(|c| &c.link == link)
                    .flat_map(|c| {
                        let p = &frames[c.frame];
                        let a = p.rotation * c.a_frame + p.translation.vector;
                        let b = p.rotation * c.b_frame + p.translation.vector;
                        (0..world.len()).map(move |o| {
                            world
                                .proximity(&a, &b, c.radius, crate::geometry::ObstacleId(o))
                                .distance
                        })
                    })
                    .fold(f64::INFINITY, f64::min);
                worst_violation = worst_violation.max(capsule - mesh);
                gaps.push(mesh - capsule);
                if mesh > 0.0 {
                    separated.push(mesh - capsule);
                    let e = per_link.entry(link.clone()).or_insert(0.0_f64);
                    *e = e.max(mesh - capsule);
                }
            }
        }
        gaps.sort_by(f64::total_cmp);
        separated.sort_by(f64::total_cmp);
        for (link, g) in &per_link {
            println!("{link:18} largest gap {:.1} mm", g * 1e3);
        }
        let median = gaps[gaps.len() / 2];
        let largest = *gaps.last().unwrap();
        println!(
            "capsule vs mesh clearance over {} link cases: gap median {:.1} mm, largest {:.1} mm; \
             over the {} separated ones (mesh distance > 0): median {:.1} mm, largest {:.1} mm \
             (capsule above mesh by at most {:.2e} m)",
            gaps.len(),
            median * 1e3,
            largest * 1e3,
            separated.len(),
            separated[separated.len() / 2] * 1e3,
            separated.last().unwrap() * 1e3,
            worst_violation
        );
        assert!(
            worst_violation <= 1e-6,
            "capsule clearance above mesh by {worst_violation} m"
        );
        // Tightness goals, over the separated cases (a penetration depth of
        // a mesh and of a capsule measure different things).
        assert!(separated[separated.len() / 2] <= 0.015);
        assert!(*separated.last().unwrap() <= 0.040);
    }

    /// The Panda's real solids (its collision meshes: convex polyhedra
    /// where the mesh is convex, triangles otherwise) against Coal 3.0 on
    /// the same meshes: every link's distance to its nearest obstacle, at
    /// the oracle's 100 configurations in two MotionBenchMaker scenes.
    #[test]
    fn panda_solid_clearance_equals_coal_on_the_meshes() {
        let data = json(&crate::test_support::reference_path(
            "panda_mesh_clearance.json",
        ));
        let robot = builtin("panda").unwrap();
        for s in &robot.solids {
            println!(
                "{:18} {:?} {} vertices, hull {:.2e} m off the mesh",
                s.link,
                s.solid.kind(),
                s.solid.vertices(),
                s.solid.hull_deviation_m().unwrap_or(f64::NAN)
            );
        }
        assert_eq!(robot.solids.len(), 11, "one mesh per link and finger");
        let worlds = mesh_oracle_worlds();
        // Per link: the largest |ours - Coal| over separated cases, and the
        // largest excess of ours over Coal anywhere.
        let mut diff: std::collections::BTreeMap<String, (f64, f64)> = Default::default();
        let mut cases = 0;
        for case in data["cases"].as_array().unwrap() {
            let world = &worlds[case["scene"].as_str().unwrap()];
            let q = qvec(&case["q"]);
            let ours = crate::collision::link_distances(&robot, world, &q).unwrap();
            for (link, v) in case["per_link"].as_object().unwrap() {
                let coal = v["distance"].as_f64().unwrap();
                let d = ours
                    .iter()
                    .find(|d| &d.link == link)
                    .unwrap()
                    .proximity
                    .distance;
                let e = diff.entry(link.clone()).or_insert((0.0, f64::NEG_INFINITY));
                if coal > 0.0 {
                    e.0 = e.0.max((d - coal).abs());
                }
                e.1 = e.1.max(d - coal);
                cases += 1;
            }
        }
        for (link, (sep, above)) in &diff {
            let kind = robot
                .solids
                .iter()
                .find(|s| &s.link == link)
                .unwrap()
                .solid
                .kind();
            println!("{link:18} {kind:?}: separated |diff| <= {sep:.1e} m, above Coal by <= {above:.1e} m");
        }
        println!("{cases} link cases");
        for (link, (sep, above)) in &diff {
            assert!(*sep <= 1e-6, "{link}: {sep} m from Coal");
            assert!(*above <= 1e-6, "{link}: {above} m above Coal");
        }
    }

    /// The lower bounds the certificate uses on the Panda's solids (each
    /// mesh's convex hull, less the error bound) against Coal on the
    /// meshes: never above Coal's distance, and how far below it they are
    /// (the hulls' slack) per link.
    #[test]
    fn panda_certificate_bounds_are_below_coal_on_the_meshes() {
        let data = json(&crate::test_support::reference_path(
            "panda_mesh_clearance.json",
        ));
        let robot = builtin("panda").unwrap();
        let worlds = mesh_oracle_worlds();
        let mut slack: std::collections::BTreeMap<String, (f64, f64)> = Default::default();
        for case in data["cases"].as_array().unwrap() {
            let world = &worlds[case["scene"].as_str().unwrap()];
            let q = qvec(&case["q"]);
            let frames = robot.forward_kinematics(&q).unwrap();
            let mut exact = crate::collision::SolidDistances::new(&robot, world).unwrap();
            for (link, v) in case["per_link"].as_object().unwrap() {
                let coal = v["distance"].as_f64().unwrap().max(0.0);
                let l = robot.links.iter().position(|x| &x.name == link).unwrap();
                let lower = (0..world.len())
                    .map(|o| exact.obstacle_lower(&robot, world, &frames, l, o))
                    .fold(f64::INFINITY, f64::min);
                let e = slack
                    .entry(link.clone())
                    .or_insert((0.0, f64::NEG_INFINITY));
                e.0 = e.0.max(coal - lower);
                e.1 = e.1.max(lower - coal);
            }
        }
        for (link, (below, above)) in &slack {
            println!("{link:18} bound <= {below:.1e} m below Coal, above it by <= {above:.1e} m");
            assert!(*above <= 0.0, "{link}: the bound is {above} m above Coal");
        }
    }

    #[test]
    fn a_capsule_file_overrides_the_fitted_capsules() {
        let capsules = r#"{"default_radius": 0.05, "capsules": [
            {"link": "panda_link3", "from": [0, 0, 0], "to": [0.08, 0, 0]},
            {"link": "panda_hand", "from": [0, -0.1, 0.05], "to": [0, 0.1, 0.05], "radius": 0.04}]}"#;
        let src = RobotSource {
            urdf: PANDA_URDF.into(),
            srdf: Some(PANDA_SRDF.into()),
            base_link: Some("panda_link0".into()),
            tip_link: Some("panda_link8".into()),
            capsules: Some(capsules.into()),
            ..Default::default()
        };
        // No meshes needed: the file replaces the geometry.
        let robot = src.build().unwrap();
        assert_eq!(robot.capsules.len(), 2);
        assert!(robot.fits.is_empty());
        // The hand hangs off link8 (frame 7) rotated by -pi/4: its capsule is
        // stored in frame 7 coordinates.
        let hand = &robot.capsules[1];
        assert_eq!(hand.frame, 7);
        assert!(((hand.b_frame - hand.a_frame).norm() - 0.2).abs() < 1e-12);
        assert!((hand.a_frame.z - (0.107 + 0.05)).abs() < 1e-12);
        // panda_hand - panda_link3 is disabled in the SRDF.
        assert!(robot.self_pairs.is_empty());
    }

    #[test]
    fn same_content_same_id() {
        let src = RobotSource {
            urdf: XARM7_URDF.into(),
            capsules: Some(XARM7_CAPSULES.into()),
            base_link: Some("link_base".into()),
            tip_link: Some("link7".into()),
            ..Default::default()
        };
        let mut other = src.clone();
        assert_eq!(src.id(), other.id());
        other.tip_link = Some("link6".into());
        assert_ne!(src.id(), other.id());
        let reg = Registry::with_capacity(1);
        let a = reg.insert(src.id(), src.build().unwrap()).unwrap();
        let b = reg.insert(src.id(), src.build().unwrap()).unwrap();
        assert!(Arc::ptr_eq(&a, &b));
        assert_eq!(
            reg.insert(other.id(), other.build().unwrap()).unwrap_err(),
            RegistryFull { capacity: 1 }
        );
        assert!(reg.named(&src.id()).is_some() && reg.named("panda").is_some());
        // Inline robots are built once per content.
        let i1 = reg.inline(&other).unwrap();
        let i2 = reg.inline(&other).unwrap();
        assert!(Arc::ptr_eq(&i1, &i2));
        assert!(reg.remove(&src.id()) && reg.named(&src.id()).is_none());
    }

    #[test]
    fn builtins_are_built_once() {
        let a = builtin("panda").unwrap();
        let b = builtin("panda").unwrap();
        assert!(Arc::ptr_eq(&a, &b));
        assert_eq!(a.named_state("ready").unwrap()[3], -2.356);
        assert_eq!(a.disabled_pairs.len(), 34);
        let x = builtin("xarm7").unwrap();
        assert!(x.named_state("ready").is_some());
        assert!(!x.disabled_pairs.is_empty());
        assert!(builtin("nope").is_none());
    }

    /// A chain of `n` revolute joints with a box on every link.
    fn chain(n: usize) -> RobotSource {
        let mut urdf = String::from(r#"<robot name="chain"><link name="l0"/>"#);
        for k in 1..=n {
            urdf += &format!(
                r#"<link name="l{k}"><collision><geometry><box size="0.05 0.05 0.1"/></geometry></collision></link>
                <joint name="j{k}" type="revolute"><parent link="l{}"/><child link="l{k}"/><origin xyz="0 0 0.1"/>
                <axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>"#,
                k - 1
            );
        }
        urdf += "</robot>";
        RobotSource {
            urdf,
            ..Default::default()
        }
    }

    #[test]
    fn a_robot_past_the_joint_cap_is_refused() {
        assert_eq!(chain(super::super::MAX_JOINTS).build().unwrap().dof(), 32);
        let e = chain(super::super::MAX_JOINTS + 1).build().unwrap_err();
        assert!(
            matches!(
                e,
                super::super::RobotError::TooLarge {
                    count: 33,
                    limit: 32,
                    ..
                }
            ),
            "{e}"
        );
        assert!(
            e.to_string().contains("33 movable joints on the chain"),
            "{e}"
        );
    }

    #[test]
    fn a_cancelled_build_stops_and_is_not_cached() {
        use std::sync::atomic::{AtomicBool, Ordering};
        let source = chain(12);
        let cancel = AtomicBool::new(true);
        let e = source.build_with(Some(&cancel)).unwrap_err();
        assert!(matches!(e, super::super::RobotError::Cancelled), "{e}");
        let registry = Registry::new();
        assert!(registry.inline_with(&source, Some(&cancel)).is_err());
        // Not cached: the next build (not cancelled) builds it.
        cancel.store(false, Ordering::Relaxed);
        let robot = registry.inline_with(&source, Some(&cancel)).unwrap();
        assert_eq!(robot.dof(), 12);
    }

    #[test]
    fn unknown_robot_names_the_built_ins_only() {
        let registry = Registry::new();
        let (_, robot) = ("r1".to_string(), chain(2).build().unwrap());
        registry.insert("rsecret".into(), robot).unwrap();
        let e = crate::task::resolve_robot(
            &crate::task::spec::RobotSpec::Named("nosuch".into()),
            &registry,
        )
        .unwrap_err();
        assert!(
            e.message.contains("xarm7") && e.message.contains("panda"),
            "{}",
            e.message
        );
        assert!(!e.message.contains("rsecret"), "{}", e.message);
    }
}
