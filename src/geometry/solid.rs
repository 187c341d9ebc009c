//! A robot link's real collision solid, one URDF `<collision>` element: a
//! box, cylinder, sphere or capsule as parry's exact shape; a mesh as a
//! convex polyhedron when it is convex (its hull within
//! [`CONVEX_TOLERANCE_M`] of its surface), otherwise as its triangles
//! (parry's TriMesh and its BVH). [`Solid::proximity_to`] gives the signed
//! distance to an obstacle with witnesses and the normal.
//!
//! Accuracy: parry's contact query is exact for box, sphere and capsule
//! pairs and iterates (GJK when separated, EPA when penetrating) for the
//! others, to about 1e-6 m on curved shapes; a mesh's distance is that of
//! its nearest triangle. A penetration depth against a mesh that is not
//! convex is that of its deepest triangle, not of the solid it bounds.

use parry3d_f64::math::Pose as GPose;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{SharedShape, TriMesh};

use super::convert::{from_glam, pose_to_glam, to_glam};
use super::hull::convex_hull;
use super::Obstacle;
use crate::math::{Pose, Vec3};

/// Largest distance [m] of a mesh's convex hull from the mesh's surface for
/// the hull to stand in for it. It is the accuracy the clearance is held to
/// (the Coal oracle's, 1e-6 m): a looser tolerance would give the hull's
/// distance, up to that far below the mesh's.
pub const CONVEX_TOLERANCE_M: f64 = 1e-6;

/// Smallest hull volume [m^3] of a mesh solid: a 0.1 mm cube. A flatter
/// mesh encloses nothing a link could be made of.
pub const MIN_SOLID_VOLUME_M3: f64 = 1e-12;

/// Error bound [m] of parry's distance between two shapes that are both
/// polyhedra, boxes, spheres, capsules or triangles: GJK ends on a simplex
/// of the Minkowski difference there, so the answer is exact up to
/// rounding. Measured against Coal 3.0.3: 1.8e-8 m on the Panda's meshes
/// among MotionBenchMaker obstacles.
pub const POLYTOPE_DISTANCE_ERROR_M: f64 = 1e-6;

/// Error bound [m] of parry's distance when one shape is a cylinder or a
/// cone (a curved support map: GJK stops on its tolerance). Measured:
/// cylinder-sphere pairs equal the closed form to 2e-16 m (a test below);
/// on the primitive chain's cylinder-box and cylinder-cylinder pairs parry
/// and Coal 3.0.3 differ by up to 1.2e-5 m (`collision` tests). The bound
/// is taken above that difference.
pub const CURVED_DISTANCE_ERROR_M: f64 = 5e-5;

/// The distance error bound [m] of a parry shape, as one side of a pair:
/// [`CURVED_DISTANCE_ERROR_M`] for a cylinder or a cone, else
/// [`POLYTOPE_DISTANCE_ERROR_M`]. A pair's bound is the larger of its two
/// sides'.
pub(crate) fn distance_error_m(shape: &dyn parry3d_f64::shape::Shape) -> f64 {
    use parry3d_f64::shape::ShapeType;
    match shape.shape_type() {
        ShapeType::Cylinder | ShapeType::Cone | ShapeType::RoundCylinder | ShapeType::RoundCone => {
            CURVED_DISTANCE_ERROR_M
        }
        _ => POLYTOPE_DISTANCE_ERROR_M,
    }
}

/// What a solid is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SolidKind {
    /// A box.
    Box,
    /// A cylinder (URDF: along its local z).
    Cylinder,
    /// A sphere.
    Sphere,
    /// A capsule (along its local z).
    Capsule,
    /// A mesh that is convex: its convex polyhedron.
    ConvexMesh,
    /// A mesh that is not convex: its triangles.
    Mesh,
}

/// A collision solid with its pose in its owner's frame.
#[derive(Clone)]
pub struct Solid {
    kind: SolidKind,
    shape: SharedShape,
    /// A convex shape containing it, for lower bounds: the shape itself
    /// when convex, a mesh's convex hull otherwise.
    bound: SharedShape,
    /// The solid's pose in its owner's (link's) frame.
    pose_owner_solid: Pose,
    vertices: usize,
    hull_deviation_m: Option<f64>,
}

impl std::fmt::Debug for Solid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Solid")
            .field("kind", &self.kind)
            .field("pose_owner_solid", &self.pose_owner_solid)
            .field("vertices", &self.vertices)
            .field("hull_deviation_m", &self.hull_deviation_m)
            .finish()
    }
}

/// Signed distance [m] between a solid and an obstacle (negative:
/// penetration depth), with the witness points [m, world] and the unit
/// normal from the obstacle towards the solid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolidProximity {
    /// Signed distance [m].
    pub distance: f64,
    /// Witness on the solid [m].
    pub point_on_solid: Vec3,
    /// Witness on the obstacle [m].
    pub point_on_obstacle: Vec3,
    /// Unit normal from the obstacle towards the solid.
    pub normal: Vec3,
}

/// Why a mesh cannot be a solid.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SolidError {
    /// No triangle, or its points span no volume and no face.
    #[error("the mesh is degenerate (no triangle with an area)")]
    Degenerate,
    /// A vertex is not finite.
    #[error("a mesh vertex is not finite")]
    NotFinite,
    /// Its points lie in a plane (or on a line): a collision solid must
    /// enclose a volume.
    #[error("the mesh encloses no volume (its points are coplanar; its hull is below {MIN_SOLID_VOLUME_M3:e} m^3)")]
    NoVolume,
}

impl Solid {
    fn new(kind: SolidKind, shape: SharedShape, pose: Pose, vertices: usize) -> Self {
        Self {
            kind,
            bound: shape.clone(),
            shape,
            pose_owner_solid: pose,
            vertices,
            hull_deviation_m: None,
        }
    }

    /// A box of `size` [m] (full edge lengths) at `pose`.
    pub fn cuboid(size: &Vec3, pose: Pose) -> Self {
        let h = size * 0.5;
        Self::new(SolidKind::Box, SharedShape::cuboid(h.x, h.y, h.z), pose, 8)
    }

    /// A sphere of `radius` [m] at `pose`.
    pub fn sphere(radius: f64, pose: Pose) -> Self {
        Self::new(SolidKind::Sphere, SharedShape::ball(radius), pose, 0)
    }

    /// A cylinder of `radius` and `length` [m] along the local z of `pose`
    /// (URDF's convention; parry's cylinders run along y).
    pub fn cylinder(radius: f64, length: f64, pose: Pose) -> Self {
        let y_to_z =
            crate::math::Rot3::from_axis_angle(&Vec3::x_axis(), std::f64::consts::FRAC_PI_2);
        let pose = pose * Pose::from_parts(nalgebra::Translation3::identity(), y_to_z);
        Self::new(
            SolidKind::Cylinder,
            SharedShape::cylinder(0.5 * length, radius),
            pose,
            0,
        )
    }

    /// A capsule of `radius` and axis `length` [m] along the local z of `pose`.
    pub fn capsule(radius: f64, length: f64, pose: Pose) -> Self {
        Self::new(
            SolidKind::Capsule,
            SharedShape::capsule_z(0.5 * length, radius),
            pose,
            0,
        )
    }

    /// A mesh (vertices [m] in the frame of `pose`): its convex polyhedron
    /// when its hull is within [`CONVEX_TOLERANCE_M`] of its surface,
    /// otherwise its triangles.
    ///
    /// # Errors
    /// [`SolidError`] for a mesh without a triangle of area or with a
    /// vertex that is not finite.
    pub fn mesh(vertices: &[Vec3], triangles: &[[u32; 3]], pose: Pose) -> Result<Self, SolidError> {
        if !vertices.iter().all(|v| v.iter().all(|x| x.is_finite())) {
            return Err(SolidError::NotFinite);
        }
        let tris: Vec<[u32; 3]> = triangles
            .iter()
            .copied()
            .filter(|t| {
                if !t.iter().all(|&i| (i as usize) < vertices.len()) {
                    return false;
                }
                let [a, b, c] = t.map(|i| vertices[i as usize]);
                (b - a).cross(&(c - a)).norm() > 1e-18
            })
            .collect();
        if tris.is_empty() {
            return Err(SolidError::Degenerate);
        }
        let points: Vec<_> = vertices.iter().map(to_glam).collect();
        let ours = convex_hull(vertices);
        let volume = ours.as_ref().map_or(0.0, |h| h.volume());
        if volume.is_nan() || volume < MIN_SOLID_VOLUME_M3 {
            return Err(SolidError::NoVolume);
        }
        let deviation = ours.and_then(|hull| {
            let surface = TriMesh::new(points.clone(), tris.clone()).ok()?;
            Some(hull_deviation(&hull.vertices, &hull.triangles, &surface))
        });
        let convex = deviation.is_some_and(|d| d <= CONVEX_TOLERANCE_M);
        let hull = SharedShape::convex_hull(&points);
        let mut solid = match (convex, hull) {
            (true, Some(shape)) => Self::new(SolidKind::ConvexMesh, shape, pose, vertices.len()),
            (_, hull) => {
                let mut solid = Self::new(
                    SolidKind::Mesh,
                    SharedShape::trimesh(points, tris).map_err(|_| SolidError::Degenerate)?,
                    pose,
                    vertices.len(),
                );
                // Without a hull (a flat mesh) the triangles bound themselves.
                if let Some(hull) = hull {
                    solid.bound = hull;
                }
                solid
            }
        };
        solid.hull_deviation_m = deviation;
        Ok(solid)
    }

    /// What it is.
    pub fn kind(&self) -> SolidKind {
        self.kind
    }

    /// Its pose in its owner's frame.
    pub fn pose_owner_solid(&self) -> &Pose {
        &self.pose_owner_solid
    }

    /// Vertices of its mesh (8 for a box, 0 for a round primitive).
    pub fn vertices(&self) -> usize {
        self.vertices
    }

    /// For a mesh, the largest distance [m] of its convex hull from its
    /// surface (measured at the hull's vertices, edge midpoints and face
    /// centroids): 0 for a convex mesh.
    pub fn hull_deviation_m(&self) -> Option<f64> {
        self.hull_deviation_m
    }

    /// Whether the solid is convex.
    pub fn is_convex(&self) -> bool {
        self.kind != SolidKind::Mesh
    }

    /// Its parry shape (in the frame of [`Self::pose_owner_solid`]).
    pub(crate) fn shape(&self) -> &dyn parry3d_f64::shape::Shape {
        self.shape.as_ref()
    }

    /// A convex parry shape that contains it (same frame): itself when
    /// convex, a mesh's convex hull otherwise. Its distances are lower
    /// bounds of the solid's, at the cost of one GJK instead of a
    /// triangle BVH.
    pub(crate) fn bound_shape(&self) -> &dyn parry3d_f64::shape::Shape {
        self.bound.as_ref()
    }

    /// The error bound [m] of its distances to `other`
    /// ([`POLYTOPE_DISTANCE_ERROR_M`], [`CURVED_DISTANCE_ERROR_M`]).
    pub(crate) fn distance_error_m(&self, other: &dyn parry3d_f64::shape::Shape) -> f64 {
        distance_error_m(self.shape.as_ref()).max(distance_error_m(other))
    }

    /// Signed distance, witnesses and normal to `obstacle` (at its spec
    /// pose), the solid's owner at `pose_w_owner`.
    pub fn proximity_to(&self, pose_w_owner: &Pose, obstacle: &Obstacle) -> SolidProximity {
        let (shape, rotation, translation) = obstacle.shape.collider();
        let obstacle_pose = pose_to_glam(&rotation, &translation);
        self.proximity_to_shape(pose_w_owner, &obstacle_pose, shape.as_ref())
    }

    /// Signed distance, witnesses and normal to another solid.
    pub fn proximity_to_solid(
        &self,
        pose_w_owner: &Pose,
        other: &Solid,
        pose_w_other_owner: &Pose,
    ) -> SolidProximity {
        let p = pose_w_other_owner * other.pose_owner_solid;
        let other_pose = pose_to_glam(&p.rotation, &p.translation.vector);
        self.proximity_to_shape(pose_w_owner, &other_pose, other.shape.as_ref())
    }

    /// Whether the solid and another one overlap or touch (parry's
    /// intersection test: cheaper than the distance; for two meshes kept as
    /// triangles, whether their surfaces meet). A pair parry does not
    /// support counts as overlapping.
    pub fn intersects_solid(
        &self,
        pose_w_owner: &Pose,
        other: &Solid,
        pose_w_other_owner: &Pose,
    ) -> bool {
        let a = pose_w_owner * self.pose_owner_solid;
        let b = pose_w_other_owner * other.pose_owner_solid;
        parry3d_f64::query::intersection_test(
            &pose_to_glam(&a.rotation, &a.translation.vector),
            self.shape.as_ref(),
            &pose_to_glam(&b.rotation, &b.translation.vector),
            other.shape.as_ref(),
        )
        .map_or(true, |i| i.intersecting)
    }

    fn proximity_to_shape(
        &self,
        pose_w_owner: &Pose,
        other_pose: &GPose,
        other: &dyn parry3d_f64::shape::Shape,
    ) -> SolidProximity {
        let p = pose_w_owner * self.pose_owner_solid;
        let pose = pose_to_glam(&p.rotation, &p.translation.vector);
        let contact =
            parry3d_f64::query::contact(&pose, self.shape.as_ref(), other_pose, other, f64::MAX)
                .ok()
                .flatten();
        match contact {
            Some(c) => SolidProximity {
                distance: c.dist,
                point_on_solid: from_glam(c.point1),
                point_on_obstacle: from_glam(c.point2),
                // parry's normal1 points from the solid to the other shape.
                normal: -from_glam(c.normal1),
            },
            // A pair parry's dispatcher does not support: report it as
            // touching, so that it is never taken for free.
            None => SolidProximity {
                distance: f64::NEG_INFINITY,
                point_on_solid: p.translation.vector,
                point_on_obstacle: p.translation.vector,
                normal: Vec3::z(),
            },
        }
    }
}

/// The largest distance [m] from `surface` of the hull's vertices, edge
/// midpoints and face centroids.
fn hull_deviation(vertices: &[Vec3], triangles: &[[u32; 3]], surface: &TriMesh) -> f64 {
    let identity = GPose::IDENTITY;
    let away = |p: &Vec3| {
        let proj = surface.project_point(&identity, to_glam(p), false);
        (from_glam(proj.point) - p).norm()
    };
    let mut worst = 0.0_f64;
    for t in triangles {
        let [a, b, c] = t.map(|i| vertices[i as usize]);
        for p in [
            a,
            (a + b) * 0.5,
            (b + c) * 0.5,
            (c + a) * 0.5,
            (a + b + c) / 3.0,
        ] {
            worst = worst.max(away(&p));
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Obstacle, ObstacleShape};
    use approx::assert_relative_eq;

    fn sphere_at(center: Vec3, radius: f64) -> Obstacle {
        Obstacle {
            name: "s".into(),
            shape: ObstacleShape::Sphere { center, radius },
        }
    }

    /// A box mesh of half extents h: 8 vertices, 12 outward triangles.
    fn box_mesh(h: Vec3) -> (Vec<Vec3>, Vec<[u32; 3]>) {
        let v: Vec<Vec3> = (0..8)
            .map(|i| {
                Vec3::new(
                    if i & 1 == 0 { -h.x } else { h.x },
                    if i & 2 == 0 { -h.y } else { h.y },
                    if i & 4 == 0 { -h.z } else { h.z },
                )
            })
            .collect();
        let t = vec![
            [0, 2, 1],
            [1, 2, 3],
            [4, 5, 6],
            [5, 7, 6],
            [0, 1, 4],
            [1, 5, 4],
            [2, 6, 3],
            [3, 6, 7],
            [0, 4, 2],
            [2, 4, 6],
            [1, 3, 5],
            [3, 7, 5],
        ];
        (v, t)
    }

    #[test]
    fn primitives_give_exact_distances_witnesses_and_normals() {
        let o = sphere_at(Vec3::new(1.0, 0.0, 0.0), 0.1);
        let at = |x: f64| Pose::translation(x, 0.0, 0.0);
        let b = Solid::cuboid(&Vec3::new(0.2, 0.4, 0.6), Pose::identity());
        let p = b.proximity_to(&Pose::identity(), &o);
        assert_relative_eq!(p.distance, 1.0 - 0.1 - 0.1, epsilon = 1e-12);
        assert_relative_eq!(p.point_on_solid, Vec3::new(0.1, 0.0, 0.0), epsilon = 1e-12);
        assert_relative_eq!(p.normal, Vec3::new(-1.0, 0.0, 0.0), epsilon = 1e-12);
        let s = Solid::sphere(0.2, Pose::identity());
        assert_relative_eq!(s.proximity_to(&at(0.5), &o).distance, 0.2, epsilon = 1e-12);
        // Penetration: negative, the depth.
        assert_relative_eq!(s.proximity_to(&at(0.8), &o).distance, -0.1, epsilon = 1e-12);
        // A URDF cylinder runs along z: 0.5 long, so its cap is at z = 0.25.
        let c = Solid::cylinder(0.05, 0.5, Pose::identity());
        let above = sphere_at(Vec3::new(0.0, 0.0, 1.0), 0.1);
        assert_relative_eq!(
            c.proximity_to(&Pose::identity(), &above).distance,
            0.65,
            epsilon = 1e-6
        );
        assert_relative_eq!(
            c.proximity_to(&Pose::identity(), &o).distance,
            0.85,
            epsilon = 1e-6
        );
        let k = Solid::capsule(0.05, 0.5, Pose::identity());
        assert_relative_eq!(
            k.proximity_to(&Pose::identity(), &above).distance,
            0.6,
            epsilon = 1e-9
        );
    }

    #[test]
    fn a_convex_mesh_is_its_polyhedron_and_a_concave_one_its_triangles() {
        let (v, t) = box_mesh(Vec3::new(0.1, 0.2, 0.3));
        let m = Solid::mesh(&v, &t, Pose::identity()).unwrap();
        assert_eq!(m.kind(), SolidKind::ConvexMesh);
        assert!(m.hull_deviation_m().unwrap() < 1e-12);
        let o = sphere_at(Vec3::new(1.0, 0.0, 0.0), 0.1);
        assert_relative_eq!(
            m.proximity_to(&Pose::identity(), &o).distance,
            0.8,
            epsilon = 1e-9
        );
        // Two boxes 1 m apart in one mesh: the hull spans the gap.
        let (mut v2, mut t2) = (v.clone(), t.clone());
        v2.extend(v.iter().map(|p| p + Vec3::new(0.0, 0.0, 1.0)));
        t2.extend(t.iter().map(|x| x.map(|i| i + 8)));
        let two = Solid::mesh(&v2, &t2, Pose::identity()).unwrap();
        assert_eq!(two.kind(), SolidKind::Mesh);
        assert!(two.hull_deviation_m().unwrap() > 0.05);
        // Between the boxes: free for the mesh, inside its hull.
        let between = sphere_at(Vec3::new(0.0, 0.0, 0.5), 0.05);
        assert_relative_eq!(
            two.proximity_to(&Pose::identity(), &between).distance,
            0.15,
            epsilon = 1e-9
        );
        assert!(matches!(
            Solid::mesh(&v, &[], Pose::identity()),
            Err(SolidError::Degenerate)
        ));
    }

    /// A mesh whose points are coplanar encloses no volume: refused.
    #[test]
    fn a_flat_mesh_is_refused() {
        let v = [
            Vec3::zeros(),
            Vec3::new(0.1, 0.0, 0.0),
            Vec3::new(0.1, 0.1, 0.0),
            Vec3::new(0.0, 0.1, 0.0),
        ];
        assert!(matches!(
            Solid::mesh(&v, &[[0, 1, 2], [0, 2, 3]], Pose::identity()),
            Err(SolidError::NoVolume)
        ));
        // Out-of-range indices are dropped, never read.
        assert!(matches!(
            Solid::mesh(&v, &[[0, 1, 9]], Pose::identity()),
            Err(SolidError::Degenerate)
        ));
    }

    /// parry's distance from a cylinder to a sphere against the closed
    /// form, at 2,000 placements around and along it: within
    /// CURVED_DISTANCE_ERROR_M (the error bound the certificate subtracts).
    #[test]
    fn cylinder_distances_are_within_their_error_bound() {
        let (radius, length) = (0.06, 0.3);
        let cyl = Solid::cylinder(radius, length, Pose::identity());
        let mut rng = crate::math::Lcg::new(11);
        let mut worst = 0.0_f64;
        for _ in 0..2000 {
            let c = Vec3::new(
                rng.uniform(-0.4, 0.4),
                rng.uniform(-0.4, 0.4),
                rng.uniform(-0.5, 0.5),
            );
            let r = rng.uniform(0.01, 0.1);
            // The closed form: the point's distance from the solid cylinder
            // (radial and axial excess), less the sphere's radius.
            let radial = (c.x * c.x + c.y * c.y).sqrt() - radius;
            let axial = c.z.abs() - 0.5 * length;
            let outside = Vec3::new(radial.max(0.0), axial.max(0.0), 0.0).norm();
            if outside <= r + 1e-3 {
                continue;
            }
            let want = outside - r;
            let (shape, rot, t) = sphere_at(c, r).shape.collider();
            // The shape in the solid's frame: parry's y axis turned onto z.
            let pose = cyl.pose_owner_solid();
            let got = parry3d_f64::query::distance(
                &pose_to_glam(&pose.rotation, &pose.translation.vector),
                cyl.bound_shape(),
                &pose_to_glam(&rot, &t),
                shape.as_ref(),
            )
            .unwrap()
            .distance;
            worst = worst.max((got - want).abs());
        }
        println!("cylinder-sphere: parry within {worst:.1e} m of the closed form");
        assert!(worst <= CURVED_DISTANCE_ERROR_M, "{worst}");
    }
}
