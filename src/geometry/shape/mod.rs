//! One interface for every obstacle kind.
//!
//! Each kind lives in its own file (`sphere`, `capsule`, `cylinder`,
//! `cuboid`, `mesh` (also convex hulls), `point_cloud`) and supplies the same operations:
//! validation, its [`Placed`] geometry (what the queries see: world box,
//! exact signed distance to a capsule with witnesses and normal, a certified
//! lower bound for the broad phase, translation by a motion), its rapier
//! collider, its content bits for the canonical order, a bounding ball and
//! an [`Outline`] for the plots and the viewer. [`ObstacleShape`]'s methods
//! below are the one dispatch point; no other module matches on the kinds.
//!
//! A shape whose exact routine declines a case (the link axis inside a
//! solid primitive) falls back to parry's GJK/EPA ([`fallback`]), whose
//! accuracy is stated and tested there.

pub(crate) mod bvh;
pub mod cache;
mod capsule;
mod cuboid;
mod cylinder;
pub(crate) mod fallback;
pub mod mesh;
pub mod point_cloud;
mod sphere;

pub use bvh::{take_search_stats, SearchStats};
pub use mesh::{MeshError, TriMesh};
pub use point_cloud::{CloudError, PointCloud};
use std::sync::Arc;

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::shape::SharedShape;

use super::convert::to_glam;
use super::exact::{distance_capsule_core, lower_bound_capsule_core, Core, Proximity};
use crate::math::{Rot3, Vec3};

/// Errors while building a scene.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum GeometryError {
    /// A size is not finite or outside [`MIN_SIZE_M`, `MAX_SIZE_M`].
    #[error("obstacle {index}: {what} must be in [1e-9, 1e6] [m]")]
    BadSize {
        /// Obstacle index.
        index: usize,
        /// The offending quantity.
        what: &'static str,
    },
    /// A position is not finite or beyond +-[`MAX_COORD_M`], or a direction
    /// is not finite or zero.
    #[error(
        "obstacle {index}: {what} must be finite, within +-1e6 [m] (and non-zero for an axis)"
    )]
    BadVector {
        /// Obstacle index.
        index: usize,
        /// The offending quantity.
        what: &'static str,
    },
}

/// Largest absolute coordinate of an obstacle position [m]: the exact
/// routines are tested over this whole range (`task::domain` documents it).
pub const MAX_COORD_M: f64 = 1e6;
/// Smallest obstacle size (radius, height, half extent) [m].
pub const MIN_SIZE_M: f64 = 1e-9;
/// Largest obstacle size [m].
pub const MAX_SIZE_M: f64 = 1e6;

/// Padding [m] of every world box against rounding in its computation.
const AABB_PAD: f64 = 1e-9;

/// Shape and placement of an obstacle (world frame, metres).
#[derive(Clone, Debug, PartialEq)]
pub enum ObstacleShape {
    /// Solid finite cylinder.
    Cylinder {
        /// Centre [m].
        center: Vec3,
        /// Axis direction (normalised on construction).
        axis: Vec3,
        /// Radius [m].
        radius: f64,
        /// Full height along the axis [m].
        height: f64,
    },
    /// Ball.
    Sphere {
        /// Centre [m].
        center: Vec3,
        /// Radius [m].
        radius: f64,
    },
    /// Capsule around the segment from-to.
    Capsule {
        /// First axis endpoint [m].
        from: Vec3,
        /// Second axis endpoint [m].
        to: Vec3,
        /// Radius [m].
        radius: f64,
    },
    /// Oriented box.
    Box {
        /// Centre [m].
        center: Vec3,
        /// Half extents along the box's own axes [m].
        half_extents: Vec3,
        /// Orientation: p_world = rotation * p_box + center.
        rotation: Rot3,
    },
    /// Triangle mesh (closed: signed; open: unsigned), posed:
    /// p_world = rotation * p_mesh + translation.
    Mesh {
        /// The mesh in its own frame (shared, built once).
        mesh: Arc<TriMesh>,
        /// Rotation mesh -> world.
        rotation: Rot3,
        /// Translation [m].
        translation: Vec3,
    },
    /// Balls around the points of a cloud (world frame).
    PointCloud {
        /// The cloud (shared, built once).
        cloud: Arc<PointCloud>,
    },
}

/// A parry shape and its world pose (rotation, translation [m]).
pub(crate) type Collider = (SharedShape, Rot3, Vec3);

/// What the plots and the viewer draw of an obstacle (world frame [m]).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Outline {
    /// A ball: a circle in every view.
    Ball {
        /// Centre [m].
        center: Vec3,
        /// Radius [m].
        radius: f64,
    },
    /// A capsule: a stadium in every view.
    Capsule {
        /// First axis endpoint [m].
        from: Vec3,
        /// Second axis endpoint [m].
        to: Vec3,
        /// Radius [m].
        radius: f64,
    },
    /// A convex body: the projection's outline is the hull of these points.
    Hull(Vec<Vec3>),
    /// A triangle mesh [m].
    Mesh {
        /// Vertices [m].
        vertices: Vec<Vec3>,
        /// Triangles (vertex indices).
        triangles: Vec<[u32; 3]>,
    },
    /// Balls of one radius around points [m].
    Points {
        /// Centres [m].
        points: Vec<Vec3>,
        /// Radius [m].
        radius: f64,
    },
}

/// An obstacle's geometry placed in the world, as the queries see it.
#[derive(Clone, Debug)]
pub(crate) enum Placed {
    /// A convex core inflated by a radius [m] (the primitives).
    Core(Core, f64),
    /// A posed triangle mesh.
    Mesh(mesh::PlacedMesh),
    /// A moved point cloud.
    Cloud(point_cloud::PlacedCloud),
}

impl Placed {
    /// World axis-aligned box [m] around the geometry, padded.
    pub(crate) fn aabb(&self) -> Aabb {
        match self {
            Placed::Core(core, core_radius) => core_aabb(core, *core_radius),
            Placed::Mesh(m) => m.aabb(),
            Placed::Cloud(c) => c.aabb(),
        }
    }

    /// Exact signed distance, witnesses and normal to the capsule (axis
    /// a_w-b_w, `radius`) [m], or `None` where the shape has no exact
    /// answer (the caller asks [`fallback`]).
    #[inline]
    pub(crate) fn distance_capsule(
        &self,
        a_w: &Vec3,
        b_w: &Vec3,
        radius: f64,
    ) -> Option<Proximity> {
        match self {
            Placed::Core(core, core_radius) => {
                distance_capsule_core(a_w, b_w, radius, core, *core_radius)
            }
            Placed::Mesh(m) => Some(m.distance_capsule(a_w, b_w, radius)),
            Placed::Cloud(c) => Some(c.distance_capsule(a_w, b_w, radius)),
        }
    }

    /// [`Placed::distance_capsule`] for a caller that has no use for a
    /// distance above `limit` [m]: `Some(None)` when the distance is
    /// certainly above `limit` (the mesh and cloud searches then stop
    /// early; a primitive answers in full), otherwise as
    /// [`Placed::distance_capsule`]. A mesh uses the caller's `list` of the
    /// pair's near triangles, when given (the same answer).
    #[inline]
    pub(crate) fn distance_capsule_within(
        &self,
        a_w: &Vec3,
        b_w: &Vec3,
        radius: f64,
        limit: f64,
        list: Option<&mut mesh::NearList>,
    ) -> Option<Option<Proximity>> {
        match self {
            Placed::Core(..) => self.distance_capsule(a_w, b_w, radius).map(Some),
            Placed::Mesh(m) => Some(m.distance_capsule_within(a_w, b_w, radius, limit, list)),
            Placed::Cloud(c) => Some(c.distance_capsule_within(a_w, b_w, radius, limit)),
        }
    }

    /// A certified lower bound [m] of the signed distance to the capsule
    /// (also where [`Placed::distance_capsule`] declines).
    #[inline]
    pub(crate) fn lower_bound_capsule(&self, a_w: &Vec3, b_w: &Vec3, radius: f64) -> f64 {
        match self {
            Placed::Core(core, core_radius) => {
                lower_bound_capsule_core(a_w, b_w, radius, core, *core_radius)
            }
            Placed::Mesh(m) => m.lower_bound_capsule(a_w, b_w, radius),
            Placed::Cloud(c) => c.lower_bound_capsule(a_w, b_w, radius),
        }
    }

    /// The geometry moved by `d` [m].
    pub(crate) fn translated(&self, d: &Vec3) -> Placed {
        match self {
            Placed::Core(core, r) => Placed::Core(translated_core(core, d), *r),
            Placed::Mesh(m) => Placed::Mesh(m.translated(d)),
            Placed::Cloud(c) => Placed::Cloud(c.translated(d)),
        }
    }
}

/// World axis-aligned box [m] of a core inflated by its radius, padded.
fn core_aabb(core: &Core, core_radius: f64) -> Aabb {
    let (center, half) = match core {
        Core::Point(c) => (*c, Vec3::zeros()),
        Core::Segment { a, b } => ((a + b) / 2.0, (b - a).abs() / 2.0),
        Core::Cylinder {
            center,
            axis,
            radius,
            half_height,
        } => {
            let u = axis.normalize();
            // Extent of a disc of radius r with normal u along axis i: r sqrt(1 - u_i^2).
            let half =
                u.map(|ui| ui.abs() * half_height + radius * (1.0 - ui * ui).max(0.0).sqrt());
            (*center, half)
        }
        Core::Cuboid {
            center,
            rotation,
            half_extents,
        } => (*center, rotation.abs() * half_extents),
    };
    let half = half.add_scalar(core_radius + AABB_PAD);
    Aabb::new(to_glam(&(center - half)), to_glam(&(center + half)))
}

/// The core moved by `d` [m].
fn translated_core(core: &Core, d: &Vec3) -> Core {
    match *core {
        Core::Point(p) => Core::Point(p + d),
        Core::Segment { a, b } => Core::Segment { a: a + d, b: b + d },
        Core::Cylinder {
            center,
            axis,
            radius,
            half_height,
        } => Core::Cylinder {
            center: center + d,
            axis,
            radius,
            half_height,
        },
        Core::Cuboid {
            center,
            rotation,
            half_extents,
        } => Core::Cuboid {
            center: center + d,
            rotation,
            half_extents,
        },
    }
}

impl ObstacleShape {
    /// Check sizes and vectors of obstacle `index`; returns the shape with
    /// a unit cylinder axis.
    pub(crate) fn validated(&self, index: usize) -> Result<ObstacleShape, GeometryError> {
        match self {
            ObstacleShape::Cylinder {
                center,
                axis,
                radius,
                height,
            } => cylinder::validated(index, center, axis, *radius, *height),
            ObstacleShape::Sphere { center, radius } => sphere::validated(index, center, *radius),
            ObstacleShape::Capsule { from, to, radius } => {
                capsule::validated(index, from, to, *radius)
            }
            ObstacleShape::Box {
                center,
                half_extents,
                rotation,
            } => cuboid::validated(index, center, half_extents, rotation),
            ObstacleShape::Mesh {
                mesh,
                rotation,
                translation,
            } => mesh::validated(index, mesh, rotation, translation),
            ObstacleShape::PointCloud { cloud } => point_cloud::validated(index, cloud),
        }
    }

    /// The geometry the queries see (at the spec position).
    pub(crate) fn placed(&self) -> Placed {
        match self {
            ObstacleShape::Cylinder {
                center,
                axis,
                radius,
                height,
            } => cylinder::placed(center, axis, *radius, *height),
            ObstacleShape::Sphere { center, radius } => sphere::placed(center, *radius),
            ObstacleShape::Capsule { from, to, radius } => capsule::placed(from, to, *radius),
            ObstacleShape::Box {
                center,
                half_extents,
                rotation,
            } => cuboid::placed(center, half_extents, rotation),
            ObstacleShape::Mesh {
                mesh,
                rotation,
                translation,
            } => mesh::placed(mesh, rotation, translation),
            ObstacleShape::PointCloud { cloud } => point_cloud::placed(cloud),
        }
    }

    /// The parry shape and its world pose (the rapier collider).
    pub(crate) fn collider(&self) -> Collider {
        match self {
            ObstacleShape::Cylinder {
                center,
                axis,
                radius,
                height,
            } => cylinder::collider(center, axis, *radius, *height),
            ObstacleShape::Sphere { center, radius } => sphere::collider(center, *radius),
            ObstacleShape::Capsule { from, to, radius } => capsule::collider(from, to, *radius),
            ObstacleShape::Box {
                center,
                half_extents,
                rotation,
            } => cuboid::collider(center, half_extents, rotation),
            ObstacleShape::Mesh {
                mesh,
                rotation,
                translation,
            } => mesh::collider(mesh, rotation, translation),
            ObstacleShape::PointCloud { cloud } => point_cloud::collider(cloud),
        }
    }

    /// The bits of the shape's parameters, kind first (for the canonical
    /// order of obstacles).
    pub(crate) fn bits(&self, out: &mut Vec<u64>) {
        let mut put = |tag: u64, values: &[f64]| {
            out.push(tag);
            out.extend(values.iter().map(|v| v.to_bits()));
        };
        match self {
            ObstacleShape::Cylinder {
                center,
                axis,
                radius,
                height,
            } => cylinder::bits(center, axis, *radius, *height, &mut put),
            ObstacleShape::Sphere { center, radius } => sphere::bits(center, *radius, &mut put),
            ObstacleShape::Capsule { from, to, radius } => {
                capsule::bits(from, to, *radius, &mut put)
            }
            ObstacleShape::Box {
                center,
                half_extents,
                rotation,
            } => cuboid::bits(center, half_extents, rotation, &mut put),
            ObstacleShape::Mesh {
                mesh,
                rotation,
                translation,
            } => mesh::bits(mesh, rotation, translation, &mut put),
            ObstacleShape::PointCloud { cloud } => point_cloud::bits(cloud, &mut put),
        }
    }

    /// Centre [m] and radius [m] of a ball around the obstacle.
    pub fn bounding_ball(&self) -> (Vec3, f64) {
        match self {
            ObstacleShape::Cylinder {
                center,
                radius,
                height,
                ..
            } => cylinder::bounding_ball(center, *radius, *height),
            ObstacleShape::Sphere { center, radius } => sphere::bounding_ball(center, *radius),
            ObstacleShape::Capsule { from, to, radius } => {
                capsule::bounding_ball(from, to, *radius)
            }
            ObstacleShape::Box {
                center,
                half_extents,
                ..
            } => cuboid::bounding_ball(center, half_extents),
            ObstacleShape::Mesh {
                mesh,
                rotation,
                translation,
            } => mesh::bounding_ball(mesh, rotation, translation),
            ObstacleShape::PointCloud { cloud } => point_cloud::bounding_ball(cloud),
        }
    }

    /// What the plots and the viewer draw (world frame [m]).
    pub fn outline(&self) -> Outline {
        match self {
            ObstacleShape::Cylinder {
                center,
                axis,
                radius,
                height,
            } => cylinder::outline(center, axis, *radius, *height),
            ObstacleShape::Sphere { center, radius } => sphere::outline(center, *radius),
            ObstacleShape::Capsule { from, to, radius } => capsule::outline(from, to, *radius),
            ObstacleShape::Box {
                center,
                half_extents,
                rotation,
            } => cuboid::outline(center, half_extents, rotation),
            ObstacleShape::Mesh {
                mesh,
                rotation,
                translation,
            } => mesh::outline(mesh, rotation, translation),
            ObstacleShape::PointCloud { cloud } => point_cloud::outline(cloud),
        }
    }
}

/// `v` scaled to unit length, or None when it is not finite or shorter than
/// 1e-12 m. Scaled by its largest component first, so that huge finite
/// vectors (1e300) do not overflow to an infinite norm.
pub(crate) fn unit_vector(v: &Vec3) -> Option<Vec3> {
    if !finite(v) {
        return None;
    }
    let m = v.amax();
    if m.is_nan() || m == 0.0 {
        return None;
    }
    let scaled = v / m;
    let n = scaled.norm();
    (m * n > 1e-12).then(|| scaled / n)
}

/// Every component finite.
pub(crate) fn finite(v: &Vec3) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// A position inside the domain: finite, each coordinate within +-[`MAX_COORD_M`].
pub(crate) fn in_domain(v: &Vec3) -> bool {
    v.iter().all(|x| x.is_finite() && x.abs() <= MAX_COORD_M)
}

/// A size inside the domain [`MIN_SIZE_M`, `MAX_SIZE_M`].
pub(crate) fn positive(x: f64) -> bool {
    x.is_finite() && (MIN_SIZE_M..=MAX_SIZE_M).contains(&x)
}

/// Two unit vectors completing `axis` (unit) to an orthonormal basis.
pub(crate) fn basis(axis: &Vec3) -> (Vec3, Vec3) {
    let helper = if axis.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let u = axis.cross(&helper).normalize();
    let v = axis.cross(&u);
    (u, v)
}
