//! Goal-directed planning with certified clearance: a joint-space search
//! (bidirectional RRT-Connect, [`rrt_connect`]) and a simplification
//! ([`simplify`]) whose every edge the [`MotionValidator`] certifies for
//! the continuous motion, then rest-to-rest timing ([`retime`]) that stays
//! on the certified segments. Goals given as a position or pose are turned
//! into a collision-free configuration by [`goal`].

pub mod goal;
pub mod profile;
pub mod retime;
pub mod rrt_connect;
pub mod simplify;
pub mod validator;

use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::collision::{CollisionModel, SolidDistances};
use crate::control::ClearanceEval;
use crate::geometry::{Counterpart, World};
use crate::robot::Robot;

pub use profile::{PhaseCost, PlanProfile};
pub use retime::{TimedPath, TimedState, TimingLimits};
pub use rrt_connect::{rrt_connect, RrtOptions, SearchFailure, SearchResult};
pub use simplify::{path_length, simplify, SimplifyOptions};
pub use validator::{MotionValidator, ValidatorOptions};

/// Planner settings (the task spec's `planner`), every one with a default
/// that solves the MotionBenchMaker development set.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerOptions {
    /// Longest RRT-Connect extension towards a sample [rad] (joint-space L2).
    pub range: f64,
    /// Probability of sampling the other tree's root, in [0, 1].
    pub goal_bias: f64,
    /// Seed of the sampler: the same seed gives the same path.
    #[serde(deserialize_with = "crate::wire::uint")]
    pub seed: u64,
    /// Time limit of the search [s]; past it the result is "no solution
    /// within the time limit" (not an error).
    pub time_limit_s: f64,
    /// Random shortcut attempts of the simplification (0 = vertex
    /// reduction only).
    #[serde(deserialize_with = "crate::wire::uint")]
    pub simplify_attempts: usize,
    /// Time limit of the simplification [s].
    pub simplify_time_limit_s: f64,
    /// Clearance floor [m]: states must exceed it and certified motions
    /// keep every pair above it.
    pub clearance_m: f64,
    /// The geometry the motions are certified on: `exact` (the links' real
    /// collision shapes, bounded by capsules) or `capsules` (the bounding
    /// capsules alone, for comparison).
    pub collision_model: CollisionModel,
    /// Acceleration limit of every joint for the timing [rad/s^2].
    pub acceleration_limit: f64,
    /// Velocity limit for joints whose model gives none [rad/s].
    pub default_velocity_limit: f64,
    /// Output sample interval of the timed trajectory [s].
    pub sample_dt: f64,
    /// Most output samples (at most [`MAX_PLAN_SAMPLES`]). Not a setting of
    /// the spec: the service lowers it to what its response cap holds, so
    /// that a long motion is refused before its samples are made.
    #[serde(skip)]
    #[schema(ignore)]
    pub max_samples: usize,
}

impl Default for PlannerOptions {
    fn default() -> Self {
        let rrt = RrtOptions::default();
        let simplify = SimplifyOptions::default();
        Self {
            range: rrt.range,
            goal_bias: rrt.goal_bias,
            seed: rrt.seed,
            time_limit_s: rrt.time_limit_s,
            simplify_attempts: simplify.shortcut_attempts,
            simplify_time_limit_s: simplify.time_limit_s,
            clearance_m: 0.0,
            collision_model: CollisionModel::Exact,
            acceleration_limit: 5.0,
            default_velocity_limit: 1.0,
            sample_dt: 0.01,
            max_samples: MAX_PLAN_SAMPLES,
        }
    }
}

/// A planner setting outside its valid range.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct InvalidOption {
    /// The setting (`range`, `goal_bias`, ...).
    pub field: &'static str,
    /// Its valid range.
    pub message: &'static str,
}

impl PlannerOptions {
    /// Every setting within its valid range, else the first one outside.
    pub fn check(&self) -> Result<(), InvalidOption> {
        let bad = |field, message| Err(InvalidOption { field, message });
        let o = self;
        if !(o.range.is_finite() && o.range > 0.0 && o.range <= 100.0) {
            return bad("range", "must be in (0, 100] [rad]");
        }
        if !(0.0..=1.0).contains(&o.goal_bias) {
            return bad("goal_bias", "must be in [0, 1]");
        }
        if !(o.time_limit_s.is_finite() && o.time_limit_s > 0.0 && o.time_limit_s <= 60.0) {
            return bad("time_limit_s", "must be in (0, 60] [s]");
        }
        if !(o.simplify_time_limit_s.is_finite() && (0.0..=60.0).contains(&o.simplify_time_limit_s))
        {
            return bad("simplify_time_limit_s", "must be in [0, 60] [s]");
        }
        if o.simplify_attempts > 100_000 {
            return bad("simplify_attempts", "must be <= 100000");
        }
        if !(o.clearance_m.is_finite() && (0.0..=1.0).contains(&o.clearance_m)) {
            return bad("clearance_m", "must be in [0, 1] [m]");
        }
        if !(o.acceleration_limit.is_finite()
            && o.acceleration_limit > 0.0
            && o.acceleration_limit <= 1e4)
        {
            return bad("acceleration_limit", "must be in (0, 1e4] [rad/s^2]");
        }
        if !(o.default_velocity_limit.is_finite()
            && o.default_velocity_limit > 0.0
            && o.default_velocity_limit <= 1e4)
        {
            return bad("default_velocity_limit", "must be in (0, 1e4] [rad/s]");
        }
        if !(o.sample_dt.is_finite() && o.sample_dt >= 1e-3 && o.sample_dt <= 10.0) {
            return bad("sample_dt", "must be in [1e-3, 10] [s]");
        }
        Ok(())
    }

    fn rrt(&self) -> RrtOptions {
        RrtOptions {
            range: self.range,
            goal_bias: self.goal_bias,
            seed: self.seed,
            time_limit_s: self.time_limit_s,
            ..RrtOptions::default()
        }
    }

    fn validator(&self) -> ValidatorOptions {
        ValidatorOptions {
            clearance_m: self.clearance_m,
            collision_model: self.collision_model,
            ..ValidatorOptions::default()
        }
    }

    /// The joint limits the timing uses for `robot`.
    pub fn timing_limits(&self, robot: &Robot) -> TimingLimits {
        TimingLimits {
            velocity: robot
                .joints
                .iter()
                .map(|j| {
                    if j.velocity_limit.is_finite() && j.velocity_limit > 0.0 {
                        j.velocity_limit
                    } else {
                        self.default_velocity_limit
                    }
                })
                .collect(),
            acceleration: vec![self.acceleration_limit; robot.dof()],
        }
    }
}

/// Why a start or goal configuration cannot be planned from or to.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    /// A joint value outside its position limits.
    #[error("{which}: joint {joint} = {value} is outside [{min}, {max}]")]
    JointLimit {
        /// `start` or `goal`.
        which: &'static str,
        /// Joint name.
        joint: String,
        /// Its value [rad or m].
        value: f64,
        /// Lower limit.
        min: f64,
        /// Upper limit.
        max: f64,
    },
    /// The configuration is in collision (at or below the clearance floor).
    #[error("{which} is in collision: link {link} and {} {other} at {distance_m:.4} m",
        if *self_collision { "link" } else { "obstacle" })]
    InCollision {
        /// `start` or `goal`.
        which: &'static str,
        /// Link name.
        link: String,
        /// Obstacle name, or the other link's.
        other: String,
        /// True when `other` is a link.
        self_collision: bool,
        /// Signed distance [m] (negative = penetration depth).
        distance_m: f64,
    },
    /// A configuration has the wrong number of values.
    #[error("{which} has {got} values, the robot has {expected} joints")]
    WrongLength {
        /// `start` or `goal`.
        which: &'static str,
        /// Values given.
        got: usize,
        /// Joints of the robot.
        expected: usize,
    },
    /// The timed trajectory would need more output samples than
    /// [`MAX_PLAN_SAMPLES`] (a long motion under tiny limits, or a tiny
    /// `sample_dt`).
    #[error("the timed motion lasts {duration_s:.3e} s: {samples:.3e} samples of sample_dt, over the limit of {limit} (raise sample_dt or the joint limits)")]
    TooManySamples {
        /// Duration of the timed trajectory [s].
        duration_s: f64,
        /// Samples it would take.
        samples: f64,
        /// The limit.
        limit: usize,
    },
    /// The plan was cancelled (its request timed out or was dropped).
    #[error("the plan was cancelled")]
    Cancelled,
}

/// Largest number of output samples of a planned motion.
pub const MAX_PLAN_SAMPLES: usize = 1_000_000;

impl PlanError {
    /// `start` or `goal`: the input the error concerns.
    pub fn which(&self) -> &'static str {
        match self {
            PlanError::JointLimit { which, .. }
            | PlanError::InCollision { which, .. }
            | PlanError::WrongLength { which, .. } => which,
            PlanError::TooManySamples { .. } => "planner.sample_dt",
            PlanError::Cancelled => "planner",
        }
    }
}

/// The closest pair of a planned motion, by name.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PlanClearance {
    /// Smallest exact clearance over the checked states [m].
    pub min_m: f64,
    /// Link of the closest pair.
    pub link: String,
    /// Obstacle (or other link) of the closest pair.
    pub obstacle: String,
    /// True for a link-link pair.
    pub self_collision: bool,
}

/// Wall-clock times of a plan [us].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PlanTiming {
    /// The search (RRT-Connect) [us].
    pub planning_us: f64,
    /// The simplification [us].
    pub simplification_us: f64,
    /// Search plus simplification [us] (timing and report excluded).
    pub total_us: f64,
}

/// One sample of the timed trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PlanSample {
    /// Time [s].
    pub t: f64,
    /// Joint positions [rad].
    pub q: Vec<f64>,
    /// Joint velocities [rad/s].
    pub q_dot: Vec<f64>,
}

/// The outcome of a planning problem whose start and goal are valid.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PlanOutcome {
    /// True when a certified path was found.
    pub solved: bool,
    /// Why not, when not solved (`no solution within the time limit`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
    /// The certified joint-space path after simplification [rad].
    pub waypoints: Vec<Vec<f64>>,
    /// The search's path before simplification [rad].
    pub raw_waypoints: Vec<Vec<f64>>,
    /// Times [us].
    pub timing: PlanTiming,
    /// Joint-space L2 length before simplification [rad].
    pub raw_length_rad: f64,
    /// Joint-space L2 length after simplification [rad].
    pub length_rad: f64,
    /// True when every segment of `waypoints` is certified free (checked
    /// once more after the simplification).
    pub certified: bool,
    /// Closest pair over the waypoints and the timed samples.
    pub clearance: Option<PlanClearance>,
    /// Duration of the timed trajectory [s].
    pub duration_s: f64,
    /// The timed trajectory, every `sample_dt`.
    pub samples: Vec<PlanSample>,
    /// Clearance evaluations the search and simplification made.
    pub evaluations: u64,
    /// Nodes of both trees.
    pub nodes: usize,
    /// Time and evaluations per phase (the benchmark's `--profile`; not
    /// part of the HTTP answer).
    #[serde(skip)]
    pub profile: PlanProfile,
}

/// Check a configuration for planning: length, limits, collision.
pub fn check_state(
    robot: &Robot,
    world: &World,
    q: &[f64],
    which: &'static str,
    options: &ValidatorOptions,
) -> Result<(), PlanError> {
    let clearance_m = options.clearance_m;
    if q.len() != robot.dof() {
        return Err(PlanError::WrongLength {
            which,
            got: q.len(),
            expected: robot.dof(),
        });
    }
    for (v, j) in q.iter().zip(&robot.joints) {
        if !(v.is_finite() && *v >= j.lower && *v <= j.upper) {
            return Err(PlanError::JointLimit {
                which,
                joint: j.name.clone(),
                value: *v,
                min: j.lower,
                max: j.upper,
            });
        }
    }
    let mut eval = ClearanceEval::new(robot);
    eval.update(robot, q);
    // On the links' solids where the robot has them; the verdict is the
    // validator's (the solids' distance less its error bound), so that a
    // state accepted here is one the validator can leave.
    let mut exact = SolidDistances::for_model(robot, world, options.collision_model);
    let closest = eval.closest_real(robot, world, exact.as_mut());
    if let Some(p) = closest {
        if MotionValidator::new(robot, world, *options).clearance(q) <= clearance_m {
            let (other, self_collision) = pair_other(robot, world, p.other);
            return Err(PlanError::InCollision {
                which,
                link: robot.capsules[p.capsule].link.clone(),
                other,
                self_collision,
                distance_m: p.proximity.distance,
            });
        }
    }
    Ok(())
}

fn pair_other(robot: &Robot, world: &World, other: Counterpart) -> (String, bool) {
    match other {
        Counterpart::Obstacle(o) => (world.name(o).to_string(), false),
        Counterpart::Link(c) => (robot.capsules[c].link.clone(), true),
    }
}

/// Plan from `start` to `goal` [rad]: search, simplification, timing and a
/// clearance report. Errors only for invalid inputs; a search that runs out
/// of time is an outcome with `solved: false`.
pub fn solve(
    robot: &Robot,
    world: &World,
    start: &[f64],
    goal: &[f64],
    options: &PlannerOptions,
) -> Result<PlanOutcome, PlanError> {
    solve_with(robot, world, start, goal, options, None)
}

/// [`solve`] that stops soon after `cancel` is set (search,
/// simplification, certification and the clearance report all check it),
/// with [`PlanError::Cancelled`].
pub fn solve_with(
    robot: &Robot,
    world: &World,
    start: &[f64],
    goal: &[f64],
    options: &PlannerOptions,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<PlanOutcome, PlanError> {
    let is_cancelled = || cancel.is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed));
    let mut profile = PlanProfile::default();
    let mut clock = profile::PhaseClock::start(0);
    check_state(robot, world, start, "start", &options.validator())?;
    check_state(robot, world, goal, "goal", &options.validator())?;
    profile.check_states = clock.lap(2);
    let mut validator = MotionValidator::new(robot, world, options.validator()).with_cancel(cancel);
    profile.validator = clock.lap(validator.evaluations());
    let began = Instant::now();
    let direct = validator.check_motion(start, goal);
    profile.direct = clock.lap(validator.evaluations());
    let search = if direct {
        SearchResult {
            path: Ok(vec![start.to_vec(), goal.to_vec()]),
            nodes: 2,
            iterations: 0,
        }
    } else {
        let rrt = RrtOptions {
            try_direct: false,
            ..options.rrt()
        };
        rrt_connect(start, goal, &mut validator, &rrt)
    };
    profile.search = clock.lap(validator.evaluations());
    let planning_us = began.elapsed().as_secs_f64() * 1e6;
    if is_cancelled() {
        return Err(PlanError::Cancelled);
    }
    let raw = match search.path {
        Ok(p) => p,
        Err(failure) => {
            profile.solve_us = profile.check_states.us
                + profile.validator.us
                + profile.direct.us
                + profile.search.us;
            return Ok(PlanOutcome {
                solved: false,
                failure: Some(
                    match failure {
                        SearchFailure::TimeLimit => "no solution within the time limit",
                        SearchFailure::NodeLimit => "no solution within the node limit",
                    }
                    .into(),
                ),
                waypoints: Vec::new(),
                raw_waypoints: Vec::new(),
                timing: PlanTiming {
                    planning_us,
                    simplification_us: 0.0,
                    total_us: planning_us,
                },
                raw_length_rad: 0.0,
                length_rad: 0.0,
                certified: false,
                clearance: None,
                duration_s: 0.0,
                samples: Vec::new(),
                evaluations: validator.evaluations(),
                nodes: search.nodes,
                profile,
            });
        }
    };
    let simplify_began = Instant::now();
    let simplified = simplify(
        &raw,
        &mut validator,
        &SimplifyOptions {
            shortcut_attempts: options.simplify_attempts,
            time_limit_s: options.simplify_time_limit_s,
            seed: options.seed,
        },
    );
    let simplification_us = simplify_began.elapsed().as_secs_f64() * 1e6;
    let total_us = began.elapsed().as_secs_f64() * 1e6;
    profile.simplify = clock.lap(validator.evaluations());
    let evaluations = validator.evaluations();
    let segments: Vec<(&[f64], &[f64])> = simplified
        .windows(2)
        .map(|w| (w[0].as_slice(), w[1].as_slice()))
        .collect();
    let certified = validator.check_motions(&segments);
    if is_cancelled() {
        return Err(PlanError::Cancelled);
    }
    profile.certify = clock.lap(validator.evaluations());
    let timed = TimedPath::new(&simplified, &options.timing_limits(robot));
    let samples = timed.duration() / options.sample_dt;
    let limit = options.max_samples.min(MAX_PLAN_SAMPLES);
    // Also refuses a NaN duration (limits validated upstream make none).
    // `sample` gives floor(samples) + 1 states, and the end state.
    if samples.is_nan() || samples.floor() + 2.0 > limit as f64 {
        return Err(PlanError::TooManySamples {
            duration_s: timed.duration(),
            samples,
            limit,
        });
    }
    let states = timed.sample(options.sample_dt);
    profile.timing = clock.lap(validator.evaluations());
    let clearance = closest_over(
        robot,
        world,
        simplified.iter().chain(states.iter().map(|s| &s.q)),
        options.collision_model,
        cancel,
    )?;
    profile.report = clock.lap(validator.evaluations());
    profile.report.evaluations = (simplified.len() + states.len()) as u64;
    profile.solve_us = profile.check_states.us
        + profile.validator.us
        + profile.direct.us
        + profile.search.us
        + profile.simplify.us
        + profile.certify.us
        + profile.timing.us
        + profile.report.us;
    Ok(PlanOutcome {
        solved: true,
        failure: None,
        raw_length_rad: path_length(&raw),
        length_rad: path_length(&simplified),
        raw_waypoints: raw,
        waypoints: simplified,
        timing: PlanTiming {
            planning_us,
            simplification_us,
            total_us,
        },
        certified,
        clearance,
        duration_s: timed.duration(),
        samples: states
            .into_iter()
            .map(|s| PlanSample {
                t: s.t,
                q: s.q,
                q_dot: s.q_dot,
            })
            .collect(),
        evaluations,
        nodes: search.nodes,
        profile,
    })
}

/// The closest pair over configurations (a link-link pair only when
/// strictly closer, as [`ClearanceEval::closest`] per configuration). The
/// closest world pair so far prunes each configuration's query, so the
/// configurations far from it cost lower bounds only.
fn closest_over<'q>(
    robot: &Robot,
    world: &World,
    configurations: impl Iterator<Item = &'q Vec<f64>>,
    model: CollisionModel,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<Option<PlanClearance>, PlanError> {
    let mut eval = ClearanceEval::new(robot);
    let mut world_best: Option<crate::geometry::ClosestPair> = None;
    let mut best: Option<crate::geometry::Pair> = None;
    let mut exact = SolidDistances::for_model(robot, world, model);
    for (k, q) in configurations.enumerate() {
        if k % 1024 == 1023 && cancel.is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed))
        {
            return Err(PlanError::Cancelled);
        }
        eval.update(robot, q);
        // On the links' solids where the robot has them: the closest so
        // far prunes each state's pairs by their capsules' lower bounds.
        if let Some(exact) = &mut exact {
            exact.next_state();
            let below = best.map_or(f64::INFINITY, |b| b.proximity.distance);
            if let Some((p, _)) =
                exact.closest(robot, world, &eval.poses_w, &eval.segments_w, below)
            {
                best = Some(p);
            }
            continue;
        }
        let found = world.closest_pair_beating(&eval.segments_w, &eval.radii, world_best);
        if let Some(p) = found {
            let below = world_best.map_or(f64::INFINITY, |w| w.proximity.distance);
            if p.proximity.distance < below {
                world_best = found;
                if best.is_none_or(|b| p.proximity.distance < b.proximity.distance) {
                    best = Some(p.into());
                }
            }
        }
        best = eval.with_self(best);
    }
    Ok(best.map(|p| {
        let (obstacle, self_collision) = pair_other(robot, world, p.other);
        PlanClearance {
            min_m: p.proximity.distance,
            link: robot.capsules[p.capsule].link.clone(),
            obstacle,
            self_collision,
        }
    }))
}
