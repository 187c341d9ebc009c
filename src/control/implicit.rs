//! The implicit (backward-Euler) null-space step of `nullspace_smooth`.
//!
//! The explicit law u = k0 N grad V_s(q_k) is a forward-Euler step of the
//! soft-min's gradient flow. Where two pairs tie, that flow is stiff: the
//! difference of their distances relaxes at a rate of about
//! k0 beta |a_1 - a_2|^2 / 4, so once dt times that rate exceeds 2 forward
//! Euler overshoots the tie on every step and the velocity chatters (the
//! study's law is the beta -> inf limit of it). On the study this happens
//! between beta = 1e5 and 2e5 1/m at dt = 1 ms. A soft beta avoids it but
//! holds the arm off the tie by about ln(w_1 / w_2) / beta, and that costs
//! clearance.
//!
//! The smooth mode therefore takes the backward-Euler step: the weights are
//! taken at the distances predicted for the end of the step,
//!
//!   s_i(u) = c_i + dt a_i^T u,   u = k0 sum_i w_i(u) a_i,
//!   w = softmax(-beta s),
//!
//! with a_i = N grad d_i (the pair's gradient projected into the null space)
//! and c_i the pair's distance after the step without null-space motion
//! (task motion and obstacle motion included, shifted by a constant). This
//! u is the unique minimiser of the strongly convex
//!
//!   Phi(u) = |u|^2 / (2 k0) + 1 / (beta dt) ln sum_i exp(-beta s_i(u)),
//!
//! (a proximal step on -V_s), so it is stable for any beta and depends
//! continuously on q: no chattering, and the arm can sit on a tie, as the
//! sliding mode of the study's law does on average. Damped Newton solves it:
//!
//!   grad Phi = u / k0 - sum_i w_i a_i,
//!   hess Phi = I / k0 + beta dt sum_i w_i (a_i - abar)(a_i - abar)^T.
//!
//! With one pair w = 1 and u = k0 a_1: exactly the explicit law.

use super::qp::{cholesky_in_place, cholesky_solve};

/// Iteration cap of the Newton solve (it converges in a few steps).
const MAX_ITERATIONS: usize = 50;

/// How a solve ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImplicitOutcome {
    /// Newton iterations taken.
    pub iterations: usize,
    /// k0 |grad Phi| at the returned u [rad/s]: the fixed-point residual.
    pub residual: f64,
}

/// Pair data and scratch of the implicit step (allocation-free once sized).
#[derive(Clone, Debug)]
pub struct ImplicitStep {
    n: usize,
    /// a_i, row-major m x n [m/rad].
    a: Vec<f64>,
    /// c_i [m].
    c: Vec<f64>,
    /// Weights at the last objective evaluation.
    w: Vec<f64>,
    h: Vec<f64>,
    u: Vec<f64>,
    abar: Vec<f64>,
    r: Vec<f64>,
    delta: Vec<f64>,
    trial: Vec<f64>,
    diff: Vec<f64>,
}

impl ImplicitStep {
    /// Scratch for `n` joints and up to `max_pairs` pairs without reallocating.
    pub fn new(n: usize, max_pairs: usize) -> Self {
        Self {
            n,
            a: Vec::with_capacity(n * max_pairs),
            c: Vec::with_capacity(max_pairs),
            w: Vec::with_capacity(max_pairs),
            h: vec![0.0; n * n],
            u: vec![0.0; n],
            abar: vec![0.0; n],
            r: vec![0.0; n],
            delta: vec![0.0; n],
            trial: vec![0.0; n],
            diff: vec![0.0; n],
        }
    }

    /// Forget the pairs.
    pub fn clear(&mut self) {
        self.a.clear();
        self.c.clear();
        self.w.clear();
    }

    /// Add a pair: its projected gradient a_i (n values) [m/rad] and its
    /// predicted distance without null-space motion c_i [m].
    pub fn push_pair(&mut self, a: &[f64], c: f64) {
        assert_eq!(a.len(), self.n, "a pair gradient has one entry per joint");
        self.a.extend_from_slice(a);
        self.c.push(c);
        self.w.push(0.0);
    }

    /// Number of pairs.
    pub fn pairs(&self) -> usize {
        self.c.len()
    }

    /// The null-space velocity u [rad/s] of the last solve.
    pub fn velocity(&self) -> &[f64] {
        &self.u
    }

    /// Phi at u (or at the trial point), writing the weights w there.
    fn objective(&mut self, at_trial: bool, k0: f64, beta: f64, dt: f64) -> f64 {
        let n = self.n;
        let u = if at_trial { &self.trial } else { &self.u };
        let mut s_min = f64::INFINITY;
        for (i, w) in self.w.iter_mut().enumerate() {
            let row = &self.a[i * n..(i + 1) * n];
            let s = self.c[i] + dt * dot(row, u);
            *w = s;
            s_min = s_min.min(s);
        }
        let mut sum = 0.0;
        for w in self.w.iter_mut() {
            *w = (-beta * (*w - s_min)).exp();
            sum += *w;
        }
        for w in self.w.iter_mut() {
            *w /= sum;
        }
        dot(u, u) / (2.0 * k0) + (sum.ln() / beta - s_min) / dt
    }

    /// abar = sum_i w_i a_i with the current weights.
    fn weighted_gradient(&mut self) {
        let n = self.n;
        self.abar.fill(0.0);
        for (i, &w) in self.w.iter().enumerate() {
            for (acc, a) in self.abar.iter_mut().zip(&self.a[i * n..(i + 1) * n]) {
                *acc += w * a;
            }
        }
    }

    /// Weights, abar and r = grad Phi at the current u.
    fn update(&mut self, k0: f64, beta: f64, dt: f64) {
        self.objective(false, k0, beta, dt);
        self.weighted_gradient();
        for ((r, u), abar) in self.r.iter_mut().zip(&self.u).zip(&self.abar) {
            *r = u / k0 - abar;
        }
    }

    /// d/dt Phi(u + t delta) = delta^T grad Phi(u + t delta) (sets trial).
    fn slope_at(&mut self, t: f64, k0: f64, beta: f64, dt: f64) -> f64 {
        for ((x, u), d) in self.trial.iter_mut().zip(&self.u).zip(&self.delta) {
            *x = u + t * d;
        }
        self.objective(true, k0, beta, dt);
        self.weighted_gradient();
        self.delta
            .iter()
            .zip(&self.trial)
            .zip(&self.abar)
            .map(|((d, x), abar)| d * (x / k0 - abar))
            .sum()
    }

    /// Hessian of Phi at the current u (weights and abar current) into h.
    fn hessian(&mut self, k0: f64, beta: f64, dt: f64) {
        let n = self.n;
        self.h.fill(0.0);
        for i in 0..n {
            self.h[i * n + i] = 1.0 / k0;
        }
        let scale = beta * dt;
        for (p, &w) in self.w.iter().enumerate() {
            if w == 0.0 {
                continue;
            }
            for ((d, a), abar) in self
                .diff
                .iter_mut()
                .zip(&self.a[p * n..(p + 1) * n])
                .zip(&self.abar)
            {
                *d = a - abar;
            }
            for i in 0..n {
                for j in 0..=i {
                    self.h[i * n + j] += scale * w * self.diff[i] * self.diff[j];
                }
            }
        }
        for i in 0..n {
            for j in 0..i {
                self.h[j * n + i] = self.h[i * n + j];
            }
        }
    }

    /// Solve for u (gain k0 [m/rad -> rad/s], sharpness beta [1/m], step
    /// dt [s]), starting from the explicit step.
    ///
    /// Newton's method with a line search on the slope of Phi along the
    /// Newton direction (Phi is convex, so the slope is monotone): the
    /// search stops once |slope| has fallen to a tenth (strong Wolfe). At a
    /// sharp beta Phi is nearly piecewise linear away from the ties, and the
    /// search finds the tie in one go instead of halving the step many
    /// times; Newton then converges quadratically near it.
    pub fn solve(&mut self, k0: f64, beta: f64, dt: f64) -> ImplicitOutcome {
        let n = self.n;
        if self.pairs() == 0 || k0 == 0.0 {
            self.u.fill(0.0);
            return ImplicitOutcome {
                iterations: 0,
                residual: 0.0,
            };
        }
        // Explicit step u0 = k0 sum_i w_i(0) a_i.
        self.u.fill(0.0);
        self.update(k0, beta, dt);
        for (u, abar) in self.u.iter_mut().zip(&self.abar) {
            *u = k0 * abar;
        }
        self.update(k0, beta, dt);
        let mut iterations = 0;
        let scale = 1.0 + k0 * norm(&self.abar);
        while iterations < MAX_ITERATIONS && k0 * norm(&self.r) > 1e-13 * scale {
            iterations += 1;
            self.hessian(k0, beta, dt);
            if !cholesky_in_place(&mut self.h, n) {
                break;
            }
            for (d, r) in self.delta.iter_mut().zip(&self.r) {
                *d = -r;
            }
            cholesky_solve(&self.h, n, &mut self.delta);
            let g0 = dot(&self.r, &self.delta);
            // Not a descent direction (or NaN): nothing more to gain.
            if g0.is_nan() || g0 >= 0.0 {
                break;
            }
            let g1 = self.slope_at(1.0, k0, beta, dt);
            let mut t = 1.0;
            if g1 > -0.1 * g0 {
                // Illinois (regula falsi) on the slope over [0, 1].
                let (mut a, mut ga, mut b, mut gb) = (0.0, g0, 1.0, g1);
                let mut side = 0;
                for _ in 0..200 {
                    t = (a * gb - b * ga) / (gb - ga);
                    let gt = self.slope_at(t, k0, beta, dt);
                    if gt.abs() <= -0.1 * g0 || b - a <= 1e-16 {
                        break;
                    }
                    if gt < 0.0 {
                        a = t;
                        ga = gt;
                        if side == -1 {
                            gb *= 0.5;
                        }
                        side = -1;
                    } else {
                        b = t;
                        gb = gt;
                        if side == 1 {
                            ga *= 0.5;
                        }
                        side = 1;
                    }
                }
            }
            for (u, d) in self.u.iter_mut().zip(&self.delta) {
                *u += t * d;
            }
            self.update(k0, beta, dt);
            // At a very sharp beta rounding of u alone moves the weights:
            // stop once the step is at rounding level.
            if t * norm(&self.delta) <= 4.0 * f64::EPSILON * (1e-3 + norm(&self.u)) {
                break;
            }
        }
        ImplicitOutcome {
            iterations,
            residual: k0 * norm(&self.r),
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Lcg;

    fn random_problem(rng: &mut Lcg, n: usize, m: usize, spread: f64) -> ImplicitStep {
        let mut step = ImplicitStep::new(n, m);
        for _ in 0..m {
            let a: Vec<f64> = (0..n).map(|_| rng.uniform(-0.3, 0.3)).collect();
            step.push_pair(&a, rng.uniform(0.0, spread));
        }
        step
    }

    fn phi_at(step: &mut ImplicitStep, u: &[f64], k0: f64, beta: f64, dt: f64) -> f64 {
        step.trial.copy_from_slice(u);
        step.objective(true, k0, beta, dt)
    }

    /// grad Phi and hess Phi against central differences of Phi.
    #[test]
    fn derivatives_match_finite_differences() {
        let mut rng = Lcg::new(17);
        let (k0, beta, dt) = (1.0, 3e3, 1e-3);
        for _ in 0..20 {
            let n = 7;
            let mut step = random_problem(&mut rng, n, 4, 1e-3);
            let u: Vec<f64> = (0..n).map(|_| rng.uniform(-0.2, 0.2)).collect();
            step.u.copy_from_slice(&u);
            step.update(k0, beta, dt);
            step.hessian(k0, beta, dt);
            let (r, h) = (step.r.clone(), step.h.clone());
            let eps = 1e-6;
            for j in 0..n {
                let mut up = u.clone();
                let mut um = u.clone();
                up[j] += eps;
                um[j] -= eps;
                let fd = (phi_at(&mut step, &up, k0, beta, dt)
                    - phi_at(&mut step, &um, k0, beta, dt))
                    / (2.0 * eps);
                assert!(
                    (fd - r[j]).abs() < 1e-7 * (1.0 + r[j].abs()),
                    "grad {j}: {fd} vs {}",
                    r[j]
                );
                // Column j of the Hessian from differences of the gradient.
                let mut grad_at = |x: &[f64]| {
                    step.u.copy_from_slice(x);
                    step.update(k0, beta, dt);
                    step.r.clone()
                };
                let (gp, gm) = (grad_at(&up), grad_at(&um));
                for i in 0..n {
                    let fd = (gp[i] - gm[i]) / (2.0 * eps);
                    let an = h[i * n + j];
                    assert!(
                        (fd - an).abs() < 1e-5 * (1.0 + an.abs()),
                        "hess {i},{j}: {fd} vs {an}"
                    );
                }
            }
        }
    }

    /// The solution is the fixed point u = k0 sum_i w_i(u) a_i, for soft
    /// and very sharp criteria alike.
    #[test]
    fn solution_is_the_backward_euler_fixed_point() {
        let mut rng = Lcg::new(5);
        let mut worst = 0.0_f64;
        for beta in [1e3, 1e4, 1e6, 1e7] {
            for _ in 0..200 {
                let m = 1 + (rng.uniform(0.0, 4.0) as usize);
                let mut step = random_problem(&mut rng, 7, m, 50.0 / beta);
                let (k0, dt) = (rng.uniform(0.1, 3.0), 1e-3);
                let out = step.solve(k0, beta, dt);
                assert!(out.iterations < MAX_ITERATIONS, "beta {beta}: {out:?}");
                // Recompute the fixed-point map from scratch.
                let u = step.u.clone();
                let mut s: Vec<f64> = (0..m)
                    .map(|i| step.c[i] + dt * dot(&step.a[i * 7..(i + 1) * 7], &u))
                    .collect();
                let s_min = s.iter().cloned().fold(f64::INFINITY, f64::min);
                s.iter_mut().for_each(|x| *x = (-beta * (*x - s_min)).exp());
                let sum: f64 = s.iter().sum();
                for (j, uj) in u.iter().enumerate() {
                    let map: f64 = (0..m).map(|i| k0 * s[i] / sum * step.a[i * 7 + j]).sum();
                    worst = worst.max((map - uj).abs());
                }
            }
        }
        assert!(worst < 1e-12, "fixed-point residual {worst} rad/s");
    }

    /// Newton with the slope line search needs few iterations at any
    /// sharpness; beyond beta = 1e7 rounding of u itself moves the weights,
    /// and the residual floor rises in proportion to beta.
    #[test]
    fn newton_converges_in_few_iterations_at_any_sharpness() {
        let mut rng = Lcg::new(11);
        for beta in [1e3, 1e5, 1e6, 1e8, 1e10] {
            let (mut worst, mut total, mut residual) = (0, 0, 0.0_f64);
            for _ in 0..500 {
                let m = 1 + (rng.uniform(0.0, 4.0) as usize);
                let mut step = random_problem(&mut rng, 7, m, 50.0 / beta);
                let out = step.solve(rng.uniform(0.1, 3.0), beta, 1e-3);
                worst = worst.max(out.iterations);
                total += out.iterations;
                residual = residual.max(out.residual);
            }
            assert!(worst <= 20, "beta {beta}: {worst} iterations");
            assert!(
                total <= 500 * 6,
                "beta {beta}: mean {}",
                total as f64 / 500.0
            );
            let floor = 1e-12 * (beta / 1e7).max(1.0);
            assert!(residual <= floor, "beta {beta}: residual {residual} rad/s");
        }
    }

    /// One pair: the explicit law, u = k0 a, with no iteration.
    #[test]
    fn one_pair_is_the_explicit_law() {
        let mut step = ImplicitStep::new(3, 1);
        step.push_pair(&[0.1, -0.2, 0.3], 0.05);
        let out = step.solve(2.0, 1e6, 1e-3);
        assert_eq!(out.iterations, 0);
        assert_eq!(step.velocity(), &[0.2, -0.4, 0.6]);
    }

    /// Two opposed pairs at a tie: the step lands on the tie (equal
    /// predicted distances) instead of overshooting it, at any sharpness.
    #[test]
    fn opposed_pairs_stay_on_the_tie() {
        for beta in [1e4, 1e6, 1e9] {
            let mut step = ImplicitStep::new(2, 2);
            // Pair 1 pushes joint 0 up, pair 2 pulls it down more strongly;
            // both push joint 1 up.
            step.push_pair(&[0.3, 0.1], 0.0);
            step.push_pair(&[-0.5, 0.1], 0.0);
            step.solve(1.0, beta, 1e-3);
            let u = step.velocity();
            let s1 = 1e-3 * (0.3 * u[0] + 0.1 * u[1]);
            let s2 = 1e-3 * (-0.5 * u[0] + 0.1 * u[1]);
            // Off the tie by about ln(w1/w2)/beta at most.
            assert!((s1 - s2).abs() < 2.0 / beta, "beta {beta}: {s1} vs {s2}");
            // The min-norm point of the hull of {a1, a2}: joint 0 is balanced.
            assert!(u[0].abs() < 1e-9 + 1e3 / beta, "beta {beta}: {u:?}");
            assert!((u[1] - 0.1).abs() < 1e-6 + 1e3 / beta, "beta {beta}: {u:?}");
        }
    }

    /// u depends continuously on the data: a small change of c moves u by
    /// a bounded amount (no jump when the closest pair changes).
    #[test]
    fn velocity_is_continuous_across_a_tie() {
        let (k0, beta, dt) = (1.0, 1e6, 1e-3);
        let mut previous: Option<Vec<f64>> = None;
        let mut largest = 0.0_f64;
        let steps = 2000;
        for k in 0..=steps {
            // Sweep pair 2 from 20 um closer to 20 um farther than pair 1.
            let c2 = -20e-6 + 40e-6 * k as f64 / steps as f64;
            let mut step = ImplicitStep::new(2, 2);
            step.push_pair(&[0.3, 0.1], 0.0);
            step.push_pair(&[-0.5, 0.1], c2);
            step.solve(k0, beta, dt);
            let u = step.velocity().to_vec();
            if let Some(p) = &previous {
                largest = largest.max(norm(&[u[0] - p[0], u[1] - p[1]]));
            }
            previous = Some(u);
        }
        // Lipschitz in c with constant about 1 / (dt |a1 - a2|^2 / k0):
        // 20 nm steps move u by well under 1e-4 rad/s.
        assert!(largest < 1e-4, "largest change {largest} rad/s");
    }
}
