//! Helpers shared by unit tests: a deterministic RNG and fixture paths.

/// Path of a file of the reference data (`tests/fixtures/reference/` in the
/// repository, or `$NULLPATH_REFERENCE_DIR`).
pub(crate) fn reference_path(file: &str) -> std::path::PathBuf {
    let dir = std::env::var("NULLPATH_REFERENCE_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|_| {
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/reference")
        });
    dir.join(file)
}

pub(crate) use crate::math::Lcg;

/// A JSON fixture file, parsed.
pub(crate) fn read_json(path: &std::path::Path) -> serde_json::Value {
    let text =
        std::fs::read_to_string(path).unwrap_or_else(|e| panic!("fixture {}: {e}", path.display()));
    serde_json::from_str(&text).expect("fixture json")
}

/// A JSON array of three numbers as a vector.
pub(crate) fn json_vec3(v: &serde_json::Value) -> crate::math::Vec3 {
    crate::math::Vec3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

/// A JSON array of numbers.
pub(crate) fn json_f64s(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// `n` random segments: first endpoint uniform in the box `lo`..`hi` [m],
/// second endpoint within +-`reach` [m] of it on each axis.
pub(crate) fn random_segments(
    rng: &mut Lcg,
    n: usize,
    lo: [f64; 3],
    hi: [f64; 3],
    reach: f64,
) -> Vec<(crate::math::Vec3, crate::math::Vec3)> {
    use crate::math::Vec3;
    (0..n)
        .map(|_| {
            let a = Vec3::new(
                rng.uniform(lo[0], hi[0]),
                rng.uniform(lo[1], hi[1]),
                rng.uniform(lo[2], hi[2]),
            );
            let b = a + Vec3::new(
                rng.uniform(-reach, reach),
                rng.uniform(-reach, reach),
                rng.uniform(-reach, reach),
            );
            (a, b)
        })
        .collect()
}
