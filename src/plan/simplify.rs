//! Path simplification, certified like the search: every replacement
//! segment passes [`MotionValidator::check_motion`] before it replaces
//! anything, so the simplified path is certified edge by edge.
//!
//! Two passes: greedy vertex reduction (from each kept waypoint, jump to the
//! farthest later one a free motion reaches), then random shortcuts between
//! points inside two segments (Geraerts & Overmars 2007, as OMPL's
//! `shortcutPath`), each accepted only when it shortens the path by at
//! least [`MIN_GAIN`] of its length.

use std::time::Instant;

use super::validator::MotionValidator;
use crate::math::Lcg;

/// Smallest length saving [fraction of the path's length] of a random
/// shortcut worth checking. On the MotionBenchMaker development set, seeds
/// 1-8 (304 runs), the simplification's median evaluations and the mean
/// path length after it were 135.5 and 5.079 rad at 0.1 %, 115 and
/// 5.057 rad at 0.5 %, 104 and 5.051 rad at 1 %, 92 and 5.068 rad at 2 %,
/// 53 and 5.122 rad at 4 %: below 1 % the small shortcuts take evaluations
/// (and attempts, and waypoints) without making the paths shorter.
const MIN_GAIN: f64 = 1e-2;

/// Budget of the simplification.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimplifyOptions {
    /// Random shortcut attempts after the vertex reduction (0 = none).
    pub shortcut_attempts: usize,
    /// Wall-clock limit [s].
    pub time_limit_s: f64,
    /// Seed of the shortcut sampler.
    pub seed: u64,
}

impl Default for SimplifyOptions {
    fn default() -> Self {
        Self {
            shortcut_attempts: 20,
            time_limit_s: 0.5,
            seed: 1,
        }
    }
}

/// Joint-space L2 length of a waypoint path [rad].
pub fn path_length(path: &[Vec<f64>]) -> f64 {
    path.windows(2).map(|w| distance(&w[0], &w[1])).sum()
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

fn lerp(a: &[f64], b: &[f64], s: f64) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x + s * (y - x)).collect()
}

/// Simplify a certified path (its first and last waypoints are kept).
pub fn simplify(
    path: &[Vec<f64>],
    validator: &mut MotionValidator<'_>,
    options: &SimplifyOptions,
) -> Vec<Vec<f64>> {
    let began = Instant::now();
    let cancel = validator.cancel_flag();
    let out_of_time = || {
        began.elapsed().as_secs_f64() > options.time_limit_s
            || cancel.is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed))
    };
    if path.len() <= 2 {
        return path.to_vec();
    }
    // Greedy vertex reduction.
    let mut out = vec![path[0].clone()];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut next = i + 1;
        if !out_of_time() {
            for j in (i + 2..path.len()).rev() {
                if validator.check_motion(&path[i], &path[j]) {
                    next = j;
                    break;
                }
            }
        }
        out.push(path[next].clone());
        i = next;
    }
    // Random shortcuts between points on two different segments.
    let mut rng = Lcg::new(options.seed);
    for _ in 0..options.shortcut_attempts {
        if out.len() < 3 || out_of_time() {
            break;
        }
        let segs = out.len() - 1;
        let mut a = (rng.uniform(0.0, segs as f64) as usize).min(segs - 1);
        let mut b = (rng.uniform(0.0, segs as f64) as usize).min(segs - 1);
        if a == b {
            continue;
        }
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        let (sa, sb) = (rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0));
        let pa = lerp(&out[a], &out[a + 1], sa);
        let pb = lerp(&out[b], &out[b + 1], sb);
        // Length of the part replaced: pa -> out[a+1] -> ... -> out[b] -> pb.
        let mut old = distance(&pa, &out[a + 1]) + distance(&out[b], &pb);
        for k in a + 1..b {
            old += distance(&out[k], &out[k + 1]);
        }
        let new = distance(&pa, &pb);
        // A shortcut saving less than MIN_GAIN of the path is not worth
        // its certification (a free one costs tens of evaluations).
        if new >= old * (1.0 - 1e-6) || old - new < MIN_GAIN * path_length(&out) {
            continue;
        }
        if !validator.check_motion(&pa, &pb) {
            continue;
        }
        // pa and pb lie on certified segments: the pieces out[a] -> pa and
        // pb -> out[b+1] are sub-segments of them, so they stay certified.
        let mut next = Vec::with_capacity(out.len());
        next.extend_from_slice(&out[..=a]);
        if sa > 0.0 {
            next.push(pa);
        }
        if sb < 1.0 {
            next.push(pb);
        }
        next.extend_from_slice(&out[b + 1..]);
        out = next;
    }
    out
}
