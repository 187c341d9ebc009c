//! Triangle-mesh obstacles (and convex hulls of point sets, which are
//! closed meshes): exact capsule-mesh distance over a BVH of the triangles.
//!
//! The distance between the link's axis segment and one triangle is closed
//! form: zero where the segment crosses the triangle, otherwise the least of
//! the two endpoint-triangle distances (Ericson, *Real-Time Collision
//! Detection*, 5.1.5) and the three segment-edge distances (5.1.9). The
//! nearest triangle is found by the ordered depth-first search of our own
//! [`Bvh`] (see `bvh.rs` for why not parry's), warm-started from the
//! triangle last found near the segment and pruned by a lower bound of the
//! distance to each node's box and then to each triangle: the answer is
//! the exact minimum over all triangles. A caller that only needs an answer
//! below a limit (the closest pair of a scene) passes it down
//! ([`PlacedMesh::distance_capsule_within`]), which prunes the rest.
//!
//! Sign. A **closed** mesh (every edge shared by exactly two triangles that
//! run it in opposite directions, counter-clockwise seen from outside) has an
//! inside: where the axis segment is inside, the signed distance is minus the
//! distance from the axis to its nearest surface point, minus the link
//! radius (the penetration depth by the nearest surface point), and the
//! normal points from the axis towards that surface point (moving the link
//! along it reduces the depth). For a ball (a zero-length axis) this is the
//! exact penetration depth; for a longer axis it is the depth of its
//! shallowest point, which is less than the depth parry's EPA gives a convex
//! primitive when the axis is not parallel to the nearest face. Inside or outside is decided by the
//! angle-weighted pseudo-normal of the nearest feature (face, edge or vertex;
//! Baerentzen and Aanaes 2005), exact for closed manifold meshes. Where the
//! axis crosses the surface the distance is minus the link radius and the
//! normal the crossed face's outward normal (a way out, not a gradient:
//! the distance is flat there). An
//! **open** mesh is a surface without an inside: the distance is the
//! unsigned axis-surface distance minus the link radius (so >= -radius).
//! A closed mesh wound inside out (negative volume) is turned around.

use std::sync::Arc;

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::shape::SharedShape;

use super::bvh::{Bvh, Prims, SearchStats, SegmentBound};
use super::{finite, in_domain, Collider, GeometryError, ObstacleShape, Outline, Placed};
use crate::geometry::convert::to_glam;
use crate::geometry::exact::{closest_points_segment_segment, Core, Proximity};
use crate::math::{length_and_unit, Mat3, Rot3, Vec3};

/// Largest number of triangles of one mesh.
pub const MAX_TRIANGLES: usize = 2_000_000;
/// Smallest triangle area [m^2] relative to its longest edge squared
/// (below: degenerate, refused).
const MIN_SHAPE_RATIO: f64 = 1e-12;
/// Smallest triangle height [m] (twice its area over its longest edge;
/// below: a sliver, refused as degenerate): 1 nm, far below any modelled
/// surface detail and far above rounding at the coordinates' +-1e6 m.
pub const MIN_TRIANGLE_HEIGHT_M: f64 = 1e-9;
/// Margin [m] of the lower bounds against rounding.
const LB_MARGIN: f64 = 1e-12;
/// Most triangles in a BVH leaf.
const LEAF_TRIANGLES: usize = 4;

/// Why a mesh was refused; `field` is `vertices` or `triangles`, `element`
/// the offending entry.
#[derive(Debug, thiserror::Error, PartialEq, Eq, Clone)]
#[error("{field}[{element}]: {reason}")]
pub struct MeshError {
    /// `vertices` or `triangles`.
    pub field: &'static str,
    /// Index of the offending entry.
    pub element: usize,
    /// What is wrong.
    pub reason: &'static str,
}

/// The nearest feature of a triangle: its face, edge k (v_k to v_k+1) or
/// vertex k.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Feature {
    /// The interior of the face.
    Face,
    /// Edge k from vertex k to vertex (k + 1) % 3.
    Edge(u8),
    /// Vertex k.
    Vertex(u8),
}

/// A triangle mesh in its own frame [m], with its BVH and pseudo-normals.
pub struct TriMesh {
    vertices: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    closed: bool,
    bvh: Bvh,
    /// Outward unit normal of each face.
    face_normals: Vec<Vec3>,
    /// Pseudo-normal of each triangle's edges (sum of the two faces').
    edge_normals: Vec<[Vec3; 3]>,
    /// Angle-weighted pseudo-normal of each vertex.
    vertex_normals: Vec<Vec3>,
    /// Box around every vertex (lower, upper) [m].
    bounds: (Vec3, Vec3),
    /// Largest absolute vertex coordinate [m] (the scale of the rounding
    /// margins).
    scale: f64,
    /// Warm starts: the nearest triangle last found for a segment whose
    /// midpoint fell in the same 2 cm cell (a direct-mapped table).
    hints: HintTable,
}

/// Cell edge [m] of the warm-start table.
const HINT_CELL_M: f64 = 0.02;

/// A direct-mapped table of warm starts (an index per cell of the segment
/// midpoint). Only an initial upper bound for the exact search: a stale or
/// racing entry costs time, never exactness (the search still returns the
/// minimum; an exact tie with the hinted entry keeps the hinted one).
pub(crate) struct HintTable(Box<[std::sync::atomic::AtomicU32]>);

impl HintTable {
    pub(crate) fn new() -> Self {
        Self(
            (0..1024)
                .map(|_| std::sync::atomic::AtomicU32::new(u32::MAX))
                .collect(),
        )
    }

    fn slot(&self, s0: &Vec3, s1: &Vec3) -> usize {
        let mid = (s0 + s1) / (2.0 * HINT_CELL_M);
        let h = mid.iter().fold(0u64, |h, x| {
            (h ^ (x.floor() as i64 as u64)).wrapping_mul(0x9e37_79b9_7f4a_7c15)
        });
        (h >> 54) as usize & (self.0.len() - 1)
    }

    pub(crate) fn get(&self, s0: &Vec3, s1: &Vec3) -> u32 {
        self.0[self.slot(s0, s1)].load(std::sync::atomic::Ordering::Relaxed)
    }

    pub(crate) fn set(&self, s0: &Vec3, s1: &Vec3, value: u32) {
        self.0[self.slot(s0, s1)].store(value, std::sync::atomic::Ordering::Relaxed);
    }
}

impl std::fmt::Debug for TriMesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TriMesh")
            .field("vertices", &self.vertices.len())
            .field("triangles", &self.triangles.len())
            .field("closed", &self.closed)
            .finish()
    }
}

impl PartialEq for TriMesh {
    fn eq(&self, other: &Self) -> bool {
        self.vertices == other.vertices && self.triangles == other.triangles
    }
}

/// Reach [m] of a [`NearList`] above the distance it was filled at: the
/// list lasts while its segment moves less than the reach (minus how much
/// nearer the nearest triangle came).
/// (Measured on the `shapes` bench's warm mesh step: 0.2-1 mm with 64
/// triangles are about even; 16 triangles refill too often.)
pub(crate) const NEAR_LIST_REACH_M: f64 = 0.0005;
/// Most triangles of a [`NearList`] (the nearest kept; the rest bound is
/// then the first one left out).
pub(crate) const NEAR_LIST_CAPACITY: usize = 64;

/// A caller's scratch for one (segment, mesh) pair across calls
/// ([`TriMesh::nearest_listed`]): the triangles within a reach of the
/// nearest one when the segment was at s0-s1, and a lower bound `rest` [m]
/// of every other triangle's distance from it then.
#[derive(Clone, Debug, Default)]
pub(crate) struct NearList {
    /// The mesh it belongs to (its address; 0: empty).
    mesh: usize,
    s0: Vec3,
    s1: Vec3,
    rest: f64,
    /// The listed triangles and their distances from s0-s1 then [m],
    /// nearest first.
    near: Vec<(f64, u32)>,
}

impl NearList {
    /// Forgets the list (the mesh moved, or another caller's world).
    pub(crate) fn clear(&mut self) {
        self.mesh = 0;
    }
}

/// The least distance offered so far and the triangle holding it, as the
/// tree search chooses among ties: the hinted triangle if it ties, else
/// unknown (the search order decides).
struct Least {
    hint: u32,
    cost: f64,
    best: u32,
    ties: u32,
    hint_ties: bool,
}

impl Least {
    fn new(hint: u32) -> Self {
        Self {
            hint,
            cost: f64::INFINITY,
            best: u32::MAX,
            ties: 0,
            hint_ties: false,
        }
    }

    fn cost(&self) -> f64 {
        self.cost
    }

    #[inline]
    fn offer(&mut self, k: u32, cost: f64) {
        if cost < self.cost {
            (self.cost, self.best, self.ties, self.hint_ties) = (cost, k, 1, k == self.hint);
        } else if cost == self.cost {
            self.ties += 1;
            if k == self.hint {
                (self.best, self.hint_ties) = (k, true);
            }
        }
    }

    /// The triangle the tree search would return, when it is known.
    fn unique(&self) -> Option<u32> {
        (self.best != u32::MAX && (self.ties == 1 || self.hint_ties)).then_some(self.best)
    }
}

/// An exact closest pair between a segment and a triangle.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SegTri {
    /// Squared distance [m^2].
    pub(crate) dist2: f64,
    /// Parameter of the point on the segment, a + t (b - a).
    pub(crate) t: f64,
    /// The point on the segment [m].
    pub(crate) p: Vec3,
    /// The point on the triangle [m].
    pub(crate) q: Vec3,
    /// The triangle's feature holding `q`.
    pub(crate) feature: Feature,
}

/// Closest point of the triangle (a, b, c) to `p` and its feature
/// (Ericson, Real-Time Collision Detection 5.1.5).
pub(crate) fn closest_point_triangle(p: &Vec3, a: &Vec3, b: &Vec3, c: &Vec3) -> (Vec3, Feature) {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return (*a, Feature::Vertex(0));
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return (*b, Feature::Vertex(1));
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (a + ab * v, Feature::Edge(0));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return (*c, Feature::Vertex(2));
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (a + ac * w, Feature::Edge(2));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (b + (c - b) * w, Feature::Edge(1));
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    (a + ab * v + ac * w, Feature::Face)
}

/// Exact closest points between the segment s0-s1 and the triangle
/// `tri` [m]: closed form (crossing test, endpoint-face, segment-edge).
pub(crate) fn closest_segment_triangle(s0: &Vec3, s1: &Vec3, tri: &[Vec3; 3]) -> SegTri {
    let [v0, v1, v2] = tri;
    let d = s1 - s0;
    let n = (v1 - v0).cross(&(v2 - v0));
    let (da, db) = (n.dot(&(s0 - v0)), n.dot(&(s1 - v0)));
    if (da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0) {
        // The segment crosses the plane: does it cross inside the triangle?
        let t = da / (da - db);
        let x = s0 + d * t;
        let inside = (0..3).all(|k| {
            let (e0, e1) = (&tri[k], &tri[(k + 1) % 3]);
            (e1 - e0).cross(&(x - e0)).dot(&n) >= 0.0
        });
        if inside {
            return SegTri {
                dist2: 0.0,
                t,
                p: x,
                q: x,
                feature: Feature::Face,
            };
        }
    }
    let mut best = {
        let (q, feature) = closest_point_triangle(s0, v0, v1, v2);
        SegTri {
            dist2: (s0 - q).norm_squared(),
            t: 0.0,
            p: *s0,
            q,
            feature,
        }
    };
    let (q, feature) = closest_point_triangle(s1, v0, v1, v2);
    let dist2 = (s1 - q).norm_squared();
    if dist2 < best.dist2 {
        best = SegTri {
            dist2,
            t: 1.0,
            p: *s1,
            q,
            feature,
        };
    }
    for k in 0..3 {
        let (e0, e1) = (&tri[k], &tri[(k + 1) % 3]);
        let (s, u, p, q) = closest_points_segment_segment(s0, s1, e0, e1);
        let dist2 = (p - q).norm_squared();
        if dist2 < best.dist2 {
            let feature = if u <= 0.0 {
                Feature::Vertex(k as u8)
            } else if u >= 1.0 {
                Feature::Vertex(((k + 1) % 3) as u8)
            } else {
                Feature::Edge(k as u8)
            };
            best = SegTri {
                dist2,
                t: s,
                p,
                q,
                feature,
            };
        }
    }
    best
}

/// A lower bound [m] of the distance from the segment s0-s1 to the
/// triangle `tri`, tight to second order for a triangle facing the
/// segment (where the box and plane bounds are not): with p the segment's
/// point nearest the centroid c and u = (p - c) / |p - c|, every segment
/// point x has u . (x - c) >= |p - c| (p is optimal, so (x - p) . (p - c) >= 0)
/// and every triangle point y has u . (y - c) <= max_k u . (v_k - c); the
/// projection on u is 1-Lipschitz, so the distance is at least the
/// difference. Minus a rounding margin; minus infinity when p = c.
#[inline]
pub(crate) fn support_lower_bound(s0: &Vec3, s1: &Vec3, tri: &[Vec3; 3]) -> f64 {
    let c = (tri[0] + tri[1] + tri[2]) / 3.0;
    let d = s1 - s0;
    let len2 = d.norm_squared();
    let t = if len2 > 0.0 {
        ((c - s0).dot(&d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let w = s0 + d * t - c;
    let dist = w.norm();
    if dist <= 0.0 {
        return f64::NEG_INFINITY;
    }
    let support = tri
        .iter()
        .map(|v| (v - c).dot(&w))
        .fold(f64::NEG_INFINITY, f64::max)
        / dist;
    let scale = c.amax().max(s0.amax()).max(s1.amax());
    dist - support - LB_MARGIN - 1e-14 * scale
}

/// `triangles` without the repeats of an earlier one (the same indices in
/// the same cyclic order: a face and its reverse are both kept).
fn without_repeats(mut triangles: Vec<[u32; 3]>) -> Vec<[u32; 3]> {
    let mut seen = std::collections::HashSet::with_capacity(triangles.len());
    triangles.retain(|&[a, b, c]| {
        let key = if a <= b && a <= c {
            [a, b, c]
        } else if b <= c {
            [b, c, a]
        } else {
            [c, a, b]
        };
        seen.insert(key)
    });
    triangles
}

impl TriMesh {
    /// A checked mesh: at least one triangle, finite vertices within
    /// +-1e6 m, indices in range, no degenerate triangle (its area below
    /// 1e-12 of its longest edge squared, or its height below
    /// [`MIN_TRIANGLE_HEIGHT_M`]). A triangle that repeats an earlier one
    /// (the same vertex indices in the same cyclic order, so the same
    /// oriented face) is dropped: it adds no surface, and thousands of
    /// copies would only cost time.
    ///
    /// # Errors
    /// [`MeshError`] naming the offending vertex or triangle.
    pub fn new(vertices: Vec<Vec3>, mut triangles: Vec<[u32; 3]>) -> Result<Self, MeshError> {
        let bad = |field, element, reason| {
            Err(MeshError {
                field,
                element,
                reason,
            })
        };
        if triangles.is_empty() {
            return bad("triangles", 0, "a mesh needs at least one triangle");
        }
        if triangles.len() > MAX_TRIANGLES {
            return bad("triangles", MAX_TRIANGLES, "more than 2,000,000 triangles");
        }
        if let Some(i) = vertices.iter().position(|v| !in_domain(v)) {
            return bad("vertices", i, "must be finite, within +-1e6 [m]");
        }
        for (k, t) in triangles.iter().enumerate() {
            if t.iter().any(|&i| i as usize >= vertices.len()) {
                return bad("triangles", k, "vertex index out of range");
            }
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            let longest = (b - a)
                .norm_squared()
                .max((c - b).norm_squared())
                .max((a - c).norm_squared());
            let area2 = (b - a).cross(&(c - a)).norm();
            // NaN-safe: a NaN area is refused too.
            if area2.is_nan() || area2 <= MIN_SHAPE_RATIO * longest {
                return bad("triangles", k, "degenerate triangle (no area)");
            }
            if area2 < MIN_TRIANGLE_HEIGHT_M * longest.sqrt() {
                return bad(
                    "triangles",
                    k,
                    "degenerate triangle (a sliver: its height is below 1e-9 m)",
                );
            }
        }
        triangles = without_repeats(triangles);
        let (edges, closed) = edge_runs(&triangles);
        let flipped = closed && signed_volume(&vertices, &triangles) < 0.0;
        if flipped {
            for t in &mut triangles {
                t.swap(1, 2);
            }
        }
        let face_normals: Vec<Vec3> = triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| vertices[i as usize]);
                (b - a).cross(&(c - a)).normalize()
            })
            .collect();
        let (edge_normals, vertex_normals) =
            pseudo_normals(&vertices, &triangles, &face_normals, &edges, flipped);
        // Slab normals: area-weighted face normals summed over a node.
        let area_normals: Vec<[f64; 3]> = triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| vertices[i as usize]);
                let n = (b - a).cross(&(c - a));
                [n.x, n.y, n.z]
            })
            .collect();
        let bvh = Bvh::build(
            Prims::Triangles {
                vertices: &vertices,
                triangles: &triangles,
                area_normals: &area_normals,
            },
            LEAF_TRIANGLES,
        );
        let lo = vertices
            .iter()
            .fold(Vec3::repeat(f64::INFINITY), |m, v| m.inf(v));
        let hi = vertices
            .iter()
            .fold(Vec3::repeat(f64::NEG_INFINITY), |m, v| m.sup(v));
        Ok(Self {
            vertices,
            triangles,
            closed,
            bvh,
            face_normals,
            edge_normals,
            vertex_normals,
            bounds: (lo, hi),
            scale: lo.amax().max(hi.amax()),
            hints: HintTable::new(),
        })
    }

    /// The closed convex hull of `points` [m] as a mesh, or `None` when
    /// the points are fewer than four, not finite or flat.
    pub fn convex_hull(points: &[Vec3]) -> Option<Self> {
        let hull = crate::geometry::hull::convex_hull(points)?;
        Self::new(hull.vertices, hull.triangles).ok()
    }

    /// Vertices in the mesh frame [m].
    pub fn vertices(&self) -> &[Vec3] {
        &self.vertices
    }

    /// Triangles (vertex indices, counter-clockwise seen from outside when
    /// closed).
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// True when the mesh is closed (it has an inside, distances are signed).
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    fn triangle(&self, k: usize) -> [Vec3; 3] {
        self.triangles[k].map(|i| self.vertices[i as usize])
    }

    /// The pseudo-normal of a triangle's feature.
    fn pseudo_normal(&self, k: usize, feature: Feature) -> Vec3 {
        match feature {
            Feature::Face => self.face_normals[k],
            Feature::Edge(e) => self.edge_normals[k][e as usize],
            Feature::Vertex(v) => self.vertex_normals[self.triangles[k][v as usize] as usize],
        }
    }

    /// The nearest triangle to the segment s0-s1 (mesh frame) and its
    /// closest points, exact.
    pub(crate) fn nearest(&self, s0: &Vec3, s1: &Vec3) -> (usize, SegTri) {
        self.nearest_within(s0, s1, f64::INFINITY, &mut SearchStats::default())
            // Unreachable: a mesh has at least one triangle and every
            // distance is below infinity.
            .unwrap_or_else(|| (0, closest_segment_triangle(s0, s1, &self.triangle(0))))
    }

    /// The nearest triangle to the segment s0-s1 (mesh frame) and its
    /// closest points, exact, when its distance is at most `limit` [m];
    /// None when every triangle is farther. Warm-started from the triangle
    /// last found near here.
    pub(crate) fn nearest_within(
        &self,
        s0: &Vec3,
        s1: &Vec3,
        limit: f64,
        stats: &mut SearchStats,
    ) -> Option<(usize, SegTri)> {
        let before = *stats;
        stats.queries += 1;
        let bound = SegmentBound::new(s0, s1, self.scale);
        let hint = self.hints.get(s0, s1) as usize;
        let exact = std::cell::Cell::new(0u32);
        let start = (hint < self.triangles.len()).then(|| {
            exact.set(1);
            let st = closest_segment_triangle(s0, s1, &self.triangle(hint));
            (hint as u32, st.dist2.sqrt(), st)
        });
        let found = self.bvh.nearest(
            |node, best| bound.lower_bound_above(node, best),
            limit,
            start,
            |leaf, best| {
                let st = self.closest_unless_beyond(leaf as usize, s0, s1, best)?;
                exact.set(exact.get() + 1);
                Some((st.dist2.sqrt(), st))
            },
            stats,
        );
        stats.exact += exact.get();
        super::bvh::record(&stats.since(&before));
        let (k, _, st) = found?;
        self.hints.set(s0, s1, k);
        Some((k as usize, st))
    }

    /// The closest points of triangle k to the segment s0-s1, or None when
    /// a cheap bound shows the triangle farther than `cut` [m]: its plane
    /// (when the segment does not cross it), then the support bound.
    #[inline]
    fn closest_unless_beyond(&self, k: usize, s0: &Vec3, s1: &Vec3, cut: f64) -> Option<SegTri> {
        let tri = self.triangle(k);
        let n = &self.face_normals[k];
        let (da, db) = (n.dot(&(s0 - tri[0])), n.dot(&(s1 - tri[0])));
        if da * db > 0.0 && da.abs().min(db.abs()) - LB_MARGIN > cut {
            return None;
        }
        if support_lower_bound(s0, s1, &tri) > cut {
            return None;
        }
        Some(closest_segment_triangle(s0, s1, &tri))
    }

    /// [`TriMesh::nearest_within`], the same answer, with the caller's
    /// [`NearList`] for this segment's pair (temporal coherence): while the
    /// segment has moved less than the list's reach allows, the nearest
    /// triangle is provably in the list, and only the list is evaluated;
    /// otherwise one search up to a reach above the nearest refills it.
    pub(crate) fn nearest_listed(
        &self,
        s0: &Vec3,
        s1: &Vec3,
        limit: f64,
        list: &mut NearList,
        stats: &mut SearchStats,
    ) -> Option<(usize, SegTri)> {
        let me = self as *const Self as usize;
        if !(finite(s0) && finite(s1)) || limit.is_nan() {
            list.mesh = 0;
            return self.nearest_within(s0, s1, limit, stats);
        }
        let hint = self.hints.get(s0, s1);
        // Rounding of the distances at both ends and of the displacement.
        let margin = 2.0 * (LB_MARGIN + 1e-14 * self.scale.max(s0.amax()).max(s1.amax()));
        if list.mesh == me {
            let moved = (s0 - list.s0).norm().max((s1 - list.s1).norm());
            // Every triangle outside the list is at least this far now
            // (the distance is 1-Lipschitz in the larger end displacement).
            let rest = list.rest - moved - margin;
            let mut least = Least::new(hint);
            let (mut seen, mut exact) = (0, 0);
            // Each listed distance (or lower bound) moves to s0-s1: the
            // exact distance where one is computed, else the bound less
            // `moved` (and half the margin for this step's rounding).
            let shift = moved + 0.5 * margin;
            for entry in &mut list.near {
                let cut = least.cost().min(rest);
                if entry.0 - moved - margin > cut {
                    entry.0 -= shift;
                    continue;
                }
                seen += 1;
                match self.closest_unless_beyond(entry.1 as usize, s0, s1, cut) {
                    Some(st) => {
                        exact += 1;
                        entry.0 = st.dist2.sqrt();
                        least.offer(entry.1, entry.0);
                    }
                    None => entry.0 -= shift,
                }
            }
            list.rest -= shift;
            (list.s0, list.s1) = (*s0, *s1);
            // Nearest first again (nearly sorted: insertion sort).
            for i in 1..list.near.len() {
                let mut j = i;
                while j > 0 && list.near[j - 1].0 > list.near[j].0 {
                    list.near.swap(j - 1, j);
                    j -= 1;
                }
            }
            let listed = SearchStats {
                queries: 1,
                primitives: seen,
                exact,
                listed: 1,
                ..SearchStats::default()
            };
            stats.add(&listed);
            super::bvh::record(&listed);
            if least.cost() < rest {
                // The nearest triangle is in the list (ties: the tree's
                // choice is known only when the hint is among them).
                let Some(k) = least.unique() else {
                    return self.nearest_within(s0, s1, limit, stats);
                };
                if least.cost() > limit {
                    return None;
                }
                self.hints.set(s0, s1, k);
                return Some((k as usize, self.closest(k as usize, s0, s1)));
            }
            if rest > limit {
                // Every triangle is farther than the limit.
                return None;
            }
        }
        self.refill(s0, s1, limit, hint, list, stats)
    }

    /// The search of [`TriMesh::nearest_listed`] that refills the list:
    /// every triangle within the reach of the hint's distance (or of the
    /// limit, if less; or of the nearest, without either), the nearest
    /// [`NEAR_LIST_CAPACITY`] of them kept.
    fn refill(
        &self,
        s0: &Vec3,
        s1: &Vec3,
        limit: f64,
        hint: u32,
        list: &mut NearList,
        stats: &mut SearchStats,
    ) -> Option<(usize, SegTri)> {
        list.mesh = 0;
        let hinted = (hint as usize) < self.triangles.len();
        let hint_cost = if hinted {
            self.closest(hint as usize, s0, s1).dist2.sqrt()
        } else {
            f64::INFINITY
        };
        let mut base = hint_cost.min(limit);
        // Without a hint or a limit: the nearest first (the answer), then
        // the list around it.
        let mut first = None;
        if !base.is_finite() {
            let found = self.nearest_within(s0, s1, limit, stats)?;
            base = found.1.dist2.sqrt();
            first = Some(found);
        }
        let reach = base + NEAR_LIST_REACH_M;
        if !reach.is_finite() {
            return self.nearest_within(s0, s1, limit, stats);
        }
        let before = *stats;
        stats.queries += 1;
        let bound = SegmentBound::new(s0, s1, self.scale);
        list.near.clear();
        if hinted && hint_cost <= reach {
            list.near.push((hint_cost, hint));
        }
        let mut exact = u32::from(hinted);
        self.bvh.nearest(
            |node, best| bound.lower_bound_above(node, best),
            reach,
            None,
            |leaf, _| {
                if leaf != hint {
                    if let Some(st) = self.closest_unless_beyond(leaf as usize, s0, s1, reach) {
                        exact += 1;
                        let cost = st.dist2.sqrt();
                        if cost <= reach {
                            list.near.push((cost, leaf));
                        }
                    }
                }
                None::<(f64, ())>
            },
            stats,
        );
        stats.exact += exact;
        super::bvh::record(&stats.since(&before));
        // Nearest first (then by index, for a deterministic list).
        list.near
            .sort_unstable_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        let cap = NEAR_LIST_CAPACITY;
        list.rest = list.near.get(cap).map_or(reach, |f| f.0.min(reach));
        // (A tie at the minimum cut here reads as a tie still: cap >= 2.)
        list.near.truncate(cap);
        (list.s0, list.s1, list.mesh) = (*s0, *s1, self as *const Self as usize);
        if first.is_some() {
            return first;
        }
        // Every triangle within `reach` was found, the nearest among them.
        let mut least = Least::new(hint);
        for &(cost, k) in &list.near {
            least.offer(k, cost);
        }
        if least.cost() > limit {
            return None;
        }
        let Some(k) = least.unique() else {
            return self.nearest_within(s0, s1, limit, stats);
        };
        self.hints.set(s0, s1, k);
        Some((k as usize, self.closest(k as usize, s0, s1)))
    }

    /// The closest points of triangle k to the segment s0-s1.
    fn closest(&self, k: usize, s0: &Vec3, s1: &Vec3) -> SegTri {
        closest_segment_triangle(s0, s1, &self.triangle(k))
    }

    /// Signed distance, witnesses and normal to the capsule with axis
    /// s0-s1 and `radius` [m], in the mesh frame (see the module docs).
    pub(crate) fn proximity(&self, s0: &Vec3, s1: &Vec3, radius: f64) -> Proximity {
        let (k, st) = self.nearest(s0, s1);
        self.signed(k, &st, s0, radius)
    }

    /// [`TriMesh::proximity`] when its distance is at most `limit` [m];
    /// None only when it is certainly above `limit`. The search for the
    /// nearest surface point stops at the axis distance limit + radius
    /// (an outside axis farther away is farther than `limit`); when it
    /// finds nothing there, the axis is wholly outside (an open mesh, or a
    /// segment box apart from the mesh's: None) or possibly wholly inside
    /// (then the full search decides the sign).
    pub(crate) fn proximity_within(
        &self,
        s0: &Vec3,
        s1: &Vec3,
        radius: f64,
        limit: f64,
        list: Option<&mut NearList>,
        stats: &mut SearchStats,
    ) -> Option<Proximity> {
        let axis_limit = limit + radius;
        // Room for the rounding of the sums (never prunes an answer that
        // would compare <= limit).
        let axis_limit = axis_limit + LB_MARGIN + 1e-15 * axis_limit.abs();
        if axis_limit.is_nan() || axis_limit < 0.0 {
            // Only an axis inside a closed mesh can be that close.
            return self.closed.then(|| self.proximity(s0, s1, radius));
        }
        let nearest = match list {
            Some(list) => self.nearest_listed(s0, s1, axis_limit, list, stats),
            None => self.nearest_within(s0, s1, axis_limit, stats),
        };
        if let Some((k, st)) = nearest {
            return Some(self.signed(k, &st, s0, radius));
        }
        if !self.closed || !segment_meets_box(s0, s1, &self.bounds) {
            return None;
        }
        // No surface within axis_limit >= 0 of the axis: it is wholly
        // outside or wholly inside, as s0 is; outside when a ray from s0
        // meets no triangle (a closed surface around s0 meets every ray).
        let before = *stats;
        let outside = self.ray_escapes(s0, stats);
        super::bvh::record(&stats.since(&before));
        if outside {
            return None;
        }
        stats.full_searches += 1;
        super::bvh::record(&SearchStats {
            full_searches: 1,
            ..SearchStats::default()
        });
        Some(self.proximity(s0, s1, radius))
    }

    /// True when one of the six axis rays from `p` (mesh frame [m]) meets
    /// no triangle's box, so `p` is outside a closed mesh (a conservative
    /// test: false says nothing).
    fn ray_escapes(&self, p: &Vec3, stats: &mut SearchStats) -> bool {
        if !finite(p) {
            return false;
        }
        let p = [p.x, p.y, p.z];
        (0..6).any(|d| self.bvh.axis_ray_misses(&p, d % 3, d < 3, stats))
    }

    /// The signed answer for the nearest triangle k and its closest points
    /// to the axis s0-s1.
    fn signed(&self, k: usize, st: &SegTri, s0: &Vec3, radius: f64) -> Proximity {
        // The length from the difference itself: dist2 underflows for
        // separations below 1e-154 m, and dividing by its root would give
        // a normal that is not unit (found by the shapes fuzz target).
        let (signed, normal) = match length_and_unit(&(st.p - st.q)) {
            Some((dist, out)) => {
                // An axis point outside the bounding box is outside, whatever
                // the pseudo-normal says: a mesh that is closed but
                // self-intersecting or wound inconsistently can fool that
                // test, and the broad phase's lower bound (the box) must
                // hold (found by the shapes fuzz target).
                let (lo, hi) = &self.bounds;
                let in_box = (0..3).all(|i| st.p[i] >= lo[i] && st.p[i] <= hi[i]);
                //
                // And an axis apart from the surface lies wholly in one
                // region of space, so it is outside when a ray from its end
                // s0 escapes, whatever the pseudo-normal says: a
                // self-intersecting mesh fools that test, and
                // `proximity_within` decides by this ray when no surface is
                // near (found by the shapes fuzz target: an axis from x =
                // -0.2 m into a warped box, signed -0.586 mm by the
                // pseudo-normal, None within 0.414 mm by the ray). Asked
                // only when the pseudo-normal says inside: for a mesh that
                // does not intersect itself the ray then never escapes.
                let outside = !self.closed
                    || !in_box
                    || out.dot(&self.pseudo_normal(k, st.feature)) >= 0.0
                    || self.ray_escapes(s0, &mut SearchStats::default());
                if outside {
                    (dist, out)
                } else {
                    (-dist, -out)
                }
            }
            None => (0.0, self.face_normals[k]),
        };
        Proximity {
            distance: signed - radius,
            point_on_link: st.p - normal * radius,
            point_on_obstacle: st.q,
            normal,
            link_param: st.t,
        }
    }

    /// Box and rotation of the mesh's bounds as a solid cuboid core placed
    /// by (rotation, translation) [m].
    fn bounds_core(&self, rotation: &Mat3, translation: &Vec3) -> (Core, f64) {
        let (lo, hi) = self.bounds;
        let half = ((hi - lo) / 2.0).add_scalar(1e-9);
        let core = Core::Cuboid {
            center: rotation * ((lo + hi) / 2.0) + translation,
            rotation: *rotation,
            half_extents: half,
        };
        (core, half.norm() * 2.0)
    }
}

/// True when the segment s0-s1 meets the closed box (lower, upper) [m]
/// (slab clipping, Liang-Barsky; a segment outside the bounds of a closed
/// mesh is outside the mesh). Conservative: rounding may say true for a
/// segment that just misses.
fn segment_meets_box(s0: &Vec3, s1: &Vec3, (lo, hi): &(Vec3, Vec3)) -> bool {
    let d = s1 - s0;
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for i in 0..3 {
        let pad = 1e-9 * (1.0 + lo[i].abs().max(hi[i].abs()));
        let (l, h) = (lo[i] - pad, hi[i] + pad);
        if d[i] == 0.0 {
            if s0[i] < l || s0[i] > h {
                return false;
            }
            continue;
        }
        let (a, b) = ((l - s0[i]) / d[i], (h - s0[i]) / d[i]);
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
        if t0 > t1 {
            return false;
        }
    }
    true
}

/// The triangles' edges as sorted (undirected key, triangle * 3 + edge
/// slot) pairs, each run of equal keys one edge, and whether the mesh is
/// closed: every edge used by exactly two triangles that run it in
/// opposite directions (one sort, no hashing).
fn edge_runs(triangles: &[[u32; 3]]) -> (Vec<(u64, u32)>, bool) {
    let mut slots: Vec<(u64, u32)> = Vec::with_capacity(triangles.len() * 3);
    for (f, t) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (i, j) = (t[k], t[(k + 1) % 3]);
            slots.push((
                (u64::from(i.min(j)) << 32) | u64::from(i.max(j)),
                (f * 3 + k) as u32,
            ));
        }
    }
    slots.sort_unstable();
    // Whether slot s runs its edge from the smaller index to the larger.
    let upward = |s: u32| {
        let t = &triangles[(s / 3) as usize];
        let k = (s % 3) as usize;
        t[k] < t[(k + 1) % 3]
    };
    let closed = slots.len() % 2 == 0
        && slots
            .chunks_exact(2)
            .all(|w| w[0].0 == w[1].0 && upward(w[0].1) != upward(w[1].1))
        && slots.windows(3).step_by(2).all(|w| w[1].0 != w[2].0);
    (slots, closed)
}

/// Signed volume [m^3] (positive when counter-clockwise seen from outside).
fn signed_volume(vertices: &[Vec3], triangles: &[[u32; 3]]) -> f64 {
    let c = vertices.iter().sum::<Vec3>() / vertices.len().max(1) as f64;
    triangles
        .iter()
        .map(|t| {
            let [a, b, d] = t.map(|i| vertices[i as usize] - c);
            a.dot(&b.cross(&d))
        })
        .sum::<f64>()
        / 6.0
}

/// Edge pseudo-normals (per triangle edge: the sum of the adjacent faces'
/// normals; an edge of an open boundary keeps its face's) and angle-weighted
/// vertex pseudo-normals (Baerentzen and Aanaes 2005). `edges` are the
/// sorted edge slots of [`edge_runs`], taken before the triangles were
/// turned around when `flipped` (edge k of [a, b, c] is edge 2 - k of
/// [a, c, b]).
fn pseudo_normals(
    vertices: &[Vec3],
    triangles: &[[u32; 3]],
    face_normals: &[Vec3],
    edges: &[(u64, u32)],
    flipped: bool,
) -> (Vec<[Vec3; 3]>, Vec<Vec3>) {
    let mut vertex = vec![Vec3::zeros(); vertices.len()];
    for (t, n) in triangles.iter().zip(face_normals) {
        for k in 0..3 {
            let i = t[k];
            let p = vertices[i as usize];
            let (u, w) = (
                vertices[t[(k + 1) % 3] as usize] - p,
                vertices[t[(k + 2) % 3] as usize] - p,
            );
            vertex[i as usize] += n * u.angle(&w);
        }
    }
    let unit = |v: Vec3| v.try_normalize(0.0).unwrap_or(v);
    let mut normals = vec![[Vec3::zeros(); 3]; triangles.len()];
    for run in edges.chunk_by(|a, b| a.0 == b.0) {
        let sum: Vec3 = run
            .iter()
            .map(|(_, s)| face_normals[(*s / 3) as usize])
            .sum();
        let n = unit(sum);
        for (_, s) in run {
            let k = (*s % 3) as usize;
            normals[(*s / 3) as usize][if flipped { 2 - k } else { k }] = n;
        }
    }
    (normals, vertex.into_iter().map(unit).collect())
}

/// Checked mesh obstacle (its pose: rotation mesh -> world, translation [m]).
pub(super) fn validated(
    index: usize,
    mesh: &Arc<TriMesh>,
    rotation: &Rot3,
    translation: &Vec3,
) -> Result<ObstacleShape, GeometryError> {
    if !in_domain(translation) {
        return Err(GeometryError::BadVector {
            index,
            what: "center",
        });
    }
    if !rotation.matrix().iter().all(|v| v.is_finite()) {
        return Err(GeometryError::BadVector {
            index,
            what: "orientation",
        });
    }
    let far = mesh.bounds.0.amax().max(mesh.bounds.1.amax()) + translation.amax();
    if !finite(translation) || far > 2.0 * super::MAX_COORD_M {
        return Err(GeometryError::BadVector {
            index,
            what: "center",
        });
    }
    Ok(ObstacleShape::Mesh {
        mesh: mesh.clone(),
        rotation: *rotation,
        translation: *translation,
    })
}

/// A mesh placed in the world.
#[derive(Clone, Debug)]
pub(crate) struct PlacedMesh {
    mesh: Arc<TriMesh>,
    /// Rotation mesh -> world.
    rotation: Mat3,
    /// Translation [m].
    translation: Vec3,
}

pub(super) fn placed(mesh: &Arc<TriMesh>, rotation: &Rot3, translation: &Vec3) -> Placed {
    Placed::Mesh(PlacedMesh {
        mesh: mesh.clone(),
        rotation: *rotation.matrix(),
        translation: *translation,
    })
}

impl PlacedMesh {
    /// World box [m] (the rotated bounds' box, padded).
    pub(crate) fn aabb(&self) -> Aabb {
        let (core, _) = self.mesh.bounds_core(&self.rotation, &self.translation);
        let Core::Cuboid {
            center,
            rotation,
            half_extents,
        } = core
        else {
            unreachable!("bounds_core builds a cuboid")
        };
        let half = (rotation.abs() * half_extents).add_scalar(1e-9);
        Aabb::new(to_glam(&(center - half)), to_glam(&(center + half)))
    }

    /// Exact signed distance to the capsule a_w-b_w (`radius`) [m].
    pub(crate) fn distance_capsule(&self, a_w: &Vec3, b_w: &Vec3, radius: f64) -> Proximity {
        let r = &self.rotation;
        let to_local = |p: &Vec3| r.tr_mul(&(p - self.translation));
        let p = self.mesh.proximity(&to_local(a_w), &to_local(b_w), radius);
        self.to_world(p)
    }

    /// [`PlacedMesh::distance_capsule`] when the distance is at most
    /// `limit` [m]; None only when it is certainly above `limit`. With the
    /// caller's list of this pair's near triangles, when it has one (the
    /// same answer; see [`TriMesh::nearest_listed`]).
    pub(crate) fn distance_capsule_within(
        &self,
        a_w: &Vec3,
        b_w: &Vec3,
        radius: f64,
        limit: f64,
        list: Option<&mut NearList>,
    ) -> Option<Proximity> {
        let r = &self.rotation;
        let to_local = |p: &Vec3| r.tr_mul(&(p - self.translation));
        let mut stats = SearchStats::default();
        let p = self.mesh.proximity_within(
            &to_local(a_w),
            &to_local(b_w),
            radius,
            limit,
            list,
            &mut stats,
        )?;
        Some(self.to_world(p))
    }

    /// A mesh-frame answer in the world frame.
    fn to_world(&self, p: Proximity) -> Proximity {
        let r = &self.rotation;
        Proximity {
            distance: p.distance,
            point_on_link: r * p.point_on_link + self.translation,
            point_on_obstacle: r * p.point_on_obstacle + self.translation,
            normal: r * p.normal,
            link_param: p.link_param,
        }
    }

    /// Lower bound [m]: the exact distance to the mesh's bounding box, or,
    /// when the axis enters the box, minus the radius and the box diagonal
    /// (the deepest a closed mesh inside it can be entered).
    pub(crate) fn lower_bound_capsule(&self, a_w: &Vec3, b_w: &Vec3, radius: f64) -> f64 {
        let (core, diagonal) = self.mesh.bounds_core(&self.rotation, &self.translation);
        let margin = LB_MARGIN + 1e-11 * a_w.amax().max(b_w.amax()).max(self.translation.amax());
        match crate::geometry::exact::distance_capsule_core(a_w, b_w, radius, &core, 0.0) {
            Some(p) => p.distance - margin,
            None => -(radius + diagonal) - margin,
        }
    }

    /// Moved by `d` [m].
    pub(crate) fn translated(&self, d: &Vec3) -> Self {
        Self {
            mesh: self.mesh.clone(),
            rotation: self.rotation,
            translation: self.translation + d,
        }
    }
}

/// parry's triangle mesh at the obstacle's pose (the rapier collider).
pub(super) fn collider(mesh: &TriMesh, rotation: &Rot3, translation: &Vec3) -> Collider {
    let vertices = mesh.vertices.iter().map(to_glam).collect();
    let shape = SharedShape::trimesh(vertices, mesh.triangles.clone())
        .unwrap_or_else(|_| SharedShape::cuboid(1e-9, 1e-9, 1e-9));
    (shape, *rotation, *translation)
}

/// Kind tag and parameters for the canonical order.
pub(super) fn bits(
    mesh: &TriMesh,
    rotation: &Rot3,
    translation: &Vec3,
    put: &mut impl FnMut(u64, &[f64]),
) {
    put(4, translation.as_slice());
    put(4, rotation.matrix().as_slice());
    for v in &mesh.vertices {
        put(4, v.as_slice());
    }
    for t in &mesh.triangles {
        put(4, &t.map(f64::from));
    }
}

/// Ball around the mesh.
pub(super) fn bounding_ball(mesh: &TriMesh, rotation: &Rot3, translation: &Vec3) -> (Vec3, f64) {
    let (lo, hi) = mesh.bounds;
    (
        rotation * ((lo + hi) / 2.0) + translation,
        (hi - lo).norm() / 2.0,
    )
}

/// Outline: the triangles in world coordinates.
pub(super) fn outline(mesh: &TriMesh, rotation: &Rot3, translation: &Vec3) -> Outline {
    Outline::Mesh {
        vertices: mesh
            .vertices
            .iter()
            .map(|v| rotation * v + translation)
            .collect(),
        triangles: mesh.triangles.clone(),
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::geometry::exact::distance_capsule_core;
    use crate::math::{rot_from_rpy, Lcg};
    use approx::assert_relative_eq;

    /// Oracle point-triangle distance, written independently of Ericson's
    /// regions: the plane projection when it falls inside (barycentric
    /// signs), else the nearest of the three clamped edge projections.
    fn oracle_point_triangle(p: &Vec3, t: &[Vec3; 3]) -> Vec3 {
        let n = (t[1] - t[0]).cross(&(t[2] - t[0]));
        let x = p - n * (n.dot(&(p - t[0])) / n.norm_squared());
        let inside = (0..3).all(|k| (t[(k + 1) % 3] - t[k]).cross(&(x - t[k])).dot(&n) >= 0.0);
        if inside {
            return x;
        }
        (0..3)
            .map(|k| {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let u = ((p - a).dot(&(b - a)) / (b - a).norm_squared()).clamp(0.0, 1.0);
                a + (b - a) * u
            })
            .min_by(|a, b| (p - a).norm().total_cmp(&(p - b).norm()))
            .unwrap()
    }

    /// Oracle segment-triangle closest points: the squared distance to a
    /// convex set is convex and C1 along the segment, so bisection on the
    /// sign of its derivative 2 (p(t) - q(t)) . d finds the minimiser to
    /// the last bit of t (80 halvings).
    fn oracle_segment_triangle(s0: &Vec3, s1: &Vec3, t: &[Vec3; 3]) -> (f64, Vec3, Vec3) {
        let d = s1 - s0;
        let grad = |u: f64| {
            let p = s0 + d * u;
            (p - oracle_point_triangle(&p, t)).dot(&d)
        };
        let u = if grad(0.0) >= 0.0 {
            0.0
        } else if grad(1.0) <= 0.0 {
            1.0
        } else {
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                if grad(mid) < 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            0.5 * (lo + hi)
        };
        let p = s0 + d * u;
        let q = oracle_point_triangle(&p, t);
        ((p - q).norm(), p, q)
    }

    fn vec(rng: &mut Lcg, lo: f64, hi: f64) -> Vec3 {
        Vec3::new(
            rng.uniform(lo, hi),
            rng.uniform(lo, hi),
            rng.uniform(lo, hi),
        )
    }

    /// The box [-h, h] as a closed mesh, counter-clockwise seen from outside.
    pub(crate) fn box_mesh(h: &Vec3) -> TriMesh {
        let v: Vec<Vec3> = (0..8)
            .map(|i| {
                Vec3::new(
                    if i & 1 == 0 { -h.x } else { h.x },
                    if i & 2 == 0 { -h.y } else { h.y },
                    if i & 4 == 0 { -h.z } else { h.z },
                )
            })
            .collect();
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        let t = quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .collect();
        TriMesh::new(v, t).unwrap()
    }

    #[test]
    fn segment_triangle_matches_the_bisection_oracle_to_1e_12() {
        let mut rng = Lcg::new(11);
        let (mut worst_d, mut worst_w, mut worst_n, mut cases) = (0.0_f64, 0.0_f64, 0.0_f64, 0);
        for i in 0..20_000 {
            let tri = [
                vec(&mut rng, -1.0, 1.0),
                vec(&mut rng, -1.0, 1.0),
                vec(&mut rng, -1.0, 1.0),
            ];
            // Short, long and point-like segments.
            let len = [1e-9, 0.05, 0.5, 2.0][i % 4];
            let s0 = vec(&mut rng, -1.5, 1.5);
            let s1 = s0 + vec(&mut rng, -1.0, 1.0).normalize() * len;
            let got = closest_segment_triangle(&s0, &s1, &tri);
            let (want, p, q) = oracle_segment_triangle(&s0, &s1, &tri);
            worst_d = worst_d.max((got.dist2.sqrt() - want).abs());
            if want > 1e-3 {
                cases += 1;
                worst_w = worst_w.max((got.p - p).norm()).max((got.q - q).norm());
                let n_got = (got.p - got.q) / got.dist2.sqrt();
                worst_n = worst_n.max((n_got - (p - q) / want).norm());
            }
        }
        println!(
            "segment-triangle vs oracle: |d| {worst_d:.1e} m, witnesses {worst_w:.1e} m, normals {worst_n:.1e} ({cases} separated cases)"
        );
        assert!(cases > 10_000);
        assert!(worst_d < 1e-12, "{worst_d}");
        assert!(worst_w < 1e-12, "{worst_w}");
        assert!(worst_n < 1e-12, "{worst_n}");
    }

    /// The BVH search returns the brute-force minimum over all triangles.
    #[test]
    fn mesh_distance_equals_brute_force_over_triangles() {
        let mut rng = Lcg::new(5);
        // A bumpy open sheet of 2 x 40 x 40 triangles.
        let n = 41;
        let vertices: Vec<Vec3> = (0..n * n)
            .map(|k| {
                let (i, j) = ((k % n) as f64 / 40.0, (k / n) as f64 / 40.0);
                Vec3::new(i, j, 0.05 * (7.0 * i).sin() * (5.0 * j).cos())
            })
            .collect();
        let mut triangles = Vec::new();
        for j in 0..n - 1 {
            for i in 0..n - 1 {
                let k = (j * n + i) as u32;
                triangles.push([k, k + 1, k + n as u32 + 1]);
                triangles.push([k, k + n as u32 + 1, k + n as u32]);
            }
        }
        let mesh = TriMesh::new(vertices, triangles).unwrap();
        assert!(!mesh.is_closed());
        for _ in 0..300 {
            let a = vec(&mut rng, -0.2, 1.2);
            let b = a + vec(&mut rng, -0.3, 0.3);
            let got = mesh.proximity(&a, &b, 0.01);
            let brute = (0..mesh.triangles.len())
                .map(|k| oracle_segment_triangle(&a, &b, &mesh.triangle(k)).0)
                .fold(f64::INFINITY, f64::min);
            // Open mesh: unsigned distance minus the radius.
            assert!(
                (got.distance - (brute - 0.01)).abs() < 1e-12,
                "{} {}",
                got.distance,
                brute
            );
            if got.distance > 0.0 {
                let d = (got.point_on_link - got.point_on_obstacle).norm();
                assert_relative_eq!(d, got.distance, epsilon = 1e-12);
            }
        }
    }

    /// The normal is the gradient of the signed distance under a
    /// translation of the link (central differences), outside and inside a
    /// closed mesh.
    #[test]
    fn normal_is_the_gradient_of_the_distance() {
        let mesh = box_mesh(&Vec3::new(0.1, 0.2, 0.3));
        let mut rng = Lcg::new(8);
        let h = 1e-6;
        for _ in 0..200 {
            let a = vec(&mut rng, -0.5, 0.5);
            let b = a + vec(&mut rng, -0.1, 0.1);
            let p = mesh.proximity(&a, &b, 0.02);
            // Skip near the surface and where the axis crosses it (there
            // the distance is -radius, flat, and the normal a way out).
            if p.distance.abs() < 1e-3 || (p.distance + 0.02).abs() < 1e-3 {
                continue;
            }
            for k in 0..3 {
                let e = Vec3::ith(k, h);
                let fd = (mesh.proximity(&(a + e), &(b + e), 0.02).distance
                    - mesh.proximity(&(a - e), &(b - e), 0.02).distance)
                    / (2.0 * h);
                assert!((fd - p.normal[k]).abs() < 1e-6, "{fd} vs {}", p.normal[k]);
            }
        }
    }

    /// A box as a closed mesh and as the primitive: the same clearance,
    /// witnesses and normal to 1e-12 m outside; inside, the penetration of
    /// a ball (zero-length axis) equals the exact depth min_i (h_i - |x_i|)
    /// plus the radius.
    #[test]
    fn box_mesh_equals_the_box_primitive() {
        let h = Vec3::new(0.1, 0.2, 0.3);
        let mesh = Arc::new(box_mesh(&h));
        assert!(mesh.is_closed());
        let rotation = rot_from_rpy(0.3, -0.4, 1.1);
        let center = Vec3::new(0.4, -0.1, 0.25);
        let placed = PlacedMesh {
            mesh,
            rotation: *rotation.matrix(),
            translation: center,
        };
        let core = Core::Cuboid {
            center,
            rotation: *rotation.matrix(),
            half_extents: h,
        };
        let mut rng = Lcg::new(2);
        let (mut outside, mut inside, mut worst) = (0, 0, 0.0_f64);
        for _ in 0..5000 {
            let a = center + vec(&mut rng, -0.6, 0.6);
            let b = a + vec(&mut rng, -0.2, 0.2);
            let m = placed.distance_capsule(&a, &b, 0.03);
            let lb = placed.lower_bound_capsule(&a, &b, 0.03);
            assert!(lb <= m.distance, "lower bound {lb} > {}", m.distance);
            if let Some(p) = distance_capsule_core(&a, &b, 0.03, &core, 0.0) {
                outside += 1;
                worst = worst.max((m.distance - p.distance).abs());
                assert!((m.normal - p.normal).norm() < 1e-9, "{m:?} {p:?}");
                assert!((m.point_on_obstacle - p.point_on_obstacle).norm() < 1e-9);
            }
            // A ball inside the box.
            let x = vec(&mut rng, -1.0, 1.0).component_mul(&h) * 0.99;
            let c = rotation * x + center;
            let m = placed.distance_capsule(&c, &c, 0.03);
            let depth = (0..3)
                .map(|k| h[k] - x[k].abs())
                .fold(f64::INFINITY, f64::min);
            assert!(
                (m.distance + depth + 0.03).abs() < 1e-12,
                "{} vs {}",
                m.distance,
                -depth - 0.03
            );
            inside += 1;
        }
        println!("box mesh vs primitive: {outside} outside cases, max |diff| {worst:.1e} m; {inside} balls inside");
        assert!(worst < 1e-12, "{worst}");
        assert!(outside > 1000);
    }

    /// Capsules inside the box, at depths 1 to 90 mm: the closed box mesh
    /// gives minus the depth of the axis point nearest the surface minus
    /// the radius, to 1e-12 m (min_k (h_k - |x_k|) is concave along the
    /// axis, so that point is an endpoint: a closed form). Where the axis
    /// is parallel to its nearest face every axis point is equally deep and
    /// that depth is the penetration depth: the box primitive (through the
    /// world's query, parry's EPA inside) gives the same.
    #[test]
    fn box_mesh_and_primitive_agree_inside() {
        use crate::geometry::{Obstacle, ObstacleId, World};
        let h = Vec3::new(0.1, 0.2, 0.3);
        let rotation = rot_from_rpy(0.3, -0.4, 1.1);
        let center = Vec3::new(0.4, -0.1, 0.25);
        let world = |shape| {
            World::new(&[Obstacle {
                name: "box".into(),
                shape,
            }])
            .unwrap()
        };
        let mesh_world = world(ObstacleShape::Mesh {
            mesh: Arc::new(box_mesh(&h)),
            rotation,
            translation: center,
        });
        let box_world = world(ObstacleShape::Box {
            center,
            half_extents: h,
            rotation,
        });
        let depth_of = |x: &Vec3| {
            (0..3)
                .map(|k| h[k] - x[k].abs())
                .fold(f64::INFINITY, f64::min)
        };
        let to_world = |x: &Vec3| rotation * x + center;
        let mut rng = Lcg::new(17);
        let r = 0.02;
        let (mut worst_mesh, mut worst_box, mut parallel, mut general) = (0.0_f64, 0.0_f64, 0, 0);
        for depth in [0.001, 0.01, 0.03, 0.06, 0.09] {
            for _ in 0..200 {
                // Parallel to face k (side +-1), other faces farther away.
                let (k, side) = (
                    rng.uniform(0.0, 3.0) as usize % 3,
                    rng.uniform(-1.0, 1.0).signum(),
                );
                let inner = |rng: &mut Lcg, j: usize| {
                    let room = h[j] - depth - 1e-3;
                    rng.uniform(-room, room)
                };
                let mut a = Vec3::zeros();
                let mut b = Vec3::zeros();
                for j in 0..3 {
                    if j == k {
                        a[j] = side * (h[j] - depth);
                        b[j] = a[j];
                    } else {
                        a[j] = inner(&mut rng, j);
                        b[j] = inner(&mut rng, j);
                    }
                }
                let (a_w, b_w) = (to_world(&a), to_world(&b));
                let want = -depth - r;
                let m = mesh_world.proximity(&a_w, &b_w, r, ObstacleId(0));
                let p = box_world.proximity(&a_w, &b_w, r, ObstacleId(0));
                worst_mesh = worst_mesh.max((m.distance - want).abs());
                worst_box = worst_box.max((p.distance - want).abs());
                parallel += 1;
                // Any segment inside at this depth or deeper: the mesh gives
                // the shallower endpoint's depth.
                let x = Vec3::new(inner(&mut rng, 0), inner(&mut rng, 1), inner(&mut rng, 2));
                let y = Vec3::new(inner(&mut rng, 0), inner(&mut rng, 1), inner(&mut rng, 2));
                let m = mesh_world.proximity(&to_world(&x), &to_world(&y), r, ObstacleId(0));
                let want = -depth_of(&x).min(depth_of(&y)) - r;
                worst_mesh = worst_mesh.max((m.distance - want).abs());
                general += 1;
            }
        }
        println!(
            "inside the box: mesh vs closed form max |diff| {worst_mesh:.1e} m ({parallel} parallel + {general} general capsules, depths 1-90 mm); box primitive vs the same depth {worst_box:.1e} m ({parallel} parallel)"
        );
        assert!(worst_mesh < 1e-12, "{worst_mesh}");
        assert!(worst_box < 1e-12, "{worst_box}");
    }

    #[test]
    fn slivers_are_degenerate_and_repeated_triangles_are_dropped() {
        // A 10 m triangle 1e-10 m high: its area passes the shape ratio
        // (1e-11 of its longest edge squared), its height is below
        // MIN_TRIANGLE_HEIGHT_M.
        let sliver = vec![Vec3::zeros(), Vec3::x() * 10.0, Vec3::new(5.0, 1e-10, 0.0)];
        let e = TriMesh::new(sliver, vec![[0, 1, 2]]).unwrap_err();
        assert_eq!((e.field, e.element), ("triangles", 0));
        assert!(e.reason.contains("sliver"), "{}", e.reason);
        // A 10 nm high one is kept.
        let thin = vec![Vec3::zeros(), Vec3::x(), Vec3::new(0.5, 1e-8, 0.0)];
        assert!(TriMesh::new(thin, vec![[0, 1, 2]]).is_ok());
        // 50,000 copies of one face (in any rotation) are one; its reverse
        // is another face.
        let v = vec![Vec3::zeros(), Vec3::x(), Vec3::y()];
        let mut t = vec![[0, 1, 2]; 50_000];
        t.push([2, 0, 1]);
        t.push([1, 0, 2]);
        let mesh = TriMesh::new(v, t).unwrap();
        assert_eq!(mesh.triangles(), &[[0, 1, 2], [1, 0, 2]]);
    }

    #[test]
    fn bad_meshes_name_the_element() {
        let v = vec![Vec3::zeros(), Vec3::x(), Vec3::y(), Vec3::z()];
        let err = |v: Vec<Vec3>, t: Vec<[u32; 3]>| TriMesh::new(v, t).unwrap_err();
        assert_eq!(err(v.clone(), vec![]).field, "triangles");
        let e = err(v.clone(), vec![[0, 1, 2], [0, 1, 9]]);
        assert_eq!((e.field, e.element), ("triangles", 1));
        let e = err(v.clone(), vec![[0, 1, 1]]);
        assert_eq!(
            (e.field, e.element, e.reason),
            ("triangles", 0, "degenerate triangle (no area)")
        );
        let mut nan = v.clone();
        nan[2].y = f64::NAN;
        let e = err(nan, vec![[0, 1, 2]]);
        assert_eq!((e.field, e.element), ("vertices", 2));
        // Collinear vertices: no area.
        let line = vec![Vec3::zeros(), Vec3::x(), Vec3::x() * 2.0];
        assert_eq!(err(line, vec![[0, 1, 2]]).element, 0);
    }

    #[test]
    fn inside_out_closed_mesh_is_turned_around() {
        let good = box_mesh(&Vec3::repeat(0.1));
        let flipped: Vec<[u32; 3]> = good.triangles.iter().map(|t| [t[0], t[2], t[1]]).collect();
        let mesh = TriMesh::new(good.vertices.clone(), flipped).unwrap();
        let p = mesh.proximity(&Vec3::zeros(), &Vec3::zeros(), 0.0);
        assert_relative_eq!(p.distance, -0.1, epsilon = 1e-15);
        let q = mesh.proximity(&Vec3::new(0.3, 0.0, 0.0), &Vec3::new(0.3, 0.0, 0.0), 0.0);
        assert_relative_eq!(q.distance, 0.2, epsilon = 1e-15);
    }

    /// Closedness from the sorted undirected edge runs equals the
    /// directed-edge definition (no directed edge twice, each one's
    /// reverse present) on closed, open, doubled and non-manifold meshes;
    /// an inside-out closed mesh, turned around, has bit for bit the
    /// triangles and pseudo-normals of the right one.
    #[test]
    fn closedness_and_pseudo_normals_survive_the_turnaround() {
        fn directed(triangles: &[[u32; 3]]) -> bool {
            let key = |i: u32, j: u32| (u64::from(i) << 32) | u64::from(j);
            let mut d: Vec<u64> = triangles
                .iter()
                .flat_map(|t| (0..3).map(move |k| key(t[k], t[(k + 1) % 3])))
                .collect();
            d.sort_unstable();
            d.windows(2).all(|w| w[0] != w[1])
                && d.iter().all(|&e| {
                    d.binary_search(&key((e & 0xffff_ffff) as u32, (e >> 32) as u32))
                        .is_ok()
                })
        }
        let good = box_mesh(&Vec3::new(0.1, 0.2, 0.3));
        let t = good.triangles.clone();
        let far: Vec<[u32; 3]> = t.iter().map(|x| x.map(|i| i + 8)).collect();
        let mut v2 = good.vertices.clone();
        v2.extend(good.vertices.iter().map(|p| p + Vec3::new(1.0, 0.0, 0.0)));
        let cases: Vec<(Vec<Vec3>, Vec<[u32; 3]>)> = vec![
            (good.vertices.clone(), t.clone()),
            (good.vertices.clone(), t[1..].to_vec()),
            (good.vertices.clone(), [t.clone(), t.clone()].concat()),
            (
                good.vertices.clone(),
                [t.clone(), t.iter().map(|x| [x[0], x[2], x[1]]).collect()].concat(),
            ),
            (v2.clone(), [t.clone(), far].concat()),
            (v2, t.clone()),
        ];
        for (k, (v, t)) in cases.into_iter().enumerate() {
            let mesh = TriMesh::new(v, t.clone()).unwrap();
            // Repeated faces are dropped first (the doubled box is the box).
            assert_eq!(mesh.is_closed(), directed(&without_repeats(t)), "case {k}");
        }
        let (v, t) = (good.vertices.clone(), good.triangles.clone());
        let right = TriMesh::new(v.clone(), t.clone()).unwrap();
        let turned = TriMesh::new(v, t.iter().map(|x| [x[0], x[2], x[1]]).collect()).unwrap();
        assert!(right.is_closed() && turned.is_closed());
        assert_eq!(right.triangles, turned.triangles);
        assert_eq!(right.face_normals, turned.face_normals);
        assert_eq!(right.edge_normals, turned.edge_normals);
        assert_eq!(right.vertex_normals, turned.vertex_normals);
        // Each edge normal is the unit sum of its two faces' normals.
        for (f, tri) in right.triangles.iter().enumerate() {
            for k in 0..3 {
                let (i, j) = (tri[k], tri[(k + 1) % 3]);
                let other = right
                    .triangles
                    .iter()
                    .position(|o| (0..3).any(|m| o[m] == j && o[(m + 1) % 3] == i))
                    .unwrap();
                let want = (right.face_normals[f] + right.face_normals[other]).normalize();
                assert_relative_eq!(right.edge_normals[f][k], want, epsilon = 1e-15);
            }
        }
    }

    #[test]
    fn convex_hull_of_a_cube_is_the_closed_box() {
        let mut pts: Vec<Vec3> = box_mesh(&Vec3::repeat(0.5)).vertices.clone();
        pts.push(Vec3::new(0.1, 0.2, -0.1)); // an interior point
        let hull = TriMesh::convex_hull(&pts).unwrap();
        assert!(hull.is_closed());
        let p = hull.proximity(&Vec3::new(1.0, 0.0, 0.0), &Vec3::new(1.0, 0.3, 0.0), 0.1);
        assert_relative_eq!(p.distance, 0.4, epsilon = 1e-12);
        assert_relative_eq!(p.normal, Vec3::x(), epsilon = 1e-12);
    }

    /// A limited query of a closed mesh equals the full answer wherever
    /// that is at or below the limit and is None only when it is above,
    /// for axes inside, outside and between the two parts of a mesh of two
    /// boxes (inside its bounding box, outside the mesh: where the axis-ray
    /// test decides), and a ray that escapes leaves from outside points only.
    #[test]
    fn limited_queries_of_a_two_box_mesh_equal_the_full_answer() {
        let one = box_mesh(&Vec3::new(0.1, 0.05, 0.2));
        let mut v = one.vertices().to_vec();
        let n = v.len() as u32;
        v.extend(one.vertices().iter().map(|p| p + Vec3::new(0.0, 0.5, 0.0)));
        let mut t = one.triangles().to_vec();
        t.extend(one.triangles().iter().map(|t| t.map(|i| i + n)));
        let mesh = TriMesh::new(v, t).unwrap();
        assert!(mesh.is_closed());
        let mut rng = Lcg::new(15);
        let (mut escaped, mut inside, mut pruned, mut searched) = (0, 0, 0, 0);
        let mut stats = SearchStats::default();
        for k in 0..4000 {
            let a = vec(&mut rng, -0.3, 0.3) + Vec3::new(0.0, 0.25, 0.0);
            let b = a + vec(&mut rng, -0.05, 0.05) * f64::from(k % 3);
            let r = rng.uniform(0.0, 0.05);
            let full = mesh.proximity(&a, &b, r);
            let limit = full.distance + rng.uniform(-0.1, 0.1);
            let before = stats.full_searches;
            match mesh.proximity_within(&a, &b, r, limit, None, &mut stats) {
                Some(p) => assert_eq!(p.distance, full.distance, "case {k}"),
                None => {
                    assert!(full.distance > limit, "case {k}");
                    pruned += 1;
                }
            }
            searched += stats.full_searches - before;
            if mesh.ray_escapes(&a, &mut SearchStats::default()) {
                escaped += 1;
                assert!(mesh.proximity(&a, &a, 0.0).distance >= 0.0, "case {k}");
            }
            inside += usize::from(mesh.proximity(&a, &a, 0.0).distance < 0.0);
        }
        println!("two boxes: {escaped} escaping rays, {inside} points inside, {pruned} pruned, {searched} full searches");
        assert!(escaped > 1000 && inside > 200 && pruned > 500);
    }

    /// A closed but self-intersecting mesh (a box warped until its bottom
    /// folds through itself; the shapes fuzz target's input
    /// `shapes-within-799dd7dc.bin`): the pseudo-normal of the nearest
    /// feature calls an axis from outside inside. An axis whose end has an
    /// escaping ray is outside, in the full query and the limited one
    /// alike, which agree for every limit.
    #[test]
    fn self_intersecting_closed_mesh_signs_by_the_escaping_ray() {
        let v = vec![
            Vec3::new(-0.1, -0.2, 0.0),
            Vec3::new(0.0, -0.1962890625, -0.3),
            Vec3::new(-0.1, -22.4, -0.3),
            Vec3::new(0.1, 0.2, -0.001171875),
            Vec3::new(-0.1, -0.2, 0.3),
            Vec3::new(0.1, -0.2, 0.3),
            Vec3::new(-0.1, 0.2, 0.3),
            Vec3::new(0.1, 0.2, 0.3),
        ];
        let t = vec![
            [0, 3, 2],
            [0, 1, 3],
            [4, 7, 5],
            [4, 6, 7],
            [0, 5, 1],
            [0, 4, 5],
            [2, 7, 6],
            [2, 3, 7],
            [0, 6, 4],
            [0, 2, 6],
            [1, 7, 3],
            [1, 5, 7],
        ];
        let mesh = TriMesh::new(v, t).unwrap();
        assert!(mesh.is_closed());
        let (a, b) = (Vec3::new(-0.2, 0.05, 0.0), Vec3::zeros());
        assert!(mesh.ray_escapes(&a, &mut SearchStats::default()));
        let full = mesh.proximity(&a, &b, 0.0);
        // 0.586 mm from the folded bottom, outside (it was -0.586 mm).
        assert!(full.distance > 5e-4 && full.distance < 6e-4, "{full:?}");
        let mut stats = SearchStats::default();
        for limit in [-1.0, 0.0, 4e-4, full.distance, 1e-3, f64::INFINITY] {
            match mesh.proximity_within(&a, &b, 0.0, limit, None, &mut stats) {
                Some(p) => assert_eq!(p.distance, full.distance, "within {limit}"),
                None => assert!(full.distance > limit, "None within {limit}: {full:?}"),
            }
        }
    }
}

#[cfg(test)]
pub(crate) mod near_list_tests {
    use super::*;
    use crate::math::Lcg;

    /// A closed cylinder about z (radius 5 cm, 40 cm tall) of `seg`
    /// segments around and `rings` rings, with capped fans.
    pub(crate) fn cylinder_mesh(seg: usize, rings: usize) -> TriMesh {
        let (mut v, mut t) = (Vec::new(), Vec::new());
        let ring = |i: usize, j: usize| (i * seg + j % seg) as u32;
        for i in 0..=rings {
            let z = 0.4 * i as f64 / rings as f64;
            for j in 0..seg {
                let th = std::f64::consts::TAU * j as f64 / seg as f64;
                v.push(Vec3::new(0.05 * th.cos(), 0.05 * th.sin(), z));
            }
        }
        let (bottom, top) = (v.len() as u32, v.len() as u32 + 1);
        v.push(Vec3::new(0.0, 0.0, 0.0));
        v.push(Vec3::new(0.0, 0.0, 0.4));
        for j in 0..seg {
            for i in 0..rings {
                t.push([ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)]);
                t.push([ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)]);
            }
            t.push([bottom, ring(0, j + 1), ring(0, j)]);
            t.push([top, ring(rings, j), ring(rings, j + 1)]);
        }
        TriMesh::new(v, t).unwrap()
    }

    fn bits(found: &Option<(usize, SegTri)>) -> Option<(usize, [u64; 8], Feature)> {
        found.as_ref().map(|(k, st)| {
            let (p, q) = (st.p, st.q);
            let b = [st.dist2, st.t, p.x, p.y, p.z, q.x, q.y, q.z].map(f64::to_bits);
            (*k, b, st.feature)
        })
    }

    /// Along a random walk of a segment (small steps, and now and then a
    /// jump far beyond the list's reach, or a change of length), the
    /// near-list search gives bit for bit the tree search's answer (the
    /// triangle, its closest points and feature, or None below a limit),
    /// and so does the signed proximity; two copies of the mesh keep their
    /// warm-start tables apart, so they stay equal only if every answer,
    /// ties included, is the same. Most queries are answered from the list
    /// and the jumps refill it.
    #[test]
    fn near_lists_give_the_tree_answer_along_a_motion() {
        for (name, make) in [
            ("cylinder", (|| cylinder_mesh(80, 12)) as fn() -> TriMesh),
            ("box", || tests::box_mesh(&Vec3::new(0.1, 0.05, 0.2))),
        ] {
            let (listed_mesh, tree_mesh) = (make(), make());
            let mut rng = Lcg::new(17);
            let mut list = NearList::default();
            let mut stats = SearchStats::default();
            let (mut jumps, mut limited, mut none, mut off_face) = (0, 0, 0, 0);
            let mut a = Vec3::new(0.08, 0.0, 0.2);
            let mut b = a + Vec3::new(0.05, 0.1, 0.05);
            let steps = 6000;
            for k in 0..steps {
                let u = rng.uniform(0.0, 1.0);
                if u < 0.03 {
                    // A jump of 1-10 cm (the reach is 0.5 mm).
                    let d = Vec3::new(
                        rng.uniform(-1.0, 1.0),
                        rng.uniform(-1.0, 1.0),
                        rng.uniform(-1.0, 1.0),
                    );
                    a += d * rng.uniform(0.01, 0.1);
                    jumps += 1;
                } else if u < 0.05 {
                    b = a + Vec3::new(
                        rng.uniform(-0.1, 0.1),
                        rng.uniform(-0.1, 0.1),
                        rng.uniform(-0.1, 0.1),
                    );
                } else if u < 0.06 {
                    // An exact repeat, and a point segment.
                    b = a;
                }
                let step = 3e-4;
                a += Vec3::new(
                    rng.uniform(-step, step),
                    rng.uniform(-step, step),
                    rng.uniform(-step, step),
                );
                b += Vec3::new(
                    rng.uniform(-step, step),
                    rng.uniform(-step, step),
                    rng.uniform(-step, step),
                );
                // Keep the segment near the mesh.
                a = a.map(|x| x.clamp(-0.2, 0.5));
                b = b.map(|x| x.clamp(-0.2, 0.5));
                let exact = tree_mesh.nearest(&a, &b).1.dist2.sqrt();
                let limit = if rng.uniform(0.0, 1.0) < 0.5 {
                    f64::INFINITY
                } else {
                    limited += 1;
                    exact + rng.uniform(-0.004, 0.004)
                };
                // The full search above went to tree_mesh; the listed copy
                // asks the same first, so their tables stay in step.
                listed_mesh.nearest(&a, &b);
                let got = listed_mesh.nearest_listed(&a, &b, limit, &mut list, &mut stats);
                let want = tree_mesh.nearest_within(&a, &b, limit, &mut SearchStats::default());
                assert_eq!(bits(&got), bits(&want), "{name} step {k}");
                none += usize::from(want.is_none());
                if let Some((_, st)) = &want {
                    off_face += usize::from(st.feature != Feature::Face);
                }
                let r = rng.uniform(0.0, 0.05);
                let plimit = exact - r + rng.uniform(-0.004, 0.004);
                let got =
                    listed_mesh.proximity_within(&a, &b, r, plimit, Some(&mut list), &mut stats);
                let want = tree_mesh.proximity_within(
                    &a,
                    &b,
                    r,
                    plimit,
                    None,
                    &mut SearchStats::default(),
                );
                assert_eq!(got, want, "{name} step {k} proximity");
            }
            println!(
                "{name}: {steps} steps, {jumps} jumps, {limited} limited ({none} none), {off_face} on an edge or vertex; of {} queries {} from the list",
                stats.queries, stats.listed
            );
            assert!(jumps > 100 && none > 100 && off_face > 100);
            assert!(stats.listed as f64 > 0.5 * stats.queries as f64);
            assert!(stats.listed < stats.queries);
        }
    }
}

#[cfg(test)]
mod timing {
    use super::*;

    /// The 49,600-triangle sphere of the `shapes` benchmark (radius 5 cm).
    pub(crate) fn sphere_mesh() -> (Vec<Vec3>, Vec<[u32; 3]>) {
        let (lat, lon) = (125usize, 200usize);
        let mut v = vec![Vec3::z() * 0.05, -Vec3::z() * 0.05];
        for i in 1..lat {
            let th = std::f64::consts::PI * i as f64 / lat as f64;
            for j in 0..lon {
                let ph = std::f64::consts::TAU * j as f64 / lon as f64;
                v.push(Vec3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()) * 0.05);
            }
        }
        let ring = |i: usize, j: usize| (2 + (i - 1) * lon + j % lon) as u32;
        let mut t = Vec::new();
        for j in 0..lon {
            t.push([0, ring(1, j), ring(1, j + 1)]);
            t.push([1, ring(lat - 1, j + 1), ring(lat - 1, j)]);
            for i in 1..lat - 1 {
                t.push([ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)]);
                t.push([ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)]);
            }
        }
        (v, t)
    }

    /// Why our own BVH: on the benchmark's 49,600-triangle sphere, the
    /// nodes bounded, primitives handed over and exact segment-triangle
    /// evaluations per query of (1) parry's `find_best` (cold: it cannot
    /// start from a known triangle), (2) ours cold, (3) ours warm (a
    /// segment moving 0.1 mm per query, as a link does per 1 ms step), and
    /// (4) ours with a caller's limit below the answer (a farther link of
    /// the closest-pair scan). Asserts every answer equals brute force.
    #[test]
    fn nearest_triangle_search_figures() {
        use parry3d_f64::partitioning::{BvhBuildStrategy, BvhLeafCost};
        struct Leaf(f64);
        impl BvhLeafCost for Leaf {
            fn cost(&self) -> f64 {
                self.0
            }
        }
        let (v, t) = sphere_mesh();
        let started = std::time::Instant::now();
        let mesh = TriMesh::new(v, t).unwrap();
        let build = started.elapsed();
        let brute = |a: &Vec3, b: &Vec3| {
            (0..mesh.triangles.len())
                .map(|k| {
                    closest_segment_triangle(a, b, &mesh.triangle(k))
                        .dist2
                        .sqrt()
                })
                .fold(f64::INFINITY, f64::min)
        };
        // parry's BVH of the same triangle boxes, searched with the same
        // box bound as before this change.
        let aabbs = mesh.triangles.iter().enumerate().map(|(k, tr)| {
            let [a, b, c] = tr.map(|i| mesh.vertices[i as usize]);
            let aabb = Aabb::new(to_glam(&a.inf(&b).inf(&c)), to_glam(&a.sup(&b).sup(&c)));
            (k, aabb)
        });
        let parry_bvh = parry3d_f64::partitioning::Bvh::from_iter(BvhBuildStrategy::Binned, aabbs);
        let queries = 200;
        let segment = |k: usize| {
            let e = Vec3::new(0.0, 1e-4 * k as f64, 1e-4 * k as f64);
            (
                Vec3::new(0.08, -0.1, 0.02) + e,
                Vec3::new(0.07, 0.2, 0.05) + e,
            )
        };
        let (mut parry_nodes, mut parry_leaves) = (0usize, 0usize);
        let (mut cold, mut warm, mut limited) = (
            SearchStats::default(),
            SearchStats::default(),
            SearchStats::default(),
        );
        let mut limited_found = 0;
        let started = std::time::Instant::now();
        for k in 0..queries {
            let (a, b) = segment(k);
            mesh.nearest_within(&a, &b, f64::INFINITY, &mut warm);
        }
        let warm_us = started.elapsed().as_secs_f64() * 1e6 / queries as f64;
        for k in 0..queries {
            let (a, b) = segment(k);
            let want = brute(&a, &b);
            let bound = crate::geometry::broad_phase::CapsuleBound::new(&a, &b, 0.0);
            let (nodes, leaves) = (std::cell::Cell::new(0), std::cell::Cell::new(0));
            let got = parry_bvh.find_best(
                f64::INFINITY,
                |node, _| {
                    nodes.set(nodes.get() + 1);
                    bound.lower_bound_support(node)
                },
                |leaf, best| {
                    // The same triangle bounds as ours before the exact routine.
                    let k = leaf as usize;
                    let tri = mesh.triangle(k);
                    let n = &mesh.face_normals[k];
                    let (da, db) = (n.dot(&(a - tri[0])), n.dot(&(b - tri[0])));
                    if da * db > 0.0 && da.abs().min(db.abs()) - LB_MARGIN >= best {
                        return None;
                    }
                    if support_lower_bound(&a, &b, &tri) >= best {
                        return None;
                    }
                    leaves.set(leaves.get() + 1);
                    Some(Leaf(closest_segment_triangle(&a, &b, &tri).dist2.sqrt()))
                },
            );
            assert_eq!(got.map(|g| g.1 .0), Some(want));
            parry_nodes += nodes.get();
            parry_leaves += leaves.get();
            // Cold: no warm start.
            mesh.hints.set(&a, &b, u32::MAX);
            let got = mesh.nearest_within(&a, &b, f64::INFINITY, &mut cold);
            assert_eq!(got.map(|g| g.1.dist2.sqrt()), Some(want));
            // Warm, below a limit of 90 % of the answer: nothing found.
            let got = mesh.nearest_within(&a, &b, 0.9 * want, &mut limited);
            limited_found += usize::from(got.is_some());
            let got = mesh.nearest_within(&a, &b, f64::INFINITY, &mut SearchStats::default());
            assert_eq!(got.map(|g| g.1.dist2.sqrt()), Some(want));
        }
        assert_eq!(limited_found, 0);
        let per = |x: u32| x as f64 / queries as f64;
        println!(
            "sphere mesh {} triangles: build {:.1} ms, {} nodes; per query: parry find_best (cold) {:.0} nodes, {:.0} exact; ours cold {:.0} nodes, {:.0} handed over, {:.1} exact; ours warm {:.0} nodes, {:.1} handed over, {:.1} exact ({warm_us:.2} us); ours below a limit {:.0} nodes, {:.1} exact",
            mesh.triangles.len(),
            build.as_secs_f64() * 1e3,
            mesh.bvh.node_count(),
            parry_nodes as f64 / queries as f64,
            parry_leaves as f64 / queries as f64,
            per(cold.nodes),
            per(cold.primitives),
            per(cold.exact),
            per(warm.nodes),
            per(warm.primitives),
            per(warm.exact),
            per(limited.nodes),
            per(limited.exact),
        );
        assert!(warm.exact < cold.exact);
    }
}
