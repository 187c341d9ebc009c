//! Regression tests of the hostile-input findings, one (or more) named after
//! each: memory held by stalled readers, the geometry run and the time
//! limit, extreme sizes, a minimum that is not the minimum, nulls in the
//! output, absurd runs, ties broken by list order, unclear errors.

use std::io::{Read, Write};
use std::time::{Duration, Instant};

use axum::body::Body;
use axum::http::{header, Request, StatusCode};
use http_body_util::BodyExt;
use serde_json::{json, Value};
use tower::ServiceExt;

use nullpath::service::{app, AppState, ServiceConfig};

use super::common::{json_or_null, request, short_study, state, study};
use nullpath::sim::{OutputFormat, SizeBound};
use nullpath::task::{Limits, Task, TaskSpec};

async fn post(
    state: AppState,
    uri: &str,
    headers: &[(&str, &str)],
    body: Vec<u8>,
) -> (StatusCode, Value) {
    let mut req = Request::post(uri).header(header::CONTENT_TYPE, "application/json");
    for (k, v) in headers {
        req = req.header(*k, *v);
    }
    let (status, _, bytes) = request(state, req.body(Body::from(body)).unwrap()).await;
    (status, json_or_null(&bytes))
}

async fn post_json(state: AppState, uri: &str, v: &Value) -> (StatusCode, Value) {
    post(state, uri, &[], v.to_string().into_bytes()).await
}

fn assert_invalid(status: StatusCode, body: &Value, field: &str) {
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
    assert_eq!(body["error"]["field"], field, "{body}");
}

/// A plan of `samples` samples, cheap to compute (dt = 10 ms).
fn big_plan(samples: u64) -> Value {
    let mut v = study();
    v["control"]["dt"] = json!(0.01);
    v["output"]["sample_dt"] = json!(0.01);
    v["timing"]["duration"] = json!((samples - 1) as f64 * 0.01);
    v
}

fn bound(v: &Value, format: OutputFormat) -> SizeBound {
    let spec = TaskSpec::from_json(&v.to_string()).unwrap();
    SizeBound::of(&Task::from_spec(&spec, &Limits::default()).unwrap(), format)
}

// --- 1. memory grows without bound ----------------------------------------

#[tokio::test]
async fn memory_grows_without_bound_a_plan_over_the_response_cap_is_422() {
    // The default limits allow 1M samples; their answer would be ~1 GB.
    let mut v = study();
    v["timing"]["duration"] = json!(10_000.0);
    let (s, body) = post_json(state(), "/v1/plan", &v).await;
    assert_invalid(s, &body, "output.sample_dt");
    // The same with a coarser output fits.
    v["output"]["sample_dt"] = json!(10.0);
    v["timing"]["duration"] = json!(20.0);
    let (s, body) = post_json(state(), "/v1/plan", &v).await;
    assert_eq!(s, StatusCode::OK, "{body}");
}

/// A client that sends a plan request and never reads: its connection is
/// closed at the write timeout and the memory its answer held returns to
/// the budget (before, it stayed until the client went away).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn memory_grows_without_bound_a_stalled_reader_is_closed_and_its_budget_returns() {
    let plan = big_plan(80_001);
    let peak = bound(&plan, OutputFormat::Json).peak_bytes();
    // Room for one request at its peak, not for a second one beside the
    // first one's answer (about a third of its peak bound).
    let config = ServiceConfig {
        write_timeout: Duration::from_millis(1500),
        queue_timeout: Duration::from_millis(300),
        memory_budget_bytes: peak + peak / 10,
        max_response_bytes: peak,
        ..Default::default()
    };
    let port = {
        let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        l.local_addr().unwrap().port()
    };
    let addr: std::net::SocketAddr = format!("127.0.0.1:{port}").parse().unwrap();
    let server = tokio::spawn(nullpath::service::serve(addr, config));
    let body = plan.to_string();
    let request = format!(
        "POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
        body.len()
    );
    let connect = move || {
        for _ in 0..100 {
            if let Ok(s) = std::net::TcpStream::connect(addr) {
                return s;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        panic!("server did not start");
    };
    // How long the answer takes to compute and send on this machine now
    // (a loaded one takes seconds): the stalled reader waits that long
    // plus the write timeout, so that the server must have given up.
    let served_in = tokio::task::spawn_blocking({
        let request = request.replacen("Host: x\r\n", "Host: x\r\nConnection: close\r\n", 1);
        move || {
            let began = std::time::Instant::now();
            let mut s = connect();
            s.write_all(request.as_bytes()).unwrap();
            let mut got = Vec::new();
            let _ = s.read_to_end(&mut got);
            assert!(got.starts_with(b"HTTP/1.1 200"));
            began.elapsed()
        }
    })
    .await
    .unwrap();
    let stalled = tokio::task::spawn_blocking({
        let request = request.clone();
        move || {
            let mut s = connect();
            s.write_all(request.as_bytes()).unwrap();
            // Do not read until the server must have given up on us.
            std::thread::sleep(served_in * 2 + Duration::from_millis(2500));
            let mut got = Vec::new();
            s.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
            let _ = s.read_to_end(&mut got);
            got
        }
    });
    // While the stalled answer is held, a second plan finds the budget spent.
    tokio::time::sleep(Duration::from_millis(1000)).await;
    let status_of = |request: String| {
        tokio::task::spawn_blocking(move || {
            let mut s = connect();
            s.write_all(request.as_bytes()).unwrap();
            let mut head = [0u8; 12];
            s.read_exact(&mut head).unwrap();
            String::from_utf8_lossy(&head[9..12]).to_string()
        })
    };
    assert_eq!(status_of(request.clone()).await.unwrap(), "503");
    let got = stalled.await.unwrap();
    let text = String::from_utf8_lossy(&got[..got.len().min(400)]).to_string();
    assert!(text.starts_with("HTTP/1.1 200"), "{text}");
    let length: usize = text
        .lines()
        .find_map(|l| l.strip_prefix("content-length: "))
        .expect("content-length")
        .trim()
        .parse()
        .unwrap();
    assert!(
        got.len() < length,
        "the stalled connection was closed before the whole body: got {} of {length} bytes",
        got.len()
    );
    // Closed, so its budget is back: the same plan is served again.
    assert_eq!(status_of(request).await.unwrap(), "200");
    server.abort();
}

// --- 2. include=geometry ignores the time limit ----------------------------

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn include_geometry_honours_the_time_limit() {
    // A run that finishes well within the limit, whose geometry does not.
    let plan = big_plan(500_001);
    let config = ServiceConfig {
        max_concurrency: 1,
        request_timeout: Duration::from_millis(1200),
        max_response_bytes: 4 << 30,
        memory_budget_bytes: 8 << 30,
        ..Default::default()
    };
    let st = AppState::new(config);
    let started = Instant::now();
    let (s, body) = post_json(st.clone(), "/v1/plan?include=geometry", &plan).await;
    assert_eq!(s, StatusCode::SERVICE_UNAVAILABLE, "{body}");
    assert_eq!(body["error"]["code"], "timeout");
    // The worker stops soon after: the next request gets it without waiting
    // for the geometry of 200,000 samples to be written.
    let (s, body) = post_json(st, "/v1/plan", &short_study(0.1)).await;
    assert_eq!(s, StatusCode::OK, "{body}");
    let waited = started.elapsed();
    assert!(waited < Duration::from_secs(4), "{waited:?}");
}

// --- 3. 500 on extreme sizes -----------------------------------------------

#[tokio::test]
async fn extreme_sizes_are_422_naming_the_field_not_500() {
    let cases = [
        ("/obstacles/0/radius", json!(1e300), "obstacles[0].radius"),
        ("/obstacles/1/height", json!(1e300), "obstacles[1].height"),
        (
            "/obstacles/0/center",
            json!([1e300, 0, 0]),
            "obstacles[0].center",
        ),
        ("/obstacles/1/radius", json!(5e-324), "obstacles[1].radius"),
        ("/link_radius", json!(1e300), "link_radius"),
    ];
    for (pointer, value, field) in cases {
        let mut v = short_study(0.1);
        *v.pointer_mut(pointer).unwrap() = value;
        let (s, body) = post_json(state(), "/v1/plan", &v).await;
        assert_invalid(s, &body, field);
    }
    for obstacle in [
        json!({"shape": "sphere", "center": [0.3, 0, 0.4], "radius": 1e300}),
        json!({"shape": "box", "center": [0.3, 0, 0.4], "half_extents": [1e300, 1, 1]}),
        json!({"shape": "capsule", "from": [0.3, 0, 0], "to": [0.3, 0, 1], "radius": 1e300}),
    ] {
        let req =
            json!({"robot": "xarm7", "q": [0, 0.7, 0, 1.57, 0, 0.87, 0], "obstacles": [obstacle]});
        let (s, body) = post_json(state(), "/v1/clearance", &req).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
        assert!(body["error"]["field"]
            .as_str()
            .unwrap()
            .starts_with("obstacles[0]."));
    }
}

/// The largest sizes the domain accepts: answered, finite, no panic.
#[tokio::test]
async fn the_largest_accepted_sizes_are_answered() {
    let q = json!([0, 0.7, 0, 1.57, 0, 0.87, 0]);
    for obstacle in [
        json!({"shape": "sphere", "center": [1e6, 0, 0.4], "radius": 1e6}),
        json!({"shape": "box", "center": [0, 0, -1e6], "half_extents": [1e6, 1e6, 1e6]}),
        json!({"shape": "cylinder", "center": [0.3, 0, 0.4], "radius": 0.05, "height": 1e6}),
        json!({"shape": "capsule", "from": [-1e6, -1e6, -1e6], "to": [1e6, 1e6, 1e6], "radius": 1e6}),
    ] {
        let req = json!({"robot": "xarm7", "q": q, "obstacles": [obstacle]});
        let (s, body) = post_json(state(), "/v1/clearance", &req).await;
        assert_eq!(s, StatusCode::OK, "{obstacle}: {body}");
        assert!(body["min_m"].is_f64(), "{body}");
    }
}

// --- 4. min_m that is not the minimum ---------------------------------------

#[tokio::test]
async fn clearance_min_m_is_the_minimum_of_its_pairs() {
    let q = json!([0, 0.7, 0, 1.57, 0, 0.87, 0]);
    for height in [0.8, 1e3, 1e6] {
        let req = json!({"robot": "xarm7", "q": q, "obstacles": [
            {"shape": "cylinder", "center": [0.3, -0.2, 0.4], "radius": 0.05, "height": height},
            {"shape": "cylinder", "center": [0.3, 0.2, 0.4], "radius": 0.05, "height": 0.8}]});
        let (s, body) = post_json(state(), "/v1/clearance", &req).await;
        assert_eq!(s, StatusCode::OK, "{body}");
        let min = body["pairs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["distance_m"].as_f64().unwrap())
            .fold(f64::INFINITY, f64::min);
        assert_eq!(body["min_m"].as_f64().unwrap(), min, "height {height}");
    }
    // 1e15 is outside the domain now.
    let req = json!({"robot": "xarm7", "q": q, "obstacles": [
        {"shape": "cylinder", "center": [0.3, -0.2, 0.4], "radius": 0.05, "height": 1e15}]});
    let (s, body) = post_json(state(), "/v1/clearance", &req).await;
    assert_invalid(s, &body, "obstacles[0].height");
}

// --- 5. nulls in the output ---------------------------------------------------

#[tokio::test]
async fn no_nulls_in_the_output_for_far_obstacles() {
    let q = json!([0, 0.7, 0, 1.57, 0, 0.87, 0]);
    let far = json!({"robot": "xarm7", "q": q, "obstacles": [
        {"shape": "sphere", "center": [1e160, 0, 0], "radius": 1}]});
    let (s, body) = post_json(state(), "/v1/clearance", &far).await;
    assert_invalid(s, &body, "obstacles[0].center");
    // At the edge of the domain every number is a number.
    let edge = json!({"robot": "xarm7", "q": q, "obstacles": [
        {"shape": "sphere", "center": [1e6, -1e6, 1e6], "radius": 1}]});
    let (s, body) = post_json(state(), "/v1/clearance", &edge).await;
    assert_eq!(s, StatusCode::OK, "{body}");
    assert!(!body.to_string().contains("null"), "{body}");
    let mut plan = short_study(0.2);
    plan["obstacles"] = json!([{"shape": "sphere", "center": [1e6, 1e6, -1e6], "radius": 1e-9}]);
    let (s, body) = post_json(state(), "/v1/plan", &plan).await;
    assert_eq!(s, StatusCode::OK, "{body}");
    assert!(body["report"]["clearance"]["min_m"].is_f64(), "{body}");
}

// --- 6. absurd runs answered 200 ---------------------------------------------

#[tokio::test]
async fn absurd_runs_are_refused_naming_the_field() {
    let cases = [
        ("/control/k", json!(3000.0), "control.k"),
        ("/control/k", json!([0.1, 2000.0, 0.1]), "control.k[1]"),
        ("/control/k0", json!(1e99), "control.k0"),
        ("/control/damping", json!(1e200), "control.damping"),
        ("/timing/half_period", json!(5e-324), "timing.half_period"),
        (
            "/control/smooth_sharpness",
            json!(1e300),
            "control.smooth_sharpness",
        ),
        ("/safety_margin", json!(1e9), "safety_margin"),
    ];
    for (pointer, value, field) in cases {
        let mut v = short_study(0.1);
        let (parent, key) = pointer.rsplit_once('/').unwrap();
        let target = if parent.is_empty() {
            &mut v
        } else {
            v.pointer_mut(parent).unwrap()
        };
        target[key] = value;
        let (s, body) = post_json(state(), "/v1/plan", &v).await;
        assert_invalid(s, &body, field);
    }
    let mut v = short_study(0.1);
    v["start"] = json!({"seed": [0, 1e15, 0, 1.57, 0, 0.87, 0]});
    let (s, body) = post_json(state(), "/v1/plan", &v).await;
    assert_invalid(s, &body, "start.seed[1]");
    // A seed outside the joint's limits is refused, not clamped.
    v["start"] = json!({"seed": [0, 3.0, 0, 1.57, 0, 0.87, 0]});
    let (s, body) = post_json(state(), "/v1/plan", &v).await;
    assert_invalid(s, &body, "start.seed[1]");
    // K dt just under the bound is accepted.
    let mut v = short_study(0.1);
    v["control"]["k"] = json!(1000.0);
    let (s, body) = post_json(state(), "/v1/plan", &v).await;
    assert_eq!(s, StatusCode::OK, "{body}");
}

// --- 7. a tie broken by list order --------------------------------------------

#[tokio::test]
async fn a_tie_is_not_broken_by_list_order() {
    let v = short_study(2.0);
    let mut reversed = v.clone();
    reversed["obstacles"].as_array_mut().unwrap().reverse();
    let (s, a) = post_json(state(), "/v1/plan", &v).await;
    assert_eq!(s, StatusCode::OK);
    let (s, b) = post_json(state(), "/v1/plan", &reversed).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(a["samples"], b["samples"]);
    let strip = |mut r: Value| {
        r["timing"] = Value::Null;
        r
    };
    assert_eq!(strip(a["report"].clone()), strip(b["report"].clone()));
}

#[tokio::test]
async fn clearance_names_the_tied_pairs_and_their_gradients() {
    // The study's start: link4 exactly as far from both cylinders.
    let q = json!([
        0.0,
        0.7,
        0.0,
        std::f64::consts::FRAC_PI_2,
        0.0,
        std::f64::consts::FRAC_PI_2 - 0.7,
        0.0
    ]);
    let req = json!({"robot": "xarm7", "q": q, "obstacles": study()["obstacles"]});
    let (s, body) = post_json(state(), "/v1/clearance", &req).await;
    assert_eq!(s, StatusCode::OK, "{body}");
    let ties = body["ties"].as_array().unwrap();
    assert!(!ties.is_empty(), "{body}");
    assert!(body["note"]
        .as_str()
        .unwrap()
        .contains("not differentiable"));
    let analytic = &body["gradient"]["analytic"];
    for t in ties {
        assert_ne!(&t["gradient"], analytic);
        assert!(
            (t["distance_m"].as_f64().unwrap() - body["min_m"].as_f64().unwrap()).abs() <= 1e-6
        );
    }
    // Away from a tie: no ties, no note.
    let q = json!([0.2, 0.7, 0.1, 1.5, 0.0, 0.8, 0.0]);
    let req = json!({"robot": "xarm7", "q": q, "obstacles": study()["obstacles"]});
    let (_, body) = post_json(state(), "/v1/clearance", &req).await;
    assert_eq!(body["ties"], json!([]), "{body}");
    assert!(body.get("note").is_none());
}

// --- 8. unclear errors --------------------------------------------------------

#[tokio::test]
async fn unclear_errors_missing_and_duplicate_fields_are_named() {
    let mut v = short_study(0.1);
    v["path"] = json!({"type": "line", "from": [0.617, -0.2, 0.199]});
    let (s, body) = post_json(state(), "/v1/plan", &v).await;
    assert_invalid(s, &body, "path.to");
    let text = r#"{"path": {"type": "line", "from": [0,0,0], "to": [1,0,0]},
        "timing": {"half_period": 1, "half_period": 2, "duration": 1}}"#;
    let (s, body) = post(state(), "/v1/plan", &[], text.into()).await;
    assert_invalid(s, &body, "timing.half_period");
    let (s, body) = post(state(), "/v1/plan", &[], b"[]".to_vec()).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
    let message = body["error"]["message"].as_str().unwrap();
    assert!(message.contains("expected a JSON object"), "{message}");
    // A 300-digit number is not echoed.
    let mut v = short_study(0.1);
    v["timing"]["duration"] = json!(1e300);
    let (s, body) = post_json(state(), "/v1/plan", &v).await;
    assert_invalid(s, &body, "timing.duration");
    assert!(body.to_string().len() < 400, "{body}");
}

#[tokio::test]
async fn unclear_errors_content_length_over_the_limit_is_413_before_the_body() {
    // The body never comes: only the declared length is seen.
    let (_tx, body) = http_body_util::channel::Channel::<axum::body::Bytes, std::io::Error>::new(1);
    let req = Request::post("/v1/plan")
        .header(header::CONTENT_TYPE, "application/json")
        .header(header::CONTENT_LENGTH, "50000000")
        .body(Body::new(body))
        .unwrap();
    let started = Instant::now();
    let resp = app(state()).oneshot(req).await.unwrap();
    assert_eq!(resp.status(), StatusCode::PAYLOAD_TOO_LARGE);
    assert!(started.elapsed() < Duration::from_secs(1));
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    let v: Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(v["error"]["code"], "payload_too_large");
}

fn gzip(data: &[u8]) -> Vec<u8> {
    let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    e.write_all(data).unwrap();
    e.finish().unwrap()
}

#[tokio::test]
async fn unclear_errors_content_encoding_is_honoured_or_refused() {
    let plan = short_study(0.1).to_string();
    let (s, body) = post(
        state(),
        "/v1/plan",
        &[("content-encoding", "gzip")],
        gzip(plan.as_bytes()),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{body}");
    let z = zstd::encode_all(plan.as_bytes(), 3).unwrap();
    let (s, body) = post(state(), "/v1/plan", &[("content-encoding", "zstd")], z).await;
    assert_eq!(s, StatusCode::OK, "{body}");
    // A false claim of gzip.
    let (s, body) = post(
        state(),
        "/v1/plan",
        &[("content-encoding", "gzip")],
        plan.clone().into_bytes(),
    )
    .await;
    assert_eq!(s, StatusCode::BAD_REQUEST, "{body}");
    assert_eq!(body["error"]["field"], "Content-Encoding");
    let (s, body) = post(
        state(),
        "/v1/plan",
        &[("content-encoding", "br")],
        plan.into_bytes(),
    )
    .await;
    assert_eq!(s, StatusCode::UNSUPPORTED_MEDIA_TYPE, "{body}");
    // A small body that inflates past the limit (a zip bomb) is a 413.
    let bomb = gzip(&vec![b' '; 8 << 20]);
    assert!(bomb.len() < 1 << 20);
    let (s, body) = post(state(), "/v1/plan", &[("content-encoding", "gzip")], bomb).await;
    assert_eq!(s, StatusCode::PAYLOAD_TOO_LARGE, "{body}");
}

#[tokio::test]
async fn unclear_errors_a_bad_path_parameter_is_json() {
    let req = Request::get("/v1/robots/%ff%fe")
        .body(Body::empty())
        .unwrap();
    let resp = app(state()).oneshot(req).await.unwrap();
    assert_eq!(resp.status(), StatusCode::BAD_REQUEST);
    assert_eq!(resp.headers()[header::CONTENT_TYPE], "application/json");
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    let v: Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(v["error"]["code"], "invalid_path");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn unclear_errors_validation_does_not_wait_for_a_worker() {
    let st = AppState::new(ServiceConfig {
        max_concurrency: 1,
        queue_timeout: Duration::from_secs(20),
        ..Default::default()
    });
    // Keep the only worker busy (numeric gradients: slow).
    let mut slow = short_study(60.0);
    slow["control"]["gradient"] = json!("numeric");
    let busy = tokio::spawn({
        let st = st.clone();
        async move { post_json(st, "/v1/plan", &slow).await }
    });
    tokio::time::sleep(Duration::from_millis(200)).await;
    let mut bad = short_study(0.1);
    bad["control"]["dt"] = json!(-1.0);
    let started = Instant::now();
    let (s, body) = post_json(st, "/v1/plan", &bad).await;
    assert_invalid(s, &body, "control.dt");
    assert!(
        started.elapsed() < Duration::from_millis(500),
        "{:?}",
        started.elapsed()
    );
    busy.abort();
}

// --- round two: nested documents, long chains, clearance memory ------------

/// A URDF of 5,000 nested elements overflowed the stack of the worker and
/// killed the process; the same with an SRDF, a scene and a JSON body:
/// each is a 422 naming its document, at once.
#[tokio::test]
async fn nested_documents_are_422_naming_the_document() {
    let deep_urdf = format!(
        r#"<robot name="r"><link name="a"/>{}{}</robot>"#,
        "<x>".repeat(5000),
        "</x>".repeat(5000)
    );
    let robot = json!({"urdf": deep_urdf, "base_link": "a", "tip_link": "a"});
    let (s, b) = post_json(state(), "/v1/kinematics", &json!({"robot": robot, "q": []})).await;
    assert_invalid(s, &b, "robot.urdf");
    assert!(
        b["error"]["message"]
            .as_str()
            .unwrap()
            .contains("nested deeper than 64"),
        "{b}"
    );
    let (s, b) = post_json(state(), "/v1/robots", &robot).await;
    assert_invalid(s, &b, "urdf");
    let panda = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/robots/panda/panda.urdf"),
    )
    .unwrap();
    let srdf = format!(
        r#"<robot name="panda">{}{}</robot>"#,
        "<a>".repeat(1000),
        "</a>".repeat(1000)
    );
    let robot =
        json!({"urdf": panda, "srdf": srdf, "base_link": "panda_link0", "tip_link": "panda_link8"});
    let (s, b) = post_json(state(), "/v1/robots", &robot).await;
    assert_invalid(s, &b, "srdf");
    let scene = format!("{}{}", "[".repeat(10_000), "]".repeat(10_000));
    let (s, b) = post_json(
        state(),
        "/v1/moveit/plan",
        &json!({"robot": "panda", "scene": scene, "request": "{}"}),
    )
    .await;
    assert_invalid(s, &b, "scene");
    let body = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    let (s, b) = post(state(), "/v1/plan", &[], body.into_bytes()).await;
    assert_invalid(s, &b, "request");
}

/// A 3,000-joint inline chain built with no end in sight: past the joint
/// cap it is a 422 on `robot.urdf`, without a build.
#[tokio::test]
async fn a_chain_past_the_joint_cap_is_422() {
    let mut urdf = String::from(r#"<robot name="c"><link name="l0"/>"#);
    for k in 1..=40 {
        urdf += &format!(
            r#"<link name="l{k}"/><joint name="j{k}" type="revolute"><parent link="l{}"/><child link="l{k}"/><origin xyz="0 0 0.05"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>"#,
            k - 1
        );
    }
    urdf += "</robot>";
    let robot = json!({"urdf": urdf, "base_link": "l0", "tip_link": "l40"});
    let began = Instant::now();
    let (s, b) = post_json(
        state(),
        "/v1/kinematics",
        &json!({"robot": robot, "q": vec![0.0; 40]}),
    )
    .await;
    assert_invalid(s, &b, "robot.urdf");
    assert!(
        b["error"]["message"]
            .as_str()
            .unwrap()
            .contains("40 movable joints"),
        "{b}"
    );
    assert!(
        began.elapsed() < Duration::from_secs(2),
        "{:?}",
        began.elapsed()
    );
}

/// A clearance answer larger than the service's response cap is refused
/// before any work, naming `obstacles`; one within it is answered, and its
/// memory is back in the budget once the body is read.
#[tokio::test]
async fn clearance_answers_are_bounded_by_the_response_cap() {
    let obstacles: Vec<Value> = (0..2000)
        .map(|i| json!({"shape": "sphere", "center": [1.0 + 0.01 * f64::from(i), 0.0, 0.5], "radius": 0.001}))
        .collect();
    let q = json!([
        0,
        0.7,
        0,
        std::f64::consts::FRAC_PI_2,
        0,
        0.8707963267948966,
        0
    ]);
    let small = AppState::new(ServiceConfig {
        max_response_bytes: 1 << 20,
        ..Default::default()
    });
    let (s, b) = post_json(
        small,
        "/v1/clearance",
        &json!({"robot": "xarm7", "q": q, "obstacles": obstacles}),
    )
    .await;
    assert_invalid(s, &b, "obstacles");
    let (s, b) = post_json(
        state(),
        "/v1/clearance",
        &json!({"robot": "xarm7", "q": q, "obstacles": obstacles}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{b}");
    let world_pairs = b["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p.get("self_collision").is_none())
        .count();
    assert!(
        world_pairs >= 2000 && world_pairs % 2000 == 0,
        "{world_pairs}: every link x obstacle pair"
    );
}
