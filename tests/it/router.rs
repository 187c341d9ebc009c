//! Router tests without a socket: `app(state).oneshot(request)` for every
//! endpoint and every error class.

use std::f64::consts::FRAC_PI_2;
use std::time::Duration;

use axum::body::Body;
use axum::http::{header, Method, Request, StatusCode};
use http_body_util::BodyExt;
use serde_json::{json, Value};
use tower::ServiceExt;

use nullpath::service::{app, AppState, ServiceConfig};

fn state() -> AppState {
    AppState::new(ServiceConfig::default())
}

async fn send(
    state: AppState,
    method: Method,
    uri: &str,
    content_type: Option<&str>,
    body: Vec<u8>,
) -> (StatusCode, axum::http::HeaderMap, Vec<u8>) {
    let mut req = Request::builder().method(method).uri(uri);
    if let Some(ct) = content_type {
        req = req.header(header::CONTENT_TYPE, ct);
    }
    let resp = app(state)
        .oneshot(req.body(Body::from(body)).unwrap())
        .await
        .unwrap();
    let status = resp.status();
    let headers = resp.headers().clone();
    let bytes = resp
        .into_body()
        .collect()
        .await
        .unwrap()
        .to_bytes()
        .to_vec();
    (status, headers, bytes)
}

async fn get(uri: &str) -> (StatusCode, Value) {
    let (s, _, b) = send(state(), Method::GET, uri, None, vec![]).await;
    (s, serde_json::from_slice(&b).unwrap_or(Value::Null))
}

async fn post_json(
    state: AppState,
    uri: &str,
    body: &Value,
) -> (StatusCode, axum::http::HeaderMap, Value) {
    let (s, h, b) = send(
        state,
        Method::POST,
        uri,
        Some("application/json"),
        body.to_string().into_bytes(),
    )
    .await;
    (s, h, serde_json::from_slice(&b).unwrap_or(Value::Null))
}

fn study() -> Value {
    serde_json::from_str(nullpath::task::scenario("study").unwrap()).unwrap()
}

fn short_study(duration: f64) -> Value {
    let mut v = study();
    v["timing"]["duration"] = json!(duration);
    v
}

fn assert_error(body: &Value, code: &str, field: Option<&str>) {
    assert_eq!(body["error"]["code"], code, "{body}");
    assert!(
        body["error"]["message"]
            .as_str()
            .is_some_and(|m| !m.is_empty()),
        "{body}"
    );
    if let Some(f) = field {
        assert_eq!(body["error"]["field"], f, "{body}");
    }
}

#[tokio::test]
async fn health_robots_scenarios() {
    let (s, v) = get("/healthz").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(v["status"], "ok");
    let (s, v) = get("/v1/robots").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(v["robots"][0]["name"], "xarm7");
    assert_eq!(v["robots"][0]["joints"].as_array().unwrap().len(), 7);
    let (s, v) = get("/v1/robots/xarm7").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(v["dof"], 7);
    let (s, v) = get("/v1/robots/ur5").await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    assert_error(&v, "not_found", None);
    let (s, v) = get("/v1/scenarios").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(v["scenarios"][0]["name"], "study");
    let (s, v) = get("/v1/scenarios/study").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(v, study());
    let (s, _) = get("/v1/scenarios/nope").await;
    assert_eq!(s, StatusCode::NOT_FOUND);
}

#[tokio::test]
async fn plan_json_and_csv() {
    let (s, _, v) = post_json(state(), "/v1/plan", &short_study(1.0)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["samples"].as_array().unwrap().len(), 101);
    assert_eq!(v["report"]["clearance"]["collision"], false);
    assert!(v["report"]["tracking"]["max_error_m"].as_f64().unwrap() < 1e-4);

    let req = Request::post("/v1/plan")
        .header(header::CONTENT_TYPE, "application/json")
        .header(header::ACCEPT, "text/csv")
        .body(Body::from(short_study(1.0).to_string()))
        .unwrap();
    let resp = app(state()).oneshot(req).await.unwrap();
    assert_eq!(resp.status(), StatusCode::OK);
    assert_eq!(resp.headers()[header::CONTENT_TYPE], "text/csv");
    let text = String::from_utf8(
        resp.into_body()
            .collect()
            .await
            .unwrap()
            .to_bytes()
            .to_vec(),
    )
    .unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("t_s,q1_rad,"));
    assert_eq!(lines.len(), 102);
    let cols = lines[0].split(',').count();
    assert!(lines[1..].iter().all(|l| l.split(',').count() == cols));
}

#[tokio::test]
async fn kinematics_and_clearance() {
    let ready = json!(nullpath::robot::xarm7_ready_pose());
    // Off the ready pose's symmetry (there both cylinders tie for the min).
    let off_ready = json!([0.05, 0.7, 0.1, FRAC_PI_2, 0.0, FRAC_PI_2 - 0.7, 0.0]);
    let (s, _, v) = post_json(
        state(),
        "/v1/kinematics",
        &json!({"robot": "xarm7", "q": ready}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let ee: Vec<f64> = v["ee_position"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(
        (ee[0] - 0.616795).abs() < 1e-6 && ee[1].abs() < 1e-9 && (ee[2] - 0.198908).abs() < 1e-6
    );
    assert_eq!(v["jacobian"].as_array().unwrap().len(), 3);
    assert_eq!(v["jacobian"][0].as_array().unwrap().len(), 7);
    assert_eq!(v["frames"].as_array().unwrap().len(), 8);

    let (s, _, v) = post_json(
        state(),
        "/v1/kinematics",
        &json!({"robot": "xarm7", "q": [0, 1]}),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_error(&v, "invalid_spec", Some("q"));

    let body = json!({"robot": "xarm7", "q": ready, "obstacles": study()["obstacles"], "link_radius": 0.063});
    let (s, _, v) = post_json(state(), "/v1/clearance", &body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let min = v["min_m"].as_f64().unwrap();
    assert!((min - 0.087).abs() < 1e-9, "{min}");
    let body = json!({"robot": "xarm7", "q": off_ready, "obstacles": study()["obstacles"], "link_radius": 0.063});
    let (s, _, v) = post_json(state(), "/v1/clearance", &body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["pairs"].as_array().unwrap().len(), 10);
    assert!(v["gradient"]["max_abs_diff"].as_f64().unwrap() < 1e-6);
    assert_eq!(v["gradient"]["analytic"].as_array().unwrap().len(), 7);
}

#[tokio::test]
async fn every_error_class_is_json() {
    // 400 malformed JSON.
    let (s, _, b) = send(
        state(),
        Method::POST,
        "/v1/plan",
        Some("application/json"),
        b"{\"path\": [".to_vec(),
    )
    .await;
    assert_eq!(s, StatusCode::BAD_REQUEST);
    assert_error(&serde_json::from_slice(&b).unwrap(), "malformed_json", None);
    // 415 wrong content type, and none at all.
    let (s, _, b) = send(
        state(),
        Method::POST,
        "/v1/plan",
        Some("text/plain"),
        b"{}".to_vec(),
    )
    .await;
    assert_eq!(s, StatusCode::UNSUPPORTED_MEDIA_TYPE);
    assert_error(
        &serde_json::from_slice(&b).unwrap(),
        "unsupported_media_type",
        None,
    );
    let (s, _, _) = send(state(), Method::POST, "/v1/plan", None, b"{}".to_vec()).await;
    assert_eq!(s, StatusCode::UNSUPPORTED_MEDIA_TYPE);
    // 413 over the body limit.
    let big = json!({"description": "x".repeat(1_500_000)});
    let (s, _, v) = post_json(state(), "/v1/plan", &big).await;
    assert_eq!(s, StatusCode::PAYLOAD_TOO_LARGE);
    assert_error(&v, "payload_too_large", None);
    // 404 and 405.
    let (s, v) = get("/v2/nothing").await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    assert_error(&v, "not_found", None);
    let (s, v) = get("/v1/plan").await;
    assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED);
    assert_error(&v, "method_not_allowed", None);
    // 422 with the field named.
    let cases: Vec<(&str, Value, &str, &str)> = vec![
        ("/control/dt", json!(0.0), "invalid_spec", "control.dt"),
        ("/control/dt", json!(0.2), "invalid_spec", "control.dt"),
        (
            "/timing/duration",
            json!(-1.0),
            "invalid_spec",
            "timing.duration",
        ),
        (
            "/timing/duration",
            json!(1e5),
            "invalid_spec",
            "timing.duration",
        ),
        (
            "/obstacles/1/radius",
            json!(0.0),
            "invalid_spec",
            "obstacles[1].radius",
        ),
        ("/control/k0", json!(-1.0), "invalid_spec", "control.k0"),
        ("/robot", json!("ur5"), "invalid_spec", "robot"),
        ("/start/q", json!([0.0, 1.0]), "invalid_spec", "start.q"),
        (
            "/obstacles/0/center",
            json!([0.45, 0.0, 0.4]),
            "start_in_collision",
            "start",
        ),
        ("/path/from", json!([2.0, -0.2, 0.2]), "ik_failed", "start"),
    ];
    for (pointer, value, code, field) in cases {
        let mut v = short_study(1.0);
        if pointer == "/start/q" {
            v["start"] = json!({"q": value});
        } else {
            *v.pointer_mut(pointer).unwrap() = value;
        }
        if code == "ik_failed" {
            v["path"]["to"] = json!([2.0, 0.2, 0.2]);
        }
        let (s, _, body) = post_json(state(), "/v1/plan", &v).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{pointer}: {body}");
        assert_error(&body, code, Some(field));
    }
    // Unknown fields, at the top and nested.
    let mut v = short_study(1.0);
    v["surprise"] = json!(1);
    let (s, _, body) = post_json(state(), "/v1/plan", &v).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert!(body["error"]["message"]
        .as_str()
        .unwrap()
        .contains("surprise"));
    let mut v = short_study(1.0);
    v["control"]["gain"] = json!(1);
    let (s, _, body) = post_json(state(), "/v1/plan", &v).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_error(&body, "invalid_spec", Some("control.gain"));
}

#[tokio::test]
async fn time_limit_answers_503_with_retry_after() {
    let config = ServiceConfig {
        request_timeout: Duration::from_millis(50),
        ..Default::default()
    };
    let mut v = study();
    v["timing"]["duration"] = json!(2000.0);
    v["control"]["gradient"] = json!("numeric");
    let (s, h, body) = post_json(AppState::new(config), "/v1/plan", &v).await;
    assert_eq!(s, StatusCode::SERVICE_UNAVAILABLE, "{body}");
    assert!(h.contains_key(header::RETRY_AFTER));
    assert_error(&body, "timeout", None);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn busy_workers_answer_503_with_retry_after() {
    let config = ServiceConfig {
        max_concurrency: 1,
        request_timeout: Duration::from_millis(1500),
        queue_timeout: Duration::from_millis(100),
        ..Default::default()
    };
    let state = AppState::new(config);
    let mut long = study();
    long["timing"]["duration"] = json!(2000.0);
    long["control"]["gradient"] = json!("numeric");
    let first = tokio::spawn({
        let state = state.clone();
        async move { post_json(state, "/v1/plan", &long).await }
    });
    tokio::time::sleep(Duration::from_millis(100)).await;
    assert!(
        !first.is_finished(),
        "the long plan should still be running"
    );
    let (s, h, body) = post_json(state.clone(), "/v1/plan", &short_study(0.1)).await;
    assert_eq!(s, StatusCode::SERVICE_UNAVAILABLE, "{body}");
    assert!(h.contains_key(header::RETRY_AFTER));
    assert_error(&body, "busy", None);
    let (s, _, _) = first.await.unwrap();
    assert_eq!(s, StatusCode::SERVICE_UNAVAILABLE);
    // The cancelled computation released its permit: the service works again.
    tokio::time::sleep(Duration::from_millis(200)).await;
    let (s, _, body) = post_json(state, "/v1/plan", &short_study(0.1)).await;
    assert_eq!(s, StatusCode::OK, "{body}");
}

#[tokio::test]
async fn openapi_lists_every_endpoint() {
    let (s, v) = get("/openapi.json").await;
    assert_eq!(s, StatusCode::OK);
    assert!(v["openapi"].as_str().unwrap().starts_with("3."));
    for path in [
        "/healthz",
        "/v1/robots",
        "/v1/robots/{name}",
        "/v1/scenarios",
        "/v1/scenarios/{name}",
        "/v1/plan",
        "/v1/kinematics",
        "/v1/clearance",
    ] {
        assert!(v["paths"].get(path).is_some(), "{path} missing");
    }
    for schema in ["TaskSpec", "RunOutput", "Report", "Sample", "ErrorBody"] {
        assert!(
            v["components"]["schemas"].get(schema).is_some(),
            "{schema} missing"
        );
    }
}
