//! URDF as people write it -> a checked kinematic tree: one root, every
//! joint between links that exist, every link with at most one parent
//! joint, no loops. Revolute, continuous, prismatic and fixed joints; other
//! elements and namespaced attributes (`gazebo`, `transmission`,
//! `drake:*`, ...) are ignored by the parser; visual geometry is never
//! opened.

use std::collections::{HashMap, HashSet};

use super::RobotError;
use crate::math::{rot_from_rpy, Pose, Vec3};

/// A parsed URDF whose links form one tree.
#[derive(Debug)]
pub(crate) struct UrdfTree {
    /// The parsed document.
    pub(crate) model: urdf_rs::Robot,
    /// Link name -> index into `model.links`.
    pub(crate) link_index: HashMap<String, usize>,
    /// Link index -> index of its parent joint in `model.joints`.
    pub(crate) parent_joint: Vec<Option<usize>>,
    /// Link index -> indices of its child joints.
    pub(crate) child_joints: Vec<Vec<usize>>,
    /// Index of the root link.
    pub(crate) root: usize,
}

/// Pose of a URDF `<origin>`: Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll).
pub(crate) fn pose_from_urdf(origin: &urdf_rs::Pose) -> Pose {
    let t = Vec3::new(origin.xyz[0], origin.xyz[1], origin.xyz[2]);
    let r = rot_from_rpy(origin.rpy[0], origin.rpy[1], origin.rpy[2]);
    Pose::from_parts(t.into(), r)
}

/// Parse a URDF document and check that it is one tree.
pub(crate) fn parse_tree(urdf: &str) -> Result<UrdfTree, RobotError> {
    // urdf-rs recurses per element: a deep document would overflow the stack.
    crate::depth::check_xml(urdf, crate::depth::MAX_XML_DEPTH).map_err(|e| {
        RobotError::UrdfParse {
            message: e.to_string(),
        }
    })?;
    let model = urdf_rs::read_from_string(urdf).map_err(|e| RobotError::UrdfParse {
        message: e.to_string(),
    })?;
    let elements = model.links.len() + model.joints.len();
    if elements > super::MAX_URDF_ELEMENTS {
        return Err(RobotError::TooLarge {
            what: "<link> and <joint> elements",
            count: elements,
            limit: super::MAX_URDF_ELEMENTS,
        });
    }
    let mut link_index = HashMap::new();
    for (i, l) in model.links.iter().enumerate() {
        if link_index.insert(l.name.clone(), i).is_some() {
            return Err(RobotError::UrdfTree {
                message: format!("link '{}' is defined twice", l.name),
            });
        }
    }
    let mut parent_joint: Vec<Option<usize>> = vec![None; model.links.len()];
    let mut child_joints: Vec<Vec<usize>> = vec![Vec::new(); model.links.len()];
    let mut joint_names = HashSet::new();
    for (j, joint) in model.joints.iter().enumerate() {
        if !joint_names.insert(joint.name.as_str()) {
            return Err(RobotError::UrdfTree {
                message: format!("joint '{}' is defined twice", joint.name),
            });
        }
        let find = |link: &str| {
            link_index
                .get(link)
                .copied()
                .ok_or_else(|| RobotError::UrdfTree {
                    message: format!(
                        "joint '{}' names link '{link}', which is not defined",
                        joint.name
                    ),
                })
        };
        let (parent, child) = (find(&joint.parent.link)?, find(&joint.child.link)?);
        if let Some(other) = parent_joint[child] {
            return Err(RobotError::UrdfTree {
                message: format!(
                    "link '{}' is the child of two joints ('{}' and '{}'): the URDF has a loop",
                    joint.child.link, model.joints[other].name, joint.name
                ),
            });
        }
        parent_joint[child] = Some(j);
        child_joints[parent].push(j);
    }
    let roots: Vec<usize> = (0..model.links.len())
        .filter(|&i| parent_joint[i].is_none())
        .collect();
    let root = match roots.as_slice() {
        [r] => *r,
        [] => {
            return Err(RobotError::UrdfTree {
                message: "no root link (every link has a parent joint): the URDF has a loop".into(),
            })
        }
        many => {
            return Err(RobotError::UrdfTree {
                message: format!(
                    "more than one root link: {}",
                    many.iter()
                        .map(|&i| format!("'{}'", model.links[i].name))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            })
        }
    };
    // Every link reachable from the root (else a cycle hangs apart).
    let mut seen = vec![false; model.links.len()];
    let mut stack = vec![root];
    while let Some(l) = stack.pop() {
        seen[l] = true;
        for &j in &child_joints[l] {
            let c = link_index[&model.joints[j].child.link];
            if !seen[c] {
                stack.push(c);
            }
        }
    }
    if let Some(l) = seen.iter().position(|s| !s) {
        return Err(RobotError::UrdfTree {
            message: format!(
                "link '{}' is not connected to the root '{}': the URDF has a loop",
                model.links[l].name, model.links[root].name
            ),
        });
    }
    Ok(UrdfTree {
        model,
        link_index,
        parent_joint,
        child_joints,
        root,
    })
}

impl UrdfTree {
    /// The link's name.
    pub(crate) fn link_name(&self, link: usize) -> &str {
        &self.model.links[link].name
    }

    /// Child link index of a joint.
    pub(crate) fn joint_child(&self, joint: usize) -> usize {
        self.link_index[&self.model.joints[joint].child.link]
    }

    /// The tip of the longest chain of movable joints from `base` (ties:
    /// the first in document order), for a default tip link.
    pub(crate) fn default_tip(&self, base: usize) -> usize {
        let mut best = (0usize, base);
        let mut stack = vec![(base, 0usize)];
        while let Some((l, depth)) = stack.pop() {
            if depth > best.0 {
                best = (depth, l);
            }
            for &j in self.child_joints[l].iter().rev() {
                let movable = !matches!(self.model.joints[j].joint_type, urdf_rs::JointType::Fixed);
                stack.push((self.joint_child(j), depth + usize::from(movable)));
            }
        }
        best.1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_links(extra: &str) -> String {
        format!(
            r#"<robot name="r" xmlns:drake="http://drake.mit.edu">
              <link name="a"/><link name="b"/>
              <joint name="j" type="revolute" drake:foo="1"><parent link="a"/><child link="b"/>
                <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
                <drake:rotor_inertia value="1"/></joint>
              {extra}
            </robot>"#
        )
    }

    #[test]
    fn unknown_elements_and_namespaced_attributes_are_ignored() {
        let extra = r#"<gazebo reference="b"><material>Gazebo/Grey</material></gazebo>
            <transmission name="t"><type>transmission_interface/SimpleTransmission</type>
              <joint name="j"><hardwareInterface>x</hardwareInterface></joint></transmission>
            <drake:collision_filter_group name="g"><drake:member link="a"/></drake:collision_filter_group>"#;
        let tree = parse_tree(&two_links(extra)).unwrap();
        assert_eq!(tree.link_name(tree.root), "a");
    }

    #[test]
    fn loops_and_two_roots_are_errors_naming_the_link() {
        let looped = two_links(
            r#"<joint name="k" type="fixed"><parent link="b"/><child link="a"/></joint>"#,
        );
        let e = parse_tree(&looped).unwrap_err().to_string();
        assert!(e.contains("loop"), "{e}");
        let two = two_links(r#"<link name="c"/>"#);
        let e = parse_tree(&two).unwrap_err().to_string();
        assert!(e.contains("more than one root") && e.contains("'c'"), "{e}");
        let dangling = two_links(
            r#"<joint name="k" type="fixed"><parent link="b"/><child link="zz"/></joint>"#,
        );
        let e = parse_tree(&dangling).unwrap_err().to_string();
        assert!(e.contains("'zz'"), "{e}");
    }

    #[test]
    fn nested_urdf_is_refused_before_parsing() {
        // 5,000 nested elements overflowed urdf-rs's stack.
        let deep = two_links(&format!("{}{}", "<x>".repeat(5000), "</x>".repeat(5000)));
        let e = parse_tree(&deep).unwrap_err();
        assert!(matches!(e, RobotError::UrdfParse { .. }), "{e}");
        assert!(e.to_string().contains("nested deeper than 64"), "{e}");
        // Unknown elements a few levels deep are still fine.
        let shallow = two_links(&format!("{}{}", "<x>".repeat(50), "</x>".repeat(50)));
        assert!(parse_tree(&shallow).is_ok());
    }

    #[test]
    fn long_chain_urdf_is_refused_by_its_element_count() {
        let mut urdf = String::from(r#"<robot name="r"><link name="l0"/>"#);
        for k in 1..=600 {
            urdf += &format!(
                r#"<link name="l{k}"/><joint name="j{k}" type="revolute"><parent link="l{}"/><child link="l{k}"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>"#,
                k - 1
            );
        }
        urdf += "</robot>";
        let e = parse_tree(&urdf).unwrap_err();
        assert!(
            matches!(
                e,
                RobotError::TooLarge {
                    count: 1201,
                    limit: super::super::MAX_URDF_ELEMENTS,
                    ..
                }
            ),
            "{e}"
        );
    }
}
