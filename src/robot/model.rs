//! Robot model: joints, limits, the links the chain carries, their
//! capsules, the self-collision pairs and named states; built once from
//! URDF (+ SRDF, meshes, a capsule file) by [`Robot::load`].

use std::collections::{HashMap, HashSet};

use nalgebra::{Point3, Unit};
use serde::Deserialize;

use super::collision::{fit_link, link_points, FitOptions, LinkFit, MeshSource, NoMeshes};
use super::srdf::{parse_srdf, sample_disabled_pairs, AcmOptions, DisabledPair};
use super::urdf::{parse_tree, pose_from_urdf};
use crate::math::{Pose, Vec3};

/// Errors while building a robot model.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RobotError {
    /// The URDF text could not be parsed.
    #[error("URDF could not be parsed: {message}")]
    UrdfParse {
        /// The parser's message.
        message: String,
    },
    /// A link named as base or tip, or by a capsule, is not in the URDF.
    #[error("link '{link}' is not in the URDF")]
    LinkNotFound {
        /// The missing link.
        link: String,
    },
    /// The tip link is not a descendant of the base link.
    #[error("no chain of joints leads from '{base}' to '{tip}'")]
    NoChain {
        /// Base link.
        base: String,
        /// Tip link.
        tip: String,
    },
    /// A joint on the chain is neither revolute, continuous nor fixed.
    #[error("joint '{joint}' is {kind}; only revolute, continuous and fixed joints are supported")]
    UnsupportedJoint {
        /// Joint name.
        joint: String,
        /// Its URDF type.
        kind: String,
    },
    /// A joint has a zero or non-finite axis, origin or limit.
    #[error("joint '{joint}' has an invalid {what}")]
    InvalidJoint {
        /// Joint name.
        joint: String,
        /// What is wrong (axis, origin, limits).
        what: &'static str,
    },
    /// The capsule file is malformed.
    #[error("link capsules: {message}")]
    Capsules {
        /// What is wrong, with the offending entry.
        message: String,
    },
    /// The URDF's links do not form one tree (loop, two roots, a joint
    /// naming an undefined link, a name defined twice).
    #[error("URDF: {message}")]
    UrdfTree {
        /// What is wrong, naming the link or joint.
        message: String,
    },
    /// A movable joint the chain depends on mimics another joint.
    #[error("joint '{joint}' mimics '{leader}'; mimic joints are not supported")]
    Mimic {
        /// The mimicking joint.
        joint: String,
        /// The joint it follows.
        leader: String,
    },
    /// A link's collision geometry is invalid.
    #[error("link '{link}': collision geometry: {message}")]
    Collision {
        /// Link name.
        link: String,
        /// What is wrong.
        message: String,
    },
    /// A collision mesh is missing or unreadable.
    #[error("link '{link}': mesh '{file}': {reason}")]
    Mesh {
        /// Link name.
        link: String,
        /// The filename as the URDF writes it.
        file: String,
        /// Why it could not be used.
        reason: String,
    },
    /// The SRDF could not be parsed or names an unknown link.
    #[error("SRDF: {message}")]
    Srdf {
        /// What is wrong.
        message: String,
    },
    /// The chain has no movable joint.
    #[error("the chain from '{base}' to '{tip}' has no movable joint")]
    NoJoints {
        /// Base link.
        base: String,
        /// Tip link.
        tip: String,
    },
    /// The robot is larger than a model may be (see [`MAX_JOINTS`],
    /// [`MAX_LINKS`], [`MAX_URDF_ELEMENTS`]).
    #[error("{count} {what}, more than the {limit} a robot may have")]
    TooLarge {
        /// What was counted (`movable joints on the chain`, ...).
        what: &'static str,
        /// How many the description has.
        count: usize,
        /// The most allowed.
        limit: usize,
    },
    /// The build was cancelled (its request timed out or was dropped).
    #[error("the robot build was cancelled")]
    Cancelled,
}

/// Most movable joints on a robot's chain. The cost of a build grows with
/// the links squared (the disabled-pair sampling evaluates
/// [`AcmOptions::samples`] poses for every link pair), and a plan's with
/// the joints.
pub const MAX_JOINTS: usize = 32;
/// Most links a robot carries (the chain and everything hanging off it):
/// at most 64 x 63 / 2 = 2016 pairs for the disabled-pair sampling, about
/// 0.2 s of sampling per 100 pairs on one core.
pub const MAX_LINKS: usize = 64;
/// Most `<link>` plus `<joint>` elements of a URDF document.
pub const MAX_URDF_ELEMENTS: usize = 1024;

fn cancelled(cancel: Option<&std::sync::atomic::AtomicBool>) -> bool {
    cancel.is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed))
}

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum JointKind {
    /// Rotation about the axis by q [rad] (URDF revolute or continuous).
    Revolute,
    /// Translation along the axis by q [m].
    Prismatic,
}

/// One movable joint of the chain.
#[derive(Clone, Debug)]
pub struct Joint {
    /// URDF joint name.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Pose of the joint frame (q = 0) in the previous movable frame; fixed
    /// joints between two movable ones are folded in.
    pub pose_prev_joint: Pose,
    /// Rotation (or translation) axis in the joint frame (unit).
    pub axis: Unit<Vec3>,
    /// True when the axis is exactly +z (fast path).
    pub(crate) axis_is_z: bool,
    /// Lower position limit [rad or m] (-inf for continuous joints).
    pub lower: f64,
    /// Upper position limit [rad or m] (+inf for continuous joints).
    pub upper: f64,
    /// Velocity limit [rad/s or m/s] (+inf when the URDF gives none).
    pub velocity_limit: f64,
    /// Acceleration limit [rad/s^2 or m/s^2] from the URDF's
    /// `drake:acceleration` (None when it gives none; see [`super::limits`]).
    pub acceleration_limit: Option<f64>,
}

/// A collision capsule rigidly attached to one frame of the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkCapsule {
    /// URDF link name.
    pub link: String,
    /// Index of the frame it moves with (0 = base, i = after joint i).
    pub frame: usize,
    /// First axis endpoint in that frame [m].
    pub a_frame: Vec3,
    /// Second axis endpoint in that frame [m].
    pub b_frame: Vec3,
    /// Radius [m].
    pub radius: f64,
}

/// A link carried by the chain (on it, or hanging off it).
#[derive(Clone, Debug, PartialEq)]
pub struct RobotLink {
    /// URDF link name.
    pub name: String,
    /// Index of the frame it moves with (0 = base, i = after joint i).
    pub frame: usize,
    /// Pose of the link frame in that frame.
    pub pose_frame_link: Pose,
    /// Its parent link (index into `Robot::links`); None for the base.
    pub parent: Option<usize>,
}

/// What a robot is built from (URDF text, optional SRDF and capsule file).
#[derive(Clone, Copy, Debug)]
pub struct RobotDescription<'a> {
    /// The URDF XML.
    pub urdf: &'a str,
    /// Base link (default: the SRDF's first chain, else the URDF's root).
    pub base_link: Option<&'a str>,
    /// Tip link (default: the SRDF's first chain, else the end of the
    /// longest chain of movable joints).
    pub tip_link: Option<&'a str>,
    /// SRDF XML: disabled collision pairs and named states.
    pub srdf: Option<&'a str>,
    /// Capsule file JSON; overrides the capsules fitted to the geometry.
    pub capsules_json: Option<&'a str>,
    /// Capsule fitting options.
    pub fit: FitOptions,
    /// How disabled pairs are computed without an SRDF.
    pub acm: AcmOptions,
    /// Set by another thread to stop the build (a request that timed out
    /// or whose client left): [`Robot::load`] then returns
    /// [`RobotError::Cancelled`] within one link fit or 256 samples.
    pub cancel: Option<&'a std::sync::atomic::AtomicBool>,
}

impl<'a> RobotDescription<'a> {
    /// A description with the given base and tip and defaults otherwise.
    pub fn new(urdf: &'a str, base_link: &'a str, tip_link: &'a str) -> Self {
        Self {
            urdf,
            base_link: Some(base_link),
            tip_link: Some(tip_link),
            srdf: None,
            capsules_json: None,
            fit: FitOptions::default(),
            acm: AcmOptions::default(),
            cancel: None,
        }
    }
}

/// An immutable serial-chain robot model.
#[derive(Clone, Debug)]
pub struct Robot {
    /// Robot name from the URDF.
    pub name: String,
    /// Base link name (frame 0).
    pub base_link: String,
    /// Tip link name; the end-effector point is its origin.
    pub tip_link: String,
    /// The movable joints from base to tip.
    pub joints: Vec<Joint>,
    /// Link name of each frame: `frame_links[0]` is the base link,
    /// `frame_links[i]` the child link of joint i.
    pub frame_links: Vec<String>,
    /// Pose of the tip link in the last joint frame (fixed joints after it).
    pub pose_n_tip: Pose,
    /// Link collision capsules.
    pub capsules: Vec<LinkCapsule>,
    /// Every link the chain carries, parents before children.
    pub links: Vec<RobotLink>,
    /// Link pairs left out of self-collision (from the SRDF, else sampled).
    pub disabled_pairs: Vec<DisabledPair>,
    /// Capsule pairs (i < j, indices into `capsules`) checked for
    /// self-collision: different links, not disabled.
    pub self_pairs: Vec<(usize, usize)>,
    /// Named configurations (SRDF group states covering every joint).
    pub named_states: Vec<(String, Vec<f64>)>,
    /// Fit figures of the capsules fitted to collision geometry.
    pub fits: Vec<LinkFit>,
    /// Every link's real collision solids (its URDF `<collision>`
    /// elements), empty for a robot without collision geometry. The
    /// capsules bound them; these are the shapes themselves.
    pub solids: Vec<LinkSolid>,
}

/// One real collision solid of a link.
#[derive(Clone, Debug)]
pub struct LinkSolid {
    /// The link.
    pub link: String,
    /// Index into `Robot::links`.
    pub link_index: usize,
    /// The kinematic frame carrying it (index into the FK frames).
    pub frame: usize,
    /// The link's pose in that frame.
    pub pose_frame_link: Pose,
    /// The solid, its pose in the link's frame.
    pub solid: crate::geometry::solid::Solid,
}

/// Capsule file format (see assets/robots/xarm7.capsules.json).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CapsuleFile {
    #[allow(dead_code)]
    #[serde(default)]
    description: Option<String>,
    default_radius: f64,
    capsules: Vec<CapsuleEntry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CapsuleEntry {
    link: String,
    from: [f64; 3],
    to: [f64; 3],
    #[serde(default)]
    radius: Option<f64>,
}

/// Default link capsule radius [m] when none is given (the study's 0.063).
pub const DEFAULT_LINK_RADIUS: f64 = 0.063;

fn checked_origin(j: &urdf_rs::Joint) -> Result<Pose, RobotError> {
    let origin = pose_from_urdf(&j.origin);
    if !origin.translation.vector.iter().all(|v| v.is_finite())
        || !origin.rotation.matrix().iter().all(|v| v.is_finite())
    {
        return Err(RobotError::InvalidJoint {
            joint: j.name.clone(),
            what: "origin",
        });
    }
    Ok(origin)
}

fn checked_axis(j: &urdf_rs::Joint) -> Result<Unit<Vec3>, RobotError> {
    let axis = Vec3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
    let norm = axis.norm();
    if !norm.is_finite() || norm < 1e-12 {
        return Err(RobotError::InvalidJoint {
            joint: j.name.clone(),
            what: "axis",
        });
    }
    Ok(Unit::new_normalize(axis))
}

/// The motion of a joint off the chain held at 0 (clamped into its limits).
fn held_motion(j: &urdf_rs::Joint) -> Result<Pose, RobotError> {
    use urdf_rs::JointType as T;
    let q = match j.joint_type {
        T::Revolute | T::Prismatic if j.limit.lower <= j.limit.upper => {
            0.0_f64.clamp(j.limit.lower, j.limit.upper)
        }
        _ => 0.0,
    };
    Ok(match j.joint_type {
        T::Revolute | T::Continuous if q != 0.0 => Pose::from_parts(
            Vec3::zeros().into(),
            crate::math::Rot3::from_axis_angle(&checked_axis(j)?, q),
        ),
        T::Prismatic if q != 0.0 => Pose::from_parts(
            (checked_axis(j)?.into_inner() * q).into(),
            crate::math::Rot3::identity(),
        ),
        _ => Pose::identity(),
    })
}

impl Robot {
    /// Build the chain from `base_link` to `tip_link` of a URDF, with capsules
    /// generated by the default rule (one per non-zero segment between
    /// consecutive joint-frame origins, radius [`DEFAULT_LINK_RADIUS`]) when
    /// no link has collision geometry (meshes are not available here).
    pub fn from_urdf(urdf: &str, base_link: &str, tip_link: &str) -> Result<Self, RobotError> {
        Self::from_urdf_with_capsules(urdf, base_link, tip_link, None)
    }

    /// As [`Robot::from_urdf`], with capsules from a capsule file (JSON) when given.
    pub fn from_urdf_with_capsules(
        urdf: &str,
        base_link: &str,
        tip_link: &str,
        capsules_json: Option<&str>,
    ) -> Result<Self, RobotError> {
        Self::load(
            &RobotDescription {
                capsules_json,
                ..RobotDescription::new(urdf, base_link, tip_link)
            },
            &NoMeshes,
        )
    }

    /// Build a robot from its description; meshes named by `<collision>`
    /// come from `meshes`.
    pub fn load(desc: &RobotDescription<'_>, meshes: &dyn MeshSource) -> Result<Self, RobotError> {
        let tree = parse_tree(desc.urdf)?;
        let srdf = desc.srdf.map(parse_srdf).transpose()?;
        let model = &tree.model;
        let find = |link: &str| {
            tree.link_index
                .get(link)
                .copied()
                .ok_or_else(|| RobotError::LinkNotFound { link: link.into() })
        };
        let base = match desc.base_link {
            Some(b) => find(b)?,
            None => match srdf.as_ref().and_then(|s| s.chains.first()) {
                Some((_, b, _)) => find(b)?,
                None => tree.root,
            },
        };
        let tip = match desc.tip_link {
            Some(t) => find(t)?,
            None => match srdf.as_ref().and_then(|s| s.chains.first()) {
                Some((_, _, t)) => find(t)?,
                None => tree.default_tip(base),
            },
        };
        let (base_link, tip_link) = (
            tree.link_name(base).to_string(),
            tree.link_name(tip).to_string(),
        );
        // Walk up from the tip to the base through parent joints.
        let mut chain = Vec::new();
        let mut link = tip;
        while link != base {
            let j = tree.parent_joint[link].ok_or_else(|| RobotError::NoChain {
                base: base_link.clone(),
                tip: tip_link.clone(),
            })?;
            chain.push(j);
            link = tree.link_index[&model.joints[j].parent.link];
        }
        chain.reverse();
        let chain_movable: HashSet<&str> = chain
            .iter()
            .map(|&j| &model.joints[j])
            .filter(|j| j.joint_type != urdf_rs::JointType::Fixed)
            .map(|j| j.name.as_str())
            .collect();

        let mut joints = Vec::new();
        let mut frame_links = vec![base_link.clone()];
        // Where every carried link sits: (frame index, pose in that frame).
        let mut links: Vec<RobotLink> = vec![RobotLink {
            name: base_link.clone(),
            frame: 0,
            pose_frame_link: Pose::identity(),
            parent: None,
        }];
        let mut pending = Pose::identity();
        for &ji in &chain {
            let j = &model.joints[ji];
            let origin = checked_origin(j)?;
            let parent = links.len() - 1;
            match j.joint_type {
                urdf_rs::JointType::Fixed => {
                    pending *= origin;
                    links.push(RobotLink {
                        name: j.child.link.clone(),
                        frame: joints.len(),
                        pose_frame_link: pending,
                        parent: Some(parent),
                    });
                }
                urdf_rs::JointType::Revolute
                | urdf_rs::JointType::Continuous
                | urdf_rs::JointType::Prismatic => {
                    if let Some(m) = &j.mimic {
                        return Err(RobotError::Mimic {
                            joint: j.name.clone(),
                            leader: m.joint.clone(),
                        });
                    }
                    let axis = checked_axis(j)?;
                    let (lower, upper) = if j.joint_type == urdf_rs::JointType::Continuous {
                        (f64::NEG_INFINITY, f64::INFINITY)
                    } else {
                        (j.limit.lower, j.limit.upper)
                    };
                    if lower.is_nan() || upper.is_nan() || lower > upper {
                        return Err(RobotError::InvalidJoint {
                            joint: j.name.clone(),
                            what: "limits",
                        });
                    }
                    let velocity_limit = if j.limit.velocity > 0.0 {
                        j.limit.velocity
                    } else {
                        f64::INFINITY
                    };
                    let kind = if j.joint_type == urdf_rs::JointType::Prismatic {
                        JointKind::Prismatic
                    } else {
                        JointKind::Revolute
                    };
                    joints.push(Joint {
                        name: j.name.clone(),
                        kind,
                        pose_prev_joint: pending * origin,
                        axis_is_z: kind == JointKind::Revolute && axis.into_inner() == Vec3::z(),
                        axis,
                        lower,
                        upper,
                        velocity_limit,
                        acceleration_limit: None,
                    });
                    pending = Pose::identity();
                    frame_links.push(j.child.link.clone());
                    links.push(RobotLink {
                        name: j.child.link.clone(),
                        frame: joints.len(),
                        pose_frame_link: Pose::identity(),
                        parent: Some(parent),
                    });
                }
                ref other => {
                    return Err(RobotError::UnsupportedJoint {
                        joint: j.name.clone(),
                        kind: format!("{other:?}").to_lowercase(),
                    })
                }
            }
        }
        if joints.is_empty() {
            return Err(RobotError::NoJoints {
                base: base_link,
                tip: tip_link,
            });
        }
        if joints.len() > MAX_JOINTS {
            return Err(RobotError::TooLarge {
                what: "movable joints on the chain",
                count: joints.len(),
                limit: MAX_JOINTS,
            });
        }
        // Links hanging off the chain (hand, fingers, camera, ...): carried
        // by their parent's frame; movable joints off the chain are held at
        // 0 (clamped into their limits).
        let on_chain: HashSet<String> = links.iter().map(|l| l.name.clone()).collect();
        let mut stack: Vec<usize> = (0..links.len()).rev().collect();
        while let Some(li) = stack.pop() {
            let parent_link = tree.link_index[&links[li].name];
            for &ji in &tree.child_joints[parent_link] {
                let j = &model.joints[ji];
                if on_chain.contains(&j.child.link) {
                    continue;
                }
                if let Some(m) = &j.mimic {
                    if j.joint_type != urdf_rs::JointType::Fixed
                        && chain_movable.contains(m.joint.as_str())
                    {
                        return Err(RobotError::Mimic {
                            joint: j.name.clone(),
                            leader: m.joint.clone(),
                        });
                    }
                }
                let held = held_motion(j)?;
                let pose = links[li].pose_frame_link * checked_origin(j)? * held;
                links.push(RobotLink {
                    name: j.child.link.clone(),
                    frame: links[li].frame,
                    pose_frame_link: pose,
                    parent: Some(li),
                });
                stack.push(links.len() - 1);
                if links.len() > MAX_LINKS {
                    return Err(RobotError::TooLarge {
                        what: "links on or hanging off the chain",
                        count: links.len(),
                        limit: MAX_LINKS,
                    });
                }
            }
        }
        let names: Vec<String> = joints.iter().map(|j| j.name.clone()).collect();
        for (joint, a) in joints
            .iter_mut()
            .zip(super::limits::drake_accelerations(desc.urdf, &names))
        {
            joint.acceleration_limit = a;
        }
        let mut robot = Robot {
            name: model.name.clone(),
            base_link,
            tip_link,
            joints,
            frame_links,
            pose_n_tip: pending,
            capsules: Vec::new(),
            links,
            disabled_pairs: Vec::new(),
            self_pairs: Vec::new(),
            named_states: Vec::new(),
            fits: Vec::new(),
            solids: Vec::new(),
        };
        let link_frames: HashMap<String, (usize, Pose)> = robot
            .links
            .iter()
            .map(|l| (l.name.clone(), (l.frame, l.pose_frame_link)))
            .collect();
        robot.capsules = match desc.capsules_json {
            Some(text) => parse_capsules(text, &link_frames)?,
            None => {
                let mut capsules = Vec::new();
                let mut solids = Vec::new();
                for (link_index, l) in robot.links.iter().enumerate() {
                    if cancelled(desc.cancel) {
                        return Err(RobotError::Cancelled);
                    }
                    let mut points = link_points(&model.links[tree.link_index[&l.name]], meshes)?;
                    solids.extend(points.solids.drain(..).map(|solid| LinkSolid {
                        link: l.name.clone(),
                        link_index,
                        frame: l.frame,
                        pose_frame_link: l.pose_frame_link,
                        solid,
                    }));
                    if points.points.is_empty() {
                        continue;
                    }
                    let (pieces, fit) = fit_link(&l.name, &points, &desc.fit);
                    for p in pieces {
                        capsules.push(LinkCapsule {
                            link: l.name.clone(),
                            frame: l.frame,
                            a_frame: (l.pose_frame_link * Point3::from(p.a)).coords,
                            b_frame: (l.pose_frame_link * Point3::from(p.b)).coords,
                            radius: p.radius,
                        });
                    }
                    robot.fits.push(fit);
                }
                robot.solids = solids;
                if capsules.is_empty() {
                    robot.default_capsules(DEFAULT_LINK_RADIUS)
                } else {
                    capsules
                }
            }
        };
        if let Some(srdf) = &srdf {
            robot.named_states = srdf
                .states
                .iter()
                .filter_map(|s| {
                    let q: Option<Vec<f64>> = robot
                        .joints
                        .iter()
                        .map(|j| s.joints.iter().find(|(n, _)| *n == j.name).map(|(_, v)| *v))
                        .collect();
                    q.map(|q| (s.name.clone(), q))
                })
                .collect();
        }
        robot.disabled_pairs = match &srdf {
            Some(srdf) => {
                for p in &srdf.disabled {
                    for l in [&p.link1, &p.link2] {
                        if !tree.link_index.contains_key(l) {
                            return Err(RobotError::Srdf {
                                message: format!(
                                    "disable_collisions names link '{l}', which is not in the URDF"
                                ),
                            });
                        }
                    }
                }
                srdf.disabled.clone()
            }
            None => sample_disabled_pairs(&robot, &desc.acm, desc.cancel)
                .ok_or(RobotError::Cancelled)?,
        };
        robot.self_pairs = robot.checked_pairs();
        Ok(robot)
    }

    /// Number of movable joints n.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Joint names in chain order.
    pub fn joint_names(&self) -> Vec<String> {
        self.joints.iter().map(|j| j.name.clone()).collect()
    }

    /// The default capsule rule: one capsule per segment between consecutive
    /// joint-frame origins (and on to the tip), zero-length ones skipped.
    pub fn default_capsules(&self, radius: f64) -> Vec<LinkCapsule> {
        let n = self.dof();
        let mut out = Vec::new();
        for frame in 0..=n {
            let next = if frame < n {
                self.joints[frame].pose_prev_joint.translation.vector
            } else {
                self.pose_n_tip.translation.vector
            };
            if next.norm() > 1e-9 {
                out.push(LinkCapsule {
                    link: self.frame_links[frame].clone(),
                    frame,
                    a_frame: Vec3::zeros(),
                    b_frame: next,
                    radius,
                });
            }
        }
        out
    }

    /// Capsule pairs that enter the self-collision checks (different links,
    /// not disabled), i < j.
    pub fn checked_pairs(&self) -> Vec<(usize, usize)> {
        let disabled: HashSet<(&str, &str)> = self
            .disabled_pairs
            .iter()
            .flat_map(|p| {
                [
                    (p.link1.as_str(), p.link2.as_str()),
                    (p.link2.as_str(), p.link1.as_str()),
                ]
            })
            .collect();
        let mut out = Vec::new();
        for (i, a) in self.capsules.iter().enumerate() {
            for (j, b) in self.capsules.iter().enumerate().skip(i + 1) {
                if a.link != b.link && !disabled.contains(&(a.link.as_str(), b.link.as_str())) {
                    out.push((i, j));
                }
            }
        }
        out
    }

    /// A named configuration (`ready`), if the robot has one.
    pub fn named_state(&self, name: &str) -> Option<&[f64]> {
        self.named_states
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, q)| q.as_slice())
    }

    /// Set every capsule's radius [m].
    pub fn set_link_radius(&mut self, radius: f64) {
        for c in &mut self.capsules {
            c.radius = radius;
        }
    }

    /// True when q is within the position limits (inclusive).
    pub fn within_limits(&self, q: &[f64]) -> bool {
        q.iter()
            .zip(&self.joints)
            .all(|(v, j)| *v >= j.lower && *v <= j.upper)
    }
}

fn parse_capsules(
    text: &str,
    link_frames: &HashMap<String, (usize, Pose)>,
) -> Result<Vec<LinkCapsule>, RobotError> {
    let file: CapsuleFile = serde_json::from_str(text).map_err(|e| RobotError::Capsules {
        message: e.to_string(),
    })?;
    if !(file.default_radius.is_finite() && file.default_radius >= 0.0) {
        return Err(RobotError::Capsules {
            message: "default_radius must be finite and >= 0".into(),
        });
    }
    file.capsules
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let (frame, pose_frame_link) =
                link_frames
                    .get(&c.link)
                    .ok_or_else(|| RobotError::Capsules {
                        message: format!("capsules[{i}]: link '{}' is not on the chain", c.link),
                    })?;
            let radius = c.radius.unwrap_or(file.default_radius);
            let finite = c.from.iter().chain(&c.to).all(|v| v.is_finite());
            if !(finite && radius.is_finite() && radius >= 0.0) {
                return Err(RobotError::Capsules {
                    message: format!(
                        "capsules[{i}]: endpoints and radius must be finite, radius >= 0"
                    ),
                });
            }
            Ok(LinkCapsule {
                link: c.link.clone(),
                frame: *frame,
                a_frame: (pose_frame_link * nalgebra::Point3::from(Vec3::from(c.from))).coords,
                b_frame: (pose_frame_link * nalgebra::Point3::from(Vec3::from(c.to))).coords,
                radius,
            })
        })
        .collect()
}
