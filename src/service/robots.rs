//! Robot resources: the catalogue (built-in and registered robots),
//! `POST /v1/robots` registration, kinematics of any robot, and the
//! self-collision pair listing of `/v1/clearance`. Every `robot` of a
//! request goes through [`resolve`] (one resolver, one 404 `unknown_robot`).

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use axum::extract::State;
use axum::http::StatusCode;
use axum::routing::{get, post};
use axum::{Json, Router};

use super::dto::{
    ErrorBody, FrameDto, KinematicsRequest, KinematicsResponse, PageQuery, PairDto, RobotDto,
    RobotList,
};
use super::routes::{compute, ApiPath, ApiQuery, JsonBody};
use super::{ApiError, AppState};
use crate::control::ClearanceEval;
use crate::geometry::query::self_pair;
use crate::math::Pose;
use crate::robot::{self, Robot, RobotResolver};
use crate::service::ErrorCode;
use crate::task::spec::{InlineRobotSpec, RobotSpec};

/// The robot routes.
pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/v1/robots", get(list).post(register))
        .route("/v1/robots/{id}", get(by_id).delete(remove))
        .route("/v1/kinematics", post(kinematics))
}

/// THE resolver of a request's `robot`: a built-in name, a registered id
/// or an inline robot (built here, stopping soon after `cancel` is set:
/// call it on the blocking pool).
pub(super) fn resolve(
    state: &AppState,
    spec: &RobotSpec,
    cancel: Option<&AtomicBool>,
) -> Result<Arc<Robot>, ApiError> {
    match spec {
        RobotSpec::Inline(inline) => {
            let source = crate::task::robot_source(inline, "robot")?;
            Ok(state
                .registry
                .inline_with(&source, cancel)
                .map_err(|e| crate::task::robot_error(e, &source, "robot"))?)
        }
        named => Ok(crate::task::resolve_robot(named, &*state.registry)?),
    }
}

/// A request's robots for validation on the async runtime: the registry,
/// and the request's inline robot already built on a worker by [`sync`]
/// (validation itself never builds a robot).
pub(super) struct Resolver {
    registry: Arc<robot::Registry>,
    built: Option<(String, Arc<Robot>)>,
}

impl RobotResolver for Resolver {
    fn named(&self, name: &str) -> Option<Arc<Robot>> {
        self.registry.named(name)
    }
    fn inline(&self, source: &robot::RobotSource) -> Result<Arc<Robot>, robot::RobotError> {
        match &self.built {
            Some((id, robot)) if *id == source.id() => Ok(robot.clone()),
            _ => self.registry.inline(source),
        }
    }
}

/// Make a request's robot ready: a named one brought up to date with the
/// store (see [`sync_id`]), an inline one built on a worker within the
/// request's time limit and cancelled with it.
pub(super) async fn sync(state: &AppState, spec: &RobotSpec) -> Result<Resolver, ApiError> {
    let mut resolver = Resolver {
        registry: state.registry.clone(),
        built: None,
    };
    match spec {
        RobotSpec::Named(id) if robot::builtin(id).is_none() => sync_id(state, id).await?,
        RobotSpec::Named(_) => {}
        RobotSpec::Inline(inline) => {
            let inline = inline.clone();
            let inner = state.clone();
            resolver.built = Some(
                compute(state, move |cancel| {
                    let source = crate::task::robot_source(&inline, "robot")?;
                    let robot = inner
                        .registry
                        .inline_with(&source, Some(cancel))
                        .map_err(|e| crate::task::robot_error(e, &source, "robot"))?;
                    Ok((source.id(), robot))
                })
                .await?,
            );
        }
    }
    Ok(resolver)
}

async fn sync_id(state: &AppState, id: &str) -> Result<(), ApiError> {
    match state.store.get_robot(id).await {
        Ok(Some(text)) => {
            if state.registry.get(id).is_some() {
                return Ok(());
            }
            let spec: InlineRobotSpec = serde_json::from_str(&text).map_err(|e| {
                tracing::error!(id, error = %e, "a stored robot does not parse");
                ApiError::internal()
            })?;
            let registry = state.registry.clone();
            let id = id.to_string();
            compute(state, move |cancel| {
                let (_, robot) = crate::task::build_inline_with(&spec, "", Some(cancel))?;
                // Over capacity here the robot is still served from the
                // store next time; the registry only caches.
                let _ = registry.insert(id, robot);
                Ok(())
            })
            .await
        }
        Ok(None) => {
            state.registry.remove(id);
            Ok(())
        }
        Err(e) => {
            let err = state.store_error("robots", &e);
            if state.registry.get(id).is_some() {
                tracing::warn!(
                    id,
                    "store unavailable: using this replica's copy of the robot"
                );
                Ok(())
            } else {
                Err(err)
            }
        }
    }
}

fn unknown(state: &AppState, id: &str) -> ApiError {
    crate::task::resolve_robot(&RobotSpec::Named(id.to_string()), &*state.registry)
        .err()
        .map_or_else(ApiError::internal, ApiError::from)
}

fn describe(state: &AppState, id: &str) -> Option<RobotDto> {
    if let Some(r) = robot::builtin(id) {
        return Some(RobotDto::new(id, true, &r));
    }
    state.registry.get(id).map(|r| RobotDto::new(id, false, &r))
}

/// The built-in robots, then the registered ones by id, a page at a time.
#[utoipa::path(get, path = "/v1/robots", params(PageQuery), responses((status = 200, body = RobotList),
    (status = 400, body = ErrorBody), (status = 503, body = ErrorBody)))]
pub(super) async fn list(
    State(state): State<AppState>,
    ApiQuery(query): ApiQuery<PageQuery>,
) -> Result<Json<RobotList>, ApiError> {
    let limit = query.limit()? as usize;
    let mut ids: Vec<String> = robot::BUILTIN_ROBOTS
        .iter()
        .map(|n| n.to_string())
        .collect();
    let mut stored = state
        .store
        .robot_ids()
        .await
        .map_err(|e| state.store_error("robots", &e))?;
    stored.sort();
    ids.extend(stored);
    let start = match &query.cursor {
        None => 0,
        Some(c) => ids
            .iter()
            .position(|id| id == c)
            .map(|i| i + 1)
            .ok_or_else(|| {
                ApiError::new(
                    StatusCode::BAD_REQUEST,
                    ErrorCode::InvalidQuery,
                    "cursor must be a next_cursor of a previous page",
                )
                .field("cursor")
            })?,
    };
    let page = &ids[start..(start + limit).min(ids.len())];
    let mut robots = Vec::with_capacity(page.len());
    for id in page {
        if robot::builtin(id).is_none() {
            sync_id(&state, id).await?;
        }
        if let Some(d) = describe(&state, id) {
            robots.push(d);
        }
    }
    let next_cursor = (start + limit < ids.len())
        .then(|| page.last().cloned())
        .flatten();
    Ok(Json(RobotList {
        robots,
        next_cursor,
    }))
}

/// One robot by built-in name or registered id: joints, limits, links and
/// capsules, disabled pairs, fit figures, named states.
#[utoipa::path(get, path = "/v1/robots/{id}", params(("id" = String, Path, description = "built-in name (xarm7, panda) or registered id")),
    responses((status = 200, body = RobotDto), (status = 404, body = ErrorBody)))]
pub(super) async fn by_id(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
) -> Result<Json<RobotDto>, ApiError> {
    if robot::builtin(&id).is_none() {
        sync_id(&state, &id).await?;
    }
    describe(&state, &id)
        .map(Json)
        .ok_or_else(|| unknown(&state, &id))
}

/// Register a robot (URDF, optional SRDF, base and tip links, meshes as
/// filename -> base64, optional capsule file): 201 with its content-derived
/// id (the same content gives the same id) and its description; 507 when
/// the registry holds its capacity (64) already.
#[utoipa::path(post, path = "/v1/robots", request_body = InlineRobotSpec, responses(
    (status = 201, body = RobotDto), (status = 400, body = ErrorBody), (status = 413, body = ErrorBody),
    (status = 415, body = ErrorBody), (status = 422, body = ErrorBody), (status = 503, body = ErrorBody),
    (status = 507, body = ErrorBody)))]
pub(super) async fn register(
    State(state): State<AppState>,
    JsonBody(spec): JsonBody<InlineRobotSpec>,
) -> Result<(StatusCode, Json<RobotDto>), ApiError> {
    let registry = state.registry.clone();
    let text = serde_json::to_string(&spec).map_err(|_| ApiError::internal())?;
    let (id, robot) = compute(&state, move |cancel| {
        let (id, robot) = crate::task::build_inline_with(&spec, "", Some(cancel))?;
        Ok((id, robot))
    })
    .await?;
    let ids = state
        .store
        .robot_ids()
        .await
        .map_err(|e| state.store_error("robots", &e))?;
    let capacity = registry.capacity();
    if !ids.contains(&id) && ids.len() >= capacity {
        return Err(ApiError::new(
            StatusCode::INSUFFICIENT_STORAGE,
            ErrorCode::RegistryFull,
            crate::robot::RegistryFull { capacity }.to_string(),
        ));
    }
    // Stored first: a robot is registered once the store has it.
    state
        .store
        .put_robot(&id, &text)
        .await
        .map_err(|e| state.store_error("robots", &e))?;
    let robot = registry.insert(id.clone(), robot).map_err(|e| {
        ApiError::new(
            StatusCode::INSUFFICIENT_STORAGE,
            ErrorCode::RegistryFull,
            e.to_string(),
        )
    })?;
    Ok((StatusCode::CREATED, Json(RobotDto::new(&id, false, &robot))))
}

/// Forget a registered robot (204); built-in robots stay (409).
#[utoipa::path(delete, path = "/v1/robots/{id}", params(("id" = String, Path, description = "registered id")),
    responses((status = 204), (status = 404, body = ErrorBody), (status = 409, body = ErrorBody)))]
pub(super) async fn remove(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
) -> Result<StatusCode, ApiError> {
    if robot::builtin(&id).is_some() {
        return Err(ApiError::new(
            StatusCode::CONFLICT,
            ErrorCode::BuiltinRobot,
            format!("'{id}' is a built-in robot and cannot be deleted"),
        ));
    }
    let stored = state
        .store
        .delete_robot(&id)
        .await
        .map_err(|e| state.store_error("robots", &e))?;
    let held = state.registry.remove(&id);
    if stored || held {
        Ok(StatusCode::NO_CONTENT)
    } else {
        Err(unknown(&state, &id))
    }
}

fn frame_dto(link: &str, p: &Pose) -> FrameDto {
    let m = p.rotation.matrix();
    FrameDto {
        link: link.to_string(),
        position: p.translation.vector.into(),
        rotation: [0, 1, 2].map(|r| [m[(r, 0)], m[(r, 1)], m[(r, 2)]]),
    }
}

/// Every link frame, the end-effector position and its 3 x n and 6 x n
/// Jacobians, for any robot.
#[utoipa::path(post, path = "/v1/kinematics", request_body = KinematicsRequest, responses(
    (status = 200, body = KinematicsResponse), (status = 400, body = ErrorBody), (status = 404, body = ErrorBody),
    (status = 415, body = ErrorBody), (status = 422, body = ErrorBody)))]
pub(super) async fn kinematics(
    State(state): State<AppState>,
    JsonBody(req): JsonBody<KinematicsRequest>,
) -> Result<Json<KinematicsResponse>, ApiError> {
    let robots = sync(&state, &req.robot).await?;
    let resp = compute(&state, move |_| {
        let robot = crate::task::resolve_robot(&req.robot, &robots)?;
        crate::task::check_joint_values(&req.q, &robot, "q", false)?;
        let poses = robot
            .forward_kinematics(&req.q)
            .map_err(|e| ApiError::invalid("q", e.to_string()))?;
        let mut jac = crate::math::Jac3::zeros(robot.dof());
        robot.ee_jacobian_into(&poses, &mut jac);
        let jac6 = robot.ee_jacobian6(&poses);
        let links = robot
            .link_poses(&poses)
            .iter()
            .zip(&robot.links)
            .map(|(p, l)| frame_dto(&l.name, p))
            .collect();
        Ok(KinematicsResponse {
            robot: match &req.robot {
                RobotSpec::Named(n) => n.clone(),
                RobotSpec::Inline(_) => "inline".into(),
            },
            frames: poses
                .iter()
                .zip(&robot.frame_links)
                .map(|(p, link)| frame_dto(link, p))
                .collect(),
            links,
            ee_position: robot.ee_position(&poses).into(),
            jacobian: (0..3)
                .map(|r| jac.row(r).iter().copied().collect())
                .collect(),
            jacobian6: (0..6)
                .map(|r| jac6.row(r).iter().copied().collect())
                .collect(),
        })
    })
    .await?;
    Ok(Json(resp))
}

/// Every checked link-link pair at the state of `eval`, as clearance DTOs.
pub(crate) fn self_pair_dtos(robot: &Robot, eval: &ClearanceEval) -> Vec<PairDto> {
    eval.self_pairs
        .iter()
        .map(|&(i, j)| {
            let p = self_pair(&eval.segments_w, &eval.radii, i, j).proximity;
            PairDto {
                link: robot.capsules[i].link.clone(),
                obstacle: robot.capsules[j].link.clone(),
                distance_m: p.distance,
                point_on_link: p.point_on_link.into(),
                point_on_obstacle: p.point_on_obstacle.into(),
                normal: p.normal.into(),
                self_collision: true,
            }
        })
        .collect()
}
