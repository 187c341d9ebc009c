//! The obstacle scene's data: the obstacles, their rapier colliders and
//! placed geometry ([`super::shape::Placed`]), motions and canonical ranks.
//! The queries on it (closest pair, pairs below a limit) are in
//! [`super::query`], the BVH over the obstacles in [`super::broad_phase`].

use rapier3d_f64::geometry::{ColliderBuilder, ColliderHandle, ColliderSet};

use super::broad_phase::{beats, BroadPhase};
#[cfg(test)]
use super::convert::from_glam;
use super::convert::{pose_to_glam, to_glam};
use super::exact::Proximity;
use super::motion::Motion;
use super::shape::{finite, positive, unit_vector, GeometryError, ObstacleShape, Placed};
use crate::math::Vec3;

/// Typed index of an obstacle in a [`World`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ObstacleId(pub usize);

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

/// The scene: obstacles as parry shapes in a rapier collider set (used by the
/// parry fallback), plus their placed geometry used by the exact routines.
#[derive(Clone)]
pub struct World {
    obstacles: Vec<Obstacle>,
    pub(super) colliders: ColliderSet,
    pub(super) handles: Vec<ColliderHandle>,
    pub(super) placed: Vec<Placed>,
    /// BVH over the placed geometries' boxes (used above
    /// [`super::broad_phase::LINEAR_SCAN_MAX`] obstacles); refit it
    /// (`broad.refit(&placed)`) whenever they move.
    pub(super) broad: BroadPhase,
    /// Placed geometries at their spec positions (t = 0 offsets excluded).
    base_placed: Vec<Placed>,
    /// Motion of each obstacle.
    motions: Vec<Motion>,
    /// Velocity of each obstacle at `time` [m/s].
    velocities: Vec<Vec3>,
    /// Run time the geometries are placed at [s].
    time: f64,
    /// Collider poses at the spec positions.
    base_poses: Vec<parry3d_f64::math::Pose>,
    /// Canonical rank of each obstacle: its place when the obstacles are
    /// sorted by content (name, shape, motion). Exact distance ties are
    /// broken by it, so no answer depends on the list order.
    pub(super) ranks: Vec<u32>,
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World")
            .field("obstacles", &self.obstacles)
            .finish()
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
        Ok(Obstacle {
            name: self.name.clone(),
            shape: self.shape.validated(index)?,
        })
    }

    /// The rapier collider of obstacle `index` (its user data).
    fn collider(&self, index: usize) -> ColliderBuilder {
        let (shape, rotation, translation) = self.shape.collider();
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
        let placed: Vec<Placed> = obstacles.iter().map(|o| o.shape.placed()).collect();
        let broad = BroadPhase::new(&placed);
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
            base_placed: placed.clone(),
            placed,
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
                self.obstacles[i].shape.bits(&mut bits);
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

    /// Place every moving obstacle at run time `t` [s] (geometries, colliders and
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
            self.placed[i] = self.base_placed[i].translated(&d);
            if let Some(c) = self.colliders.get_mut(self.handles[i]) {
                let mut pose = self.base_poses[i];
                pose.translation += to_glam(&d);
                c.set_position(pose);
            }
        }
        self.broad.refit(&self.placed);
    }

    /// Obstacle `id`'s parry shape and its pose at the current time.
    pub(crate) fn collider_shape(
        &self,
        id: ObstacleId,
    ) -> (&dyn parry3d_f64::shape::Shape, &parry3d_f64::math::Pose) {
        let c = &self.colliders[self.handles[id.0]];
        (c.shape(), c.position())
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Rot3;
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

    /// `closest_pair_beating` folded over many configurations gives the
    /// smallest distance over all of them, for the linear scan (3
    /// obstacles) and the obstacle tree (9).
    #[test]
    fn closest_pair_beating_folds_to_the_minimum_over_configurations() {
        for n_obs in [3usize, 9] {
            let obstacles: Vec<Obstacle> = (0..n_obs)
                .map(|i| {
                    let a = i as f64 * std::f64::consts::TAU / n_obs as f64;
                    cylinder(&format!("c{i}"), 0.5 * a.cos(), 0.5 * a.sin())
                })
                .collect();
            let world = World::new(&obstacles).unwrap();
            let mut rng = crate::test_support::Lcg::new(7);
            for _ in 0..50 {
                let mut best = None;
                let mut brute = f64::INFINITY;
                for _ in 0..20 {
                    let segs = crate::test_support::random_segments(
                        &mut rng,
                        4,
                        [-0.8, -0.8, 0.0],
                        [0.8, 0.8, 1.0],
                        0.3,
                    );
                    let radii = vec![0.05; 4];
                    for (c, (a, b)) in segs.iter().enumerate() {
                        for o in 0..world.len() {
                            let d = world.proximity(a, b, radii[c], ObstacleId(o)).distance;
                            brute = brute.min(d);
                        }
                    }
                    best = world.closest_pair_beating(&segs, &radii, best);
                }
                assert_eq!(best.unwrap().proximity.distance, brute, "{n_obs} obstacles");
            }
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
