//! The robot model: a serial chain of revolute joints loaded from URDF, its
//! joint limits and its link collision capsules; forward kinematics and
//! position Jacobians live in [`kinematics`].

mod kinematics;
mod model;

pub use kinematics::KinematicsError;
pub use model::{Joint, LinkCapsule, Robot, RobotError, DEFAULT_LINK_RADIUS};

/// The embedded UFACTORY xArm 7 URDF (bare chain, exact right angles).
pub const XARM7_URDF: &str = include_str!("../../assets/robots/xarm7.urdf");
/// The embedded xArm 7 link capsules (data file beside the URDF).
pub const XARM7_CAPSULES: &str = include_str!("../../assets/robots/xarm7.capsules.json");

/// Names of the embedded robots, for `robot: "<name>"` in a task spec.
pub const EMBEDDED_ROBOTS: &[&str] = &["xarm7"];

/// Load an embedded robot by name, or `None` when no such robot is embedded.
pub fn embedded(name: &str) -> Option<Robot> {
    match name {
        "xarm7" => Some(
            Robot::from_urdf_with_capsules(XARM7_URDF, "link_base", "link7", Some(XARM7_CAPSULES))
                .expect("the embedded xArm 7 model is valid (tested)"),
        ),
        _ => None,
    }
}

/// The xArm 7 ready pose of the study [rad]: (0, 0.7, 0, pi/2, 0, pi/2 - 0.7, 0).
pub fn xarm7_ready_pose() -> [f64; 7] {
    let h = std::f64::consts::FRAC_PI_2;
    [0.0, 0.7, 0.0, h, 0.0, h - 0.7, 0.0]
}
