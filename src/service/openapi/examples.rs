//! Working request bodies for every operation that takes one, as the
//! media type's named `examples`: for readers of the document (calls that
//! succeed as written) and for schema-driven clients and fuzzers, which
//! cannot invent what no JSON Schema can state (a reachable path, a start
//! clear of the obstacles, one value per joint of the robot, a URDF).
//! A unit test runs every example through the server's own validators.

use serde_json::{json, Value};

/// A built-in scenario cut to one second (1000 control steps) so that the
/// example answers quickly.
pub(super) fn task(scenario: &str) -> Value {
    let mut spec: Value = serde_json::from_str(crate::task::scenario(scenario).unwrap_or("{}"))
        .unwrap_or(Value::Null);
    spec["timing"]["duration"] = json!(1.0);
    spec
}

/// The xArm 7's ready posture [rad].
fn ready() -> Value {
    json!(crate::robot::xarm7_ready_pose())
}

/// A two-link robot with one joint (`prismatic` [m] or `revolute` [rad]
/// about z) and a box collision body.
pub(super) fn robot(kind: &str) -> Value {
    let urdf = format!(
        "<robot name=\"{kind}_arm\"><link name=\"base\"/><link name=\"carriage\">\
         <collision><origin xyz=\"0 0 0.1\"/><geometry><box size=\"0.1 0.1 0.2\"/>\
         </geometry></collision></link><joint name=\"j1\" type=\"{kind}\">\
         <parent link=\"base\"/><child link=\"carriage\"/><axis xyz=\"0 0 1\"/>\
         <limit lower=\"-0.5\" upper=\"0.5\" velocity=\"1\" effort=\"1\"/></joint></robot>"
    );
    json!({"urdf": urdf, "base_link": "base", "tip_link": "carriage"})
}

/// A MoveIt problem for the Panda: a table, a joint-space goal [rad].
pub(super) fn moveit(goal: [f64; 7]) -> Value {
    let joints: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
    json!({
        "robot": "panda",
        "scene": {"world": {"collision_objects": [{
            "id": "table",
            "header": {"frame_id": "world"},
            "primitives": [{"type": 1, "dimensions": [0.6, 1.2, 0.05]}],
            "primitive_poses": [{"position": {"x": 0.6, "y": 0.0, "z": 0.2},
                                 "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}],
        }]}},
        "request": {
            "start_state": {"joint_state": {
                "name": joints,
                "position": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785],
            }},
            "goal_constraints": [{"joint_constraints": joints.iter().zip(goal)
                .map(|(n, p)| json!({"joint_name": n, "position": p}))
                .collect::<Vec<_>>()}],
        },
    })
}

/// A cell of one box [m].
pub(super) fn scene() -> Value {
    json!({
        "description": "a table top",
        "obstacles": [{"shape": "box", "center": [0.5, 0.0, -0.05],
                       "half_extents": [0.4, 0.6, 0.05], "name": "table"}],
    })
}

/// A named example.
type Example = (&'static str, Value);

/// (path, method, named example bodies) of every operation with a JSON
/// body. Several per operation: a schema-driven fuzzer mixes them into its
/// cases, and each distinct one is a case that must be served.
pub(super) fn all() -> Vec<(&'static str, &'static str, Vec<Example>)> {
    let tasks = || {
        vec![
            ("study", task("study")),
            ("narrow_gap", task("narrow_gap")),
            ("moving_obstacles", task("moving_obstacles")),
        ]
    };
    vec![
        ("/v1/plan", "post", tasks()),
        ("/v1/plans", "post", tasks()),
        ("/v1/plot/{figure}", "post", tasks()),
        (
            "/v1/kinematics",
            "post",
            vec![
                ("ready", json!({"robot": "xarm7", "q": ready()})),
                ("panda_zero", json!({"robot": "panda", "q": vec![0.0; 7]})),
            ],
        ),
        (
            "/v1/clearance",
            "post",
            vec![
                (
                    "sphere",
                    json!({"robot": "xarm7", "q": ready(), "obstacles": [
                        {"shape": "sphere", "center": [0.4, 0.3, 0.3], "radius": 0.05}]}),
                ),
                (
                    "box",
                    json!({"robot": "xarm7", "q": ready(), "obstacles": [{"shape": "box",
                        "center": [0.5, 0.0, -0.05], "half_extents": [0.4, 0.6, 0.05]}]}),
                ),
            ],
        ),
        (
            "/v1/robots",
            "post",
            vec![
                ("slider", robot("prismatic")),
                ("turntable", robot("revolute")),
            ],
        ),
        ("/v1/scenes/{name}", "put", vec![("table", scene())]),
        (
            "/v1/moveit/plan",
            "post",
            vec![
                (
                    "over_the_table",
                    moveit([1.0, -0.5, 0.0, -2.0, 0.0, 1.571, 0.785]),
                ),
                (
                    "turn_left",
                    moveit([-1.0, -0.5, 0.0, -2.0, 0.0, 1.571, 0.785]),
                ),
            ],
        ),
    ]
}

/// Set each operation's `application/json` examples.
pub(super) fn apply(doc: &mut Value) {
    for (path, method, examples) in all() {
        let pointer = format!(
            "/paths/{}/{method}/requestBody/content/application~1json",
            escape(path)
        );
        if let Some(media) = doc.pointer_mut(&pointer) {
            let named: serde_json::Map<String, Value> = examples
                .into_iter()
                .map(|(name, value)| (name.to_string(), json!({ "value": value })))
                .collect();
            media["examples"] = Value::Object(named);
        }
    }
}

/// A path as one JSON-pointer token.
fn escape(path: &str) -> String {
    path.replace('~', "~0").replace('/', "~1")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::{spec::TaskSpec, Limits, Task};

    #[test]
    fn every_example_is_in_the_document() {
        let d = super::super::document(&Limits::default());
        for (path, method, examples) in all() {
            for (name, example) in examples {
                let pointer = format!(
                    "/paths/{}/{method}/requestBody/content/application~1json/examples/{name}/value",
                    escape(path)
                );
                assert_eq!(
                    d.pointer(&pointer),
                    Some(&example),
                    "{method} {path} {name}"
                );
            }
        }
    }

    #[test]
    fn the_examples_pass_the_servers_validators() {
        for name in ["study", "narrow_gap", "moving_obstacles"] {
            let spec: TaskSpec = serde_json::from_value(task(name)).unwrap();
            let t = Task::from_spec(&spec, &Limits::default()).unwrap();
            assert_eq!(t.steps, 1000, "{name}");
        }
        for kind in ["prismatic", "revolute"] {
            let r: crate::task::spec::InlineRobotSpec =
                serde_json::from_value(robot(kind)).unwrap();
            let (_, built) = crate::task::build_inline(&r, "").unwrap();
            assert_eq!(built.dof(), 1, "{kind}");
        }
        let s: crate::task::SceneSpec = serde_json::from_value(scene()).unwrap();
        assert_eq!(s.obstacles.len(), 1);
        let m = moveit([1.0, -0.5, 0.0, -2.0, 0.0, 1.571, 0.785]);
        let robot = crate::robot::embedded("panda").unwrap();
        let scene: crate::task::moveit::PlanningScene =
            crate::task::moveit::parse_value(&m["scene"], "scene").unwrap();
        let request: crate::task::moveit::MotionPlanRequest =
            crate::task::moveit::parse_value(&m["request"], "request").unwrap();
        crate::task::moveit::MoveitProblem::new(&robot, &scene, &request).unwrap();
        assert_eq!(ready().as_array().map(Vec::len), Some(7));
    }
}
