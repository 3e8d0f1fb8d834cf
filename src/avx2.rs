//! Run-time dispatch of the fills to AVX2, for x86-64 builds compiled without it (the
//! default `x86_64-unknown-linux-gnu` target is SSE2 only).
//!
//! `wide` chooses its backend when it is compiled, so a default build's `wide` types are
//! SSE2 code even inside an AVX2 function. This module has its own 8-lane type, [`F8`],
//! written with `core::arch` AVX2 intrinsics. It implements [`Lane`] with exactly the
//! operations `wide`'s AVX2 backend uses (`vroundps` floor, ordered compares with
//! `vblendvps`, `vcvttps2dq`, plain `+ - *`, integer shifts and bit operations), so its bits
//! are those of every other path, and the tests check them on every machine that has AVX2.
//! The generic fills run on it inside `#[target_feature(enable = "avx2")]` entry functions,
//! which are called only after the CPU and the operating system were found to support AVX2.
//!
//! # Safety
//!
//! The intrinsics are `unsafe` to call where AVX2 is not known to be present. The
//! invariant that makes every `unsafe` block here sound: a value of type [`F8`] or [`B8`]
//! exists only while code runs inside one of the `#[target_feature(enable = "avx2")]`
//! functions below. The types are private to this module; outside it they are named only
//! as the associated types of `Dim<N>`'s lane traits, whose only users are these entry
//! functions. The entry functions are private and called only from the `try_*` functions,
//! after [`available`] returned `true`. Loads and stores go through `first_chunk`, so they
//! stay in bounds.

#![allow(unsafe_code)]

use core::arch::x86_64::{
    __m256, __m256i, _CMP_GE_OQ, _CMP_LE_OQ, _CMP_LT_OQ, _mm_cvtsi32_si128, _mm256_add_ps,
    _mm256_and_ps, _mm256_and_si256, _mm256_blendv_ps, _mm256_castps_si256, _mm256_castsi256_ps,
    _mm256_cmp_ps, _mm256_cvttps_epi32, _mm256_div_ps, _mm256_floor_ps, _mm256_loadu_ps,
    _mm256_loadu_si256, _mm256_mul_ps, _mm256_or_si256, _mm256_set1_epi32, _mm256_set1_ps,
    _mm256_sll_epi32, _mm256_srl_epi32, _mm256_storeu_ps, _mm256_storeu_si256, _mm256_sub_ps,
    _mm256_xor_ps,
};
use core::ops::{Add, Div, Mul, Sub};
use core::sync::atomic::{AtomicU8, Ordering};

use crate::fill::{Dim, HashSource, NoiseFields, NoiseFieldsFor};
use crate::fractal::{Fractal, FractalFields, FractalFieldsFor};
use crate::grid::{Grid, GridScratch};
use crate::lane::{Lane, Pair, SIGN};

/// 8 `f32` lanes in one AVX register.
#[derive(Clone, Copy)]
pub(crate) struct F8(__m256);

/// 8 `u32` lanes in one AVX register.
#[derive(Clone, Copy)]
pub(crate) struct B8(__m256i);

impl Add for F8 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        // SAFETY: see the module docs (F8 exists only inside AVX2 functions).
        F8(unsafe { _mm256_add_ps(self.0, o.0) })
    }
}

impl Sub for F8 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        // SAFETY: see the module docs.
        F8(unsafe { _mm256_sub_ps(self.0, o.0) })
    }
}

impl Mul for F8 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        // SAFETY: see the module docs.
        F8(unsafe { _mm256_mul_ps(self.0, o.0) })
    }
}

impl Div for F8 {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        // `vdivps`: IEEE division, correctly rounded, as wide's AVX2 backend.
        // SAFETY: see the module docs.
        F8(unsafe { _mm256_div_ps(self.0, o.0) })
    }
}

#[inline(always)]
fn splat_u(v: u32) -> __m256i {
    // SAFETY: see the module docs; only called from F8's methods.
    unsafe { _mm256_set1_epi32(v as i32) }
}

// SAFETY, for every `unsafe` block in this impl: see the module docs (the receiver or the
// result is an F8/B8, so the code runs inside an AVX2 function); pointer loads and stores
// use arrays of exactly 8 elements.
impl Lane for F8 {
    type Bits = B8;

    #[inline(always)]
    fn splat(v: f32) -> Self {
        F8(unsafe { _mm256_set1_ps(v) })
    }
    #[inline(always)]
    fn floor(self) -> Self {
        F8(unsafe { _mm256_floor_ps(self.0) })
    }
    #[inline(always)]
    fn select_lt(a: Self, b: Self, t: Self, f: Self) -> Self {
        F8(unsafe { _mm256_blendv_ps(f.0, t.0, _mm256_cmp_ps::<_CMP_LT_OQ>(a.0, b.0)) })
    }
    #[inline(always)]
    fn select_le(a: Self, b: Self, t: Self, f: Self) -> Self {
        F8(unsafe { _mm256_blendv_ps(f.0, t.0, _mm256_cmp_ps::<_CMP_LE_OQ>(a.0, b.0)) })
    }
    #[inline(always)]
    fn select_ge(a: Self, b: Self, t: Self, f: Self) -> Self {
        F8(unsafe { _mm256_blendv_ps(f.0, t.0, _mm256_cmp_ps::<_CMP_GE_OQ>(a.0, b.0)) })
    }
    #[inline(always)]
    fn to_bits(self) -> B8 {
        B8(unsafe { _mm256_castps_si256(self.0) })
    }
    #[inline(always)]
    fn flip(self, sign: B8) -> Self {
        F8(unsafe { _mm256_xor_ps(self.0, _mm256_castsi256_ps(sign.0)) })
    }
    #[inline(always)]
    fn bit_to_sign(b: B8, bit: u32) -> B8 {
        let count = (31 - bit) as i32;
        B8(unsafe {
            _mm256_and_si256(
                _mm256_sll_epi32(b.0, _mm_cvtsi32_si128(count)),
                splat_u(SIGN),
            )
        })
    }
    #[inline(always)]
    fn field_to_f32(b: B8, shift: u32, mask: u32) -> Self {
        // A value v < 2^23 ORed into the mantissa of 2^23 is the float 2^23 + v.
        const TWO23: f32 = 8_388_608.0;
        unsafe {
            let v = _mm256_and_si256(
                _mm256_srl_epi32(b.0, _mm_cvtsi32_si128(shift as i32)),
                splat_u(mask),
            );
            let f = _mm256_castsi256_ps(_mm256_or_si256(v, splat_u(TWO23.to_bits())));
            F8(_mm256_sub_ps(f, _mm256_set1_ps(TWO23)))
        }
    }
    #[inline(always)]
    fn gather(self, table: &[u16]) -> B8 {
        let mut idx = [0i32; 8];
        unsafe { _mm256_storeu_si256(idx.as_mut_ptr().cast(), _mm256_cvttps_epi32(self.0)) };
        // As in the `wide` lanes: a negative index would be huge and fail the bounds check;
        // the kernel passes only indices in range (tested exhaustively).
        let e = idx.map(|i| u32::from(table[i as usize]));
        B8(unsafe { _mm256_loadu_si256(e.as_ptr().cast()) })
    }
    const LANES: usize = 8;
    #[inline(always)]
    fn load(s: &[f32]) -> Self {
        match s.first_chunk::<8>() {
            Some(a) => F8(unsafe { _mm256_loadu_ps(a.as_ptr()) }),
            None => Self::splat(0.0),
        }
    }
    #[inline(always)]
    fn store(self, out: &mut [f32]) {
        if let Some(o) = out.first_chunk_mut::<8>() {
            unsafe { _mm256_storeu_ps(o.as_mut_ptr(), self.0) }
        }
    }
    #[inline(always)]
    fn load_bits(s: &[u32]) -> B8 {
        match s.first_chunk::<8>() {
            Some(a) => B8(unsafe { _mm256_loadu_si256(a.as_ptr().cast()) }),
            None => B8(splat_u(0)),
        }
    }
    #[inline(always)]
    fn store_bits(b: B8, out: &mut [u32]) {
        if let Some(o) = out.first_chunk_mut::<8>() {
            unsafe { _mm256_storeu_si256(o.as_mut_ptr().cast(), b.0) }
        }
    }
    #[inline(always)]
    fn from_bits(b: B8) -> Self {
        F8(unsafe { _mm256_castsi256_ps(b.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F8(unsafe { _mm256_and_ps(self.0, _mm256_castsi256_ps(splat_u(!SIGN))) })
    }
}

/// The batch lanes on the AVX2 path, as on a `-C target-cpu=x86-64-v3` build: four
/// vectors side by side in 1D and 2D, two in 3D and 4D (see `fill::BatchLanes`).
pub(crate) trait Avx2Lanes {
    /// The lanes of the value fills.
    type L: Lane;
    /// The lanes of the fills with a gradient (see `fill::BatchLanes`).
    type D: Lane;
}

/// The AVX2 lanes of a fill without (`false`) or with (`true`) a gradient.
pub(crate) trait Avx2Pick<const D: bool> {
    type L: Lane;
}
impl<const N: usize> Avx2Pick<false> for Dim<N>
where
    Dim<N>: Avx2Lanes,
{
    type L = <Dim<N> as Avx2Lanes>::L;
}
impl<const N: usize> Avx2Pick<true> for Dim<N>
where
    Dim<N>: Avx2Lanes,
{
    type L = <Dim<N> as Avx2Lanes>::D;
}

impl Avx2Lanes for Dim<1> {
    type L = Pair<Pair<F8>>;
    type D = Pair<Pair<F8>>;
}
impl Avx2Lanes for Dim<2> {
    type L = Pair<Pair<F8>>;
    type D = Pair<Pair<F8>>;
}
impl Avx2Lanes for Dim<3> {
    type L = Pair<F8>;
    type D = Pair<F8>;
}
impl Avx2Lanes for Dim<4> {
    type L = Pair<F8>;
    type D = F8;
}

/// 0: not checked yet, 1: no AVX2, 2: AVX2.
static STATE: AtomicU8 = AtomicU8::new(0);

/// Whether this CPU and operating system run AVX2 code (checked once, then cached).
#[inline]
pub(crate) fn available() -> bool {
    match STATE.load(Ordering::Relaxed) {
        1 => false,
        2 => true,
        _ => {
            let yes = detect();
            STATE.store(if yes { 2 } else { 1 }, Ordering::Relaxed);
            yes
        }
    }
}

/// CPUID and XGETBV: the CPU has AVX and AVX2, and the operating system saves the AVX
/// registers (OSXSAVE, and XCR0 with the SSE and AVX state bits).
#[allow(unused_unsafe)] // `__cpuid` is a safe function on newer compilers
fn detect() -> bool {
    use core::arch::x86_64::{__cpuid, __cpuid_count};
    // SAFETY: CPUID exists on every x86-64 CPU.
    let max = unsafe { __cpuid(0) }.eax;
    if max < 7 {
        return false;
    }
    let l1 = unsafe { __cpuid(1) };
    let (osxsave, avx) = (l1.ecx & (1 << 27) != 0, l1.ecx & (1 << 28) != 0);
    if !(osxsave && avx) {
        return false;
    }
    // SAFETY: OSXSAVE is set, so XGETBV is enabled.
    if unsafe { xcr0() } & 0b110 != 0b110 {
        return false;
    }
    unsafe { __cpuid_count(7, 0) }.ebx & (1 << 5) != 0
}

/// XCR0, the register of the state components the operating system saves.
#[target_feature(enable = "xsave")]
unsafe fn xcr0() -> u64 {
    // SAFETY: the caller checked OSXSAVE; the function enables the `xsave` feature.
    unsafe { core::arch::x86_64::_xgetbv(0) }
}

/// Runs `$body` in an AVX2 function if AVX2 is available; `true` if it ran. The body names
/// its lanes through the bounds (`<Dim<N> as Avx2Lanes>::L`).
macro_rules! on_avx2 {
    ($(#[$m:meta])* fn $try:ident / $entry:ident <$(const $g:ident: $gt:ty),*> ($($arg:ident: $t:ty),*)
     where [$($w:tt)*] => $body:expr) => {
        $(#[$m])*
        #[inline]
        pub(crate) fn $try<$(const $g: $gt),*>($($arg: $t),*) -> bool
        where
            $($w)*
        {
            if !available() {
                return false;
            }
            // SAFETY: `available()` found AVX2 on this CPU and operating system.
            unsafe { $entry::<$($g),*>($($arg),*) };
            true
        }

        #[target_feature(enable = "avx2")]
        fn $entry<$(const $g: $gt),*>($($arg: $t),*)
        where
            $($w)*
        {
            $body
        }
    };
}

on_avx2! {
    /// The batch fill of `noise` (with `D`, and its gradient) on AVX2.
    fn try_noise_points / noise_points_avx2<const N: usize, const G: usize, const D: bool>(
        hash: HashSource, off: [u32; 4], inputs: [&[f32]; N], out: &mut [f32], grads: &mut [&mut [f32]; G])
        where [Dim<N>: Avx2Pick<D>, NoiseFields<D>: NoiseFieldsFor<N, G>]
    => crate::fill::noise_points::<<Dim<N> as Avx2Pick<D>>::L, N, G, D>(hash, off, inputs, out, grads)
}

on_avx2! {
    /// The batch fill of a fractal (with `D`, and its gradient) on AVX2.
    fn try_fractal_points / fractal_points_avx2<const N: usize, const G: usize, const D: bool>(
        f: &Fractal, inputs: [&[f32]; N], out: &mut [f32], grads: &mut [&mut [f32]; G])
        where [Dim<N>: Avx2Pick<D>, FractalFields<D>: FractalFieldsFor<N, G>]
    => crate::fractal::fractal_points::<<Dim<N> as Avx2Pick<D>>::L, N, G, D>(f, inputs, out, grads)
}

on_avx2! {
    /// The grid fill of a fractal with its gradient on AVX2 (the batch lanes, row by row).
    fn try_fractal_grid_d / fractal_grid_d_avx2<const N: usize>(
        f: &Fractal, grid: &Grid<N>, out: &mut [f32], grads: &mut [&mut [f32]; N])
        where [Dim<N>: Avx2Lanes, FractalFields<true>: FractalFieldsFor<N, N>]
    => crate::fractal::fractal_grid_d::<<Dim<N> as Avx2Lanes>::D, N>(f, grid, out, grads)
}

/// The grid lanes on the AVX2 path: one `F8`, as on an x86-64-v3 build.
pub(crate) trait Avx2Grid: GridScratch {
    type L: Lane;
}

impl<const N: usize> Avx2Grid for Dim<N>
where
    Dim<N>: GridScratch,
{
    type L = F8;
}

on_avx2! {
    /// The grid fill of `noise` on AVX2.
    fn try_noise_grid / noise_grid_avx2<const N: usize>(hash: HashSource, off: [u32; 4], grid: &Grid<N>, out: &mut [f32])
        where [Dim<N>: Avx2Grid]
    => crate::grid::noise_grid::<<Dim<N> as Avx2Grid>::L, N>(hash, off, grid, out)
}

on_avx2! {
    /// The grid fill with derivatives on AVX2 (the batch lanes, row by row).
    fn try_noise_grid_d / noise_grid_d_avx2<const N: usize>(
        hash: HashSource, off: [u32; 4], grid: &Grid<N>, out: &mut [f32], grads: &mut [&mut [f32]; N])
        where [Dim<N>: Avx2Lanes, NoiseFields<true>: NoiseFieldsFor<N, N>]
    => crate::grid::noise_grid_d::<<Dim<N> as Avx2Lanes>::D, N>(hash, off, grid, out, grads)
}

on_avx2! {
    /// The grid fill of a fractal on AVX2.
    fn try_fractal_grid / fractal_grid_avx2<const N: usize>(f: &Fractal, grid: &Grid<N>, out: &mut [f32])
        where [Dim<N>: Avx2Grid, FractalFields<false>: FractalFieldsFor<N, 0>]
    => crate::fractal::fractal_grid::<<Dim<N> as Avx2Grid>::L, N>(f, grid, out)
}

#[cfg(test)]
mod tests {
    extern crate std;

    /// The detection agrees with the standard library's.
    #[test]
    fn detection_matches_std() {
        assert_eq!(super::available(), std::is_x86_feature_detected!("avx2"));
    }
}
