//! The integration tests, one module per subject, in one test crate (`cargo test --test
//! suite`; one subject: `cargo test --test suite seeded::`). Only the tests that cannot
//! share a process or a feature set are crates of their own: `tests/dispatch.rs` (it sets
//! the global `limit_dispatch` cap), `tests/noise_rs.rs` (feature `noise`) and
//! `tests/par.rs` (feature `rayon`).
//!
//! One crate instead of thirteen because every test crate compiles again, optimised, the
//! generic and inline code it calls (the lane kernels, `tests/common`): thirteen crates
//! took 38 s to build in release after a change of the tests alone, one takes 18 s, and
//! 44 s against 35 s from a clean target in debug (`cargo test --release --no-run`, `cargo
//! test --no-run`, 2-vCPU AMD EPYC Zen 4), in every CI configuration.

#[path = "../common/mod.rs"]
mod common;

mod conformance;
mod cross_path;
mod derivatives;
mod exhaustive;
mod fills;
mod fractal;
mod fractal_reference;
mod identities;
mod perlin;
mod props;
mod quality;
mod seeded;
mod shaders;
