//! A small dense strictly convex QP solver: the dual active-set method of
//! Goldfarb & Idnani (1983), "A numerically stable dual method for solving
//! strictly convex quadratic programs".
//!
//! minimise 1/2 x^T H x + c^T x  subject to  a_j^T x >= b_j (j = 1..m).
//!
//! Written here rather than taken from a crate because the problems are tiny
//! (n = 7 variables, ~10-30 rows) and solved 1000 times per simulated second:
//! measured on this machine, clarabel 0.11 (interior point, cold) took
//! 155 us and osqp 0.6 (ADMM, warm, eps 1e-9) 99 us per solve of such a
//! problem, against a 30 us budget for a whole control step; osqp 1.x
//! cannot be built offline (its build fetches sources), and the `quadprog`
//! crate is GPL-2.0. The dual method needs no feasible start, terminates in
//! finitely many active-set changes and reports infeasibility.

use nalgebra::{DMatrix, DVector};

/// Outcome of a solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QpStatus {
    /// Optimal within tolerance.
    Solved,
    /// The constraints cannot all hold.
    Infeasible,
    /// H is not positive definite.
    NotConvex,
    /// The iteration cap was reached (not seen in practice).
    MaxIterations,
}

/// Scratch memory and the problem data (sizes fixed at construction).
#[derive(Clone, Debug)]
pub struct DenseQp {
    n: usize,
    /// Hessian H (n x n, symmetric positive definite).
    pub h: DMatrix<f64>,
    /// Linear term c.
    pub c: DVector<f64>,
    /// Constraint rows a_j (one row each; `rows` of them used).
    pub a: DMatrix<f64>,
    /// Right-hand sides b_j.
    pub b: DVector<f64>,
    /// Number of constraint rows in use.
    pub rows: usize,
    /// Solution.
    pub x: DVector<f64>,
    hinv: DMatrix<f64>,
    active: Vec<usize>,
    lambda: Vec<f64>,
    /// Iterations of the last solve.
    pub iterations: usize,
    // Scratch (sized n or n x n) so that a solve allocates nothing.
    chol: Vec<f64>,
    hn: Vec<f64>,
    m: Vec<f64>,
    ap: Vec<f64>,
    hinv_ap: Vec<f64>,
    z: Vec<f64>,
    r: Vec<f64>,
}

/// In-place Cholesky of the k x k row-major matrix `m` (lower factor kept).
pub(crate) fn cholesky_in_place(m: &mut [f64], k: usize) -> bool {
    for j in 0..k {
        let mut d = m[j * k + j];
        for p in 0..j {
            d -= m[j * k + p] * m[j * k + p];
        }
        if d.is_nan() || d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        m[j * k + j] = d;
        for i in j + 1..k {
            let mut v = m[i * k + j];
            for p in 0..j {
                v -= m[i * k + p] * m[j * k + p];
            }
            m[i * k + j] = v / d;
        }
    }
    true
}

/// Solve L L^T x = b in place (L from [`cholesky_in_place`]).
pub(crate) fn cholesky_solve(l: &[f64], k: usize, b: &mut [f64]) {
    for i in 0..k {
        let mut v = b[i];
        for p in 0..i {
            v -= l[i * k + p] * b[p];
        }
        b[i] = v / l[i * k + i];
    }
    for i in (0..k).rev() {
        let mut v = b[i];
        for p in i + 1..k {
            v -= l[p * k + i] * b[p];
        }
        b[i] = v / l[i * k + i];
    }
}

impl DenseQp {
    /// Scratch for n variables and up to `max_rows` constraints.
    pub fn new(n: usize, max_rows: usize) -> Self {
        Self {
            n,
            h: DMatrix::zeros(n, n),
            c: DVector::zeros(n),
            a: DMatrix::zeros(max_rows, n),
            b: DVector::zeros(max_rows),
            rows: 0,
            x: DVector::zeros(n),
            hinv: DMatrix::zeros(n, n),
            active: Vec::with_capacity(n + 1),
            lambda: Vec::with_capacity(n + 1),
            iterations: 0,
            chol: vec![0.0; n * n],
            hn: vec![0.0; n * (n + 1)],
            m: vec![0.0; (n + 1) * (n + 1)],
            ap: vec![0.0; n],
            hinv_ap: vec![0.0; n],
            z: vec![0.0; n],
            r: vec![0.0; n + 1],
        }
    }

    /// Grow the row capacity (keeps nothing).
    pub fn reserve_rows(&mut self, max_rows: usize) {
        if self.a.nrows() < max_rows {
            self.a = DMatrix::zeros(max_rows, self.n);
            self.b = DVector::zeros(max_rows);
        }
    }

    /// Append a constraint row a^T x >= b.
    pub fn push_row(&mut self, a: impl IntoIterator<Item = f64>, b: f64) {
        if self.rows == self.a.nrows() {
            let mut grown = DMatrix::zeros(self.a.nrows() * 2 + 1, self.n);
            grown
                .rows_mut(0, self.rows)
                .copy_from(&self.a.rows(0, self.rows));
            let mut gb = DVector::zeros(grown.nrows());
            gb.rows_mut(0, self.rows)
                .copy_from(&self.b.rows(0, self.rows));
            self.a = grown;
            self.b = gb;
        }
        for (k, v) in a.into_iter().enumerate().take(self.n) {
            self.a[(self.rows, k)] = v;
        }
        self.b[self.rows] = b;
        self.rows += 1;
    }

    fn slack(&self, j: usize) -> f64 {
        self.a
            .row(j)
            .iter()
            .zip(self.x.iter())
            .map(|(a, x)| a * x)
            .sum::<f64>()
            - self.b[j]
    }

    /// Solve; the solution is in `self.x`. `tol` is the feasibility tolerance
    /// on each row (scaled by the row norm). Allocates nothing.
    pub fn solve(&mut self, tol: f64) -> QpStatus {
        let n = self.n;
        // H^-1 through an in-place Cholesky factor.
        for i in 0..n {
            for j in 0..n {
                self.chol[i * n + j] = self.h[(i, j)];
            }
        }
        if !cholesky_in_place(&mut self.chol, n) {
            return QpStatus::NotConvex;
        }
        for j in 0..n {
            for i in 0..n {
                self.z[i] = if i == j { 1.0 } else { 0.0 };
            }
            cholesky_solve(&self.chol, n, &mut self.z);
            for i in 0..n {
                self.hinv[(i, j)] = self.z[i];
            }
        }
        // Unconstrained minimum.
        self.x.gemv(-1.0, &self.hinv, &self.c, 0.0);
        self.active.clear();
        self.lambda.clear();
        self.iterations = 0;
        loop {
            // Most violated constraint (scaled).
            let mut p = None;
            let mut worst = -tol;
            for j in 0..self.rows {
                if self.active.contains(&j) {
                    continue;
                }
                let s = self.slack(j) / self.a.row(j).norm().max(1e-300);
                if s < worst {
                    worst = s;
                    p = Some(j);
                }
            }
            let Some(p) = p else { return QpStatus::Solved };
            let mut lambda_p = 0.0;
            // Add p, dropping blocking active constraints on the way.
            loop {
                self.iterations += 1;
                if self.iterations > 50 * (self.rows + n) + 100 {
                    return QpStatus::MaxIterations;
                }
                for i in 0..n {
                    self.ap[i] = self.a[(p, i)];
                }
                for i in 0..n {
                    self.hinv_ap[i] = (0..n).map(|j| self.hinv[(i, j)] * self.ap[j]).sum();
                }
                let k = self.active.len();
                // r = (N^T Hinv N)^-1 N^T Hinv a_p ; z = Hinv a_p - Hinv N r.
                self.z.copy_from_slice(&self.hinv_ap);
                if k > 0 {
                    // hn = Hinv N (n x k, column c at hn[c * n ..]).
                    for (c, &row) in self.active.iter().enumerate() {
                        for i in 0..n {
                            self.hn[c * n + i] =
                                (0..n).map(|j| self.hinv[(i, j)] * self.a[(row, j)]).sum();
                        }
                    }
                    // m = N^T Hinv N (k x k), r = N^T Hinv a_p.
                    for (c1, &row1) in self.active.iter().enumerate() {
                        for c2 in 0..k {
                            self.m[c1 * k + c2] = (0..n)
                                .map(|i| self.a[(row1, i)] * self.hn[c2 * n + i])
                                .sum();
                        }
                        self.r[c1] = (0..n).map(|i| self.a[(row1, i)] * self.hinv_ap[i]).sum();
                    }
                    if !cholesky_in_place(&mut self.m[..k * k], k) {
                        return QpStatus::Infeasible;
                    }
                    cholesky_solve(&self.m[..k * k], k, &mut self.r[..k]);
                    for c in 0..k {
                        for i in 0..n {
                            self.z[i] -= self.hn[c * n + i] * self.r[c];
                        }
                    }
                }
                // Dual step length: largest t keeping the active multipliers >= 0.
                let mut t1 = f64::INFINITY;
                let mut block = None;
                for i in 0..k {
                    if self.r[i] > 1e-14 {
                        let t = self.lambda[i] / self.r[i];
                        if t < t1 {
                            t1 = t;
                            block = Some(i);
                        }
                    }
                }
                let za: f64 = (0..n).map(|i| self.z[i] * self.ap[i]).sum();
                let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
                let scale = norm(&self.ap) * norm(&self.hinv_ap);
                let dependent = za <= 1e-12 * scale.max(1e-300);
                let t2 = if dependent {
                    f64::INFINITY
                } else {
                    -self.slack(p) / za
                };
                let t = t1.min(t2);
                if !t.is_finite() {
                    return QpStatus::Infeasible;
                }
                if !dependent {
                    for i in 0..n {
                        self.x[i] += t * self.z[i];
                    }
                }
                for i in 0..k {
                    self.lambda[i] -= t * self.r[i];
                }
                lambda_p += t;
                if t2 <= t1 {
                    self.active.push(p);
                    self.lambda.push(lambda_p);
                    break;
                }
                // Drop the blocking constraint and try again with p.
                let i = block.expect("t1 finite implies a blocking constraint");
                self.active.remove(i);
                self.lambda.remove(i);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Lcg;

    #[test]
    fn box_constrained_least_squares() {
        // min (x0 - 2)^2 + (x1 + 3)^2, -1 <= x <= 1 -> x = (1, -1).
        let mut qp = DenseQp::new(2, 4);
        qp.h = DMatrix::from_diagonal_element(2, 2, 2.0);
        qp.c = DVector::from_vec(vec![-4.0, 6.0]);
        qp.push_row([1.0, 0.0], -1.0);
        qp.push_row([-1.0, 0.0], -1.0);
        qp.push_row([0.0, 1.0], -1.0);
        qp.push_row([0.0, -1.0], -1.0);
        assert_eq!(qp.solve(1e-12), QpStatus::Solved);
        assert!((qp.x[0] - 1.0).abs() < 1e-12 && (qp.x[1] + 1.0).abs() < 1e-12);
    }

    #[test]
    fn infeasible_is_reported() {
        let mut qp = DenseQp::new(1, 2);
        qp.h = DMatrix::from_element(1, 1, 1.0);
        qp.push_row([1.0], 1.0);
        qp.push_row([-1.0], 0.0); // x >= 1 and x <= 0
        assert_eq!(qp.solve(1e-12), QpStatus::Infeasible);
    }

    /// KKT conditions on random problems: feasibility, stationarity with
    /// nonnegative multipliers (found by NNLS-free check: the solution beats
    /// every feasible random perturbation).
    #[test]
    fn random_problems_satisfy_optimality() {
        let mut rng = Lcg::new(5);
        for _ in 0..300 {
            let n = 7;
            let m = 3 + (rng.next_u64() % 15) as usize;
            let mut qp = DenseQp::new(n, m);
            let g = DMatrix::from_fn(n, n, |_, _| rng.uniform(-1.0, 1.0));
            qp.h = g.transpose() * &g + DMatrix::identity(n, n) * 0.1;
            qp.c = DVector::from_fn(n, |_, _| rng.uniform(-1.0, 1.0));
            for _ in 0..m {
                let row: Vec<f64> = (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect();
                // Keep x = 0 strictly feasible so the problem is feasible.
                qp.push_row(row, rng.uniform(-1.0, -0.01));
            }
            assert_eq!(qp.solve(1e-12), QpStatus::Solved);
            let x = qp.x.clone();
            let f = |x: &DVector<f64>| 0.5 * x.dot(&(&qp.h * x)) + qp.c.dot(x);
            for j in 0..m {
                assert!(qp.slack(j) >= -1e-9, "row {j} violated by {}", qp.slack(j));
            }
            // KKT: H x + c = sum over active rows of lambda_j a_j, lambda >= 0,
            // active rows tight.
            let mut grad = &qp.h * &x + &qp.c;
            for (j, l) in qp.active.iter().zip(&qp.lambda) {
                assert!(*l >= -1e-12, "negative multiplier {l}");
                assert!(qp.slack(*j).abs() < 1e-9, "active row {j} not tight");
                grad -= qp.a.row(*j).transpose() * *l;
            }
            assert!(grad.amax() < 1e-9, "stationarity residual {}", grad.amax());
            // And no feasible point on a segment towards random feasible
            // points does better.
            let fx = f(&x);
            for _ in 0..50 {
                let y = DVector::from_fn(n, |_, _| rng.uniform(-0.05, 0.05));
                let feasible = (0..m).all(|j| qp.a.row(j).transpose().dot(&y) - qp.b[j] >= 0.0);
                if feasible {
                    for s in [1e-3, 1e-2, 0.1, 0.5] {
                        let z = &x + (&y - &x) * s;
                        assert!(f(&z) >= fx - 1e-10, "improved by {}", fx - f(&z));
                    }
                }
            }
        }
    }
}
