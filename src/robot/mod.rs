//! The robot model: a serial chain of revolute and prismatic joints loaded
//! from URDF ([`urdf`]), the links it carries and their containing capsules
//! ([`collision`]), disabled self-collision pairs and named states
//! ([`srdf`]), the built-in robots ([`catalog`]); forward kinematics and
//! Jacobians live in `kinematics`.

pub mod catalog;
pub mod collision;
mod kinematics;
pub mod limits;
mod model;
pub mod srdf;
mod urdf;

pub use catalog::{
    builtin, xarm7_ready_pose, BuiltIns, Registry, RegistryFull, RobotResolver, RobotSource,
    BUILTIN_ROBOTS, XARM7_CAPSULES, XARM7_URDF,
};
pub use collision::{FitOptions, LinkFit, MeshFiles, MeshMap, MeshSource, NoMeshes};
pub use kinematics::{Jac6, KinematicsError};
pub use model::{
    Joint, JointKind, LinkCapsule, LinkSolid, Robot, RobotDescription, RobotError, RobotLink,
    DEFAULT_LINK_RADIUS, MAX_JOINTS, MAX_LINKS, MAX_URDF_ELEMENTS,
};
pub use srdf::{AcmOptions, DisabledPair};

/// Names of the embedded robots (the built-ins), for `robot: "<name>"`.
pub const EMBEDDED_ROBOTS: &[&str] = BUILTIN_ROBOTS;

/// An embedded robot by name (a copy of the shared built-in), or `None`.
pub fn embedded(name: &str) -> Option<Robot> {
    builtin(name).map(|r| (*r).clone())
}
