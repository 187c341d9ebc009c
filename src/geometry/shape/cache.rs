//! Built once, shared: a small process-wide cache of built meshes and
//! clouds (their BVHs), keyed by content, so that named scenes and repeated
//! requests with the same mesh or cloud share one `Arc` instead of
//! rebuilding the BVH.
//!
//! Bounded to [`CAPACITY`] entries of each kind, least recently used out
//! first. A mesh hit is checked by full content equality (vertices, and
//! triangles as given or as turned around by [`TriMesh::new`]); a cloud
//! without voxels likewise (points, radius). A down-sampled cloud keeps only
//! its voxels, so its hit is checked by a 128-bit content hash of the input
//! (two independently keyed 64-bit hashes; a false hit has probability
//! about 2^-128 per pair).

use std::hash::{Hash, Hasher};
use std::sync::{Arc, Mutex};

use super::{CloudError, MeshError, PointCloud, TriMesh};
use crate::math::Vec3;

/// Entries kept per kind.
pub const CAPACITY: usize = 16;

struct Entry<T> {
    key: (u64, u64),
    value: Arc<T>,
}

struct Lru<T>(Vec<Entry<T>>);

impl<T> Lru<T> {
    /// The value under `key` passing `same`, moved to the recent end.
    fn get(&mut self, key: (u64, u64), same: impl Fn(&T) -> bool) -> Option<Arc<T>> {
        let i = self.0.iter().position(|e| e.key == key && same(&e.value))?;
        let e = self.0.remove(i);
        let value = e.value.clone();
        self.0.push(e);
        Some(value)
    }

    fn put(&mut self, key: (u64, u64), value: Arc<T>) {
        if self.0.len() >= CAPACITY {
            self.0.remove(0);
        }
        self.0.push(Entry { key, value });
    }
}

static MESHES: Mutex<Lru<TriMesh>> = Mutex::new(Lru(Vec::new()));
static CLOUDS: Mutex<Lru<PointCloud>> = Mutex::new(Lru(Vec::new()));

/// Two independently salted 64-bit hashes of `feed`'s content.
fn key(feed: impl Fn(&mut std::collections::hash_map::DefaultHasher)) -> (u64, u64) {
    let mut h = [0u64, 1].map(|salt| {
        let mut h = std::collections::hash_map::DefaultHasher::new();
        salt.hash(&mut h);
        h
    });
    feed(&mut h[0]);
    feed(&mut h[1]);
    (h[0].finish(), h[1].finish())
}

fn hash_points(h: &mut impl Hasher, points: &[Vec3]) {
    points.len().hash(h);
    for p in points {
        for x in p.iter() {
            x.to_bits().hash(h);
        }
    }
}

/// The mesh of this content, built once per process (see the module docs).
///
/// # Errors
/// [`MeshError`] as [`TriMesh::new`].
pub fn shared_mesh(
    vertices: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
) -> Result<Arc<TriMesh>, MeshError> {
    let k = key(|h| {
        hash_points(h, &vertices);
        triangles.hash(h);
    });
    let same = |m: &TriMesh| {
        m.vertices() == vertices.as_slice()
            && (m.triangles() == triangles.as_slice()
                || m.triangles()
                    .iter()
                    .zip(&triangles)
                    .all(|(a, b)| *a == [b[0], b[2], b[1]])
                    && m.triangles().len() == triangles.len())
    };
    if let Some(m) = lock(&MESHES).get(k, same) {
        return Ok(m);
    }
    let mesh = Arc::new(TriMesh::new(vertices, triangles)?);
    lock(&MESHES).put(k, mesh.clone());
    Ok(mesh)
}

/// The cloud of this content, built once per process (see the module docs).
///
/// # Errors
/// [`CloudError`] as [`PointCloud::new`].
pub fn shared_cloud(
    points: Vec<Vec3>,
    radius: f64,
    voxel_m: Option<f64>,
) -> Result<Arc<PointCloud>, CloudError> {
    let k = key(|h| {
        hash_points(h, &points);
        radius.to_bits().hash(h);
        voxel_m.map(f64::to_bits).hash(h);
    });
    let same = |c: &PointCloud| {
        voxel_m.is_some() || (c.points() == points.as_slice() && c.radius_of(0) == radius)
    };
    if let Some(c) = lock(&CLOUDS).get(k, same) {
        return Ok(c);
    }
    let cloud = Arc::new(PointCloud::new(points, radius, voxel_m)?);
    lock(&CLOUDS).put(k, cloud.clone());
    Ok(cloud)
}

/// The lock, also after a panic elsewhere (the cache holds no invariant a
/// panic could break).
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sheet(n: usize, z: f64) -> (Vec<Vec3>, Vec<[u32; 3]>) {
        let v = (0..n * n)
            .map(|k| Vec3::new((k % n) as f64, (k / n) as f64, z * ((k % 7) as f64)))
            .collect();
        let mut t = Vec::new();
        for j in 0..n - 1 {
            for i in 0..n - 1 {
                let k = (j * n + i) as u32;
                t.push([k, k + 1, k + n as u32 + 1]);
                t.push([k, k + n as u32 + 1, k + n as u32]);
            }
        }
        (v, t)
    }

    /// The second build of the same content is the same `Arc` and much
    /// faster than the first; other content is another mesh.
    #[test]
    fn same_mesh_content_is_built_once() {
        let (v, t) = sheet(150, 1e-3); // 44,402 triangles
        let started = std::time::Instant::now();
        let first = shared_mesh(v.clone(), t.clone()).unwrap();
        let cold = started.elapsed();
        let started = std::time::Instant::now();
        let second = shared_mesh(v.clone(), t.clone()).unwrap();
        let warm = started.elapsed();
        println!("mesh cache: first build {cold:?}, second {warm:?}");
        assert!(Arc::ptr_eq(&first, &second));
        assert!(warm < cold, "{warm:?} vs {cold:?}");
        let (v2, t2) = sheet(150, 2e-3);
        let other = shared_mesh(v2, t2).unwrap();
        assert!(!Arc::ptr_eq(&first, &other));
        // Errors are not cached.
        assert!(shared_mesh(v.clone(), vec![[0, 0, 1]]).is_err());
    }

    #[test]
    fn inside_out_closed_mesh_hits_too() {
        let good = super::super::mesh::tests::box_mesh(&Vec3::repeat(0.1));
        let flipped: Vec<[u32; 3]> = good
            .triangles()
            .iter()
            .map(|t| [t[0], t[2], t[1]])
            .collect();
        let a = shared_mesh(good.vertices().to_vec(), flipped.clone()).unwrap();
        let b = shared_mesh(good.vertices().to_vec(), flipped).unwrap();
        assert!(Arc::ptr_eq(&a, &b));
    }

    #[test]
    fn same_cloud_content_is_built_once() {
        let pts: Vec<Vec3> = (0..50_000)
            .map(|i| Vec3::new((i % 100) as f64 * 1e-3, (i / 100) as f64 * 1e-3, 0.0))
            .collect();
        let started = std::time::Instant::now();
        let first = shared_cloud(pts.clone(), 0.002, None).unwrap();
        let cold = started.elapsed();
        let started = std::time::Instant::now();
        let second = shared_cloud(pts.clone(), 0.002, None).unwrap();
        let warm = started.elapsed();
        println!("cloud cache: first build {cold:?}, second {warm:?}");
        assert!(Arc::ptr_eq(&first, &second));
        assert!(warm < cold, "{warm:?} vs {cold:?}");
        assert!(!Arc::ptr_eq(
            &first,
            &shared_cloud(pts.clone(), 0.003, None).unwrap()
        ));
        let v1 = shared_cloud(pts.clone(), 0.002, Some(0.01)).unwrap();
        let v2 = shared_cloud(pts.clone(), 0.002, Some(0.01)).unwrap();
        assert!(Arc::ptr_eq(&v1, &v2));
        assert!(!Arc::ptr_eq(&v1, &first));
    }

    #[test]
    fn the_cache_is_bounded() {
        let pts = |k: usize| vec![Vec3::new(k as f64 + 0.5, 0.25, 0.125)];
        let first = shared_cloud(pts(10_000), 0.01, None).unwrap();
        for k in 0..CAPACITY + 1 {
            shared_cloud(pts(20_000 + k), 0.01, None).unwrap();
        }
        assert!(lock(&CLOUDS).0.len() <= CAPACITY);
        let again = shared_cloud(pts(10_000), 0.01, None).unwrap();
        assert!(!Arc::ptr_eq(&first, &again));
    }
}
