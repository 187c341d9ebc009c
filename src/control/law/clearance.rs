//! The clearance criterion V(q): minimum and soft-min over the link-obstacle
//! and link-link pairs, evaluated on scratch memory.

use crate::collision::SolidDistances;
use crate::geometry::query::{closest_self_pair, self_pair, self_pairs_below};
use crate::geometry::{ClosestPair, Counterpart, ObstacleId, Pair, ProximityCache, World};
use crate::math::{Pose, Vec3};
use crate::robot::Robot;

/// Bound [m/s] on how fast a link point and an obstacle approach each other,
/// for the candidate pairs of the smooth criterion: the xArm 7's tool speed
/// limit is 1 m/s, and an obstacle moving at up to 1 m/s. A faster pair is
/// only noticed one step later.
pub(crate) const PAIR_SPEED_BOUND: f64 = 2.0;

/// Distance [m] below which pairs take part in the soft-min around the
/// closest distance `d_min`: pairs beyond 20 / beta weigh < 2e-9, plus the
/// candidate `band`.
pub(super) fn soft_min_reach(d_min: f64, beta: f64, band: f64) -> f64 {
    d_min + 20.0 / beta + band
}

/// Scratch for evaluating the clearance V(q): frames and link segments.
#[derive(Clone, Debug)]
pub struct ClearanceEval {
    /// World poses of frames 0..=n after the last update.
    pub poses_w: Vec<Pose>,
    /// World endpoints of each link capsule's axis after the last update [m].
    pub segments_w: Vec<(Vec3, Vec3)>,
    /// Capsule radii [m].
    pub radii: Vec<f64>,
    /// Self-collision pairs (capsule indices) that enter V.
    pub self_pairs: Vec<(usize, usize)>,
    /// Scratch for the world's pairs.
    world_pairs: Vec<ClosestPair>,
}

impl ClearanceEval {
    /// Scratch sized for `robot`.
    pub fn new(robot: &Robot) -> Self {
        Self {
            poses_w: vec![Pose::identity(); robot.dof() + 1],
            segments_w: vec![(Vec3::zeros(), Vec3::zeros()); robot.capsules.len()],
            radii: robot.capsules.iter().map(|c| c.radius).collect(),
            self_pairs: robot.self_pairs.clone(),
            world_pairs: Vec::with_capacity(64),
        }
    }

    /// Forward kinematics and capsule segments at `q` [rad].
    pub fn update(&mut self, robot: &Robot, q: &[f64]) {
        robot.forward_kinematics_into(q, &mut self.poses_w);
        for (seg, cap) in self.segments_w.iter_mut().zip(&robot.capsules) {
            let pose = &self.poses_w[cap.frame];
            seg.0 = pose.rotation * cap.a_frame + pose.translation.vector;
            seg.1 = pose.rotation * cap.b_frame + pose.translation.vector;
        }
    }

    /// The closest pair at the last update: link-obstacle or link-link
    /// (a link-link pair only when strictly closer).
    pub fn closest(&self, world: &World, hint: Option<(usize, ObstacleId)>) -> Option<Pair> {
        let w = world.closest_pair(&self.segments_w, &self.radii, hint);
        self.with_self(w.map(Pair::from))
    }

    /// The closest pair at the last update on the links' real solids when
    /// `exact` is given (the robot has them), else [`Self::closest`] on the
    /// capsules. The pair is named by capsules (a link's first).
    pub fn closest_real(
        &self,
        robot: &Robot,
        world: &World,
        exact: Option<&mut SolidDistances>,
    ) -> Option<Pair> {
        match exact {
            Some(e) => {
                e.next_state();
                e.closest(robot, world, &self.poses_w, &self.segments_w, f64::INFINITY)
                    .map(|(p, _)| p)
            }
            None => self.closest(world, None),
        }
    }

    /// `best` or the closest self pair, whichever is closer (a self pair
    /// only when strictly closer).
    pub fn with_self(&self, best: Option<Pair>) -> Option<Pair> {
        if self.self_pairs.is_empty() {
            return best;
        }
        let below = best.map_or(f64::INFINITY, |b| b.proximity.distance);
        closest_self_pair(&self.segments_w, &self.radii, &self.self_pairs, below).or(best)
    }

    /// The distance of `pair` recomputed at the last update.
    pub fn pair_distance(&self, world: &World, pair: &Pair) -> f64 {
        let (a, b) = &self.segments_w[pair.capsule];
        let r = self.radii[pair.capsule];
        match pair.other {
            Counterpart::Obstacle(o) => world.proximity(a, b, r, o).distance,
            Counterpart::Link(j) => {
                self_pair(&self.segments_w, &self.radii, pair.capsule, j)
                    .proximity
                    .distance
            }
        }
    }

    /// V(q) [m]: the smallest signed clearance (+inf without obstacles).
    pub fn value(&mut self, robot: &Robot, world: &World, q: &[f64]) -> f64 {
        self.update(robot, q);
        self.closest(world, None)
            .map_or(f64::INFINITY, |c| c.proximity.distance)
    }

    /// Every pair (link-obstacle, then link-link) with distance below
    /// `limit` [m] at the last update (exact; see [`World::pairs_below`]),
    /// written to `out` (cleared first).
    pub fn pairs_below(&mut self, world: &World, limit: f64, out: &mut Vec<Pair>) {
        world.pairs_below(&self.segments_w, &self.radii, limit, &mut self.world_pairs);
        self.with_self_pairs_below(limit, out);
    }

    /// [`ClearanceEval::pairs_below`] through the caller's proximity cache
    /// (see [`World::pairs_below_cached`]).
    pub fn pairs_below_cached(
        &mut self,
        world: &World,
        limit: f64,
        cache: &mut ProximityCache,
        out: &mut Vec<Pair>,
    ) {
        world.pairs_below_cached(
            &self.segments_w,
            &self.radii,
            limit,
            cache,
            &mut self.world_pairs,
        );
        self.with_self_pairs_below(limit, out);
    }

    /// `out` = the link-obstacle pairs just queried, then the self pairs
    /// below `limit`.
    fn with_self_pairs_below(&self, limit: f64, out: &mut Vec<Pair>) {
        out.clear();
        out.extend(self.world_pairs.iter().map(|p| Pair::from(*p)));
        self_pairs_below(&self.segments_w, &self.radii, &self.self_pairs, limit, out);
    }

    /// Soft-min criterion V_s [m] at the last update and the pairs that may
    /// carry weight: those within 20 / beta + `band` [m] of the minimum
    /// (farther ones weigh < 2e-9 and are left out). None without obstacles.
    pub fn soft_min(
        &mut self,
        world: &World,
        beta: f64,
        band: f64,
        pairs: &mut Vec<Pair>,
    ) -> Option<f64> {
        let closest = self.closest(world, None)?;
        let d_min = closest.proximity.distance;
        self.pairs_below(world, soft_min_reach(d_min, beta, band), pairs);
        if pairs.is_empty() {
            pairs.push(closest);
        }
        let sum: f64 = pairs
            .iter()
            .map(|p| (-beta * (p.proximity.distance - d_min)).exp())
            .sum();
        Some(d_min - sum.ln() / beta)
    }

    /// Per capsule, the smallest distance over obstacles and the other
    /// links' capsules (self pairs), and what is on the other side.
    pub fn per_capsule(&self, world: &World) -> Vec<Option<(f64, Counterpart)>> {
        // One pruned (broad-phase) closest-pair query per capsule.
        let mut out: Vec<Option<(f64, Counterpart)>> = (0..self.segments_w.len())
            .map(|c| {
                world
                    .closest_pair(&self.segments_w[c..=c], &self.radii[c..=c], None)
                    .map(|p| (p.proximity.distance, Counterpart::Obstacle(p.obstacle)))
            })
            .collect();
        for &(i, j) in &self.self_pairs {
            let d = self_pair(&self.segments_w, &self.radii, i, j)
                .proximity
                .distance;
            for (c, other) in [(i, j), (j, i)] {
                if out[c].is_none_or(|(best, _)| d < best) {
                    out[c] = Some((d, Counterpart::Link(other)));
                }
            }
        }
        out
    }
}
