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

/// The third level: a posture objective (a reference posture) on the study,
/// where the position task leaves 4 redundant degrees of freedom. Against
/// the same run without it, the posture measure (mean |q - q_ref| over the
/// samples) improves by at least 0.05 rad, while the task error max stays
/// within 1e-6 m of the run without posture (and within 0.05 mm) and the
/// clearance minimum within 5 mm (stated tolerances: the posture term is
/// projected out of the task's null space and the clearance gradient, so
/// only the damping and the closest pair's switches let it through).
#[test]
fn posture_level_improves_its_measure_without_degrading_task_or_clearance() {
    let mut v = serde_json::to_value(spec("study")).unwrap();
    v["timing"]["duration"] = serde_json::json!(20.0);
    let run = |v: &serde_json::Value| {
        let spec: TaskSpec = serde_json::from_value(v.clone()).unwrap();
        let task = Task::from_spec(&spec, &Limits::default()).unwrap();
        let out = nullpath::sim::run(&task).unwrap();
        (task, out)
    };
    let (_, without) = run(&v);
    // A reference posture: the start with the elbow turned (joint 3) and
    // the flange rolled (joint 7).
    let half_pi = std::f64::consts::FRAC_PI_2;
    v["posture"] = serde_json::json!({
        "gain": 1.0,
        "reference": [0.0, 0.7, 0.3, half_pi, 0.0, half_pi - 0.7, 0.5]
    });
    let (task, with) = run(&v);
    let reference = &task.posture.as_ref().unwrap().reference;
    let measure = |out: &nullpath::sim::RunOutput| {
        out.samples
            .iter()
            .map(|s| {
                s.q.iter()
                    .zip(reference)
                    .map(|(a, b)| (a - b).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .sum::<f64>()
            / out.samples.len() as f64
    };
    let (m0, m1) = (measure(&without), measure(&with));
    let (e0, e1) = (
        without.report.tracking.max_error_m,
        with.report.tracking.max_error_m,
    );
    let (c0, c1) = (
        without.report.clearance.min_m.unwrap(),
        with.report.clearance.min_m.unwrap(),
    );
    eprintln!(
        "posture level: mean |q - q_ref| {m0:.4} -> {m1:.4} rad; task error max {e0:.3e} -> {e1:.3e} m; clearance min {c0:.5} -> {c1:.5} m"
    );
    assert!(m1 < m0 - 0.05, "{m0} -> {m1}");
    assert!(e1 <= e0 + 1e-6 && e1 <= 0.05e-3, "{e0} -> {e1}");
    assert!(
        c1 >= c0 - 0.005 && !with.report.clearance.collision,
        "{c0} -> {c1}"
    );
    // The report states the third level's figures (at every control step).
    let p = with.report.posture.as_ref().expect("posture report");
    assert!((p.mean_rad - m1).abs() < 0.01, "{} vs {m1}", p.mean_rad);
    assert!(p.max_rad >= p.mean_rad && p.final_rad <= p.max_rad);
}

/// A pose task's CSV carries the tool and desired quaternions, the
/// orientation error [rad] and the task error [m], with units in the header;
/// the position task's CSV has no such columns.
#[test]
fn pose_csv_has_orientation_columns_with_units() {
    let mut v = serde_json::to_value(spec("pose_study")).unwrap();
    v["timing"]["duration"] = serde_json::json!(0.5);
    let spec_v: TaskSpec = serde_json::from_value(v).unwrap();
    let task = Task::from_spec(&spec_v, &Limits::default()).unwrap();
    let out = nullpath::sim::run(&task).unwrap();
    let csv = nullpath::sim::samples_to_csv(&out.report, &out.samples);
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (qw, e_rot, e_task) = (col("rot_qw"), col("e_rot_rad"), col("e_task_m"));
    assert!(header.contains(&"rot_des_qx"));
    for (row, s) in lines.zip(&out.samples) {
        let cells: Vec<&str> = row.split(',').collect();
        assert_eq!(cells.len(), header.len());
        let value = |i: usize| cells[i].parse::<f64>().unwrap();
        assert_eq!(value(qw), s.rotation.unwrap()[3]);
        assert_eq!(value(e_rot), s.orientation_error_rad.unwrap());
        assert_eq!(value(e_task), s.task_error_m.unwrap());
    }
    let mut short = spec("study");
    short.timing.as_mut().unwrap().duration = 0.05;
    let study_out =
        nullpath::sim::run(&Task::from_spec(&short, &Limits::default()).unwrap()).unwrap();
    let csv = nullpath::sim::samples_to_csv(&study_out.report, &study_out.samples);
    assert!(!csv.lines().next().unwrap().contains("e_rot_rad"));
}
