//! The bounding-volume hierarchy of mesh triangles and cloud points: a flat
//! array of axis-aligned boxes built by binned SAH, and an ordered
//! depth-first nearest search that takes a warm start and a limit.
//!
//! Why not parry's `Bvh`: its `find_best` gives neither the node index nor a
//! way to start from a known primitive below a caller's limit, and its
//! nodes carry data the searches here do not use (64 B per node, two nodes
//! per leaf of one primitive). Here a leaf holds up to `leaf_max`
//! primitives, a node is 56 B, and the search
//! ([`Bvh::nearest`]) starts from the caller's best (a warm-start primitive
//! or the limit above which the caller has no use for an answer), visits the
//! nearer child first and skips every node whose lower bound exceeds the
//! best so far. The answer is the exact minimum over the primitives: a node
//! or primitive is skipped only when a certified lower bound of its
//! distance is above the best.
//!
//! Node bounds: a box and a slab (the primitives lie between two planes of
//! normal n: the summed face normals of a node's triangles, or the least
//! principal axis of its points). The lower bound of a node is the largest
//! of the gap between the segment's box and the node's, the gap between
//! the segment's and the slab's projections on n, and the support bound
//! |p - c| - h_K(u) (p the segment point nearest the box centre c, u the
//! unit vector from c to p, h_K the support function of K = box ∩ slab,
//! evaluated exactly as the infimal convolution min over lambda of
//! h_box(u - lambda n) + h_slab(lambda n), a convex piecewise-linear
//! function of lambda whose minimum is at one of its four breakpoints). For
//! a nearly flat patch of surface facing the segment the slab is thin and
//! the bound is tight to second order, where the box alone is loose by up
//! to its half diagonal.
//!
//! Build: the surface-area heuristic over 16 bins of the centroids along
//! the widest axis (Wald 2007, "On fast construction of SAH-based bounding
//! volume hierarchies"), a median split where the bins do not separate the
//! centroids or below depth [`SAH_DEPTH`]; so the depth stays below
//! [`MAX_DEPTH`] for any input and the search stack is a fixed array.

use crate::math::Vec3;

/// Bins of the SAH sweep.
const BINS: usize = 16;
/// Nodes of at most this many primitives get a slab (above, where a
/// surface patch is curved, the box alone is about as tight).
const SLAB_MAX: usize = 512;
/// Below this depth every split is a median split (the depth bound).
const SAH_DEPTH: u32 = 64;
/// Largest depth of a tree: SAH_DEPTH plus the halvings of 2^32 primitives.
pub(crate) const MAX_DEPTH: usize = SAH_DEPTH as usize + 33;
/// Margin [m] of the box lower bounds against rounding (plus a relative
/// 1e-14 of the largest coordinate).
const LB_MARGIN: f64 = 1e-12;

/// A node: its box (lower and upper corners [m]) and a slab holding its
/// primitives (unit normal `n`, or zero for none, and the interval
/// `[s_lo, s_hi]` of n.(x - c) over them, c the box centre [m]); a leaf
/// when `count > 0` (primitives `order[first..first + count]`), otherwise
/// its children are nodes `first` and `first + 1`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Node {
    lo: [f64; 3],
    hi: [f64; 3],
    n: [f64; 3],
    s_lo: f64,
    s_hi: f64,
    first: u32,
    count: u32,
}

/// What mesh and cloud searches did: nodes whose bound was computed and
/// primitives handed to the leaf test (for the figures; see
/// [`take_search_stats`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Searches (one per capsule-mesh or capsule-cloud query, two for a
    /// query searched again in full).
    pub queries: u32,
    /// Node bounds computed.
    pub nodes: u32,
    /// Primitives handed to the leaf callback.
    pub primitives: u32,
    /// Exact distance evaluations (primitives a cheaper bound did not rule
    /// out, and the warm start).
    pub exact: u32,
    /// Searches of a closed mesh run again without the limit (the limited
    /// one found no surface near an axis that may be inside).
    pub full_searches: u32,
    /// Queries answered from a caller's list of near triangles, no tree
    /// (also counted in `queries`).
    pub listed: u32,
}

impl SearchStats {
    /// The counts of `self` since `before` (an earlier copy).
    pub(crate) fn since(&self, before: &SearchStats) -> SearchStats {
        SearchStats {
            queries: self.queries - before.queries,
            nodes: self.nodes - before.nodes,
            primitives: self.primitives - before.primitives,
            exact: self.exact - before.exact,
            full_searches: self.full_searches - before.full_searches,
            listed: self.listed - before.listed,
        }
    }

    /// Adds `other`'s counts (wrapping).
    pub(crate) fn add(&mut self, other: &SearchStats) {
        self.queries = self.queries.wrapping_add(other.queries);
        self.nodes = self.nodes.wrapping_add(other.nodes);
        self.primitives = self.primitives.wrapping_add(other.primitives);
        self.exact = self.exact.wrapping_add(other.exact);
        self.full_searches = self.full_searches.wrapping_add(other.full_searches);
        self.listed = self.listed.wrapping_add(other.listed);
    }
}

thread_local! {
    /// Every search's counts on this thread since the last
    /// [`take_search_stats`].
    static TOTALS: std::cell::Cell<SearchStats> = const {
        std::cell::Cell::new(SearchStats {
            queries: 0,
            nodes: 0,
            primitives: 0,
            exact: 0,
            full_searches: 0,
            listed: 0,
        })
    };
}

/// Adds one query's counts to this thread's totals.
#[inline]
pub(crate) fn record(stats: &SearchStats) {
    TOTALS.with(|t| {
        let mut sum = t.get();
        sum.add(stats);
        t.set(sum);
    });
}

/// The counts of every mesh and cloud search made on this thread since the
/// last call (counters wrap at 2^32), reset to zero: what a step costs, for
/// benchmarks and figures.
pub fn take_search_stats() -> SearchStats {
    TOTALS.with(|t| t.replace(SearchStats::default()))
}

/// A BVH over primitives given by their boxes.
#[derive(Clone, Debug)]
pub(crate) struct Bvh {
    nodes: Vec<Node>,
    /// Primitive indices in leaf order.
    order: Vec<u32>,
}

/// The primitives of a hierarchy, with what their slabs need.
pub(crate) enum Prims<'a> {
    /// Points [m]; slab normals: the least principal axis of a node's
    /// points.
    Points(&'a [Vec3]),
    /// Triangles (indices into `vertices` [m]); slab normals: the sum of
    /// `area_normals` (one per triangle) over a node.
    Triangles {
        vertices: &'a [Vec3],
        triangles: &'a [[u32; 3]],
        area_normals: &'a [[f64; 3]],
    },
}

impl Prims<'_> {
    fn len(&self) -> usize {
        match self {
            Prims::Points(p) => p.len(),
            Prims::Triangles { triangles, .. } => triangles.len(),
        }
    }

    /// The box (lower, upper corner [m]) of primitive `i`.
    #[inline]
    fn bbox(&self, i: usize) -> ([f64; 3], [f64; 3]) {
        match self {
            Prims::Points(p) => {
                let p = [p[i].x, p[i].y, p[i].z];
                (p, p)
            }
            Prims::Triangles {
                vertices,
                triangles,
                ..
            } => {
                let [a, b, c] = triangles[i].map(|k| vertices[k as usize]);
                let (lo, hi) = (a.inf(&b).inf(&c), a.sup(&b).sup(&c));
                ([lo.x, lo.y, lo.z], [hi.x, hi.y, hi.z])
            }
        }
    }
}

/// A primitive during the build: its box and index.
#[derive(Clone, Copy)]
struct Record {
    lo: [f64; 3],
    hi: [f64; 3],
    index: u32,
}

impl Record {
    #[inline]
    fn centroid(&self) -> [f64; 3] {
        [0, 1, 2].map(|i| 0.5 * (self.lo[i] + self.hi[i]))
    }
}

/// The union of boxes, and of their centroids.
#[derive(Clone, Copy)]
struct Span {
    lo: [f64; 3],
    hi: [f64; 3],
}

impl Span {
    const EMPTY: Span = Span {
        lo: [f64::INFINITY; 3],
        hi: [f64::NEG_INFINITY; 3],
    };

    #[inline]
    fn grow(&mut self, lo: &[f64; 3], hi: &[f64; 3]) {
        for i in 0..3 {
            self.lo[i] = self.lo[i].min(lo[i]);
            self.hi[i] = self.hi[i].max(hi[i]);
        }
    }

    /// Half the surface area [m^2] (0 for an empty span).
    fn half_area(&self) -> f64 {
        let e = [0, 1, 2].map(|i| (self.hi[i] - self.lo[i]).max(0.0));
        e[0] * e[1] + e[1] * e[2] + e[2] * e[0]
    }
}

/// The box of `range`'s boxes and the box of their centroids.
fn spans(range: &[Record]) -> (Span, Span) {
    let (mut span, mut cspan) = (Span::EMPTY, Span::EMPTY);
    for r in range {
        span.grow(&r.lo, &r.hi);
        let c = r.centroid();
        cspan.grow(&c, &c);
    }
    (span, cspan)
}

impl Bvh {
    /// The hierarchy of `prims` (finite coordinates), at most `leaf_max`
    /// (>= 1) per leaf.
    ///
    /// Top down, one pass over a node's primitives for the SAH bins (which
    /// also give both children's boxes and centroid boxes) and one to
    /// partition them in place; then the slabs bottom up over the
    /// primitives in leaf order, where each node's are contiguous (normal
    /// sums and point moments merged from the children).
    pub(crate) fn build(prims: Prims<'_>, leaf_max: usize) -> Self {
        let leaf_max = leaf_max.max(1);
        let n = prims.len();
        // Partitioned in place, so every pass reads its range in order.
        let mut records: Vec<Record> = (0..n)
            .map(|i| {
                let (lo, hi) = prims.bbox(i);
                Record {
                    lo,
                    hi,
                    index: i as u32,
                }
            })
            .collect();
        let mut nodes = Vec::with_capacity(2 * n.div_ceil(leaf_max) + 1);
        // The primitives of each node: records[first..end].
        let mut ranges: Vec<(u32, u32)> = Vec::with_capacity(nodes.capacity());
        let empty = Node {
            lo: [0.0; 3],
            hi: [0.0; 3],
            n: [0.0; 3],
            s_lo: 0.0,
            s_hi: 0.0,
            first: 0,
            count: 0,
        };
        nodes.push(empty);
        ranges.push((0, n as u32));
        let (span, cspan) = spans(&records);
        // (node, first, end, depth, its box, its centroids' box) to fill.
        let mut work = vec![(0usize, 0usize, n, 0u32, span, cspan)];
        while let Some((node, first, end, level, span, cspan)) = work.pop() {
            let range = &mut records[first..end];
            let count = range.len();
            nodes[node].lo = span.lo;
            nodes[node].hi = span.hi;
            ranges[node] = (first as u32, end as u32);
            if count <= leaf_max {
                nodes[node].first = first as u32;
                nodes[node].count = count as u32;
                continue;
            }
            let width = [0, 1, 2].map(|i| cspan.hi[i] - cspan.lo[i]);
            let axis = (0..3).fold(0, |m, i| if width[i] > width[m] { i } else { m });
            let split = if width[axis] > 0.0 && level < SAH_DEPTH {
                sah_split(range, axis, cspan.lo[axis], width[axis])
            } else {
                None
            };
            let (mid, left_spans, right_spans) = match split {
                Some(split) => split,
                None => {
                    // Median split (by index where the centroids coincide).
                    let half = count / 2;
                    range.select_nth_unstable_by(half, |a, b| {
                        a.centroid()[axis].total_cmp(&b.centroid()[axis])
                    });
                    (half, spans(&range[..half]), spans(&range[half..]))
                }
            };
            let mid = first + mid;
            let left = nodes.len();
            nodes[node].first = left as u32;
            nodes.push(empty);
            nodes.push(empty);
            ranges.push((0, 0));
            ranges.push((0, 0));
            work.push((left + 1, mid, end, level + 1, right_spans.0, right_spans.1));
            work.push((left, first, mid, level + 1, left_spans.0, left_spans.1));
        }
        let order: Vec<u32> = records.iter().map(|r| r.index).collect();
        drop(records);
        slabs(&mut nodes, &ranges, &order, &prims);
        nodes.shrink_to_fit();
        Self { nodes, order }
    }

    /// Depth of the tree (0 for a root leaf).
    #[cfg(test)]
    pub(crate) fn depth(&self) -> usize {
        let mut stack = vec![(0usize, 0usize)];
        let mut depth = 0;
        while let Some((i, level)) = stack.pop() {
            depth = depth.max(level);
            let n = &self.nodes[i];
            if n.count == 0 && !self.nodes.is_empty() {
                stack.push((n.first as usize, level + 1));
                stack.push((n.first as usize + 1, level + 1));
            }
        }
        depth
    }

    /// Number of nodes.
    #[cfg(test)]
    pub(crate) fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Heap bytes held (nodes and the primitive order).
    pub(crate) fn heap_bytes(&self) -> usize {
        self.nodes.capacity() * std::mem::size_of::<Node>() + self.order.capacity() * 4
    }

    /// True when the ray from `p` [m] along coordinate axis `axis`
    /// (towards +infinity when `positive`, else -infinity) meets no leaf
    /// box, so no primitive: comparisons only, no rounding. A point not
    /// finite meets nothing.
    pub(crate) fn axis_ray_misses(
        &self,
        p: &[f64; 3],
        axis: usize,
        positive: bool,
        stats: &mut SearchStats,
    ) -> bool {
        let (j, k) = ((axis + 1) % 3, (axis + 2) % 3);
        let meets = |n: &Node| {
            n.lo[j] <= p[j]
                && p[j] <= n.hi[j]
                && n.lo[k] <= p[k]
                && p[k] <= n.hi[k]
                && if positive {
                    p[axis] <= n.hi[axis]
                } else {
                    n.lo[axis] <= p[axis]
                }
        };
        if self.nodes.is_empty() {
            return true;
        }
        // Both children pushed per level: at most MAX_DEPTH + 1 entries.
        let mut stack = [0u32; MAX_DEPTH + 2];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top] as usize];
            stats.nodes += 1;
            if !meets(node) {
                continue;
            }
            if node.count > 0 {
                return false;
            }
            stack[top] = node.first;
            stack[top + 1] = node.first + 1;
            top += 2;
        }
        true
    }

    /// The primitive of least cost, exact: an ordered depth-first search
    /// from `start` (a primitive, its cost and its data, or None) below
    /// `limit`. `node_lb(node, best)` is a lower bound of the cost of every
    /// primitive in a node's box (it may return a weaker one when that is
    /// already above `best`, the least cost so far); `leaf(p, best)` returns the cost and data of
    /// primitive `p`, or None when it cannot cost `best` or less. Returns
    /// the least-cost primitive with cost <= `limit` (ties: the first
    /// found, the start first), or None when every cost is above `limit`.
    #[inline]
    pub(crate) fn nearest<T>(
        &self,
        node_lb: impl Fn(&Node, f64) -> f64,
        limit: f64,
        start: Option<(u32, f64, T)>,
        mut leaf: impl FnMut(u32, f64) -> Option<(f64, T)>,
        stats: &mut SearchStats,
    ) -> Option<(u32, f64, T)> {
        let mut found = start.filter(|s| s.1 <= limit);
        let mut best = found.as_ref().map_or(limit, |s| s.1);
        let Some(root) = self.nodes.first() else {
            return found;
        };
        stats.nodes += 1;
        let root_lb = node_lb(root, best);
        if root_lb.is_nan() || root_lb > best {
            return found;
        }
        let mut stack = [(0u32, 0.0f64); MAX_DEPTH + 1];
        let mut top = 0;
        let mut current = 0usize;
        loop {
            let node = &self.nodes[current];
            if node.count > 0 {
                let range = node.first as usize..(node.first + node.count) as usize;
                for &p in &self.order[range] {
                    stats.primitives += 1;
                    if let Some((cost, data)) = leaf(p, best) {
                        if cost < best || (found.is_none() && cost <= best) {
                            best = cost;
                            found = Some((p, cost, data));
                        }
                    }
                }
            } else {
                let left = node.first as usize;
                let (l, r) = (&self.nodes[left], &self.nodes[left + 1]);
                stats.nodes += 2;
                let (lb_l, lb_r) = (node_lb(l, best), node_lb(r, best));
                let (near, lb_near, far, lb_far) = if lb_l <= lb_r {
                    (left, lb_l, left + 1, lb_r)
                } else {
                    (left + 1, lb_r, left, lb_l)
                };
                if lb_near <= best {
                    if lb_far <= best {
                        // The depth bound keeps `top` within the stack.
                        stack[top] = (far as u32, lb_far);
                        top += 1;
                    }
                    current = near;
                    continue;
                }
            }
            loop {
                if top == 0 {
                    return found;
                }
                top -= 1;
                let (node, lb) = stack[top];
                if lb <= best {
                    current = node as usize;
                    break;
                }
            }
        }
    }
}

/// `v` scaled to unit length, or zero when it has none.
fn unit(v: [f64; 3]) -> [f64; 3] {
    let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if norm > 0.0 && norm.is_finite() {
        v.map(|x| x / norm)
    } else {
        [0.0; 3]
    }
}

/// The six distinct entries of d d^T in the order the scatter uses
/// (xx, yy, zz, xy, xz, yz).
fn outer6(d: [f64; 3]) -> [f64; 6] {
    [
        d[0] * d[0],
        d[1] * d[1],
        d[2] * d[2],
        d[0] * d[1],
        d[0] * d[2],
        d[1] * d[2],
    ]
}

/// The unit eigenvector of the least eigenvalue of the covariance `cov`
/// (xx, yy, zz, xy, xz, yz), in closed form (Smith 1961 for the
/// eigenvalues, the largest cross product of two rows of A - lambda I for
/// the vector); zero when it is not defined (isotropic or degenerate).
fn least_axis(cov: &[f64; 6]) -> [f64; 3] {
    let [a00, a11, a22, a01, a02, a12] = *cov;
    let q = (a00 + a11 + a22) / 3.0;
    let p1 = a01 * a01 + a02 * a02 + a12 * a12;
    let p2 = (a00 - q).powi(2) + (a11 - q).powi(2) + (a22 - q).powi(2) + 2.0 * p1;
    if p2.is_nan() || p2 <= 0.0 {
        return [0.0; 3];
    }
    let p = (p2 / 6.0).sqrt();
    let b = [
        [(a00 - q) / p, a01 / p, a02 / p],
        [a01 / p, (a11 - q) / p, a12 / p],
        [a02 / p, a12 / p, (a22 - q) / p],
    ];
    let det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1])
        - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0])
        + b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
    let phi = (0.5 * det).clamp(-1.0, 1.0).acos() / 3.0;
    let least = q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos();
    let rows = [
        [a00 - least, a01, a02],
        [a01, a11 - least, a12],
        [a02, a12, a22 - least],
    ];
    let cross = |u: &[f64; 3], v: &[f64; 3]| {
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    };
    let norm2 = |v: &[f64; 3]| v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    let best = [
        cross(&rows[0], &rows[1]),
        cross(&rows[0], &rows[2]),
        cross(&rows[1], &rows[2]),
    ]
    .into_iter()
    .max_by(|u, v| norm2(u).total_cmp(&norm2(v)))
    .unwrap_or([0.0; 3]);
    unit(best)
}

/// The SAH split of `range` (centroids along `axis` from `lo`, width
/// `width` > 0) over 16 bins: partitions `range` and returns the size of
/// the left part and both parts' box and centroid box, or None when every
/// centroid falls in one bin.
#[allow(clippy::type_complexity)]
fn sah_split(
    range: &mut [Record],
    axis: usize,
    lo: f64,
    width: f64,
) -> Option<(usize, (Span, Span), (Span, Span))> {
    let scale = BINS as f64 / width;
    let bin = |r: &Record| {
        let c = 0.5 * (r.lo[axis] + r.hi[axis]);
        (((c - lo) * scale) as usize).min(BINS - 1)
    };
    let mut spans = [Span::EMPTY; BINS];
    let mut cspans = [Span::EMPTY; BINS];
    let mut counts = [0usize; BINS];
    for r in range.iter() {
        let b = bin(r);
        spans[b].grow(&r.lo, &r.hi);
        let c = r.centroid();
        cspans[b].grow(&c, &c);
        counts[b] += 1;
    }
    // Area times count of the bins right of each split.
    let mut right_cost = [0.0; BINS];
    let mut acc = Span::EMPTY;
    let mut n = 0;
    for b in (1..BINS).rev() {
        acc.grow(&spans[b].lo, &spans[b].hi);
        n += counts[b];
        right_cost[b] = acc.half_area() * n as f64;
    }
    let mut acc = Span::EMPTY;
    let mut n = 0;
    let mut best: Option<(f64, usize)> = None;
    for split in 1..BINS {
        acc.grow(&spans[split - 1].lo, &spans[split - 1].hi);
        n += counts[split - 1];
        if n == 0 || n == range.len() {
            continue;
        }
        let cost = acc.half_area() * n as f64 + right_cost[split];
        if best.is_none_or(|(c, _)| cost < c) {
            best = Some((cost, split));
        }
    }
    let (_, split) = best?;
    let union = |bins: &[Span]| {
        bins.iter().fold(Span::EMPTY, |mut u, b| {
            u.grow(&b.lo, &b.hi);
            u
        })
    };
    let left_spans = (union(&spans[..split]), union(&cspans[..split]));
    let right_spans = (union(&spans[split..]), union(&cspans[split..]));
    let mut left = 0;
    for i in 0..range.len() {
        if bin(&range[i]) < split {
            range.swap(left, i);
            left += 1;
        }
    }
    Some((left, left_spans, right_spans))
}

/// The slabs of every node of at most [`SLAB_MAX`] primitives (`ranges`:
/// each node's span of `order`, the primitives in leaf order), bottom up
/// (children come after their parent in `nodes`): the normal (the summed
/// area normals, or the least principal axis of the points, merged from
/// the children) and the interval of n.(x - c) over the primitives, c the
/// box centre; all zero without a normal.
fn slabs(nodes: &mut [Node], ranges: &[(u32, u32)], order: &[u32], prims: &Prims<'_>) {
    let small = |i: usize| ranges[i].1 - ranges[i].0 <= SLAB_MAX as u32;
    match prims {
        Prims::Triangles {
            vertices,
            triangles,
            area_normals,
        } => {
            // Vertex coordinates in leaf order, read in sequence below.
            let corners: Vec<[[f64; 3]; 3]> = order
                .iter()
                .map(|&k| triangles[k as usize].map(|v| vertices[v as usize].into()))
                .collect();
            let mut sums = vec![[0.0; 3]; nodes.len()];
            for i in (0..nodes.len()).rev() {
                if !small(i) {
                    continue;
                }
                let (first, end) = (ranges[i].0 as usize, ranges[i].1 as usize);
                let sum = if nodes[i].count > 0 {
                    let mut sum = [0.0; 3];
                    for &k in &order[first..end] {
                        let v = &area_normals[k as usize];
                        (0..3).for_each(|j| sum[j] += v[j]);
                    }
                    sum
                } else {
                    let (l, r) = (
                        &sums[nodes[i].first as usize],
                        &sums[nodes[i].first as usize + 1],
                    );
                    [l[0] + r[0], l[1] + r[1], l[2] + r[2]]
                };
                sums[i] = sum;
                let n = unit(sum);
                set_slab(&mut nodes[i], n, corners[first..end].iter().flatten());
            }
        }
        Prims::Points(points) => {
            let coords: Vec<[f64; 3]> = order.iter().map(|&k| points[k as usize].into()).collect();
            // Count, mean and scatter matrix (xx, yy, zz, xy, xz, yz) per
            // node, merged pairwise (Chan, Golub and LeVeque 1979).
            let mut moments = vec![(0.0, [0.0; 3], [0.0; 6]); nodes.len()];
            for i in (0..nodes.len()).rev() {
                if !small(i) {
                    continue;
                }
                let (first, end) = (ranges[i].0 as usize, ranges[i].1 as usize);
                let m = if nodes[i].count > 0 {
                    let part = &coords[first..end];
                    let count = part.len() as f64;
                    let mut mean = [0.0; 3];
                    for c in part {
                        (0..3).for_each(|j| mean[j] += c[j]);
                    }
                    let mean = mean.map(|x| x / count);
                    let mut scatter = [0.0; 6];
                    for c in part {
                        let m = outer6([c[0] - mean[0], c[1] - mean[1], c[2] - mean[2]]);
                        (0..6).for_each(|j| scatter[j] += m[j]);
                    }
                    (count, mean, scatter)
                } else {
                    let left = nodes[i].first as usize;
                    let ((na, ma, sa), (nb, mb, sb)) = (moments[left], moments[left + 1]);
                    let count = na + nb;
                    let d = [mb[0] - ma[0], mb[1] - ma[1], mb[2] - ma[2]];
                    let mean = [0, 1, 2].map(|j| ma[j] + d[j] * nb / count);
                    let w = na * nb / count;
                    let dd = outer6(d);
                    let scatter = [0, 1, 2, 3, 4, 5].map(|j| sa[j] + sb[j] + dd[j] * w);
                    (count, mean, scatter)
                };
                moments[i] = m;
                let n = least_axis(&m.2.map(|x| x / m.0));
                set_slab(&mut nodes[i], n, coords[first..end].iter());
            }
        }
    }
}

/// Sets `node`'s slab normal `n` and the interval of n.(x - c) over the
/// points `xs` [m], c the box centre (all zero without a normal).
fn set_slab<'a>(node: &mut Node, n: [f64; 3], xs: impl Iterator<Item = &'a [f64; 3]>) {
    if n == [0.0; 3] {
        (node.n, node.s_lo, node.s_hi) = ([0.0; 3], 0.0, 0.0);
        return;
    }
    let center = [0, 1, 2].map(|i| 0.5 * (node.lo[i] + node.hi[i]));
    let nc = n[0] * center[0] + n[1] * center[1] + n[2] * center[2];
    let (mut s_lo, mut s_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in xs {
        let d = n[0] * x[0] + n[1] * x[1] + n[2] * x[2];
        s_lo = s_lo.min(d);
        s_hi = s_hi.max(d);
    }
    (node.n, node.s_lo, node.s_hi) = (n, s_lo - nc, s_hi - nc);
}

/// A segment a-b prepared for lower bounds of its distance to node boxes.
pub(crate) struct SegmentBound {
    a: [f64; 3],
    d: [f64; 3],
    /// 1 / |d|^2 (0 for a point).
    inv_len2: f64,
    /// The segment's box.
    lo: [f64; 3],
    hi: [f64; 3],
    /// Rounding margin [m].
    margin: f64,
}

impl SegmentBound {
    /// The segment a-b [m], in a frame where the coordinates of every
    /// primitive are at most `scale` [m] in absolute value.
    pub(crate) fn new(a: &Vec3, b: &Vec3, scale: f64) -> Self {
        let d = b - a;
        let len2 = d.norm_squared();
        Self {
            a: [a.x, a.y, a.z],
            d: [d.x, d.y, d.z],
            inv_len2: if len2 > 0.0 { 1.0 / len2 } else { 0.0 },
            lo: [a.x.min(b.x), a.y.min(b.y), a.z.min(b.z)],
            hi: [a.x.max(b.x), a.y.max(b.y), a.z.max(b.z)],
            margin: LB_MARGIN + 1e-14 * scale.max(a.amax()).max(b.amax()),
        }
    }

    /// A lower bound [m] of the distance from the segment to every point
    /// of the node's box ∩ slab (possibly slightly below 0): the largest of
    /// the gap between the segment's box and the node's, the gap between
    /// the projections on the slab normal, and the support bound
    /// |p - c| - h_K(u) (p the segment point nearest the box centre c, u
    /// the unit vector from c to p: every segment point y has
    /// u.(y - c) >= |p - c| since p is a projection on a convex set, every
    /// point x of K has u.(x - c) <= h_K(u)); minus the rounding margin.
    #[inline]
    #[cfg(test)]
    pub(crate) fn lower_bound(&self, node: &Node) -> f64 {
        self.lower_bound_above(node, f64::INFINITY)
    }

    /// [`SegmentBound::lower_bound`], or the box gap alone (minus the
    /// margin) when that is already above `floor` [m]: the box is tested
    /// first, the slab and the support bound only for a node the box does
    /// not rule out.
    #[inline]
    pub(crate) fn lower_bound_above(&self, node: &Node, floor: f64) -> f64 {
        let (lo, hi) = (&node.lo, &node.hi);
        let mut gap2 = 0.0;
        for i in 0..3 {
            let gap = (lo[i] - self.hi[i]).max(self.lo[i] - hi[i]).max(0.0);
            gap2 += gap * gap;
        }
        let box_bound = gap2.sqrt() - self.margin;
        if box_bound > floor {
            return box_bound;
        }
        let mut dot = 0.0;
        let (mut rel, mut half) = ([0.0; 3], [0.0; 3]);
        for i in 0..3 {
            half[i] = 0.5 * (hi[i] - lo[i]);
            rel[i] = 0.5 * (lo[i] + hi[i]) - self.a[i];
            dot += rel[i] * self.d[i];
        }
        let n = &node.n;
        // Projections of the segment's ends on n, relative to the centre.
        let na = -(n[0] * rel[0] + n[1] * rel[1] + n[2] * rel[2]);
        let nb = na + n[0] * self.d[0] + n[1] * self.d[1] + n[2] * self.d[2];
        let slab_gap = (node.s_lo - na.max(nb)).max(na.min(nb) - node.s_hi);
        let t = (dot * self.inv_len2).clamp(0.0, 1.0);
        let w = [0, 1, 2].map(|i| t * self.d[i] - rel[i]);
        let dist = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let support_bound = if dist > 0.0 {
            // h_K(w) = min over mu of f(mu) (the infimal convolution of
            // the box's and the slab's support functions); every mu gives
            // an upper bound: 0 (the box) and w.n (w without its normal
            // part, the minimiser for a thin slab facing the segment), so
            // no division. The bound is |w| - h_K(w) / |w|.
            let f = |mu: f64| {
                let slab = if mu >= 0.0 {
                    mu * node.s_hi
                } else {
                    mu * node.s_lo
                };
                half[0] * (w[0] - mu * n[0]).abs()
                    + half[1] * (w[1] - mu * n[1]).abs()
                    + half[2] * (w[2] - mu * n[2]).abs()
                    + slab
            };
            let wn = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
            let support = f(0.0).min(f(wn));
            (dist * dist - support) / dist
        } else {
            f64::NEG_INFINITY
        };
        box_bound.max(slab_gap.max(support_bound) - self.margin)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Lcg;

    fn point_boxes(points: &[Vec3]) -> Vec<([f64; 3], [f64; 3])> {
        points
            .iter()
            .map(|p| ([p.x, p.y, p.z], [p.x, p.y, p.z]))
            .collect()
    }

    /// The BVH of points (slabs by principal axes).
    fn point_bvh(points: &[Vec3], leaf_max: usize) -> Bvh {
        Bvh::build(Prims::Points(points), leaf_max)
    }

    /// Every point lies in its leaf's slab.
    fn check_slabs(bvh: &Bvh, points: &[Vec3]) {
        for node in bvh.nodes.iter().filter(|n| n.count > 0) {
            let c = (Vec3::from(node.lo) + Vec3::from(node.hi)) / 2.0;
            let n = Vec3::from(node.n);
            for &p in &bvh.order[node.first as usize..(node.first + node.count) as usize] {
                let x = n.dot(&(points[p as usize] - c));
                assert!(node.s_lo - 1e-12 <= x && x <= node.s_hi + 1e-12);
            }
        }
    }

    fn distance_point_segment(a: &Vec3, b: &Vec3, c: &Vec3) -> f64 {
        let d = b - a;
        let t = ((c - a).dot(&d) / d.norm_squared().max(1e-300)).clamp(0.0, 1.0);
        (a + d * t - c).norm()
    }

    /// Every primitive sits in its leaf's box, each leaf holds 1..=leaf_max
    /// primitives, each primitive is in exactly one leaf, and a parent's
    /// box holds its children's.
    fn check_tree(bvh: &Bvh, boxes: &[([f64; 3], [f64; 3])], leaf_max: usize) {
        let mut seen = vec![0u32; boxes.len()];
        let mut stack = vec![0usize];
        while let Some(i) = stack.pop() {
            let n = &bvh.nodes[i];
            if n.count > 0 {
                assert!(n.count as usize <= leaf_max);
                for &p in &bvh.order[n.first as usize..(n.first + n.count) as usize] {
                    seen[p as usize] += 1;
                    let (lo, hi) = &boxes[p as usize];
                    assert!((0..3).all(|k| n.lo[k] <= lo[k] && hi[k] <= n.hi[k]));
                }
            } else {
                for c in [n.first as usize, n.first as usize + 1] {
                    let m = &bvh.nodes[c];
                    assert!((0..3).all(|k| n.lo[k] <= m.lo[k] && m.hi[k] <= n.hi[k]));
                    stack.push(c);
                }
            }
        }
        assert!(seen.iter().all(|&s| s == 1));
        assert!(bvh.depth() <= MAX_DEPTH);
    }

    #[test]
    fn trees_hold_every_primitive_once_within_their_boxes() {
        let mut rng = Lcg::new(4);
        for (n, leaf_max) in [(1, 4), (2, 1), (7, 4), (1000, 4), (5000, 8)] {
            let pts: Vec<Vec3> = (0..n)
                .map(|_| Vec3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 0.0))
                .collect();
            let boxes = point_boxes(&pts);
            let bvh = point_bvh(&pts, leaf_max);
            check_tree(&bvh, &boxes, leaf_max);
            check_slabs(&bvh, &pts);
        }
        // Coincident points and exponentially spaced ones (the worst case
        // of SAH depth) keep the depth bound.
        let same = vec![Vec3::new(0.1, 0.2, 0.3); 3000];
        check_tree(&point_bvh(&same, 2), &point_boxes(&same), 2);
        let spread: Vec<Vec3> = (0..2000).map(|i| Vec3::x() * 1.01f64.powi(i)).collect();
        let boxes = point_boxes(&spread);
        let bvh = point_bvh(&spread, 1);
        check_tree(&bvh, &boxes, 1);
        println!("exponential spacing: depth {}", bvh.depth());
    }

    /// The box and slab bound never exceeds the true distance from the
    /// segment to a point of box ∩ slab (dense samples of random boxes and
    /// slabs, thin ones among them), and it is tighter than the box alone
    /// for thin slabs.
    #[test]
    fn segment_box_bound_is_a_lower_bound() {
        let mut rng = Lcg::new(9);
        let (mut tries, mut samples, mut tighter) = (0usize, 0usize, 0usize);
        for _ in 0..3000 {
            let c = Vec3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            );
            let h = Vec3::new(
                rng.uniform(0.0, 0.5),
                rng.uniform(0.0, 0.5),
                rng.uniform(0.0, 0.5),
            );
            let n = Vec3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            )
            .normalize();
            let reach = h.dot(&n.abs());
            let s_lo = rng.uniform(-reach, reach);
            let s_hi = (s_lo + [1e-3, 0.05, 1.0][tries % 3] * reach).min(reach);
            tries += 1;
            let node = Node {
                lo: [c.x - h.x, c.y - h.y, c.z - h.z],
                hi: [c.x + h.x, c.y + h.y, c.z + h.z],
                n: [n.x, n.y, n.z],
                s_lo,
                s_hi,
                first: 0,
                count: 1,
            };
            let boxed = Node {
                n: [0.0; 3],
                s_lo: 0.0,
                s_hi: 0.0,
                ..node
            };
            let a = Vec3::new(
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
            );
            let b = a * rng.uniform(0.0, 1.0)
                + Vec3::new(rng.uniform(-1.0, 1.0), 0.0, rng.uniform(-1.0, 1.0));
            let bound = SegmentBound::new(&a, &b, 2.0);
            let lb = bound.lower_bound(&node);
            let lb_box = bound.lower_bound(&boxed);
            assert!(lb >= lb_box - 1e-15);
            tighter += usize::from(lb > lb_box + 1e-6);
            let mut near = f64::INFINITY;
            for _ in 0..400 {
                let x = c + Vec3::new(
                    rng.uniform(-h.x, h.x),
                    rng.uniform(-h.y, h.y),
                    rng.uniform(-h.z, h.z),
                );
                let x = x - n * (n.dot(&(x - c)) - rng.uniform(s_lo, s_hi));
                if (0..3).any(|k| (x[k] - c[k]).abs() > h[k]) {
                    continue;
                }
                samples += 1;
                near = near.min(distance_point_segment(&a, &b, &x));
            }
            assert!(lb <= near, "{lb} > {near}");
        }
        println!("box-slab bound: {samples} samples, tighter than the box alone in {tighter} of 3000 cases");
        assert!(samples > 100_000 && tighter > 500);
    }

    /// The search returns the brute-force nearest point, with and without
    /// a warm start, and None exactly when every point is beyond the limit.
    #[test]
    fn nearest_equals_brute_force() {
        let mut rng = Lcg::new(21);
        let pts: Vec<Vec3> = (0..4000)
            .map(|_| {
                Vec3::new(
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-0.2, 0.2),
                )
            })
            .collect();
        let bvh = point_bvh(&pts, 4);
        let mut stats = SearchStats::default();
        for i in 0..500 {
            let a = Vec3::new(
                rng.uniform(-1.5, 1.5),
                rng.uniform(-1.5, 1.5),
                rng.uniform(-1.0, 1.0),
            );
            let b = a + Vec3::new(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0.0);
            let brute = pts
                .iter()
                .map(|c| distance_point_segment(&a, &b, c))
                .fold(f64::INFINITY, f64::min);
            let bound = SegmentBound::new(&a, &b, 1.5);
            let cost =
                |p: u32, _: f64| Some((distance_point_segment(&a, &b, &pts[p as usize]), ()));
            let hinted = (i % 7) as u32;
            let start = Some((hinted, cost(hinted, 0.0).unwrap().0, ()));
            for start in [None, start] {
                let got = bvh.nearest(
                    |n, _| bound.lower_bound(n),
                    f64::INFINITY,
                    start,
                    cost,
                    &mut stats,
                );
                assert_eq!(got.map(|g| g.1), Some(brute));
            }
            let limit = brute * [0.5, 1.0, 2.0][i % 3];
            let got = bvh.nearest(
                |n, best| bound.lower_bound_above(n, best),
                limit,
                None,
                cost,
                &mut stats,
            );
            assert_eq!(got.map(|g| g.1), (brute <= limit).then_some(brute));
        }
    }
}
