//! The third level: a posture objective (joint centring or a reference
//! posture) in the null space of both the task and the clearance term.
//!
//! u = k_p (q_ref - q) is projected by the task's null-space projector
//! N_1 = I - J^T (J J^T + lambda^2 I)^-1 J, then its component along the
//! projected clearance gradient a = N_1 grad V is removed:
//! u_3 = N_1 u - a (a^T N_1 u) / |a|^2 (Siciliano & Slotine 1991, third
//! priority), so neither the task velocity nor the clearance rate
//! grad V^T q_dot changes (to the damping).

use nalgebra::allocator::Allocator;
use nalgebra::{Cholesky, DefaultAllocator, Dim, Dyn, OMatrix};
use serde::Serialize;

use super::Controller;
use crate::math::VecN;

/// A posture objective: pull the joints towards `reference` [rad] with gain
/// `gain` [1/s], in the null space of the task and the clearance term.
#[derive(Clone, Debug, PartialEq)]
pub struct Posture {
    /// Reference posture [rad] (the joint-limit midpoints for centring).
    pub reference: Vec<f64>,
    /// Gain k_p [1/s].
    pub gain: f64,
}

/// How well the third level was met: |q - q_ref| [rad] over the run.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PostureReport {
    /// |q - q_ref| at the start [rad].
    pub initial_rad: f64,
    /// |q - q_ref| at the end [rad].
    pub final_rad: f64,
    /// Mean over the control steps [rad].
    pub mean_rad: f64,
    /// Largest [rad].
    pub max_rad: f64,
}

impl Controller {
    /// Add the posture term to `q_dot` (nothing without a posture).
    pub(super) fn posture_step<D>(
        &mut self,
        q: &[f64],
        jac: &OMatrix<f64, D, Dyn>,
        chol: &Cholesky<f64, D>,
        q_dot: &mut VecN,
    ) where
        D: Dim,
        DefaultAllocator: Allocator<D, Dyn> + Allocator<D, D> + Allocator<D>,
    {
        let Some(posture) = &self.posture else {
            return;
        };
        // u = k_p (q_ref - q), then N_1 u = u - J^T M^-1 J u (on scratch:
        // no allocation).
        let u = &mut self.posture_u;
        for ((ui, qi), ri) in u.iter_mut().zip(q).zip(&posture.reference) {
            *ui = posture.gain * (ri - qi);
        }
        let ju = jac * &*u;
        let y = chol.solve(&ju);
        u.gemv_tr(-1.0, jac, &y, 1.0);
        // a = N_1 grad V; remove u's component along a.
        let a = &mut self.posture_a;
        a.copy_from(&self.grad);
        let ja = jac * &*a;
        let ya = chol.solve(&ja);
        a.gemv_tr(-1.0, jac, &ya, 1.0);
        let aa = a.norm_squared();
        if aa > 1e-24 {
            let c = a.dot(u) / aa;
            u.axpy(-c, a, 1.0);
        }
        *q_dot += &*u;
    }
}
