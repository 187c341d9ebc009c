//! Validation at the edge: a [`TaskSpec`] becomes a [`Task`] or a
//! [`SpecError`] naming the offending field.

use crate::control::{ControlOptions, IkOptions};
use crate::geometry::{GeometryError, Motion, Obstacle, ObstacleId, ObstacleShape, World};
use crate::math::{rot_from_rpy, Rot3, Vec3};
use crate::robot::{self, Robot};
use crate::trajectory::Trajectory;

use super::domain::{self, in_range, in_range_open_low, position, size};
use super::spec::{GainSpec, MotionSpec, ObstacleSpec, TaskSpec};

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
    /// Largest planner time limit, of the search and of the simplification
    /// each [s] (at most 60; the service lowers it to its compute time
    /// limit, so that a search ends before its request does).
    pub max_planner_time_s: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_steps: 10_000_000,
            max_dt: 0.1,
            max_samples: 1_000_000,
            max_obstacles: 10_000,
            max_planner_time_s: 60.0,
        }
    }
}

impl Limits {
    /// The planner settings within their ranges and the time limits within
    /// [`Limits::max_planner_time_s`]; errors name `planner.<setting>`.
    pub fn check_planner(&self, o: &crate::plan::PlannerOptions) -> Result<(), SpecError> {
        o.check()
            .map_err(|e| SpecError::invalid(format!("planner.{}", e.field), e.message))?;
        let most = self.max_planner_time_s;
        for (field, value) in [
            ("planner.time_limit_s", o.time_limit_s),
            ("planner.simplify_time_limit_s", o.simplify_time_limit_s),
        ] {
            if value > most {
                return Err(SpecError::invalid(
                    field,
                    format!("{value} s is over this server's compute time limit of {most} s"),
                ));
            }
        }
        Ok(())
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
    /// The tool task the controller tracks.
    pub control_task: crate::control::ControlTask,
    /// Third-level posture objective.
    pub posture: Option<crate::control::Posture>,
    /// Time-optimal retiming of the run's joint path (with `retime`).
    pub retime: Option<super::retime::RetimeSettings>,
}

/// The rotation of a posed obstacle: `orientation` (a quaternion
/// [x, y, z, w], normalised) or `rpy` [rad], not both; `None` without
/// either.
pub(super) fn pose_rotation(
    orientation: &Option<[f64; 4]>,
    rpy: &Option<[f64; 3]>,
    f: &dyn Fn(&str) -> String,
) -> Result<Option<Rot3>, SpecError> {
    match (orientation, rpy) {
        (Some(_), Some(_)) => Err(SpecError::invalid(
            f("orientation"),
            "give orientation or rpy, not both",
        )),
        (Some(q), None) => quaternion(q, &f("orientation")).map(Some),
        (None, Some(rpy)) => {
            let [r, p, y] =
                [0, 1, 2].map(|k| in_range(rpy[k], -1e3, 1e3, &f(&format!("rpy[{k}]")), "rad"));
            Ok(Some(rot_from_rpy(r?, p?, y?)))
        }
        (None, None) => Ok(None),
    }
}

/// A unit quaternion [x, y, z, w] (MoveIt's order) as a rotation; its norm
/// must be finite and within [1e-6, 1e6] (it is normalised).
pub(super) fn quaternion(q: &[f64; 4], field: &str) -> Result<Rot3, SpecError> {
    let [x, y, z, w] = *q;
    let norm = (x * x + y * y + z * z + w * w).sqrt();
    if !q.iter().all(|v| v.is_finite()) || !(1e-6..=1e6).contains(&norm) {
        return Err(SpecError::invalid(
            field,
            "must be a quaternion [x, y, z, w] of finite, non-zero norm",
        ));
    }
    let unit = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
    Ok(unit.to_rotation_matrix())
}

fn finite3(v: &[f64; 3], field: &str) -> Result<Vec3, SpecError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(Vec3::from(*v))
    } else {
        Err(SpecError::invalid(field, "must be finite numbers"))
    }
}

/// A joint vector of the right length, finite, every value within
/// +-[`domain::MAX_JOINT_RAD`]; with `within_limits`, also inside the
/// joint's position limits (IK seeds: a seed outside them is refused, not
/// clamped).
pub fn check_joint_values(
    q: &[f64],
    robot: &Robot,
    field: &str,
    within_limits: bool,
) -> Result<(), SpecError> {
    check_q(q, robot, field)?;
    for (i, (v, j)) in q.iter().zip(&robot.joints).enumerate() {
        if v.abs() > domain::MAX_JOINT_RAD {
            return Err(SpecError::invalid(
                format!("{field}[{i}]"),
                format!(
                    "must be within +-{} [rad]",
                    domain::fmt(domain::MAX_JOINT_RAD)
                ),
            ));
        }
        if within_limits && (*v < j.lower || *v > j.upper) {
            return Err(SpecError::invalid(
                format!("{field}[{i}]"),
                format!(
                    "must be within the limits of joint '{}': [{}, {}] [rad]",
                    j.name, j.lower, j.upper
                ),
            ));
        }
    }
    Ok(())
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

/// A link capsule radius in [0, [`domain::MAX_LINK_RADIUS_M`]].
pub fn link_radius(r: f64, field: &str) -> Result<f64, SpecError> {
    in_range(r, 0.0, domain::MAX_LINK_RADIUS_M, field, "m")
}

/// The spec's robot, resolved through `robots`, with the spec's own
/// settings applied: self-collision pairs dropped when `self_collision` is
/// false, `link_radius` and `link_radii` [m]. Shared by path and goal tasks.
pub(super) fn prepare_robot(
    spec: &TaskSpec,
    robots: &dyn robot::RobotResolver,
) -> Result<Robot, SpecError> {
    let mut robot = (*super::resolve_robot(&spec.robot, robots)?).clone();
    if !spec.self_collision {
        robot.self_pairs.clear();
    }
    if let Some(r) = spec.link_radius {
        robot.set_link_radius(link_radius(r, "link_radius")?);
    }
    for (link, r) in &spec.link_radii {
        let field = format!("link_radii.{link}");
        let r = link_radius(*r, &field)?;
        let mut found = false;
        for c in robot.capsules.iter_mut().filter(|c| &c.link == link) {
            c.radius = r;
            found = true;
        }
        if !found {
            return Err(SpecError::invalid(field, "no capsule on this link"));
        }
    }
    Ok(robot)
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
        let robot = prepare_robot(spec, robots)?;

        let start = match (&spec.start.q, &spec.start.seed) {
            (Some(_), Some(_)) => {
                return Err(SpecError::invalid(
                    "start",
                    "give either q or seed, not both",
                ))
            }
            (Some(q), None) => {
                check_joint_values(q, &robot, "start.q", false)?;
                if spec.start.ik.is_some() {
                    return Err(SpecError::invalid("start.ik", "IK options need start.seed"));
                }
                Start::Exact(q.clone())
            }
            (None, seed) => {
                let seed = match seed {
                    Some(s) => {
                        check_joint_values(s, &robot, "start.seed", true)?;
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
                in_range(ik.damping, 0.0, 1.0, "start.ik.damping", "m")?;
                in_range(ik.tolerance, 1e-15, 1.0, "start.ik.tolerance", "m")?;
                in_range_open_low(ik.max_step, 0.0, 10.0, "start.ik.max_step", "m")?;
                if ik.max_iters > 100_000 {
                    return Err(SpecError::invalid(
                        "start.ik.max_iters",
                        "must be <= 100000",
                    ));
                }
                Start::Seed(seed, ik)
            }
        };

        if spec.goal.is_some() {
            return Err(SpecError::invalid(
                "goal",
                "a goal task is planned (GoalTask), not run along a path",
            ));
        }
        spec.check_kind()?;
        let Some(path_spec) = &spec.path else {
            return Err(SpecError::invalid("path", "missing field `path`"));
        };
        let path = super::path::path(path_spec)?;

        let Some(timing) = &spec.timing else {
            return Err(SpecError::invalid(
                "timing",
                "missing: a path task needs timing",
            ));
        };
        if spec.planner.is_some() {
            return Err(SpecError::invalid(
                "planner",
                "planner settings need a goal",
            ));
        }
        let c = &spec.control;
        if !(c.dt.is_finite() && c.dt > 0.0 && c.dt <= limits.max_dt) {
            return Err(SpecError::invalid(
                "control.dt",
                format!("must be in (0, {}] [s]", limits.max_dt),
            ));
        }
        let law = super::path::time_law(timing, c.dt, &path)?;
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
                    "duration / control.dt = {} steps exceeds the limit of {}",
                    domain::fmt(steps_f),
                    limits.max_steps
                ),
            ));
        }
        let steps = (steps_f as u64).max(1);
        // Explicit Euler on e' = -K e: e_{k+1} = (1 - K dt) e_k, stable for
        // K dt < 2 (K dt = 1 is deadbeat).
        let gain = |k: f64, field: &str| {
            if k.is_finite() && k >= 0.0 && k * c.dt < 2.0 {
                Ok(k)
            } else {
                Err(SpecError::invalid(
                    field,
                    "must be >= 0 with k * control.dt < 2 (the explicit-Euler stability bound) [1/s]",
                ))
            }
        };
        let k = match &c.k {
            GainSpec::Scalar(k) => Vec3::repeat(gain(*k, "control.k")?),
            GainSpec::PerAxis(k) => {
                for (i, v) in k.iter().enumerate() {
                    gain(*v, &format!("control.k[{i}]"))?;
                }
                Vec3::from(*k)
            }
        };
        let k0 = in_range(c.k0, 0.0, 1e3, "control.k0", "rad^2/(m s)")?;
        if k0 * c.dt > 1.0 {
            return Err(SpecError::invalid(
                "control.k0",
                "k0 * control.dt must be <= 1 (the null-space gradient step)",
            ));
        }
        let damping = in_range(c.damping, 0.0, 1.0, "control.damping", "m")?;
        if !(c.numeric_step.is_finite() && c.numeric_step > 0.0 && c.numeric_step <= 0.1) {
            return Err(SpecError::invalid(
                "control.numeric_step",
                "must be in (0, 0.1] [rad]",
            ));
        }
        let safety_margin = in_range(spec.safety_margin, 0.0, 1.0, "safety_margin", "m")?;
        let influence_distance = in_range_open_low(
            c.influence_distance,
            0.0,
            10.0,
            "control.influence_distance",
            "m",
        )?;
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
            singularity_threshold: in_range(
                c.singularity_threshold,
                0.0,
                1.0,
                "control.singularity_threshold",
                "m^3",
            )?,
            max_damping: in_range(c.max_damping, 0.0, 1.0, "control.max_damping", "m")?,
            mode: c.mode,
            gradient: c.gradient,
            numeric_step: c.numeric_step,
            smooth_sharpness: in_range(
                c.smooth_sharpness,
                1.0,
                1e12,
                "control.smooth_sharpness",
                "1/m",
            )?,
            smooth_step: c.smooth_step,
            influence_distance,
            safety_margin,
            damper_gain: in_range(c.damper_gain, 0.0, 100.0, "control.damper_gain", "m/s")?,
            joint_limit_gain: in_range_open_low(
                c.joint_limit_gain,
                0.0,
                1.0 / c.dt,
                "control.joint_limit_gain",
                "1/s; at most 1/control.dt",
            )?,
            qp_null_weight: in_range(c.qp_null_weight, 0.0, 1e6, "control.qp_null_weight", "")?,
        };

        let sample_dt = in_range_open_low(
            spec.output.sample_dt,
            0.0,
            domain::MAX_TIME_S,
            "output.sample_dt",
            "s",
        )?;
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

        let world = match &spec.scene {
            None => world_from_specs(&spec.obstacles, limits)?,
            Some(scene) => {
                let all = super::scene::task_obstacles(Some(scene), &spec.obstacles, limits)?;
                world_from_specs(&all, limits)?
            }
        };
        let (control_task, orientation) =
            super::tool::control_task(&spec.task.clone().unwrap_or_default(), c.dt)?;
        let posture = spec
            .posture
            .as_ref()
            .map(|p| super::tool::posture(p, &robot, c.dt))
            .transpose()?;
        let retime = spec
            .retime
            .as_ref()
            .map(|r| super::retime::retime(r, &robot))
            .transpose()?;
        if retime.is_some() && world.is_moving() {
            return Err(SpecError::invalid(
                "retime",
                "a run with moving obstacles cannot be retimed (the obstacles move on the run's clock)",
            ));
        }

        Ok(Task {
            name: spec.name.clone().unwrap_or_else(|| "task".into()),
            robot,
            start,
            trajectory: Trajectory {
                path,
                law,
                orientation,
            },
            t_start: timing.t_start,
            duration: timing.duration,
            steps,
            control,
            world,
            safety_margin,
            sample_every,
            control_task,
            posture,
            retime,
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
        let f = |name: &str| format!("obstacles[{i}].motion.{name}");
        let speed = format!(
            "the obstacle's speed must be at most {} [m/s]",
            domain::MAX_OBSTACLE_SPEED
        );
        let motion = match spec.motion() {
            None => continue,
            Some(MotionSpec::Linear { velocity }) => {
                let v = finite3(velocity, &f("velocity"))?;
                if !(v.amax() <= domain::MAX_OBSTACLE_SPEED
                    && v.norm() <= domain::MAX_OBSTACLE_SPEED)
                {
                    return Err(SpecError::invalid(f("velocity"), speed));
                }
                Motion::Linear { velocity: v }
            }
            Some(MotionSpec::Sine {
                axis,
                amplitude,
                period,
                phase,
            }) => {
                let amplitude =
                    in_range(*amplitude, 0.0, domain::MAX_SIZE_M, &f("amplitude"), "m")?;
                let period = in_range(*period, 1e-3, domain::MAX_TIME_S, &f("period"), "s")?;
                if amplitude * std::f64::consts::TAU / period > domain::MAX_OBSTACLE_SPEED {
                    return Err(SpecError::invalid(
                        f("period"),
                        format!("{speed}: amplitude * 2 pi / period is larger"),
                    ));
                }
                Motion::Sine {
                    axis: finite3(axis, &f("axis"))?,
                    amplitude,
                    period,
                    phase: in_range(*phase, -1e6, 1e6, &f("phase"), "rad")?,
                }
            }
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
            orientation,
            rpy,
            ..
        } => {
            let mut axis = finite3(axis, &f("axis"))?;
            if let Some(r) = pose_rotation(orientation, rpy, &f)? {
                axis = r * axis;
            }
            (
                name,
                ObstacleShape::Cylinder {
                    center: position(center, &f("center"))?,
                    axis,
                    radius: size(*radius, &f("radius"))?,
                    height: size(*height, &f("height"))?,
                },
            )
        }
        ObstacleSpec::Sphere {
            name,
            center,
            radius,
            orientation,
            rpy,
            ..
        } => {
            // A ball looks the same in every orientation; it is checked all the same.
            pose_rotation(orientation, rpy, &f)?;
            (
                name,
                ObstacleShape::Sphere {
                    center: position(center, &f("center"))?,
                    radius: size(*radius, &f("radius"))?,
                },
            )
        }
        ObstacleSpec::Capsule {
            name,
            from,
            to,
            radius,
            center,
            orientation,
            rpy,
            ..
        } => {
            let (mut from, mut to) = (position(from, &f("from"))?, position(to, &f("to"))?);
            if let Some(r) = pose_rotation(orientation, rpy, &f)? {
                (from, to) = (r * from, r * to);
            }
            if let Some(c) = center {
                let c = position(c, &f("center"))?;
                (from, to) = (from + c, to + c);
            }
            (
                name,
                ObstacleShape::Capsule {
                    from: position(&from.into(), &f("from"))?,
                    to: position(&to.into(), &f("to"))?,
                    radius: size(*radius, &f("radius"))?,
                },
            )
        }
        ObstacleSpec::Box {
            name,
            center,
            half_extents,
            rpy,
            orientation,
            ..
        } => {
            let rpy = Vec3::new(
                in_range(rpy[0], -1e3, 1e3, &f("rpy[0]"), "rad")?,
                in_range(rpy[1], -1e3, 1e3, &f("rpy[1]"), "rad")?,
                in_range(rpy[2], -1e3, 1e3, &f("rpy[2]"), "rad")?,
            );
            let rotation = match orientation {
                Some(_) if rpy != Vec3::zeros() => {
                    return Err(SpecError::invalid(
                        f("orientation"),
                        "give orientation or rpy, not both",
                    ));
                }
                Some(q) => quaternion(q, &f("orientation"))?,
                None => rot_from_rpy(rpy.x, rpy.y, rpy.z),
            };
            (
                name,
                ObstacleShape::Box {
                    center: position(center, &f("center"))?,
                    half_extents: Vec3::new(
                        size(half_extents[0], &f("half_extents[0]"))?,
                        size(half_extents[1], &f("half_extents[1]"))?,
                        size(half_extents[2], &f("half_extents[2]"))?,
                    ),
                    rotation,
                },
            )
        }
        ObstacleSpec::Mesh { name, .. }
        | ObstacleSpec::ConvexHull { name, .. }
        | ObstacleSpec::PointCloud { name, .. } => (name, super::shapes::shape_from_spec(o, &f)?),
    };
    Ok(Obstacle {
        name: name.clone().unwrap_or_else(|| format!("obstacle{i}")),
        shape,
    })
}
