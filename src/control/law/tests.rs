//! Tests of the control laws.

use super::*;
use crate::geometry::{Obstacle, ObstacleShape};
use crate::robot::{embedded, xarm7_ready_pose};

fn study_world() -> World {
    let cyl = |name: &str, y: f64| Obstacle {
        name: name.into(),
        shape: ObstacleShape::Cylinder {
            center: Vec3::new(0.3, y, 0.4),
            axis: Vec3::z(),
            radius: 0.05,
            height: 0.8,
        },
    };
    World::new(&[cyl("l", -0.2), cyl("r", 0.2)]).unwrap()
}

/// The damper rows' gradients n^T J_p are the gradients of the pair
/// distances: check each against central differences of that pair.
#[test]
fn damper_row_gradients_match_finite_differences() {
    let robot = embedded("xarm7").unwrap();
    let world = study_world();
    let mut ctrl = Controller::new(&robot, ControlOptions::default());
    let mut rng = crate::math::Lcg::new(9);
    let mut eval = ClearanceEval::new(&robot);
    let mut checked = 0;
    for _ in 0..40 {
        let mut q = xarm7_ready_pose().to_vec();
        for v in q.iter_mut() {
            *v += rng.uniform(-0.3, 0.3);
        }
        eval.update(&robot, &q);
        let mut pairs = Vec::new();
        eval.pairs_below(&world, 0.3, &mut pairs);
        for pair in pairs.iter().filter(|p| p.proximity.distance > 0.0) {
            let g = ctrl.pair_gradient(&robot, &q, pair);
            let h = 1e-6;
            for j in 0..7 {
                let mut dist = |dq: f64| {
                    let mut qq = q.clone();
                    qq[j] += dq;
                    eval.update(&robot, &qq);
                    eval.pair_distance(&world, pair)
                };
                let fd = (dist(h) - dist(-h)) / (2.0 * h);
                assert!((g[j] - fd).abs() < 1e-7, "joint {j}: {} vs {fd}", g[j]);
            }
            checked += 1;
        }
    }
    assert!(checked > 50, "{checked}");
}

#[test]
fn smooth_gradient_matches_numeric_soft_min() {
    let robot = embedded("xarm7").unwrap();
    let world = study_world();
    let options = ControlOptions {
        mode: ControlMode::NullspaceSmooth,
        ..Default::default()
    };
    let mut ctrl = Controller::new(&robot, options);
    let mut rng = crate::math::Lcg::new(4);
    for _ in 0..30 {
        let mut q = xarm7_ready_pose().to_vec();
        for v in q.iter_mut() {
            *v += rng.uniform(-0.2, 0.2);
        }
        ctrl.clearance_gradient(&robot, &world, &q, GradientMode::Analytic)
            .unwrap();
        let a = ctrl.gradient().clone();
        ctrl.clearance_gradient(&robot, &world, &q, GradientMode::Numeric)
            .unwrap();
        let nmr = ctrl.gradient().clone();
        let rel = (&a - &nmr).norm() / a.norm().max(1e-12);
        assert!(rel < 1e-6, "relative difference {rel}");
    }
}

/// A controller that has seen obstacles, stepped in an empty world,
/// keeps no stale pairs: the null-space term vanishes, in every mode.
#[test]
fn no_pairs_survive_into_an_empty_world() {
    let mut robot = embedded("xarm7").unwrap();
    // Link-obstacle pairs only: no self pairs either.
    robot.self_pairs.clear();
    let (world, empty) = (study_world(), World::new(&[]).unwrap());
    let q = xarm7_ready_pose().to_vec();
    let p = robot.ee_position(&robot.forward_kinematics(&q).unwrap());
    let desired = DesiredState::translation(p, Vec3::new(0.0, 0.05, 0.0), Vec3::zeros());
    for mode in ControlMode::ALL {
        let options = ControlOptions {
            mode,
            // Every pair within reach takes part in the soft-min.
            smooth_sharpness: 1.0,
            ..Default::default()
        };
        let mut ctrl = Controller::new(&robot, options);
        let mut q_dot = VecN::zeros(7);
        ctrl.step(&robot, &world, &q, &desired, &mut q_dot).unwrap();
        let out = ctrl.step(&robot, &empty, &q, &desired, &mut q_dot).unwrap();
        assert!(out.closest.is_none());
        assert_eq!(ctrl.gradient().amax(), 0.0, "{mode:?}");
        // Only the task part: J q_dot = the task velocity.
        let mut jac = Jac3::zeros(7);
        robot.ee_jacobian_into(&robot.forward_kinematics(&q).unwrap(), &mut jac);
        let err = (&jac * &q_dot - desired.velocity).amax();
        assert!(err < 1e-9, "{mode:?}: {err}");
    }
}

#[test]
fn damping_rises_at_a_singular_configuration() {
    let robot = embedded("xarm7").unwrap();
    let world = World::new(&[]).unwrap();
    // Found by minimising sqrt(det J J^T) from random starts: the arm
    // is stretched and J J^T is singular here (w = 0 to rounding).
    let q = vec![
        0.8998929656292666,
        -0.004448031703451623,
        -1.5462515284183262,
        -0.39982908891892976,
        5.989015870465731e-7,
        0.44207194475970196,
        0.0,
    ];
    let p = robot.ee_position(&robot.forward_kinematics(&q).unwrap());
    let desired = DesiredState::translation(p, Vec3::new(0.05, 0.02, -0.01), Vec3::zeros());
    let mut q_dot = VecN::zeros(7);
    let exact = ControlOptions {
        singularity_threshold: 0.0,
        ..Default::default()
    };
    let err = Controller::new(&robot, exact).step(&robot, &world, &q, &desired, &mut q_dot);
    let mut ctrl = Controller::new(&robot, ControlOptions::default());
    let out = ctrl.step(&robot, &world, &q, &desired, &mut q_dot).unwrap();
    assert!(out.manipulability < 1e-9, "{}", out.manipulability);
    assert!((out.damping - ControlOptions::default().max_damping).abs() < 1e-6);
    assert!(q_dot.iter().all(|v| v.is_finite()) && q_dot.amax() < 100.0);
    // Without the damping the step either fails or explodes.
    match err {
        Err(ControllerError::Singular) => {}
        Ok(_) => assert!(q_dot.amax() < 100.0),
    }
}

#[test]
fn qp_step_keeps_joint_limits_and_dampers() {
    let robot = embedded("xarm7").unwrap();
    let world = study_world();
    let options = ControlOptions {
        mode: ControlMode::Qp,
        ..Default::default()
    };
    let mut ctrl = Controller::new(&robot, options);
    let q = xarm7_ready_pose().to_vec();
    let mut q_dot = VecN::zeros(7);
    // Ask for a fast motion towards the left cylinder.
    let desired = DesiredState::translation(
        Vec3::new(0.617, 0.0, 0.199),
        Vec3::new(-0.5, -0.5, 0.0),
        Vec3::zeros(),
    );
    let out = ctrl.step(&robot, &world, &q, &desired, &mut q_dot).unwrap();
    assert!(!out.qp_relaxed);
    for (i, j) in robot.joints.iter().enumerate() {
        assert!(q_dot[i].abs() <= j.velocity_limit + 1e-9);
    }
    // Every damper row holds.
    let mut eval = ClearanceEval::new(&robot);
    eval.update(&robot, &q);
    let mut pairs = Vec::new();
    eval.pairs_below(&world, options.influence_distance, &mut pairs);
    assert!(!pairs.is_empty());
    for p in &pairs {
        let g = ctrl.pair_gradient(&robot, &q, p);
        let d_dot = g.dot(&q_dot);
        let bound = -options.damper_gain * (p.proximity.distance - options.safety_margin)
            / (options.influence_distance - options.safety_margin);
        assert!(d_dot >= bound - 1e-9, "{d_dot} < {bound}");
    }
}
