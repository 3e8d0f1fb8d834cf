//! The public fills: each one checks its lengths and runs through the dispatch layer
//! (`dispatch.rs`) on the lanes of the CPU it runs on. Nothing here is generic over lanes.
//!
//! The public fills are deliberately not `#[inline]`: each one pulls in every lane width,
//! hash source and dispatch target, and an `#[inline]` function is compiled again in every
//! crate that calls it. With them inline, `cargo build --release --tests` from a clean
//! target took 26 minutes on 2 cores; a call per fill costs nothing next to the fill.

use crate::dispatch;
use crate::fill::{HashSource, LengthMismatch, NoisePoints};
use crate::fractal::{Fractal, FractalPoints};
use crate::grid::{Grid, GridMismatch};
use crate::modified::ModifiedNoise;

/// The fills' code, one module per dimension and kind (batch, grid), each defining the
/// same three generic functions. rustc places the instances of a generic function in the
/// codegen unit of the module that defines it: with one definition, the build's own lanes
/// of every fill were one unit, which one core compiled while the other idled (on builds
/// without run-time dispatch, the whole library). The functions are not inline: one copy
/// per job type, which the fills of one job share (`fill2`, `fill2_with` and
/// `ModifiedNoise::fill2` are one job, the unseeded noise being the seed 0).
macro_rules! fill_units {
    (batch: $($batch:ident),*; grid: $($grid:ident),*) => {$(
        mod $batch {
            use crate::dispatch::{self, Avx2, Avx512, Avx512Vbmi, Native};
            use crate::fill::{BatchJob, LengthMismatch, Points, check_lengths, lens};
            use crate::lane::Batch;

            /// The batch fill of `points` at the points of `inputs`, after the length check.
            #[inline(never)]
            pub(super) fn points<P: Points<N, G>, const N: usize, const G: usize>(
                function: &'static str,
                points: P,
                inputs: [&[f32]; N],
                out: &mut [f32],
                grads: [&mut [f32]; G],
            ) -> Result<(), LengthMismatch>
            where
                Native: Batch<N, G>,
                Avx2: Batch<N, G>,
                Avx512: Batch<N, G>,
                Avx512Vbmi: Batch<N, G>,
            {
                check_lengths(function, inputs, out.len(), lens(&grads))?;
                dispatch::run(BatchJob {
                    points,
                    inputs,
                    out,
                    grads,
                });
                Ok(())
            }
        }
    )*$(
        mod $grid {
            use crate::dispatch;
            use crate::fill::lens;
            use crate::grid::{GradFill, GradJob, Grid, GridFill, GridJob, GridMismatch, GridScratch};
            use crate::lane::Dim;

            /// The value grid fill of `source`, after the length check.
            #[inline(never)]
            pub(super) fn grid_values<S: GridFill<N>, const N: usize>(
                function: &'static str,
                source: S,
                grid: &Grid<N>,
                out: &mut [f32],
            ) -> Result<(), GridMismatch> {
                grid.check(function, out.len())?;
                dispatch::run(GridJob { source, grid, out });
                Ok(())
            }

            /// The grid fill with a gradient of `source` (the noise or a fractal), after
            /// the length check.
            #[inline(never)]
            pub(super) fn grid_grads<S: GradFill<N>, const N: usize>(
                function: &'static str,
                source: S,
                grid: &Grid<N>,
                out: &mut [f32],
                grads: [&mut [f32]; N],
            ) -> Result<(), GridMismatch>
            where
                Dim<N>: GridScratch,
            {
                grid.check_all(function, out.len(), lens(&grads))?;
                dispatch::run(GradJob {
                    source,
                    grid,
                    out,
                    grads,
                });
                Ok(())
            }
        }
    )*};
}

fill_units!(batch: batch1, batch2, batch3, batch4; grid: grid1, grid2, grid3, grid4);

/// The unseeded noise of the free functions.
#[inline]
fn plain(hash: HashSource) -> NoisePoints<false> {
    NoisePoints { hash, off: [0; 4] }
}

macro_rules! fill_fns {
    ($($dim:literal in $unit:ident: $fill:ident, $with:ident, [$($x:ident),+];)*) => {$(
        #[doc = concat!("Fills `out[i]` with ", $dim, "D noise at the `i`-th point of the input \
            slices, with the hash source measured faster for ", $dim, "D on the lanes the fill runs on \
            (README, \"Lookup vs compute\"; the values do not depend on it).")]
        ///
        /// Uses the widest lanes the build has (or dispatches to); every value equals the scalar reference bit
        /// for bit, tails included. All slices must have the same length (any length,
        /// including 0), else nothing is written and [`LengthMismatch`] names the lengths.
        // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
        #[allow(clippy::missing_inline_in_public_items)]
        pub fn $fill($($x: &[f32],)+ out: &mut [f32]) -> Result<(), LengthMismatch> {
            $unit::points(stringify!($fill), plain(dispatch::auto_source($dim)), [$($x),+], out, [])
        }

        #[doc = concat!("[`", stringify!($fill), "`] with the hash source chosen explicitly.")]
        // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
        #[allow(clippy::missing_inline_in_public_items)]
        pub fn $with(
            hash: HashSource,
            $($x: &[f32],)+
            out: &mut [f32],
        ) -> Result<(), LengthMismatch> {
            $unit::points(stringify!($with), plain(hash), [$($x),+], out, [])
        }
    )*};
}

fill_fns! {
    1 in batch1: fill1, fill1_with, [xs];
    2 in batch2: fill2, fill2_with, [xs, ys];
    3 in batch3: fill3, fill3_with, [xs, ys, zs];
    4 in batch4: fill4, fill4_with, [xs, ys, zs, ws];
}

macro_rules! grid_fns {
    ($($dim:literal in $unit:ident: $fill:ident, $with:ident;)*) => {$(
        #[doc = concat!("Fills `out` with ", $dim, "D noise at every sample of `grid` (layout and \
            coordinates as [`Grid`] documents), with the default [`HashSource`].")]
        ///
        /// Every value equals the scalar reference at the sample's coordinate, bit for bit.
        /// `out.len()` must be the number of samples, else nothing is written and
        /// [`GridMismatch`] says what was expected.
        // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
        #[allow(clippy::missing_inline_in_public_items)]
        pub fn $fill(grid: &Grid<$dim>, out: &mut [f32]) -> Result<(), GridMismatch> {
            $unit::grid_values(stringify!($fill), plain(HashSource::default()), grid, out)
        }

        #[doc = concat!("[`", stringify!($fill), "`] with the hash source chosen explicitly.")]
        // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
        #[allow(clippy::missing_inline_in_public_items)]
        pub fn $with(hash: HashSource, grid: &Grid<$dim>, out: &mut [f32]) -> Result<(), GridMismatch> {
            $unit::grid_values(stringify!($with), plain(hash), grid, out)
        }
    )*};
}

grid_fns! {
    1 in grid1: fill_grid1, fill_grid1_with;
    2 in grid2: fill_grid2, fill_grid2_with;
    3 in grid3: fill_grid3, fill_grid3_with;
    4 in grid4: fill_grid4, fill_grid4_with;
}

impl ModifiedNoise {
    /// The noise of the value fills of dimension `dim`, with this seed and hash source (if
    /// none is fixed, the one the free fills of `dim` use).
    #[inline]
    fn points(&self, dim: usize) -> NoisePoints<false> {
        NoisePoints {
            hash: self.hash().unwrap_or_else(|| dispatch::auto_source(dim)),
            off: self.off,
        }
    }

    /// The noise of the value grid fills (where the source does not matter: a grid hashes
    /// once per cell), with this seed and hash source.
    #[inline]
    fn points_grid(&self) -> NoisePoints<false> {
        NoisePoints {
            hash: self.fill_hash(),
            off: self.off,
        }
    }

    /// The noise of the fills with a gradient.
    #[inline]
    fn points_d(&self) -> NoisePoints<true> {
        NoisePoints {
            hash: self.fill_hash(),
            off: self.off,
        }
    }
}

macro_rules! noise_fills {
    ($($dim:literal in $b:ident, $g:ident: $noise_d:ident $fill:ident $fill_d:ident $grid:ident
        $grid_d:ident [$($xs:ident),+];)*) => {
        impl ModifiedNoise {$(
            #[doc = concat!("Fills `out[i]` with ", $dim, "D noise at the `i`-th point of the input \
                slices, as [`fill", $dim, "`](crate::fill", $dim, ") does, with this seed and hash source.")]
            ///
            /// # Errors
            ///
            /// [`LengthMismatch`] if the slices differ in length; nothing is written then.
            // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $fill(&self, $($xs: &[f32],)+ out: &mut [f32]) -> Result<(), LengthMismatch> {
                $b::points(concat!("ModifiedNoise::", stringify!($fill)), self.points($dim), [$($xs),+], out, [])
            }

            #[doc = concat!("Fills `out[i]` with ", $dim, "D noise and `grad[k][i]` with its \
                derivative along axis `k` (d/dx first), at the `i`-th point of the input slices: \
                the bits of [`ModifiedNoise::", stringify!($noise_d), "`] at each point, tails included.")]
            ///
            /// # Errors
            ///
            /// [`LengthMismatch`] unless all slices have one length; nothing is written then.
            // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $fill_d(
                &self,
                $($xs: &[f32],)+
                out: &mut [f32],
                grad: [&mut [f32]; $dim],
            ) -> Result<(), LengthMismatch> {
                $b::points(concat!("ModifiedNoise::", stringify!($fill_d)), self.points_d(), [$($xs),+], out, grad)
            }

            #[doc = concat!("Fills `out` with ", $dim, "D noise at every sample of `grid`, as \
                [`fill_grid", $dim, "`](crate::fill_grid", $dim, ") does, with this seed and hash source.")]
            ///
            /// # Errors
            ///
            /// [`GridMismatch`] unless `out.len()` is the number of samples; nothing is
            /// written then.
            // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $grid(&self, grid: &Grid<$dim>, out: &mut [f32]) -> Result<(), GridMismatch> {
                $g::grid_values(concat!("ModifiedNoise::", stringify!($grid)), self.points_grid(), grid, out)
            }

            #[doc = concat!("Fills `out` with ", $dim, "D noise and `grad[k]` with its derivative \
                along axis `k` at every sample of `grid` (layout and coordinates as [`Grid`] documents): \
                the bits of [`ModifiedNoise::", stringify!($noise_d), "`] at each sample's coordinate.")]
            ///
            /// Tiles reproduce the whole grid. Runs on the grid engine of the value grid fills
            /// (the cell coherence of the grid exploited), carrying each corner's gradient
            /// components through the interpolations.
            ///
            /// # Errors
            ///
            /// [`GridMismatch`] unless every output holds one value per sample; nothing is
            /// written then.
            // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $grid_d(
                &self,
                grid: &Grid<$dim>,
                out: &mut [f32],
                grad: [&mut [f32]; $dim],
            ) -> Result<(), GridMismatch> {
                $g::grid_grads(concat!("ModifiedNoise::", stringify!($grid_d)), self.points_d(), grid, out, grad)
            }
        )*}
    };
}

noise_fills! {
    1 in batch1, grid1: noise1_d fill1 fill1_d fill_grid1 fill_grid1_d [xs];
    2 in batch2, grid2: noise2_d fill2 fill2_d fill_grid2 fill_grid2_d [xs, ys];
    3 in batch3, grid3: noise3_d fill3 fill3_d fill_grid3 fill_grid3_d [xs, ys, zs];
    4 in batch4, grid4: noise4_d fill4 fill4_d fill_grid4 fill_grid4_d [xs, ys, zs, ws];
}

macro_rules! fractal_fills {
    ($($dim:literal in $b:ident, $g:ident: $eval_d:ident $fill:ident $fill_d:ident $grid:ident
        $grid_d:ident [$($xs:ident),+];)*) => {
        impl Fractal {$(
            #[doc = concat!("Fills `out[i]` with the fractal at the `i`-th point of the inputs, as [`",
                "fill", stringify!($dim), "`](crate::fill", stringify!($dim), ") does for noise.")]
            ///
            /// # Errors
            ///
            /// [`LengthMismatch`] if the slices differ in length; nothing is written then.
            // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $fill(&self, $($xs: &[f32],)+ out: &mut [f32]) -> Result<(), LengthMismatch> {
                $b::points(concat!("Fractal::", stringify!($fill)), FractalPoints::<false>(self), [$($xs),+], out, [])
            }

            #[doc = concat!("Fills `out[i]` with the fractal and `grad[k][i]` with its derivative along \
                axis `k`, at the `i`-th point of the inputs: the bits of [`Fractal::", stringify!($eval_d), "`].")]
            ///
            /// # Errors
            ///
            /// [`LengthMismatch`] unless all slices have one length; nothing is written then.
            // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $fill_d(
                &self,
                $($xs: &[f32],)+
                out: &mut [f32],
                grad: [&mut [f32]; $dim],
            ) -> Result<(), LengthMismatch> {
                $b::points(concat!("Fractal::", stringify!($fill_d)), FractalPoints::<true>(self), [$($xs),+], out, grad)
            }

            #[doc = concat!("Fills `out` with the fractal at every sample of `grid`, as [`",
                "fill_grid", stringify!($dim), "`](crate::fill_grid", stringify!($dim), ") does for noise. ",
                "Octave `o` samples the noise at the grid coordinate times `freq_o`.")]
            ///
            /// # Errors
            ///
            /// [`GridMismatch`] unless `out.len()` is the number of samples; nothing is
            /// written then.
            // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $grid(&self, grid: &Grid<$dim>, out: &mut [f32]) -> Result<(), GridMismatch> {
                $g::grid_values(concat!("Fractal::", stringify!($grid)), FractalPoints::<false>(self), grid, out)
            }

            #[doc = concat!("Fills `out` with the fractal and `grad[k]` with its derivative along axis \
                `k` at every sample of `grid`: the bits of [`Fractal::", stringify!($eval_d),
                "`] at each sample's coordinate; tiles reproduce the whole grid.")]
            ///
            /// Runs on the grid engine of the value grid fills, one pass over the outputs per
            /// octave (each adds its value and gradient to the sums of the octaves before it).
            ///
            /// # Errors
            ///
            /// [`GridMismatch`] unless every output holds one value per sample; nothing is
            /// written then.
            // Not `#[inline]`: a fill is compiled once, in this crate (see `entry.rs`).
            #[allow(clippy::missing_inline_in_public_items)]
            pub fn $grid_d(
                &self,
                grid: &Grid<$dim>,
                out: &mut [f32],
                grad: [&mut [f32]; $dim],
            ) -> Result<(), GridMismatch> {
                $g::grid_grads(concat!("Fractal::", stringify!($grid_d)), FractalPoints::<true>(self), grid, out, grad)
            }
        )*}
    };
}

fractal_fills! {
    1 in batch1, grid1: eval1_d fill1 fill1_d fill_grid1 fill_grid1_d [xs];
    2 in batch2, grid2: eval2_d fill2 fill2_d fill_grid2 fill_grid2_d [xs, ys];
    3 in batch3, grid3: eval3_d fill3 fill3_d fill_grid3 fill_grid3_d [xs, ys, zs];
    4 in batch4, grid4: eval4_d fill4 fill4_d fill_grid4 fill_grid4_d [xs, ys, zs, ws];
}
