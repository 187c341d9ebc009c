//! Acceptance of the planner on the MotionBenchMaker development set
//! (tests/fixtures/mbm, seven families, 20 problems each, every start and
//! goal free for the Panda's meshes): every problem is accepted, solved
//! with a certified path on the exact collision model, and every returned
//! path is free for the Panda's real collision meshes, checked by an
//! independent mesh checker: parry intersection tests of each link's OBJ
//! mesh (placed from the URDF's collision origins) against the scene's
//! primitives built here from the YAML (quaternions through glam), and of
//! the meshes of every link pair the SRDF leaves checked, at states sampled
//! along every segment with joint steps of at most 0.005 rad. (A mesh test
//! sees surfaces meet: a shape wholly inside another is not seen.)

use std::path::Path;

use nullpath::plan::PlannerOptions;
use nullpath::sim::benchmark::{problems_in, run_problem};
use parry3d_f64::math::{Pose as GPose, Rot3 as GRot, Vector as GVec};
use parry3d_f64::shape::{Ball, Cuboid, Cylinder, SharedShape, TriMesh};

fn mbm(family: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/mbm")
        .join(family)
}

/// The Panda's collision meshes: (link, pose of the mesh in the link frame, mesh).
fn panda_meshes() -> Vec<(String, GPose, SharedShape)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/robots/panda");
    let urdf = urdf_rs::read_file(dir.join("panda.urdf")).unwrap();
    let mut out = Vec::new();
    for link in &urdf.links {
        for c in &link.collision {
            let urdf_rs::Geometry::Mesh { filename, .. } = &c.geometry else {
                continue;
            };
            let (models, _) = tobj::load_obj(
                dir.join(filename),
                &tobj::LoadOptions {
                    triangulate: true,
                    single_index: true,
                    ..Default::default()
                },
            )
            .unwrap();
            let mut vertices = Vec::new();
            let mut indices = Vec::new();
            for m in models {
                let base = vertices.len() as u32;
                vertices.extend(
                    m.mesh
                        .positions
                        .chunks(3)
                        .map(|p| GVec::new(p[0], p[1], p[2])),
                );
                indices.extend(
                    m.mesh
                        .indices
                        .chunks(3)
                        .map(|t| [base + t[0], base + t[1], base + t[2]]),
                );
            }
            let (xyz, rpy) = (c.origin.xyz, c.origin.rpy);
            let rot = GRot::from_rotation_z(rpy[2])
                * GRot::from_rotation_y(rpy[1])
                * GRot::from_rotation_x(rpy[0]);
            out.push((
                link.name.clone(),
                GPose::from_parts(GVec::new(xyz[0], xyz[1], xyz[2]), rot),
                SharedShape::new(TriMesh::new(vertices, indices).unwrap()),
            ));
        }
    }
    out
}

fn f(v: &serde_norway::Value) -> f64 {
    v.as_f64().unwrap()
}

/// The scene's primitives as parry shapes with their world poses.
fn scene_shapes(path: &Path) -> Vec<(String, GPose, SharedShape)> {
    let doc: serde_norway::Value =
        serde_norway::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut out = Vec::new();
    for obj in doc["world"]["collision_objects"].as_sequence().unwrap() {
        let prims = obj["primitives"].as_sequence().unwrap();
        let poses = obj["primitive_poses"].as_sequence().unwrap();
        for (p, pose) in prims.iter().zip(poses) {
            let pos = pose["position"].as_sequence().unwrap();
            let q = pose["orientation"].as_sequence().unwrap();
            let rot = GRot::from_xyzw(f(&q[0]), f(&q[1]), f(&q[2]), f(&q[3])).normalize();
            let t = GVec::new(f(&pos[0]), f(&pos[1]), f(&pos[2]));
            let d: Vec<f64> = p["dimensions"]
                .as_sequence()
                .unwrap()
                .iter()
                .map(f)
                .collect();
            let (shape, local) = match p["type"].as_str().unwrap() {
                "box" => (
                    SharedShape::new(Cuboid::new(GVec::new(d[0], d[1], d[2]) * 0.5)),
                    GRot::IDENTITY,
                ),
                "sphere" => (SharedShape::new(Ball::new(d[0])), GRot::IDENTITY),
                // MoveIt's cylinder runs along z, parry's along y.
                "cylinder" => (
                    SharedShape::new(Cylinder::new(d[0] * 0.5, d[1])),
                    GRot::from_rotation_x(std::f64::consts::FRAC_PI_2),
                ),
                other => panic!("primitive {other}"),
            };
            out.push((
                obj["id"].as_str().unwrap().to_string(),
                GPose::from_parts(t, rot * local),
                shape,
            ));
        }
    }
    out
}

fn to_gpose(p: &nullpath::math::Pose) -> GPose {
    let m = p.rotation.matrix();
    let mat = parry3d_f64::math::Mat3::from_cols(
        GVec::new(m[(0, 0)], m[(1, 0)], m[(2, 0)]),
        GVec::new(m[(0, 1)], m[(1, 1)], m[(2, 1)]),
        GVec::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]),
    );
    let t = p.translation.vector;
    GPose::from_parts(GVec::new(t.x, t.y, t.z), GRot::from_mat3(&mat).normalize())
}

/// The seven MotionBenchMaker Panda families of the development set.
const FAMILIES: [&str; 7] = [
    "bookshelf_small_panda",
    "bookshelf_tall_panda",
    "bookshelf_thin_panda",
    "box_panda",
    "cage_panda",
    "table_pick_panda",
    "table_under_pick_panda",
];

/// The index of link `name`'s mesh in `meshes` (the Panda has one per
/// link with geometry).
fn mesh_of(meshes: &[(String, GPose, SharedShape)], name: &str) -> Option<usize> {
    meshes.iter().position(|(n, _, _)| n == name)
}

#[test]
fn every_development_problem_is_accepted_solved_and_mesh_free() {
    let robot = nullpath::robot::builtin("panda").unwrap();
    let meshes = panda_meshes();
    assert_eq!(meshes.len(), 11, "the Panda's 11 collision meshes");
    let options = PlannerOptions {
        // The most the spec allows: the limit is wall-clock, and the hardest
        // problem (table_under_pick 0013) needs a few seconds alone.
        time_limit_s: 60.0,
        ..PlannerOptions::default()
    };
    let (mut total, mut solved, mut states) = (0, 0, 0usize);
    let mut unsolved = Vec::new();
    // The link pairs checked for self-collision (the SRDF's complement).
    let mut self_pairs: Vec<(usize, usize)> = Vec::new();
    for &(i, j) in &robot.self_pairs {
        let name = |c: usize| robot.capsules[c].link.as_str();
        let (a, b) = (mesh_of(&meshes, name(i)), mesh_of(&meshes, name(j)));
        if let (Some(a), Some(b)) = (a, b) {
            if !self_pairs.contains(&(a, b)) {
                self_pairs.push((a, b));
            }
        }
    }
    assert!(!self_pairs.is_empty());
    for family in FAMILIES {
        for problem in problems_in(&mbm(family)).unwrap() {
            total += 1;
            let record = run_problem(&robot, &problem, &options);
            // Every start and goal is free for the meshes: none is refused.
            assert!(
                record.valid,
                "{family}/{}: refused: {:?}",
                problem.name, record.invalid
            );
            let plan = record.plan.unwrap();
            if !plan.solved {
                unsolved.push(format!("{family}/{}", problem.name));
                continue;
            }
            solved += 1;
            assert!(plan.certified);
            let obstacles = scene_shapes(&problem.scene);
            for w in plan.waypoints.windows(2) {
                let span = w[0]
                    .iter()
                    .zip(&w[1])
                    .map(|(a, b)| (b - a).abs())
                    .fold(0.0, f64::max);
                let steps = ((span / 0.005).ceil() as usize).max(1);
                for k in 0..=steps {
                    let s = k as f64 / steps as f64;
                    let q: Vec<f64> = w[0]
                        .iter()
                        .zip(&w[1])
                        .map(|(a, b)| a + s * (b - a))
                        .collect();
                    let frames = robot.forward_kinematics(&q).unwrap();
                    let links = robot.link_poses(&frames);
                    states += 1;
                    let placed: Vec<GPose> = meshes
                        .iter()
                        .map(|(name, local, _)| {
                            let i = robot.links.iter().position(|l| &l.name == name).unwrap();
                            to_gpose(&links[i]) * *local
                        })
                        .collect();
                    for &(a, b) in &self_pairs {
                        let hit = parry3d_f64::query::intersection_test(
                            &placed[a],
                            meshes[a].2.as_ref(),
                            &placed[b],
                            meshes[b].2.as_ref(),
                        )
                        .unwrap()
                        .intersecting;
                        assert!(
                            !hit,
                            "{family}/{}: meshes of {} and {} touch at s = {s} of a segment",
                            problem.name, meshes[a].0, meshes[b].0
                        );
                    }
                    for ((name, _, mesh), pose) in meshes.iter().zip(&placed) {
                        for (obstacle, opose, shape) in &obstacles {
                            let hit = parry3d_f64::query::intersection_test(
                                pose,
                                mesh.as_ref(),
                                opose,
                                shape.as_ref(),
                            )
                            .unwrap()
                            .intersecting;
                            assert!(
                                !hit,
                                "{family}/{}: mesh of {name} touches {obstacle} at s = {s} of a segment",
                                problem.name
                            );
                        }
                    }
                }
            }
        }
    }
    println!(
        "solved {solved} of {total} problems, none refused; {states} states mesh-checked ({} self pairs); unsolved: {unsolved:?}",
        self_pairs.len()
    );
    assert_eq!(total, 140);
    assert!(unsolved.is_empty(), "unsolved valid problems: {unsolved:?}");
}

#[test]
fn bad_moveit_input_names_the_field_and_exits_non_zero() {
    let exe = env!("CARGO_BIN_EXE_nullpath");
    let dir = std::env::temp_dir().join(format!("nullpath-moveit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = std::fs::read_to_string(mbm("box_panda").join("scene0001.yaml")).unwrap();
    let request = std::fs::read_to_string(mbm("box_panda").join("request0001.yaml")).unwrap();
    let run = |scene: &str, request: &str| {
        std::fs::write(dir.join("s.yaml"), scene).unwrap();
        std::fs::write(dir.join("r.yaml"), request).unwrap();
        std::process::Command::new(exe)
            .args(["moveit", "--json"])
            .arg(dir.join("s.yaml"))
            .arg(dir.join("r.yaml"))
            .output()
            .unwrap()
    };
    // A good problem: the contract fields.
    let out = run(&scene, &request);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["solved"], true);
    assert_eq!(v["certified"], true);
    for key in ["planning_us", "simplification_us", "total_us"] {
        assert!(v["timing"][key].is_f64(), "{key}");
    }
    assert!(v["clearance"]["min_m"].as_f64().unwrap() > 0.0);
    assert!(v["waypoints"].as_array().unwrap().len() >= 2);
    assert!(v["samples"].as_array().unwrap().len() > 2);
    // A goal in collision: joint 4 folds the arm onto itself.
    let folded = request.replace("position: -0.8667848896139277", "position: -3.0");
    let cases = [
        (scene.clone(), folded, "request.goal_constraints[0]"),
        (
            scene.clone(),
            request.replace("position: [0, -0.785,", "position: [0, -2.5,"),
            "request.start_state.joint_state.position[1]",
        ),
        (
            scene.clone(),
            request.replace("panda_joint5, panda_joint6", "wrist, panda_joint6"),
            "request.start_state.joint_state.name[4]",
        ),
        (
            "world: {collision_objects: [".to_string(),
            request.clone(),
            "scene",
        ),
        // A box around the whole arm at the start.
        (
            scene.replacen("dimensions: [0.7, 0.7, 0.04]", "dimensions: [3, 3, 3]", 1),
            request.clone(),
            "request.start_state.joint_state",
        ),
    ];
    for (s, r, field) in cases {
        let out = run(&s, &r);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{field}: {err}");
        assert!(err.contains(field), "expected {field} in {err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
