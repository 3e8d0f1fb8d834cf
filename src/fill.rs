//! Batch fills over structure-of-arrays slices, written once for any lanes: the hash
//! source, the error type, and the [`Points`] the noise and the fractals are filled with.
//! The dispatch layer (`dispatch.rs`) picks the lanes; the public fills are in `entry.rs`.

use core::fmt;
use core::ops::Range;

use crate::kernel::{self, Compute, Table};
use crate::lane::{Batch, Job, Lane, MAX_LANES};

/// Where the lattice hash comes from. Both give identical bits; only speed differs.
///
/// What each one is depends on the lanes a fill runs on (README, "Lookup vs compute",
/// measured per path and dimension):
///
/// | lanes | `Compute` | `Table` |
/// |---|---|---|
/// | `wide` (the build's own lanes, also scalar) | `v*v mod 61` in exact `f32` arithmetic; in 16-bit integer lanes, eight per 128-bit register, for two `f32x4` side by side (the x86 build lanes) and for `f32x8` made of two 128-bit halves (SSE2, NEON, simd128) | one scalar load per lane and table entry |
/// | AVX2 (run-time dispatch) | in 16-bit integer lanes, two vectors per register | `vpgatherdd` |
/// | AVX-512F and BW (run-time dispatch) | in 16-bit integer lanes: one vector's in a 256-bit register, two side by side in one 512-bit register | `vpgatherdd` |
/// | AVX-512 VBMI (run-time dispatch) | `P` from a 128-byte table held in two registers (`vpermi2b`) | `vpgatherdd` |
///
/// The batch fills of values that take no source (`fill1..4`, and `ModifiedNoise`'s fills
/// without [`with_hash`](crate::ModifiedNoise::with_hash)) pick the faster one per path and
/// dimension: on the dispatched paths the compute in every dimension, but on the one CPU
/// whose gathers were measured faster in 2D and 3D (an Intel Xeon of family 6 model 167;
/// on AMD's Zen 2 to Zen 5 and Intel's Ice Lake-SP the gathers lose in every dimension).
/// [`HashSource::default()`] (the fills with a gradient, the grid fills, and
/// [`Fractal`](crate::Fractal)'s default) is `Compute` on the dispatched paths and
/// [`HashSource::DEFAULT`] on the build's lanes: `Compute` on x86 (since the 16-bit hash
/// of the SSE2 lanes, it is ahead of the table in 2D to 4D), `Table` on the other 4-lane
/// builds (NEON, simd128; their lanes hash in `f32`). On aarch64 the fills that take no
/// source (whose vectors hash side by side in 16-bit lanes) pick by instruction counts
/// under QEMU: `Compute` in every dimension (README, "Lookup vs compute"); on wasm32 with
/// simd128, by time
/// under node's V8 (`cargo bench --bench wall`): `Compute` in 1D and 4D, `Table` in 2D
/// and 3D
/// (README, "In the browser"). Grid fills hash
/// once per cell, so there the choice does not matter (equal instruction counts, `cargo
/// bench --bench instructions`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum HashSource {
    /// Computed in the lanes (exact arithmetic, or a register table on AVX-512 VBMI); no
    /// memory reads.
    Compute,
    /// Read from the tables baked at compile time (see [`table`](crate::table)), by scalar
    /// loads or hardware gathers.
    Table,
}

/// The slices given to a fill do not all have the same length.
///
/// Returned instead of truncating or reading out of bounds; nothing is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct LengthMismatch {
    /// The function that refused.
    pub function: &'static str,
    /// The lengths of the coordinate slices, in argument order (`xs`, `ys`, ...).
    pub inputs: [usize; 4],
    /// How many of `inputs` are used (the dimension).
    pub dims: usize,
    /// The length of the output slice (the values).
    pub out: usize,
    /// The lengths of the gradient output slices (`d/dx`, `d/dy`, ...) of a fill with
    /// derivatives.
    pub grads: [usize; 4],
    /// How many of `grads` are used (0 for a fill of values only).
    pub grad_count: usize,
}

impl HashSource {
    /// The default of the build's own lanes, as a constant (see the type's docs; with
    /// run-time dispatch, [`HashSource::default()`] may differ).
    pub const DEFAULT: HashSource = if cfg!(any(
        target_arch = "x86_64",
        all(target_arch = "x86", target_feature = "sse2")
    )) {
        HashSource::Compute
    } else {
        HashSource::Table
    };
}

impl fmt::Display for LengthMismatch {
    #[inline]
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const NAMES: [&str; 4] = ["xs", "ys", "zs", "ws"];
        write!(f, "mnoise::{}: lengths differ:", self.function)?;
        for (name, len) in NAMES.iter().zip(&self.inputs).take(self.dims) {
            write!(f, " {name} {len},")?;
        }
        write!(f, " out {}", self.out)?;
        const GRADS: [&str; 4] = ["d/dx", "d/dy", "d/dz", "d/dw"];
        for (name, len) in GRADS.iter().zip(&self.grads).take(self.grad_count) {
            write!(f, ", {name} {len}")?;
        }
        Ok(())
    }
}

impl core::error::Error for LengthMismatch {}

/// Checks that all inputs, the output and the gradient outputs have one length.
#[inline]
pub(crate) fn check_lengths<const N: usize, const G: usize>(
    function: &'static str,
    inputs: [&[f32]; N],
    out: usize,
    grads: [usize; G],
) -> Result<(), LengthMismatch> {
    let mut lens = [0; 4];
    for (l, s) in lens.iter_mut().zip(inputs) {
        *l = s.len();
    }
    let mut glens = [0; 4];
    glens[..G].copy_from_slice(&grads);
    if inputs.iter().all(|s| s.len() == out) && grads.iter().all(|&g| g == out) {
        Ok(())
    } else {
        Err(LengthMismatch {
            function,
            inputs: lens,
            dims: N,
            out,
            grads: glens,
            grad_count: G,
        })
    }
}

/// The lengths of gradient output slices.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn lens<const G: usize>(grads: &[&mut [f32]; G]) -> [usize; G] {
    let mut l = [0; G];
    for (l, g) in l.iter_mut().zip(grads) {
        *l = g.len();
    }
    l
}

/// What a batch fill evaluates at a vector of points: a value and `G` more outputs (the
/// gradient components of a fill with derivatives; none for a fill of values). A trait
/// with an `#[inline(always)]` method rather than a closure, because a closure cannot carry
/// that attribute on stable Rust, and on the AVX2 path (`avx2.rs`) the kernel must be
/// inlined into the `#[target_feature]` entry function for its intrinsics to be inlined.
/// (Small closures, such as the grids' coordinate functions, are left to the inliner; a
/// call left out of line would show in `cargo bench --bench instructions`.)
pub(crate) trait PointField<L: Lane, const N: usize, const G: usize> {
    fn eval(&self, p: [L; N]) -> (L, [L; G]);
    /// Whether [`fill_points`] hashes one vector ahead: the corner hashes of the next
    /// vector ([`hashes`](Self::hashes)) before the value of this one from its hashes
    /// ([`eval_ahead`](Self::eval_ahead)), so that the next vector's hash chains, the
    /// kernel's longest, run beside this one's blend. Not by default.
    const AHEAD: bool = false;
    /// The corner hashes of `p`'s cell (where [`AHEAD`](Self::AHEAD)).
    #[inline(always)]
    fn hashes(&self, p: [L; N]) -> [L::Bits; kernel::MAX_CORNERS] {
        let _ = p;
        [L::splat(0.0).to_bits(); kernel::MAX_CORNERS]
    }
    /// [`eval`](Self::eval) at `p` from `h`, the [`hashes`](Self::hashes) of `p` (where
    /// [`AHEAD`](Self::AHEAD)).
    #[inline(always)]
    fn eval_ahead(&self, p: [L; N], h: &[L::Bits; kernel::MAX_CORNERS]) -> (L, [L; G]) {
        let _ = h;
        self.eval(p)
    }
    /// Whether [`fill_points`] writes [`combine`](Self::combine)`(value, gradient, old,
    /// old_g)` where `old` and `old_g` are the outputs' contents at the point, not the value
    /// and gradient themselves. Not by default.
    const COMBINES: bool = false;
    /// What is written at a point whose value is `v` and gradient `g` and whose outputs
    /// held `old` and `old_g` (where [`COMBINES`](Self::COMBINES)).
    #[inline(always)]
    fn combine(&self, v: L, g: [L; G], old: L, old_g: [L; G]) -> (L, [L; G]) {
        let _ = (old, old_g);
        (v, g)
    }
}

/// The noise itself, with hash strategy `S`, a seed's lattice offsets and, with `D`, its
/// gradient; `SEEDED` false means offsets of 0, as a constant, so that the unseeded fills
/// do no index shift at all.
pub(crate) struct NoiseField<S, const SEEDED: bool, const D: bool> {
    off: [u32; 4],
    strategy: core::marker::PhantomData<S>,
}

impl<S, const SEEDED: bool, const D: bool> NoiseField<S, SEEDED, D> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    pub(crate) fn new(off: [u32; 4]) -> Self {
        NoiseField {
            off,
            strategy: core::marker::PhantomData,
        }
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn off(&self) -> Option<&[u32; 4]> {
        if SEEDED { Some(&self.off) } else { None }
    }
}

impl<L: Lane, S: kernel::Strategy, const N: usize, const SEEDED: bool> PointField<L, N, 0>
    for NoiseField<S, SEEDED, false>
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval(&self, p: [L; N]) -> (L, [L; 0]) {
        (kernel::noise::<L, S, N>(p, self.off()), [])
    }
    const AHEAD: bool = S::AHEAD;
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn hashes(&self, p: [L; N]) -> [L::Bits; kernel::MAX_CORNERS] {
        kernel::hashes::<L, S, N>(p, self.off())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval_ahead(&self, p: [L; N], h: &[L::Bits; kernel::MAX_CORNERS]) -> (L, [L; 0]) {
        (kernel::noise_ahead::<L, S, N>(p, h), [])
    }
}

impl<L: Lane, S: kernel::Strategy, const N: usize, const SEEDED: bool> PointField<L, N, N>
    for NoiseField<S, SEEDED, true>
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval(&self, p: [L; N]) -> (L, [L; N]) {
        kernel::noise_d::<L, S, N>(p, self.off())
    }
}

/// The vector of points at `i` (`inputs[k][i..i + L::LANES]` for each axis `k`).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn load_at<L: Lane, const N: usize>(inputs: &[&[f32]; N], i: usize) -> [L; N] {
    let mut p = [L::splat(0.0); N];
    for k in 0..N {
        p[k] = L::load(&inputs[k][i..i + L::LANES]);
    }
    p
}

/// `(v, g)`, or where the field [`COMBINES`](PointField::COMBINES), `field.combine(v, g,
/// old, old_g)` with `old` and `old_g` the vectors at `i` of `out` and `grads`.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn combined<L: Lane, F: PointField<L, N, G>, const N: usize, const G: usize>(
    field: &F,
    (v, g): (L, [L; G]),
    out: &[f32],
    grads: &[&mut [f32]; G],
    i: usize,
) -> (L, [L; G]) {
    if F::COMBINES {
        let w = L::LANES;
        let mut old_g = g;
        for k in 0..G {
            old_g[k] = L::load(&grads[k][i..i + w]);
        }
        field.combine(v, g, L::load(&out[i..i + w]), old_g)
    } else {
        (v, g)
    }
}

/// Scratch arrays on a cache-line boundary, so that no vector load of them is split
/// across two lines (the grids' scratch, the batch fills' last partial vector). A function
/// with one on its stack realigns its frame to 64 bytes, and then LLVM's 32- and 64-byte
/// vector spills are aligned too, whatever the caller's stack alignment.
#[repr(C, align(64))]
pub(crate) struct Aligned<T>(pub(crate) T);

impl<T> core::ops::Deref for Aligned<T> {
    type Target = T;
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn deref(&self) -> &T {
        &self.0
    }
}

impl<T> core::ops::DerefMut for Aligned<T> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn deref_mut(&mut self) -> &mut T {
        &mut self.0
    }
}

impl<T, const K: usize> AsMut<[T]> for Aligned<[T; K]> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn as_mut(&mut self) -> &mut [T] {
        &mut self.0
    }
}

/// `s[r]` of each slice. (The slicing helpers below are generic over the array length
/// only: a closure passed to `array::map` in a generic fill is a type of its own in each
/// instance of the fill, and so is `map`'s machinery, which was a fifth of the library's
/// LLVM IR, `cargo llvm-lines --release --lib`, before they took its place.)
#[inline(always)]
pub(crate) fn cut<const N: usize>(s: [&[f32]; N], r: Range<usize>) -> [&[f32]; N] {
    s.map(|s| &s[r.clone()])
}

/// `s[r]` of each mutable slice.
#[inline(always)]
pub(crate) fn cut_mut<'a, const N: usize>(
    s: &'a mut [&mut [f32]; N],
    r: Range<usize>,
) -> [&'a mut [f32]; N] {
    s.each_mut().map(|s| &mut s[r.clone()])
}

/// The first `len` values of each vector-sized buffer.
#[inline(always)]
pub(crate) fn slices<const N: usize>(b: &[[f32; MAX_LANES]; N], len: usize) -> [&[f32]; N] {
    b.each_ref().map(|b| &b[..len])
}

/// The first `len` values of each vector-sized buffer, mutable.
#[inline(always)]
pub(crate) fn slices_mut<const N: usize>(
    b: &mut [[f32; MAX_LANES]; N],
    len: usize,
) -> [&mut [f32]; N] {
    b.each_mut().map(|b| &mut b[..len])
}

/// `out[i], grads[..][i] = field(inputs[..][i])` on `L` lanes (the value combined with
/// `out[i]` where the field [`COMBINES`](PointField::COMBINES)); the last partial vector is
/// padded with zeros and only its real lanes are written. Lengths must have been checked.
///
/// The kernel is inlined once: the whole vectors and the padded last one are two passes of
/// one loop over [`vectors`], not a loop and a copy of it for the tail. (Everything here is
/// inlined into the dispatched entry functions, so each copy of the kernel is compiled once
/// per fill, lane type and hash source. With the tail's own copy, `cargo build --release
/// --lib` of the library alone took 155 and 167 s on a 2-vCPU Zen 5, against 86 and 98 s
/// with one copy, run in turn; its machine code 3.85 MB against 2.54 MB. The executed
/// instructions per sample moved by -2.4% to +1.0%, `cargo bench --bench instructions`.)
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn fill_points<L: Lane, F: PointField<L, N, G>, const N: usize, const G: usize>(
    inputs: [&[f32]; N],
    out: &mut [f32],
    grads: &mut [&mut [f32]; G],
    field: &F,
) {
    // The tail's buffers hold one vector (a build error, not a short buffer, otherwise).
    const { assert!(L::LANES <= MAX_LANES) };
    if const { L::LANES == 1 } {
        // No partial vector, and no buffers for one (the scalar lane, on thumbv7em: with
        // them and the realigned frame they bring, `fill4` executed 2168.0 instead of
        // 2143.8 instructions per point, `python3 tools/count.py` in `examples/firmware`).
        vectors(inputs, out, grads, field);
        return;
    }
    let w = L::LANES;
    let n = out.len();
    let full = n - n % w;
    let rem = n - full;
    // The last partial vector: its points padded with zeros and, where the field combines,
    // the outputs it combines with.
    let mut buf = Aligned([[0f32; MAX_LANES]; N]);
    let mut o = Aligned([0f32; MAX_LANES]);
    let mut og = Aligned([[0f32; MAX_LANES]; G]);
    if rem > 0 {
        for k in 0..N {
            buf[k][..rem].copy_from_slice(&inputs[k][full..n]);
        }
        if F::COMBINES {
            o[..rem].copy_from_slice(&out[full..]);
            for k in 0..G {
                og[k][..rem].copy_from_slice(&grads[k][full..n]);
            }
        }
    }
    for tail in [false, true] {
        if tail && rem == 0 {
            break;
        }
        let (ins, o, mut g) = if tail {
            (slices(&buf, w), &mut o[..w], slices_mut(&mut og, w))
        } else {
            (
                cut(inputs, 0..full),
                &mut out[..full],
                cut_mut(grads, 0..full),
            )
        };
        vectors(ins, o, &mut g, field);
    }
    if rem > 0 {
        out[full..].copy_from_slice(&o[..rem]);
        for k in 0..G {
            grads[k][full..].copy_from_slice(&og[k][..rem]);
        }
    }
}

/// [`fill_points`] on whole vectors: `out.len()` is a multiple of `L::LANES`, and each
/// slice is as long as `out`.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn vectors<L: Lane, F: PointField<L, N, G>, const N: usize, const G: usize>(
    inputs: [&[f32]; N],
    out: &mut [f32],
    grads: &mut [&mut [f32]; G],
    field: &F,
) {
    let w = L::LANES;
    let n = out.len();
    // Every slice cut to `n` (the callers checked that the lengths are equal, so this cuts
    // nothing), so that the loop's slices of `i..i + w` need no bounds checks and
    // the loads no fallback (before, a compare and branch per slice and vector and a
    // zeroed register per load: commit 218022c, `cargo bench --bench instructions`).
    let inputs = cut(inputs, 0..n);
    let grads = cut_mut(grads, 0..n);
    let mut i = 0;
    if F::AHEAD && L::ahead(1, N) {
        if n < w {
            return;
        }
        // The hashes of the vector at `i` come from the iteration before (the first from
        // here); each iteration hashes the next vector (the last one hashes its own again,
        // so that the loop has one body), then blends its own.
        let mut h = field.hashes(load_at(&inputs, 0));
        while i + w <= n {
            let j = if i + 2 * w <= n { i + w } else { i };
            let next = field.hashes(load_at(&inputs, j));
            let p = load_at(&inputs, i);
            let (v, g) = combined(field, field.eval_ahead(p, &h), out, &grads, i);
            v.store(&mut out[i..i + w]);
            for k in 0..G {
                g[k].store(&mut grads[k][i..i + w]);
            }
            h = next;
            i += w;
        }
    } else {
        while i + w <= n {
            let (v, g) = combined(field, field.eval(load_at(&inputs, i)), out, &grads, i);
            v.store(&mut out[i..i + w]);
            for k in 0..G {
                g[k].store(&mut grads[k][i..i + w]);
            }
            i += w;
        }
    }
}

/// What a batch fill evaluates, written once for any lanes: `run` fills `out` (and the `G`
/// gradient outputs) at the points of `inputs` on lanes `L`. The noise ([`NoisePoints`])
/// and the fractals implement it. Lengths must have been checked.
pub(crate) trait Points<const N: usize, const G: usize> {
    fn run<L: Lane>(&self, inputs: [&[f32]; N], out: &mut [f32], grads: &mut [&mut [f32]; G]);
}

/// The noise with a hash source and a seed's lattice offsets, as values (`D` false, no
/// extra outputs) or with its gradient (`D` true, `N` gradient outputs).
#[derive(Clone, Copy)]
pub(crate) struct NoisePoints<const D: bool> {
    pub(crate) hash: HashSource,
    pub(crate) off: [u32; 4],
}

macro_rules! noise_points {
    ($d:literal, $g:tt) => {
        impl<const N: usize> Points<N, $g> for NoisePoints<$d> {
            #[cfg_attr(not(debug_assertions), inline(always))]
            #[cfg_attr(debug_assertions, inline)]
            fn run<L: Lane>(
                &self,
                inputs: [&[f32]; N],
                out: &mut [f32],
                grads: &mut [&mut [f32]; $g],
            ) {
                // (Measured: with the offsets a run-time value in the unseeded fills too,
                // `fill3` cost 50.1 instead of 47.9 instructions per sample; `cargo bench
                // --bench instructions`.)
                let off = self.off;
                let seeded = kernel::seed_offsets(&off).is_some();
                match (self.hash, seeded) {
                    (HashSource::Compute, false) => fill_points::<L, _, N, _>(
                        inputs,
                        out,
                        grads,
                        &NoiseField::<Compute, false, $d>::new(off),
                    ),
                    (HashSource::Compute, true) => fill_points::<L, _, N, _>(
                        inputs,
                        out,
                        grads,
                        &NoiseField::<Compute, true, $d>::new(off),
                    ),
                    (HashSource::Table, false) => fill_points::<L, _, N, _>(
                        inputs,
                        out,
                        grads,
                        &NoiseField::<Table, false, $d>::new(off),
                    ),
                    (HashSource::Table, true) => fill_points::<L, _, N, _>(
                        inputs,
                        out,
                        grads,
                        &NoiseField::<Table, true, $d>::new(off),
                    ),
                }
            }
        }
    };
}
noise_points!(false, 0);
noise_points!(true, N);

/// A batch fill of `points` over slices whose lengths were checked, on the batch lanes of
/// the instruction set it runs on.
pub(crate) struct BatchJob<'a, P, const N: usize, const G: usize> {
    pub(crate) points: P,
    pub(crate) inputs: [&'a [f32]; N],
    pub(crate) out: &'a mut [f32],
    pub(crate) grads: [&'a mut [f32]; G],
}

impl<I: Batch<N, G>, P: Points<N, G>, const N: usize, const G: usize> Job<I>
    for BatchJob<'_, P, N, G>
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn run(mut self) {
        // (Where `W` is `L`, both arms are one instance.)
        if <I as Batch<N, G>>::wide() {
            self.points
                .run::<<I as Batch<N, G>>::W>(self.inputs, self.out, &mut self.grads);
        } else {
            self.points
                .run::<<I as Batch<N, G>>::L>(self.inputs, self.out, &mut self.grads);
        }
    }
}

// Unoptimized builds only (`cargo test`, which CI runs): with the kernel forced inline, an
// optimized build of these instances took over ten minutes to compile.
#[cfg(all(test, debug_assertions))]
mod tests {
    //! The batch fills' loop on the lane types the builds give them (`dispatch.rs` picks per
    //! target: the scalar lane on 32-bit Arm and in scalar wasm's 3D and 4D, `Widest`, and
    //! vectors side by side on x86, aarch64 and wasm32 simd128), against the scalar kernel
    //! bit for bit, tails included: the host's build runs each target's choice on its own
    //! `Widest`.
    extern crate std;
    use super::*;
    use std::{format, vec, vec::Vec};

    fn same(a: f32, b: f32) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// Coordinates of axis `k`: a fixed LCG in [-100, 100) with the edge cases between.
    fn coords(len: usize, k: usize) -> Vec<f32> {
        const EDGES: [f32; 12] = [
            0.0,
            -0.0,
            0.5,
            -61.0,
            60.999_996,
            16_777_216.0,
            -3.0e30,
            f32::MAX,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            1.0e-40,
        ];
        let mut s = 0x9E37_79B9u32.wrapping_mul(k as u32 + 1);
        (0..len)
            .map(|i| {
                s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                if i % 7 == k {
                    EDGES[(i / 7 + k) % EDGES.len()]
                } else {
                    (s >> 8) as f32 / (1u32 << 24) as f32 * 200.0 - 100.0
                }
            })
            .collect()
    }

    fn check<L: Lane, const N: usize>(name: &str) {
        for len in [0usize, 1, 2, 3, 5, 8, 15, 16, 17, 33, 70] {
            let c: Vec<Vec<f32>> = (0..N).map(|k| coords(len, k)).collect();
            let inputs: [&[f32]; N] = core::array::from_fn(|k| &c[k][..]);
            for hash in [HashSource::Compute, HashSource::Table] {
                for off in [[0; 4], crate::ModifiedNoise::new(7).offsets()] {
                    let so = kernel::seed_offsets(&off);
                    let mut out = vec![f32::NAN; len];
                    NoisePoints::<false> { hash, off }.run::<L>(inputs, &mut out, &mut []);
                    let mut dout = vec![f32::NAN; len];
                    let mut g: Vec<Vec<f32>> = (0..N).map(|_| vec![f32::NAN; len]).collect();
                    let mut gs: [&mut [f32]; N] = {
                        let mut it = g.iter_mut();
                        core::array::from_fn(|_| &mut it.next().unwrap()[..])
                    };
                    NoisePoints::<true> { hash, off }.run::<L>(inputs, &mut dout, &mut gs);
                    for i in 0..len {
                        let p: [f32; N] = core::array::from_fn(|k| c[k][i]);
                        let v = kernel::noise::<f32, Compute, N>(p, so);
                        let (dv, dg) = kernel::noise_d::<f32, Compute, N>(p, so);
                        let what = format!("{name} {N}D {hash:?} {off:?} len {len} [{i}] at {p:?}");
                        assert!(same(out[i], v), "{what}: {} vs {v}", out[i]);
                        assert!(same(dout[i], dv), "{what} (with the gradient)");
                        for k in 0..N {
                            assert!(same(g[k][i], dg[k]), "{what}: gradient {k}");
                        }
                    }
                }
            }
        }
    }

    fn check_all<L: Lane>(name: &str) {
        check::<L, 1>(name);
        check::<L, 2>(name);
        check::<L, 3>(name);
        check::<L, 4>(name);
    }

    #[test]
    fn the_scalar_lane_fills_the_scalar_bits() {
        check_all::<f32>("f32");
    }

    /// `f32x4` and vectors of it side by side, where `wide`'s lanes are 128-bit vectors
    /// and the fills take them (SSE2, NEON, simd128); other builds' fills are the suite's.
    #[cfg(any(
        all(
            any(target_arch = "x86_64", target_arch = "x86"),
            not(target_feature = "avx")
        ),
        all(target_arch = "wasm32", target_feature = "simd128"),
        all(target_arch = "aarch64", target_feature = "neon")
    ))]
    #[test]
    fn vectors_fill_the_scalar_bits() {
        use crate::lane::Pair;
        use wide::f32x4;
        check_all::<f32x4>("f32x4");
        check_all::<Pair<f32x4>>("Pair<f32x4>");
        check_all::<Pair<Pair<f32x4>>>("Pair<Pair<f32x4>>");
    }
}
