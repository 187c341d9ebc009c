//! Pairs of the clearance V: link-obstacle pairs (the queries on
//! [`super::World`]: one pair, the closest pair, the pairs below a limit,
//! exact with provable pruning) and link-link (self-collision) pairs, with
//! one type for both.

use super::broad_phase::{beats, ProximityCache, LINEAR_SCAN_MAX};
use super::exact::{closest_points_segment_segment, distance_capsule_core, Proximity, CONTACT_TOL};
use super::shape::fallback::proximity_parry;
use super::shape::mesh::NearList;
use super::shape::Placed;
use super::world::{ClosestPair, ObstacleId, World};
use crate::math::Vec3;

/// How far above the best distance so far [m] a linear closest-pair scan
/// with a [`ProximityCache`] searches a pair it has to query: the answer
/// (or "above best + reach") bounds the pair while its capsule moves less
/// than the difference, so the pair is skipped for that long.
pub const PAIR_BOUND_REACH_M: f64 = 0.002;

/// What is on the other side of a pair from its link capsule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Counterpart {
    /// An obstacle of the world.
    Obstacle(ObstacleId),
    /// Another link capsule of the robot (index into `Robot::capsules`).
    Link(usize),
}

/// A pair of V: link capsule `capsule` and its counterpart.
///
/// For a link-link pair, `proximity.point_on_obstacle` is the witness on
/// the other capsule and `normal` points from it towards `capsule`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pair {
    /// Index of the link capsule (into `Robot::capsules`).
    pub capsule: usize,
    /// The other side.
    pub other: Counterpart,
    /// Distance, witnesses and normal.
    pub proximity: Proximity,
}

impl From<ClosestPair> for Pair {
    fn from(p: ClosestPair) -> Self {
        Self {
            capsule: p.capsule,
            other: Counterpart::Obstacle(p.obstacle),
            proximity: p.proximity,
        }
    }
}

impl Pair {
    /// The obstacle, for a link-obstacle pair.
    pub fn obstacle(&self) -> Option<ObstacleId> {
        match self.other {
            Counterpart::Obstacle(o) => Some(o),
            Counterpart::Link(_) => None,
        }
    }
}

/// Signed distance between capsule 1 (axis a1-b1, radius r1) and capsule 2
/// [m], closed form (Ericson, RTCD 5.1.9): witnesses on both surfaces,
/// normal from capsule 2 to capsule 1. When the axes cross, the normal is
/// perpendicular to both axes (any, if they are parallel).
pub fn proximity_capsule_capsule(
    a1: &Vec3,
    b1: &Vec3,
    r1: f64,
    a2: &Vec3,
    b2: &Vec3,
    r2: f64,
) -> Proximity {
    let (s, _, c1, c2) = closest_points_segment_segment(a1, b1, a2, b2);
    let d = c1 - c2;
    let len = d.norm();
    let normal = if len > 1e-15 {
        d / len
    } else {
        let cross = (b1 - a1).cross(&(b2 - a2));
        if cross.norm() > 1e-15 {
            cross.normalize()
        } else {
            let axis = b1 - a1;
            let pick = if axis.x.abs() < 0.9 {
                Vec3::x()
            } else {
                Vec3::y()
            };
            let n = axis.cross(&pick);
            if n.norm() > 1e-15 {
                n.normalize()
            } else {
                Vec3::z()
            }
        }
    };
    Proximity {
        distance: len - r1 - r2,
        point_on_link: c1 - normal * r1,
        point_on_obstacle: c2 + normal * r2,
        normal,
        link_param: s,
    }
}

/// A lower bound [m] of the distance of self pair (i, j): the distance
/// between the spheres around the two capsules.
#[inline]
fn lower_bound_self_pair(segments_w: &[(Vec3, Vec3)], radii: &[f64], i: usize, j: usize) -> f64 {
    let ((a1, b1), (a2, b2)) = (&segments_w[i], &segments_w[j]);
    let (c1, c2) = ((a1 + b1) * 0.5, (a2 + b2) * 0.5);
    (c1 - c2).norm() - 0.5 * ((b1 - a1).norm() + (b2 - a2).norm()) - radii[i] - radii[j]
}

/// The closest of the self pairs `pairs` (capsule index pairs) at the
/// segments `segments_w` and radii `radii` whose distance is below `below`
/// [m], if any. Exact: a pair is skipped only when a lower bound of its
/// distance is not below the best so far.
pub fn closest_self_pair(
    segments_w: &[(Vec3, Vec3)],
    radii: &[f64],
    pairs: &[(usize, usize)],
    below: f64,
) -> Option<Pair> {
    let mut best: Option<Pair> = None;
    let mut limit = below;
    for &(i, j) in pairs {
        if lower_bound_self_pair(segments_w, radii, i, j) >= limit {
            continue;
        }
        let p = self_pair(segments_w, radii, i, j);
        if p.proximity.distance < limit {
            limit = p.proximity.distance;
            best = Some(p);
        }
    }
    best
}

/// The self pair (i, j) at the segments and radii.
pub fn self_pair(segments_w: &[(Vec3, Vec3)], radii: &[f64], i: usize, j: usize) -> Pair {
    let ((a1, b1), (a2, b2)) = (&segments_w[i], &segments_w[j]);
    Pair {
        capsule: i,
        other: Counterpart::Link(j),
        proximity: proximity_capsule_capsule(a1, b1, radii[i], a2, b2, radii[j]),
    }
}

/// Append every self pair closer than `limit` [m] to `out`.
pub fn self_pairs_below(
    segments_w: &[(Vec3, Vec3)],
    radii: &[f64],
    pairs: &[(usize, usize)],
    limit: f64,
    out: &mut Vec<Pair>,
) {
    for &(i, j) in pairs {
        if lower_bound_self_pair(segments_w, radii, i, j) >= limit {
            continue;
        }
        let p = self_pair(segments_w, radii, i, j);
        if p.proximity.distance < limit {
            out.push(p);
        }
    }
}

impl World {
    /// Signed distance, witnesses and normal between a link capsule (axis
    /// a_w-b_w [m], radius [m]) and one obstacle.
    ///
    /// Exact (closed form or a converged 1-D convex minimisation) unless the
    /// capsule's axis segment touches the obstacle's core; only then the
    /// penetration depth comes from parry's GJK/EPA.
    pub fn proximity(&self, a_w: &Vec3, b_w: &Vec3, radius: f64, id: ObstacleId) -> Proximity {
        self.placed[id.0]
            .distance_capsule(a_w, b_w, radius)
            .unwrap_or_else(|| {
                let collider = &self.colliders[self.handles[id.0]];
                proximity_parry(a_w, b_w, radius, collider.position(), collider.shape())
            })
    }

    /// [`World::proximity`]'s distance [m] for a caller that only needs it
    /// above `floor` [m]: exact where it is above `floor`; where it is not,
    /// some value at or below `floor`. A link axis touching a primitive's
    /// core is then answered without the penetration depth (parry's EPA:
    /// thousands of instructions for a state that is refused anyway).
    pub fn distance_above(
        &self,
        a_w: &Vec3,
        b_w: &Vec3,
        radius: f64,
        id: ObstacleId,
        floor: f64,
    ) -> f64 {
        if let Placed::Core(core, core_radius) = &self.placed[id.0] {
            if let Some(p) = distance_capsule_core(a_w, b_w, radius, core, *core_radius) {
                return p.distance;
            }
            // The axis is within CONTACT_TOL of the core: the distance is
            // at most this.
            let upper = CONTACT_TOL - radius - core_radius;
            if upper <= floor {
                return upper;
            }
        }
        self.proximity(a_w, b_w, radius, id).distance
    }

    /// [`World::proximity`] for a caller with no use for a distance above
    /// `limit` [m]: None only when the distance is certainly above it (a
    /// mesh or cloud then stops its search early).
    pub fn proximity_within(
        &self,
        a_w: &Vec3,
        b_w: &Vec3,
        radius: f64,
        id: ObstacleId,
        limit: f64,
    ) -> Option<Proximity> {
        self.proximity_within_listed(a_w, b_w, radius, id, limit, None)
    }

    /// [`World::proximity_within`] with the caller's list of the pair's
    /// near triangles (a mesh obstacle; the same answer).
    fn proximity_within_listed(
        &self,
        a_w: &Vec3,
        b_w: &Vec3,
        radius: f64,
        id: ObstacleId,
        limit: f64,
        list: Option<&mut NearList>,
    ) -> Option<Proximity> {
        match self.placed[id.0].distance_capsule_within(a_w, b_w, radius, limit, list) {
            Some(within) => within,
            None => Some(self.proximity(a_w, b_w, radius, id)),
        }
    }

    /// A cheap lower bound [m] of [`World::proximity`]'s distance.
    pub fn lower_bound(&self, a_w: &Vec3, b_w: &Vec3, radius: f64, id: ObstacleId) -> f64 {
        self.placed[id.0].lower_bound_capsule(a_w, b_w, radius)
    }

    /// The hinted pair evaluated (the warm start of a closest-pair query),
    /// or None without a hint or for one out of range.
    fn hint_pair(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        hint: Option<(usize, ObstacleId)>,
    ) -> Option<ClosestPair> {
        let (c, o) = hint.filter(|(c, o)| *c < segments_w.len() && o.0 < self.len())?;
        let (a, b) = &segments_w[c];
        Some(ClosestPair {
            capsule: c,
            obstacle: o,
            proximity: self.proximity(a, b, radii[c], o),
        })
    }

    /// [`World::closest_pair`] with the caller's [`ProximityCache`] (temporal
    /// coherence between calls for slowly moving capsules): the same minimum.
    /// Above [`LINEAR_SCAN_MAX`] obstacles each capsule rescans only its
    /// cached candidates while they are provably conclusive; up to it, a
    /// pair is skipped while a lower bound of its distance from an earlier
    /// call, less how far its capsule has moved since, is above the best
    /// distance so far (a pair queried again is searched up to
    /// [`PAIR_BOUND_REACH_M`] above the best, so the bound it leaves lasts).
    pub fn closest_pair_cached(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        hint: Option<(usize, ObstacleId)>,
        cache: &mut ProximityCache,
    ) -> Option<ClosestPair> {
        if self.len() <= LINEAR_SCAN_MAX {
            return self.closest_pair_bounded(segments_w, radii, hint, cache);
        }
        let hint = hint.filter(|(c, o)| *c < segments_w.len() && o.0 < self.len());
        let best = self.hint_pair(segments_w, radii, hint);
        let exact = |a: &Vec3, b: &Vec3, r, id| self.proximity(a, b, r, id);
        self.broad.closest_pair_cached(
            segments_w,
            radii,
            &self.placed,
            &self.ranks,
            best,
            hint,
            cache,
            exact,
        )
    }

    /// The linear scan of [`World::closest_pair`] with the pair bounds of
    /// `cache` (see [`World::closest_pair_cached`]).
    fn closest_pair_bounded(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        hint: Option<(usize, ObstacleId)>,
        cache: &mut ProximityCache,
    ) -> Option<ClosestPair> {
        let n = self.len();
        cache.prepare_pairs(segments_w.len() * n, self.broad.version());
        let hint = hint.filter(|(c, o)| *c < segments_w.len() && o.0 < n);
        // The hinted pair first, with its list of near triangles.
        let mut best = hint.map(|(c, o)| {
            let (a, b) = &segments_w[c];
            let slot = c * n + o.0;
            let proximity = self
                .proximity_within_listed(a, b, radii[c], o, f64::INFINITY, cache.pair_list(slot))
                .unwrap_or_else(|| self.proximity(a, b, radii[c], o));
            cache.set_pair_bound(slot, a, b, radii[c], proximity.distance);
            ClosestPair {
                capsule: c,
                obstacle: o,
                proximity,
            }
        });
        for (c, (a, b)) in segments_w.iter().enumerate() {
            let r = radii[c];
            for (o, placed) in self.placed.iter().enumerate() {
                let id = ObstacleId(o);
                let slot = c * n + o;
                if let Some(best) = &best {
                    let d = best.proximity.distance;
                    if hint == Some((c, id))
                        || cache.pair_bound(slot, a, b, r) > d
                        || self.broad.box_lower_bound(o, a, b, r) > d
                        || placed.lower_bound_capsule(a, b, r) > d
                    {
                        continue;
                    }
                }
                // Only a pair at or below the best can beat it; up to the
                // reach above it, the answer is a lasting bound.
                let limit =
                    best.map_or(f64::INFINITY, |b| b.proximity.distance) + PAIR_BOUND_REACH_M;
                let list = cache.pair_list(slot);
                let Some(proximity) = self.proximity_within_listed(a, b, r, id, limit, list) else {
                    // Certainly above the limit (finite: none is above +inf).
                    let lower = if limit.is_finite() {
                        limit
                    } else {
                        f64::NEG_INFINITY
                    };
                    cache.set_pair_bound(slot, a, b, r, lower);
                    continue;
                };
                cache.set_pair_bound(slot, a, b, r, proximity.distance);
                if best.is_none_or(|b| beats(proximity.distance, c, id, &b, &self.ranks)) {
                    best = Some(ClosestPair {
                        capsule: c,
                        obstacle: id,
                        proximity,
                    });
                }
            }
        }
        best
    }

    /// Every pair (capsule i: segment `segments_w[i]`, radius `radii[i]`;
    /// obstacle) with signed distance below `limit` [m], appended to `out`
    /// (cleared first), by capsule. Exact; candidates are pruned by lower
    /// bounds, through the broad phase above [`LINEAR_SCAN_MAX`] obstacles.
    pub fn pairs_below(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        limit: f64,
        out: &mut Vec<ClosestPair>,
    ) {
        out.clear();
        for (c, ((a, b), &r)) in segments_w.iter().zip(radii).enumerate() {
            let mut check = |id: ObstacleId| {
                let Some(proximity) = self.proximity_within(a, b, r, id, limit) else {
                    return;
                };
                if proximity.distance < limit {
                    out.push(ClosestPair {
                        capsule: c,
                        obstacle: id,
                        proximity,
                    });
                }
            };
            if self.len() > LINEAR_SCAN_MAX {
                self.broad
                    .for_each_below(a, b, r, limit, &self.placed, &mut check);
            } else {
                for o in 0..self.len() {
                    let id = ObstacleId(o);
                    if self.lower_bound(a, b, r, id) < limit {
                        check(id);
                    }
                }
            }
        }
        self.sort_canonically(out);
    }

    /// Pairs in the canonical order (capsule, then obstacle rank), so that
    /// sums over them (the soft-min) do not depend on the obstacles' list
    /// order. In place, no allocation.
    fn sort_canonically(&self, pairs: &mut [ClosestPair]) {
        pairs.sort_unstable_by_key(|p| (p.capsule, self.ranks[p.obstacle.0]));
    }

    /// [`World::pairs_below`] with the caller's [`ProximityCache`] (one per
    /// kind of query: its lists are relative to `limit`), the same pairs in
    /// the same order for a scene under [`LINEAR_SCAN_MAX`]; above it,
    /// every capsule rescans only its cached candidates while they are
    /// provably complete.
    pub fn pairs_below_cached(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        limit: f64,
        cache: &mut ProximityCache,
        out: &mut Vec<ClosestPair>,
    ) {
        if self.len() <= LINEAR_SCAN_MAX {
            return self.pairs_below(segments_w, radii, limit, out);
        }
        out.clear();
        self.broad
            .for_each_below_cached(segments_w, radii, limit, &self.placed, cache, |c, id| {
                let (a, b) = &segments_w[c];
                let Some(proximity) = self.proximity_within(a, b, radii[c], id, limit) else {
                    return;
                };
                if proximity.distance < limit {
                    out.push(ClosestPair {
                        capsule: c,
                        obstacle: id,
                        proximity,
                    });
                }
            });
        self.sort_canonically(out);
    }

    /// The closest pair over all capsules (segments `segments_w[i]`, radii
    /// `radii[i]`) and obstacles, or `None` without obstacles or capsules.
    ///
    /// Exact: a pair is skipped only when a lower bound of its distance is
    /// not below the best exact distance found so far. `hint` (the previous
    /// closest pair) is evaluated first so the bound prunes early.
    pub fn closest_pair(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        hint: Option<(usize, ObstacleId)>,
    ) -> Option<ClosestPair> {
        let best = self.hint_pair(segments_w, radii, hint);
        self.closest_pair_from(segments_w, radii, best, hint)
    }

    /// The closest pair of these segments when it beats `best` (a pair of
    /// any earlier query, e.g. another configuration), else `best`: the
    /// bound of `best` prunes from the start, so a configuration farther
    /// from everything than `best` costs lower bounds only. The minimum
    /// over many configurations is this folded over them.
    pub fn closest_pair_beating(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        best: Option<ClosestPair>,
    ) -> Option<ClosestPair> {
        self.closest_pair_from(segments_w, radii, best, None)
    }

    /// [`World::closest_pair`] from `best` (whose pair `skip`, when given,
    /// was evaluated on these segments).
    fn closest_pair_from(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        mut best: Option<ClosestPair>,
        hint: Option<(usize, ObstacleId)>,
    ) -> Option<ClosestPair> {
        if self.len() > LINEAR_SCAN_MAX {
            let exact = |a: &Vec3, b: &Vec3, r, id| self.proximity(a, b, r, id);
            return self.broad.closest_pair(
                segments_w,
                radii,
                &self.placed,
                &self.ranks,
                best,
                hint,
                exact,
            );
        }
        for (c, (a, b)) in segments_w.iter().enumerate() {
            for (o, placed) in self.placed.iter().enumerate() {
                let id = ObstacleId(o);
                if let Some(best) = &best {
                    if hint == Some((c, id)) {
                        continue;
                    }
                    if self.broad.box_lower_bound(o, a, b, radii[c]) > best.proximity.distance
                        || placed.lower_bound_capsule(a, b, radii[c]) > best.proximity.distance
                    {
                        continue;
                    }
                }
                // Only a pair at or below the best can beat it.
                let limit = best.map_or(f64::INFINITY, |b| b.proximity.distance);
                let Some(proximity) = self.proximity_within(a, b, radii[c], id, limit) else {
                    continue;
                };
                if best.is_none_or(|b| beats(proximity.distance, c, id, &b, &self.ranks)) {
                    best = Some(ClosestPair {
                        capsule: c,
                        obstacle: id,
                        proximity,
                    });
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pruned_self_pairs_equal_brute_force() {
        let mut rng = crate::math::Lcg::new(3);
        for _ in 0..200 {
            let segs = crate::test_support::random_segments(&mut rng, 8, [-0.5; 3], [0.5; 3], 0.3);
            let radii: Vec<f64> = (0..8).map(|_| rng.uniform(0.01, 0.08)).collect();
            let pairs: Vec<(usize, usize)> = (0..8)
                .flat_map(|i| (i + 1..8).map(move |j| (i, j)))
                .collect();
            let brute = pairs
                .iter()
                .map(|&(i, j)| self_pair(&segs, &radii, i, j).proximity.distance)
                .fold(f64::INFINITY, f64::min);
            let got = closest_self_pair(&segs, &radii, &pairs, f64::INFINITY).unwrap();
            assert_eq!(got.proximity.distance, brute);
            let mut below = Vec::new();
            self_pairs_below(&segs, &radii, &pairs, 0.1, &mut below);
            let want = pairs
                .iter()
                .filter(|&&(i, j)| self_pair(&segs, &radii, i, j).proximity.distance < 0.1)
                .count();
            assert_eq!(below.len(), want);
        }
    }

    /// distance_above is exact above the floor and at or below it
    /// elsewhere, for capsules around, touching and inside a box, a
    /// cylinder and a sphere (the contact cases skip the EPA query).
    #[test]
    fn distance_above_is_exact_above_the_floor() {
        use crate::geometry::{Obstacle, ObstacleShape};
        use crate::math::Rot3;
        let world = World::new(&[
            Obstacle {
                name: "box".into(),
                shape: ObstacleShape::Box {
                    center: Vec3::new(0.1, 0.0, 0.2),
                    half_extents: Vec3::new(0.1, 0.2, 0.15),
                    rotation: Rot3::from_euler_angles(0.3, -0.2, 0.5),
                },
            },
            Obstacle {
                name: "cylinder".into(),
                shape: ObstacleShape::Cylinder {
                    center: Vec3::new(-0.2, 0.1, 0.0),
                    axis: Vec3::new(0.0, 0.6, 0.8),
                    radius: 0.08,
                    height: 0.3,
                },
            },
            Obstacle {
                name: "ball".into(),
                shape: ObstacleShape::Sphere {
                    center: Vec3::new(0.0, -0.3, 0.1),
                    radius: 0.1,
                },
            },
        ])
        .unwrap();
        let mut rng = crate::math::Lcg::new(11);
        let (mut above, mut contact) = (0, 0);
        for _ in 0..3000 {
            let segs = crate::test_support::random_segments(&mut rng, 1, [-0.4; 3], [0.4; 3], 0.3);
            let (a, b) = segs[0];
            let r = rng.uniform(0.0, 0.05);
            let floor = rng.uniform(-0.02, 0.02);
            for o in 0..world.len() {
                let id = ObstacleId(o);
                let exact = world.proximity(&a, &b, r, id).distance;
                let got = world.distance_above(&a, &b, r, id, floor);
                if exact > floor {
                    assert_eq!(got, exact, "obstacle {o}");
                    above += 1;
                } else {
                    assert!(got <= floor, "obstacle {o}: {got} above {floor} ({exact})");
                    contact += usize::from(got != exact);
                }
            }
        }
        assert!(above > 1000 && contact > 100, "{above} {contact}");
    }

    #[test]
    fn crossing_and_separated_capsules() {
        let p = proximity_capsule_capsule(
            &Vec3::new(0.0, 0.0, 0.0),
            &Vec3::new(1.0, 0.0, 0.0),
            0.1,
            &Vec3::new(0.5, -1.0, 0.5),
            &Vec3::new(0.5, 1.0, 0.5),
            0.2,
        );
        assert!((p.distance - 0.2).abs() < 1e-15);
        assert!((p.normal - -Vec3::z()).norm() < 1e-15);
        assert!((p.point_on_link - p.point_on_obstacle - p.normal * p.distance).norm() < 1e-15);
        let crossing = proximity_capsule_capsule(
            &Vec3::new(-1.0, 0.0, 0.0),
            &Vec3::new(1.0, 0.0, 0.0),
            0.1,
            &Vec3::new(0.0, -1.0, 0.0),
            &Vec3::new(0.0, 1.0, 0.0),
            0.1,
        );
        assert!((crossing.distance + 0.2).abs() < 1e-15);
        assert!((crossing.normal.z.abs() - 1.0).abs() < 1e-15);
    }
}
