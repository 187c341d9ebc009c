//! Exact distances on the links' real solids at one configuration, with
//! their error bounds, evaluated on demand and memoised for the state: the
//! refinement behind the capsules. The certified validator
//! ([`crate::plan::MotionValidator`]) asks for a pair's solid distance only
//! where the capsules' (a lower bound: every solid lies inside its link's
//! capsules) cannot advance the motion; the start/goal check and the
//! clearance report ask for the closest pair.
//!
//! A link's distance is the smallest over its solids. The certificate uses
//! the lower bound: parry's distance less its error bound
//! ([`crate::geometry::solid::POLYTOPE_DISTANCE_ERROR_M`],
//! [`crate::geometry::solid::CURVED_DISTANCE_ERROR_M`]).

use parry3d_f64::math::Pose as GPose;

use crate::geometry::convert::{from_glam, pose_to_glam};
use crate::geometry::query::proximity_capsule_capsule;
use crate::geometry::{Counterpart, ObstacleId, Pair, Proximity, World};
use crate::math::{Pose, Vec3};
use crate::robot::Robot;

/// The links' solids of a robot, indexed for per-state queries, with the
/// state's memo. Built once per validator or report (the geometry itself
/// is the robot's, shared).
#[derive(Clone, Debug)]
pub struct SolidDistances {
    /// Per link (index into `robot.links`), its solids (indices into
    /// `robot.solids`).
    by_link: Vec<Vec<usize>>,
    /// Per capsule, its link (index into `robot.links`).
    capsule_link: Vec<usize>,
    /// Per link, its first capsule (usize::MAX without one).
    first_capsule: Vec<usize>,
    n_obs: usize,
    /// The state's number: memo entries of another state are stale.
    generation: u64,
    /// Per solid, its world pose at the state (glam), and the state.
    poses: Vec<(u64, GPose)>,
    /// Per (link, obstacle), `link * n_obs + o`: the lower bound at the
    /// state, and the state.
    obstacle: Vec<(u64, f64)>,
    /// Per link pair (a, b), `a * n_links + b`: the lower bound at the
    /// state, and the state.
    pairs: Vec<(u64, f64)>,
    /// Solid-pair distance queries made so far.
    queries: u64,
}

impl SolidDistances {
    /// The solids for `model`: None for [`super::CollisionModel::Capsules`]
    /// or a robot without solids ([`Self::new`]).
    pub fn for_model(robot: &Robot, world: &World, model: super::CollisionModel) -> Option<Self> {
        match model {
            super::CollisionModel::Exact => Self::new(robot, world),
            super::CollisionModel::Capsules => None,
        }
    }

    /// The index of `robot`'s solids against `world`'s obstacles; None when
    /// the robot has no solids (its capsules are its geometry).
    pub fn new(robot: &Robot, world: &World) -> Option<Self> {
        if robot.solids.is_empty() {
            return None;
        }
        let n_links = robot.links.len();
        let mut by_link = vec![Vec::new(); n_links];
        for (i, s) in robot.solids.iter().enumerate() {
            by_link[s.link_index].push(i);
        }
        let index_of = |name: &str| robot.links.iter().position(|l| l.name == name);
        // Every capsule names a link of the robot (a robot built otherwise
        // is answered on its capsules).
        let capsule_link: Vec<usize> = robot
            .capsules
            .iter()
            .map(|c| index_of(&c.link))
            .collect::<Option<_>>()?;
        let mut first_capsule = vec![usize::MAX; n_links];
        for (c, &l) in capsule_link.iter().enumerate().rev() {
            first_capsule[l] = c;
        }
        Some(Self {
            by_link,
            capsule_link,
            first_capsule,
            n_obs: world.len(),
            generation: 1,
            poses: vec![(0, GPose::IDENTITY); robot.solids.len()],
            obstacle: vec![(0, 0.0); n_links * world.len()],
            pairs: vec![(0, 0.0); n_links * n_links],
            queries: 0,
        })
    }

    /// A new state: the memo of the last one is dropped.
    #[inline]
    pub fn next_state(&mut self) {
        self.generation += 1;
    }

    /// The link (index into `robot.links`) of capsule `c`.
    #[inline]
    pub fn link_of_capsule(&self, c: usize) -> usize {
        self.capsule_link[c]
    }

    /// Solid-pair distance queries made so far.
    pub fn queries(&self) -> u64 {
        self.queries
    }

    fn solid_pose(&mut self, robot: &Robot, frames: &[Pose], s: usize) -> GPose {
        let (generation, pose) = self.poses[s];
        if generation == self.generation {
            return pose;
        }
        let ls = &robot.solids[s];
        let p = frames[ls.frame] * ls.pose_frame_link * ls.solid.pose_owner_solid();
        let pose = pose_to_glam(&p.rotation, &p.translation.vector);
        self.poses[s] = (self.generation, pose);
        pose
    }

    /// A lower bound [m] of link `link`'s distance to obstacle `o` on its
    /// solids at the state (`frames`: the world poses of frames 0..=n):
    /// parry's distance (0 when they touch) to each solid's convex bound
    /// (the solid itself, or a mesh's hull) less its error bound, the
    /// smallest over the link's solids. -inf for a link without solids
    /// (its capsules are then its geometry).
    pub fn obstacle_lower(
        &mut self,
        robot: &Robot,
        world: &World,
        frames: &[Pose],
        link: usize,
        o: usize,
    ) -> f64 {
        let key = link * self.n_obs + o;
        let (generation, value) = self.obstacle[key];
        if generation == self.generation {
            return value;
        }
        let (shape, pose_o) = world.collider_shape(ObstacleId(o));
        let pose_o = *pose_o;
        let mut best = f64::NEG_INFINITY;
        for i in 0..self.by_link[link].len() {
            let s = self.by_link[link][i];
            let pose = self.solid_pose(robot, frames, s);
            let solid = &robot.solids[s].solid;
            self.queries += 1;
            let d = parry3d_f64::query::distance(&pose, solid.bound_shape(), &pose_o, shape)
                .map_or(f64::NEG_INFINITY, |d| {
                    d.distance - solid.distance_error_m(shape)
                });
            best = if i == 0 { d } else { best.min(d) };
        }
        self.obstacle[key] = (self.generation, best);
        best
    }

    /// A lower bound [m] of the distance of links `a` and `b` on their
    /// solids at the state, as [`Self::obstacle_lower`].
    pub fn pair_lower(&mut self, robot: &Robot, frames: &[Pose], a: usize, b: usize) -> f64 {
        let (a, b) = (a.min(b), a.max(b));
        let key = a * self.by_link.len() + b;
        let (generation, value) = self.pairs[key];
        if generation == self.generation {
            return value;
        }
        let mut best = f64::NEG_INFINITY;
        let mut first = true;
        for i in 0..self.by_link[a].len() {
            for j in 0..self.by_link[b].len() {
                let (sa, sb) = (self.by_link[a][i], self.by_link[b][j]);
                let (pa, pb) = (
                    self.solid_pose(robot, frames, sa),
                    self.solid_pose(robot, frames, sb),
                );
                let (x, y) = (&robot.solids[sa].solid, &robot.solids[sb].solid);
                self.queries += 1;
                let d = parry3d_f64::query::distance(&pa, x.bound_shape(), &pb, y.bound_shape())
                    .map_or(f64::NEG_INFINITY, |d| {
                        d.distance - x.distance_error_m(y.shape())
                    });
                best = if first { d } else { best.min(d) };
                first = false;
            }
        }
        self.pairs[key] = (self.generation, best);
        best
    }

    /// The signed distance (negative: depth), witnesses and normal of link
    /// `link` to obstacle `o` on its solids at the state, and its error
    /// bound [m]; None for a link without solids.
    pub fn obstacle_proximity(
        &mut self,
        robot: &Robot,
        world: &World,
        frames: &[Pose],
        link: usize,
        o: usize,
    ) -> Option<(Proximity, f64)> {
        let (shape, pose_o) = world.collider_shape(ObstacleId(o));
        let pose_o = *pose_o;
        let mut best: Option<(Proximity, f64)> = None;
        for i in 0..self.by_link[link].len() {
            let s = self.by_link[link][i];
            let pose = self.solid_pose(robot, frames, s);
            let solid = &robot.solids[s].solid;
            let p = signed(&pose, solid.shape(), &pose_o, shape);
            if best.is_none_or(|(b, _)| p.distance < b.distance) {
                best = Some((p, solid.distance_error_m(shape)));
            }
        }
        best
    }

    /// As [`Self::obstacle_proximity`] for links `a` and `b` (the normal
    /// from `b` towards `a`).
    pub fn pair_proximity(
        &mut self,
        robot: &Robot,
        frames: &[Pose],
        a: usize,
        b: usize,
    ) -> Option<(Proximity, f64)> {
        let mut best: Option<(Proximity, f64)> = None;
        for i in 0..self.by_link[a].len() {
            for j in 0..self.by_link[b].len() {
                let (sa, sb) = (self.by_link[a][i], self.by_link[b][j]);
                let (pa, pb) = (
                    self.solid_pose(robot, frames, sa),
                    self.solid_pose(robot, frames, sb),
                );
                let (x, y) = (&robot.solids[sa].solid, &robot.solids[sb].solid);
                let p = signed(&pa, x.shape(), &pb, y.shape());
                if best.is_none_or(|(b, _)| p.distance < b.distance) {
                    best = Some((p, x.distance_error_m(y.shape())));
                }
            }
        }
        best
    }

    /// The closest pair at the state on the solids: link-obstacle and the
    /// checked link-link pairs (`robot.self_pairs`, by their links), each
    /// pruned by its capsules' lower bound against the closest so far
    /// (`below` [m] to start with); with its error bound [m]. The pair is
    /// named by capsules (a link's first), as [`Pair`]s are. `segments_w`
    /// are the capsules' world axes at the state.
    pub fn closest(
        &mut self,
        robot: &Robot,
        world: &World,
        frames: &[Pose],
        segments_w: &[(Vec3, Vec3)],
        below: f64,
    ) -> Option<(Pair, f64)> {
        let mut best: Option<(Pair, f64)> = None;
        let mut limit = below;
        for (c, (a, b)) in segments_w.iter().enumerate() {
            let link = self.capsule_link[c];
            let r = robot.capsules[c].radius;
            for o in 0..world.len() {
                if world.lower_bound(a, b, r, ObstacleId(o)) >= limit {
                    continue;
                }
                let found = if self.by_link[link].is_empty() {
                    Some((world.proximity(a, b, r, ObstacleId(o)), 0.0))
                } else if self.obstacle_lower(robot, world, frames, link, o) >= limit {
                    continue;
                } else {
                    self.obstacle_proximity(robot, world, frames, link, o)
                };
                if let Some((p, err)) = found.filter(|(p, _)| p.distance < limit) {
                    limit = p.distance;
                    let capsule = if self.by_link[link].is_empty() {
                        c
                    } else {
                        self.first_capsule[link]
                    };
                    best = Some((
                        Pair {
                            capsule,
                            other: Counterpart::Obstacle(ObstacleId(o)),
                            proximity: p,
                        },
                        err,
                    ));
                }
            }
        }
        for &(i, j) in &robot.self_pairs {
            let (si, sj) = (&segments_w[i], &segments_w[j]);
            let (ri, rj) = (robot.capsules[i].radius, robot.capsules[j].radius);
            let (_, _, ci, cj) =
                crate::geometry::exact::closest_points_segment_segment(&si.0, &si.1, &sj.0, &sj.1);
            let capsule_distance = (ci - cj).norm() - ri - rj;
            if capsule_distance >= limit {
                continue;
            }
            let (la, lb) = (self.capsule_link[i], self.capsule_link[j]);
            let found = if self.by_link[la].is_empty() || self.by_link[lb].is_empty() {
                let p = proximity_capsule_capsule(&si.0, &si.1, ri, &sj.0, &sj.1, rj);
                Some((p, 0.0))
            } else if self.pair_lower(robot, frames, la, lb) >= limit {
                continue;
            } else {
                self.pair_proximity(robot, frames, la, lb)
            };
            if let Some((p, err)) = found.filter(|(p, _)| p.distance < limit) {
                limit = p.distance;
                best = Some((
                    Pair {
                        capsule: self.first_capsule[la].min(i),
                        other: Counterpart::Link(self.first_capsule[lb].min(j)),
                        proximity: p,
                    },
                    err,
                ));
            }
        }
        best
    }
}

/// parry's signed distance between two shapes, with witnesses and the
/// normal from the second towards the first: separated, the distance
/// (best first through a mesh's BVH) and then the closest points within
/// it; touching, the contact's depth (for a mesh kept as triangles, its
/// deepest triangle's). An unsupported pair counts as touching (-inf), so
/// that it is never taken for free.
fn signed(
    pose1: &GPose,
    g1: &dyn parry3d_f64::shape::Shape,
    pose2: &GPose,
    g2: &dyn parry3d_f64::shape::Shape,
) -> Proximity {
    use parry3d_f64::query::{closest_points, contact, distance, ClosestPoints};
    let touching = |distance: f64| {
        let at = from_glam(pose1.translation);
        Proximity {
            distance,
            point_on_link: at,
            point_on_obstacle: at,
            normal: Vec3::z(),
            link_param: 0.0,
        }
    };
    let Ok(d) = distance(pose1, g1, pose2, g2).map(|d| d.distance) else {
        return touching(f64::NEG_INFINITY);
    };
    if d > 0.0 {
        let margin = d * (1.0 + 1e-9) + 1e-12;
        if let Ok(ClosestPoints::WithinMargin(p1, p2)) =
            closest_points(pose1, g1, pose2, g2, margin)
        {
            let (p1, p2) = (from_glam(p1), from_glam(p2));
            let n = p1 - p2;
            let len = n.norm();
            return Proximity {
                distance: d,
                point_on_link: p1,
                point_on_obstacle: p2,
                normal: if len > 0.0 { n / len } else { Vec3::z() },
                link_param: 0.0,
            };
        }
    }
    match contact(pose1, g1, pose2, g2, 0.0).ok().flatten() {
        Some(c) => Proximity {
            distance: c.dist.min(0.0),
            point_on_link: from_glam(c.point1),
            point_on_obstacle: from_glam(c.point2),
            normal: -from_glam(c.normal1),
            link_param: 0.0,
        },
        None => touching(d.min(0.0)),
    }
}
