//! Fractal sums of octaves: fBm, turbulence and ridged noise, on every path.

use crate::fill::{HashSource, PointField, Points, cut, cut_mut, fill_points};
#[cfg(not(target_os = "none"))]
use crate::grid::EmitLoop;
use crate::grid::{Emit, GradFill, Grid, GridFill, GridScratch, grid_chunks, grid_fill};
use crate::hash::offsets;
use crate::kernel::{self, Compute, Table};
use crate::lane::{Dim, Lane};

/// The constructors' lacunarity: 2π/3 rounded to binary32 (`0x40060A92`, 2.0943952), the
/// default of the noise crate (noise-rs) too.
///
/// Not 2: every octave of lattice noise is 0 at the integer points of its own lattice, and
/// with lacunarity 2 each octave's lattice contains the one before it, so fBm of any number
/// of octaves was exactly 0 at every integer point (a heightmap at step 1/16 was flat at
/// every 16th sample of each axis). With 2π/3 the octaves' zeros no longer coincide; only
/// the origin, where every octave is 0 whatever the lacunarity, stays 0.
/// [`Fractal::with_lacunarity`]`(2.0)` gives the dyadic sum.
pub const DEFAULT_LACUNARITY: f32 = 2.094_395_2;

/// Most octaves a [`Fractal`] sums; more are treated as this many.
pub const MAX_OCTAVES: u32 = 32;

/// What a [`Fractal`] sums.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum FractalKind {
    /// Fractional Brownian motion: `sum amp * n`, normalized to `[-1, 1]`.
    #[default]
    Fbm,
    /// Perlin's turbulence: `sum amp * |n|`, normalized to `[0, 1]`.
    Turbulence,
    /// Ridged noise: `sum amp * (1 - |n| / B)^2` with `B = N/2` the noise bound,
    /// normalized to `[0, 1]` (1 on the ridges, where the noise crosses zero). No
    /// inter-octave weighting, so every octave is independent.
    Ridged,
    /// Derivative-damped fBm (Inigo Quilez's terrain): each octave's noise divided by
    /// `1 + |D|^2`, with `D` the sum of the octave gradients so far (this one included),
    /// normalized like fBm to `[-1, 1]`. Slopes flatten the finer octaves, which gives
    /// eroded-looking terrain. Its `eval_d` gradient is NaN (it would need the noise's
    /// second derivatives).
    DampedFbm,
}

/// A sum of noise octaves, evaluated identically (bit for bit) on the scalar, lane, batch
/// and grid paths.
///
/// With `n_o = noiseN(p * freq_o)` (each coordinate multiplied by `freq_o`), in binary32
/// and in this order:
///
/// ```text
/// freq_0 = 1, amp_0 = 1, freq_{o+1} = freq_o * lacunarity, amp_{o+1} = amp_o * gain
/// term_o = n_o | |n_o| | (1 - |n_o| * (2/N)) squared       (Fbm | Turbulence | Ridged)
/// sum = 0; for o in 0..octaves: sum = sum + amp_o * term_o
/// total = 0; for o in 0..octaves: total = total + |amp_o|
/// result = clamp(sum * (1 / (B * total)))  (B = N/2; B = 1 for Ridged)
/// ```
///
/// For [`DampedFbm`](FractalKind::DampedFbm) the term is, with `(n_o, g_o) = noiseN_d(p *
/// freq_o)` and `D` starting at 0 on every axis,
///
/// ```text
/// D_k = D_k + g_o,k  (every axis k);  dd = ((D_0*D_0 + D_1*D_1) + D_2*D_2) + D_3*D_3
/// term_o = n_o / (1 + dd)
/// ```
///
/// and it is normalized like fBm. The gradient (`evalN_d`, `fillN_d`, `fill_gridN_d`) is
/// the chain rule through each octave's frequency, summed in octave order and normalized,
/// with `sgn(n)` the sign bit of `n_o` applied to `g`:
///
/// ```text
/// c_o = amp_o * freq_o                          (one binary32 product)
/// Fbm: c_o;  Turbulence: c_o, on sgn(n)*g;  Ridged: c_o * (r_o * (-2 * (2/N))), on sgn(n)*g
/// grad_k = 0; for o in 0..octaves: grad_k = grad_k + c_o * g_o,k
/// gradient_k = grad_k * (1 / (B * total))
/// ```
///
/// (`r_o = 1 - |n_o| * (2/N)`; the gradient is the one of the unclamped `sum * norm`; NaN
/// for `DampedFbm`). The value of the `_d` functions has the bits of the value functions.
///
/// The result is clamped to the stated range (`[-1, 1]` for fBm, `[0, 1]` otherwise), which absorbs the
/// rounding of the sum. NaN or infinite coordinates give NaN, and so does a finite
/// coordinate whose product with an octave's frequency overflows. `octaves == 0` gives 0;
/// octaves above [`MAX_OCTAVES`] count as that many.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Fractal {
    /// What to sum.
    pub kind: FractalKind,
    /// How many octaves (0 to [`MAX_OCTAVES`]).
    pub octaves: u32,
    /// Frequency ratio between octaves (2 is usual).
    pub lacunarity: f32,
    /// Amplitude ratio between octaves (0.5 is usual).
    pub gain: f32,
    /// Where the lattice hash comes from; no effect on the values.
    pub hash: HashSource,
    /// The seed of every octave (the same lattice offsets in each; 0 is the unseeded
    /// noise). See [`ModifiedNoise`](crate::ModifiedNoise) for what a seed is.
    pub seed: u32,
}

impl Default for Fractal {
    #[inline]
    fn default() -> Self {
        Fractal::fbm(4)
    }
}

impl Fractal {
    /// A sum of `kind` with `octaves` octaves, lacunarity [`DEFAULT_LACUNARITY`] (2π/3),
    /// gain 0.5, the computed hash, seed 0.
    #[inline]
    #[must_use]
    pub const fn new(kind: FractalKind, octaves: u32) -> Self {
        Fractal {
            kind,
            octaves,
            lacunarity: DEFAULT_LACUNARITY,
            gain: 0.5,
            hash: HashSource::Compute,
            seed: 0,
        }
    }

    /// fBm with `octaves` octaves, lacunarity [`DEFAULT_LACUNARITY`], gain 0.5.
    #[inline]
    #[must_use]
    pub const fn fbm(octaves: u32) -> Self {
        Fractal::new(FractalKind::Fbm, octaves)
    }

    /// Turbulence with `octaves` octaves, lacunarity [`DEFAULT_LACUNARITY`], gain 0.5.
    #[inline]
    #[must_use]
    pub const fn turbulence(octaves: u32) -> Self {
        Fractal::new(FractalKind::Turbulence, octaves)
    }

    /// Ridged noise with `octaves` octaves, lacunarity [`DEFAULT_LACUNARITY`], gain 0.5.
    #[inline]
    #[must_use]
    pub const fn ridged(octaves: u32) -> Self {
        Fractal::new(FractalKind::Ridged, octaves)
    }

    /// The same with another lacunarity.
    #[inline]
    #[must_use]
    pub const fn with_lacunarity(self, lacunarity: f32) -> Self {
        Fractal { lacunarity, ..self }
    }

    /// The same with another gain.
    #[inline]
    #[must_use]
    pub const fn with_gain(self, gain: f32) -> Self {
        Fractal { gain, ..self }
    }

    /// The same with another hash source.
    #[inline]
    #[must_use]
    pub const fn with_hash(self, hash: HashSource) -> Self {
        Fractal { hash, ..self }
    }

    /// The same with another seed.
    #[inline]
    #[must_use]
    pub const fn with_seed(self, seed: u32) -> Self {
        Fractal { seed, ..self }
    }

    /// `(freq_o, amp_o)` for each octave, by the recurrence of the type's docs.
    fn octave_params(&self) -> impl Iterator<Item = (f32, f32)> + use<> {
        let (lacunarity, gain) = (self.lacunarity, self.gain);
        (0..self.octaves.min(MAX_OCTAVES)).scan((1.0f32, 1.0f32), move |s, _| {
            let now = *s;
            *s = (s.0 * lacunarity, s.1 * gain);
            Some(now)
        })
    }

    /// `(1 / (B * total), lower end of the range)` for dimension `dims`; the factor is 0
    /// without octaves.
    fn scale(&self, dims: usize) -> (f32, f32) {
        let mut total = 0.0f32;
        for (_, amp) in self.octave_params() {
            total += f32::from_bits(amp.to_bits() & 0x7FFF_FFFF);
        }
        let bound = if self.kind == FractalKind::Ridged {
            1.0
        } else {
            dims as f32 * 0.5
        };
        let norm = if self.octaves > 0 {
            1.0 / (bound * total)
        } else {
            0.0
        };
        (
            norm,
            if matches!(self.kind, FractalKind::Fbm | FractalKind::DampedFbm) {
                -1.0
            } else {
                0.0
            },
        )
    }
}

/// The term an octave contributes (for `DampedFbm`, the undamped noise: the damping needs
/// the gradient and is applied by [`eval_carry`]).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn term<L: Lane, const N: usize>(kind: FractalKind, n: L) -> L {
    match kind {
        FractalKind::Fbm | FractalKind::DampedFbm => n,
        FractalKind::Turbulence => n.abs(),
        FractalKind::Ridged => {
            let r = L::splat(1.0) - n.abs() * L::splat(2.0 / N as f32);
            r * r
        }
    }
}

/// A fractal at a vector of points, with hash strategy `S`, and with `D` its gradient
/// (see [`PointField`]).
struct FractalField<'a, S, const D: bool> {
    f: &'a Fractal,
    scale: (f32, f32),
    off: [u32; 4],
    strategy: core::marker::PhantomData<S>,
}

impl<'a, S, const D: bool> FractalField<'a, S, D> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn new(f: &'a Fractal, scale: (f32, f32)) -> Self {
        FractalField {
            f,
            scale,
            off: offsets(f.seed),
            strategy: core::marker::PhantomData,
        }
    }
}

impl<L: Lane, S: kernel::Strategy, const N: usize> PointField<L, N, 0>
    for FractalField<'_, S, false>
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval(&self, p: [L; N]) -> (L, [L; 0]) {
        (
            eval_carry::<L, S, N, false>(self.f, self.scale, &self.off, p).0,
            [],
        )
    }
}

impl<L: Lane, S: kernel::Strategy, const N: usize> PointField<L, N, N>
    for FractalField<'_, S, true>
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval(&self, p: [L; N]) -> (L, [L; N]) {
        eval_carry::<L, S, N, true>(self.f, self.scale, &self.off, p)
    }
}

/// An octave of a grid fill: `old + amp * term(noise)` (and, with the gradient, `old_g +
/// c * term'(noise) g`, or for `DampedFbm` the accumulated octave gradients `D` in the
/// gradient outputs), where the first octave's `old` is 0 (not the buffer's contents) and
/// the last octave's sum is finished (`finish(norm, lo, sum)`, the gradient times `norm`,
/// NaN for `DampedFbm`): the same operations as [`eval_carry`]'s with the buffers zeroed
/// before the octaves and finished after them, without the two extra passes over them.
struct Octave {
    amp: f32,
    /// `amp * freq`.
    c: f32,
    kind: FractalKind,
    first: bool,
    last: bool,
    /// `finish`'s parameters (used by the last octave).
    norm: f32,
    lo: f32,
}

impl Octave {
    /// Octave `o` of `octaves` of `f`, with its frequency and amplitude and `f`'s
    /// [`scale`](Fractal::scale).
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn new(
        f: &Fractal,
        (o, octaves): (usize, usize),
        (freq, amp): (f32, f32),
        (norm, lo): (f32, f32),
    ) -> Self {
        Octave {
            amp,
            c: amp * freq,
            kind: f.kind,
            first: o == 0,
            last: o + 1 == octaves,
            norm,
            lo,
        }
    }

    /// [`Emit::emit`] of this octave as if of kind `kind` and, by `last`, the last octave
    /// or not ([`OctaveAt`] passes them as constants).
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn value<L: Lane, const N: usize>(&self, (kind, last): (FractalKind, bool), n: L, old: L) -> L {
        let old = if self.first { L::splat(0.0) } else { old };
        let sum = old + L::splat(self.amp) * term::<L, N>(kind, n);
        if last {
            finish(self.norm, self.lo, sum)
        } else {
            sum
        }
    }

    /// [`Emit::emit_d`] of this octave, as [`Octave::value`].
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn value_d<L: Lane, const N: usize>(
        &self,
        (kind, last): (FractalKind, bool),
        n: L,
        g: [L; N],
        old: L,
        mut old_g: [L; N],
    ) -> (L, [L; N]) {
        let zero = L::splat(0.0);
        let old = if self.first {
            old_g = [zero; N];
            zero
        } else {
            old
        };
        if kind == FractalKind::DampedFbm {
            // `old_g` holds `D`, the octave gradients so far.
            let sum = old + L::splat(self.amp) * damped_term(&mut old_g, &g, n);
            return if last {
                (finish(self.norm, self.lo, sum), [L::splat(f32::NAN); N])
            } else {
                (sum, old_g)
            };
        }
        let sum = old + L::splat(self.amp) * term::<L, N>(kind, n);
        add_octave_gradient(kind, self.c, n, &g, &mut old_g);
        if last {
            for d in &mut old_g {
                *d = *d * L::splat(self.norm);
            }
            (finish(self.norm, self.lo, sum), old_g)
        } else {
            (sum, old_g)
        }
    }
}

impl<L: Lane, const N: usize> Emit<L, N> for Octave {
    /// (Not for `DampedFbm`, whose value grid runs on the batch path: its term needs the
    /// gradients.)
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn emit(&self, n: L, old: L) -> L {
        self.value::<L, N>((self.kind, self.last), n, old)
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn emit_d(&self, n: L, g: [L; N], old: L, old_g: [L; N]) -> (L, [L; N]) {
        self.value_d::<L, N>((self.kind, self.last), n, g, old, old_g)
    }

    /// The second pass of the 3D value rows (little more than the octave's operations)
    /// runs on [`OctaveAt`], one copy per kind (`DampedFbm`'s value term is `Fbm`'s, and
    /// its value grid does not come here) and whether the octave is the last: 6, so no
    /// jump table on the kind and no test of the last octave per vector (the test of the
    /// first octave stays: a copy per place too would double the copies). Copies of the
    /// whole row loop per kind and place (12), and of the gradient loops (16 more), took
    /// the release build of the library from 121 to 142 and 184 s. Not on targets without
    /// an OS, where flash is scarce (on thumbv7em a program filling a 3D fBm grid had
    /// 13 KiB more `.text` with those 28 copies, 108 -> 121 KiB), which keep the trait's
    /// one copy.
    #[cfg(not(target_os = "none"))]
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn each<B: EmitLoop<L, N>>(&self, body: B) {
        macro_rules! at_last {
            ($k:ident) => {
                if self.last {
                    body.run(&OctaveAt::<{ $k }, true>(self))
                } else {
                    body.run(&OctaveAt::<{ $k }, false>(self))
                }
            };
        }
        match self.kind {
            FractalKind::Fbm | FractalKind::DampedFbm => at_last!(FBM),
            FractalKind::Turbulence => at_last!(TURBULENCE),
            FractalKind::Ridged => at_last!(RIDGED),
        }
    }
}

/// [`FractalKind`]s as the constants of [`OctaveAt`].
#[cfg(not(target_os = "none"))]
const FBM: u8 = 0;
#[cfg(not(target_os = "none"))]
const TURBULENCE: u8 = 1;
#[cfg(not(target_os = "none"))]
const RIDGED: u8 = 2;

/// The value [`Emit`] of an [`Octave`] of kind `K` (one of the constants [`FBM`] ..)
/// that is the last octave if `LAST`: the same operations, those run-time choices made
/// at compile time.
#[cfg(not(target_os = "none"))]
struct OctaveAt<'a, const K: u8, const LAST: bool>(&'a Octave);

#[cfg(not(target_os = "none"))]
impl<const K: u8, const LAST: bool> OctaveAt<'_, K, LAST> {
    const PLACE: (FractalKind, bool) = (
        match K {
            FBM => FractalKind::Fbm,
            TURBULENCE => FractalKind::Turbulence,
            _ => FractalKind::Ridged,
        },
        LAST,
    );
}

#[cfg(not(target_os = "none"))]
impl<L: Lane, const N: usize, const K: u8, const LAST: bool> Emit<L, N> for OctaveAt<'_, K, LAST> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn emit(&self, n: L, old: L) -> L {
        self.0.value::<L, N>(Self::PLACE, n, old)
    }

    /// The [`Octave`]'s own, with its run-time kind: `K` stands for `DampedFbm` too, whose
    /// gradient differs from `Fbm`'s. (The gradient loops do not come through
    /// [`Emit::each`].)
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn emit_d(&self, n: L, g: [L; N], old: L, old_g: [L; N]) -> (L, [L; N]) {
        <Octave as Emit<L, N>>::emit_d(self.0, n, g, old, old_g)
    }
}

/// Quilez's damping of an octave's noise `n` with gradient `g`: the octave gradients
/// accumulated so far in `acc` (this one added), `n / (1 + |acc|^2)`.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn damped_term<L: Lane, const N: usize>(acc: &mut [L; N], g: &[L; N], n: L) -> L {
    let mut dd = L::splat(0.0);
    for k in 0..N {
        acc[k] = acc[k] + g[k];
        dd = if k == 0 {
            acc[0] * acc[0]
        } else {
            dd + acc[k] * acc[k]
        };
    }
    n / (L::splat(1.0) + dd)
}

/// Adds an octave's term's gradient to `grad`: `c * (+-g)` with `c = amp * freq` (the
/// chain rule through the octave's frequency) times the term's derivative (NaN for
/// `DampedFbm`), `g` the noise gradient and `+-` the sign of the noise `n`.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn add_octave_gradient<L: Lane, const N: usize>(
    kind: FractalKind,
    c: f32,
    n: L,
    g: &[L; N],
    grad: &mut [L; N],
) {
    let sign = L::bit_to_sign(n.to_bits(), 31);
    let c = L::splat(c);
    let c = match kind {
        FractalKind::Fbm | FractalKind::Turbulence => c,
        FractalKind::Ridged => {
            let r = L::splat(1.0) - n.abs() * L::splat(2.0 / N as f32);
            c * (r * L::splat(-2.0 * (2.0 / N as f32)))
        }
        FractalKind::DampedFbm => L::splat(f32::NAN),
    };
    for k in 0..N {
        let gk = if kind == FractalKind::Fbm {
            g[k]
        } else {
            g[k].flip(sign)
        };
        grad[k] = grad[k] + c * gk;
    }
}

/// `clamp(sum * norm)` to `[lo, 1]`; NaN stays NaN.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn finish<L: Lane>(norm: f32, lo: f32, sum: L) -> L {
    let r = sum * L::splat(norm);
    let r = L::select_lt(L::splat(1.0), r, L::splat(1.0), r);
    L::select_lt(r, L::splat(lo), L::splat(lo), r)
}

/// `p` times `freq`, coordinate by coordinate.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn scaled<L: Lane, const N: usize>(p: [L; N], freq: f32) -> [L; N] {
    let mut q = p;
    for c in &mut q {
        *c = *c * L::splat(freq);
    }
    q
}

/// The fractal at `p` on lanes `L` and, with `D`, its gradient (every path but the grids
/// and the batch fills on the lanes that take [`octave_blocks`], which sum octave by octave
/// with the same operations: [`octave_grids`], [`octave_blocks`]). The order of operations
/// is the one of [`Fractal`]'s docs.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn eval_carry<L: Lane, S: kernel::Strategy, const N: usize, const D: bool>(
    f: &Fractal,
    (norm, lo): (f32, f32),
    off: &[u32; 4],
    p: [L; N],
) -> (L, [L; N]) {
    let zero = L::splat(0.0);
    let off = kernel::seed_offsets(off);
    let damped = f.kind == FractalKind::DampedFbm;
    let mut sum = zero;
    let mut grad = [zero; N];
    let mut acc = [zero; N];
    for (freq, amp) in f.octave_params() {
        let q = scaled(p, freq);
        let (n, g) = if D || damped {
            kernel::noise_d::<L, S, N>(q, off)
        } else {
            (kernel::noise::<L, S, N>(q, off), [zero; N])
        };
        let t = if damped {
            damped_term(&mut acc, &g, n)
        } else {
            term::<L, N>(f.kind, n)
        };
        sum = sum + L::splat(amp) * t;
        if D {
            add_octave_gradient(f.kind, amp * freq, n, &g, &mut grad);
        }
    }
    if D {
        for d in &mut grad {
            *d = *d * L::splat(norm);
        }
    }
    (finish(norm, lo, sum), grad)
}

#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn eval_with<L: Lane, const N: usize, const D: bool>(f: &Fractal, p: [L; N]) -> (L, [L; N]) {
    let off = offsets(f.seed);
    match f.hash {
        HashSource::Compute => eval_carry::<L, Compute, N, D>(f, f.scale(N), &off, p),
        HashSource::Table => eval_carry::<L, Table, N, D>(f, f.scale(N), &off, p),
    }
}

/// The fractal at one point ([`Fractal::eval2`] and the like): [`eval_with`] on `f32`, but
/// on x86 (SSE2; measured there, not on aarch64 or wasm32) its octaves four at a time in
/// the lanes of one `f32x4` kernel call (octave `j` in lane `j`, at the point times that
/// octave's frequency), then summed one by one in octave order as [`eval_carry`] sums
/// them. Each lane is the kernel on its own coordinates, with the bits of the scalar kernel
/// (every path has them), and the sums are the same operations in the same order, so the
/// result has the bits of [`eval_with`]. A lone octave (one octave, or the last of five)
/// runs on `f32`.
///
/// A loop over points of the scalar call is what a user writes; LLVM cannot vectorize it
/// across points around the octave loop, so without this every octave ran alone.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn eval_point<const N: usize>(f: &Fractal, p: [f32; N]) -> f32 {
    // One condition, both arms compiled everywhere (`f32x4` exists on every target).
    if cfg!(all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2"
    )) {
        let off = offsets(f.seed);
        match f.hash {
            HashSource::Compute => eval_octave_lanes::<Compute, N>(f, f.scale(N), &off, p),
            HashSource::Table => eval_octave_lanes::<Table, N>(f, f.scale(N), &off, p),
        }
    } else {
        eval_with::<f32, N, false>(f, p).0
    }
}

/// [`eval_point`]'s octaves in lanes.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn eval_octave_lanes<S: kernel::Strategy, const N: usize>(
    f: &Fractal,
    (norm, lo): (f32, f32),
    off: &[u32; 4],
    p: [f32; N],
) -> f32 {
    use wide::f32x4;
    let off = kernel::seed_offsets(off);
    let damped = f.kind == FractalKind::DampedFbm;
    let mut sum = 0.0f32;
    let mut acc = [0.0f32; N];
    let mut params = f.octave_params();
    loop {
        // The next (up to) four octaves' frequencies and amplitudes.
        let mut oct = [(0.0f32, 0.0f32); 4];
        let mut k = 0;
        while k < 4 {
            match params.next() {
                Some(fa) => oct[k] = fa,
                None => break,
            }
            k += 1;
        }
        // The octaves' noise values (and gradients, for the damped sum's terms).
        let mut n = [0.0f32; 4];
        let mut g = [[0.0f32; N]; 4];
        if k == 1 {
            let mut q = p;
            for c in &mut q {
                *c *= oct[0].0;
            }
            if damped {
                (n[0], g[0]) = kernel::noise_d::<f32, S, N>(q, off);
            } else {
                n[0] = kernel::noise::<f32, S, N>(q, off);
            }
        } else if k > 1 {
            let freq = f32x4::from([oct[0].0, oct[1].0, oct[2].0, oct[3].0]);
            let mut q = [f32x4::splat(0.0); N];
            for c in 0..N {
                q[c] = f32x4::splat(p[c]) * freq;
            }
            if damped {
                let (nv, gv) = kernel::noise_d::<f32x4, S, N>(q, off);
                n = nv.to_array();
                for c in 0..N {
                    let gc = gv[c].to_array();
                    for j in 0..4 {
                        g[j][c] = gc[j];
                    }
                }
            } else {
                n = kernel::noise::<f32x4, S, N>(q, off).to_array();
            }
        }
        // Summed in octave order, as `eval_carry` sums them.
        for j in 0..k {
            let t = if damped {
                damped_term(&mut acc, &g[j], n[j])
            } else {
                term::<f32, N>(f.kind, n[j])
            };
            sum += oct[j].1 * t;
        }
        if k < 4 {
            break;
        }
    }
    finish(norm, lo, sum)
}

/// One octave of a fractal's fill ([`octave_blocks`]): the noise (with `D`, and its
/// gradient) at the points times the octave's frequency, combined with the sum of the
/// octaves before it, which the outputs hold, by [`Octave::value`] (with `D`,
/// [`Octave::value_d`]: the gradient outputs hold the gradient sum, or for `DampedFbm` the
/// octave gradients `D` so far).
struct OctaveField<'a, S, const D: bool> {
    octave: Octave,
    freq: f32,
    off: &'a [u32; 4],
    strategy: core::marker::PhantomData<S>,
}

impl<L: Lane, S: kernel::Strategy, const N: usize> PointField<L, N, 0>
    for OctaveField<'_, S, false>
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval(&self, p: [L; N]) -> (L, [L; 0]) {
        let off = kernel::seed_offsets(self.off);
        (kernel::noise::<L, S, N>(scaled(p, self.freq), off), [])
    }
    const AHEAD: bool = S::AHEAD;
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn hashes(&self, p: [L; N]) -> [L::Bits; kernel::MAX_CORNERS] {
        let off = kernel::seed_offsets(self.off);
        kernel::hashes::<L, S, N>(scaled(p, self.freq), off)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval_ahead(&self, p: [L; N], h: &[L::Bits; kernel::MAX_CORNERS]) -> (L, [L; 0]) {
        (kernel::noise_ahead::<L, S, N>(scaled(p, self.freq), h), [])
    }
    const COMBINES: bool = true;
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn combine(&self, n: L, _: [L; 0], old: L, _: [L; 0]) -> (L, [L; 0]) {
        let o = &self.octave;
        (o.value::<L, N>((o.kind, o.last), n, old), [])
    }
}

impl<L: Lane, S: kernel::Strategy, const N: usize> PointField<L, N, N>
    for OctaveField<'_, S, true>
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval(&self, p: [L; N]) -> (L, [L; N]) {
        let off = kernel::seed_offsets(self.off);
        kernel::noise_d::<L, S, N>(scaled(p, self.freq), off)
    }
    const COMBINES: bool = true;
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn combine(&self, n: L, g: [L; N], old: L, old_g: [L; N]) -> (L, [L; N]) {
        let o = &self.octave;
        o.value_d::<L, N>((o.kind, o.last), n, g, old, old_g)
    }
}

/// Points per block of [`octave_blocks`]: a multiple of every lane width, and the block's
/// coordinates and sums (20 KiB in 4D) held in the L1 cache between octaves.
const BLOCK: usize = 1024;

/// A fractal's fill octave by octave over blocks of [`BLOCK`] points: each octave a batch
/// fill over the block ([`OctaveField`]) that adds its term to the sums in `out` (the first
/// to 0, the last finished), and with `G = N` gradient outputs its gradient to the sums
/// they hold (for `DampedFbm`, whose terms need the octave gradients so far, those; its
/// value fill, `G = 0`, has nowhere to keep them and does not come here), so that the
/// octave's loop is the noise fill's, hashing one vector ahead where that fill does. Per
/// point, the same operations in the same order as [`eval_carry`]'s, so the same bits.
/// Lengths must have been checked; at least one octave.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn octave_blocks<L: Lane, S: kernel::Strategy, const N: usize, const G: usize, const D: bool>(
    f: &Fractal,
    (norm, lo): (f32, f32),
    inputs: [&[f32]; N],
    out: &mut [f32],
    grads: &mut [&mut [f32]; G],
) where
    for<'a> OctaveField<'a, S, D>: PointField<L, N, G>,
{
    let off = offsets(f.seed);
    let octaves = f.octave_params().count();
    for (b, out) in out.chunks_mut(BLOCK).enumerate() {
        let at = b * BLOCK;
        let inputs = cut(inputs, at..at + out.len());
        let mut grads = cut_mut(grads, at..at + out.len());
        for (o, (freq, amp)) in f.octave_params().enumerate() {
            let field = OctaveField::<S, D> {
                octave: Octave::new(f, (o, octaves), (freq, amp), (norm, lo)),
                freq,
                off: &off,
                strategy: core::marker::PhantomData,
            };
            fill_points::<L, _, N, G>(inputs, out, &mut grads, &field);
        }
    }
}

/// A fractal as values (`D` false, no extra outputs) or with its gradient (`D` true, `N`
/// gradient outputs), for the batch and grid fills.
#[derive(Clone, Copy)]
pub(crate) struct FractalPoints<'a, const D: bool>(pub(crate) &'a Fractal);

macro_rules! fractal_points {
    ($d:literal, $g:tt) => {
        impl<const N: usize> Points<N, $g> for FractalPoints<'_, $d> {
            #[cfg_attr(not(debug_assertions), inline(always))]
            #[cfg_attr(debug_assertions, inline)]
            fn run<L: Lane>(
                &self,
                inputs: [&[f32]; N],
                out: &mut [f32],
                grads: &mut [&mut [f32]; $g],
            ) {
                let f = self.0;
                // The normalization once per call, not once per vector.
                let scale = f.scale(N);
                // (The damped value fill has nowhere to keep the octave gradients.)
                if ($d || f.kind != FractalKind::DampedFbm)
                    && f.octaves > 0
                    && L::octave_blocks(1, N, $d)
                {
                    match f.hash {
                        HashSource::Compute => {
                            octave_blocks::<L, Compute, N, $g, $d>(f, scale, inputs, out, grads)
                        }
                        HashSource::Table => {
                            octave_blocks::<L, Table, N, $g, $d>(f, scale, inputs, out, grads)
                        }
                    }
                    return;
                }
                match f.hash {
                    HashSource::Compute => fill_points::<L, _, N, _>(
                        inputs,
                        out,
                        grads,
                        &FractalField::<Compute, $d>::new(f, scale),
                    ),
                    HashSource::Table => fill_points::<L, _, N, _>(
                        inputs,
                        out,
                        grads,
                        &FractalField::<Table, $d>::new(f, scale),
                    ),
                }
            }
        }
    };
}
fractal_points!(false, 0);
fractal_points!(true, N);

impl<const N: usize> GradFill<N> for FractalPoints<'_, true>
where
    Dim<N>: GridScratch,
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn run<L: Lane>(&self, grid: &Grid<N>, out: &mut [f32], grads: &mut [&mut [f32]; N]) {
        octave_grids::<L, N, N>(self.0, grid, out, grads);
    }
}

impl<const N: usize> GridFill<N> for FractalPoints<'_, false>
where
    Dim<N>: GridScratch,
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn run<L: Lane>(&self, grid: &Grid<N>, out: &mut [f32]) {
        fractal_grid::<L, N>(self.0, grid, out);
    }
}

/// The grid fill of a fractal on lanes `L`. Lengths must have been checked.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn fractal_grid<L: Lane, const N: usize>(f: &Fractal, grid: &Grid<N>, out: &mut [f32])
where
    Dim<N>: GridScratch,
{
    let kind = f.kind;
    if kind == FractalKind::DampedFbm {
        // The damping needs the sum of the octave gradients so far at every sample, and a
        // value grid has no buffer to keep it in: the batch path, row by row (the gradient
        // grid keeps it in its gradient outputs).
        grid_chunks::<L, N, 0>(grid, out, &mut [], &FractalPoints::<false>(f));
        return;
    }
    octave_grids::<L, N, 0>(f, grid, out, &mut []);
}

/// The grid fill of a fractal on lanes `L` and, with `G = N` gradient outputs, of its
/// gradient: octave by octave on the grid engine (not for the `DampedFbm` value grid,
/// `G = 0`). Lengths must have been checked.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn octave_grids<L: Lane, const N: usize, const G: usize>(
    f: &Fractal,
    grid: &Grid<N>,
    out: &mut [f32],
    grads: &mut [&mut [f32]; G],
) where
    Dim<N>: GridScratch,
{
    let off = offsets(f.seed);
    let (norm, lo) = f.scale(N);
    let octaves = f.octave_params().count();
    if octaves == 0 {
        // The finished sum of no octaves, and the gradient `0 * norm` (as `eval_carry`).
        out.fill(finish(norm, lo, 0.0));
        for g in grads.iter_mut() {
            g.fill(0.0 * norm);
        }
        return;
    }
    for (o, (freq, amp)) in f.octave_params().enumerate() {
        // The coordinate of an octave is the sample's coordinate times its frequency,
        // exactly as the per-point paths compute it.
        let coord = |k, t| grid.coord(k, t) * freq;
        let emit = Octave::new(f, (o, octaves), (freq, amp), (norm, lo));
        grid_fill::<L, N, G>(f.hash, grid.size, off, out, coord, &emit, grads);
    }
}

macro_rules! fractal_methods {
    ($($dim:literal: [$($x:ident),+] $eval:ident $e4:ident $e8:ident $eval_d:ident;)*) => {
        impl Fractal {$(
            #[doc = concat!("The fractal of ", $dim, "D noise at one point.")]
            #[inline]
            #[must_use]
            pub fn $eval(&self, $($x: f32),+) -> f32 {
                eval_point::<$dim>(self, [$($x),+])
            }

            #[doc = concat!("The fractal of ", $dim, "D noise on 4 lanes (same bits as [`Fractal::",
                stringify!($eval), "`]).")]
            #[inline]
            #[must_use]
            pub fn $e4(&self, $($x: wide::f32x4),+) -> wide::f32x4 {
                eval_with::<wide::f32x4, $dim, false>(self, [$($x),+]).0
            }

            #[doc = concat!("The fractal of ", $dim, "D noise on 8 lanes (same bits as [`Fractal::",
                stringify!($eval), "`]).")]
            #[inline]
            #[must_use]
            pub fn $e8(&self, $($x: wide::f32x8),+) -> wide::f32x8 {
                eval_with::<wide::f32x8, $dim, false>(self, [$($x),+]).0
            }

            #[doc = concat!("The fractal of ", $dim, "D noise and its gradient `(value, [d/dx, ..])` \
                at one point or on 4 or 8 lanes; the value has the bits of [`Fractal::", stringify!($eval),
                "`], the gradient is the one of the type's docs (NaN components for `DampedFbm`).")]
            #[inline]
            #[must_use]
            pub fn $eval_d<L: crate::Lanes>(&self, $($x: L),+) -> (L, [L; $dim]) {
                eval_with::<L, $dim, true>(self, [$($x),+])
            }

        )*}
    };
}

fractal_methods! {
    1: [x] eval1 eval1_x4 eval1_x8 eval1_d;
    2: [x, y] eval2 eval2_x4 eval2_x8 eval2_d;
    3: [x, y, z] eval3 eval3_x4 eval3_x8 eval3_d;
    4: [x, y, z, w] eval4 eval4_x4 eval4_x8 eval4_d;
}
