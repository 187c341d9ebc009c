//! Integration tests: the study scenario end to end, spec validation, and
//! the CLI binary. (One test binary keeps link time down.)

use nullpath::sim::{self, SimError};
use nullpath::task::{self, Limits, Task, TaskSpec};

fn study_spec() -> TaskSpec {
    TaskSpec::from_json(task::scenario("study").unwrap()).unwrap()
}

fn spec_error(json: serde_json::Value) -> nullpath::task::SpecError {
    let text = json.to_string();
    match TaskSpec::from_json(&text) {
        Err(e) => e,
        Ok(spec) => {
            Task::from_spec(&spec, &Limits::default()).expect_err("spec should be rejected")
        }
    }
}

fn study_json() -> serde_json::Value {
    serde_json::from_str(task::scenario("study").unwrap()).unwrap()
}

#[test]
fn study_tracks_within_0_05_mm_without_collision() {
    let task = Task::from_spec(&study_spec(), &Limits::default()).unwrap();
    let out = sim::run(&task).unwrap();
    let r = &out.report;
    assert!(r.start.converged && r.start.residual_m < 1e-9);
    assert!(!r.clearance.collision);
    assert!(
        r.tracking.max_error_m <= 0.05e-3,
        "max error {} m",
        r.tracking.max_error_m
    );
    let min = r.clearance.min_m.unwrap();
    assert!(min > 0.03 && min < 0.09, "min clearance {min}");
    assert_eq!(out.samples.len(), 8001);
    assert_eq!(r.timing.steps, 80_000);
    // Samples are finite and consistent with the report.
    for s in &out.samples {
        assert!(s.q.iter().chain(&s.q_dot).all(|v| v.is_finite()));
        assert!(s.clearance.unwrap() >= min - 1e-12);
        assert!(s.error_m <= r.tracking.max_error_m + 1e-15);
    }
    // The joint ranges cover the samples.
    for (i, j) in r.joints.iter().enumerate() {
        for s in &out.samples {
            assert!(s.q[i] >= j.min_rad - 1e-12 && s.q[i] <= j.max_rad + 1e-12);
        }
    }
}

#[test]
fn numeric_gradient_run_matches_analytic_run() {
    let mut spec = study_spec();
    spec.timing.as_mut().unwrap().duration = 2.0;
    let analytic = sim::run(&Task::from_spec(&spec, &Limits::default()).unwrap()).unwrap();
    spec.control.gradient = nullpath::control::GradientMode::Numeric;
    let numeric = sim::run(&Task::from_spec(&spec, &Limits::default()).unwrap()).unwrap();
    // The runs differ only where the closest pair switches (central
    // differences straddle the switch), so compare the figures, not q.
    let (a, n) = (&analytic.report, &numeric.report);
    let (ca, cn) = (a.clearance.min_m.unwrap(), n.clearance.min_m.unwrap());
    assert!((ca - cn).abs() < 1e-5, "min clearance {ca} vs {cn}");
    assert!((a.tracking.max_error_m - n.tracking.max_error_m).abs() < 1e-7);
}

#[test]
fn bad_fields_are_named() {
    use serde_json::json;
    // (JSON pointer to set, value, field the error must name)
    let cases = [
        ("/control/dt", json!(0.0), "control.dt"),
        ("/control/dt", json!(0.5), "control.dt"),
        ("/control/dt", json!(-1.0), "control.dt"),
        ("/timing/duration", json!(0.0), "timing.duration"),
        ("/timing/duration", json!(-3.0), "timing.duration"),
        ("/timing/duration", json!(1e12), "timing.duration"),
        ("/timing/half_period", json!(0.0), "timing.half_period"),
        ("/control/k0", json!(-1.0), "control.k0"),
        ("/control/k", json!([0.1, -0.1, 0.1]), "control.k[1]"),
        ("/obstacles/1/radius", json!(0.0), "obstacles[1].radius"),
        ("/obstacles/0/height", json!(-0.8), "obstacles[0].height"),
        ("/obstacles/0/axis", json!([0, 0, 0]), "obstacles[0].axis"),
        ("/link_radius", json!(-0.01), "link_radius"),
        ("/robot", json!("ur5"), "robot"),
        ("/start/seed", json!([0, 1, 2]), "start.seed"),
        ("/control/bogus", json!(1), "control"),
        ("/surprise", json!(1), ""),
        ("/output/sample_dt", json!(0.0), "output.sample_dt"),
        ("/path/from", json!([0, 0]), "path"),
    ];
    for (pointer, value, field) in cases {
        let mut v = study_json();
        let (parent, key) = pointer.rsplit_once('/').unwrap();
        let target = if parent.is_empty() {
            &mut v
        } else {
            v.pointer_mut(parent).unwrap()
        };
        match target {
            serde_json::Value::Array(a) => a[key.parse::<usize>().unwrap()] = value,
            other => other[key] = value,
        }
        let err = spec_error(v);
        assert!(!err.is_syntax(), "{err}");
        assert!(
            err.field.starts_with(field),
            "{pointer}: expected field {field:?}, got {:?}: {}",
            err.field,
            err.message
        );
    }
    let unknown = spec_error(
        serde_json::json!({"path": {"type":"line","from":[0,0,0],"to":[1,0,0]}, "timing": {"half_period": 1, "duration": 1}, "bogus": 1}),
    );
    assert!(unknown.message.contains("bogus"), "{unknown}");
    let syntax = TaskSpec::from_json("{\"path\": ").unwrap_err();
    assert!(syntax.is_syntax());
}

#[test]
fn start_inside_obstacle_is_rejected_with_the_pair() {
    let mut v = study_json();
    // A cylinder through the forearm at the start.
    v["obstacles"][0]["center"] = serde_json::json!([0.45, 0.0, 0.4]);
    let spec = TaskSpec::from_json(&v.to_string()).unwrap();
    let task = Task::from_spec(&spec, &Limits::default()).unwrap();
    match sim::run(&task) {
        Err(SimError::StartInCollision {
            obstacle,
            distance_m,
            ..
        }) => {
            assert_eq!(obstacle, "cylinder_left");
            assert!(distance_m < 0.0);
        }
        other => panic!("expected StartInCollision, got {other:?}"),
    }
}

#[test]
fn unreachable_path_start_is_an_ik_failure() {
    let mut v = study_json();
    v["path"]["from"] = serde_json::json!([2.0, -0.2, 0.2]);
    v["path"]["to"] = serde_json::json!([2.0, 0.2, 0.2]);
    let spec = TaskSpec::from_json(&v.to_string()).unwrap();
    let task = Task::from_spec(&spec, &Limits::default()).unwrap();
    let err = sim::run(&task).unwrap_err();
    assert!(matches!(err, SimError::IkFailed { .. }), "{err:?}");
    assert_eq!(err.field(), "start");
}

#[test]
fn path_leaving_the_workspace_reports_tracking_error_not_nan() {
    let mut v = study_json();
    // Start reachable, end 3 m away: the arm stretches and lags behind.
    v["path"]["to"] = serde_json::json!([0.617, 3.0, 0.199]);
    v["timing"]["t_start"] = 0.0.into();
    v["timing"]["duration"] = 20.0.into();
    v["control"]["damping"] = 0.05.into();
    v["obstacles"] = serde_json::json!([]);
    let spec = TaskSpec::from_json(&v.to_string()).unwrap();
    let task = Task::from_spec(&spec, &Limits::default()).unwrap();
    let out = sim::run(&task).unwrap();
    assert!(out.report.tracking.max_error_m > 1.0);
    assert!(out
        .samples
        .iter()
        .all(|s| s.q.iter().all(|x| x.is_finite())));
}

#[test]
fn cli_run_json_has_the_contract_fields() {
    let exe = env!("CARGO_BIN_EXE_nullpath");
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let mut v = study_json();
    v["timing"]["duration"] = 1.0.into();
    let file = dir.join("short.json");
    std::fs::write(&file, v.to_string()).unwrap();
    let out = std::process::Command::new(exe)
        .args(["run", "--json"])
        .arg(&file)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let r = &json["report"];
    for key in [
        &r["tracking"]["max_error_m"],
        &r["tracking"]["mean_error_m"],
        &r["clearance"]["min_m"],
        &r["timing"]["us_per_step"],
    ] {
        assert!(key.is_f64(), "{key}");
    }
    assert_eq!(r["clearance"]["collision"], false);
    assert_eq!(json["samples"].as_array().unwrap().len(), 101);

    // A bad file names the field and exits non-zero.
    v["control"]["dt"] = (-1.0).into();
    std::fs::write(&file, v.to_string()).unwrap();
    let out = std::process::Command::new(exe)
        .arg("run")
        .arg(&file)
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("control.dt"));
}

#[path = "it/common.rs"]
mod common;

#[path = "it/router.rs"]
mod router;

#[path = "it/props.rs"]
mod props;

#[path = "it/results.rs"]
mod results;

#[path = "it/alloc.rs"]
mod alloc;

#[path = "it/modes.rs"]
mod modes;

#[path = "it/robust.rs"]
mod robust;

#[path = "it/hostile.rs"]
mod hostile;

#[path = "it/robots.rs"]
mod robots;

#[path = "it/contract.rs"]
mod contract;
#[path = "it/goal.rs"]
mod goal;
#[path = "it/moveit.rs"]
mod moveit;
#[path = "it/paths.rs"]
mod paths;
#[path = "it/pose.rs"]
mod pose;
#[path = "it/retime.rs"]
mod retime;
#[path = "it/shapes.rs"]
mod shapes;
