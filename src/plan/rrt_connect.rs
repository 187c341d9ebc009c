//! Bidirectional RRT-Connect (Kuffner & LaValle 2000) in joint space, every
//! edge certified by the [`MotionValidator`]: an extension advances from
//! the nearest node towards the sample by conservative advancement and
//! keeps the certified prefix, so no edge is ever checked at a resolution.
//! Before the trees grow, a few random two-segment "bridge" paths through
//! a configuration near the start-goal midpoint are tried (most problems
//! of the MotionBenchMaker development set have one; a blocked bridge is
//! refused by near-contact probes for a few cheap evaluations).

use std::time::Instant;

use super::validator::MotionValidator;
use crate::math::Lcg;

/// Settings of the RRT-Connect search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RrtOptions {
    /// Longest extension towards a sample [rad] (joint-space L2).
    pub range: f64,
    /// Probability of sampling the other tree's root (0..1).
    pub goal_bias: f64,
    /// Seed of the sampler (the search is deterministic for a seed).
    pub seed: u64,
    /// Wall-clock limit of the search [s].
    pub time_limit_s: f64,
    /// Node cap per tree (memory bound).
    pub max_nodes: usize,
    /// Try the direct start-goal motion before growing the trees (off when
    /// the caller already tried it).
    pub try_direct: bool,
    /// Two-segment paths start -> m -> goal tried before the trees grow
    /// (0 = none; see [`rrt_connect`]).
    pub bridges: usize,
}

impl Default for RrtOptions {
    fn default() -> Self {
        Self {
            range: 1.0,
            goal_bias: 0.05,
            seed: 1,
            time_limit_s: 1.0,
            max_nodes: 100_000,
            try_direct: true,
            bridges: 100,
        }
    }
}

/// Why the search ended without a path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SearchFailure {
    /// The time limit passed.
    TimeLimit,
    /// A tree reached `max_nodes`.
    NodeLimit,
}

/// Outcome of a search: the certified waypoints from start to goal, or why not.
#[derive(Clone, Debug, PartialEq)]
pub struct SearchResult {
    /// Waypoints [rad] (start first, goal last), or the failure.
    pub path: Result<Vec<Vec<f64>>, SearchFailure>,
    /// Nodes in both trees.
    pub nodes: usize,
    /// Samples drawn.
    pub iterations: usize,
}

struct Tree {
    n: usize,
    q: Vec<f64>,
    parent: Vec<usize>,
}

impl Tree {
    fn new(root: &[f64]) -> Self {
        Self {
            n: root.len(),
            q: root.to_vec(),
            parent: vec![usize::MAX],
        }
    }

    fn len(&self) -> usize {
        self.parent.len()
    }

    fn node(&self, i: usize) -> &[f64] {
        &self.q[i * self.n..(i + 1) * self.n]
    }

    fn push(&mut self, q: &[f64], parent: usize) -> usize {
        self.q.extend_from_slice(q);
        self.parent.push(parent);
        self.parent.len() - 1
    }

    /// Nearest node by joint-space L2 (linear scan).
    fn nearest(&self, q: &[f64]) -> usize {
        let mut best = (f64::INFINITY, 0);
        for i in 0..self.len() {
            let d: f64 = self
                .node(i)
                .iter()
                .zip(q)
                .map(|(a, b)| (a - b) * (a - b))
                .sum();
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }

    /// Root-to-node path.
    fn path_to(&self, mut i: usize) -> Vec<Vec<f64>> {
        let mut out = Vec::new();
        while i != usize::MAX {
            out.push(self.node(i).to_vec());
            i = self.parent[i];
        }
        out.reverse();
        out
    }
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Fraction of a blocked advancement kept as the new node.
const BACK_OFF: f64 = 0.7;

/// What an extension did.
enum Extend {
    /// Reached the target (node index).
    Reached(usize),
    /// Advanced part of the way (node index).
    Advanced(usize),
    /// No progress.
    Trapped,
}

/// Advance `tree` from its node nearest to `target` towards it, at most
/// `range` [rad] (no limit with `f64::INFINITY`), keeping the certified
/// prefix as a new node.
fn extend(
    tree: &mut Tree,
    target: &[f64],
    range: f64,
    validator: &mut MotionValidator<'_>,
    scratch: &mut Vec<f64>,
) -> Extend {
    let near = tree.nearest(target);
    let from = tree.node(near).to_vec();
    let d = distance(&from, target);
    if d == 0.0 {
        return Extend::Reached(near);
    }
    let scale = (range / d).min(1.0);
    scratch.clear();
    scratch.extend(from.iter().zip(target).map(|(a, b)| a + scale * (b - a)));
    let Some(s) = validator.advance(&from, scratch) else {
        return Extend::Trapped;
    };
    if s * scale * d < 1e-6 {
        return Extend::Trapped;
    }
    if s == 1.0 && scale == 1.0 {
        let i = tree.push(target, near);
        return Extend::Reached(i);
    }
    // Blocked: keep the node back from the contact the advancement stopped
    // at, so that later extensions from it do not start inside the margin.
    let s = if s == 1.0 { 1.0 } else { s * BACK_OFF };
    let q: Vec<f64> = from
        .iter()
        .zip(scratch.iter())
        .map(|(a, b)| if s == 1.0 { *b } else { a + s * (b - a) })
        .collect();
    Extend::Advanced(tree.push(&q, near))
}

/// Bridges before the trees: up to [`RrtOptions::bridges`] two-segment
/// paths start -> m -> goal, m drawn around the start-goal midpoint in a box
/// that widens linearly to the whole joint range over the attempts (its own
/// sampler, so the search after failed bridges is the one without them).
/// Each is probed first (m: a blocked one costs one near-contact
/// evaluation), then both segments certified together, level by level
/// ([`MotionValidator::check_motions`]: a bridge blocked on its second
/// segment is refused before the first is covered finely).
/// None once the search's time limit has passed.
fn bridge(
    start: &[f64],
    goal: &[f64],
    bounds: &[(f64, f64)],
    validator: &mut MotionValidator<'_>,
    options: &RrtOptions,
    began: Instant,
) -> Option<Vec<Vec<f64>>> {
    let mut rng = Lcg::new(options.seed ^ BRIDGE_SEED);
    let mut mid = vec![0.0; start.len()];
    for k in 0..options.bridges {
        if began.elapsed().as_secs_f64() > options.time_limit_s || validator.cancelled() {
            return None;
        }
        let spread = (k + 1) as f64 / options.bridges as f64;
        for (m, ((s, g), (lo, hi))) in mid.iter_mut().zip(start.iter().zip(goal).zip(bounds)) {
            let half_width = spread * 0.5 * (hi - lo);
            *m = (0.5 * (s + g) + rng.uniform(-half_width, half_width)).clamp(*lo, *hi);
        }
        if validator.probe_state(&mid) && validator.check_motions(&[(start, &mid), (&mid, goal)]) {
            return Some(vec![start.to_vec(), mid, goal.to_vec()]);
        }
    }
    None
}

/// Seed offset of the bridge sampler.
const BRIDGE_SEED: u64 = 0x9e37_79b9_7f4a_7c15;

/// RRT-Connect from `start` to `goal` (both valid states: the caller
/// checks them). Every edge of the returned path is certified.
pub fn rrt_connect(
    start: &[f64],
    goal: &[f64],
    validator: &mut MotionValidator<'_>,
    options: &RrtOptions,
) -> SearchResult {
    let began = Instant::now();
    // The direct motion first: it is free in some problems.
    if options.try_direct && validator.check_motion(start, goal) {
        return SearchResult {
            path: Ok(vec![start.to_vec(), goal.to_vec()]),
            nodes: 2,
            iterations: 0,
        };
    }
    let robot = validator.robot();
    let bounds: Vec<(f64, f64)> = robot
        .joints
        .iter()
        .map(|j| {
            (
                j.lower.max(-std::f64::consts::PI),
                j.upper.min(std::f64::consts::PI),
            )
        })
        .collect();
    let mut rng = Lcg::new(options.seed);
    if let Some(path) = bridge(start, goal, &bounds, validator, options, began) {
        return SearchResult {
            path: Ok(path),
            nodes: 3,
            iterations: 0,
        };
    }
    let mut trees = [Tree::new(start), Tree::new(goal)];
    let mut sample = vec![0.0; start.len()];
    let mut scratch = Vec::with_capacity(start.len());
    let mut iterations = 0usize;
    loop {
        if iterations % 16 == 0
            && (began.elapsed().as_secs_f64() > options.time_limit_s || validator.cancelled())
        {
            return SearchResult {
                path: Err(SearchFailure::TimeLimit),
                nodes: trees[0].len() + trees[1].len(),
                iterations,
            };
        }
        if trees[0].len() >= options.max_nodes || trees[1].len() >= options.max_nodes {
            return SearchResult {
                path: Err(SearchFailure::NodeLimit),
                nodes: trees[0].len() + trees[1].len(),
                iterations,
            };
        }
        // Alternate which tree grows towards the sample.
        let a = iterations % 2;
        let b = 1 - a;
        iterations += 1;
        if rng.uniform(0.0, 1.0) < options.goal_bias {
            sample.copy_from_slice(trees[b].node(0));
        } else {
            for (s, (lo, hi)) in sample.iter_mut().zip(&bounds) {
                *s = rng.uniform(*lo, *hi);
            }
        }
        let new = match extend(
            &mut trees[a],
            &sample,
            options.range,
            validator,
            &mut scratch,
        ) {
            Extend::Trapped => continue,
            Extend::Reached(i) | Extend::Advanced(i) => i,
        };
        let q_new = trees[a].node(new).to_vec();
        // Connect: the other tree advances towards the new node in one
        // conservative advancement. When it is blocked, advancing again
        // from the kept node meets the same contact (nodes piling up before
        // it), so the connection stops there.
        if let Extend::Reached(j) = extend(
            &mut trees[b],
            &q_new,
            f64::INFINITY,
            validator,
            &mut scratch,
        ) {
            let mut pa = trees[a].path_to(new);
            let mut pb = trees[b].path_to(j);
            pb.pop(); // the meeting node is the last of pa
            pb.reverse();
            pa.extend(pb);
            if a == 1 {
                pa.reverse();
            }
            return SearchResult {
                path: Ok(pa),
                nodes: trees[0].len() + trees[1].len(),
                iterations,
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::ValidatorOptions;
    use crate::robot::builtin;

    /// Joint 1 swings the Panda from one side of a post to the other (the
    /// scenario panda_post_goal): the direct motion is blocked, a bridge (or,
    /// without bridges, the trees) goes around it, and every returned
    /// segment is certified and free when densely sampled. Bridges also
    /// keep the time limit.
    #[test]
    fn paths_around_a_post_are_certified_with_and_without_bridges() {
        let robot = builtin("panda").unwrap();
        let world = crate::plan::validator::post_world();
        let mut v = MotionValidator::new(&robot, &world, ValidatorOptions::default());
        let mut start = robot.named_state("ready").unwrap().to_vec();
        start[0] = -2.0;
        let mut goal = start.clone();
        goal[0] = 2.0;
        assert!(v.is_state_valid(&start) && v.is_state_valid(&goal));
        assert!(!v.check_motion(&start, &goal));
        for bridges in [100, 0] {
            let options = RrtOptions {
                bridges,
                ..RrtOptions::default()
            };
            let found = rrt_connect(&start, &goal, &mut v, &options);
            let path = found.path.expect("a path around the post");
            if bridges > 0 {
                assert_eq!(found.nodes, 3, "a bridge goes over or around the post");
                assert_eq!(path.len(), 3);
            }
            assert_eq!(path.first().unwrap(), &start);
            assert_eq!(path.last().unwrap(), &goal);
            for w in path.windows(2) {
                assert!(v.check_motion(&w[0], &w[1]));
                for k in 0..=200 {
                    let s = k as f64 / 200.0;
                    let q: Vec<f64> = w[0]
                        .iter()
                        .zip(&w[1])
                        .map(|(a, b)| a + s * (b - a))
                        .collect();
                    assert!(v.clearance(&q) > 0.0);
                }
            }
        }
        let options = RrtOptions {
            time_limit_s: 1e-9,
            ..RrtOptions::default()
        };
        let found = rrt_connect(&start, &goal, &mut v, &options);
        assert_eq!(found.path, Err(SearchFailure::TimeLimit));
    }

    /// A cancelled validator refuses every motion, and the search, the
    /// simplification and `solve_with` stop at once with a 30 s time limit.
    #[test]
    fn a_cancelled_plan_stops_at_once() {
        use std::sync::atomic::AtomicBool;
        let robot = builtin("panda").unwrap();
        let world = crate::plan::validator::post_world();
        let cancel = AtomicBool::new(true);
        let mut start = robot.named_state("ready").unwrap().to_vec();
        start[0] = -2.0;
        let mut goal = start.clone();
        goal[0] = 2.0;
        let mut v = MotionValidator::new(&robot, &world, ValidatorOptions::default())
            .with_cancel(Some(&cancel));
        assert!(v.cancelled());
        let mut near = start.clone();
        near[0] += 1e-3;
        assert!(
            !v.check_motion(&start, &near),
            "a cancelled validator refuses"
        );
        let options = RrtOptions {
            time_limit_s: 30.0,
            ..RrtOptions::default()
        };
        let began = std::time::Instant::now();
        let found = rrt_connect(&start, &goal, &mut v, &options);
        assert_eq!(found.path, Err(SearchFailure::TimeLimit));
        let planner = crate::plan::PlannerOptions {
            time_limit_s: 30.0,
            ..Default::default()
        };
        let out = crate::plan::solve_with(&robot, &world, &start, &goal, &planner, Some(&cancel));
        assert!(
            matches!(out, Err(crate::plan::PlanError::Cancelled)),
            "{out:?}"
        );
        assert!(began.elapsed().as_secs_f64() < 1.0, "{:?}", began.elapsed());
        // Not cancelled: the same problem is solved.
        let free = AtomicBool::new(false);
        let out = crate::plan::solve_with(&robot, &world, &start, &goal, &planner, Some(&free));
        assert!(out.unwrap().solved);
    }
}
