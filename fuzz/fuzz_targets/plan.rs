//! Bytes into the code path of `POST /v1/plan`: UTF-8, parse, validate with
//! tight limits, run, serialise. Nothing may panic; see `common/plan.rs`.

#![no_main]

#[path = "../common/plan.rs"]
mod plan;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    plan::plan(data);
});
