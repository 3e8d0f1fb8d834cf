//! Grid fills: uniform grids of samples, with the lattice coherence of a grid exploited
//! (column terms once per column block, the last axis in runs of one lattice cell, 2D cell
//! hashes once per cell, in 3D and 4D each corner's sum over the axes before the last once
//! per row of a run) and every value still equal to the scalar reference bit for bit.

use core::fmt;

use crate::fill::{Aligned, HashSource, NoisePoints, Points, cut_mut, slices_mut};
use crate::hash::{PERIOD, perm};
use crate::kernel::{self, Axis, MAX_CORNERS, axis, fade_slope, per_corner};
use crate::lane::{Dim, HashLanes, Isa, Job, Lane, MAX_LANES, Pair};

/// A uniform grid of `N`-dimensional sample points.
///
/// The sample with local index `t` along axis `k` (`0 <= t < size[k]`) has the global index
/// `index = start[k] + t` and the coordinate
///
/// ```text
/// c = origin[k] + (index as f32) * step[k]
/// ```
///
/// in binary32: `index` converted to `f32` with rounding to nearest (exact for
/// `|index| <= 2^24`), one multiplication, one addition, no fused multiply-add. So a grid
/// split into tiles, each with its own `start`, gives exactly the bits of the whole grid:
/// stitched chunks have no seams.
///
/// Samples are stored with axis 0 (x) fastest: sample `(t0, t1, t2, t3)` is at
/// `out[t0 + size[0] * (t1 + size[1] * (t2 + size[2] * t3))]`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Grid<const N: usize> {
    /// The coordinate of global index 0 on each axis.
    pub origin: [f32; N],
    /// The spacing of samples on each axis (any value, also negative or zero).
    pub step: [f32; N],
    /// The global index of the first sample on each axis (a tile's offset).
    pub start: [i32; N],
    /// The number of samples on each axis.
    pub size: [usize; N],
}

impl<const N: usize> Grid<N> {
    /// A grid of `size` samples at the integer coordinates `0, 1, .., size[k] - 1` on each
    /// axis (origin 0, step 1, starting at global index 0); set the spacing and the
    /// position with [`with_step`](Self::with_step) and [`with_origin`](Self::with_origin).
    ///
    /// ```
    /// let grid = mnoise::Grid::new([256, 128]).with_step([1.0 / 16.0; 2]).with_origin([-8.0, 0.5]);
    /// assert_eq!(grid.coord(0, 16), -7.0);
    /// assert_eq!(grid.coord(1, 0), 0.5);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(size: [usize; N]) -> Self {
        Grid {
            origin: [0.0; N],
            step: [1.0; N],
            start: [0; N],
            size,
        }
    }

    /// The same grid with another spacing of samples per axis (any value, also negative or
    /// zero).
    #[inline]
    #[must_use]
    pub const fn with_step(self, step: [f32; N]) -> Self {
        Grid { step, ..self }
    }

    /// The same grid with another coordinate of global index 0 per axis.
    #[inline]
    #[must_use]
    pub const fn with_origin(self, origin: [f32; N]) -> Self {
        Grid { origin, ..self }
    }

    /// The same grid restricted to the tile of `size` samples that starts at local index
    /// `offset` of this grid (a tile may extend past this grid: it is a grid of its own).
    #[inline]
    #[must_use]
    pub fn tile(&self, offset: [i32; N], size: [usize; N]) -> Self {
        let mut start = self.start;
        for (s, o) in start.iter_mut().zip(offset) {
            *s = s.wrapping_add(o);
        }
        Grid {
            start,
            size,
            ..*self
        }
    }

    /// The coordinate of local index `t` on axis `k`, by the formula of the type's docs.
    ///
    /// # Panics
    ///
    /// If `k >= N` (there is no such axis).
    #[inline]
    #[must_use]
    pub fn coord(&self, k: usize, t: usize) -> f32 {
        let index = i64::from(self.start[k]).wrapping_add(t as i64);
        self.origin[k] + (index as f32) * self.step[k]
    }

    /// The number of samples, `None` if it overflows `usize`.
    #[inline]
    #[must_use]
    pub fn len(&self) -> Option<usize> {
        self.size.iter().try_fold(1usize, |a, &s| a.checked_mul(s))
    }

    /// Whether the grid has no samples.
    #[inline]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.size.contains(&0)
    }

    pub(crate) fn check(&self, function: &'static str, out: usize) -> Result<(), GridMismatch> {
        self.check_all(function, out, [])
    }

    /// Checks that the output and every gradient output hold one value per sample.
    pub(crate) fn check_all<const G: usize>(
        &self,
        function: &'static str,
        out: usize,
        grads: [usize; G],
    ) -> Result<(), GridMismatch> {
        let len = self.len();
        if len == Some(out) && grads.iter().all(|&g| Some(g) == len) {
            Ok(())
        } else {
            let mut size = [1; 4];
            size[..N].copy_from_slice(&self.size);
            let mut glens = [0; 4];
            glens[..G].copy_from_slice(&grads);
            Err(GridMismatch {
                function,
                size,
                dims: N,
                out,
                grads: glens,
                grad_count: G,
            })
        }
    }
}

/// The output slice of a grid fill does not hold exactly one value per grid sample.
///
/// Returned instead of writing part of the grid; nothing is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct GridMismatch {
    /// The function that refused.
    pub function: &'static str,
    /// The grid's size per axis (1 past `dims`).
    pub size: [usize; 4],
    /// The dimension of the grid.
    pub dims: usize,
    /// The length of the output slice (the values).
    pub out: usize,
    /// The lengths of the gradient output slices of a fill with derivatives.
    pub grads: [usize; 4],
    /// How many of `grads` are used (0 for a fill of values only).
    pub grad_count: usize,
}

impl fmt::Display for GridMismatch {
    #[inline]
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "mnoise::{}: a grid of ", self.function)?;
        for (k, s) in self.size.iter().take(self.dims).enumerate() {
            write!(f, "{}{s}", if k == 0 { "" } else { " x " })?;
        }
        let total = self.size.iter().try_fold(1usize, |a, &s| a.checked_mul(s));
        match total {
            Some(t) => write!(
                f,
                " = {t} samples needs an output of that length, got {}",
                self.out
            ),
            None => write!(
                f,
                " has more samples than usize holds (output {})",
                self.out
            ),
        }?;
        const GRADS: [&str; 4] = ["d/dx", "d/dy", "d/dz", "d/dw"];
        for (name, len) in GRADS.iter().zip(&self.grads).take(self.grad_count) {
            write!(f, ", {name} {len}")?;
        }
        Ok(())
    }
}

impl core::error::Error for GridMismatch {}

/// 2D cells per sample: one per corner combination of the axes 2.. (4 in 4D).
const SLABS: usize = MAX_CORNERS / 4;
/// Columns per chunk of a grid filled row by row through a batch fill ([`grid_chunks`]).
const ROW_CHUNK: usize = 64;

/// Most samples of the last axis whose terms are computed together (a multiple of every
/// lane width).
const MAX_RUN: usize = 32;

/// Samples of the last axis per pass of the column loop on 512-bit lanes (at most; a run
/// of one lattice cell is split into passes of this many). A pass writes one line of each
/// of its rows in turn; where the rows' stride is a multiple of 4 KiB (a 2D grid 1024 or
/// 2048 wide, the z axis of a 3D grid) those lines share one L1 set, and 8 stay within
/// the 12 ways of a Zen 5's. With whole runs (16 rows at step 1/16) a 1024-wide 2D grid
/// took twice the row loop's time (measured with the code of `benches/grid_widths.rs`).
const BY_VECTOR_ROWS: usize = 8;

/// The scratch of the grid engine for one dimension: for every corner `c` of a sample's
/// cell and every axis `k`, one word per column of a block, refreshed when the column's
/// 2D cell changes. Word `k = 0` is the corner's signed x distance (`±f` or `±(f - 1)`, as
/// bits); words `k >= 1` are the sign masks of the other axes' distances (bit 31 only).
/// In 3D and 4D, also one word per corner and column: the corner's sum over every axis but
/// the last (`(±dx) + (±dy)` in 3D), the same for every sample of the last axis in one
/// lattice cell. So a sample's corner value is loads, one sign flip and the SPEC's
/// additions, in its order.
pub(crate) trait GridScratch {
    /// Columns per block (a multiple of every lane width).
    const COLS: usize;
    /// `COLS` floats: one of the per-column arrays of a block (its coordinates and axis
    /// terms: six of them).
    type Cols: AsMut<[f32]>;
    fn cols() -> Self::Cols;
    /// `2^N * N * COLS` words.
    type Words: AsMut<[u32]>;
    fn words() -> Self::Words;
    /// `2^N * COLS` words in 3D and 4D (the partial sums), none in 1D and 2D.
    type Sums: AsMut<[u32]>;
    fn sums() -> Self::Sums;
}

macro_rules! grid_scratch {
    ($($n:literal: $cols:literal, $sums:literal;)*) => {$(
        impl GridScratch for Dim<$n> {
            const COLS: usize = $cols;
            type Cols = Aligned<[f32; $cols]>;
            #[cfg_attr(not(debug_assertions), inline(always))]
            #[cfg_attr(debug_assertions, inline)]
            fn cols() -> Self::Cols {
                Aligned([0.0; $cols])
            }
            type Words = Aligned<[u32; (1 << $n) * $n * $cols]>;
            #[cfg_attr(not(debug_assertions), inline(always))]
            #[cfg_attr(debug_assertions, inline)]
            fn words() -> Self::Words {
                Aligned([0; (1 << $n) * $n * $cols])
            }
            type Sums = Aligned<[u32; $sums]>;
            #[cfg_attr(not(debug_assertions), inline(always))]
            #[cfg_attr(debug_assertions, inline)]
            fn sums() -> Self::Sums {
                Aligned([0; $sums])
            }
        }
    )*};
}

// Stack: 0.5, 2 (16 where the target has an OS), 6 + 2 (12 + 4) and 4 + 1 KiB of words
// (4D has 16 corners, so narrower blocks), and six per-column arrays of 0.25, 0.25 (2),
// 0.25 (0.5) and 0.0625 KiB. Where there is an OS (so a stack of megabytes), 2D blocks
// are 512 columns and 3D blocks 128.
// Wider blocks mean fewer blocks per row of samples, and each block walks every row of
// the grid once: on a 512x512 grid, 256 columns were 10% faster than 64 for values and
// 1.5x for gradients. A grid up to 512 wide is then one block, whose rows are written one
// after another into contiguous memory, where 256 columns wrote every row in two strided
// halves. On the Zen 3, 512 columns against 256, in the default and x86-64-v3 builds of
// `cd compare && COMPARE_FILTER=grid2 cargo bench --bench compare`, alternated three
// times each: the 512x512 value grid 0.347-0.378 -> 0.319-0.339 ns per sample, in every
// pair. 1024 columns (32 KiB of words, the size of an L1 data cache) were slower: 0.43
// against 0.35 ns. In 3D, 128 columns against 64 (x86-64-v3, `cargo bench --bench
// grid_widths`, alternated three times): 128^3 0.628-0.647 -> 0.587-0.600 ns, 64^3
// (one block either way) level.
#[cfg(target_os = "none")]
grid_scratch! {
    1: 64, 0;
    2: 64, 0;
    3: 64, 512;
    4: 16, 256;
}
#[cfg(not(target_os = "none"))]
grid_scratch! {
    1: 64, 0;
    2: 512, 0;
    3: 128, 1024;
    4: 16, 256;
}

/// The terms of corner `C` at the vector of columns `v` that are the same for every sample
/// of a run along the last axis: the corner's sum over the other axes (in 1D and 2D the
/// signed x distance itself), and the sign mask of its last-axis distance.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn grid_corner_terms<L: Lane, const N: usize, const C: usize>(
    words: &[u32],
    sums: &[u32],
    cols: usize,
    v: usize,
) -> (L, L::Bits) {
    let zero = L::splat(0.0);
    if const { C >= 1 << N } {
        return (zero, zero.to_bits());
    }
    let base = if N >= 3 {
        L::from_bits(L::load_bits(&sums[C * cols + v..]))
    } else {
        L::from_bits(L::load_bits(&words[C * N * cols + v..]))
    };
    if N == 1 {
        return (base, zero.to_bits());
    }
    (base, L::load_bits(&words[(C * N + N - 1) * cols + v..]))
}

/// The values of the corners (below `2^N`) of a sample whose last-axis distances are `f`
/// and `f1`, from their [`grid_corner_terms`]: each corner's sum plus the last axis'
/// distance signed by its mask.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn grid_corner_values<L: Lane, const N: usize>(
    terms: &[(L, L::Bits); MAX_CORNERS],
    (f, f1): (L, L),
) -> [L; MAX_CORNERS] {
    let mut vals = [L::splat(0.0); MAX_CORNERS];
    for (c, (val, &(base, mask))) in vals.iter_mut().zip(terms).enumerate().take(1 << N) {
        *val = if N == 1 {
            base
        } else {
            let d = if (c >> (N - 1)) & 1 == 0 { f } else { f1 };
            base + d.flip(mask)
        };
    }
    vals
}

/// The noise at the vector of columns `v` of a sample whose last-axis distances are `last`
/// and whose fades are `s` (but x's, read from `sx`).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn grid_value<L: Lane, const N: usize>(
    words: &[u32],
    sums: &[u32],
    sx: &[f32],
    v: usize,
    last: (L, L),
    mut s: [L; N],
) -> L
where
    Dim<N>: GridScratch,
{
    let block = <Dim<N> as GridScratch>::COLS;
    s[0] = L::load(&sx[v..]);
    let vals = grid_corner_values::<L, N>(
        &per_corner!(grid_corner_terms::<L, N>(words, sums, block, v)),
        last,
    );
    kernel::interpolate::<L, N>(&s, vals)
}

/// What a grid fill stores for a vector of samples, given the noise and the old contents
/// (a trait for the reason [`PointField`](crate::fill::PointField) is one).
pub(crate) trait Emit<L, const N: usize> {
    /// The value stored, from the noise `n` and the old value `old`.
    fn emit(&self, n: L, old: L) -> L;
    /// The value and gradient stored, from the noise `n`, its gradient `g` and the old
    /// contents of the outputs.
    fn emit_d(&self, n: L, g: [L; N], old: L, old_g: [L; N]) -> (L, [L; N]);

    /// Whether `emit` stores the noise as it is (so a loop stores it as it computes it).
    const DIRECT: bool = false;

    /// Runs the loop over vectors `body` with this emit, or with an emit that stores the
    /// same bits and holds the choices this one makes at run time as type parameters (a
    /// fractal octave's kind, and whether it is the last), so that the loop does not branch
    /// on them once per vector. One copy of `body` per such type.
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn each<B: EmitLoop<L, N>>(&self, body: B)
    where
        Self: Sized,
    {
        body.run(self);
    }
}

/// A loop of a grid fill over vectors of samples, generic over the [`Emit`] it stores
/// with (what a closure generic over its argument's type would be).
pub(crate) trait EmitLoop<L, const N: usize> {
    fn run<E: Emit<L, N>>(self, emit: &E);
}

/// The values of the whole vectors of one row of samples, stored into `out`: the row
/// loop of the lanes below 16 (see `by_vector` in [`grid_fill`]). In 3D, where the emit
/// does more than store ([`Emit::DIRECT`]), in two passes over the row: the noise into a
/// row of scratch, then what the emit stores.
struct ValueRow<'a, L, const N: usize> {
    words: &'a [u32],
    sums: &'a [u32],
    sx: &'a [f32],
    last: (L, L),
    s: [L; N],
    out: &'a mut [f32],
}

impl<L: Lane, const N: usize> ValueRow<'_, L, N>
where
    Dim<N>: GridScratch,
{
    /// Whether a row whose emit does more than store runs in two passes: in 3D, where
    /// that was measured faster (AVX2 on a Zen 3, `cd compare && COMPARE_FILTER=grid cargo
    /// bench --bench compare`: a one-octave fBm grid 0.89-0.91 -> 0.76-0.77 ns per sample,
    /// the 3-octave one 2.70-2.72 -> 2.43), not in 2D (0.55 -> 0.59-0.68: its chains are
    /// shorter), nor in 1D and 4D (not measured), nor on targets without an OS (in-order
    /// cores, and flash: the copies of [`Emit::each`]).
    const TWO_PASS: bool = N == 3 && !cfg!(target_os = "none");

    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn fill<E: Emit<L, N>>(self, emit: &E) {
        let lanes = L::LANES;
        let block = <Dim<N> as GridScratch>::COLS;
        let value = |j: usize| {
            grid_value::<L, N>(self.words, self.sums, self.sx, j * lanes, self.last, self.s)
        };
        if E::DIRECT || !Self::TWO_PASS {
            // (`j` bounded by the block, so that no load below is checked.)
            for (j, d) in (0..block / lanes).zip(self.out.chunks_exact_mut(lanes)) {
                emit.emit(value(j), L::load(d)).store(d);
            }
            return;
        }
        // The noise of the row first, then what is stored: each vector's chain of
        // dependent operations is the plain grid's, not that and the emit's (a fractal
        // octave's amplitude, sum, normalization and clamp add seven operations and about
        // 13 cycles to a chain of about 40), so the out-of-order core overlaps as many
        // vectors as in the plain grid.
        let mut row = <Dim<N> as GridScratch>::cols();
        let row = row.as_mut();
        let len = self.out.len();
        for (j, r) in (0..block / lanes).zip(row[..len].chunks_exact_mut(lanes)) {
            value(j).store(r);
        }
        emit.each(EmitRow {
            row: &row[..len],
            out: self.out,
        });
    }
}

/// The second pass of a [`ValueRow`] in two passes: what the emit stores for the noise in
/// `row`, over the old contents of `out` (as long, whole vectors).
struct EmitRow<'a> {
    row: &'a [f32],
    out: &'a mut [f32],
}

impl<L: Lane, const N: usize> EmitLoop<L, N> for EmitRow<'_> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn run<E: Emit<L, N>>(self, emit: &E) {
        let lanes = L::LANES;
        for (d, r) in self
            .out
            .chunks_exact_mut(lanes)
            .zip(self.row.chunks_exact(lanes))
        {
            emit.emit(L::load(r), L::load(d)).store(d);
        }
    }
}

/// Store the noise (and its gradient).
pub(crate) struct Store;

impl<L, const N: usize> Emit<L, N> for Store {
    const DIRECT: bool = true;

    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn emit(&self, n: L, _old: L) -> L {
        n
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn emit_d(&self, n: L, g: [L; N], _old: L, _old_g: [L; N]) -> (L, [L; N]) {
        (n, g)
    }
}

/// Stores `emit.emit_d` of the noise and gradient `(n, g)` of one vector of samples over
/// the old contents of `out` and `grads` (each at least a vector long).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn store_d<L: Lane, const N: usize, const G: usize>(
    emit: &impl Emit<L, N>,
    (n, g): (L, [L; N]),
    out: &mut [f32],
    grads: [&mut [f32]; G],
) {
    let mut old_g = [L::splat(0.0); N];
    for (o, src) in old_g.iter_mut().zip(grads.iter()) {
        *o = L::load(src);
    }
    let (n, g) = emit.emit_d(n, g, L::load(out), old_g);
    n.store(out);
    for (gk, dst) in g.iter().zip(grads) {
        gk.store(dst);
    }
}

/// Corner `C`'s gradient component on axis `k` at the vector of columns `v`: `+1` or `-1`
/// by the corner's sign bit for that axis (as [`kernel::noise_d`] takes it from the hash).
/// On x the scratch holds the signed distance, not the mask: the mask is the bits in which
/// it differs from the unsigned distance `f` or `f1` (a sign flip is an exclusive or).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn grid_slope<L: Lane, const N: usize, const C: usize>(
    words: &[u32],
    cols: usize,
    v: usize,
    k: usize,
    (f, f1): (L, L),
) -> L {
    if const { C >= 1 << N } {
        return L::splat(0.0);
    }
    let w = L::load_bits(&words[(C * N + k) * cols + v..]);
    let mask = if k == 0 {
        let d = if C & 1 == 0 { f } else { f1 };
        L::from_bits(w).flip(d.to_bits()).to_bits()
    } else {
        w
    };
    L::splat(1.0).flip(mask)
}

/// The noise and its gradient at the vector of columns `v` (docs/SPEC.md section 5, the
/// kernel's `interpolate_carry`): as [`grid_value`], with the fades' derivatives `ds` (but
/// x's, read from `dsx`) and the x distances from `fx` and `f1x`.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn grid_value_d<L: Lane, const N: usize>(
    words: &[u32],
    sums: &[u32],
    [sx, dsx, fx, f1x]: [&[f32]; 4],
    v: usize,
    last: (L, L),
    (mut s, mut ds): ([L; N], [L; N]),
) -> (L, [L; N])
where
    Dim<N>: GridScratch,
{
    let block = <Dim<N> as GridScratch>::COLS;
    s[0] = L::load(&sx[v..]);
    ds[0] = L::load(&dsx[v..]);
    let vals = grid_corner_values::<L, N>(
        &per_corner!(grid_corner_terms::<L, N>(words, sums, block, v)),
        last,
    );
    let x = (L::load(&fx[v..]), L::load(&f1x[v..]));
    let mut g = [[L::splat(0.0); MAX_CORNERS]; N];
    for (k, gk) in g.iter_mut().enumerate() {
        *gk = per_corner!(grid_slope::<L, N>(words, block, v, k, x));
    }
    kernel::interpolate_carry::<L, N, true>(&s, &ds, vals, g)
}

/// The axis terms of `xs` (padded to whole vectors), on lanes, into the per-sample arrays
/// `f`, `f1`, `s`, the fade's derivative `ds` (`30 f^2 (f - 1)^2`, as the kernel computes
/// it) and the lattice index plus the seed offset `off`, mod 61, into `i` (an
/// integer-valued `f32`), for a grid of `N` axes.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn axis_terms<L: Lane, const N: usize>(
    xs: &[f32],
    off: u32,
    f: &mut [f32],
    f1: &mut [f32],
    s: &mut [f32],
    ds: &mut [f32],
    i: &mut [f32],
) {
    const { assert!(L::LANES <= MAX_LANES) };
    let lanes = L::LANES;
    let mut v = 0;
    while v < xs.len() {
        let a = axis(L::load(&xs[v..]), N);
        a.f.store(&mut f[v..]);
        a.f1.store(&mut f1[v..]);
        a.s.store(&mut s[v..]);
        fade_slope(a.f, a.f1).store(&mut ds[v..]);
        let mut ia = [0f32; MAX_LANES];
        a.i.store(&mut ia);
        for (d, s) in i[v..].iter_mut().zip(&ia[..lanes]) {
            *d = ((*s as u32 + off) % PERIOD) as f32;
        }
        v += lanes;
    }
}

/// The grid engine, on which every grid fill runs. For every sample, `emit.emit(noise,
/// old)` gives the value stored over the `old` value of `out` (the noise at coordinate
/// `coord(k, t)` on each axis `k`, with the lattice offsets `off` of a seed).
///
/// Per block of columns: the column terms once; then the last axis (y in 2D, z in 3D, w in
/// 4D) in runs of samples with one lattice index, their terms on lanes; per run, each row
/// of the middle axes (y in 3D, y and z in 4D) computes its scalar terms and, in 3D and 4D,
/// every corner's sum over the axes before the last, and each sample of the run adds the
/// last axis' signed distance to those sums. The 2D cells' corner words are refreshed only
/// when a slab moves to another cell.
///
/// With `G = N` gradient outputs `grads`, each sample's gradient is computed with its value
/// (the corners' gradient components carried through the interpolations, as the kernel
/// does), and `emit.emit_d` gives what is stored in `out` and `grads`. With `G = 0`,
/// `grads` is empty.
///
/// The hash is that of `hash`, a run-time choice once per slab refresh (per row of the
/// middle axes and run of the last), not a type parameter of the engine: a grid hashes
/// once per cell, so one engine serves both sources, and the library holds one copy of it
/// per lanes, dimension and output, not two (the grids' counts of `cargo bench --bench
/// instructions` unchanged).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn grid_fill<L: Lane, const N: usize, const G: usize>(
    hash: HashSource,
    size: [usize; N],
    off: [u32; 4],
    out: &mut [f32],
    coord: impl Fn(usize, usize) -> f32,
    emit: &impl Emit<L, N>,
    grads: &mut [&mut [f32]; G],
) where
    Dim<N>: GridScratch,
{
    // The partial vectors' copies hold one vector (a build error, not a short buffer).
    const { assert!(L::LANES <= MAX_LANES) };
    if size.contains(&0) {
        return;
    }
    let w = size[0];
    // The last axis (N >= 2) and the rows of the middle axes 1..N-1.
    let slices = if N >= 2 { size[N - 1] } else { 1 };
    let mid: usize = if N >= 3 {
        size[1..N - 1].iter().product()
    } else {
        1
    };
    let lanes = L::LANES;
    let zero = L::splat(0.0);
    let block = <Dim<N> as GridScratch>::COLS;
    // The values' loop order: on 512-bit lanes (AVX-512, 32 vector registers) column vector
    // by column vector, each vector's corner terms held in registers along a pass of the last
    // axis; elsewhere sample row by sample row, the terms loaded per vector (with 16
    // registers the terms spill: AVX2 2D 3.6 -> 5.1 instructions per sample, and slower).
    // The same operations per sample either way, so the same bits.
    let by_vector = G == 0 && lanes >= 16;
    let mut scratch = <Dim<N> as GridScratch>::words();
    let words = scratch.as_mut();
    let mut sum_scratch = <Dim<N> as GridScratch>::sums();
    let sums = sum_scratch.as_mut();
    let mut col0 = 0;
    while col0 < w {
        let cols = block.min(w - col0);
        let padded = cols.div_ceil(lanes) * lanes;
        // Per-column terms of this block, on lanes (padding columns compute x = 0).
        let cols_array = <Dim<N> as GridScratch>::cols;
        let (mut a, mut b, mut c, mut d, mut e, mut f) = (
            cols_array(),
            cols_array(),
            cols_array(),
            cols_array(),
            cols_array(),
            cols_array(),
        );
        let (xs, fx, f1x, sx, dsx, ix) = (
            a.as_mut(),
            b.as_mut(),
            c.as_mut(),
            d.as_mut(),
            e.as_mut(),
            f.as_mut(),
        );
        for (c, x) in xs.iter_mut().enumerate().take(cols) {
            *x = coord(0, col0 + c);
        }
        axis_terms::<L, N>(
            &xs[..padded],
            off[0],
            &mut fx[..],
            &mut f1x[..],
            &mut sx[..],
            &mut dsx[..],
            &mut ix[..],
        );
        let mut ent_y = [u32::MAX; SLABS];
        let mut t0 = 0;
        while t0 < slices {
            // The terms of the next samples of the last axis, on lanes.
            let n = MAX_RUN.min(slices - t0);
            let (mut zf, mut zf1, mut zs, mut zds, mut zi) = (
                Aligned([0f32; MAX_RUN]),
                Aligned([0f32; MAX_RUN]),
                Aligned([0f32; MAX_RUN]),
                Aligned([0f32; MAX_RUN]),
                Aligned([0f32; MAX_RUN]),
            );
            if N >= 2 {
                let mut zc = Aligned([0f32; MAX_RUN]);
                for (j, z) in zc.iter_mut().enumerate().take(n) {
                    *z = coord(N - 1, t0 + j);
                }
                let padded = n.div_ceil(lanes) * lanes;
                axis_terms::<L, N>(
                    &zc[..padded],
                    off[N - 1],
                    &mut zf[..],
                    &mut zf1[..],
                    &mut zs[..],
                    &mut zds[..],
                    &mut zi[..],
                );
            }
            // Runs of samples in one lattice cell of the last axis.
            let mut r0 = 0;
            while r0 < n {
                let mut r1 = r0 + 1;
                while r1 < n && zi[r1] == zi[r0] {
                    r1 += 1;
                }
                for m in 0..mid {
                    // Per-row terms: the scalar axis terms of the middle axes, splat.
                    let mut ax = [Axis::zero(); N];
                    let mut ds = [zero; N];
                    let mut idx = [0u32; 4];
                    let mut r = m;
                    for k in 1..N.saturating_sub(1) {
                        let a = axis(coord(k, r % size[k]), N);
                        r /= size[k];
                        ds[k] = L::splat(fade_slope(a.f, a.f1));
                        ax[k] = Axis {
                            f: L::splat(a.f),
                            f1: L::splat(a.f1),
                            s: L::splat(a.s),
                            i: zero,
                        };
                        idx[k] = (a.i as u32 + off[k]) % PERIOD;
                    }
                    if N >= 2 {
                        idx[N - 1] = zi[r0] as u32;
                    }
                    refresh::<L, N>(
                        hash,
                        &idx,
                        &mut ent_y,
                        cols,
                        [&ix[..], &fx[..], &f1x[..]],
                        words,
                    );
                    if N >= 3 {
                        // Every corner's sum over the axes before the last, left to right.
                        for j in 0..block / lanes {
                            let v = j * lanes;
                            if v >= cols {
                                break;
                            }
                            for c in 0..1 << N {
                                let mut sum =
                                    L::from_bits(L::load_bits(&words[c * N * block + v..]));
                                for (k, a) in ax.iter().enumerate().take(N - 1).skip(1) {
                                    let d = if (c >> k) & 1 == 0 { a.f } else { a.f1 };
                                    sum = sum
                                        + d.flip(L::load_bits(&words[(c * N + k) * block + v..]));
                                }
                                L::store_bits(sum.to_bits(), &mut sums[c * block + v..]);
                            }
                        }
                    }
                    // Sample `t`'s last-axis distances and its fades but x's.
                    let sample = |t: usize| {
                        let mut s = [zero; N];
                        for k in 1..N.saturating_sub(1) {
                            s[k] = ax[k].s;
                        }
                        if N >= 2 {
                            s[N - 1] = L::splat(zs[t]);
                        }
                        ((L::splat(zf[t]), L::splat(zf1[t])), s)
                    };
                    if by_vector {
                        // The values, column vector by column vector: a vector's corner
                        // terms are loaded once per pass of up to `BY_VECTOR_ROWS` of the
                        // run's samples along the last axis and held in registers, not
                        // loaded once per sample. (The last, partial vector below.)
                        let full = cols / lanes;
                        let mut ta = r0;
                        while ta < r1 {
                            let tb = (ta + BY_VECTOR_ROWS).min(r1);
                            // (`j` bounded by the block, so that no scratch load is checked.)
                            for j in 0..(block / lanes).min(full) {
                                let v = j * lanes;
                                let terms =
                                    per_corner!(grid_corner_terms::<L, N>(words, sums, block, v));
                                let sxv = L::load(&sx[v..]);
                                for t in ta..tb {
                                    let (last, mut s) = sample(t);
                                    s[0] = sxv;
                                    let vals = grid_corner_values::<L, N>(&terms, last);
                                    let n = kernel::interpolate::<L, N>(&s, vals);
                                    let a = ((t0 + t) * mid + m) * w + col0 + v;
                                    let d = &mut out[a..a + lanes];
                                    emit.emit(n, L::load(d)).store(d);
                                }
                            }
                            ta = tb;
                        }
                    }
                    for t in r0..r1 {
                        let (last, s) = sample(t);
                        let base = ((t0 + t) * mid + m) * w + col0;
                        if G > 0 {
                            // With the gradient: `emit_d` of the values and gradients.
                            if N >= 2 {
                                ds[N - 1] = L::splat(zds[t]);
                            }
                            let x = [&sx[..], &dsx[..], &fx[..], &f1x[..]];
                            let full = cols / lanes;
                            // (`j` bounded by the block, so that no scratch load is checked.)
                            for j in 0..(block / lanes).min(full) {
                                let v = j * lanes;
                                let (n, g) = grid_value_d::<L, N>(words, sums, x, v, last, (s, ds));
                                let a = base + v;
                                let gs = cut_mut(grads, a..a + lanes);
                                store_d(emit, (n, g), &mut out[a..a + lanes], gs);
                            }
                            if full * lanes < cols {
                                // The last, partial vector: through copies of its samples.
                                let v = full * lanes;
                                let (n, g) = grid_value_d::<L, N>(words, sums, x, v, last, (s, ds));
                                let (a, b) = (base + v, base + cols);
                                let mut o = [0f32; MAX_LANES];
                                o[..b - a].copy_from_slice(&out[a..b]);
                                let mut gt = [[0f32; MAX_LANES]; G];
                                for (t, d) in gt.iter_mut().zip(grads.iter()) {
                                    t[..b - a].copy_from_slice(&d[a..b]);
                                }
                                store_d(emit, (n, g), &mut o, slices_mut(&mut gt, MAX_LANES));
                                out[a..b].copy_from_slice(&o[..b - a]);
                                for (t, d) in gt.iter().zip(grads.iter_mut()) {
                                    d[a..b].copy_from_slice(&t[..b - a]);
                                }
                            }
                            continue;
                        }
                        let full = cols / lanes;
                        let (body, dst) = out[base..base + cols].split_at_mut(full * lanes);
                        if !by_vector {
                            ValueRow {
                                words,
                                sums,
                                sx: &sx[..],
                                last,
                                s,
                                out: body,
                            }
                            .fill(emit);
                        }
                        if !dst.is_empty() {
                            let v = full * lanes;
                            let mut tmp = [0f32; MAX_LANES];
                            tmp[..dst.len()].copy_from_slice(dst);
                            let n = grid_value::<L, N>(words, sums, &sx[..], v, last, s);
                            emit.emit(n, L::load(&tmp)).store(&mut tmp);
                            let len = dst.len();
                            dst.copy_from_slice(&tmp[..len]);
                        }
                    }
                }
                r0 = r1;
            }
            t0 += n;
        }
        col0 += cols;
    }
}

/// Refreshes the corner words of every slab (2D cell per corner combination of the axes
/// 2..) whose cell moved, with the hash of `hash` ([`refresh_with`]).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn refresh<L: Lane, const N: usize>(
    hash: HashSource,
    idx: &[u32; 4],
    ent_y: &mut [u32; SLABS],
    cols: usize,
    terms: [&[f32]; 3],
    words: &mut [u32],
) where
    Dim<N>: GridScratch,
{
    match hash {
        HashSource::Compute => {
            refresh_with::<L, kernel::Compute, N>(idx, ent_y, cols, terms, words)
        }
        HashSource::Table => refresh_with::<L, kernel::Table, N>(idx, ent_y, cols, terms, words),
    }
}

/// Refreshes the corner words of every slab whose cell moved: the y index of slab `j` is
/// `H3 = H2(x, (y + P(z)) mod 61)`, ..., from the row's lattice indices `idx`; `ent_y`
/// holds each slab's current y. The corner hashes of a vector of columns come from the
/// batch kernel's hash (`S::corners` of the columns' 2D cells), the column terms
/// `[ix, fx, f1x]` from the block's arrays.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn refresh_with<L: Lane, S: kernel::Strategy, const N: usize>(
    idx: &[u32; 4],
    ent_y: &mut [u32; SLABS],
    cols: usize,
    [ix, fx, f1x]: [&[f32]; 3],
    words: &mut [u32],
) where
    Dim<N>: GridScratch,
{
    let lanes = L::LANES;
    let block = <Dim<N> as GridScratch>::COLS;
    // In 1D and 2D two vectors of columns at a time where there are two and their pair
    // domain holds both in one register (`HashLanes::JOINT`: the 16-bit lanes of AVX2,
    // SSE2, NEON, simd128), as the batch fills' hash does. (In 3D, with two slabs of 64
    // columns, the pairs executed 1% more instructions, not fewer.)
    let joint = N <= 2 && <L::PairHash as HashLanes<Pair<L>>>::JOINT;
    for (j, slab_y) in ent_y.iter_mut().enumerate().take(1 << N.saturating_sub(2)) {
        let mut acc = 0;
        for k in (2..N).rev() {
            acc = perm(idx[k] + ((j >> (k - 2)) & 1) as u32 + acc);
        }
        let y = (idx[1] + acc) % PERIOD;
        if *slab_y == y {
            continue;
        }
        *slab_y = y;
        let mut jv = 0;
        while jv < block / lanes {
            let v = jv * lanes;
            if v >= cols {
                break;
            }
            if joint && jv + 1 < block / lanes && v + lanes < cols {
                let x = Pair(L::load(&ix[v..]), L::load(&ix[v + lanes..]));
                let h = S::corners::<Pair<L>, 2>(&[x, Pair::splat(y as f32)], None, false);
                let h0 = [h[0].0, h[1].0, h[2].0, h[3].0];
                let h1 = [h[0].1, h[1].1, h[2].1, h[3].1];
                slab_words::<L, S, N>(h0, j, v, [fx, f1x], words);
                slab_words::<L, S, N>(h1, j, v + lanes, [fx, f1x], words);
                jv += 2;
            } else {
                let h = S::corners::<L, 2>(&[L::load(&ix[v..]), L::splat(y as f32)], None, false);
                slab_words::<L, S, N>([h[0], h[1], h[2], h[3]], j, v, [fx, f1x], words);
                jv += 1;
            }
        }
    }
}

/// Writes slab `j`'s corner words at the vector of columns `v` from the corner hashes `h`
/// of the columns' 2D cells (laid out as `S` lays them out): corner `c` of the 2D cell is
/// corner `4j + c`.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn slab_words<L: Lane, S: kernel::Strategy, const N: usize>(
    h: [L::Bits; 4],
    j: usize,
    v: usize,
    [fx, f1x]: [&[f32]; 2],
    words: &mut [u32],
) where
    Dim<N>: GridScratch,
{
    let block = <Dim<N> as GridScratch>::COLS;
    let (f, f1) = (L::load(&fx[v..]), L::load(&f1x[v..]));
    for (c, h) in h.into_iter().enumerate() {
        let corner = 4 * j + c;
        if corner < 1 << N {
            let bit = S::BASE[c];
            let d = if c & 1 == 0 { f } else { f1 };
            let base = corner * N * block + v;
            L::store_bits(d.flip(L::bit_to_sign(h, bit)).to_bits(), &mut words[base..]);
            for k in 1..N {
                let sign = L::bit_to_sign(h, bit + k as u32);
                L::store_bits(sign, &mut words[base + k * block..]);
            }
        }
    }
}

/// What a value grid fill evaluates, written once for any lanes: the noise
/// ([`NoisePoints`]) or a fractal. Lengths must have been checked.
pub(crate) trait GridFill<const N: usize> {
    fn run<L: Lane>(&self, grid: &Grid<N>, out: &mut [f32]);
}

impl<const N: usize> GridFill<N> for NoisePoints<false>
where
    Dim<N>: GridScratch,
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn run<L: Lane>(&self, grid: &Grid<N>, out: &mut [f32]) {
        let coord = |k, t| grid.coord(k, t);
        grid_fill::<L, N, 0>(self.hash, grid.size, self.off, out, coord, &Store, &mut []);
    }
}

/// A value grid fill whose length was checked, on the grid lanes of the instruction set
/// it runs on.
pub(crate) struct GridJob<'a, S, const N: usize> {
    pub(crate) source: S,
    pub(crate) grid: &'a Grid<N>,
    pub(crate) out: &'a mut [f32],
}

impl<I: Isa, S: GridFill<N>, const N: usize> Job<I> for GridJob<'_, S, N> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn run(self) {
        self.source.run::<I::Grid>(self.grid, self.out);
    }
}

/// What a grid fill with a gradient evaluates, written once for any lanes: the noise
/// ([`NoisePoints`]) or a fractal. Lengths must have been checked.
pub(crate) trait GradFill<const N: usize> {
    fn run<L: Lane>(&self, grid: &Grid<N>, out: &mut [f32], grads: &mut [&mut [f32]; N]);
}

impl<const N: usize> GradFill<N> for NoisePoints<true>
where
    Dim<N>: GridScratch,
{
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn run<L: Lane>(&self, grid: &Grid<N>, out: &mut [f32], grads: &mut [&mut [f32]; N]) {
        let coord = |k, t| grid.coord(k, t);
        grid_fill::<L, N, N>(self.hash, grid.size, self.off, out, coord, &Store, grads);
    }
}

/// A grid fill with a gradient whose lengths were checked, on the grid lanes of the
/// instruction set it runs on: the grid engine, carrying every corner's gradient
/// components through the interpolations as the kernel does.
pub(crate) struct GradJob<'a, S, const N: usize> {
    pub(crate) source: S,
    pub(crate) grid: &'a Grid<N>,
    pub(crate) out: &'a mut [f32],
    pub(crate) grads: [&'a mut [f32]; N],
}

impl<I: Isa, S: GradFill<N>, const N: usize> Job<I> for GradJob<'_, S, N> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn run(mut self) {
        self.source
            .run::<I::Grid>(self.grid, self.out, &mut self.grads);
    }
}

/// A grid filled through a batch fill: row by row, in chunks of up to `ROW_CHUNK` columns,
/// with the sample coordinates of `Grid::coord` (so the bits of the point functions at each
/// sample). Lengths must have been checked.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn grid_chunks<L: Lane, const N: usize, const G: usize>(
    grid: &Grid<N>,
    out: &mut [f32],
    grads: &mut [&mut [f32]; G],
    points: &impl Points<N, G>,
) {
    let w = grid.size[0];
    let rows: usize = grid.size[1..].iter().product();
    if w == 0 || rows == 0 {
        return;
    }
    let mut coords = [[0f32; ROW_CHUNK]; N];
    for row in 0..rows {
        let mut r = row;
        for (k, c) in coords.iter_mut().enumerate().skip(1) {
            *c = [grid.coord(k, r % grid.size[k]); ROW_CHUNK];
            r /= grid.size[k];
        }
        let mut c0 = 0;
        while c0 < w {
            let cols = ROW_CHUNK.min(w - c0);
            for (t, x) in coords[0].iter_mut().enumerate().take(cols) {
                *x = grid.coord(0, c0 + t);
            }
            let base = row * w + c0;
            let mut inputs: [&[f32]; N] = [&[]; N];
            for (i, c) in inputs.iter_mut().zip(&coords) {
                *i = &c[..cols];
            }
            let mut g = cut_mut(grads, base..base + cols);
            points.run::<L>(inputs, &mut out[base..base + cols], &mut g);
            c0 += cols;
        }
    }
}
