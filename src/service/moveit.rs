//! `POST /v1/moveit/plan`: plan a MoveIt problem. The body is
//! `{"robot", "scene", "request", "planner"?}`: `scene` a PlanningScene and
//! `request` a MotionPlanRequest, each a JSON object or a string of YAML;
//! the response is the plan (`solved`, `waypoints`, `timing`, `clearance`,
//! `certified`, `samples`). Bad input is 400 (malformed YAML) or 422
//! naming the field; "no solution within the time limit" is a 200 with
//! `solved: false`.

use axum::extract::State;
use axum::response::Response;
use axum::routing::post;
use axum::Router;
use serde::Deserialize;

use super::dto::ErrorBody;
use super::goal::{fit_waypoints, planned_response, reserve_planned, write_planned};
use super::routes::{compute, JsonBody};
use super::{ApiError, AppState};
use crate::plan::{PlanOutcome, PlannerOptions};
use crate::task::moveit::{parse_value, MotionPlanRequest, MoveitProblem, PlanningScene};
use crate::task::spec::RobotSpec;

/// Body of `POST /v1/moveit/plan`.
#[derive(Debug, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub(super) struct MoveitPlanRequest {
    /// Robot: a built-in name (default `panda`), a registered id or inline.
    #[serde(default = "default_robot")]
    pub(super) robot: RobotSpec,
    /// `moveit_msgs/PlanningScene`: an object, or YAML text.
    #[schema(value_type = Object)]
    pub(super) scene: serde_json::Value,
    /// `moveit_msgs/MotionPlanRequest`: an object, or YAML text.
    #[schema(value_type = Object)]
    pub(super) request: serde_json::Value,
    /// Planner settings (defaults as documented on each field).
    #[serde(default, deserialize_with = "crate::task::strict::object")]
    pub(super) planner: PlannerOptions,
}

fn default_robot() -> RobotSpec {
    RobotSpec::Named("panda".into())
}

/// The MoveIt routes.
pub(super) fn router() -> Router<AppState> {
    Router::new().route("/v1/moveit/plan", post(plan))
}

/// Planner settings in their valid ranges and time limits within the
/// server's, else a 422 naming the field.
pub(super) fn check_options(state: &AppState, o: &PlannerOptions) -> Result<(), ApiError> {
    Ok(state.config.limits.check_planner(o)?)
}

/// Plan a MoveIt PlanningScene + MotionPlanRequest with certified motions.
#[utoipa::path(post, path = "/v1/moveit/plan", request_body = MoveitPlanRequest,
    responses((status = 200, body = PlanOutcome), (status = 400, body = ErrorBody),
        (status = 404, body = ErrorBody), (status = 422, body = ErrorBody),
        (status = 503, body = ErrorBody, description = "busy or over the time limit; Retry-After")))]
pub(super) async fn plan(
    State(state): State<AppState>,
    JsonBody(body): JsonBody<MoveitPlanRequest>,
) -> Result<Response, ApiError> {
    check_options(&state, &body.planner)?;
    let mut options = body.planner;
    // Phase 1 (a worker): the robot, the scene and the request into a
    // problem; then its answer's bound is reserved (see `goal`).
    let inner = state.clone();
    let problem = compute(&state, move |cancel| {
        let robot = super::robots::resolve(&inner, &body.robot, Some(cancel))?;
        let scene: PlanningScene = parse_value(&body.scene, "scene")?;
        let request: MotionPlanRequest = parse_value(&body.request, "request")?;
        Ok(MoveitProblem::new(&robot, &scene, &request)?)
    })
    .await?;
    let (mut bound, mut reservation) =
        reserve_planned(&state, &problem.robot, &problem.world, &mut options, false).await?;
    // Phase 2 (a worker): plan, and write the answer under the cap.
    let st = state.clone();
    let (body, reservation) = compute(&state, move |cancel| {
        let out = problem.solve_with(&options, Some(cancel))?;
        let waypoints = out.waypoints.len() + out.raw_waypoints.len();
        let (robot, world) = (&problem.robot, &problem.world);
        fit_waypoints(
            &st,
            &mut bound,
            &mut reservation,
            robot,
            world,
            waypoints,
            false,
        )?;
        let body = write_planned(&st, &bound, cancel, |w| serde_json::to_writer(w, &out))?;
        Ok((body, reservation))
    })
    .await?;
    Ok(planned_response(body, reservation))
}
