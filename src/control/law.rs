//! The task-priority law of the study (Siciliano & Slotine 1991 priority
//! scheme; Liegeois 1977 gradient projection):
//!
//! q_dot = J+ (p_d_dot + K e) + (I - J+ J) k0 grad V(q),
//! J+ = J^T (J J^T + lambda^2 I)^-1,
//!
//! with V(q) the smallest link-obstacle clearance and its gradient
//! grad V = J_p(q, link, witness)^T n (n from obstacle to link).

use serde::{Deserialize, Serialize};

use crate::geometry::{ClosestPair, ObstacleId, World};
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
}

/// How grad V is computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum GradientMode {
    /// n^T J_p at the witness point of the closest pair.
    #[default]
    Analytic,
    /// Central differences of V(q).
    Numeric,
}

/// Controller parameters (validated by the task spec).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlOptions {
    /// Control step [s].
    pub dt: f64,
    /// Task gain K per axis [1/s].
    pub k: Vec3,
    /// Null-space gain k0 [rad^2/(m s)], scaling grad V [m/rad].
    pub k0: f64,
    /// Damping lambda [m] of the pseudo-inverse (0 = exact J+).
    pub damping: f64,
    /// Law.
    pub mode: ControlMode,
    /// Gradient computation.
    pub gradient: GradientMode,
    /// Step of the numeric gradient [rad].
    pub numeric_step: f64,
}

impl Default for ControlOptions {
    fn default() -> Self {
        Self {
            dt: 1e-3,
            k: Vec3::repeat(0.1),
            k0: 1.0,
            damping: 0.0,
            mode: ControlMode::NullspaceGradient,
            gradient: GradientMode::Analytic,
            numeric_step: 1e-6,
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

/// Scratch for evaluating the clearance V(q): frames and link segments.
#[derive(Clone, Debug)]
pub struct ClearanceEval {
    /// World poses of frames 0..=n after the last update.
    pub poses_w: Vec<Pose>,
    /// World endpoints of each link capsule's axis after the last update [m].
    pub segments_w: Vec<(Vec3, Vec3)>,
    /// Capsule radii [m].
    pub radii: Vec<f64>,
}

impl ClearanceEval {
    /// Scratch sized for `robot`.
    pub fn new(robot: &Robot) -> Self {
        Self {
            poses_w: vec![Pose::identity(); robot.dof() + 1],
            segments_w: vec![(Vec3::zeros(), Vec3::zeros()); robot.capsules.len()],
            radii: robot.capsules.iter().map(|c| c.radius).collect(),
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

    /// The closest pair at the last update.
    pub fn closest(&self, world: &World, hint: Option<(usize, ObstacleId)>) -> Option<ClosestPair> {
        world.closest_pair(&self.segments_w, &self.radii, hint)
    }

    /// V(q) [m]: the smallest signed clearance (+inf without obstacles).
    pub fn value(&mut self, robot: &Robot, world: &World, q: &[f64]) -> f64 {
        self.update(robot, q);
        self.closest(world, None)
            .map_or(f64::INFINITY, |c| c.proximity.distance)
    }

    /// Per capsule, the smallest distance over obstacles and that obstacle.
    pub fn per_capsule(&self, world: &World) -> Vec<Option<(f64, ObstacleId)>> {
        self.segments_w
            .iter()
            .zip(&self.radii)
            .map(|((a, b), r)| {
                (0..world.len())
                    .map(|o| {
                        (
                            world.proximity(a, b, *r, ObstacleId(o)).distance,
                            ObstacleId(o),
                        )
                    })
                    .min_by(|x, y| x.0.total_cmp(&y.0))
            })
            .collect()
    }
}

/// What one control step produced besides q_dot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutput {
    /// End-effector position p(q) [m].
    pub position: Vec3,
    /// Task error e = p_d - p [m].
    pub error: Vec3,
    /// The closest pair (None without obstacles).
    pub closest: Option<ClosestPair>,
}

/// The controller: options plus scratch memory (no allocation per step).
#[derive(Clone, Debug)]
pub struct Controller {
    /// Parameters.
    pub options: ControlOptions,
    eval: ClearanceEval,
    probe: ClearanceEval,
    jac_ee: Jac3,
    jac_point: Jac3,
    grad: VecN,
    q_probe: Vec<f64>,
    hint: Option<(usize, ObstacleId)>,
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
            q_probe: vec![0.0; n],
            hint: None,
        }
    }

    /// The clearance scratch as of the last step (frames and segments at q).
    pub fn eval(&self) -> &ClearanceEval {
        &self.eval
    }

    /// The last grad V [m/rad].
    pub fn gradient(&self) -> &VecN {
        &self.grad
    }

    /// Analytic grad V at the state of the last `eval.update`: J_p^T n.
    fn analytic_gradient(&mut self, robot: &Robot, pair: &ClosestPair) {
        let frame = robot.capsules[pair.capsule].frame;
        robot.point_jacobian_into(
            &self.eval.poses_w,
            frame,
            &pair.proximity.point_on_link,
            &mut self.jac_point,
        );
        self.grad
            .gemv_tr(1.0, &self.jac_point, &pair.proximity.normal, 0.0);
    }

    /// Numeric grad V: central differences with step `numeric_step`.
    fn numeric_gradient(&mut self, robot: &Robot, world: &World, q: &[f64]) {
        let h = self.options.numeric_step;
        self.q_probe.copy_from_slice(q);
        for (j, &qj) in q.iter().enumerate() {
            self.q_probe[j] = qj + h;
            let vp = self.probe.value(robot, world, &self.q_probe);
            self.q_probe[j] = qj - h;
            let vm = self.probe.value(robot, world, &self.q_probe);
            self.q_probe[j] = qj;
            self.grad[j] = (vp - vm) / (2.0 * h);
        }
    }

    /// The analytic gradient [m/rad] of one pair's distance at `q` (any pair,
    /// not only the closest): J_p(q, link, witness)^T n.
    pub fn pair_gradient(&mut self, robot: &Robot, q: &[f64], pair: &ClosestPair) -> VecN {
        self.eval.update(robot, q);
        self.analytic_gradient(robot, pair);
        self.grad.clone()
    }

    /// grad V at `q` with the selected method; returns the closest pair.
    pub fn clearance_gradient(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        mode: GradientMode,
    ) -> Option<ClosestPair> {
        self.eval.update(robot, q);
        let closest = self.eval.closest(world, self.hint);
        self.grad.fill(0.0);
        if let Some(pair) = &closest {
            match mode {
                GradientMode::Analytic => self.analytic_gradient(robot, pair),
                GradientMode::Numeric => self.numeric_gradient(robot, world, q),
            }
        }
        closest
    }

    /// One step: writes q_dot [rad/s] for state `q` [rad] and the desired
    /// end-effector state at this time.
    pub fn step(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        desired: &DesiredState,
        q_dot: &mut VecN,
    ) -> Result<StepOutput, ControllerError> {
        let closest = self.clearance_gradient(robot, world, q, self.options.gradient);
        self.hint = closest.map(|c| (c.capsule, c.obstacle));
        let position = robot.ee_position(&self.eval.poses_w);
        let error = desired.position - position;
        robot.ee_jacobian_into(&self.eval.poses_w, &mut self.jac_ee);
        let lambda2 = self.options.damping * self.options.damping;
        let m: Mat3 = &self.jac_ee * self.jac_ee.transpose() + Mat3::identity() * lambda2;
        let chol = m.cholesky().ok_or(ControllerError::Singular)?;
        // Task term J+ (p_d_dot + K e).
        let v = desired.velocity + self.options.k.component_mul(&error);
        // Null-space term (I - J+ J) k0 grad V = g - J+ (J g).
        q_dot.copy_from(&self.grad);
        *q_dot *= self.options.k0;
        let jg: Vec3 = &self.jac_ee * &*q_dot;
        let w = chol.solve(&(v - jg));
        q_dot.gemv_tr(1.0, &self.jac_ee, &w, 1.0);
        Ok(StepOutput {
            position,
            error,
            closest,
        })
    }
}
