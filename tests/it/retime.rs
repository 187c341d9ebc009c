//! Retiming from the task spec (issue 13): `"retime"` makes the run's
//! samples the time-optimal retiming of its joint path; every output sample
//! within the joint limits by finite differences, the report's duration and
//! binding constraints, acceleration limits from the spec, and bad input
//! naming its field (CLI-free: the library, and the router for the 422).

use nullpath::robot::limits::AccelerationSource;
use nullpath::sim::{self, RunOutput};
use nullpath::task::{self, Limits, Task, TaskSpec};
use nullpath::trajectory::retime::LimitKind;
use serde_json::{json, Value};

fn scenario(name: &str) -> Value {
    serde_json::from_str(task::scenario(name).unwrap()).unwrap()
}

fn run(v: &Value) -> (Task, RunOutput) {
    let spec: TaskSpec = serde_json::from_value(v.clone()).unwrap();
    let task = Task::from_spec(&spec, &Limits::default()).unwrap();
    let out = sim::run(&task).unwrap();
    (task, out)
}

/// Largest |q_dot_j| / v_j and |q_ddot_j| / a_j over every output sample,
/// by central differences of q (non-uniform at the last step), with the
/// first and last samples at rest (one-sided from rest).
fn limit_ratios(out: &RunOutput, v: &[f64], a: &[f64]) -> (f64, f64) {
    let s = &out.samples;
    let (mut rv, mut ra): (f64, f64) = (0.0, 0.0);
    for w in s.windows(3) {
        let (h0, h1) = (w[1].t - w[0].t, w[2].t - w[1].t);
        assert!(h0 > 0.0 && h1 > 0.0);
        for j in 0..v.len() {
            let vel = (w[2].q[j] - w[0].q[j]) / (h0 + h1);
            let acc =
                2.0 * ((w[2].q[j] - w[1].q[j]) / h1 - (w[1].q[j] - w[0].q[j]) / h0) / (h0 + h1);
            rv = rv.max(vel.abs() / v[j]);
            ra = ra.max(acc.abs() / a[j]);
        }
    }
    // The first and last intervals from rest: q = q_0 + a h^2 / 2.
    for (rest, next) in [(&s[0], &s[1]), (&s[s.len() - 1], &s[s.len() - 2])] {
        let h = (next.t - rest.t).abs();
        for ((qn, qr), aj) in next.q.iter().zip(&rest.q).zip(a) {
            let acc = 2.0 * (qn - qr) / (h * h);
            ra = ra.max(acc.abs() / aj);
        }
    }
    (rv, ra)
}

/// pose_study over one and a quarter strokes, retimed: every output sample
/// within the velocity and acceleration limits (1e-6 relative slack), the
/// samples span the report's retimed duration, some limit binds, the path is
/// the run's (tool position error and clearance as in the run).
#[test]
fn retimed_pose_study_stays_within_the_limits_on_every_sample() {
    let mut v = scenario("pose_study");
    v["timing"]["duration"] = json!(25.0);
    v["retime"] = json!({});
    let (task, out) = run(&v);
    let r = out.report.retime.as_ref().expect("retime report");
    let dt = task.sample_dt();
    let (rv, ra) = limit_ratios(
        &out,
        &r.velocity_limits_rad_s,
        &r.acceleration_limits_rad_s2,
    );
    eprintln!(
        "retimed pose_study: {:.4} s (run {} s), {} samples, velocity {rv:.9}, acceleration {ra:.9} of the limits, binding {:?}",
        r.duration_s,
        r.run_duration_s,
        out.samples.len(),
        r.binding.first()
    );
    assert!(rv <= 1.0 + 1e-6 && ra <= 1.0 + 1e-6, "{rv} {ra}");
    // Time-optimal: some limit is reached.
    assert!(rv > 0.99 || ra > 0.99, "{rv} {ra}");
    assert!((r.max_velocity_ratio - rv).abs() < 1e-9 || rv <= r.max_velocity_ratio + 1e-9);
    // xArm 7: velocity from the URDF, acceleration the documented default.
    let urdf_velocity: Vec<f64> = task.robot.joints.iter().map(|j| j.velocity_limit).collect();
    assert_eq!(r.velocity_limits_rad_s, urdf_velocity);
    assert!(r
        .acceleration_sources
        .iter()
        .all(|s| *s == AccelerationSource::Default));
    // The samples are the retimed ones: every dt from 0 to the duration.
    let last = out.samples.last().unwrap();
    assert!((last.t - r.duration_s).abs() < 1e-12);
    assert!((out.samples[1].t - dt).abs() < 1e-12);
    assert!(r.duration_s < task.duration);
    // Binding constraints name a joint, a kind and where along the path.
    assert!(!r.binding.is_empty());
    for b in &r.binding {
        assert!(task.robot.joints.iter().any(|j| j.name == b.joint));
        assert!(b.share > 0.0 && b.share <= 1.0);
        assert!(!b.path_intervals.is_empty() && b.interval_count >= b.path_intervals.len());
        for [from, to] in &b.path_intervals {
            assert!((0.0..=1.0).contains(from) && from <= to && *to <= 1.0);
        }
    }
    // The same path: the retimed samples track the tool pose as the run did
    // (spline between samples 10 ms apart), and stay clear.
    assert!(r.max_error_m < 1e-4, "{}", r.max_error_m);
    assert!(r.max_orientation_error_rad.unwrap() < 1e-3);
    let run_min = out.report.clearance.min_m.unwrap();
    assert!((r.min_clearance_m.unwrap() - run_min).abs() < 1e-3);
    // At rest at both ends.
    assert!(out.samples[0].q_dot.iter().all(|v| v.abs() < 1e-12));
    assert!(last.q_dot.iter().all(|v| v.abs() < 1e-9));
}

/// Acceleration limits from the spec, scaled velocity limits: the retimed
/// run keeps to them, and a lower acceleration limit makes it longer.
#[test]
fn spec_limits_and_scales_are_used() {
    let mut v = scenario("study");
    v["timing"]["duration"] = json!(12.0);
    v["retime"] = json!({"vel_scale": 0.5, "acc_limits": [4.0, 3.0, 4.0, 4.0, 5.0, 5.0, 6.0]});
    let (_, fast) = run(&v);
    let r = fast.report.retime.as_ref().unwrap();
    assert!(r
        .acceleration_sources
        .iter()
        .all(|s| *s == AccelerationSource::Spec));
    assert_eq!(r.acceleration_limits_rad_s2[1], 3.0);
    assert!((r.velocity_limits_rad_s[0] - 1.57).abs() < 1e-12);
    let (rv, ra) = limit_ratios(
        &fast,
        &r.velocity_limits_rad_s,
        &r.acceleration_limits_rad_s2,
    );
    assert!(rv <= 1.0 + 1e-6 && ra <= 1.0 + 1e-6, "{rv} {ra}");
    v["retime"]["acc_scale"] = json!(0.25);
    let (_, slow) = run(&v);
    let rs = slow.report.retime.as_ref().unwrap();
    assert_eq!(rs.acceleration_limits_rad_s2[1], 0.75);
    assert!(
        rs.duration_s > r.duration_s,
        "{} vs {}",
        rs.duration_s,
        r.duration_s
    );
    assert!(rs.binding.iter().any(|b| b.kind == LimitKind::Acceleration));
}

fn field_of(v: Value) -> String {
    let spec: TaskSpec = serde_json::from_value(v).unwrap();
    Task::from_spec(&spec, &Limits::default())
        .unwrap_err()
        .field
}

#[test]
fn bad_retime_input_names_the_field() {
    let base = scenario("study");
    let cases = [
        (
            json!({"acc_limits": [1.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0]}),
            "retime.acc_limits[2]",
        ),
        (
            json!({"acc_limits": [1.0, -1.0, 1.0, 1.0, 1.0, 1.0, 1.0]}),
            "retime.acc_limits[1]",
        ),
        (json!({"acc_limits": [1.0, 1.0]}), "retime.acc_limits"),
        (json!({"vel_scale": 0.0}), "retime.vel_scale"),
        (json!({"acc_scale": 1.5}), "retime.acc_scale"),
        (json!({"acc_scale": -0.5}), "retime.acc_scale"),
    ];
    for (retime, field) in cases {
        let mut v = base.clone();
        v["retime"] = retime.clone();
        assert_eq!(field_of(v), field, "{retime}");
    }
    // Unknown fields are refused by serde.
    let mut v = base;
    v["retime"] = json!({"speed": 1.0});
    assert!(serde_json::from_value::<TaskSpec>(v).is_err());
}
