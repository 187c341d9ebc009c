//! Broad phase of the closest link-obstacle pair: a bounding volume
//! hierarchy (parry's [`Bvh`]) over the obstacles' world AABBs, searched per
//! link capsule nearest-node-first, so that only pairs that can still be the
//! minimum get an exact query.
//!
//! The result stays exact: a node is skipped only when a lower bound of the
//! distance from the capsule to anything inside the node's AABB is not below
//! the best exact distance found so far, and a leaf gets the exact query
//! ([`super::World::proximity`]) only when the obstacle's own lower bound
//! ([`Placed::lower_bound_capsule`]) does not rule it out.
//!
//! Moving obstacles: after their geometries move, [`BroadPhase::refit`] updates
//! the leaf boxes in place and refits the tree (no allocation).

use parry3d_f64::bounding_volume::Aabb;
use std::sync::atomic::{AtomicU64, Ordering};

use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy, BvhLeafCost, BvhNode, TraversalAction};

use super::convert::from_glam;
use super::exact::Proximity;
use super::shape::mesh::NearList;
use super::shape::Placed;
use super::world::{ClosestPair, ObstacleId};
use crate::math::Vec3;

/// Scenes with at most this many obstacles are scanned linearly by
/// [`super::World::closest_pair`]; larger ones go through the BVH. Measured
/// (callgrind, control step on scale scenes): with the step's cache the BVH
/// is even at 4 obstacles (-5 %) and ahead from 8 (-26 %; -49 % at 20), so
/// the embedded 2-obstacle scenarios keep the scan (and its tie order).
pub const LINEAR_SCAN_MAX: usize = 4;

/// Margin [m] subtracted from the node bounds against rounding.
const LB_MARGIN: f64 = 1e-12;

/// Reach [m] of a cached candidate list beyond the best distance when it
/// was filled: the list stays valid until the capsule has moved this far
/// (minus the change of the best distance).
const CACHE_MARGIN: f64 = 0.005;
/// Longest cached candidate list (reserved once); a capsule with more
/// candidates is not cached.
const CACHE_CAPACITY: usize = 256;

/// Source of tree versions: every build or refit takes a fresh one.
static VERSIONS: AtomicU64 = AtomicU64::new(1);

fn next_version() -> u64 {
    VERSIONS.fetch_add(1, Ordering::Relaxed)
}

/// A BVH over obstacle bounding boxes (leaf i = obstacle i).
#[derive(Clone, Debug, Default)]
pub struct BroadPhase {
    bvh: Bvh,
    /// Leaf boxes (lower, upper corner) [m], for the linear scan's pre-test.
    boxes: Vec<(Vec3, Vec3)>,
    /// Changes with every build and refit (stale caches see it).
    version: u64,
}

/// Per-caller scratch of [`super::World::closest_pair_cached`] (temporal
/// coherence): per link capsule, the obstacles that were within reach when
/// the capsule was last queried in full (above [`LINEAR_SCAN_MAX`]
/// obstacles), or per (capsule, obstacle) pair a lower bound of its
/// distance where the capsule last was (up to [`LINEAR_SCAN_MAX`]).
#[derive(Clone, Debug, Default)]
pub struct ProximityCache {
    version: u64,
    capsules: Vec<CapsuleCache>,
    /// The tree version the pair bounds belong to.
    pair_version: u64,
    /// Pair (capsule c, obstacle o) at c * obstacles + o.
    pairs: Vec<PairBound>,
    /// The near triangles of the same pairs, for a mesh obstacle.
    lists: Vec<NearList>,
    /// Tests: no near lists (the reference answers).
    #[cfg(test)]
    no_lists: bool,
}

/// A lower bound `lower` [m] of one (capsule, obstacle) pair's signed
/// distance when the capsule's axis was a-b (radius `radius`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct PairBound {
    a: Vec3,
    b: Vec3,
    radius: f64,
    lower: f64,
}

impl PairBound {
    /// No bound.
    const NONE: PairBound = PairBound {
        a: Vec3::new(0.0, 0.0, 0.0),
        b: Vec3::new(0.0, 0.0, 0.0),
        radius: f64::NAN,
        lower: f64::NEG_INFINITY,
    };

    /// A lower bound [m] of the pair's distance now that the capsule is
    /// at a-b (radius r): the stored one minus how far the capsule moved
    /// (the signed distance is 1-Lipschitz in the largest endpoint
    /// displacement) and a rounding margin; -inf for another radius.
    #[inline]
    pub(crate) fn now(&self, a: &Vec3, b: &Vec3, r: f64) -> f64 {
        if self.radius != r {
            return f64::NEG_INFINITY;
        }
        let moved = (a - self.a).norm().max((b - self.b).norm());
        let scale = a.amax().max(b.amax()).max(self.lower.abs());
        self.lower - moved - (LB_MARGIN + 1e-15 * scale)
    }
}

impl ProximityCache {
    /// An empty cache (filled by the first query).
    pub fn new() -> Self {
        Self::default()
    }

    /// `count` pair bounds (and near-triangle lists), all unknown if the
    /// tree changed.
    pub(crate) fn prepare_pairs(&mut self, count: usize, version: u64) {
        if self.pairs.len() != count || self.pair_version != version {
            self.pairs.clear();
            self.pairs.resize(count, PairBound::NONE);
            self.lists.iter_mut().for_each(NearList::clear);
            self.lists.resize_with(count, NearList::default);
            self.pair_version = version;
        }
    }

    /// The near-triangle list of pair `slot` (for a mesh obstacle).
    #[inline]
    pub(crate) fn pair_list(&mut self, slot: usize) -> Option<&mut NearList> {
        #[cfg(test)]
        if self.no_lists {
            return None;
        }
        Some(&mut self.lists[slot])
    }

    /// The bound of pair `slot` now that its capsule is at a-b (radius r).
    #[inline]
    pub(crate) fn pair_bound(&self, slot: usize, a: &Vec3, b: &Vec3, r: f64) -> f64 {
        self.pairs[slot].now(a, b, r)
    }

    /// Pair `slot`'s distance is at least `lower` [m] with its capsule at
    /// a-b (radius r).
    #[inline]
    pub(crate) fn set_pair_bound(&mut self, slot: usize, a: &Vec3, b: &Vec3, r: f64, lower: f64) {
        self.pairs[slot] = PairBound {
            a: *a,
            b: *b,
            radius: r,
            lower,
        };
    }

    /// One entry per capsule; every entry invalid if the tree changed.
    fn prepare(&mut self, capsules: usize, version: u64) {
        if self.capsules.len() != capsules {
            self.capsules.resize_with(capsules, || CapsuleCache {
                valid: false,
                a: Vec3::zeros(),
                b: Vec3::zeros(),
                radius: 0.0,
                reach: f64::NEG_INFINITY,
                ids: Vec::with_capacity(CACHE_CAPACITY),
            });
            self.version = 0;
        }
        if self.version != version {
            self.capsules.iter_mut().for_each(|e| e.valid = false);
            self.version = version;
        }
    }
}

/// The candidates of one capsule: every obstacle whose signed distance to
/// the capsule (a, b, radius) was below `reach` [m] when it was filled.
#[derive(Clone, Debug)]
struct CapsuleCache {
    valid: bool,
    a: Vec3,
    b: Vec3,
    radius: f64,
    reach: f64,
    ids: Vec<u32>,
}

impl CapsuleCache {
    /// True when the list provably holds every obstacle closer than `need`
    /// [m] to capsule (a, b, r): need <= reach minus how far the capsule
    /// moved since the list was filled (the signed distance is 1-Lipschitz
    /// in the largest endpoint displacement).
    fn covers(&self, a: &Vec3, b: &Vec3, r: f64, need: f64) -> bool {
        self.valid && self.radius == r && {
            let moved = (a - self.a).norm().max((b - self.b).norm());
            need <= self.reach - moved
        }
    }
}

/// An exact candidate found at a leaf, ranked by its signed distance.
/// A leaf's exact answer and the cost it competes with: its distance, or,
/// when it ties the best pair so far and wins the tie by the canonical order
/// ([`beats`]), the next double below the best cost (parry keeps the first
/// of equal costs). Lowering a cost by ulps is safe for the pruning: every
/// lower bound carries a 1e-12 m margin.
struct Candidate(Proximity, f64);

impl BvhLeafCost for Candidate {
    #[inline]
    fn cost(&self) -> f64 {
        self.1
    }
}

/// True when pair (distance `d`, capsule `c`, obstacle `o`) comes before the
/// pair `best` in the canonical order: smaller distance, or, at an exactly
/// equal distance, smaller capsule index, then smaller obstacle rank
/// (`ranks[o]`, an order of the obstacles by their content, not by their
/// place in the list). So the closest pair of a scene does not depend on the
/// order its obstacles were given in.
#[inline]
pub(crate) fn beats(d: f64, c: usize, o: ObstacleId, best: &ClosestPair, ranks: &[u32]) -> bool {
    let bd = best.proximity.distance;
    d < bd || (d == bd && (c, ranks[o.0]) < (best.capsule, ranks[best.obstacle.0]))
}

/// The corners of a box as nalgebra vectors.
fn box_corners(aabb: &Aabb) -> (Vec3, Vec3) {
    (from_glam(aabb.mins), from_glam(aabb.maxs))
}

/// A link capsule prepared for bounding its distance to boxes.
pub(crate) struct CapsuleBound {
    a: [f64; 3],
    d: [f64; 3],
    /// 1 / |d|^2 (0 for a point).
    inv_len2: f64,
    /// The axis segment's box (lower xyz, upper xyz) [m].
    lo: [f64; 3],
    hi: [f64; 3],
    radius: f64,
}

impl CapsuleBound {
    /// The capsule with axis a-b [m] and `radius` [m].
    pub(crate) fn new(a: &Vec3, b: &Vec3, radius: f64) -> Self {
        let d = b - a;
        let len2 = d.norm_squared();
        Self {
            a: [a.x, a.y, a.z],
            d: [d.x, d.y, d.z],
            inv_len2: if len2 > 0.0 { 1.0 / len2 } else { 0.0 },
            lo: [a.x.min(b.x), a.y.min(b.y), a.z.min(b.z)],
            hi: [a.x.max(b.x), a.y.max(b.y), a.z.max(b.z)],
            radius,
        }
    }

    /// A tighter lower bound [m] of the distance from the capsule to any
    /// point inside the node's box, for the BVHs of triangles and points:
    /// with p the segment's point closest to the box centre c and n the
    /// unit vector from c to p, every segment point y has n.(y - c) >= |p - c|
    /// (p is a projection onto a convex set), and every box point x has
    /// n.(x - c) <= sum_i h_i |n_i| (the box's support), so
    /// |y - x| >= |p - c| - sum_i h_i |n_i|. Also at least the gap between
    /// the boxes. Below 0 it returns minus the radius and the box diagonal
    /// (enough for unsigned and ball distances). Kept for the figures test
    /// that compares parry's BVH with the meshes' own (`shape/bvh.rs`).
    #[cfg(test)]
    pub(crate) fn lower_bound_support(&self, node: &BvhNode) -> f64 {
        let (lo, hi) = (node.mins(), node.maxs());
        let (lo, hi) = ([lo.x, lo.y, lo.z], [hi.x, hi.y, hi.z]);
        let (mut gap2, mut diag2, mut dot) = (0.0, 0.0, 0.0);
        let (mut rel, mut half) = ([0.0; 3], [0.0; 3]);
        for i in 0..3 {
            let gap = (lo[i] - self.hi[i]).max(self.lo[i] - hi[i]).max(0.0);
            gap2 += gap * gap;
            half[i] = 0.5 * (hi[i] - lo[i]);
            diag2 += 4.0 * half[i] * half[i];
            rel[i] = 0.5 * (lo[i] + hi[i]) - self.a[i];
            dot += rel[i] * self.d[i];
        }
        let t = (dot * self.inv_len2).clamp(0.0, 1.0);
        let w = [0, 1, 2].map(|i| t * self.d[i] - rel[i]);
        let dist = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let support = if dist > 0.0 {
            (0..3).map(|i| half[i] * w[i].abs()).sum::<f64>() / dist
        } else {
            f64::INFINITY
        };
        let g = gap2.sqrt().max(dist - support);
        if g > 0.0 {
            g - self.radius - LB_MARGIN
        } else {
            -(self.radius + diag2.sqrt()) - LB_MARGIN
        }
    }

    /// Lower bound [m] of the signed distance from the capsule to any
    /// obstacle inside the node's box.
    ///
    /// g, a lower bound of the distance from the capsule's axis to the box, is
    /// the larger of the gap between the segment's box and the node's box and
    /// the distance from the segment to the box's centre minus its half
    /// diagonal. When g > 0 the axis is outside every obstacle in the box, so
    /// each signed distance is its axis distance minus the radius: >= g - r.
    /// Otherwise the axis may enter an obstacle, whose depth is at most its
    /// width, itself at most the box's diagonal D (translating the segment
    /// across the obstacle separates them): the bound is -(r + D).
    #[inline]
    pub(crate) fn lower_bound(&self, node: &BvhNode) -> f64 {
        let (lo, hi) = (node.mins(), node.maxs());
        let (lo, hi) = ([lo.x, lo.y, lo.z], [hi.x, hi.y, hi.z]);
        let (mut gap2, mut diag2, mut dot) = (0.0, 0.0, 0.0);
        let mut rel = [0.0; 3];
        for i in 0..3 {
            let gap = (lo[i] - self.hi[i]).max(self.lo[i] - hi[i]).max(0.0);
            gap2 += gap * gap;
            diag2 += (hi[i] - lo[i]) * (hi[i] - lo[i]);
            rel[i] = 0.5 * (lo[i] + hi[i]) - self.a[i];
            dot += rel[i] * self.d[i];
        }
        // Distance from the segment to the box centre.
        let t = (dot * self.inv_len2).clamp(0.0, 1.0);
        let c2: f64 = rel
            .iter()
            .zip(&self.d)
            .map(|(r, d)| (r - t * d) * (r - t * d))
            .sum();
        let g = gap2.sqrt().max(c2.sqrt() - 0.5 * diag2.sqrt());
        if g > 0.0 {
            g - self.radius - LB_MARGIN
        } else {
            -(self.radius + diag2.sqrt()) - LB_MARGIN
        }
    }
}

impl BroadPhase {
    /// A BVH over the obstacles' placed geometries.
    pub(crate) fn new(placed: &[Placed]) -> Self {
        let aabbs: Vec<Aabb> = placed.iter().map(Placed::aabb).collect();
        Self {
            bvh: Bvh::from_iter(BvhBuildStrategy::Binned, aabbs.iter().copied().enumerate()),
            boxes: aabbs.iter().map(box_corners).collect(),
            version: next_version(),
        }
    }

    /// Update the leaf boxes to the moved geometries (same obstacles, same order)
    /// and refit the tree bottom-up, keeping its topology. No allocation.
    pub(crate) fn refit(&mut self, placed: &[Placed]) {
        debug_assert_eq!(placed.len(), self.len());
        for (i, p) in placed.iter().enumerate() {
            let aabb = p.aabb();
            self.boxes[i] = box_corners(&aabb);
            self.bvh.insert_or_update_partially(aabb, i as u32, 0.0);
        }
        self.bvh.refit_without_opt();
        self.version = next_version();
    }

    /// A cheap lower bound [m] of the signed distance between the capsule
    /// (axis a_w-b_w, `radius`) and obstacle `index`: the gap between the
    /// segment's box and the obstacle's box minus the radius when positive
    /// (the axis is then outside the obstacle), else minus infinity.
    #[inline]
    pub fn box_lower_bound(&self, index: usize, a_w: &Vec3, b_w: &Vec3, radius: f64) -> f64 {
        let (lo, hi) = &self.boxes[index];
        let mut g2 = 0.0;
        for i in 0..3 {
            let (s_lo, s_hi) = if a_w[i] < b_w[i] {
                (a_w[i], b_w[i])
            } else {
                (b_w[i], a_w[i])
            };
            let gap = (lo[i] - s_hi).max(s_lo - hi[i]).max(0.0);
            g2 += gap * gap;
        }
        let g = g2.sqrt();
        if g > 0.0 {
            g - radius - LB_MARGIN
        } else {
            f64::NEG_INFINITY
        }
    }

    /// The tree version (changes with every build and refit).
    pub(crate) fn version(&self) -> u64 {
        self.version
    }

    /// Number of obstacles (leaves).
    pub fn len(&self) -> usize {
        self.bvh.leaf_count() as usize
    }

    /// True without obstacles.
    pub fn is_empty(&self) -> bool {
        self.bvh.is_empty()
    }

    /// The closest pair over the capsules (`segments_w[i]`, `radii[i]`) and
    /// the obstacles, better than `best` (the warm start, e.g. the previous
    /// closest pair, already evaluated: `skip` names it so it is not queried
    /// twice). `exact` is the exact query of one pair.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn closest_pair(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        placed: &[Placed],
        ranks: &[u32],
        mut best: Option<ClosestPair>,
        skip: Option<(usize, ObstacleId)>,
        exact: impl Fn(&Vec3, &Vec3, f64, ObstacleId) -> Proximity,
    ) -> Option<ClosestPair> {
        for (c, ((a, b), &r)) in segments_w.iter().zip(radii).enumerate() {
            best = self.closest_to_capsule(c, a, b, r, placed, ranks, best, skip, &exact);
        }
        best
    }

    /// [`BroadPhase::closest_pair`] for capsule `c` (axis a-b, radius r).
    #[allow(clippy::too_many_arguments)]
    fn closest_to_capsule(
        &self,
        c: usize,
        a: &Vec3,
        b: &Vec3,
        r: f64,
        placed: &[Placed],
        ranks: &[u32],
        best: Option<ClosestPair>,
        skip: Option<(usize, ObstacleId)>,
        exact: &impl Fn(&Vec3, &Vec3, f64, ObstacleId) -> Proximity,
    ) -> Option<ClosestPair> {
        let bound = CapsuleBound::new(a, b, r);
        let max = best.map_or(f64::INFINITY, |p| p.proximity.distance);
        // The best pair so far, as find_best sees it (it accepts a leaf iff
        // its cost is below the best cost, which we know).
        let current = std::cell::Cell::new(best);
        let found = self.bvh.find_best(
            max,
            |node, _| bound.lower_bound(node),
            |leaf, best_so_far| {
                let id = ObstacleId(leaf as usize);
                if skip == Some((c, id)) {
                    return None;
                }
                if placed[id.0].lower_bound_capsule(a, b, r) > best_so_far {
                    return None;
                }
                let proximity = exact(a, b, r, id);
                let d = proximity.distance;
                let wins = current.get().is_none_or(|cur| beats(d, c, id, &cur, ranks));
                if !wins {
                    return None;
                }
                let cost = if d < best_so_far {
                    d
                } else {
                    best_so_far.next_down()
                };
                current.set(Some(ClosestPair {
                    capsule: c,
                    obstacle: id,
                    proximity,
                }));
                Some(Candidate(proximity, cost))
            },
        );
        match found {
            Some((leaf, Candidate(proximity, _))) => Some(ClosestPair {
                capsule: c,
                obstacle: ObstacleId(leaf as usize),
                proximity,
            }),
            None => best,
        }
    }

    /// Every obstacle that capsule (a, b, r) may be closer to than `limit`
    /// [m]: `f` gets each obstacle whose node bounds and own lower bound do
    /// not rule it out (a superset of the pairs below `limit`; the caller
    /// makes the exact query).
    pub(crate) fn for_each_below(
        &self,
        a: &Vec3,
        b: &Vec3,
        r: f64,
        limit: f64,
        placed: &[Placed],
        mut f: impl FnMut(ObstacleId),
    ) {
        let bound = CapsuleBound::new(a, b, r);
        self.bvh.traverse(|node| {
            if bound.lower_bound(node) >= limit {
                return TraversalAction::Prune;
            }
            if let Some(leaf) = node.leaf_data() {
                if placed[leaf as usize].lower_bound_capsule(a, b, r) < limit {
                    f(ObstacleId(leaf as usize));
                }
            }
            TraversalAction::Continue
        });
    }

    /// Refill `entry` with the obstacles whose lower bound to capsule
    /// (a, b, r) is below `reach` [m]; the entry stays invalid when the reach
    /// is not finite or the list would exceed [`CACHE_CAPACITY`].
    fn fill(
        &self,
        entry: &mut CapsuleCache,
        a: &Vec3,
        b: &Vec3,
        r: f64,
        reach: f64,
        placed: &[Placed],
    ) {
        entry.ids.clear();
        entry.valid = false;
        if !reach.is_finite() {
            return;
        }
        let bound = CapsuleBound::new(a, b, r);
        let mut overflow = false;
        self.bvh.traverse(|node| {
            if bound.lower_bound(node) >= reach {
                return TraversalAction::Prune;
            }
            if let Some(leaf) = node.leaf_data() {
                if entry.ids.len() == CACHE_CAPACITY {
                    overflow = true;
                    return TraversalAction::EarlyExit;
                }
                if placed[leaf as usize].lower_bound_capsule(a, b, r) < reach {
                    entry.ids.push(leaf);
                }
            }
            TraversalAction::Continue
        });
        entry.valid = !overflow;
        entry.a = *a;
        entry.b = *b;
        entry.radius = r;
        entry.reach = reach;
    }

    /// [`BroadPhase::for_each_below`] for every capsule, with temporal
    /// coherence: each capsule keeps the obstacles below `limit` + 5 mm
    /// when its list was last filled, and while `limit` <= that reach minus
    /// how far the capsule has moved since (the signed distance is
    /// 1-Lipschitz in the endpoint displacement) no other obstacle can be
    /// below `limit`, so only the list is scanned. `f` gets (capsule,
    /// obstacle) for every candidate. No allocation after the first call
    /// (a capsule with more than 256 candidates is not cached).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn for_each_below_cached(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        limit: f64,
        placed: &[Placed],
        cache: &mut ProximityCache,
        mut f: impl FnMut(usize, ObstacleId),
    ) {
        cache.prepare(segments_w.len(), self.version);
        for (c, ((a, b), &r)) in segments_w.iter().zip(radii).enumerate() {
            let entry = &mut cache.capsules[c];
            if !entry.covers(a, b, r, limit) {
                self.fill(entry, a, b, r, limit + CACHE_MARGIN, placed);
                if !entry.valid {
                    // Too many to cache (or no finite limit): a direct query.
                    self.for_each_below(a, b, r, limit, placed, |id| f(c, id));
                    continue;
                }
            }
            for &leaf in &entry.ids {
                if placed[leaf as usize].lower_bound_capsule(a, b, r) < limit {
                    f(c, ObstacleId(leaf as usize));
                }
            }
        }
    }

    /// [`BroadPhase::closest_pair`] with temporal coherence, the same
    /// minimum: a capsule whose cached candidates (every obstacle that was
    /// below `reach` when they were collected) are still conclusive only
    /// scans them. They are when the best distance so far is <= reach minus
    /// how far the capsule has moved since (the largest endpoint
    /// displacement bounds every point's: the signed distance is
    /// 1-Lipschitz in it), so no other obstacle can be closer. Otherwise the
    /// capsule gets the full BVH query and its candidates are collected
    /// anew (reach = the best distance + 5 mm). No allocation after the
    /// first call.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn closest_pair_cached(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        placed: &[Placed],
        ranks: &[u32],
        mut best: Option<ClosestPair>,
        skip: Option<(usize, ObstacleId)>,
        cache: &mut ProximityCache,
        exact: impl Fn(&Vec3, &Vec3, f64, ObstacleId) -> Proximity,
    ) -> Option<ClosestPair> {
        cache.prepare(segments_w.len(), self.version);
        for (c, ((a, b), &r)) in segments_w.iter().zip(radii).enumerate() {
            let entry = &mut cache.capsules[c];
            let best_d = best.map_or(f64::INFINITY, |p| p.proximity.distance);
            if entry.covers(a, b, r, best_d) {
                for &leaf in &entry.ids {
                    let id = ObstacleId(leaf as usize);
                    if skip == Some((c, id)) {
                        continue;
                    }
                    let best_d = best.map_or(f64::INFINITY, |p| p.proximity.distance);
                    if placed[id.0].lower_bound_capsule(a, b, r) > best_d {
                        continue;
                    }
                    let proximity = exact(a, b, r, id);
                    if best.is_none_or(|cur| beats(proximity.distance, c, id, &cur, ranks)) {
                        best = Some(ClosestPair {
                            capsule: c,
                            obstacle: id,
                            proximity,
                        });
                    }
                }
                continue;
            }
            best = self.closest_to_capsule(c, a, b, r, placed, ranks, best, skip, &exact);
            let reach = best.map_or(f64::INFINITY, |p| p.proximity.distance) + CACHE_MARGIN;
            self.fill(entry, a, b, r, reach, placed);
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::super::exact::{lower_bound_capsule_core, Core};
    use super::*;
    use crate::geometry::World;
    use crate::math::Lcg;
    use crate::scenes::scale_scene;

    fn random_segments(rng: &mut Lcg, n: usize) -> Vec<(Vec3, Vec3)> {
        crate::test_support::random_segments(rng, n, [-0.2, -0.7, 0.0], [1.0, 0.7, 1.0], 0.3)
    }

    /// Four link-like segments, moving and turning slowly with `t`.
    fn arm_like_chain(t: f64) -> Vec<(Vec3, Vec3)> {
        let base = Vec3::new(0.3 + 0.2 * t.sin(), 0.3 * (0.7 * t).cos(), 0.45);
        (0..4)
            .map(|i| {
                let phi = 0.8 * i as f64 + t;
                let a = base + Vec3::new(0.0, 0.0, 0.1 * i as f64);
                (a, a + Vec3::new(0.25 * phi.cos(), 0.25 * phi.sin(), 0.05))
            })
            .collect()
    }

    /// The world of these shapes (obstacles o0, o1, ...).
    fn world_of(shapes: impl IntoIterator<Item = crate::geometry::ObstacleShape>) -> World {
        let obstacles: Vec<crate::geometry::Obstacle> = shapes
            .into_iter()
            .enumerate()
            .map(|(i, shape)| crate::geometry::Obstacle {
                name: format!("o{i}"),
                shape,
            })
            .collect();
        World::new(&obstacles).unwrap()
    }

    fn brute_force(world: &World, segs: &[(Vec3, Vec3)], radii: &[f64]) -> f64 {
        let mut brute = f64::INFINITY;
        for (c, (a, b)) in segs.iter().enumerate() {
            for o in 0..world.len() {
                brute = brute.min(world.proximity(a, b, radii[c], ObstacleId(o)).distance);
            }
        }
        brute
    }

    #[test]
    fn bvh_closest_pair_equals_brute_force_on_2000_obstacles() {
        let world = World::new(&scale_scene(1, 2000)).unwrap();
        let mut rng = Lcg::new(9);
        let radii = vec![0.063; 5];
        for k in 0..40 {
            let segs = random_segments(&mut rng, 5);
            let brute = brute_force(&world, &segs, &radii);
            let hint = (k % 2 == 0).then(|| {
                (
                    rng.next_u64() as usize % 5,
                    ObstacleId(rng.next_u64() as usize % 2000),
                )
            });
            let got = world.closest_pair(&segs, &radii, hint).unwrap();
            assert_eq!(got.proximity.distance, brute, "case {k}");
            let (a, b) = segs[got.capsule];
            assert_eq!(
                world.proximity(&a, &b, radii[got.capsule], got.obstacle),
                got.proximity
            );
        }
    }

    /// `World::pairs_below` through the BVH finds exactly the pairs a brute
    /// force scan finds, with the same proximities.
    #[test]
    fn bvh_pairs_below_equal_brute_force_on_2000_obstacles() {
        let world = World::new(&scale_scene(2, 2000)).unwrap();
        let mut rng = Lcg::new(21);
        let radii = vec![0.063; 5];
        let mut out = Vec::new();
        let mut found = 0;
        for k in 0..30 {
            let segs = random_segments(&mut rng, 5);
            let limit = brute_force(&world, &segs, &radii) + rng.uniform(0.0, 0.1);
            world.pairs_below(&segs, &radii, limit, &mut out);
            let mut want = Vec::new();
            for (c, (a, b)) in segs.iter().enumerate() {
                for o in 0..world.len() {
                    let p = world.proximity(a, b, radii[c], ObstacleId(o));
                    if p.distance < limit {
                        want.push((c, o, p));
                    }
                }
            }
            let mut got: Vec<_> = out
                .iter()
                .map(|p| (p.capsule, p.obstacle.0, p.proximity))
                .collect();
            got.sort_by_key(|(c, o, _)| (*c, *o));
            assert_eq!(got, want, "case {k}");
            assert!(!want.is_empty());
            found += want.len();
        }
        assert!(found > 30, "{found}");
    }

    #[test]
    fn cached_closest_pair_equals_brute_force_along_a_motion() {
        // A slowly moving, turning arm-like chain through 2000 obstacles: the
        // cached query must return the brute-force minimum at every step.
        let world = World::new(&scale_scene(3, 2000)).unwrap();
        let mut cache = ProximityCache::new();
        let radii = vec![0.063; 4];
        let mut hint = None;
        for k in 0..400 {
            let segs = arm_like_chain(k as f64 * 0.004);
            let brute = brute_force(&world, &segs, &radii);
            let got = world
                .closest_pair_cached(&segs, &radii, hint, &mut cache)
                .unwrap();
            assert_eq!(got.proximity.distance, brute, "step {k}");
            let (a, b) = segs[got.capsule];
            assert_eq!(
                world.proximity(&a, &b, radii[got.capsule], got.obstacle),
                got.proximity
            );
            hint = Some((got.capsule, got.obstacle));
        }
    }

    /// Up to LINEAR_SCAN_MAX obstacles (a closed mesh, a cloud, a
    /// cylinder, a sphere), the cached closest pair along a motion (pair
    /// bounds) equals the uncached one and brute force at every step, and
    /// the bounds skip mesh and cloud searches.
    #[test]
    fn pair_bounds_keep_the_small_scene_closest_pair_exact() {
        use crate::geometry::shape::{take_search_stats, PointCloud};
        use crate::geometry::ObstacleShape;
        use std::sync::Arc;
        let mesh = Arc::new(super::super::shape::mesh::tests::box_mesh(&Vec3::new(
            0.1, 0.05, 0.2,
        )));
        let mut rng = Lcg::new(5);
        let points: Vec<Vec3> = (0..3000)
            .map(|_| {
                Vec3::new(
                    rng.uniform(0.5, 0.7),
                    rng.uniform(-0.1, 0.1),
                    rng.uniform(0.3, 0.6),
                )
            })
            .collect();
        let shapes = [
            ObstacleShape::Mesh {
                mesh,
                rotation: crate::math::rot_from_rpy(0.2, 0.0, 0.4),
                translation: Vec3::new(0.3, -0.3, 0.5),
            },
            ObstacleShape::PointCloud {
                cloud: Arc::new(PointCloud::new(points, 0.01, None).unwrap()),
            },
            ObstacleShape::Cylinder {
                center: Vec3::new(0.1, 0.4, 0.4),
                axis: Vec3::z(),
                radius: 0.05,
                height: 0.8,
            },
            ObstacleShape::Sphere {
                center: Vec3::new(0.6, 0.4, 0.7),
                radius: 0.08,
            },
        ];
        let world = world_of(shapes);
        assert!(world.len() <= LINEAR_SCAN_MAX);
        let radii = vec![0.03; 4];
        let mut cache = ProximityCache::new();
        let (mut hint, mut plain_hint) = (None, None);
        let (mut cached_searches, mut plain_searches) = (0, 0);
        for k in 0..600 {
            let segs = arm_like_chain(k as f64 * 0.003);
            take_search_stats();
            let got = world
                .closest_pair_cached(&segs, &radii, hint, &mut cache)
                .unwrap();
            cached_searches += take_search_stats().queries;
            let plain = world.closest_pair(&segs, &radii, plain_hint).unwrap();
            plain_searches += take_search_stats().queries;
            assert_eq!(
                got.proximity.distance,
                brute_force(&world, &segs, &radii),
                "step {k}"
            );
            assert_eq!(got.proximity.distance, plain.proximity.distance, "step {k}");
            assert_eq!((got.capsule, got.obstacle), (plain.capsule, plain.obstacle));
            hint = Some((got.capsule, got.obstacle));
            plain_hint = Some((plain.capsule, plain.obstacle));
        }
        println!("small scene: {cached_searches} mesh/cloud searches with pair bounds, {plain_searches} without");
        assert!(cached_searches < plain_searches);
    }

    /// A closed mesh (and a sphere) along a motion of small steps with
    /// jumps far beyond the near lists' reach: the cached closest pair with
    /// near-triangle lists is the one without them, bit for bit (pair,
    /// distance, witnesses, normal; each world has its own copy of the mesh
    /// so their warm starts stay apart), and most mesh queries are
    /// answered from the lists.
    #[test]
    fn near_lists_keep_the_cached_closest_pair_bit_for_bit() {
        use crate::geometry::shape::{mesh::near_list_tests::cylinder_mesh, take_search_stats};
        use crate::geometry::ObstacleShape;
        use std::sync::Arc;
        let world = || {
            let shapes = [
                ObstacleShape::Mesh {
                    mesh: Arc::new(cylinder_mesh(120, 20)),
                    rotation: crate::math::rot_from_rpy(0.3, -0.2, 0.1),
                    translation: Vec3::new(0.45, 0.05, 0.3),
                },
                ObstacleShape::Sphere {
                    center: Vec3::new(0.1, -0.35, 0.7),
                    radius: 0.06,
                },
            ];
            world_of(shapes)
        };
        let (listed, plain) = (world(), world());
        let radii = vec![0.03; 4];
        let (mut cache, mut reference) = (ProximityCache::new(), ProximityCache::new());
        reference.no_lists = true;
        let (mut hint, mut plain_hint) = (None, None);
        let mut rng = Lcg::new(23);
        let (mut t, mut jumps, mut on_mesh) = (0.0, 0, 0);
        let (mut queries, mut from_lists) = (0, 0);
        for k in 0..4000 {
            if rng.uniform(0.0, 1.0) < 0.02 {
                t += rng.uniform(0.05, 1.0);
                jumps += 1;
            } else {
                t += rng.uniform(0.0, 0.002);
            }
            let segs = arm_like_chain(t);
            take_search_stats();
            let got = listed
                .closest_pair_cached(&segs, &radii, hint, &mut cache)
                .unwrap();
            let s = take_search_stats();
            (queries, from_lists) = (queries + s.queries, from_lists + s.listed);
            let want = plain
                .closest_pair_cached(&segs, &radii, plain_hint, &mut reference)
                .unwrap();
            assert_eq!(got, want, "step {k}");
            on_mesh += usize::from(got.obstacle == ObstacleId(0));
            hint = Some((got.capsule, got.obstacle));
            plain_hint = Some((want.capsule, want.obstacle));
        }
        println!("near lists: {jumps} jumps, closest on the mesh {on_mesh} of 4000 steps; {from_lists} of {queries} mesh queries from the lists");
        assert!(jumps > 40 && on_mesh > 1000);
        assert!(from_lists as f64 > 0.5 * queries as f64 && from_lists < queries);
    }

    /// The cached pairs-below query along a motion, with a limit that
    /// changes from step to step (as the soft-min's does) and a fixed one
    /// (as the dampers'), equals the brute-force scan at every step; the
    /// cache must actually be used (some steps scan only their lists).
    #[test]
    fn cached_pairs_below_equal_brute_force_along_a_motion() {
        let world = World::new(&scale_scene(3, 2000)).unwrap();
        let radii = vec![0.063; 4];
        let (mut moving_cache, mut fixed_cache) = (ProximityCache::new(), ProximityCache::new());
        let mut out = Vec::new();
        let mut reused = 0;
        for k in 0..300 {
            let segs = arm_like_chain(k as f64 * 0.002);
            let moving_limit = brute_force(&world, &segs, &radii) + 0.004;
            for (limit, cache) in [(moving_limit, &mut moving_cache), (0.1, &mut fixed_cache)] {
                // A refill stores the capsule's current endpoint, which moves.
                let before: Vec<Vec3> = cache.capsules.iter().map(|e| e.a).collect();
                world.pairs_below_cached(&segs, &radii, limit, cache, &mut out);
                let after: Vec<Vec3> = cache.capsules.iter().map(|e| e.a).collect();
                reused += before.iter().zip(&after).filter(|(a, b)| a == b).count();
                let mut want = Vec::new();
                world.pairs_below(&segs, &radii, limit, &mut want);
                let key = |p: &ClosestPair| (p.capsule, p.obstacle.0);
                let mut got = out.clone();
                got.sort_by_key(key);
                want.sort_by_key(key);
                assert_eq!(got, want, "step {k}, limit {limit}");
            }
        }
        assert!(reused > 1000, "cache reused {reused} times");
    }

    #[test]
    fn refit_after_moving_cores_equals_rebuild_and_brute_force() {
        let mut rng = Lcg::new(4);
        let mut cores: Vec<(Core, f64)> = (0..300)
            .map(|i| {
                let c = Vec3::new(
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(0.0, 1.0),
                );
                match i % 4 {
                    0 => (Core::Point(c), 0.03),
                    1 => (
                        Core::Segment {
                            a: c,
                            b: c + Vec3::new(0.05, -0.02, 0.04),
                        },
                        0.01,
                    ),
                    2 => (
                        Core::Cylinder {
                            center: c,
                            axis: Vec3::new(0.3, -0.5, 0.8).normalize(),
                            radius: 0.02,
                            half_height: 0.05,
                        },
                        0.0,
                    ),
                    _ => (
                        Core::Cuboid {
                            center: c,
                            rotation: *crate::math::rot_from_rpy(0.3, 0.2, -1.0).matrix(),
                            half_extents: Vec3::new(0.02, 0.03, 0.04),
                        },
                        0.0,
                    ),
                }
            })
            .collect();
        let placed_of = |cores: &[(Core, f64)]| -> Vec<Placed> {
            cores.iter().map(|(c, r)| Placed::Core(*c, *r)).collect()
        };
        let mut bp = BroadPhase::new(&placed_of(&cores));
        assert_eq!(bp.len(), 300);
        let radii = vec![0.05; 4];
        let exact_of = |cores: &[(Core, f64)]| {
            let cores = cores.to_vec();
            move |a: &Vec3, b: &Vec3, r: f64, id: ObstacleId| {
                let (core, cr) = &cores[id.0];
                super::super::exact::distance_capsule_core(a, b, r, core, *cr).unwrap_or(
                    Proximity {
                        distance: lower_bound_capsule_core(a, b, r, core, *cr),
                        point_on_link: *a,
                        point_on_obstacle: *a,
                        normal: Vec3::z(),
                        link_param: 0.0,
                    },
                )
            }
        };
        for step in 0..5 {
            // Move every core by a random translation.
            for (core, _) in &mut cores {
                let dv = Vec3::new(
                    rng.uniform(-0.2, 0.2),
                    rng.uniform(-0.2, 0.2),
                    rng.uniform(-0.2, 0.2),
                );
                match core {
                    Core::Point(c) => *c += dv,
                    Core::Segment { a, b } => {
                        *a += dv;
                        *b += dv;
                    }
                    Core::Cylinder { center, .. } | Core::Cuboid { center, .. } => *center += dv,
                }
            }
            let placed = placed_of(&cores);
            bp.refit(&placed);
            let rebuilt = BroadPhase::new(&placed);
            let exact = exact_of(&cores);
            let ranks: Vec<u32> = (0..cores.len() as u32).collect();
            for _ in 0..20 {
                let segs = random_segments(&mut rng, 4);
                let mut brute = f64::INFINITY;
                for (c, (a, b)) in segs.iter().enumerate() {
                    for o in 0..cores.len() {
                        brute = brute.min(exact(a, b, radii[c], ObstacleId(o)).distance);
                    }
                }
                for tree in [&bp, &rebuilt] {
                    let got = tree
                        .closest_pair(&segs, &radii, &placed, &ranks, None, None, &exact)
                        .unwrap();
                    assert_eq!(got.proximity.distance, brute, "step {step}");
                }
            }
        }
    }

    #[test]
    fn leaf_boxes_contain_their_obstacles() {
        // Every sampled point inside an obstacle of a scale scene lies in its leaf box.
        let world = World::new(&scale_scene(2, 60)).unwrap();
        let mut rng = Lcg::new(1);
        let mut inside = 0;
        for placed in world.obstacles().iter().map(|o| o.shape.placed()) {
            let aabb = placed.aabb();
            let Placed::Core(core, r) = &placed else {
                panic!("a scale scene holds primitives only");
            };
            let (lo, hi) = (from_glam(aabb.mins), from_glam(aabb.maxs));
            let (mid, half) = ((lo + hi) / 2.0, (hi - lo) / 2.0);
            for _ in 0..2000 {
                let p = mid + half.map(|h| h * rng.uniform(-1.3, 1.3));
                let d = super::super::exact::distance_capsule_core(&p, &p, 0.0, core, *r)
                    .map_or(-1.0, |x| x.distance);
                if d <= 0.0 {
                    inside += 1;
                    assert!(p
                        .iter()
                        .zip(lo.iter().zip(hi.iter()))
                        .all(|(x, (l, h))| x >= l && x <= h));
                }
            }
        }
        assert!(inside > 1000, "{inside}");
    }
}
