//! grad V: the analytic pair gradients n^T J_p (and their link-link form),
//! the soft-min's weighted sum and central differences of the criterion.

use super::clearance::soft_min_reach;
use super::{ClearanceEval, ControlMode, Controller, GradientMode, PAIR_SPEED_BOUND};
use crate::geometry::{Counterpart, Pair, World};
use crate::math::{Jac3, VecN};
use crate::robot::Robot;

impl Controller {
    /// J_p(q, link, witness)^T n of one pair, at the state of `eval`; for a
    /// link-link pair (J_a(p_a) - J_b(p_b))^T n, p_a and p_b its witnesses.
    pub(super) fn pair_gradient_into(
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
    pub(super) fn counterpart_rate(world: &World, pair: &Pair) -> f64 {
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
    pub(super) fn candidate_band(&self) -> f64 {
        2.0 * self.options.dt * PAIR_SPEED_BOUND
    }

    /// The mode's criterion at `q` on the probe scratch.
    pub(super) fn probe_value(
        &mut self,
        robot: &Robot,
        world: &World,
        q_index: usize,
        value: f64,
    ) -> f64 {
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

    /// Central differences (step `numeric_step`) of every pair's distance
    /// at `q`, into `pair_grads` (row i: pair i): one forward-kinematics
    /// update per probe, shared by the pairs.
    pub(super) fn numeric_pair_gradients(&mut self, robot: &Robot, world: &World, q: &[f64]) {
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
}
