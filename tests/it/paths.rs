//! Paths and time laws (issue 13): the panda_arc scenario's acceptance
//! figures, short runs on every new path kind and time law, and bad path
//! and timing input naming its field (library and HTTP).

use axum::body::Body;
use axum::http::{header, Request, StatusCode};
use http_body_util::BodyExt;
use serde_json::{json, Value};
use tower::ServiceExt;

use nullpath::service::{app, AppState, ServiceConfig};
use nullpath::sim::{self, RunOutput};
use nullpath::task::spec::PathSpec;
use nullpath::task::{self, Limits, Task, TaskSpec};

fn scenario(name: &str) -> Value {
    serde_json::from_str(task::scenario(name).unwrap()).unwrap()
}

fn run(v: &Value) -> RunOutput {
    let spec = TaskSpec::from_json(&v.to_string()).unwrap();
    sim::run(&Task::from_spec(&spec, &Limits::default()).unwrap()).unwrap()
}

/// panda_arc: the Panda's flange on a half circle around a post with a
/// fixed downward orientation; no collision, small tracking errors, the
/// desired point on the circle throughout, at rest at the arc's end.
#[test]
fn panda_arc_follows_the_arc_without_collision() {
    let out = run(&scenario("panda_arc"));
    let r = &out.report;
    let o = r.tracking.orientation.as_ref().expect("a pose task");
    eprintln!(
        "panda_arc: max position error {:.3e} m, max orientation error {:.3e} rad, min clearance {:?} m ({:?})",
        r.tracking.max_error_m, o.max_error_rad, r.clearance.min_m, r.clearance.min_pair
    );
    assert!(r.start.converged);
    assert!(!r.clearance.collision);
    assert!(
        r.tracking.max_error_m <= 0.05e-3,
        "{}",
        r.tracking.max_error_m
    );
    assert!(o.max_error_rad <= 1e-4, "{}", o.max_error_rad);
    assert!(r.clearance.min_m.unwrap() > 0.01, "{:?}", r.clearance.min_m);
    let center = [0.45, 0.0, 0.4];
    for s in &out.samples {
        let d: Vec<f64> = (0..3).map(|i| s.p_desired[i] - center[i]).collect();
        let radius = (d[0] * d[0] + d[1] * d[1]).sqrt();
        assert!(
            (radius - 0.15).abs() < 1e-12 && d[2].abs() < 1e-12,
            "{}",
            s.t
        );
    }
    let last = out.samples.last().unwrap();
    let end = [0.45, 0.15, 0.4];
    for (i, e) in end.iter().enumerate() {
        assert!((last.p_desired[i] - e).abs() < 1e-12);
        assert!(last.p_desired_dot[i] == 0.0 && (last.p[i] - e).abs() < 1e-5);
    }
}

/// The study's robot and cylinders on a new path and time law, 1 ms steps.
fn study_with(path: Value, timing: Value) -> Value {
    let mut v = scenario("study");
    v["path"] = path;
    v["timing"] = timing;
    v["control"]["k"] = json!(10.0);
    v
}

/// Desired velocity and acceleration of the samples against central
/// differences of the desired position and velocity (10 ms apart), leaving
/// out the steps across which the acceleration jumps: the trapezoid's
/// switching times and the blends' joins.
fn desired_is_consistent(task: &Task, out: &RunOutput) -> (f64, f64) {
    use nullpath::trajectory::{Path, TimeLaw};
    let switches: Vec<f64> = match task.trajectory.law {
        TimeLaw::Trapezoidal(l) => {
            vec![
                0.0,
                l.accel_time(),
                l.duration() - l.accel_time(),
                l.duration(),
            ]
        }
        _ => vec![],
    };
    let joins = match &task.trajectory.path {
        Path::Blended(b) => b.joins(),
        _ => vec![],
    };
    let s_at = |t: f64| task.trajectory.law.eval(task.t_start + t).0;
    let (mut ev, mut ea) = (0.0f64, 0.0f64);
    for w in out.samples.windows(3) {
        let (a, b, c) = (&w[0], &w[1], &w[2]);
        let (sa, sc) = (s_at(a.t), s_at(c.t));
        let across = |list: &[f64], lo: f64, hi: f64| list.iter().any(|x| *x >= lo && *x <= hi);
        if across(&switches, a.t + task.t_start, c.t + task.t_start) || across(&joins, sa, sc) {
            continue;
        }
        let h = c.t - a.t;
        for i in 0..3 {
            ev = ev.max(((c.p_desired[i] - a.p_desired[i]) / h - b.p_desired_dot[i]).abs());
            ea =
                ea.max(((c.p_desired_dot[i] - a.p_desired_dot[i]) / h - b.p_desired_ddot[i]).abs());
        }
    }
    (ev, ea)
}

#[test]
fn new_paths_and_time_laws_run_and_track() {
    let pts = json!([
        [0.617, -0.15, 0.199],
        [0.55, 0.0, 0.25],
        [0.617, 0.15, 0.199],
        [0.617, 0.15, 0.3]
    ]);
    let cases = [
        (
            "blended + trapezoidal limits",
            json!({"type": "polyline", "points": pts, "blend_radius": 0.03}),
            json!({"law": "trapezoidal", "max_velocity": 0.1, "max_acceleration": 0.2, "duration": 5.0}),
        ),
        (
            "spline + quintic",
            json!({"type": "spline", "points": pts}),
            json!({"law": "quintic", "stroke_time": 5.0, "duration": 5.5}),
        ),
        (
            "arc through + trapezoidal cruise",
            json!({"type": "arc", "through": [[0.617, -0.1, 0.199], [0.55, 0.0, 0.199], [0.617, 0.1, 0.199]]}),
            json!({"law": "trapezoidal", "cruise_fraction": 0.5, "stroke_time": 3.0, "duration": 3.5}),
        ),
    ];
    for (name, path, timing) in cases {
        let v = study_with(path, timing);
        let spec = TaskSpec::from_json(&v.to_string()).unwrap();
        let task = Task::from_spec(&spec, &Limits::default()).unwrap();
        let out = sim::run(&task).unwrap();
        let r = &out.report;
        let (ev, ea) = desired_is_consistent(&task, &out);
        let peak = out
            .samples
            .iter()
            .map(|s| s.p_desired_dot.iter().map(|x| x * x).sum::<f64>().sqrt())
            .fold(0.0, f64::max);
        eprintln!(
            "{name}: max error {:.3e} m, min clearance {:?} m, peak speed {peak:.4} m/s, fd {ev:.1e} {ea:.1e}",
            r.tracking.max_error_m, r.clearance.min_m
        );
        assert!(!r.clearance.collision, "{name}");
        assert!(
            r.tracking.max_error_m <= 0.05e-3,
            "{name}: {}",
            r.tracking.max_error_m
        );
        assert!(ev < 1e-4 && ea < 2e-2, "{name}: {ev} {ea}");
        // One stroke: at rest at the path's end.
        let last = out.samples.last().unwrap();
        assert!(last.p_desired_dot.iter().all(|x| *x == 0.0), "{name}");
        if name.starts_with("blended") {
            // The speed limit along the path is met and reached.
            assert!(peak <= 0.1 * (1.0 + 1e-12) && peak > 0.0999, "{peak}");
        }
    }
}

/// The spec error of `v` (parse or validation).
fn field_of(v: &Value) -> String {
    match TaskSpec::from_json(&v.to_string()) {
        Err(e) => e.field,
        Ok(spec) => {
            Task::from_spec(&spec, &Limits::default())
                .unwrap_err()
                .field
        }
    }
}

fn bad_inputs() -> Vec<(Value, &'static str)> {
    let arc = json!({"type": "arc", "center": [0.5, 0.0, 0.3], "start": [0.5, -0.1, 0.3], "normal": [0, 0, 1], "angle": 1.0});
    let with = |key: &str, value: Value| {
        let mut a = arc.clone();
        a[key] = value;
        a
    };
    let p = |path: Value| study_with(path, json!({"half_period": 10.0, "duration": 1.0}));
    let t = |timing: Value| study_with(scenario("study")["path"].clone(), timing);
    vec![
        (p(with("angle", json!(0.0))), "path.angle"),
        (p(with("angle", json!(7.0))), "path.angle"),
        (p(with("start", json!([0.5, 0.0, 0.3]))), "path.start"),
        (p(with("start", json!([0.5, -0.1, 0.35]))), "path.start"),
        (p(with("normal", json!([0, 0, 0]))), "path.normal"),
        (p(with("center", json!([1e300, 0, 0]))), "path.center"),
        (
            p(json!({"type": "arc", "start": [0.5, 0.0, 0.3], "normal": [0, 0, 1], "angle": 1.0})),
            "path.center",
        ),
        (
            p(
                json!({"type": "arc", "center": [0.5, 0.0, 0.3], "start": [0.5, -0.1, 0.3], "normal": [0, 0, 1]}),
            ),
            "path.angle",
        ),
        (
            p(json!({"type": "arc", "through": [[0.5, 0, 0.3], [0.6, 0, 0.3], [0.7, 0, 0.3]]})),
            "path.through",
        ),
        (
            p(json!({"type": "arc", "through": [[0.5, 0, 0.3], [0.5, 0, 0.3], [0.7, 0.1, 0.3]]})),
            "path.through",
        ),
        (
            p(json!({"type": "arc", "through": [[0.5, 0, 0.3], [0.6, 0, 0.3]]})),
            "path.through",
        ),
        (
            p(
                json!({"type": "arc", "through": [[0.5, 0, 0.3], [0.6, 0.1, 0.3], [0.7, 0, 0.3]], "angle": 1.0}),
            ),
            "path.angle",
        ),
        (
            p(json!({"type": "spline", "points": [[0.5, 0, 0.3], [0.6, 0, 0.3], [0.6, 0, 0.3]]})),
            "path.points[2]",
        ),
        (
            p(json!({"type": "spline", "points": [[0.5, 0, 0.3]]})),
            "path.points",
        ),
        (
            p(
                json!({"type": "polyline", "points": [[0.5, 0, 0.3], [0.6, 0, 0.3], [0.6, 0.1, 0.3]], "blend_radius": 0.06}),
            ),
            "path.blend_radius",
        ),
        (
            p(
                json!({"type": "polyline", "points": [[0.5, 0, 0.3], [0.6, 0, 0.3], [0.6, 0.1, 0.3]], "blend_radius": -1.0}),
            ),
            "path.blend_radius",
        ),
        (
            p(
                json!({"type": "polyline", "points": [[0.5, 0, 0.3], [0.5, 0, 0.3], [0.6, 0.1, 0.3]], "blend_radius": 0.01}),
            ),
            "path.points[1]",
        ),
        (
            p(json!({"type": "spline", "points": [[0.5, 0, 0.3], [0.6, "x", 0.3]]})),
            "path.points[1][1]",
        ),
        (t(json!({"duration": 1.0})), "timing.half_period"),
        (
            t(json!({"law": "quintic", "half_period": 1.0, "duration": 1.0})),
            "timing.half_period",
        ),
        (
            t(json!({"law": "quintic", "stroke_time": 0.0, "duration": 1.0})),
            "timing.stroke_time",
        ),
        (
            t(
                json!({"law": "quintic_periodic", "half_period": 1.0, "cruise_fraction": 0.5, "duration": 1.0}),
            ),
            "timing.cruise_fraction",
        ),
        (
            t(json!({"law": "trapezoidal", "duration": 1.0})),
            "timing.cruise_fraction",
        ),
        (
            t(json!({"law": "trapezoidal", "cruise_fraction": 1.0, "duration": 1.0})),
            "timing.cruise_fraction",
        ),
        (
            t(
                json!({"law": "trapezoidal", "cruise_fraction": 0.5, "max_velocity": 1.0, "duration": 1.0}),
            ),
            "timing.cruise_fraction",
        ),
        (
            t(
                json!({"law": "trapezoidal", "max_velocity": 0.0, "max_acceleration": 1.0, "duration": 1.0}),
            ),
            "timing.max_velocity",
        ),
        (
            t(
                json!({"law": "trapezoidal", "max_velocity": 1.0, "max_acceleration": 0.0, "duration": 1.0}),
            ),
            "timing.max_acceleration",
        ),
        (
            t(json!({"law": "trapezoidal", "max_velocity": 1.0, "duration": 1.0})),
            "timing.max_acceleration",
        ),
        (
            t(
                json!({"law": "trapezoidal", "max_velocity": 1e-12, "max_acceleration": 1.0, "duration": 1.0}),
            ),
            "timing.max_velocity",
        ),
        (
            t(json!({"law": "bang_bang", "half_period": 1.0, "duration": 1.0})),
            "timing.law",
        ),
    ]
}

#[test]
fn bad_paths_and_timing_name_the_field() {
    for (v, field) in bad_inputs() {
        assert_eq!(field_of(&v), field, "{}", v["path"]);
    }
}

/// The spec's path, set (one place to change if `path` becomes optional).
fn set_path(s: &mut TaskSpec, path: PathSpec) {
    s.path = Some(path);
}

/// The spec's timing (one place to change if `timing` becomes optional).
fn timing(s: &mut TaskSpec) -> &mut task::spec::TimingSpec {
    s.timing.as_mut().expect("a path task has a timing")
}

/// NaN cannot be written in JSON; a spec built in code can hold it, and a
/// tool frame or quaternion can be off: each is an error naming its field.
#[test]
fn nan_and_non_unit_input_name_the_field() {
    let base = TaskSpec::from_json(&scenario("pose_study").to_string()).unwrap();
    let check = |edit: &dyn Fn(&mut TaskSpec), field: &str| {
        let mut spec = base.clone();
        edit(&mut spec);
        let e = Task::from_spec(&spec, &Limits::default()).unwrap_err();
        assert_eq!(e.field, field, "{e}");
    };
    let nan = f64::NAN;
    check(
        &|s| {
            set_path(
                s,
                PathSpec::Line {
                    from: [nan, 0.0, 0.0],
                    to: [0.5, 0.0, 0.3],
                },
            )
        },
        "path.from",
    );
    check(
        &|s| {
            set_path(
                s,
                PathSpec::Arc {
                    center: Some([0.5, 0.0, 0.3]),
                    start: Some([0.5, -0.1, 0.3]),
                    normal: Some([0.0, 0.0, 1.0]),
                    angle: Some(nan),
                    through: None,
                },
            )
        },
        "path.angle",
    );
    check(
        &|s| {
            set_path(
                s,
                PathSpec::Arc {
                    center: None,
                    start: None,
                    normal: None,
                    angle: None,
                    through: Some(vec![[0.5, 0.0, 0.3], [0.6, nan, 0.3], [0.7, 0.0, 0.3]]),
                },
            )
        },
        "path.through[1]",
    );
    check(
        &|s| {
            set_path(
                s,
                PathSpec::Spline {
                    points: vec![[0.5, 0.0, 0.3], [0.6, 0.0, nan]],
                },
            )
        },
        "path.points[1]",
    );
    check(
        &|s| {
            set_path(
                s,
                PathSpec::Polyline {
                    points: vec![[0.5, 0.0, 0.3], [0.6, 0.0, 0.3], [0.6, 0.1, 0.3]],
                    blend_radius: Some(nan),
                },
            )
        },
        "path.blend_radius",
    );
    check(&|s| timing(s).half_period = Some(nan), "timing.half_period");
    check(
        &|s| {
            timing(s).law = task::spec::TimeLawKind::Trapezoidal;
            timing(s).half_period = None;
            timing(s).cruise_fraction = Some(nan);
        },
        "timing.cruise_fraction",
    );
    check(
        &|s| {
            timing(s).law = task::spec::TimeLawKind::Quintic;
            timing(s).half_period = None;
            timing(s).stroke_time = Some(nan);
        },
        "timing.stroke_time",
    );
    check(
        &|s| {
            s.task.as_mut().unwrap().tool = Some(task::tool::FrameSpec {
                xyz: [0.0, nan, 0.1],
                rpy: None,
                quaternion: None,
            })
        },
        "task.tool.xyz",
    );
    check(
        &|s| {
            s.task.as_mut().unwrap().tool = Some(task::tool::FrameSpec {
                xyz: [0.0, 0.0, 0.1],
                rpy: Some([nan, 0.0, 0.0]),
                quaternion: None,
            })
        },
        "task.tool.rpy",
    );
    check(
        &|s| {
            s.task.as_mut().unwrap().tool = Some(task::tool::FrameSpec {
                xyz: [0.0, 0.0, 0.1],
                rpy: None,
                quaternion: Some([0.0, 0.0, 0.0, 1.5]),
            })
        },
        "task.tool.quaternion",
    );
    check(
        &|s| {
            s.task.as_mut().unwrap().orientation[0] = task::tool::OrientationKeySpec {
                s: None,
                rpy: None,
                quaternion: Some([nan, 0.0, 0.0, 1.0]),
            }
        },
        "task.orientation[0].quaternion",
    );
}

/// Over HTTP each is a 422 naming the field (a JSON syntax error is 400).
#[tokio::test]
async fn bad_paths_are_422_naming_the_field_over_http() {
    let state = AppState::new(ServiceConfig::default());
    for (v, field) in bad_inputs().into_iter().step_by(3) {
        let req = Request::post("/v1/plan")
            .header(header::CONTENT_TYPE, "application/json")
            .body(Body::from(v.to_string()))
            .unwrap();
        let resp = app(state.clone()).oneshot(req).await.unwrap();
        let status = resp.status();
        let bytes = resp.into_body().collect().await.unwrap().to_bytes();
        let body: Value = serde_json::from_slice(&bytes).unwrap();
        assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
        assert_eq!(body["error"]["field"], field, "{body}");
    }
}

/// The new path kinds and timing fields are in the OpenAPI document, with
/// their units.
#[tokio::test]
async fn openapi_describes_the_paths_and_time_laws_with_units() {
    let state = AppState::new(ServiceConfig::default());
    let req = Request::get("/openapi.json").body(Body::empty()).unwrap();
    let resp = app(state).oneshot(req).await.unwrap();
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    let doc: Value = serde_json::from_slice(&bytes).unwrap();
    let schemas = &doc["components"]["schemas"];
    let variants = schemas["PathSpec"]["oneOf"]
        .as_array()
        .expect("PathSpec oneOf");
    let variant = |kind: &str| {
        variants
            .iter()
            .find(|v| v["properties"]["type"]["enum"][0] == kind)
            .unwrap_or_else(|| panic!("no {kind} variant: {}", schemas["PathSpec"]))
    };
    let describes = |v: &Value, field: &str, unit: &str| {
        let d = v["properties"][field]["description"].as_str().unwrap_or("");
        assert!(d.contains(unit), "{field}: {d:?} lacks {unit}");
    };
    let arc = variant("arc");
    for (field, unit) in [
        ("center", "[m]"),
        ("start", "[m]"),
        ("angle", "[rad]"),
        ("through", "[m]"),
    ] {
        describes(arc, field, unit);
    }
    describes(variant("polyline"), "blend_radius", "[m]");
    describes(variant("spline"), "points", "[m]");
    let timing = &schemas["TimingSpec"];
    for (field, unit) in [
        ("half_period", "[s]"),
        ("stroke_time", "[s]"),
        ("max_velocity", "[m/s]"),
        ("max_acceleration", "[m/s^2]"),
        ("cruise_fraction", "[0, 1)"),
    ] {
        describes(timing, field, unit);
    }
    let required = timing["required"].as_array().unwrap();
    assert!(!required.contains(&json!("half_period")), "{timing}");
    let laws = doc.to_string();
    for name in ["quintic_periodic", "\"quintic\"", "trapezoidal"] {
        assert!(laws.contains(name), "{name} not in the document");
    }
}
