//! Bytes into the URDF, SRDF, YAML and JSON readers (depth limits checked
//! before any parser). Nothing may panic; see `common/documents.rs`.

#![no_main]

#[path = "../common/documents.rs"]
mod documents;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    documents::documents(data);
});
