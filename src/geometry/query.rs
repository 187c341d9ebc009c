//! Pairs of the clearance V: link-obstacle pairs (from [`super::World`])
//! and link-link (self-collision) pairs, with one type for both.

use super::exact::{closest_points_segment_segment, Proximity};
use super::world::{ClosestPair, ObstacleId};
use crate::math::Vec3;

/// What is on the other side of a pair from its link capsule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Counterpart {
    /// An obstacle of the world.
    Obstacle(ObstacleId),
    /// Another link capsule of the robot (index into `Robot::capsules`).
    Link(usize),
}

/// A pair of V: link capsule `capsule` and its counterpart.
///
/// For a link-link pair, `proximity.point_on_obstacle` is the witness on
/// the other capsule and `normal` points from it towards `capsule`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pair {
    /// Index of the link capsule (into `Robot::capsules`).
    pub capsule: usize,
    /// The other side.
    pub other: Counterpart,
    /// Distance, witnesses and normal.
    pub proximity: Proximity,
}

impl From<ClosestPair> for Pair {
    fn from(p: ClosestPair) -> Self {
        Self {
            capsule: p.capsule,
            other: Counterpart::Obstacle(p.obstacle),
            proximity: p.proximity,
        }
    }
}

impl Pair {
    /// The obstacle, for a link-obstacle pair.
    pub fn obstacle(&self) -> Option<ObstacleId> {
        match self.other {
            Counterpart::Obstacle(o) => Some(o),
            Counterpart::Link(_) => None,
        }
    }
}

/// Signed distance between capsule 1 (axis a1-b1, radius r1) and capsule 2
/// [m], closed form (Ericson, RTCD 5.1.9): witnesses on both surfaces,
/// normal from capsule 2 to capsule 1. When the axes cross, the normal is
/// perpendicular to both axes (any, if they are parallel).
pub fn proximity_capsule_capsule(
    a1: &Vec3,
    b1: &Vec3,
    r1: f64,
    a2: &Vec3,
    b2: &Vec3,
    r2: f64,
) -> Proximity {
    let (s, _, c1, c2) = closest_points_segment_segment(a1, b1, a2, b2);
    let d = c1 - c2;
    let len = d.norm();
    let normal = if len > 1e-15 {
        d / len
    } else {
        let cross = (b1 - a1).cross(&(b2 - a2));
        if cross.norm() > 1e-15 {
            cross.normalize()
        } else {
            let axis = b1 - a1;
            let pick = if axis.x.abs() < 0.9 {
                Vec3::x()
            } else {
                Vec3::y()
            };
            let n = axis.cross(&pick);
            if n.norm() > 1e-15 {
                n.normalize()
            } else {
                Vec3::z()
            }
        }
    };
    Proximity {
        distance: len - r1 - r2,
        point_on_link: c1 - normal * r1,
        point_on_obstacle: c2 + normal * r2,
        normal,
        link_param: s,
    }
}

/// A lower bound [m] of the distance of self pair (i, j): the distance
/// between the spheres around the two capsules.
#[inline]
fn lower_bound_self_pair(segments_w: &[(Vec3, Vec3)], radii: &[f64], i: usize, j: usize) -> f64 {
    let ((a1, b1), (a2, b2)) = (&segments_w[i], &segments_w[j]);
    let (c1, c2) = ((a1 + b1) * 0.5, (a2 + b2) * 0.5);
    (c1 - c2).norm() - 0.5 * ((b1 - a1).norm() + (b2 - a2).norm()) - radii[i] - radii[j]
}

/// The closest of the self pairs `pairs` (capsule index pairs) at the
/// segments `segments_w` and radii `radii` whose distance is below `below`
/// [m], if any. Exact: a pair is skipped only when a lower bound of its
/// distance is not below the best so far.
pub fn closest_self_pair(
    segments_w: &[(Vec3, Vec3)],
    radii: &[f64],
    pairs: &[(usize, usize)],
    below: f64,
) -> Option<Pair> {
    let mut best: Option<Pair> = None;
    let mut limit = below;
    for &(i, j) in pairs {
        if lower_bound_self_pair(segments_w, radii, i, j) >= limit {
            continue;
        }
        let p = self_pair(segments_w, radii, i, j);
        if p.proximity.distance < limit {
            limit = p.proximity.distance;
            best = Some(p);
        }
    }
    best
}

/// The self pair (i, j) at the segments and radii.
pub fn self_pair(segments_w: &[(Vec3, Vec3)], radii: &[f64], i: usize, j: usize) -> Pair {
    let ((a1, b1), (a2, b2)) = (&segments_w[i], &segments_w[j]);
    Pair {
        capsule: i,
        other: Counterpart::Link(j),
        proximity: proximity_capsule_capsule(a1, b1, radii[i], a2, b2, radii[j]),
    }
}

/// Append every self pair closer than `limit` [m] to `out`.
pub fn self_pairs_below(
    segments_w: &[(Vec3, Vec3)],
    radii: &[f64],
    pairs: &[(usize, usize)],
    limit: f64,
    out: &mut Vec<Pair>,
) {
    for &(i, j) in pairs {
        if lower_bound_self_pair(segments_w, radii, i, j) >= limit {
            continue;
        }
        let p = self_pair(segments_w, radii, i, j);
        if p.proximity.distance < limit {
            out.push(p);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pruned_self_pairs_equal_brute_force() {
        let mut rng = crate::math::Lcg::new(3);
        for _ in 0..200 {
            let segs = crate::test_support::random_segments(&mut rng, 8, [-0.5; 3], [0.5; 3], 0.3);
            let radii: Vec<f64> = (0..8).map(|_| rng.uniform(0.01, 0.08)).collect();
            let pairs: Vec<(usize, usize)> = (0..8)
                .flat_map(|i| (i + 1..8).map(move |j| (i, j)))
                .collect();
            let brute = pairs
                .iter()
                .map(|&(i, j)| self_pair(&segs, &radii, i, j).proximity.distance)
                .fold(f64::INFINITY, f64::min);
            let got = closest_self_pair(&segs, &radii, &pairs, f64::INFINITY).unwrap();
            assert_eq!(got.proximity.distance, brute);
            let mut below = Vec::new();
            self_pairs_below(&segs, &radii, &pairs, 0.1, &mut below);
            let want = pairs
                .iter()
                .filter(|&&(i, j)| self_pair(&segs, &radii, i, j).proximity.distance < 0.1)
                .count();
            assert_eq!(below.len(), want);
        }
    }

    #[test]
    fn crossing_and_separated_capsules() {
        let p = proximity_capsule_capsule(
            &Vec3::new(0.0, 0.0, 0.0),
            &Vec3::new(1.0, 0.0, 0.0),
            0.1,
            &Vec3::new(0.5, -1.0, 0.5),
            &Vec3::new(0.5, 1.0, 0.5),
            0.2,
        );
        assert!((p.distance - 0.2).abs() < 1e-15);
        assert!((p.normal - -Vec3::z()).norm() < 1e-15);
        assert!((p.point_on_link - p.point_on_obstacle - p.normal * p.distance).norm() < 1e-15);
        let crossing = proximity_capsule_capsule(
            &Vec3::new(-1.0, 0.0, 0.0),
            &Vec3::new(1.0, 0.0, 0.0),
            0.1,
            &Vec3::new(0.0, -1.0, 0.0),
            &Vec3::new(0.0, 1.0, 0.0),
            0.1,
        );
        assert!((crossing.distance + 0.2).abs() < 1e-15);
        assert!((crossing.normal.z.abs() - 1.0).abs() < 1e-15);
    }
}
