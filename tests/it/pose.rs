//! Pose tasks (issue 13): the pose_study acceptance figures, bad task input
//! naming its field, and the retimer's limit check on a run's joint path.

use nullpath::math::VecN;
use nullpath::task::{self, Limits, Task, TaskSpec};
use nullpath::trajectory::retime::{sample_ratios, topp_ra, RetimeOptions};

fn spec(name: &str) -> TaskSpec {
    TaskSpec::from_json(task::scenario(name).unwrap()).unwrap()
}

/// pose_study: position within 0.05 mm, orientation within 1e-4 rad, no
/// collision, over the whole 80 s run.
#[test]
fn pose_study_tracks_position_and_orientation_without_collision() {
    let task = Task::from_spec(&spec("pose_study"), &Limits::default()).unwrap();
    let out = nullpath::sim::run(&task).unwrap();
    let r = &out.report;
    let o = r
        .tracking
        .orientation
        .as_ref()
        .expect("orientation figures");
    eprintln!(
        "pose_study: max position error {:.3e} m, max orientation error {:.3e} rad, min clearance {:?} m",
        r.tracking.max_error_m, o.max_error_rad, r.clearance.min_m
    );
    assert!(
        r.tracking.max_error_m <= 0.05e-3,
        "{}",
        r.tracking.max_error_m
    );
    assert!(o.max_error_rad <= 1e-4, "{}", o.max_error_rad);
    assert!(!r.clearance.collision);
    assert!(r.clearance.min_m.unwrap() > 0.02);
    // Joint 7 works: it moves.
    let j7 = &r.joints[6];
    assert!(j7.max_rad - j7.min_rad > 0.1, "{j7:?}");
    // Samples carry the pose and the errors.
    let s = &out.samples[100];
    assert!(s.rotation.is_some() && s.orientation_error_rad.is_some());
}

fn field_of(json: serde_json::Value) -> String {
    let spec: TaskSpec = serde_json::from_value(json).unwrap();
    Task::from_spec(&spec, &Limits::default())
        .unwrap_err()
        .field
}

#[test]
fn bad_task_input_names_the_field() {
    let base = serde_json::to_value(spec("pose_study")).unwrap();
    let mut v = base.clone();
    v["task"]["orientation"][0] = serde_json::json!({"quaternion": [0.0, 0.0, 0.0, 2.0]});
    assert_eq!(field_of(v), "task.orientation[0].quaternion");
    let mut v = base.clone();
    v["task"]["tool"] = serde_json::json!({"xyz": [0.0, 0.0, f64::MAX], "rpy": [0.0, 0.0, 0.0]});
    assert_eq!(field_of(v), "task.tool.xyz");
    let mut v = base.clone();
    v["task"]["orientation"] = serde_json::json!([]);
    assert_eq!(field_of(v), "task.orientation");
    let mut v = base.clone();
    v["task"]["orientation"] =
        serde_json::json!([{"s": 0.5, "rpy": [0.0, 0.0, 0.0]}, {"s": 0.5, "rpy": [0.0, 0.0, 0.0]}]);
    assert_eq!(field_of(v), "task.orientation[1].s");
    let mut v = base;
    v["posture"] = serde_json::json!({"gain": 0.0});
    assert_eq!(field_of(v), "posture.gain");
}

/// The joint path of a run, retimed: every output sample within the limits
/// (finite differences, 1e-6 relative slack); coincident waypoints and a
/// zero limit are errors.
#[test]
fn retimed_run_stays_within_the_joint_limits() {
    let task = Task::from_spec(&spec("pose_study"), &Limits::default()).unwrap();
    let out = nullpath::sim::run(&task).unwrap();
    // The first full stroke (run time 10..30 s), every 10th sample.
    let path: Vec<VecN> = out
        .samples
        .iter()
        .filter(|s| s.t >= 10.0 - 1e-9 && s.t <= 30.0 + 1e-9)
        .step_by(10)
        .map(|s| VecN::from_vec(s.q.clone()))
        .collect();
    let vel: Vec<f64> = task.robot.joints.iter().map(|j| j.velocity_limit).collect();
    let acc = nullpath::robot::limits::acceleration_limits(&task.robot, None);
    let r = topp_ra(&path, &vel, &acc, &RetimeOptions::default()).unwrap();
    let (rv, ra) = sample_ratios(&r.samples, &vel, &acc);
    eprintln!(
        "retimed pose_study stroke: {} waypoints, {:.4} s, ratios v {rv:.6} a {ra:.6}, binding {:?}",
        path.len(),
        r.duration_s,
        r.binding.first()
    );
    assert!(rv <= 1.0 + 1e-6 && ra <= 1.0 + 1e-6);
    assert!(!r.binding.is_empty());
    let mut dup = path.clone();
    dup.insert(1, path[0].clone());
    assert!(topp_ra(&dup, &vel, &acc, &RetimeOptions::default()).is_err());
    let mut zero = vel.clone();
    zero[2] = 0.0;
    assert!(topp_ra(&path, &zero, &acc, &RetimeOptions::default()).is_err());
}
