//! Helpers shared by the integration tests: requests to the router without
//! a socket (`app(state).oneshot(request)`), and the built-in scenarios as
//! JSON values.

use axum::body::Body;
use axum::http::{header, HeaderMap, Method, Request, StatusCode};
use http_body_util::BodyExt;
use serde_json::{json, Value};
use tower::ServiceExt;

use nullpath::service::{app, AppState, ServiceConfig};

/// A fresh service state with the default configuration.
pub(crate) fn state() -> AppState {
    AppState::new(ServiceConfig::default())
}

/// One request through the router: status, headers and body.
pub(crate) async fn request(
    state: AppState,
    req: Request<Body>,
) -> (StatusCode, HeaderMap, Vec<u8>) {
    let resp = app(state).oneshot(req).await.unwrap();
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

/// A request with a content type (or none) and a body.
pub(crate) async fn send(
    state: AppState,
    method: Method,
    uri: &str,
    content_type: Option<&str>,
    body: Vec<u8>,
) -> (StatusCode, HeaderMap, Vec<u8>) {
    let mut req = Request::builder().method(method).uri(uri);
    if let Some(ct) = content_type {
        req = req.header(header::CONTENT_TYPE, ct);
    }
    request(state, req.body(Body::from(body)).unwrap()).await
}

/// A JSON request (or none without a body) and its JSON answer (`Null`
/// when the body is not JSON).
pub(crate) async fn call(
    state: AppState,
    method: Method,
    uri: &str,
    body: Option<&Value>,
) -> (StatusCode, Value) {
    let content_type = body.map(|_| "application/json");
    let body = body.map(|b| b.to_string().into_bytes()).unwrap_or_default();
    let (status, _, bytes) = send(state, method, uri, content_type, body).await;
    (status, json_or_null(&bytes))
}

/// The body as JSON, `Null` when it is not JSON.
pub(crate) fn json_or_null(bytes: &[u8]) -> Value {
    serde_json::from_slice(bytes).unwrap_or(Value::Null)
}

/// A built-in scenario as JSON.
pub(crate) fn scenario(name: &str) -> Value {
    serde_json::from_str(nullpath::task::scenario(name).unwrap()).unwrap()
}

/// The study scenario.
pub(crate) fn study() -> Value {
    scenario("study")
}

/// The study cut to `duration` [s].
pub(crate) fn short_study(duration: f64) -> Value {
    let mut v = study();
    v["timing"]["duration"] = json!(duration);
    v
}
