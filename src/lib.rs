#![doc = include_str!("../README.md")]
//!
//! # Where things are
//! - [`robot`]: URDF model, forward kinematics, position Jacobians.
//! - [`geometry`]: obstacles behind one shape interface (in a rapier
//!   collider set) and exact clearance queries.
//! - [`trajectory`]: the quintic time law and paths.
//! - [`control`]: the task-priority null-space law and the start IK.
//! - [`plan`]: goal-directed planning with certified motions (RRT-Connect,
//!   simplification, timing).
//! - [`task`]: the JSON task spec and its validation.
//! - [`sim`]: the stepping loop, samples and reports.
//! - [`scenes`]: reproducible scale scenes around the study (they run it).
//! - [`plot`]: figures of a run (SVG and PNG).
//! - [`service`]: the axum HTTP API.

pub mod collision;
pub mod control;
pub mod depth;
pub mod geometry;
pub mod math;
pub mod plan;
pub mod plot;
pub mod robot;
pub mod scenes;
pub mod service;
pub mod sim;
pub mod store;
pub mod task;
pub mod trajectory;
pub(crate) mod wire;

#[cfg(test)]
pub(crate) mod test_support;
