//! Stored plans: `POST /v1/plans` computes a task and keeps it (201 with a
//! `Location`), `GET /v1/plans/{id}` gives its report and spec,
//! `GET /v1/plans/{id}/samples` its samples as `POST /v1/plan` answers them
//! (JSON, CSV by `Accept`, with geometry for the viewer), `GET /v1/plans`
//! lists them newest first by cursor, `DELETE` forgets one. Retention (count
//! and bytes, oldest first) is the store's.

use std::sync::atomic::AtomicBool;

use axum::extract::State;
use axum::http::{header, HeaderMap, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};

use super::budget::BudgetedBody;
use super::dto::{
    ErrorBody, IncludeQuery, PlanLinks, PlanList, PlanListQuery, PlanRecord, PlanSummary,
};
use super::routes::{compute, prepare, reserve_bound, write_output, ApiPath, ApiQuery, JsonBody};
use super::{ApiError, AppState};
use crate::service::ErrorCode;
use crate::sim::{self, OutputFormat, SizeBound};
use crate::store::{NewPlan, PlanBlob, PlanMeta};
use crate::task::spec::RobotSpec;
use crate::task::{Task, TaskSpec};

/// The plan routes.
pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/v1/plans", get(list).post(create))
        .route("/v1/plans/{id}", get(by_id).delete(remove))
        .route("/v1/plans/{id}/samples", get(samples))
}

/// zstd level of stored answers (zstd's default level).
const ZSTD_LEVEL: i32 = 3;

fn links(id: &str) -> PlanLinks {
    PlanLinks {
        this: format!("/v1/plans/{id}"),
        samples: format!("/v1/plans/{id}/samples"),
        viewer: format!("/?plan={id}"),
    }
}

fn check_id(id: &str) -> Result<(), ApiError> {
    uuid::Uuid::parse_str(id).map(|_| ()).map_err(|_| {
        ApiError::new(
            StatusCode::BAD_REQUEST,
            ErrorCode::InvalidPath,
            "a plan id is a UUID (as POST /v1/plans answers it)",
        )
        .field("id")
    })
}

fn unknown(id: &str) -> ApiError {
    ApiError::new(
        StatusCode::NOT_FOUND,
        ErrorCode::UnknownPlan,
        format!("no stored plan '{id}' (it may have passed the retention limits)"),
    )
}

fn parse_json(text: &str, what: &str) -> Result<serde_json::Value, ApiError> {
    serde_json::from_str(text).map_err(|e| {
        tracing::error!(what, error = %e, "a stored plan's JSON does not parse");
        ApiError::internal()
    })
}

fn record(meta: &PlanMeta, with_spec: bool) -> Result<PlanRecord, ApiError> {
    Ok(PlanRecord {
        id: meta.id.clone(),
        created_ms: meta.created_ms,
        name: meta.name.clone(),
        robot: meta.robot.clone(),
        samples: meta.samples,
        stored_bytes: meta.stored_bytes,
        report: parse_json(&meta.report, "report")?,
        spec: if with_spec {
            Some(parse_json(&meta.spec, "spec")?)
        } else {
            None
        },
        links: links(&meta.id),
    })
}

/// The three answers of a run, each zstd-compressed as soon as written.
struct Compressed {
    report: String,
    result: Vec<u8>,
    csv: Vec<u8>,
    view: Vec<u8>,
}

fn compress(raw: Vec<u8>) -> Result<Vec<u8>, ApiError> {
    zstd::bulk::compress(&raw, ZSTD_LEVEL).map_err(|e| {
        tracing::error!(error = %e, "compressing a plan failed");
        ApiError::internal()
    })
}

fn answers(
    st: &AppState,
    task: &Task,
    out: &sim::RunOutput,
    bounds: &[SizeBound; 3],
    cancel: &AtomicBool,
) -> Result<Compressed, ApiError> {
    let report = serde_json::to_string(&out.report).map_err(|_| ApiError::internal())?;
    // One answer raw at a time: each is compressed before the next is written.
    let pack = |format, bound| compress(write_output(st, task, out, format, bound, cancel)?);
    let result = pack(OutputFormat::Json, &bounds[0])?;
    let csv = pack(OutputFormat::Csv, &bounds[1])?;
    let view = pack(OutputFormat::JsonGeometry, &bounds[2])?;
    Ok(Compressed {
        report,
        result,
        csv,
        view,
    })
}

/// Compute a task and store it: 201 with `Location: /v1/plans/{id}` and the
/// record (report, links). Its answers are kept zstd-compressed.
#[utoipa::path(post, path = "/v1/plans", request_body = TaskSpec, responses(
    (status = 201, body = PlanRecord, description = "stored; Location names it"),
    (status = 400, body = ErrorBody), (status = 404, body = ErrorBody), (status = 413, body = ErrorBody),
    (status = 415, body = ErrorBody), (status = 422, body = ErrorBody),
    (status = 503, body = ErrorBody, description = "busy, over the time limit or store unavailable; Retry-After"),
    (status = 507, body = ErrorBody, description = "the plan is larger than the store's retention limit")))]
pub(super) async fn create(
    State(state): State<AppState>,
    JsonBody(spec): JsonBody<TaskSpec>,
) -> Result<Response, ApiError> {
    let (spec, robots) = prepare(&state, spec).await?;
    let task = Task::from_spec_in(&spec, &state.config.limits, &robots)?;
    let bounds = [
        SizeBound::of(&task, OutputFormat::Json),
        SizeBound::of(&task, OutputFormat::Csv),
        SizeBound::of(&task, OutputFormat::JsonGeometry),
    ];
    // One answer is held raw at a time, the compressed ones beside it (at
    // most as large as the raw ones): the peak is the samples, the largest
    // answer and the others.
    let mut peak = bounds[2];
    if peak.response_bytes <= state.config.max_response_bytes {
        peak.response_bytes = bounds.iter().map(|b| b.response_bytes).sum();
    }
    let (_, mut reservation) = reserve_bound(&state, peak).await.map_err(|e| {
        if e.status == StatusCode::UNPROCESSABLE_ENTITY {
            super::routes::over_response_cap(&state, &bounds[2])
        } else {
            e
        }
    })?;
    let robot = match &spec.robot {
        RobotSpec::Named(n) => n.clone(),
        RobotSpec::Inline(_) => "inline".into(),
    };
    let spec_text = serde_json::to_string(&spec).map_err(|_| ApiError::internal())?;
    let st = state.clone();
    let (c, samples, name) = compute(&state, move |cancel| {
        let out = sim::run_with(&task, Some(cancel), &mut |_, _| {})?;
        st.metrics.plan_steps.inc_by(task.steps);
        let c = answers(&st, &task, &out, &bounds, cancel)?;
        Ok((c, out.samples.len() as u64, task.name.clone()))
    })
    .await?;
    reservation.shrink_to((c.result.len() + c.csv.len() + c.view.len()) as u64);
    let meta = state
        .store
        .put_plan(NewPlan {
            name,
            robot,
            spec: spec_text,
            report: c.report,
            result: c.result,
            csv: c.csv,
            view: c.view,
            samples,
        })
        .await
        .map_err(|e| state.store_error("plans", &e))?;
    drop(reservation);
    let location = HeaderValue::from_str(&format!("/v1/plans/{}", meta.id))
        .map_err(|_| ApiError::internal())?;
    Ok((
        StatusCode::CREATED,
        [(header::LOCATION, location)],
        Json(record(&meta, false)?),
    )
        .into_response())
}

/// A stored plan: its report, the spec it was computed from and links.
#[utoipa::path(get, path = "/v1/plans/{id}", params(("id" = uuid::Uuid, Path, description = "plan id (UUID)")),
    responses((status = 200, body = PlanRecord), (status = 400, body = ErrorBody), (status = 404, body = ErrorBody),
    (status = 503, body = ErrorBody)))]
pub(super) async fn by_id(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
) -> Result<Json<PlanRecord>, ApiError> {
    check_id(&id)?;
    let meta = state
        .store
        .get_plan(&id)
        .await
        .map_err(|e| state.store_error("plans", &e))?
        .ok_or_else(|| unknown(&id))?;
    Ok(Json(record(&meta, true)?))
}

/// A stored plan's samples and report, as `POST /v1/plan` answered them:
/// JSON, CSV with `Accept: text/csv`, samples with geometry with
/// `?include=geometry` (the viewer's).
#[utoipa::path(get, path = "/v1/plans/{id}/samples", params(("id" = uuid::Uuid, Path, description = "plan id (UUID)"), IncludeQuery),
    responses((status = 200, body = sim::RunOutput, description = "samples and report; text/csv with Accept: text/csv"),
    (status = 400, body = ErrorBody), (status = 404, body = ErrorBody), (status = 422, body = ErrorBody),
    (status = 503, body = ErrorBody)))]
pub(super) async fn samples(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
    ApiQuery(query): ApiQuery<IncludeQuery>,
    headers: HeaderMap,
) -> Result<Response, ApiError> {
    check_id(&id)?;
    let geometry = super::view::wants_geometry(query.include.as_deref())?;
    let csv = super::routes::wants_csv(&headers);
    let (blob, content_type) = if csv {
        (PlanBlob::Csv, "text/csv")
    } else if geometry {
        (PlanBlob::View, "application/json")
    } else {
        (PlanBlob::Result, "application/json")
    };
    let packed = state
        .store
        .get_plan_blob(&id, blob)
        .await
        .map_err(|e| state.store_error("plans", &e))?
        .ok_or_else(|| unknown(&id))?;
    let corrupt = move || {
        tracing::error!("a stored plan does not decompress");
        ApiError::internal()
    };
    let size = zstd::zstd_safe::get_frame_content_size(&packed)
        .ok()
        .flatten()
        .ok_or_else(corrupt)?;
    let mut size_bound = SizeBound::of_bytes(size);
    size_bound.response_bytes = size;
    let (_, reservation) = reserve_bound(&state, size_bound).await?;
    let body = tokio::task::spawn_blocking(move || {
        zstd::bulk::decompress(&packed, size as usize).map_err(|_| corrupt())
    })
    .await
    .map_err(|_| ApiError::internal())??;
    Ok((
        [(header::CONTENT_TYPE, content_type)],
        axum::body::Body::new(BudgetedBody::new(body, Some(reservation))),
    )
        .into_response())
}

/// Stored plans, newest first, a page at a time.
#[utoipa::path(get, path = "/v1/plans", params(PlanListQuery),
    responses((status = 200, body = PlanList), (status = 400, body = ErrorBody), (status = 503, body = ErrorBody)))]
pub(super) async fn list(
    State(state): State<AppState>,
    ApiQuery(query): ApiQuery<PlanListQuery>,
) -> Result<Json<PlanList>, ApiError> {
    let limit = query.limit.unwrap_or(50);
    if !(1..=1000).contains(&limit) {
        return Err(ApiError::new(
            StatusCode::BAD_REQUEST,
            ErrorCode::InvalidQuery,
            "limit must be in [1, 1000]",
        )
        .field("limit"));
    }
    if let Some(c) = &query.cursor {
        check_id(c).map_err(|e| {
            ApiError::new(
                e.status,
                ErrorCode::InvalidQuery,
                "cursor must be a next_cursor of a previous page",
            )
            .field("cursor")
        })?;
    }
    let (plans, next_cursor) = state
        .store
        .list_plans(limit, query.cursor.as_deref())
        .await
        .map_err(|e| state.store_error("plans", &e))?;
    Ok(Json(PlanList {
        plans: plans
            .iter()
            .map(|m| PlanSummary {
                id: m.id.clone(),
                created_ms: m.created_ms,
                name: m.name.clone(),
                robot: m.robot.clone(),
                samples: m.samples,
                stored_bytes: m.stored_bytes,
                links: links(&m.id),
            })
            .collect(),
        next_cursor,
    }))
}

/// Forget a stored plan (204).
#[utoipa::path(delete, path = "/v1/plans/{id}", params(("id" = uuid::Uuid, Path, description = "plan id (UUID)")),
    responses((status = 204), (status = 400, body = ErrorBody), (status = 404, body = ErrorBody), (status = 503, body = ErrorBody)))]
pub(super) async fn remove(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
) -> Result<StatusCode, ApiError> {
    check_id(&id)?;
    let gone = state
        .store
        .delete_plan(&id)
        .await
        .map_err(|e| state.store_error("plans", &e))?;
    if gone {
        Ok(StatusCode::NO_CONTENT)
    } else {
        Err(unknown(&id))
    }
}
