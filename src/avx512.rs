//! AVX-512 lanes for the run-time dispatch of x86-64 builds compiled without AVX-512 (the
//! default target, and `x86-64-v3`): the lane type and the one
//! `#[target_feature(enable = "avx512f")]` entry point that runs any fill ([`Job`]) on
//! them. The dispatch layer (`dispatch.rs`) decides when.
//!
//! [`F16`] implements [`Lane`] with AVX-512F intrinsics, each the 16-lane form of the
//! operation the AVX2 lanes (`avx2.rs`) use: `vrndscaleps` with round-down for floor (the
//! IEEE floor, as `vroundps`), ordered compares into a mask register and a masked blend
//! for `select`, `vcvttps2dq`, plain `+ - * /`, integer shifts and bit operations. So its
//! bits are those of every other path; the tests check them on every machine that has
//! AVX-512F.
//!
//! # Safety
//!
//! The intrinsics are `unsafe` to call where AVX-512F is not known to be present. The
//! invariant that makes every `unsafe` block here sound: a value of type [`F16`] or
//! [`B16`] exists only while code runs inside [`entry`], the
//! `#[target_feature(enable = "avx512f")]` function below. The types are private to this
//! module; outside it they are named only as the lanes of the [`Avx512`] instruction set,
//! and a [`Job`] on those lanes runs only through `Dispatched::try_run`, which calls [`entry`] after
//! `cpu::avx512f()` returned `true`. Loads and stores go through `first_chunk`, so they
//! stay in bounds.

#![allow(unsafe_code)]

use core::arch::x86_64::{
    __m512, __m512i, _CMP_GE_OQ, _CMP_LE_OQ, _CMP_LT_OQ, _MM_FROUND_NO_EXC,
    _MM_FROUND_TO_NEG_INF, _mm_cvtsi32_si128, _mm512_add_ps, _mm512_and_si512,
    _mm512_castps_si512, _mm512_castsi512_ps, _mm512_cmp_ps_mask, _mm512_cvttps_epi32,
    _mm512_div_ps, _mm512_loadu_epi32, _mm512_loadu_ps, _mm512_mask_blend_ps, _mm512_mul_ps,
    _mm512_or_si512, _mm512_roundscale_ps, _mm512_set1_epi32, _mm512_set1_ps, _mm512_sll_epi32,
    _mm512_srl_epi32, _mm512_storeu_epi32, _mm512_storeu_ps, _mm512_sub_ps, _mm512_xor_si512,
};
use core::ops::{Add, Div, Mul, Sub};

use crate::lane::{Dispatched, Isa, Job, Lane, Pair, SIGN};

/// 16 `f32` lanes in one AVX-512 register.
#[derive(Clone, Copy)]
pub(crate) struct F16(__m512);

/// 16 `u32` lanes in one AVX-512 register.
#[derive(Clone, Copy)]
pub(crate) struct B16(__m512i);

/// `F16` from a binary intrinsic.
macro_rules! binop {
    ($tr:ident, $f:ident, $intr:ident) => {
        impl $tr for F16 {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                // SAFETY: see the module docs (F16 exists only inside the AVX-512 entry).
                // `vdivps` is IEEE division, correctly rounded, as on every other path.
                F16(unsafe { $intr(self.0, o.0) })
            }
        }
    };
}
binop!(Add, add, _mm512_add_ps);
binop!(Sub, sub, _mm512_sub_ps);
binop!(Mul, mul, _mm512_mul_ps);
binop!(Div, div, _mm512_div_ps);

#[inline(always)]
fn splat_u(v: u32) -> __m512i {
    // SAFETY: see the module docs; only called from F16's methods.
    unsafe { _mm512_set1_epi32(v as i32) }
}

// SAFETY, for every `unsafe` block in this impl: see the module docs (the receiver or the
// result is an F16/B16, so the code runs inside the AVX-512 entry); pointer loads and
// stores use arrays of exactly 16 elements.
impl Lane for F16 {
    type Bits = B16;

    #[inline(always)]
    fn splat(v: f32) -> Self {
        F16(unsafe { _mm512_set1_ps(v) })
    }
    #[inline(always)]
    fn floor(self) -> Self {
        const DOWN: i32 = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;
        F16(unsafe { _mm512_roundscale_ps::<DOWN>(self.0) })
    }
    #[inline(always)]
    fn select_lt(a: Self, b: Self, t: Self, f: Self) -> Self {
        F16(unsafe { _mm512_mask_blend_ps(_mm512_cmp_ps_mask::<_CMP_LT_OQ>(a.0, b.0), f.0, t.0) })
    }
    #[inline(always)]
    fn select_le(a: Self, b: Self, t: Self, f: Self) -> Self {
        F16(unsafe { _mm512_mask_blend_ps(_mm512_cmp_ps_mask::<_CMP_LE_OQ>(a.0, b.0), f.0, t.0) })
    }
    #[inline(always)]
    fn select_ge(a: Self, b: Self, t: Self, f: Self) -> Self {
        F16(unsafe { _mm512_mask_blend_ps(_mm512_cmp_ps_mask::<_CMP_GE_OQ>(a.0, b.0), f.0, t.0) })
    }
    #[inline(always)]
    fn to_bits(self) -> B16 {
        B16(unsafe { _mm512_castps_si512(self.0) })
    }
    #[inline(always)]
    fn flip(self, sign: B16) -> Self {
        F16(unsafe { _mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(self.0), sign.0)) })
    }
    #[inline(always)]
    fn bit_to_sign(b: B16, bit: u32) -> B16 {
        let count = (31 - bit) as i32;
        B16(unsafe {
            _mm512_and_si512(
                _mm512_sll_epi32(b.0, _mm_cvtsi32_si128(count)),
                splat_u(SIGN),
            )
        })
    }
    #[inline(always)]
    fn field_to_f32(b: B16, shift: u32, mask: u32) -> Self {
        // A value v < 2^23 ORed into the mantissa of 2^23 is the float 2^23 + v.
        const TWO23: f32 = 8_388_608.0;
        unsafe {
            let v = _mm512_and_si512(
                _mm512_srl_epi32(b.0, _mm_cvtsi32_si128(shift as i32)),
                splat_u(mask),
            );
            let f = _mm512_castsi512_ps(_mm512_or_si512(v, splat_u(TWO23.to_bits())));
            F16(_mm512_sub_ps(f, _mm512_set1_ps(TWO23)))
        }
    }
    #[inline(always)]
    fn gather(self, table: &[u16]) -> B16 {
        let mut idx = [0i32; 16];
        unsafe { _mm512_storeu_epi32(idx.as_mut_ptr(), _mm512_cvttps_epi32(self.0)) };
        // As in the other lanes: a negative index would be huge and fail the bounds check;
        // the kernel passes only indices in range (tested exhaustively).
        let e = idx.map(|i| u32::from(table[i as usize]) as i32);
        B16(unsafe { _mm512_loadu_epi32(e.as_ptr()) })
    }
    const LANES: usize = 16;
    #[inline(always)]
    fn load(s: &[f32]) -> Self {
        match s.first_chunk::<16>() {
            Some(a) => F16(unsafe { _mm512_loadu_ps(a.as_ptr()) }),
            None => Self::splat(0.0),
        }
    }
    #[inline(always)]
    fn store(self, out: &mut [f32]) {
        if let Some(o) = out.first_chunk_mut::<16>() {
            unsafe { _mm512_storeu_ps(o.as_mut_ptr(), self.0) }
        }
    }
    #[inline(always)]
    fn load_bits(s: &[u32]) -> B16 {
        match s.first_chunk::<16>() {
            Some(a) => B16(unsafe { _mm512_loadu_epi32(a.as_ptr().cast()) }),
            None => B16(splat_u(0)),
        }
    }
    #[inline(always)]
    fn store_bits(b: B16, out: &mut [u32]) {
        if let Some(o) = out.first_chunk_mut::<16>() {
            unsafe { _mm512_storeu_epi32(o.as_mut_ptr().cast(), b.0) }
        }
    }
    #[inline(always)]
    fn from_bits(b: B16) -> Self {
        F16(unsafe { _mm512_castsi512_ps(b.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F16(unsafe { _mm512_castsi512_ps(_mm512_and_si512(_mm512_castps_si512(self.0), splat_u(!SIGN))) })
    }
}

/// The AVX-512 instruction set: its lanes are those of a `-C target-cpu=x86-64-v4` build
/// (two vectors side by side in the batch fills, one for the 4D fills with a gradient and
/// for the grids; see the native choice in `dispatch.rs`).
pub(crate) enum Avx512 {}

impl Isa for Avx512 {
    type V1 = Pair<F16>;
    type V2 = Pair<F16>;
    type V3 = Pair<F16>;
    type V4 = Pair<F16>;
    type D1 = Pair<F16>;
    type D2 = Pair<F16>;
    type D3 = Pair<F16>;
    type D4 = F16;
    type Grid = F16;
}

impl Dispatched for Avx512 {
    #[inline]
    fn available() -> bool {
        crate::cpu::avx512f()
    }

    #[inline]
    fn try_run<J: Job<Avx512>>(job: J) -> Option<J> {
        if !Self::available() {
            return Some(job);
        }
        // SAFETY: `cpu::avx512f()` found AVX-512F on this CPU and operating system.
        unsafe { entry(job) };
        None
    }
}

/// The one AVX-512 entry point: the job's generic code, inlined here, compiled for
/// AVX-512F.
#[target_feature(enable = "avx512f")]
fn entry<J: Job<Avx512>>(job: J) {
    job.run();
}
