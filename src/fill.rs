//! Batch fills over structure-of-arrays slices, on the widest lanes the build has.
//!
//! The public fills (here, in `grid`, `modified` and `fractal`) are deliberately not
//! `#[inline]`: each one pulls in every lane width, hash source and dispatch target, and an
//! `#[inline]` function is compiled again in every crate that calls it. With them inline,
//! `cargo build --release --tests` from a clean target took 26 minutes on 2 cores; a call per fill costs nothing next to
//! the fill.

use core::fmt;

use crate::kernel::{self, Compute, Table};
use crate::lane::{Lane, MAX_LANES};

/// The native lanes of the build: `f32x16` where the target has 512-bit vectors
/// (AVX-512F), `f32x8` where it has 256-bit vectors (AVX), else `f32x4`. The grid fills
/// use them as they are.
#[cfg(target_feature = "avx512f")]
pub(crate) type Widest = wide::f32x16;
#[cfg(all(target_feature = "avx", not(target_feature = "avx512f")))]
pub(crate) type Widest = wide::f32x8;
#[cfg(not(target_feature = "avx"))]
pub(crate) type Widest = wide::f32x4;

/// A dimension, to pick the batch lanes of dimension `N` by type.
pub(crate) struct Dim<const N: usize>;

/// The lanes the batch fills of a dimension use: `Widest` vectors side by side
/// ([`Pair`]), so that the hash chains of independent vectors overlap. On one vector the
/// kernel is latency-bound on x86. (The widths were chosen by timing one, two and four
/// vectors with the peer comparison, x86-64-v3, edited by hand; no committed command
/// reproduces that comparison, so its figures are not kept here.)
/// Targets without x86 vectors keep one vector (their lanes are arrays, or unmeasured).
#[cfg(not(all(
    feature = "runtime-dispatch",
    target_arch = "x86_64",
    not(target_feature = "avx2")
)))]
pub(crate) trait BatchLanes {
    /// The lanes of the value fills.
    type L: Lane;
    /// The lanes of the fills with a gradient (more live state per lane).
    type D: Lane;
}
/// (With run-time dispatch, every dimension also has its AVX2 lanes.)
#[cfg(all(
    feature = "runtime-dispatch",
    target_arch = "x86_64",
    not(target_feature = "avx2")
))]
pub(crate) trait BatchLanes: crate::avx2::Avx2Lanes {
    /// The lanes of the value fills.
    type L: Lane;
    /// The lanes of the fills with a gradient (more live state per lane).
    type D: Lane;
}

/// The batch lanes of a fill without (`false`) or with (`true`) a gradient.
#[cfg(not(all(
    feature = "runtime-dispatch",
    target_arch = "x86_64",
    not(target_feature = "avx2")
)))]
pub(crate) trait PickLanes<const D: bool> {
    type L: Lane;
}
/// (With run-time dispatch, also on AVX2.)
#[cfg(all(
    feature = "runtime-dispatch",
    target_arch = "x86_64",
    not(target_feature = "avx2")
))]
pub(crate) trait PickLanes<const D: bool>: crate::avx2::Avx2Pick<D> {
    type L: Lane;
}
impl<const N: usize> PickLanes<false> for Dim<N>
where
    Dim<N>: BatchLanes,
{
    type L = <Dim<N> as BatchLanes>::L;
}
impl<const N: usize> PickLanes<true> for Dim<N>
where
    Dim<N>: BatchLanes,
{
    type L = <Dim<N> as BatchLanes>::D;
}

#[cfg(any(target_arch = "x86_64", target_arch = "x86"))]
mod batch_lanes {
    use super::{BatchLanes, Dim, Widest};
    use crate::lane::Pair;

    /// 1D and 2D: four vectors with AVX (two with SSE2 or AVX-512).
    #[cfg(all(target_feature = "avx", not(target_feature = "avx512f")))]
    type Low = Pair<Pair<Widest>>;
    #[cfg(not(all(target_feature = "avx", not(target_feature = "avx512f"))))]
    type Low = Pair<Widest>;
    /// 3D: four vectors with SSE2 (two with AVX or AVX-512).
    #[cfg(not(target_feature = "avx"))]
    type Three = Pair<Pair<Widest>>;
    #[cfg(target_feature = "avx")]
    type Three = Pair<Widest>;

    impl BatchLanes for Dim<1> {
        type L = Low;
        type D = Low;
    }
    impl BatchLanes for Dim<2> {
        type L = Low;
        type D = Low;
    }
    impl BatchLanes for Dim<3> {
        type L = Three;
        type D = Three;
    }
    /// 4D (not measured separately): two vectors everywhere.
    impl BatchLanes for Dim<4> {
        type L = Pair<Widest>;
        /// With a gradient, one vector: on two, LLVM keeps the 4D state in memory
        /// (`fill4_d` on AVX2: 521.8 instructions per sample on two `f32x8`, 211.2 on one;
        /// `fill4` 99.6 and 103.0; `cargo bench --bench instructions`).
        type D = Widest;
    }
}

#[cfg(not(any(target_arch = "x86_64", target_arch = "x86")))]
impl<const N: usize> BatchLanes for Dim<N> {
    type L = Widest;
    type D = Widest;
}

/// Where the lattice hash comes from. Both give identical bits; only speed differs.
///
/// The default is the one measured faster for the batch fills on the build's lanes
/// (`cd compare && cargo bench`, its `compute hash` and `table hash` rows): `Table` on
/// 4-lane builds (SSE2: 2D about 14% faster, 3D about 4% slower), `Compute` with AVX and
/// AVX-512 (2D 12 to 25% and 3D 35 to 40% faster), since a table read costs one scalar load
/// per lane. Grid fills hash once per cell, so there the choice does not matter (equal
/// instruction counts, `cargo bench --bench instructions`).
///
/// With the `runtime-dispatch` feature (on by default) an x86-64 build without AVX2 runs
/// the fills on AVX2 when the CPU has it, and then `HashSource::default()` is `Compute`;
/// [`HashSource::DEFAULT`] is the build's own choice, fixed at compile time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum HashSource {
    /// Computed in the lanes (`v*v mod 61` in exact `f32` arithmetic); no memory reads.
    Compute,
    /// Read from the tables baked at compile time (see [`table`](crate::table)).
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
    /// run-time dispatch to AVX2, [`HashSource::default()`] may differ).
    pub const DEFAULT: HashSource = if cfg!(target_feature = "avx") {
        HashSource::Compute
    } else {
        HashSource::Table
    };
}

impl Default for HashSource {
    /// [`HashSource::DEFAULT`], or `Compute` where the fills run on AVX2 by run-time
    /// dispatch.
    #[inline]
    fn default() -> Self {
        #[cfg(all(
            feature = "runtime-dispatch",
            target_arch = "x86_64",
            not(target_feature = "avx2")
        ))]
        if crate::avx2::available() {
            return HashSource::Compute;
        }
        HashSource::DEFAULT
    }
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
pub(crate) trait PointField<L, const N: usize, const G: usize> {
    fn eval(&self, p: [L; N]) -> (L, [L; G]);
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

/// `out[i], grads[..][i] = field(inputs[..][i])` on `L` lanes; the last partial vector is
/// padded with zeros and only its real lanes are written. Lengths must have been checked.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn fill_points<L: Lane, const N: usize, const G: usize>(
    inputs: [&[f32]; N],
    out: &mut [f32],
    grads: &mut [&mut [f32]; G],
    field: &impl PointField<L, N, G>,
) {
    let w = L::LANES;
    let n = out.len();
    let mut i = 0;
    while i + w <= n {
        let mut p = [L::splat(0.0); N];
        for k in 0..N {
            p[k] = L::load(&inputs[k][i..]);
        }
        let (v, g) = field.eval(p);
        v.store(&mut out[i..]);
        for k in 0..G {
            g[k].store(&mut grads[k][i..]);
        }
        i += w;
    }
    if i < n {
        let rem = n - i;
        let mut buf = [[0f32; MAX_LANES]; N];
        for k in 0..N {
            buf[k][..rem].copy_from_slice(&inputs[k][i..]);
        }
        let mut p = [L::splat(0.0); N];
        for k in 0..N {
            p[k] = L::load(&buf[k]);
        }
        let mut o = [0f32; MAX_LANES];
        let (v, g) = field.eval(p);
        v.store(&mut o);
        out[i..].copy_from_slice(&o[..rem]);
        for k in 0..G {
            g[k].store(&mut o);
            grads[k][i..].copy_from_slice(&o[..rem]);
        }
    }
}

/// `noise` (and with `D` its gradient, `G = N` outputs) of dimension `N` at every point of
/// the inputs, with the chosen hash source and a seed's lattice offsets.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn fill_noise<const N: usize, const G: usize, const D: bool>(
    function: &'static str,
    hash: HashSource,
    off: [u32; 4],
    inputs: [&[f32]; N],
    out: &mut [f32],
    mut grads: [&mut [f32]; G],
) -> Result<(), LengthMismatch>
where
    Dim<N>: BatchLanes + PickLanes<D>,
    NoiseFields<D>: NoiseFieldsFor<N, G>,
{
    check_lengths(function, inputs, out.len(), lens(&grads))?;
    #[cfg(all(
        feature = "runtime-dispatch",
        target_arch = "x86_64",
        not(target_feature = "avx2")
    ))]
    if crate::avx2::try_noise_points::<N, G, D>(hash, off, inputs, out, &mut grads) {
        return Ok(());
    }
    noise_points::<<Dim<N> as PickLanes<D>>::L, N, G, D>(hash, off, inputs, out, &mut grads);
    Ok(())
}

/// The four `NoiseField`s of a value (`D` false, no extra outputs) or derivative (`D` true,
/// `N` gradient outputs) fill, as one bound.
pub(crate) struct NoiseFields<const D: bool>;

/// `NoiseField<S, SEEDED, D>` is a `PointField<L, N, G>` for every hash source, seeding
/// and lanes.
pub(crate) trait NoiseFieldsFor<const N: usize, const G: usize> {
    /// Runs `fill_points` with the field of `hash` and `off`.
    fn run<L: Lane>(
        hash: HashSource,
        off: [u32; 4],
        inputs: [&[f32]; N],
        out: &mut [f32],
        grads: &mut [&mut [f32]; G],
    );
}

macro_rules! noise_fields {
    ($d:literal, $g:tt) => {
        impl<const N: usize> NoiseFieldsFor<N, $g> for NoiseFields<$d> {
            #[cfg_attr(not(debug_assertions), inline(always))]
            #[cfg_attr(debug_assertions, inline)]
            fn run<L: Lane>(
                hash: HashSource,
                off: [u32; 4],
                inputs: [&[f32]; N],
                out: &mut [f32],
                grads: &mut [&mut [f32]; $g],
            ) {
                // (Measured: with the offsets a run-time value in the unseeded fills too,
                // `fill3` cost 50.1 instead of 47.9 instructions per sample; `cargo bench
                // --bench instructions`.)
                let seeded = kernel::seed_offsets(&off).is_some();
                match (hash, seeded) {
                    (HashSource::Compute, false) => fill_points::<L, N, _>(
                        inputs,
                        out,
                        grads,
                        &NoiseField::<Compute, false, $d>::new(off),
                    ),
                    (HashSource::Compute, true) => fill_points::<L, N, _>(
                        inputs,
                        out,
                        grads,
                        &NoiseField::<Compute, true, $d>::new(off),
                    ),
                    (HashSource::Table, false) => fill_points::<L, N, _>(
                        inputs,
                        out,
                        grads,
                        &NoiseField::<Table, false, $d>::new(off),
                    ),
                    (HashSource::Table, true) => fill_points::<L, N, _>(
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
noise_fields!(false, 0);
noise_fields!(true, N);

/// The batch fill of `noise` (with `D`, and its gradient) on lanes `L`. Lengths must have
/// been checked.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn noise_points<L: Lane, const N: usize, const G: usize, const D: bool>(
    hash: HashSource,
    off: [u32; 4],
    inputs: [&[f32]; N],
    out: &mut [f32],
    grads: &mut [&mut [f32]; G],
) where
    NoiseFields<D>: NoiseFieldsFor<N, G>,
{
    <NoiseFields<D> as NoiseFieldsFor<N, G>>::run::<L>(hash, off, inputs, out, grads);
}

macro_rules! fill_fns {
    ($($dim:literal: $fill:ident, $with:ident, [$($x:ident),+];)*) => {$(
        #[doc = concat!("Fills `out[i]` with ", $dim, "D noise at the `i`-th point of the input \
            slices, with the default [`HashSource`].")]
        ///
        /// Uses the widest lanes the build has; every value equals the scalar reference bit
        /// for bit, tails included. All slices must have the same length (any length,
        /// including 0), else nothing is written and [`LengthMismatch`] names the lengths.
        // Not `#[inline]`: a fill is compiled once, in this crate (see `fill.rs`).
        #[allow(clippy::missing_inline_in_public_items)]
        pub fn $fill($($x: &[f32],)+ out: &mut [f32]) -> Result<(), LengthMismatch> {
            fill_noise::<_, 0, false>(stringify!($fill), HashSource::default(), [0; 4], [$($x),+], out, [])
        }

        #[doc = concat!("[`", stringify!($fill), "`] with the hash source chosen explicitly.")]
        // Not `#[inline]`: a fill is compiled once, in this crate (see `fill.rs`).
        #[allow(clippy::missing_inline_in_public_items)]
        pub fn $with(
            hash: HashSource,
            $($x: &[f32],)+
            out: &mut [f32],
        ) -> Result<(), LengthMismatch> {
            fill_noise::<_, 0, false>(stringify!($with), hash, [0; 4], [$($x),+], out, [])
        }
    )*};
}

fill_fns! {
    1: fill1, fill1_with, [xs];
    2: fill2, fill2_with, [xs, ys];
    3: fill3, fill3_with, [xs, ys, zs];
    4: fill4, fill4_with, [xs, ys, zs, ws];
}
