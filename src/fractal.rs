//! Fractal sums of octaves: fBm, turbulence and ridged noise, on every path.

use crate::fill::{
    BatchLanes, Dim, HashSource, LengthMismatch, PointField, Widest, check_lengths, fill_points,
};
use crate::grid::{Emit, Grid, GridMismatch, GridScratch, grid_engine};
use crate::hash::offsets;
use crate::kernel::{self, Compute, Table};
use crate::lane::Lane;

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
/// clamped to the stated range (`[-1, 1]` for fBm, `[0, 1]` otherwise), which absorbs the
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
    /// A sum of `kind` with `octaves` octaves, lacunarity 2, gain 0.5, the computed hash,
    /// seed 0.
    #[inline]
    #[must_use]
    pub const fn new(kind: FractalKind, octaves: u32) -> Self {
        Fractal {
            kind,
            octaves,
            lacunarity: 2.0,
            gain: 0.5,
            hash: HashSource::Compute,
            seed: 0,
        }
    }

    /// fBm with `octaves` octaves, lacunarity 2, gain 0.5.
    #[inline]
    #[must_use]
    pub const fn fbm(octaves: u32) -> Self {
        Fractal::new(FractalKind::Fbm, octaves)
    }

    /// Turbulence with `octaves` octaves, lacunarity 2, gain 0.5.
    #[inline]
    #[must_use]
    pub const fn turbulence(octaves: u32) -> Self {
        Fractal::new(FractalKind::Turbulence, octaves)
    }

    /// Ridged noise with `octaves` octaves, lacunarity 2, gain 0.5.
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
            if self.kind == FractalKind::Fbm {
                -1.0
            } else {
                0.0
            },
        )
    }
}

/// The term an octave contributes.
#[inline(always)]
fn term<L: Lane, const N: usize>(kind: FractalKind, n: L) -> L {
    match kind {
        FractalKind::Fbm => n,
        FractalKind::Turbulence => n.abs(),
        FractalKind::Ridged => {
            let r = L::splat(1.0) - n.abs() * L::splat(2.0 / N as f32);
            r * r
        }
    }
}

/// A fractal at a vector of points, with hash strategy `S` (see [`PointField`]).
struct FractalField<'a, S> {
    f: &'a Fractal,
    scale: (f32, f32),
    off: [u32; 4],
    strategy: core::marker::PhantomData<S>,
}

impl<'a, S> FractalField<'a, S> {
    #[inline(always)]
    fn new(f: &'a Fractal, scale: (f32, f32)) -> Self {
        FractalField {
            f,
            scale,
            off: offsets(f.seed),
            strategy: core::marker::PhantomData,
        }
    }
}

impl<L: Lane, S: kernel::Strategy, const N: usize> PointField<L, N> for FractalField<'_, S> {
    #[inline(always)]
    fn eval(&self, p: [L; N]) -> L {
        eval::<L, S, N>(self.f, self.scale, &self.off, p)
    }
}

/// An octave of a grid fill: `old + amp * term(noise)`.
struct Accumulate<const N: usize> {
    amp: f32,
    kind: FractalKind,
}

impl<L: Lane, const N: usize> Emit<L> for Accumulate<N> {
    #[inline(always)]
    fn emit(&self, n: L, old: L) -> L {
        old + L::splat(self.amp) * term::<L, N>(self.kind, n)
    }
}

/// `clamp(sum * norm)` to `[lo, 1]`; NaN stays NaN.
#[inline(always)]
fn finish<L: Lane>(norm: f32, lo: f32, sum: L) -> L {
    let r = sum * L::splat(norm);
    let r = L::select_lt(L::splat(1.0), r, L::splat(1.0), r);
    L::select_lt(r, L::splat(lo), L::splat(lo), r)
}

/// The fractal at `p` on lanes `L` (every path but the grid, which sums octave by octave
/// with the same operations).
#[inline(always)]
fn eval<L: Lane, S: kernel::Strategy, const N: usize>(
    f: &Fractal,
    (norm, lo): (f32, f32),
    off: &[u32; 4],
    p: [L; N],
) -> L {
    let mut sum = L::splat(0.0);
    for (freq, amp) in f.octave_params() {
        let mut q = p;
        for c in &mut q {
            *c = *c * L::splat(freq);
        }
        let n = kernel::noise::<L, S, N>(q, kernel::seed_offsets(off));
        sum = sum + L::splat(amp) * term::<L, N>(f.kind, n);
    }
    finish(norm, lo, sum)
}

#[inline(always)]
fn eval_with<L: Lane, const N: usize>(f: &Fractal, p: [L; N]) -> L {
    let off = offsets(f.seed);
    match f.hash {
        HashSource::Compute => eval::<L, Compute, N>(f, f.scale(N), &off, p),
        HashSource::Table => eval::<L, Table, N>(f, f.scale(N), &off, p),
    }
}

#[inline(always)]
fn fill_with<const N: usize>(
    f: &Fractal,
    function: &'static str,
    inputs: [&[f32]; N],
    out: &mut [f32],
) -> Result<(), LengthMismatch>
where
    Dim<N>: BatchLanes,
{
    check_lengths(function, inputs, out.len())?;
    #[cfg(all(
        feature = "runtime-dispatch",
        target_arch = "x86_64",
        not(target_feature = "avx2")
    ))]
    if crate::avx2::try_fractal_points(f, inputs, out) {
        return Ok(());
    }
    fractal_points::<<Dim<N> as BatchLanes>::L, N>(f, inputs, out);
    Ok(())
}

/// The batch fill of a fractal on lanes `L`. Lengths must have been checked.
#[inline(always)]
pub(crate) fn fractal_points<L: Lane, const N: usize>(
    f: &Fractal,
    inputs: [&[f32]; N],
    out: &mut [f32],
) {
    // The normalization once per call, not once per vector.
    let scale = f.scale(N);
    match f.hash {
        HashSource::Compute => {
            fill_points::<L, N>(inputs, out, &FractalField::<Compute>::new(f, scale))
        }
        HashSource::Table => {
            fill_points::<L, N>(inputs, out, &FractalField::<Table>::new(f, scale))
        }
    }
}

#[inline(always)]
fn fill_grid_with<const N: usize>(
    f: &Fractal,
    function: &'static str,
    grid: &Grid<N>,
    out: &mut [f32],
) -> Result<(), GridMismatch>
where
    Dim<N>: GridScratch,
{
    grid.check(function, out.len())?;
    #[cfg(all(
        feature = "runtime-dispatch",
        target_arch = "x86_64",
        not(target_feature = "avx2")
    ))]
    if crate::avx2::try_fractal_grid(f, grid, out) {
        return Ok(());
    }
    fractal_grid::<Widest, N>(f, grid, out);
    Ok(())
}

/// The grid fill of a fractal on lanes `L`. Lengths must have been checked.
#[inline(always)]
pub(crate) fn fractal_grid<L: Lane, const N: usize>(f: &Fractal, grid: &Grid<N>, out: &mut [f32])
where
    Dim<N>: GridScratch,
{
    let kind = f.kind;
    let off = offsets(f.seed);
    out.fill(0.0);
    for (freq, amp) in f.octave_params() {
        // The coordinate of an octave is the sample's coordinate times its frequency,
        // exactly as the per-point paths compute it.
        let coord = |k, t| grid.coord(k, t) * freq;
        let emit = Accumulate::<N> { amp, kind };
        match f.hash {
            HashSource::Compute => grid_engine::<L, Compute, N>(grid.size, off, out, coord, &emit),
            HashSource::Table => grid_engine::<L, Table, N>(grid.size, off, out, coord, &emit),
        }
    }
    let (norm, lo) = f.scale(N);
    let mut chunks = out.chunks_exact_mut(L::LANES);
    for c in &mut chunks {
        finish(norm, lo, L::load(c)).store(c);
    }
    for v in chunks.into_remainder() {
        *v = finish(norm, lo, *v);
    }
}

macro_rules! fractal_methods {
    ($($dim:literal: [$($x:ident),+] $eval:ident $e4:ident $e8:ident $fill:ident $grid:ident;)*) => {
        impl Fractal {$(
            #[doc = concat!("The fractal of ", $dim, "D noise at one point.")]
            #[inline]
            #[must_use]
            pub fn $eval(&self, $($x: f32),+) -> f32 {
                eval_with::<f32, $dim>(self, [$($x),+])
            }

            #[doc = concat!("The fractal of ", $dim, "D noise on 4 lanes (same bits as [`Fractal::",
                stringify!($eval), "`]).")]
            #[inline]
            #[must_use]
            pub fn $e4(&self, $($x: wide::f32x4),+) -> wide::f32x4 {
                eval_with::<wide::f32x4, $dim>(self, [$($x),+])
            }

            #[doc = concat!("The fractal of ", $dim, "D noise on 8 lanes (same bits as [`Fractal::",
                stringify!($eval), "`]).")]
            #[inline]
            #[must_use]
            pub fn $e8(&self, $($x: wide::f32x8),+) -> wide::f32x8 {
                eval_with::<wide::f32x8, $dim>(self, [$($x),+])
            }

            #[doc = concat!("Fills `out[i]` with the fractal at the `i`-th point of the inputs, as [`",
                "fill", stringify!($dim), "`](crate::fill", stringify!($dim), ") does for noise.")]
            #[inline]
            pub fn $fill(&self, $($x: &[f32],)+ out: &mut [f32]) -> Result<(), LengthMismatch> {
                fill_with::<$dim>(self, concat!("Fractal::", stringify!($fill)), [$($x),+], out)
            }

            #[doc = concat!("Fills `out` with the fractal at every sample of `grid`, as [`",
                "fill_grid", stringify!($dim), "`](crate::fill_grid", stringify!($dim), ") does for noise. ",
                "Octave `o` samples the noise at the grid coordinate times `freq_o`.")]
            #[inline]
            pub fn $grid(&self, grid: &Grid<$dim>, out: &mut [f32]) -> Result<(), GridMismatch> {
                fill_grid_with::<$dim>(self, concat!("Fractal::", stringify!($grid)), grid, out)
            }
        )*}
    };
}

fractal_methods! {
    1: [x] eval1 eval1_x4 eval1_x8 fill1 fill_grid1;
    2: [x, y] eval2 eval2_x4 eval2_x8 fill2 fill_grid2;
    3: [x, y, z] eval3 eval3_x4 eval3_x8 fill3 fill_grid3;
    4: [x, y, z, w] eval4 eval4_x4 eval4_x8 fill4 fill_grid4;
}
