//! The control laws, one step at a time.
//!
//! - `nullspace_gradient` (the study's; Liegeois 1977 gradient projection,
//!   Siciliano & Slotine 1991 priorities):
//!   q_dot = J+ (p_d_dot + K e) + (I - J+ J) k0 grad V(q), V = min_i d_i,
//!   grad V = J_p(q, link, witness)^T n.
//! - `nullspace_smooth`: the same with the soft-min
//!   V_s = -1/beta ln sum_i exp(-beta d_i), whose gradient
//!   sum_i w_i grad d_i (w = softmax(-beta d)) is continuous when the
//!   closest pair changes. Its null-space term is integrated implicitly
//!   (backward Euler, weights at the distances predicted for the end of the
//!   step; see [`super::implicit`]), which stays stable at a sharp beta, so
//!   the arm can sit on a tie without chattering (with `gradient = numeric`
//!   the pairs' gradients come from central differences). With
//!   `smooth_step = explicit` the step is the explicit k0 N grad V_s.
//! - `qp`: min |J q_dot - (p_d_dot + K e)|^2 + w |q_dot - q_dot_ref|^2, with
//!   q_dot_ref the `nullspace_smooth` velocity (so without active
//!   constraints the QP returns exactly the smooth law: it tracks as well),
//!   subject to velocity dampers
//!   n^T (J_p q_dot - v_obstacle) >= -xi (d - d_s) / (d_i - d_s) for every
//!   pair closer than d_i (Faverjon & Tournassoud 1987; Kanehiro et al.
//!   2008), joint position limits as velocity bounds k_lim (q_max - q) and
//!   joint velocity limits.
//!
//! J+ = J^T (J J^T + lambda^2 I)^-1 with lambda^2 = damping^2, raised near
//! singularities: + lambda_max^2 (1 - (w / w0)^2) when the manipulability
//! w = sqrt(det J J^T) < w0 (Nakamura & Hanafusa 1986).

use serde::{Deserialize, Serialize};

use super::implicit::ImplicitStep;
use super::qp::{DenseQp, QpStatus};
use crate::geometry::query::{closest_self_pair, self_pair, self_pairs_below};
use crate::geometry::{ClosestPair, Counterpart, ObstacleId, Pair, ProximityCache, World};
use crate::math::{Jac3, Mat3, Pose, Vec3, VecN};
use crate::robot::Robot;
use crate::trajectory::DesiredState;

/// Which control law drives the redundancy.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum ControlMode {
    /// The study's law: gradient of the minimum clearance in the null space.
    #[default]
    NullspaceGradient,
    /// Soft-min of all pair clearances: continuous null-space velocity.
    NullspaceSmooth,
    /// One QP per step with velocity dampers and joint limits as constraints.
    Qp,
}

impl ControlMode {
    /// Every mode, for comparisons.
    pub const ALL: [ControlMode; 3] = [
        ControlMode::NullspaceGradient,
        ControlMode::NullspaceSmooth,
        ControlMode::Qp,
    ];

    /// The spec name (`nullspace_gradient`, ...).
    pub fn name(&self) -> &'static str {
        match self {
            ControlMode::NullspaceGradient => "nullspace_gradient",
            ControlMode::NullspaceSmooth => "nullspace_smooth",
            ControlMode::Qp => "qp",
        }
    }
}

/// How `nullspace_smooth` (and the reference velocity of `qp`) integrates
/// its null-space term.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SmoothStep {
    /// Backward Euler: weights at the distances predicted for the end of
    /// the step; stable at any sharpness (see [`super::implicit`]).
    #[default]
    Implicit,
    /// Forward Euler, u = k0 N grad V_s(q): chatters at ties once
    /// beta k0 dt |a_1 - a_2|^2 / 4 > 2 (about beta > 1e5 1/m on the study).
    Explicit,
}

/// How grad V is computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum GradientMode {
    /// n^T J_p at the witness point(s).
    #[default]
    Analytic,
    /// Central differences of the mode's criterion V(q).
    Numeric,
}

/// Controller parameters (validated by the task spec).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlOptions {
    /// Control step [s].
    pub dt: f64,
    /// Task gain K per axis [1/s].
    pub k: Vec3,
    /// Null-space gain k0, scaling grad V [m/rad] into q_dot [rad/s].
    pub k0: f64,
    /// Damping lambda [m] of the pseudo-inverse (0 = exact J+).
    pub damping: f64,
    /// Manipulability w0 [m^3] below which damping rises (0 = off).
    pub singularity_threshold: f64,
    /// Extra damping lambda_max [m] reached at w = 0.
    pub max_damping: f64,
    /// Law.
    pub mode: ControlMode,
    /// Gradient computation.
    pub gradient: GradientMode,
    /// Step of the numeric gradient [rad].
    pub numeric_step: f64,
    /// Soft-min sharpness beta [1/m] (`nullspace_smooth`, `qp`): pairs
    /// farther than a few 1/beta from the closest one carry no weight.
    pub smooth_sharpness: f64,
    /// Integration of the smooth null-space term (`nullspace_smooth`, `qp`).
    pub smooth_step: SmoothStep,
    /// Influence distance d_i [m]: pairs closer get a damper row (`qp`).
    pub influence_distance: f64,
    /// Safety margin d_s [m] that the dampers keep (`qp`).
    pub safety_margin: f64,
    /// Damper gain xi [m/s] (`qp`).
    pub damper_gain: f64,
    /// Gain [1/s] of the joint-limit velocity bounds k_lim (q_max - q) (`qp`).
    pub joint_limit_gain: f64,
    /// Weight w of |q_dot - q_dot_ref|^2 (the null-space objective and the
    /// regularisation) against the task term in the QP (`qp`).
    pub qp_null_weight: f64,
}

impl Default for ControlOptions {
    fn default() -> Self {
        Self {
            dt: 1e-3,
            k: Vec3::repeat(0.1),
            k0: 1.0,
            damping: 0.0,
            singularity_threshold: 1e-4,
            max_damping: 0.05,
            mode: ControlMode::NullspaceGradient,
            gradient: GradientMode::Analytic,
            numeric_step: 1e-6,
            smooth_sharpness: 1.0e6,
            smooth_step: SmoothStep::Implicit,
            influence_distance: 0.1,
            safety_margin: 0.02,
            damper_gain: 0.05,
            joint_limit_gain: 5.0,
            qp_null_weight: 1e-3,
        }
    }
}

/// Bound [m/s] on how fast a link point and an obstacle approach each other,
/// for the candidate pairs of the smooth criterion: the xArm 7's tool speed
/// limit is 1 m/s, and an obstacle moving at up to 1 m/s. A faster pair is
/// only noticed one step later.
pub(crate) const PAIR_SPEED_BOUND: f64 = 2.0;

/// Distance [m] below which pairs take part in the soft-min around the
/// closest distance `d_min`: pairs beyond 20 / beta weigh < 2e-9, plus the
/// candidate `band`.
fn soft_min_reach(d_min: f64, beta: f64, band: f64) -> f64 {
    d_min + 20.0 / beta + band
}

/// Errors of a control step.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum ControllerError {
    /// J J^T + lambda^2 I could not be inverted.
    #[error("the Jacobian is singular (J J^T not invertible); set control.damping > 0")]
    Singular,
}

/// Scratch for evaluating the clearance V(q): frames and link segments.
#[derive(Clone, Debug)]
pub struct ClearanceEval {
    /// World poses of frames 0..=n after the last update.
    pub poses_w: Vec<Pose>,
    /// World endpoints of each link capsule's axis after the last update [m].
    pub segments_w: Vec<(Vec3, Vec3)>,
    /// Capsule radii [m].
    pub radii: Vec<f64>,
    /// Self-collision pairs (capsule indices) that enter V.
    pub self_pairs: Vec<(usize, usize)>,
    /// Scratch for the world's pairs.
    world_pairs: Vec<ClosestPair>,
}

impl ClearanceEval {
    /// Scratch sized for `robot`.
    pub fn new(robot: &Robot) -> Self {
        Self {
            poses_w: vec![Pose::identity(); robot.dof() + 1],
            segments_w: vec![(Vec3::zeros(), Vec3::zeros()); robot.capsules.len()],
            radii: robot.capsules.iter().map(|c| c.radius).collect(),
            self_pairs: robot.self_pairs.clone(),
            world_pairs: Vec::with_capacity(64),
        }
    }

    /// Forward kinematics and capsule segments at `q` [rad].
    pub fn update(&mut self, robot: &Robot, q: &[f64]) {
        robot.forward_kinematics_into(q, &mut self.poses_w);
        for (seg, cap) in self.segments_w.iter_mut().zip(&robot.capsules) {
            let pose = &self.poses_w[cap.frame];
            seg.0 = pose.rotation * cap.a_frame + pose.translation.vector;
            seg.1 = pose.rotation * cap.b_frame + pose.translation.vector;
        }
    }

    /// The closest pair at the last update: link-obstacle or link-link
    /// (a link-link pair only when strictly closer).
    pub fn closest(&self, world: &World, hint: Option<(usize, ObstacleId)>) -> Option<Pair> {
        let w = world.closest_pair(&self.segments_w, &self.radii, hint);
        self.with_self(w.map(Pair::from))
    }

    /// `best` or the closest self pair, whichever is closer (a self pair
    /// only when strictly closer).
    pub fn with_self(&self, best: Option<Pair>) -> Option<Pair> {
        if self.self_pairs.is_empty() {
            return best;
        }
        let below = best.map_or(f64::INFINITY, |b| b.proximity.distance);
        closest_self_pair(&self.segments_w, &self.radii, &self.self_pairs, below).or(best)
    }

    /// The distance of `pair` recomputed at the last update.
    pub fn pair_distance(&self, world: &World, pair: &Pair) -> f64 {
        let (a, b) = &self.segments_w[pair.capsule];
        let r = self.radii[pair.capsule];
        match pair.other {
            Counterpart::Obstacle(o) => world.proximity(a, b, r, o).distance,
            Counterpart::Link(j) => {
                self_pair(&self.segments_w, &self.radii, pair.capsule, j)
                    .proximity
                    .distance
            }
        }
    }

    /// V(q) [m]: the smallest signed clearance (+inf without obstacles).
    pub fn value(&mut self, robot: &Robot, world: &World, q: &[f64]) -> f64 {
        self.update(robot, q);
        self.closest(world, None)
            .map_or(f64::INFINITY, |c| c.proximity.distance)
    }

    /// Every pair (link-obstacle, then link-link) with distance below
    /// `limit` [m] at the last update (exact; see [`World::pairs_below`]),
    /// written to `out` (cleared first).
    pub fn pairs_below(&mut self, world: &World, limit: f64, out: &mut Vec<Pair>) {
        world.pairs_below(&self.segments_w, &self.radii, limit, &mut self.world_pairs);
        self.with_self_pairs_below(limit, out);
    }

    /// [`ClearanceEval::pairs_below`] through the caller's proximity cache
    /// (see [`World::pairs_below_cached`]).
    pub fn pairs_below_cached(
        &mut self,
        world: &World,
        limit: f64,
        cache: &mut ProximityCache,
        out: &mut Vec<Pair>,
    ) {
        world.pairs_below_cached(
            &self.segments_w,
            &self.radii,
            limit,
            cache,
            &mut self.world_pairs,
        );
        self.with_self_pairs_below(limit, out);
    }

    /// `out` = the link-obstacle pairs just queried, then the self pairs
    /// below `limit`.
    fn with_self_pairs_below(&self, limit: f64, out: &mut Vec<Pair>) {
        out.clear();
        out.extend(self.world_pairs.iter().map(|p| Pair::from(*p)));
        self_pairs_below(&self.segments_w, &self.radii, &self.self_pairs, limit, out);
    }

    /// Soft-min criterion V_s [m] at the last update and the pairs that may
    /// carry weight: those within 20 / beta + `band` [m] of the minimum
    /// (farther ones weigh < 2e-9 and are left out). None without obstacles.
    pub fn soft_min(
        &mut self,
        world: &World,
        beta: f64,
        band: f64,
        pairs: &mut Vec<Pair>,
    ) -> Option<f64> {
        let closest = self.closest(world, None)?;
        let d_min = closest.proximity.distance;
        self.pairs_below(world, soft_min_reach(d_min, beta, band), pairs);
        if pairs.is_empty() {
            pairs.push(closest);
        }
        let sum: f64 = pairs
            .iter()
            .map(|p| (-beta * (p.proximity.distance - d_min)).exp())
            .sum();
        Some(d_min - sum.ln() / beta)
    }

    /// Per capsule, the smallest distance over obstacles and the other
    /// links' capsules (self pairs), and what is on the other side.
    pub fn per_capsule(&self, world: &World) -> Vec<Option<(f64, Counterpart)>> {
        // One pruned (broad-phase) closest-pair query per capsule.
        let mut out: Vec<Option<(f64, Counterpart)>> = (0..self.segments_w.len())
            .map(|c| {
                world
                    .closest_pair(&self.segments_w[c..=c], &self.radii[c..=c], None)
                    .map(|p| (p.proximity.distance, Counterpart::Obstacle(p.obstacle)))
            })
            .collect();
        for &(i, j) in &self.self_pairs {
            let d = self_pair(&self.segments_w, &self.radii, i, j)
                .proximity
                .distance;
            for (c, other) in [(i, j), (j, i)] {
                if out[c].is_none_or(|(best, _)| d < best) {
                    out[c] = Some((d, Counterpart::Link(other)));
                }
            }
        }
        out
    }
}

/// What one control step produced besides q_dot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutput {
    /// End-effector position p(q) [m].
    pub position: Vec3,
    /// Task error e = p_d - p [m].
    pub error: Vec3,
    /// The closest pair (None without obstacles and self pairs).
    pub closest: Option<Pair>,
    /// Manipulability sqrt(det J J^T) [m^3].
    pub manipulability: f64,
    /// Damping lambda used [m].
    pub damping: f64,
    /// QP outcome (`qp` mode): true when the damper rows had to be dropped
    /// because the constraints could not all hold.
    pub qp_relaxed: bool,
}

/// The controller: options plus scratch memory.
#[derive(Clone, Debug)]
pub struct Controller {
    /// Parameters.
    pub options: ControlOptions,
    eval: ClearanceEval,
    probe: ClearanceEval,
    jac_ee: Jac3,
    jac_point: Jac3,
    grad: VecN,
    pair_grad: VecN,
    q_probe: Vec<f64>,
    hint: Option<(usize, ObstacleId)>,
    /// The closest link-obstacle pair of the last `clearance_gradient`.
    world_closest: Option<(usize, ObstacleId)>,
    /// Broad-phase candidates per capsule between steps (large scenes).
    proximity_cache: ProximityCache,
    /// The same for the soft-min's pairs and for the QP's damper pairs.
    soft_min_cache: ProximityCache,
    damper_cache: ProximityCache,
    pairs: Vec<Pair>,
    probe_pairs: Vec<Pair>,
    /// Task part J+ (p_d_dot + K e) of q_dot [rad/s].
    task_velocity: VecN,
    /// The soft-min pairs' gradients, row-major pairs x joints [m/rad].
    pair_grads: Vec<f64>,
    implicit: ImplicitStep,
    qp: DenseQp,
}

impl Controller {
    /// A controller for `robot`.
    pub fn new(robot: &Robot, options: ControlOptions) -> Self {
        let n = robot.dof();
        Self {
            options,
            eval: ClearanceEval::new(robot),
            probe: ClearanceEval::new(robot),
            jac_ee: Jac3::zeros(n),
            jac_point: Jac3::zeros(n),
            grad: VecN::zeros(n),
            pair_grad: VecN::zeros(n),
            q_probe: vec![0.0; n],
            hint: None,
            world_closest: None,
            proximity_cache: ProximityCache::new(),
            soft_min_cache: ProximityCache::new(),
            damper_cache: ProximityCache::new(),
            pairs: Vec::with_capacity(64),
            probe_pairs: Vec::with_capacity(64),
            task_velocity: VecN::zeros(n),
            pair_grads: Vec::with_capacity(64 * n),
            implicit: ImplicitStep::new(n, 64),
            qp: DenseQp::new(n, 2 * n + 64),
        }
    }

    /// The clearance scratch as of the last step (frames and segments at q).
    pub fn eval(&self) -> &ClearanceEval {
        &self.eval
    }

    /// The last grad V [m/rad] (of the mode's criterion).
    pub fn gradient(&self) -> &VecN {
        &self.grad
    }

    /// J_p(q, link, witness)^T n of one pair, at the state of `eval`; for a
    /// link-link pair (J_a(p_a) - J_b(p_b))^T n, p_a and p_b its witnesses.
    fn pair_gradient_into(
        robot: &Robot,
        eval: &ClearanceEval,
        pair: &Pair,
        jac: &mut Jac3,
        out: &mut VecN,
    ) {
        let frame = robot.capsules[pair.capsule].frame;
        robot.point_jacobian_into(&eval.poses_w, frame, &pair.proximity.point_on_link, jac);
        out.gemv_tr(1.0, jac, &pair.proximity.normal, 0.0);
        if let Counterpart::Link(other) = pair.other {
            let frame = robot.capsules[other].frame;
            robot.point_jacobian_into(&eval.poses_w, frame, &pair.proximity.point_on_obstacle, jac);
            out.gemv_tr(-1.0, jac, &pair.proximity.normal, 1.0);
        }
    }

    /// Velocity [m/s] of the pair's counterpart along its normal (obstacle
    /// motion; 0 for a link, whose motion is in the pair's gradient).
    fn counterpart_rate(world: &World, pair: &Pair) -> f64 {
        match pair.other {
            Counterpart::Obstacle(o) => world.velocity(o).dot(&pair.proximity.normal),
            Counterpart::Link(_) => 0.0,
        }
    }

    /// The analytic gradient [m/rad] of one pair's distance at `q` (any pair,
    /// not only the closest): J_p(q, link, witness)^T n.
    pub fn pair_gradient(&mut self, robot: &Robot, q: &[f64], pair: &Pair) -> VecN {
        self.eval.update(robot, q);
        Self::pair_gradient_into(
            robot,
            &self.eval,
            pair,
            &mut self.jac_point,
            &mut self.pair_grad,
        );
        self.pair_grad.clone()
    }

    /// Distance band [m] beyond the soft-min's own 20 / beta in which pairs
    /// are candidates: a pair can close in on the closest one by at most
    /// 2 dt v_rel within a step (v_rel = [`PAIR_SPEED_BOUND`]), and the
    /// implicit step looks at the end of the step.
    fn candidate_band(&self) -> f64 {
        2.0 * self.options.dt * PAIR_SPEED_BOUND
    }

    /// The mode's criterion at `q` on the probe scratch.
    fn probe_value(&mut self, robot: &Robot, world: &World, q_index: usize, value: f64) -> f64 {
        let saved = self.q_probe[q_index];
        self.q_probe[q_index] = value;
        let v = if self.options.mode == ControlMode::NullspaceGradient {
            self.probe.value(robot, world, &self.q_probe)
        } else {
            self.probe.update(robot, &self.q_probe);
            self.probe
                .soft_min(
                    world,
                    self.options.smooth_sharpness,
                    self.candidate_band(),
                    &mut self.probe_pairs,
                )
                .unwrap_or(f64::INFINITY)
        };
        self.q_probe[q_index] = saved;
        v
    }

    /// grad V at `q` with the selected method, for the mode's criterion
    /// (min for `nullspace_gradient`, soft-min otherwise); returns the
    /// closest pair.
    pub fn clearance_gradient(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        method: GradientMode,
    ) -> Option<Pair> {
        self.eval.update(robot, q);
        self.grad.fill(0.0);
        // No pairs survive from an earlier step (or world) when this one has none.
        self.pairs.clear();
        let world_closest = world.closest_pair_cached(
            &self.eval.segments_w,
            &self.eval.radii,
            self.hint,
            &mut self.proximity_cache,
        );
        self.world_closest = world_closest.map(|c| (c.capsule, c.obstacle));
        let closest = self.eval.with_self(world_closest.map(Pair::from))?;
        let analytic = method == GradientMode::Analytic;
        if self.options.mode == ControlMode::NullspaceGradient {
            if analytic {
                Self::pair_gradient_into(
                    robot,
                    &self.eval,
                    &closest,
                    &mut self.jac_point,
                    &mut self.grad,
                );
            }
        } else {
            // The pairs of ClearanceEval::soft_min, through the step's caches.
            let beta = self.options.smooth_sharpness;
            let d_min = closest.proximity.distance;
            let limit = soft_min_reach(d_min, beta, self.candidate_band());
            self.eval
                .pairs_below_cached(world, limit, &mut self.soft_min_cache, &mut self.pairs);
            if self.pairs.is_empty() {
                self.pairs.push(closest);
            }
            if analytic {
                // Each pair's gradient (kept for the implicit step) and the
                // soft-min's, sum_i w_i grad d_i.
                let n = robot.dof();
                self.pair_grads.clear();
                let mut sum = 0.0;
                for pair in &self.pairs {
                    Self::pair_gradient_into(
                        robot,
                        &self.eval,
                        pair,
                        &mut self.jac_point,
                        &mut self.pair_grad,
                    );
                    self.pair_grads.extend_from_slice(self.pair_grad.as_slice());
                    let w = (-beta * (pair.proximity.distance - d_min)).exp();
                    sum += w;
                    self.grad.axpy(w, &self.pair_grad, 1.0);
                }
                self.grad /= sum;
                debug_assert_eq!(self.pair_grads.len(), self.pairs.len() * n);
            }
        }
        if method == GradientMode::Numeric {
            let h = self.options.numeric_step;
            self.q_probe.copy_from_slice(q);
            for (j, &qj) in q.iter().enumerate() {
                let vp = self.probe_value(robot, world, j, qj + h);
                let vm = self.probe_value(robot, world, j, qj - h);
                self.grad[j] = (vp - vm) / (2.0 * h);
            }
        }
        Some(closest)
    }

    /// One step: writes q_dot [rad/s] for state `q` [rad] and the desired
    /// end-effector state at this time (obstacles placed at this time).
    pub fn step(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        desired: &DesiredState,
        q_dot: &mut VecN,
    ) -> Result<StepOutput, ControllerError> {
        let closest = self.clearance_gradient(robot, world, q, self.options.gradient);
        self.hint = self.world_closest;
        let position = robot.ee_position(&self.eval.poses_w);
        let error = desired.position - position;
        robot.ee_jacobian_into(&self.eval.poses_w, &mut self.jac_ee);
        // J J^T as a sum of column outer products: fixed-size, no allocation.
        let jjt: Mat3 = self.jac_ee.column_iter().map(|c| c * c.transpose()).sum();
        let manipulability = jjt.determinant().max(0.0).sqrt();
        // Task velocity p_d_dot + K e.
        let v = desired.velocity + self.options.k.component_mul(&error);
        let mut lambda2 = self.options.damping * self.options.damping;
        let w0 = self.options.singularity_threshold;
        if w0 > 0.0 && manipulability < w0 {
            let r = manipulability / w0;
            lambda2 += self.options.max_damping * self.options.max_damping * (1.0 - r * r);
        }
        let m: Mat3 = jjt + Mat3::identity() * lambda2;
        let chol = m.cholesky().ok_or(ControllerError::Singular)?;
        let implicit = self.options.mode != ControlMode::NullspaceGradient
            && self.options.smooth_step == SmoothStep::Implicit
            && self.pairs.len() > 1;
        if implicit {
            self.implicit_step(robot, world, q, &chol, &v, q_dot);
        } else {
            // q_dot = J+ v + (I - J+ J) g = g + J^T M^-1 (v - J g), g = k0 grad V.
            q_dot.copy_from(&self.grad);
            *q_dot *= self.options.k0;
            let jg: Vec3 = &self.jac_ee * &*q_dot;
            let w = chol.solve(&(v - jg));
            q_dot.gemv_tr(1.0, &self.jac_ee, &w, 1.0);
        }
        let qp_relaxed =
            self.options.mode == ControlMode::Qp && self.qp_step(robot, world, q, &v, q_dot);
        Ok(StepOutput {
            position,
            error,
            closest,
            manipulability,
            damping: lambda2.sqrt(),
            qp_relaxed,
        })
    }

    /// The smooth mode's step with several candidate pairs: q_dot = J+ v + u,
    /// u the backward-Euler null-space velocity (see [`super::implicit`]).
    fn implicit_step(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        chol: &nalgebra::Cholesky<f64, nalgebra::U3>,
        v: &Vec3,
        q_dot: &mut VecN,
    ) {
        let o = self.options;
        let n = robot.dof();
        // The analytic pair gradients are those of `clearance_gradient`.
        if o.gradient == GradientMode::Numeric {
            self.numeric_pair_gradients(robot, world, q);
        }
        let w = chol.solve(v);
        self.task_velocity.gemv_tr(1.0, &self.jac_ee, &w, 0.0);
        let d_ref = self
            .pairs
            .iter()
            .map(|p| p.proximity.distance)
            .fold(f64::INFINITY, f64::min);
        self.implicit.clear();
        for (i, pair) in self.pairs.iter().enumerate() {
            self.pair_grad
                .as_mut_slice()
                .copy_from_slice(&self.pair_grads[i * n..(i + 1) * n]);
            // Distance rate without null-space motion: task motion of the
            // link point minus the obstacle's own motion along the normal.
            let rate =
                self.pair_grad.dot(&self.task_velocity) - Self::counterpart_rate(world, pair);
            // a = N grad d = grad d - J^T M^-1 J grad d.
            let jg: Vec3 = &self.jac_ee * &self.pair_grad;
            let y = chol.solve(&jg);
            self.pair_grad.gemv_tr(-1.0, &self.jac_ee, &y, 1.0);
            self.implicit.push_pair(
                self.pair_grad.as_slice(),
                pair.proximity.distance - d_ref + o.dt * rate,
            );
        }
        self.implicit.solve(o.k0, o.smooth_sharpness, o.dt);
        for ((qd, t), u) in q_dot
            .iter_mut()
            .zip(self.task_velocity.iter())
            .zip(self.implicit.velocity())
        {
            *qd = t + u;
        }
    }

    /// Central differences (step `numeric_step`) of every pair's distance
    /// at `q`, into `pair_grads` (row i: pair i): one forward-kinematics
    /// update per probe, shared by the pairs.
    fn numeric_pair_gradients(&mut self, robot: &Robot, world: &World, q: &[f64]) {
        let n = robot.dof();
        let h = self.options.numeric_step;
        self.pair_grads.clear();
        self.pair_grads.resize(self.pairs.len() * n, 0.0);
        self.q_probe.copy_from_slice(q);
        for (j, &qj) in q.iter().enumerate() {
            for sign in [1.0, -1.0] {
                self.q_probe[j] = qj + sign * h;
                self.probe.update(robot, &self.q_probe);
                for (i, pair) in self.pairs.iter().enumerate() {
                    let d = self.probe.pair_distance(world, pair);
                    self.pair_grads[i * n + j] += sign * d / (2.0 * h);
                }
            }
            self.q_probe[j] = qj;
        }
    }

    /// Build and solve the step's QP around the reference velocity in
    /// `q_dot` (overwritten with the solution); returns true when the damper
    /// rows had to be dropped (infeasible constraints).
    fn qp_step(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        v: &Vec3,
        q_dot: &mut VecN,
    ) -> bool {
        let o = self.options;
        let n = robot.dof();
        let jac = &self.jac_ee;
        // Objective: 1/2 x^T H x + c^T x with
        // H = 2 (J^T J + w I), c = -2 (J^T v + w q_dot_ref).
        let qp = &mut self.qp;
        qp.h.gemm_tr(2.0, jac, jac, 0.0);
        for i in 0..n {
            qp.h[(i, i)] += 2.0 * o.qp_null_weight;
        }
        qp.c.gemv_tr(-2.0, jac, v, 0.0);
        qp.c.axpy(-2.0 * o.qp_null_weight, &*q_dot, 1.0);
        qp.rows = 0;
        // Joint position and velocity limits as velocity bounds.
        for (i, joint) in robot.joints.iter().enumerate() {
            let mut lo = -joint.velocity_limit;
            let mut hi = joint.velocity_limit;
            if joint.lower.is_finite() {
                lo = lo.max(-o.joint_limit_gain * (q[i] - joint.lower));
            }
            if joint.upper.is_finite() {
                hi = hi.min(o.joint_limit_gain * (joint.upper - q[i]));
            }
            if lo.is_finite() {
                qp.push_row((0..n).map(|k| if k == i { 1.0 } else { 0.0 }), lo);
            }
            if hi.is_finite() {
                qp.push_row((0..n).map(|k| if k == i { -1.0 } else { 0.0 }), -hi);
            }
        }
        let bound_rows = qp.rows;
        // Velocity dampers for every pair within the influence distance.
        self.eval.pairs_below_cached(
            world,
            o.influence_distance,
            &mut self.damper_cache,
            &mut self.pairs,
        );
        let span = (o.influence_distance - o.safety_margin).max(1e-9);
        for pair in &self.pairs {
            Self::pair_gradient_into(
                robot,
                &self.eval,
                pair,
                &mut self.jac_point,
                &mut self.pair_grad,
            );
            let d = pair.proximity.distance;
            let v_obs = Self::counterpart_rate(world, pair);
            let rhs = -o.damper_gain * (d - o.safety_margin) / span + v_obs;
            self.qp.push_row(self.pair_grad.iter().copied(), rhs);
        }
        let mut relaxed = false;
        let status = self.qp.solve(1e-12);
        if status != QpStatus::Solved {
            // Keep the limits, drop the dampers: always feasible inside the limits.
            self.qp.rows = bound_rows;
            relaxed = true;
            if self.qp.solve(1e-12) != QpStatus::Solved {
                self.qp.x.fill(0.0);
            }
        }
        q_dot.copy_from(&self.qp.x);
        relaxed
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Obstacle, ObstacleShape};
    use crate::robot::{embedded, xarm7_ready_pose};

    fn study_world() -> World {
        let cyl = |name: &str, y: f64| Obstacle {
            name: name.into(),
            shape: ObstacleShape::Cylinder {
                center: Vec3::new(0.3, y, 0.4),
                axis: Vec3::z(),
                radius: 0.05,
                height: 0.8,
            },
        };
        World::new(&[cyl("l", -0.2), cyl("r", 0.2)]).unwrap()
    }

    /// The damper rows' gradients n^T J_p are the gradients of the pair
    /// distances: check each against central differences of that pair.
    #[test]
    fn damper_row_gradients_match_finite_differences() {
        let robot = embedded("xarm7").unwrap();
        let world = study_world();
        let mut ctrl = Controller::new(&robot, ControlOptions::default());
        let mut rng = crate::math::Lcg::new(9);
        let mut eval = ClearanceEval::new(&robot);
        let mut checked = 0;
        for _ in 0..40 {
            let mut q = xarm7_ready_pose().to_vec();
            for v in q.iter_mut() {
                *v += rng.uniform(-0.3, 0.3);
            }
            eval.update(&robot, &q);
            let mut pairs = Vec::new();
            eval.pairs_below(&world, 0.3, &mut pairs);
            for pair in pairs.iter().filter(|p| p.proximity.distance > 0.0) {
                let g = ctrl.pair_gradient(&robot, &q, pair);
                let h = 1e-6;
                for j in 0..7 {
                    let mut dist = |dq: f64| {
                        let mut qq = q.clone();
                        qq[j] += dq;
                        eval.update(&robot, &qq);
                        eval.pair_distance(&world, pair)
                    };
                    let fd = (dist(h) - dist(-h)) / (2.0 * h);
                    assert!((g[j] - fd).abs() < 1e-7, "joint {j}: {} vs {fd}", g[j]);
                }
                checked += 1;
            }
        }
        assert!(checked > 50, "{checked}");
    }

    #[test]
    fn smooth_gradient_matches_numeric_soft_min() {
        let robot = embedded("xarm7").unwrap();
        let world = study_world();
        let options = ControlOptions {
            mode: ControlMode::NullspaceSmooth,
            ..Default::default()
        };
        let mut ctrl = Controller::new(&robot, options);
        let mut rng = crate::math::Lcg::new(4);
        for _ in 0..30 {
            let mut q = xarm7_ready_pose().to_vec();
            for v in q.iter_mut() {
                *v += rng.uniform(-0.2, 0.2);
            }
            ctrl.clearance_gradient(&robot, &world, &q, GradientMode::Analytic)
                .unwrap();
            let a = ctrl.gradient().clone();
            ctrl.clearance_gradient(&robot, &world, &q, GradientMode::Numeric)
                .unwrap();
            let nmr = ctrl.gradient().clone();
            let rel = (&a - &nmr).norm() / a.norm().max(1e-12);
            assert!(rel < 1e-6, "relative difference {rel}");
        }
    }

    /// A controller that has seen obstacles, stepped in an empty world,
    /// keeps no stale pairs: the null-space term vanishes, in every mode.
    #[test]
    fn no_pairs_survive_into_an_empty_world() {
        let mut robot = embedded("xarm7").unwrap();
        // Link-obstacle pairs only: no self pairs either.
        robot.self_pairs.clear();
        let (world, empty) = (study_world(), World::new(&[]).unwrap());
        let q = xarm7_ready_pose().to_vec();
        let p = robot.ee_position(&robot.forward_kinematics(&q).unwrap());
        let desired = DesiredState {
            position: p,
            velocity: Vec3::new(0.0, 0.05, 0.0),
            acceleration: Vec3::zeros(),
        };
        for mode in ControlMode::ALL {
            let options = ControlOptions {
                mode,
                // Every pair within reach takes part in the soft-min.
                smooth_sharpness: 1.0,
                ..Default::default()
            };
            let mut ctrl = Controller::new(&robot, options);
            let mut q_dot = VecN::zeros(7);
            ctrl.step(&robot, &world, &q, &desired, &mut q_dot).unwrap();
            let out = ctrl.step(&robot, &empty, &q, &desired, &mut q_dot).unwrap();
            assert!(out.closest.is_none());
            assert_eq!(ctrl.gradient().amax(), 0.0, "{mode:?}");
            // Only the task part: J q_dot = the task velocity.
            let mut jac = Jac3::zeros(7);
            robot.ee_jacobian_into(&robot.forward_kinematics(&q).unwrap(), &mut jac);
            let err = (&jac * &q_dot - desired.velocity).amax();
            assert!(err < 1e-9, "{mode:?}: {err}");
        }
    }

    #[test]
    fn damping_rises_at_a_singular_configuration() {
        let robot = embedded("xarm7").unwrap();
        let world = World::new(&[]).unwrap();
        // Found by minimising sqrt(det J J^T) from random starts: the arm
        // is stretched and J J^T is singular here (w = 0 to rounding).
        let q = vec![
            0.8998929656292666,
            -0.004448031703451623,
            -1.5462515284183262,
            -0.39982908891892976,
            5.989015870465731e-7,
            0.44207194475970196,
            0.0,
        ];
        let p = robot.ee_position(&robot.forward_kinematics(&q).unwrap());
        let desired = DesiredState {
            position: p,
            velocity: Vec3::new(0.05, 0.02, -0.01),
            acceleration: Vec3::zeros(),
        };
        let mut q_dot = VecN::zeros(7);
        let exact = ControlOptions {
            singularity_threshold: 0.0,
            ..Default::default()
        };
        let err = Controller::new(&robot, exact).step(&robot, &world, &q, &desired, &mut q_dot);
        let mut ctrl = Controller::new(&robot, ControlOptions::default());
        let out = ctrl.step(&robot, &world, &q, &desired, &mut q_dot).unwrap();
        assert!(out.manipulability < 1e-9, "{}", out.manipulability);
        assert!((out.damping - ControlOptions::default().max_damping).abs() < 1e-6);
        assert!(q_dot.iter().all(|v| v.is_finite()) && q_dot.amax() < 100.0);
        // Without the damping the step either fails or explodes.
        match err {
            Err(ControllerError::Singular) => {}
            Ok(_) => assert!(q_dot.amax() < 100.0),
        }
    }

    #[test]
    fn qp_step_keeps_joint_limits_and_dampers() {
        let robot = embedded("xarm7").unwrap();
        let world = study_world();
        let options = ControlOptions {
            mode: ControlMode::Qp,
            ..Default::default()
        };
        let mut ctrl = Controller::new(&robot, options);
        let q = xarm7_ready_pose().to_vec();
        let mut q_dot = VecN::zeros(7);
        // Ask for a fast motion towards the left cylinder.
        let desired = DesiredState {
            position: Vec3::new(0.617, 0.0, 0.199),
            velocity: Vec3::new(-0.5, -0.5, 0.0),
            acceleration: Vec3::zeros(),
        };
        let out = ctrl.step(&robot, &world, &q, &desired, &mut q_dot).unwrap();
        assert!(!out.qp_relaxed);
        for (i, j) in robot.joints.iter().enumerate() {
            assert!(q_dot[i].abs() <= j.velocity_limit + 1e-9);
        }
        // Every damper row holds.
        let mut eval = ClearanceEval::new(&robot);
        eval.update(&robot, &q);
        let mut pairs = Vec::new();
        eval.pairs_below(&world, options.influence_distance, &mut pairs);
        assert!(!pairs.is_empty());
        for p in &pairs {
            let g = ctrl.pair_gradient(&robot, &q, p);
            let d_dot = g.dot(&q_dot);
            let bound = -options.damper_gain * (p.proximity.distance - options.safety_margin)
                / (options.influence_distance - options.safety_margin);
            assert!(d_dot >= bound - 1e-9, "{d_dot} < {bound}");
        }
    }
}
