//! Bytes into triangle meshes and point clouds (NaN, out-of-range and
//! degenerate triangles, empty sets) and capsule queries against them.
//! Nothing may panic, and every answer equals the brute force; see
//! `common/shapes.rs`.

#![no_main]

#[path = "../common/shapes.rs"]
mod shapes;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    shapes::shapes(data);
});
