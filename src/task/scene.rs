//! Named and inline scenes: a list of obstacles a task takes as its cell
//! (`"scene"`), with the task's own `obstacles` added on top.
//!
//! The service keeps named scenes in its store (`PUT /v1/scenes/{name}`) and
//! puts a named scene's content in the spec before validation; validation
//! sees only inline scenes.

use serde::{Deserialize, Serialize};

use super::spec::ObstacleSpec;
use super::validate::{world_from_specs, Limits, SpecError};

/// A scene: obstacles in the world frame (metres), as a task's `obstacles`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    /// What the scene is.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The obstacles.
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
}

/// A task's `scene`: the name of a stored scene, or a scene inline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(untagged)]
pub enum SceneRef {
    /// A scene stored in the service (`PUT /v1/scenes/{name}`).
    Named(String),
    /// A scene given in place.
    Inline(#[serde(deserialize_with = "super::strict::object")] SceneSpec),
}

/// Longest scene name [characters].
pub const MAX_SCENE_NAME: usize = 64;

/// A scene name: 1 to 64 of `A-Z a-z 0-9 _ - .`, not starting with a dot.
pub fn check_scene_name(name: &str) -> Result<(), SpecError> {
    let ok = !name.is_empty()
        && name.len() <= MAX_SCENE_NAME
        && !name.starts_with('.')
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'_' | b'-' | b'.'));
    if ok {
        Ok(())
    } else {
        Err(SpecError::invalid(
            "name",
            format!("a scene name is 1 to {MAX_SCENE_NAME} of A-Z a-z 0-9 _ - . (not starting with '.')"),
        ))
    }
}

/// Check a scene's obstacles; errors name `<prefix>obstacles[i].<field>`.
pub fn check_scene(scene: &SceneSpec, limits: &Limits, prefix: &str) -> Result<(), SpecError> {
    world_from_specs(&scene.obstacles, limits)
        .map(|_| ())
        .map_err(|mut e| {
            e.field = format!("{prefix}{}", e.field);
            e
        })
}

/// The obstacles of a task: its scene's (validated, errors under `scene.`)
/// then its own, in that order.
pub(crate) fn task_obstacles(
    scene: Option<&SceneRef>,
    own: &[ObstacleSpec],
    limits: &Limits,
) -> Result<Vec<ObstacleSpec>, SpecError> {
    match scene {
        None => Ok(own.to_vec()),
        Some(SceneRef::Named(name)) => Err(SpecError::invalid(
            "scene",
            format!(
                "named scene '{name}': named scenes are kept by the service (PUT /v1/scenes/{{name}}); here give the scene inline ({{\"obstacles\": [...]}})"
            ),
        )),
        Some(SceneRef::Inline(s)) => {
            check_scene(s, limits, "scene.")?;
            // The task's own obstacles alone first, so that their errors
            // keep their indices.
            world_from_specs(own, limits)?;
            let mut all = s.obstacles.clone();
            for (i, o) in all.iter_mut().enumerate() {
                o.set_default_name(i);
            }
            let offset = all.len();
            all.extend(own.iter().cloned().enumerate().map(|(i, mut o)| {
                o.set_default_name(offset + i);
                o
            }));
            Ok(all)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::{Task, TaskSpec};

    fn study_with(scene: serde_json::Value, own: serde_json::Value) -> TaskSpec {
        let mut v: serde_json::Value =
            serde_json::from_str(crate::task::scenario("study").unwrap()).unwrap();
        v["scene"] = scene;
        v["obstacles"] = own;
        serde_json::from_value(v).unwrap()
    }

    #[test]
    fn a_scene_gives_the_same_world_as_its_obstacles_inline() {
        let study: TaskSpec = TaskSpec::from_json(crate::task::scenario("study").unwrap()).unwrap();
        let obstacles = serde_json::to_value(&study.obstacles).unwrap();
        let split = study_with(
            serde_json::json!({"obstacles": [obstacles[0].clone()]}),
            serde_json::json!([obstacles[1].clone()]),
        );
        let a = Task::from_spec(&study, &Limits::default()).unwrap();
        let b = Task::from_spec(&split, &Limits::default()).unwrap();
        assert_eq!(a.world.len(), b.world.len());
        for i in 0..a.world.len() {
            let id = crate::geometry::ObstacleId(i);
            assert_eq!(a.world.name(id), b.world.name(id));
        }
        let ra = crate::sim::run(&a).unwrap().report;
        let rb = crate::sim::run(&b).unwrap().report;
        assert_eq!(ra.clearance, rb.clearance);
    }

    #[test]
    fn a_bad_scene_obstacle_names_its_field_under_scene() {
        let spec = study_with(
            serde_json::json!({"obstacles": [{"shape": "sphere", "center": [1, 0, 0], "radius": -1}]}),
            serde_json::json!([]),
        );
        let e = Task::from_spec(&spec, &Limits::default()).unwrap_err();
        assert_eq!(e.field, "scene.obstacles[0].radius");
    }

    #[test]
    fn a_named_scene_outside_the_service_is_a_clear_error() {
        let spec = study_with(serde_json::json!("cell"), serde_json::json!([]));
        let e = Task::from_spec(&spec, &Limits::default()).unwrap_err();
        assert_eq!(e.field, "scene");
        assert!(e.message.contains("inline"), "{}", e.message);
    }

    #[test]
    fn scene_names_are_checked() {
        assert!(check_scene_name("table_cell-2.v1").is_ok());
        for bad in ["", ".hidden", "a/b", "..", &"x".repeat(65), "é"] {
            assert!(check_scene_name(bad).is_err(), "{bad}");
        }
    }
}
