//! The constraints the server enforces, written into the generated OpenAPI
//! document so that a client (or a schema-driven fuzzer) can validate a
//! request before sending it.
//!
//! utoipa derives types and structure from the Rust types but not their
//! ranges: a `[f64; 3]` becomes an array of any length, an `f64` any number.
//! The ranges live with the validators (`task::domain`, `task::validate`,
//! the planner's options), so they are stated here from the same constants,
//! as one table of rules. Every rule must match a property of the document
//! (a unit test fails on a renamed field), and the bounds are the validators'
//! own: inclusive where the validator accepts the bound (`minimum`),
//! exclusive where it does not (`exclusiveMinimum`).
//!
//! What a JSON Schema cannot say is left to the descriptions: bounds that
//! depend on another field (`timing.half_period >= control.dt`,
//! `k * control.dt < 2`), on the robot (one joint value per joint, within
//! its limits) or on geometry (a reachable path, a start clear of the
//! obstacles). The schema is therefore a superset of what the server
//! accepts, as tight as its language allows: whatever it rejects, the server
//! rejects too.

use serde_json::{json, Map, Value};

use crate::task::domain::{
    MAX_COORD_M, MAX_JOINT_RAD, MAX_LINK_RADIUS_M, MAX_OBSTACLE_SPEED, MAX_SIZE_M, MAX_TIME_S,
    MIN_SIZE_M,
};
use crate::task::Limits;

/// One constraint: `patch` is merged into every schema of property
/// `property` found inside component `component` (through nested objects,
/// `oneOf` variants and array items, not through `$ref`s).
struct Rule {
    component: &'static str,
    property: &'static str,
    patch: Value,
}

fn rule(component: &'static str, property: &'static str, patch: Value) -> Rule {
    Rule {
        component,
        property,
        patch,
    }
}

/// A number in [lo, hi].
fn closed(lo: f64, hi: f64) -> Value {
    json!({"minimum": lo, "maximum": hi})
}

/// A number in (lo, hi].
fn open_low(lo: f64, hi: f64) -> Value {
    json!({"exclusiveMinimum": lo, "maximum": hi})
}

/// An array of exactly `n` items, each matching `item`.
fn fixed(n: usize, item: Value) -> Value {
    json!({"minItems": n, "maxItems": n, "items": item})
}

/// A position [m]: three coordinates within +-MAX_COORD_M.
fn position() -> Value {
    fixed(3, closed(-MAX_COORD_M, MAX_COORD_M))
}

/// A list of at most `max` positions.
fn positions(min: usize, max: usize) -> Value {
    json!({"minItems": min, "maxItems": max, "items": position()})
}

/// The constraint table, from the validators' constants and `limits`.
fn rules(limits: &Limits) -> Vec<Rule> {
    let size = closed(MIN_SIZE_M, MAX_SIZE_M);
    let rpy = fixed(3, closed(-1e3, 1e3));
    let vec3 = fixed(3, json!({}));
    let quaternion = fixed(4, json!({}));
    let max_duration = limits.max_steps as f64 * limits.max_dt;
    vec![
        // The task.
        rule("TaskSpec", "link_radius", closed(0.0, MAX_LINK_RADIUS_M)),
        rule(
            "TaskSpec",
            "link_radii",
            json!({"additionalProperties": closed(0.0, MAX_LINK_RADIUS_M)}),
        ),
        rule("TaskSpec", "safety_margin", closed(0.0, 1.0)),
        rule(
            "TaskSpec",
            "obstacles",
            json!({"maxItems": limits.max_obstacles}),
        ),
        rule(
            "StartSpec",
            "q",
            json!({"items": closed(-MAX_JOINT_RAD, MAX_JOINT_RAD)}),
        ),
        rule(
            "StartSpec",
            "seed",
            json!({"items": closed(-MAX_JOINT_RAD, MAX_JOINT_RAD)}),
        ),
        rule("IkOptions", "damping", closed(0.0, 1.0)),
        rule("IkOptions", "tolerance", closed(1e-15, 1.0)),
        rule("IkOptions", "max_step", open_low(0.0, 10.0)),
        rule("IkOptions", "max_iters", json!({"maximum": 100_000})),
        rule("PathSpec", "from", position()),
        rule("PathSpec", "to", position()),
        rule("PathSpec", "points", positions(2, 10_000)),
        rule("PathSpec", "blend_radius", closed(0.0, MAX_SIZE_M)),
        rule("PathSpec", "center", position()),
        rule("PathSpec", "start", position()),
        rule("PathSpec", "normal", position()),
        rule("PathSpec", "through", positions(3, 3)),
        rule(
            "TimingSpec",
            "cruise_fraction",
            json!({"minimum": 0.0, "exclusiveMaximum": 1.0}),
        ),
        rule("TimingSpec", "stroke_time", open_low(0.0, MAX_TIME_S)),
        rule("TimingSpec", "max_velocity", open_low(0.0, 1e3)),
        rule("TimingSpec", "max_acceleration", open_low(0.0, 1e4)),
        // A goal task.
        rule(
            "GoalSpec",
            "q",
            json!({"items": closed(-MAX_JOINT_RAD, MAX_JOINT_RAD)}),
        ),
        rule("GoalSpec", "position", fixed(3, closed(-1e3, 1e3))),
        rule("GoalSpec", "orientation", fixed(4, json!({}))),
        rule("GoalSpec", "rpy", fixed(3, closed(-1e3, 1e3))),
        rule("GoalSpec", "position_tolerance_m", open_low(0.0, 0.1)),
        rule("GoalSpec", "orientation_tolerance_rad", open_low(0.0, 0.5)),
        // Retiming.
        rule(
            "RetimeSpec",
            "acc_limits",
            json!({"items": open_low(0.0, crate::task::retime::MAX_ACCELERATION_RAD_S2)}),
        ),
        rule("TimingSpec", "half_period", open_low(0.0, MAX_TIME_S)),
        rule("TimingSpec", "t_start", closed(-1e9, 1e9)),
        rule("TimingSpec", "duration", open_low(0.0, max_duration)),
        rule("ControlSpec", "dt", open_low(0.0, limits.max_dt)),
        rule("ControlSpec", "k0", closed(0.0, 1e3)),
        rule("ControlSpec", "damping", closed(0.0, 1.0)),
        rule("ControlSpec", "numeric_step", open_low(0.0, 0.1)),
        rule("ControlSpec", "influence_distance", open_low(0.0, 10.0)),
        rule("ControlSpec", "singularity_threshold", closed(0.0, 1.0)),
        rule("ControlSpec", "max_damping", closed(0.0, 1.0)),
        rule("ControlSpec", "smooth_sharpness", closed(1.0, 1e12)),
        rule("ControlSpec", "damper_gain", closed(0.0, 100.0)),
        rule(
            "ControlSpec",
            "joint_limit_gain",
            json!({"exclusiveMinimum": 0.0}),
        ),
        rule("ControlSpec", "qp_null_weight", closed(0.0, 1e6)),
        rule("OutputSpec", "sample_dt", open_low(0.0, MAX_TIME_S)),
        // The tool task.
        rule("ControlTaskSpec", "axis", vec3.clone()),
        rule("ControlTaskSpec", "rotation_weight_m", open_low(0.0, 100.0)),
        rule("FrameSpec", "xyz", fixed(3, closed(-10.0, 10.0))),
        rule("FrameSpec", "rpy", rpy.clone()),
        rule(
            "FrameSpec",
            "quaternion",
            fixed(4, closed(-1.0 - 1e-6, 1.0 + 1e-6)),
        ),
        rule("OrientationKeySpec", "rpy", rpy.clone()),
        rule(
            "OrientationKeySpec",
            "quaternion",
            fixed(4, closed(-1.0 - 1e-6, 1.0 + 1e-6)),
        ),
        rule("OrientationKeySpec", "s", closed(0.0, 1.0)),
        rule("PostureSpec", "gain", json!({"exclusiveMinimum": 0.0})),
        rule(
            "PostureSpec",
            "reference",
            json!({"items": closed(-MAX_JOINT_RAD, MAX_JOINT_RAD)}),
        ),
        // Obstacles.
        rule("ObstacleSpec", "center", position()),
        rule("ObstacleSpec", "from", position()),
        rule("ObstacleSpec", "to", position()),
        rule("ObstacleSpec", "radius", size.clone()),
        rule("ObstacleSpec", "height", size.clone()),
        rule("ObstacleSpec", "scale", size.clone()),
        rule("ObstacleSpec", "voxel_m", size.clone()),
        rule("ObstacleSpec", "half_extents", fixed(3, size.clone())),
        rule("ObstacleSpec", "axis", vec3.clone()),
        rule("ObstacleSpec", "orientation", quaternion),
        rule("ObstacleSpec", "rpy", rpy),
        rule("ObstacleSpec", "vertices", json!({"items": vec3.clone()})),
        rule(
            "ObstacleSpec",
            "triangles",
            json!({"maxItems": crate::geometry::shape::mesh::MAX_TRIANGLES, "items": vec3.clone()}),
        ),
        rule(
            "ObstacleSpec",
            "points",
            positions(0, crate::geometry::shape::point_cloud::MAX_POINTS),
        ),
        rule(
            "MotionSpec",
            "velocity",
            fixed(3, closed(-MAX_OBSTACLE_SPEED, MAX_OBSTACLE_SPEED)),
        ),
        rule("MotionSpec", "axis", vec3.clone()),
        rule("MotionSpec", "amplitude", closed(0.0, MAX_SIZE_M)),
        rule("MotionSpec", "period", closed(1e-3, MAX_TIME_S)),
        rule("MotionSpec", "phase", closed(-1e6, 1e6)),
        // The one-shot requests.
        rule(
            "KinematicsRequest",
            "q",
            json!({"items": closed(-MAX_JOINT_RAD, MAX_JOINT_RAD)}),
        ),
        rule(
            "ClearanceRequest",
            "q",
            json!({"items": closed(-MAX_JOINT_RAD, MAX_JOINT_RAD)}),
        ),
        rule(
            "ClearanceRequest",
            "link_radius",
            closed(0.0, MAX_LINK_RADIUS_M),
        ),
        rule(
            "ClearanceRequest",
            "obstacles",
            json!({"maxItems": limits.max_obstacles}),
        ),
        // The planner.
        rule("PlannerOptions", "range", open_low(0.0, 100.0)),
        rule("PlannerOptions", "goal_bias", closed(0.0, 1.0)),
        rule(
            "PlannerOptions",
            "time_limit_s",
            open_low(0.0, limits.max_planner_time_s),
        ),
        rule(
            "PlannerOptions",
            "simplify_time_limit_s",
            closed(0.0, limits.max_planner_time_s),
        ),
        rule(
            "PlannerOptions",
            "simplify_attempts",
            json!({"maximum": 100_000}),
        ),
        rule("PlannerOptions", "clearance_m", closed(0.0, 1.0)),
        rule("PlannerOptions", "acceleration_limit", open_low(0.0, 1e4)),
        rule(
            "PlannerOptions",
            "default_velocity_limit",
            open_low(0.0, 1e4),
        ),
        rule("PlannerOptions", "sample_dt", closed(1e-3, 10.0)),
        // A u64: utoipa says int64, whose range ends at 2^63 - 1.
        rule(
            "PlannerOptions",
            "seed",
            json!({"format": "uint64", "maximum": u64::MAX}),
        ),
    ]
}

/// Components whose objects refuse unknown fields (`deny_unknown_fields`):
/// every object schema in them gets `additionalProperties: false`.
const CLOSED: &[&str] = &[
    "TaskSpec",
    "InlineRobotSpec",
    "StartSpec",
    "IkOptions",
    "PathSpec",
    "TimingSpec",
    "ControlSpec",
    "OutputSpec",
    "ObstacleSpec",
    "MotionSpec",
    "ControlTaskSpec",
    "FrameSpec",
    "OrientationKeySpec",
    "PostureSpec",
    "SceneSpec",
    "KinematicsRequest",
    "ClearanceRequest",
    "MoveitPlanRequest",
    "PlannerOptions",
    "GoalSpec",
    "RetimeSpec",
];

/// Add the server's constraints to `doc` (the document utoipa generated).
pub(crate) fn apply(doc: &mut Value, limits: &Limits) {
    let Some(schemas) = doc
        .pointer_mut("/components/schemas")
        .and_then(Value::as_object_mut)
    else {
        return;
    };
    for r in rules(limits) {
        if let Some(s) = schemas.get_mut(r.component) {
            patch_property(s, r.property, &r.patch);
        }
    }
    if let Some(s) = schemas.get_mut("GainSpec") {
        gain(s);
    }
    // A MoveIt message is an object, or YAML text (utoipa says object).
    for field in ["scene", "request"] {
        let p = schemas
            .get_mut("MoveitPlanRequest")
            .and_then(|m| m.pointer_mut(&format!("/properties/{field}")));
        if let Some(p) = p {
            let description = p.get("description").cloned().unwrap_or(Value::Null);
            *p = json!({
                "description": description,
                "oneOf": [{"type": "object"}, {"type": "string", "description": "YAML (or JSON) text"}],
            });
        }
    }
    for name in CLOSED {
        if let Some(s) = schemas.get_mut(*name) {
            close_objects(s);
        }
    }
    parameters(doc);
}

/// `GainSpec`: a number >= 0, or three of them (and k * control.dt < 2,
/// which depends on another field).
fn gain(s: &mut Value) {
    if let Some(variants) = s.get_mut("oneOf").and_then(Value::as_array_mut) {
        for v in variants {
            if v.get("type") == Some(&json!("array")) {
                merge(v, &fixed(3, json!({"minimum": 0.0})));
            } else {
                merge(v, &json!({"minimum": 0.0}));
            }
        }
    }
}

/// The path and query parameters the handlers check.
fn parameters(doc: &mut Value) {
    let scene_name = json!({
        "pattern": "^[A-Za-z0-9_-][A-Za-z0-9_.-]{0,63}$",
        "minLength": 1,
        "maxLength": crate::task::scene::MAX_SCENE_NAME,
    });
    let figures: Vec<&str> = crate::plot::Figure::ALL.iter().map(|f| f.name()).collect();
    let scenarios: Vec<&str> = crate::task::SCENARIOS.iter().map(|(n, _)| *n).collect();
    let table: [(&str, &str, Value); 6] = [
        ("/v1/scenes/{name}", "name", scene_name),
        ("/v1/plot/{figure}", "figure", json!({"enum": figures})),
        ("/v1/scenarios/{name}", "name", json!({"enum": scenarios})),
        ("/v1/plans", "cursor", json!({"format": "uuid"})),
        ("/v1/plan", "include", json!({"enum": ["", "geometry"]})),
        (
            "/v1/plans/{id}/samples",
            "include",
            json!({"enum": ["", "geometry"]}),
        ),
    ];
    let Some(paths) = doc.get_mut("paths").and_then(Value::as_object_mut) else {
        return;
    };
    for (path, name, patch) in table {
        let Some(ops) = paths.get_mut(path).and_then(Value::as_object_mut) else {
            continue;
        };
        for op in ops.values_mut() {
            let Some(params) = op.get_mut("parameters").and_then(Value::as_array_mut) else {
                continue;
            };
            for p in params {
                if p.get("name") == Some(&json!(name)) {
                    if let Some(s) = p.get_mut("schema") {
                        if patch.get("enum").is_some() || patch.get("format").is_some() {
                            // The enum or format replaces a looser `pattern`.
                            if let Some(o) = s.as_object_mut() {
                                o.remove("pattern");
                            }
                        }
                        merge(s, &patch);
                    }
                }
            }
        }
    }
}

/// Merge `patch` into `target`, objects key by key, anything else replaced.
fn merge(target: &mut Value, patch: &Value) {
    match (target, patch) {
        (Value::Object(t), Value::Object(p)) => {
            for (k, v) in p {
                merge(t.entry(k.clone()).or_insert(Value::Object(Map::new())), v);
            }
        }
        (t, p) => *t = p.clone(),
    }
}

/// Merge `patch` into every schema of `property` inside `s`; returns how
/// many it found.
fn patch_property(s: &mut Value, property: &str, patch: &Value) -> usize {
    let mut found = 0;
    if let Some(p) = s.pointer_mut(&format!("/properties/{property}")) {
        merge(p, patch);
        found += 1;
    }
    children(s, Some(property), &mut |c| {
        found += patch_property(c, property, patch)
    });
    found
}

/// `additionalProperties: false` on every object schema with properties.
fn close_objects(s: &mut Value) {
    if let Some(o) = s.as_object_mut() {
        if o.contains_key("properties") {
            o.insert("additionalProperties".into(), Value::Bool(false));
        }
    }
    children(s, None, &mut close_objects);
}

/// Call `f` on each schema nested in `s` (not through `$ref`s): its
/// properties but `skip`, its `oneOf` / `anyOf` / `allOf` variants and its
/// `items`.
fn children(s: &mut Value, skip: Option<&str>, f: &mut dyn FnMut(&mut Value)) {
    if let Some(props) = s.get_mut("properties").and_then(Value::as_object_mut) {
        for (name, p) in props.iter_mut() {
            if Some(name.as_str()) != skip {
                f(p);
            }
        }
    }
    for key in ["oneOf", "anyOf", "allOf"] {
        if let Some(variants) = s.get_mut(key).and_then(Value::as_array_mut) {
            variants.iter_mut().for_each(&mut *f);
        }
    }
    if let Some(items) = s.get_mut("items") {
        f(items);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn document() -> Value {
        super::super::document(&Limits::default())
    }

    #[test]
    fn every_rule_names_a_property_of_the_generated_document() {
        let raw =
            serde_json::to_value(<super::super::ApiDoc as utoipa::OpenApi>::openapi()).unwrap();
        let mut schemas = raw["components"]["schemas"].clone();
        for r in rules(&Limits::default()) {
            let s = schemas
                .get_mut(r.component)
                .unwrap_or_else(|| panic!("no component {}", r.component));
            let n = patch_property(s, r.property, &r.patch);
            assert!(
                n > 0,
                "{}.{} is not in the document",
                r.component,
                r.property
            );
        }
        for name in CLOSED {
            assert!(schemas.get(*name).is_some(), "no component {name}");
        }
    }

    #[test]
    fn fixed_arrays_and_ranges_are_stated() {
        let d = document();
        let s = &d["components"]["schemas"];
        let line = &s["PathSpec"]["oneOf"][0];
        assert_eq!(line["additionalProperties"], json!(false));
        assert_eq!(line["properties"]["from"]["minItems"], json!(3));
        assert_eq!(line["properties"]["from"]["maxItems"], json!(3));
        assert_eq!(
            line["properties"]["from"]["items"]["maximum"],
            json!(MAX_COORD_M)
        );
        let timing = &s["TimingSpec"]["properties"];
        assert_eq!(timing["duration"]["exclusiveMinimum"], json!(0.0));
        assert_eq!(timing["duration"]["maximum"], json!(1e6));
        let control = &s["ControlSpec"]["properties"];
        assert_eq!(control["dt"]["maximum"], json!(0.1));
        assert_eq!(control["damping"]["minimum"], json!(0.0));
        let gain = &s["GainSpec"]["oneOf"];
        assert_eq!(gain[0]["minimum"], json!(0.0));
        assert_eq!(gain[1]["maxItems"], json!(3));
        let scene = &d["paths"]["/v1/scenes/{name}"]["get"]["parameters"][0]["schema"];
        assert_eq!(scene["maxLength"], json!(64));
        let figure = &d["paths"]["/v1/plot/{figure}"]["post"]["parameters"][0]["schema"];
        assert_eq!(
            figure["enum"].as_array().map(Vec::len),
            Some(crate::plot::Figure::ALL.len())
        );
    }

    /// The documented bounds are the validator's: the study task with one
    /// field at its documented bound validates, just past it does not.
    #[test]
    fn documented_bounds_are_the_validators_bounds() {
        use crate::task::{self, spec::TaskSpec};
        let study: Value = serde_json::from_str(task::scenario("study").unwrap()).unwrap();
        let d = document();
        let s = &d["components"]["schemas"];
        let cases: [(&str, &Value, f64); 6] = [
            (
                "/control/damping",
                &s["ControlSpec"]["properties"]["damping"],
                1.0,
            ),
            ("/control/k0", &s["ControlSpec"]["properties"]["k0"], 1.0),
            (
                "/safety_margin",
                &s["TaskSpec"]["properties"]["safety_margin"],
                1.0,
            ),
            (
                "/control/max_damping",
                &s["ControlSpec"]["properties"]["max_damping"],
                1.0,
            ),
            (
                "/control/smooth_sharpness",
                &s["ControlSpec"]["properties"]["smooth_sharpness"],
                1.0,
            ),
            (
                "/timing/t_start",
                &s["TimingSpec"]["properties"]["t_start"],
                1.0,
            ),
        ];
        let validates = |pointer: &str, x: f64| {
            let mut spec = study.clone();
            let mut at = &mut spec;
            for part in pointer.trim_start_matches('/').split('/') {
                if at.get(part).is_none() {
                    at[part] = Value::Null;
                }
                at = at.get_mut(part).unwrap();
            }
            *at = json!(x);
            let spec: TaskSpec = serde_json::from_value(spec).unwrap();
            task::Task::from_spec(&spec, &Limits::default()).is_ok()
        };
        for (pointer, schema, _) in cases {
            let lo = schema["minimum"].as_f64().unwrap();
            let hi = schema["maximum"].as_f64().unwrap();
            // k0 * dt <= 1 and influence_distance > safety_margin bind
            // earlier than the documented ranges; test the ranges' own ends.
            if pointer == "/control/k0" || pointer == "/safety_margin" {
                assert!(validates(pointer, lo), "{pointer} = {lo}");
                assert!(!validates(pointer, lo - 1e-9), "{pointer} below {lo}");
                assert!(
                    !validates(pointer, hi * (1.0 + 1e-9) + 1e-9),
                    "{pointer} above {hi}"
                );
                continue;
            }
            assert!(validates(pointer, lo), "{pointer} = {lo}");
            assert!(validates(pointer, hi), "{pointer} = {hi}");
            assert!(
                !validates(pointer, lo - lo.abs().max(1.0) * 1e-9),
                "{pointer} below {lo}"
            );
            assert!(
                !validates(pointer, hi + hi.abs().max(1.0) * 1e-9),
                "{pointer} above {hi}"
            );
        }
    }
}
