//! Time laws s(t): the periodic quintic of the study (here), and the
//! one-shot rest-to-rest quintic and trapezoidal profile (one file each),
//! behind the [`TimeLaw`] enum; each gives s, s_dot and s_ddot in closed
//! form.

mod quintic;
mod trapezoidal;

pub use quintic::Quintic;
pub use trapezoidal::Trapezoidal;

/// A time law s(t), s in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TimeLaw {
    /// Back and forth forever (the study's default).
    QuinticPeriodic(QuinticPeriodic),
    /// One rest-to-rest stroke, minimum jerk.
    Quintic(Quintic),
    /// One rest-to-rest stroke, trapezoidal velocity.
    Trapezoidal(Trapezoidal),
}

impl TimeLaw {
    /// (s, s_dot [1/s], s_ddot [1/s^2]) at time `t` [s] (any real t).
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        match self {
            TimeLaw::QuinticPeriodic(l) => l.eval(t),
            TimeLaw::Quintic(l) => l.eval(t),
            TimeLaw::Trapezoidal(l) => l.eval(t),
        }
    }

    /// The time of one stroke from s = 0 to s = 1 [s] (the periodic law's
    /// half period T; a one-shot law's duration, its stroke starting at
    /// t = 0).
    pub fn half_period(&self) -> f64 {
        match self {
            TimeLaw::QuinticPeriodic(l) => l.half_period(),
            TimeLaw::Quintic(l) => l.duration(),
            TimeLaw::Trapezoidal(l) => l.duration(),
        }
    }
}

impl From<QuinticPeriodic> for TimeLaw {
    fn from(law: QuinticPeriodic) -> Self {
        TimeLaw::QuinticPeriodic(law)
    }
}

/// s(t) = 10 tau^3 - 15 tau^4 + 6 tau^5, tau = t / T on [0, T]; then
/// s(t + T) = 1 - s(t) (the way back) and s(t + 2T) = s(t).
///
/// Zero velocity and acceleration at every turn, so the motion is C2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuinticPeriodic {
    /// Half period T [s]: the time of one stroke.
    half_period: f64,
}

impl QuinticPeriodic {
    /// A time law with half period `half_period` [s]; `None` unless it is
    /// finite and > 0.
    pub fn new(half_period: f64) -> Option<Self> {
        (half_period.is_finite() && half_period > 0.0).then_some(Self { half_period })
    }

    /// Half period T [s].
    pub fn half_period(&self) -> f64 {
        self.half_period
    }

    /// (s, s_dot [1/s], s_ddot [1/s^2]) at time `t` [s] (any real t).
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let big_t = self.half_period;
        let period = 2.0 * big_t;
        let u = t.rem_euclid(period);
        let (tau, sign, offset) = if u < big_t {
            (u / big_t, 1.0, 0.0)
        } else {
            ((u - big_t) / big_t, -1.0, 1.0)
        };
        let tau = tau.clamp(0.0, 1.0);
        let t2 = tau * tau;
        let t3 = t2 * tau;
        let s = t3 * (10.0 - 15.0 * tau + 6.0 * t2);
        let ds = 30.0 * t2 * (1.0 - 2.0 * tau + t2) / big_t;
        let dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (big_t * big_t);
        (offset + sign * s, sign * ds, sign * dds)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn boundary_conditions() {
        let law = QuinticPeriodic::new(20.0).unwrap();
        let (s0, v0, a0) = law.eval(0.0);
        let (s1, v1, a1) = law.eval(20.0);
        let (s2, v2, a2) = law.eval(40.0);
        assert_eq!((s0, v0, a0), (0.0, 0.0, 0.0));
        assert_relative_eq!(s1, 1.0, epsilon = 1e-15);
        assert_relative_eq!(v1, 0.0, epsilon = 1e-15);
        assert_relative_eq!(a1, 0.0, epsilon = 1e-15);
        assert_relative_eq!(s2, 0.0, epsilon = 1e-15);
        assert_relative_eq!(v2, 0.0, epsilon = 1e-15);
        assert_relative_eq!(a2, 0.0, epsilon = 1e-15);
        // Middle of the stroke: s = 1/2 with peak speed 15/(8T).
        let (sm, vm, am) = law.eval(10.0);
        assert_relative_eq!(sm, 0.5, epsilon = 1e-15);
        assert_relative_eq!(vm, 15.0 / 8.0 / 20.0, epsilon = 1e-15);
        assert_relative_eq!(am, 0.0, epsilon = 1e-15);
    }

    #[test]
    fn symmetry_and_periodicity() {
        let law = QuinticPeriodic::new(3.0).unwrap();
        for k in 0..100 {
            let t = 0.061 * k as f64;
            let (s, v, a) = law.eval(t);
            let (sb, vb, ab) = law.eval(t + 3.0);
            let (sp, vp, ap) = law.eval(t + 6.0);
            assert_relative_eq!(sb, 1.0 - s, epsilon = 1e-12);
            assert_relative_eq!(vb, -v, epsilon = 1e-12);
            assert_relative_eq!(ab, -a, epsilon = 1e-12);
            assert_relative_eq!(sp, s, epsilon = 1e-12);
            assert_relative_eq!(vp, v, epsilon = 1e-12);
            assert_relative_eq!(ap, a, epsilon = 1e-12);
        }
    }

    #[test]
    fn derivatives_match_central_differences() {
        let law = QuinticPeriodic::new(20.0).unwrap();
        let h = 1e-5;
        for k in 0..400 {
            let t = -5.0 + 0.2137 * k as f64;
            let (_, v, a) = law.eval(t);
            let fd_v = (law.eval(t + h).0 - law.eval(t - h).0) / (2.0 * h);
            let fd_a = (law.eval(t + h).1 - law.eval(t - h).1) / (2.0 * h);
            assert_relative_eq!(v, fd_v, epsilon = 1e-9);
            assert_relative_eq!(a, fd_a, epsilon = 1e-9);
        }
    }

    #[test]
    fn continuous_to_second_derivative_at_turns() {
        let law = QuinticPeriodic::new(20.0).unwrap();
        for turn in [20.0, 40.0, 60.0] {
            let e = 1e-9;
            let (a, b) = (law.eval(turn - e), law.eval(turn + e));
            assert!(
                (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12 && (a.2 - b.2).abs() < 1e-9
            );
        }
    }

    #[test]
    fn rejects_bad_half_periods() {
        assert!(QuinticPeriodic::new(0.0).is_none());
        assert!(QuinticPeriodic::new(-1.0).is_none());
        assert!(QuinticPeriodic::new(f64::NAN).is_none());
        assert!(QuinticPeriodic::new(f64::INFINITY).is_none());
    }
}
