//! Validation at the edge: a [`TaskSpec`] becomes a [`Task`] or a
//! [`SpecError`] naming the offending field.

use crate::control::{ControlOptions, IkOptions};
use crate::geometry::{GeometryError, Motion, Obstacle, ObstacleId, ObstacleShape, World};
use crate::math::{rot_from_rpy, Vec3};
use crate::robot::{self, Robot};
use crate::trajectory::{Path, PathError, QuinticPeriodic, Trajectory};

use super::spec::{GainSpec, MotionSpec, ObstacleSpec, PathSpec, TaskSpec};

/// Whether a spec error is malformed JSON or a valid document that fails
/// validation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SpecErrorKind {
    /// Not JSON at all (syntax error, truncated).
    Syntax,
    /// JSON of the wrong shape (type, unknown field) or a bad value.
    Invalid,
    /// A name (the robot) that resolves to nothing.
    NotFound,
}

/// A rejected task spec: the field path (`control.dt`, `obstacles[1].radius`)
/// and why.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}{message}", if field.is_empty() { String::new() } else { format!("{field}: ") })]
pub struct SpecError {
    /// Dotted path of the offending field ("" for the whole document).
    pub field: String,
    /// What is wrong.
    pub message: String,
    /// Class of error.
    pub kind: SpecErrorKind,
}

impl SpecError {
    pub(crate) fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            message: message.into(),
            kind: SpecErrorKind::Invalid,
        }
    }

    /// True for malformed JSON (HTTP 400), false for validation errors (422).
    pub fn is_syntax(&self) -> bool {
        self.kind == SpecErrorKind::Syntax
    }
}

/// Caps applied by validation (the service may tighten them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Largest number of control steps (duration / dt).
    pub max_steps: u64,
    /// Largest control step [s].
    pub max_dt: f64,
    /// Largest number of output samples.
    pub max_samples: u64,
    /// Largest number of obstacles.
    pub max_obstacles: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_steps: 10_000_000,
            max_dt: 0.1,
            max_samples: 1_000_000,
            max_obstacles: 10_000,
        }
    }
}

/// How the run starts.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    /// This exact configuration [rad].
    Exact(Vec<f64>),
    /// IK to p_d(t_start) from this seed [rad].
    Seed(Vec<f64>, IkOptions),
}

/// A validated task, ready to run.
#[derive(Debug)]
pub struct Task {
    /// Scenario name.
    pub name: String,
    /// The robot model, capsule radii applied.
    pub robot: Robot,
    /// How the run starts.
    pub start: Start,
    /// Desired end-effector motion.
    pub trajectory: Trajectory,
    /// Time-law time at the start of the run [s].
    pub t_start: f64,
    /// Run length [s].
    pub duration: f64,
    /// Control step count.
    pub steps: u64,
    /// Controller parameters.
    pub control: ControlOptions,
    /// Obstacle scene.
    pub world: World,
    /// Safety margin [m].
    pub safety_margin: f64,
    /// Output every this many steps.
    pub sample_every: u64,
}

fn finite3(v: &[f64; 3], field: &str) -> Result<Vec3, SpecError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(Vec3::from(*v))
    } else {
        Err(SpecError::invalid(field, "must be finite numbers"))
    }
}

fn check_q(q: &[f64], robot: &Robot, field: &str) -> Result<(), SpecError> {
    if q.len() != robot.dof() {
        return Err(SpecError::invalid(
            field,
            format!(
                "has {} values, the robot has {} joints",
                q.len(),
                robot.dof()
            ),
        ));
    }
    if let Some(i) = q.iter().position(|v| !v.is_finite()) {
        return Err(SpecError::invalid(
            format!("{field}[{i}]"),
            "must be finite",
        ));
    }
    Ok(())
}

fn nonneg(x: f64, field: &str) -> Result<f64, SpecError> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(SpecError::invalid(field, "must be finite and >= 0"))
    }
}

impl Task {
    /// Validate a spec against `limits` (built-in robots only).
    pub fn from_spec(spec: &TaskSpec, limits: &Limits) -> Result<Self, SpecError> {
        Self::from_spec_in(spec, limits, &robot::BuiltIns)
    }

    /// Validate a spec against `limits`, resolving `robot` through `robots`.
    pub fn from_spec_in(
        spec: &TaskSpec,
        limits: &Limits,
        robots: &dyn robot::RobotResolver,
    ) -> Result<Self, SpecError> {
        let mut robot = (*super::resolve_robot(&spec.robot, robots)?).clone();
        if !spec.self_collision {
            robot.self_pairs.clear();
        }
        if let Some(r) = spec.link_radius {
            robot.set_link_radius(nonneg(r, "link_radius")?);
        }
        for (link, r) in &spec.link_radii {
            let field = format!("link_radii.{link}");
            let r = nonneg(*r, &field)?;
            let mut found = false;
            for c in robot.capsules.iter_mut().filter(|c| &c.link == link) {
                c.radius = r;
                found = true;
            }
            if !found {
                return Err(SpecError::invalid(field, "no capsule on this link"));
            }
        }

        let start = match (&spec.start.q, &spec.start.seed) {
            (Some(_), Some(_)) => {
                return Err(SpecError::invalid(
                    "start",
                    "give either q or seed, not both",
                ))
            }
            (Some(q), None) => {
                check_q(q, &robot, "start.q")?;
                if spec.start.ik.is_some() {
                    return Err(SpecError::invalid("start.ik", "IK options need start.seed"));
                }
                Start::Exact(q.clone())
            }
            (None, seed) => {
                let seed = match seed {
                    Some(s) => {
                        check_q(s, &robot, "start.seed")?;
                        s.clone()
                    }
                    None if robot.named_state("ready").is_some() => {
                        robot.named_state("ready").unwrap_or_default().to_vec()
                    }
                    None if robot.name == "xarm7" && robot.dof() == 7 => {
                        robot::xarm7_ready_pose().to_vec()
                    }
                    None => vec![0.0; robot.dof()],
                };
                let ik = spec.start.ik.unwrap_or_default();
                if !(ik.damping.is_finite() && ik.damping >= 0.0) {
                    return Err(SpecError::invalid(
                        "start.ik.damping",
                        "must be finite and >= 0",
                    ));
                }
                if !(ik.tolerance.is_finite() && ik.tolerance > 0.0) {
                    return Err(SpecError::invalid(
                        "start.ik.tolerance",
                        "must be finite and > 0",
                    ));
                }
                if !(ik.max_step.is_finite() && ik.max_step > 0.0) {
                    return Err(SpecError::invalid(
                        "start.ik.max_step",
                        "must be finite and > 0",
                    ));
                }
                if ik.max_iters > 100_000 {
                    return Err(SpecError::invalid(
                        "start.ik.max_iters",
                        "must be <= 100000",
                    ));
                }
                Start::Seed(seed, ik)
            }
        };

        let path = match &spec.path {
            PathSpec::Line { from, to } => {
                Path::line(finite3(from, "path.from")?, finite3(to, "path.to")?)
                    .map_err(|e| SpecError::invalid("path", e.to_string()))?
            }
            PathSpec::Polyline { points } => {
                if points.len() > 10_000 {
                    return Err(SpecError::invalid("path.points", "at most 10000 points"));
                }
                let pts = points
                    .iter()
                    .enumerate()
                    .map(|(i, p)| finite3(p, &format!("path.points[{i}]")))
                    .collect::<Result<Vec<_>, _>>()?;
                Path::polyline(pts).map_err(|e| match e {
                    PathError::TooFewPoints { .. } => {
                        SpecError::invalid("path.points", e.to_string())
                    }
                    _ => SpecError::invalid("path", e.to_string()),
                })?
            }
        };

        let timing = &spec.timing;
        let law = QuinticPeriodic::new(timing.half_period).ok_or_else(|| {
            SpecError::invalid("timing.half_period", "must be finite and > 0 [s]")
        })?;
        if !timing.t_start.is_finite() || timing.t_start.abs() > 1e9 {
            return Err(SpecError::invalid(
                "timing.t_start",
                "must be finite, |t_start| <= 1e9 [s]",
            ));
        }
        if !(timing.duration.is_finite() && timing.duration > 0.0) {
            return Err(SpecError::invalid(
                "timing.duration",
                "must be finite and > 0 [s]",
            ));
        }

        let c = &spec.control;
        if !(c.dt.is_finite() && c.dt > 0.0 && c.dt <= limits.max_dt) {
            return Err(SpecError::invalid(
                "control.dt",
                format!("must be in (0, {}] [s]", limits.max_dt),
            ));
        }
        // Round away the noise of the division (2e-3 / 1e-6 = 2000.0000000000002).
        let ratio = timing.duration / c.dt;
        let steps_f = if (ratio - ratio.round()).abs() <= 1e-9 * ratio {
            ratio.round()
        } else {
            ratio.ceil()
        };
        if steps_f > limits.max_steps as f64 {
            return Err(SpecError::invalid(
                "timing.duration",
                format!(
                    "duration / control.dt = {steps_f:.0} steps exceeds the limit of {}",
                    limits.max_steps
                ),
            ));
        }
        let steps = (steps_f as u64).max(1);
        let k = match &c.k {
            GainSpec::Scalar(k) => Vec3::repeat(nonneg(*k, "control.k")?),
            GainSpec::PerAxis(k) => {
                for (i, v) in k.iter().enumerate() {
                    nonneg(*v, &format!("control.k[{i}]"))?;
                }
                Vec3::from(*k)
            }
        };
        let k0 = nonneg(c.k0, "control.k0")?;
        let damping = nonneg(c.damping, "control.damping")?;
        if !(c.numeric_step.is_finite() && c.numeric_step > 0.0 && c.numeric_step <= 0.1) {
            return Err(SpecError::invalid(
                "control.numeric_step",
                "must be in (0, 0.1] [rad]",
            ));
        }
        let positive = |x: f64, field: &str| {
            if x.is_finite() && x > 0.0 {
                Ok(x)
            } else {
                Err(SpecError::invalid(field, "must be finite and > 0"))
            }
        };
        let safety_margin = nonneg(spec.safety_margin, "safety_margin")?;
        let influence_distance = positive(c.influence_distance, "control.influence_distance")?;
        if influence_distance <= safety_margin {
            return Err(SpecError::invalid(
                "control.influence_distance",
                "must exceed safety_margin [m]",
            ));
        }
        let control = ControlOptions {
            dt: c.dt,
            k,
            k0,
            damping,
            singularity_threshold: nonneg(
                c.singularity_threshold,
                "control.singularity_threshold",
            )?,
            max_damping: nonneg(c.max_damping, "control.max_damping")?,
            mode: c.mode,
            gradient: c.gradient,
            numeric_step: c.numeric_step,
            smooth_sharpness: positive(c.smooth_sharpness, "control.smooth_sharpness")?,
            smooth_step: c.smooth_step,
            influence_distance,
            safety_margin,
            damper_gain: nonneg(c.damper_gain, "control.damper_gain")?,
            joint_limit_gain: positive(c.joint_limit_gain, "control.joint_limit_gain")?,
            qp_null_weight: nonneg(c.qp_null_weight, "control.qp_null_weight")?,
        };

        let sample_dt = spec.output.sample_dt;
        if !(sample_dt.is_finite() && sample_dt > 0.0) {
            return Err(SpecError::invalid(
                "output.sample_dt",
                "must be finite and > 0 [s]",
            ));
        }
        let sample_every = ((sample_dt / c.dt).round() as u64).max(1);
        if steps / sample_every + 1 > limits.max_samples {
            return Err(SpecError::invalid(
                "output.sample_dt",
                format!(
                    "gives {} samples, over the limit of {}",
                    steps / sample_every + 1,
                    limits.max_samples
                ),
            ));
        }

        let world = world_from_specs(&spec.obstacles, limits)?;

        Ok(Task {
            name: spec.name.clone().unwrap_or_else(|| "task".into()),
            robot,
            start,
            trajectory: Trajectory { path, law },
            t_start: timing.t_start,
            duration: timing.duration,
            steps,
            control,
            world,
            safety_margin,
            sample_every,
        })
    }

    /// Output sample interval actually used [s] (a multiple of dt).
    pub fn sample_dt(&self) -> f64 {
        self.sample_every as f64 * self.control.dt
    }
}

/// Validate obstacle specs into a scene; errors name `obstacles[i].<field>`.
pub fn world_from_specs(specs: &[ObstacleSpec], limits: &Limits) -> Result<World, SpecError> {
    if specs.len() > limits.max_obstacles {
        return Err(SpecError::invalid(
            "obstacles",
            format!("at most {} obstacles", limits.max_obstacles),
        ));
    }
    let obstacles = specs
        .iter()
        .enumerate()
        .map(|(i, o)| obstacle_from_spec(i, o))
        .collect::<Result<Vec<_>, _>>()?;
    let field_error = |e: GeometryError| match e {
        GeometryError::BadSize { index, what } | GeometryError::BadVector { index, what } => {
            SpecError::invalid(format!("obstacles[{index}].{what}"), e.to_string())
        }
        #[allow(unreachable_patterns)]
        _ => SpecError::invalid("obstacles", e.to_string()),
    };
    let mut world = World::new(&obstacles).map_err(field_error)?;
    for (i, spec) in specs.iter().enumerate() {
        let motion = match spec.motion() {
            None => continue,
            Some(MotionSpec::Linear { velocity }) => Motion::Linear {
                velocity: Vec3::from(*velocity),
            },
            Some(MotionSpec::Sine {
                axis,
                amplitude,
                period,
                phase,
            }) => Motion::Sine {
                axis: Vec3::from(*axis),
                amplitude: *amplitude,
                period: *period,
                phase: *phase,
            },
        };
        world
            .set_motion(ObstacleId(i), motion)
            .map_err(field_error)?;
    }
    Ok(world)
}

fn obstacle_from_spec(i: usize, o: &ObstacleSpec) -> Result<Obstacle, SpecError> {
    let f = |name: &str| format!("obstacles[{i}].{name}");
    let (name, shape) = match o {
        ObstacleSpec::Cylinder {
            name,
            center,
            radius,
            height,
            axis,
            ..
        } => (
            name,
            ObstacleShape::Cylinder {
                center: finite3(center, &f("center"))?,
                axis: finite3(axis, &f("axis"))?,
                radius: *radius,
                height: *height,
            },
        ),
        ObstacleSpec::Sphere {
            name,
            center,
            radius,
            ..
        } => (
            name,
            ObstacleShape::Sphere {
                center: finite3(center, &f("center"))?,
                radius: *radius,
            },
        ),
        ObstacleSpec::Capsule {
            name,
            from,
            to,
            radius,
            ..
        } => (
            name,
            ObstacleShape::Capsule {
                from: finite3(from, &f("from"))?,
                to: finite3(to, &f("to"))?,
                radius: *radius,
            },
        ),
        ObstacleSpec::Box {
            name,
            center,
            half_extents,
            rpy,
            ..
        } => {
            let rpy = finite3(rpy, &f("rpy"))?;
            (
                name,
                ObstacleShape::Box {
                    center: finite3(center, &f("center"))?,
                    half_extents: finite3(half_extents, &f("half_extents"))?,
                    rotation: rot_from_rpy(rpy.x, rpy.y, rpy.z),
                },
            )
        }
    };
    Ok(Obstacle {
        name: name.clone().unwrap_or_else(|| format!("obstacle{i}")),
        shape,
    })
}
