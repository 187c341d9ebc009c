//! The tool task of a spec (`task`: kind, tool frame, orientation
//! keyframes, axis, gains, rotation weight) and the posture objective
//! (`posture`), with their validation into [`ControlTask`] and [`Posture`].

use serde::{Deserialize, Serialize};

use super::domain::{in_range, in_range_open_low};
use super::SpecError;
use crate::control::{ControlTask, Posture, TaskKind};
use crate::math::{rot_from_rpy, Pose, Rot3, Vec3};
use crate::robot::Robot;
use crate::trajectory::OrientationPath;

/// The task of the tool frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct ControlTaskSpec {
    /// `position` (3 rows, default), `pose` (6), `position_axis` (5: the
    /// tool z axis along `axis`, free about it) or `orientation` (3).
    pub kind: TaskKind,
    /// Tool (TCP) frame relative to the tip link (default: the tip origin).
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "super::strict::object_opt"
    )]
    pub tool: Option<FrameSpec>,
    /// Orientation keyframes of the tool along the path parameter s in
    /// [0, 1], interpolated by slerp; one keyframe = a fixed orientation.
    /// Required for `pose` and `orientation`.
    #[serde(
        skip_serializing_if = "Vec::is_empty",
        deserialize_with = "super::strict::objects"
    )]
    pub orientation: Vec<OrientationKeySpec>,
    /// Desired tool z axis (world, normalised) for `position_axis`
    /// (default: the z axis of the orientation keyframes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub axis: Option<[f64; 3]>,
    /// Orientation gain K_o per world axis [1/s] (default 0.1).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_rotation: Option<super::spec::GainSpec>,
    /// L [m]: 1 rad of orientation error weighs as L metres in the
    /// pseudo-inverse, the damping and the task error norm (default 0.1).
    pub rotation_weight_m: f64,
}

impl Default for ControlTaskSpec {
    fn default() -> Self {
        Self {
            kind: TaskKind::Position,
            tool: None,
            orientation: Vec::new(),
            axis: None,
            k_rotation: None,
            rotation_weight_m: ControlTask::default().rotation_weight_m,
        }
    }
}

/// A frame: translation [m] and rotation (rpy [rad] or a unit quaternion
/// `[x, y, z, w]`; default identity).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct FrameSpec {
    /// Translation [m].
    pub xyz: [f64; 3],
    /// URDF roll-pitch-yaw [rad].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rpy: Option<[f64; 3]>,
    /// Unit quaternion [x, y, z, w].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quaternion: Option<[f64; 4]>,
}

/// An orientation keyframe: the path parameter s and the rotation.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct OrientationKeySpec {
    /// Path parameter s in [0, 1] (default: keyframes spread evenly).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub s: Option<f64>,
    /// URDF roll-pitch-yaw [rad] (world).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rpy: Option<[f64; 3]>,
    /// Unit quaternion [x, y, z, w] (world).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quaternion: Option<[f64; 4]>,
}

/// Third-level posture objective, in the null space of the task and of the
/// clearance term.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PostureSpec {
    /// Reference posture [rad] (default: the joint-limit midpoints, i.e.
    /// joint centring; a continuous joint's reference is 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference: Option<Vec<f64>>,
    /// Gain k_p [1/s], in (0, 1/control.dt].
    pub gain: f64,
}

/// A rotation from rpy or a unit quaternion (|q| within 1e-6 of 1).
fn rotation(
    rpy: &Option<[f64; 3]>,
    quaternion: &Option<[f64; 4]>,
    field: &str,
) -> Result<Rot3, SpecError> {
    match (rpy, quaternion) {
        (Some(_), Some(_)) => Err(SpecError::invalid(field, "give either rpy or quaternion")),
        (Some(r), None) => {
            if r.iter().all(|v| v.is_finite() && v.abs() <= 1e3) {
                Ok(rot_from_rpy(r[0], r[1], r[2]))
            } else {
                Err(SpecError::invalid(
                    format!("{field}.rpy"),
                    "angles must be finite and within +-1000 [rad]",
                ))
            }
        }
        (None, Some(q)) => {
            let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
            if q.iter().all(|v| v.is_finite()) && (norm - 1.0).abs() <= 1e-6 {
                let quat = nalgebra::Quaternion::new(q[3], q[0], q[1], q[2]);
                Ok(nalgebra::UnitQuaternion::from_quaternion(quat).to_rotation_matrix())
            } else {
                Err(SpecError::invalid(
                    format!("{field}.quaternion"),
                    "must be a unit quaternion [x, y, z, w] (norm within 1e-6 of 1)",
                ))
            }
        }
        (None, None) => Ok(Rot3::identity()),
    }
}

/// A rotation whose z axis is `axis` (unit).
fn rotation_with_z(axis: &Vec3) -> Rot3 {
    let (b1, b2) = crate::control::task::perpendicular_basis(axis);
    Rot3::from_matrix_unchecked(nalgebra::Matrix3::from_columns(&[b1, b2, *axis]))
}

/// The validated tool task: the controller's task and the orientation track.
pub(crate) fn control_task(
    spec: &ControlTaskSpec,
    dt: f64,
) -> Result<(ControlTask, Option<OrientationPath>), SpecError> {
    let pose_tip_tcp = match &spec.tool {
        None => Pose::identity(),
        Some(f) => {
            if !f.xyz.iter().all(|v| v.is_finite() && v.abs() <= 10.0) {
                return Err(SpecError::invalid(
                    "task.tool.xyz",
                    "must be finite and within +-10 [m]",
                ));
            }
            let r = rotation(&f.rpy, &f.quaternion, "task.tool")?;
            Pose::from_parts(Vec3::from(f.xyz).into(), r)
        }
    };
    let rotation_weight_m = in_range_open_low(
        spec.rotation_weight_m,
        0.0,
        100.0,
        "task.rotation_weight_m",
        "m",
    )?;
    let gain = |k: f64, field: &str| {
        if k.is_finite() && k >= 0.0 && k * dt < 2.0 {
            Ok(k)
        } else {
            Err(SpecError::invalid(
                field,
                "must be >= 0 with k * control.dt < 2 (the explicit-Euler stability bound) [1/s]",
            ))
        }
    };
    let k_rotation = match &spec.k_rotation {
        None => ControlTask::default().k_rotation,
        Some(super::spec::GainSpec::Scalar(k)) => Vec3::repeat(gain(*k, "task.k_rotation")?),
        Some(super::spec::GainSpec::PerAxis(k)) => {
            for (i, v) in k.iter().enumerate() {
                gain(*v, &format!("task.k_rotation[{i}]"))?;
            }
            Vec3::from(*k)
        }
    };
    if spec.orientation.len() > 10_000 {
        return Err(SpecError::invalid(
            "task.orientation",
            "at most 10000 keyframes",
        ));
    }
    let count = spec.orientation.len();
    let mut frames = Vec::with_capacity(count);
    for (i, key) in spec.orientation.iter().enumerate() {
        let field = format!("task.orientation[{i}]");
        let s = match key.s {
            Some(s) => in_range(s, 0.0, 1.0, &format!("{field}.s"), "")?,
            None if count == 1 => 0.0,
            None => i as f64 / (count - 1) as f64,
        };
        if key.rpy.is_none() && key.quaternion.is_none() {
            return Err(SpecError::invalid(field, "give rpy or quaternion"));
        }
        frames.push((s, rotation(&key.rpy, &key.quaternion, &field)?));
    }
    let mut orientation = if frames.is_empty() {
        None
    } else {
        Some(OrientationPath::keyframes(frames).map_err(|e| {
            let field = match e {
                crate::trajectory::OrientationError::NotIncreasing { index } => {
                    format!("task.orientation[{index}].s")
                }
                _ => "task.orientation".into(),
            };
            SpecError::invalid(field, e.to_string())
        })?)
    };
    if let Some(a) = &spec.axis {
        let v = Vec3::from(*a);
        let norm = v.norm();
        if !(a.iter().all(|x| x.is_finite()) && norm > 1e-9 && norm.is_finite()) {
            return Err(SpecError::invalid(
                "task.axis",
                "must be a finite, non-zero direction",
            ));
        }
        if spec.kind != TaskKind::PositionAxis {
            return Err(SpecError::invalid(
                "task.axis",
                "only for kind position_axis",
            ));
        }
        if orientation.is_some() {
            return Err(SpecError::invalid(
                "task.axis",
                "give either axis or orientation",
            ));
        }
        orientation = Some(OrientationPath::fixed(rotation_with_z(&(v / norm))));
    }
    if spec.kind.has_orientation() && orientation.is_none() {
        return Err(SpecError::invalid(
            "task.orientation",
            format!("kind {} needs an orientation (or axis)", spec.kind.name()),
        ));
    }
    if !spec.kind.has_orientation() && orientation.is_some() {
        return Err(SpecError::invalid(
            "task.orientation",
            "kind position does not control the orientation",
        ));
    }
    Ok((
        ControlTask {
            kind: spec.kind,
            pose_tip_tcp,
            rotation_weight_m,
            k_rotation,
        },
        orientation,
    ))
}

/// The validated posture objective.
pub(crate) fn posture(spec: &PostureSpec, robot: &Robot, dt: f64) -> Result<Posture, SpecError> {
    let gain = in_range_open_low(
        spec.gain,
        0.0,
        1.0 / dt,
        "posture.gain",
        "1/s; at most 1/control.dt",
    )?;
    let reference = match &spec.reference {
        Some(r) => {
            super::check_joint_values(r, robot, "posture.reference", true)?;
            r.clone()
        }
        None => robot
            .joints
            .iter()
            .map(|j| {
                if j.lower.is_finite() && j.upper.is_finite() {
                    0.5 * (j.lower + j.upper)
                } else {
                    0.0
                }
            })
            .collect(),
    };
    Ok(Posture { reference, gain })
}
