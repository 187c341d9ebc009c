//! Routes, the JSON body extractor and the blocking-computation runner.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use axum::body::Bytes;
use axum::extract::{FromRequest, Path, Request, State};
use axum::http::{header, HeaderMap, StatusCode};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde::de::DeserializeOwned;

use super::dto::*;
use super::{ApiError, AppState};
use crate::control::{ClearanceEval, ControlOptions, Controller, GradientMode};
use crate::geometry::ObstacleId;
use crate::robot;
use crate::sim;
use crate::task::{self, Task, TaskSpec};

/// All routes with their fallbacks and middleware.
pub(super) fn router(state: AppState) -> Router {
    let body_limit = state.config.body_limit;
    Router::new()
        .route("/", get(super::view::index))
        .route("/assets/app.js", get(super::view::app_js))
        .route("/healthz", get(healthz))
        .route("/v1/scenarios", get(scenarios))
        .route("/v1/scenarios/{name}", get(scenario_by_name))
        .route("/v1/plan", post(plan))
        .route("/v1/plot/{figure}", post(plot))
        .route("/v1/clearance", post(clearance))
        .route("/openapi.json", get(openapi))
        .merge(super::robots::router())
        .fallback(not_found)
        .method_not_allowed_fallback(method_not_allowed)
        .layer(axum::extract::DefaultBodyLimit::max(body_limit))
        .layer(middleware::from_fn_with_state(state.clone(), require_token))
        .layer(middleware::from_fn(log_request))
        .with_state(state)
}

/// With a configured token, every route but `/healthz`, `/openapi.json` and
/// the viewer page (so every `/v1` route, known or not) needs
/// `Authorization: Bearer <token>`: 401 otherwise.
async fn require_token(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let Some(token) = &state.config.token else {
        return next.run(req).await;
    };
    if matches!(
        req.uri().path(),
        "/healthz" | "/openapi.json" | "/" | "/assets/app.js"
    ) {
        return next.run(req).await;
    }
    let presented = req
        .headers()
        .get(header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.trim().split_once(' '))
        .and_then(|(scheme, t)| scheme.eq_ignore_ascii_case("bearer").then(|| t.trim()));
    if presented.is_some_and(|t| token.matches(t.as_bytes())) {
        return next.run(req).await;
    }
    let mut resp = ApiError::new(
        StatusCode::UNAUTHORIZED,
        "unauthorized",
        "missing or wrong token: send Authorization: Bearer <token>",
    )
    .into_response();
    resp.headers_mut().insert(
        header::WWW_AUTHENTICATE,
        axum::http::HeaderValue::from_static("Bearer"),
    );
    resp
}

async fn log_request(req: Request, next: Next) -> Response {
    let started = Instant::now();
    let method = req.method().clone();
    let path = req.uri().path().to_string();
    let resp = next.run(req).await;
    let status = resp.status().as_u16();
    let latency_ms = started.elapsed().as_secs_f64() * 1e3;
    tracing::info!(%method, %path, status, latency_ms = format!("{latency_ms:.3}"), "request");
    resp
}

async fn not_found() -> ApiError {
    ApiError::not_found("no such route")
}

async fn method_not_allowed() -> ApiError {
    ApiError::new(
        StatusCode::METHOD_NOT_ALLOWED,
        "method_not_allowed",
        "method not allowed on this route",
    )
}

/// A JSON body: checks the content type (415), the size (413), the time it
/// takes to arrive (408) and the syntax (400); type errors are 422 with the
/// field path.
pub(super) struct JsonBody<T>(pub(super) T);

impl<T: DeserializeOwned> FromRequest<AppState> for JsonBody<T> {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, Self::Rejection> {
        let is_json = req
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.split(';').next())
            .map(|m| {
                let m = m.trim().to_ascii_lowercase();
                m == "application/json" || (m.starts_with("application/") && m.ends_with("+json"))
            })
            .unwrap_or(false);
        if !is_json {
            return Err(ApiError::new(
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported_media_type",
                "expected Content-Type: application/json",
            ));
        }
        let body_timeout = state.config.body_timeout;
        let read = tokio::time::timeout(body_timeout, Bytes::from_request(req, state));
        let bytes = read.await.map_err(|_| {
            ApiError::new(
                StatusCode::REQUEST_TIMEOUT,
                "body_timeout",
                format!(
                    "the request body did not arrive within {} s",
                    body_timeout.as_secs_f64()
                ),
            )
        })?;
        let bytes = bytes.map_err(|rejection| {
            if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::new(
                    StatusCode::PAYLOAD_TOO_LARGE,
                    "payload_too_large",
                    "request body over the size limit",
                )
            } else {
                ApiError::malformed(format!("could not read the body: {rejection}"))
            }
        })?;
        let text = std::str::from_utf8(&bytes)
            .map_err(|_| ApiError::malformed("the body is not UTF-8"))?;
        Ok(JsonBody(task::parse_json(text)?))
    }
}

/// Sets a cancel flag when dropped: a request whose client went away, or
/// that timed out, stops its computation.
struct CancelOnDrop {
    cancel: Arc<AtomicBool>,
    /// The computation finished (or panicked) before the guard was dropped.
    finished: bool,
}

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        if !self.finished {
            tracing::info!(
                "request ended before its computation (client gone or time limit): cancelling it"
            );
        }
        self.cancel.store(true, Ordering::Relaxed);
    }
}

/// Run `work` on the blocking pool behind the concurrency permits, within
/// the request time limit.
pub(super) async fn compute<T: Send + 'static>(
    state: &AppState,
    work: impl FnOnce(&AtomicBool) -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    let deadline = tokio::time::Instant::now() + state.config.request_timeout;
    let queue_deadline = deadline.min(tokio::time::Instant::now() + state.config.queue_timeout);
    let permit = tokio::time::timeout_at(queue_deadline, state.permits.clone().acquire_owned())
        .await
        .map_err(|_| ApiError::unavailable("busy", "all workers are busy; retry later", 1))?
        .map_err(|_| ApiError::internal())?;
    let cancel = Arc::new(AtomicBool::new(false));
    let mut guard = CancelOnDrop {
        cancel: cancel.clone(),
        finished: false,
    };
    let handle = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        let started = Instant::now();
        let result = work(&cancel);
        if cancel.load(Ordering::Relaxed) {
            let ran_ms = started.elapsed().as_secs_f64() * 1e3;
            tracing::info!(
                ran_ms = format!("{ran_ms:.1}"),
                "cancelled computation stopped; its worker is free"
            );
        }
        result
    });
    let result = match tokio::time::timeout_at(deadline, handle).await {
        Err(_) => Err(ApiError::unavailable(
            "timeout",
            "the computation exceeded the time limit",
            5,
        )),
        Ok(Err(join)) => {
            guard.finished = true;
            tracing::error!(error = %join, "computation panicked");
            Err(ApiError::internal())
        }
        Ok(Ok(r)) => {
            guard.finished = true;
            r
        }
    };
    drop(guard);
    result
}

/// Liveness.
#[utoipa::path(get, path = "/healthz", responses((status = 200, body = Health)))]
pub(super) async fn healthz() -> Json<Health> {
    Json(Health {
        status: "ok",
        version: env!("CARGO_PKG_VERSION"),
    })
}

/// The embedded scenarios.
#[utoipa::path(get, path = "/v1/scenarios", responses((status = 200, body = ScenarioList)))]
pub(super) async fn scenarios() -> Json<ScenarioList> {
    let scenarios = task::SCENARIOS
        .iter()
        .map(|(name, text)| ScenarioInfo {
            name: name.to_string(),
            description: TaskSpec::from_json(text).ok().and_then(|s| s.description),
        })
        .collect();
    Json(ScenarioList { scenarios })
}

/// One embedded scenario as a task spec, ready to edit and POST to /v1/plan.
#[utoipa::path(get, path = "/v1/scenarios/{name}", params(("name" = String, Path, description = "scenario name, e.g. study")),
    responses((status = 200, body = TaskSpec), (status = 404, body = ErrorBody)))]
pub(super) async fn scenario_by_name(Path(name): Path<String>) -> Result<Response, ApiError> {
    let text = task::scenario(&name)
        .ok_or_else(|| ApiError::not_found(format!("unknown scenario '{name}'")))?;
    Ok(([(header::CONTENT_TYPE, "application/json")], text).into_response())
}

fn wants_csv(headers: &HeaderMap) -> bool {
    headers
        .get(header::ACCEPT)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|v| v.to_ascii_lowercase().contains("text/csv"))
}

/// Compute a trajectory: samples and report (or CSV with `Accept: text/csv`).
#[utoipa::path(post, path = "/v1/plan", request_body = TaskSpec,
    params(("include" = Option<String>, Query, description = "`geometry`: add to each sample `segments` (capsule axis endpoints [ax,ay,az,bx,by,bz] per link, m), `closest_points` (point_on_link, point_on_obstacle, normal) and, with moving obstacles, `obstacle_offsets`; for the viewer at `/`")),
    responses(
    (status = 200, body = sim::RunOutput, description = "samples and report; text/csv with Accept: text/csv"),
    (status = 400, body = ErrorBody), (status = 413, body = ErrorBody), (status = 415, body = ErrorBody),
    (status = 422, body = ErrorBody), (status = 503, body = ErrorBody, description = "busy or over the time limit; Retry-After")))]
pub(super) async fn plan(
    State(state): State<AppState>,
    headers: HeaderMap,
    uri: axum::http::Uri,
    JsonBody(spec): JsonBody<TaskSpec>,
) -> Result<Response, ApiError> {
    let limits = state.config.limits;
    let registry = state.registry.clone();
    let csv = wants_csv(&headers);
    let geometry = super::view::wants_geometry(uri.query())?;
    let (body, content_type) = compute(&state, move |cancel| {
        let task = Task::from_spec_in(&spec, &limits, &*registry)?;
        let out = sim::run_with(&task, Some(cancel), &mut |_, _| {})?;
        if csv {
            Ok((
                sim::samples_to_csv(&out.report, &out.samples).into_bytes(),
                "text/csv",
            ))
        } else if geometry {
            let doc = super::view::with_geometry(&task, &out).map_err(|e| {
                tracing::error!(error = %e, "serialising a plan failed");
                ApiError::internal()
            })?;
            Ok((doc.to_string().into_bytes(), "application/json"))
        } else {
            let bytes = serde_json::to_vec(&out).map_err(|e| {
                tracing::error!(error = %e, "serialising a plan failed");
                ApiError::internal()
            })?;
            Ok((bytes, "application/json"))
        }
    })
    .await?;
    Ok(([(header::CONTENT_TYPE, content_type)], body).into_response())
}

/// Compute a trajectory and draw one figure of it as SVG.
#[utoipa::path(post, path = "/v1/plot/{figure}", request_body = TaskSpec,
    params(("figure" = String, Path, description = "position, tracking_error, joints, joint_velocities, clearance or views")),
    responses(
    (status = 200, content_type = "image/svg+xml", body = String, description = "the figure as an SVG document"),
    (status = 400, body = ErrorBody), (status = 404, body = ErrorBody, description = "unknown figure"),
    (status = 413, body = ErrorBody), (status = 415, body = ErrorBody),
    (status = 422, body = ErrorBody), (status = 503, body = ErrorBody, description = "busy or over the time limit; Retry-After")))]
pub(super) async fn plot(
    State(state): State<AppState>,
    Path(figure): Path<String>,
    JsonBody(spec): JsonBody<TaskSpec>,
) -> Result<Response, ApiError> {
    let figure: crate::plot::Figure = figure
        .parse()
        .map_err(|e: crate::plot::PlotError| ApiError::not_found(e.to_string()))?;
    let limits = state.config.limits;
    let registry = state.registry.clone();
    let svg = compute(&state, move |cancel| {
        let task = Task::from_spec_in(&spec, &limits, &*registry)?;
        let out = sim::run_with(&task, Some(cancel), &mut |_, _| {})?;
        crate::plot::render_svg(figure, &task, &out).map_err(|e| {
            tracing::error!(error = %e, "drawing a plot failed");
            ApiError::internal()
        })
    })
    .await?;
    Ok(([(header::CONTENT_TYPE, "image/svg+xml")], svg).into_response())
}

pub(super) fn check_q(robot: &robot::Robot, q: &[f64]) -> Result<(), ApiError> {
    robot
        .check_q(q)
        .map_err(|e| ApiError::invalid("q", e.to_string()))?;
    if let Some(i) = q.iter().position(|v| !v.is_finite()) {
        return Err(ApiError::invalid(format!("q[{i}]"), "must be finite"));
    }
    Ok(())
}

/// Every link-obstacle distance with witnesses and normals, and grad V both ways.
#[utoipa::path(post, path = "/v1/clearance", request_body = ClearanceRequest, responses(
    (status = 200, body = ClearanceResponse), (status = 400, body = ErrorBody), (status = 415, body = ErrorBody),
    (status = 422, body = ErrorBody), (status = 503, body = ErrorBody)))]
pub(super) async fn clearance(
    State(state): State<AppState>,
    JsonBody(req): JsonBody<ClearanceRequest>,
) -> Result<Json<ClearanceResponse>, ApiError> {
    let limits = state.config.limits;
    let mut robot = (*super::robots::resolve(&state, &req.robot)?).clone();
    check_q(&robot, &req.q)?;
    if let Some(r) = req.link_radius {
        if !(r.is_finite() && r >= 0.0) {
            return Err(ApiError::invalid(
                "link_radius",
                "must be finite and >= 0 [m]",
            ));
        }
        robot.set_link_radius(r);
    }
    let world = task::world_from_specs(&req.obstacles, &limits)?;
    let resp = compute(&state, move |_| {
        let mut eval = ClearanceEval::new(&robot);
        eval.update(&robot, &req.q);
        let mut pairs = Vec::new();
        for (c, ((a, b), r)) in eval.segments_w.iter().zip(&eval.radii).enumerate() {
            for o in 0..world.len() {
                let p = world.proximity(a, b, *r, ObstacleId(o));
                pairs.push(PairDto {
                    link: robot.capsules[c].link.clone(),
                    obstacle: world.name(ObstacleId(o)).to_string(),
                    distance_m: p.distance,
                    point_on_link: p.point_on_link.into(),
                    point_on_obstacle: p.point_on_obstacle.into(),
                    normal: p.normal.into(),
                    self_collision: false,
                });
            }
        }
        pairs.extend(crate::service::robots::self_pair_dtos(&robot, &eval));
        let mut ctrl = Controller::new(&robot, ControlOptions::default());
        let closest = ctrl.clearance_gradient(&robot, &world, &req.q, GradientMode::Analytic);
        let analytic: Vec<f64> = ctrl.gradient().iter().copied().collect();
        ctrl.clearance_gradient(&robot, &world, &req.q, GradientMode::Numeric);
        let numeric: Vec<f64> = ctrl.gradient().iter().copied().collect();
        let max_abs_diff = analytic
            .iter()
            .zip(&numeric)
            .fold(0.0_f64, |m, (a, n)| m.max((a - n).abs()));
        Ok(ClearanceResponse {
            min_m: closest.map(|c| c.proximity.distance),
            closest: closest.map(|c| crate::sim::pair_name(&robot, &world, c.capsule, c.other)),
            pairs,
            gradient: GradientDto {
                analytic,
                numeric,
                max_abs_diff,
            },
        })
    })
    .await?;
    Ok(Json(resp))
}

/// The OpenAPI 3.1 document, generated from the types.
async fn openapi() -> Json<utoipa::openapi::OpenApi> {
    Json(<super::openapi::ApiDoc as utoipa::OpenApi>::openapi())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::service::ServiceConfig;

    #[tokio::test]
    async fn a_panicking_computation_is_a_json_500_and_the_permit_returns() {
        let state = AppState::new(ServiceConfig {
            max_concurrency: 1,
            ..Default::default()
        });
        let err = compute::<()>(&state, |_| panic!("boom")).await.unwrap_err();
        assert_eq!(err.status, StatusCode::INTERNAL_SERVER_ERROR);
        assert_eq!(err.code, "internal");
        assert!(
            !err.message.contains("boom"),
            "internal details must not reach clients"
        );
        // The single permit came back: the next computation runs.
        assert_eq!(compute(&state, |_| Ok(7)).await.unwrap(), 7);
    }
}
