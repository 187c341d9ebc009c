//! Time-optimal retiming of a joint path under joint velocity and
//! acceleration limits: TOPP-RA (Pham & Pham 2018, "A new approach to
//! time-optimal path parameterization based on reachability analysis").
//!
//! The waypoints q_0..q_N are joined by a natural cubic spline q(s) (C2) in
//! the joint-space chord length s [rad]. On a grid s_0 < .. < s_K (the knots,
//! subdivided to at least [`RetimeOptions::min_grid`] intervals) the
//! unknowns are x_k = s_dot^2 and u_k = s_ddot, with x_{k+1} = x_k + 2 D_k u_k
//! (constant s_ddot per interval) and, at every grid point and joint j,
//! |q'_j| sqrt(x) <= v_j and |q'_j u + q''_j x| <= a_j. A backward pass
//! computes the controllable sets [lo_k, hi_k] from x_K = 0 (each one an
//! exact two-variable LP: the feasible x of a pair of line envelopes); a
//! greedy forward pass from x_0 = 0 takes the largest admissible u_k.
//! Constraints hold at the grid points; between them the output is checked
//! on its own samples (finite differences) and, where it exceeds a limit,
//! the limits are tightened by the excess and the path retimed again.

use crate::math::VecN;

use super::spline::{CubicSpline, SplineError};

/// Relative excess over a limit that the sample check tolerates (rounding
/// of the finite differences; the acceptance slack is 1e-6).
pub const CHECK_SLACK: f64 = 1e-9;

/// Options of the retimer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RetimeOptions {
    /// At least this many grid intervals.
    pub min_grid: usize,
    /// At least this many grid intervals per waypoint interval (the
    /// constraints hold at the grid points; a finer grid leaves less
    /// between them for the sample check to tighten).
    pub subdivisions: usize,
    /// Output sample interval [s].
    pub sample_dt: f64,
    /// Tightening rounds at most (each after a failed sample check).
    pub max_rounds: usize,
}

impl Default for RetimeOptions {
    fn default() -> Self {
        Self {
            min_grid: 3200,
            subdivisions: 2,
            sample_dt: 1e-3,
            max_rounds: 8,
        }
    }
}

/// Errors of the retimer; each names what is wrong.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum RetimeError {
    /// Fewer than two waypoints.
    #[error("a joint path needs at least two waypoints, got {got}")]
    TooFewWaypoints {
        /// Waypoints given.
        got: usize,
    },
    /// A waypoint equals the previous one.
    #[error("waypoint {index} coincides with the previous one")]
    CoincidentWaypoints {
        /// Index of the waypoint.
        index: usize,
    },
    /// A waypoint has the wrong length or a non-finite value.
    #[error("waypoint {index} is not finite or has the wrong length")]
    BadWaypoint {
        /// Index of the waypoint.
        index: usize,
    },
    /// A limit is not finite and > 0, or the limit vectors have the wrong length.
    #[error("{kind} limit of joint {joint} must be finite and > 0")]
    BadLimit {
        /// `velocity` or `acceleration`.
        kind: &'static str,
        /// Joint index.
        joint: usize,
    },
    /// No admissible parameterization (a path through a point where the
    /// acceleration limits leave no speed).
    #[error("no admissible time parameterization at grid point {index}")]
    Infeasible {
        /// Grid index.
        index: usize,
    },
}

/// Which limit binds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum LimitKind {
    /// Joint velocity limit.
    Velocity,
    /// Joint acceleration limit.
    Acceleration,
}

/// A binding constraint: joint, kind, the share of the grid points where
/// it is active (within 1e-6 relative) and where along the path.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
pub struct Binding {
    /// Joint index.
    pub joint: usize,
    /// Velocity or acceleration.
    pub kind: LimitKind,
    /// Fraction of the grid points where it binds, in [0, 1].
    pub fraction: f64,
    /// Where it binds: intervals [from, to] of the path fraction s / s_end
    /// (joint-space arc length, 0 at the start, 1 at the end), in path
    /// order; the first [`MAX_BINDING_INTERVALS`] only.
    pub path_intervals: Vec<[f64; 2]>,
    /// Number of such intervals, listed or not.
    pub interval_count: usize,
}

/// Intervals listed per binding constraint (keeps a report bounded).
pub const MAX_BINDING_INTERVALS: usize = 32;

/// One output sample of a retimed path.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
pub struct RetimedSample {
    /// Time [s].
    pub t: f64,
    /// Joint values [rad].
    pub q: Vec<f64>,
    /// Joint velocities [rad/s].
    pub q_dot: Vec<f64>,
    /// Joint accelerations [rad/s^2].
    pub q_ddot: Vec<f64>,
}

/// A retimed joint path.
#[derive(Clone, Debug)]
pub struct Retimed {
    spline: CubicSpline,
    grid_s: Vec<f64>,
    grid_t: Vec<f64>,
    sdot: Vec<f64>,
    /// s_ddot per grid interval.
    sddot: Vec<f64>,
    /// Duration [s].
    pub duration_s: f64,
    /// Binding constraints, most frequent first.
    pub binding: Vec<Binding>,
    /// Largest |q_dot_j| / v_j over the output samples (finite differences).
    pub max_velocity_ratio: f64,
    /// Largest |q_ddot_j| / a_j over the output samples (finite differences).
    pub max_acceleration_ratio: f64,
    /// Tightening rounds used (0: the first solution passed the check).
    pub rounds: usize,
    /// Output samples every `sample_dt`, the last at `duration_s`.
    pub samples: Vec<RetimedSample>,
}

/// Retime the joint path through `path_q` (waypoints [rad]) to the shortest
/// duration within `vel_max` [rad/s] and `acc_max` [rad/s^2] per joint,
/// at rest at both ends.
pub fn topp_ra(
    path_q: &[VecN],
    vel_max: &[f64],
    acc_max: &[f64],
    options: &RetimeOptions,
) -> Result<Retimed, RetimeError> {
    let n_way = path_q.len();
    if n_way < 2 {
        return Err(RetimeError::TooFewWaypoints { got: n_way });
    }
    let n = path_q[0].len();
    for (kind, lim) in [("velocity", vel_max), ("acceleration", acc_max)] {
        for j in 0..n {
            if lim.get(j).is_none_or(|v| !(v.is_finite() && *v > 0.0)) {
                return Err(RetimeError::BadLimit { kind, joint: j });
            }
        }
        if lim.len() != n {
            return Err(RetimeError::BadLimit { kind, joint: n });
        }
    }
    let mut s = Vec::with_capacity(n_way);
    let mut acc = 0.0;
    for (i, q) in path_q.iter().enumerate() {
        if q.len() != n || !q.iter().all(|v| v.is_finite()) {
            return Err(RetimeError::BadWaypoint { index: i });
        }
        if i > 0 {
            let d = (q - &path_q[i - 1]).norm();
            if d.is_nan() || d <= 1e-12 {
                return Err(RetimeError::CoincidentWaypoints { index: i });
            }
            acc += d;
        }
        s.push(acc);
    }
    let values: Vec<&[f64]> = path_q.iter().map(|q| q.as_slice()).collect();
    let spline = CubicSpline::natural(&s, &values).map_err(|e| match e {
        SplineError::NotIncreasing { index } => RetimeError::CoincidentWaypoints { index },
        SplineError::TooFewKnots { got } => RetimeError::TooFewWaypoints { got },
        _ => RetimeError::BadWaypoint { index: 0 },
    })?;
    // Grid: the knots, each interval split evenly to reach min_grid.
    let per = options
        .min_grid
        .div_ceil(n_way - 1)
        .max(options.subdivisions)
        .max(1);
    let mut grid = Vec::with_capacity((n_way - 1) * per + 1);
    for w in s.windows(2) {
        for k in 0..per {
            grid.push(w[0] + (w[1] - w[0]) * k as f64 / per as f64);
        }
    }
    grid.push(acc);
    let (mut dq, mut ddq) = (vec![0.0; grid.len() * n], vec![0.0; grid.len() * n]);
    let mut y = vec![0.0; n];
    for (k, &sk) in grid.iter().enumerate() {
        spline.eval_into(
            sk,
            &mut y,
            &mut dq[k * n..(k + 1) * n],
            &mut ddq[k * n..(k + 1) * n],
        );
    }
    let table = RowTable::new(&grid, &dq, &ddq, n);
    let mut v_lim = vel_max.to_vec();
    let mut a_lim = acc_max.to_vec();
    let mut out = Retimed {
        spline,
        grid_s: grid,
        grid_t: Vec::new(),
        sdot: Vec::new(),
        sddot: Vec::new(),
        duration_s: 0.0,
        binding: Vec::new(),
        max_velocity_ratio: 0.0,
        max_acceleration_ratio: 0.0,
        rounds: 0,
        samples: Vec::new(),
    };
    let (mut times, mut positions) = (Vec::new(), Vec::new());
    loop {
        let (sdot, sddot, grid_t, binding) =
            solve_grid(&out.grid_s, &table, &dq, &ddq, n, &v_lim, &a_lim)?;
        out.duration_s = *grid_t.last().unwrap_or(&0.0);
        (out.sdot, out.sddot, out.grid_t, out.binding) = (sdot, sddot, grid_t, binding);
        // The check on the sample positions alone (no per-sample vectors).
        out.positions_every(options.sample_dt, &mut times, &mut positions);
        let (rv, ra) = position_ratios(&times, &positions, vel_max, acc_max);
        out.max_velocity_ratio = rv;
        out.max_acceleration_ratio = ra;
        // Rounding of the differences themselves is ~1e-10 relative: below
        // CHECK_SLACK an excess is not one.
        if (rv <= 1.0 + CHECK_SLACK && ra <= 1.0 + CHECK_SLACK) || out.rounds >= options.max_rounds
        {
            out.samples = out.sample_every(options.sample_dt);
            return Ok(out);
        }
        // Tighten by the excess (and a little more) and retime.
        for v in v_lim.iter_mut() {
            *v /= rv.max(1.0) * (1.0 + 1e-9);
        }
        for a in a_lim.iter_mut() {
            *a /= ra.max(1.0) * (1.0 + 1e-9);
        }
        out.rounds += 1;
    }
}

/// Largest |q_dot_j| / v_j and |q_ddot_j| / a_j over the samples, by
/// central finite differences of q (one-sided differences are not used:
/// the end samples are at rest by construction and enter through their
/// neighbours' differences).
pub fn sample_ratios(samples: &[RetimedSample], vel_max: &[f64], acc_max: &[f64]) -> (f64, f64) {
    let mut check = RatioCheck::new(vel_max, acc_max);
    for w in samples.windows(3) {
        let (a, b, c) = (&w[0], &w[1], &w[2]);
        check.add(b.t - a.t, c.t - b.t, &a.q, &b.q, &c.q);
    }
    (check.rv, check.ra)
}

/// [`sample_ratios`] on sample times `t` [s] and positions `q` (row-major,
/// samples x joints) [rad].
fn position_ratios(t: &[f64], q: &[f64], vel_max: &[f64], acc_max: &[f64]) -> (f64, f64) {
    let n = vel_max.len();
    let mut check = RatioCheck::new(vel_max, acc_max);
    for i in 1..t.len().saturating_sub(1) {
        check.add(
            t[i] - t[i - 1],
            t[i + 1] - t[i],
            &q[(i - 1) * n..i * n],
            &q[i * n..(i + 1) * n],
            &q[(i + 1) * n..(i + 2) * n],
        );
    }
    (check.rv, check.ra)
}

/// The running maxima of |q_dot_j| / v_j and |q_ddot_j| / a_j by central
/// differences of three samples (the reciprocals of the limits and steps
/// taken once: no division per joint).
struct RatioCheck {
    inv_v: Vec<f64>,
    inv_a: Vec<f64>,
    rv: f64,
    ra: f64,
}

impl RatioCheck {
    fn new(vel_max: &[f64], acc_max: &[f64]) -> Self {
        Self {
            inv_v: vel_max.iter().map(|v| 1.0 / v).collect(),
            inv_a: acc_max.iter().map(|a| 1.0 / a).collect(),
            rv: 0.0,
            ra: 0.0,
        }
    }

    /// Samples a, b, c with steps h0 = t_b - t_a, h1 = t_c - t_b [s]
    /// (skipped unless both are > 0).
    fn add(&mut self, h0: f64, h1: f64, a: &[f64], b: &[f64], c: &[f64]) {
        if h0 <= 0.0 || h1 <= 0.0 {
            return;
        }
        // Non-uniform central differences (the last step is shorter).
        let (i01, i0, i1) = (1.0 / (h0 + h1), 1.0 / h0, 1.0 / h1);
        let (mut rv, mut ra) = (self.rv, self.ra);
        for j in 0..self.inv_v.len() {
            let v = (c[j] - a[j]) * i01;
            let acc = 2.0 * ((c[j] - b[j]) * i1 - (b[j] - a[j]) * i0) * i01;
            rv = rv.max(v.abs() * self.inv_v[j]);
            ra = ra.max(acc.abs() * self.inv_a[j]);
        }
        (self.rv, self.ra) = (rv, ra);
    }
}

/// One row -a_j <= d1 u + d2 x <= a_j of a grid point without its limit
/// a_j: `inv` = 1/d1 and `slope` = -d2/d1 (u between -a_j |inv| + slope x
/// and a_j |inv| + slope x), or, when |d1| <= 1e-12, `inv` = 0 and
/// `inv_d2` = 1/|d2| (x <= a_j inv_d2; 0: no bound).
#[derive(Clone, Copy, Debug, Default)]
struct Row {
    inv: f64,
    slope: f64,
    inv_d2: f64,
}

/// The limit-free part of every grid point's rows, computed once for all
/// tightening rounds (the divisions out of the rounds' inner loops): per
/// grid point k and joint j the row at k, then TOPP-RA's first-order
/// interpolation of the row at k + 1 with x_{k+1} = x_k + 2 D_k u_k (so the
/// acceleration holds at both ends; absent at the last point).
struct RowTable {
    n: usize,
    rows: Vec<Row>,
}

impl RowTable {
    fn new(grid: &[f64], dq: &[f64], ddq: &[f64], n: usize) -> Self {
        let row = |d1: f64, d2: f64| {
            if d1.abs() > 1e-12 {
                let inv = 1.0 / d1;
                Row {
                    inv,
                    slope: -d2 * inv,
                    inv_d2: 0.0,
                }
            } else if d2.abs() > 0.0 {
                Row {
                    inv_d2: 1.0 / d2.abs(),
                    ..Row::default()
                }
            } else {
                Row::default()
            }
        };
        let mut rows = Vec::with_capacity(grid.len() * 2 * n);
        for k in 0..grid.len() {
            for j in 0..n {
                rows.push(row(dq[k * n + j], ddq[k * n + j]));
                rows.push(if k + 1 < grid.len() {
                    let d2_next = ddq[(k + 1) * n + j];
                    let d1_next = dq[(k + 1) * n + j] + 2.0 * (grid[k + 1] - grid[k]) * d2_next;
                    row(d1_next, d2_next)
                } else {
                    Row::default()
                });
            }
        }
        Self { n, rows }
    }

    /// Grid point k's rows: (at k, at k + 1) per joint.
    fn rows_of(&self, k: usize) -> &[Row] {
        &self.rows[k * 2 * self.n..(k + 1) * 2 * self.n]
    }
}

/// Bounds u >= alpha + beta x (lower) and u <= gamma + delta x (upper) at
/// one grid point, plus x <= x_max.
struct Lines {
    lower: Vec<(f64, f64)>,
    upper: Vec<(f64, f64)>,
    x_max: f64,
}

impl Lines {
    /// Room for the rows of `n` joints and the next set's row.
    fn with_capacity(n: usize) -> Self {
        Lines {
            lower: Vec::with_capacity(2 * n + 1),
            upper: Vec::with_capacity(2 * n + 1),
            x_max: f64::INFINITY,
        }
    }

    /// The rows of interval k into `self` (its buffers reused: no
    /// allocation per grid point) from the table's limit-free part and the
    /// limits `v`, `a`.
    fn fill(&mut self, table: &RowTable, k: usize, v: &[f64], a: &[f64]) {
        self.lower.clear();
        self.upper.clear();
        self.x_max = f64::INFINITY;
        let rows = table.rows_of(k);
        for (j, pair) in rows.chunks_exact(2).enumerate() {
            for (end, row) in pair.iter().enumerate() {
                if row.inv != 0.0 {
                    if end == 0 {
                        self.x_max = self.x_max.min((v[j] * row.inv).powi(2));
                    }
                    let c = a[j] * row.inv.abs();
                    self.lower.push((-c, row.slope));
                    self.upper.push((c, row.slope));
                } else if row.inv_d2 > 0.0 {
                    self.x_max = self.x_max.min(a[j] * row.inv_d2);
                }
            }
        }
    }

    /// -a <= d1 u + d2 x <= a as bounds on u (or on x when d1 = 0).
    #[cfg(test)]
    fn push_row(&mut self, d1: f64, d2: f64, a: f64) {
        if d1.abs() > 1e-12 {
            let (lo, hi) = (-a / d1, a / d1);
            let (lo, hi) = if d1 > 0.0 { (lo, hi) } else { (hi, lo) };
            self.lower.push((lo, -d2 / d1));
            self.upper.push((hi, -d2 / d1));
        } else if d2.abs() > 0.0 {
            self.x_max = self.x_max.min(a / d2.abs());
        }
    }

    /// The interval of x in [0, x_max] admitting a u between the envelopes
    /// (None if empty).
    ///
    /// F(x) = min_j U_j(x) - max_i L_i(x) is concave and piecewise linear,
    /// and the line of the pair active at any x lies above F everywhere, so
    /// Newton steps on that line (the pair's crossing) from x_max reach the
    /// largest feasible x from the right and, from 0, the smallest from the
    /// left, without overshooting: a few O(L + U) passes instead of the L U
    /// pair crossings (the same answer; see the test against the pairwise
    /// intersection).
    fn feasible_x(&self) -> Option<(f64, f64)> {
        if self.lower.is_empty() || self.upper.is_empty() {
            return (self.x_max >= 0.0).then_some((0.0, self.x_max));
        }
        if !self.x_max.is_finite() {
            return self.feasible_x_pairwise();
        }
        let hi = self.newton_edge(self.x_max, true)?;
        let lo = self.newton_edge(0.0, false)?;
        (lo <= hi).then_some((lo, hi))
    }

    /// The interval of [`Lines::feasible_x`] when x = 0 is known to be
    /// feasible (TOPP-RA's rows here: u = 0 meets every acceleration row at
    /// x = 0, the limits being symmetric, and the next set contains 0):
    /// [0, hi], with only the right edge searched.
    fn feasible_from_rest(&self) -> Option<(f64, f64)> {
        if self.lower.is_empty() || self.upper.is_empty() || !self.x_max.is_finite() {
            return self.feasible_x();
        }
        Some((0.0, self.newton_edge(self.x_max, true)?))
    }

    /// The feasible edge reached from `x` moving left (`from_right`) or
    /// right; None when no feasible x lies on that side.
    fn newton_edge(&self, mut x: f64, from_right: bool) -> Option<f64> {
        let mut previous: Option<[f64; 4]> = None;
        for _ in 0..4 * (self.lower.len() + self.upper.len()) {
            // The active lines, by selects rather than branches (which
            // way a comparison goes is not predictable).
            let (mut al, mut be, mut lmax) = (0.0, 0.0, f64::NEG_INFINITY);
            for &(a, b) in &self.lower {
                let v = a + b * x;
                let more = v > lmax;
                al = if more { a } else { al };
                be = if more { b } else { be };
                lmax = if more { v } else { lmax };
            }
            let (mut ga, mut de, mut umin) = (0.0, 0.0, f64::INFINITY);
            for &(g, d) in &self.upper {
                let v = g + d * x;
                let less = v < umin;
                ga = if less { g } else { ga };
                de = if less { d } else { de };
                umin = if less { v } else { umin };
            }
            // The pairwise form's tolerance: (be - de) x <= ga - al + slack.
            let slack = 1e-12 * (ga.abs() + al.abs()).max(1.0);
            let (c, r) = (be - de, ga - al);
            // Feasible, or at the crossing of the same pair (to rounding).
            if c * x <= r + slack || previous == Some([al, be, ga, de]) {
                return Some(x);
            }
            previous = Some([al, be, ga, de]);
            // The active pair's line lies above F: where it is negative, so
            // is F. Move to its crossing if that lies on this side.
            let next = (r + slack) / c;
            let on_side = if from_right {
                c > 0.0 && next >= 0.0
            } else {
                c < 0.0 && next <= self.x_max
            };
            if !on_side {
                return None;
            }
            x = next;
        }
        let (lo, hi) = self.feasible_x_pairwise()?;
        Some(if from_right { hi } else { lo })
    }

    /// The same interval by intersecting every pair's constraint (L U work).
    fn feasible_x_pairwise(&self) -> Option<(f64, f64)> {
        let (mut lo, mut hi) = (0.0f64, self.x_max);
        for &(al, be) in &self.lower {
            for &(ga, de) in &self.upper {
                // al + be x <= ga + de x  <=>  (be - de) x <= ga - al.
                let (c, r) = (be - de, ga - al);
                let slack = 1e-12 * (ga.abs() + al.abs()).max(1.0);
                if c > 0.0 {
                    hi = hi.min((r + slack) / c);
                } else if c < 0.0 {
                    lo = lo.max((r + slack) / c);
                } else if r < -slack {
                    return None;
                }
            }
        }
        (lo <= hi).then_some((lo, hi))
    }

    fn u_max(&self, x: f64) -> f64 {
        self.upper
            .iter()
            .map(|(g, d)| g + d * x)
            .fold(f64::INFINITY, f64::min)
    }
}

type GridSolution = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<Binding>);

/// TOPP-RA on the grid: backward controllable sets, greedy forward pass,
/// times and binding constraints.
#[allow(clippy::too_many_arguments)]
fn solve_grid(
    grid: &[f64],
    table: &RowTable,
    dq: &[f64],
    ddq: &[f64],
    n: usize,
    v: &[f64],
    a: &[f64],
) -> Result<GridSolution, RetimeError> {
    let last = grid.len() - 1;
    // One buffer of rows, refilled per grid point.
    let mut l = Lines::with_capacity(n);
    // Backward: K_last = {0}; K_k = {x: exists u, x + 2 D u in K_{k+1}}.
    let mut lo = vec![0.0; grid.len()];
    let mut hi = vec![0.0; grid.len()];
    for k in (0..last).rev() {
        let d2 = 2.0 * (grid[k + 1] - grid[k]);
        l.fill(table, k, v, a);
        // The next set's bounds as two more rows.
        l.lower.push((lo[k + 1] / d2, -1.0 / d2));
        l.upper.push((hi[k + 1] / d2, -1.0 / d2));
        let (a_k, b_k) = l
            .feasible_from_rest()
            .ok_or(RetimeError::Infeasible { index: k })?;
        lo[k] = a_k;
        hi[k] = b_k;
    }
    if lo[0] > 0.0 {
        return Err(RetimeError::Infeasible { index: 0 });
    }
    // Forward: the largest admissible u at each step.
    let mut x = vec![0.0; grid.len()];
    let mut u = vec![0.0; last];
    for k in 0..last {
        let d2 = 2.0 * (grid[k + 1] - grid[k]);
        let u_next = (hi[k + 1] - x[k]) / d2;
        l.fill(table, k, v, a);
        let uk = l.u_max(x[k]).min(u_next);
        let x_next = (x[k] + d2 * uk).clamp(lo[k + 1], hi[k + 1]).max(0.0);
        x[k + 1] = x_next;
        u[k] = (x_next - x[k]) / d2;
    }
    x[last] = 0.0;
    u[last - 1] = (x[last] - x[last - 1]) / (2.0 * (grid[last] - grid[last - 1]));
    let sdot: Vec<f64> = x.iter().map(|v| v.max(0.0).sqrt()).collect();
    let mut t = vec![0.0; grid.len()];
    for k in 0..last {
        let den = sdot[k] + sdot[k + 1];
        if den <= 0.0 {
            return Err(RetimeError::Infeasible { index: k });
        }
        t[k + 1] = t[k] + 2.0 * (grid[k + 1] - grid[k]) / den;
    }
    // Binding constraints at each grid point (the interval's u on its left),
    // with the runs of consecutive active points as path intervals.
    let mut counts = vec![[0usize; 2]; n];
    let mut intervals: Vec<[Vec<[f64; 2]>; 2]> = vec![[Vec::new(), Vec::new()]; n];
    let mut interval_counts = vec![[0usize; 2]; n];
    let mut was_active = vec![[false; 2]; n];
    let s_end = grid[last] - grid[0];
    let frac = |k: usize| (grid[k] - grid[0]) / s_end;
    for k in 0..=last {
        let uk = u[k.min(last - 1)];
        for j in 0..n {
            let (d1, d2) = (dq[k * n + j], ddq[k * n + j]);
            let active = [
                (d1.abs() * sdot[k]) >= v[j] * (1.0 - 1e-6),
                (d1 * uk + d2 * x[k]).abs() >= a[j] * (1.0 - 1e-6),
            ];
            for c in 0..2 {
                if active[c] {
                    counts[j][c] += 1;
                    if !was_active[j][c] {
                        interval_counts[j][c] += 1;
                        if intervals[j][c].len() < MAX_BINDING_INTERVALS {
                            intervals[j][c].push([frac(k), frac(k)]);
                        }
                    } else if interval_counts[j][c] <= MAX_BINDING_INTERVALS {
                        if let Some(iv) = intervals[j][c].last_mut() {
                            iv[1] = frac(k);
                        }
                    }
                }
                was_active[j][c] = active[c];
            }
        }
    }
    let total = grid.len() as f64;
    let mut binding: Vec<Binding> = Vec::new();
    for j in 0..n {
        for (c, kind) in [LimitKind::Velocity, LimitKind::Acceleration]
            .into_iter()
            .enumerate()
        {
            if counts[j][c] > 0 {
                binding.push(Binding {
                    joint: j,
                    kind,
                    fraction: counts[j][c] as f64 / total,
                    path_intervals: std::mem::take(&mut intervals[j][c]),
                    interval_count: interval_counts[j][c],
                });
            }
        }
    }
    binding.sort_by(|p, q| q.fraction.total_cmp(&p.fraction));
    Ok((sdot, u, t, binding))
}

impl Retimed {
    /// The joint-space arc length [rad] of each waypoint (the spline's
    /// knots: 0 at the first, the path length at the last).
    pub fn waypoint_s(&self) -> &[f64] {
        self.spline.knots()
    }

    /// Path parameter s(t) [rad] (joint-space arc length from the first
    /// waypoint), its rate s_dot [rad/s] and s_ddot [rad/s^2] at time `t`
    /// [s] (clamped to [0, duration]).
    pub fn path_state(&self, t: f64) -> (f64, f64, f64) {
        let t = t.clamp(0.0, self.duration_s);
        let last = self.grid_t.len() - 2;
        let k = self
            .grid_t
            .partition_point(|x| *x <= t)
            .saturating_sub(1)
            .min(last);
        self.path_state_in(k, t)
    }

    /// The grid interval containing `t` searched from `from` (a previous
    /// answer): the index [`Retimed::path_state`] finds by bisection, in
    /// O(1) steps for samples in time order.
    fn interval_from(&self, from: usize, t: f64) -> usize {
        let last = self.grid_t.len() - 2;
        let mut k = from.min(last);
        while k > 0 && self.grid_t[k] > t {
            k -= 1;
        }
        while k < last && self.grid_t[k + 1] <= t {
            k += 1;
        }
        k
    }

    /// [`Retimed::path_state`] on grid interval `k` (t already clamped).
    fn path_state_in(&self, k: usize, t: f64) -> (f64, f64, f64) {
        let tau = t - self.grid_t[k];
        let u = self.sddot[k];
        let s = (self.grid_s[k] + self.sdot[k] * tau + 0.5 * u * tau * tau)
            .clamp(self.grid_s[k], self.grid_s[k + 1]);
        let sd = (self.sdot[k] + u * tau).max(0.0);
        (s, sd, u)
    }

    /// The sample times of [`Retimed::sample_every`] into `times` and q at
    /// each into `q` (row-major, samples x joints) [rad]; both buffers are
    /// reused. The grid interval and the spline piece are followed from
    /// sample to sample instead of searched.
    fn positions_every(&self, dt: f64, times: &mut Vec<f64>, q: &mut Vec<f64>) {
        let n = self.spline.dim();
        self.sample_times_into(dt, times);
        q.clear();
        q.resize(times.len() * n, 0.0);
        let (mut k, mut piece) = (0, 0);
        let (s_first, s_last) = (self.grid_s[0], self.grid_s[self.grid_s.len() - 1]);
        for (i, &t) in times.iter().enumerate() {
            let t = t.clamp(0.0, self.duration_s);
            k = self.interval_from(k, t);
            let (s, _, _) = self.path_state_in(k, t);
            let s = s.clamp(s_first, s_last);
            piece = self.spline.piece_from(piece, s);
            self.spline
                .value_piece_into(piece, s, &mut q[i * n..(i + 1) * n]);
        }
    }

    /// Sample times every `dt` [s] from 0, the last at the duration, into
    /// `times` (cleared first).
    fn sample_times_into(&self, dt: f64, times: &mut Vec<f64>) {
        let regular = ((self.duration_s / dt - 0.5).floor().max(0.0)) as usize;
        times.clear();
        times.extend((0..=regular).map(|i| i as f64 * dt));
        times.push(self.duration_s);
    }

    /// (q, q_dot, q_ddot) at time `t` [s] (clamped to [0, duration]).
    pub fn eval(&self, t: f64) -> RetimedSample {
        let t = t.clamp(0.0, self.duration_s);
        let (s, sd, u) = self.path_state(t);
        let s = s.clamp(self.grid_s[0], self.grid_s[self.grid_s.len() - 1]);
        self.eval_at(self.spline.piece(s), t, s, sd, u)
    }

    /// The sample at time `t` [s] from its path state (s in piece `piece`
    /// of the spline, s_dot, s_ddot).
    fn eval_at(&self, piece: usize, t: f64, s: f64, sd: f64, u: f64) -> RetimedSample {
        let n = self.spline.dim();
        let (mut q, mut d1, mut d2) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        self.spline
            .eval_piece_into(piece, s, &mut q, &mut d1, &mut d2);
        let q_dot = d1.iter().map(|v| v * sd).collect();
        let q_ddot = d1
            .iter()
            .zip(&d2)
            .map(|(a, b)| b * sd * sd + a * u)
            .collect();
        RetimedSample {
            t,
            q,
            q_dot,
            q_ddot,
        }
    }

    /// Samples every `dt` [s] from 0, the last at the duration (the last
    /// step between dt/2 and 3 dt/2, so that differences stay well scaled).
    pub fn sample_every(&self, dt: f64) -> Vec<RetimedSample> {
        let mut times = Vec::new();
        self.sample_times_into(dt, &mut times);
        let (mut k, mut piece) = (0, 0);
        let (s_first, s_last) = (self.grid_s[0], self.grid_s[self.grid_s.len() - 1]);
        times
            .into_iter()
            .map(|t| {
                let t = t.clamp(0.0, self.duration_s);
                k = self.interval_from(k, t);
                let (s, sd, u) = self.path_state_in(k, t);
                let s = s.clamp(s_first, s_last);
                piece = self.spline.piece_from(piece, s);
                self.eval_at(piece, t, s, sd, u)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A straight joint path with limits on one joint: the classical
    /// trapezoid (or triangle) in closed form.
    #[test]
    fn straight_path_gives_the_trapezoid() {
        let path = vec![
            VecN::from_vec(vec![0.0, 0.0]),
            VecN::from_vec(vec![2.0, 0.0]),
        ];
        let r = topp_ra(&path, &[1.0, 1.0], &[2.0, 2.0], &RetimeOptions::default()).unwrap();
        // Accelerate 0.5 s over 0.25 rad, cruise 1.5 rad at 1 rad/s, brake.
        assert!(
            (r.duration_s - 2.5).abs() < 1e-9,
            "{} after {} rounds, ratios {} {}",
            r.duration_s,
            r.rounds,
            r.max_velocity_ratio,
            r.max_acceleration_ratio
        );
        assert!(r.max_velocity_ratio <= 1.0 + 1e-6 && r.max_acceleration_ratio <= 1.0 + 1e-6);
        assert_eq!(r.rounds, 0);
        let cruise = r
            .binding
            .iter()
            .find(|b| b.joint == 0 && b.kind == LimitKind::Velocity)
            .unwrap();
        // The cruise: from 0.25 rad to 1.75 rad of the 2 rad path.
        assert_eq!(cruise.interval_count, 1);
        let [from, to] = cruise.path_intervals[0];
        assert!(
            (from - 0.125).abs() < 1e-3 && (to - 0.875).abs() < 1e-3,
            "{from} {to}"
        );
        // Triangle when the cruise speed is never reached.
        let r = topp_ra(&path, &[10.0, 10.0], &[2.0, 2.0], &RetimeOptions::default()).unwrap();
        // (the switch from +a to -a falls between grid points to rounding)
        assert!((r.duration_s - 2.0).abs() < 1e-8, "{}", r.duration_s);
    }

    /// A curved 7-joint path: every output sample within the limits.
    #[test]
    fn curved_path_stays_within_the_limits() {
        let path: Vec<VecN> = (0..40)
            .map(|i| {
                let x = i as f64 * 0.1;
                VecN::from_iterator(7, (0..7).map(|j| (x * (1.0 + 0.3 * j as f64)).sin()))
            })
            .collect();
        let v = [2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0];
        let a = [5.0, 4.0, 6.0, 5.0, 8.0, 8.0, 10.0];
        let r = topp_ra(&path, &v, &a, &RetimeOptions::default()).unwrap();
        let (rv, ra) = sample_ratios(&r.samples, &v, &a);
        assert!(rv <= 1.0 + 1e-6 && ra <= 1.0 + 1e-6, "{rv} {ra}");
        // The retimer's own check (positions only) sees the same figures.
        let (mut times, mut qs) = (Vec::new(), Vec::new());
        r.positions_every(RetimeOptions::default().sample_dt, &mut times, &mut qs);
        assert_eq!(position_ratios(&times, &qs, &v, &a), (rv, ra));
        // Followed intervals and pieces give the bisection's samples.
        for (i, sample) in r.samples.iter().enumerate().step_by(97) {
            assert_eq!(&r.eval(sample.t), sample, "sample {i}");
        }
        assert!(
            rv > 0.9 || ra > 0.9,
            "time-optimal: some limit binds ({rv}, {ra})"
        );
        // Rest at both ends, and the path is followed.
        let first = &r.samples[0];
        let end = r.samples.last().unwrap();
        assert!(first.q_dot.iter().all(|v| v.abs() < 1e-12));
        assert!(end.q_dot.iter().all(|v| v.abs() < 1e-9));
        for (a, b) in end.q.iter().zip(path[39].iter()) {
            assert!((a - b).abs() < 1e-12);
        }
        // Analytic derivatives against finite differences of the output.
        let h = 1e-6;
        for k in 1..50 {
            let t = r.duration_s * k as f64 / 50.0;
            let (p, m, c) = (r.eval(t + h), r.eval(t - h), r.eval(t));
            for j in 0..7 {
                assert!(((p.q[j] - m.q[j]) / (2.0 * h) - c.q_dot[j]).abs() < 1e-6);
            }
        }
    }

    /// The Newton edges of the controllable interval against the pairwise
    /// intersection, on random line sets (feasible and not).
    #[test]
    fn newton_feasible_interval_matches_the_pairwise_one() {
        let mut rng = crate::math::Lcg::new(11);
        let (mut feasible, mut worst) = (0, 0.0f64);
        for _ in 0..20_000 {
            let mut lines = Lines {
                lower: Vec::new(),
                upper: Vec::new(),
                x_max: rng.uniform(0.1, 10.0),
            };
            for _ in 0..1 + (rng.next_u64() % 8) as usize {
                let d1 = rng.uniform(-2.0, 2.0);
                let d2 = rng.uniform(-3.0, 3.0);
                lines.push_row(d1, d2, rng.uniform(0.1, 5.0));
            }
            // An asymmetric row as the backward pass adds.
            let d = rng.uniform(0.01, 0.1);
            lines.lower.push((rng.uniform(0.0, 3.0) / d, -1.0 / d));
            lines.upper.push((rng.uniform(3.0, 6.0) / d, -1.0 / d));
            let (a, b) = (lines.feasible_x(), lines.feasible_x_pairwise());
            assert_eq!(a.is_some(), b.is_some(), "{a:?} {b:?}");
            if let (Some(a), Some(b)) = (a, b) {
                feasible += 1;
                let scale = 1.0 + b.1.abs();
                worst = worst
                    .max((a.0 - b.0).abs() / scale)
                    .max((a.1 - b.1).abs() / scale);
            }
        }
        assert!(feasible > 1000, "{feasible}");
        assert!(worst < 1e-12, "{worst}");
    }

    #[test]
    fn bad_input_names_what_is_wrong() {
        let p = vec![VecN::from_vec(vec![0.0]), VecN::from_vec(vec![0.0])];
        assert_eq!(
            topp_ra(&p, &[1.0], &[1.0], &RetimeOptions::default()).unwrap_err(),
            RetimeError::CoincidentWaypoints { index: 1 }
        );
        let p = vec![VecN::from_vec(vec![0.0]), VecN::from_vec(vec![1.0])];
        assert_eq!(
            topp_ra(&p, &[0.0], &[1.0], &RetimeOptions::default()).unwrap_err(),
            RetimeError::BadLimit {
                kind: "velocity",
                joint: 0
            }
        );
        assert_eq!(
            topp_ra(&p[..1], &[1.0], &[1.0], &RetimeOptions::default()).unwrap_err(),
            RetimeError::TooFewWaypoints { got: 1 }
        );
    }
}
