//! Robot resources: the catalogue (built-in and registered robots),
//! `POST /v1/robots` registration, kinematics of any robot, and the
//! self-collision pair listing of `/v1/clearance`. Every `robot` of a
//! request goes through [`resolve`] (one resolver, one 404 `unknown_robot`).

use std::sync::Arc;

use axum::extract::State;
use axum::http::StatusCode;
use axum::routing::{get, post};
use axum::{Json, Router};

use super::dto::{
    ErrorBody, FrameDto, KinematicsRequest, KinematicsResponse, PairDto, RobotDto, RobotList,
};
use super::routes::{compute, ApiPath, JsonBody};
use super::{ApiError, AppState};
use crate::control::ClearanceEval;
use crate::geometry::query::self_pair;
use crate::math::Pose;
use crate::robot::{self, Robot};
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
/// or an inline robot (built here: call it on the blocking pool).
pub(super) fn resolve(state: &AppState, spec: &RobotSpec) -> Result<Arc<Robot>, ApiError> {
    Ok(crate::task::resolve_robot(spec, &*state.registry)?)
}

/// Bring the in-memory registry up to date with the store for a request's
/// named robot: a robot registered through another replica is built here
/// (once), one deleted through another is forgotten. Built-in names and
/// inline robots need no store. With the store down, a robot this replica
/// holds is used as it is (logged); one it does not hold is a 503.
pub(super) async fn sync(state: &AppState, spec: &RobotSpec) -> Result<(), ApiError> {
    let RobotSpec::Named(id) = spec else {
        return Ok(());
    };
    if robot::builtin(id).is_some() {
        return Ok(());
    }
    sync_id(state, id).await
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
            compute(state, move |_| {
                let (_, robot) = crate::task::build_inline(&spec, "")?;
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

/// The built-in and registered robots.
#[utoipa::path(get, path = "/v1/robots", responses((status = 200, body = RobotList), (status = 503, body = ErrorBody)))]
pub(super) async fn list(State(state): State<AppState>) -> Result<Json<RobotList>, ApiError> {
    let mut robots: Vec<RobotDto> = robot::BUILTIN_ROBOTS
        .iter()
        .filter_map(|n| describe(&state, n))
        .collect();
    let ids = state
        .store
        .robot_ids()
        .await
        .map_err(|e| state.store_error("robots", &e))?;
    for id in ids {
        sync_id(&state, &id).await?;
        if let Some(d) = describe(&state, &id) {
            robots.push(d);
        }
    }
    Ok(Json(RobotList { robots }))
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
    let (id, robot) = compute(&state, move |_| {
        let (id, robot) = crate::task::build_inline(&spec, "")?;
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
    sync(&state, &req.robot).await?;
    let inner = state.clone();
    let resp = compute(&state, move |_| {
        let robot = resolve(&inner, &req.robot)?;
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
