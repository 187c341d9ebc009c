//! `gradcheck`: analytic grad V (n^T J_p at the witness) against central
//! differences of V(q) at random collision-free configurations.

use serde::Serialize;

use crate::control::{ClearanceEval, Controller, GradientMode};
use crate::geometry::query::self_pair;
use crate::geometry::{Counterpart, ObstacleId, Pair, World};
use crate::math::Lcg;
use crate::robot::Robot;

/// Options of the check.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GradcheckOptions {
    /// Configurations to check (ties excluded are replaced by new draws).
    pub samples: usize,
    /// RNG seed.
    pub seed: u64,
    /// Central-difference step [rad].
    pub step: f64,
    /// Pairs whose distances differ by less than this are a tie of the min [m].
    pub tie_tolerance_m: f64,
}

impl Default for GradcheckOptions {
    fn default() -> Self {
        Self {
            samples: 100,
            seed: 1,
            step: 1e-6,
            tie_tolerance_m: 1e-5,
        }
    }
}

/// A configuration left out because two pairs tie for the minimum.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TieExcluded {
    /// The configuration [rad].
    pub q: Vec<f64>,
    /// First pair: link, obstacle, distance [m].
    pub first: (String, String, f64),
    /// Second pair.
    pub second: (String, String, f64),
}

/// One checked configuration.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GradcheckOutcome {
    /// The configuration [rad].
    pub q: Vec<f64>,
    /// V(q) [m].
    pub clearance_m: f64,
    /// Closest link.
    pub link: String,
    /// Closest obstacle.
    pub obstacle: String,
    /// |analytic - numeric| / max(|analytic|, |numeric|) (2-norms; 0 when both vanish).
    pub rel_diff: f64,
    /// max |analytic - numeric| [m/rad].
    pub max_abs_diff: f64,
}

/// Result of the check.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GradcheckReport {
    /// Checked configurations.
    pub checked: Vec<GradcheckOutcome>,
    /// Excluded (ties of the min).
    pub excluded_ties: Vec<TieExcluded>,
    /// Largest relative difference over `checked`.
    pub max_rel_diff: f64,
    /// Configurations drawn in collision and redrawn.
    pub redrawn_in_collision: usize,
}

fn draw(robot: &Robot, rng: &mut Lcg) -> Vec<f64> {
    robot
        .joints
        .iter()
        .map(|j| {
            let lo = j.lower.max(-std::f64::consts::PI);
            let hi = j.upper.min(std::f64::consts::PI);
            rng.uniform(lo, hi)
        })
        .collect()
}

/// All pairs (link-obstacle and checked link-link) sorted by distance, ascending.
fn sorted_pairs(eval: &ClearanceEval, world: &World) -> Vec<Pair> {
    let mut v = Vec::new();
    for (c, ((a, b), r)) in eval.segments_w.iter().zip(&eval.radii).enumerate() {
        for o in 0..world.len() {
            let obstacle = ObstacleId(o);
            v.push(Pair {
                capsule: c,
                other: Counterpart::Obstacle(obstacle),
                proximity: world.proximity(a, b, *r, obstacle),
            });
        }
    }
    for &(i, j) in &eval.self_pairs {
        v.push(self_pair(&eval.segments_w, &eval.radii, i, j));
    }
    v.sort_by(|x, y| x.proximity.distance.total_cmp(&y.proximity.distance));
    v
}

/// Compare the gradients; needs at least one obstacle and one capsule.
pub fn gradcheck(robot: &Robot, world: &World, options: &GradcheckOptions) -> GradcheckReport {
    let mut rng = Lcg::new(options.seed);
    let mut control = crate::control::ControlOptions {
        numeric_step: options.step,
        ..Default::default()
    };
    control.k0 = 1.0;
    let mut ctrl = Controller::new(robot, control);
    let mut eval = ClearanceEval::new(robot);
    let mut report = GradcheckReport {
        checked: Vec::new(),
        excluded_ties: Vec::new(),
        max_rel_diff: 0.0,
        redrawn_in_collision: 0,
    };
    if (world.is_empty() && robot.self_pairs.is_empty()) || robot.capsules.is_empty() {
        return report;
    }
    let name = |c: usize, o: Counterpart| {
        let p = crate::sim::pair_name(robot, world, c, o);
        (p.link, p.obstacle)
    };
    let max_draws = options.samples * 1000 + 1000;
    let mut draws = 0;
    while report.checked.len() < options.samples && draws < max_draws {
        draws += 1;
        let q = draw(robot, &mut rng);
        eval.update(robot, &q);
        let pairs = sorted_pairs(&eval, world);
        if pairs[0].proximity.distance <= 0.0 {
            report.redrawn_in_collision += 1;
            continue;
        }
        // A tie of the min makes V non-differentiable only when the tied
        // pairs pull in different directions (two capsules meeting at a
        // joint share the witness and the gradient: no tie).
        if let Some(second) = pairs.get(1) {
            let first = &pairs[0];
            if second.proximity.distance - first.proximity.distance < options.tie_tolerance_m {
                let g1 = ctrl.pair_gradient(robot, &q, first);
                let g2 = ctrl.pair_gradient(robot, &q, second);
                if (&g1 - &g2).norm() > 1e-9 * g1.norm().max(g2.norm()).max(1e-12) {
                    let (l1, o1) = name(first.capsule, first.other);
                    let (l2, o2) = name(second.capsule, second.other);
                    report.excluded_ties.push(TieExcluded {
                        q,
                        first: (l1, o1, first.proximity.distance),
                        second: (l2, o2, second.proximity.distance),
                    });
                    continue;
                }
            }
        }
        let pair = ctrl
            .clearance_gradient(robot, world, &q, GradientMode::Analytic)
            .expect("pairs present");
        let analytic = ctrl.gradient().clone();
        ctrl.clearance_gradient(robot, world, &q, GradientMode::Numeric);
        let numeric = ctrl.gradient().clone();
        let diff = &analytic - &numeric;
        let scale = analytic.norm().max(numeric.norm());
        let rel = if scale > 0.0 {
            diff.norm() / scale
        } else {
            0.0
        };
        report.max_rel_diff = report.max_rel_diff.max(rel);
        let (link, obstacle) = name(pair.capsule, pair.other);
        report.checked.push(GradcheckOutcome {
            q,
            clearance_m: pair.proximity.distance,
            link,
            obstacle,
            rel_diff: rel,
            max_abs_diff: diff.amax(),
        });
    }
    report
}
