//! The browser viewer: the page and script embedded from `web/dist` (built by
//! `cd web && npm ci && npm run build`; the Rust build needs no Node), and the
//! per-sample geometry that `POST /v1/plan?include=geometry` adds for it.

use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};
use serde_json::{json, Value};

use super::ApiError;
use crate::control::ClearanceEval;
use crate::sim::RunOutput;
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

/// Whether the query string asks for `include=geometry` (comma-separated
/// values; any other value is a 422 on field `include`).
pub(super) fn wants_geometry(query: Option<&str>) -> Result<bool, ApiError> {
    let mut geometry = false;
    for pair in query.unwrap_or("").split('&') {
        let Some(("include", values)) = pair.split_once('=') else {
            continue;
        };
        for v in values.replace("%2C", ",").replace("%2c", ",").split(',') {
            match v {
                "geometry" => geometry = true,
                "" => {}
                other => {
                    return Err(ApiError::invalid(
                        "include",
                        format!("unknown include '{other}' (known: geometry)"),
                    ))
                }
            }
        }
    }
    Ok(geometry)
}

/// Rounded to 1 um: exact for drawing, and a third of the JSON.
fn um(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

fn v3(v: &crate::math::Vec3) -> [f64; 3] {
    [um(v.x), um(v.y), um(v.z)]
}

/// The run as JSON with, in each sample: `segments`, the world endpoints
/// `[ax, ay, az, bx, by, bz]` [m] of each link capsule's axis in
/// `report.links` order; `closest_points`, the closest pair's
/// `point_on_link`, `point_on_obstacle` and `normal` (null without
/// obstacles); and with moving obstacles `obstacle_offsets`, each
/// obstacle's displacement from its spec position [m].
pub(super) fn with_geometry(task: &Task, out: &RunOutput) -> serde_json::Result<Value> {
    let mut doc = serde_json::to_value(out)?;
    let robot = &task.robot;
    let mut moving_world = task.world.is_moving().then(|| task.world.clone());
    let mut eval = ClearanceEval::new(robot);
    let Some(samples) = doc.get_mut("samples").and_then(Value::as_array_mut) else {
        return Ok(doc);
    };
    for (v, s) in samples.iter_mut().zip(&out.samples) {
        eval.update(robot, &s.q);
        if let Some(w) = moving_world.as_mut() {
            w.set_time(s.t);
        }
        let world = moving_world.as_ref().unwrap_or(&task.world);
        let segments: Vec<[f64; 6]> = eval
            .segments_w
            .iter()
            .map(|(a, b)| {
                let (a, b) = (v3(a), v3(b));
                [a[0], a[1], a[2], b[0], b[1], b[2]]
            })
            .collect();
        let closest = eval.closest(world, None).map(|c| {
            json!({
                "point_on_link": v3(&c.proximity.point_on_link),
                "point_on_obstacle": v3(&c.proximity.point_on_obstacle),
                "normal": v3(&c.proximity.normal),
            })
        });
        let Some(obj) = v.as_object_mut() else {
            continue;
        };
        obj.insert("segments".into(), json!(segments));
        obj.insert("closest_points".into(), json!(closest));
        if moving_world.is_some() {
            let offsets: Vec<[f64; 3]> = (0..world.len())
                .map(|i| v3(&world.motion(crate::geometry::ObstacleId(i)).offset(s.t)))
                .collect();
            obj.insert("obstacle_offsets".into(), json!(offsets));
        }
    }
    Ok(doc)
}
