//! MoveIt's formats: a `moveit_msgs/PlanningScene` (world collision objects
//! with primitive poses, the allowed collision matrix) and a
//! `moveit_msgs/MotionPlanRequest` (start joint state; joint, position and
//! orientation goal constraints), as YAML or JSON, validated into a
//! [`MoveitProblem`]: the robot with the scene's allowed pairs, the world,
//! the start and the goal. Errors name the field (`scene.world.
//! collision_objects[2].primitives[0].dimensions`).
//!
//! Primitives map onto the obstacle shapes: box `dimensions` are full sizes
//! (x, y, z), cylinder `dimensions` are (height, radius) with the axis along
//! the local z, sphere `dimensions` are (radius). Quaternions are x, y, z, w.
//! Positions and quaternions may be lists or `{x, y, z(, w)}` maps; the
//! primitive `type` a name (`box`) or MoveIt's number (1 box, 2 sphere,
//! 3 cylinder). Fields MoveIt has and planning does not use are ignored.

use std::collections::{BTreeMap, HashSet};

use serde::Deserialize;

use crate::geometry::{GeometryError, Obstacle, ObstacleShape, World};
use crate::math::{Pose, Rot3, Vec3};
use crate::plan::goal::{solve_goal, GoalIkOptions, WorkspaceGoal};
use crate::plan::{self, MotionValidator, PlanOutcome, PlannerOptions, ValidatorOptions};
use crate::robot::{DisabledPair, Robot};

use super::{SpecError, SpecErrorKind};

/// A 3-vector as a list or a `{x, y, z}` map.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
enum Xyz {
    List(Vec<f64>),
    Map { x: f64, y: f64, z: f64 },
}

/// A quaternion as a list (x, y, z, w) or a `{x, y, z, w}` map.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
enum Quat {
    List(Vec<f64>),
    Map { x: f64, y: f64, z: f64, w: f64 },
}

#[derive(Clone, Debug, Deserialize)]
struct PoseMsg {
    #[serde(default)]
    position: Option<Xyz>,
    #[serde(default)]
    orientation: Option<Quat>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
enum PrimitiveType {
    Name(String),
    Number(u8),
}

#[derive(Clone, Debug, Deserialize)]
struct Primitive {
    #[serde(rename = "type")]
    kind: PrimitiveType,
    #[serde(default)]
    dimensions: Vec<f64>,
}

#[derive(Clone, Debug, Deserialize)]
struct CollisionObject {
    #[serde(default)]
    id: String,
    #[serde(default)]
    pose: Option<PoseMsg>,
    #[serde(default)]
    primitives: Vec<Primitive>,
    #[serde(default)]
    primitive_poses: Vec<PoseMsg>,
    #[serde(default)]
    meshes: Vec<serde_norway::Value>,
    #[serde(default)]
    operation: Option<serde_norway::Value>,
}

#[derive(Clone, Debug, Default, Deserialize)]
struct WorldMsg {
    #[serde(default)]
    collision_objects: Vec<CollisionObject>,
}

#[derive(Clone, Debug, Default, Deserialize)]
struct Acm {
    #[serde(default)]
    entry_names: Vec<String>,
    #[serde(default)]
    entry_values: Vec<AcmRow>,
}

/// A row of the matrix: a list of booleans or `{enabled: [...]}` (ROS 2).
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
enum AcmRow {
    List(Vec<bool>),
    Enabled { enabled: Vec<bool> },
}

impl AcmRow {
    fn values(&self) -> &[bool] {
        match self {
            AcmRow::List(v) | AcmRow::Enabled { enabled: v } => v,
        }
    }
}

/// The parts of a `moveit_msgs/PlanningScene` nullpath reads.
#[derive(Clone, Debug, Default, Deserialize)]
pub struct PlanningScene {
    #[serde(default)]
    world: WorldMsg,
    #[serde(default)]
    allowed_collision_matrix: Option<Acm>,
}

#[derive(Clone, Debug, Default, Deserialize)]
struct JointState {
    #[serde(default)]
    name: Vec<String>,
    #[serde(default)]
    position: Vec<f64>,
}

#[derive(Clone, Debug, Default, Deserialize)]
struct RobotState {
    #[serde(default)]
    joint_state: JointState,
}

#[derive(Clone, Debug, Deserialize)]
struct JointConstraint {
    joint_name: String,
    position: f64,
    #[serde(default)]
    tolerance_above: Option<f64>,
    #[serde(default)]
    tolerance_below: Option<f64>,
}

#[derive(Clone, Debug, Default, Deserialize)]
struct BoundingVolume {
    #[serde(default)]
    primitives: Vec<Primitive>,
    #[serde(default)]
    primitive_poses: Vec<PoseMsg>,
}

#[derive(Clone, Debug, Deserialize)]
struct PositionConstraint {
    link_name: String,
    #[serde(default)]
    target_point_offset: Option<Xyz>,
    #[serde(default)]
    constraint_region: BoundingVolume,
}

#[derive(Clone, Debug, Deserialize)]
struct OrientationConstraint {
    link_name: String,
    orientation: Quat,
    #[serde(default)]
    absolute_x_axis_tolerance: Option<f64>,
    #[serde(default)]
    absolute_y_axis_tolerance: Option<f64>,
    #[serde(default)]
    absolute_z_axis_tolerance: Option<f64>,
}

#[derive(Clone, Debug, Default, Deserialize)]
struct Constraints {
    #[serde(default)]
    joint_constraints: Vec<JointConstraint>,
    #[serde(default)]
    position_constraints: Vec<PositionConstraint>,
    #[serde(default)]
    orientation_constraints: Vec<OrientationConstraint>,
}

/// The parts of a `moveit_msgs/MotionPlanRequest` nullpath reads.
#[derive(Clone, Debug, Default, Deserialize)]
pub struct MotionPlanRequest {
    #[serde(default)]
    start_state: RobotState,
    #[serde(default)]
    goal_constraints: Vec<Constraints>,
}

/// The goal of a MoveIt request.
#[derive(Clone, Debug, PartialEq)]
pub enum MoveitGoal {
    /// A joint configuration [rad].
    Joints(Vec<f64>),
    /// A link position (and orientation), solved by IK at planning time.
    Workspace(WorkspaceGoal),
}

/// A validated MoveIt problem.
#[derive(Clone, Debug)]
pub struct MoveitProblem {
    /// The robot, the scene's allowed link pairs added to its disabled pairs.
    pub robot: Robot,
    /// The scene's collision objects.
    pub world: World,
    /// Start configuration [rad].
    pub start: Vec<f64>,
    /// The goal.
    pub goal: MoveitGoal,
}

fn syntax(field: &str, message: String) -> SpecError {
    SpecError {
        field: field.into(),
        message,
        kind: SpecErrorKind::Syntax,
    }
}

fn join(prefix: &str, path: &str) -> String {
    if path.is_empty() || path == "." {
        prefix.to_string()
    } else {
        format!("{prefix}.{path}")
    }
}

/// Parse YAML (JSON is YAML too) into `T`; errors name `prefix` and the
/// path inside it. Malformed YAML is a syntax error (HTTP 400), a document
/// of the wrong shape an invalid one (422).
pub fn parse_yaml<T: serde::de::DeserializeOwned>(
    text: &str,
    prefix: &str,
) -> Result<T, SpecError> {
    // Checked first: the YAML parser's time grows faster than the size of
    // a deeply nested document, and serde recurses per level.
    crate::depth::check_yaml(text, crate::depth::MAX_YAML_DEPTH)
        .map_err(|e| SpecError::invalid(prefix, format!("YAML {e}")))?;
    let de = serde_norway::Deserializer::from_str(text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        let message = inner.to_string();
        // serde_norway has no public error kind: its scanner and parser
        // errors say "while scanning" / "while parsing" (or end of stream).
        let malformed = ["while scanning", "while parsing", "end of stream"]
            .iter()
            .any(|m| message.contains(m));
        if malformed {
            syntax(prefix, format!("malformed YAML: {message}"))
        } else {
            SpecError::invalid(join(prefix, &path), message)
        }
    })
}

/// Parse a document given as a JSON value: a string holds YAML (or JSON)
/// text, an object is the message itself, anything else is an error.
pub fn parse_value<T: serde::de::DeserializeOwned>(
    value: &serde_json::Value,
    prefix: &str,
) -> Result<T, SpecError> {
    match value {
        serde_json::Value::String(text) => parse_yaml(text, prefix),
        // Not an array of the message's fields (see `strict`).
        serde_json::Value::Object(_) => serde_path_to_error::deserialize(value).map_err(|e| {
            let path = e.path().to_string();
            SpecError::invalid(join(prefix, &path), e.into_inner().to_string())
        }),
        _ => Err(SpecError::invalid(prefix, "must be an object or YAML text")),
    }
}

fn vec3(v: &Xyz, field: &str) -> Result<Vec3, SpecError> {
    let v = match v {
        Xyz::List(l) if l.len() == 3 => Vec3::new(l[0], l[1], l[2]),
        Xyz::List(_) => return Err(SpecError::invalid(field, "must have 3 values")),
        Xyz::Map { x, y, z } => Vec3::new(*x, *y, *z),
    };
    if v.iter()
        .all(|c| c.is_finite() && c.abs() <= crate::geometry::MAX_COORD_M)
    {
        Ok(v)
    } else {
        Err(SpecError::invalid(
            field,
            "must be finite, within +-1e6 [m]",
        ))
    }
}

fn rotation(q: &Quat, field: &str) -> Result<Rot3, SpecError> {
    let (x, y, z, w) = match q {
        Quat::List(l) if l.len() == 4 => (l[0], l[1], l[2], l[3]),
        Quat::List(_) => return Err(SpecError::invalid(field, "must have 4 values (x, y, z, w)")),
        Quat::Map { x, y, z, w } => (*x, *y, *z, *w),
    };
    let norm = (x * x + y * y + z * z + w * w).sqrt();
    if !(norm.is_finite() && norm > 1e-9) {
        return Err(SpecError::invalid(
            field,
            "must be a finite, non-zero quaternion (x, y, z, w)",
        ));
    }
    let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
    Ok(q.to_rotation_matrix())
}

fn pose(p: &PoseMsg, field: &str) -> Result<Pose, SpecError> {
    let t = match &p.position {
        Some(v) => vec3(v, &format!("{field}.position"))?,
        None => Vec3::zeros(),
    };
    let r = match &p.orientation {
        Some(q) => rotation(q, &format!("{field}.orientation"))?,
        None => Rot3::identity(),
    };
    Ok(Pose::from_parts(t.into(), r))
}

/// `box`, `sphere`, `cylinder` (names or MoveIt's numbers 1, 2, 3).
fn primitive_kind(p: &Primitive, field: &str) -> Result<&'static str, SpecError> {
    let kind = match &p.kind {
        PrimitiveType::Name(n) => match n.to_ascii_lowercase().as_str() {
            "box" => "box",
            "sphere" => "sphere",
            "cylinder" => "cylinder",
            _ => "",
        },
        PrimitiveType::Number(1) => "box",
        PrimitiveType::Number(2) => "sphere",
        PrimitiveType::Number(3) => "cylinder",
        PrimitiveType::Number(_) => "",
    };
    if kind.is_empty() {
        return Err(SpecError::invalid(
            format!("{field}.type"),
            "unsupported primitive: box, sphere or cylinder (1, 2, 3)",
        ));
    }
    let need = match kind {
        "box" => 3,
        "sphere" => 1,
        _ => 2,
    };
    if p.dimensions.len() != need {
        return Err(SpecError::invalid(
            format!("{field}.dimensions"),
            format!("a {kind} has {need} dimensions"),
        ));
    }
    Ok(kind)
}

/// The world of a scene; errors name `scene.world.collision_objects[i]...`.
fn scene_world(scene: &PlanningScene) -> Result<World, SpecError> {
    let mut obstacles = Vec::new();
    let mut fields = Vec::new();
    for (i, obj) in scene.world.collision_objects.iter().enumerate() {
        let f = format!("scene.world.collision_objects[{i}]");
        if let Some(op) = &obj.operation {
            // ADD (0) or absent; REMOVE, APPEND, MOVE belong to diffs.
            let add = matches!(op, serde_norway::Value::Number(n) if n.as_u64() == Some(0))
                || matches!(op, serde_norway::Value::String(s) if s.eq_ignore_ascii_case("add"));
            if !add {
                return Err(SpecError::invalid(
                    format!("{f}.operation"),
                    "only ADD (0) objects are supported",
                ));
            }
        }
        if !obj.meshes.is_empty() {
            return Err(SpecError::invalid(
                format!("{f}.meshes"),
                "mesh collision objects are not supported yet: use primitives",
            ));
        }
        if obj.primitives.len() != obj.primitive_poses.len() {
            return Err(SpecError::invalid(
                format!("{f}.primitive_poses"),
                "needs one pose per primitive",
            ));
        }
        let pose_w_obj = match &obj.pose {
            Some(p) => pose(p, &format!("{f}.pose"))?,
            None => Pose::identity(),
        };
        for (k, (prim, p)) in obj.primitives.iter().zip(&obj.primitive_poses).enumerate() {
            let pf = format!("{f}.primitives[{k}]");
            let kind = primitive_kind(prim, &pf)?;
            let pose_w = pose_w_obj * pose(p, &format!("{f}.primitive_poses[{k}]"))?;
            let center = pose_w.translation.vector;
            let d = &prim.dimensions;
            let shape = match kind {
                "box" => ObstacleShape::Box {
                    center,
                    half_extents: Vec3::new(d[0], d[1], d[2]) * 0.5,
                    rotation: pose_w.rotation,
                },
                "sphere" => ObstacleShape::Sphere {
                    center,
                    radius: d[0],
                },
                _ => ObstacleShape::Cylinder {
                    center,
                    axis: pose_w.rotation * Vec3::z(),
                    radius: d[1],
                    height: d[0],
                },
            };
            let name = if obj.primitives.len() == 1 {
                obj.id.clone()
            } else {
                format!("{}_{k}", obj.id)
            };
            obstacles.push(Obstacle { name, shape });
            fields.push(pf);
        }
    }
    World::new(&obstacles).map_err(|e| match e {
        GeometryError::BadSize { index, .. } => SpecError::invalid(
            format!("{}.dimensions", fields[index]),
            "sizes must be in [1e-9, 1e6] [m] (box: full sizes; cylinder: height, radius)",
        ),
        GeometryError::BadVector { index, .. } => {
            SpecError::invalid(fields[index].clone(), e.to_string())
        }
        #[allow(unreachable_patterns)]
        _ => SpecError::invalid("scene.world", e.to_string()),
    })
}

/// `robot` with the scene's allowed link-link pairs disabled. Entries that
/// name no link of the robot (objects) are skipped: their pairs stay
/// checked, which is conservative.
fn with_acm(robot: &Robot, scene: &PlanningScene) -> Result<Robot, SpecError> {
    let mut robot = robot.clone();
    let Some(acm) = &scene.allowed_collision_matrix else {
        return Ok(robot);
    };
    let n = acm.entry_names.len();
    if acm.entry_values.len() != n {
        return Err(SpecError::invalid(
            "scene.allowed_collision_matrix.entry_values",
            format!("needs {n} rows, one per entry name"),
        ));
    }
    let links: HashSet<&str> = robot.capsules.iter().map(|c| c.link.as_str()).collect();
    let mut extra = Vec::new();
    for (i, row) in acm.entry_values.iter().enumerate() {
        if row.values().len() != n {
            return Err(SpecError::invalid(
                format!("scene.allowed_collision_matrix.entry_values[{i}]"),
                format!("needs {n} values"),
            ));
        }
        for (j, allowed) in row.values().iter().enumerate() {
            let (a, b) = (&acm.entry_names[i], &acm.entry_names[j]);
            // A pair counts as allowed only when both rows say so.
            let symmetric = acm.entry_values[j].values().get(i) == Some(&true);
            if i < j
                && *allowed
                && symmetric
                && links.contains(a.as_str())
                && links.contains(b.as_str())
            {
                extra.push(DisabledPair {
                    link1: a.clone(),
                    link2: b.clone(),
                    reason: "AllowedCollisionMatrix".into(),
                });
            }
        }
    }
    robot.disabled_pairs.extend(extra);
    robot.self_pairs = robot.checked_pairs();
    Ok(robot)
}

/// Values of joints the robot holds fixed (not on its chain), by name: the
/// built-in Panda's fingers are fixed at 0.065 m (`assets/robots/panda`).
fn fixed_joint_value(robot: &Robot, joint: &str) -> Option<f64> {
    let panda_fingers = ["panda_finger_joint1", "panda_finger_joint2"];
    (robot.name == "panda" && panda_fingers.contains(&joint)).then_some(0.065)
}

/// Tolerance on a fixed joint's value [rad or m].
const FIXED_JOINT_TOLERANCE: f64 = 1e-6;

/// The start configuration of a request: every chain joint named once;
/// fixed joints accepted when they match.
fn start_of(robot: &Robot, request: &MotionPlanRequest) -> Result<Vec<f64>, SpecError> {
    let js = &request.start_state.joint_state;
    let f = "request.start_state.joint_state";
    if js.name.len() != js.position.len() {
        return Err(SpecError::invalid(
            format!("{f}.position"),
            format!(
                "{} positions for {} names",
                js.position.len(),
                js.name.len()
            ),
        ));
    }
    let mut q: Vec<Option<f64>> = vec![None; robot.dof()];
    for (i, (name, &value)) in js.name.iter().zip(&js.position).enumerate() {
        if let Some(j) = robot.joints.iter().position(|j| &j.name == name) {
            if q[j].is_some() {
                return Err(SpecError::invalid(
                    format!("{f}.name[{i}]"),
                    "joint given twice",
                ));
            }
            q[j] = Some(value);
        } else if let Some(fixed) = fixed_joint_value(robot, name) {
            if (value - fixed).abs() > FIXED_JOINT_TOLERANCE {
                return Err(SpecError::invalid(
                    format!("{f}.position[{i}]"),
                    format!("joint '{name}' is fixed at {fixed} in this robot"),
                ));
            }
        } else {
            return Err(SpecError::invalid(
                format!("{f}.name[{i}]"),
                format!(
                    "unknown joint '{name}' (joints: {})",
                    robot.joint_names().join(", ")
                ),
            ));
        }
    }
    let missing: Vec<&str> = robot
        .joints
        .iter()
        .zip(&q)
        .filter(|(_, v)| v.is_none())
        .map(|(j, _)| j.name.as_str())
        .collect();
    if !missing.is_empty() {
        return Err(SpecError::invalid(
            format!("{f}.name"),
            format!("missing joints: {}", missing.join(", ")),
        ));
    }
    let q: Vec<f64> = q.into_iter().flatten().collect();
    check_limits(robot, &q, &format!("{f}.position"))?;
    Ok(q)
}

fn check_limits(robot: &Robot, q: &[f64], field: &str) -> Result<(), SpecError> {
    for (i, (v, j)) in q.iter().zip(&robot.joints).enumerate() {
        if !(v.is_finite() && *v >= j.lower && *v <= j.upper) {
            return Err(SpecError::invalid(
                format!("{field}[{i}]"),
                format!(
                    "joint '{}' must be within its limits [{}, {}]",
                    j.name, j.lower, j.upper
                ),
            ));
        }
    }
    Ok(())
}

/// The goal of a request (its first goal constraint set).
fn goal_of(robot: &Robot, request: &MotionPlanRequest) -> Result<MoveitGoal, SpecError> {
    let Some(c) = request.goal_constraints.first() else {
        return Err(SpecError::invalid(
            "request.goal_constraints",
            "needs one set of goal constraints",
        ));
    };
    let f = "request.goal_constraints[0]";
    if !c.joint_constraints.is_empty() {
        let mut q: BTreeMap<usize, f64> = BTreeMap::new();
        for (i, jc) in c.joint_constraints.iter().enumerate() {
            let jf = format!("{f}.joint_constraints[{i}]");
            for (tol, name) in [
                (jc.tolerance_above, "tolerance_above"),
                (jc.tolerance_below, "tolerance_below"),
            ] {
                if tol.is_some_and(|t| !(t.is_finite() && t >= 0.0)) {
                    return Err(SpecError::invalid(
                        format!("{jf}.{name}"),
                        "must be finite and >= 0",
                    ));
                }
            }
            if let Some(j) = robot.joints.iter().position(|j| j.name == jc.joint_name) {
                let joint = &robot.joints[j];
                if !(jc.position.is_finite()
                    && jc.position >= joint.lower
                    && jc.position <= joint.upper)
                {
                    return Err(SpecError::invalid(
                        format!("{jf}.position"),
                        format!(
                            "joint '{}' must be within its limits [{}, {}]",
                            joint.name, joint.lower, joint.upper
                        ),
                    ));
                }
                if q.insert(j, jc.position).is_some() {
                    return Err(SpecError::invalid(
                        format!("{jf}.joint_name"),
                        "joint given twice",
                    ));
                }
            } else if let Some(fixed) = fixed_joint_value(robot, &jc.joint_name) {
                if (jc.position - fixed).abs() > FIXED_JOINT_TOLERANCE {
                    return Err(SpecError::invalid(
                        format!("{jf}.position"),
                        format!(
                            "joint '{}' is fixed at {fixed} in this robot",
                            jc.joint_name
                        ),
                    ));
                }
            } else {
                return Err(SpecError::invalid(
                    format!("{jf}.joint_name"),
                    format!(
                        "unknown joint '{}' (joints: {})",
                        jc.joint_name,
                        robot.joint_names().join(", ")
                    ),
                ));
            }
        }
        if q.len() != robot.dof() {
            let missing: Vec<&str> = robot
                .joints
                .iter()
                .enumerate()
                .filter(|(j, _)| !q.contains_key(j))
                .map(|(_, j)| j.name.as_str())
                .collect();
            return Err(SpecError::invalid(
                format!("{f}.joint_constraints"),
                format!("missing joints: {}", missing.join(", ")),
            ));
        }
        return Ok(MoveitGoal::Joints(q.into_values().collect()));
    }
    let Some(pc) = c.position_constraints.first() else {
        return Err(SpecError::invalid(
            f,
            "needs joint_constraints or a position_constraint",
        ));
    };
    let pf = format!("{f}.position_constraints[0]");
    let link = robot
        .links
        .iter()
        .find(|l| l.name == pc.link_name)
        .ok_or_else(|| {
            SpecError::invalid(
                format!("{pf}.link_name"),
                format!("unknown link '{}'", pc.link_name),
            )
        })?;
    let offset = match &pc.target_point_offset {
        Some(v) => vec3(v, &format!("{pf}.target_point_offset"))?,
        None => Vec3::zeros(),
    };
    let region = &pc.constraint_region;
    let (Some(prim), Some(rp)) = (region.primitives.first(), region.primitive_poses.first()) else {
        return Err(SpecError::invalid(
            format!("{pf}.constraint_region"),
            "needs a primitive and its pose",
        ));
    };
    let rf = format!("{pf}.constraint_region.primitives[0]");
    let kind = primitive_kind(prim, &rf)?;
    let tolerance = match kind {
        "sphere" => prim.dimensions[0],
        "box" => {
            prim.dimensions
                .iter()
                .cloned()
                .fold(f64::INFINITY, f64::min)
                * 0.5
        }
        _ => prim.dimensions[1].min(prim.dimensions[0] * 0.5),
    };
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(SpecError::invalid(
            format!("{rf}.dimensions"),
            "must be finite and > 0 [m]",
        ));
    }
    let target = pose(rp, &format!("{pf}.constraint_region.primitive_poses[0]"))?;
    let (rotation_w, orientation_tolerance_rad) = match c.orientation_constraints.first() {
        None => (None, f64::INFINITY),
        Some(oc) => {
            let of = format!("{f}.orientation_constraints[0]");
            if oc.link_name != pc.link_name {
                return Err(SpecError::invalid(
                    format!("{of}.link_name"),
                    "must name the position constraint's link",
                ));
            }
            let tol = [
                oc.absolute_x_axis_tolerance,
                oc.absolute_y_axis_tolerance,
                oc.absolute_z_axis_tolerance,
            ]
            .into_iter()
            .flatten()
            .fold(f64::INFINITY, f64::min);
            let tol = if tol.is_finite() { tol } else { 1e-3 };
            if tol <= 0.0 {
                return Err(SpecError::invalid(
                    format!("{of}.absolute_x_axis_tolerance"),
                    "tolerances must be > 0 [rad]",
                ));
            }
            (
                Some(rotation(&oc.orientation, &format!("{of}.orientation"))?),
                tol,
            )
        }
    };
    Ok(MoveitGoal::Workspace(WorkspaceGoal {
        frame: link.frame,
        pose_frame_link: link.pose_frame_link * Pose::from_parts(offset.into(), Rot3::identity()),
        position_w: target.translation.vector,
        rotation_w,
        // Well inside the region: the IK's residual is far smaller.
        position_tolerance_m: tolerance.min(1e-4),
        orientation_tolerance_rad: orientation_tolerance_rad.min(1e-3),
    }))
}

impl MoveitProblem {
    /// Validate a parsed scene and request for `robot`.
    pub fn new(
        robot: &Robot,
        scene: &PlanningScene,
        request: &MotionPlanRequest,
    ) -> Result<Self, SpecError> {
        let world = scene_world(scene)?;
        let robot = with_acm(robot, scene)?;
        let start = start_of(&robot, request)?;
        let goal = goal_of(&robot, request)?;
        Ok(Self {
            robot,
            world,
            start,
            goal,
        })
    }

    /// Parse and validate a scene and a request given as YAML (or JSON) text.
    pub fn from_yaml(robot: &Robot, scene: &str, request: &str) -> Result<Self, SpecError> {
        let scene: PlanningScene = parse_yaml(scene, "scene")?;
        let request: MotionPlanRequest = parse_yaml(request, "request")?;
        Self::new(robot, &scene, &request)
    }
}

impl MoveitProblem {
    /// The goal configuration: the joint goal, or a collision-free IK
    /// solution of the workspace goal (seeded at the start).
    pub fn goal_configuration(&self, options: &PlannerOptions) -> Result<Vec<f64>, SpecError> {
        match &self.goal {
            MoveitGoal::Joints(q) => Ok(q.clone()),
            MoveitGoal::Workspace(goal) => {
                let mut validator = MotionValidator::new(
                    &self.robot,
                    &self.world,
                    ValidatorOptions {
                        clearance_m: options.clearance_m,
                        ..ValidatorOptions::default()
                    },
                );
                let ik = GoalIkOptions {
                    seed: options.seed,
                    ..GoalIkOptions::default()
                };
                solve_goal(&mut validator, goal, &self.start, &ik).map_err(|e| {
                    SpecError::invalid(
                        "request.goal_constraints[0].position_constraints[0]",
                        e.to_string(),
                    )
                })
            }
        }
    }

    /// Plan the problem. A start or goal in collision (for the capsule
    /// model) is an error naming `request.start_state` or
    /// `request.goal_constraints[0]`; running out of time is an outcome.
    pub fn solve(&self, options: &PlannerOptions) -> Result<PlanOutcome, SpecError> {
        self.solve_with(options, None)
    }

    /// [`Self::solve`], stopping soon after `cancel` is set.
    pub fn solve_with(
        &self,
        options: &PlannerOptions,
        cancel: Option<&std::sync::atomic::AtomicBool>,
    ) -> Result<PlanOutcome, SpecError> {
        let goal = self.goal_configuration(options)?;
        self.solve_to_with(&goal, options, cancel)
    }

    /// Plan from the start to the goal configuration `goal` [rad] (that of
    /// [`Self::goal_configuration`]); errors as [`Self::solve`].
    pub fn solve_to(
        &self,
        goal: &[f64],
        options: &PlannerOptions,
    ) -> Result<PlanOutcome, SpecError> {
        self.solve_to_with(goal, options, None)
    }

    /// [`Self::solve_to`], stopping soon after `cancel` is set.
    pub fn solve_to_with(
        &self,
        goal: &[f64],
        options: &PlannerOptions,
        cancel: Option<&std::sync::atomic::AtomicBool>,
    ) -> Result<PlanOutcome, SpecError> {
        plan::solve_with(&self.robot, &self.world, &self.start, goal, options, cancel).map_err(
            |e| {
                let field = match e.which() {
                    "start" => "request.start_state.joint_state",
                    "goal" => "request.goal_constraints[0]",
                    other => other,
                };
                SpecError::invalid(field, e.to_string())
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::builtin;

    fn fixture(path: &str) -> String {
        std::fs::read_to_string(format!(
            "{}/tests/fixtures/mbm/{path}",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap()
    }

    #[test]
    fn mbm_scene_matches_convert_py() {
        let robot = builtin("panda").unwrap();
        let p = MoveitProblem::from_yaml(
            &robot,
            &fixture("box_panda/scene0001.yaml"),
            &fixture("box_panda/request0001.yaml"),
        )
        .unwrap();
        // The obstacle forms convert.py produced from the same scene.
        let want: serde_json::Value =
            serde_json::from_str(&fixture("box_scene0001.obstacles.json")).unwrap();
        let want = want["obstacles"].as_array().unwrap();
        assert_eq!(p.world.len(), want.len());
        for (o, w) in p.world.obstacles().iter().zip(want) {
            assert_eq!(o.name, w["name"].as_str().unwrap());
            let c = crate::test_support::json_vec3(&w["center"]);
            match &o.shape {
                ObstacleShape::Box {
                    center,
                    half_extents,
                    rotation,
                } => {
                    assert!((center - c).norm() < 1e-12);
                    let h = crate::test_support::json_vec3(&w["half_extents"]);
                    assert!((half_extents - h).norm() < 1e-12);
                    let rpy = crate::test_support::json_f64s(&w["rpy"]);
                    let r = crate::math::rot_from_rpy(rpy[0], rpy[1], rpy[2]);
                    assert!((r.matrix() - rotation.matrix()).norm() < 1e-9);
                }
                ObstacleShape::Cylinder {
                    center,
                    axis,
                    radius,
                    height,
                } => {
                    assert!((center - c).norm() < 1e-12);
                    let a = crate::test_support::json_vec3(&w["axis"]);
                    assert!((axis.normalize() - a).norm() < 1e-9);
                    assert_eq!(*radius, w["radius"].as_f64().unwrap());
                    assert_eq!(*height, w["height"].as_f64().unwrap());
                }
                other => panic!("unexpected {other:?}"),
            }
        }
        assert_eq!(p.start, robot.named_state("ready").unwrap());
        let MoveitGoal::Joints(q) = &p.goal else {
            panic!("joint goal expected")
        };
        assert_eq!(q.len(), 7);
        // This scene's matrix allows no pair the SRDF checks.
        assert_eq!(p.robot.self_pairs.len(), robot.self_pairs.len());
    }

    #[test]
    fn bad_requests_name_the_field() {
        let robot = builtin("panda").unwrap();
        let scene = fixture("box_panda/scene0001.yaml");
        let request = fixture("box_panda/request0001.yaml");
        let cases = [
            (
                request.replace("panda_joint3, panda_joint4", "panda_joint3, elbow"),
                "request.start_state.joint_state.name[3]",
            ),
            (
                request.replace("0.065, 0.065", "0.065, 0.04"),
                "request.start_state.joint_state.position[8]",
            ),
            (
                request.replace("position: [0, -0.785,", "position: [0, -2.5,"),
                "request.start_state.joint_state.position[1]",
            ),
            (
                request.replace("position: 1.7628", "position: 2.5"),
                "request.goal_constraints[0].joint_constraints[1].position",
            ),
            (
                request.replace("joint_name: panda_joint1", "joint_name: nope"),
                "request.goal_constraints[0].joint_constraints[0].joint_name",
            ),
            (
                request.replace("goal_constraints:", "goal_constraints: [[["),
                "request.goal_constraints[0]",
            ),
        ];
        for (text, field) in cases {
            let err = MoveitProblem::from_yaml(&robot, &scene, &text).unwrap_err();
            assert_eq!(err.field, field, "{err}");
        }
        let err =
            MoveitProblem::from_yaml(&robot, "world: {collision_objects: [", &request).unwrap_err();
        assert!(err.is_syntax() && err.field == "scene", "{err:?}");
        let bad_dims = scene.replacen("dimensions: [0.14, 0.03]", "dimensions: [0.14]", 1);
        let err = MoveitProblem::from_yaml(&robot, &bad_dims, &request).unwrap_err();
        assert_eq!(
            err.field,
            "scene.world.collision_objects[0].primitives[0].dimensions"
        );
        let negative = scene.replacen("dimensions: [0.14, 0.03]", "dimensions: [0.14, -0.03]", 1);
        let err = MoveitProblem::from_yaml(&robot, &negative, &request).unwrap_err();
        assert_eq!(
            err.field,
            "scene.world.collision_objects[0].primitives[0].dimensions"
        );
    }

    #[test]
    fn map_forms_and_position_goals_parse() {
        let robot = builtin("panda").unwrap();
        let scene = r#"{"allowed_collision_matrix": {"entry_names": ["panda_link5", "panda_link7"],
              "entry_values": [[false, true], [true, false]]},
            "world": {"collision_objects": [{"id": "ball",
            "primitives": [{"type": 2, "dimensions": [0.1]}],
            "primitive_poses": [{"position": {"x": 0.5, "y": 0, "z": 0.5},
                                 "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}]}]}}"#;
        let request = r#"{"start_state": {"joint_state": {
              "name": ["panda_joint1","panda_joint2","panda_joint3","panda_joint4","panda_joint5","panda_joint6","panda_joint7"],
              "position": [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}},
            "goal_constraints": [{"position_constraints": [{"link_name": "panda_hand",
              "constraint_region": {"primitives": [{"type": "sphere", "dimensions": [0.01]}],
                "primitive_poses": [{"position": [0.3, 0.3, 0.4]}]}}]}]}"#;
        let p = MoveitProblem::from_yaml(&robot, scene, request).unwrap();
        assert!(
            matches!(p.world.obstacles()[0].shape, ObstacleShape::Sphere { radius, .. } if radius == 0.1)
        );
        let MoveitGoal::Workspace(g) = p.goal else {
            panic!("workspace goal expected")
        };
        assert_eq!(g.position_w, Vec3::new(0.3, 0.3, 0.4));
        assert!(g.rotation_w.is_none());
    }
}
