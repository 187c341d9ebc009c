//! Point-cloud obstacles: every point a ball of one radius (what a depth
//! camera sees, inflated by its noise), in a BVH of the balls.
//!
//! The distance to a capsule is the exact minimum over the points of the
//! closed-form point-segment distance minus both radii; the search of our
//! own BVH of the centres (`bvh.rs`: ordered depth-first, warm-started from
//! the point last found near the segment, pruned by a lower bound of the
//! distance to each node's box; a caller's limit passed down prunes the
//! rest) only visits nodes that can hold a closer point. Signed like a sphere: a point inside the capsule gives a negative
//! distance (minus the depth of its ball).
//!
//! Optional voxel down-sampling keeps one point per cubic voxel of edge
//! `voxel_m`: the centroid of the voxel's points, its radius grown by the
//! largest distance from the centroid to those points, so the down-sampled
//! balls still contain every original ball (a conservative cloud).
//!
//! Memory: 24 B per point, plus the BVH (4 B of leaf order per point and
//! one 96 B node (box and slab) per leaf or inner node, leaves of at most
//! 8 points) and
//! 8 B of ball radius per point when down-sampled; the measured figure is
//! in the README (the `shapes` benchmark prints it).

use std::collections::HashMap;
use std::sync::Arc;

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::shape::SharedShape;

use super::bvh::{Bvh, Prims, SearchStats, SegmentBound};
use super::{in_domain, positive, Collider, GeometryError, ObstacleShape, Outline, Placed};
use crate::geometry::convert::to_glam;
use crate::geometry::exact::{closest_points_segment_segment, Proximity};
use crate::math::{length_and_unit, Rot3, Vec3};

/// Largest number of points of one cloud.
pub const MAX_POINTS: usize = 5_000_000;
/// Margin [m] of the lower bounds against rounding.
const LB_MARGIN: f64 = 1e-12;
/// Most points in a BVH leaf.
const LEAF_POINTS: usize = 8;
/// Squared segment length [m^2] below which a segment is its first point
/// (as `closest_points_segment_segment`).
const DEGENERATE_SQ: f64 = 1e-30;

/// Why a cloud was refused.
#[derive(Debug, thiserror::Error, PartialEq, Eq, Clone)]
#[error("{field}[{element}]: {reason}")]
pub struct CloudError {
    /// `points`, `radius` or `voxel_m`.
    pub field: &'static str,
    /// Index of the offending entry (0 for a scalar).
    pub element: usize,
    /// What is wrong.
    pub reason: &'static str,
}

/// A point cloud [m]: ball centres, their radii, a BVH over the balls.
pub struct PointCloud {
    points: Vec<Vec3>,
    /// One radius per point after down-sampling, else empty (all `radius`).
    radii: Vec<f64>,
    radius: f64,
    /// The largest ball radius [m].
    max_radius: f64,
    /// The BVH of the ball centres.
    bvh: Bvh,
    /// Box around every ball [m].
    bounds: (Vec3, Vec3),
    /// Largest absolute centre coordinate [m] (the scale of the rounding
    /// margins).
    scale: f64,
    /// Warm starts (the nearest point last found near here).
    hints: super::mesh::HintTable,
}

impl std::fmt::Debug for PointCloud {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PointCloud")
            .field("points", &self.points.len())
            .field("radius", &self.radius)
            .finish()
    }
}

impl PartialEq for PointCloud {
    fn eq(&self, other: &Self) -> bool {
        self.points == other.points && self.radii == other.radii && self.radius == other.radius
    }
}

impl PointCloud {
    /// A checked cloud of balls of `radius` [m] at `points` [m], optionally
    /// down-sampled to voxels of edge `voxel_m` [m].
    ///
    /// # Errors
    /// [`CloudError`] naming the field (and point) at fault.
    pub fn new(points: Vec<Vec3>, radius: f64, voxel_m: Option<f64>) -> Result<Self, CloudError> {
        let bad = |field, element, reason| {
            Err(CloudError {
                field,
                element,
                reason,
            })
        };
        if points.is_empty() {
            return bad("points", 0, "a cloud needs at least one point");
        }
        if points.len() > MAX_POINTS {
            return bad("points", MAX_POINTS, "more than 5,000,000 points");
        }
        if let Some(i) = points.iter().position(|p| !in_domain(p)) {
            return bad("points", i, "must be finite, within +-1e6 [m]");
        }
        if !positive(radius) {
            return bad("radius", 0, "must be in [1e-9, 1e6] [m]");
        }
        let (points, radii) = match voxel_m {
            None => (points, Vec::new()),
            Some(v) if positive(v) => voxel_downsample(&points, radius, v),
            Some(_) => return bad("voxel_m", 0, "must be in [1e-9, 1e6] [m]"),
        };
        // Slab normals: the least principal axis of a node's points.
        let bvh = Bvh::build(Prims::Points(&points), LEAF_POINTS);
        let big = radii.iter().copied().fold(radius, f64::max);
        let lo = points
            .iter()
            .fold(Vec3::repeat(f64::INFINITY), |m, v| m.inf(v));
        let hi = points
            .iter()
            .fold(Vec3::repeat(f64::NEG_INFINITY), |m, v| m.sup(v));
        Ok(Self {
            points,
            radii,
            radius,
            max_radius: big,
            bvh,
            bounds: (lo.add_scalar(-big), hi.add_scalar(big)),
            scale: lo.amax().max(hi.amax()),
            hints: super::mesh::HintTable::new(),
        })
    }

    /// Ball centres [m].
    pub fn points(&self) -> &[Vec3] {
        &self.points
    }

    /// Radius of ball `i` [m].
    pub fn radius_of(&self, i: usize) -> f64 {
        self.radii.get(i).copied().unwrap_or(self.radius)
    }

    /// Heap bytes held (points, radii, BVH nodes and order).
    pub fn heap_bytes(&self) -> usize {
        self.points.capacity() * std::mem::size_of::<Vec3>()
            + self.radii.capacity() * 8
            + self.bvh.heap_bytes()
    }

    /// The answer for ball `i` (exact closed form).
    fn ball(&self, i: usize, a: &Vec3, b: &Vec3, radius: f64) -> Proximity {
        let c = self.points[i];
        let rc = self.radius_of(i);
        let (t, _, p, q) = closest_points_segment_segment(a, b, &c, &c);
        let (dist, normal) = length_and_unit(&(p - q)).unwrap_or((0.0, Vec3::z()));
        Proximity {
            distance: dist - radius - rc,
            point_on_link: p - normal * radius,
            point_on_obstacle: q + normal * rc,
            normal,
            link_param: t,
        }
    }

    /// Exact signed distance, witnesses and normal to the capsule a-b
    /// (`radius`) [m], in the cloud's frame.
    fn proximity(&self, a: &Vec3, b: &Vec3, radius: f64) -> Proximity {
        self.proximity_within(a, b, radius, f64::INFINITY, &mut SearchStats::default())
            // Unreachable: a cloud has at least one point.
            .unwrap_or_else(|| self.ball(0, a, b, radius))
    }

    /// [`PointCloud::proximity`] when its distance is at most `limit` [m];
    /// None when every ball is farther.
    pub(crate) fn proximity_within(
        &self,
        a: &Vec3,
        b: &Vec3,
        radius: f64,
        limit: f64,
        stats: &mut SearchStats,
    ) -> Option<Proximity> {
        let d = b - a;
        let len2 = d.norm_squared();
        // The distance of ball i as `ball` computes it, bit for bit
        // (closest_points_segment_segment with a point as second segment).
        let cost = |i: usize| {
            let c = &self.points[i];
            let s = if len2 <= DEGENERATE_SQ {
                0.0
            } else {
                (-d.dot(&(a - c)) / len2).clamp(0.0, 1.0)
            };
            ((a + d * s) - c).norm() - radius - self.radius_of(i)
        };
        let bound = SegmentBound::new(a, b, self.scale);
        let node_floor = radius + self.max_radius;
        let hint = self.hints.get(a, b) as usize;
        let start = (hint < self.points.len()).then(|| (hint as u32, cost(hint), ()));
        let before = *stats;
        stats.queries += 1;
        let found = self.bvh.nearest(
            |node, best| bound.lower_bound_above(node, best + node_floor) - node_floor,
            limit,
            start,
            |leaf, _| Some((cost(leaf as usize), ())),
            stats,
        );
        // Every primitive handed over is evaluated (the exact cost is
        // cheaper than any bound), and the warm start.
        stats.exact += stats.primitives - before.primitives + u32::from(start.is_some());
        super::bvh::record(&stats.since(&before));
        let (i, _, ()) = found?;
        self.hints.set(a, b, i);
        Some(self.ball(i as usize, a, b, radius))
    }
}

/// One ball per occupied voxel: the centroid, with a radius covering every
/// original ball of the voxel.
fn voxel_downsample(points: &[Vec3], radius: f64, voxel: f64) -> (Vec<Vec3>, Vec<f64>) {
    let mut cells: HashMap<[i64; 3], (Vec3, usize, usize)> = HashMap::new();
    let mut order = Vec::new();
    for (i, p) in points.iter().enumerate() {
        let key = [0, 1, 2].map(|k| (p[k] / voxel).floor() as i64);
        let e = cells.entry(key).or_insert_with(|| {
            order.push(key);
            (Vec3::zeros(), 0, i)
        });
        e.0 += p;
        e.1 += 1;
    }
    let mut centroid: HashMap<[i64; 3], (Vec3, f64)> = cells
        .iter()
        .map(|(k, (sum, n, _))| (*k, (sum / *n as f64, 0.0)))
        .collect();
    for p in points {
        let key = [0, 1, 2].map(|k| (p[k] / voxel).floor() as i64);
        let e = centroid
            .get_mut(&key)
            .expect("every point's voxel was counted");
        e.1 = e.1.max((p - e.0).norm());
    }
    order
        .iter()
        .map(|k| {
            let (c, spread) = centroid[k];
            (c, radius + spread)
        })
        .unzip()
}

/// A cloud placed in the world (moved by a translation).
#[derive(Clone, Debug)]
pub(crate) struct PlacedCloud {
    cloud: Arc<PointCloud>,
    shift: Vec3,
}

/// Checked cloud obstacle.
pub(super) fn validated(
    index: usize,
    cloud: &Arc<PointCloud>,
) -> Result<ObstacleShape, GeometryError> {
    if cloud.points.is_empty() {
        return Err(GeometryError::BadSize {
            index,
            what: "points",
        });
    }
    Ok(ObstacleShape::PointCloud {
        cloud: cloud.clone(),
    })
}

pub(super) fn placed(cloud: &Arc<PointCloud>) -> Placed {
    Placed::Cloud(PlacedCloud {
        cloud: cloud.clone(),
        shift: Vec3::zeros(),
    })
}

impl PlacedCloud {
    /// World box [m], padded.
    pub(crate) fn aabb(&self) -> Aabb {
        let (lo, hi) = self.cloud.bounds;
        let pad = Vec3::repeat(1e-9);
        Aabb::new(
            to_glam(&(lo + self.shift - pad)),
            to_glam(&(hi + self.shift + pad)),
        )
    }

    /// Exact signed distance to the capsule a_w-b_w (`radius`) [m].
    pub(crate) fn distance_capsule(&self, a_w: &Vec3, b_w: &Vec3, radius: f64) -> Proximity {
        let (a, b) = (a_w - self.shift, b_w - self.shift);
        let p = self.cloud.proximity(&a, &b, radius);
        self.to_world(p)
    }

    /// [`PlacedCloud::distance_capsule`] when the distance is at most
    /// `limit` [m]; None when it is above `limit`.
    pub(crate) fn distance_capsule_within(
        &self,
        a_w: &Vec3,
        b_w: &Vec3,
        radius: f64,
        limit: f64,
    ) -> Option<Proximity> {
        let (a, b) = (a_w - self.shift, b_w - self.shift);
        let mut stats = SearchStats::default();
        let p = self
            .cloud
            .proximity_within(&a, &b, radius, limit, &mut stats)?;
        Some(self.to_world(p))
    }

    /// A cloud-frame answer in the world frame.
    fn to_world(&self, p: Proximity) -> Proximity {
        Proximity {
            point_on_link: p.point_on_link + self.shift,
            point_on_obstacle: p.point_on_obstacle + self.shift,
            ..p
        }
    }

    /// Lower bound [m]: the capsule's distance to the cloud's box (or minus
    /// the radius and the largest ball's diameter when it enters the box).
    pub(crate) fn lower_bound_capsule(&self, a_w: &Vec3, b_w: &Vec3, radius: f64) -> f64 {
        let (lo, hi) = self.cloud.bounds;
        let node_lb = {
            // Gap between the segment's box and the cloud's box.
            let (lo, hi) = (lo + self.shift, hi + self.shift);
            let mut g2 = 0.0;
            for i in 0..3 {
                let (s_lo, s_hi) = (a_w[i].min(b_w[i]), a_w[i].max(b_w[i]));
                let gap = (lo[i] - s_hi).max(s_lo - hi[i]).max(0.0);
                g2 += gap * gap;
            }
            g2.sqrt()
        };
        let biggest = self
            .cloud
            .radii
            .iter()
            .copied()
            .fold(self.cloud.radius, f64::max);
        let margin = LB_MARGIN + 1e-11 * a_w.amax().max(b_w.amax()).max(hi.amax()).max(lo.amax());
        if node_lb > 0.0 {
            node_lb - radius - margin
        } else {
            -(radius + 2.0 * biggest) - margin
        }
    }

    /// Moved by `d` [m].
    pub(crate) fn translated(&self, d: &Vec3) -> Self {
        Self {
            cloud: self.cloud.clone(),
            shift: self.shift + d,
        }
    }
}

/// The rapier collider: the cloud's bounding box (no query uses it; the
/// exact routine above is complete, so the fallback never runs for a cloud).
pub(super) fn collider(cloud: &PointCloud) -> Collider {
    let (lo, hi) = cloud.bounds;
    let half = ((hi - lo) / 2.0).add_scalar(1e-9);
    (
        SharedShape::cuboid(half.x, half.y, half.z),
        Rot3::identity(),
        (lo + hi) / 2.0,
    )
}

/// Kind tag and parameters for the canonical order.
pub(super) fn bits(cloud: &PointCloud, put: &mut impl FnMut(u64, &[f64])) {
    put(5, &[cloud.radius]);
    for p in &cloud.points {
        put(5, p.as_slice());
    }
    put(5, &cloud.radii);
}

/// Ball around the cloud.
pub(super) fn bounding_ball(cloud: &PointCloud) -> (Vec3, f64) {
    let (lo, hi) = cloud.bounds;
    ((lo + hi) / 2.0, (hi - lo).norm() / 2.0)
}

/// Outline: the points with their radius.
pub(super) fn outline(cloud: &PointCloud) -> Outline {
    Outline::Points {
        points: cloud.points.clone(),
        radius: cloud.radius,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Lcg;

    /// N points of a Fibonacci lattice on the sphere (centre c, radius R).
    fn sphere_points(n: usize, c: &Vec3, r: f64) -> Vec<Vec3> {
        let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        (0..n)
            .map(|i| {
                let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
                let rho = (1.0 - z * z).sqrt();
                let th = golden * i as f64;
                c + Vec3::new(rho * th.cos(), rho * th.sin(), z) * r
            })
            .collect()
    }

    /// A cloud sampled on a sphere converges to the sphere: the largest
    /// error over random capsules outside falls with the point spacing h
    /// (about h^2 / (8 R) + h / 2 near a point's gap), below 0.1 mm at
    /// 100,000 points.
    #[test]
    fn cloud_on_a_sphere_converges_to_the_sphere() {
        let (c, r) = (Vec3::new(0.3, -0.1, 0.5), 0.2);
        let mut rng = Lcg::new(3);
        let caps: Vec<(Vec3, Vec3)> = (0..200)
            .map(|_| {
                let dir = Vec3::new(
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                )
                .normalize();
                let a = c + dir * rng.uniform(0.25, 0.6);
                let b = a + Vec3::new(
                    rng.uniform(-0.1, 0.1),
                    rng.uniform(-0.1, 0.1),
                    rng.uniform(-0.1, 0.1),
                );
                (a, b)
            })
            .collect();
        let mut last = f64::INFINITY;
        for n in [1_000, 10_000, 100_000] {
            let cloud = PointCloud::new(sphere_points(n, &c, r), 1e-9, None).unwrap();
            let placed = PlacedCloud {
                cloud: Arc::new(cloud),
                shift: Vec3::zeros(),
            };
            let mut worst = 0.0_f64;
            for (a, b) in &caps {
                let (_, _, p, _) = closest_points_segment_segment(a, b, &c, &c);
                let exact = (p - c).norm() - r - 0.01;
                if exact <= 0.0 {
                    continue;
                }
                let got = placed.distance_capsule(a, b, 0.01);
                // Points on the sphere: never closer than the sphere.
                assert!(
                    got.distance >= exact - 1e-8 - 1e-12,
                    "{} < {exact}",
                    got.distance
                );
                assert!(placed.lower_bound_capsule(a, b, 0.01) <= got.distance);
                worst = worst.max(got.distance - exact);
            }
            println!("cloud of {n} points on a sphere: max error {worst:.2e} m");
            assert!(worst < last / 3.0, "{worst} after {last}");
            last = worst;
        }
        assert!(last < 1e-4, "{last}");
    }

    #[test]
    fn voxel_downsampling_keeps_every_ball_covered() {
        let mut rng = Lcg::new(1);
        let pts: Vec<Vec3> = (0..5000)
            .map(|_| {
                Vec3::new(
                    rng.uniform(0.0, 0.5),
                    rng.uniform(0.0, 0.5),
                    rng.uniform(0.0, 0.1),
                )
            })
            .collect();
        let full = PointCloud::new(pts.clone(), 0.005, None).unwrap();
        let coarse = PointCloud::new(pts, 0.005, Some(0.05)).unwrap();
        assert!(coarse.points().len() <= 200, "{}", coarse.points().len());
        for _ in 0..200 {
            let a = Vec3::new(
                rng.uniform(-0.2, 0.7),
                rng.uniform(-0.2, 0.7),
                rng.uniform(0.12, 0.4),
            );
            let b = a + Vec3::new(0.05, 0.0, 0.02);
            // Conservative: the down-sampled cloud is never farther.
            assert!(
                coarse.proximity(&a, &b, 0.01).distance
                    <= full.proximity(&a, &b, 0.01).distance + 1e-12
            );
        }
    }

    #[test]
    fn bad_clouds_name_the_field() {
        assert_eq!(
            PointCloud::new(vec![], 0.01, None).unwrap_err().field,
            "points"
        );
        let e =
            PointCloud::new(vec![Vec3::zeros(), Vec3::repeat(f64::NAN)], 0.01, None).unwrap_err();
        assert_eq!((e.field, e.element), ("points", 1));
        assert_eq!(
            PointCloud::new(vec![Vec3::zeros()], 0.0, None)
                .unwrap_err()
                .field,
            "radius"
        );
        assert_eq!(
            PointCloud::new(vec![Vec3::zeros()], 0.1, Some(-1.0))
                .unwrap_err()
                .field,
            "voxel_m"
        );
    }
}
