//! The obstacle scene and link-obstacle clearance queries.

use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder, SharedShape};
use rapier3d_f64::geometry::{ColliderBuilder, ColliderHandle, ColliderSet};

use super::broad_phase::{beats, BroadPhase, ProximityCache, LINEAR_SCAN_MAX};
use super::convert::{from_glam, pose_to_glam, to_glam};
use super::exact::{distance_capsule_core, lower_bound_capsule_core, Core, Proximity};
use super::motion::{translated, Motion};
use crate::math::{Rot3, Vec3};

/// Errors while building a scene.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum GeometryError {
    /// A size is not finite or outside [`MIN_SIZE_M`, `MAX_SIZE_M`].
    #[error("obstacle {index}: {what} must be in [1e-9, 1e6] [m]")]
    BadSize {
        /// Obstacle index.
        index: usize,
        /// The offending quantity.
        what: &'static str,
    },
    /// A position is not finite or beyond +-[`MAX_COORD_M`], or a direction
    /// is not finite or zero.
    #[error(
        "obstacle {index}: {what} must be finite, within +-1e6 [m] (and non-zero for an axis)"
    )]
    BadVector {
        /// Obstacle index.
        index: usize,
        /// The offending quantity.
        what: &'static str,
    },
}

/// Largest absolute coordinate of an obstacle position [m]: the exact
/// routines are tested over this whole range (`task::domain` documents it).
pub const MAX_COORD_M: f64 = 1e6;
/// Smallest obstacle size (radius, height, half extent) [m].
pub const MIN_SIZE_M: f64 = 1e-9;
/// Largest obstacle size [m].
pub const MAX_SIZE_M: f64 = 1e6;

/// Typed index of an obstacle in a [`World`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ObstacleId(pub usize);

/// Shape and placement of an obstacle (world frame, metres).
#[derive(Clone, Debug, PartialEq)]
pub enum ObstacleShape {
    /// Solid finite cylinder.
    Cylinder {
        /// Centre [m].
        center: Vec3,
        /// Axis direction (normalised on construction).
        axis: Vec3,
        /// Radius [m].
        radius: f64,
        /// Full height along the axis [m].
        height: f64,
    },
    /// Ball.
    Sphere {
        /// Centre [m].
        center: Vec3,
        /// Radius [m].
        radius: f64,
    },
    /// Capsule around the segment from-to.
    Capsule {
        /// First axis endpoint [m].
        from: Vec3,
        /// Second axis endpoint [m].
        to: Vec3,
        /// Radius [m].
        radius: f64,
    },
    /// Oriented box.
    Box {
        /// Centre [m].
        center: Vec3,
        /// Half extents along the box's own axes [m].
        half_extents: Vec3,
        /// Orientation: p_world = rotation * p_box + center.
        rotation: Rot3,
    },
}

/// A named obstacle.
#[derive(Clone, Debug, PartialEq)]
pub struct Obstacle {
    /// Name used in reports.
    pub name: String,
    /// Shape and placement.
    pub shape: ObstacleShape,
}

/// The closest link-obstacle pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosestPair {
    /// Index of the link capsule (into `Robot::capsules`).
    pub capsule: usize,
    /// The obstacle.
    pub obstacle: ObstacleId,
    /// Distance, witnesses and normal.
    pub proximity: Proximity,
}

/// The scene: obstacles as parry shapes in a rapier collider set, plus their
/// exact "core + radius" description used by the exact distance routines.
#[derive(Clone)]
pub struct World {
    obstacles: Vec<Obstacle>,
    colliders: ColliderSet,
    handles: Vec<ColliderHandle>,
    cores: Vec<(Core, f64)>,
    /// BVH over the cores' boxes (used above [`LINEAR_SCAN_MAX`] obstacles);
    /// refit it (`broad.refit(&cores)`) whenever the cores move.
    broad: BroadPhase,
    /// Cores at their spec positions (t = 0 offsets excluded).
    base_cores: Vec<(Core, f64)>,
    /// Motion of each obstacle.
    motions: Vec<Motion>,
    /// Velocity of each obstacle at `time` [m/s].
    velocities: Vec<Vec3>,
    /// Run time the cores are placed at [s].
    time: f64,
    /// Collider poses at the spec positions.
    base_poses: Vec<parry3d_f64::math::Pose>,
    /// Canonical rank of each obstacle: its place when the obstacles are
    /// sorted by content (name, shape, motion). Exact distance ties are
    /// broken by it, so no answer depends on the list order.
    ranks: Vec<u32>,
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World")
            .field("obstacles", &self.obstacles)
            .finish()
    }
}

/// `v` scaled to unit length, or None when it is not finite or shorter than
/// 1e-12 m. Scaled by its largest component first, so that huge finite
/// vectors (1e300) do not overflow to an infinite norm.
fn unit_vector(v: &Vec3) -> Option<Vec3> {
    if !finite(v) {
        return None;
    }
    let m = v.amax();
    if m.is_nan() || m == 0.0 {
        return None;
    }
    let scaled = v / m;
    let n = scaled.norm();
    (m * n > 1e-12).then(|| scaled / n)
}

fn finite(v: &Vec3) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// A position inside the domain: finite, each coordinate within +-[`MAX_COORD_M`].
fn in_domain(v: &Vec3) -> bool {
    v.iter().all(|x| x.is_finite() && x.abs() <= MAX_COORD_M)
}

/// A size inside the domain [`MIN_SIZE_M`, `MAX_SIZE_M`].
fn positive(x: f64) -> bool {
    x.is_finite() && (MIN_SIZE_M..=MAX_SIZE_M).contains(&x)
}

/// The bits of a shape's parameters, kind first (for the canonical order).
fn shape_bits(shape: &ObstacleShape, out: &mut Vec<u64>) {
    let mut put = |tag: u64, values: &[f64]| {
        out.push(tag);
        out.extend(values.iter().map(|v| v.to_bits()));
    };
    match shape {
        ObstacleShape::Cylinder {
            center,
            axis,
            radius,
            height,
        } => put(
            0,
            &[
                center.x, center.y, center.z, axis.x, axis.y, axis.z, *radius, *height,
            ],
        ),
        ObstacleShape::Sphere { center, radius } => {
            put(1, &[center.x, center.y, center.z, *radius])
        }
        ObstacleShape::Capsule { from, to, radius } => {
            put(2, &[from.x, from.y, from.z, to.x, to.y, to.z, *radius])
        }
        ObstacleShape::Box {
            center,
            half_extents,
            rotation,
        } => {
            put(3, &[center.x, center.y, center.z]);
            put(3, half_extents.as_slice());
            put(3, rotation.matrix().as_slice());
        }
    }
}

/// The bits of a motion's parameters (for the canonical order).
fn motion_bits(motion: &Motion, out: &mut Vec<u64>) {
    let mut put = |tag: u64, values: &[f64]| {
        out.push(tag);
        out.extend(values.iter().map(|v| v.to_bits()));
    };
    match motion {
        Motion::Static => put(0, &[]),
        Motion::Linear { velocity } => put(1, velocity.as_slice()),
        Motion::Sine {
            axis,
            amplitude,
            period,
            phase,
        } => put(2, &[axis.x, axis.y, axis.z, *amplitude, *period, *phase]),
    }
}

impl Obstacle {
    /// Check sizes and vectors; returns the shape with a unit cylinder axis.
    fn validated(&self, index: usize) -> Result<Obstacle, GeometryError> {
        let bad_size = |what| Err(GeometryError::BadSize { index, what });
        let bad_vec = |what| Err(GeometryError::BadVector { index, what });
        let shape = match &self.shape {
            ObstacleShape::Cylinder {
                center,
                axis,
                radius,
                height,
            } => {
                if !in_domain(center) {
                    return bad_vec("center");
                }
                let Some(unit) = unit_vector(axis) else {
                    return bad_vec("axis");
                };
                if !positive(*radius) {
                    return bad_size("radius");
                }
                if !positive(*height) {
                    return bad_size("height");
                }
                ObstacleShape::Cylinder {
                    center: *center,
                    axis: unit,
                    radius: *radius,
                    height: *height,
                }
            }
            ObstacleShape::Sphere { center, radius } => {
                if !in_domain(center) {
                    return bad_vec("center");
                }
                if !positive(*radius) {
                    return bad_size("radius");
                }
                self.shape.clone()
            }
            ObstacleShape::Capsule { from, to, radius } => {
                if !in_domain(from) {
                    return bad_vec("from");
                }
                if !in_domain(to) {
                    return bad_vec("to");
                }
                if !positive(*radius) {
                    return bad_size("radius");
                }
                self.shape.clone()
            }
            ObstacleShape::Box {
                center,
                half_extents,
                rotation,
            } => {
                if !in_domain(center) {
                    return bad_vec("center");
                }
                if !half_extents.iter().all(|h| positive(*h)) {
                    return bad_size("half_extents");
                }
                if !rotation.matrix().iter().all(|v| v.is_finite()) {
                    return bad_vec("rpy");
                }
                self.shape.clone()
            }
        };
        Ok(Obstacle {
            name: self.name.clone(),
            shape,
        })
    }

    /// The exact core and its radius.
    pub(super) fn core(&self) -> (Core, f64) {
        match &self.shape {
            ObstacleShape::Cylinder {
                center,
                axis,
                radius,
                height,
            } => (
                Core::Cylinder {
                    center: *center,
                    axis: *axis,
                    radius: *radius,
                    half_height: height / 2.0,
                },
                0.0,
            ),
            ObstacleShape::Sphere { center, radius } => (Core::Point(*center), *radius),
            ObstacleShape::Capsule { from, to, radius } => {
                (Core::Segment { a: *from, b: *to }, *radius)
            }
            ObstacleShape::Box {
                center,
                half_extents,
                rotation,
            } => (
                Core::Cuboid {
                    center: *center,
                    rotation: *rotation.matrix(),
                    half_extents: *half_extents,
                },
                0.0,
            ),
        }
    }

    /// The parry shape and its world pose.
    fn collider(&self, index: usize) -> ColliderBuilder {
        let (shape, rotation, translation) = match &self.shape {
            ObstacleShape::Cylinder {
                center,
                axis,
                radius,
                height,
            } => {
                // parry's cylinder runs along its local y axis.
                let rot = Rot3::rotation_between(&Vec3::y(), axis).unwrap_or_else(|| {
                    Rot3::from_axis_angle(&Vec3::x_axis(), std::f64::consts::PI)
                });
                (
                    SharedShape::new(Cylinder::new(height / 2.0, *radius)),
                    rot,
                    *center,
                )
            }
            ObstacleShape::Sphere { center, radius } => (
                SharedShape::new(Ball::new(*radius)),
                Rot3::identity(),
                *center,
            ),
            ObstacleShape::Capsule { from, to, radius } => (
                SharedShape::new(Capsule::new(to_glam(from), to_glam(to), *radius)),
                Rot3::identity(),
                Vec3::zeros(),
            ),
            ObstacleShape::Box {
                center,
                half_extents,
                rotation,
            } => (
                SharedShape::new(Cuboid::new(to_glam(half_extents))),
                *rotation,
                *center,
            ),
        };
        ColliderBuilder::new(shape)
            .position(pose_to_glam(&rotation, &translation))
            .user_data(index as u128)
    }
}

impl World {
    /// Build a scene; every obstacle is validated (sizes > 0, finite values).
    pub fn new(obstacles: &[Obstacle]) -> Result<Self, GeometryError> {
        let obstacles = obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| o.validated(i))
            .collect::<Result<Vec<_>, _>>()?;
        let mut colliders = ColliderSet::new();
        let handles: Vec<ColliderHandle> = obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| colliders.insert(o.collider(i)))
            .collect();
        let cores: Vec<_> = obstacles.iter().map(Obstacle::core).collect();
        let broad = BroadPhase::new(&cores);
        let n = obstacles.len();
        let base_poses = handles
            .iter()
            .map(|h: &ColliderHandle| *colliders[*h].position())
            .collect();
        let mut world = Self {
            base_poses,
            obstacles,
            colliders,
            handles,
            base_cores: cores.clone(),
            cores,
            broad,
            motions: vec![Motion::Static; n],
            velocities: vec![Vec3::zeros(); n],
            time: 0.0,
            ranks: Vec::new(),
        };
        world.rank();
        Ok(world)
    }

    /// Recompute the canonical ranks (after a change of content).
    fn rank(&mut self) {
        let keys: Vec<(&str, Vec<u64>)> = (0..self.len())
            .map(|i| {
                let mut bits = Vec::with_capacity(16);
                shape_bits(&self.obstacles[i].shape, &mut bits);
                motion_bits(&self.motions[i], &mut bits);
                (self.obstacles[i].name.as_str(), bits)
            })
            .collect();
        let mut order: Vec<usize> = (0..keys.len()).collect();
        // Stable: obstacles equal in every respect keep their list order,
        // and swapping those changes nothing a caller can see.
        order.sort_by(|&a, &b| keys[a].cmp(&keys[b]));
        self.ranks = vec![0; keys.len()];
        for (rank, &i) in order.iter().enumerate() {
            self.ranks[i] = rank as u32;
        }
    }

    /// Canonical rank of an obstacle (see [`World::beats`]).
    pub fn rank_of(&self, id: ObstacleId) -> u32 {
        self.ranks[id.0]
    }

    /// True when `a` comes before `b` in the canonical order of pairs: a
    /// smaller distance, or at an exactly equal distance the smaller capsule
    /// index, then the obstacle of smaller canonical rank (name, shape,
    /// motion). Every closest-pair query picks the first pair in this order.
    pub fn beats(&self, a: &ClosestPair, b: &ClosestPair) -> bool {
        beats(a.proximity.distance, a.capsule, a.obstacle, b, &self.ranks)
    }

    /// Give obstacle `id` a motion (validated: finite, unit axis, period > 0).
    pub fn set_motion(&mut self, id: ObstacleId, motion: Motion) -> Result<(), GeometryError> {
        let index = id.0;
        let bad = |what| Err(GeometryError::BadVector { index, what });
        match &motion {
            Motion::Static => {}
            Motion::Linear { velocity } => {
                if !finite(velocity) {
                    return bad("motion.velocity");
                }
            }
            Motion::Sine {
                axis,
                amplitude,
                period,
                phase,
            } => {
                let Some(unit) = unit_vector(axis) else {
                    return bad("motion.axis");
                };
                if !amplitude.is_finite() {
                    return bad("motion.amplitude");
                }
                if !positive(*period) {
                    return Err(GeometryError::BadSize {
                        index,
                        what: "motion.period",
                    });
                }
                if !phase.is_finite() {
                    return bad("motion.phase");
                }
                self.motions[index] = Motion::Sine {
                    axis: unit,
                    amplitude: *amplitude,
                    period: *period,
                    phase: *phase,
                };
                self.rank();
                let t = self.time;
                self.set_time(t);
                return Ok(());
            }
        }
        self.motions[index] = motion;
        self.rank();
        let t = self.time;
        self.set_time(t);
        Ok(())
    }

    /// True when some obstacle moves.
    pub fn is_moving(&self) -> bool {
        self.motions.iter().any(|m| !m.is_static())
    }

    /// Motion of an obstacle.
    pub fn motion(&self, id: ObstacleId) -> &Motion {
        &self.motions[id.0]
    }

    /// Velocity of an obstacle at the current time [m/s].
    pub fn velocity(&self, id: ObstacleId) -> Vec3 {
        self.velocities[id.0]
    }

    /// Place every moving obstacle at run time `t` [s] (cores, colliders and
    /// the broad phase); a no-op for static scenes.
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
        if !self.is_moving() {
            return;
        }
        for (i, motion) in self.motions.iter().enumerate() {
            if motion.is_static() {
                continue;
            }
            let d = motion.offset(t);
            self.velocities[i] = motion.velocity(t);
            let (core, r) = &self.base_cores[i];
            self.cores[i] = (translated(core, &d), *r);
            if let Some(c) = self.colliders.get_mut(self.handles[i]) {
                let mut pose = self.base_poses[i];
                pose.translation += to_glam(&d);
                c.set_position(pose);
            }
        }
        self.broad.refit(&self.cores);
    }

    /// The obstacles, validated (cylinder axes normalised).
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// Number of obstacles.
    pub fn len(&self) -> usize {
        self.obstacles.len()
    }

    /// True when there are no obstacles.
    pub fn is_empty(&self) -> bool {
        self.obstacles.is_empty()
    }

    /// Name of an obstacle.
    pub fn name(&self, id: ObstacleId) -> &str {
        &self.obstacles[id.0].name
    }

    /// Signed distance, witnesses and normal between a link capsule (axis
    /// a_w-b_w [m], radius [m]) and one obstacle.
    ///
    /// Exact (closed form or a converged 1-D convex minimisation) unless the
    /// capsule's axis segment touches the obstacle's core; only then the
    /// penetration depth comes from parry's GJK/EPA.
    pub fn proximity(&self, a_w: &Vec3, b_w: &Vec3, radius: f64, id: ObstacleId) -> Proximity {
        let (core, core_radius) = &self.cores[id.0];
        distance_capsule_core(a_w, b_w, radius, core, *core_radius)
            .unwrap_or_else(|| self.proximity_parry(a_w, b_w, radius, id))
    }

    /// A cheap lower bound [m] of [`World::proximity`]'s distance.
    pub fn lower_bound(&self, a_w: &Vec3, b_w: &Vec3, radius: f64, id: ObstacleId) -> f64 {
        let (core, core_radius) = &self.cores[id.0];
        lower_bound_capsule_core(a_w, b_w, radius, core, *core_radius)
    }

    /// Deep-penetration fallback through parry's contact query.
    fn proximity_parry(&self, a_w: &Vec3, b_w: &Vec3, radius: f64, id: ObstacleId) -> Proximity {
        let collider = &self.colliders[self.handles[id.0]];
        let capsule = Capsule::new(to_glam(a_w), to_glam(b_w), radius);
        let identity = parry3d_f64::math::Pose::IDENTITY;
        let contact = parry3d_f64::query::contact(
            &identity,
            &capsule,
            collider.position(),
            collider.shape(),
            0.0,
        )
        .ok()
        .flatten();
        match contact {
            Some(c) => {
                let point_on_link = from_glam(c.point1);
                let axis = b_w - a_w;
                let len2 = axis.norm_squared();
                let link_param = if len2 > 0.0 {
                    ((point_on_link - a_w).dot(&axis) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                Proximity {
                    // The axis touches the core, so the depth is at least the
                    // capsule radius; EPA can return 0 in symmetric cases.
                    distance: c.dist.min(-radius),
                    point_on_link,
                    point_on_obstacle: from_glam(c.point2),
                    // parry's normal1 points from the capsule to the obstacle.
                    normal: -from_glam(c.normal1),
                    link_param,
                }
            }
            // Unreachable for supported shapes (they penetrate, so parry
            // reports a contact); keep a conservative answer anyway.
            None => Proximity {
                distance: -radius,
                point_on_link: *a_w,
                point_on_obstacle: *a_w,
                normal: Vec3::z(),
                link_param: 0.0,
            },
        }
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
    /// coherence between calls for slowly moving capsules): the same minimum,
    /// each capsule rescanning only its cached candidates while they are
    /// provably conclusive. Above [`LINEAR_SCAN_MAX`] obstacles only.
    pub fn closest_pair_cached(
        &self,
        segments_w: &[(Vec3, Vec3)],
        radii: &[f64],
        hint: Option<(usize, ObstacleId)>,
        cache: &mut ProximityCache,
    ) -> Option<ClosestPair> {
        if self.len() <= LINEAR_SCAN_MAX {
            return self.closest_pair(segments_w, radii, hint);
        }
        let hint = hint.filter(|(c, o)| *c < segments_w.len() && o.0 < self.len());
        let best = self.hint_pair(segments_w, radii, hint);
        let exact = |a: &Vec3, b: &Vec3, r, id| self.proximity(a, b, r, id);
        self.broad.closest_pair_cached(
            segments_w,
            radii,
            &self.cores,
            &self.ranks,
            best,
            hint,
            cache,
            exact,
        )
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
                let proximity = self.proximity(a, b, r, id);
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
                    .for_each_below(a, b, r, limit, &self.cores, &mut check);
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
            .for_each_below_cached(segments_w, radii, limit, &self.cores, cache, |c, id| {
                let (a, b) = &segments_w[c];
                let proximity = self.proximity(a, b, radii[c], id);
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
        let mut best = self.hint_pair(segments_w, radii, hint);
        if self.len() > LINEAR_SCAN_MAX {
            let exact = |a: &Vec3, b: &Vec3, r, id| self.proximity(a, b, r, id);
            return self.broad.closest_pair(
                segments_w,
                radii,
                &self.cores,
                &self.ranks,
                best,
                hint,
                exact,
            );
        }
        for (c, (a, b)) in segments_w.iter().enumerate() {
            for (o, (core, core_radius)) in self.cores.iter().enumerate() {
                let id = ObstacleId(o);
                if let Some(best) = &best {
                    if hint == Some((c, id)) {
                        continue;
                    }
                    if self.broad.box_lower_bound(o, a, b, radii[c]) > best.proximity.distance
                        || lower_bound_capsule_core(a, b, radii[c], core, *core_radius)
                            > best.proximity.distance
                    {
                        continue;
                    }
                }
                let proximity = self.proximity(a, b, radii[c], id);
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
    use approx::assert_relative_eq;

    fn cylinder(name: &str, x: f64, y: f64) -> Obstacle {
        Obstacle {
            name: name.into(),
            shape: ObstacleShape::Cylinder {
                center: Vec3::new(x, y, 0.4),
                axis: Vec3::z(),
                radius: 0.05,
                height: 0.8,
            },
        }
    }

    #[test]
    fn zero_sizes_are_rejected_with_the_quantity() {
        let mut o = cylinder("c", 0.3, 0.0);
        if let ObstacleShape::Cylinder { radius, .. } = &mut o.shape {
            *radius = 0.0;
        }
        assert_eq!(
            World::new(&[o]).unwrap_err(),
            GeometryError::BadSize {
                index: 0,
                what: "radius"
            }
        );
        let s = Obstacle {
            name: "s".into(),
            shape: ObstacleShape::Sphere {
                center: Vec3::new(f64::NAN, 0.0, 0.0),
                radius: 1.0,
            },
        };
        assert_eq!(
            World::new(&[s]).unwrap_err(),
            GeometryError::BadVector {
                index: 0,
                what: "center"
            }
        );
    }

    /// Axes are normalised without overflow; zero and tiny ones are refused.
    #[test]
    fn axes_become_unit_vectors_even_when_huge() {
        let with_axis = |axis: Vec3| {
            let mut o = cylinder("c", 0.3, 0.0);
            if let ObstacleShape::Cylinder { axis: a, .. } = &mut o.shape {
                *a = axis;
            }
            World::new(&[o])
        };
        let world = with_axis(Vec3::new(1e300, 0.0, 1e300)).unwrap();
        let ObstacleShape::Cylinder { axis, .. } = world.obstacles()[0].shape else {
            panic!("a cylinder");
        };
        assert_relative_eq!(axis, Vec3::new(1.0, 0.0, 1.0).normalize(), epsilon = 1e-15);
        let far = world.proximity(
            &Vec3::new(1.0, 0.0, 0.4),
            &Vec3::new(1.0, 0.1, 0.4),
            0.0,
            ObstacleId(0),
        );
        assert!(far.distance.is_finite() && far.distance > 0.0);
        for bad in [
            Vec3::zeros(),
            Vec3::new(1e-13, 0.0, 0.0),
            Vec3::new(f64::INFINITY, 0.0, 0.0),
        ] {
            assert_eq!(
                with_axis(bad).unwrap_err(),
                GeometryError::BadVector {
                    index: 0,
                    what: "axis"
                },
                "{bad:?}"
            );
        }
    }

    #[test]
    fn pruned_closest_pair_equals_brute_force() {
        let world = World::new(&[
            cylinder("a", 0.3, -0.2),
            cylinder("b", 0.3, 0.2),
            cylinder("c", -0.5, 0.0),
        ])
        .unwrap();
        let mut rng = crate::test_support::Lcg::new(3);
        for _ in 0..500 {
            let segs = crate::test_support::random_segments(
                &mut rng,
                5,
                [-0.8, -0.8, 0.0],
                [0.8, 0.8, 1.0],
                0.3,
            );
            let radii = vec![0.063; 5];
            let mut brute = f64::INFINITY;
            for (c, (a, b)) in segs.iter().enumerate() {
                for o in 0..world.len() {
                    brute = brute.min(world.proximity(a, b, radii[c], ObstacleId(o)).distance);
                }
            }
            let hint = Some((
                rng.next_u64() as usize % 5,
                ObstacleId(rng.next_u64() as usize % 3),
            ));
            let got = world.closest_pair(&segs, &radii, hint).unwrap();
            assert_eq!(got.proximity.distance, brute);
        }
    }

    #[test]
    fn deep_penetration_falls_back_to_parry() {
        let world = World::new(&[cylinder("a", 0.0, 0.0)]).unwrap();
        // Axis segment crossing the cylinder off its axis: escape along +y.
        let p = world.proximity(
            &Vec3::new(-0.2, 0.01, 0.41),
            &Vec3::new(0.2, 0.013, 0.42),
            0.063,
            ObstacleId(0),
        );
        assert!(p.distance < -0.1 && p.distance > -0.11, "{p:?}");
        // Exactly through the axis: EPA degenerates; the bound keeps it a penetration.
        let p = world.proximity(
            &Vec3::new(-0.2, 0.0, 0.4),
            &Vec3::new(0.2, 0.0, 0.4),
            0.063,
            ObstacleId(0),
        );
        assert!(p.distance <= -0.063, "{p:?}");
    }

    #[test]
    fn deep_cases_agree_with_the_numeric_oracle() {
        let path = crate::test_support::reference_path("clearance_cases.json");
        let data: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let v = |x: &serde_json::Value| {
            Vec3::new(
                x[0].as_f64().unwrap(),
                x[1].as_f64().unwrap(),
                x[2].as_f64().unwrap(),
            )
        };
        let mut worst = 0.0_f64;
        let mut count = 0;
        for case in data["capsule_cylinder"].as_array().unwrap() {
            if case["exact"].as_bool().unwrap() {
                continue;
            }
            let (cap, cyl) = (&case["capsule"], &case["cylinder"]);
            let world = World::new(&[Obstacle {
                name: "c".into(),
                shape: ObstacleShape::Cylinder {
                    center: v(&cyl["center"]),
                    axis: v(&cyl["axis"]),
                    radius: cyl["radius"].as_f64().unwrap(),
                    height: 2.0 * cyl["half_height"].as_f64().unwrap(),
                },
            }])
            .unwrap();
            let p = world.proximity(
                &v(&cap["a"]),
                &v(&cap["b"]),
                cap["radius"].as_f64().unwrap(),
                ObstacleId(0),
            );
            let want = case["distance_numeric"].as_f64().unwrap();
            worst = worst.max((p.distance - want).abs());
            count += 1;
        }
        println!("deep capsule-cylinder cases: {count}, max |parry EPA - numeric oracle| = {worst:.2e} m");
        assert_eq!(count, 20);
        assert!(worst < 1e-5, "{worst}");
    }

    #[test]
    fn moving_obstacle_clearance_uses_its_pose_at_that_time() {
        let motion = Motion::Sine {
            axis: Vec3::new(0.0, 2.0, 0.0),
            amplitude: 0.1,
            period: 8.0,
            phase: 0.0,
        };
        let mut moving = World::new(&[cylinder("m", 0.3, 0.0)]).unwrap();
        moving.set_motion(ObstacleId(0), motion).unwrap();
        let (a, b) = (Vec3::new(0.5, -0.3, 0.4), Vec3::new(0.5, 0.3, 0.5));
        for t in [0.0, 1.0, 2.0, 3.3, 6.0] {
            moving.set_time(t);
            let y = 0.1 * (std::f64::consts::TAU * t / 8.0).sin();
            let fixed = World::new(&[cylinder("f", 0.3, y)]).unwrap();
            let pm = moving.proximity(&a, &b, 0.063, ObstacleId(0));
            let pf = fixed.proximity(&a, &b, 0.063, ObstacleId(0));
            assert_relative_eq!(pm.distance, pf.distance, epsilon = 1e-15);
            assert_relative_eq!(pm.point_on_obstacle, pf.point_on_obstacle, epsilon = 1e-15);
            let v_want = Vec3::new(
                0.0,
                0.1 * std::f64::consts::TAU / 8.0 * (std::f64::consts::TAU * t / 8.0).cos(),
                0.0,
            );
            assert_relative_eq!(moving.velocity(ObstacleId(0)), v_want, epsilon = 1e-15);
            // The rapier collider moved too (parry fallback path).
            let c = &moving.colliders[moving.handles[0]];
            assert_relative_eq!(from_glam(c.position().translation).y, y, epsilon = 1e-15);
        }
        assert!(moving
            .set_motion(
                ObstacleId(0),
                Motion::Sine {
                    axis: Vec3::y(),
                    amplitude: 0.1,
                    period: 0.0,
                    phase: 0.0
                }
            )
            .is_err());
    }

    #[test]
    fn box_obstacle_distance() {
        let b = Obstacle {
            name: "box".into(),
            shape: ObstacleShape::Box {
                center: Vec3::new(0.0, 0.0, 0.0),
                half_extents: Vec3::new(0.1, 0.2, 0.3),
                rotation: Rot3::identity(),
            },
        };
        let world = World::new(&[b]).unwrap();
        let p = world.proximity(
            &Vec3::new(0.5, -0.1, 0.0),
            &Vec3::new(0.5, 0.1, 0.0),
            0.05,
            ObstacleId(0),
        );
        assert_relative_eq!(p.distance, 0.5 - 0.1 - 0.05, epsilon = 1e-12);
        assert_relative_eq!(p.normal, Vec3::x(), epsilon = 1e-12);
    }
}
