//! The scene and its clearance queries: obstacles as parry shapes in a
//! rapier collider set, exact link-obstacle distances with witness points
//! and normals ([`exact`]), and the closest pair with provable pruning.

mod convert;
pub mod exact;
mod world;

pub use exact::Proximity;
pub use world::{ClosestPair, GeometryError, Obstacle, ObstacleId, ObstacleShape, World};
