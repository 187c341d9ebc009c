//! Time parameterization of a waypoint path: rest-to-rest trapezoidal
//! velocity profiles, one per segment, within every joint's velocity and
//! acceleration limits. Each segment is traversed exactly along its straight
//! joint-space line, so the motion's certificate (per segment) covers the
//! timed trajectory.

/// Joint limits used by the timing.
#[derive(Clone, Debug, PartialEq)]
pub struct TimingLimits {
    /// Velocity limit per joint [rad/s or m/s] (finite, > 0).
    pub velocity: Vec<f64>,
    /// Acceleration limit per joint [rad/s^2 or m/s^2] (finite, > 0).
    pub acceleration: Vec<f64>,
}

/// One segment's trapezoidal profile of the path parameter s in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
struct Profile {
    /// Start time [s].
    t0: f64,
    /// Acceleration phase length [s].
    t_acc: f64,
    /// Cruise phase length [s].
    t_cruise: f64,
    /// Peak ds/dt [1/s].
    v: f64,
    /// d2s/dt2 in the ramps [1/s^2].
    a: f64,
}

impl Profile {
    fn duration(&self) -> f64 {
        2.0 * self.t_acc + self.t_cruise
    }

    /// (s, ds/dt, d2s/dt2) at time t - t0 = tau in [0, duration].
    fn at(&self, tau: f64) -> (f64, f64, f64) {
        let (ta, tc, v, a) = (self.t_acc, self.t_cruise, self.v, self.a);
        let tau = tau.clamp(0.0, self.duration());
        if tau < ta {
            (0.5 * a * tau * tau, a * tau, a)
        } else if tau < ta + tc {
            (0.5 * a * ta * ta + v * (tau - ta), v, 0.0)
        } else {
            let r = self.duration() - tau;
            (1.0 - 0.5 * a * r * r, a * r, -a)
        }
    }
}

/// A timed trajectory through waypoints, stopping at each.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedPath {
    waypoints: Vec<Vec<f64>>,
    profiles: Vec<Profile>,
}

/// A state of the timed trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedState {
    /// Time [s].
    pub t: f64,
    /// Position [rad].
    pub q: Vec<f64>,
    /// Velocity [rad/s].
    pub q_dot: Vec<f64>,
    /// Acceleration [rad/s^2] (one-sided at phase switches).
    pub q_ddot: Vec<f64>,
    /// Index of the segment (waypoint i -> i + 1).
    pub segment: usize,
}

impl TimedPath {
    /// Time a waypoint path (at least one waypoint) within `limits`.
    pub fn new(waypoints: &[Vec<f64>], limits: &TimingLimits) -> Self {
        let mut t0 = 0.0;
        let mut profiles = Vec::with_capacity(waypoints.len().saturating_sub(1));
        for w in waypoints.windows(2) {
            // Largest ds/dt and d2s/dt2 all joints allow on this segment.
            let (mut v, mut a) = (f64::INFINITY, f64::INFINITY);
            for (j, (q0, q1)) in w[0].iter().zip(&w[1]).enumerate() {
                let d = (q1 - q0).abs();
                if d > 0.0 {
                    v = v.min(limits.velocity[j] / d);
                    a = a.min(limits.acceleration[j] / d);
                }
            }
            let p = if !v.is_finite() {
                // A zero-length segment takes no time.
                Profile {
                    t0,
                    t_acc: 0.0,
                    t_cruise: 0.0,
                    v: 0.0,
                    a: 0.0,
                }
            } else if v * v / a >= 1.0 {
                // Triangle: the peak is not reached.
                let t_acc = (1.0 / a).sqrt();
                Profile {
                    t0,
                    t_acc,
                    t_cruise: 0.0,
                    v: a * t_acc,
                    a,
                }
            } else {
                let t_acc = v / a;
                Profile {
                    t0,
                    t_acc,
                    t_cruise: (1.0 - v * t_acc) / v,
                    v,
                    a,
                }
            };
            t0 += p.duration();
            profiles.push(p);
        }
        Self {
            waypoints: waypoints.to_vec(),
            profiles,
        }
    }

    /// Total duration [s].
    pub fn duration(&self) -> f64 {
        self.profiles.last().map_or(0.0, |p| p.t0 + p.duration())
    }

    /// The state at time t [s] (clamped to [0, duration]).
    pub fn at(&self, t: f64) -> TimedState {
        let n = self.waypoints[0].len();
        if self.profiles.is_empty() {
            return TimedState {
                t: 0.0,
                q: self.waypoints[0].clone(),
                q_dot: vec![0.0; n],
                q_ddot: vec![0.0; n],
                segment: 0,
            };
        }
        let t = t.clamp(0.0, self.duration());
        let k = self
            .profiles
            .partition_point(|p| p.t0 + p.duration() < t)
            .min(self.profiles.len() - 1);
        let p = &self.profiles[k];
        let (s, sd, sdd) = p.at(t - p.t0);
        let (a, b) = (&self.waypoints[k], &self.waypoints[k + 1]);
        TimedState {
            t,
            q: a.iter().zip(b).map(|(x, y)| x + s * (y - x)).collect(),
            q_dot: a.iter().zip(b).map(|(x, y)| sd * (y - x)).collect(),
            q_ddot: a.iter().zip(b).map(|(x, y)| sdd * (y - x)).collect(),
            segment: k,
        }
    }

    /// States every `dt` [s] from 0, and the final state.
    pub fn sample(&self, dt: f64) -> Vec<TimedState> {
        let total = self.duration();
        let count = if dt > 0.0 {
            (total / dt).floor() as usize
        } else {
            0
        };
        let mut out: Vec<TimedState> = (0..=count).map(|i| self.at(i as f64 * dt)).collect();
        if out.last().is_none_or(|s| s.t < total) {
            out.push(self.at(total));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits() -> TimingLimits {
        TimingLimits {
            velocity: vec![1.0, 2.0],
            acceleration: vec![4.0, 3.0],
        }
    }

    #[test]
    fn profiles_stay_within_limits_and_on_the_segments() {
        let path = vec![
            vec![0.0, 0.0],
            vec![2.0, 0.5],
            vec![2.0, 0.5],
            vec![1.9, 0.45],
        ];
        let tp = TimedPath::new(&path, &limits());
        let l = limits();
        let samples = tp.sample(1e-3);
        let last = samples.last().unwrap();
        assert_eq!(last.q, path[3]);
        assert!(last.q_dot.iter().all(|v| v.abs() < 1e-12));
        for w in samples.windows(2) {
            for j in 0..2 {
                assert!(w[0].q_dot[j].abs() <= l.velocity[j] * (1.0 + 1e-12));
                assert!(w[0].q_ddot[j].abs() <= l.acceleration[j] * (1.0 + 1e-12));
                // Velocity is the derivative of position (finite difference).
                let dt = w[1].t - w[0].t;
                if w[0].segment == w[1].segment && dt > 0.0 {
                    let fd = (w[1].q[j] - w[0].q[j]) / dt;
                    let mid = 0.5 * (w[0].q_dot[j] + w[1].q_dot[j]);
                    assert!((fd - mid).abs() < 0.5 * l.acceleration[j] * dt + 1e-9);
                }
            }
            // On the segment's line: collinear with its endpoints.
            let s = &w[0];
            let (a, b) = (&path[s.segment], &path[s.segment + 1]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let e = [s.q[0] - a[0], s.q[1] - a[1]];
            assert!((d[0] * e[1] - d[1] * e[0]).abs() < 1e-12);
        }
        // Joint 0 cruises at its limit on the first, long segment.
        let peak = samples.iter().map(|s| s.q_dot[0].abs()).fold(0.0, f64::max);
        assert!((peak - 1.0).abs() < 1e-9, "{peak}");
    }
}
