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

use super::common::{json_or_null, send, short_study, state, study};

async fn get(uri: &str) -> (StatusCode, Value) {
    let (s, _, b) = send(state(), Method::GET, uri, None, vec![]).await;
    (s, json_or_null(&b))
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
    (s, h, json_or_null(&b))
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
    assert_error(&v, "unknown_robot", Some("robot"));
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
async fn plot_returns_svg_and_unknown_figure_is_404() {
    let body = short_study(0.5).to_string().into_bytes();
    for figure in ["clearance", "views"] {
        let (s, h, b) = send(
            state(),
            Method::POST,
            &format!("/v1/plot/{figure}"),
            Some("application/json"),
            body.clone(),
        )
        .await;
        assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
        assert_eq!(h[header::CONTENT_TYPE], "image/svg+xml");
        let svg = String::from_utf8(b).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains("study"), "the title names the scenario");
    }
    let (s, _, v) = post_json(state(), "/v1/plot/nope", &short_study(0.5)).await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    assert_error(&v, "not_found", None);
    // The body is validated like /v1/plan's.
    let mut bad = short_study(0.5);
    bad["control"]["dt"] = json!(-1.0);
    let (s, _, v) = post_json(state(), "/v1/plot/joints", &bad).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_error(&v, "invalid_spec", Some("control.dt"));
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
    let pairs = v["pairs"].as_array().unwrap();
    let self_pairs = pairs.iter().filter(|p| p["self_collision"] == true).count();
    // 5 capsules x 2 obstacles, and the xArm's checked link-link pairs.
    assert_eq!(pairs.len() - self_pairs, 10);
    assert_eq!(
        self_pairs,
        nullpath::robot::builtin("xarm7").unwrap().self_pairs.len()
    );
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
    // An unknown robot is the same 404 on every endpoint that takes one.
    let mut v = short_study(1.0);
    v["robot"] = json!("ur5");
    let (s, _, body) = post_json(state(), "/v1/plan", &v).await;
    assert_eq!(s, StatusCode::NOT_FOUND, "{body}");
    assert_error(&body, "unknown_robot", Some("robot"));
    let q = json!([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    for (uri, req) in [
        ("/v1/kinematics", json!({"robot": "ur5", "q": q})),
        (
            "/v1/clearance",
            json!({"robot": "ur5", "q": q, "obstacles": []}),
        ),
    ] {
        let (s, _, body) = post_json(state(), uri, &req).await;
        assert_eq!(s, StatusCode::NOT_FOUND, "{uri}: {body}");
        assert_error(&body, "unknown_robot", Some("robot"));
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
    // A zero acceleration limit for retiming names its element.
    let mut v = short_study(1.0);
    v["retime"] = json!({"acc_limits": [10.0, 0.0, 10.0, 10.0, 10.0, 10.0, 10.0]});
    let (s, _, body) = post_json(state(), "/v1/plan", &v).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
    assert_error(&body, "invalid_spec", Some("retime.acc_limits[1]"));
}

#[tokio::test]
async fn plan_with_retime_returns_the_retimed_samples() {
    let mut v = short_study(3.0);
    v["retime"] = json!({"vel_scale": 0.5});
    let (s, _, body) = post_json(state(), "/v1/plan", &v).await;
    assert_eq!(s, StatusCode::OK, "{body}");
    let r = &body["report"]["retime"];
    let duration = r["duration_s"].as_f64().unwrap();
    assert!(duration > 0.0 && duration < 3.0, "{r}");
    let samples = body["samples"].as_array().unwrap();
    let last_t = samples.last().unwrap()["t"].as_f64().unwrap();
    assert!((last_t - duration).abs() < 1e-9);
    assert!(
        r["binding"].as_array().is_some_and(|b| !b.is_empty()),
        "{r}"
    );
}

#[tokio::test]
async fn time_limit_answers_503_with_retry_after() {
    let config = ServiceConfig {
        request_timeout: Duration::from_millis(50),
        ..Default::default()
    };
    let mut v = study();
    v["timing"]["duration"] = json!(2000.0);
    v["output"]["sample_dt"] = json!(1.0);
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
    long["output"]["sample_dt"] = json!(1.0);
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
        "/v1/robots/{id}",
        "/v1/scenarios",
        "/v1/scenarios/{name}",
        "/v1/plan",
        "/v1/plot/{figure}",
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

async fn send_with(
    state: AppState,
    method: Method,
    uri: &str,
    headers: &[(&str, &str)],
    body: Body,
) -> (StatusCode, axum::http::HeaderMap, Value) {
    let mut req = Request::builder().method(method).uri(uri);
    for (k, v) in headers {
        req = req.header(*k, *v);
    }
    let resp = app(state).oneshot(req.body(body).unwrap()).await.unwrap();
    let (status, headers) = (resp.status(), resp.headers().clone());
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    (
        status,
        headers,
        serde_json::from_slice(&bytes).unwrap_or(Value::Null),
    )
}

#[tokio::test]
async fn a_token_guards_every_v1_route_but_not_health_or_openapi() {
    let state = AppState::new(ServiceConfig {
        token: Some(nullpath::service::Token::new("s3cret-token")),
        ..Default::default()
    });
    let auth = ("authorization", "Bearer s3cret-token");
    let json_ct = ("content-type", "application/json");
    for uri in ["/healthz", "/openapi.json", "/"] {
        let (s, _, _) = send_with(state.clone(), Method::GET, uri, &[], Body::empty()).await;
        assert_eq!(s, StatusCode::OK, "{uri} stays open");
    }
    // Other spellings of a /v1 path are no way around it.
    for uri in ["//v1/robots", "/%761/robots", "/V1/robots", "/v1/robots/"] {
        let (s, _, _) = send_with(state.clone(), Method::GET, uri, &[], Body::empty()).await;
        assert_eq!(s, StatusCode::UNAUTHORIZED, "{uri}");
    }
    let plan = || Body::from(short_study(0.1).to_string());
    for (method, uri, headers) in [
        (Method::GET, "/v1/robots", vec![]),
        (
            Method::GET,
            "/v1/robots",
            vec![("authorization", "Bearer wrong")],
        ),
        (
            Method::GET,
            "/v1/robots",
            vec![("authorization", "Bearer s3cret-toke")],
        ),
        (
            Method::GET,
            "/v1/robots",
            vec![("authorization", "Basic s3cret-token")],
        ),
        (
            Method::GET,
            "/v1/robots",
            vec![("authorization", "s3cret-token")],
        ),
        (Method::GET, "/v1/scenarios/study", vec![]),
        (Method::GET, "/v1/no-such-route", vec![]),
        (Method::POST, "/v1/plan", vec![json_ct]),
    ] {
        let (s, h, v) = send_with(state.clone(), method.clone(), uri, &headers, plan()).await;
        assert_eq!(
            s,
            StatusCode::UNAUTHORIZED,
            "{method} {uri} {headers:?}: {v}"
        );
        assert_error(&v, "unauthorized", None);
        assert_eq!(h[header::WWW_AUTHENTICATE], "Bearer");
    }
    let (s, _, v) = send_with(
        state.clone(),
        Method::GET,
        "/v1/robots",
        &[auth],
        Body::empty(),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let lower = ("authorization", "bearer s3cret-token");
    let (s, _, _) = send_with(
        state.clone(),
        Method::GET,
        "/v1/robots",
        &[lower],
        Body::empty(),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "the scheme is case-insensitive");
    let (s, _, v) = send_with(
        state.clone(),
        Method::POST,
        "/v1/plan",
        &[auth, json_ct],
        plan(),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    // With the token, errors are the route's own again.
    let (s, _, _) = send_with(
        state,
        Method::GET,
        "/v1/no-such-route",
        &[auth],
        Body::empty(),
    )
    .await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    // And the token never shows in the configuration's Debug output.
    let config = ServiceConfig {
        token: Some(nullpath::service::Token::new("s3cret-token")),
        ..Default::default()
    };
    assert!(!format!("{config:?}").contains("s3cret"));
}

#[test]
fn token_comparison_needs_the_exact_token() {
    let t = nullpath::service::Token::new("abc");
    assert!(t.matches(b"abc"));
    for other in [&b""[..], b"ab", b"abd", b"abcd", b"ABC"] {
        assert!(!t.matches(other), "{other:?}");
    }
}

#[tokio::test]
async fn a_body_that_stops_arriving_is_408() {
    let state = AppState::new(ServiceConfig {
        body_timeout: Duration::from_millis(200),
        ..Default::default()
    });
    // The first bytes arrive, then nothing (the sender stays open).
    let (mut tx, body) = http_body_util::channel::Channel::<axum::body::Bytes>::new(4);
    tx.send_data(axum::body::Bytes::from_static(b"{\"path\": "))
        .await
        .unwrap();
    let started = std::time::Instant::now();
    let (s, _, v) = send_with(
        state,
        Method::POST,
        "/v1/plan",
        &[("content-type", "application/json")],
        Body::new(body),
    )
    .await;
    assert_eq!(s, StatusCode::REQUEST_TIMEOUT, "{v}");
    assert_error(&v, "body_timeout", None);
    let waited = started.elapsed();
    assert!(
        waited >= Duration::from_millis(200) && waited < Duration::from_secs(5),
        "{waited:?}"
    );
    drop(tx);
}

#[tokio::test]
async fn the_viewer_page_and_its_script_are_served() {
    let (s, h, b) = send(state(), Method::GET, "/", None, vec![]).await;
    assert_eq!(s, StatusCode::OK);
    assert!(h[header::CONTENT_TYPE]
        .to_str()
        .unwrap()
        .starts_with("text/html"));
    let html = String::from_utf8(b).unwrap();
    assert!(html.contains(r#"<script type="module" src="/assets/app.js"></script>"#));
    let (s, h, b) = send(state(), Method::GET, "/assets/app.js", None, vec![]).await;
    assert_eq!(s, StatusCode::OK);
    assert!(h[header::CONTENT_TYPE]
        .to_str()
        .unwrap()
        .starts_with("application/javascript"));
    assert!(b.len() > 10_000 && String::from_utf8(b).unwrap().contains("WebGL"));
    // The page and its script need no token; the API still does.
    let locked = || {
        AppState::new(ServiceConfig {
            token: Some(nullpath::service::Token::new("s3cret")),
            ..Default::default()
        })
    };
    let (s, _, _) = send(locked(), Method::GET, "/", None, vec![]).await;
    assert_eq!(s, StatusCode::OK);
    let (s, _, _) = send(locked(), Method::GET, "/assets/app.js", None, vec![]).await;
    assert_eq!(s, StatusCode::OK);
    let (s, _, _) = send(locked(), Method::GET, "/v1/scenarios", None, vec![]).await;
    assert_eq!(s, StatusCode::UNAUTHORIZED);
}

#[tokio::test]
async fn plan_include_geometry_adds_segments_and_witnesses() {
    let (s, _, v) = post_json(state(), "/v1/plan?include=geometry", &short_study(1.0)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let links = v["report"]["links"].as_array().unwrap().len();
    let samples = v["samples"].as_array().unwrap();
    assert!(!samples.is_empty());
    for sample in samples {
        let segs = sample["segments"].as_array().unwrap();
        assert_eq!(segs.len(), links);
        assert!(segs.iter().all(|s| s.as_array().unwrap().len() == 6));
        let cp = &sample["closest_points"];
        let a = cp["point_on_link"].as_array().unwrap();
        let b = cp["point_on_obstacle"].as_array().unwrap();
        let dist = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x.as_f64().unwrap() - y.as_f64().unwrap()).powi(2))
            .sum::<f64>()
            .sqrt();
        let clearance = sample["clearance"].as_f64().unwrap();
        assert!((dist - clearance).abs() < 1e-5, "{dist} vs {clearance}");
        assert!(sample.get("obstacle_offsets").is_none());
    }
    // Without the option, the samples are as before.
    let (_, _, plain) = post_json(state(), "/v1/plan", &short_study(1.0)).await;
    assert!(plain["samples"][0].get("segments").is_none());
    let (s, _, v) = post_json(state(), "/v1/plan?include=bogus", &short_study(1.0)).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_error(&v, "invalid_spec", Some("include"));
}
