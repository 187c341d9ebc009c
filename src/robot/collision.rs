//! Link collision geometry (`<collision>`: sphere, cylinder, box, capsule,
//! OBJ/STL mesh, each with its origin and mesh scale) and the capsules
//! fitted to contain it, with fit figures.
//!
//! Containment is by construction: every primitive becomes the vertices of
//! a polytope that contains it (boxes: corners; cylinders: a circumscribed
//! 32-gon prism; spheres: a circumscribed polyhedron), meshes give their
//! vertices. A capsule is convex, so it contains a convex piece iff it
//! contains its vertices. The link's points are reduced to their convex
//! hull; one capsule contains the hull, several capsules contain the hull's
//! slabs between planes normal to the single capsule's axis (each slab's
//! vertices: the hull vertices inside it and the hull edges' crossings of
//! its planes). Every original point is checked at the end and the nearest
//! capsule grown if one is outside (parry's hull drops points within its
//! tolerance), so the result contains all of the geometry.
//!
//! One capsule per piece: for an axis direction, the axis passes through
//! the centre of the smallest circle around the projected points (Welzl),
//! and the radius is scanned from that circle's radius up (a fatter capsule
//! is shorter) for the least volume; the direction starts from the
//! principal axes and the coordinate axes and is refined by a shrinking
//! local search. A link gets k + 1 capsules instead of k only when that
//! cuts the total capsule volume by at least [`FitOptions::min_gain`]
//! (default 10 %), up to [`FitOptions::max_capsules`] (default 4).

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use nalgebra::Point3;

use super::RobotError;
use crate::geometry::exact::closest_points_segment_segment;
use crate::geometry::hull::{convex_hull, Hull};
use crate::math::{Lcg, Pose, Vec3};

/// Where mesh files come from.
pub trait MeshSource {
    /// The bytes of the mesh `filename` as written in the URDF, or why not.
    fn read(&self, filename: &str) -> Result<Vec<u8>, String>;
}

/// No meshes available: any mesh is an error.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoMeshes;

impl MeshSource for NoMeshes {
    fn read(&self, _filename: &str) -> Result<Vec<u8>, String> {
        Err("no mesh files were given".into())
    }
}

/// Mesh files on disk: paths relative to the URDF's directory, and
/// `package://NAME/rest` as `DIR/NAME/rest` (or `DIR/rest` when DIR is
/// itself the package NAME) for each package path DIR.
#[derive(Clone, Debug, Default)]
pub struct MeshFiles {
    /// Directory of the URDF file.
    pub base_dir: PathBuf,
    /// `--package-path` directories.
    pub package_paths: Vec<PathBuf>,
}

impl MeshSource for MeshFiles {
    fn read(&self, filename: &str) -> Result<Vec<u8>, String> {
        let candidates: Vec<PathBuf> = if let Some(rest) = filename.strip_prefix("package://") {
            let (package, inner) = rest.split_once('/').unwrap_or((rest, ""));
            self.package_paths
                .iter()
                .flat_map(|dir| {
                    let own = dir.file_name().is_some_and(|n| n == package);
                    let mut v = vec![dir.join(package).join(inner)];
                    if own {
                        v.push(dir.join(inner));
                    }
                    v
                })
                .collect()
        } else if let Some(path) = filename.strip_prefix("file://") {
            vec![PathBuf::from(path)]
        } else {
            vec![self.base_dir.join(filename)]
        };
        if candidates.is_empty() {
            return Err("package:// path needs --package-path".into());
        }
        for path in &candidates {
            if let Ok(bytes) = std::fs::read(path) {
                return Ok(bytes);
            }
        }
        Err(format!(
            "cannot read {}",
            candidates
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(" or ")
        ))
    }
}

/// Mesh files given as a map: looked up by the URDF's filename, then
/// without its `package://NAME/` prefix, then by its last path component.
#[derive(Clone, Debug, Default)]
pub struct MeshMap(pub HashMap<String, Vec<u8>>);

impl MeshSource for MeshMap {
    fn read(&self, filename: &str) -> Result<Vec<u8>, String> {
        let stripped = filename
            .strip_prefix("package://")
            .and_then(|r| r.split_once('/').map(|(_, inner)| inner));
        let base = Path::new(filename)
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or(filename);
        [Some(filename), stripped, Some(base)]
            .into_iter()
            .flatten()
            .find_map(|k| self.0.get(k))
            .cloned()
            .ok_or_else(|| "not among the given meshes".into())
    }
}

/// Capsule fitting options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitOptions {
    /// Most capsules per link.
    pub max_capsules: usize,
    /// Least relative cut of the total capsule volume for one more capsule.
    pub min_gain: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            max_capsules: 4,
            min_gain: 0.10,
        }
    }
}

/// How tightly a link's capsules fit its collision geometry.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
pub struct LinkFit {
    /// Link name.
    pub link: String,
    /// Capsules fitted.
    pub capsules: usize,
    /// Sum of the capsule volumes [m^3] (an upper bound of their union).
    pub capsule_volume_m3: f64,
    /// Volume of the convex hull of the link's geometry [m^3].
    pub hull_volume_m3: f64,
    /// capsule_volume_m3 / hull_volume_m3 (1 = as tight as a convex body;
    /// below 1 is possible for separate parts, whose hull fills the space
    /// between them; null for flat geometry).
    pub volume_ratio: Option<f64>,
    /// Points the geometry was reduced to (mesh and polytope vertices).
    pub points: usize,
}

/// One capsule in the link frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Piece {
    pub(crate) a: Vec3,
    pub(crate) b: Vec3,
    pub(crate) radius: f64,
}

impl Piece {
    fn volume(&self) -> f64 {
        let r = self.radius;
        std::f64::consts::PI * r * r * ((self.b - self.a).norm() + 4.0 / 3.0 * r)
    }

    /// Distance of `p` from the axis segment [m].
    fn axis_distance(&self, p: &Vec3) -> f64 {
        let (_, _, c, _) = closest_points_segment_segment(&self.a, &self.b, p, p);
        (c - p).norm()
    }
}

fn pose_from_urdf(origin: &urdf_rs::Pose) -> Pose {
    let t = Vec3::new(origin.xyz[0], origin.xyz[1], origin.xyz[2]);
    let r = crate::math::rot_from_rpy(origin.rpy[0], origin.rpy[1], origin.rpy[2]);
    Pose::from_parts(t.into(), r)
}

/// Added to every fitted radius [m]: covers the rounding of moving the
/// capsule from the link frame into its chain frame (about 1e-16 m).
const ROUNDING_ALLOWANCE: f64 = 1e-9;

/// Sides of the prism circumscribed about a cylinder.
const CYLINDER_SIDES: usize = 32;

/// Vertices of a polyhedron circumscribed about the unit sphere.
fn unit_sphere_cover() -> Vec<Vec3> {
    let mut pts = vec![Vec3::z(), -Vec3::z()];
    let (lat, lon) = (8, 16);
    for i in 1..lat {
        let th = std::f64::consts::PI * i as f64 / lat as f64;
        for j in 0..lon {
            let ph = 2.0 * std::f64::consts::PI * j as f64 / lon as f64;
            pts.push(Vec3::new(
                th.sin() * ph.cos(),
                th.sin() * ph.sin(),
                th.cos(),
            ));
        }
    }
    // Scale so that every face plane is at least 1 from the centre.
    let hull = convex_hull(&pts).expect("sphere points span a volume");
    let inner = hull
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| hull.vertices[i as usize]);
            let n = (b - a).cross(&(c - a)).normalize();
            n.dot(&a).abs()
        })
        .fold(f64::INFINITY, f64::min);
    pts.iter().map(|p| p / inner * (1.0 + 1e-12)).collect()
}

fn finite_positive(x: f64) -> bool {
    x.is_finite() && x > 0.0
}

/// A link's collision surface as points and the edges between them
/// (triangle edges of meshes and of the primitives' polytopes).
#[derive(Clone, Debug, Default)]
pub(crate) struct LinkGeometry {
    /// Vertices (link frame) [m].
    pub(crate) points: Vec<Vec3>,
    /// Edges (indices into `points`).
    pub(crate) edges: Vec<(u32, u32)>,
    /// Every `<collision>` element as its real solid (link frame).
    pub(crate) solids: Vec<crate::geometry::solid::Solid>,
}

fn triangle_edges(tris: impl Iterator<Item = [u32; 3]>, offset: u32, out: &mut Vec<(u32, u32)>) {
    for t in tris {
        for (i, j) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            let (i, j) = (i + offset, j + offset);
            out.push((i.min(j), i.max(j)));
        }
    }
}

/// Parse mesh bytes (by the file's extension: .obj or .stl) into vertices
/// and triangles.
pub(crate) fn mesh_vertices(
    filename: &str,
    bytes: &[u8],
) -> Result<(Vec<Vec3>, Vec<[u32; 3]>), String> {
    let ext = Path::new(filename)
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    let mut tris: Vec<[u32; 3]> = Vec::new();
    let vertices: Vec<Vec3> = match ext.as_str() {
        "stl" => {
            let mut cursor = std::io::Cursor::new(bytes);
            let mesh =
                stl_io::read_stl(&mut cursor).map_err(|e| format!("not a valid STL file: {e}"))?;
            if mesh.faces.is_empty() {
                return Err("STL file has no triangles".into());
            }
            tris = mesh
                .faces
                .iter()
                .map(|f| f.vertices.map(|v| v as u32))
                .collect();
            mesh.vertices
                .iter()
                .map(|v| Vec3::new(v[0] as f64, v[1] as f64, v[2] as f64))
                .collect()
        }
        "obj" => {
            let text = std::str::from_utf8(bytes).map_err(|_| "OBJ file is not text")?;
            let mut reader = std::io::BufReader::new(text.as_bytes());
            let options = tobj::LoadOptions {
                triangulate: true,
                single_index: false,
                ..Default::default()
            };
            let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| {
                Err(tobj::LoadError::OpenFileFailed)
            })
            .map_err(|e| format!("not a valid OBJ file: {e}"))?;
            let faces: usize = models.iter().map(|m| m.mesh.indices.len()).sum();
            if faces == 0 {
                return Err("OBJ file has no faces".into());
            }
            let mut v = Vec::new();
            for m in &models {
                let offset = v.len() as u32;
                v.extend(
                    m.mesh
                        .positions
                        .chunks_exact(3)
                        .map(|p| Vec3::new(p[0], p[1], p[2])),
                );
                tris.extend(
                    m.mesh
                        .indices
                        .chunks_exact(3)
                        .map(|t| [t[0] + offset, t[1] + offset, t[2] + offset]),
                );
            }
            v
        }
        other => {
            return Err(format!(
                "unsupported mesh format '{other}' (OBJ and STL are read)"
            ))
        }
    };
    if vertices.is_empty() || !vertices.iter().all(|v| v.iter().all(|x| x.is_finite())) {
        return Err("mesh has no (finite) vertices".into());
    }
    if tris.iter().flatten().any(|&i| i as usize >= vertices.len()) {
        return Err("a face names a vertex that does not exist".into());
    }
    Ok((vertices, tris))
}

/// The link's collision surface (link frame): every primitive as a
/// containing polytope, every mesh as its triangles; empty for a link
/// without `<collision>`.
pub(crate) fn link_points(
    link: &urdf_rs::Link,
    meshes: &dyn MeshSource,
) -> Result<LinkGeometry, RobotError> {
    let mut out = LinkGeometry::default();
    let bad = |what: &str| RobotError::Collision {
        link: link.name.clone(),
        message: what.to_string(),
    };
    use crate::geometry::solid::Solid;
    for col in &link.collision {
        let pose = pose_from_urdf(&col.origin);
        if !(pose.translation.vector.iter().all(|x| x.is_finite())
            && pose.rotation.matrix().iter().all(|x| x.is_finite()))
        {
            return Err(bad("the collision origin must be finite"));
        }
        let mut local: Vec<Vec3> = Vec::new();
        let mut tris: Vec<[u32; 3]> = Vec::new();
        match &col.geometry {
            urdf_rs::Geometry::Box { size } => {
                if !size.iter().all(|s| finite_positive(*s)) {
                    return Err(bad("box size must be finite and > 0"));
                }
                for i in 0..8 {
                    let sx = if i & 1 == 0 { -0.5 } else { 0.5 };
                    let sy = if i & 2 == 0 { -0.5 } else { 0.5 };
                    let sz = if i & 4 == 0 { -0.5 } else { 0.5 };
                    local.push(Vec3::new(sx * size[0], sy * size[1], sz * size[2]));
                }
                out.solids
                    .push(Solid::cuboid(&Vec3::new(size[0], size[1], size[2]), pose));
            }
            urdf_rs::Geometry::Cylinder { radius, length } => {
                if !(finite_positive(*radius) && finite_positive(*length)) {
                    return Err(bad("cylinder radius and length must be finite and > 0"));
                }
                let rc =
                    radius / (std::f64::consts::PI / CYLINDER_SIDES as f64).cos() * (1.0 + 1e-12);
                for j in 0..CYLINDER_SIDES {
                    let ph = 2.0 * std::f64::consts::PI * j as f64 / CYLINDER_SIDES as f64;
                    for z in [-0.5 * length, 0.5 * length] {
                        local.push(Vec3::new(rc * ph.cos(), rc * ph.sin(), z));
                    }
                }
                out.solids.push(Solid::cylinder(*radius, *length, pose));
            }
            urdf_rs::Geometry::Sphere { radius } => {
                if !finite_positive(*radius) {
                    return Err(bad("sphere radius must be finite and > 0"));
                }
                local.extend(unit_sphere_cover().iter().map(|p| p * *radius));
                out.solids.push(Solid::sphere(*radius, pose));
            }
            urdf_rs::Geometry::Capsule { radius, length } => {
                if !(finite_positive(*radius) && length.is_finite() && *length >= 0.0) {
                    return Err(bad("capsule radius and length must be finite and > 0"));
                }
                for z in [-0.5 * length, 0.5 * length] {
                    local.extend(
                        unit_sphere_cover()
                            .iter()
                            .map(|p| p * *radius + Vec3::new(0.0, 0.0, z)),
                    );
                }
                out.solids.push(Solid::capsule(*radius, *length, pose));
            }
            urdf_rs::Geometry::Mesh { filename, scale } => {
                let mesh_err = |reason: String| RobotError::Mesh {
                    link: link.name.clone(),
                    file: filename.clone(),
                    reason,
                };
                let bytes = meshes.read(filename).map_err(mesh_err)?;
                let (vertices, t) = mesh_vertices(filename, &bytes).map_err(mesh_err)?;
                tris = t;
                let s = scale.map_or(Vec3::repeat(1.0), |s| Vec3::new(s[0], s[1], s[2]));
                if !s.iter().all(|v| v.is_finite() && *v != 0.0) {
                    return Err(mesh_err("scale must be finite and non-zero".into()));
                }
                local.extend(vertices.iter().map(|v| v.component_mul(&s)));
                out.solids
                    .push(Solid::mesh(&local, &tris, pose).map_err(|e| mesh_err(e.to_string()))?);
            }
        }
        if tris.is_empty() {
            // A primitive's polytope: its hull's triangles.
            let hull = convex_hull(&local).ok_or_else(|| bad("degenerate primitive"))?;
            local = hull.vertices;
            tris = hull.triangles;
        }
        let offset = out.points.len() as u32;
        out.points
            .extend(local.iter().map(|p| (pose * Point3::from(*p)).coords));
        triangle_edges(tris.into_iter(), offset, &mut out.edges);
    }
    out.edges.sort_unstable();
    out.edges.dedup();
    Ok(out)
}

/// A unit vector's two perpendicular unit vectors.
fn basis(d: &Vec3) -> (Vec3, Vec3) {
    let a = if d.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let u = d.cross(&a).normalize();
    (u, d.cross(&u))
}

/// Smallest circle around 2-D points (Welzl, iterative; order shuffled by a
/// fixed seed): (centre x, centre y). The radius is recomputed by callers.
fn min_circle(pts: &mut [(f64, f64)]) -> (f64, f64) {
    let mut rng = Lcg::new(0x5eed);
    for i in (1..pts.len()).rev() {
        let j = (rng.next_u64() % (i as u64 + 1)) as usize;
        pts.swap(i, j);
    }
    let d2 = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).powi(2) + (a.1 - b.1).powi(2);
    let inside = |c: (f64, f64), r2: f64, p: (f64, f64)| d2(c, p) <= r2 * (1.0 + 1e-12) + 1e-30;
    let circle2 = |a: (f64, f64), b: (f64, f64)| {
        let c = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
        (c, d2(c, a))
    };
    let circle3 = |a: (f64, f64), b: (f64, f64), p: (f64, f64)| {
        let (bx, by, cx, cy) = (b.0 - a.0, b.1 - a.1, p.0 - a.0, p.1 - a.1);
        let d = 2.0 * (bx * cy - by * cx);
        if d.abs() < 1e-300 {
            // Collinear: the circle on the farthest pair.
            let cands = [circle2(a, b), circle2(a, p), circle2(b, p)];
            return cands
                .into_iter()
                .fold(cands[0], |m, c| if c.1 > m.1 { c } else { m });
        }
        let (b2, c2) = (bx * bx + by * by, cx * cx + cy * cy);
        let ux = (cy * b2 - by * c2) / d;
        let uy = (bx * c2 - cx * b2) / d;
        ((a.0 + ux, a.1 + uy), ux * ux + uy * uy)
    };
    let mut c = pts[0];
    let mut r2 = 0.0;
    for i in 1..pts.len() {
        if inside(c, r2, pts[i]) {
            continue;
        }
        (c, r2) = (pts[i], 0.0);
        for j in 0..i {
            if inside(c, r2, pts[j]) {
                continue;
            }
            (c, r2) = circle2(pts[i], pts[j]);
            for k in 0..j {
                if !inside(c, r2, pts[k]) {
                    (c, r2) = circle3(pts[i], pts[j], pts[k]);
                }
            }
        }
    }
    c
}

/// Scratch for fitting along directions.
struct Fitter {
    planar: Vec<(f64, f64)>,
    axial: Vec<f64>,
    rho: Vec<f64>,
}

impl Fitter {
    fn new() -> Self {
        Self {
            planar: Vec::new(),
            axial: Vec::new(),
            rho: Vec::new(),
        }
    }

    /// The least-volume capsule containing `points` with its axis along `d`.
    fn along(&mut self, points: &[Vec3], d: &Vec3) -> (f64, Piece) {
        let (u, v) = basis(d);
        self.planar.clear();
        self.planar
            .extend(points.iter().map(|p| (p.dot(&u), p.dot(&v))));
        self.axial.clear();
        self.axial.extend(points.iter().map(|p| p.dot(d)));
        let mut shuffled = self.planar.clone();
        let (cx, cy) = min_circle(&mut shuffled);
        self.rho.clear();
        self.rho
            .extend(self.planar.iter().map(|(x, y)| (x - cx).hypot(y - cy)));
        let r0 = self.rho.iter().fold(0.0_f64, |m, r| m.max(*r)).max(1e-9);
        let mut best = (f64::INFINITY, 0.0, 0.0, 0.0);
        for j in 0..=40 {
            let r = r0 * (1.0 + 0.02 * j as f64);
            let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
            for (t, rho) in self.axial.iter().zip(&self.rho) {
                let h = (r * r - rho * rho).max(0.0).sqrt();
                lo = lo.max(t - h);
                hi = hi.min(t + h);
            }
            // Segment [hi, lo] along d (a point when hi >= lo).
            let (t0, t1) = if hi <= lo {
                (hi, lo)
            } else {
                let m = 0.5 * (hi + lo);
                (m, m)
            };
            let vol = std::f64::consts::PI * r * r * ((t1 - t0) + 4.0 / 3.0 * r);
            if vol < best.0 {
                best = (vol, r, t0, t1);
            }
        }
        let (vol, r, t0, t1) = best;
        let c = u * cx + v * cy;
        let mut piece = Piece {
            a: c + d * t0,
            b: c + d * t1,
            radius: r,
        };
        // Exact containment of these points (rounding in h).
        let worst = points
            .iter()
            .map(|p| piece.axis_distance(p))
            .fold(0.0_f64, f64::max);
        piece.radius = piece.radius.max(worst);
        (vol, piece)
    }

    /// The least-volume single capsule over directions (`refine`: how many
    /// halvings of the local search step).
    fn fit(&mut self, points: &[Vec3], start: &[Vec3], refine: usize) -> (f64, Piece, Vec3) {
        let mut cands: Vec<Vec3> = start.to_vec();
        cands.extend([Vec3::x(), Vec3::y(), Vec3::z()]);
        cands.extend(principal_axes(points));
        let mut best: Option<(f64, Piece, Vec3)> = None;
        for d in cands {
            let (vol, piece) = self.along(points, &d);
            if best.as_ref().is_none_or(|b| vol < b.0) {
                best = Some((vol, piece, d));
            }
        }
        let (mut vol, mut piece, mut d) = best.expect("candidates");
        let mut step = 0.3;
        for _ in 0..refine {
            loop {
                let (u, v) = basis(&d);
                let mut improved = false;
                for (du, dv) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
                    let nd = (d + step * (du * u + dv * v)).normalize();
                    let (nv, np) = self.along(points, &nd);
                    if nv < vol * (1.0 - 1e-9) {
                        (vol, piece, d) = (nv, np, nd);
                        improved = true;
                        break;
                    }
                }
                if !improved {
                    break;
                }
            }
            step *= 0.5;
        }
        (vol, piece, d)
    }
}

/// Points whose convex hull contains the part of the surface (`points`,
/// `edges`) between the planes `x . d = lo` and `hi`: the vertices inside
/// and the edges' crossings of the planes (each triangle clipped by the
/// slab is the hull of such points).
fn slab(points: &[Vec3], edges: &[(u32, u32)], t: &[f64], lo: f64, hi: f64) -> Vec<Vec3> {
    let mut out: Vec<Vec3> = points
        .iter()
        .zip(t)
        .filter(|(_, t)| **t >= lo && **t <= hi)
        .map(|(p, _)| *p)
        .collect();
    for &(i, j) in edges {
        let (ti, tj) = (t[i as usize], t[j as usize]);
        for s in [lo, hi] {
            if (ti - s) * (tj - s) < 0.0 {
                let (p, q) = (points[i as usize], points[j as usize]);
                out.push(p + (q - p) * ((s - ti) / (tj - ti)));
            }
        }
    }
    match convex_hull(&out) {
        Some(h) => h.vertices,
        None => out,
    }
}

/// Capsules (link frame) containing the link's surface, and the fit figures.
pub(crate) fn fit_link(
    link: &str,
    geometry: &LinkGeometry,
    options: &FitOptions,
) -> (Vec<Piece>, LinkFit) {
    let points = &geometry.points;
    let mut fitter = Fitter::new();
    let hull = convex_hull(points);
    let hull_volume = hull.as_ref().map_or(0.0, Hull::volume);
    let reduced: Vec<Vec3> = hull
        .as_ref()
        .map_or_else(|| points.to_vec(), |h| h.vertices.clone());
    let (one_vol, one, d_one) = fitter.fit(&reduced, &[], 8);
    let mut best = (one_vol, vec![one]);
    if hull.is_some() && !geometry.edges.is_empty() {
        // Split directions: the single capsule's axis and the principal axes.
        let mut dirs = vec![d_one];
        dirs.extend(principal_axes(points));
        for k in 2..=options.max_capsules.max(1) {
            let mut best_k: Option<(f64, Vec<Piece>)> = None;
            for d in &dirs {
                let t: Vec<f64> = points.iter().map(|p| p.dot(d)).collect();
                let (tmin, tmax) = t
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                        (a.min(*x), b.max(*x))
                    });
                let mut pieces_for = |splits: &[f64], refine: usize| -> (f64, Vec<Piece>) {
                    let mut bounds = vec![tmin - 1.0];
                    bounds.extend_from_slice(splits);
                    bounds.push(tmax + 1.0);
                    let mut vol = 0.0;
                    let mut out = Vec::new();
                    for w in bounds.windows(2) {
                        let pts = slab(points, &geometry.edges, &t, w[0], w[1]);
                        if pts.is_empty() {
                            continue;
                        }
                        let (v, p, _) = fitter.fit(&pts, &[*d], refine);
                        vol += v;
                        out.push(p);
                    }
                    (vol, out)
                };
                // Coordinate descent on the k - 1 split positions.
                let span = tmax - tmin;
                let mut splits: Vec<f64> =
                    (1..k).map(|i| tmin + span * i as f64 / k as f64).collect();
                let mut vol = pieces_for(&splits, 2).0;
                for _round in 0..2 {
                    for i in 0..splits.len() {
                        let lo = if i == 0 { tmin } else { splits[i - 1] };
                        let hi = if i + 1 == splits.len() {
                            tmax
                        } else {
                            splits[i + 1]
                        };
                        for f in 1..8 {
                            let mut trial = splits.clone();
                            trial[i] = lo + (hi - lo) * f as f64 / 8.0;
                            let v = pieces_for(&trial, 2).0;
                            if v < vol {
                                vol = v;
                                splits = trial;
                            }
                        }
                    }
                }
                let fitted = pieces_for(&splits, 8);
                if best_k.as_ref().is_none_or(|b| fitted.0 < b.0) {
                    best_k = Some(fitted);
                }
            }
            let (vol, pieces) = best_k.expect("at least one direction");
            if vol < best.0 * (1.0 - options.min_gain) {
                best = (vol, pieces);
            } else {
                break;
            }
        }
    }
    let mut pieces = best.1;
    // Containment of every vertex: grow the nearest capsule. (Edge
    // crossings are contained by construction; hull tolerance aside.)
    for p in points {
        let (i, excess) = pieces
            .iter()
            .enumerate()
            .map(|(i, c)| (i, c.axis_distance(p) - c.radius))
            .fold((0, f64::INFINITY), |m, x| if x.1 < m.1 { x } else { m });
        if excess > 0.0 {
            pieces[i].radius += excess * (1.0 + 1e-12) + 1e-15;
        }
    }
    // A rounding allowance for the link-to-frame transform applied later.
    for p in &mut pieces {
        p.radius += ROUNDING_ALLOWANCE;
    }
    let capsule_volume: f64 = pieces.iter().map(Piece::volume).sum();
    let fit = LinkFit {
        link: link.to_string(),
        capsules: pieces.len(),
        capsule_volume_m3: capsule_volume,
        hull_volume_m3: hull_volume,
        volume_ratio: (hull_volume > 0.0).then(|| capsule_volume / hull_volume),
        points: points.len(),
    };
    (pieces, fit)
}

/// The unit principal axes of a point set (eigenvectors of its covariance
/// about the centroid), the non-finite ones left out.
fn principal_axes(points: &[Vec3]) -> Vec<Vec3> {
    let centroid = points.iter().sum::<Vec3>() / points.len() as f64;
    let cov = points.iter().fold(nalgebra::Matrix3::zeros(), |m, p| {
        let q = p - centroid;
        m + q * q.transpose()
    });
    let eig = nalgebra::SymmetricEigen::new(cov);
    (0..3)
        .map(|i| eig.eigenvectors.column(i).into_owned())
        .filter(|e| e.iter().all(|x| x.is_finite()) && e.norm() > 0.5)
        .map(|e| e.normalize())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{rot_from_rpy, Lcg};
    use crate::robot::{Robot, RobotDescription};

    const PRIMITIVES: &str = r#"<robot name="prims">
      <link name="base"><collision><origin xyz="0 0 0.05" rpy="0.3 -0.2 0.9"/>
        <geometry><box size="0.3 0.1 0.05"/></geometry></collision></link>
      <link name="arm">
        <collision><origin xyz="0.1 0 0.2" rpy="0 1.2 0"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
        <collision><origin xyz="0.3 0.05 0.25"/><geometry><sphere radius="0.06"/></geometry></collision>
      </link>
      <link name="tool"><collision><origin xyz="0 0 0.05" rpy="1.5 0 0"/>
        <geometry><capsule radius="0.02" length="0.1"/></geometry></collision></link>
      <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.1"/>
        <axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
      <joint name="j2" type="prismatic"><parent link="arm"/><child link="tool"/><origin xyz="0.4 0 0.3"/>
        <axis xyz="1 0 0"/><limit lower="-0.1" upper="0.1" velocity="1" effort="1"/></joint>
    </robot>"#;

    /// Random points of every primitive (link frame).
    fn primitive_samples(link: &str, rng: &mut Lcg) -> Vec<Vec3> {
        let pose = |xyz: [f64; 3], rpy: [f64; 3]| {
            Pose::from_parts(Vec3::from(xyz).into(), rot_from_rpy(rpy[0], rpy[1], rpy[2]))
        };
        let mut out = Vec::new();
        for _ in 0..2000 {
            let u = |rng: &mut Lcg| rng.uniform(-1.0, 1.0);
            match link {
                "base" => {
                    let p = Vec3::new(0.15 * u(rng), 0.05 * u(rng), 0.025 * u(rng));
                    out.push(pose([0.0, 0.0, 0.05], [0.3, -0.2, 0.9]) * Point3::from(p));
                }
                "arm" => {
                    // On the cylinder's rim and caps, and on the sphere.
                    let a = rng.uniform(0.0, std::f64::consts::TAU);
                    let z = 0.15 * u(rng);
                    let p = Vec3::new(0.04 * a.cos(), 0.04 * a.sin(), z);
                    out.push(pose([0.1, 0.0, 0.2], [0.0, 1.2, 0.0]) * Point3::from(p));
                    let d = Vec3::new(u(rng), u(rng), u(rng)).normalize() * 0.06;
                    out.push(Point3::from(Vec3::new(0.3, 0.05, 0.25) + d));
                }
                _ => {
                    let d = Vec3::new(u(rng), u(rng), u(rng)).normalize() * 0.02;
                    let p = Vec3::new(0.0, 0.0, 0.05 * u(rng)) + d;
                    out.push(pose([0.0, 0.0, 0.05], [1.5, 0.0, 0.0]) * Point3::from(p));
                }
            }
        }
        out.into_iter().map(|p| p.coords).collect()
    }

    #[test]
    fn capsules_contain_every_primitive() {
        let robot = Robot::load(
            &RobotDescription::new(PRIMITIVES, "base", "tool"),
            &NoMeshes,
        )
        .unwrap();
        assert_eq!(robot.fits.len(), 3);
        let mut rng = Lcg::new(5);
        for l in &robot.links {
            let caps: Vec<_> = robot.capsules.iter().filter(|c| c.link == l.name).collect();
            assert!(!caps.is_empty(), "{}", l.name);
            for p in primitive_samples(&l.name, &mut rng) {
                let p_frame = (l.pose_frame_link * Point3::from(p)).coords;
                let inside = caps.iter().any(|c| {
                    let piece = Piece {
                        a: c.a_frame,
                        b: c.b_frame,
                        radius: c.radius,
                    };
                    piece.axis_distance(&p_frame) <= c.radius
                });
                assert!(inside, "{}: {p:?} outside", l.name);
            }
        }
        for f in &robot.fits {
            let ratio = f.volume_ratio.unwrap();
            // Below 1 for the arm: two separate parts, whose hull fills the gap.
            assert!(ratio > 0.5 && ratio < 4.0, "{f:?}");
        }
    }

    /// Every collision element becomes its real solid, in the link frame;
    /// an origin that is not finite is refused naming the link.
    #[test]
    fn collision_elements_become_solids_and_a_nan_origin_is_refused() {
        use crate::geometry::solid::SolidKind;
        let urdf = |origin: &str| {
            format!(
                r#"<robot name="p"><link name="a"/><link name="b">
                <collision><origin xyz="{origin}"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
                <collision><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
                <collision><geometry><sphere radius="0.07"/></geometry></collision></link>
                <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
                <limit lower="-1" upper="1" velocity="1" effort="1"/></joint></robot>"#
            )
        };
        let text = urdf("0 0 0.5");
        let robot = Robot::load(&RobotDescription::new(&text, "a", "b"), &NoMeshes).unwrap();
        let kinds: Vec<SolidKind> = robot.solids.iter().map(|s| s.solid.kind()).collect();
        assert_eq!(
            kinds,
            [SolidKind::Box, SolidKind::Cylinder, SolidKind::Sphere]
        );
        assert!(robot
            .solids
            .iter()
            .all(|s| s.link == "b" && s.solid.is_convex()));
        assert_eq!(
            robot.solids[0]
                .solid
                .pose_owner_solid()
                .translation
                .vector
                .z,
            0.5
        );
        let text = urdf("0 NaN 0.5");
        let e = Robot::load(&RobotDescription::new(&text, "a", "b"), &NoMeshes).unwrap_err();
        assert!(
            matches!(&e, RobotError::Collision { link, .. } if link == "b"),
            "{e}"
        );
    }

    #[test]
    fn stl_meshes_package_paths_and_errors_name_link_and_file() {
        let stl = b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0.1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0 0.1\nendloop\nendfacet\nendsolid x\n";
        let urdf = |file: &str| {
            format!(
                r#"<robot name="m"><link name="a"/><link name="b"><collision><geometry>
                <mesh filename="{file}" scale="2 2 2"/></geometry></collision></link>
                <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#
            )
        };
        let dir = std::env::temp_dir().join(format!("nullpath-mesh-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("my_pkg/meshes")).unwrap();
        std::fs::write(dir.join("my_pkg/meshes/b.stl"), stl).unwrap();
        let files = MeshFiles {
            base_dir: dir.clone(),
            package_paths: vec![dir.clone()],
        };
        for name in ["package://my_pkg/meshes/b.stl", "my_pkg/meshes/b.stl"] {
            let text = urdf(name);
            let robot = Robot::load(&RobotDescription::new(&text, "a", "b"), &files).unwrap();
            assert_eq!(robot.fits[0].points, 4, "{name}");
            // Scaled by 2: the capsules reach (0.2, 0, 0).
            let far = robot
                .capsules
                .iter()
                .map(|c| {
                    let piece = Piece {
                        a: c.a_frame,
                        b: c.b_frame,
                        radius: c.radius,
                    };
                    piece.axis_distance(&Vec3::new(0.2, 0.0, 0.0)) - c.radius
                })
                .fold(f64::INFINITY, f64::min);
            assert!(far <= 0.0, "{far}");
        }
        let text = urdf("package://my_pkg/meshes/missing.stl");
        let e = Robot::load(&RobotDescription::new(&text, "a", "b"), &files)
            .unwrap_err()
            .to_string();
        assert!(e.contains("link 'b'") && e.contains("missing.stl"), "{e}");
        std::fs::write(dir.join("junk.obj"), "hello\nworld\n").unwrap();
        let text = urdf("junk.obj");
        let e = Robot::load(&RobotDescription::new(&text, "a", "b"), &files)
            .unwrap_err()
            .to_string();
        assert!(e.contains("junk.obj") && e.contains("OBJ"), "{e}");
        let text = urdf("thing.dae");
        let e = Robot::load(&RobotDescription::new(&text, "a", "b"), &files)
            .unwrap_err()
            .to_string();
        assert!(e.contains("thing.dae"), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
