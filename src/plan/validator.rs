//! The certified motion validator: a joint-space segment is accepted only
//! when the exact clearance at a finite set of its states, together with a
//! bound on how far any point of a link can move, proves the whole
//! continuous motion free (conservative advancement; Schwarzer, Saha &
//! Latombe 2005, "Adaptive dynamic collision checking for single and
//! multiple articulated robots in complex environments").
//!
//! # The displacement bound
//! Along q(s) = q0 + s (q1 - q0), s in [0, 1], a point p fixed on the
//! frame of capsule c moves with velocity sum_j dq_j J_j(p), where
//! |J_j(p)| is p's distance from joint j's axis (revolute) or 1
//! (prismatic). So over any sub-interval of length h no point of the capsule
//! moves farther than h B_c with B_c = sum_j r_cj |dq_j| when r_cj bounds
//! that distance for every configuration. [`MotionValidator`] computes r_cj
//! once, at construction, from the model (valid for all q):
//! - j is the capsule frame's own joint: the exact largest distance of the
//!   capsule from that axis (both are fixed in the frame): the larger of
//!   its axis endpoints' distances plus the radius (distance to a line is
//!   convex, so the endpoints bound the segment);
//! - j an earlier joint: distance to a line is 1-Lipschitz, so
//!   dist(p, L_j) <= dist(o_{j+2}, L_j) + |o_{j+3} - o_{j+2}| + ... +
//!   |p - o_f|, with o_i the origin of frame i. Each term is a constant of
//!   the model (dist(o_{j+2}, L_j) and each |o_{i+1} - o_i| are fixed in one
//!   frame; a prismatic joint between adds the largest |q| of its range);
//! - j prismatic: 1 [m/m]; joints after the capsule's frame: 0.
//!
//! A link-obstacle pair at clearance d at s is then free on
//! [s - h, s + h] while h B_c < d - floor, a link-link pair while
//! h B_ab < d - floor, where B_ab sums r_bj |dq_j| over the joints between
//! the pair's frames only (a pair's distance does not change with the joints
//! that carry both links: in the earlier link's frame only the later one
//! moves). The checked states' covering intervals must meet for a motion to
//! be certified. Pairs are evaluated best first (by a lower bound of their
//! ratio (d - floor) / B), so far pairs cost only a lower bound.
//!
//! # The local bound
//! The constants r_cj hold for the arm stretched out, and their sum adds
//! the joints' contributions in magnitude; the motion adds them as
//! vectors. At a checked state, the frame f of a capsule moves with the
//! twist (omega_f, v_f) = sum_{j < f} dq_j (axis_j, o_j x axis_j) (a
//! prismatic joint adds (0, dq_j axis_j)), its points p with
//! omega_f x p + v_f, so the capsule's largest point speed is exactly
//! A = max(|omega_f x a + v_f|, |omega_f x b + v_f|) + |omega_f| radius
//! (the speed is convex along the axis a-b). A point's acceleration is
//! sum_j dq_j d(phi_j)/ds with phi_j = axis_j x (p - o_j): the axis turns
//! with the joints before it, at |Omega_j| <= W_j = sum_{i < j} |dq_i|
//! (revolute i), and p moves relative to it, so (taking p - o_j
//! perpendicular to the axis, which leaves the sum unchanged)
//! |d(phi_j)/ds| <= 2 W_j r_cj + sum_{j <= i < f} |dq_i| r_ci (a prismatic
//! joint: W_j). The speed thus stays below A + C |t| with C = sum_j |dq_j|
//! times that, and over [s - t, s + t] no point of the capsule moves
//! farther than A t + C t^2 / 2. A self pair's later capsule moves
//! relative to the earlier frame lo with the difference of the two
//! frames' twists, and C sums over the joints lo..f between them. A pair
//! with margin m = d - floor is then free for t below the larger of m / B
//! and the root 2 m / (A + sqrt(A^2 + 2 C m)) of that quadratic; both
//! hold, so the larger does.
//!
//! (An earlier local bound, sum_j |dq_j| times the capsule's distance from
//! joint j's axis at the state, with its own growth term, never gave the
//! larger radius once this one existed: on the MotionBenchMaker
//! development set the evaluation counts were the same without it, and it
//! was dropped.)

use crate::collision::{CollisionModel, SolidDistances};
use crate::geometry::exact::closest_points_segment_segment;
use crate::geometry::{Obstacle, ObstacleId, ObstacleShape, World};
use crate::math::{Pose, Vec3};
use crate::robot::{JointKind, Robot};

/// Options of the motion validator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValidatorOptions {
    /// Clearance floor [m]: a state is valid when its clearance exceeds it,
    /// a certified motion keeps every pair's clearance above it.
    pub clearance_m: f64,
    /// Largest number of clearance evaluations per motion; a motion that
    /// needs more is refused (refusing is always sound).
    pub max_checks_per_motion: usize,
    /// [`MotionValidator::advance`] stops when the clearance margin above
    /// the floor drops below this [m].
    pub advance_stop_m: f64,
    /// The geometry certified: the links' solids (capsules as bounds) or
    /// the capsules alone.
    pub collision_model: CollisionModel,
}

impl Default for ValidatorOptions {
    fn default() -> Self {
        Self {
            clearance_m: 0.0,
            max_checks_per_motion: 20_000,
            advance_stop_m: 1e-3,
            collision_model: CollisionModel::Exact,
        }
    }
}

/// Growth cap of [`MotionValidator::advance`]'s steps: a step's covering
/// radius is sought up to this multiple of the previous one only, so that
/// pairs far beyond the reach of such a step cost no bound at all (a
/// shorter radius is always sound; the steps still grow geometrically).
const ADVANCE_GROWTH: f64 = 2.0;

/// Cap of [`MotionValidator::advance`]'s first covering radius [s units]:
/// a shorter cap leaves fewer pairs to evaluate at the start, and the steps
/// still grow by [`ADVANCE_GROWTH`] (a shorter radius is always sound).
const ADVANCE_FIRST_CAP: f64 = 0.3;

/// Levels of refusal probes ([`MotionValidator::refused`]) that
/// [`MotionValidator::check_motions`] makes before it certifies: s = 1/2,
/// then 1/4 and 3/4, then the odd eighths of every motion. On the
/// MotionBenchMaker development set (seed 1, `benchmark-moveit --repeat 3`,
/// three alternating rounds) the median total time was 0.89-0.97 ms with
/// no probes, 0.69-0.81 ms with one level, 0.58-0.61 ms with two,
/// 0.57-0.59 ms with three and 0.61-0.68 ms with four; the instructions of
/// search and simplification (callgrind) 604M, 586M and 599M with two,
/// three and four.
const PROBE_LEVELS: u32 = 3;

/// [`MotionValidator::advance`] evaluates its target's covering interval
/// once it has come this far [s units].
const TARGET_COVER_FROM: f64 = 0.5;

/// A pair whose capsule clearance is less than this [m] above the floor
/// gets its distance on the links' real solids (where the robot has them):
/// the capsules' clearance is a lower bound of it (every solid lies inside
/// its link's capsules), the solids' a larger one, at the cost of a parry
/// query on the real shapes. Farther pairs keep the capsules' answer. On
/// the 140 MotionBenchMaker development problems (one run each), the
/// median total time was 1.10 ms refining only pairs the capsules put at
/// or below the floor, 0.98 ms at 2 mm, 1.02 ms at 5 mm, 2.04 ms at 1 cm,
/// 2.1 ms at 2 cm and 2.6 ms at 4 cm; 137 to 138 of 140 solved each time.
/// 5 mm gave the lowest means (cage 57 ms against 82 ms at 0 and 2 mm).
const REFINE_BELOW_M: f64 = 0.005;

/// Shrink factor of a covering radius, so that covered motions keep the
/// clearance strictly above the floor.
const COVER_SHRINK: f64 = 1.0 - 1e-9;

/// Certifies joint-space motions with the exact clearance (obstacles and
/// the robot's checked self pairs) and the displacement bound (module docs).
#[derive(Clone, Debug)]
pub struct MotionValidator<'a> {
    robot: &'a Robot,
    world: &'a World,
    options: ValidatorOptions,
    /// Set by another thread to stop: every motion is then refused.
    cancel: Option<&'a std::sync::atomic::AtomicBool>,
    /// r_cj [m/rad or m/m], capsule-major (`reach[c * n + j]`).
    reach: Vec<f64>,
    /// Self pairs checked (capsule indices).
    self_pairs: Vec<(usize, usize)>,
    radii: Vec<f64>,
    poses_w: Vec<Pose>,
    segments_w: Vec<(Vec3, Vec3)>,
    /// Each capsule's axis midpoint in the world [m] (its bounding
    /// sphere's centre, radius `sphere_radius`).
    centers_w: Vec<Vec3>,
    /// Per self pair (i, j), the joints that move the two capsules
    /// relative to each other: frames min..max of the pair, so joints
    /// `lo..hi`, and the capsule on the later frame.
    pair_joints: Vec<(usize, usize, usize)>,
    /// Scratch: A of the local bound per capsule at the last checked
    /// state [m].
    local: Vec<f64>,
    /// Scratch: A of the local bound per self pair at the last checked
    /// state [m].
    pair_local: Vec<f64>,
    /// Scratch: the twist (angular velocity, linear velocity of the point
    /// at the world origin) of each frame along the current motion at the
    /// last checked state, per unit s [rad, m]: frame f's points move with
    /// omega x p + v.
    twists_w: Vec<(Vec3, Vec3)>,
    /// Bounding sphere (centre [m], radius [m]) of each obstacle.
    obstacle_spheres: Vec<(Vec3, f64)>,
    /// Scratch: (ratio lower bound, pair index) of the pairs to evaluate.
    candidates: Vec<Candidate>,
    /// Boxes of the scene in their own frames, for the separating-axis
    /// lower bound (None for other shapes).
    boxes: Vec<Option<BoxFrame>>,
    /// Scratch: per capsule, true once `local` holds its value at the last
    /// checked state (computed on first use).
    local_ready: Vec<bool>,
    /// Scratch: per self pair, true once `pair_local` holds its value at
    /// the last checked state.
    pair_local_ready: Vec<bool>,
    /// Half the axis length plus the radius of each capsule [m] (a
    /// constant of the model: the capsule's bounding sphere about its
    /// axis midpoint).
    sphere_radius: Vec<f64>,
    /// Scratch: interpolated configuration.
    q: Vec<f64>,
    /// The terms of the current motion.
    m: MotionTerms,
    /// Terms of the other motions of [`Self::check_motions`] (kept while it
    /// switches between them; a pool, so that no call allocates anew).
    parked: Vec<MotionTerms>,
    /// True for each revolute joint.
    revolute: Vec<bool>,
    /// Clearance evaluations so far.
    evaluations: u64,
    /// The links' real solids, where the robot has them: a pair whose
    /// capsule clearance is within [`REFINE_BELOW_M`] of the floor gets its
    /// solids' distance (a larger lower bound) instead.
    exact: Option<SolidDistances>,
}

/// The terms of one motion q0 -> q1, set by [`MotionValidator::set_motion`]
/// (the per-capsule and per-pair ones of the local bound on first use).
#[derive(Clone, Debug, Default)]
struct MotionTerms {
    /// q1 - q0 per joint (signed).
    dq: Vec<f64>,
    /// |q1 - q0| per joint.
    dq_abs: Vec<f64>,
    /// B_c per capsule [m].
    bound: Vec<f64>,
    /// The relative displacement bound of each self pair [m].
    pair_bound: Vec<f64>,
    /// G_cj = sum_{i > j} r_ci |dq_i|, capsule-major [m].
    growth: Vec<f64>,
    /// C of the local bound per capsule (module docs) [m].
    curvature: Vec<f64>,
    /// C of the local bound per self pair [m].
    pair_curvature: Vec<f64>,
    /// Per capsule, true once `growth` and `curvature` hold its values.
    motion_ready: Vec<bool>,
    /// Per self pair, true once `pair_curvature` holds its value.
    pair_motion_ready: Vec<bool>,
    /// Per capsule: a lower bound of its clearance from every obstacle, and
    /// the s at which it holds.
    memo_capsules: Vec<(f64, f64)>,
    /// The pair that limited the last covering radius (a warm start).
    last_limiting: usize,
}

impl MotionTerms {
    /// Terms sized for `caps` capsules, `pairs` self pairs and `n` joints.
    fn new(caps: usize, pairs: usize, n: usize) -> Self {
        Self {
            dq: vec![0.0; n],
            dq_abs: vec![0.0; n],
            bound: vec![0.0; caps],
            pair_bound: vec![0.0; pairs],
            growth: vec![0.0; caps * n],
            curvature: vec![0.0; caps],
            pair_curvature: vec![0.0; pairs],
            motion_ready: vec![false; caps],
            pair_motion_ready: vec![false; pairs],
            memo_capsules: vec![NO_MEMO; caps],
            last_limiting: usize::MAX,
        }
    }
}

/// Largest distance [m] of a capsule of `robot` from joint `j`'s axis for
/// any configuration (or 1 for a prismatic joint): r_cj of the module docs.
fn reach_bound(robot: &Robot, frame: usize, a: &Vec3, b: &Vec3, radius: f64, j: usize) -> f64 {
    if j + 1 > frame {
        return 0.0;
    }
    let joint = &robot.joints[j];
    if joint.kind == JointKind::Prismatic {
        return 1.0;
    }
    let axis = joint.axis.into_inner();
    let dist_line = |p: &Vec3| (p - axis * p.dot(&axis)).norm();
    if j + 1 == frame {
        return dist_line(a).max(dist_line(b)) + radius;
    }
    let range = |i: usize| {
        let ji = &robot.joints[i];
        match ji.kind {
            JointKind::Revolute => 0.0,
            JointKind::Prismatic => ji.lower.abs().max(ji.upper.abs()),
        }
    };
    // Frame j + 1 holds joint j + 1's origin (frame j + 2's origin when it
    // is revolute) at a fixed distance from L_j.
    let mut r = dist_line(&robot.joints[j + 1].pose_prev_joint.translation.vector) + range(j + 1);
    for i in j + 2..frame {
        r += robot.joints[i].pose_prev_joint.translation.vector.norm() + range(i);
    }
    r + a.norm().max(b.norm()) + radius
}

/// A pair to evaluate in [`MotionValidator::cover`].
#[derive(Clone, Copy, Debug)]
struct Candidate {
    /// Lower bound of its covering radius [s units].
    key: f64,
    /// Obstacle pairs first (`c * n_obs + o`), then self pairs.
    index: usize,
    /// Lower bound of its clearance [m].
    lb: f64,
    /// A link-box pair: its lower bound is the separating-axis one, and an
    /// upper bound is computed when the pair is evaluated.
    boxed: bool,
}

/// A lower bound closer than this fraction of the margin to the upper bound
/// is used as the pair's clearance without the exact routine (it is a lower
/// bound, so the certificate holds; the covering radius is at most this
/// fraction shorter).
const TIGHT: f64 = 0.05;

/// Rounding margin [m] of the squared bounding-sphere test in
/// [`MotionValidator::cover`].
const SQUARED_MARGIN: f64 = 1e-9;

/// Rounding margin [m] subtracted from the separating-axis bound.
const SAT_MARGIN: f64 = 1e-9;

/// Rounding margin [m] subtracted from a lower bound carried along a motion
/// to another state (the interpolated states are exact to about 1e-16 rad).
const CARRY_MARGIN: f64 = 1e-9;

/// No lower bound known yet (a memo entry of [`MotionValidator::cover`]).
const NO_MEMO: (f64, f64) = (f64::NEG_INFINITY, 0.0);

/// The lower bound `memo` = (lb, s0) carried to s along the current motion,
/// for a pair whose clearance changes by at most `bound` per unit s.
#[inline]
fn carried(memo: (f64, f64), bound: f64, s: f64) -> f64 {
    memo.0 - bound * (s - memo.1).abs() - CARRY_MARGIN
}

/// An oriented box in its own frame: p_box = rotation^T (p_w - center).
#[derive(Clone, Copy, Debug)]
struct BoxFrame {
    center: Vec3,
    rotation_t: crate::math::Mat3,
    half: Vec3,
}

impl BoxFrame {
    fn of(o: &Obstacle) -> Option<Self> {
        match &o.shape {
            ObstacleShape::Box {
                center,
                half_extents,
                rotation,
            } => Some(Self {
                center: *center,
                rotation_t: rotation.matrix().transpose(),
                half: *half_extents,
            }),
            _ => None,
        }
    }

    /// A lower bound [m] of the distance between the segment a-b and the
    /// solid box: the largest gap of the projections on the box's axes
    /// (projection is 1-Lipschitz).
    #[inline]
    fn gap_segment(&self, a: &Vec3, b: &Vec3) -> f64 {
        let pa = self.rotation_t * (a - self.center);
        let pb = self.rotation_t * (b - self.center);
        let mut gap = 0.0_f64;
        for i in 0..3 {
            let (lo, hi) = (pa[i].min(pb[i]), pa[i].max(pb[i]));
            gap = gap.max(lo - self.half[i]).max(-self.half[i] - hi);
        }
        gap
    }

    /// Squared distance [m^2] of the point p from the solid box.
    #[inline]
    fn squared_distance(&self, p: &Vec3) -> f64 {
        let pb = self.rotation_t * (p - self.center);
        let mut sq = 0.0;
        for i in 0..3 {
            let e = (pb[i].abs() - self.half[i]).max(0.0);
            sq += e * e;
        }
        sq
    }

    /// An upper bound [m] of the distance between the segment a-b and the
    /// solid box: the smallest distance of its endpoints and its midpoint
    /// (one square root, of the smallest squared distance).
    #[inline]
    fn upper_segment(&self, a: &Vec3, b: &Vec3) -> f64 {
        self.squared_distance(a)
            .min(self.squared_distance(b))
            .min(self.squared_distance(&((a + b) * 0.5)))
            .sqrt()
    }
}

/// The covering radius [s units] of a pair with margin `m` = d - floor
/// [m] above the floor: the larger of m / B (global bound `b`) and the root
/// of A t + C t^2 / 2 = m (local bound `a`, growth `c`; module docs).
/// +inf for a pair that does not move; -inf at or below the floor.
#[inline]
fn cover_radius(m: f64, b: f64, a: f64, c: f64) -> f64 {
    if m <= 0.0 {
        return f64::NEG_INFINITY;
    }
    if b <= 0.0 {
        return f64::INFINITY;
    }
    let global = m / b;
    let local = 2.0 * m / (a + (a * a + 2.0 * c * m).sqrt());
    if local.is_finite() {
        global.max(local)
    } else {
        global
    }
}

/// The displacement bound [m] over t [s units] of a capsule or self pair
/// with global bound `b` and local bound (a, c) (module docs): both hold,
/// so the lesser does.
#[inline]
fn displacement_over(t: f64, b: f64, a: f64, c: f64) -> f64 {
    (b * t).min(a * t + 0.5 * c * t * t)
}

/// The largest speed [m per unit s] of a point of the capsule with axis
/// a-b and `radius` [m] under the twist (omega, v) (points p move with
/// omega x p + v): the larger at the axis ends (the speed is convex along
/// the axis) plus |omega| radius.
#[inline]
fn twist_speed(omega: &Vec3, v: &Vec3, a: &Vec3, b: &Vec3, radius: f64) -> f64 {
    let sa = (omega.cross(a) + v).norm_squared();
    let sb = (omega.cross(b) + v).norm_squared();
    sa.max(sb).sqrt() + omega.norm() * radius
}

/// Bounding sphere of an obstacle at its spec position (the validator
/// checks a static scene).
fn bounding_sphere(o: &Obstacle) -> (Vec3, f64) {
    match &o.shape {
        ObstacleShape::Sphere { center, radius } => (*center, *radius),
        ObstacleShape::Cylinder {
            center,
            radius,
            height,
            ..
        } => (*center, radius.hypot(0.5 * height)),
        ObstacleShape::Capsule { from, to, radius } => {
            ((from + to) * 0.5, 0.5 * (to - from).norm() + radius)
        }
        ObstacleShape::Box {
            center,
            half_extents,
            ..
        } => (*center, half_extents.norm()),
        #[allow(unreachable_patterns)]
        _ => (Vec3::zeros(), f64::INFINITY),
    }
}

/// A lower bound [m] of the distance of two capsules: that of their
/// bounding spheres.
fn lower_bound_capsules(s1: &(Vec3, Vec3), r1: f64, s2: &(Vec3, Vec3), r2: f64) -> f64 {
    let (c1, c2) = ((s1.0 + s1.1) * 0.5, (s2.0 + s2.1) * 0.5);
    (c1 - c2).norm() - 0.5 * ((s1.1 - s1.0).norm() + (s2.1 - s2.0).norm()) - r1 - r2
}

impl<'a> MotionValidator<'a> {
    /// A validator of `robot` (its capsules and `self_pairs`) in `world`.
    pub fn new(robot: &'a Robot, world: &'a World, options: ValidatorOptions) -> Self {
        let n = robot.dof();
        let mut reach = Vec::with_capacity(robot.capsules.len() * n);
        for c in &robot.capsules {
            for j in 0..n {
                reach.push(reach_bound(
                    robot, c.frame, &c.a_frame, &c.b_frame, c.radius, j,
                ));
            }
        }
        let pair_joints = robot
            .self_pairs
            .iter()
            .map(|&(i, j)| {
                let (fi, fj) = (robot.capsules[i].frame, robot.capsules[j].frame);
                if fi <= fj {
                    (fi, fj, j)
                } else {
                    (fj, fi, i)
                }
            })
            .collect::<Vec<_>>();
        Self {
            robot,
            world,
            options,
            cancel: None,
            reach,
            m: MotionTerms::new(robot.capsules.len(), pair_joints.len(), n),
            parked: Vec::new(),
            twists_w: vec![(Vec3::zeros(), Vec3::zeros()); n + 1],
            pair_local: vec![0.0; pair_joints.len()],
            pair_joints,
            local: vec![0.0; robot.capsules.len()],
            candidates: Vec::new(),
            boxes: world.obstacles().iter().map(BoxFrame::of).collect(),
            obstacle_spheres: world.obstacles().iter().map(bounding_sphere).collect(),
            self_pairs: robot.self_pairs.clone(),
            radii: robot.capsules.iter().map(|c| c.radius).collect(),
            poses_w: vec![Pose::identity(); n + 1],
            segments_w: vec![(Vec3::zeros(), Vec3::zeros()); robot.capsules.len()],
            centers_w: vec![Vec3::zeros(); robot.capsules.len()],
            local_ready: vec![false; robot.capsules.len()],
            pair_local_ready: vec![false; robot.self_pairs.len()],
            sphere_radius: robot
                .capsules
                .iter()
                .map(|c| 0.5 * (c.b_frame - c.a_frame).norm() + c.radius)
                .collect(),
            q: vec![0.0; n],
            revolute: robot
                .joints
                .iter()
                .map(|j| j.kind == JointKind::Revolute)
                .collect(),
            evaluations: 0,
            exact: SolidDistances::for_model(robot, world, options.collision_model),
        }
    }

    /// This validator, refusing every motion once `cancel` is set (a
    /// request that timed out or whose client left): the planner's loops
    /// end soon after, and [`crate::plan::solve_with`] reports it.
    pub fn with_cancel(mut self, cancel: Option<&'a std::sync::atomic::AtomicBool>) -> Self {
        self.cancel = cancel;
        self
    }

    /// The cancel flag given to [`Self::with_cancel`].
    pub fn cancel_flag(&self) -> Option<&'a std::sync::atomic::AtomicBool> {
        self.cancel
    }

    /// Whether the cancel flag is set.
    #[inline]
    pub fn cancelled(&self) -> bool {
        self.cancel
            .is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed))
    }

    /// The robot.
    pub fn robot(&self) -> &Robot {
        self.robot
    }

    /// The options.
    pub fn options(&self) -> &ValidatorOptions {
        &self.options
    }

    /// r_cj [m/rad, or m/m for a prismatic joint]: the bound on capsule c's
    /// distance from joint j's axis (module docs).
    pub fn reach(&self, capsule: usize, joint: usize) -> f64 {
        self.reach[capsule * self.robot.dof() + joint]
    }

    /// sum_j r_cj |dq_j| [m]: no point of capsule c moves farther along the
    /// joint-space segment q -> q + dq.
    pub fn displacement_bound(&self, capsule: usize, dq: &[f64]) -> f64 {
        let n = self.robot.dof();
        let r = &self.reach[capsule * n..(capsule + 1) * n];
        r.iter().zip(dq).map(|(r, d)| r * d.abs()).sum()
    }

    /// Bound [m] on the motion of self pair k's later capsule relative to
    /// the earlier one's frame along q -> q + dq (module docs).
    pub fn self_pair_bound(&self, k: usize, dq: &[f64]) -> f64 {
        let n = self.robot.dof();
        let (lo, hi, c) = self.pair_joints[k];
        (lo..hi).map(|j| self.reach[c * n + j] * dq[j].abs()).sum()
    }

    /// The local bounds [m] (module docs) of every capsule and every self
    /// pair for the motion q -> q + t dq, t in [0, 1]: min(t B, A t + C t^2 / 2,
    /// A' t + C' t^2 / 2) with A and A' taken at q. Capsules first, then
    /// self pairs.
    pub fn local_displacement_bounds(&mut self, q: &[f64], dq: &[f64], t: f64) -> Vec<f64> {
        let q1: Vec<f64> = q.iter().zip(dq).map(|(a, d)| a + d).collect();
        self.set_motion(q, &q1);
        self.update(q);
        self.set_local();
        let n_caps = self.m.bound.len();
        (0..n_caps + self.m.pair_bound.len())
            .map(|k| self.reach_over(k, t))
            .collect()
    }

    /// Clearance evaluations made so far (each one: forward kinematics and
    /// the exact pair distances not pruned).
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    fn update(&mut self, q: &[f64]) {
        self.robot.forward_kinematics_into(q, &mut self.poses_w);
        if let Some(e) = &mut self.exact {
            e.next_state();
        }
        for ((seg, center), cap) in self
            .segments_w
            .iter_mut()
            .zip(self.centers_w.iter_mut())
            .zip(&self.robot.capsules)
        {
            let pose = &self.poses_w[cap.frame];
            seg.0 = pose.rotation * cap.a_frame + pose.translation.vector;
            seg.1 = pose.rotation * cap.b_frame + pose.translation.vector;
            *center = (seg.0 + seg.1) * 0.5;
        }
    }

    /// Smallest clearance [m] at q over the link-obstacle and checked
    /// link-link pairs (+inf without any pair), as the validator certifies
    /// with: on the links' solids where the robot has them (their distance
    /// less its error bound; 0 where they touch), else the capsules' exact
    /// signed distance.
    pub fn clearance(&mut self, q: &[f64]) -> f64 {
        self.update(q);
        self.evaluations += 1;
        // Every pair's capsule lower bound first, then the pairs in its
        // order, each evaluated (and refined on the solids) until the next
        // bound is no lower than the smallest clearance found.
        let mut order: Vec<(f64, usize)> = Vec::new();
        let n_obs = self.world.len();
        for c in 0..self.segments_w.len() {
            let (a, b) = &self.segments_w[c];
            for o in 0..n_obs {
                let lb = self.world.lower_bound(a, b, self.radii[c], ObstacleId(o));
                order.push((lb, c * n_obs + o));
            }
        }
        let offset = self.segments_w.len() * n_obs;
        for (k, &(i, j)) in self.self_pairs.iter().enumerate() {
            let (si, sj) = (&self.segments_w[i], &self.segments_w[j]);
            let lb = lower_bound_capsules(si, self.radii[i], sj, self.radii[j]);
            order.push((lb, offset + k));
        }
        order.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut best = f64::INFINITY;
        for (lb, index) in order {
            if lb >= best {
                break;
            }
            let d = if index < offset {
                let (c, o) = (index / n_obs, index % n_obs);
                let (a, b) = self.segments_w[c];
                let d = self
                    .world
                    .proximity(&a, &b, self.radii[c], ObstacleId(o))
                    .distance;
                self.refined_obstacle(c, o, d, f64::INFINITY)
            } else {
                let k = index - offset;
                let d = self.capsule_pair_distance(k);
                self.refined_pair(k, d, f64::INFINITY)
            };
            best = best.min(d);
        }
        best
    }

    /// Capsule c's clearance `d` [m] from obstacle o (exact above the
    /// floor) refined on the link's solids when it is below
    /// `floor + refine` and the robot has solids: the larger lower bound.
    #[inline]
    fn refined_obstacle(&mut self, c: usize, o: usize, d: f64, refine: f64) -> f64 {
        let floor = self.options.clearance_m;
        let Some(e) = &mut self.exact else {
            return d;
        };
        if d >= floor + refine {
            return d;
        }
        let link = e.link_of_capsule(c);
        let s = e.obstacle_lower(self.robot, self.world, &self.poses_w, link, o);
        if d > floor {
            d.max(s)
        } else {
            s
        }
    }

    /// Self pair k's capsule clearance `d` [m] refined on the two links'
    /// solids, as [`Self::refined_obstacle`].
    #[inline]
    fn refined_pair(&mut self, k: usize, d: f64, refine: f64) -> f64 {
        let floor = self.options.clearance_m;
        let Some(e) = &mut self.exact else {
            return d;
        };
        if d >= floor + refine {
            return d;
        }
        let (i, j) = self.self_pairs[k];
        let (la, lb) = (e.link_of_capsule(i), e.link_of_capsule(j));
        let s = e.pair_lower(self.robot, &self.poses_w, la, lb);
        if d > floor {
            d.max(s)
        } else {
            s
        }
    }

    /// True when q is within the joint limits and its clearance exceeds the
    /// floor.
    pub fn is_state_valid(&mut self, q: &[f64]) -> bool {
        self.robot.within_limits(q) && self.clearance(q) > self.options.clearance_m
    }

    /// Set B_c for the motion with per-joint displacement `dq_abs`.
    fn set_motion(&mut self, q0: &[f64], q1: &[f64]) {
        if q0 == q1 {
            // No motion: every bound is zero.
            let m = &mut self.m;
            for v in [&mut m.dq, &mut m.dq_abs, &mut m.bound] {
                v.fill(0.0);
            }
            m.pair_bound.fill(0.0);
        } else {
            self.set_bounds(q0, q1);
        }
        // The curvatures are computed on first use (most capsules and
        // pairs of a motion are never near anything).
        self.m.motion_ready.fill(false);
        self.m.pair_motion_ready.fill(false);
        self.m.last_limiting = usize::MAX;
        self.m.memo_capsules.fill(NO_MEMO);
    }

    /// The joint displacements and the global bounds B of the motion
    /// q0 -> q1 (module docs).
    fn set_bounds(&mut self, q0: &[f64], q1: &[f64]) {
        let n = self.robot.dof();
        for j in 0..n {
            self.m.dq[j] = q1[j] - q0[j];
            self.m.dq_abs[j] = (q1[j] - q0[j]).abs();
        }
        let dq = &self.m.dq_abs;
        for (c, bound) in self.m.bound.iter_mut().enumerate() {
            let r = &self.reach[c * n..(c + 1) * n];
            let mut sum = 0.0;
            for j in 0..n {
                sum += r[j] * dq[j];
            }
            *bound = sum;
        }
        // A self pair's distance only changes with the joints between its
        // frames: in the earlier frame, the earlier capsule is still and the
        // later one moves by at most sum_{lo <= j < hi} r_cj |dq_j|.
        for (pb, &(lo, hi, c)) in self.m.pair_bound.iter_mut().zip(&self.pair_joints) {
            let r = &self.reach[c * n..(c + 1) * n];
            let mut sum = 0.0;
            for j in lo..hi {
                sum += r[j] * dq[j];
            }
            *pb = sum;
        }
    }

    /// G_cj and C of capsule c for the current motion, unless already
    /// computed: G_cj = sum_{i > j} r_ci |dq_i| (suffix sums) and C over
    /// joints 0..f of the capsule's frame f (module docs).
    fn capsule_motion(&mut self, c: usize) {
        if self.m.motion_ready[c] {
            return;
        }
        let n = self.robot.dof();
        let r = &self.reach[c * n..(c + 1) * n];
        let growth = &mut self.m.growth[c * n..(c + 1) * n];
        let mut suffix = 0.0;
        for j in (0..n).rev() {
            growth[j] = suffix;
            suffix += r[j] * self.m.dq_abs[j];
        }
        let f = self.robot.capsules[c].frame.min(n);
        self.m.curvature[c] = self.curvature_over(c, 0, f);
        self.m.motion_ready[c] = true;
    }

    /// C of self pair k for the current motion (joints lo..hi between its
    /// frames), unless already computed.
    fn pair_motion(&mut self, k: usize) {
        if self.m.pair_motion_ready[k] {
            return;
        }
        let n = self.robot.dof();
        let (lo, hi, c) = self.pair_joints[k];
        self.capsule_motion(c);
        self.m.pair_curvature[k] = self.curvature_over(c, lo, hi.min(n));
        self.m.pair_motion_ready[k] = true;
    }

    /// C of the local bound (module docs) of capsule c moved by joints
    /// lo..hi relative to frame lo: sum over those joints j of |dq_j| times
    /// 2 W_j r_cj + sum_{j <= i < hi} r_ci |dq_i| (revolute j) or W_j
    /// (prismatic j), W_j = sum_{lo <= i < j} |dq_i| over revolute i.
    fn curvature_over(&self, c: usize, lo: usize, hi: usize) -> f64 {
        let n = self.robot.dof();
        let r = &self.reach[c * n..(c + 1) * n];
        let growth = &self.m.growth[c * n..(c + 1) * n];
        let mut w = 0.0;
        let mut sum = 0.0;
        for j in lo..hi {
            let dq = self.m.dq_abs[j];
            if self.revolute[j] {
                sum += dq * (2.0 * w * r[j] + growth[j] + r[j] * dq);
                w += dq;
            } else {
                sum += dq * w;
            }
        }
        sum
    }

    /// A of the local bound at the state of the last `update`: rho_cj from
    /// the world axes of the joints (module docs), per capsule and per self
    /// pair.
    fn set_local(&mut self) {
        self.set_twists();
        for c in 0..self.local.len() {
            self.capsule_local(c);
        }
        for k in 0..self.pair_local.len() {
            self.pair_local_of(k);
        }
    }

    /// Each frame's twist at the state of the last `update`; the local
    /// bounds of that state are then computed on first use
    /// ([`Self::capsule_local`], [`Self::pair_local_of`]), so a capsule far
    /// from everything costs none.
    fn set_twists(&mut self) {
        let (mut omega, mut v) = (Vec3::zeros(), Vec3::zeros());
        for (j, joint) in self.robot.joints.iter().enumerate() {
            let pose = &self.poses_w[j + 1];
            let (o, axis) = (
                pose.translation.vector,
                pose.rotation * joint.axis.into_inner(),
            );
            // Joint j adds dq_j axis x (p - o) (revolute) or dq_j axis
            // (prismatic) to the velocity of the points of frames > j.
            let d = self.m.dq[j];
            if self.revolute[j] {
                omega += axis * d;
                v += o.cross(&axis) * d;
            } else {
                v += axis * d;
            }
            self.twists_w[j + 1] = (omega, v);
        }
        self.local_ready.fill(false);
        self.pair_local_ready.fill(false);
    }

    /// A of capsule c at the state of the last [`Self::set_twists`]
    /// (module docs), and its C for the motion, unless already computed.
    fn capsule_local(&mut self, c: usize) {
        if self.local_ready[c] {
            return;
        }
        self.capsule_motion(c);
        let n = self.robot.dof();
        let cap = &self.robot.capsules[c];
        let (a, b) = &self.segments_w[c];
        let (omega, v) = &self.twists_w[cap.frame.min(n)];
        self.local[c] = twist_speed(omega, v, a, b, cap.radius);
        self.local_ready[c] = true;
    }

    /// A of self pair k at the state of the last [`Self::set_twists`]: the
    /// later capsule's speed under its twist relative to the earlier
    /// frame; and its C for the motion, unless already computed.
    fn pair_local_of(&mut self, k: usize) {
        if self.pair_local_ready[k] {
            return;
        }
        let n = self.robot.dof();
        let (lo, hi, c) = self.pair_joints[k];
        self.pair_motion(k);
        let (w_hi, v_hi) = self.twists_w[hi.min(n)];
        let (w_lo, v_lo) = self.twists_w[lo.min(n)];
        let (a, b) = &self.segments_w[c];
        self.pair_local[k] = twist_speed(&(w_hi - w_lo), &(v_hi - v_lo), a, b, self.radii[c]);
        self.pair_local_ready[k] = true;
    }

    /// Covering radius [s units] of candidate pair `index` (obstacle pairs
    /// first, `c * n_obs + o`, then self pairs) with margin `m` [m].
    #[inline]
    fn pair_cover(&self, index: usize, m: f64) -> f64 {
        let n_obs = self.world.len();
        let offset = self.segments_w.len() * n_obs;
        if index < offset {
            let c = index / n_obs;
            cover_radius(m, self.m.bound[c], self.local[c], self.m.curvature[c])
        } else {
            let k = index - offset;
            cover_radius(
                m,
                self.m.pair_bound[k],
                self.pair_local[k],
                self.m.pair_curvature[k],
            )
        }
    }

    /// Exact clearance [m] of pair `index` (obstacle pairs first,
    /// `c * n_obs + o`, then self pairs) at the state of the last `update`
    /// where it is above the floor (at or below it: some value at or below
    /// the floor, [`World::distance_above`]), with its local bound made
    /// ready for [`Self::pair_cover`].
    fn exact_pair(&mut self, index: usize) -> f64 {
        let n_obs = self.world.len();
        let offset = self.segments_w.len() * n_obs;
        if index < offset {
            let (c, o) = (index / n_obs, index % n_obs);
            self.capsule_local(c);
            self.obstacle_distance(c, o)
        } else {
            self.pair_local_of(index - offset);
            self.self_pair_distance(index - offset)
        }
    }

    /// Clearance [m] of capsule c from obstacle o at the state of the last
    /// `update`: exact above the floor, some value at or below it elsewhere
    /// ([`World::distance_above`]).
    fn obstacle_distance(&mut self, c: usize, o: usize) -> f64 {
        let (a, b) = &self.segments_w[c];
        let floor = self.options.clearance_m;
        let d = self
            .world
            .distance_above(a, b, self.radii[c], ObstacleId(o), floor);
        self.refined_obstacle(c, o, d, REFINE_BELOW_M)
    }

    /// Clearance [m] of self pair k at the state of the last `update`: the
    /// capsules' exact distance, refined on the solids as
    /// [`Self::obstacle_distance`].
    fn self_pair_distance(&mut self, k: usize) -> f64 {
        let d = self.capsule_pair_distance(k);
        self.refined_pair(k, d, REFINE_BELOW_M)
    }

    /// Exact clearance [m] of self pair k's capsules at the state of the
    /// last `update`.
    fn capsule_pair_distance(&self, k: usize) -> f64 {
        let (i, j) = self.self_pairs[k];
        let (si, sj) = (&self.segments_w[i], &self.segments_w[j]);
        // proximity_capsule_capsule's distance, without its witnesses and
        // normal.
        let (_, _, ci, cj) = closest_points_segment_segment(&si.0, &si.1, &sj.0, &sj.1);
        (ci - cj).norm() - self.radii[i] - self.radii[j]
    }

    /// Exact clearance [m] of candidate pair `index` (as
    /// [`Self::exact_pair`]), or None when its finer lower bound already
    /// gives a covering radius of at least `h`.
    fn pair_distance(&mut self, index: usize, h: f64) -> Option<f64> {
        let n_obs = self.world.len();
        let offset = self.segments_w.len() * n_obs;
        if index < offset {
            let (c, o) = (index / n_obs, index % n_obs);
            let (a, b) = &self.segments_w[c];
            let lb = self.world.lower_bound(a, b, self.radii[c], ObstacleId(o));
            if self.pair_cover(index, lb - self.options.clearance_m) >= h {
                return None;
            }
            Some(self.obstacle_distance(c, o))
        } else {
            Some(self.self_pair_distance(index - offset))
        }
    }

    /// How far above the floor [m] a capsule clearance is refined on the
    /// solids (0 without solids).
    #[inline]
    fn refine_gap(&self) -> f64 {
        if self.exact.is_some() {
            REFINE_BELOW_M
        } else {
            0.0
        }
    }

    /// The displacement bound [m] of capsule-or-self-pair `k` (capsules
    /// first) over t [s units]: min(B t, A t + C t^2 / 2).
    #[inline]
    fn reach_over(&self, k: usize, t: f64) -> f64 {
        let n_caps = self.segments_w.len();
        if k < n_caps {
            displacement_over(t, self.m.bound[k], self.local[k], self.m.curvature[k])
        } else {
            let p = k - n_caps;
            displacement_over(
                t,
                self.m.pair_bound[p],
                self.pair_local[p],
                self.m.pair_curvature[p],
            )
        }
    }

    /// Covering radius h in s units at the configuration `q` = q(s) of the
    /// current motion: every pair stays above the floor on [s - h, s + h];
    /// capped at `cap`. The pair that limited the previous state is
    /// evaluated first (exactly), and its radius becomes the cap of the
    /// rest: a pair can only bring h lower when a lower bound of its
    /// clearance lies within the displacement bound over that cap; those
    /// pairs' lower bounds (the bounding spheres', the separating axes for
    /// a box) give lower bounds of their covering radii (keys). Each
    /// capsule's smallest lower bound over the obstacles is carried along
    /// the motion: one that held at s0 less B |s - s0| holds at s (a pair's
    /// clearance changes by at most its bound B per unit s), so a capsule
    /// far from everything costs no new bound for many states. The pair of
    /// smallest key goes next, then every pair whose key is still below
    /// the smallest radius found: its clearance is the lower bound when
    /// that is within [`TIGHT`] of an upper bound, else the exact distance
    /// (after a finer lower bound). None when q is not valid (a pair at or
    /// below the floor).
    fn cover(&mut self, q: &[f64], s: f64, cap: f64) -> Option<f64> {
        self.update(q);
        self.set_twists();
        self.evaluations += 1;
        let floor = self.options.clearance_m;
        let mut candidates = std::mem::take(&mut self.candidates);
        candidates.clear();
        let n_obs = self.world.len();
        let n_caps = self.segments_w.len();
        let mut h = cap;
        let mut limiting = usize::MAX;
        // Warm start: the pair that limited the last state, evaluated
        // exactly before any other (its radius bounds h, so the pairs
        // below are culled against h instead of cap).
        let warm = self.m.last_limiting;
        if warm != usize::MAX {
            let d = self.exact_pair(warm);
            if d <= floor {
                self.candidates = candidates;
                return None;
            }
            let radius = self.pair_cover(warm, d - floor) * COVER_SHRINK;
            if radius < h {
                h = radius;
                limiting = warm;
            }
        }
        let cap = h;
        let mut smallest = (f64::INFINITY, usize::MAX);
        let spheres = std::mem::take(&mut self.obstacle_spheres);
        for c in 0..n_caps {
            // Only pairs closer than floor + reach can limit h below cap.
            // The global bound B cap is at least the local one, so a pair
            // it rules out is ruled out without computing the local bound.
            let b_c = self.m.bound[c];
            let limit_global = floor + b_c * cap;
            if carried(self.m.memo_capsules[c], b_c, s) >= limit_global {
                continue;
            }
            let (a, b) = self.segments_w[c];
            let r = self.radii[c];
            let center = self.centers_w[c];
            let half = self.sphere_radius[c];
            // sphere_lb >= limit_global without the square root where it
            // holds (most pairs): |center - oc| >= limit_global + half + or,
            // squared, with a rounding margin so that no closer pair is
            // skipped; such a pair's clearance is at least limit_global.
            let reach_global = limit_global + half + SQUARED_MARGIN;
            let mut limit = f64::NAN;
            let mut capsule_lb = f64::INFINITY;
            for (o, &(oc, or)) in spheres.iter().enumerate() {
                // The capsule's bounding sphere against the obstacle's,
                // then against the box itself (a wall's sphere is far
                // wider): d2 is the squared distance of the centre from the
                // obstacle's bounding sphere centre (less `or`) or its box.
                let mut d2 = (center - oc).norm_squared();
                let mut reach = reach_global + or;
                if reach > 0.0 && d2 >= reach * reach {
                    capsule_lb = capsule_lb.min(limit_global);
                    continue;
                }
                let mut or = or;
                if let Some(bx) = &self.boxes[o] {
                    (d2, or, reach) = (bx.squared_distance(&center), 0.0, reach_global);
                    if reach > 0.0 && d2 >= reach * reach {
                        capsule_lb = capsule_lb.min(limit_global);
                        continue;
                    }
                }
                if limit.is_nan() {
                    // A capsule that does not move needs no local bound
                    // (its pairs' radii are infinite above the floor).
                    limit = if b_c > 0.0 {
                        self.capsule_local(c);
                        floor + self.reach_over(c, cap)
                    } else {
                        floor
                    };
                }
                let sphere_lb = d2.sqrt() - half - or - SQUARED_MARGIN;
                let reach = limit + half + or + SQUARED_MARGIN;
                let (lb, boxed) = if d2 >= reach * reach || sphere_lb >= limit {
                    (sphere_lb, false)
                } else {
                    match &self.boxes[o] {
                        Some(bx) => (sphere_lb.max(bx.gap_segment(&a, &b) - r - SAT_MARGIN), true),
                        None => (sphere_lb, false),
                    }
                };
                capsule_lb = capsule_lb.min(lb);
                if lb >= limit {
                    continue;
                }
                let index = c * n_obs + o;
                let key = self.pair_cover(index, lb - floor);
                candidates.push(Candidate {
                    key,
                    index,
                    lb,
                    boxed,
                });
                if key < smallest.0 {
                    smallest = (key, candidates.len() - 1);
                }
            }
            self.m.memo_capsules[c] = (capsule_lb, s);
        }
        self.obstacle_spheres = spheres;
        let offset = n_caps * n_obs;
        for k in 0..self.self_pairs.len() {
            let limit_global = floor + self.m.pair_bound[k] * cap;
            let (i, j) = self.self_pairs[k];
            // The bounding-sphere bound squared, against the global bound
            // and the model's sphere radii (with a rounding margin): most
            // pairs are ruled out without a square root.
            let d2 = (self.centers_w[i] - self.centers_w[j]).norm_squared();
            let spheres = self.sphere_radius[i] + self.sphere_radius[j];
            let reach = limit_global + spheres + SQUARED_MARGIN;
            if reach > 0.0 && d2 >= reach * reach {
                continue;
            }
            let lb = d2.sqrt() - spheres - SQUARED_MARGIN;
            let limit = if self.m.pair_bound[k] > 0.0 {
                self.pair_local_of(k);
                floor + self.reach_over(n_caps + k, cap)
            } else {
                floor
            };
            if lb >= limit {
                continue;
            }
            let index = offset + k;
            let key = self.pair_cover(index, lb - floor);
            candidates.push(Candidate {
                key,
                index,
                lb,
                boxed: false,
            });
            if key < smallest.0 {
                smallest = (key, candidates.len() - 1);
            }
        }
        let mut valid = true;
        // The smallest key first, then the rest in order: a pair is
        // evaluated only while its key is below the smallest radius found
        // so far (the warm pair is done).
        let first = smallest.1;
        let order = (first != usize::MAX)
            .then_some(first)
            .into_iter()
            .chain((0..candidates.len()).filter(|&i| i != first));
        for i in order {
            let cand = candidates[i];
            if cand.key >= h || cand.index == warm {
                continue;
            }
            let d = if cand.boxed {
                // A box: its separating-axis bound beats the finer one; it
                // is the clearance when within TIGHT of the upper bound.
                let (c, o) = (cand.index / n_obs, cand.index % n_obs);
                let (a, b) = &self.segments_w[c];
                let r = self.radii[c];
                let ub = self.boxes[o]
                    .as_ref()
                    .map_or(f64::INFINITY, |bx| bx.upper_segment(a, b) - r);
                if cand.lb > floor + self.refine_gap() && ub - cand.lb <= TIGHT * (cand.lb - floor)
                {
                    cand.lb
                } else {
                    self.obstacle_distance(c, o)
                }
            } else {
                match self.pair_distance(cand.index, h) {
                    Some(d) => d,
                    None => continue,
                }
            };
            if d <= floor {
                valid = false;
                break;
            }
            let radius = self.pair_cover(cand.index, d - floor) * COVER_SHRINK;
            if radius < h {
                h = radius;
                limiting = cand.index;
            }
        }
        self.m.last_limiting = limiting;
        self.candidates = candidates;
        valid.then_some(h)
    }

    fn lerp(&mut self, q0: &[f64], q1: &[f64], s: f64) {
        for ((q, a), b) in self.q.iter_mut().zip(q0).zip(q1) {
            *q = a + s * (b - a);
        }
        if s == 1.0 {
            self.q.copy_from_slice(q1);
        }
    }

    /// [`Self::cover`] at q(s) of the motion q0 -> q1 (the one set).
    fn cover_at(&mut self, q0: &[f64], q1: &[f64], s: f64, cap: f64) -> Option<f64> {
        self.lerp(q0, q1, s);
        let q = std::mem::take(&mut self.q);
        let cover = self.cover(&q, s, cap);
        self.q = q;
        cover
    }

    /// True when the whole motion q0 -> q1 (straight in joint space) is
    /// certified free ([`Self::check_motions`] of the one motion).
    pub fn check_motion(&mut self, q0: &[f64], q1: &[f64]) -> bool {
        self.check_motions(&[(q0, q1)])
    }

    /// True when every motion (straight in joint space) is certified free:
    /// covering intervals of checked states meet everywhere on each, both
    /// ends included. First the motions are probed at s = 1/2, then at 1/4
    /// and 3/4, ... ([`PROBE_LEVELS`]): a probe ([`Self::refused`]) needs
    /// no covering radius, so a blocked motion is refused at about half the
    /// cost of a covering evaluation. Then each uncovered gap is checked at its
    /// centre (first the whole motion's midpoint), the gaps breadth first
    /// and the motions level by level (all motions' midpoints, then their
    /// gaps' centres, ...): a blocked motion, even the last one of a path,
    /// is refused after a few coarse checks, before the free ones are
    /// covered finely.
    pub fn check_motions(&mut self, motions: &[(&[f64], &[f64])]) -> bool {
        if self.cancelled() {
            return false;
        }
        if motions
            .iter()
            .any(|(a, b)| !(self.robot.within_limits(a) && self.robot.within_limits(b)))
        {
            return false;
        }
        // The probes need no motion terms: a refused motion costs none.
        for level in 0..PROBE_LEVELS {
            let count = 1u32 << level;
            for &(q0, q1) in motions {
                for i in 0..count {
                    let s = f64::from(2 * i + 1) / f64::from(2 * count);
                    if !self.not_refused_at(q0, q1, s) {
                        return false;
                    }
                }
            }
        }
        // Gaps (motion, lo, hi) of s not yet covered (closed: both ends
        // included), breadth first; a gap's children follow the gaps of
        // its level, so each level's gaps of one motion are consecutive.
        let mut queue: std::collections::VecDeque<(usize, f64, f64)> =
            (0..motions.len()).map(|k| (k, 0.0, 1.0)).collect();
        let max_checks = self
            .options
            .max_checks_per_motion
            .saturating_mul(motions.len());
        let mut checks = 0usize;
        let mut current = usize::MAX;
        // Several motions: each one's terms are set once and parked while
        // another is checked (their carried bounds and warm starts too).
        let many = motions.len() > 1;
        if many {
            while self.parked.len() < motions.len() {
                self.parked.push(self.m.clone());
            }
            for (k, (q0, q1)) in motions.iter().enumerate() {
                self.set_motion(q0, q1);
                std::mem::swap(&mut self.m, &mut self.parked[k]);
            }
        }
        while let Some((k, lo, hi)) = queue.pop_front() {
            if hi <= lo {
                continue;
            }
            checks += 1;
            if checks > max_checks || (checks % 64 == 0 && self.cancelled()) {
                return false;
            }
            let (q0, q1) = motions[k];
            self.select_motion(motions, k, &mut current);
            // Capped at the gap's farther end: a longer radius covers
            // nothing more (and s - cap <= lo, cap + s >= hi hold exactly).
            let s = 0.5 * (lo + hi);
            let Some(h) = self.cover_at(q0, q1, s, (s - lo).max(hi - s)) else {
                return false;
            };
            queue.push_back((k, lo, s - h));
            queue.push_back((k, s + h, hi));
        }
        true
    }

    /// Make motion k of [`Self::check_motions`] the current one (`current`
    /// is the one set now, `usize::MAX` for none): with several motions
    /// their terms are swapped in and out of the pool, with one it is set.
    fn select_motion(&mut self, motions: &[(&[f64], &[f64])], k: usize, current: &mut usize) {
        if *current == k {
            return;
        }
        if motions.len() > 1 {
            if *current != usize::MAX {
                std::mem::swap(&mut self.m, &mut self.parked[*current]);
            }
            std::mem::swap(&mut self.m, &mut self.parked[k]);
        } else {
            let (q0, q1) = motions[k];
            self.set_motion(q0, q1);
        }
        *current = k;
    }

    /// False when q is certainly not valid ([`Self::refused`]). A quick
    /// refusal: true proves nothing, [`Self::check_motion`] certifies.
    pub fn probe_state(&mut self, q: &[f64]) -> bool {
        self.robot.within_limits(q) && !self.refused(q)
    }

    /// True when some pair is at or below the floor at q (one evaluation,
    /// no covering radius): only the pairs whose bounding spheres (and,
    /// for a box, separating axes) come within the floor get an exact
    /// distance, and the first one found at or below it ends the search.
    /// No displacement or local bound is needed, so a refusal probe costs
    /// about half a covering evaluation.
    fn refused(&mut self, q: &[f64]) -> bool {
        self.update(q);
        self.evaluations += 1;
        let floor = self.options.clearance_m;
        for c in 0..self.segments_w.len() {
            let (a, b) = self.segments_w[c];
            let (a, b) = (&a, &b);
            let r = self.radii[c];
            let center = self.centers_w[c];
            let center = &center;
            let half = self.sphere_radius[c] + SQUARED_MARGIN;
            for o in 0..self.obstacle_spheres.len() {
                let (oc, or) = self.obstacle_spheres[o];
                // As in cover: the squared sphere test, then the box's.
                let reach = floor + half + or;
                if reach > 0.0 && (center - oc).norm_squared() >= reach * reach {
                    continue;
                }
                let lb = match &self.boxes[o] {
                    Some(bx) => {
                        let reach = floor + half;
                        if reach > 0.0 && bx.squared_distance(center) >= reach * reach {
                            continue;
                        }
                        bx.gap_segment(a, b) - r - SAT_MARGIN
                    }
                    None => self.world.lower_bound(a, b, r, ObstacleId(o)),
                };
                if lb > floor {
                    continue;
                }
                if self.obstacle_distance(c, o) <= floor {
                    return true;
                }
            }
        }
        for k in 0..self.self_pairs.len() {
            let (i, j) = self.self_pairs[k];
            let d2 = (self.centers_w[i] - self.centers_w[j]).norm_squared();
            let reach = floor + self.sphere_radius[i] + self.sphere_radius[j] + SQUARED_MARGIN;
            if reach > 0.0 && d2 >= reach * reach {
                continue;
            }
            if self.self_pair_distance(k) <= floor {
                return true;
            }
        }
        false
    }

    /// False when q(s) of the motion q0 -> q1 is certainly not valid
    /// ([`Self::refused`]).
    fn not_refused_at(&mut self, q0: &[f64], q1: &[f64], s: f64) -> bool {
        self.lerp(q0, q1, s);
        let q = std::mem::take(&mut self.q);
        let refused = self.refused(&q);
        self.q = q;
        !refused
    }

    /// Conservative advancement from q0 towards q1: the largest s in [0, 1]
    /// reached by steps of certified covering radii (each checked state's
    /// interval meets the previous one's), stopping where the
    /// clearance margin above the floor falls below
    /// [`ValidatorOptions::advance_stop_m`]. The motion q0 -> q(s) is
    /// certified free. None when q0 itself is not valid.
    pub fn advance(&mut self, q0: &[f64], q1: &[f64]) -> Option<f64> {
        self.set_motion(q0, q1);
        let stop = self.options.advance_stop_m;
        let total: f64 = self.m.bound.iter().cloned().fold(0.0, f64::max);
        let cover0 = self.cover(q0, 0.0, ADVANCE_FIRST_CAP)?;
        if cover0 >= 1.0 {
            return Some(1.0);
        }
        // The target's own covering interval, when it is valid: the
        // advancement is done once it meets it (a target close to an
        // obstacle is still reached). Evaluated only once the advancement
        // has come halfway (most blocked advancements stop before: a
        // random sample is usually far inside an obstacle).
        let mut end = None;
        let mut s = 0.0;
        let mut h = cover0;
        let mut h_prev = 0.0_f64;
        let mut optimistic = true;
        let mut checks = 1usize;
        loop {
            if end.is_none() && s + h >= TARGET_COVER_FROM {
                checks += 1;
                end = Some(if self.robot.within_limits(q1) {
                    // Capped at 1 - s: a longer radius meets s no better.
                    self.cover(q1, 1.0, 1.0 - s).map_or(1.0, |h| 1.0 - h)
                } else {
                    1.0
                });
            }
            if s + h >= end.unwrap_or(1.0) {
                return Some(1.0);
            }
            // h B_max below the stop distance: the margin is nearly used up.
            if h * total < stop || checks >= self.options.max_checks_per_motion {
                return Some(s);
            }
            // An optimistic step while the radii are not shrinking: to
            // s + h + h, whose own covering interval usually reaches back
            // to s + h (a free stretch in half the steps). When it does not
            // (or that state is not valid), the plain step s + h follows,
            // and the next step is a plain one too.
            if optimistic && h >= h_prev && s + 2.0 * h < 1.0 {
                let next = s + 2.0 * h;
                let cover = self.cover_at(q0, q1, next, (1.0 - next).min(ADVANCE_GROWTH * h));
                checks += 1;
                match cover {
                    Some(c) if next - c <= s + h => {
                        h_prev = h;
                        s = next;
                        h = c;
                        continue;
                    }
                    _ => optimistic = false,
                }
                if checks >= self.options.max_checks_per_motion {
                    return Some(s);
                }
            } else {
                optimistic = true;
            }
            let next = s + h;
            let cover = self.cover_at(q0, q1, next, (1.0 - next).min(ADVANCE_GROWTH * h));
            checks += 1;
            match cover {
                Some(c) => {
                    s = next;
                    h_prev = h;
                    h = c;
                }
                // Unreachable: next was covered by the previous state.
                None => return Some(s),
            }
        }
    }
}

/// A test scene: a 10 x 10 x 80 cm post in front of the Panda, which joint 1
/// swings the arm through (the scenario panda_post_goal's).
#[cfg(test)]
pub(crate) fn post_world() -> World {
    World::new(&[Obstacle {
        name: "post".into(),
        shape: ObstacleShape::Box {
            center: Vec3::new(0.35, 0.0, 0.4),
            half_extents: Vec3::new(0.05, 0.05, 0.4),
            rotation: crate::math::Rot3::identity(),
        },
    }])
    .unwrap()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Lcg;
    use crate::robot::builtin;

    fn random_q(robot: &Robot, rng: &mut Lcg) -> Vec<f64> {
        robot
            .joints
            .iter()
            .map(|j| rng.uniform(j.lower.max(-3.0), j.upper.min(3.0)))
            .collect()
    }

    fn world_points(robot: &Robot, q: &[f64], local: &[(usize, Vec3)]) -> Vec<Vec3> {
        let poses = robot.forward_kinematics(q).unwrap();
        local
            .iter()
            .map(|(f, p)| poses[*f].rotation * p + poses[*f].translation.vector)
            .collect()
    }

    /// Points of capsule c in its frame: along the axis and on the surface.
    fn capsule_points(robot: &Robot, c: usize, rng: &mut Lcg) -> Vec<(usize, Vec3)> {
        let cap = &robot.capsules[c];
        (0..60)
            .map(|k| {
                let t = if k < 2 {
                    k as f64
                } else {
                    rng.uniform(0.0, 1.0)
                };
                let on_axis = cap.a_frame + (cap.b_frame - cap.a_frame) * t;
                let dir = Vec3::new(
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                );
                let off = if dir.norm() > 1e-9 {
                    dir.normalize() * cap.radius
                } else {
                    Vec3::zeros()
                };
                (cap.frame, on_axis + off)
            })
            .collect()
    }

    /// Brute force: over random segments, no sampled point of any capsule
    /// moves farther from its start position (nor travels a longer polyline)
    /// than the bound.
    fn bound_holds(robot: &Robot, seed: u64, segments: usize, max_step: f64) -> f64 {
        let world = World::new(&[]).unwrap();
        let v = MotionValidator::new(robot, &world, ValidatorOptions::default());
        let mut rng = Lcg::new(seed);
        let mut tightest = 0.0_f64;
        for _ in 0..segments {
            let q0 = random_q(robot, &mut rng);
            let q1: Vec<f64> = q0
                .iter()
                .zip(&robot.joints)
                .map(|(q, j)| (q + rng.uniform(-max_step, max_step)).clamp(j.lower, j.upper))
                .collect();
            let dq: Vec<f64> = q1.iter().zip(&q0).map(|(a, b)| a - b).collect();
            for c in 0..robot.capsules.len() {
                let pts = capsule_points(robot, c, &mut rng);
                let bound = v.displacement_bound(c, &dq);
                let start = world_points(robot, &q0, &pts);
                let mut prev = start.clone();
                let mut travelled = vec![0.0; pts.len()];
                let steps = 200;
                for k in 1..=steps {
                    let s = k as f64 / steps as f64;
                    let q: Vec<f64> = q0.iter().zip(&dq).map(|(a, d)| a + s * d).collect();
                    let now = world_points(robot, &q, &pts);
                    for i in 0..pts.len() {
                        travelled[i] += (now[i] - prev[i]).norm();
                        let moved = (now[i] - start[i]).norm();
                        assert!(
                            moved <= bound + 1e-12,
                            "capsule {c} point moved {moved} m > bound {bound} m"
                        );
                    }
                    prev = now;
                }
                let longest = travelled.iter().cloned().fold(0.0, f64::max);
                // Self pairs: the later capsule relative to the earlier's frame.
                for (k, &(i, j)) in robot.self_pairs.iter().enumerate() {
                    if i != c && j != c {
                        continue;
                    }
                    let other = if i == c { j } else { i };
                    let (fc, fo) = (robot.capsules[c].frame, robot.capsules[other].frame);
                    if fc < fo || (fc == fo && c < other) {
                        continue; // c must be the later capsule of the pair
                    }
                    let bound = v.self_pair_bound(k, &dq);
                    let rel = |q: &[f64]| {
                        let poses = robot.forward_kinematics(q).unwrap();
                        let inv = poses[fo].inverse() * poses[fc];
                        pts.iter()
                            .map(move |(_, p)| inv * nalgebra::Point3::from(*p))
                            .collect::<Vec<_>>()
                    };
                    let r0 = rel(&q0);
                    for k in 1..=50 {
                        let s = k as f64 / 50.0;
                        let q: Vec<f64> = q0.iter().zip(&dq).map(|(a, d)| a + s * d).collect();
                        for (p, p0) in rel(&q).iter().zip(&r0) {
                            let moved = (p - p0).norm();
                            assert!(moved <= bound + 1e-12, "self pair {k}: {moved} > {bound}");
                        }
                    }
                }
                assert!(longest <= bound + 1e-12, "travelled {longest} > {bound}");
                if bound > 0.0 {
                    tightest = tightest.max(longest / bound);
                }
            }
        }
        tightest
    }

    #[test]
    fn displacement_bound_holds_against_brute_force_panda_and_xarm7() {
        for name in ["panda", "xarm7"] {
            let robot = builtin(name).unwrap();
            let small = bound_holds(&robot, 7, 40, 0.3);
            let large = bound_holds(&robot, 8, 20, 3.0);
            println!(
                "{name}: largest travelled / bound {small:.2} (steps 0.3 rad), {large:.2} (3 rad)"
            );
            // The bound is not vacuous: some point uses a fair part of it.
            assert!(small > 0.3 && large > 0.3, "{small} {large}");
        }
    }

    /// Brute force for the local bound: along random segments from random
    /// states, no sampled point of any capsule (nor of a self pair's later
    /// capsule in the earlier one's frame) moves farther by s than the local
    /// bound for t = s. Returns the mean of local / global bound at t = 1
    /// and the fraction of the (capsule or pair, s) cases where the local
    /// bound is below the global one (where it is what is tested).
    fn local_bound_holds(robot: &Robot, seed: u64, segments: usize, max_step: f64) -> (f64, f64) {
        let world = World::new(&[]).unwrap();
        let mut v = MotionValidator::new(robot, &world, ValidatorOptions::default());
        let mut rng = Lcg::new(seed);
        let n_caps = robot.capsules.len();
        let (mut ratio_sum, mut ratio_n) = (0.0, 0usize);
        let (mut local_least, mut cases) = (0usize, 0usize);
        for _ in 0..segments {
            let q0 = random_q(robot, &mut rng);
            let dq: Vec<f64> = q0
                .iter()
                .zip(&robot.joints)
                .map(|(q, j)| (q + rng.uniform(-max_step, max_step)).clamp(j.lower, j.upper) - q)
                .collect();
            let pts: Vec<Vec<(usize, Vec3)>> = (0..n_caps)
                .map(|c| capsule_points(robot, c, &mut rng))
                .collect();
            let start: Vec<Vec<Vec3>> = pts.iter().map(|p| world_points(robot, &q0, p)).collect();
            let rel = |q: &[f64], k: usize| {
                let (i, j) = robot.self_pairs[k];
                let (fi, fj) = (robot.capsules[i].frame, robot.capsules[j].frame);
                let (later, fo) = if fi <= fj { (j, fi) } else { (i, fj) };
                let poses = robot.forward_kinematics(q).unwrap();
                let inv = poses[fo].inverse() * poses[robot.capsules[later].frame];
                pts[later]
                    .iter()
                    .map(|(_, p)| inv * nalgebra::Point3::from(*p))
                    .collect::<Vec<_>>()
            };
            let rel0: Vec<_> = (0..robot.self_pairs.len()).map(|k| rel(&q0, k)).collect();
            let at_one = v.local_displacement_bounds(&q0, &dq, 1.0);
            for (c, local) in at_one.iter().take(n_caps).enumerate() {
                let g = v.displacement_bound(c, &dq);
                if g > 0.0 {
                    assert!(*local <= g + 1e-15);
                    ratio_sum += local / g;
                    ratio_n += 1;
                }
            }
            for k in 1..=100 {
                let s = k as f64 / 100.0;
                let bounds = v.local_displacement_bounds(&q0, &dq, s);
                for (c, b) in bounds.iter().enumerate() {
                    let global = if c < n_caps {
                        v.displacement_bound(c, &dq)
                    } else {
                        v.self_pair_bound(c - n_caps, &dq)
                    };
                    cases += 1;
                    local_least += usize::from(*b < s * global);
                }
                let q: Vec<f64> = q0.iter().zip(&dq).map(|(a, d)| a + s * d).collect();
                for c in 0..n_caps {
                    let now = world_points(robot, &q, &pts[c]);
                    for (p, p0) in now.iter().zip(&start[c]) {
                        let moved = (p - p0).norm();
                        assert!(
                            moved <= bounds[c] + 1e-12,
                            "capsule {c} at s = {s}: moved {moved} m > local bound {} m",
                            bounds[c]
                        );
                    }
                }
                for k in 0..robot.self_pairs.len() {
                    for (p, p0) in rel(&q, k).iter().zip(&rel0[k]) {
                        let moved = (p - p0).norm();
                        let b = bounds[n_caps + k];
                        assert!(moved <= b + 1e-12, "self pair {k}: {moved} > {b}");
                    }
                }
            }
        }
        (
            ratio_sum / ratio_n.max(1) as f64,
            local_least as f64 / cases.max(1) as f64,
        )
    }

    #[test]
    fn local_displacement_bound_holds_against_brute_force() {
        for name in ["panda", "xarm7"] {
            let robot = builtin(name).unwrap();
            let (small, least_small) = local_bound_holds(&robot, 21, 30, 0.3);
            let (large, least_large) = local_bound_holds(&robot, 22, 15, 3.0);
            println!(
                "{name}: local / global bound at t = 1: {small:.2} (0.3 rad), {large:.2} (3 rad); \
                 the local bound below the global one in {:.0} % and {:.0} % of the cases",
                100.0 * least_small,
                100.0 * least_large
            );
            // Tighter than the global bound on short motions (so it is
            // tested where it is used).
            assert!(small < 0.9, "{small}");
            assert!(
                least_small > 0.5 && least_large > 0.05,
                "{least_small} {least_large}"
            );
        }
        let robot = Robot::from_urdf(PRISMATIC, "base", "l3").unwrap();
        let (_, least) = local_bound_holds(&robot, 23, 40, 1.0);
        assert!(least > 0.05, "{least}");
    }

    const PRISMATIC: &str = r#"<robot name="slide">
      <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
        <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
      <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/>
        <origin xyz="0.2 0 0" rpy="0 1.5707963 0"/><axis xyz="0 0 1"/><limit lower="-0.2" upper="0.4" velocity="1" effort="1"/></joint>
      <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
        <origin xyz="0 0.1 0.3"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
    </robot>"#;

    #[test]
    fn displacement_bound_holds_with_a_prismatic_joint() {
        let robot = Robot::from_urdf(PRISMATIC, "base", "l3").unwrap();
        assert!(!robot.capsules.is_empty());
        let ratio = bound_holds(&robot, 3, 60, 1.0);
        assert!(ratio > 0.3, "{ratio}");
    }

    fn panda_world() -> World {
        World::new(&[Obstacle {
            name: "wall".into(),
            shape: ObstacleShape::Box {
                center: Vec3::new(0.55, 0.0, 0.4),
                half_extents: Vec3::new(0.05, 0.4, 0.4),
                rotation: crate::math::Rot3::identity(),
            },
        }])
        .unwrap()
    }

    /// A certified motion has positive clearance at every densely sampled
    /// state; a motion through the wall is refused.
    #[test]
    fn certified_motions_are_free_when_sampled_densely() {
        let robot = builtin("panda").unwrap();
        let world = panda_world();
        let mut v = MotionValidator::new(&robot, &world, ValidatorOptions::default());
        let mut rng = Lcg::new(11);
        let (mut accepted, mut refused) = (0, 0);
        for _ in 0..150 {
            let q0 = random_q(&robot, &mut rng);
            let q1 = random_q(&robot, &mut rng);
            if !(v.is_state_valid(&q0) && v.is_state_valid(&q1)) {
                continue;
            }
            let ok = v.check_motion(&q0, &q1);
            let mut min = f64::INFINITY;
            for k in 0..=400 {
                let s = k as f64 / 400.0;
                let q: Vec<f64> = q0.iter().zip(&q1).map(|(a, b)| a + s * (b - a)).collect();
                min = min.min(v.clearance(&q));
            }
            if ok {
                accepted += 1;
                assert!(min > 0.0, "certified motion reaches clearance {min}");
            } else {
                refused += 1;
            }
            // Advancement: the reached prefix is free too.
            let s_end = v.advance(&q0, &q1).unwrap();
            for k in 0..=100 {
                let s = s_end * k as f64 / 100.0;
                let q: Vec<f64> = q0.iter().zip(&q1).map(|(a, b)| a + s * (b - a)).collect();
                assert!(v.clearance(&q) > 0.0);
            }
            if ok {
                assert_eq!(s_end, 1.0);
            }
        }
        println!("accepted {accepted}, refused {refused}");
        assert!(accepted > 5 && refused > 5, "{accepted} {refused}");
    }

    /// Motions certified together, level by level, are certified exactly
    /// when each one is on its own (random two-segment paths around the
    /// test obstacles); a path refused on one segment costs fewer
    /// evaluations together than the segments one after the other, the
    /// free one covered first.
    #[test]
    fn motions_checked_together_agree_with_each_one_alone() {
        let mut rng = Lcg::new(5);
        let robot = builtin("panda").unwrap();
        let paths: Vec<Vec<Vec<f64>>> = (0..300)
            .map(|_| (0..3).map(|_| random_q(&robot, &mut rng)).collect())
            .collect();
        let world = panda_world();
        let mut v = MotionValidator::new(&robot, &world, ValidatorOptions::default());
        let (mut accepted, mut refused, mut together, mut in_turn) = (0, 0, 0, 0);
        let valid: Vec<_> = paths
            .iter()
            .filter(|p| p.iter().all(|q| v.is_state_valid(q)))
            .collect();
        for q in valid {
            let e0 = v.evaluations();
            let both = v.check_motions(&[(&q[0], &q[1]), (&q[1], &q[2])]);
            let e1 = v.evaluations();
            let first = v.check_motion(&q[0], &q[1]);
            let second = v.check_motion(&q[1], &q[2]);
            assert_eq!(both, first && second);
            if both {
                accepted += 1;
            } else {
                refused += 1;
            }
            if first && !second {
                together += e1 - e0;
                let e2 = v.evaluations();
                assert!(v.check_motion(&q[0], &q[1]) && !v.check_motion(&q[1], &q[2]));
                in_turn += v.evaluations() - e2;
            }
        }
        println!("accepted {accepted}, refused {refused}; evaluations {together} together, {in_turn} in turn");
        assert!(accepted > 5 && refused > 5, "{accepted} {refused}");
        assert!(together < in_turn, "{together} {in_turn}");
    }

    /// The lower bounds `cover` carries along a motion hold: after states
    /// visited in random order with random caps, every remembered bound
    /// (each capsule's smallest over the obstacles), carried to any state
    /// of the motion, is at most that capsule's exact clearance there.
    #[test]
    fn carried_lower_bounds_hold_along_the_motion() {
        let robot = builtin("panda").unwrap();
        let world = World::new(&[
            Obstacle {
                name: "wall".into(),
                shape: ObstacleShape::Box {
                    center: Vec3::new(0.55, 0.0, 0.4),
                    half_extents: Vec3::new(0.05, 0.4, 0.4),
                    rotation: crate::math::Rot3::identity(),
                },
            },
            Obstacle {
                name: "ball".into(),
                shape: ObstacleShape::Sphere {
                    center: Vec3::new(-0.3, 0.4, 0.6),
                    radius: 0.15,
                },
            },
        ])
        .unwrap();
        let mut v = MotionValidator::new(&robot, &world, ValidatorOptions::default());
        let mut rng = Lcg::new(5);
        let (n_obs, n_caps) = (world.len(), robot.capsules.len());
        let (mut checked, mut remembered) = (0usize, 0usize);
        for _ in 0..40 {
            let q0 = random_q(&robot, &mut rng);
            let q1: Vec<f64> = q0.iter().map(|q| q + rng.uniform(-0.4, 0.4)).collect();
            v.set_motion(&q0, &q1);
            let at =
                |s: f64| -> Vec<f64> { q0.iter().zip(&q1).map(|(a, b)| a + s * (b - a)).collect() };
            for _ in 0..6 {
                let s = rng.uniform(0.0, 1.0);
                if v.cover(&at(s), s, rng.uniform(0.01, 1.0)).is_none() {
                    break;
                }
                for k in 0..=20 {
                    let s2 = k as f64 / 20.0;
                    v.update(&at(s2));
                    for c in 0..n_caps {
                        let (a, b) = v.segments_w[c];
                        let mut nearest = f64::INFINITY;
                        for o in 0..n_obs {
                            let d = world.proximity(&a, &b, v.radii[c], ObstacleId(o)).distance;
                            nearest = nearest.min(d);
                        }
                        let lb = carried(v.m.memo_capsules[c], v.m.bound[c], s2);
                        assert!(lb <= nearest, "capsule {c} at {s2}: {lb} > {nearest}");
                        remembered += usize::from(lb.is_finite());
                        checked += 1;
                    }
                }
            }
        }
        assert!(remembered > checked / 4, "{remembered} of {checked}");
    }

    /// The probes refuse only what the certification refuses (a probe
    /// finds a pair at or below the floor, so the motion is not free), and
    /// they do refuse some blocked motions and states.
    #[test]
    fn probes_refuse_only_motions_the_certification_refuses() {
        let robot = builtin("panda").unwrap();
        let world = panda_world();
        let mut v = MotionValidator::new(&robot, &world, ValidatorOptions::default());
        let mut rng = Lcg::new(5);
        let (mut motions_refused, mut states_refused) = (0, 0);
        for _ in 0..200 {
            let q0 = random_q(&robot, &mut rng);
            let q1 = random_q(&robot, &mut rng);
            if !v.probe_state(&q0) {
                states_refused += 1;
                assert!(
                    v.clearance(&q0) <= 0.0,
                    "a free state probed as in collision"
                );
                continue;
            }
            if !v.is_state_valid(&q0) || !v.is_state_valid(&q1) {
                continue;
            }
            if !v.not_refused_at(&q0, &q1, 0.5) {
                motions_refused += 1;
                assert!(!v.check_motion(&q0, &q1), "a certified motion was refused");
                let mid: Vec<f64> = q0.iter().zip(&q1).map(|(a, b)| 0.5 * (a + b)).collect();
                assert!(v.clearance(&mid) <= 0.0);
            }
        }
        println!("states refused {states_refused}, motions refused {motions_refused}");
        assert!(states_refused > 5 && motions_refused > 5);
    }

    /// A refusal probe refuses exactly the states whose exact clearance is
    /// at or below the floor: against a rotated box, a sphere and a
    /// cylinder (the non-box lower bound) and the self pairs, at floors 0
    /// and 5 mm.
    #[test]
    fn refusal_probes_agree_with_the_exact_clearance() {
        let robot = builtin("panda").unwrap();
        let world = World::new(&[
            Obstacle {
                name: "wall".into(),
                shape: ObstacleShape::Box {
                    center: Vec3::new(0.5, 0.1, 0.4),
                    half_extents: Vec3::new(0.05, 0.3, 0.4),
                    rotation: crate::math::Rot3::from_euler_angles(0.2, 0.0, 0.5),
                },
            },
            Obstacle {
                name: "ball".into(),
                shape: ObstacleShape::Sphere {
                    center: Vec3::new(-0.3, 0.4, 0.6),
                    radius: 0.15,
                },
            },
            Obstacle {
                name: "post".into(),
                shape: ObstacleShape::Cylinder {
                    center: Vec3::new(0.0, -0.5, 0.4),
                    axis: Vec3::new(0.2, 0.0, 1.0),
                    radius: 0.08,
                    height: 0.8,
                },
            },
        ])
        .unwrap();
        for floor in [0.0, 0.005] {
            let options = ValidatorOptions {
                clearance_m: floor,
                ..ValidatorOptions::default()
            };
            let mut v = MotionValidator::new(&robot, &world, options);
            let mut rng = Lcg::new(11);
            let (mut refused, mut free) = (0, 0);
            for _ in 0..2000 {
                let q = random_q(&robot, &mut rng);
                let d = v.clearance(&q);
                assert_eq!(
                    v.refused(&q),
                    d <= floor,
                    "clearance {d} m, floor {floor} m"
                );
                if d <= floor {
                    refused += 1;
                } else {
                    free += 1;
                }
            }
            assert!(
                refused > 200 && free > 200,
                "{refused} refused, {free} free"
            );
        }
    }

    #[test]
    fn a_motion_through_an_obstacle_is_refused() {
        let robot = builtin("panda").unwrap();
        let world = post_world();
        let mut v = MotionValidator::new(&robot, &world, ValidatorOptions::default());
        // Joint 1 swings the arm through the post in front of it.
        let mut q0 = robot.named_state("ready").unwrap().to_vec();
        q0[0] = -2.0;
        let mut q1 = q0.clone();
        q1[0] = 2.0;
        let (c0, c1) = (v.clearance(&q0), v.clearance(&q1));
        assert!(
            v.is_state_valid(&q0) && v.is_state_valid(&q1),
            "clearances {c0} {c1}"
        );
        assert!(!v.check_motion(&q0, &q1));
        let s = v.advance(&q0, &q1).unwrap();
        assert!(s > 0.0 && s < 0.5, "{s}");
    }
}
