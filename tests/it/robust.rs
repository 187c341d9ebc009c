//! Numerical robustness: singular configurations, paths leaving the
//! workspace, starts inside obstacles (library and CLI), obstacles on the
//! path, dt at its extremes, and no NaN ever reaching the output.

use serde_json::{json, Value};

use nullpath::math::{Jac3, Vec3};
use nullpath::robot;
use nullpath::service::ApiError;
use nullpath::sim::{self, RunOutput, SimError};
use nullpath::task::{self, Limits, Task, TaskSpec};

fn study() -> Value {
    serde_json::from_str(task::scenario("study").unwrap()).unwrap()
}

fn task(v: &Value) -> Task {
    Task::from_spec(
        &TaskSpec::from_json(&v.to_string()).unwrap(),
        &Limits::default(),
    )
    .unwrap()
}

fn assert_finite(out: &RunOutput) {
    for s in &out.samples {
        let all = [s.t, s.error_m]
            .iter()
            .chain(&s.q)
            .chain(&s.q_dot)
            .chain(&s.p)
            .chain(&s.p_dot)
            .chain(&s.error)
            .all(|v| v.is_finite());
        assert!(all && s.clearance.is_none_or(f64::is_finite), "{s:?}");
    }
    let t = &out.report.tracking;
    assert!([t.max_error_m, t.mean_error_m, t.rms_error_m]
        .iter()
        .all(|v| v.is_finite()));
}

/// Smallest singular value of the end-effector position Jacobian at q.
fn sigma_min(q: &[f64]) -> f64 {
    let robot = robot::embedded("xarm7").unwrap();
    let poses = robot.forward_kinematics(q).unwrap();
    let mut jac = Jac3::zeros(7);
    robot.ee_jacobian_into(&poses, &mut jac);
    (&jac * jac.transpose())
        .symmetric_eigenvalues()
        .min()
        .max(0.0)
        .sqrt()
}

/// The arm stretched to its largest reach from the shoulder (the common
/// point of axes 1-3 at z = 0.267 m), found by maximising the reach over
/// q4..q6: there the flange cannot move away from the shoulder, so J has
/// rank 2. (q = 0 is not singular: the arm is folded, sigma_min = 0.135 m.)
const STRETCHED: [f64; 7] = [
    0.0,
    0.3,
    0.0,
    2.7417633056873467,
    0.0,
    0.44207191467285156,
    0.1,
];

/// A line from the flange at `q` straight away from the shoulder.
fn outward_spec(q: &[f64], length: f64, damping: f64) -> Value {
    let robot = robot::embedded("xarm7").unwrap();
    let ee = robot.ee_position(&robot.forward_kinematics(q).unwrap());
    let dir = (ee - Vec3::new(0.0, 0.0, 0.267)).normalize();
    let to = ee + dir * length;
    json!({
        "start": {"q": q},
        "path": {"type": "line", "from": [ee.x, ee.y, ee.z], "to": [to.x, to.y, to.z]},
        "timing": {"half_period": 2.0, "t_start": 0.0, "duration": 2.0},
        "control": {"damping": damping},
    })
}

#[test]
fn stretched_arm_is_singular_and_never_gives_nan() {
    assert!(sigma_min(&STRETCHED) < 1e-7, "{}", sigma_min(&STRETCHED));
    assert!(sigma_min(&[0.0; 7]) > 0.1);
    assert!(sigma_min(&robot::xarm7_ready_pose()) > 0.05);
    // Undamped: either a clean error naming the time, or finite output.
    match sim::run(&task(&outward_spec(&STRETCHED, 0.1, 0.0))) {
        Ok(out) => assert_finite(&out),
        Err(SimError::Controller { t_s, .. } | SimError::NonFinite { t_s, .. }) => {
            assert!(t_s.is_finite())
        }
        Err(e) => panic!("unexpected error {e}"),
    }
    // Damped: finite, and the lost tracking is reported with its start time.
    let out = sim::run(&task(&outward_spec(&STRETCHED, 0.1, 0.01))).unwrap();
    assert_finite(&out);
    let failure = out.report.tracking.failure.clone().expect("tracking lost");
    assert!(failure.t_s > 0.1 && failure.t_s < 1.5, "{failure:?}");
    assert!(out.report.tracking.max_error_m > 0.05);
}

#[test]
fn path_leaving_the_workspace_reports_when_tracking_failed() {
    let mut v = study();
    v["path"]["to"] = json!([0.617, 3.0, 0.199]);
    v["timing"]["t_start"] = json!(0.0);
    v["timing"]["duration"] = json!(20.0);
    v["control"]["damping"] = json!(0.05);
    v["obstacles"] = json!([]);
    let out = sim::run(&task(&v)).unwrap();
    assert_finite(&out);
    let f = out.report.tracking.failure.clone().expect("tracking lost");
    assert_eq!(f.threshold_m, sim::TRACKING_FAILURE_M);
    // Between the last sample within 1 cm and the first one beyond.
    let first_over = out.samples.iter().find(|s| s.error_m > 0.01).unwrap();
    let last_within = out
        .samples
        .iter()
        .rev()
        .find(|s| s.t < first_over.t && s.error_m <= 0.01)
        .unwrap();
    assert!(
        f.t_s > last_within.t && f.t_s <= first_over.t,
        "{f:?}, samples {} / {}",
        last_within.t,
        first_over.t
    );
    // Each step above the threshold counts dt, the last one included.
    assert!(f.time_over_s > 0.0 && f.time_over_s <= 20.0 - f.t_s + 1e-3 + 1e-9);
    let json = serde_json::to_value(&out.report).unwrap();
    assert_eq!(json["tracking"]["failure"]["t_s"], json!(f.t_s));

    // The study keeps tracking: no failure.
    let mut v = study();
    v["timing"]["duration"] = json!(1.0);
    let out = sim::run(&task(&v)).unwrap();
    assert!(out.report.tracking.failure.is_none());
    assert!(serde_json::to_value(&out.report).unwrap()["tracking"]["failure"].is_null());
}

#[test]
fn start_inside_an_obstacle_is_a_clear_cli_error() {
    let exe = env!("CARGO_BIN_EXE_nullpath");
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let mut v = study();
    v["obstacles"][0]["center"] = json!([0.45, 0.0, 0.4]);
    v["timing"]["duration"] = json!(1.0);
    let file = dir.join("inside.json");
    std::fs::write(&file, v.to_string()).unwrap();
    for args in [&["run"][..], &["run", "--json"][..]] {
        let out = std::process::Command::new(exe)
            .args(args)
            .arg(&file)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} should fail");
        assert!(out.stdout.is_empty(), "{args:?}: nothing on stdout");
        assert!(
            stderr.contains("in collision") && stderr.contains("cylinder_left"),
            "{args:?}: {stderr}"
        );
    }
}

#[test]
fn obstacles_on_the_path_are_reported_as_collisions_not_nan() {
    // One stroke from y = -0.2 to 0.2; the flange must pass through them.
    let obstacles = [
        json!({"name": "on_path", "shape": "sphere", "center": [0.617, 0.0, 0.199], "radius": 0.02}),
        json!({"name": "under_path", "shape": "box", "center": [0.617, 0.0, 0.149], "half_extents": [0.05, 0.1, 0.05]}),
        json!({"name": "along_path", "shape": "capsule", "from": [0.617, -0.05, 0.199], "to": [0.617, 0.05, 0.199], "radius": 0.001}),
    ];
    for o in obstacles {
        let mut v = study();
        v["timing"] = json!({"half_period": 2.0, "t_start": 0.0, "duration": 2.0});
        v["obstacles"] = json!([o]);
        let out = sim::run(&task(&v)).unwrap();
        assert_finite(&out);
        let c = &out.report.clearance;
        assert!(c.collision, "{}: {c:?}", o["name"]);
        assert!(c.min_m.unwrap() < 0.0 && !c.below_margin.is_empty());
        let t = c.min_t_s.unwrap();
        assert!(t > 0.3 && t < 1.7, "{}: closest at t = {t}", o["name"]);
    }
}

#[test]
fn dt_at_its_extremes() {
    // 1 us steps over 2 ms.
    let mut v = study();
    v["control"]["dt"] = json!(1e-6);
    v["timing"]["duration"] = json!(2e-3);
    v["output"]["sample_dt"] = json!(1e-4);
    let out = sim::run(&task(&v)).unwrap();
    assert_finite(&out);
    assert_eq!(out.report.timing.steps, 2000);
    assert_eq!(out.samples.len(), 21);
    assert!(out.report.tracking.max_error_m < 1e-6);
    // 100 ms steps over the whole study: coarse but finite and on track.
    let mut v = study();
    v["control"]["dt"] = json!(0.1);
    let out = sim::run(&task(&v)).unwrap();
    assert_finite(&out);
    assert_eq!(out.report.timing.steps, 800);
    assert_eq!(out.samples.len(), 801);
    assert!(
        out.report.tracking.failure.is_none(),
        "{:?}",
        out.report.tracking
    );
    assert!(!out.report.clearance.collision);
    // Just past the bounds: rejected, naming the field.
    for (dt, duration, field) in [
        (0.1 + 1e-15, 1.0, "control.dt"),
        (1e-6, 80.0, "timing.duration"),
        (0.0, 1.0, "control.dt"),
    ] {
        let mut v = study();
        v["control"]["dt"] = json!(dt);
        v["timing"]["duration"] = json!(duration);
        let spec = TaskSpec::from_json(&v.to_string()).unwrap();
        let err = Task::from_spec(&spec, &Limits::default()).unwrap_err();
        assert_eq!(err.field, field, "dt {dt}: {err}");
    }
}

#[test]
fn non_finite_values_are_errors_with_time_and_cause() {
    // Validation refuses such gains (hostile::absurd_runs_are_refused_...);
    // a library user can still build the task by hand.
    for pointer in ["k", "k0"] {
        let mut v = study();
        v["timing"]["duration"] = json!(1.0);
        let mut t = task(&v);
        match pointer {
            "k" => t.control.k = Vec3::repeat(1e308),
            _ => t.control.k0 = 1e308,
        }
        match sim::run(&t) {
            Err(e @ SimError::NonFinite { t_s, what }) => {
                assert!(t_s.is_finite() && t_s >= 0.0, "{e}");
                assert!(["q", "q_dot", "p", "p_dot"].contains(&what), "{e}");
                let msg = e.to_string();
                assert!(msg.contains("not finite") && msg.contains("t ="), "{msg}");
                let api = ApiError::from(e);
                assert_eq!(
                    (api.status.as_u16(), api.code.as_str()),
                    (422, "non_finite")
                );
            }
            Ok(out) => {
                assert_finite(&out);
                let text = format!("{:?}", out.report);
                assert!(
                    !text.contains("NaN") && !text.contains("inf"),
                    "{pointer}: {text}"
                );
            }
            Err(e) => panic!("{pointer}: unexpected {e}"),
        }
    }
}

/// A reader that closes the pipe early (`nullpath retime study --json |
/// head -c 64`) ends the command quietly: exit 0, no panic message.
#[test]
fn a_closed_stdout_pipe_ends_the_command_without_a_panic() {
    use std::io::Read;
    let exe = env!("CARGO_BIN_EXE_nullpath");
    for args in [&["retime", "study", "--json"][..], &["run", "--json"][..]] {
        let mut child = std::process::Command::new(exe)
            .args(args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let mut head = [0u8; 64];
        child.stdout.take().unwrap().read_exact(&mut head).unwrap();
        // stdout is dropped here: the pipe is closed mid-output.
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(head.starts_with(b"{"), "{args:?}: {head:?}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert!(out.status.success(), "{args:?}: {:?} {stderr}", out.status);
    }
}
