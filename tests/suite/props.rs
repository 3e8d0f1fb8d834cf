//! The fuzz targets' checks on stable Rust: a fixed pseudo-random stream of bit patterns
//! (every kind of f32: NaN, infinities, subnormals, huge values) and of ordinary values.

use crate::common;

use common::{Rng, fill_bytes, props};

/// 8000 rounds of 8 points in `dim` dimensions, unseeded and seeded. (One test per
/// dimension, so that the test threads share the work: in a debug build this file was the
/// slowest of `cargo test`.)
fn points(dim: usize) {
    let mut rng = Rng(0x9A0B5 ^ dim as u64);
    for _ in 0..8_000 {
        let p: [[f32; 4]; 8] = std::array::from_fn(|_| rng.point());
        props::check_points(dim, &p);
        props::check_seeded(dim, rng.next_u64() as u32, &p);
    }
}

#[test]
fn points_1d() {
    points(1);
}

#[test]
fn points_2d() {
    points(2);
}

#[test]
fn points_3d() {
    points(3);
}

#[test]
fn points_4d() {
    points(4);
}

#[test]
fn fills_and_tiles() {
    let mut rng = Rng(0xF1115);
    for round in 0..300 {
        let bytes = fill_bytes(&mut rng, round);
        props::fuzz_fills(&bytes);
    }
}

/// The fractals fuzz target's check on a fixed stream: batch fills about the octave blocks,
/// grids, values and gradients (on the default dispatch path; `tests/dispatch.rs` fills
/// fractals on every path).
#[test]
fn fractal_fills() {
    let mut rng = Rng(0xF2AC7);
    for round in 0..200 {
        let bytes = fill_bytes(&mut rng, round);
        props::fuzz_fractals(&bytes);
    }
}
