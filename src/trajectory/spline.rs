//! Natural cubic splines through knots (s_i, y_i), y vector-valued: C2, with
//! value, first and second derivative in closed form (de Boor 1978, ch. IV;
//! the tridiagonal system for the knot second derivatives M_i with
//! M_0 = M_N = 0, solved by the Thomas algorithm).

/// Errors when building a spline.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum SplineError {
    /// Fewer than two knots.
    #[error("a spline needs at least two knots, got {got}")]
    TooFewKnots {
        /// Knots given.
        got: usize,
    },
    /// Knot parameters not strictly increasing (coincident waypoints).
    #[error("knot {index} does not follow the previous one (coincident waypoints)")]
    NotIncreasing {
        /// Index of the knot.
        index: usize,
    },
    /// A value is NaN or infinite, or rows of different lengths.
    #[error("knot {index} is not finite or has the wrong length")]
    BadValue {
        /// Index of the knot.
        index: usize,
    },
}

/// A natural cubic spline y(s), s in [s_0, s_N], y in R^d.
#[derive(Clone, Debug, PartialEq)]
pub struct CubicSpline {
    s: Vec<f64>,
    /// Knot values, row-major knots x d.
    y: Vec<f64>,
    /// Knot second derivatives, row-major knots x d.
    m: Vec<f64>,
    dim: usize,
}

impl CubicSpline {
    /// The natural spline through `(s[i], values[i])`.
    pub fn natural(s: &[f64], values: &[&[f64]]) -> Result<Self, SplineError> {
        let n = s.len();
        if n < 2 || values.len() != n {
            return Err(SplineError::TooFewKnots {
                got: n.min(values.len()),
            });
        }
        let dim = values[0].len();
        for i in 0..n {
            if !s[i].is_finite()
                || values[i].len() != dim
                || !values[i].iter().all(|v| v.is_finite())
            {
                return Err(SplineError::BadValue { index: i });
            }
            if i > 0 && s[i] <= s[i - 1] {
                return Err(SplineError::NotIncreasing { index: i });
            }
        }
        let mut y = Vec::with_capacity(n * dim);
        for v in values {
            y.extend_from_slice(v);
        }
        let mut m = vec![0.0; n * dim];
        if n > 2 {
            // Interior equations i = 1..n-1:
            // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = r_i.
            let k = n - 2;
            let mut c_prime = vec![0.0; k];
            let mut d_prime = vec![0.0; k * dim];
            for row in 0..k {
                let i = row + 1;
                let (h0, h1) = (s[i] - s[i - 1], s[i + 1] - s[i]);
                let b = 2.0 * (h0 + h1);
                let a = if row == 0 { 0.0 } else { h0 };
                let denom = b - a * if row == 0 { 0.0 } else { c_prime[row - 1] };
                c_prime[row] = h1 / denom;
                for d in 0..dim {
                    let r = 6.0
                        * ((y[(i + 1) * dim + d] - y[i * dim + d]) / h1
                            - (y[i * dim + d] - y[(i - 1) * dim + d]) / h0);
                    let prev = if row == 0 {
                        0.0
                    } else {
                        d_prime[(row - 1) * dim + d]
                    };
                    d_prime[row * dim + d] = (r - a * prev) / denom;
                }
            }
            for row in (0..k).rev() {
                for d in 0..dim {
                    let next = if row + 1 < k {
                        m[(row + 2) * dim + d]
                    } else {
                        0.0
                    };
                    m[(row + 1) * dim + d] = d_prime[row * dim + d] - c_prime[row] * next;
                }
            }
        }
        Ok(Self {
            s: s.to_vec(),
            y,
            m,
            dim,
        })
    }

    /// Dimension d of the values.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Knot parameters.
    pub fn knots(&self) -> &[f64] {
        &self.s
    }

    /// The piece containing `s` (clamped to the ends).
    pub fn piece(&self, s: f64) -> usize {
        let last = self.s.len() - 2;
        self.s
            .partition_point(|x| *x <= s)
            .saturating_sub(1)
            .min(last)
    }

    /// y(s), y'(s), y''(s) into the three slices (length d), s clamped to
    /// [s_0, s_N].
    pub fn eval_into(&self, s: f64, y: &mut [f64], dy: &mut [f64], ddy: &mut [f64]) {
        let s = s.clamp(self.s[0], self.s[self.s.len() - 1]);
        self.eval_piece_into(self.piece(s), s, y, dy, ddy);
    }

    /// The piece containing `s` searched from `from` (a previous answer):
    /// the same index as [`CubicSpline::piece`], in O(1) steps for a slowly
    /// moving `s` (samples in path order).
    pub fn piece_from(&self, from: usize, s: f64) -> usize {
        let last = self.s.len() - 2;
        let mut i = from.min(last);
        while i > 0 && self.s[i] > s {
            i -= 1;
        }
        while i < last && self.s[i + 1] <= s {
            i += 1;
        }
        i
    }

    /// y(s) alone of the cubic of piece `i` (the value of
    /// [`CubicSpline::eval_piece_into`], bit for bit).
    pub fn value_piece_into(&self, i: usize, s: f64, y: &mut [f64]) {
        let h = self.s[i + 1] - self.s[i];
        let (a, b) = ((self.s[i + 1] - s) / h, (s - self.s[i]) / h);
        let dim = self.dim;
        let (y0, y1) = (
            &self.y[i * dim..(i + 1) * dim],
            &self.y[(i + 1) * dim..(i + 2) * dim],
        );
        let (m0, m1) = (
            &self.m[i * dim..(i + 1) * dim],
            &self.m[(i + 1) * dim..(i + 2) * dim],
        );
        for d in 0..dim {
            y[d] = a * y0[d]
                + b * y1[d]
                + ((a * a * a - a) * m0[d] + (b * b * b - b) * m1[d]) * h * h / 6.0;
        }
    }

    /// The power-basis coefficients of every piece, piece-major then by
    /// dimension: y = c0 + c1 t + c2 t^2 + c3 t^3 in t = s - s_i, the cubic
    /// of [`CubicSpline::eval_piece_into`] (to rounding), for
    /// [`eval_power`] (no division per evaluation).
    pub fn power_basis(&self) -> Vec<[f64; 4]> {
        let dim = self.dim;
        let mut c = Vec::with_capacity((self.s.len() - 1) * dim);
        for i in 0..self.s.len() - 1 {
            let h = self.s[i + 1] - self.s[i];
            for d in 0..dim {
                let (y0, y1) = (self.y[i * dim + d], self.y[(i + 1) * dim + d]);
                let (m0, m1) = (self.m[i * dim + d], self.m[(i + 1) * dim + d]);
                c.push([
                    y0,
                    (y1 - y0) / h - h * (2.0 * m0 + m1) / 6.0,
                    0.5 * m0,
                    (m1 - m0) / (6.0 * h),
                ]);
            }
        }
        c
    }

    /// y(s), y'(s), y''(s) of the cubic of piece `i` (knots i and i + 1,
    /// `i` < knots - 1), at any `s`: checks continuity at a knot from both
    /// sides.
    pub fn eval_piece_into(
        &self,
        i: usize,
        s: f64,
        y: &mut [f64],
        dy: &mut [f64],
        ddy: &mut [f64],
    ) {
        let h = self.s[i + 1] - self.s[i];
        let (a, b) = ((self.s[i + 1] - s) / h, (s - self.s[i]) / h);
        let dim = self.dim;
        for d in 0..dim {
            let (y0, y1) = (self.y[i * dim + d], self.y[(i + 1) * dim + d]);
            let (m0, m1) = (self.m[i * dim + d], self.m[(i + 1) * dim + d]);
            y[d] = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
            dy[d] = (y1 - y0) / h - (3.0 * a * a - 1.0) / 6.0 * h * m0
                + (3.0 * b * b - 1.0) / 6.0 * h * m1;
            ddy[d] = a * m0 + b * m1;
        }
    }
}

/// (y, y', y'') at t = s - s_i [same unit as s] of one power-basis cubic
/// [c0, c1, c2, c3] (one piece and dimension of
/// [`CubicSpline::power_basis`]).
#[inline]
pub(crate) fn eval_power(c: &[f64; 4], t: f64) -> (f64, f64, f64) {
    (
        c[0] + t * (c[1] + t * (c[2] + t * c[3])),
        c[1] + t * (2.0 * c[2] + 3.0 * c[3] * t),
        2.0 * c[2] + 6.0 * c[3] * t,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> CubicSpline {
        let s = [0.0, 0.3, 0.5, 1.2, 2.0];
        let ys: Vec<[f64; 2]> = vec![[0.0, 1.0], [1.0, -1.0], [0.5, 0.0], [2.0, 3.0], [1.0, 1.0]];
        let refs: Vec<&[f64]> = ys.iter().map(|v| v.as_slice()).collect();
        CubicSpline::natural(&s, &refs).unwrap()
    }

    #[test]
    fn interpolates_and_is_c2_at_the_knots() {
        let sp = sample();
        let (mut y, mut dy, mut ddy) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let (mut y2, mut dy2, mut ddy2) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let expect = [[0.0, 1.0], [1.0, -1.0], [0.5, 0.0], [2.0, 3.0], [1.0, 1.0]];
        for (k, &s) in sp.knots().to_vec().iter().enumerate() {
            sp.eval_into(s, &mut y, &mut dy, &mut ddy);
            assert!((y[0] - expect[k][0]).abs() < 1e-14 && (y[1] - expect[k][1]).abs() < 1e-14);
            if k > 0 && k < 4 {
                let e = 1e-12;
                sp.eval_into(s - e, &mut y, &mut dy, &mut ddy);
                sp.eval_into(s + e, &mut y2, &mut dy2, &mut ddy2);
                for d in 0..2 {
                    assert!((y[d] - y2[d]).abs() < 1e-8);
                    assert!((dy[d] - dy2[d]).abs() < 1e-7, "C1 at knot {k}");
                    assert!((ddy[d] - ddy2[d]).abs() < 1e-6, "C2 at knot {k}");
                }
            }
        }
        // Natural ends.
        sp.eval_into(0.0, &mut y, &mut dy, &mut ddy);
        assert!(ddy[0].abs() < 1e-14 && ddy[1].abs() < 1e-14);
        sp.eval_into(2.0, &mut y, &mut dy, &mut ddy);
        assert!(ddy[0].abs() < 1e-14 && ddy[1].abs() < 1e-14);
    }

    #[test]
    fn derivatives_match_central_differences() {
        let sp = sample();
        let h = 1e-6;
        let (mut y, mut dy, mut ddy) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let (mut yp, mut dyp, mut t) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let (mut ym, mut dym) = ([0.0; 2], [0.0; 2]);
        for k in 1..100 {
            let s = 0.0197 * k as f64 + 1e-4;
            sp.eval_into(s, &mut y, &mut dy, &mut ddy);
            sp.eval_into(s + h, &mut yp, &mut dyp, &mut t);
            sp.eval_into(s - h, &mut ym, &mut dym, &mut t);
            for d in 0..2 {
                assert!((dy[d] - (yp[d] - ym[d]) / (2.0 * h)).abs() < 1e-7);
                assert!((ddy[d] - (dyp[d] - dym[d]) / (2.0 * h)).abs() < 1e-6);
            }
        }
    }

    /// A straight line is reproduced exactly (closed form check).
    #[test]
    fn reproduces_lines_exactly() {
        let s: Vec<f64> = (0..7).map(|i| i as f64 * 0.5).collect();
        let ys: Vec<[f64; 1]> = s.iter().map(|x| [3.0 * x - 1.0]).collect();
        let refs: Vec<&[f64]> = ys.iter().map(|v| v.as_slice()).collect();
        let sp = CubicSpline::natural(&s, &refs).unwrap();
        let (mut y, mut dy, mut ddy) = ([0.0], [0.0], [0.0]);
        for k in 0..30 {
            let x = 0.1 * k as f64;
            sp.eval_into(x, &mut y, &mut dy, &mut ddy);
            assert!((y[0] - (3.0 * x - 1.0)).abs() < 1e-13);
            assert!((dy[0] - 3.0).abs() < 1e-12 && ddy[0].abs() < 1e-12);
        }
    }

    /// The cursor search and the value-only evaluation agree with the
    /// binary search and the full evaluation, bit for bit, moving both ways.
    #[test]
    fn cursor_search_and_value_match_the_full_evaluation() {
        let sp = sample();
        let (mut y, mut dy, mut ddy, mut v) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let mut piece = 0;
        let xs = (0..400).map(|k| -0.1 + 0.006 * k as f64);
        for x in xs
            .clone()
            .chain(xs.rev())
            .chain([0.3, 1.2, 2.0, 0.0, 5.0, -1.0])
        {
            piece = sp.piece_from(piece, x);
            assert_eq!(piece, sp.piece(x), "at s = {x}");
            let xc = x.clamp(0.0, 2.0);
            sp.eval_piece_into(piece, xc, &mut y, &mut dy, &mut ddy);
            sp.value_piece_into(piece, xc, &mut v);
            assert_eq!(y, v);
        }
    }

    /// The power basis against the piecewise form, over every piece and
    /// past its ends (relative 1e-13).
    #[test]
    fn power_basis_matches_the_piecewise_form() {
        let sp = sample();
        let c = sp.power_basis();
        let (mut y, mut dy, mut ddy) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let (mut yp, mut dyp, mut ddyp) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let knots = sp.knots().to_vec();
        for (i, w) in knots.windows(2).enumerate() {
            for k in 0..=20 {
                let s = w[0] + (w[1] - w[0]) * (k as f64 / 16.0 - 0.1);
                sp.eval_piece_into(i, s, &mut y, &mut dy, &mut ddy);
                for d in 0..2 {
                    (yp[d], dyp[d], ddyp[d]) = eval_power(&c[2 * i + d], s - w[0]);
                    for (a, b) in [(y[d], yp[d]), (dy[d], dyp[d]), (ddy[d], ddyp[d])] {
                        assert!(
                            (a - b).abs() <= 1e-13 * (1.0 + a.abs()),
                            "piece {i} at {s}: {a} {b}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn rejects_coincident_knots() {
        let v: [&[f64]; 2] = [&[0.0], &[1.0]];
        assert_eq!(
            CubicSpline::natural(&[0.0, 0.0], &v),
            Err(SplineError::NotIncreasing { index: 1 })
        );
    }
}
