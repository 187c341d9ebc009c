//! `retime` in a task spec: after the controller's run, its joint path is
//! retimed to the shortest duration within the robot's joint velocity and
//! acceleration limits (TOPP-RA, [`crate::trajectory::retime`]), and the
//! run's samples are the retimed ones.

use serde::{Deserialize, Serialize};

use super::domain::in_range_open_low;
use super::SpecError;
use crate::robot::limits::{acceleration_limits_with_source, AccelerationSource};
use crate::robot::Robot;

/// Largest joint acceleration limit a spec may give [rad/s^2].
pub const MAX_ACCELERATION_RAD_S2: f64 = 1e4;

/// Time-optimal retiming of the run's joint path.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct RetimeSpec {
    /// Scale of the robot's joint velocity limits, in (0, 1]; default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 1.0)]
    pub vel_scale: Option<f64>,
    /// Scale of the joint acceleration limits, in (0, 1]; default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 1.0)]
    pub acc_scale: Option<f64>,
    /// Joint acceleration limits [rad/s^2 or m/s^2], one per joint, each in
    /// (0, 1e4]; default: the URDF's `drake:acceleration`, else the robot's
    /// documented default (see `robot::limits`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acc_limits: Option<Vec<f64>>,
}

/// The validated retiming: the limits it works within.
#[derive(Clone, Debug, PartialEq)]
pub struct RetimeSettings {
    /// Joint velocity limits [rad/s or m/s], scaled.
    pub velocity_limits: Vec<f64>,
    /// Joint acceleration limits [rad/s^2 or m/s^2], scaled.
    pub acceleration_limits: Vec<f64>,
    /// Where each acceleration limit comes from.
    pub acceleration_sources: Vec<AccelerationSource>,
}

/// `spec.retime` against `robot`: fields named `retime.<field>`.
pub(crate) fn retime(spec: &RetimeSpec, robot: &Robot) -> Result<RetimeSettings, SpecError> {
    let scale = |v: Option<f64>, field: &str| match v {
        None => Ok(1.0),
        Some(x) => in_range_open_low(x, 0.0, 1.0, field, ""),
    };
    let vel_scale = scale(spec.vel_scale, "retime.vel_scale")?;
    let acc_scale = scale(spec.acc_scale, "retime.acc_scale")?;
    let mut velocity_limits = Vec::with_capacity(robot.dof());
    for (i, j) in robot.joints.iter().enumerate() {
        if !(j.velocity_limit.is_finite() && j.velocity_limit > 0.0) {
            return Err(SpecError::invalid(
                "retime",
                format!(
                    "joint {i} ('{}') has no finite velocity limit in the robot model",
                    j.name
                ),
            ));
        }
        velocity_limits.push(j.velocity_limit * vel_scale);
    }
    let (acceleration_limits, acceleration_sources) = match &spec.acc_limits {
        Some(a) => {
            if a.len() != robot.dof() {
                return Err(SpecError::invalid(
                    "retime.acc_limits",
                    format!(
                        "needs {} values, one per joint, got {}",
                        robot.dof(),
                        a.len()
                    ),
                ));
            }
            let mut out = Vec::with_capacity(a.len());
            for (i, v) in a.iter().enumerate() {
                out.push(in_range_open_low(
                    *v,
                    0.0,
                    MAX_ACCELERATION_RAD_S2,
                    &format!("retime.acc_limits[{i}]"),
                    "rad/s^2",
                )?);
            }
            (out, vec![AccelerationSource::Spec; a.len()])
        }
        None => acceleration_limits_with_source(robot, None)
            .into_iter()
            .unzip(),
    };
    Ok(RetimeSettings {
        velocity_limits,
        acceleration_limits: acceleration_limits.iter().map(|a| a * acc_scale).collect(),
        acceleration_sources,
    })
}
