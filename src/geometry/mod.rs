//! The scene and its clearance queries: obstacles of every kind behind one
//! interface ([`shape`]), kept as data in [`World`] (with a rapier collider
//! set), exact link-obstacle distances with witness points and normals
//! ([`exact`]), and the queries ([`query`]: closest pair, pairs below a
//! limit, self pairs) with provable pruning through the broad phase.

pub mod broad_phase;
pub(crate) mod convert;
pub mod exact;
pub mod hull;
mod motion;
pub mod query;
pub mod shape;
pub mod solid;
mod world;

pub use broad_phase::{BroadPhase, ProximityCache};
pub use exact::Proximity;
pub use motion::Motion;
pub use query::{Counterpart, Pair};
pub use shape::{GeometryError, ObstacleShape, Outline, MAX_COORD_M, MAX_SIZE_M, MIN_SIZE_M};
pub use world::{ClosestPair, Obstacle, ObstacleId, World};
