//! Fractal batch fills (about the octave-by-octave fills' blocks) and grid fills, values
//! and gradients, of any kind, octaves, lacunarity and gain, against per-point evaluation,
//! on the dispatch path the input's first byte picks.
#![no_main]

#[path = "../../tests/common/props.rs"]
mod props;

libfuzzer_sys::fuzz_target!(|data: &[u8]| props::on_path(data, props::fuzz_fractals));
