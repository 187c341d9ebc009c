//! The OpenAPI contract, from the findings of the schema-driven fuzzer
//! (tests/schemathesis.sh): every documented request example is served;
//! what the document forbids the server refuses (an array where an object
//! is documented, an `include` outside its enum); what it allows the server
//! takes (an integral float for an integer); a planner setting at the edge
//! of its range is an error naming a field, not a 500.

use axum::http::{Method, StatusCode};
use serde_json::{json, Value};

use nullpath::service::{AppState, ServiceConfig};

use super::common::{self, json_or_null};

async fn send(
    state: AppState,
    method: Method,
    uri: &str,
    body: Option<&Value>,
) -> (StatusCode, Vec<u8>) {
    let content_type = body.map(|_| "application/json");
    let body = body.map(|b| b.to_string().into_bytes()).unwrap_or_default();
    let (status, _, bytes) = common::send(state, method, uri, content_type, body).await;
    (status, bytes)
}

async fn document(state: AppState) -> Value {
    let (status, bytes) = send(state, Method::GET, "/openapi.json", None).await;
    assert_eq!(status, StatusCode::OK);
    json_or_null(&bytes)
}

/// The named example bodies of `method path` in the document.
fn examples(doc: &Value, path: &str, method: &str) -> Vec<(String, Value)> {
    let pointer = format!(
        "/paths/{}/{method}/requestBody/content/application~1json/examples",
        path.replace('/', "~1")
    );
    let named = doc
        .pointer(&pointer)
        .and_then(Value::as_object)
        .unwrap_or_else(|| panic!("no examples for {method} {path}"));
    named
        .iter()
        .map(|(name, e)| (name.clone(), e["value"].clone()))
        .collect()
}

/// The first example body of `method path`.
fn example(doc: &Value, path: &str, method: &str) -> Value {
    examples(doc, path, method).remove(0).1
}

#[tokio::test]
async fn every_documented_request_example_is_served() {
    let state = AppState::new(ServiceConfig::default());
    let doc = document(state.clone()).await;
    let mut served = 0;
    for (path, ops) in doc["paths"].as_object().unwrap() {
        for (method, op) in ops.as_object().unwrap() {
            if op
                .pointer("/requestBody/content/application~1json")
                .is_none()
            {
                continue;
            }
            for (name, body) in examples(&doc, path, method) {
                let uri = path
                    .replace("{figure}", "clearance")
                    .replace("{name}", "example_cell");
                let m = Method::from_bytes(method.to_uppercase().as_bytes()).unwrap();
                let (status, bytes) = send(state.clone(), m, &uri, Some(&body)).await;
                assert!(
                    status.is_success(),
                    "{method} {path} {name}: {status} {}",
                    String::from_utf8_lossy(&bytes[..bytes.len().min(400)])
                );
                served += 1;
            }
        }
    }
    assert_eq!(served, 18, "examples of the 8 operations with a JSON body");
}

#[tokio::test]
async fn arrays_where_the_document_has_objects_are_refused_naming_the_field() {
    let state = AppState::new(ServiceConfig::default());
    let doc = document(state.clone()).await;
    let task = example(&doc, "/v1/plan", "post");
    // serde's derive takes a struct's fields as an array in order.
    for (key, value, field) in [
        ("start", json!([]), "start"),
        ("start", json!([null, [0, 0, 0, 0, 0, 0, 0]]), "start"),
        ("control", json!([0.001]), "control"),
        ("output", json!([]), "output"),
        ("timing", json!([20.0, 10.0, 1.0]), "timing"),
        ("task", json!([]), "task"),
    ] {
        let mut body = task.clone();
        body[key] = value;
        let (status, bytes) = send(state.clone(), Method::POST, "/v1/plan", Some(&body)).await;
        let v = json_or_null(&bytes);
        assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{key}: {v}");
        assert_eq!(v["error"]["field"], field, "{key}: {v}");
    }
    // A whole body as an array.
    let (status, bytes) = send(
        state.clone(),
        Method::POST,
        "/v1/kinematics",
        Some(&json!(["xarm7", [0, 0, 0, 0, 0, 0, 0]])),
    )
    .await;
    assert_eq!(
        status,
        StatusCode::UNPROCESSABLE_ENTITY,
        "{}",
        json_or_null(&bytes)
    );
    // A MoveIt message as an array (it is an object or YAML text).
    let mut moveit = example(&doc, "/v1/moveit/plan", "post");
    moveit["scene"] = json!([]);
    let (status, bytes) = send(
        state.clone(),
        Method::POST,
        "/v1/moveit/plan",
        Some(&moveit),
    )
    .await;
    let v = json_or_null(&bytes);
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["error"]["field"], "scene", "{v}");
}

#[tokio::test]
async fn include_takes_only_its_documented_values() {
    let state = AppState::new(ServiceConfig::default());
    let doc = document(state.clone()).await;
    let schema = &doc["paths"]["/v1/plan"]["post"]["parameters"][0]["schema"];
    assert_eq!(schema["enum"], json!(["", "geometry"]), "{schema}");
    let task = example(&doc, "/v1/plan", "post");
    for (query, expected) in [
        ("", StatusCode::OK),
        ("?include=", StatusCode::OK),
        ("?include=geometry", StatusCode::OK),
        (
            "?include=geometry,geometry",
            StatusCode::UNPROCESSABLE_ENTITY,
        ),
        ("?include=%20geometry", StatusCode::UNPROCESSABLE_ENTITY),
    ] {
        let uri = format!("/v1/plan{query}");
        let (status, _) = send(state.clone(), Method::POST, &uri, Some(&task)).await;
        assert_eq!(status, expected, "{uri}");
    }
}

#[tokio::test]
async fn planner_limits_at_the_edge_are_errors_naming_a_field_and_integers_may_be_floats() {
    let state = AppState::new(ServiceConfig::default());
    let doc = document(state.clone()).await;
    let mut body = example(&doc, "/v1/moveit/plan", "post");
    // The timed motion would take ~1e162 s: it used to overflow the sample
    // vector's capacity (a panic, answered 500).
    body["planner"] = json!({"acceleration_limit": 5e-324});
    let (status, bytes) = send(state.clone(), Method::POST, "/v1/moveit/plan", Some(&body)).await;
    let v = json_or_null(&bytes);
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["error"]["field"], "planner.sample_dt", "{v}");
    // JSON Schema's integer includes 40.0; so does the server.
    body["planner"] = json!({"simplify_attempts": 40.0, "seed": 3.0});
    let (status, bytes) = send(state.clone(), Method::POST, "/v1/moveit/plan", Some(&body)).await;
    assert_eq!(status, StatusCode::OK, "{}", json_or_null(&bytes));
    body["planner"] = json!({"simplify_attempts": 40.5});
    let (status, bytes) = send(state, Method::POST, "/v1/moveit/plan", Some(&body)).await;
    let v = json_or_null(&bytes);
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["error"]["field"], "planner.simplify_attempts", "{v}");
}

#[tokio::test]
async fn the_document_states_the_ranges_and_lengths_the_server_enforces() {
    let state = AppState::new(ServiceConfig::default());
    let doc = document(state.clone()).await;
    let s = &doc["components"]["schemas"];
    let line = &s["PathSpec"]["oneOf"][0];
    assert_eq!(line["properties"]["to"]["minItems"], 3);
    assert_eq!(line["properties"]["to"]["maxItems"], 3);
    assert_eq!(line["additionalProperties"], false);
    // The step cap of this server's limits bounds the duration.
    let max = s["TimingSpec"]["properties"]["duration"]["maximum"]
        .as_f64()
        .unwrap();
    assert_eq!(max, 1e6);
    // And the server refuses just past each stated bound.
    let mut task = example(&doc, "/v1/plan", "post");
    task["control"]["damping"] = json!(1.0 + 1e-9);
    let (status, bytes) = send(state.clone(), Method::POST, "/v1/plan", Some(&task)).await;
    let v = json_or_null(&bytes);
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["error"]["field"], "control.damping");
    let ranges = &s["ControlSpec"]["properties"]["damping"];
    assert_eq!(ranges["maximum"], 1.0);
}
