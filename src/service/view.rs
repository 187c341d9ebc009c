//! The browser viewer: the page and script embedded from `web/dist` (built by
//! `cd web && npm ci && npm run build`; the Rust build needs no Node), and the
//! per-sample geometry that `POST /v1/plan?include=geometry` adds for it.

use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::ApiError;
use crate::control::ClearanceEval;
use crate::geometry::World;
use crate::plan::PlanSample;
use crate::robot::Robot;
use crate::sim::{PairName, RunOutput, Sample};
use crate::task::Task;

const INDEX_HTML: &str = include_str!("../../web/dist/index.html");
const APP_JS: &str = include_str!("../../web/dist/app.js");

/// `GET /`: the viewer page.
pub(super) async fn index() -> Response {
    (
        StatusCode::OK,
        [
            (header::CONTENT_TYPE, "text/html; charset=utf-8"),
            (header::CACHE_CONTROL, "no-cache"),
        ],
        INDEX_HTML,
    )
        .into_response()
}

/// `GET /assets/app.js`: the viewer's bundled script (three.js included).
pub(super) async fn app_js() -> Response {
    (
        StatusCode::OK,
        [
            (
                header::CONTENT_TYPE,
                "application/javascript; charset=utf-8",
            ),
            (header::CACHE_CONTROL, "no-cache"),
        ],
        APP_JS,
    )
        .into_response()
}

/// Whether `include` (the query parameter) asks for `geometry`: absent or
/// empty is no, `geometry` is yes, anything else is a 422 on field
/// `include` (the OpenAPI document states the same two values).
pub(super) fn wants_geometry(include: Option<&str>) -> Result<bool, ApiError> {
    match include.unwrap_or("") {
        "" => Ok(false),
        "geometry" => Ok(true),
        other => Err(ApiError::invalid(
            "include",
            format!(
                "unknown include '{}' (known: geometry)",
                other.chars().take(64).collect::<String>()
            ),
        )),
    }
}

/// Rounded to 1 um: exact for drawing, and a third of the JSON.
fn um(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

fn v3(v: &crate::math::Vec3) -> [f64; 3] {
    [um(v.x), um(v.y), um(v.z)]
}

/// The closest pair's witnesses and normal, rounded to 1 um.
#[derive(Serialize)]
struct ClosestPoints {
    point_on_link: [f64; 3],
    point_on_obstacle: [f64; 3],
    normal: [f64; 3],
}

/// The world endpoints of each capsule's axis at the last update, rounded.
fn segments(eval: &ClearanceEval) -> Vec<[f64; 6]> {
    eval.segments_w
        .iter()
        .map(|(a, b)| {
            let (a, b) = (v3(a), v3(b));
            [a[0], a[1], a[2], b[0], b[1], b[2]]
        })
        .collect()
}

fn witnesses(p: &crate::geometry::Proximity) -> ClosestPoints {
    ClosestPoints {
        point_on_link: v3(&p.point_on_link),
        point_on_obstacle: v3(&p.point_on_obstacle),
        normal: v3(&p.normal),
    }
}

/// One sample with its geometry.
#[derive(Serialize)]
struct GeometrySample<'a> {
    #[serde(flatten)]
    sample: &'a Sample,
    segments: Vec<[f64; 6]>,
    closest_points: Option<ClosestPoints>,
    #[serde(skip_serializing_if = "Option::is_none")]
    obstacle_offsets: Option<Vec<[f64; 3]>>,
}

/// The samples with their geometry, computed one sample at a time while
/// they are written (nothing but the output buffer grows with the run).
struct GeometrySamples<'a> {
    task: &'a Task,
    out: &'a RunOutput,
}

impl Serialize for GeometrySamples<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let task = self.task;
        let robot = &task.robot;
        let mut moving_world = task.world.is_moving().then(|| task.world.clone());
        let mut eval = ClearanceEval::new(robot);
        serializer.collect_seq(self.out.samples.iter().map(|s| {
            eval.update(robot, &s.q);
            if let Some(w) = moving_world.as_mut() {
                w.set_time(s.t);
            }
            let world = moving_world.as_ref().unwrap_or(&task.world);
            let segments = segments(&eval);
            let closest_points = eval.closest(world, None).map(|c| witnesses(&c.proximity));
            let obstacle_offsets = moving_world.is_some().then(|| {
                (0..world.len())
                    .map(|i| v3(&world.motion(crate::geometry::ObstacleId(i)).offset(s.t)))
                    .collect()
            });
            GeometrySample {
                sample: s,
                segments,
                closest_points,
                obstacle_offsets,
            }
        }))
    }
}

#[derive(Serialize)]
struct GeometryDoc<'a> {
    samples: GeometrySamples<'a>,
    report: &'a crate::sim::Report,
}

/// Write the run as JSON with, in each sample: `segments`, the world
/// endpoints `[ax, ay, az, bx, by, bz]` [m] of each link capsule's axis in
/// `report.links` order; `closest_points`, the closest pair's
/// `point_on_link`, `point_on_obstacle` and `normal` (null without
/// obstacles); and with moving obstacles `obstacle_offsets`, each
/// obstacle's displacement from its spec position [m]. Streamed into `w`:
/// a writer that stops (cap, cancellation) stops the computation too.
pub(super) fn write_with_geometry(
    task: &Task,
    out: &RunOutput,
    w: &mut impl std::io::Write,
) -> serde_json::Result<()> {
    serde_json::to_writer(
        w,
        &GeometryDoc {
            samples: GeometrySamples { task, out },
            report: &out.report,
        },
    )
}

/// One sample of a planned motion with what the viewer draws: the tip
/// position `p` [m], the clearance [m] and closest pair (link-obstacle or
/// link-link), the capsule segments and the closest pair's witnesses.
#[derive(Serialize)]
struct PlannedGeometrySample<'a> {
    #[serde(flatten)]
    sample: &'a PlanSample,
    p: [f64; 3],
    clearance: Option<f64>,
    closest: Option<PairName>,
    segments: Vec<[f64; 6]>,
    closest_points: Option<ClosestPoints>,
}

/// A planned motion's samples with their geometry, computed while written.
struct PlannedGeometrySamples<'a> {
    robot: &'a Robot,
    world: &'a World,
    samples: &'a [PlanSample],
    model: crate::collision::CollisionModel,
}

impl Serialize for PlannedGeometrySamples<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (robot, world) = (self.robot, self.world);
        let mut eval = ClearanceEval::new(robot);
        // The planner's geometry: the links' solids where the robot has them.
        let mut exact = crate::collision::SolidDistances::for_model(robot, world, self.model);
        serializer.collect_seq(self.samples.iter().map(|s| {
            eval.update(robot, &s.q);
            let tip = eval
                .poses_w
                .last()
                .map_or([0.0; 3], |pose| v3(&pose.translation.vector));
            let pair = eval.closest_real(robot, world, exact.as_mut());
            PlannedGeometrySample {
                sample: s,
                p: tip,
                clearance: pair.as_ref().map(|c| c.proximity.distance),
                closest: pair
                    .as_ref()
                    .map(|c| crate::sim::pair_name(robot, world, c.capsule, c.other)),
                segments: segments(&eval),
                closest_points: pair.as_ref().map(|c| witnesses(&c.proximity)),
            }
        }))
    }
}

#[derive(Serialize)]
struct PlannedGeometryDoc<'a, R: Serialize> {
    samples: PlannedGeometrySamples<'a>,
    report: &'a R,
}

/// Write a planned motion as JSON `{"samples", "report"}` with, in each
/// sample, `p` (the tip position [m]), `clearance` [m] and `closest` (the
/// closest pair, link-obstacle or link-link), `segments` (capsule axis
/// endpoints [m] in `report.links` order) and `closest_points`.
pub(super) fn write_planned_with_geometry<R: Serialize>(
    robot: &Robot,
    world: &World,
    model: crate::collision::CollisionModel,
    samples: &[PlanSample],
    report: &R,
    w: &mut impl std::io::Write,
) -> serde_json::Result<()> {
    serde_json::to_writer(
        w,
        &PlannedGeometryDoc {
            samples: PlannedGeometrySamples {
                robot,
                world,
                samples,
                model,
            },
            report,
        },
    )
}
