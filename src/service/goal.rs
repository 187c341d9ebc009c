//! `POST /v1/plan` with a goal task (`goal` instead of `path`): validated
//! before a worker is awaited, planned on one, answered as JSON
//! `{"samples", "report"}` like a path run (the report of a planned run);
//! `?include=geometry` adds what the viewer draws to each sample.
//!
//! A planned answer's size is known only once the motion is timed, so its
//! bound is set before planning: the planner refuses a motion of more
//! samples than a planned answer may hold (a quarter of the response cap
//! and of the memory budget: 32 MiB and 128 MiB by default, about 100,000
//! samples of a 7-joint arm, 100 s at the finest `sample_dt`), that much is
//! reserved from the memory budget while it runs, and the answer is
//! written under the response cap.

use std::sync::atomic::AtomicBool;

use axum::http::header;
use axum::response::{IntoResponse, Response};

use super::budget::{BudgetedBody, CappedWriter, Reservation};
use super::routes::{budget_spent, compute, finish_capped, reserve_bound};
use super::{ApiError, AppState};
use crate::geometry::World;
use crate::plan::{PlannerOptions, MAX_PLAN_SAMPLES};
use crate::robot::Robot;
use crate::sim::{self, SizeBound};
use crate::task::{GoalTask, TaskSpec};

/// A planned answer may take 1 / PLANNED_SHARE of the response cap and of
/// the memory budget.
const PLANNED_SHARE: u64 = 4;

/// Waypoints counted in a planned answer's bound before planning (the
/// report lists the simplified path, a MoveIt answer the search's path
/// too); an answer with more grows its reservation ([`fit_waypoints`]).
const WAYPOINTS_IN_BOUND: u64 = 256;

/// Plan a goal task. A start or goal in collision or outside the limits,
/// an unreachable goal or bad planner settings: 422 naming the field; no
/// solution within the time limit: 200 with `report.solved: false`.
pub(super) async fn plan_goal(
    state: &AppState,
    spec: TaskSpec,
    robots: &super::robots::Resolver,
    csv: bool,
    geometry: bool,
) -> Result<Response, ApiError> {
    if csv {
        return Err(ApiError::invalid(
            "goal",
            "a goal task answers JSON only (no CSV)".to_string(),
        ));
    }
    let mut task = GoalTask::from_spec_in(&spec, &state.config.limits, robots)?;
    let (mut bound, mut reservation) =
        reserve_planned(state, &task.robot, &task.world, &mut task.planner, geometry).await?;
    let st = state.clone();
    let (body, reservation) = compute(state, move |cancel| {
        let run = sim::run_goal_with(&task, Some(cancel))?;
        let waypoints = run.report.waypoints.len();
        fit_waypoints(
            &st,
            &mut bound,
            &mut reservation,
            &task.robot,
            &task.world,
            waypoints,
            geometry,
        )?;
        let body = write_planned(&st, &bound, cancel, |w| {
            if geometry {
                super::view::write_planned_with_geometry(
                    &task.robot,
                    &task.world,
                    task.planner.collision_model,
                    &run.samples,
                    &run.report,
                    w,
                )
            } else {
                serde_json::to_writer(w, &run)
            }
        })?;
        Ok((body, reservation))
    })
    .await?;
    Ok(planned_response(body, reservation))
}

/// Limit `options.max_samples` to what a planned answer for `robot` in
/// `world` may hold and reserve its bound from the memory budget (503 busy
/// when it stays spent past the queue timeout).
pub(super) async fn reserve_planned(
    state: &AppState,
    robot: &Robot,
    world: &World,
    options: &mut PlannerOptions,
    geometry: bool,
) -> Result<(SizeBound, Reservation), ApiError> {
    let one = SizeBound::of_planned(robot, world, 1, WAYPOINTS_IN_BOUND, geometry);
    let most = one
        .max_samples(
            state.config.max_response_bytes / PLANNED_SHARE,
            state.budget.total_bytes() / PLANNED_SHARE,
        )
        .min(state.config.limits.max_samples)
        .min(MAX_PLAN_SAMPLES as u64);
    // At least a start and an end sample.
    let most = most.max(2);
    options.max_samples = options.max_samples.min(most as usize);
    let bound = SizeBound::of_planned(robot, world, most, WAYPOINTS_IN_BOUND, geometry);
    reserve_bound(state, bound).await
}

/// Grow `reservation` and `bound` to an answer whose report lists
/// `waypoints` joint vectors, when that is more than the bound counted
/// ([`WAYPOINTS_IN_BOUND`]); 503 busy when the memory budget has not the
/// difference free now.
pub(super) fn fit_waypoints(
    state: &AppState,
    bound: &mut SizeBound,
    reservation: &mut Reservation,
    robot: &Robot,
    world: &World,
    waypoints: usize,
    geometry: bool,
) -> Result<(), ApiError> {
    if waypoints as u64 <= WAYPOINTS_IN_BOUND {
        return Ok(());
    }
    let grown = SizeBound::of_planned(robot, world, bound.samples, waypoints as u64, geometry);
    if !state.budget.try_grow(reservation, grown.peak_bytes()) {
        return Err(budget_spent(state));
    }
    *bound = grown;
    Ok(())
}

/// Write a planned answer under the response cap and the cancel flag.
pub(super) fn write_planned(
    state: &AppState,
    bound: &SizeBound,
    cancel: &AtomicBool,
    write: impl FnOnce(&mut CappedWriter<'_>) -> serde_json::Result<()>,
) -> Result<Vec<u8>, ApiError> {
    let cap = state.config.max_response_bytes as usize;
    let reserve = (bound.response_bytes as usize).min(1 << 20);
    let mut w = CappedWriter::new(cap, reserve, cancel);
    let written = write(&mut w).map_err(std::io::Error::from);
    finish_capped(w, written, || {
        ApiError::invalid(
            "planner.sample_dt",
            format!(
                "the planned answer is over the service's response cap of {} MB: raise planner.sample_dt",
                cap / 1_000_000
            ),
        )
    })
}

/// The JSON response holding its reservation, shrunk to its size, until
/// it is sent.
pub(super) fn planned_response(body: Vec<u8>, mut reservation: Reservation) -> Response {
    reservation.shrink_to(body.len() as u64);
    (
        [(header::CONTENT_TYPE, "application/json")],
        axum::body::Body::new(BudgetedBody::new(body, Some(reservation))),
    )
        .into_response()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::BuiltIns;
    use crate::service::ServiceConfig;

    /// The Panda in an empty world, and a goal answer's bound reserved for
    /// it: (state, robot, world, bound, reservation).
    async fn reserved() -> (AppState, Robot, World, SizeBound, Reservation) {
        let state = AppState::new(ServiceConfig::default());
        let robot = (*crate::robot::RobotResolver::named(&BuiltIns, "panda").unwrap()).clone();
        let world = World::new(&[]).unwrap();
        let mut options = PlannerOptions::default();
        let (bound, reservation) = reserve_planned(&state, &robot, &world, &mut options, false)
            .await
            .unwrap();
        (state, robot, world, bound, reservation)
    }

    #[tokio::test]
    async fn an_answer_with_more_waypoints_than_counted_grows_its_reservation() {
        let (state, robot, world, mut bound, mut reservation) = reserved().await;
        let fit = |bound: &mut SizeBound, reservation: &mut Reservation, waypoints| {
            fit_waypoints(&state, bound, reservation, &robot, &world, waypoints, false)
        };
        let before = reservation.bytes();
        // Within the count: unchanged.
        fit(&mut bound, &mut reservation, 256).unwrap();
        assert_eq!(reservation.bytes(), before);
        // 5000 waypoints: the reservation holds the larger bound.
        fit(&mut bound, &mut reservation, 5000).unwrap();
        let want = SizeBound::of_planned(&robot, &world, bound.samples, 5000, false);
        assert_eq!(bound.peak_bytes(), want.peak_bytes());
        assert!(reservation.bytes() >= want.peak_bytes() && reservation.bytes() > before);
    }

    #[tokio::test]
    async fn a_budget_without_room_for_the_waypoints_is_503_busy() {
        let (state, robot, world, mut bound, mut reservation) = reserved().await;
        let fit = |bound: &mut SizeBound, reservation: &mut Reservation, waypoints| {
            fit_waypoints(&state, bound, reservation, &robot, &world, waypoints, false)
        };
        // Everything else of the budget taken by another request.
        let rest = state.budget.available_bytes();
        let deadline = tokio::time::Instant::now() + std::time::Duration::from_millis(50);
        let _other = state.budget.reserve(rest, deadline).await.unwrap();
        let err = fit(&mut bound, &mut reservation, 100_000).unwrap_err();
        assert_eq!(err.status.as_u16(), 503);
        assert_eq!(err.code, crate::service::ErrorCode::Busy);
    }
}
