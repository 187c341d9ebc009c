//! Reproducible scale scenes: N cylinders, spheres and boxes scattered
//! around the study path, none within a clearance of the arm's start
//! configuration. Used by the benchmarks (`benches/step.rs`,
//! `nullpath bench --obstacles N`) and the broad-phase tests. They run the
//! study task (IK onto its path, its sweep), so they sit above `sim`, not in
//! `geometry`.

use crate::geometry::{Obstacle, ObstacleId, ObstacleShape, World};
use crate::math::{rot_from_rpy, Lcg, Vec3};

/// Where and how a scale scene is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneOptions {
    /// Lower corner of the box the obstacle centres are drawn in [m].
    pub region_min: Vec3,
    /// Upper corner of that box [m].
    pub region_max: Vec3,
    /// Smallest allowed signed distance [m] between an obstacle and any link
    /// capsule of the start configuration; closer obstacles are redrawn.
    pub clearance: f64,
    /// Obstacles closer than this [m] to the flange path (the study line) are
    /// redrawn, leaving the end-effector a free corridor.
    pub path_keep_out: f64,
    /// Obstacles closer than this [m] to the arm anywhere along the study's
    /// own run (sampled every 0.5 s) are redrawn, so that the arm can follow
    /// the path among them; 0 disables the test.
    pub sweep_keep_out: f64,
    /// Characteristic obstacle size [m] for up to 20 obstacles; above that it
    /// shrinks as (20 / n)^(1/3) so the occupied volume stays about constant.
    pub size: f64,
}

impl Default for SceneOptions {
    fn default() -> Self {
        Self {
            region_min: Vec3::new(-0.1, -0.6, 0.0),
            region_max: Vec3::new(1.0, 0.6, 0.9),
            clearance: 0.01,
            path_keep_out: 0.1,
            sweep_keep_out: 0.05,
            size: 0.05,
        }
    }
}

/// The study path [m]: the flange line P_A-P_B of `assets/scenarios/study.json`.
const STUDY_PATH: ([f64; 3], [f64; 3]) = ([0.617, -0.2, 0.199], [0.617, 0.2, 0.199]);

/// The link capsules (axis segments [m], radii [m]) of the study's start
/// configuration: the ready pose refined by IK onto p_d(t_start), exactly as
/// [`crate::sim::run`] starts.
pub fn study_start_capsules() -> (Vec<(Vec3, Vec3)>, Vec<f64>) {
    use crate::control::{solve_position_ik, ClearanceEval};
    use crate::task::{scenario, Limits, Start, Task, TaskSpec};
    let text = scenario("study").expect("the study is embedded");
    let spec = TaskSpec::from_json(text).expect("the embedded study parses");
    let task = Task::from_spec(&spec, &Limits::default()).expect("the embedded study is valid");
    let q = match &task.start {
        Start::Exact(q) => q.clone(),
        Start::Seed(seed, ik) => {
            let target = task.trajectory.desired(task.t_start).position;
            solve_position_ik(&task.robot, seed, &target, ik).q
        }
    };
    let mut eval = ClearanceEval::new(&task.robot);
    eval.update(&task.robot, &q);
    (eval.segments_w, eval.radii)
}

/// The link capsules (segment [m], radius [m]) of the study's run every
/// `every_s` seconds.
pub fn study_sweep_capsules(every_s: f64) -> Vec<(Vec3, Vec3, f64)> {
    use crate::control::ClearanceEval;
    use crate::task::{scenario, Limits, Task, TaskSpec};
    let text = scenario("study").expect("the study is embedded");
    let spec = TaskSpec::from_json(text).expect("the embedded study parses");
    let task = Task::from_spec(&spec, &Limits::default()).expect("the embedded study is valid");
    let out = crate::sim::run(&task).expect("the study runs");
    let mut eval = ClearanceEval::new(&task.robot);
    let mut next = 0.0;
    let mut capsules = Vec::new();
    for sample in &out.samples {
        if sample.t + 1e-9 < next {
            continue;
        }
        next += every_s;
        eval.update(&task.robot, &sample.q);
        for ((a, b), r) in eval.segments_w.iter().zip(&eval.radii) {
            capsules.push((*a, *b, *r));
        }
    }
    capsules
}

/// `n` obstacles around the study path, reproducible from `seed`, none
/// within 1 cm of the study's start configuration nor within 5 cm of the
/// arm along the study's run (see [`SceneOptions`]).
pub fn scale_scene(seed: u64, n: usize) -> Vec<Obstacle> {
    let (segments_w, radii) = study_start_capsules();
    let options = SceneOptions::default();
    let sweep = study_sweep_capsules(0.5);
    let mut rng = Lcg::new(seed);
    let size = options.size * (20.0 / n.max(1) as f64).cbrt().min(1.0);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let obstacle = draw(&mut rng, out.len(), size, &options);
        if clear(&obstacle, &segments_w, &radii, &options)
            && clear_of_sweep(&obstacle, &sweep, options.sweep_keep_out)
        {
            out.push(obstacle);
        }
    }
    out
}

/// True when the obstacle is at least `margin` [m] from every capsule.
fn clear_of_sweep(obstacle: &Obstacle, capsules: &[(Vec3, Vec3, f64)], margin: f64) -> bool {
    if margin <= 0.0 {
        return true;
    }
    let (center, ball) = obstacle.shape.bounding_ball();
    let mut probe = None;
    capsules.iter().all(|(a, b, r)| {
        let mid = (a + b) / 2.0;
        if (mid - center).norm() - (b - a).norm() / 2.0 - r - ball >= margin {
            return true;
        }
        let world = probe.get_or_insert_with(|| {
            World::new(std::slice::from_ref(obstacle)).expect("drawn sizes are positive")
        });
        world.proximity(a, b, *r, ObstacleId(0)).distance >= margin
    })
}

/// The start-clearance and path keep-out tests of [`scale_scene_around`].
fn clear(
    obstacle: &Obstacle,
    segments_w: &[(Vec3, Vec3)],
    radii: &[f64],
    options: &SceneOptions,
) -> bool {
    let (path_a, path_b) = (Vec3::from(STUDY_PATH.0), Vec3::from(STUDY_PATH.1));
    let probe = World::new(std::slice::from_ref(obstacle)).expect("drawn sizes are positive");
    let clear_of = |a: &Vec3, b: &Vec3, r: f64, margin: f64| {
        probe.proximity(a, b, r, ObstacleId(0)).distance >= margin
    };
    segments_w
        .iter()
        .zip(radii)
        .all(|((a, b), r)| clear_of(a, b, *r, options.clearance))
        && clear_of(&path_a, &path_b, 0.0, options.path_keep_out)
}

/// `n` obstacles drawn with `options`, kept `options.clearance` away from the
/// capsules (`segments_w[i]`, `radii[i]`) and `options.path_keep_out` from
/// the study path (no sweep test): cylinders, spheres and boxes in turn,
/// with random sizes and orientations. A rejected draw is redrawn, so the
/// result always has `n` obstacles (for any sensible region).
pub fn scale_scene_around(
    seed: u64,
    n: usize,
    segments_w: &[(Vec3, Vec3)],
    radii: &[f64],
    options: &SceneOptions,
) -> Vec<Obstacle> {
    let mut rng = Lcg::new(seed);
    let size = options.size * (20.0 / n.max(1) as f64).cbrt().min(1.0);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let obstacle = draw(&mut rng, out.len(), size, options);
        if clear(&obstacle, segments_w, radii, options) {
            out.push(obstacle);
        }
    }
    out
}

/// One random obstacle (kind by index: cylinder, sphere, box).
fn draw(rng: &mut Lcg, i: usize, size: f64, options: &SceneOptions) -> Obstacle {
    let (lo, hi) = (options.region_min, options.region_max);
    let center = Vec3::new(
        rng.uniform(lo.x, hi.x),
        rng.uniform(lo.y, hi.y),
        rng.uniform(lo.z, hi.z),
    );
    let (name, shape) = match i % 3 {
        0 => {
            // Uniform direction on the sphere.
            let z: f64 = rng.uniform(-1.0, 1.0);
            let phi = rng.uniform(0.0, std::f64::consts::TAU);
            let s = (1.0 - z * z).max(0.0).sqrt();
            (
                "cylinder",
                ObstacleShape::Cylinder {
                    center,
                    axis: Vec3::new(s * phi.cos(), s * phi.sin(), z),
                    radius: rng.uniform(0.5, 1.0) * size,
                    height: rng.uniform(1.0, 4.0) * size,
                },
            )
        }
        1 => (
            "sphere",
            ObstacleShape::Sphere {
                center,
                radius: rng.uniform(0.5, 1.0) * size,
            },
        ),
        _ => {
            let half_extents = Vec3::new(
                rng.uniform(0.5, 1.5) * size,
                rng.uniform(0.5, 1.5) * size,
                rng.uniform(0.5, 1.5) * size,
            );
            let pi = std::f64::consts::PI;
            let rotation = rot_from_rpy(
                rng.uniform(-pi, pi),
                rng.uniform(-pi, pi),
                rng.uniform(-pi, pi),
            );
            (
                "box",
                ObstacleShape::Box {
                    center,
                    half_extents,
                    rotation,
                },
            )
        }
    };
    Obstacle {
        name: format!("{name}_{i}"),
        shape,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_scenes_are_reproducible_and_clear_of_the_start() {
        let (segments_w, radii) = study_start_capsules();
        for n in [2, 20, 200] {
            let scene = scale_scene(5, n);
            assert_eq!(scene.len(), n);
            assert_eq!(scene, scale_scene(5, n));
            let world = World::new(&scene).unwrap();
            let min = world
                .closest_pair(&segments_w, &radii, None)
                .unwrap()
                .proximity
                .distance;
            assert!(min >= 0.01, "n = {n}: start clearance {min} m");
        }
        assert_ne!(scale_scene(5, 20), scale_scene(6, 20));
    }
}
