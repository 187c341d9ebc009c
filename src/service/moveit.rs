//! `POST /v1/moveit/plan`: plan a MoveIt problem. The body is
//! `{"robot", "scene", "request", "planner"?}`: `scene` a PlanningScene and
//! `request` a MotionPlanRequest, each a JSON object or a string of YAML;
//! the response is the plan (`solved`, `waypoints`, `timing`, `clearance`,
//! `certified`, `samples`). Bad input is 400 (malformed YAML) or 422
//! naming the field; "no solution within the time limit" is a 200 with
//! `solved: false`.

use axum::extract::State;
use axum::routing::post;
use axum::{Json, Router};
use serde::Deserialize;

use super::dto::ErrorBody;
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

/// Planner settings in their valid ranges, else a 422 naming the field.
fn check_options(o: &PlannerOptions) -> Result<(), ApiError> {
    let bad = |f: &str, m: &str| Err(ApiError::invalid(format!("planner.{f}"), m.to_string()));
    if !(o.range.is_finite() && o.range > 0.0 && o.range <= 100.0) {
        return bad("range", "must be in (0, 100] [rad]");
    }
    if !(0.0..=1.0).contains(&o.goal_bias) {
        return bad("goal_bias", "must be in [0, 1]");
    }
    if !(o.time_limit_s.is_finite() && o.time_limit_s > 0.0 && o.time_limit_s <= 60.0) {
        return bad("time_limit_s", "must be in (0, 60] [s]");
    }
    if !(o.simplify_time_limit_s.is_finite() && (0.0..=60.0).contains(&o.simplify_time_limit_s)) {
        return bad("simplify_time_limit_s", "must be in [0, 60] [s]");
    }
    if o.simplify_attempts > 100_000 {
        return bad("simplify_attempts", "must be <= 100000");
    }
    if !(o.clearance_m.is_finite() && (0.0..=1.0).contains(&o.clearance_m)) {
        return bad("clearance_m", "must be in [0, 1] [m]");
    }
    if !(o.acceleration_limit.is_finite()
        && o.acceleration_limit > 0.0
        && o.acceleration_limit <= 1e4)
    {
        return bad("acceleration_limit", "must be in (0, 1e4] [rad/s^2]");
    }
    if !(o.default_velocity_limit.is_finite()
        && o.default_velocity_limit > 0.0
        && o.default_velocity_limit <= 1e4)
    {
        return bad("default_velocity_limit", "must be in (0, 1e4] [rad/s]");
    }
    if !(o.sample_dt.is_finite() && o.sample_dt >= 1e-3 && o.sample_dt <= 10.0) {
        return bad("sample_dt", "must be in [1e-3, 10] [s]");
    }
    Ok(())
}

/// Plan a MoveIt PlanningScene + MotionPlanRequest with certified motions.
#[utoipa::path(post, path = "/v1/moveit/plan", request_body = MoveitPlanRequest,
    responses((status = 200, body = PlanOutcome), (status = 400, body = ErrorBody),
        (status = 404, body = ErrorBody), (status = 422, body = ErrorBody)))]
pub(super) async fn plan(
    State(state): State<AppState>,
    JsonBody(body): JsonBody<MoveitPlanRequest>,
) -> Result<Json<PlanOutcome>, ApiError> {
    check_options(&body.planner)?;
    let inner = state.clone();
    let out = compute(&state, move |_| {
        let robot = super::robots::resolve(&inner, &body.robot)?;
        let scene: PlanningScene = parse_value(&body.scene, "scene")?;
        let request: MotionPlanRequest = parse_value(&body.request, "request")?;
        let problem = MoveitProblem::new(&robot, &scene, &request)?;
        Ok(problem.solve(&body.planner)?)
    })
    .await?;
    Ok(Json(out))
}
