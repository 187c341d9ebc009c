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

mod clearance;
mod gradient;
mod posture;
mod qp_step;
mod smooth;
#[cfg(test)]
mod tests;

pub use clearance::ClearanceEval;
pub(crate) use clearance::PAIR_SPEED_BOUND;
pub use posture::{Posture, PostureReport};

use serde::{Deserialize, Serialize};

use super::implicit::ImplicitStep;
use super::qp::DenseQp;
use crate::geometry::{ObstacleId, Pair, ProximityCache, World};
use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, DimMin, DimName, Dyn, OMatrix, OVector, U3, U5, U6};

use super::task::{ControlTask, TaskKind};
use crate::math::{Jac3, Pose, Rot3, Vec3, VecN};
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

/// Errors of a control step.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum ControllerError {
    /// J J^T + lambda^2 I could not be inverted.
    #[error("the Jacobian is singular (J J^T not invertible); set control.damping > 0")]
    Singular,
}

/// What one control step produced besides q_dot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutput {
    /// End-effector position p(q) [m].
    pub position: Vec3,
    /// Position error e = p_d - p [m] (zero for an `orientation` task).
    pub error: Vec3,
    /// Tool orientation R (world axes).
    pub rotation: Rot3,
    /// Orientation error [rad] (rotation vector, world axes) of tasks with
    /// orientation rows; None for `position`.
    pub orientation_error: Option<Vec3>,
    /// Weighted task error norm sqrt(|e_p|^2 + L^2 |e_o|^2) [m].
    pub task_error_m: f64,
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
    /// The task (kind, tool frame, rotation weight).
    task: ControlTask,
    /// True for the position task at the tip origin (the 3-row fast path).
    position_fast_path: bool,
    /// The tool frame on the last link: `pose_n_tip * pose_tip_tcp`.
    pose_n_tcp: Pose,
    /// The third-level posture objective, if any.
    posture: Option<Posture>,
    /// m x n task Jacobians of the general path, fixed row counts
    /// (m = 3: `orientation` or a tool frame; 5: `position_axis`; 6: `pose`).
    jac_task3: OMatrix<f64, U3, Dyn>,
    jac_task5: OMatrix<f64, U5, Dyn>,
    jac_task6: OMatrix<f64, U6, Dyn>,
    /// Posture scratch: the projected objective u and clearance gradient a.
    posture_u: VecN,
    posture_a: VecN,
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
    /// A controller for `robot` with the position task (the study's).
    pub fn new(robot: &Robot, options: ControlOptions) -> Self {
        Self::with_task(robot, options, ControlTask::default(), None)
    }

    /// A controller for `robot` with any task and an optional third-level
    /// posture objective.
    pub fn with_task(
        robot: &Robot,
        options: ControlOptions,
        task: ControlTask,
        posture: Option<Posture>,
    ) -> Self {
        let n = robot.dof();
        Self {
            options,
            task,
            position_fast_path: task.kind == TaskKind::Position
                && task.pose_tip_tcp == Pose::identity(),
            pose_n_tcp: robot.pose_n_tip * task.pose_tip_tcp,
            posture,
            jac_task3: OMatrix::zeros_generic(U3, Dyn(n)),
            jac_task5: OMatrix::zeros_generic(U5, Dyn(n)),
            jac_task6: OMatrix::zeros_generic(U6, Dyn(n)),
            posture_u: VecN::zeros(n),
            posture_a: VecN::zeros(n),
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

    /// The task this controller tracks.
    pub fn task(&self) -> &ControlTask {
        &self.task
    }

    /// The last grad V [m/rad] (of the mode's criterion).
    pub fn gradient(&self) -> &VecN {
        &self.grad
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
        if self.position_fast_path {
            // The position task at the tip link's origin: 3 rows, fixed size.
            let position = robot.ee_position(&self.eval.poses_w);
            let error = desired.position - position;
            robot.ee_jacobian_into(&self.eval.poses_w, &mut self.jac_ee);
            // Task velocity p_d_dot + K e.
            let v = desired.velocity + self.options.k.component_mul(&error);
            let jac = std::mem::replace(&mut self.jac_ee, Jac3::zeros(0));
            let solved = self.solve_task(robot, world, q, &jac, &v, q_dot);
            self.jac_ee = jac;
            let (manipulability, lambda2, qp_relaxed) = solved?;
            let rotation = (self.eval.poses_w[robot.dof()] * robot.pose_n_tip).rotation;
            return Ok(StepOutput {
                position,
                error,
                rotation,
                orientation_error: None,
                task_error_m: error.norm(),
                closest,
                manipulability,
                damping: lambda2.sqrt(),
                qp_relaxed,
            });
        }
        // Any task: m weighted rows, fixed size per kind.
        match self.task.dim() {
            3 => {
                let mut jac =
                    std::mem::replace(&mut self.jac_task3, OMatrix::zeros_generic(U3, Dyn(0)));
                let out = self.task_step(robot, world, q, desired, closest, &mut jac, q_dot);
                self.jac_task3 = jac;
                out
            }
            5 => {
                let mut jac =
                    std::mem::replace(&mut self.jac_task5, OMatrix::zeros_generic(U5, Dyn(0)));
                let out = self.task_step(robot, world, q, desired, closest, &mut jac, q_dot);
                self.jac_task5 = jac;
                out
            }
            _ => {
                let mut jac =
                    std::mem::replace(&mut self.jac_task6, OMatrix::zeros_generic(U6, Dyn(0)));
                let out = self.task_step(robot, world, q, desired, closest, &mut jac, q_dot);
                self.jac_task6 = jac;
                out
            }
        }
    }

    /// The step of a task with `D` weighted rows (`D` its dimension), the
    /// Jacobian written to `jac` (the controller's scratch of that size).
    #[allow(clippy::too_many_arguments)]
    fn task_step<D>(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        desired: &DesiredState,
        closest: Option<Pair>,
        jac: &mut OMatrix<f64, D, Dyn>,
        q_dot: &mut VecN,
    ) -> Result<StepOutput, ControllerError>
    where
        D: DimName + DimMin<D, Output = D>,
        DefaultAllocator: Allocator<D, Dyn> + Allocator<D, D> + Allocator<D>,
    {
        let poses_w = &self.eval.poses_w;
        let pose_w_tcp = poses_w[robot.dof()] * self.pose_n_tcp;
        let state = self
            .task
            .state_and_jacobian_at(robot, poses_w, &pose_w_tcp, desired, jac);
        let mut v = OVector::<f64, D>::zeros();
        self.task
            .velocity_into(&state, desired, &self.options.k, &mut v);
        let (manipulability, lambda2, qp_relaxed) =
            self.solve_task(robot, world, q, jac, &v, q_dot)?;
        Ok(StepOutput {
            position: state.position,
            error: state.position_error,
            rotation: state.rotation,
            orientation_error: self
                .task
                .kind
                .has_orientation()
                .then_some(state.orientation_error),
            task_error_m: state.error_norm(&self.task),
            closest,
            manipulability,
            damping: lambda2.sqrt(),
            qp_relaxed,
        })
    }

    /// The task-priority step for an m-row task Jacobian `jac` (weighted
    /// rows) and task velocity `v`: q_dot = J+ v + (I - J+ J) k0 grad V (or
    /// the smooth mode's implicit step, or the QP around it). Returns the
    /// manipulability, lambda^2 and whether the QP was relaxed. `D` is the
    /// task's fixed row count (`U3` for position and orientation tasks, `U5`
    /// for position_axis, `U6` for pose), so J J^T and its Cholesky factor
    /// live on the stack and the step allocates nothing.
    fn solve_task<D>(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        jac: &OMatrix<f64, D, Dyn>,
        v: &OVector<f64, D>,
        q_dot: &mut VecN,
    ) -> Result<(f64, f64, bool), ControllerError>
    where
        D: DimMin<D, Output = D>,
        DefaultAllocator: Allocator<D, Dyn> + Allocator<D, D> + Allocator<D>,
    {
        let rows = jac.shape_generic().0;
        let m = rows.value();
        // J J^T as a sum of column outer products (no allocation when
        // fixed): the lower triangle, mirrored (c_i c_j = c_j c_i exactly),
        // on the column-major slices (no per-entry index checks).
        let mut jjt = OMatrix::<f64, D, D>::zeros_generic(rows, rows);
        let lower = jjt.as_mut_slice();
        for c in jac.as_slice().chunks_exact(m) {
            for (j, &cj) in c.iter().enumerate() {
                for (e, ci) in lower[j * m + j..(j + 1) * m].iter_mut().zip(&c[j..]) {
                    *e += ci * cj;
                }
            }
        }
        for j in 0..m {
            for i in j + 1..m {
                jjt[(j, i)] = jjt[(i, j)];
            }
        }
        // det J J^T: closed form for m = 3 (the study's figures), else from
        // the Cholesky factor of the undamped J J^T (prod L_ii^2; 0 when it
        // is not positive definite), which is reused when no damping applies.
        let (manipulability, undamped) = if m == 3 {
            (jjt.determinant().max(0.0).sqrt(), None)
        } else {
            match jjt.clone_owned().cholesky() {
                Some(c) => (c.determinant().max(0.0).sqrt(), Some(c)),
                None => (0.0, None),
            }
        };
        // The threshold w0 is a volume [m^3]: an m-row task compares
        // w^(3/m), the same for m = 3.
        let w_eq = match m {
            3 => manipulability,
            6 => manipulability.sqrt(),
            _ => manipulability.powf(3.0 / m as f64),
        };
        let mut lambda2 = self.options.damping * self.options.damping;
        let w0 = self.options.singularity_threshold;
        if w0 > 0.0 && w_eq < w0 {
            let r = w_eq / w0;
            lambda2 += self.options.max_damping * self.options.max_damping * (1.0 - r * r);
        }
        let chol = match undamped {
            Some(c) if lambda2 == 0.0 => c,
            _ => {
                for i in 0..m {
                    jjt[(i, i)] += lambda2;
                }
                jjt.cholesky().ok_or(ControllerError::Singular)?
            }
        };
        let implicit = self.options.mode != ControlMode::NullspaceGradient
            && self.options.smooth_step == SmoothStep::Implicit
            && self.pairs.len() > 1;
        if implicit {
            self.implicit_step(robot, world, q, jac, &chol, v, q_dot);
        } else {
            // q_dot = J+ v + (I - J+ J) g = g + J^T M^-1 (v - J g), g = k0 grad V.
            q_dot.copy_from(&self.grad);
            *q_dot *= self.options.k0;
            let mut r = jac * &*q_dot;
            // r = v - J g.
            r.axpy(1.0, v, -1.0);
            let w = chol.solve(&r);
            q_dot.gemv_tr(1.0, jac, &w, 1.0);
        }
        // Third level (before the QP, which then keeps it in its reference).
        self.posture_step(q, jac, &chol, q_dot);
        let qp_relaxed =
            self.options.mode == ControlMode::Qp && self.qp_step(robot, world, q, jac, v, q_dot);
        Ok((manipulability, lambda2, qp_relaxed))
    }
}
