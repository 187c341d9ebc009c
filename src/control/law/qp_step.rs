//! The `qp` mode's step: task tracking plus the smooth reference velocity,
//! under velocity dampers and joint limits.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, Dyn, OMatrix, OVector};

use super::super::qp::QpStatus;
use super::Controller;
use crate::geometry::World;
use crate::math::VecN;
use crate::robot::Robot;

impl Controller {
    /// Build and solve the step's QP around the reference velocity in
    /// `q_dot` (overwritten with the solution); returns true when the damper
    /// rows had to be dropped (infeasible constraints).
    pub(super) fn qp_step<D>(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        jac: &OMatrix<f64, D, Dyn>,
        v: &OVector<f64, D>,
        q_dot: &mut VecN,
    ) -> bool
    where
        D: Dim,
        DefaultAllocator: Allocator<D, Dyn> + Allocator<D>,
    {
        let o = self.options;
        let n = robot.dof();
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
