//! Bytes into meshes and point clouds, shared by the fuzz target
//! (`fuzz/fuzz_targets/shapes.rs`) and the corpus replay test
//! (`tests/it/props.rs`): vertices and points from raw f64 bit patterns
//! (NaN, infinities, huge and tiny values), triangles with any indices
//! (out of range, repeated: degenerate), empty sets; then capsule queries.
//! Every invariant is an assertion, so a violation is a crash the fuzzer
//! reports.
//!
//! Layout (little-endian, read until the bytes run out): byte 0 picks the
//! kind (even: mesh, odd: cloud) and byte 1 the count n (mod 64) of
//! vertices or points; then n points of 3 x f64, for a mesh one byte m
//! (mod 96) and m triangles of 3 x u16, then 3 x f64 of cloud radius /
//! voxel (a cloud); the rest is capsules of 7 x f64 (a, b, radius). Short
//! input reads as zeros.

use std::sync::Arc;

use nullpath::geometry::shape::{PointCloud, TriMesh};
use nullpath::geometry::{Obstacle, ObstacleId, ObstacleShape, World};
use nullpath::math::{Rot3, Vec3};

/// How far an input got.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Outcome {
    /// The mesh or cloud was refused (naming its field).
    Refused,
    /// Built and queried.
    Queried,
}

struct Reader<'a>(&'a [u8]);

impl Reader<'_> {
    fn bytes<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0u8; N];
        let n = self.0.len().min(N);
        out[..n].copy_from_slice(&self.0[..n]);
        self.0 = &self.0[n..];
        out
    }
    fn u8(&mut self) -> u8 {
        self.bytes::<1>()[0]
    }
    fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.bytes())
    }
    fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.bytes())
    }
    fn vec(&mut self) -> Vec3 {
        Vec3::new(self.f64(), self.f64(), self.f64())
    }
    fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// Feed `data` through mesh or cloud building and queries; panics on any
/// broken invariant.
pub(crate) fn shapes(data: &[u8]) -> Outcome {
    let mut r = Reader(data);
    let kind = r.u8();
    let n = usize::from(r.u8() % 64);
    let points: Vec<Vec3> = (0..n).map(|_| r.vec()).collect();
    let (shape, parts) = if kind % 2 == 0 {
        let m = usize::from(r.u8() % 96);
        let triangles: Vec<[u32; 3]> = (0..m)
            .map(|_| [r.u16(), r.u16(), r.u16()].map(u32::from))
            .collect();
        let mesh = match TriMesh::new(points.clone(), triangles.clone()) {
            Ok(mesh) => mesh,
            Err(e) => {
                assert!(e.field == "vertices" || e.field == "triangles", "{e}");
                let len = if e.field == "vertices" { n } else { m.max(1) };
                assert!(e.element < len, "{e} names no entry of {len}");
                return Outcome::Refused;
            }
        };
        // One open single-triangle mesh per triangle: the brute force.
        let parts: Vec<ObstacleShape> = mesh
            .triangles()
            .iter()
            .map(|t| {
                let single =
                    TriMesh::new(points.clone(), vec![*t]).expect("a triangle of a valid mesh");
                ObstacleShape::Mesh {
                    mesh: Arc::new(single),
                    rotation: Rot3::identity(),
                    translation: Vec3::zeros(),
                }
            })
            .collect();
        let shape = ObstacleShape::Mesh {
            mesh: Arc::new(mesh),
            rotation: Rot3::identity(),
            translation: Vec3::zeros(),
        };
        (shape, parts)
    } else {
        let (radius, voxel, use_voxel) = (r.f64(), r.f64(), r.f64());
        let voxel = (use_voxel > 0.0).then_some(voxel);
        let cloud = match PointCloud::new(points.clone(), radius, voxel) {
            Ok(cloud) => cloud,
            Err(e) => {
                assert!(matches!(e.field, "points" | "radius" | "voxel_m"), "{e}");
                return Outcome::Refused;
            }
        };
        // One single-point cloud per (down-sampled) ball: the brute force
        // (none when a grown ball is beyond the accepted radius).
        let parts = (0..cloud.points().len())
            .map(|i| {
                let ball = PointCloud::new(vec![cloud.points()[i]], cloud.radius_of(i), None);
                ball.ok().map(|ball| ObstacleShape::PointCloud {
                    cloud: Arc::new(ball),
                })
            })
            .collect::<Option<Vec<_>>>()
            .unwrap_or_default();
        (
            ObstacleShape::PointCloud {
                cloud: Arc::new(cloud),
            },
            parts,
        )
    };
    let Ok(world) = World::new(&[Obstacle {
        name: "shape".into(),
        shape: shape.clone(),
    }]) else {
        return Outcome::Refused;
    };
    let closed = matches!(&shape, ObstacleShape::Mesh { mesh, .. } if mesh.is_closed());
    let n_parts = match &shape {
        ObstacleShape::Mesh { mesh, .. } => mesh.triangles().len(),
        ObstacleShape::PointCloud { cloud } => cloud.points().len(),
        _ => 0,
    };
    let parts: Vec<World> = parts
        .into_iter()
        .filter_map(|shape| {
            World::new(&[Obstacle {
                name: "part".into(),
                shape,
            }])
            .ok()
        })
        .collect();
    let mut capsules = 0;
    while !r.is_empty() && capsules < 8 {
        capsules += 1;
        let (a, b, radius) = (r.vec(), r.vec(), r.f64());
        // Link capsules as the robot gives them: finite, inside the domain.
        let ok = |v: &Vec3| v.iter().all(|x| x.is_finite() && x.abs() <= 10.0);
        if !ok(&a) || !ok(&b) || !(0.0..=1.0).contains(&radius) {
            continue;
        }
        let id = ObstacleId(0);
        let p = world.proximity(&a, &b, radius, id);
        assert!(p.distance.is_finite(), "distance {p:?}");
        assert!((p.normal.norm() - 1.0).abs() < 1e-9, "normal {p:?}");
        assert!(
            world.lower_bound(&a, &b, radius, id) <= p.distance,
            "lower bound above {p:?}"
        );
        // The limited query: the same answer at or below the limit, None
        // only above it.
        let tol = 1e-9 * (1.0 + p.distance.abs());
        for limit in [
            p.distance - 1e-3,
            p.distance,
            p.distance + 1e-3,
            f64::INFINITY,
        ] {
            match world.proximity_within(&a, &b, radius, id, limit) {
                Some(q) => assert!(
                    (q.distance - p.distance).abs() <= tol,
                    "within {limit}: {q:?} vs {p:?}"
                ),
                None => assert!(p.distance > limit - tol, "None within {limit} for {p:?}"),
            }
        }
        // The exact minimum over the parts (the unsigned axis distance for
        // a closed mesh, whose sign comes from its inside).
        let brute = parts
            .iter()
            .map(|w| w.proximity(&a, &b, radius, ObstacleId(0)).distance)
            .fold(f64::INFINITY, f64::min);
        let got = if closed {
            (p.distance + radius).abs() - radius
        } else {
            p.distance
        };
        if brute.is_finite() && parts.len() == n_parts {
            assert!(
                (got - brute).abs() <= 1e-9 * (1.0 + brute.abs()),
                "{got} vs brute force {brute}"
            );
        }
    }
    Outcome::Queried
}
