//! The scene and its clearance queries: obstacles as parry shapes in a
//! rapier collider set, exact link-obstacle distances with witness points
//! and normals ([`exact`]), and the closest pair with provable pruning.

pub mod broad_phase;
mod convert;
pub mod exact;
pub mod hull;
mod motion;
pub mod query;
mod scene;
mod world;

pub use broad_phase::{BroadPhase, ProximityCache};
pub use exact::Proximity;
pub use motion::Motion;
pub use query::{Counterpart, Pair};
pub use scene::{
    scale_scene, scale_scene_around, study_start_capsules, study_sweep_capsules, SceneOptions,
};
pub use world::{
    ClosestPair, GeometryError, Obstacle, ObstacleId, ObstacleShape, World, MAX_COORD_M,
    MAX_SIZE_M, MIN_SIZE_M,
};
