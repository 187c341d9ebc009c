//! Routes, the JSON body extractor and the blocking-computation runner.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use axum::body::Bytes;
use axum::extract::{FromRequest, FromRequestParts, Path, Request, State};
use axum::http::{header, HeaderMap, StatusCode};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde::de::DeserializeOwned;

use super::budget::{BudgetedBody, CappedWriter, Reservation, WriteStop};
use super::dto::*;
use super::{ApiError, AppState};
use crate::control::{ClearanceEval, ControlOptions, Controller, GradientMode};
use crate::geometry::ObstacleId;
use crate::service::ErrorCode;
use crate::sim::{self, OutputFormat, SizeBound};
use crate::task::{self, Task, TaskSpec};

/// All routes with their fallbacks and middleware.
pub(super) fn router(state: AppState) -> Router {
    let body_limit = state.config.body_limit;
    Router::new()
        .route("/", get(super::view::index))
        .route("/assets/app.js", get(super::view::app_js))
        .route("/healthz", get(healthz))
        .route("/readyz", get(readyz))
        .route("/metrics", get(metrics))
        .route("/v1/scenarios", get(scenarios))
        .route("/v1/scenarios/{name}", get(scenario_by_name))
        .route("/v1/plan", post(plan))
        .route("/v1/plot/{figure}", post(plot))
        .route("/v1/clearance", post(clearance))
        .route("/openapi.json", get(openapi))
        .merge(super::robots::router())
        .merge(super::scenes::router())
        .merge(super::plans::router())
        .merge(super::moveit::router())
        .fallback(not_found)
        .method_not_allowed_fallback(method_not_allowed)
        .route_layer(middleware::from_fn(tag_route))
        .layer(axum::extract::DefaultBodyLimit::max(body_limit))
        .layer(middleware::from_fn_with_state(state.clone(), require_token))
        .layer(middleware::from_fn_with_state(state.clone(), set_deadline))
        // gzip or zstd by Accept-Encoding (bodies under 32 bytes and images
        // are sent as they are).
        .layer(
            tower_http::compression::CompressionLayer::new()
                .gzip(true)
                .zstd(true),
        )
        .layer(middleware::from_fn_with_state(state.clone(), log_request))
        // A request id (x-request-id, made here unless the client sent one)
        // on every request's span and log lines, echoed in the response.
        .layer(
            tower_http::trace::TraceLayer::new_for_http().make_span_with(|req: &Request| {
                let id = req
                    .headers()
                    .get("x-request-id")
                    .and_then(|v| v.to_str().ok())
                    .unwrap_or("-");
                tracing::info_span!("request", request_id = %id)
            }),
        )
        .layer(tower_http::request_id::PropagateRequestIdLayer::x_request_id())
        .layer(tower_http::request_id::SetRequestIdLayer::x_request_id(
            tower_http::request_id::MakeRequestUuid,
        ))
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
        "/healthz" | "/readyz" | "/metrics" | "/openapi.json" | "/" | "/assets/app.js"
    ) {
        return next.run(req).await;
    }
    let presented = req
        .headers()
        .get(header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok())
        // Exactly `Bearer <token>`: one space, nothing around the token
        // (the scheme is case-insensitive, RFC 9110 section 11.1).
        .and_then(|v| v.split_once(' '))
        .and_then(|(scheme, t)| scheme.eq_ignore_ascii_case("bearer").then_some(t));
    if presented.is_some_and(|t| token.matches(t.as_bytes())) {
        return next.run(req).await;
    }
    let mut resp = ApiError::new(
        StatusCode::UNAUTHORIZED,
        ErrorCode::Unauthorized,
        "missing or wrong token: send Authorization: Bearer <token>",
    )
    .into_response();
    resp.headers_mut().insert(
        header::WWW_AUTHENTICATE,
        axum::http::HeaderValue::from_static("Bearer"),
    );
    resp
}

tokio::task_local! {
    /// The deadline of the request being served: its arrival plus the
    /// request time limit. Every computation of the request (a robot build,
    /// then the run) shares it.
    static DEADLINE: tokio::time::Instant;
}

async fn set_deadline(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let deadline = tokio::time::Instant::now() + state.config.request_timeout;
    DEADLINE.scope(deadline, next.run(req)).await
}

/// The matched route's pattern, carried out on the response for the
/// metrics (the outer layers run before routing).
#[derive(Clone)]
struct RouteTag(axum::extract::MatchedPath);

async fn tag_route(req: Request, next: Next) -> Response {
    let matched = req
        .extensions()
        .get::<axum::extract::MatchedPath>()
        .cloned();
    let mut resp = next.run(req).await;
    if let Some(m) = matched {
        resp.extensions_mut().insert(RouteTag(m));
    }
    resp
}

async fn log_request(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let started = Instant::now();
    let method = req.method().clone();
    let path = req.uri().path().to_string();
    let resp = next.run(req).await;
    let status = resp.status().as_u16();
    let elapsed = started.elapsed().as_secs_f64();
    let route = resp
        .extensions()
        .get::<RouteTag>()
        .map_or("unmatched", |t| t.0.as_str())
        .to_string();
    let m = &state.metrics;
    let method_label = super::metrics::method_label(&method);
    m.requests
        .get_or_create(&super::metrics::RequestLabels {
            route: route.clone(),
            method: method_label,
            status: super::metrics::status_label(status),
        })
        .inc();
    m.latency
        .get_or_create(&super::metrics::RouteLabels {
            route,
            method: method_label,
        })
        .observe(elapsed);
    let latency_ms = elapsed * 1e3;
    // The method and path as the client sent them, cut to 256 bytes.
    let cut = |s: &str| -> String {
        let mut end = s.len().min(256);
        while !s.is_char_boundary(end) {
            end -= 1;
        }
        s[..end].to_string()
    };
    let (method, path) = (cut(method.as_str()), cut(&path));
    tracing::info!(%method, %path, status, latency_ms = format!("{latency_ms:.3}"), "request");
    resp
}

async fn not_found() -> ApiError {
    ApiError::not_found("no such route")
}

async fn method_not_allowed() -> ApiError {
    ApiError::new(
        StatusCode::METHOD_NOT_ALLOWED,
        ErrorCode::MethodNotAllowed,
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
                ErrorCode::UnsupportedMediaType,
                "expected Content-Type: application/json",
            ));
        }
        let limit = state.config.body_limit;
        // A declared length over the limit is refused before the body is
        // read (so before hyper sends "100 Continue").
        let declared = req
            .headers()
            .get(header::CONTENT_LENGTH)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.trim().parse::<u64>().ok());
        if declared.is_some_and(|n| n > limit as u64) {
            return Err(too_large(limit));
        }
        let encoding = Encoding::of(req.headers())?;
        let body_timeout = state.config.body_timeout;
        let read = tokio::time::timeout(body_timeout, Bytes::from_request(req, state));
        let bytes = read.await.map_err(|_| {
            ApiError::new(
                StatusCode::REQUEST_TIMEOUT,
                ErrorCode::BodyTimeout,
                format!(
                    "the request body did not arrive within {} s",
                    body_timeout.as_secs_f64()
                ),
            )
        })?;
        let bytes = bytes.map_err(|rejection| {
            if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
                too_large(limit)
            } else {
                ApiError::malformed(format!("could not read the body: {rejection}"))
            }
        })?;
        let bytes = encoding.decode(bytes, limit)?;
        let text = std::str::from_utf8(&bytes)
            .map_err(|_| ApiError::malformed("the body is not UTF-8"))?;
        // Before any parser: serde recurses per level.
        crate::depth::check_json(text, crate::depth::MAX_JSON_DEPTH)
            .map_err(|e| ApiError::invalid("request", format!("the request body is {e}")))?;
        Ok(JsonBody(task::parse_json(text)?))
    }
}

fn too_large(limit: usize) -> ApiError {
    ApiError::new(
        StatusCode::PAYLOAD_TOO_LARGE,
        ErrorCode::PayloadTooLarge,
        format!("request body over the size limit of {limit} bytes"),
    )
}

/// A request body's `Content-Encoding`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Encoding {
    Identity,
    Gzip,
    Zstd,
}

impl Encoding {
    /// From the headers; an encoding we cannot decode is a 415.
    fn of(headers: &HeaderMap) -> Result<Self, ApiError> {
        let Some(value) = headers.get(header::CONTENT_ENCODING) else {
            return Ok(Self::Identity);
        };
        let value = value.to_str().unwrap_or("").trim().to_ascii_lowercase();
        match value.as_str() {
            "" | "identity" => Ok(Self::Identity),
            "gzip" | "x-gzip" => Ok(Self::Gzip),
            "zstd" => Ok(Self::Zstd),
            _ => Err(ApiError::new(
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                ErrorCode::UnsupportedMediaType,
                "unsupported Content-Encoding (supported: gzip, zstd, identity; one at a time)",
            )
            .field("Content-Encoding")),
        }
    }

    /// The decoded body, at most `limit` bytes once decoded (a small body
    /// that inflates past the limit is a 413, like a large one).
    fn decode(self, bytes: Bytes, limit: usize) -> Result<Bytes, ApiError> {
        use std::io::Read;
        let mut out = Vec::new();
        let read = match self {
            Self::Identity => return Ok(bytes),
            Self::Gzip => flate2::read::MultiGzDecoder::new(&bytes[..])
                .take(limit as u64 + 1)
                .read_to_end(&mut out),
            Self::Zstd => zstd::stream::read::Decoder::new(&bytes[..])
                .and_then(|d| d.take(limit as u64 + 1).read_to_end(&mut out)),
        };
        let name = if self == Self::Gzip { "gzip" } else { "zstd" };
        read.map_err(|_| {
            ApiError::malformed(format!(
                "the body is not valid {name} (Content-Encoding: {name})"
            ))
            .field("Content-Encoding")
        })?;
        if out.len() > limit {
            return Err(too_large(limit));
        }
        Ok(Bytes::from(out))
    }
}

/// A path parameter whose rejection (not UTF-8, say) is a JSON 400.
pub(super) struct ApiPath<T>(pub(super) T);

impl<T, S> FromRequestParts<S> for ApiPath<T>
where
    T: DeserializeOwned + Send,
    S: Send + Sync,
{
    type Rejection = ApiError;

    async fn from_request_parts(
        parts: &mut axum::http::request::Parts,
        state: &S,
    ) -> Result<Self, Self::Rejection> {
        Path::<T>::from_request_parts(parts, state)
            .await
            .map(|Path(v)| ApiPath(v))
            .map_err(|e| {
                ApiError::new(
                    StatusCode::BAD_REQUEST,
                    ErrorCode::InvalidPath,
                    format!("invalid path parameter: {}", e.body_text()),
                )
            })
    }
}

/// A query string (axum's `Query`) whose rejection is a JSON 400 naming
/// the parameter.
pub(super) struct ApiQuery<T>(pub(super) T);

impl<T, S> FromRequestParts<S> for ApiQuery<T>
where
    T: DeserializeOwned + Send,
    S: Send + Sync,
{
    type Rejection = ApiError;

    async fn from_request_parts(
        parts: &mut axum::http::request::Parts,
        state: &S,
    ) -> Result<Self, Self::Rejection> {
        axum::extract::Query::<T>::from_request_parts(parts, state)
            .await
            .map(|axum::extract::Query(v)| ApiQuery(v))
            .map_err(|e| {
                let text = e.body_text();
                // serde_urlencoded names the parameter as `name: why`, or
                // in backticks for an unknown or missing one.
                let ident = |f: &&str| {
                    !f.is_empty() && f.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                };
                let detail = text.rsplit("query string: ").next().unwrap_or("");
                let field = detail
                    .split_once(": ")
                    .map(|(f, _)| f)
                    .filter(ident)
                    .or_else(|| detail.split('`').nth(1).filter(ident))
                    .unwrap_or("")
                    .to_string();
                ApiError::new(
                    StatusCode::BAD_REQUEST,
                    ErrorCode::InvalidQuery,
                    format!("invalid query string: {text}"),
                )
                .field(field)
            })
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
/// the request's time limit (counted from its arrival: a request's
/// computations share it).
pub(super) async fn compute<T: Send + 'static>(
    state: &AppState,
    work: impl FnOnce(&AtomicBool) -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    let deadline = DEADLINE
        .try_with(|d| *d)
        .unwrap_or_else(|_| tokio::time::Instant::now() + state.config.request_timeout);
    let queue_deadline = deadline.min(tokio::time::Instant::now() + state.config.queue_timeout);
    let m = &state.metrics;
    m.queue_depth.inc();
    let waited =
        tokio::time::timeout_at(queue_deadline, state.permits.clone().acquire_owned()).await;
    m.queue_depth.dec();
    let permit = waited
        .map_err(|_| {
            reject(state, "busy");
            ApiError::unavailable(ErrorCode::Busy, "all workers are busy; retry later", 1)
        })?
        .map_err(|_| ApiError::internal())?;
    let cancel = Arc::new(AtomicBool::new(false));
    let mut guard = CancelOnDrop {
        cancel: cancel.clone(),
        finished: false,
    };
    let span = tracing::Span::current();
    let handle = tokio::task::spawn_blocking(move || {
        let _entered = span.enter();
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
        Err(_) => {
            reject(state, "timeout");
            Err(ApiError::unavailable(
                ErrorCode::Timeout,
                "the computation exceeded the time limit",
                5,
            ))
        }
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

fn reject(state: &AppState, reason: &'static str) {
    state
        .metrics
        .rejections
        .get_or_create(&super::metrics::RejectionLabels { reason })
        .inc();
}

/// Readiness: the store is reachable (and migrated); 503 otherwise, while
/// the routes that need no store go on working.
#[utoipa::path(get, path = "/readyz", responses((status = 200, body = Health),
    (status = 503, body = ErrorBody, description = "the store is unreachable")))]
pub(super) async fn readyz(State(state): State<AppState>) -> Result<Json<Health>, ApiError> {
    state
        .store
        .ping()
        .await
        .map_err(|e| state.store_error("ping", &e))?;
    Ok(Json(Health {
        status: "ready",
        version: env!("CARGO_PKG_VERSION"),
    }))
}

/// Prometheus metrics in the OpenMetrics text format.
pub(super) async fn metrics(State(state): State<AppState>) -> Response {
    let used = state.budget.total_bytes() - state.budget.available_bytes();
    state.metrics.budget_used_bytes.set(used);
    (
        [(
            header::CONTENT_TYPE,
            "application/openmetrics-text; version=1.0.0; charset=utf-8",
        )],
        state.metrics.encode(),
    )
        .into_response()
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
pub(super) async fn scenario_by_name(ApiPath(name): ApiPath<String>) -> Result<Response, ApiError> {
    let text = task::scenario(&name)
        .ok_or_else(|| ApiError::not_found(format!("unknown scenario '{name}'")))?;
    Ok(([(header::CONTENT_TYPE, "application/json")], text).into_response())
}

pub(super) fn wants_csv(headers: &HeaderMap) -> bool {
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
    ApiQuery(query): ApiQuery<IncludeQuery>,
    JsonBody(spec): JsonBody<TaskSpec>,
) -> Result<Response, ApiError> {
    let csv = wants_csv(&headers);
    let geometry = super::view::wants_geometry(query.include.as_deref())?;
    let (spec, robots) = prepare(&state, spec).await?;
    if spec.goal.is_some() {
        return super::goal::plan_goal(&state, spec, &robots, csv, geometry).await;
    }
    let format = if csv {
        OutputFormat::Csv
    } else if geometry {
        OutputFormat::JsonGeometry
    } else {
        OutputFormat::Json
    };
    // Validation before a worker is awaited: a bad spec is answered at once.
    let task = Task::from_spec_in(&spec, &state.config.limits, &robots)?;
    let (bound, mut reservation) = reserve(&state, &task, format).await?;
    let st = state.clone();
    let body = compute(&state, move |cancel| {
        let out = sim::run_with(&task, Some(cancel), &mut |_, _| {})?;
        st.metrics.plan_steps.inc_by(task.steps);
        write_output(&st, &task, &out, format, &bound, cancel)
    })
    .await?;
    reservation.shrink_to(body.len() as u64);
    let content_type = if csv { "text/csv" } else { "application/json" };
    Ok((
        [(header::CONTENT_TYPE, content_type)],
        axum::body::Body::new(BudgetedBody::new(body, Some(reservation))),
    )
        .into_response())
}

/// A task spec as validation takes it: a named scene filled in from the
/// store, a registered robot brought up to date with it, an inline robot
/// built (on a worker, cancelled with the request): validation then needs
/// no worker.
pub(super) async fn prepare(
    state: &AppState,
    mut spec: TaskSpec,
) -> Result<(TaskSpec, super::robots::Resolver), ApiError> {
    super::scenes::fill_scene(state, &mut spec).await?;
    // Obstacle files, read inside --scene-dir only (a stored scene's were
    // read when it was stored).
    task::inline_files(&mut spec, &state.config.file_access())?;
    let robots = super::robots::sync(state, &spec.robot).await?;
    Ok((spec, robots))
}

/// A run's answer in `format`, within the response cap and the cancel flag.
pub(super) fn write_output(
    st: &AppState,
    task: &Task,
    out: &sim::RunOutput,
    format: OutputFormat,
    bound: &SizeBound,
    cancel: &AtomicBool,
) -> Result<Vec<u8>, ApiError> {
    let cap = st.config.max_response_bytes as usize;
    let mut w = CappedWriter::new(cap, bound.response_bytes as usize, cancel);
    let written = match format {
        OutputFormat::Csv => sim::write_csv(&out.report, &out.samples, &mut w),
        OutputFormat::JsonGeometry => {
            super::view::write_with_geometry(task, out, &mut w).map_err(std::io::Error::from)
        }
        _ => serde_json::to_writer(&mut w, out).map_err(std::io::Error::from),
    };
    finish_capped(w, written, || over_response_cap(st, bound))
}

/// The bytes of a capped write, or why it stopped: the time limit (503),
/// the cap (`over_cap`), or a serialisation failure (500, logged).
pub(super) fn finish_capped(
    w: CappedWriter<'_>,
    written: std::io::Result<()>,
    over_cap: impl FnOnce() -> ApiError,
) -> Result<Vec<u8>, ApiError> {
    match (written, w.stopped()) {
        (Ok(()), _) => Ok(w.into_inner()),
        (Err(_), Some(WriteStop::Cancelled)) => Err(ApiError::unavailable(
            ErrorCode::Timeout,
            "the computation exceeded the time limit",
            5,
        )),
        (Err(_), Some(WriteStop::Cap)) => Err(over_cap()),
        (Err(e), None) => {
            tracing::error!(error = %e, "serialising an answer failed");
            Err(ApiError::internal())
        }
    }
}

pub(super) fn over_response_cap(state: &AppState, bound: &SizeBound) -> ApiError {
    let cap = state.config.max_response_bytes;
    let most = bound.max_samples(cap, state.budget.total_bytes());
    ApiError::invalid(
        "output.sample_dt",
        format!(
            "this answer could take up to {} MB for {} samples, over the service's limits ({} MB a response, {} MB for all requests in flight): at most {most} samples fit; raise output.sample_dt or shorten timing.duration",
            bound.peak_bytes() / 1_000_000,
            bound.samples,
            cap / 1_000_000,
            state.budget.total_bytes() / 1_000_000,
        ),
    )
}

/// Check a run's size bounds against the response cap (422) and reserve its
/// peak memory from the budget, waiting up to the queue timeout (503 busy).
pub(super) async fn reserve(
    state: &AppState,
    task: &Task,
    format: OutputFormat,
) -> Result<(SizeBound, Reservation), ApiError> {
    reserve_bound(state, SizeBound::of(task, format)).await
}

/// [`reserve`] for a bound already computed.
pub(super) async fn reserve_bound(
    state: &AppState,
    bound: SizeBound,
) -> Result<(SizeBound, Reservation), ApiError> {
    if bound.response_bytes > state.config.max_response_bytes
        || !state.budget.fits(bound.peak_bytes())
    {
        return Err(over_response_cap(state, &bound));
    }
    let deadline = tokio::time::Instant::now() + state.config.queue_timeout;
    let reservation = state
        .budget
        .reserve(bound.peak_bytes(), deadline)
        .await
        .ok_or_else(|| budget_spent(state))?;
    Ok((bound, reservation))
}

/// 503 busy: the memory budget for requests in flight is spent (counted
/// as a busy rejection).
pub(super) fn budget_spent(state: &AppState) -> ApiError {
    reject(state, "busy");
    ApiError::unavailable(
        ErrorCode::Busy,
        "the memory budget for requests in flight is spent; retry later",
        1,
    )
}

/// Compute a trajectory and draw one figure of it as SVG.
#[utoipa::path(post, path = "/v1/plot/{figure}", request_body = TaskSpec,
    params(("figure" = String, Path, description = "position, tracking_error, joints, joint_velocities, clearance, views or orientation_error")),
    responses(
    (status = 200, content_type = "image/svg+xml", body = String, description = "the figure as an SVG document"),
    (status = 400, body = ErrorBody), (status = 404, body = ErrorBody, description = "unknown figure"),
    (status = 413, body = ErrorBody), (status = 415, body = ErrorBody),
    (status = 422, body = ErrorBody), (status = 503, body = ErrorBody, description = "busy or over the time limit; Retry-After")))]
pub(super) async fn plot(
    State(state): State<AppState>,
    ApiPath(figure): ApiPath<String>,
    JsonBody(spec): JsonBody<TaskSpec>,
) -> Result<Response, ApiError> {
    let figure: crate::plot::Figure = figure
        .parse()
        .map_err(|e: crate::plot::PlotError| ApiError::not_found(e.to_string()))?;
    let (spec, robots) = prepare(&state, spec).await?;
    let task = Task::from_spec_in(&spec, &state.config.limits, &robots)?;
    let (_, mut reservation) = reserve(&state, &task, OutputFormat::Plot).await?;
    let st = state.clone();
    let svg = compute(&state, move |cancel| {
        let out = sim::run_with(&task, Some(cancel), &mut |_, _| {})?;
        st.metrics.plan_steps.inc_by(task.steps);
        if cancel.load(Ordering::Relaxed) {
            return Err(sim::SimError::Cancelled { t_s: task.duration }.into());
        }
        crate::plot::render_svg(figure, &task, &out).map_err(|e| {
            tracing::error!(error = %e, "drawing a plot failed");
            ApiError::internal()
        })
    })
    .await?;
    reservation.shrink_to(svg.len() as u64);
    Ok((
        [(header::CONTENT_TYPE, "image/svg+xml")],
        axum::body::Body::new(BudgetedBody::new(svg.into_bytes(), Some(reservation))),
    )
        .into_response())
}

/// Every link-obstacle distance with witnesses and normals, and grad V both ways.
#[utoipa::path(post, path = "/v1/clearance", request_body = ClearanceRequest, responses(
    (status = 200, body = ClearanceResponse), (status = 400, body = ErrorBody), (status = 415, body = ErrorBody),
    (status = 422, body = ErrorBody), (status = 503, body = ErrorBody)))]
pub(super) async fn clearance(
    State(state): State<AppState>,
    JsonBody(mut req): JsonBody<ClearanceRequest>,
) -> Result<Response, ApiError> {
    let limits = state.config.limits;
    let robots = super::robots::sync(&state, &req.robot).await?;
    let mut robot = (*task::resolve_robot(&req.robot, &robots)?).clone();
    task::check_joint_values(&req.q, &robot, "q", false)?;
    if let Some(r) = req.link_radius {
        robot.set_link_radius(task::link_radius(r, "link_radius")?);
    }
    task::inline_obstacle_files(&mut req.obstacles, &state.config.file_access())?;
    let world = task::world_from_specs(&req.obstacles, &limits)?;
    // Its answer and working memory, reserved before a worker is awaited.
    let bound = clearance_bytes(&robot, &world);
    if bound > state.config.max_response_bytes || !state.budget.fits(bound) {
        return Err(ApiError::invalid(
            "obstacles",
            format!(
                "{} obstacles x {} link capsules could take up to {} MB to answer, over the service's limits ({} MB a response, {} MB for all requests in flight): send fewer obstacles",
                world.len(),
                robot.capsules.len(),
                bound / 1_000_000,
                state.config.max_response_bytes / 1_000_000,
                state.budget.total_bytes() / 1_000_000,
            ),
        ));
    }
    let deadline = tokio::time::Instant::now() + state.config.queue_timeout;
    let mut reservation = state
        .budget
        .reserve(bound, deadline)
        .await
        .ok_or_else(|| budget_spent(&state))?;
    let st = state.clone();
    let body = compute(&state, move |cancel| {
        let mut eval = ClearanceEval::new(&robot);
        eval.update(&robot, &req.q);
        let mut pairs = Vec::new();
        let mut all = Vec::new();
        for (c, ((a, b), r)) in eval.segments_w.iter().zip(&eval.radii).enumerate() {
            for o in 0..world.len() {
                let p = world.proximity(a, b, *r, ObstacleId(o));
                all.push(crate::geometry::ClosestPair {
                    capsule: c,
                    obstacle: ObstacleId(o),
                    proximity: p,
                });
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
        let max_abs_diff = max_abs_diff(&analytic, &numeric);
        // The minimum is the minimum of the pairs returned: the broad phase
        // and its bounds are exact, and this says so on every answer.
        if let Some(c) = &closest {
            let brute = all
                .iter()
                .copied()
                .reduce(|a, b| if world.beats(&b, &a) { b } else { a });
            let brute = eval.with_self(brute.map(crate::geometry::Pair::from));
            if brute.map(|b| (b.capsule, b.other)) != Some((c.capsule, c.other)) {
                tracing::error!("closest pair disagrees with the pairs' minimum");
                return Err(ApiError::internal());
            }
        }
        let mut ties = Vec::new();
        let mut candidates: Vec<crate::geometry::Pair> =
            all.iter().map(|p| crate::geometry::Pair::from(*p)).collect();
        candidates.extend(eval.self_pairs.iter().map(|&(i, j)| {
            crate::geometry::query::self_pair(&eval.segments_w, &eval.radii, i, j)
        }));
        if let Some(c) = &closest {
            for p in &candidates {
                let same = (p.capsule, p.other) == (c.capsule, c.other);
                if same || p.proximity.distance > c.proximity.distance + TIE_TOLERANCE_M {
                    continue;
                }
                let g: Vec<f64> = ctrl.pair_gradient(&robot, &req.q, p).iter().copied().collect();
                if self::max_abs_diff(&g, &analytic) > 1e-9 {
                    ties.push(TiedPairDto {
                        link: robot.capsules[p.capsule].link.clone(),
                        obstacle: crate::sim::pair_name(&robot, &world, p.capsule, p.other)
                            .obstacle,
                        distance_m: p.proximity.distance,
                        gradient: g,
                    });
                }
            }
        }
        let note = (!ties.is_empty()).then(|| {
            format!(
                "{} pair(s) within {TIE_TOLERANCE_M} m of the minimum have other gradients: V = min is not differentiable here, the analytic gradient is the closest pair's and the numeric one mixes the tied pairs'",
                ties.len()
            )
        });
        let resp = ClearanceResponse {
            min_m: closest.map(|c| c.proximity.distance),
            closest: closest.map(|c| crate::sim::pair_name(&robot, &world, c.capsule, c.other)),
            pairs,
            gradient: GradientDto {
                analytic,
                numeric,
                max_abs_diff,
            },
            tie_tolerance_m: TIE_TOLERANCE_M,
            ties,
            note,
        };
        let cap = st.config.max_response_bytes as usize;
        let mut w = CappedWriter::new(cap, 0, cancel);
        let written = serde_json::to_writer(&mut w, &resp).map_err(std::io::Error::from);
        let body = finish_capped(w, written, ApiError::internal);
        drop((resp, all, candidates, eval, ctrl));
        if bound >= super::budget::RELEASE_BYTES {
            super::budget::release_memory();
        }
        body
    })
    .await?;
    reservation.shrink_to(body.len() as u64);
    Ok((
        [(header::CONTENT_TYPE, "application/json")],
        axum::body::Body::new(BudgetedBody::new(body, Some(reservation))),
    )
        .into_response())
}

/// An upper bound [bytes] of a `/v1/clearance` answer and the memory it
/// is made in: per pair its JSON (about 360 bytes and its names, escaped
/// at most 6x), its records (about 350 bytes), and a tied pair's gradient
/// (n numbers).
fn clearance_bytes(robot: &crate::robot::Robot, world: &crate::geometry::World) -> u64 {
    let n = robot.dof() as u64;
    let per_pair = 1100 + 50 * n;
    let (capsules, obstacles) = (robot.capsules.len() as u64, world.len() as u64);
    let link_names: u64 = robot.capsules.iter().map(|c| c.link.len() as u64).sum();
    let longest_link = robot
        .capsules
        .iter()
        .map(|c| c.link.len() as u64)
        .max()
        .unwrap_or(0);
    let obstacle_names: u64 = (0..world.len())
        .map(|o| world.name(ObstacleId(o)).len() as u64)
        .sum();
    let self_pairs = robot.self_pairs.len() as u64;
    4096 + capsules * obstacles * per_pair
        + 16 * (obstacles * link_names + capsules * obstacle_names)
        + self_pairs * (per_pair + 32 * longest_link)
}

/// Distance [m] within which `/v1/clearance` reports a pair as tied.
const TIE_TOLERANCE_M: f64 = 1e-6;

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
}

/// The OpenAPI 3.1 document, generated from the types, with the
/// constraints this server enforces.
async fn openapi(State(state): State<AppState>) -> Json<serde_json::Value> {
    Json(super::openapi::document(&state.config.limits))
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
