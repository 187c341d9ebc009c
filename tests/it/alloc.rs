//! No heap allocation inside the control loop: a counting global allocator
//! (it serves every test of this binary; only allocations made by the
//! current thread while its window is open are counted, so tests running in
//! parallel do not disturb each other).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use nullpath::control::{
    solve_position_ik, solve_task_ik, ControlMode, Controller, GradientMode, TaskKind,
};
use nullpath::geometry::World;
use nullpath::math::VecN;
use nullpath::scenes::scale_scene;
use nullpath::task::{self, Limits, Start, Task, TaskSpec};

struct Counting;

thread_local! {
    static WINDOW_OPEN: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

fn note_allocation() {
    // try_with: the allocator also runs while thread-locals are torn down.
    let _ = WINDOW_OPEN.try_with(|open| {
        if open.get() {
            ALLOCATIONS.with(|n| n.set(n.get() + 1));
        }
    });
}

// SAFETY: forwards every call to the system allocator unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note_allocation();
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note_allocation();
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note_allocation();
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Run `f` and count the heap allocations this thread made meanwhile.
fn allocations_in(f: impl FnOnce()) -> u64 {
    ALLOCATIONS.with(|n| n.set(0));
    WINDOW_OPEN.with(|open| open.set(true));
    f();
    WINDOW_OPEN.with(|open| open.set(false));
    ALLOCATIONS.with(|n| n.get())
}

fn study() -> Task {
    let spec = TaskSpec::from_json(task::scenario("study").unwrap()).unwrap();
    Task::from_spec(&spec, &Limits::default()).unwrap()
}

/// The start configuration exactly as `sim::run` computes it.
fn start_q(task: &Task) -> Vec<f64> {
    match &task.start {
        Start::Exact(q) => q.clone(),
        Start::Seed(seed, ik) if task.control_task.kind != TaskKind::Position => {
            let target = task.trajectory.desired(task.t_start);
            let r = solve_task_ik(&task.robot, seed, &task.control_task, &target, ik);
            assert!(r.converged);
            r.q
        }
        Start::Seed(seed, ik) => {
            let target = task.trajectory.desired(task.t_start).position;
            let r = solve_position_ik(&task.robot, seed, &target, ik);
            assert!(r.converged);
            r.q
        }
    }
}

/// Allocations of `steps` control steps (plus the Euler update and the time
/// law) after `warm_up` steps, for one mode and gradient method.
fn loop_allocations(task: &Task, mode: ControlMode, gradient: GradientMode, steps: usize) -> u64 {
    let mut options = task.control;
    options.mode = mode;
    options.gradient = gradient;
    let mut controller = Controller::with_task(
        &task.robot,
        options,
        task.control_task,
        task.posture.clone(),
    );
    let mut q = start_q(task);
    let mut q_dot = VecN::zeros(task.robot.dof());
    let mut step = |k: usize, q: &mut Vec<f64>, q_dot: &mut VecN| {
        let t = k as f64 * options.dt;
        let desired = task.trajectory.desired(task.t_start + t);
        let out = controller
            .step(&task.robot, &task.world, q, &desired, q_dot)
            .unwrap();
        assert!(out.closest.is_none_or(|c| c.proximity.distance > 0.0));
        for (qi, vi) in q.iter_mut().zip(q_dot.iter()) {
            *qi += options.dt * vi;
        }
    };
    let warm_up = 50;
    for k in 0..warm_up {
        step(k, &mut q, &mut q_dot);
    }
    allocations_in(|| {
        for k in warm_up..warm_up + steps {
            step(k, &mut q, &mut q_dot);
        }
    })
}

#[test]
fn counting_allocator_sees_allocations_of_this_thread() {
    let n = allocations_in(|| {
        let v: Vec<u64> = std::hint::black_box(vec![1, 2, 3]);
        drop(v);
    });
    assert_eq!(n, 1);
}

/// The modes whose step must not allocate: all of them.
const ALLOCATION_FREE: [ControlMode; 3] = ControlMode::ALL;

fn assert_no_allocation(task: &Task, steps: usize) {
    for mode in ALLOCATION_FREE {
        for gradient in [GradientMode::Analytic, GradientMode::Numeric] {
            let n = loop_allocations(task, mode, gradient, steps);
            assert_eq!(
                n, 0,
                "{mode:?}/{gradient:?}: {n} allocations in {steps} steps"
            );
        }
    }
}

#[test]
fn control_step_does_not_allocate_on_the_study() {
    assert_no_allocation(&study(), 2000);
}

#[test]
fn control_step_does_not_allocate_with_200_obstacles() {
    let mut task = study();
    task.world = World::new(&scale_scene(1, 200)).unwrap();
    assert_no_allocation(&task, 1000);
}

#[test]
fn control_step_does_not_allocate_on_the_panda_with_self_collision() {
    let spec = TaskSpec::from_json(task::scenario("panda_table_pick").unwrap()).unwrap();
    let task = Task::from_spec(&spec, &Limits::default()).unwrap();
    assert!(!task.robot.self_pairs.is_empty());
    assert_no_allocation(&task, 300);
}

/// The 6-row pose task (pose_study) and the same task with a posture
/// objective: fixed-size rows, scratch posture vectors.
#[test]
fn control_step_does_not_allocate_on_pose_tasks() {
    let spec = TaskSpec::from_json(task::scenario("pose_study").unwrap()).unwrap();
    let mut task = Task::from_spec(&spec, &Limits::default()).unwrap();
    assert_eq!(task.control_task.kind, TaskKind::Pose);
    assert_no_allocation(&task, 500);
    task.posture = Some(nullpath::control::Posture {
        reference: vec![0.0; task.robot.dof()],
        gain: 1.0,
    });
    assert_no_allocation(&task, 500);
    for kind in [TaskKind::PositionAxis, TaskKind::Orientation] {
        task.control_task.kind = kind;
        assert_no_allocation(&task, 200);
    }
}
