//! Serde types of a task spec. Every field documents its unit; unknown
//! fields are rejected. Defaults are the study's parameters.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::control::{ControlMode, GradientMode, IkOptions, SmoothStep};

/// A whole task: robot, start, path, timing, control, obstacles, output.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TaskSpec {
    /// Scenario name, echoed in reports.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// `"xarm7"` (embedded) or an inline URDF.
    #[serde(default)]
    pub robot: RobotSpec,
    /// Exact start configuration or an IK seed; default: IK from the
    /// robot's ready pose (xArm 7) or from all zeros.
    #[serde(default, deserialize_with = "super::strict::object")]
    pub start: StartSpec,
    /// The end-effector path (a path task; absent in a goal task).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<PathSpec>,
    /// Time law and run length (a path task; absent in a goal task).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "super::strict::object_opt"
    )]
    pub timing: Option<TimingSpec>,
    /// Control parameters.
    #[serde(default, deserialize_with = "super::strict::object")]
    pub control: ControlSpec,
    /// Obstacles (world frame).
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
    /// The cell: a stored scene's name or a scene inline; its obstacles
    /// come first, then `obstacles`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scene: Option<super::scene::SceneRef>,
    /// Radius of every link capsule [m]; default: the robot's capsule data.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub link_radius: Option<f64>,
    /// Per-link capsule radius [m] by link name, applied after `link_radius`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub link_radii: BTreeMap<String, f64>,
    /// Clearance below which the report flags an interval [m].
    #[serde(default = "default_margin")]
    pub safety_margin: f64,
    /// Whether link-link pairs (not disabled) enter the clearance V.
    #[serde(default = "default_true")]
    pub self_collision: bool,
    /// Output sampling.
    #[serde(default, deserialize_with = "super::strict::object")]
    pub output: OutputSpec,
    /// The tool task (kind, tool frame, orientation); default: the tip
    /// origin's position.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "super::strict::object_opt"
    )]
    pub task: Option<super::tool::ControlTaskSpec>,
    /// Third-level posture objective (null space of task and clearance).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "super::strict::object_opt"
    )]
    pub posture: Option<super::tool::PostureSpec>,
    /// A goal task: plan a certified motion from `start.q` to this goal
    /// instead of following `path` (give one of the two).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "super::strict::object_opt"
    )]
    pub goal: Option<super::goal::GoalSpec>,
    /// Planner settings of a goal task (defaults as documented on each).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "super::strict::object_opt"
    )]
    pub planner: Option<crate::plan::PlannerOptions>,
    /// Time-optimal retiming of the run's joint path within the joint
    /// velocity and acceleration limits; the samples are then the retimed
    /// ones and the report gives `retime`.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "super::strict::object_opt"
    )]
    pub retime: Option<super::retime::RetimeSpec>,
}

fn default_true() -> bool {
    true
}

fn default_margin() -> f64 {
    0.02
}

/// The robot: an embedded name or an inline model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(untagged)]
pub enum RobotSpec {
    /// An embedded robot by name (`"xarm7"`).
    Named(String),
    /// A URDF given inline.
    Inline(#[serde(deserialize_with = "super::strict::object")] InlineRobotSpec),
}

impl Default for RobotSpec {
    fn default() -> Self {
        RobotSpec::Named("xarm7".into())
    }
}

/// A robot given as URDF text.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct InlineRobotSpec {
    /// The URDF XML.
    pub urdf: String,
    /// Base link (frame 0).
    pub base_link: String,
    /// Tip link; its origin is the end-effector point.
    pub tip_link: String,
    /// Capsule file JSON (same format as assets/robots/xarm7.capsules.json);
    /// default: capsules fitted to the links' `<collision>` geometry, else
    /// one capsule per segment between joint origins, 0.063 m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub capsules: Option<serde_json::Value>,
    /// SRDF XML (disabled collision pairs, named states).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub srdf: Option<String>,
    /// Collision meshes (OBJ, STL) by filename as the URDF names them, base64.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub meshes: BTreeMap<String, String>,
}

/// Start configuration: exactly one of `q` or `seed`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct StartSpec {
    /// Exact start configuration [rad].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q: Option<Vec<f64>>,
    /// IK seed [rad]: the start is solved by DLS IK to p_d(t_start).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<Vec<f64>>,
    /// IK options (with `seed`).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "super::strict::object_opt"
    )]
    pub ik: Option<IkOptions>,
}

/// The geometric path of the end-effector [m].
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum PathSpec {
    /// Straight segment.
    Line {
        /// Start point [m].
        from: [f64; 3],
        /// End point [m].
        to: [f64; 3],
    },
    /// Polyline through waypoints, by arc length.
    Polyline {
        /// Waypoints [m].
        points: Vec<[f64; 3]>,
        /// Corner blend radius R [m]: each corner becomes a circular arc of
        /// radius R tangent to both segments (continuous velocity); its
        /// tangent length R tan(alpha / 2) (alpha the turning angle) must fit
        /// in half of each adjacent segment. Default 0: sharp corners.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        blend_radius: Option<f64>,
    },
    /// Circular arc, by arc length: `center`, `start`, `normal` and `angle`,
    /// or `through` (three points; the arc runs from the first through the
    /// second to the third).
    Arc {
        /// Centre [m].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        center: Option<[f64; 3]>,
        /// Start point [m]; `start - center` perpendicular to `normal`
        /// (relative tolerance 1e-6).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        start: Option<[f64; 3]>,
        /// Axis of the turn (any length > 0; right hand rule).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        normal: Option<[f64; 3]>,
        /// Turning angle [rad], 0 < |angle| <= 2 pi; negative turns the
        /// other way about `normal`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        angle: Option<f64>,
        /// Three points on the arc [m], not collinear, instead of the four
        /// fields above.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        through: Option<Vec<[f64; 3]>>,
    },
    /// Natural cubic spline (C2) through waypoints, parametrised by their
    /// normalised chord length (s is this parameter, not the arc length;
    /// the time law acts on it).
    Spline {
        /// Waypoints [m], consecutive ones distinct.
        points: Vec<[f64; 3]>,
    },
}

/// Time law and run length.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TimingSpec {
    /// Half period T of the periodic quintic time law (one stroke) [s];
    /// required by, and only with, `quintic_periodic`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub half_period: Option<f64>,
    /// Time-law time at which the run starts [s] (T/2 = mid-stroke).
    #[serde(default)]
    pub t_start: f64,
    /// Length of the run [s].
    pub duration: f64,
    /// Time law of the path parameter s: `quintic_periodic` (default: back
    /// and forth with `half_period`), `quintic` (one rest-to-rest stroke over
    /// `stroke_time`) or `trapezoidal` (one rest-to-rest stroke, trapezoidal
    /// velocity: `cruise_fraction` with `stroke_time`, or `max_velocity` and
    /// `max_acceleration`). One-shot strokes start at time-law time 0 and
    /// rest at the path's end after it.
    #[serde(default, skip_serializing_if = "TimeLawKind::is_default")]
    pub law: TimeLawKind,
    /// Time of the one-shot stroke [s] (`quintic`; `trapezoidal` with
    /// `cruise_fraction`); default: `duration`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke_time: Option<f64>,
    /// Fraction of the stroke at cruise speed, in [0, 1) (`trapezoidal`;
    /// 0 is the triangular profile).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cruise_fraction: Option<f64>,
    /// Largest speed along the path [m/s] (`trapezoidal`, with
    /// `max_acceleration`; the stroke time follows). On a spline the bound
    /// is on length * s_dot, the tool speed |dp/ds| s_dot varies about it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_velocity: Option<f64>,
    /// Largest acceleration along the path [m/s^2] (`trapezoidal`, with
    /// `max_velocity`; tangential: a curve adds its centripetal part).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_acceleration: Option<f64>,
}

/// Time law of the path parameter.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum TimeLawKind {
    /// Periodic quintic, back and forth with `half_period` (the study's).
    #[default]
    QuinticPeriodic,
    /// One rest-to-rest quintic stroke (minimum jerk).
    Quintic,
    /// One rest-to-rest stroke with trapezoidal velocity.
    Trapezoidal,
}

impl TimeLawKind {
    fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// Task gain K: one value for all axes or one per axis [1/s].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(untagged)]
pub enum GainSpec {
    /// Same gain on x, y, z.
    Scalar(f64),
    /// Per-axis gains.
    PerAxis([f64; 3]),
}

/// Control parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct ControlSpec {
    /// Control step [s], in (0, 0.1].
    pub dt: f64,
    /// Task gain K [1/s].
    pub k: GainSpec,
    /// Null-space gain k0 (>= 0).
    pub k0: f64,
    /// Control law.
    pub mode: ControlMode,
    /// grad V method.
    pub gradient: GradientMode,
    /// Pseudo-inverse damping lambda [m] (>= 0).
    pub damping: f64,
    /// Step of the numeric gradient [rad].
    pub numeric_step: f64,
    /// Manipulability sqrt(det J J^T) [m^3] below which the pseudo-inverse
    /// damping rises (0 = off).
    pub singularity_threshold: f64,
    /// Damping lambda [m] added at zero manipulability.
    pub max_damping: f64,
    /// Soft-min sharpness beta [1/m] (`nullspace_smooth`, `qp`); default 1e6.
    pub smooth_sharpness: f64,
    /// Integration of the smooth null-space term: `implicit` (backward
    /// Euler, default; stable at any sharpness) or `explicit` (forward
    /// Euler; chatters at ties when the sharpness is high).
    pub smooth_step: SmoothStep,
    /// Influence distance [m]: pairs closer get a velocity damper (`qp`);
    /// must exceed `safety_margin`.
    pub influence_distance: f64,
    /// Velocity damper gain xi [m/s] (`qp`).
    pub damper_gain: f64,
    /// Joint-limit approach gain [1/s] (`qp`): |q_dot| <= gain * distance to the limit.
    pub joint_limit_gain: f64,
    /// Weight of |q_dot - q_dot_ref|^2 against the task term in the QP
    /// (`qp`); q_dot_ref is the `nullspace_smooth` velocity.
    pub qp_null_weight: f64,
}

impl Default for ControlSpec {
    fn default() -> Self {
        let o = crate::control::ControlOptions::default();
        Self {
            dt: o.dt,
            k: GainSpec::Scalar(0.1),
            k0: o.k0,
            mode: ControlMode::default(),
            gradient: GradientMode::default(),
            damping: o.damping,
            numeric_step: o.numeric_step,
            singularity_threshold: o.singularity_threshold,
            max_damping: o.max_damping,
            smooth_sharpness: o.smooth_sharpness,
            smooth_step: o.smooth_step,
            influence_distance: o.influence_distance,
            damper_gain: o.damper_gain,
            joint_limit_gain: o.joint_limit_gain,
            qp_null_weight: o.qp_null_weight,
        }
    }
}

/// Motion of an obstacle (a translation from its spec position; run time t).
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum MotionSpec {
    /// Constant velocity.
    Linear {
        /// Velocity [m/s].
        velocity: [f64; 3],
    },
    /// axis * amplitude * sin(2 pi t / period + phase).
    Sine {
        /// Direction (normalised).
        axis: [f64; 3],
        /// Amplitude [m].
        amplitude: f64,
        /// Period [s].
        period: f64,
        /// Phase [rad].
        #[serde(default)]
        phase: f64,
    },
}

fn z_axis() -> [f64; 3] {
    [0.0, 0.0, 1.0]
}

/// An obstacle, by shape (world frame, metres).
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum ObstacleSpec {
    /// Solid cylinder.
    Cylinder {
        /// Name in reports (default `obstacle<i>`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Motion (default: static).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
        /// Centre [m].
        center: [f64; 3],
        /// Radius [m].
        radius: f64,
        /// Full height [m].
        height: f64,
        /// Axis direction in the cylinder's frame, default [0, 0, 1]; the
        /// world axis is the orientation applied to it.
        #[serde(default = "z_axis")]
        axis: [f64; 3],
        /// Orientation quaternion [x, y, z, w] (MoveIt order; normalised), or
        /// give `rpy`, not both. Default: identity.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        orientation: Option<[f64; 4]>,
        /// Orientation, URDF roll-pitch-yaw [rad] (or `orientation`, not both).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        rpy: Option<[f64; 3]>,
    },
    /// Sphere.
    Sphere {
        /// Name in reports.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Motion (default: static).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
        /// Centre [m].
        center: [f64; 3],
        /// Radius [m].
        radius: f64,
        /// Orientation quaternion [x, y, z, w] (MoveIt order; normalised), or
        /// give `rpy`, not both. Default: identity.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        orientation: Option<[f64; 4]>,
        /// Orientation, URDF roll-pitch-yaw [rad] (or `orientation`, not both).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        rpy: Option<[f64; 3]>,
    },
    /// Capsule.
    Capsule {
        /// Name in reports.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Motion (default: static).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
        /// First axis endpoint [m].
        from: [f64; 3],
        /// Second axis endpoint [m].
        to: [f64; 3],
        /// Radius [m].
        radius: f64,
        /// Origin of the frame `from` and `to` are given in [m] (default
        /// [0, 0, 0]): p_world = orientation * p + center.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        center: Option<[f64; 3]>,
        /// Orientation quaternion [x, y, z, w] (MoveIt order; normalised), or
        /// give `rpy`, not both. Default: identity.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        orientation: Option<[f64; 4]>,
        /// Orientation, URDF roll-pitch-yaw [rad] (or `orientation`, not both).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        rpy: Option<[f64; 3]>,
    },
    /// Oriented box.
    Box {
        /// Name in reports.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Motion (default: static).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
        /// Centre [m].
        center: [f64; 3],
        /// Half extents [m].
        half_extents: [f64; 3],
        /// Orientation, URDF roll-pitch-yaw [rad] (or `orientation`, not both).
        #[serde(default)]
        rpy: [f64; 3],
        /// Orientation quaternion [x, y, z, w] (MoveIt order; normalised), or
        /// give `rpy`, not both. Default: identity.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        orientation: Option<[f64; 4]>,
    },
    /// Triangle mesh: `vertices` and `triangles` (counter-clockwise seen
    /// from outside), or `file` (OBJ or STL), posed by `center` and
    /// `orientation` / `rpy`. Closed meshes have an inside (signed
    /// distance), open ones give the unsigned distance.
    Mesh {
        /// Name in reports.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Motion (default: static).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
        /// Vertices in the mesh frame [m].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        vertices: Option<Vec<[f64; 3]>>,
        /// Triangles (vertex indices).
        #[serde(
            default,
            skip_serializing_if = "Option::is_none",
            deserialize_with = "crate::wire::opt_index_triples"
        )]
        triangles: Option<Vec<[u32; 3]>>,
        /// OBJ or STL file instead of `vertices` and `triangles` (CLI:
        /// relative to the spec file; server: inside `--scene-dir`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        file: Option<String>,
        /// Scale applied to the file's or the given vertices (default 1).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        scale: Option<f64>,
        /// Position of the mesh frame [m] (default [0, 0, 0]).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        center: Option<[f64; 3]>,
        /// Orientation quaternion [x, y, z, w] (MoveIt order; normalised), or
        /// give `rpy`, not both. Default: identity.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        orientation: Option<[f64; 4]>,
        /// Orientation, URDF roll-pitch-yaw [rad] (or `orientation`, not both).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        rpy: Option<[f64; 3]>,
    },
    /// Convex hull of a point set (a closed mesh), posed like a mesh.
    ConvexHull {
        /// Name in reports.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Motion (default: static).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
        /// The points [m] (at least four, not flat).
        points: Vec<[f64; 3]>,
        /// Position of the hull's frame [m] (default [0, 0, 0]).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        center: Option<[f64; 3]>,
        /// Orientation quaternion [x, y, z, w] (MoveIt order; normalised), or
        /// give `rpy`, not both. Default: identity.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        orientation: Option<[f64; 4]>,
        /// Orientation, URDF roll-pitch-yaw [rad] (or `orientation`, not both).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        rpy: Option<[f64; 3]>,
    },
    /// Point cloud: a ball of `radius` around every point (world frame),
    /// `points` or `file` (PLY, PCD or XYZ, ASCII), optionally down-sampled
    /// to one ball per voxel of edge `voxel_m`.
    PointCloud {
        /// Name in reports.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Motion (default: static).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
        /// Points [m].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        points: Option<Vec<[f64; 3]>>,
        /// PLY, PCD or XYZ file (ASCII) instead of `points`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        file: Option<String>,
        /// Ball radius around every point [m].
        radius: f64,
        /// Voxel edge for down-sampling [m] (default: none).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        voxel_m: Option<f64>,
    },
}

impl ObstacleSpec {
    /// Give an unnamed obstacle the name it gets at list position `index`
    /// (`obstacle<index>`), so that it keeps it when the list is reordered.
    pub fn set_default_name(&mut self, index: usize) {
        let (ObstacleSpec::Cylinder { name, .. }
        | ObstacleSpec::Sphere { name, .. }
        | ObstacleSpec::Capsule { name, .. }
        | ObstacleSpec::Box { name, .. }
        | ObstacleSpec::Mesh { name, .. }
        | ObstacleSpec::ConvexHull { name, .. }
        | ObstacleSpec::PointCloud { name, .. }) = self;
        name.get_or_insert_with(|| format!("obstacle{index}"));
    }

    /// The obstacle's motion, if any.
    pub fn motion(&self) -> Option<&MotionSpec> {
        match self {
            ObstacleSpec::Cylinder { motion, .. }
            | ObstacleSpec::Sphere { motion, .. }
            | ObstacleSpec::Capsule { motion, .. }
            | ObstacleSpec::Box { motion, .. }
            | ObstacleSpec::Mesh { motion, .. }
            | ObstacleSpec::ConvexHull { motion, .. }
            | ObstacleSpec::PointCloud { motion, .. } => motion.as_ref(),
        }
    }
}

/// Output sampling.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct OutputSpec {
    /// Interval between output samples [s] (rounded to a multiple of dt).
    pub sample_dt: f64,
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self { sample_dt: 0.01 }
    }
}

// Deserialisation of the three tagged enums through their externally tagged
// mirrors (see `super::tagged`): same names, fields and defaults; the
// compiler checks each mirror against its enum.

#[derive(Deserialize)]
#[serde(remote = "PathSpec", rename_all = "snake_case", deny_unknown_fields)]
enum PathSpecDef {
    Line {
        from: [f64; 3],
        to: [f64; 3],
    },
    Polyline {
        points: Vec<[f64; 3]>,
        #[serde(default)]
        blend_radius: Option<f64>,
    },
    Arc {
        #[serde(default, alias = "centre")]
        center: Option<[f64; 3]>,
        #[serde(default)]
        start: Option<[f64; 3]>,
        #[serde(default)]
        normal: Option<[f64; 3]>,
        #[serde(default)]
        angle: Option<f64>,
        #[serde(default)]
        through: Option<Vec<[f64; 3]>>,
    },
    Spline {
        points: Vec<[f64; 3]>,
    },
}

#[derive(Deserialize)]
struct PathSpecWire(#[serde(with = "PathSpecDef")] PathSpec);

impl<'de> Deserialize<'de> for PathSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        super::tagged::deserialize::<D, PathSpecWire>(
            d,
            "type",
            &["line", "polyline", "arc", "spline"],
        )
        .map(|w| w.0)
    }
}

#[derive(Deserialize)]
#[serde(remote = "MotionSpec", rename_all = "snake_case", deny_unknown_fields)]
enum MotionSpecDef {
    Linear {
        velocity: [f64; 3],
    },
    Sine {
        axis: [f64; 3],
        amplitude: f64,
        period: f64,
        #[serde(default)]
        phase: f64,
    },
}

#[derive(Deserialize)]
struct MotionSpecWire(#[serde(with = "MotionSpecDef")] MotionSpec);

impl<'de> Deserialize<'de> for MotionSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        super::tagged::deserialize::<D, MotionSpecWire>(d, "type", &["linear", "sine"]).map(|w| w.0)
    }
}

#[derive(Deserialize)]
#[serde(
    remote = "ObstacleSpec",
    rename_all = "snake_case",
    deny_unknown_fields
)]
enum ObstacleSpecDef {
    Cylinder {
        #[serde(default)]
        name: Option<String>,
        #[serde(default)]
        motion: Option<MotionSpec>,
        center: [f64; 3],
        radius: f64,
        height: f64,
        #[serde(default = "z_axis")]
        axis: [f64; 3],
        #[serde(default)]
        orientation: Option<[f64; 4]>,
        #[serde(default)]
        rpy: Option<[f64; 3]>,
    },
    Sphere {
        #[serde(default)]
        name: Option<String>,
        #[serde(default)]
        motion: Option<MotionSpec>,
        center: [f64; 3],
        radius: f64,
        #[serde(default)]
        orientation: Option<[f64; 4]>,
        #[serde(default)]
        rpy: Option<[f64; 3]>,
    },
    Capsule {
        #[serde(default)]
        name: Option<String>,
        #[serde(default)]
        motion: Option<MotionSpec>,
        from: [f64; 3],
        to: [f64; 3],
        radius: f64,
        #[serde(default)]
        center: Option<[f64; 3]>,
        #[serde(default)]
        orientation: Option<[f64; 4]>,
        #[serde(default)]
        rpy: Option<[f64; 3]>,
    },
    Box {
        #[serde(default)]
        name: Option<String>,
        #[serde(default)]
        motion: Option<MotionSpec>,
        center: [f64; 3],
        half_extents: [f64; 3],
        #[serde(default)]
        rpy: [f64; 3],
        #[serde(default)]
        orientation: Option<[f64; 4]>,
    },
    Mesh {
        #[serde(default)]
        name: Option<String>,
        #[serde(default)]
        motion: Option<MotionSpec>,
        #[serde(default)]
        vertices: Option<Vec<[f64; 3]>>,
        #[serde(default, deserialize_with = "crate::wire::opt_index_triples")]
        triangles: Option<Vec<[u32; 3]>>,
        #[serde(default)]
        file: Option<String>,
        #[serde(default)]
        scale: Option<f64>,
        #[serde(default)]
        center: Option<[f64; 3]>,
        #[serde(default)]
        orientation: Option<[f64; 4]>,
        #[serde(default)]
        rpy: Option<[f64; 3]>,
    },
    ConvexHull {
        #[serde(default)]
        name: Option<String>,
        #[serde(default)]
        motion: Option<MotionSpec>,
        points: Vec<[f64; 3]>,
        #[serde(default)]
        center: Option<[f64; 3]>,
        #[serde(default)]
        orientation: Option<[f64; 4]>,
        #[serde(default)]
        rpy: Option<[f64; 3]>,
    },
    PointCloud {
        #[serde(default)]
        name: Option<String>,
        #[serde(default)]
        motion: Option<MotionSpec>,
        #[serde(default)]
        points: Option<Vec<[f64; 3]>>,
        #[serde(default)]
        file: Option<String>,
        radius: f64,
        #[serde(default)]
        voxel_m: Option<f64>,
    },
}

#[derive(Deserialize)]
struct ObstacleSpecWire(#[serde(with = "ObstacleSpecDef")] ObstacleSpec);

impl<'de> Deserialize<'de> for ObstacleSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        super::tagged::deserialize::<D, ObstacleSpecWire>(
            d,
            "shape",
            &[
                "cylinder",
                "sphere",
                "capsule",
                "box",
                "mesh",
                "convex_hull",
                "point_cloud",
            ],
        )
        .map(|w| w.0)
    }
}

/// The key serde names in "missing field `k`" / "duplicate field `k`".
fn named_key(message: &str) -> Option<&str> {
    ["missing field `", "duplicate field `"]
        .iter()
        .find_map(|p| message.strip_prefix(p))
        .and_then(|rest| rest.split_once('`'))
        .map(|(key, _)| key)
        .filter(|k| !k.is_empty())
}

/// serde lets a struct be given as an array of its fields in order and
/// then says "invalid length 0, expected struct X with 4 elements": say
/// what is wanted instead.
fn plain_struct_message(message: &str) -> String {
    match message.split_once(", expected struct ") {
        Some((head, tail)) if head.starts_with("invalid length") => {
            let name = tail.split_whitespace().next().unwrap_or("object");
            let position = message.rfind(" at line ").map_or("", |i| &message[i..]);
            format!("expected a JSON object ({name}), not an array{position}")
        }
        _ => message.to_string(),
    }
}

impl TaskSpec {
    /// Parse JSON text; the error names the offending field path.
    pub fn from_json(text: &str) -> Result<Self, super::SpecError> {
        let spec: Self = parse_json(text)?;
        spec.check_kind()?;
        Ok(spec)
    }

    /// A path task gives `path` and `timing`, a goal task `goal`: the
    /// missing key of a path task is named as serde names it.
    pub fn check_kind(&self) -> Result<(), super::SpecError> {
        if self.goal.is_some() {
            return Ok(());
        }
        for (given, key) in [
            (self.path.is_some(), "path"),
            (self.timing.is_some(), "timing"),
        ] {
            if !given {
                return Err(super::SpecError::invalid(
                    key,
                    format!("missing field `{key}` (a path task needs path and timing; a goal task gives goal)"),
                ));
            }
        }
        Ok(())
    }
}

/// Parse any JSON document into `T`; errors carry the field path and say
/// whether the text was not JSON at all (syntax) or of the wrong shape.
pub fn parse_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, super::SpecError> {
    use super::validate::SpecErrorKind;
    use serde_json::error::Category;
    crate::depth::check_json(text, crate::depth::MAX_JSON_DEPTH)
        .map_err(|e| super::SpecError::invalid("", format!("the JSON document is {e}")))?;
    let de = &mut serde_json::Deserializer::from_str(text);
    // Every body is an object: not an array of its fields (`strict`).
    let value: Result<T, _> =
        serde_path_to_error::deserialize(&mut *de).map(|super::strict::Object(v)| v);
    if value.is_ok() {
        de.end().map_err(|e| super::SpecError {
            field: String::new(),
            message: e.to_string(),
            kind: SpecErrorKind::Syntax,
        })?;
    }
    value.map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        let outer = if path == "." { String::new() } else { path };
        // Only text that is not JSON is a syntax error, whatever the
        // deserialiser met first (serde_json calls a wrong type for an enum,
        // `"gradient": 3`, a syntax error: found by fuzzing; a tagged enum
        // given an unfinished array reports the wrong type before the end).
        if let Err(syntax) = serde_json::from_str::<serde::de::IgnoredAny>(text) {
            return super::SpecError {
                field: outer,
                message: syntax.to_string(),
                kind: SpecErrorKind::Syntax,
            };
        }
        let (kind, message) = match inner.classify() {
            Category::Data => (SpecErrorKind::Invalid, inner.to_string()),
            Category::Syntax | Category::Eof | Category::Io => (
                SpecErrorKind::Invalid,
                format!("invalid type or value (expected one of the documented names): {inner}"),
            ),
        };
        // A tagged enum's variant carries the rest of the path (see
        // `super::tagged`).
        let (inner_path, message) = super::tagged::split_path(&message);
        let mut field = super::tagged::join(&outer, inner_path);
        // serde names a missing or repeated key in the message only: put it
        // in the field path too (`path.to`, not `path`).
        let message = match named_key(message) {
            Some(key) => {
                field = super::tagged::join(&field, key);
                message.to_string()
            }
            None => plain_struct_message(message),
        };
        super::SpecError {
            field,
            message,
            kind,
        }
    })
}
