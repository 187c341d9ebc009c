//! Goal tasks: a task spec with `goal` instead of `path` is planned, not
//! tracked. [`GoalSpec`] is the JSON form (a joint goal `{"q": [...]}`, or
//! a position / pose of a link), [`GoalTask`] the validated problem, and
//! [`GoalTask::solve`] turns a workspace goal into a collision-free
//! configuration (collision-aware IK) and runs the certified planner.

use serde::{Deserialize, Serialize};

use super::spec::TaskSpec;
use super::validate::{check_joint_values, pose_rotation, prepare_robot, world_from_specs};
use super::{Limits, SpecError};
use crate::geometry::World;
use crate::math::{Pose, Vec3};
use crate::plan::goal::{solve_goal, GoalError, GoalIkOptions, WorkspaceGoal};
use crate::plan::{self, MotionValidator, PlanError, PlanOutcome, PlannerOptions};
use crate::robot::{BuiltIns, Robot, RobotResolver};

/// Default position tolerance of a workspace goal [m].
const POSITION_TOLERANCE_M: f64 = 1e-4;
/// Default orientation tolerance of a workspace goal [rad].
const ORIENTATION_TOLERANCE_RAD: f64 = 1e-3;

/// The goal of a goal task: a configuration, or a position (and optionally
/// an orientation) of a link's origin in the world frame.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct GoalSpec {
    /// Goal configuration [rad] (alone: no position or orientation).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q: Option<Vec<f64>>,
    /// Goal position of the link origin, world frame [m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<[f64; 3]>,
    /// Goal orientation of the link, a unit quaternion [x, y, z, w] (with
    /// `position`; not with `rpy`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<[f64; 4]>,
    /// Goal orientation as roll, pitch, yaw [rad] (with `position`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rpy: Option<[f64; 3]>,
    /// The link whose origin reaches the goal; default: the chain's tip.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub link: Option<String>,
    /// Position tolerance [m], in (0, 0.1]; default 1e-4.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position_tolerance_m: Option<f64>,
    /// Orientation tolerance [rad], in (0, 0.5]; default 1e-3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation_tolerance_rad: Option<f64>,
}

/// A validated goal.
#[derive(Clone, Debug, PartialEq)]
pub enum GoalTarget {
    /// This configuration [rad] (within the limits).
    Joints(Vec<f64>),
    /// A link position or pose, solved by collision-aware IK.
    Workspace(WorkspaceGoal),
}

/// A validated goal task, ready to plan.
#[derive(Debug)]
pub struct GoalTask {
    /// Scenario name.
    pub name: String,
    /// The robot model, capsule radii applied.
    pub robot: Robot,
    /// Obstacle scene.
    pub world: World,
    /// Start configuration [rad] (within the limits).
    pub start: Vec<f64>,
    /// The goal.
    pub goal: GoalTarget,
    /// Planner settings (checked).
    pub planner: PlannerOptions,
}

fn in_open_range(v: Option<f64>, default: f64, max: f64, field: &str) -> Result<f64, SpecError> {
    let v = v.unwrap_or(default);
    if v.is_finite() && v > 0.0 && v <= max {
        Ok(v)
    } else {
        Err(SpecError::invalid(field, format!("must be in (0, {max}]")))
    }
}

fn goal_target(spec: &GoalSpec, robot: &Robot) -> Result<GoalTarget, SpecError> {
    let workspace = spec.position.is_some()
        || spec.orientation.is_some()
        || spec.rpy.is_some()
        || spec.link.is_some();
    match (&spec.q, &spec.position) {
        (Some(_), _) if workspace => Err(SpecError::invalid(
            "goal",
            "give q or a position (with orientation), not both",
        )),
        (Some(q), None) => {
            check_joint_values(q, robot, "goal.q", true)?;
            Ok(GoalTarget::Joints(q.clone()))
        }
        (None, None) => Err(SpecError::invalid(
            "goal",
            "give q or position (an orientation needs a position)",
        )),
        (_, Some(p)) => {
            if !p.iter().all(|v| v.is_finite() && v.abs() <= 1e3) {
                return Err(SpecError::invalid(
                    "goal.position",
                    "must be finite numbers within +-1000 [m]",
                ));
            }
            let (frame, pose_frame_link) = match &spec.link {
                None => (robot.dof(), robot.pose_n_tip),
                Some(name) => {
                    let link = robot
                        .links
                        .iter()
                        .find(|l| &l.name == name)
                        .ok_or_else(|| {
                            SpecError::invalid("goal.link", format!("unknown link '{name}'"))
                        })?;
                    (link.frame, link.pose_frame_link)
                }
            };
            let f = |k: &str| format!("goal.{k}");
            let rotation_w = pose_rotation(&spec.orientation, &spec.rpy, &f)?;
            Ok(GoalTarget::Workspace(WorkspaceGoal {
                frame,
                pose_frame_link,
                position_w: Vec3::from(*p),
                rotation_w,
                position_tolerance_m: in_open_range(
                    spec.position_tolerance_m,
                    POSITION_TOLERANCE_M,
                    0.1,
                    "goal.position_tolerance_m",
                )?,
                orientation_tolerance_rad: in_open_range(
                    spec.orientation_tolerance_rad,
                    ORIENTATION_TOLERANCE_RAD,
                    0.5,
                    "goal.orientation_tolerance_rad",
                )?,
            }))
        }
    }
}

/// The error of a start or goal state, naming its field.
fn state_error(e: PlanError, robot: &Robot) -> SpecError {
    let which = e.which();
    let field = match &e {
        PlanError::JointLimit { joint, .. } => robot
            .joints
            .iter()
            .position(|j| &j.name == joint)
            .map_or_else(|| format!("{which}.q"), |i| format!("{which}.q[{i}]")),
        PlanError::TooManySamples { .. } => which.to_string(),
        _ => format!("{which}.q"),
    };
    SpecError::invalid(field, e.to_string())
}

impl GoalTask {
    /// Validate a spec with `goal` against `limits` (built-in robots only).
    pub fn from_spec(spec: &TaskSpec, limits: &Limits) -> Result<Self, SpecError> {
        Self::from_spec_in(spec, limits, &BuiltIns)
    }

    /// Validate a spec with `goal` against `limits`, resolving `robot`
    /// through `robots`. Errors name the field (`goal.q[3]`,
    /// `planner.range`, `start.q`).
    pub fn from_spec_in(
        spec: &TaskSpec,
        limits: &Limits,
        robots: &dyn RobotResolver,
    ) -> Result<Self, SpecError> {
        let Some(goal) = &spec.goal else {
            return Err(SpecError::invalid("goal", "missing"));
        };
        for (given, field) in [
            (spec.path.is_some(), "path"),
            (spec.timing.is_some(), "timing"),
            (spec.task.is_some(), "task"),
            (spec.posture.is_some(), "posture"),
        ] {
            if given {
                return Err(SpecError::invalid(
                    field,
                    "a goal task has no path, timing, task or posture: give path or goal",
                ));
            }
        }
        let robot = prepare_robot(spec, robots)?;
        if spec.start.seed.is_some() || spec.start.ik.is_some() {
            return Err(SpecError::invalid(
                "start.seed",
                "a goal task starts at start.q (no IK seed)",
            ));
        }
        let start = match &spec.start.q {
            Some(q) => {
                check_joint_values(q, &robot, "start.q", true)?;
                q.clone()
            }
            None => robot
                .named_state("ready")
                .map(<[f64]>::to_vec)
                .ok_or_else(|| {
                    SpecError::invalid("start.q", "missing (the robot has no ready state)")
                })?,
        };
        let goal = goal_target(goal, &robot)?;
        let planner = spec.planner.unwrap_or_default();
        limits.check_planner(&planner)?;
        let world = match &spec.scene {
            None => world_from_specs(&spec.obstacles, limits)?,
            Some(scene) => {
                let all = super::scene::task_obstacles(Some(scene), &spec.obstacles, limits)?;
                world_from_specs(&all, limits)?
            }
        };
        if world.is_moving() {
            return Err(SpecError::invalid(
                "obstacles",
                "a goal task plans in a static scene: no motion",
            ));
        }
        Ok(Self {
            name: spec.name.clone().unwrap_or_else(|| "goal task".into()),
            robot,
            world,
            start,
            goal,
            planner,
        })
    }

    /// The goal configuration: the joint goal, or the first collision-free
    /// IK solution of the workspace goal (seeded at the start, then at
    /// random configurations from the planner's seed).
    pub fn goal_configuration(&self) -> Result<Vec<f64>, SpecError> {
        self.goal_configuration_with(None)
    }

    /// [`Self::goal_configuration`], whose IK stops refining soon after
    /// `cancel` is set.
    pub fn goal_configuration_with(
        &self,
        cancel: Option<&std::sync::atomic::AtomicBool>,
    ) -> Result<Vec<f64>, SpecError> {
        match &self.goal {
            GoalTarget::Joints(q) => Ok(q.clone()),
            GoalTarget::Workspace(goal) => {
                let mut validator = MotionValidator::new(
                    &self.robot,
                    &self.world,
                    plan::ValidatorOptions {
                        clearance_m: self.planner.clearance_m,
                        ..plan::ValidatorOptions::default()
                    },
                )
                .with_cancel(cancel);
                let ik = GoalIkOptions {
                    seed: self.planner.seed,
                    ..GoalIkOptions::default()
                };
                solve_goal(&mut validator, goal, &self.start, &ik).map_err(|e| {
                    let field = match e {
                        GoalError::Unreachable { .. } => "goal.position",
                        _ => "goal",
                    };
                    SpecError::invalid(field, e.to_string())
                })
            }
        }
    }

    /// Plan the task: the goal configuration, then search, simplification,
    /// timing and the clearance report. A start or goal in collision or an
    /// unreachable goal is an error naming the field; no solution within
    /// the time limit is an outcome (`solved: false`).
    pub fn solve(&self) -> Result<(Vec<f64>, PlanOutcome), SpecError> {
        self.solve_with(None)
    }

    /// [`Self::solve`], stopping soon after `cancel` is set.
    pub fn solve_with(
        &self,
        cancel: Option<&std::sync::atomic::AtomicBool>,
    ) -> Result<(Vec<f64>, PlanOutcome), SpecError> {
        let goal = self.goal_configuration_with(cancel)?;
        let out = plan::solve_with(
            &self.robot,
            &self.world,
            &self.start,
            &goal,
            &self.planner,
            cancel,
        )
        .map_err(|e| state_error(e, &self.robot))?;
        Ok((goal, out))
    }

    /// The link pose the goal asks for, when it is a workspace goal.
    pub fn goal_pose(&self) -> Option<Pose> {
        match &self.goal {
            GoalTarget::Joints(_) => None,
            GoalTarget::Workspace(g) => Some(Pose::from_parts(
                g.position_w.into(),
                g.rotation_w.unwrap_or_else(crate::math::Rot3::identity),
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(json: &str) -> TaskSpec {
        TaskSpec::from_json(json).unwrap()
    }

    fn task(json: &str) -> Result<GoalTask, SpecError> {
        GoalTask::from_spec_in(&spec(json), &Limits::default(), &BuiltIns)
    }

    #[test]
    fn bad_goals_name_their_field() {
        let base = r#""robot": "panda", "start": {"q": [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}"#;
        let cases = [
            (r#""goal": {"q": [0, 0, 0, 0.5, 0, 1, 0]}"#, "goal.q[3]"),
            (r#""goal": {"q": [0, 0, 0]}"#, "goal.q"),
            (r#""goal": {}"#, "goal"),
            (
                r#""goal": {"q": [0, 0, 0, -1, 0, 1, 0], "position": [0.3, 0, 0.5]}"#,
                "goal",
            ),
            (
                r#""goal": {"position": [0.3, 0, 0.5], "link": "nope"}"#,
                "goal.link",
            ),
            (
                r#""goal": {"position": [0.3, 0, 0.5], "orientation": [0, 0, 0, 0]}"#,
                "goal.orientation",
            ),
            (
                r#""goal": {"position": [0.3, 0, 0.5], "position_tolerance_m": 0}"#,
                "goal.position_tolerance_m",
            ),
            (
                r#""goal": {"q": [0, 0, 0, -1, 0, 1, 0]}, "planner": {"range": -1}"#,
                "planner.range",
            ),
            (
                r#""goal": {"q": [0, 0, 0, -1, 0, 1, 0]}, "planner": {"goal_bias": 2}"#,
                "planner.goal_bias",
            ),
            (
                r#""goal": {"q": [0, 0, 0, -1, 0, 1, 0]}, "planner": {"time_limit_s": 0}"#,
                "planner.time_limit_s",
            ),
            (
                r#""goal": {"q": [0, 0, 0, -1, 0, 1, 0]}, "path": {"type": "line", "from": [0, 0, 0], "to": [0, 0, 1]}"#,
                "path",
            ),
        ];
        for (goal, field) in cases {
            let err = task(&format!("{{{base}, {goal}}}")).unwrap_err();
            assert_eq!(err.field, field, "{goal}: {err}");
        }
        let err = task(r#"{"robot": "panda", "start": {"q": [0, 0, 0, -1, 0, 1, 9]}, "goal": {"q": [0, 0, 0, -1, 0, 1, 0]}}"#)
            .unwrap_err();
        assert_eq!(err.field, "start.q[6]", "{err}");
    }

    #[test]
    fn a_path_task_with_goal_or_planner_is_refused_by_task_validation() {
        let study = crate::task::scenario("study").unwrap();
        let mut s = spec(study);
        s.planner = Some(PlannerOptions::default());
        let err = crate::task::Task::from_spec(&s, &Limits::default()).unwrap_err();
        assert_eq!(err.field, "planner");
        s.planner = None;
        s.path = None;
        let err = crate::task::Task::from_spec(&s, &Limits::default()).unwrap_err();
        assert_eq!(err.field, "path");
    }

    #[test]
    fn a_position_goal_is_reached_by_a_certified_plan() {
        let t = task(
            r#"{"robot": "panda", "goal": {"position": [0.4, 0.2, 0.4]},
                "obstacles": [{"shape": "sphere", "center": [0.3, -0.3, 0.3], "radius": 0.08}]}"#,
        )
        .unwrap();
        let (q, out) = t.solve().unwrap();
        assert!(out.solved && out.certified, "{:?}", out.failure);
        let GoalTarget::Workspace(g) = &t.goal else {
            panic!("workspace goal expected");
        };
        let (pos, _) = plan::goal::goal_residual(&t.robot, g, &q);
        assert!(pos <= 1e-4, "{pos}");
        let last = out.samples.last().unwrap();
        for (a, b) in last.q.iter().zip(&q) {
            assert!((a - b).abs() < 1e-9, "the motion ends at the goal");
        }
        assert!(out.clearance.unwrap().min_m > 0.0);
    }

    #[test]
    fn an_unreachable_or_colliding_goal_is_an_error_naming_it() {
        let err = task(r#"{"robot": "panda", "goal": {"position": [3, 0, 0.5]}}"#)
            .unwrap()
            .solve()
            .unwrap_err();
        assert_eq!(err.field, "goal.position", "{err}");
        // A ball around the goal configuration's hand; the start turned away.
        let robot = crate::robot::builtin("panda").unwrap();
        let goal = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
        let poses = robot.forward_kinematics(&goal).unwrap();
        let hand = (poses[robot.dof()] * robot.pose_n_tip).translation.vector;
        let json = format!(
            r#"{{"robot": "panda", "goal": {{"q": {goal:?}}},
                "start": {{"q": [2.0, -0.785, 0, -2.356, 0, 1.571, 0.785]}},
                "obstacles": [{{"shape": "sphere", "center": [{}, {}, {}], "radius": 0.05}}]}}"#,
            hand.x, hand.y, hand.z
        );
        let err = task(&json).unwrap().solve().unwrap_err();
        assert_eq!(err.field, "goal.q", "{err}");
    }
}
