//! Fills on every core (feature `rayon`): each `par_*` fill splits its output into parts
//! and fills each part with the serial fill of the same name, on rayon's thread pool (the
//! global one, or the one a caller's `ThreadPool::install` runs it in).
//!
//! The bits are those of the serial fill: a batch fill's value at a point does not depend
//! on the other points (tails included), and a grid is split into tiles along its last
//! axis, which give the bits of the whole grid (see [`Grid`]). `tests/par.rs` checks both,
//! with 1, 2 and 3 threads in CI.
//!
//! The split: one part per [`MIN_WORK`] of work, at most four per thread of the pool,
//! handed out by halves (`rayon::join`); a fill with less than `2 * MIN_WORK` runs on the
//! calling thread, as the serial call, with nothing handed to the pool.

use crate::fill::{LengthMismatch, check_lengths, lens};
use crate::fractal::Fractal;
use crate::grid::{Grid, GridMismatch};
use crate::modified::ModifiedNoise;

/// The least work a `par_*` fill hands to one task, in samples of a 2D value grid fill
/// (the cheapest fill, about 0.25 ns per sample on the machine of the README's tables).
///
/// A fill's work is its number of samples times a weight per sample: 1 for value grids in
/// 1D and 2D, 2 in 3D, 4 in 4D; 1, 2, 4 and 8 for batch fills of values in 1D to 4D; with a
/// gradient, twice the batch fill's weight (also on grids: a 2D gradient grid takes about
/// 3.4x, a 3D one about 9x the time of a 2D value grid); times the octaves for a
/// [`Fractal`]. A fill with less than twice this
/// work runs on the calling thread, as the serial call. Chosen by measurement (README, "On
/// every core"): below it, handing part of the fill to another thread of rayon's pool (a
/// wake-up) cost more than it saved.
pub const MIN_WORK: usize = 262_144;

/// The weight per sample of a batch fill of values in `dim` dimensions (see [`MIN_WORK`]).
const fn point_weight(dim: usize) -> usize {
    1 << (dim - 1)
}

/// The weight per sample of a value grid fill in `dim` dimensions (see [`MIN_WORK`]).
const fn grid_weight(dim: usize) -> usize {
    if dim <= 2 { 1 } else { 1 << (dim - 2) }
}

/// The weight factor of the noise itself.
fn one(_: &ModifiedNoise) -> usize {
    1
}

/// A fractal's weight factor: its octaves (at least 1).
fn octaves(f: &Fractal) -> usize {
    f.octaves.max(1) as usize
}

/// Batch splits fall on multiples of this many points (whole vectors on every path).
const ALIGN: usize = 64;

/// How many parts a fill of `n` samples of `weight` each is split into: one per
/// [`MIN_WORK`], at most four per thread of the pool it runs on (so that a thread that
/// starts late or runs slow leaves parts for the others, without paying a part's setup
/// more often than that).
fn parts(n: usize, weight: usize) -> usize {
    (n.saturating_mul(weight) / MIN_WORK).min(4 * rayon::current_num_threads())
}

/// Splits `out` (and the inputs and gradient outputs beside it) into `k` parts of about
/// equal size, and runs `fill` on each part.
fn split_points<const N: usize, const G: usize, F>(
    inputs: [&[f32]; N],
    out: &mut [f32],
    grads: [&mut [f32]; G],
    k: usize,
    fill: &F,
) where
    F: Fn([&[f32]; N], &mut [f32], [&mut [f32]; G]) + Sync,
{
    let n = out.len();
    if k < 2 {
        fill(inputs, out, grads);
        return;
    }
    // The part boundary, on a multiple of whole vectors.
    let mid = (n / k * (k / 2)).next_multiple_of(ALIGN);
    // Every slice has `n` elements (checked by the caller; again here, so that the splits
    // below are in bounds by construction).
    if mid >= n || inputs.iter().any(|s| s.len() != n) || grads.iter().any(|g| g.len() != n) {
        fill(inputs, out, grads);
        return;
    }
    let ia = inputs.map(|s| &s[..mid]);
    let ib = inputs.map(|s| &s[mid..]);
    let ((oa, ga), (ob, gb)) = split_outputs(out, grads, mid);
    rayon::join(
        || split_points(ia, oa, ga, k / 2, fill),
        || split_points(ib, ob, gb, k - k / 2, fill),
    );
}

/// The output and the gradient outputs of one part.
type Outputs<'a, const G: usize> = (&'a mut [f32], [&'a mut [f32]; G]);

/// `out` and every gradient output split at `mid` (each at least `mid` long).
fn split_outputs<'a, const G: usize>(
    out: &'a mut [f32],
    grads: [&'a mut [f32]; G],
    mid: usize,
) -> (Outputs<'a, G>, Outputs<'a, G>) {
    let (oa, ob) = out.split_at_mut(mid);
    let mut gs = grads.map(|g| g.split_at_mut(mid));
    let ga = gs.each_mut().map(|p| core::mem::take(&mut p.0));
    let gb = gs.map(|p| p.1);
    ((oa, ga), (ob, gb))
}

/// A batch fill on every core: the length check (naming `function`), then `fill` on each
/// part.
fn points<const N: usize, const G: usize>(
    function: &'static str,
    weight: usize,
    inputs: [&[f32]; N],
    out: &mut [f32],
    grads: [&mut [f32]; G],
    fill: impl Fn([&[f32]; N], &mut [f32], [&mut [f32]; G]) -> Result<(), LengthMismatch> + Sync,
) -> Result<(), LengthMismatch> {
    check_lengths(function, inputs, out.len(), lens(&grads))?;
    split_points(inputs, out, grads, parts(out.len(), weight), &|i, o, g| {
        // Each part has one length in every slice, so its fill cannot refuse.
        let r = fill(i, o, g);
        debug_assert!(r.is_ok());
    });
    Ok(())
}

/// Splits `grid` into `k` tiles of about equal size along its last axis (and `out` and
/// the gradient outputs with it), and runs `fill` on each tile.
fn split_grid<const N: usize, const G: usize, F>(
    grid: &Grid<N>,
    out: &mut [f32],
    grads: [&mut [f32]; G],
    k: usize,
    fill: &F,
) where
    F: Fn(&Grid<N>, &mut [f32], [&mut [f32]; G]) + Sync,
{
    if k < 2 {
        fill(grid, out, grads);
        return;
    }
    let last = grid.size[N - 1];
    let plane: usize = grid.size[..N - 1].iter().product();
    // The tile boundary: whole rows (or, in 1D, whole vectors).
    let rows = if N == 1 {
        (last / k * (k / 2)).next_multiple_of(ALIGN)
    } else {
        last / k * (k / 2)
    };
    // A tile's `start` is `i32`: split only where every tile start is the whole grid's
    // global index (no wrap), so that each tile has the whole grid's coordinates.
    let exact = i64::from(grid.start[N - 1]).saturating_add(last as i64) <= i64::from(i32::MAX);
    let whole = plane.checked_mul(last) == Some(out.len());
    let offset = i32::try_from(rows)
        .ok()
        .filter(|_| exact && whole && rows > 0 && rows < last);
    let Some(r) = offset else {
        fill(grid, out, grads);
        return;
    };
    let mut offset = [0i32; N];
    offset[N - 1] = r;
    let (mut sa, mut sb) = (grid.size, grid.size);
    sa[N - 1] = rows;
    sb[N - 1] = last - rows;
    let (ta, tb) = (grid.tile([0; N], sa), grid.tile(offset, sb));
    let ((oa, ga), (ob, gb)) = split_outputs(out, grads, rows * plane);
    rayon::join(
        || split_grid(&ta, oa, ga, k / 2, fill),
        || split_grid(&tb, ob, gb, k - k / 2, fill),
    );
}

/// A grid fill on every core: the size check (naming `function`), then `fill` on each tile.
fn grid<const N: usize, const G: usize>(
    function: &'static str,
    weight: usize,
    grid: &Grid<N>,
    out: &mut [f32],
    grads: [&mut [f32]; G],
    fill: impl Fn(&Grid<N>, &mut [f32], [&mut [f32]; G]) -> Result<(), GridMismatch> + Sync,
) -> Result<(), GridMismatch> {
    grid.check_all(function, out.len(), lens(&grads))?;
    split_grid(grid, out, grads, parts(out.len(), weight), &|t, o, g| {
        // Each tile's outputs hold one value per sample of the tile, so its fill cannot
        // refuse.
        let r = fill(t, o, g);
        debug_assert!(r.is_ok());
    });
    Ok(())
}

macro_rules! par_free {
    ($($dim:literal: $par:ident $fill:ident $par_grid:ident $grid:ident [$($x:ident),+];)*) => {$(
        #[doc = concat!("[`", stringify!($fill), "`](crate::", stringify!($fill), ") on every core \
            (feature `rayon`): the same bits, the points split into parts for rayon's pool.")]
        ///
        /// Small fills run on the calling thread (see [`MIN_WORK`]).
        ///
        /// # Errors
        ///
        /// [`LengthMismatch`] if the slices differ in length; nothing is written then.
        #[allow(clippy::missing_inline_in_public_items)]
        pub fn $par($($x: &[f32],)+ out: &mut [f32]) -> Result<(), LengthMismatch> {
            points(stringify!($par), point_weight($dim), [$($x),+], out, [], |[$($x),+], o, []| crate::$fill($($x,)+ o))
        }

        #[doc = concat!("[`", stringify!($grid), "`](crate::", stringify!($grid), ") on every core \
            (feature `rayon`): the same bits, the grid split into tiles along its last axis.")]
        ///
        /// # Errors
        ///
        /// [`GridMismatch`] unless `out.len()` is the number of samples; nothing is written
        /// then.
        #[allow(clippy::missing_inline_in_public_items)]
        pub fn $par_grid(g: &Grid<$dim>, out: &mut [f32]) -> Result<(), GridMismatch> {
            grid(stringify!($par_grid), grid_weight($dim), g, out, [], |t, o, []| crate::$grid(t, o))
        }
    )*};
}

par_free! {
    1: par_fill1 fill1 par_fill_grid1 fill_grid1 [xs];
    2: par_fill2 fill2 par_fill_grid2 fill_grid2 [xs, ys];
    3: par_fill3 fill3 par_fill_grid3 fill_grid3 [xs, ys, zs];
    4: par_fill4 fill4 par_fill_grid4 fill_grid4 [xs, ys, zs, ws];
}

/// The `par_*` methods of one type (`ModifiedNoise` or `Fractal`): each calls the method
/// without `par_` on each part.
macro_rules! par_methods {
    ($ty:ident, $w:ident: $($dim:literal: $par:ident $fill:ident $par_d:ident $fill_d:ident
        $par_grid:ident $grid:ident $par_grid_d:ident $grid_d:ident [$($x:ident),+];)*) => {
        impl $ty {$(
            #[doc = concat!("[`", stringify!($ty), "::", stringify!($fill), "`] on every core \
                (feature `rayon`): the same bits, the points split into parts for rayon's pool.")]
            ///
            /// # Errors
            ///
            /// [`LengthMismatch`] if the slices differ in length; nothing is written then.
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $par(&self, $($x: &[f32],)+ out: &mut [f32]) -> Result<(), LengthMismatch> {
                points(concat!(stringify!($ty), "::", stringify!($par)), $w(self) * point_weight($dim), [$($x),+], out, [],
                    |[$($x),+], o, []| self.$fill($($x,)+ o))
            }

            #[doc = concat!("[`", stringify!($ty), "::", stringify!($fill_d), "`] on every core \
                (feature `rayon`): the same bits, the points split into parts for rayon's pool.")]
            ///
            /// # Errors
            ///
            /// [`LengthMismatch`] unless all slices have one length; nothing is written then.
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $par_d(
                &self,
                $($x: &[f32],)+
                out: &mut [f32],
                grad: [&mut [f32]; $dim],
            ) -> Result<(), LengthMismatch> {
                points(concat!(stringify!($ty), "::", stringify!($par_d)), 2 * $w(self) * point_weight($dim), [$($x),+], out, grad,
                    |[$($x),+], o, g| self.$fill_d($($x,)+ o, g))
            }

            #[doc = concat!("[`", stringify!($ty), "::", stringify!($grid), "`] on every core \
                (feature `rayon`): the same bits, the grid split into tiles along its last axis.")]
            ///
            /// # Errors
            ///
            /// [`GridMismatch`] unless `out.len()` is the number of samples; nothing is
            /// written then.
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $par_grid(&self, g: &Grid<$dim>, out: &mut [f32]) -> Result<(), GridMismatch> {
                grid(concat!(stringify!($ty), "::", stringify!($par_grid)), $w(self) * grid_weight($dim), g, out, [],
                    |t, o, []| self.$grid(t, o))
            }

            #[doc = concat!("[`", stringify!($ty), "::", stringify!($grid_d), "`] on every core \
                (feature `rayon`): the same bits, the grid split into tiles along its last axis.")]
            ///
            /// # Errors
            ///
            /// [`GridMismatch`] unless every output holds one value per sample; nothing is
            /// written then.
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $par_grid_d(
                &self,
                g: &Grid<$dim>,
                out: &mut [f32],
                grad: [&mut [f32]; $dim],
            ) -> Result<(), GridMismatch> {
                grid(concat!(stringify!($ty), "::", stringify!($par_grid_d)), 2 * $w(self) * point_weight($dim), g, out, grad,
                    |t, o, gr| self.$grid_d(t, o, gr))
            }
        )*}
    };
}

par_methods! { ModifiedNoise, one:
    1: par_fill1 fill1 par_fill1_d fill1_d par_fill_grid1 fill_grid1 par_fill_grid1_d fill_grid1_d [xs];
    2: par_fill2 fill2 par_fill2_d fill2_d par_fill_grid2 fill_grid2 par_fill_grid2_d fill_grid2_d [xs, ys];
    3: par_fill3 fill3 par_fill3_d fill3_d par_fill_grid3 fill_grid3 par_fill_grid3_d fill_grid3_d [xs, ys, zs];
    4: par_fill4 fill4 par_fill4_d fill4_d par_fill_grid4 fill_grid4 par_fill_grid4_d fill_grid4_d [xs, ys, zs, ws];
}

par_methods! { Fractal, octaves:
    1: par_fill1 fill1 par_fill1_d fill1_d par_fill_grid1 fill_grid1 par_fill_grid1_d fill_grid1_d [xs];
    2: par_fill2 fill2 par_fill2_d fill2_d par_fill_grid2 fill_grid2 par_fill_grid2_d fill_grid2_d [xs, ys];
    3: par_fill3 fill3 par_fill3_d fill3_d par_fill_grid3 fill_grid3 par_fill_grid3_d fill_grid3_d [xs, ys, zs];
    4: par_fill4 fill4 par_fill4_d fill4_d par_fill_grid4 fill_grid4 par_fill_grid4_d fill_grid4_d [xs, ys, zs, ws];
}
