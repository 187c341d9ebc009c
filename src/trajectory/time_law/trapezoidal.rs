//! The trapezoidal velocity profile, one rest-to-rest stroke of s from 0 to
//! 1: constant acceleration a for t_a, cruise at v = a t_a, constant
//! deceleration for t_a; triangular (no cruise) when the cruise speed is not
//! reached. s_ddot jumps at the four switching times (s_dot is continuous).

/// Trapezoidal velocity profile of s over [0, T].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trapezoidal {
    /// Acceleration time t_a [s].
    accel_time: f64,
    /// Stroke time T [s].
    duration: f64,
    /// Acceleration a [1/s^2].
    accel: f64,
}

impl Trapezoidal {
    /// A stroke of `duration` [s] that cruises for `cruise_fraction` of it
    /// (in [0, 1); 0 is the triangular profile); `None` out of range.
    pub fn with_cruise_fraction(duration: f64, cruise_fraction: f64) -> Option<Self> {
        if !(duration.is_finite() && duration > 0.0 && (0.0..1.0).contains(&cruise_fraction)) {
            return None;
        }
        // Area v (T - t_a) = 1 with v = a t_a.
        let accel_time = 0.5 * duration * (1.0 - cruise_fraction);
        let v = 1.0 / (duration - accel_time);
        Self::checked(accel_time, duration, v / accel_time)
    }

    /// The fastest stroke with |s_dot| <= `max_velocity` [1/s] and
    /// |s_ddot| <= `max_acceleration` [1/s^2] (both finite and > 0; a path
    /// of length L [m] and limits v, a along it give v / L and a / L).
    pub fn with_limits(max_velocity: f64, max_acceleration: f64) -> Option<Self> {
        let ok = |x: f64| x.is_finite() && x > 0.0;
        if !(ok(max_velocity) && ok(max_acceleration)) {
            return None;
        }
        let (v, a) = (max_velocity, max_acceleration);
        if v * v / a >= 1.0 {
            // Triangular: a t_a^2 = 1.
            let accel_time = (1.0 / a).sqrt();
            Self::checked(accel_time, 2.0 * accel_time, a)
        } else {
            let accel_time = v / a;
            Self::checked(accel_time, accel_time + 1.0 / v, a)
        }
    }

    fn checked(accel_time: f64, duration: f64, accel: f64) -> Option<Self> {
        let ok = |x: f64| x.is_finite() && x > 0.0;
        (ok(accel_time) && ok(duration) && ok(accel)).then_some(Self {
            accel_time,
            duration,
            accel,
        })
    }

    /// Stroke time T [s].
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Acceleration time t_a [s] (each of the two ramps).
    pub fn accel_time(&self) -> f64 {
        self.accel_time
    }

    /// Peak s_dot [1/s].
    pub fn peak_velocity(&self) -> f64 {
        self.accel * self.accel_time
    }

    /// |s_ddot| on the ramps [1/s^2].
    pub fn acceleration(&self) -> f64 {
        self.accel
    }

    /// (s, s_dot [1/s], s_ddot [1/s^2]) at time `t` [s] (any real t): at
    /// rest at s = 0 before the stroke and at s = 1 after it.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let (ta, big_t, a) = (self.accel_time, self.duration, self.accel);
        let v = a * ta;
        if t.is_nan() || t <= 0.0 {
            (0.0, 0.0, 0.0)
        } else if t < ta {
            (0.5 * a * t * t, a * t, a)
        } else if t <= big_t - ta {
            (0.5 * a * ta * ta + v * (t - ta), v, 0.0)
        } else if t < big_t {
            let r = big_t - t;
            (1.0 - 0.5 * a * r * r, a * r, -a)
        } else {
            (1.0, 0.0, 0.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_derivatives(law: &Trapezoidal) {
        let h = 1e-7;
        let big_t = law.duration();
        let switches = [0.0, law.accel_time(), big_t - law.accel_time(), big_t];
        for k in 0..2000 {
            let t = -0.1 * big_t + 1.2 * big_t * (k as f64 + 0.37) / 2000.0;
            if switches.iter().any(|w| (t - w).abs() < 2.0 * h) {
                continue;
            }
            let (_, v, a) = law.eval(t);
            let fd_v = (law.eval(t + h).0 - law.eval(t - h).0) / (2.0 * h);
            let fd_a = (law.eval(t + h).1 - law.eval(t - h).1) / (2.0 * h);
            assert!((v - fd_v).abs() < 1e-7 * (1.0 + v.abs()), "{t}: {v} {fd_v}");
            assert!((a - fd_a).abs() < 1e-6 * (1.0 + a.abs()), "{t}: {a} {fd_a}");
        }
        // Position and velocity continuous at the switches, rest at the ends.
        for w in switches {
            let (b, c) = (law.eval(w - 1e-12), law.eval(w + 1e-12));
            assert!((b.0 - c.0).abs() < 1e-9 && (b.1 - c.1).abs() < 1e-9, "{w}");
        }
        assert_eq!(law.eval(big_t), (1.0, 0.0, 0.0));
        assert_eq!(law.eval(0.0), (0.0, 0.0, 0.0));
    }

    #[test]
    fn cruise_fraction_profile() {
        let law = Trapezoidal::with_cruise_fraction(5.0, 0.6).unwrap();
        assert!((law.accel_time() - 1.0).abs() < 1e-15);
        // Cruise speed 1 / (T - t_a) = 1/4 over 3 s of the 5.
        assert!((law.peak_velocity() - 0.25).abs() < 1e-15);
        let (s, v, a) = law.eval(2.5);
        assert!((s - 0.5).abs() < 1e-15 && (v - 0.25).abs() < 1e-15 && a == 0.0);
        check_derivatives(&law);
        let tri = Trapezoidal::with_cruise_fraction(2.0, 0.0).unwrap();
        assert!((tri.peak_velocity() - 1.0).abs() < 1e-15);
        check_derivatives(&tri);
    }

    #[test]
    fn limits_profile_meets_the_limits() {
        // Trapezoid: v^2 / a = 0.25 < 1.
        let law = Trapezoidal::with_limits(0.5, 1.0).unwrap();
        assert!((law.duration() - 2.5).abs() < 1e-15);
        assert!((law.peak_velocity() - 0.5).abs() < 1e-15);
        check_derivatives(&law);
        // Triangle: the cruise speed 2 is never reached.
        let law = Trapezoidal::with_limits(2.0, 1.0).unwrap();
        assert!((law.duration() - 2.0).abs() < 1e-15);
        assert!(law.peak_velocity() <= 2.0);
        check_derivatives(&law);
        for (v_max, a_max) in [(0.5, 1.0), (2.0, 1.0), (0.1, 7.0)] {
            let law = Trapezoidal::with_limits(v_max, a_max).unwrap();
            for k in 0..=1000 {
                let (s, v, a) = law.eval(law.duration() * k as f64 / 1000.0);
                assert!((0.0..=1.0).contains(&s) && v >= 0.0);
                assert!(v <= v_max * (1.0 + 1e-15) && a.abs() <= a_max, "{v} {a}");
            }
        }
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(Trapezoidal::with_cruise_fraction(1.0, 1.0).is_none());
        assert!(Trapezoidal::with_cruise_fraction(1.0, -0.1).is_none());
        assert!(Trapezoidal::with_cruise_fraction(0.0, 0.5).is_none());
        assert!(Trapezoidal::with_cruise_fraction(f64::NAN, 0.5).is_none());
        assert!(Trapezoidal::with_limits(0.0, 1.0).is_none());
        assert!(Trapezoidal::with_limits(1.0, f64::INFINITY).is_none());
        assert!(Trapezoidal::with_limits(f64::NAN, 1.0).is_none());
    }
}
