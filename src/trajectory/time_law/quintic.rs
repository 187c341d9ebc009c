//! The one-shot rest-to-rest quintic: s(t) = 10 tau^3 - 15 tau^4 + 6 tau^5,
//! tau = t / T, from rest at s = 0 (t <= 0) to rest at s = 1 (t >= T), with
//! zero velocity and acceleration at both ends (the minimum-jerk profile,
//! Flash & Hogan 1985).

/// Rest-to-rest quintic over a stroke of `duration` [s].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quintic {
    duration: f64,
}

impl Quintic {
    /// A stroke of `duration` [s]; `None` unless it is finite and > 0.
    pub fn new(duration: f64) -> Option<Self> {
        (duration.is_finite() && duration > 0.0).then_some(Self { duration })
    }

    /// Stroke time T [s].
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// (s, s_dot [1/s], s_ddot [1/s^2]) at time `t` [s] (any real t).
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let big_t = self.duration;
        if t.is_nan() || t <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        if t >= big_t {
            return (1.0, 0.0, 0.0);
        }
        let tau = t / big_t;
        let t2 = tau * tau;
        let s = t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2);
        let ds = 30.0 * t2 * (1.0 - 2.0 * tau + t2) / big_t;
        let dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (big_t * big_t);
        (s, ds, dds)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rests_at_both_ends_and_peaks_mid_stroke() {
        let law = Quintic::new(4.0).unwrap();
        assert_eq!(law.eval(-1.0), (0.0, 0.0, 0.0));
        assert_eq!(law.eval(0.0), (0.0, 0.0, 0.0));
        assert_eq!(law.eval(4.0), (1.0, 0.0, 0.0));
        assert_eq!(law.eval(9.0), (1.0, 0.0, 0.0));
        let (s, v, a) = law.eval(2.0);
        assert!((s - 0.5).abs() < 1e-15 && (v - 15.0 / 8.0 / 4.0).abs() < 1e-15);
        assert!(a.abs() < 1e-15);
        // Continuous to the acceleration at the ends.
        for t in [0.0, 4.0] {
            let (b, c) = (law.eval(t - 1e-9), law.eval(t + 1e-9));
            assert!((b.0 - c.0).abs() < 1e-12 && (b.1 - c.1).abs() < 1e-12);
            assert!((b.2 - c.2).abs() < 1e-7);
        }
    }

    #[test]
    fn derivatives_match_central_differences() {
        let law = Quintic::new(3.0).unwrap();
        let h = 1e-6;
        for k in 0..500 {
            let t = -0.5 + 0.00811 * k as f64;
            let (_, v, a) = law.eval(t);
            let fd_v = (law.eval(t + h).0 - law.eval(t - h).0) / (2.0 * h);
            let fd_a = (law.eval(t + h).1 - law.eval(t - h).1) / (2.0 * h);
            assert!((v - fd_v).abs() < 1e-8, "{t}");
            assert!((a - fd_a).abs() < 1e-7, "{t}");
        }
    }

    #[test]
    fn rejects_bad_durations() {
        for d in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(Quintic::new(d).is_none());
        }
    }
}
