//! Convex hulls of point sets (parry's quickhull) in nalgebra types, for
//! fitting link capsules and measuring how tight they are.

use super::convert::{from_glam, to_glam};
use crate::math::Vec3;

/// A closed convex polytope: vertices and outward-wound triangles.
#[derive(Clone, Debug)]
pub struct Hull {
    /// Hull vertices [m].
    pub vertices: Vec<Vec3>,
    /// Triangles (indices into `vertices`).
    pub triangles: Vec<[u32; 3]>,
}

/// The convex hull of `points`, or `None` when they are fewer than four or
/// flat (no volume).
pub fn convex_hull(points: &[Vec3]) -> Option<Hull> {
    if points.len() < 4 || !points.iter().all(|p| p.iter().all(|v| v.is_finite())) {
        return None;
    }
    let glam: Vec<_> = points.iter().map(to_glam).collect();
    let (vertices, triangles) = parry3d_f64::transformation::try_convex_hull(&glam).ok()?;
    let hull = Hull {
        vertices: vertices.into_iter().map(from_glam).collect(),
        triangles,
    };
    (hull.triangles.len() >= 4 && hull.volume() > 0.0).then_some(hull)
}

impl Hull {
    /// Enclosed volume [m^3] (divergence theorem about the vertex centroid).
    pub fn volume(&self) -> f64 {
        let c = self.vertices.iter().sum::<Vec3>() / self.vertices.len().max(1) as f64;
        let v: f64 = self
            .triangles
            .iter()
            .map(|t| {
                let [a, b, d] = t.map(|i| self.vertices[i as usize] - c);
                a.dot(&b.cross(&d))
            })
            .sum();
        (v / 6.0).abs()
    }

    /// Every edge once, as vertex index pairs (i < j).
    pub fn edges(&self) -> Vec<(u32, u32)> {
        let mut e: Vec<(u32, u32)> = self
            .triangles
            .iter()
            .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
            .map(|(i, j)| (i.min(j), i.max(j)))
            .collect();
        e.sort_unstable();
        e.dedup();
        e
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_cube_hull_volume_is_one() {
        let mut pts = Vec::new();
        for i in 0..8 {
            pts.push(Vec3::new(
                (i & 1) as f64,
                ((i >> 1) & 1) as f64,
                ((i >> 2) & 1) as f64,
            ));
        }
        pts.push(Vec3::new(0.5, 0.5, 0.5));
        let hull = convex_hull(&pts).unwrap();
        assert_eq!(hull.vertices.len(), 8);
        assert!((hull.volume() - 1.0).abs() < 1e-12);
        assert_eq!(hull.edges().len(), 18); // 12 cube edges + 6 face diagonals
        assert!(convex_hull(&pts[..3]).is_none());
    }
}
