//! Criterion benchmarks of the hot path: FK + Jacobian, one clearance query
//! per shape pair, one control step per control mode on the study, the
//! control step on the 2..2000-obstacle scale scenes, the Panda with
//! self-collision among 20 obstacles, meshes and point clouds (BVH builds,
//! clearance + gradient against 50,000 triangles and 100,000 points), and
//! the whole study run.
//!
//! `cargo bench --bench step` runs them all (`-- step/` filters by name).
//! With `NULLPATH_PROFILE_STEPS=N` (and optionally
//! `NULLPATH_PROFILE_OBSTACLES=n`, or `NULLPATH_PROFILE_SCENARIO=pose_study`
//! for another built-in scenario than the study) the binary instead runs N
//! analytic control steps and exits: a clean target for
//! `valgrind --tool=callgrind` or `perf record`.

use std::hint::black_box;
use std::time::Duration;

use criterion::Criterion;
use nullpath::collision::CollisionModel;
use nullpath::control::{solve_task_ik, ControlMode, Controller, GradientMode};
use nullpath::geometry::shape::{PointCloud, TriMesh};
use nullpath::geometry::{Obstacle, ObstacleId, ObstacleShape, World};
use nullpath::math::{rot_from_rpy, Jac3, Pose, Vec3, VecN};
use nullpath::plan::{MotionValidator, ValidatorOptions};
use nullpath::scenes::scale_scene;
use nullpath::sim;
use nullpath::task::{self, Limits, Start, Task, TaskSpec};

fn study() -> Task {
    let spec = TaskSpec::from_json(task::scenario("study").unwrap()).unwrap();
    Task::from_spec(&spec, &Limits::default()).unwrap()
}

/// The study with its obstacles replaced by the `n`-obstacle scale scene.
fn scale_task(n: usize) -> Task {
    let mut task = study();
    task.world = World::new(&scale_scene(1, n)).unwrap();
    task
}

/// The start configuration as `sim::run` computes it.
fn start_q(task: &Task) -> Vec<f64> {
    match &task.start {
        Start::Exact(q) => q.clone(),
        Start::Seed(seed, ik) => {
            let target = task.trajectory.desired(task.t_start);
            solve_task_ik(&task.robot, seed, &task.control_task, &target, ik).q
        }
    }
}

/// A control loop in progress: each `advance` is one step plus the Euler
/// update, wrapping around at the end of the task.
struct Loop<'a> {
    task: &'a Task,
    controller: Controller,
    q0: Vec<f64>,
    q: Vec<f64>,
    q_dot: VecN,
    k: u64,
}

impl<'a> Loop<'a> {
    fn new(task: &'a Task, mode: ControlMode, gradient: GradientMode) -> Self {
        let mut options = task.control;
        options.mode = mode;
        options.gradient = gradient;
        let q0 = start_q(task);
        Self {
            task,
            controller: Controller::with_task(
                &task.robot,
                options,
                task.control_task,
                task.posture.clone(),
            ),
            q: q0.clone(),
            q0,
            q_dot: VecN::zeros(task.robot.dof()),
            k: 0,
        }
    }

    /// One step; returns the closest pair's signed distance [m] (+inf without obstacles).
    #[inline]
    fn advance(&mut self) -> f64 {
        let dt = self.controller.options.dt;
        if self.k == self.task.steps {
            self.k = 0;
            self.q.copy_from_slice(&self.q0);
        }
        let desired = self
            .task
            .trajectory
            .desired(self.task.t_start + self.k as f64 * dt);
        let out = self.controller.step(
            &self.task.robot,
            &self.task.world,
            &self.q,
            &desired,
            &mut self.q_dot,
        );
        let out = black_box(out.expect("step"));
        for (qi, vi) in self.q.iter_mut().zip(self.q_dot.iter()) {
            *qi += dt * vi;
        }
        self.k += 1;
        out.closest.map_or(f64::INFINITY, |c| c.proximity.distance)
    }
}

fn kinematics(c: &mut Criterion) {
    let task = study();
    let q = start_q(&task);
    let robot = &task.robot;
    let mut poses = vec![Pose::identity(); robot.dof() + 1];
    let mut jac = Jac3::zeros(robot.dof());
    c.bench_function("kinematics/fk_jacobian", |b| {
        b.iter(|| {
            robot.forward_kinematics_into(black_box(&q), &mut poses);
            robot.ee_jacobian_into(&poses, &mut jac);
            black_box(&jac);
        })
    });
}

fn clearance(c: &mut Criterion) {
    // The forearm-like segment of the study, 2-5 cm from each obstacle.
    let (a, b) = (Vec3::new(0.30, 0.0, 0.50), Vec3::new(0.55, 0.05, 0.30));
    let r = 0.063;
    let shapes = [
        (
            "capsule_capsule",
            ObstacleShape::Capsule {
                from: Vec3::new(0.25, -0.2, 0.0),
                to: Vec3::new(0.3, -0.15, 0.8),
                radius: 0.05,
            },
        ),
        (
            "capsule_cylinder",
            ObstacleShape::Cylinder {
                center: Vec3::new(0.3, -0.2, 0.4),
                axis: Vec3::new(0.1, 0.2, 1.0),
                radius: 0.05,
                height: 0.8,
            },
        ),
        (
            "capsule_sphere",
            ObstacleShape::Sphere {
                center: Vec3::new(0.45, -0.17, 0.4),
                radius: 0.05,
            },
        ),
        (
            "capsule_box",
            ObstacleShape::Box {
                center: Vec3::new(0.45, -0.2, 0.4),
                half_extents: Vec3::new(0.05, 0.05, 0.1),
                rotation: rot_from_rpy(0.3, -0.2, 0.5),
            },
        ),
    ];
    let mut group = c.benchmark_group("clearance");
    for (name, shape) in shapes {
        let world = World::new(&[Obstacle {
            name: name.into(),
            shape,
        }])
        .unwrap();
        let d = world.proximity(&a, &b, r, ObstacleId(0)).distance;
        assert!(d > 0.0 && d < 0.1, "{name}: {d}");
        group.bench_function(name, |bench| {
            bench.iter(|| world.proximity(black_box(&a), black_box(&b), r, ObstacleId(0)))
        });
    }
    group.finish();
}

fn control_step(c: &mut Criterion) {
    let task = study();
    let mut group = c.benchmark_group("step");
    for mode in ControlMode::ALL {
        let mut lp = Loop::new(&task, mode, GradientMode::Analytic);
        group.bench_function(mode.name(), |b| b.iter(|| lp.advance()));
    }
    let mut lp = Loop::new(&task, task.control.mode, GradientMode::Numeric);
    group.bench_function(
        format!("{}_numeric_gradient", task.control.mode.name()),
        |b| b.iter(|| lp.advance()),
    );
    // The 6-D pose task on the study scene (pose_study).
    let spec = TaskSpec::from_json(task::scenario("pose_study").unwrap()).unwrap();
    let pose = Task::from_spec(&spec, &Limits::default()).unwrap();
    let mut lp = Loop::new(&pose, pose.control.mode, GradientMode::Analytic);
    group.bench_function("pose_6d", |b| b.iter(|| lp.advance()));
    group.finish();
}

fn scale(c: &mut Criterion) {
    let mut group = c.benchmark_group("step_obstacles");
    for n in [2, 20, 200, 2000] {
        let task = scale_task(n);
        let mut lp = Loop::new(&task, task.control.mode, GradientMode::Analytic);
        group.bench_function(n.to_string(), |b| b.iter(|| lp.advance()));
    }
    group.finish();
}

/// The Panda scenario (MBM table_pick scene 0001, 12 obstacles) plus 8
/// spheres around the arm: 20 obstacles, self-collision on.
fn panda_task() -> Task {
    let spec = TaskSpec::from_json(task::scenario("panda_table_pick").unwrap()).unwrap();
    let mut task = Task::from_spec(&spec, &Limits::default()).unwrap();
    let mut obstacles = task.world.obstacles().to_vec();
    for i in 0..8 {
        let a = std::f64::consts::TAU * i as f64 / 8.0;
        obstacles.push(Obstacle {
            name: format!("sphere{i}"),
            shape: ObstacleShape::Sphere {
                center: Vec3::new(0.6 * a.cos(), 0.6 * a.sin(), 0.3 + 0.4 * (i % 2) as f64),
                radius: 0.05,
            },
        });
    }
    task.world = World::new(&obstacles).unwrap();
    task
}

fn panda(c: &mut Criterion) {
    let task = panda_task();
    assert_eq!(task.world.len(), 20);
    assert!(!task.robot.self_pairs.is_empty());
    let mut group = c.benchmark_group("panda");
    // One clearance + analytic gradient evaluation (FK, link-obstacle and
    // link-link closest pair, n^T J) at configurations along the run.
    let mut lp = Loop::new(&task, task.control.mode, GradientMode::Analytic);
    let qs: Vec<Vec<f64>> = (0..64)
        .map(|_| {
            for _ in 0..50 {
                lp.advance();
            }
            lp.q.clone()
        })
        .collect();
    let mut ctrl = Controller::new(&task.robot, task.control);
    let mut i = 0;
    group.bench_function("clearance_gradient_20_obstacles", |b| {
        b.iter(|| {
            i = (i + 1) % qs.len();
            ctrl.clearance_gradient(
                &task.robot,
                &task.world,
                black_box(&qs[i]),
                GradientMode::Analytic,
            )
        })
    });
    let mut lp = Loop::new(&task, task.control.mode, GradientMode::Analytic);
    group.bench_function("step_20_obstacles", |b| b.iter(|| lp.advance()));
    // The planner's clearance at the same configurations (no gradient):
    // on the real solids (capsules as bounds, each pair that they put
    // within reach evaluated on the meshes' hulls) and on the capsules.
    for (name, model) in [
        (
            "validator_clearance_exact_20_obstacles",
            CollisionModel::Exact,
        ),
        (
            "validator_clearance_capsules_20_obstacles",
            CollisionModel::Capsules,
        ),
    ] {
        let options = ValidatorOptions {
            collision_model: model,
            ..ValidatorOptions::default()
        };
        let mut v = MotionValidator::new(&task.robot, &task.world, options);
        let mut i = 0;
        group.bench_function(name, |b| {
            b.iter(|| {
                i = (i + 1) % qs.len();
                v.clearance(black_box(&qs[i]))
            })
        });
    }
    group.finish();
}

/// A closed UV sphere of about `n` triangles (centre, radius [m]).
fn uv_sphere(center: Vec3, radius: f64, n: usize) -> TriMesh {
    let lat = ((n as f64 / 3.2).sqrt() as usize).max(3);
    let lon = n / (2 * lat);
    let mut v = vec![center + Vec3::z() * radius, center - Vec3::z() * radius];
    for i in 1..lat {
        let th = std::f64::consts::PI * i as f64 / lat as f64;
        for j in 0..lon {
            let ph = std::f64::consts::TAU * j as f64 / lon as f64;
            v.push(center + Vec3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()) * radius);
        }
    }
    let ring = |i: usize, j: usize| (2 + (i - 1) * lon + j % lon) as u32;
    let mut t = Vec::new();
    for j in 0..lon {
        t.push([0, ring(1, j), ring(1, j + 1)]);
        t.push([1, ring(lat - 1, j + 1), ring(lat - 1, j)]);
        for i in 1..lat - 1 {
            t.push([ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)]);
            t.push([ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)]);
        }
    }
    TriMesh::new(v, t).expect("a valid sphere")
}

/// `n` points on the surface of the study's left cylinder (radius 5 cm,
/// 80 cm tall, at (0.3, -0.2, 0.4)) [m].
fn cylinder_cloud(n: usize) -> Vec<Vec3> {
    let mut rng = nullpath::math::Lcg::new(7);
    (0..n)
        .map(|_| {
            let th = rng.uniform(0.0, std::f64::consts::TAU);
            Vec3::new(
                0.3 + 0.05 * th.cos(),
                -0.2 + 0.05 * th.sin(),
                rng.uniform(0.0, 0.8),
            )
        })
        .collect()
}

/// The study's two cylinders (radius 5 cm, 80 cm tall, at (0.3, -+0.2,
/// 0.4)) as one closed mesh of 50,000 triangles: per cylinder 250 segments
/// around, 49 rings of side quads and two capped fans.
fn cylinders_mesh() -> TriMesh {
    let (seg, rings) = (250usize, 49usize);
    let (mut v, mut t) = (Vec::new(), Vec::new());
    for y in [-0.2, 0.2] {
        let base = v.len() as u32;
        let ring = |i: usize, j: usize| base + (i * seg + j % seg) as u32;
        for i in 0..=rings {
            let z = 0.8 * i as f64 / rings as f64;
            for j in 0..seg {
                let th = std::f64::consts::TAU * j as f64 / seg as f64;
                v.push(Vec3::new(0.3 + 0.05 * th.cos(), y + 0.05 * th.sin(), z));
            }
        }
        let (bottom, top) = (v.len() as u32, v.len() as u32 + 1);
        v.push(Vec3::new(0.3, y, 0.0));
        v.push(Vec3::new(0.3, y, 0.8));
        for j in 0..seg {
            for i in 0..rings {
                t.push([ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)]);
                t.push([ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)]);
            }
            t.push([bottom, ring(0, j + 1), ring(0, j)]);
            t.push([top, ring(rings, j), ring(rings, j + 1)]);
        }
    }
    TriMesh::new(v, t).expect("valid cylinders")
}

/// 100,000 points on the lateral surfaces of the study's two cylinders
/// (50,000 each) [m].
fn cylinders_cloud() -> Vec<Vec3> {
    let mut points = cylinder_cloud(50_000);
    points.extend(
        cylinder_cloud(50_000)
            .iter()
            .map(|p| p + Vec3::new(0.0, 0.4, 0.0)),
    );
    points
}

/// The study with its two cylinders replaced by `shape` (the only obstacle).
fn study_only(shape: ObstacleShape) -> Task {
    let mut task = study();
    task.world = World::new(&[Obstacle {
        name: "shape".into(),
        shape,
    }])
    .unwrap();
    task
}

/// One clearance + analytic gradient evaluation as `Controller::step` makes
/// it in the study's mode (nullspace_gradient): forward kinematics, the
/// closest pair warm-started from the last step's (the hint and the
/// proximity cache the controller keeps), J_p^T n at its witness point.
struct WarmClearance {
    eval: nullpath::control::ClearanceEval,
    hint: Option<(usize, ObstacleId)>,
    cache: nullpath::geometry::ProximityCache,
    jac: Jac3,
    grad: VecN,
}

impl WarmClearance {
    fn new(task: &Task) -> Self {
        Self {
            eval: nullpath::control::ClearanceEval::new(&task.robot),
            hint: None,
            cache: nullpath::geometry::ProximityCache::new(),
            jac: Jac3::zeros(task.robot.dof()),
            grad: VecN::zeros(task.robot.dof()),
        }
    }

    /// The closest pair's distance [m] at `q` (its gradient in `self.grad`).
    fn eval(&mut self, task: &Task, q: &[f64]) -> f64 {
        let robot = &task.robot;
        self.eval.update(robot, q);
        let Some(c) = task.world.closest_pair_cached(
            &self.eval.segments_w,
            &self.eval.radii,
            self.hint,
            &mut self.cache,
        ) else {
            return f64::INFINITY;
        };
        self.hint = Some((c.capsule, c.obstacle));
        let frame = robot.capsules[c.capsule].frame;
        robot.point_jacobian_into(
            &self.eval.poses_w,
            frame,
            &c.proximity.point_on_link,
            &mut self.jac,
        );
        self.grad.gemv_tr(1.0, &self.jac, &c.proximity.normal, 0.0);
        c.proximity.distance
    }
}

/// Consecutive configurations (1 ms apart) of one 40 s period of the
/// study run with `task`'s obstacles.
fn period_configurations(task: &Task) -> Vec<Vec<f64>> {
    let mut lp = Loop::new(task, task.control.mode, GradientMode::Analytic);
    (0..40_000)
        .map(|_| {
            lp.advance();
            lp.q.clone()
        })
        .collect()
}

/// The study with its left cylinder replaced by `shape`.
fn study_with(shape: ObstacleShape) -> Task {
    let mut task = study();
    let mut obstacles = task.world.obstacles().to_vec();
    obstacles[0].shape = shape;
    task.world = World::new(&obstacles).unwrap();
    task
}

/// Meshes and clouds: building the BVH of a 50,000-triangle mesh and of a
/// 100,000-point cloud, and one clearance + analytic gradient per control
/// step against each (consecutive configurations of the run, 1 ms apart,
/// so every cache is warm). Also prints the cloud's memory per million
/// points.
fn shapes(c: &mut Criterion) {
    use std::sync::Arc;
    let mut group = c.benchmark_group("shapes");
    group.sample_size(10);
    let center = Vec3::new(0.3, -0.2, 0.4);
    let mesh = uv_sphere(center, 0.05, 50_000);
    println!(
        "mesh: {} triangles, closed {}",
        mesh.triangles().len(),
        mesh.is_closed()
    );
    let (v, t) = (mesh.vertices().to_vec(), mesh.triangles().to_vec());
    group.bench_function("bvh_build_mesh_50k_triangles", |b| {
        b.iter(|| TriMesh::new(black_box(v.clone()), t.clone()).unwrap())
    });
    let points = cylinder_cloud(100_000);
    group.bench_function("bvh_build_cloud_100k_points", |b| {
        b.iter(|| PointCloud::new(black_box(points.clone()), 0.002, None).unwrap())
    });
    let million = PointCloud::new(cylinder_cloud(1_000_000), 0.002, None).unwrap();
    println!(
        "cloud memory: {:.1} MB per million points ({} B per point: points, BVH nodes)",
        million.heap_bytes() as f64 / 1e6,
        million.heap_bytes() / 1_000_000
    );
    drop(million);
    for (name, shape) in [
        (
            "clearance_gradient_mesh_50k_triangles",
            ObstacleShape::Mesh {
                mesh: Arc::new(mesh),
                rotation: nullpath::math::Rot3::identity(),
                translation: Vec3::zeros(),
            },
        ),
        (
            "clearance_gradient_cloud_100k_points",
            ObstacleShape::PointCloud {
                cloud: Arc::new(PointCloud::new(points.clone(), 0.002, None).unwrap()),
            },
        ),
    ] {
        // Cold: no hint (the clearance_gradient call alone keeps none), in
        // a scene where the shape is the farther obstacle most of the time.
        let task = study_with(shape);
        let mut lp = Loop::new(&task, task.control.mode, GradientMode::Analytic);
        for _ in 0..2000 {
            lp.advance();
        }
        let qs: Vec<Vec<f64>> = (0..2000)
            .map(|_| {
                lp.advance();
                lp.q.clone()
            })
            .collect();
        let mut ctrl = Controller::new(&task.robot, task.control);
        let mut i = 0;
        group.bench_function(name, |b| {
            b.iter(|| {
                i = (i + 1) % qs.len();
                ctrl.clearance_gradient(
                    &task.robot,
                    &task.world,
                    black_box(&qs[i]),
                    GradientMode::Analytic,
                )
            })
        });
    }
    // Warm: the study with both cylinders as one 50,000-triangle mesh or
    // one 100,000-point cloud (the only obstacle, so every closest pair is
    // a mesh or cloud pair), consecutive configurations over a whole
    // period; one clearance + gradient as the step makes it (warm hint),
    // and the whole control step.
    for (name, shape) in [
        (
            "mesh_50k_triangles",
            ObstacleShape::Mesh {
                mesh: Arc::new(cylinders_mesh()),
                rotation: nullpath::math::Rot3::identity(),
                translation: Vec3::zeros(),
            },
        ),
        (
            "cloud_100k_points",
            ObstacleShape::PointCloud {
                cloud: Arc::new(PointCloud::new(cylinders_cloud(), 0.002, None).unwrap()),
            },
        ),
    ] {
        let task = study_only(shape);
        let qs = period_configurations(&task);
        let mut warm = WarmClearance::new(&task);
        let mut i = 0;
        group.bench_function(format!("clearance_gradient_warm_{name}"), |b| {
            b.iter(|| {
                i = (i + 1) % qs.len();
                warm.eval(&task, black_box(&qs[i]))
            })
        });
        let mut lp = Loop::new(&task, task.control.mode, GradientMode::Analytic);
        group.bench_function(format!("step_{name}"), |b| b.iter(|| lp.advance()));
    }
    group.finish();
}

fn whole_run(c: &mut Criterion) {
    let task = study();
    let mut group = c.benchmark_group("run");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(5));
    group.bench_function("study", |b| b.iter(|| sim::run(&task).unwrap()));
    group.finish();
}

/// `NULLPATH_PROFILE_SHAPE=mesh|cloud`: where a clearance + gradient step
/// against the `shapes` group's mesh or cloud goes (no criterion): the
/// time of the whole call and of its pieces (forward kinematics, the
/// closest-pair scan), and the search counts per step and per capsule (a
/// full search, and one below the step's minimum as a perfect limit).
fn profile_shape(kind: &str) {
    use nullpath::control::ClearanceEval;
    use nullpath::geometry::shape::take_search_stats;
    use std::sync::Arc;
    use std::time::Instant;
    let shape = match kind {
        "mesh" => ObstacleShape::Mesh {
            mesh: Arc::new(cylinders_mesh()),
            rotation: nullpath::math::Rot3::identity(),
            translation: Vec3::zeros(),
        },
        _ => ObstacleShape::PointCloud {
            cloud: Arc::new(PointCloud::new(cylinders_cloud(), 0.002, None).unwrap()),
        },
    };
    let task = study_only(shape);
    let qs = period_configurations(&task);
    let robot = &task.robot;
    let mut warm = WarmClearance::new(&task);
    let passes: usize = std::env::var("NULLPATH_PROFILE_PASSES")
        .ok()
        .and_then(|p| p.parse().ok())
        .unwrap_or(2);
    let mut min = f64::INFINITY;
    take_search_stats();
    let started = Instant::now();
    for _ in 0..passes {
        for q in &qs {
            min = min.min(warm.eval(&task, black_box(q)));
        }
    }
    let calls = (passes * qs.len()) as f64;
    let step_us = started.elapsed().as_secs_f64() * 1e6 / calls;
    let s = take_search_stats();
    println!(
        "{kind}: warm clearance + gradient {step_us:.2} us (min {min:.5} m); per step {:.2} searches ({:.2} from near-triangle lists), {:.1} nodes, {:.1} primitives, {:.1} exact, {:.4} full",
        s.queries as f64 / calls,
        s.listed as f64 / calls,
        s.nodes as f64 / calls,
        s.primitives as f64 / calls,
        s.exact as f64 / calls,
        s.full_searches as f64 / calls
    );
    let mut eval = ClearanceEval::new(robot);
    let started = Instant::now();
    for _ in 0..passes {
        for q in &qs {
            eval.update(robot, black_box(q));
        }
    }
    let fk_us = started.elapsed().as_secs_f64() * 1e6 / calls;
    println!("{kind}: of which fk + segments {fk_us:.2} us");
    if std::env::var("NULLPATH_PROFILE_PASSES").is_ok() {
        return;
    }
    // Per capsule against the shape, every 10th configuration.
    let n = robot.capsules.len();
    let (mut full, mut limited) = (vec![(0u64, 0u64, 0u64); n], vec![(0u64, 0u64, 0u64); n]);
    let mut closest = vec![0usize; n];
    let (mut t_full, mut t_lim) = (vec![0.0; n], vec![0.0; n]);
    let mut m = 0.0;
    for q in qs.iter().step_by(10) {
        m += 1.0;
        eval.update(robot, q);
        let c = task
            .world
            .closest_pair(&eval.segments_w, &eval.radii, None)
            .unwrap();
        closest[c.capsule] += 1;
        take_search_stats();
        for k in 0..n {
            let (a, b) = &eval.segments_w[k];
            let r = eval.radii[k];
            let t = Instant::now();
            black_box(task.world.proximity(a, b, r, ObstacleId(0)));
            t_full[k] += t.elapsed().as_secs_f64();
            let s = take_search_stats();
            full[k].0 += u64::from(s.nodes);
            full[k].1 += u64::from(s.exact);
            full[k].2 += u64::from(s.queries);
            let t = Instant::now();
            black_box(
                task.world
                    .proximity_within(a, b, r, ObstacleId(0), c.proximity.distance),
            );
            t_lim[k] += t.elapsed().as_secs_f64();
            let s = take_search_stats();
            limited[k].0 += u64::from(s.nodes);
            limited[k].1 += u64::from(s.exact);
            limited[k].2 += u64::from(s.queries);
        }
    }
    for k in 0..n {
        println!(
            "{kind}: capsule {k}: closest in {:.0} %; full {:.0} nodes {:.1} exact {:.2} us; below the minimum {:.2} searches {:.0} nodes {:.1} exact {:.2} us",
            100.0 * closest[k] as f64 / m,
            full[k].0 as f64 / m,
            full[k].1 as f64 / m,
            t_full[k] * 1e6 / m,
            limited[k].2 as f64 / m,
            limited[k].0 as f64 / m,
            limited[k].1 as f64 / m,
            t_lim[k] * 1e6 / m,
        );
    }
}

/// `NULLPATH_PROFILE_BUILD=mesh|cloud`: builds of the `shapes` group's
/// 50,000-triangle mesh or 100,000-point cloud, no criterion (for perf):
/// the fastest and the median build time [ms] of `NULLPATH_PROFILE_PASSES`
/// (default 20).
fn profile_build(kind: &str) {
    use std::time::Instant;
    let passes: usize = std::env::var("NULLPATH_PROFILE_PASSES")
        .ok()
        .and_then(|p| p.parse().ok())
        .unwrap_or(20);
    let mesh = uv_sphere(Vec3::new(0.3, -0.2, 0.4), 0.05, 50_000);
    let (v, t) = (mesh.vertices().to_vec(), mesh.triangles().to_vec());
    let points = cylinder_cloud(100_000);
    let mut ms: Vec<f64> = (0..passes)
        .map(|_| {
            let started = Instant::now();
            if kind == "mesh" {
                black_box(TriMesh::new(v.clone(), t.clone()).unwrap());
            } else {
                black_box(PointCloud::new(points.clone(), 0.002, None).unwrap());
            }
            started.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    ms.sort_by(f64::total_cmp);
    println!(
        "{kind}: build fastest {:.2} ms, median {:.2} ms over {passes}",
        ms[0],
        ms[passes / 2]
    );
}

/// `NULLPATH_PROFILE_STEPS=N`: N analytic steps, no criterion (for callgrind).
fn profile(steps: u64) {
    let n = std::env::var("NULLPATH_PROFILE_OBSTACLES").ok().map(|s| {
        s.parse::<usize>()
            .expect("NULLPATH_PROFILE_OBSTACLES: a count")
    });
    let scenario = std::env::var("NULLPATH_PROFILE_SCENARIO").ok();
    let task = match (n, scenario) {
        (Some(n), _) => scale_task(n),
        (None, Some(name)) => {
            let spec = TaskSpec::from_json(
                task::scenario(&name).expect("NULLPATH_PROFILE_SCENARIO: a built-in scenario"),
            )
            .unwrap();
            Task::from_spec(&spec, &Limits::default()).unwrap()
        }
        (None, None) => study(),
    };
    let mut lp = Loop::new(&task, task.control.mode, GradientMode::Analytic);
    let (mut min, mut penetrating) = (f64::INFINITY, 0);

    let started = std::time::Instant::now();
    for _ in 0..steps {
        let d = lp.advance();
        min = min.min(d);
        penetrating += usize::from(d < 0.0);
    }
    let us = started.elapsed().as_secs_f64() * 1e6 / steps as f64;
    println!(
        "profiled {steps} steps on {} obstacles: {us:.3} us per step, min clearance {min:.4} m, {penetrating} steps in collision, q = {:?}",
        task.world.len(),
        lp.q
    );
}

fn main() {
    if let Ok(kind) = std::env::var("NULLPATH_PROFILE_SHAPE") {
        profile_shape(&kind);
        return;
    }
    if let Ok(kind) = std::env::var("NULLPATH_PROFILE_BUILD") {
        profile_build(&kind);
        return;
    }
    if let Ok(steps) = std::env::var("NULLPATH_PROFILE_STEPS") {
        profile(steps.parse().expect("NULLPATH_PROFILE_STEPS: a count"));
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    kinematics(&mut c);
    clearance(&mut c);
    control_step(&mut c);
    scale(&mut c);
    panda(&mut c);
    shapes(&mut c);
    whole_run(&mut c);
    c.final_summary();
}
