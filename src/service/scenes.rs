//! Named scenes: `PUT /v1/scenes/{name}` stores a cell's obstacles (checked
//! as a task's would be), `GET /v1/scenes[/{name}]` reads them, `DELETE`
//! forgets one; a task's `"scene": NAME` is filled in here from the store
//! before validation ([`fill_scene`]).

use axum::extract::State;
use axum::http::StatusCode;
use axum::routing::get;
use axum::{Json, Router};

use super::dto::{ErrorBody, PageQuery, SceneInfo, SceneList};
use super::routes::{ApiPath, ApiQuery, JsonBody};
use super::{ApiError, AppState};
use crate::service::ErrorCode;
use crate::task::scene::{check_scene, check_scene_name};
use crate::task::{SceneRef, SceneSpec, TaskSpec};

/// The scene routes.
pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/v1/scenes", get(list))
        .route("/v1/scenes/{name}", get(by_name).put(put).delete(remove))
}

fn unknown(name: &str) -> ApiError {
    ApiError::new(
        StatusCode::NOT_FOUND,
        ErrorCode::UnknownScene,
        format!("no scene named '{name}' (PUT /v1/scenes/{{name}} stores one)"),
    )
}

fn name_error(e: crate::task::SpecError) -> ApiError {
    ApiError::new(StatusCode::BAD_REQUEST, ErrorCode::InvalidPath, e.message).field("name")
}

/// Longest description in a listing [characters].
const LISTED_DESCRIPTION: usize = 256;

/// What a listing shows of a scene, stored with it: the description cut to
/// [`LISTED_DESCRIPTION`] characters and the obstacle count.
#[derive(serde::Serialize, serde::Deserialize)]
struct Summary {
    description: Option<String>,
    obstacles: usize,
}

impl Summary {
    fn of(scene: &SceneSpec) -> Self {
        Self {
            description: scene
                .description
                .as_ref()
                .map(|d| d.chars().take(LISTED_DESCRIPTION).collect()),
            obstacles: scene.obstacles.len(),
        }
    }
}

fn info(name: &str, scene: &SceneSpec, updated_ms: i64) -> SceneInfo {
    SceneInfo {
        name: name.to_string(),
        description: scene.description.clone(),
        obstacles: scene.obstacles.len(),
        updated_ms,
    }
}

fn parse_stored(text: &str) -> Result<SceneSpec, ApiError> {
    serde_json::from_str(text).map_err(|e| {
        tracing::error!(error = %e, "a stored scene does not parse");
        ApiError::internal()
    })
}

/// A stored scene by name (`None`: no such scene).
pub(super) async fn load(state: &AppState, name: &str) -> Result<Option<SceneSpec>, ApiError> {
    let row = state
        .store
        .get_scene(name)
        .await
        .map_err(|e| state.store_error("scenes", &e))?;
    row.map(|r| parse_stored(&r.spec)).transpose()
}

/// Put a named scene's content in `spec` (404 `unknown_scene` on field
/// `scene` when there is none); inline scenes and specs without one pass.
pub(super) async fn fill_scene(state: &AppState, spec: &mut TaskSpec) -> Result<(), ApiError> {
    let Some(SceneRef::Named(name)) = &spec.scene else {
        return Ok(());
    };
    let name = name.clone();
    let scene = load(state, &name)
        .await?
        .ok_or_else(|| unknown(&name).field("scene"))?;
    spec.scene = Some(SceneRef::Inline(scene));
    Ok(())
}

/// Stored scenes by name, a page at a time (summaries only).
#[utoipa::path(get, path = "/v1/scenes", params(PageQuery), responses((status = 200, body = SceneList),
    (status = 400, body = ErrorBody), (status = 503, body = ErrorBody, description = "store unavailable")))]
pub(super) async fn list(
    State(state): State<AppState>,
    ApiQuery(query): ApiQuery<PageQuery>,
) -> Result<Json<SceneList>, ApiError> {
    let limit = query.limit()?;
    if let Some(c) = &query.cursor {
        check_scene_name(c).map_err(|_| {
            ApiError::new(
                StatusCode::BAD_REQUEST,
                ErrorCode::InvalidQuery,
                "cursor must be a next_cursor of a previous page",
            )
            .field("cursor")
        })?;
    }
    let (rows, next_cursor) = state
        .store
        .list_scenes(limit, query.cursor.as_deref())
        .await
        .map_err(|e| state.store_error("scenes", &e))?;
    let mut scenes = Vec::with_capacity(rows.len());
    for r in rows {
        let summary = match r.summary.as_deref().map(serde_json::from_str::<Summary>) {
            Some(Ok(s)) => s,
            // Stored before summaries were: read the scene itself.
            _ => match load(&state, &r.name).await? {
                Some(scene) => Summary::of(&scene),
                None => continue,
            },
        };
        scenes.push(SceneInfo {
            name: r.name,
            description: summary.description,
            obstacles: summary.obstacles,
            updated_ms: r.updated_ms,
        });
    }
    Ok(Json(SceneList {
        scenes,
        next_cursor,
    }))
}

/// One stored scene (its obstacles, as PUT).
#[utoipa::path(get, path = "/v1/scenes/{name}", params(("name" = String, Path, description = "scene name")),
    responses((status = 200, body = SceneSpec), (status = 400, body = ErrorBody, description = "not a scene name"), (status = 404, body = ErrorBody), (status = 503, body = ErrorBody)))]
pub(super) async fn by_name(
    State(state): State<AppState>,
    ApiPath(name): ApiPath<String>,
) -> Result<Json<SceneSpec>, ApiError> {
    check_scene_name(&name).map_err(name_error)?;
    load(&state, &name)
        .await?
        .map(Json)
        .ok_or_else(|| unknown(&name))
}

/// Create (201) or replace (200) a scene; its obstacles are checked as a
/// task's (422 naming `obstacles[i].<field>`).
#[utoipa::path(put, path = "/v1/scenes/{name}", request_body = SceneSpec,
    params(("name" = String, Path, description = "scene name: 1 to 64 of A-Z a-z 0-9 _ - .")),
    responses((status = 201, body = SceneInfo, description = "created"), (status = 200, body = SceneInfo, description = "replaced"),
    (status = 400, body = ErrorBody), (status = 413, body = ErrorBody), (status = 415, body = ErrorBody),
    (status = 422, body = ErrorBody), (status = 503, body = ErrorBody)))]
pub(super) async fn put(
    State(state): State<AppState>,
    ApiPath(name): ApiPath<String>,
    JsonBody(mut scene): JsonBody<SceneSpec>,
) -> Result<(StatusCode, Json<SceneInfo>), ApiError> {
    check_scene_name(&name).map_err(name_error)?;
    // Files are read now (inside --scene-dir only): the stored scene holds
    // their content.
    crate::task::inline_obstacle_files(&mut scene.obstacles, &state.config.file_access())?;
    check_scene(&scene, &state.config.limits, "")?;
    let text = serde_json::to_string(&scene).map_err(|_| ApiError::internal())?;
    let summary = serde_json::to_string(&Summary::of(&scene)).map_err(|_| ApiError::internal())?;
    let created = state
        .store
        .put_scene(&name, &text, &summary)
        .await
        .map_err(|e| state.store_error("scenes", &e))?;
    let updated_ms = state
        .store
        .get_scene(&name)
        .await
        .ok()
        .flatten()
        .map_or(0, |r| r.updated_ms);
    let status = if created {
        StatusCode::CREATED
    } else {
        StatusCode::OK
    };
    Ok((status, Json(info(&name, &scene, updated_ms))))
}

/// Forget a scene (204).
#[utoipa::path(delete, path = "/v1/scenes/{name}", params(("name" = String, Path, description = "scene name")),
    responses((status = 204), (status = 400, body = ErrorBody, description = "not a scene name"), (status = 404, body = ErrorBody), (status = 503, body = ErrorBody)))]
pub(super) async fn remove(
    State(state): State<AppState>,
    ApiPath(name): ApiPath<String>,
) -> Result<StatusCode, ApiError> {
    check_scene_name(&name).map_err(name_error)?;
    let gone = state
        .store
        .delete_scene(&name)
        .await
        .map_err(|e| state.store_error("scenes", &e))?;
    if gone {
        Ok(StatusCode::NO_CONTENT)
    } else {
        Err(unknown(&name))
    }
}
