//! Joint acceleration limits [rad/s^2] for retiming: from the URDF when it
//! carries them, else a documented default per robot:
//!
//! | robot | limits [rad/s^2] | source |
//! |---|---|---|
//! | `panda` | 15, 7.5, 10, 12.5, 15, 20, 20 | Franka Emika's datasheet (ddq_max per joint) |
//! | any other (`xarm7` included) | [`DEFAULT_ACCELERATION_RAD_S2`] on every joint | a default, not a datasheet value: give `retime.acc_limits` in the spec for the real ones |
//!
//! In the URDF, Drake's extension is an attribute of the joint's `<limit>`:
//! `<limit ... drake:acceleration="8.57"/>` (Drake's parsing documentation,
//! URDF path `/robot/joint/limit/@drake:acceleration`, with
//! `xmlns:drake="http://drake.mit.edu"` on `<robot>`); a
//! `<drake:acceleration value="..."/>` child of `<joint>` is read too. A
//! value that is not finite and > 0 is ignored (the default applies).

use super::Robot;

/// Acceleration limit [rad/s^2] of a joint without data.
pub const DEFAULT_ACCELERATION_RAD_S2: f64 = 10.0;

/// The Panda's joint acceleration limits [rad/s^2] (Franka datasheet).
const PANDA_ACCELERATION_RAD_S2: [f64; 7] = [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0];

/// Where a joint's acceleration limit comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum AccelerationSource {
    /// The URDF's `drake:acceleration`.
    Urdf,
    /// The per-robot default of this module.
    Default,
    /// The task spec (`retime.acc_limits`).
    Spec,
}

/// `drake:acceleration` of each named joint in `urdf` (the `<limit>`
/// attribute, or a `<drake:acceleration value="a"/>` child), if any.
pub fn drake_accelerations(urdf: &str, joints: &[String]) -> Vec<Option<f64>> {
    let mut out = vec![None; joints.len()];
    let reader = xml::reader::EventReader::from_str(urdf);
    let mut current: Option<usize> = None;
    let positive = |v: Option<String>| {
        v.and_then(|v| v.trim().parse::<f64>().ok())
            .filter(|v| v.is_finite() && *v > 0.0)
    };
    for event in reader.into_iter().map_while(Result::ok) {
        match event {
            xml::reader::XmlEvent::StartElement {
                name, attributes, ..
            } => {
                let attr = |key: &str, prefix: Option<&str>| {
                    attributes
                        .iter()
                        .find(|a| a.name.local_name == key && a.name.prefix.as_deref() == prefix)
                        .map(|a| a.value.clone())
                };
                let Some(i) = current else {
                    if name.local_name == "joint" && name.prefix.is_none() {
                        current =
                            attr("name", None).and_then(|n| joints.iter().position(|j| *j == n));
                    }
                    continue;
                };
                let value = match (name.prefix.as_deref(), name.local_name.as_str()) {
                    (None, "limit") => positive(attr("acceleration", Some("drake"))),
                    (Some("drake"), "acceleration") => positive(attr("value", None)),
                    _ => None,
                };
                if value.is_some() {
                    out[i] = value;
                }
            }
            xml::reader::XmlEvent::EndElement { name }
                if name.local_name == "joint" && name.prefix.is_none() =>
            {
                current = None;
            }
            _ => {}
        }
    }
    out
}

/// The default acceleration limit [rad/s^2] of joint `i` of `robot`.
fn default_acceleration(robot: &Robot, i: usize) -> f64 {
    if robot.name == "panda" && robot.dof() == 7 {
        PANDA_ACCELERATION_RAD_S2[i]
    } else {
        DEFAULT_ACCELERATION_RAD_S2
    }
}

/// The acceleration limits of `robot` [rad/s^2] with their sources, one
/// per joint: the URDF's `drake:acceleration` read when the robot was built
/// (or in `urdf`, the robot's URDF text, when given), else the default.
pub fn acceleration_limits_with_source(
    robot: &Robot,
    urdf: Option<&str>,
) -> Vec<(f64, AccelerationSource)> {
    let names = robot.joint_names();
    let from_text = urdf.map_or_else(
        || vec![None; names.len()],
        |u| drake_accelerations(u, &names),
    );
    (0..robot.dof())
        .map(
            |i| match robot.joints[i].acceleration_limit.or(from_text[i]) {
                Some(a) => (a, AccelerationSource::Urdf),
                None => (default_acceleration(robot, i), AccelerationSource::Default),
            },
        )
        .collect()
}

/// The acceleration limits of `robot` [rad/s^2], one per joint (see
/// [`acceleration_limits_with_source`]).
pub fn acceleration_limits(robot: &Robot, urdf: Option<&str>) -> Vec<f64> {
    acceleration_limits_with_source(robot, urdf)
        .into_iter()
        .map(|(a, _)| a)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drake_acceleration_tags_are_read_per_joint() {
        let urdf = r#"<robot name="r" xmlns:drake="http://drake.mit.edu">
          <joint name="a" type="revolute"><drake:acceleration value="3.5"/></joint>
          <joint name="b" type="revolute"></joint>
          <joint name="c" type="revolute"><drake:acceleration value="-1"/></joint>
        </robot>"#;
        let names: Vec<String> = ["a", "b", "c"].iter().map(|s| s.to_string()).collect();
        assert_eq!(
            drake_accelerations(urdf, &names),
            vec![Some(3.5), None, None]
        );
    }

    /// Drake's own syntax, the `<limit>` attribute, in a URDF fixture (a
    /// two-joint arm): read when the robot is built, one joint without it
    /// falls back to the default.
    #[test]
    fn drake_acceleration_on_limit_is_read_from_a_urdf_file() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/fixtures/urdf/drake_acceleration.urdf"
        );
        let urdf = std::fs::read_to_string(path).unwrap();
        let robot = Robot::from_urdf(&urdf, "base", "tip").unwrap();
        assert_eq!(robot.joints[0].acceleration_limit, Some(8.57));
        assert_eq!(robot.joints[1].acceleration_limit, None);
        assert_eq!(
            acceleration_limits_with_source(&robot, None),
            vec![
                (8.57, AccelerationSource::Urdf),
                (DEFAULT_ACCELERATION_RAD_S2, AccelerationSource::Default)
            ]
        );
    }

    #[test]
    fn defaults_per_robot() {
        let panda = super::super::embedded("panda").unwrap();
        assert_eq!(acceleration_limits(&panda, None)[1], 7.5);
        let xarm = super::super::embedded("xarm7").unwrap();
        assert!(acceleration_limits(&xarm, None)
            .iter()
            .all(|a| *a == DEFAULT_ACCELERATION_RAD_S2));
    }
}
