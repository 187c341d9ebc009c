//! Joint acceleration limits [rad/s^2] for retiming: from the URDF when it
//! carries them (`<drake:acceleration value="..."/>` inside a `<joint>`,
//! the Drake extension), else a documented default per robot:
//!
//! | robot | limits [rad/s^2] | source |
//! |---|---|---|
//! | `panda` | 15, 7.5, 10, 12.5, 15, 20, 20 | Franka Emika's datasheet (ddq_max per joint) |
//! | any other (`xarm7` included) | [`DEFAULT_ACCELERATION_RAD_S2`] on every joint | a default, not a datasheet value: give `retime.acceleration_limits` in the spec for the real ones |

use super::Robot;

/// Acceleration limit [rad/s^2] of a joint without data.
pub const DEFAULT_ACCELERATION_RAD_S2: f64 = 10.0;

/// The Panda's joint acceleration limits [rad/s^2] (Franka datasheet).
const PANDA_ACCELERATION_RAD_S2: [f64; 7] = [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0];

/// `<drake:acceleration value="a"/>` of each named joint in `urdf`, if any.
pub fn drake_accelerations(urdf: &str, joints: &[String]) -> Vec<Option<f64>> {
    let mut out = vec![None; joints.len()];
    let reader = xml::reader::EventReader::from_str(urdf);
    let mut current: Option<usize> = None;
    for event in reader.into_iter().map_while(Result::ok) {
        match event {
            xml::reader::XmlEvent::StartElement {
                name, attributes, ..
            } => {
                let attr = |key: &str| {
                    attributes
                        .iter()
                        .find(|a| a.name.local_name == key)
                        .map(|a| a.value.clone())
                };
                if name.local_name == "joint" && name.prefix.is_none() {
                    current = attr("name").and_then(|n| joints.iter().position(|j| *j == n));
                } else if name.local_name == "acceleration"
                    && name.prefix.as_deref() == Some("drake")
                {
                    if let (Some(i), Some(v)) = (
                        current,
                        attr("value").and_then(|v| v.trim().parse::<f64>().ok()),
                    ) {
                        if v.is_finite() && v > 0.0 {
                            out[i] = Some(v);
                        }
                    }
                }
            }
            xml::reader::XmlEvent::EndElement { name } if name.local_name == "joint" => {
                current = None;
            }
            _ => {}
        }
    }
    out
}

/// The acceleration limits of `robot` [rad/s^2], one per joint: the URDF's
/// `drake:acceleration` where given (`urdf`: the robot's URDF text, if
/// known), else the per-robot default above.
pub fn acceleration_limits(robot: &Robot, urdf: Option<&str>) -> Vec<f64> {
    let names = robot.joint_names();
    let from_urdf = urdf.map_or_else(
        || vec![None; names.len()],
        |u| drake_accelerations(u, &names),
    );
    (0..robot.dof())
        .map(|i| {
            from_urdf[i].unwrap_or(if robot.name == "panda" && robot.dof() == 7 {
                PANDA_ACCELERATION_RAD_S2[i]
            } else {
                DEFAULT_ACCELERATION_RAD_S2
            })
        })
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
