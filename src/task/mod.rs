//! The task spec: the one JSON contract of the CLI and the HTTP API
//! ([`spec`]), and its validation into a [`Task`] the engine can run.

pub mod domain;
pub mod goal;
pub mod moveit;
mod path;
pub mod retime;
mod robot;
pub mod scene;
mod shapes;
pub mod spec;
pub(crate) mod strict;
mod tagged;
pub mod tool;
mod validate;

pub use goal::{GoalSpec, GoalTask};
pub use robot::{build_inline, build_inline_with, resolve_robot, robot_error, robot_source};
pub use scene::{SceneRef, SceneSpec};
pub use shapes::{inline_files, inline_obstacle_files, FileAccess};
pub use spec::{parse_json, TaskSpec};
pub use validate::{
    check_joint_values, link_radius, world_from_specs, Limits, SpecError, SpecErrorKind, Start,
    Task,
};

/// The embedded scenarios, by name.
pub const SCENARIOS: &[(&str, &str)] = &[
    ("study", include_str!("../../assets/scenarios/study.json")),
    (
        "narrow_gap",
        include_str!("../../assets/scenarios/narrow_gap.json"),
    ),
    (
        "moving_obstacles",
        include_str!("../../assets/scenarios/moving_obstacles.json"),
    ),
    (
        "panda_table_pick",
        include_str!("../../assets/scenarios/panda_table_pick.json"),
    ),
    (
        "pose_study",
        include_str!("../../assets/scenarios/pose_study.json"),
    ),
    (
        "panda_arc",
        include_str!("../../assets/scenarios/panda_arc.json"),
    ),
    (
        "panda_post_goal",
        include_str!("../../assets/scenarios/panda_post_goal.json"),
    ),
];

/// The JSON text of an embedded scenario.
pub fn scenario(name: &str) -> Option<&'static str> {
    SCENARIOS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, text)| *text)
}
