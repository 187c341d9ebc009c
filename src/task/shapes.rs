//! The spec side of meshes, convex hulls and point clouds: their
//! validation into [`ObstacleShape`]s, and the `"file"` fields, read before
//! validation by [`inline_files`] under a [`FileAccess`] policy (the CLI
//! reads relative to the spec; the server only inside `--scene-dir`).

use std::path::{Component, Path, PathBuf};
use std::sync::Arc;

use crate::geometry::shape::{CloudError, MeshError, TriMesh};
use crate::geometry::ObstacleShape;
use crate::math::Vec3;

use super::domain::{position, size};
use super::spec::{ObstacleSpec, TaskSpec};
use super::validate::pose_rotation;
use super::SpecError;

/// Largest obstacle file read [bytes].
pub(crate) const MAX_FILE_BYTES: u64 = 256 << 20;

/// Where the `file` fields of a spec may be read from.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum FileAccess {
    /// No file is read (the server without `--scene-dir`): a `file` is a 422.
    #[default]
    Denied,
    /// Any path; relative ones are taken against this directory (the CLI:
    /// the spec file's directory, or the working directory).
    Local(PathBuf),
    /// Only relative paths inside this directory: no `..`, no absolute
    /// path, no symbolic link leading out of it (the server's `--scene-dir`).
    Sandbox(PathBuf),
}

impl FileAccess {
    /// The bytes of `name`, or a 422 naming `field`.
    ///
    /// # Errors
    /// Denied access, a path leaving the sandbox, a missing or unreadable
    /// file, a file over [`MAX_FILE_BYTES`].
    pub fn read(&self, name: &str, field: &str) -> Result<Vec<u8>, SpecError> {
        let bad = |m: String| Err(SpecError::invalid(field, m));
        let path = match self {
            FileAccess::Denied => {
                return bad(
                    "files are not read here (start the server with --scene-dir DIR)".into(),
                )
            }
            FileAccess::Local(base) => base.join(name),
            FileAccess::Sandbox(dir) => {
                let rel = Path::new(name);
                if name.is_empty() || !rel.components().all(|c| matches!(c, Component::Normal(_))) {
                    return bad(
                        "must be a relative path inside the scene directory (no '..', no absolute path)"
                            .into(),
                    );
                }
                let (Ok(root), Ok(full)) = (dir.canonicalize(), dir.join(rel).canonicalize())
                else {
                    return bad(format!("no such file in the scene directory: {name}"));
                };
                if !full.starts_with(&root) {
                    return bad("leads out of the scene directory (symbolic link)".into());
                }
                full
            }
        };
        let meta = match std::fs::metadata(&path) {
            Ok(m) if m.is_file() => m,
            _ => return bad(format!("no such file: {name}")),
        };
        if meta.len() > MAX_FILE_BYTES {
            return bad(format!("{name} is larger than {MAX_FILE_BYTES} bytes"));
        }
        std::fs::read(&path).or_else(|e| bad(format!("cannot read {name}: {e}")))
    }
}

/// Replace every obstacle `file` of `spec` by the vertices and triangles
/// (meshes) or points (clouds) it holds, read under `access`; errors name
/// `obstacles[i].file`.
///
/// # Errors
/// A file that cannot be read (see [`FileAccess::read`]) or parsed.
pub fn inline_files(spec: &mut TaskSpec, access: &FileAccess) -> Result<(), SpecError> {
    inline_obstacle_files(&mut spec.obstacles, access)?;
    if let Some(super::SceneRef::Inline(scene)) = &mut spec.scene {
        inline_obstacle_files(&mut scene.obstacles, access).map_err(|mut e| {
            e.field = format!("scene.{}", e.field);
            e
        })?;
    }
    Ok(())
}

/// [`inline_files`] for a list of obstacles (`obstacles[i].file`).
///
/// # Errors
/// A file that cannot be read or parsed.
pub fn inline_obstacle_files(
    obstacles: &mut [ObstacleSpec],
    access: &FileAccess,
) -> Result<(), SpecError> {
    for (i, o) in obstacles.iter_mut().enumerate() {
        let field = format!("obstacles[{i}].file");
        match o {
            ObstacleSpec::Mesh {
                vertices,
                triangles,
                file: file @ Some(_),
                ..
            } => {
                if vertices.is_some() || triangles.is_some() {
                    return Err(SpecError::invalid(
                        field,
                        "give file or vertices and triangles, not both",
                    ));
                }
                let name = file.take().unwrap_or_default();
                let bytes = access.read(&name, &field)?;
                let (v, t) = crate::robot::collision::mesh_vertices(&name, &bytes)
                    .map_err(|m| SpecError::invalid(&field, m))?;
                *vertices = Some(v.iter().map(|p| [p.x, p.y, p.z]).collect());
                *triangles = Some(t);
            }
            ObstacleSpec::PointCloud {
                points,
                file: file @ Some(_),
                ..
            } => {
                if points.is_some() {
                    return Err(SpecError::invalid(field, "give file or points, not both"));
                }
                let name = file.take().unwrap_or_default();
                let bytes = access.read(&name, &field)?;
                let parsed =
                    read_cloud(&name, &bytes).map_err(|m| SpecError::invalid(&field, m))?;
                *points = Some(parsed);
            }
            _ => {}
        }
    }
    Ok(())
}

/// Points of an ASCII PLY, PCD or XYZ file (by extension).
fn read_cloud(name: &str, bytes: &[u8]) -> Result<Vec<[f64; 3]>, String> {
    let text = std::str::from_utf8(bytes).map_err(|_| "not a text (ASCII) file".to_string())?;
    let ext = Path::new(name)
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let mut lines = text.lines();
    let mut count = None;
    match ext.as_str() {
        "xyz" | "txt" => {}
        "ply" => {
            if lines.next().map(str::trim) != Some("ply") {
                return Err("not a PLY file (no 'ply' line)".into());
            }
            let mut props = Vec::new();
            let mut in_vertex = false;
            for line in lines.by_ref() {
                let w: Vec<&str> = line.split_whitespace().collect();
                match w.as_slice() {
                    ["format", f, ..] if *f != "ascii" => {
                        return Err("binary PLY is not read (ASCII only)".into())
                    }
                    ["element", "vertex", n] => {
                        count = Some(n.parse::<usize>().map_err(|_| "bad vertex count")?);
                        in_vertex = true;
                    }
                    ["element", ..] => in_vertex = false,
                    ["property", _, name] if in_vertex => props.push(name.to_string()),
                    ["end_header"] => break,
                    _ => {}
                }
            }
            if props.len() < 3 || props[..3] != ["x", "y", "z"] {
                return Err("PLY vertices must start with properties x y z".into());
            }
        }
        "pcd" => {
            for line in lines.by_ref() {
                let w: Vec<&str> = line.split_whitespace().collect();
                match w.as_slice() {
                    ["FIELDS", x, y, z, ..] if [*x, *y, *z] == ["x", "y", "z"] => {}
                    ["FIELDS", ..] => return Err("PCD fields must start with x y z".into()),
                    ["POINTS", n] => {
                        count = Some(n.parse::<usize>().map_err(|_| "bad POINTS count")?)
                    }
                    ["DATA", "ascii"] => break,
                    ["DATA", _] => return Err("binary PCD is not read (ASCII only)".into()),
                    _ => {}
                }
            }
        }
        other => {
            return Err(format!(
                "unsupported cloud format '{other}' (PLY, PCD, XYZ)"
            ))
        }
    }
    let mut points = Vec::new();
    for (k, line) in lines.enumerate() {
        if count.is_some_and(|n| points.len() == n) {
            break;
        }
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let mut it = line.split_whitespace().map(str::parse::<f64>);
        match (it.next(), it.next(), it.next()) {
            (Some(Ok(x)), Some(Ok(y)), Some(Ok(z))) => points.push([x, y, z]),
            _ => return Err(format!("data line {}: expected x y z", k + 1)),
        }
    }
    if count.is_some_and(|n| points.len() != n) {
        return Err("fewer points than the header says".into());
    }
    Ok(points)
}

/// A mesh error as a spec error naming the vertex or triangle.
fn mesh_error(e: MeshError, f: &dyn Fn(&str) -> String) -> SpecError {
    SpecError::invalid(f(&format!("{}[{}]", e.field, e.element)), e.reason)
}

fn cloud_error(e: CloudError, f: &dyn Fn(&str) -> String) -> SpecError {
    let field = match e.field {
        "points" => f(&format!("points[{}]", e.element)),
        other => f(other),
    };
    SpecError::invalid(field, e.reason)
}

/// Translation [m] and rotation of a posed mesh or hull.
fn pose(
    center: &Option<[f64; 3]>,
    orientation: &Option<[f64; 4]>,
    rpy: &Option<[f64; 3]>,
    f: &dyn Fn(&str) -> String,
) -> Result<(Vec3, crate::math::Rot3), SpecError> {
    let translation = match center {
        Some(c) => position(c, &f("center"))?,
        None => Vec3::zeros(),
    };
    let rotation = pose_rotation(orientation, rpy, f)?.unwrap_or_else(crate::math::Rot3::identity);
    Ok((translation, rotation))
}

/// The shape of a mesh, convex-hull or point-cloud spec (files inlined).
pub(super) fn shape_from_spec(
    o: &ObstacleSpec,
    f: &dyn Fn(&str) -> String,
) -> Result<ObstacleShape, SpecError> {
    let points_of = |points: &[[f64; 3]], field: &str, scale: f64| {
        points
            .iter()
            .enumerate()
            .map(|(k, p)| position(&p.map(|x| x * scale), &f(&format!("{field}[{k}]"))))
            .collect::<Result<Vec<Vec3>, _>>()
    };
    match o {
        ObstacleSpec::Mesh {
            vertices,
            triangles,
            file,
            scale,
            center,
            orientation,
            rpy,
            ..
        } => {
            if file.is_some() {
                return Err(SpecError::invalid(
                    f("file"),
                    "files are not read here (the CLI reads them; the server inside --scene-dir)",
                ));
            }
            let scale = match scale {
                Some(s) => size(*s, &f("scale"))?,
                None => 1.0,
            };
            let (Some(vertices), Some(triangles)) = (vertices, triangles) else {
                return Err(SpecError::invalid(
                    f(if vertices.is_none() {
                        "vertices"
                    } else {
                        "triangles"
                    }),
                    "a mesh needs vertices and triangles, or a file",
                ));
            };
            let vertices = points_of(vertices, "vertices", scale)?;
            let mesh = crate::geometry::shape::cache::shared_mesh(vertices, triangles.clone())
                .map_err(|e| mesh_error(e, f))?;
            let (translation, rotation) = pose(center, orientation, rpy, f)?;
            Ok(ObstacleShape::Mesh {
                mesh,
                rotation,
                translation,
            })
        }
        ObstacleSpec::ConvexHull {
            points,
            center,
            orientation,
            rpy,
            ..
        } => {
            let points = points_of(points, "points", 1.0)?;
            let mesh = TriMesh::convex_hull(&points).ok_or_else(|| {
                SpecError::invalid(f("points"), "need at least four points that are not flat")
            })?;
            let (translation, rotation) = pose(center, orientation, rpy, f)?;
            Ok(ObstacleShape::Mesh {
                mesh: Arc::new(mesh),
                rotation,
                translation,
            })
        }
        ObstacleSpec::PointCloud {
            points,
            file,
            radius,
            voxel_m,
            ..
        } => {
            if file.is_some() {
                return Err(SpecError::invalid(
                    f("file"),
                    "files are not read here (the CLI reads them; the server inside --scene-dir)",
                ));
            }
            let Some(points) = points else {
                return Err(SpecError::invalid(
                    f("points"),
                    "a cloud needs points or a file",
                ));
            };
            let points = points_of(points, "points", 1.0)?;
            let radius = size(*radius, &f("radius"))?;
            let voxel = voxel_m.map(|v| size(v, &f("voxel_m"))).transpose()?;
            let cloud = crate::geometry::shape::cache::shared_cloud(points, radius, voxel)
                .map_err(|e| cloud_error(e, f))?;
            Ok(ObstacleShape::PointCloud { cloud })
        }
        _ => Err(SpecError::invalid(f("shape"), "not a mesh, hull or cloud")),
    }
}
