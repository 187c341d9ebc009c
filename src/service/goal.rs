//! `POST /v1/plan` with a goal task (`goal` instead of `path`): validated
//! before a worker is awaited, planned on one, answered as JSON
//! `{"samples", "report"}` like a path run (the report of a planned run).

use axum::response::{IntoResponse, Response};
use axum::Json;

use super::routes::compute;
use super::{ApiError, AppState};
use crate::sim;
use crate::task::{GoalTask, TaskSpec};

/// Plan a goal task. A start or goal in collision or outside the limits,
/// an unreachable goal or bad planner settings: 422 naming the field; no
/// solution within the time limit: 200 with `report.solved: false`.
pub(super) async fn plan_goal(
    state: &AppState,
    spec: TaskSpec,
    csv: bool,
    geometry: bool,
) -> Result<Response, ApiError> {
    if csv || geometry {
        return Err(ApiError::invalid(
            "goal",
            "a goal task answers JSON only (no CSV or geometry)".to_string(),
        ));
    }
    let task = GoalTask::from_spec_in(&spec, &state.config.limits, &*state.registry)?;
    let max_samples = state.config.limits.max_samples;
    let run = compute(state, move |_| {
        let run = sim::run_goal(&task)?;
        if run.samples.len() as u64 > max_samples {
            return Err(ApiError::invalid(
                "planner.sample_dt",
                format!(
                    "gives {} samples, over the limit of {max_samples}",
                    run.samples.len()
                ),
            ));
        }
        Ok(run)
    })
    .await?;
    Ok(Json(run).into_response())
}
