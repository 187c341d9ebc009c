//! The control modes beyond the study's: chattering, hard margins, joint
//! limits and moving obstacles, end to end on the embedded scenarios.

use nullpath::control::ControlMode;
use nullpath::sim::{self, Report};
use nullpath::task::{self, Limits, Task, TaskSpec};

fn run(scenario: &str, mode: ControlMode, edit: impl FnOnce(&mut TaskSpec)) -> Report {
    let mut spec = TaskSpec::from_json(task::scenario(scenario).unwrap()).unwrap();
    spec.control.mode = mode;
    edit(&mut spec);
    sim::run(&Task::from_spec(&spec, &Limits::default()).unwrap())
        .unwrap()
        .report
}

#[test]
fn smooth_mode_removes_the_chattering_of_the_study_law() {
    let gradient = run("study", ControlMode::NullspaceGradient, |_| {});
    let smooth = run("study", ControlMode::NullspaceSmooth, |_| {});
    let (tv_g, tv_s) = (
        gradient.smoothness.q_dot_variation_rad_s2,
        smooth.smoothness.q_dot_variation_rad_s2,
    );
    assert!(
        tv_s * 100.0 < tv_g,
        "q_dot variation: smooth {tv_s} vs gradient {tv_g}"
    );
    assert!(
        smooth.smoothness.pair_switches_per_s * 100.0 < gradient.smoothness.pair_switches_per_s
    );
    assert!(!smooth.clearance.collision);
    assert!(smooth.tracking.max_error_m <= 0.05e-3);
    // Equal or better minimum clearance than the study's law.
    assert!(
        smooth.clearance.min_m.unwrap() >= gradient.clearance.min_m.unwrap(),
        "min clearance: smooth {:?} vs gradient {:?} m",
        smooth.clearance.min_m,
        gradient.clearance.min_m
    );
}

/// The explicit soft-min step chatters at the default sharpness (the flow
/// is stiff at ties), the implicit one does not: the reason for the
/// implicit step.
#[test]
fn the_implicit_step_is_what_keeps_a_sharp_soft_min_smooth() {
    let implicit = run("study", ControlMode::NullspaceSmooth, |_| {});
    let explicit = run("study", ControlMode::NullspaceSmooth, |s| {
        s.control.smooth_step = nullpath::control::SmoothStep::Explicit;
    });
    let (tv_i, tv_e) = (
        implicit.smoothness.q_dot_variation_rad_s2,
        explicit.smoothness.q_dot_variation_rad_s2,
    );
    assert!(
        tv_i * 100.0 < tv_e,
        "q_dot variation: implicit {tv_i} vs explicit {tv_e}"
    );
}

/// The smooth law with numeric pair gradients (central differences) is the
/// same law: over the first 30 s of the study (its minimum is at 25.3 s)
/// it gives the same minimum clearance and no chattering either.
#[test]
fn smooth_mode_with_numeric_gradients_follows_the_analytic_run() {
    let short = |s: &mut TaskSpec| s.timing.as_mut().unwrap().duration = 30.0;
    let analytic = run("study", ControlMode::NullspaceSmooth, short);
    let numeric = run("study", ControlMode::NullspaceSmooth, |s| {
        short(s);
        s.control.gradient = nullpath::control::GradientMode::Numeric;
    });
    let (a, n) = (
        analytic.clearance.min_m.unwrap(),
        numeric.clearance.min_m.unwrap(),
    );
    assert!((a - n).abs() < 1e-7, "min clearance {a} vs {n} m");
    let (tv_a, tv_n) = (
        analytic.smoothness.q_dot_variation_rad_s2,
        numeric.smoothness.q_dot_variation_rad_s2,
    );
    assert!(
        (tv_a - tv_n).abs() < 1e-3 * tv_a,
        "q_dot variation {tv_a} vs {tv_n}"
    );
}

#[test]
fn qp_keeps_the_margin_in_the_narrow_gap_where_the_study_law_does_not() {
    let gradient = run("narrow_gap", ControlMode::NullspaceGradient, |_| {});
    let qp = run("narrow_gap", ControlMode::Qp, |_| {});
    let margin = qp.clearance.safety_margin_m;
    assert!(
        gradient.clearance.min_m.unwrap() < margin,
        "the scenario must be hard for the study law"
    );
    assert!(
        qp.clearance.min_m.unwrap() >= margin,
        "qp min clearance {:?}",
        qp.clearance.min_m
    );
    assert_eq!(qp.clearance.time_below_margin_s, 0.0);
    assert_eq!(qp.smoothness.qp_relaxed_steps, 0);
    assert!(
        qp.tracking.max_error_m < 2e-3,
        "qp max error {}",
        qp.tracking.max_error_m
    );
}

#[test]
fn qp_keeps_the_margin_around_moving_obstacles() {
    let gradient = run("moving_obstacles", ControlMode::NullspaceGradient, |_| {});
    let qp = run("moving_obstacles", ControlMode::Qp, |_| {});
    assert!(gradient.clearance.min_m.unwrap() < 0.02);
    assert!(
        qp.clearance.min_m.unwrap() >= 0.02,
        "{:?}",
        qp.clearance.min_m
    );
    assert!(!qp.clearance.collision);
}

#[test]
fn joint_limits_hold_in_qp_mode_and_are_reported_in_the_others() {
    // Joint 3 swings by about +-0.65 rad in the study: limit it to +-0.3 rad.
    let narrow = |spec: &mut TaskSpec| {
        let urdf = nullpath::robot::XARM7_URDF.replacen(
            r#"<limit lower="-6.283185307179586" upper="6.283185307179586" effort="50.0" velocity="3.14"/>
  </joint>
  <joint name="joint4""#,
            r#"<limit lower="-0.3" upper="0.3" effort="50.0" velocity="3.14"/>
  </joint>
  <joint name="joint4""#,
            1,
        );
        assert_ne!(
            urdf,
            nullpath::robot::XARM7_URDF,
            "the joint 3 limit was replaced"
        );
        spec.robot =
            nullpath::task::spec::RobotSpec::Inline(nullpath::task::spec::InlineRobotSpec {
                urdf,
                base_link: "link_base".into(),
                tip_link: "link7".into(),
                capsules: Some(serde_json::from_str(nullpath::robot::XARM7_CAPSULES).unwrap()),
                srdf: None,
                meshes: Default::default(),
            });
    };
    let gradient = run("study", ControlMode::NullspaceGradient, narrow);
    let j3 = &gradient.joints[2];
    assert!(j3.position_limit_violated);
    let v = j3.position_violation.as_ref().unwrap();
    assert!(v.max_excess > 0.1 && v.first_t_s > 0.0, "{v:?}");
    let qp = run("study", ControlMode::Qp, narrow);
    for j in &qp.joints {
        assert!(
            !j.position_limit_violated && !j.velocity_limit_exceeded,
            "{j:?}"
        );
        assert!(j.position_violation.is_none());
    }
    assert!(qp.joints[2].max_rad <= 0.3 && qp.joints[2].min_rad >= -0.3);
    assert!(!qp.clearance.collision);
}
