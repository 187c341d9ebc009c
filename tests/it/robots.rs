//! Any arm from its URDF: the built-in Panda through the service (plan on
//! a MotionBenchMaker scene, self-collision in the clearance), gradcheck
//! over self pairs.

use axum::body::Body;
use axum::http::{header, Method, Request, StatusCode};
use http_body_util::BodyExt;
use serde_json::{json, Value};
use tower::ServiceExt;

use nullpath::service::{app, AppState, ServiceConfig};
use nullpath::sim::{self, GradcheckOptions};
use nullpath::task::{self, Limits, Task, TaskSpec};

async fn call(method: Method, uri: &str, body: Option<&Value>) -> (StatusCode, Value) {
    let mut req = Request::builder().method(method).uri(uri);
    if body.is_some() {
        req = req.header(header::CONTENT_TYPE, "application/json");
    }
    let body = body.map_or_else(Body::empty, |b| Body::from(b.to_string()));
    let resp = app(AppState::new(ServiceConfig::default()))
        .oneshot(req.body(body).unwrap())
        .await
        .unwrap();
    let status = resp.status();
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    (
        status,
        serde_json::from_slice(&bytes).unwrap_or(Value::Null),
    )
}

fn panda_scene() -> Value {
    serde_json::from_str(task::scenario("panda_table_pick").unwrap()).unwrap()
}

#[tokio::test]
async fn panda_plan_on_an_mbm_scene_runs_with_self_collision() {
    let mut spec = panda_scene();
    spec["timing"]["duration"] = json!(1.0);
    let (s, v) = call(Method::POST, "/v1/plan", Some(&spec)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let report = &v["report"];
    assert_eq!(report["clearance"]["collision"], false, "{report}");
    let min = report["clearance"]["min_m"].as_f64().unwrap();
    assert!(min > 0.0, "{min}");
    // The closest pair of the run is a link-link pair (link5 vs link7 near
    // the ready pose): self-collision is on.
    let pair = &report["clearance"]["min_pair"];
    assert_eq!(pair["self_collision"], true, "{pair}");
    let samples = v["samples"].as_array().unwrap();
    assert!(samples
        .iter()
        .all(|s| s["clearance"].as_f64().unwrap() > 0.0));
}

#[tokio::test]
async fn a_folded_panda_reports_a_negative_link_link_clearance() {
    let folded =
        json!({"robot": "panda", "q": [0.0, 0.3, 0.0, -3.0, 0.0, 0.2, 0.0], "obstacles": []});
    let (s, v) = call(Method::POST, "/v1/clearance", Some(&folded)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let min = v["min_m"].as_f64().unwrap();
    assert!(min < 0.0, "{v}");
    assert_eq!(v["closest"]["self_collision"], true, "{v}");
    let worst = v["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["self_collision"] == true)
        .map(|p| p["distance_m"].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(worst, min);
    println!(
        "folded Panda: {} - {} at {:.1} mm",
        v["closest"]["link"],
        v["closest"]["obstacle"],
        min * 1e3
    );
}

#[test]
fn gradcheck_covers_self_pairs_on_the_panda() {
    let spec = TaskSpec::from_json(task::scenario("panda_table_pick").unwrap()).unwrap();
    let task = Task::from_spec(&spec, &Limits::default()).unwrap();
    let link_names: Vec<&str> = task.robot.links.iter().map(|l| l.name.as_str()).collect();
    let report = sim::gradcheck(&task.robot, &task.world, &GradcheckOptions::default());
    let self_checked = report
        .checked
        .iter()
        .filter(|c| link_names.contains(&c.obstacle.as_str()))
        .count();
    println!(
        "Panda gradcheck: {} checked, {self_checked} at a link-link pair, max rel diff {:.2e}",
        report.checked.len(),
        report.max_rel_diff
    );
    assert_eq!(report.checked.len(), 100);
    assert!(self_checked >= 10, "{self_checked}");
    assert!(report.max_rel_diff < 1e-6, "{}", report.max_rel_diff);
}

#[test]
fn study_keeps_link_obstacle_pairs_only() {
    let spec = TaskSpec::from_json(task::scenario("study").unwrap()).unwrap();
    assert!(!spec.self_collision);
    let task = Task::from_spec(&spec, &Limits::default()).unwrap();
    assert!(task.robot.self_pairs.is_empty());
    let narrow = TaskSpec::from_json(task::scenario("narrow_gap").unwrap()).unwrap();
    let task = Task::from_spec(&narrow, &Limits::default()).unwrap();
    assert!(!task.robot.self_pairs.is_empty());
}
