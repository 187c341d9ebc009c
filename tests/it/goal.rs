//! Goal tasks (`goal` instead of `path`): the CLI's `run` and
//! `POST /v1/plan` plan a certified motion and answer samples and a report;
//! bad goals and planner settings name their field; no solution within the
//! time limit is a result.

use axum::http::{Method, StatusCode};
use serde_json::{json, Value};

use super::common::{call, state};

fn fixture() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/panda_post_goal.json")
}

fn spec() -> Value {
    serde_json::from_str(&std::fs::read_to_string(fixture()).unwrap()).unwrap()
}

async fn post(body: &Value) -> (StatusCode, Value) {
    post_to("/v1/plan", body).await
}

async fn post_to(uri: &str, body: &Value) -> (StatusCode, Value) {
    call(state(), Method::POST, uri, Some(body)).await
}

fn q(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// A solved run: certified, from the start to the goal, within the joint
/// velocity limits by finite differences, clearance positive.
fn check_solved(out: &Value, start: &[f64], goal: &[f64]) {
    let r = &out["report"];
    assert_eq!(r["kind"], "plan");
    assert_eq!(r["solved"], true, "{r}");
    assert_eq!(r["certified"], true);
    assert!(r["clearance"]["min_m"].as_f64().unwrap() > 0.0, "{r}");
    let samples = out["samples"].as_array().unwrap();
    assert!(samples.len() > 10);
    let first = q(&samples[0]["q"]);
    let last = q(&samples[samples.len() - 1]["q"]);
    for i in 0..7 {
        assert!((first[i] - start[i]).abs() < 1e-9 && (last[i] - goal[i]).abs() < 1e-9);
    }
    let robot = nullpath::robot::builtin("panda").unwrap();
    for w in samples.windows(2) {
        let dt = w[1]["t"].as_f64().unwrap() - w[0]["t"].as_f64().unwrap();
        let (a, b) = (q(&w[0]["q"]), q(&w[1]["q"]));
        for (j, joint) in robot.joints.iter().enumerate() {
            let v = (b[j] - a[j]).abs() / dt;
            assert!(
                v <= joint.velocity_limit * (1.0 + 1e-6),
                "joint {j}: {v} rad/s"
            );
        }
    }
}

#[test]
fn cli_run_plans_a_goal_task_and_names_bad_fields() {
    let exe = env!("CARGO_BIN_EXE_nullpath");
    let out = std::process::Command::new(exe)
        .args(["run", fixture().to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let s = spec();
    check_solved(&v, &q(&s["start"]["q"]), &q(&s["goal"]["q"]));
    // A goal outside joint 4's limits, a bad planner setting.
    let dir = tempfile::tempdir().unwrap();
    for (patch, field) in [
        (
            json!({"goal": {"q": [2.0, -0.785, 0.0, 0.5, 0.0, 1.571, 0.785]}}),
            "goal.q[3]",
        ),
        (json!({"planner": {"goal_bias": 1.5}}), "planner.goal_bias"),
    ] {
        let mut s = spec();
        for (k, v) in patch.as_object().unwrap() {
            s[k] = v.clone();
        }
        let file = dir.path().join("bad.json");
        std::fs::write(&file, s.to_string()).unwrap();
        let out = std::process::Command::new(exe)
            .args(["run", file.to_str().unwrap()])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.contains(field),
            "{field}: {err}"
        );
    }
}

#[tokio::test]
async fn post_plan_answers_a_goal_task() {
    let s = spec();
    let (status, out) = post(&s).await;
    assert_eq!(status, StatusCode::OK, "{out}");
    check_solved(&out, &q(&s["start"]["q"]), &q(&s["goal"]["q"]));
    // The same seed gives the same motion.
    let (_, again) = post(&s).await;
    assert_eq!(out["report"]["waypoints"], again["report"]["waypoints"]);
}

#[tokio::test]
async fn a_position_goal_is_solved_by_collision_aware_ik() {
    let mut s = spec();
    s["goal"] = json!({"position": [0.3, 0.35, 0.45], "orientation": [1, 0, 0, 0]});
    let (status, out) = post(&s).await;
    assert_eq!(status, StatusCode::OK, "{out}");
    let goal = q(&out["report"]["goal_q"]);
    check_solved(&out, &q(&s["start"]["q"]), &goal);
    // The goal configuration puts the tip at the position.
    let robot = nullpath::robot::builtin("panda").unwrap();
    let poses = robot.forward_kinematics(&goal).unwrap();
    let tip = (poses[robot.dof()] * robot.pose_n_tip).translation.vector;
    let err = (tip - nullpath::math::Vec3::new(0.3, 0.35, 0.45)).norm();
    assert!(err <= 1e-4, "{err} m");
}

#[tokio::test]
async fn bad_goal_tasks_are_422_naming_the_field() {
    let robot = nullpath::robot::builtin("panda").unwrap();
    // The goal's hand inside a ball.
    let goal = [2.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
    let poses = robot.forward_kinematics(&goal).unwrap();
    let hand = (poses[robot.dof()] * robot.pose_n_tip).translation.vector;
    let ball = json!([{"shape": "sphere", "center": [hand.x, hand.y, hand.z], "radius": 0.05}]);
    let cases = [
        (
            "goal",
            json!({"q": [2.0, -0.785, 0.0, 0.5, 0.0, 1.571, 0.785]}),
            "goal.q[3]",
        ),
        ("goal", json!({"q": [1, 2]}), "goal.q"),
        (
            "goal",
            json!({"position": [3.0, 0.0, 0.5]}),
            "goal.position",
        ),
        (
            "goal",
            json!({"position": [0.3, 0, 0.5], "link": "nope"}),
            "goal.link",
        ),
        ("obstacles", ball, "goal.q"),
        ("start", json!({"q": [9, 0, 0, -1, 0, 1, 0]}), "start.q[0]"),
        ("planner", json!({"range": 0}), "planner.range"),
        (
            "planner",
            json!({"time_limit_s": -1}),
            "planner.time_limit_s",
        ),
        ("planner", json!({"sample_dt": 0}), "planner.sample_dt"),
        (
            "path",
            json!({"type": "line", "from": [0, 0, 0], "to": [0, 0, 1]}),
            "path",
        ),
    ];
    for (key, value, field) in cases {
        let mut s = spec();
        s[key] = value;
        let (status, out) = post(&s).await;
        assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{key}: {out}");
        assert_eq!(out["error"]["field"], field, "{key}: {out}");
    }
    // Unknown planner setting: rejected by the JSON extractor.
    let mut s = spec();
    s["planner"] = json!({"rnage": 1});
    let (status, out) = post(&s).await;
    assert!(status.is_client_error(), "{out}");
}

#[tokio::test]
async fn no_solution_within_the_time_limit_is_a_result() {
    let mut s = spec();
    s["planner"] = json!({"time_limit_s": 1e-6});
    let (status, out) = post(&s).await;
    assert_eq!(status, StatusCode::OK, "{out}");
    let r = &out["report"];
    assert_eq!(r["solved"], false);
    assert_eq!(r["failure"], "no solution within the time limit");
    assert_eq!(out["samples"].as_array().unwrap().len(), 0);
}

/// A motion timed under a tiny acceleration limit lasts minutes: more
/// samples than a planned answer may hold (a quarter of the response cap).
/// It is refused before its samples are made, naming `planner.sample_dt`,
/// on both planning routes (it was a 200 of 235 MB before).
#[tokio::test]
async fn a_planned_answer_over_its_share_of_the_response_cap_is_422() {
    let mut s = spec();
    s["planner"]["acceleration_limit"] = json!(1.5e-4);
    s["planner"]["sample_dt"] = json!(1e-3);
    let (status, body) = post(&s).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
    assert_eq!(body["error"]["field"], "planner.sample_dt", "{body}");
    let message = body["error"]["message"].as_str().unwrap();
    assert!(message.contains("over the limit of"), "{message}");

    let scene = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/mbm/box_panda/scene0001.yaml"),
    )
    .unwrap();
    let request = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/mbm/box_panda/request0001.yaml"),
    )
    .unwrap();
    let body = json!({"scene": scene, "request": request,
        "planner": {"acceleration_limit": 1.5e-4, "sample_dt": 1e-3}});
    let (status, body) = post_to("/v1/moveit/plan", &body).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
    assert_eq!(body["error"]["field"], "planner.sample_dt", "{body}");
}

/// `?include=geometry` gives each planned sample what the viewer draws:
/// the tip position, the clearance and closest pair, one segment per link
/// of `report.links`, and the witnesses; the clearance matches the
/// report's minimum (which also covers the waypoints) from above.
#[tokio::test]
async fn a_planned_run_with_geometry_has_what_the_viewer_draws() {
    let (status, out) = post_to("/v1/plan?include=geometry", &spec()).await;
    assert_eq!(status, StatusCode::OK, "{out}");
    let links = out["report"]["links"].as_array().unwrap();
    let radii = out["report"]["link_radii_m"].as_array().unwrap();
    assert_eq!(links.len(), radii.len());
    assert!(!links.is_empty());
    let samples = out["samples"].as_array().unwrap();
    assert!(samples.len() > 10);
    let mut min = f64::INFINITY;
    for s in samples {
        assert_eq!(s["segments"].as_array().unwrap().len(), links.len());
        assert_eq!(s["p"].as_array().unwrap().len(), 3);
        assert!(s["closest"]["link"].is_string(), "{s}");
        assert!(s["closest_points"]["normal"].is_array(), "{s}");
        min = min.min(s["clearance"].as_f64().unwrap());
    }
    let report_min = out["report"]["clearance"]["min_m"].as_f64().unwrap();
    assert!(min >= report_min - 1e-12, "{min} vs {report_min}");
    assert!(min < report_min + 0.05, "{min} vs {report_min}");
    // The tip of the last sample is where the goal configuration puts it.
    let last = samples.last().unwrap();
    let q_last: Vec<f64> = serde_json::from_value(last["q"].clone()).unwrap();
    let goal: Vec<f64> = serde_json::from_value(out["report"]["goal_q"].clone()).unwrap();
    for (a, b) in q_last.iter().zip(&goal) {
        assert!((a - b).abs() < 1e-9, "{q_last:?} vs {goal:?}");
    }
}
