//! [`ModifiedNoise`]: the noise as a small `Copy` value that carries the options (seed,
//! hash source), with one method per dimension for points, lanes, fills and grids.

use crate::fill::HashSource;
use crate::hash::offsets;
use crate::kernel::{self, Compute, Table};
use crate::lane::Lane;

/// The lane types that [`ModifiedNoise`]'s methods take: `f32` (one point),
/// [`wide::f32x4`] and [`wide::f32x8`] (4 or 8 points, lane by lane, with the bits of the
/// scalar evaluation of each lane).
///
/// Sealed: implemented for exactly these three types.
pub trait Lanes: Lane {}

impl Lanes for f32 {}
impl Lanes for wide::f32x4 {}
impl Lanes for wide::f32x8 {}

/// Modified noise with its options: a seed and, optionally, a hash source.
///
/// A small `Copy` value (like noise-rs's `Perlin::new(seed)`): make one, then call the
/// method for the dimension and the shape of the input. `ModifiedNoise::default()` (seed
/// 0, automatic hash source) is the unseeded noise of the free functions
/// ([`noise3`](crate::noise3), [`fill3`](crate::fill3), [`fill_grid3`](crate::fill_grid3),
/// ...), bit for bit.
///
/// ```
/// use mnoise::ModifiedNoise;
/// use mnoise::wide::f32x8;
///
/// let n = ModifiedNoise::new(42);
/// let v: f32 = n.noise3(1.25, -0.5, 7.75);
/// // The same method on 8 lanes: each lane has the scalar bits.
/// let x = f32x8::from([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]);
/// let lanes = n.noise2(x, f32x8::splat(2.5)).to_array();
/// assert_eq!(lanes[3].to_bits(), n.noise2(0.4f32, 2.5).to_bits());
/// // Seed 0 is the unseeded noise.
/// assert_eq!(ModifiedNoise::new(0).noise3(1.25f32, -0.5, 7.75), mnoise::noise3(1.25, -0.5, 7.75));
/// # let _ = v;
/// ```
///
/// # Seeds
///
/// A seed translates the lattice: seed `s` adds the offsets [`offsets`](Self::offsets)
/// (each in `0..61`, from a `lowbias32` mix of `s`) to the lattice indices before they are
/// hashed, and changes nothing else. So a seeded noise is the unseeded noise moved by a
/// whole number of lattice cells on each axis, `n.noise2(x, y) == noise2(x + o0, y + o1)`
/// wherever those sums are exact. There are therefore only 61^N different fields in N
/// dimensions (and every one has the same period-61 content): two seeds look unrelated
/// within a region smaller than the period, but a seed is not a new random function. The
/// slice identities (`noise1(x) == noise2(x, 0)`) hold for a seed only where the dropped
/// axes' offsets are 0. A seed costs one addition and one comparison per axis and point,
/// nothing for seed 0.
///
/// # Hash source
///
/// [`with_hash`](Self::with_hash) fixes where the lattice hash comes from; the values are
/// the same either way. Without it, the point and lane methods compute the hash (as the
/// free functions do), the batch fills of values use the source the free fills use (the
/// faster one per path and dimension, see [`HashSource`]) and the other fills use
/// [`HashSource::default()`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct ModifiedNoise {
    seed: u32,
    hash: Option<HashSource>,
    /// `offsets(seed)`, kept so that no method recomputes it.
    pub(crate) off: [u32; 4],
}

impl ModifiedNoise {
    /// The noise of seed `seed`, with the automatic hash source.
    #[inline]
    #[must_use]
    pub const fn new(seed: u32) -> Self {
        ModifiedNoise {
            seed,
            hash: None,
            off: offsets(seed),
        }
    }

    /// The same noise with another seed.
    #[inline]
    #[must_use]
    pub const fn with_seed(self, seed: u32) -> Self {
        ModifiedNoise {
            seed,
            off: offsets(seed),
            ..self
        }
    }

    /// The same noise with the hash source fixed (no effect on any value).
    #[inline]
    #[must_use]
    pub const fn with_hash(self, hash: HashSource) -> Self {
        ModifiedNoise {
            hash: Some(hash),
            ..self
        }
    }

    /// The seed.
    #[inline]
    #[must_use]
    pub const fn seed(&self) -> u32 {
        self.seed
    }

    /// The hash source fixed by [`with_hash`](Self::with_hash), `None` for automatic.
    #[inline]
    #[must_use]
    pub const fn hash(&self) -> Option<HashSource> {
        self.hash
    }

    /// The seed's lattice offsets on the axes x, y, z, w, each in `0..61`: digit `k` of
    /// `lowbias32(seed)` in base 61. `[0; 4]` for seed 0.
    ///
    /// ```
    /// let n = mnoise::ModifiedNoise::new(7);
    /// let [ox, oy, ..] = n.offsets();
    /// assert_eq!(n.noise2(0.25f32, 0.5), mnoise::noise2(0.25 + ox as f32, 0.5 + oy as f32));
    /// ```
    #[inline]
    #[must_use]
    pub const fn offsets(&self) -> [u32; 4] {
        self.off
    }

    /// The noise of dimension `N` at `p` on lanes `L`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval<L: Lane, const N: usize>(&self, p: [L; N]) -> L {
        let off = kernel::seed_offsets(&self.off);
        match self.hash.unwrap_or(HashSource::Compute) {
            HashSource::Compute => kernel::noise::<L, Compute, N>(p, off),
            HashSource::Table => kernel::noise::<L, Table, N>(p, off),
        }
    }

    /// The noise of dimension `N` and its gradient at `p` on lanes `L`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn eval_d<L: Lane, const N: usize>(&self, p: [L; N]) -> (L, [L; N]) {
        let off = kernel::seed_offsets(&self.off);
        match self.hash.unwrap_or(HashSource::Compute) {
            HashSource::Compute => kernel::noise_d::<L, Compute, N>(p, off),
            HashSource::Table => kernel::noise_d::<L, Table, N>(p, off),
        }
    }

    /// The hash source of the fills.
    #[inline]
    pub(crate) fn fill_hash(&self) -> HashSource {
        self.hash.unwrap_or_default()
    }
}

macro_rules! methods {
    ($($dim:literal: $noise:ident $noise_d:ident $bound:literal [$($x:ident),+];)*) => {
        impl ModifiedNoise {$(
            #[doc = concat!($dim, "D noise at one point (`f32`) or at 4 or 8 points (`f32x4`, `f32x8`).")]
            ///
            #[doc = concat!("`|result| <= ", $bound, "`; NaN if any coordinate is NaN or infinite; \
                period 61 on every axis. With seed 0, the bits of [`", stringify!($noise),
                "`](crate::", stringify!($noise), ").")]
            #[inline]
            #[must_use]
            pub fn $noise<L: Lanes>(&self, $($x: L),+) -> L {
                self.eval::<L, $dim>([$($x),+])
            }

            #[doc = concat!($dim, "D noise and its analytic gradient `(value, [d/dx, ..])` at one \
                point or on 4 or 8 lanes. The value has the bits of [`ModifiedNoise::", stringify!($noise),
                "`]; the gradient is the exact derivative evaluated in binary32 in the contract's order \
                (docs/SPEC.md section 5). NaN in every component if any coordinate is NaN or \
                infinite. With seed 0, the bits of [`", stringify!($noise), "_d`](crate::", stringify!($noise), "_d).")]
            #[inline]
            #[must_use]
            pub fn $noise_d<L: Lanes>(&self, $($x: L),+) -> (L, [L; $dim]) {
                self.eval_d::<L, $dim>([$($x),+])
            }

        )*}
    };
}

methods! {
    1: noise1 noise1_d "0.5" [x];
    2: noise2 noise2_d "1" [x, y];
    3: noise3 noise3_d "1.5" [x, y, z];
    4: noise4 noise4_d "2" [x, y, z, w];
}

/// The `noise` crate's traits (feature `noise`): `ModifiedNoise` as a source in noise-rs's
/// graphs (`Fbm`, `Billow`, `Turbulence`, `PlaneMapBuilder`, ...).
///
/// `get([x, y])` is `f64::from(self.noise2(x as f32, y as f32))`: the coordinates are
/// rounded to the nearest `f32`, the noise is evaluated in `f32` (bit-exact as everywhere
/// in this crate) and widened exactly. The value ranges are those of `noise2..4`
/// (`[-1, 1]`, `[-1.5, 1.5]`, `[-2, 2]`); noise-rs's fractals assume `[-1, 1]` for their
/// scaling. `Seedable` sets the seed (noise-rs's fractals give octave `i` the seed
/// `seed + i`).
#[cfg(feature = "noise")]
mod noise_rs {
    use super::ModifiedNoise;

    impl noise::NoiseFn<f64, 2> for ModifiedNoise {
        #[inline]
        fn get(&self, p: [f64; 2]) -> f64 {
            f64::from(self.noise2(p[0] as f32, p[1] as f32))
        }
    }

    impl noise::NoiseFn<f64, 3> for ModifiedNoise {
        #[inline]
        fn get(&self, p: [f64; 3]) -> f64 {
            f64::from(self.noise3(p[0] as f32, p[1] as f32, p[2] as f32))
        }
    }

    impl noise::NoiseFn<f64, 4> for ModifiedNoise {
        #[inline]
        fn get(&self, p: [f64; 4]) -> f64 {
            f64::from(self.noise4(p[0] as f32, p[1] as f32, p[2] as f32, p[3] as f32))
        }
    }

    impl noise::Seedable for ModifiedNoise {
        #[inline]
        fn set_seed(self, seed: u32) -> Self {
            self.with_seed(seed)
        }

        #[inline]
        fn seed(&self) -> u32 {
            self.seed
        }
    }
}
