//! Control laws: task-priority null-space control with the clearance
//! gradient, and damped-least-squares inverse kinematics for the start.

mod ik;
pub mod implicit;
mod law;
pub mod qp;
pub mod task;

pub use ik::{solve_position_ik, solve_task_ik, IkOptions, IkResult};
pub use law::{
    ClearanceEval, ControlMode, ControlOptions, Controller, ControllerError, GradientMode, Posture,
    PostureReport, SmoothStep, StepOutput,
};
pub use task::{ControlTask, TaskKind, TaskState};
