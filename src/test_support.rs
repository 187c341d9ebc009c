//! Helpers shared by unit tests: a deterministic RNG and fixture paths.

/// Path of a file of the shared reference data (`../shared/reference/`
/// beside the crate, or `$NULLPATH_REFERENCE_DIR`).
pub(crate) fn reference_path(file: &str) -> std::path::PathBuf {
    let dir = std::env::var("NULLPATH_REFERENCE_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|_| {
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/reference")
        });
    dir.join(file)
}

pub(crate) use crate::math::Lcg;
