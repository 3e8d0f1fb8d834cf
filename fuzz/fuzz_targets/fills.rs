//! Batch fills of random lengths and grid fills split into tiles, against per-point scalar
//! evaluation, on the dispatch path the input's first byte picks.
#![no_main]

#[path = "../../tests/common/props.rs"]
mod props;

libfuzzer_sys::fuzz_target!(|data: &[u8]| props::on_path(data, props::fuzz_fills));
