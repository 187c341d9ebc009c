//! Where a plan's time goes: wall-clock time [us] and clearance evaluations
//! per phase of [`super::solve`] (the benchmark adds the phases before it:
//! reading and parsing the scene and request, building the world, the
//! goal's IK).

use std::time::Instant;

use serde::Serialize;

/// Time [us] and clearance evaluations of one phase.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PhaseCost {
    /// Wall-clock time [us].
    pub us: f64,
    /// CPU time of the calling thread [us] (wall-clock time less the time
    /// it waited for a core; NaN where the platform has no thread clock).
    pub cpu_us: f64,
    /// Clearance evaluations (one forward kinematics and the pairs not
    /// pruned, per evaluation).
    pub evaluations: u64,
}

/// Per-phase costs of one [`super::solve`] call.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PlanProfile {
    /// Start and goal checks (limits and clearance).
    pub check_states: PhaseCost,
    /// Building the motion validator (reach bounds, obstacle bounds).
    pub validator: PhaseCost,
    /// The direct start-goal motion tried before the search.
    pub direct: PhaseCost,
    /// RRT-Connect extensions and connections (after the direct motion).
    pub search: PhaseCost,
    /// Vertex reduction and shortcuts.
    pub simplify: PhaseCost,
    /// Re-certifying every segment of the simplified path.
    pub certify: PhaseCost,
    /// Timing the path and sampling the timed trajectory.
    pub timing: PhaseCost,
    /// The clearance report over the waypoints and samples.
    pub report: PhaseCost,
    /// The whole call [us] (every phase above and what lies between).
    pub solve_us: f64,
}

impl PlanProfile {
    /// CPU time [us] of what `PlanTiming::total_us` times: the direct
    /// motion, the search and the simplification.
    pub fn total_cpu_us(&self) -> f64 {
        self.direct.cpu_us + self.search.cpu_us + self.simplify.cpu_us
    }
}

/// CPU time the calling thread has used [us] (NaN without a thread clock).
pub fn thread_cpu_us() -> f64 {
    #[cfg(unix)]
    {
        let mut t = libc::timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: `t` is a valid, writable timespec; the call only writes it.
        let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
        if rc == 0 {
            return t.tv_sec as f64 * 1e6 + t.tv_nsec as f64 * 1e-3;
        }
    }
    f64::NAN
}

/// A running phase clock: [`PhaseClock::lap`] returns the cost since the
/// previous lap.
#[derive(Debug)]
pub(crate) struct PhaseClock {
    at: Instant,
    cpu_us: f64,
    evaluations: u64,
}

impl PhaseClock {
    pub(crate) fn start(evaluations: u64) -> Self {
        Self {
            at: Instant::now(),
            cpu_us: thread_cpu_us(),
            evaluations,
        }
    }

    /// The cost since the last lap, given the evaluation counter now.
    pub(crate) fn lap(&mut self, evaluations: u64) -> PhaseCost {
        let now = Instant::now();
        let cpu = thread_cpu_us();
        let cost = PhaseCost {
            us: (now - self.at).as_secs_f64() * 1e6,
            cpu_us: cpu - self.cpu_us,
            evaluations: evaluations.saturating_sub(self.evaluations),
        };
        self.at = now;
        self.cpu_us = cpu;
        self.evaluations = evaluations;
        cost
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn laps_count_the_evaluations_between_them() {
        let mut clock = PhaseClock::start(5);
        let a = clock.lap(12);
        let b = clock.lap(12);
        let c = clock.lap(20);
        assert_eq!((a.evaluations, b.evaluations, c.evaluations), (7, 0, 8));
        assert!(a.us >= 0.0 && b.us >= 0.0 && c.us >= 0.0);
    }

    #[test]
    fn the_thread_clock_advances_with_work() {
        let before = thread_cpu_us();
        let mut x = 0.0_f64;
        for i in 0..2_000_000 {
            x += (i as f64).sqrt();
        }
        let after = thread_cpu_us();
        assert!(x > 0.0);
        #[cfg(unix)]
        assert!(after > before, "{before} -> {after}");
        #[cfg(not(unix))]
        assert!(after.is_nan() && before.is_nan());
    }
}
