//! Olano's *Modified Noise* (Graphics Hardware 2005) on the CPU: Perlin-style gradient
//! noise whose lattice hash is computed (`v*v mod 61`, chained per axis) instead of looked
//! up, with corner gradients so that `noise1(x) == noise2(x, 0.0) == noise3(x, 0.0, 0.0)`.
//!
//! Every function gives the same bits on every target, for every input: the scalar
//! reference, the 4- and 8-lane kernels on [`wide`] vectors, and both hash strategies.
//!
//! # Examples
//!
//! One point at a time (the scalar reference):
//!
//! ```
//! let v = mnoise::noise3(1.25, -0.5, 7.75);
//! assert!(v.abs() <= 1.5);
//! // Lower dimensions are slices of higher ones.
//! assert_eq!(mnoise::noise1(0.3), mnoise::noise2(0.3, 0.0));
//! assert_eq!(mnoise::noise2(0.3, 0.6), mnoise::noise4(0.3, 0.6, 0.0, 0.0));
//! // Integer lattice points are zeros, and the noise repeats every 61 units.
//! assert_eq!(mnoise::noise2(3.0, 4.0), 0.0);
//! assert_eq!(mnoise::noise1(0.5 + 61.0).to_bits(), mnoise::noise1(0.5).to_bits());
//! ```
//!
//! Four or eight points at a time, with the same bits as the scalar reference:
//!
//! ```
//! use mnoise::wide::f32x8;
//!
//! let x = f32x8::from([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]);
//! let y = f32x8::splat(2.5);
//! let v = mnoise::noise2_x8(x, y).to_array();
//! for (lane, &xi) in x.to_array().iter().enumerate() {
//!     assert_eq!(v[lane].to_bits(), mnoise::noise2(xi, 2.5).to_bits());
//! }
//! ```
//!
//! Choosing the hash strategy explicitly: [`compute`] evaluates the hash in the lanes,
//! [`table`] reads it from tables baked at compile time. Both give identical bits.
//!
//! ```
//! use mnoise::wide::f32x4;
//!
//! let p = f32x4::from([0.5, 1.5, 2.5, 3.5]);
//! let a = mnoise::compute::noise3_x4(p, p, p);
//! let b = mnoise::table::noise3_x4(p, p, p);
//! assert_eq!(a.to_array().map(f32::to_bits), b.to_array().map(f32::to_bits));
//! assert_eq!(mnoise::table::noise3(0.5, 0.5, 0.5), mnoise::noise3(0.5, 0.5, 0.5));
//! ```
//!
//! Buffers: batch fills over slices ([`fill3`]), grid fills that hash each lattice cell once
//! ([`fill_grid3`], [`Grid`]), and fractal sums on every path ([`Fractal`]), all with the
//! scalar reference's bits:
//!
//! ```
//! let grid = mnoise::Grid::new([64, 64]).with_step([1.0 / 16.0; 2]);
//! let mut img = [0.0f32; 64 * 64];
//! mnoise::fill_grid2(&grid, &mut img).unwrap();
//! assert_eq!(img[65].to_bits(), mnoise::noise2(1.0 / 16.0, 1.0 / 16.0).to_bits());
//! let fbm = mnoise::Fractal::fbm(4);
//! assert!((-1.0..=1.0).contains(&fbm.eval2(0.3, 0.7)));
//! ```
//!
//! # The shape of the API
//!
//! Two layers, both with the same bits:
//!
//! - **Free functions** for the unseeded noise, the common case: [`noise1`] .. [`noise4`]
//!   (and `_x4` / `_x8` on lanes), [`fill1`] .. [`fill4`], [`fill_grid1`] ..
//!   [`fill_grid4`], and the [`compute`] and [`table`] modules to pin the hash source.
//! - **[`ModifiedNoise`]**, a small `Copy` value carrying the options (seed, hash source),
//!   with one method per dimension for each shape of input: `noiseN` on `f32`, `f32x4` or
//!   `f32x8` (one generic method over the sealed [`Lanes`]), `fillN` over slices and
//!   `fill_gridN` over a [`Grid`]. New options become builder methods on this value, not
//!   new families of names. [`Fractal`] is the same kind of value for octave sums.
//!
//! One example per use:
//!
//! ```
//! use mnoise::{Fractal, Grid, HashSource, ModifiedNoise};
//! use mnoise::wide::f32x8;
//!
//! // Firmware (no_std, no allocator): scalar calls and fills into stack buffers. On a
//! // microcontroller the computed hash reads no memory (no table in flash).
//! let mut strip = [0.0f32; 60];
//! let xs: [f32; 60] = core::array::from_fn(|i| i as f32 * 0.1);
//! mnoise::fill1(&xs, &mut strip)?;
//! let brightness = mnoise::compute::noise2(0.3, 0.1);
//!
//! // WASM: the same code; build with `RUSTFLAGS="-C target-feature=+simd128"` for SIMD.
//! let v8 = mnoise::noise3_x8(f32x8::splat(0.5), f32x8::splat(1.5), f32x8::splat(2.5));
//!
//! // Batch: structure-of-arrays slices of any length.
//! let (x, y) = ([0.1f32, 1.7, -3.2], [2.0f32, 0.25, 9.9]);
//! let mut out = [0.0f32; 3];
//! mnoise::fill2(&x, &y, &mut out)?;
//!
//! // Grid: sample (i, j) at origin + index * step; tiles reproduce the whole grid.
//! let grid = Grid::new([128, 128]).with_step([1.0 / 16.0; 2]).with_origin([-4.0, 0.0]);
//! let mut img = vec![0.0f32; 128 * 128];
//! mnoise::fill_grid2(&grid, &mut img)?;
//!
//! // Fractal: fBm, turbulence or ridged, on every path.
//! let height = Fractal::fbm(6).with_gain(0.55).eval2(0.3, 0.7);
//!
//! // Seed (and hash source): one value, the same methods.
//! let world = ModifiedNoise::new(1234).with_hash(HashSource::Table);
//! let a: f32 = world.noise3(0.3, 0.7, 0.2);
//! world.fill_grid2(&grid, &mut img)?;
//! let seeded_fbm = Fractal::fbm(6).with_seed(1234).eval2(0.3, 0.7);
//! # let _ = (brightness, v8, height, a, seeded_fbm);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Derivatives: [`noise3_d`] (and `noiseN_d` on [`ModifiedNoise`] and [`Fractal`], with
//! `fillN_d` / `fill_gridN_d`) return the value and its analytic gradient, with one
//! defined bit pattern per component:
//!
//! ```
//! let (v, [dx, dy, dz]) = mnoise::noise3_d(0.3, 0.7, 1.1);
//! assert_eq!(v, mnoise::noise3(0.3, 0.7, 1.1));
//! let (h, g) = mnoise::Fractal::fbm(5).eval2_d(0.3f32, 0.7);
//! # let _ = (dx, dy, dz, h, g);
//! ```
//!
//! # Crate features
//!
//! - `runtime-dispatch` (default): on x86-64, the batch, grid, fractal and derivative fills
//!   run on AVX-512 lanes (with VBMI, else AVX-512F and BW) when the build lacks them and
//!   the CPU has them, else on AVX2
//!   lanes when the build lacks AVX2 (the default target is SSE2 only) and the CPU has it,
//!   detected once with CPUID ([`dispatch`], [`limit_dispatch`]). Same bits on every path;
//!   no effect on other targets or on the lane functions. This is the crate's `unsafe`
//!   code (`core::arch` intrinsics behind the detection; the soundness arguments are in
//!   `src/cpu.rs`, `src/avx2.rs` and `src/avx512.rs`), with one statement besides, in any
//!   x86 build: the scalar lane's conversion of a clamped coordinate to `i32`
//!   (`src/lane.rs`, its argument beside it). Turn the dispatch off with
//!   `default-features = false` to keep the build's own lanes.
//! - `noise`: [`ModifiedNoise`] implements the `noise` crate's (noise-rs 0.9) `NoiseFn<f64,
//!   2..=4>` and `Seedable`, so that `noise::Fbm::<ModifiedNoise>` and noise-rs's map
//!   builders run over it. `get([x, y])` is `f64::from(n.noise2(x as f32, y as f32))`.
//!   noise 0.9 needs `std` (through `num-traits`): a feature for `std` targets.
//!
//! The crate is `#![no_std]`, needs no allocator and depends only on [`wide`] and `libm`
//! (both with default features off; `wide` is re-exported as [`mnoise::wide`](wide) so that
//! callers use the same version). Apart from that dispatch, SIMD is chosen at compile time by
//! the target features: see the README's "Enabling SIMD". The 8-lane functions run on two
//! 4-lane halves where the target has no 256-bit vectors, and on plain arrays where it has no
//! SIMD at all.
//!
//! # Determinism
//!
//! Every path returns the bit pattern that [`docs/SPEC.md`](https://docs.rs/crate/mnoise/latest/source/docs/SPEC.md) (in the repository and the package) defines,
//! on every target and every `-C target-cpu` / `-C target-feature` level: IEEE-754 binary32,
//! round to nearest even, no fused multiply-add, a fixed order of operations, and only those
//! `wide` operations that were measured to agree bit for bit on every backend. A NaN result
//! is NaN on every path (its payload is not specified). Any change of output is a breaking
//! change.
//!
//! # Values
//!
//! - `|noiseN| <= N/2` (0.5, 1, 1.5, 2); the bound is reached in 1D and 2D.
//! - Zero at every integer lattice point.
//! - Period [`PERIOD`] (61) along every axis.
//! - NaN if any coordinate is NaN or infinite. Coordinates with `|c| >= 2^23` have no
//!   fraction left, so the value there is the lattice value 0; the lattice index is taken
//!   from the coordinate clamped to `+-2^24`. Nothing panics, for any input.
//!
//! # Limitations
//!
//! This is the paper's noise, not a modern one: the period is only 61, `v*v mod 61` takes
//! only 31 distinct values and is mirror-symmetric (`P(61 - v) = P(v)`), and the corner
//! gradients are the 2^N diagonals. Jarzynski & Olano (JCGT 2020, "Hash Functions for GPU
//! Rendering") rate this hash far below modern ones; artefacts (repetition, diagonal
//! structure) are visible at large scales.
//!
//! # MSRV
//!
//! Rust 1.89 (the minimum of `wide` 1.7), checked in CI.

#![no_std]
#![deny(unsafe_code)]
#![deny(missing_docs)]
#![warn(clippy::missing_inline_in_public_items)]

pub use wide;

/// The items of the first block where the fills can dispatch at run time to AVX2 (`avx2`:
/// the `runtime-dispatch` feature on any x86-64 build, also `x86-64-v3`, whose `wide`
/// lanes have neither the 16-bit hash nor the gathers), to AVX-512 (`avx512`:
/// on an x86-64 build without AVX-512F) or to AVX-512 VBMI (`vbmi`: on an x86-64 build
/// without VBMI, also `x86-64-v4`), those of the second elsewhere: the one place these
/// conditions are written.
macro_rules! dispatch_cfg {
    (avx2: $($blocks:tt)*) => {
        dispatch_cfg!(@when [all(feature = "runtime-dispatch", target_arch = "x86_64")] $($blocks)*);
    };
    (vbmi: $($blocks:tt)*) => {
        dispatch_cfg!(@when [all(feature = "runtime-dispatch", target_arch = "x86_64",
            not(target_feature = "avx512vbmi"))] $($blocks)*);
    };
    (avx512: $($blocks:tt)*) => {
        dispatch_cfg!(@when [all(feature = "runtime-dispatch", target_arch = "x86_64",
            not(target_feature = "avx512f"))] $($blocks)*);
    };
    (@when [$c:meta] { $($yes:item)* } else { $($no:item)* }) => {
        $(#[cfg($c)] $yes)*
        $(#[cfg(not($c))] $no)*
    };
}

// The layers, each using only those above it in this list: lane types and CPU detection
// (`lane`, `cpu`, `avx2`, `avx512`), the hash and the kernel (`hash`, `kernel`), the fills
// written once for any lanes (`fill`, `grid`, `fractal`, `modified`), the dispatch layer
// (`dispatch`), the public fills (`entry`).
// (`cpu` with `avx2`, the widest condition: every dispatching build detects AVX2.)
dispatch_cfg! {
    avx2: { mod avx2; mod cpu; } else {}
}
dispatch_cfg! {
    vbmi: { mod avx512; } else {}
}
mod dispatch;
mod entry;
mod fill;
mod fractal;
mod grid;
mod hash;
mod kernel;
mod lane;
mod modified;
#[cfg(feature = "rayon")]
pub mod par;
pub mod perlin;
pub mod shaders;

pub use entry::{
    fill_grid1, fill_grid1_with, fill_grid2, fill_grid2_with, fill_grid3, fill_grid3_with,
    fill_grid4, fill_grid4_with, fill1, fill1_with, fill2, fill2_with, fill3, fill3_with, fill4,
    fill4_with,
};
pub use fill::{HashSource, LengthMismatch};
pub use fractal::{DEFAULT_LACUNARITY, Fractal, FractalKind, MAX_OCTAVES};
pub use grid::{Grid, GridMismatch};

pub use dispatch::{Dispatch, dispatch, limit_dispatch, set_avx512_vectors};
pub use hash::PERIOD;
pub use modified::{Lanes, ModifiedNoise};
#[cfg(feature = "rayon")]
pub use par::{
    par_fill_grid1, par_fill_grid2, par_fill_grid3, par_fill_grid4, par_fill1, par_fill2,
    par_fill3, par_fill4,
};

/// Generates the twelve public functions of one hash strategy.
macro_rules! strategy_fns {
    ($S:ty, $how:literal) => {
        strategy_fns!(@dims $S, $how, f32, "", [noise1, noise2, noise3, noise4]);
        strategy_fns!(@dims $S, $how, $crate::wide::f32x4, " on 4 lanes",
            [noise1_x4, noise2_x4, noise3_x4, noise4_x4]);
        strategy_fns!(@dims $S, $how, $crate::wide::f32x8, " on 8 lanes",
            [noise1_x8, noise2_x8, noise3_x8, noise4_x8]);
    };
    (@dims $S:ty, $how:literal, $L:ty, $lanes:literal, [$n1:ident, $n2:ident, $n3:ident, $n4:ident]) => {
        strategy_fns!(@one $S, $how, $L, $lanes, $n1, "1D", "0.5", x);
        strategy_fns!(@one $S, $how, $L, $lanes, $n2, "2D", "1", x, y);
        strategy_fns!(@one $S, $how, $L, $lanes, $n3, "3D", "1.5", x, y, z);
        strategy_fns!(@one $S, $how, $L, $lanes, $n4, "4D", "2", x, y, z, w);
    };
    (@one $S:ty, $how:literal, $L:ty, $lanes:literal, $name:ident, $dim:literal, $bound:literal,
        $($arg:ident),+) => {
        #[doc = concat!($dim, " modified noise", $lanes, ", with the hash ", $how, ".")]
        #[doc = ""]
        #[doc = concat!("Bit-identical to the scalar reference on every lane. `|result| <= ",
            $bound, "`; NaN if any coordinate is NaN or infinite; period 61.")]
        #[inline]
        #[must_use]
        pub fn $name($($arg: $L),+) -> $L {
            $crate::kernel::noise::<$L, $S, { [$(stringify!($arg)),+].len() }>([$($arg),+], None)
        }
    };
}

/// The hash evaluated in the lanes: integer-valued `f32` arithmetic, no memory reads.
///
/// The scalar functions here are the crate's reference, re-exported at the top level.
pub mod compute {
    strategy_fns!(
        crate::kernel::Compute,
        "computed in the lanes (no memory reads)"
    );
}

/// The hash read from tables baked at compile time by `const fn` from the hash itself:
/// 61x61 packed 2D cells (each entry holds the gradient bits of a cell's four corners,
/// 7442 bytes) and one 61-entry row (122 bytes). 3D and 4D use
/// `H3(x, y, z) = H2(x, (y + P(z)) mod 61)`, so no 3D or 4D table exists.
pub mod table {
    strategy_fns!(crate::kernel::Table, "read from the baked 2D tables");
}

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

pub use compute::{
    noise1, noise1_x4, noise1_x8, noise2, noise2_x4, noise2_x8, noise3, noise3_x4, noise3_x8,
    noise4, noise4_x4, noise4_x8,
};

/// Generates the scalar derivative functions `noise1_d` .. `noise4_d`.
macro_rules! derivative_fns {
    ($($name:ident $value:ident $dim:literal [$($arg:ident),+];)*) => {$(
        #[doc = concat!($dim, "D modified noise and its analytic gradient: `(value, [d/d", stringify!($($arg),+), "])`.")]
        ///
        #[doc = concat!("The value has the bits of [`", stringify!($value), "`]; the gradient is the \
            exact derivative of the noise, evaluated in binary32 in the order of the contract \
            (docs/SPEC.md section 5). NaN everywhere if any coordinate is NaN or infinite. For \
            seeds, the hash source and lanes, see [`ModifiedNoise`]'s `noiseN_d`.")]
        #[inline]
        #[must_use]
        pub fn $name($($arg: f32),+) -> (f32, [f32; $dim]) {
            kernel::noise_d::<f32, kernel::Compute, $dim>([$($arg),+], None)
        }
    )*};
}

derivative_fns! {
    noise1_d noise1 1 [x];
    noise2_d noise2 2 [x, y];
    noise3_d noise3 3 [x, y, z];
    noise4_d noise4 4 [x, y, z, w];
}
