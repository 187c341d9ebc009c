//! The smooth mode's implicit null-space step (backward Euler on the
//! soft-min; see [`super::super::implicit`]).

use nalgebra::allocator::Allocator;
use nalgebra::{Cholesky, DefaultAllocator, Dim, Dyn, OMatrix, OVector};

use super::{Controller, GradientMode};
use crate::geometry::World;
use crate::math::VecN;
use crate::robot::Robot;

impl Controller {
    /// The smooth mode's step with several candidate pairs: q_dot = J+ v + u,
    /// u the backward-Euler null-space velocity (see [`super::implicit`]).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn implicit_step<D>(
        &mut self,
        robot: &Robot,
        world: &World,
        q: &[f64],
        jac: &OMatrix<f64, D, Dyn>,
        chol: &Cholesky<f64, D>,
        v: &OVector<f64, D>,
        q_dot: &mut VecN,
    ) where
        D: Dim,
        DefaultAllocator: Allocator<D, Dyn> + Allocator<D, D> + Allocator<D>,
    {
        let o = self.options;
        let n = robot.dof();
        // The analytic pair gradients are those of `clearance_gradient`.
        if o.gradient == GradientMode::Numeric {
            self.numeric_pair_gradients(robot, world, q);
        }
        let w = chol.solve(v);
        self.task_velocity.gemv_tr(1.0, jac, &w, 0.0);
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
            let jg = jac * &self.pair_grad;
            let y = chol.solve(&jg);
            self.pair_grad.gemv_tr(-1.0, jac, &y, 1.0);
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
}
