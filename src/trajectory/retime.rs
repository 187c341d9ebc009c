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
//!
//! The limits hold inside each interval too, not only at its ends, by
//! margins in closed form (each interval lies in one spline piece, so q' is
//! quadratic, q'' linear and x linear in s there):
//! - acceleration: on interval k, q_ddot_j = q'_j u + q''_j x is a quadratic
//!   in the interval fraction f with second derivative c = 5 q'''_j D^2 u,
//!   so it lies within |c| / 8 of the chord between its end values; its rows
//!   at both ends use the limit a_j - |c| / 8, with |u| bounded by one
//!   joint's row (|u| <= (a_J + |q''_J| x) / |q'_J|, linear in x, so the
//!   rows stay lines);
//! - velocity: x(f) is linear and must stay under X_j(f) = v_j^2 / q'_j(f)^2,
//!   so each end's bound is X_j less the chord error bound max|X_j''| / 8
//!   (from bounds of q', q'' and q''' on the interval), or the constant
//!   v_j^2 / max|q'_j|^2 where that is larger.
//!
//! The first solution therefore meets the limits everywhere (to rounding);
//! the output is still checked on its own samples (finite differences) and,
//! should it exceed a limit, the limits are tightened by the excess and the
//! path retimed again.

use crate::math::VecN;

use super::spline::{eval_power, CubicSpline, SplineError};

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

impl RetimedSample {
    /// The sample as a view (borrows its vectors).
    pub fn as_ref(&self) -> RetimedSampleRef<'_> {
        RetimedSampleRef {
            t: self.t,
            q: &self.q,
            q_dot: &self.q_dot,
            q_ddot: &self.q_ddot,
        }
    }
}

/// One output sample of a retimed path, borrowed from [`RetimedSamples`]
/// (serialized as a [`RetimedSample`]).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RetimedSampleRef<'a> {
    /// Time [s].
    pub t: f64,
    /// Joint values [rad].
    pub q: &'a [f64],
    /// Joint velocities [rad/s].
    pub q_dot: &'a [f64],
    /// Joint accelerations [rad/s^2].
    pub q_ddot: &'a [f64],
}

impl RetimedSampleRef<'_> {
    /// An owned copy.
    pub fn to_sample(&self) -> RetimedSample {
        RetimedSample {
            t: self.t,
            q: self.q.to_vec(),
            q_dot: self.q_dot.to_vec(),
            q_ddot: self.q_ddot.to_vec(),
        }
    }
}

/// The output samples of a retimed path, stored flat (one buffer for all
/// samples: no allocation per sample); serialized as a sequence of
/// [`RetimedSample`]s.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RetimedSamples {
    dim: usize,
    t: Vec<f64>,
    /// Per sample: q, q_dot, q_ddot (3 dim values).
    values: Vec<f64>,
}

impl RetimedSamples {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// No samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Sample `i`, if any.
    pub fn get(&self, i: usize) -> Option<RetimedSampleRef<'_>> {
        let t = *self.t.get(i)?;
        let n = self.dim;
        let v = &self.values[3 * n * i..3 * n * (i + 1)];
        Some(RetimedSampleRef {
            t,
            q: &v[..n],
            q_dot: &v[n..2 * n],
            q_ddot: &v[2 * n..],
        })
    }

    /// The first sample, if any.
    pub fn first(&self) -> Option<RetimedSampleRef<'_>> {
        self.get(0)
    }

    /// The last sample, if any.
    pub fn last(&self) -> Option<RetimedSampleRef<'_>> {
        self.get(self.len().checked_sub(1)?)
    }

    /// The samples in time order.
    pub fn iter(&self) -> RetimedSamplesIter<'_> {
        RetimedSamplesIter {
            samples: self,
            next: 0,
        }
    }

    /// q of sample `i` [rad] (i < len).
    fn q(&self, i: usize) -> &[f64] {
        &self.values[3 * self.dim * i..3 * self.dim * i + self.dim]
    }
}

/// Iterator over [`RetimedSamples`].
#[derive(Clone, Debug)]
pub struct RetimedSamplesIter<'a> {
    samples: &'a RetimedSamples,
    next: usize,
}

impl<'a> Iterator for RetimedSamplesIter<'a> {
    type Item = RetimedSampleRef<'a>;

    fn next(&mut self) -> Option<Self::Item> {
        let s = self.samples.get(self.next)?;
        self.next += 1;
        Some(s)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.samples.len() - self.next.min(self.samples.len());
        (left, Some(left))
    }
}

impl ExactSizeIterator for RetimedSamplesIter<'_> {}

impl<'a> IntoIterator for &'a RetimedSamples {
    type Item = RetimedSampleRef<'a>;
    type IntoIter = RetimedSamplesIter<'a>;

    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl serde::Serialize for RetimedSamples {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.iter())
    }
}

/// A retimed joint path.
#[derive(Clone, Debug)]
pub struct Retimed {
    spline: CubicSpline,
    /// The spline's power basis ([`CubicSpline::power_basis`]).
    power: Vec<[f64; 4]>,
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
    pub samples: RetimedSamples,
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
    let len = (n_way - 1) * per + 1;
    let mut grid = Vec::with_capacity(len);
    for w in s.windows(2) {
        grid.extend((0..per).map(|k| w[0] + (w[1] - w[0]) * k as f64 / per as f64));
    }
    grid.push(acc);
    let mut v_lim = vel_max.to_vec();
    let mut a_lim = acc_max.to_vec();
    let mut out = Retimed {
        power: spline.power_basis(),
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
        samples: RetimedSamples::default(),
    };
    loop {
        // The grid's derivatives per round, freed before the samples are
        // made (which then reuse their memory).
        let (dq, ddq) = grid_derivatives(&out.spline, &out.grid_s, per);
        let inv_dq: Vec<f64> = dq.iter().map(|d| inv_or_zero(*d)).collect();
        let rows = Rows {
            grid: &out.grid_s,
            dq: &dq,
            ddq: &ddq,
            inv_dq: &inv_dq,
            n,
            v: &v_lim,
            a: &a_lim,
        };
        let (sdot, sddot, grid_t, binding) = solve_grid(&rows)?;
        drop((dq, ddq, inv_dq));
        out.duration_s = *grid_t.last().unwrap_or(&0.0);
        (out.sdot, out.sddot, out.grid_t, out.binding) = (sdot, sddot, grid_t, binding);
        let mut check = RatioCheck::new(vel_max, acc_max);
        out.samples_into(options.sample_dt, &mut check);
        let (rv, ra) = (check.rv, check.ra);
        out.max_velocity_ratio = rv;
        out.max_acceleration_ratio = ra;
        // Rounding of the differences themselves is ~1e-10 relative: below
        // CHECK_SLACK an excess is not one.
        if (rv <= 1.0 + CHECK_SLACK && ra <= 1.0 + CHECK_SLACK) || out.rounds >= options.max_rounds
        {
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

/// q' and q'' at the grid points (row-major points x joints), each from its
/// spline piece (`per` points a piece; the last point: the last piece's end).
fn grid_derivatives(spline: &CubicSpline, grid: &[f64], per: usize) -> (Vec<f64>, Vec<f64>) {
    let n = spline.dim();
    let last_piece = spline.knots().len() - 2;
    let (mut dq, mut ddq) = (vec![0.0; grid.len() * n], vec![0.0; grid.len() * n]);
    let mut y = vec![0.0; n];
    for (g, &sg) in grid.iter().enumerate() {
        let r = g * n..(g + 1) * n;
        let piece = (g / per).min(last_piece);
        spline.eval_piece_into(piece, sg, &mut y, &mut dq[r.clone()], &mut ddq[r]);
    }
    (dq, ddq)
}

/// Largest |q_dot_j| / v_j and |q_ddot_j| / a_j over the samples, by
/// central finite differences of q (one-sided differences are not used:
/// the end samples are at rest by construction and enter through their
/// neighbours' differences).
pub fn sample_ratios(samples: &RetimedSamples, vel_max: &[f64], acc_max: &[f64]) -> (f64, f64) {
    let mut check = RatioCheck::new(vel_max, acc_max);
    for i in 1..samples.len().saturating_sub(1) {
        let (ta, tb, tc) = (samples.t[i - 1], samples.t[i], samples.t[i + 1]);
        check.add(
            tb - ta,
            tc - tb,
            samples.q(i - 1),
            samples.q(i),
            samples.q(i + 1),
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
        let limits = self.inv_v.iter().zip(&self.inv_a);
        for (((a, b), c), (inv_v, inv_a)) in a.iter().zip(b).zip(c).zip(limits) {
            let v = (c - a) * i01;
            let acc = 2.0 * ((c - b) * i1 - (b - a) * i0) * i01;
            // (f64::max without its NaN branch: a NaN ratio is skipped too.)
            let (rv_j, ra_j) = (v.abs() * inv_v, acc.abs() * inv_a);
            rv = if rv_j > rv { rv_j } else { rv };
            ra = if ra_j > ra { ra_j } else { ra };
        }
        (self.rv, self.ra) = (rv, ra);
    }
}

/// A bound u >= a + b x (lower) or u <= a + b x (upper) as (a, b).
type Line = (f64, f64);

/// A lower line no x makes active.
const NO_LOWER: Line = (f64::NEG_INFINITY, 0.0);
/// An upper line no x makes active.
const NO_UPPER: Line = (f64::INFINITY, 0.0);

/// The inputs of a round's constraints: the grid, q' and q'' at its points
/// (row-major points x `n`) with the [`inv_or_zero`] reciprocals of q',
/// and the round's limits `v` [rad/s] and `a` [rad/s^2].
struct Rows<'a> {
    grid: &'a [f64],
    dq: &'a [f64],
    ddq: &'a [f64],
    inv_dq: &'a [f64],
    n: usize,
    v: &'a [f64],
    a: &'a [f64],
}

/// Every grid point's constraint data for one round's limits, per point and
/// joint the velocity bound on x, per point the bound on |u| that the
/// acceleration rows' margins scale ([`Rows::accel_limit`]). The rows as lines in (x, u) (per point k, joint j and end of
/// interval k (k, then TOPP-RA's first-order interpolation of the row at
/// k + 1 with x_{k+1} = x_k + 2 D_k u_k) one lower and one upper line, then
/// one slot for the next controllable set's line) are rebuilt from these
/// into a [`PointLines`] when a pass reaches the point: a few hundred bytes
/// of scratch instead of a table of lines (whose fresh pages cost more than
/// the lines). The margins of the module docs are in the lines and bounds.
#[derive(Default)]
struct RowTable {
    /// Per point and joint: the velocity bound on x [rad^2/s^2].
    x_vel: Vec<f64>,
    /// Per point k < last: |u| <= u0 + u1 x on interval k (the margins').
    u_bound: Vec<(f64, f64)>,
}

/// One grid point's lines: 2 n + 1 lower and upper lines (joint j's row at
/// end e in 2 j + e, the slot last), and [`Rows::inv_next`] per joint.
struct PointLines {
    lower: Vec<Line>,
    upper: Vec<Line>,
    inv_next: Vec<f64>,
}

impl PointLines {
    fn new(n: usize) -> Self {
        Self {
            lower: vec![NO_LOWER; 2 * n + 1],
            upper: vec![NO_UPPER; 2 * n + 1],
            inv_next: vec![0.0; n],
        }
    }
}

/// Rows |d1 u + d2 x| <= a with |d1| at most this are bounds on x alone.
const MIN_D1: f64 = 1e-12;

/// 1 / d, or 0 where |d| <= [`MIN_D1`].
fn inv_or_zero(d: f64) -> f64 {
    if d.abs() > MIN_D1 {
        1.0 / d
    } else {
        0.0
    }
}

impl Rows<'_> {
    /// 1 / q'_j at the far end of interval k ([`inv_or_zero`]) as TOPP-RA's
    /// row there interpolates it: q'_{k+1} + 2 D_k q''_{k+1}.
    fn inv_next(&self, k: usize, j: usize) -> f64 {
        let i = (k + 1) * self.n + j;
        inv_or_zero(self.dq[i] + 2.0 * (self.grid[k + 1] - self.grid[k]) * self.ddq[i])
    }

    /// Joint j's acceleration rows on interval k (k < last) when |u| is at
    /// most u0 + u1 x there: (lim, nu), the rows' limit being lim - nu x
    /// [rad/s^2] (the limit less the margin of the module docs: lim less
    /// its constant part, nu its growth with x).
    fn accel_limit(&self, k: usize, j: usize, (u0, u1): (f64, f64)) -> (f64, f64) {
        let (i0, i1) = (k * self.n + j, (k + 1) * self.n + j);
        // |c| / 8 <= (5/8) |b2| |u|.
        let g = 0.625 * (self.ddq[i1] - self.ddq[i0]).abs() * (self.grid[k + 1] - self.grid[k]);
        let (m0, m1) = if g == 0.0 {
            (0.0, 0.0)
        } else {
            (g * u0, g * u1)
        };
        // A margin over half the limit (a sharp bend at a high speed
        // bound): the sample check decides.
        ((self.a[j] - m0).max(0.5 * self.a[j]), m1)
    }
}

/// The lower and upper line of the row |q' u + q'' x| <= lim - m1 x with
/// `inv` = 1 / q' (not 0) and `d2` = q''.
fn row_lines(lim: f64, m1: f64, inv: f64, d2: f64) -> (Line, Line) {
    let (c, dv) = (lim * inv.abs(), m1 * inv.abs());
    let slope = -d2 * inv;
    ((-c, slope + dv), (c, slope - dv))
}

impl RowTable {
    /// Cleared for `len` points of `n` joints (no velocity bound yet).
    fn reset(&mut self, len: usize, n: usize) {
        self.x_vel.clear();
        self.x_vel.resize(len * n, f64::INFINITY);
        self.u_bound.clear();
        self.u_bound.resize(len - 1, (0.0, 0.0));
    }

    /// Interval k's velocity bounds into `x_vel` at points k and k + 1.
    fn add_interval_velocity(&mut self, r: &Rows<'_>, k: usize) {
        let (n, dq, ddq) = (r.n, r.dq, r.ddq);
        let d = r.grid[k + 1] - r.grid[k];
        let (i0, i1) = (k * n, (k + 1) * n);
        // Velocity inside interval k: q'_j(f) = p0 + b1 f + b2 f^2 / 2
        // for the fraction f in [0, 1] (b1 = D q''_j(s_k), b2 = D^2 q'''_j).
        for j in 0..n {
            let (p0, p1) = (dq[i0 + j], dq[i1 + j]);
            let (e0, e1) = (r.inv_dq[i0 + j], r.inv_dq[i1 + j]);
            let b1 = d * ddq[i0 + j];
            let b2 = d * (ddq[i1 + j] - ddq[i0 + j]);
            let (mut q_min, mut q_max) = (p0.abs().min(p1.abs()), p0.abs().max(p1.abs()));
            let mut r_min = e0.abs().max(e1.abs());
            if p0 * p1 <= 0.0 || r_min == 0.0 {
                q_min = 0.0;
            }
            // q' has its extremum inside where q'' changes sign.
            if b1 * (b1 + b2) < 0.0 {
                let qv = p0 - 0.5 * b1 * b1 / b2;
                q_max = q_max.max(qv.abs());
                if qv * p0 <= 0.0 {
                    q_min = 0.0;
                } else if qv.abs() < q_min {
                    q_min = qv.abs();
                    r_min = 1.0 / q_min;
                }
            }
            if q_max <= MIN_D1 {
                continue;
            }
            let wb = 1.0 / (q_max * q_max);
            let (mut w0, mut w1) = (wb, wb);
            if q_min > 0.0 {
                // |X''| / v^2 <= 6 q'_f^2 / q'^4 + 2 |q'_ff| / |q'|^3.
                let q2 = b1.abs().max((b1 + b2).abs());
                let r2 = r_min * r_min;
                let bound = (6.0 * q2 * q2 * r2 + 2.0 * b2.abs() * r_min) * r2 / 8.0;
                let (a0, a1) = (e0 * e0 - bound, e1 * e1 - bound);
                if a0 + a1 > 2.0 * wb {
                    (w0, w1) = (a0, a1);
                }
            }
            let v2 = r.v[j] * r.v[j];
            self.x_vel[i0 + j] = self.x_vel[i0 + j].min(v2 * w0);
            self.x_vel[i1 + j] = self.x_vel[i1 + j].min(v2 * w1);
        }
    }

    /// Point k's (k < last) acceleration rows as lines into `lines` (all
    /// but the slot), the bound on |u| of their margins into `u_bound`;
    /// returns the largest admissible x. Needs point k's final `x_vel`
    /// (intervals k - 1 and k added).
    fn point_lines(&mut self, r: &Rows<'_>, k: usize, lines: &mut PointLines) -> f64 {
        let (n, ddq, a) = (r.n, r.ddq, r.a);
        let (i0, i1) = (k * n, (k + 1) * n);
        let x_vel = self.x_vel[i0..i1]
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        // |u| <= u0 + u1 x from the one row tightest at x_vel / 4.
        let x_ref = if x_vel.is_finite() { 0.25 * x_vel } else { 0.0 };
        let (mut u0, mut u1, mut best) = (f64::INFINITY, 0.0, f64::INFINITY);
        for j in 0..n {
            lines.inv_next[j] = r.inv_next(k, j);
            for (inv, d2) in [
                (r.inv_dq[i0 + j], ddq[i0 + j]),
                (lines.inv_next[j], ddq[i1 + j]),
            ] {
                let (c0, c1) = (a[j] * inv.abs(), d2.abs() * inv.abs());
                let bound = c0 + c1 * x_ref;
                // By selects: which row is tightest is not predictable.
                let take = (inv != 0.0) & (bound < best);
                u0 = if take { c0 } else { u0 };
                u1 = if take { c1 } else { u1 };
                best = if take { bound } else { best };
            }
        }
        let mut x_max = x_vel;
        self.u_bound[k] = (u0, u1);
        for j in 0..n {
            let (lim, m1) = r.accel_limit(k, j, (u0, u1));
            let ends = [
                (r.inv_dq[i0 + j], ddq[i0 + j]),
                (lines.inv_next[j], ddq[i1 + j]),
            ];
            for (e, (inv, d2)) in ends.into_iter().enumerate() {
                (lines.lower[2 * j + e], lines.upper[2 * j + e]) = if inv != 0.0 {
                    row_lines(lim, m1, inv, d2)
                } else {
                    if d2 != 0.0 || m1 != 0.0 {
                        x_max = x_max.min(lim / (d2.abs() + m1));
                    }
                    (NO_LOWER, NO_UPPER)
                };
            }
        }
        x_max
    }

    /// Point k's (k < last) upper lines again (all but the slot) from the
    /// stored bound on |u|: the lines [`RowTable::point_lines`] built; the
    /// rows' [`Rows::accel_limit`] per joint into `limits`.
    fn upper_lines(&self, r: &Rows<'_>, k: usize, upper: &mut [Line], limits: &mut [(f64, f64)]) {
        let (n, ddq) = (r.n, r.ddq);
        let (i0, i1) = (k * n, (k + 1) * n);
        for j in 0..n {
            let (lim, m1) = r.accel_limit(k, j, self.u_bound[k]);
            limits[j] = (lim, m1);
            let ends = [
                (r.inv_dq[i0 + j], ddq[i0 + j]),
                (r.inv_next(k, j), ddq[i1 + j]),
            ];
            for (e, (inv, d2)) in ends.into_iter().enumerate() {
                upper[2 * j + e] = if inv != 0.0 {
                    row_lines(lim, m1, inv, d2).1
                } else {
                    NO_UPPER
                };
            }
        }
    }
}

/// The interval of x in [0, x_max] admitting a u between the envelopes of
/// the `lower` and `upper` lines (None if empty).
///
/// F(x) = min_j U_j(x) - max_i L_i(x) is concave and piecewise linear,
/// and the line of the pair active at any x lies above F everywhere, so
/// Newton steps on that line (the pair's crossing) from x_max reach the
/// largest feasible x from the right and, from 0, the smallest from the
/// left, without overshooting: a few O(L + U) passes instead of the L U
/// pair crossings (the same answer; see the test against the pairwise
/// intersection).
fn feasible_x(lower: &[Line], upper: &[Line], x_max: f64) -> Option<(f64, f64)> {
    if lower.is_empty() || upper.is_empty() {
        return (x_max >= 0.0).then_some((0.0, x_max));
    }
    if !x_max.is_finite() {
        return feasible_x_pairwise(lower, upper, x_max);
    }
    let hi = newton_edge(lower, upper, x_max, x_max, true)?;
    let lo = newton_edge(lower, upper, x_max, 0.0, false)?;
    (lo <= hi).then_some((lo, hi))
}

/// The interval of [`feasible_x`] when x = 0 is known to be feasible
/// (TOPP-RA's rows here: u = 0 meets every acceleration row at x = 0, the
/// limits being symmetric, and the next set contains 0): [0, hi], with only
/// the right edge searched.
fn feasible_from_rest(lower: &[Line], upper: &[Line], x_max: f64) -> Option<(f64, f64)> {
    if lower.is_empty() || upper.is_empty() || !x_max.is_finite() {
        return feasible_x(lower, upper, x_max);
    }
    Some((0.0, newton_edge(lower, upper, x_max, x_max, true)?))
}

/// The first of `lines` with the largest value at `x` (`sign` 1: the
/// lower envelope's line) or the smallest (`sign` -1: the upper one's);
/// (0, 0) if every value is infinite that way (no line active).
///
/// The extreme value is found first in four independent lanes (no chain of
/// selects from line to line), then its first line.
#[inline]
fn active_line(lines: &[Line], x: f64, sign: f64) -> Line {
    let value = |&(a, b): &Line| sign * (a + b * x);
    let mut lanes = [f64::NEG_INFINITY; 4];
    let mut chunks = lines.chunks_exact(4);
    for chunk in &mut chunks {
        for (m, l) in lanes.iter_mut().zip(chunk) {
            let v = value(l);
            *m = if v > *m { v } else { *m };
        }
    }
    for (m, l) in lanes.iter_mut().zip(chunks.remainder()) {
        let v = value(l);
        *m = if v > *m { v } else { *m };
    }
    let best = lanes[0].max(lanes[1]).max(lanes[2].max(lanes[3]));
    if best == f64::NEG_INFINITY {
        return (0.0, 0.0);
    }
    lines
        .iter()
        .find(|l| value(l) == best)
        .copied()
        .unwrap_or((0.0, 0.0))
}

/// The feasible edge reached from `x` moving left (`from_right`) or right;
/// None when no feasible x in [0, x_max] lies on that side.
fn newton_edge(
    lower: &[Line],
    upper: &[Line],
    x_max: f64,
    mut x: f64,
    from_right: bool,
) -> Option<f64> {
    let mut previous: Option<[f64; 4]> = None;
    for _ in 0..4 * (lower.len() + upper.len()) {
        let (al, be) = active_line(lower, x, 1.0);
        let (ga, de) = active_line(upper, x, -1.0);
        // The pairwise form's tolerance: (be - de) x <= ga - al + slack.
        let slack = 1e-12 * (ga.abs() + al.abs()).max(1.0);
        let (c, r) = (be - de, ga - al);
        // Feasible, or at the crossing of the same pair (to rounding).
        if c * x <= r + slack || previous == Some([al, be, ga, de]) {
            return Some(x);
        }
        previous = Some([al, be, ga, de]);
        // The active pair's line lies above F: where it is negative, so is
        // F. Move to its crossing if that lies on this side.
        let next = (r + slack) / c;
        let on_side = if from_right {
            c > 0.0 && next >= 0.0
        } else {
            c < 0.0 && next <= x_max
        };
        if !on_side {
            return None;
        }
        x = next;
    }
    let (lo, hi) = feasible_x_pairwise(lower, upper, x_max)?;
    Some(if from_right { hi } else { lo })
}

/// The same interval by intersecting every pair's constraint (L U work).
fn feasible_x_pairwise(lower: &[Line], upper: &[Line], x_max: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (0.0f64, x_max);
    for &(al, be) in lower {
        for &(ga, de) in upper {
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

/// The binding constraints counted point by point along the grid: per joint
/// and kind (velocity, acceleration) the active points and the runs of
/// consecutive ones as path intervals.
struct BindingTally {
    counts: Vec<[usize; 2]>,
    intervals: Vec<[Vec<[f64; 2]>; 2]>,
    interval_counts: Vec<[usize; 2]>,
    was_active: Vec<[bool; 2]>,
}

impl BindingTally {
    fn new(n: usize) -> Self {
        Self {
            counts: vec![[0; 2]; n],
            intervals: vec![[Vec::new(), Vec::new()]; n],
            interval_counts: vec![[0; 2]; n],
            was_active: vec![[false; 2]; n],
        }
    }

    /// The next grid point, at path fraction `frac`; `active(j)`: whether
    /// joint j's velocity and acceleration limits bind there.
    fn point(&mut self, frac: f64, active: impl Fn(usize) -> [bool; 2]) {
        for j in 0..self.counts.len() {
            let active = active(j);
            for (c, &on) in active.iter().enumerate() {
                if on {
                    self.counts[j][c] += 1;
                    if !self.was_active[j][c] {
                        self.interval_counts[j][c] += 1;
                        if self.intervals[j][c].len() < MAX_BINDING_INTERVALS {
                            self.intervals[j][c].push([frac, frac]);
                        }
                    } else if self.interval_counts[j][c] <= MAX_BINDING_INTERVALS {
                        if let Some(iv) = self.intervals[j][c].last_mut() {
                            iv[1] = frac;
                        }
                    }
                }
                self.was_active[j][c] = on;
            }
        }
    }

    /// The binding constraints of `points` grid points, most frequent first.
    fn finish(mut self, points: usize) -> Vec<Binding> {
        let total = points as f64;
        let mut binding: Vec<Binding> = Vec::new();
        for j in 0..self.counts.len() {
            for (c, kind) in [LimitKind::Velocity, LimitKind::Acceleration]
                .into_iter()
                .enumerate()
            {
                if self.counts[j][c] > 0 {
                    binding.push(Binding {
                        joint: j,
                        kind,
                        fraction: self.counts[j][c] as f64 / total,
                        path_intervals: std::mem::take(&mut self.intervals[j][c]),
                        interval_count: self.interval_counts[j][c],
                    });
                }
            }
        }
        binding.sort_by(|p, q| q.fraction.total_cmp(&p.fraction));
        binding
    }
}

type GridSolution = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<Binding>);

/// TOPP-RA on the grid: backward controllable sets, greedy forward pass,
/// times and binding constraints.
fn solve_grid(r: &Rows<'_>) -> Result<GridSolution, RetimeError> {
    let (grid, dq, ddq, n) = (r.grid, r.dq, r.ddq, r.n);
    let last = grid.len() - 1;
    let slot = 2 * n;
    let mut lines = PointLines::new(n);
    // Freed before the samples are made (which then take its memory).
    let mut table = RowTable::default();
    table.reset(grid.len(), n);
    // Backward: K_last = {0}; K_k = {x: exists u, x + 2 D u in K_{k+1}};
    // point k's rows once intervals k and k - 1 gave its velocity bounds.
    let mut lo = vec![0.0; grid.len()];
    let mut hi = vec![0.0; grid.len()];
    table.add_interval_velocity(r, last - 1);
    for k in (0..last).rev() {
        if k > 0 {
            table.add_interval_velocity(r, k - 1);
        }
        let x_max = table.point_lines(r, k, &mut lines);
        let d2 = 2.0 * (grid[k + 1] - grid[k]);
        // The next set's bounds as the slot's two lines.
        lines.lower[slot] = (lo[k + 1] / d2, -1.0 / d2);
        lines.upper[slot] = (hi[k + 1] / d2, -1.0 / d2);
        let (a_k, b_k) = feasible_from_rest(&lines.lower, &lines.upper, x_max)
            .ok_or(RetimeError::Infeasible { index: k })?;
        lo[k] = a_k;
        hi[k] = b_k;
    }
    if lo[0] > 0.0 {
        return Err(RetimeError::Infeasible { index: 0 });
    }
    // Forward: the largest admissible u at each step (the slot's upper line
    // keeps x_{k+1} <= hi_{k+1}), and the binding constraints at each grid
    // point as it is passed (the interval's u on its left).
    let mut x = vec![0.0; grid.len()];
    let mut u = vec![0.0; last];
    let mut limits = vec![(0.0, 0.0); n];
    let mut tally = BindingTally::new(n);
    let s_end = grid[last] - grid[0];
    let frac = |k: usize| (grid[k] - grid[0]) / s_end;
    // The speed within 1e-6 relative of its bound, or the acceleration row
    // within 1e-6 of its limit (both less their margins).
    let active = |k: usize, x: f64, u: f64, j: usize, (lim, nu): (f64, f64)| {
        let i = k * n + j;
        [
            x >= table.x_vel[i] * (1.0 - 2e-6),
            (dq[i] * u + ddq[i] * x).abs() >= (lim - nu * x) * (1.0 - 1e-6),
        ]
    };
    for k in 0..last {
        let d2 = 2.0 * (grid[k + 1] - grid[k]);
        let upper = &mut lines.upper;
        table.upper_lines(r, k, &mut upper[..slot], &mut limits);
        upper[slot] = (hi[k + 1] / d2, -1.0 / d2);
        let uk = upper
            .iter()
            .map(|(g, d)| g + d * x[k])
            .fold(f64::INFINITY, f64::min);
        let x_next = (x[k] + d2 * uk).clamp(lo[k + 1], hi[k + 1]).max(0.0);
        x[k + 1] = x_next;
        u[k] = (x_next - x[k]) / d2;
        tally.point(frac(k), |j| active(k, x[k], u[k], j, limits[j]));
    }
    x[last] = 0.0;
    u[last - 1] = (x[last] - x[last - 1]) / (2.0 * (grid[last] - grid[last - 1]));
    // The last point, at rest, has the last interval's acceleration.
    tally.point(frac(last), |j| {
        active(last, x[last], u[last - 1], j, limits[j])
    });
    let binding = tally.finish(grid.len());
    let sdot: Vec<f64> = x.iter().map(|v| v.max(0.0).sqrt()).collect();
    let mut t = vec![0.0; grid.len()];
    for k in 0..last {
        let den = sdot[k] + sdot[k + 1];
        if den <= 0.0 {
            return Err(RetimeError::Infeasible { index: k });
        }
        t[k + 1] = t[k] + 2.0 * (grid[k + 1] - grid[k]) / den;
    }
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

    /// The number of samples of [`Retimed::sample_every`]: every `dt` [s]
    /// from 0, then the duration (the last step between dt/2 and 3 dt/2).
    fn regular_samples(&self, dt: f64) -> usize {
        ((self.duration_s / dt - 0.5).floor().max(0.0)) as usize + 1
    }

    /// (q, q_dot, q_ddot) at time `t` [s] (clamped to [0, duration]).
    pub fn eval(&self, t: f64) -> RetimedSample {
        let t = t.clamp(0.0, self.duration_s);
        let (s, sd, u) = self.path_state(t);
        let s = s.clamp(self.grid_s[0], self.grid_s[self.grid_s.len() - 1]);
        let n = self.spline.dim();
        let mut v = Vec::with_capacity(3 * n);
        self.eval_extend(self.spline.piece(s), s, sd, u, &mut v);
        RetimedSample {
            t,
            q: v[..n].to_vec(),
            q_dot: v[n..2 * n].to_vec(),
            q_ddot: v[2 * n..].to_vec(),
        }
    }

    /// q, q_dot, q_ddot (n values each) appended to `out`, from the path
    /// state (s in piece `piece` of the spline, s_dot, s_ddot).
    fn eval_extend(&self, piece: usize, s: f64, sd: f64, u: f64, out: &mut Vec<f64>) {
        let n = self.spline.dim();
        let c = &self.power[piece * n..(piece + 1) * n];
        let t = s - self.spline.knots()[piece];
        out.extend(c.iter().map(|c| eval_power(c, t).0));
        out.extend(c.iter().map(|c| eval_power(c, t).1 * sd));
        out.extend(c.iter().map(|c| {
            let (_, dy, ddy) = eval_power(c, t);
            ddy * sd * sd + dy * u
        }));
    }

    /// Samples every `dt` [s] from 0, the last at the duration (the last
    /// step between dt/2 and 3 dt/2, so that differences stay well scaled).
    pub fn sample_every(&self, dt: f64) -> RetimedSamples {
        let mut samples = RetimedSamples::default();
        self.sample_into(dt, &mut samples, None);
        samples
    }

    /// [`Retimed::sample_every`] into `self.samples` (its buffers reused),
    /// each sample's central differences into `check` as it is made.
    fn samples_into(&mut self, dt: f64, check: &mut RatioCheck) {
        let mut samples = std::mem::take(&mut self.samples);
        self.sample_into(dt, &mut samples, Some(check));
        self.samples = samples;
    }

    /// [`Retimed::sample_every`] into `samples` (cleared first), and with
    /// `check` [`sample_ratios`]'s differences as the samples are made. The
    /// grid interval and the spline piece are followed from sample to
    /// sample instead of searched.
    fn sample_into(
        &self,
        dt: f64,
        samples: &mut RetimedSamples,
        mut check: Option<&mut RatioCheck>,
    ) {
        let n = self.spline.dim();
        let regular = self.regular_samples(dt);
        let RetimedSamples { dim, t, values } = samples;
        *dim = n;
        t.clear();
        t.extend((0..regular).map(|i| i as f64 * dt));
        t.push(self.duration_s);
        let w = 3 * n;
        values.clear();
        values.reserve(t.len() * w);
        let (mut k, mut piece) = (0, 0);
        let (s_first, s_last) = (self.grid_s[0], self.grid_s[self.grid_s.len() - 1]);
        for (i, &ti) in t.iter().enumerate() {
            let tc = ti.clamp(0.0, self.duration_s);
            k = self.interval_from(k, tc);
            let (s, sd, u) = self.path_state_in(k, tc);
            let s = s.clamp(s_first, s_last);
            piece = self.spline.piece_from(piece, s);
            self.eval_extend(piece, s, sd, u, values);
            if let Some(c) = check.as_deref_mut() {
                if i >= 2 {
                    let q = |m: usize| &values[m * w..m * w + n];
                    c.add(t[i - 1] - t[i - 2], ti - t[i - 1], q(i - 2), q(i - 1), q(i));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The toppra_check script's synthetic path: q_j(i) = sin(0.1 i (1 + 0.3 j)).
    fn synthetic(waypoints: usize) -> Vec<VecN> {
        (0..waypoints)
            .map(|i| {
                let x = i as f64 * 0.1;
                VecN::from_iterator(7, (0..7).map(|j| (x * (1.0 + 0.3 * j as f64)).sin()))
            })
            .collect()
    }

    const VEL: [f64; 7] = [2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0];
    const ACC: [f64; 7] = [5.0, 4.0, 6.0, 5.0, 8.0, 8.0, 10.0];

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
        let path = synthetic(40);
        let (v, a) = (VEL, ACC);
        let r = topp_ra(&path, &v, &a, &RetimeOptions::default()).unwrap();
        let (rv, ra) = sample_ratios(&r.samples, &v, &a);
        assert!(rv <= 1.0 + 1e-6 && ra <= 1.0 + 1e-6, "{rv} {ra}");
        assert_eq!((r.max_velocity_ratio, r.max_acceleration_ratio), (rv, ra));
        // Followed intervals and pieces give the bisection's samples.
        for (i, sample) in r.samples.iter().enumerate().step_by(97) {
            assert_eq!(r.eval(sample.t).as_ref(), sample, "sample {i}");
        }
        assert!(
            rv > 0.9 || ra > 0.9,
            "time-optimal: some limit binds ({rv}, {ra})"
        );
        // Rest at both ends, and the path is followed.
        let first = r.samples.first().unwrap();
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

    /// The interval margins: the analytic q_dot and q_ddot at 33 points of
    /// every grid interval stay within the limits, so the first solution
    /// passes the sample check (no tightening round), on the bench's
    /// 1000-waypoint path (constraints at the grid points alone exceed the
    /// acceleration limit by up to 7 % there) and on a 200-waypoint one
    /// (4 times coarser in s per grid interval).
    #[test]
    fn limits_hold_inside_every_grid_interval() {
        for (waypoints, options) in [
            (1000, RetimeOptions::default()),
            (
                200,
                RetimeOptions {
                    min_grid: 800,
                    ..RetimeOptions::default()
                },
            ),
        ] {
            let r = topp_ra(&synthetic(waypoints), &VEL, &ACC, &options).unwrap();
            assert_eq!(r.rounds, 0, "{waypoints} waypoints");
            let (mut worst_v, mut worst_a) = (0.0f64, 0.0f64);
            for k in 0..r.grid_t.len() - 1 {
                let (t0, t1) = (r.grid_t[k], r.grid_t[k + 1]);
                for i in 0..=32 {
                    let s = r.eval(t0 + (t1 - t0) * i as f64 / 32.0);
                    for j in 0..7 {
                        worst_v = worst_v.max(s.q_dot[j].abs() / VEL[j]);
                        worst_a = worst_a.max(s.q_ddot[j].abs() / ACC[j]);
                    }
                }
            }
            assert!(
                worst_v <= 1.0 + 1e-9 && worst_a <= 1.0 + 1e-9,
                "{waypoints} waypoints: {worst_v} {worst_a}"
            );
            // Time-optimal still: both kinds of limit bind somewhere.
            assert!(worst_v > 0.999 && worst_a > 0.999, "{worst_v} {worst_a}");
        }
    }

    /// The flat samples serialize as the per-sample objects did.
    #[test]
    fn samples_serialize_as_sample_objects() {
        let r = topp_ra(&synthetic(12), &VEL, &ACC, &RetimeOptions::default()).unwrap();
        let json = serde_json::to_value(&r.samples).unwrap();
        assert_eq!(json.as_array().unwrap().len(), r.samples.len());
        assert_eq!(r.samples.iter().len(), r.samples.len());
        for i in [0, r.samples.len() / 2, r.samples.len() - 1] {
            let owned = r.samples.get(i).unwrap().to_sample();
            assert_eq!(json[i], serde_json::to_value(&owned).unwrap());
            assert_eq!(owned.q.len(), 7);
        }
        assert!(r.samples.get(r.samples.len()).is_none());
        assert_eq!(r.sample_every(1e-3), r.samples);
    }

    /// Lines of random rows for the feasibility tests.
    #[derive(Default)]
    struct Lines {
        lower: Vec<Line>,
        upper: Vec<Line>,
        x_max: f64,
    }

    impl Lines {
        /// -a <= d1 u + d2 x <= a as bounds on u (or on x when d1 = 0).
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
    }

    /// The Newton edges of the controllable interval against the pairwise
    /// intersection, on random line sets (feasible and not), with and
    /// without inactive lines.
    #[test]
    fn newton_feasible_interval_matches_the_pairwise_one() {
        let mut rng = crate::math::Lcg::new(11);
        let (mut feasible, mut worst) = (0, 0.0f64);
        for trial in 0..20_000 {
            let mut lines = Lines {
                x_max: rng.uniform(0.1, 10.0),
                ..Lines::default()
            };
            for _ in 0..1 + (rng.next_u64() % 8) as usize {
                let d1 = rng.uniform(-2.0, 2.0);
                let d2 = rng.uniform(-3.0, 3.0);
                lines.push_row(d1, d2, rng.uniform(0.1, 5.0));
            }
            if trial % 2 == 1 {
                lines.lower.push(NO_LOWER);
                lines.upper.push(NO_UPPER);
            }
            // An asymmetric row as the backward pass adds.
            let d = rng.uniform(0.01, 0.1);
            lines.lower.push((rng.uniform(0.0, 3.0) / d, -1.0 / d));
            lines.upper.push((rng.uniform(3.0, 6.0) / d, -1.0 / d));
            let (a, b) = (
                feasible_x(&lines.lower, &lines.upper, lines.x_max),
                feasible_x_pairwise(&lines.lower, &lines.upper, lines.x_max),
            );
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
