//! AVX2 lanes for the run-time dispatch of x86-64 builds (the default
//! `x86_64-unknown-linux-gnu` target is SSE2 only; `x86-64-v3` builds use them too, since
//! they hash faster than `wide`'s): the lane type, its two hash domains, and the one
//! `#[target_feature(enable = "avx2")]` entry point that runs any fill ([`Job`]) on them.
//! The dispatch layer (`dispatch.rs`) decides when.
//!
//! `wide` chooses its backend when it is compiled, so a default build's `wide` types are
//! SSE2 code even inside an AVX2 function. This module has its own 8-lane type, [`F8`],
//! written with `core::arch` AVX2 intrinsics. It implements [`Lane`] with exactly the
//! operations `wide`'s AVX2 backend uses (`vroundps` floor, ordered compares with
//! `vblendvps`, `vcvttps2dq`, plain `+ - *`, integer shifts and bit operations), and two of
//! its own where they give the default's bits for the kernel's operands: the lattice clamp
//! by `vminps`/`vmaxps` (a NaN takes the upper bound, as the default's compare; the bounds
//! are nonzero, so no sign of zero is chosen), and the rounding of a quotient below 2^22 by
//! `vroundps` to nearest (the same integer as the default's `1.5 * 2^23` addition). So its
//! bits are those of every other path, and the tests check them on every machine that has
//! AVX2 (the exhaustive sweep runs its fills on every `f32`).
//! One vector hashes in `f32` (the chain of every other path); two side by side hash in the
//! 16 `u16` lanes of one register ([`W16`]), exactly; table reads are `vpgatherdd`.
//!
//! # Safety
//!
//! The intrinsics are `unsafe` to call where AVX2 is not known to be present. The
//! invariant that makes every `unsafe` block here sound: a value of type [`F8`], [`B8`] or
//! [`W16`] exists only while code runs inside [`entry`], the `#[target_feature(enable =
//! "avx2")]` function below. The types are private to this module; outside it they are
//! named only as the lanes of the [`Avx2`] instruction set, and a [`Job`] on those lanes
//! runs only through `Dispatched::try_run`, which calls [`entry`] after `cpu::avx2()`
//! returned `true`. Loads and stores go through `first_chunk`, so they stay in bounds; a
//! gather reads 4 bytes at `table[i]` with `i` clamped to `0..=len-2` in the lane, so it
//! stays inside the table for any lane value.

#![allow(unsafe_code)]

use core::arch::x86_64::{
    __m256, __m256i, _CMP_GE_OQ, _CMP_LE_OQ, _CMP_LT_OQ, _mm_cvtsi32_si128, _mm256_add_ps,
    _mm256_and_ps, _mm256_and_si256, _mm256_blendv_ps, _mm256_castps_si256, _mm256_castsi256_ps,
    _mm256_cmp_ps, _mm256_cvttps_epi32, _mm256_div_ps, _mm256_floor_ps, _mm256_loadu_ps,
    _mm256_loadu_si256, _mm256_mul_ps, _mm256_or_si256, _mm256_set1_epi32, _mm256_set1_ps,
    _mm256_sll_epi32, _mm256_srl_epi32, _mm256_storeu_ps, _mm256_storeu_si256, _mm256_sub_ps,
    _mm256_xor_ps, _mm256_add_epi16, _mm256_cmpgt_epi16, _mm256_packus_epi32, _mm256_mulhi_epu16, _mm256_mullo_epi16, _mm256_packs_epi32,
    _mm256_set1_epi16, _mm256_setzero_si256, _mm256_shuffle_epi8, _mm256_srli_epi16, _mm256_sub_epi16,
    _mm256_unpackhi_epi16, _mm256_unpacklo_epi16, _mm256_i32gather_epi32, _mm256_max_epi32, _mm256_min_epi32,
    _mm256_max_ps, _mm256_min_ps, _mm256_round_ps, _MM_FROUND_NO_EXC, _MM_FROUND_TO_NEAREST_INT,
};
use core::ops::{Add, Div, Mul, Sub};

use crate::lane::{
    Dispatched, FloatHash, HashLanes, INV61, Isa, Job, Lane, MOD61_MUL, MOD61_SHIFT, Pair, ROUND,
    SIGN,
};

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

/// For each bit `k < 4`, the `vpshufb` table of [`F8::hash_bit_to_sign`]: entry `j` (in
/// each 128-bit half) is 0x80 where bit `k` of `j` is set, else 0.
const SIGN_TABLES: [[u8; 32]; 4] = {
    let mut t = [[0u8; 32]; 4];
    let mut k = 0;
    while k < 4 {
        let mut j = 0;
        while j < 32 {
            if ((j & 15) >> k) & 1 == 1 {
                t[k][j] = 0x80;
            }
            j += 1;
        }
        k += 1;
    }
    t
};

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
    type Hash = FloatHash<F8>;
    type PairHash = W16;

    #[inline(always)]
    fn ahead(vectors: usize, dims: usize) -> bool {
        vectors == 2 && dims == 3
    }
    /// The value fills where these lanes hash ahead (3D), and the fills with the gradient
    /// in 3D (7 to 14% faster; not taken in 2D and 4D, not measured faster there;
    /// docs/performance-zen5.md).
    #[inline(always)]
    fn octave_blocks(vectors: usize, dims: usize, grads: bool) -> bool {
        if grads {
            dims == 3
        } else {
            Self::ahead(vectors, dims)
        }
    }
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
    /// `b` as [`W16::sign_bits`] lays it out, the only domain of these lanes that reads
    /// its signs by this: the hash (below 128) in the top byte of each lane, the other
    /// bytes 0.
    #[inline(always)]
    fn hash_bit_to_sign(b: B8, bit: u32) -> B8 {
        // A `vpshufb` lookup of the top byte's low four bits in a table of 0x80 where bit
        // `bit` is set: the other bytes' indices are 0, whose entry is 0, and the top byte
        // has bit 7 clear (which would give 0), so only bit 31 can be set, to bit `bit`.
        let Some(t) = SIGN_TABLES.get(bit as usize) else {
            return Self::bit_to_sign(b, bit + 24);
        };
        // SAFETY: see the module docs; `t` is 32 bytes, the width of the load.
        unsafe {
            let table = _mm256_loadu_si256(t.as_ptr().cast());
            B8(_mm256_shuffle_epi8(table, b.0))
        }
    }
    #[inline(always)]
    fn clamp_nan_high(self, lo: Self, hi: Self) -> Self {
        // `vminps(x, hi)` returns its second operand where either is NaN, so a NaN gives
        // `hi`, as the default's `x <= hi` select; equal operands (the bounds are nonzero)
        // give the same value either way. `vmaxps` then sees no NaN.
        F8(unsafe { _mm256_max_ps(_mm256_min_ps(self.0, hi.0), lo.0) })
    }
    #[inline(always)]
    fn round_small(self) -> Self {
        // `vroundps` to nearest, ties to even: the integer the default's `1.5 * 2^23`
        // addition gives for `|x| < 2^22` (a zero result may be -0 where the default
        // gives +0; see the trait).
        F8(unsafe { _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(self.0) })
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
        // One `vpgatherdd` of 32 bits at `table[i]` (the entry, and the next one masked
        // off). The index is clamped to `0..=len-2`, so the gather stays inside the table
        // for any lane value (also a NaN's); the kernel's indices are below `len - 1`
        // (the tables end with one entry of padding; tested exhaustively).
        let Some(last) = table.len().checked_sub(2) else {
            return B8(splat_u(0));
        };
        unsafe {
            let i = _mm256_min_epi32(
                _mm256_max_epi32(_mm256_cvttps_epi32(self.0), _mm256_setzero_si256()),
                _mm256_set1_epi32(last as i32),
            );
            let g = _mm256_i32gather_epi32::<2>(table.as_ptr().cast::<i32>(), i);
            B8(_mm256_and_si256(g, splat_u(0xFFFF)))
        }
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

/// The hash of two [`F8`] vectors side by side in the 16 `u16` lanes of one register, so
/// that each hash step is one pass of 16-bit integer operations for both: `v*v` (at most
/// 121^2 = 14641, so it fits) and `v*v mod 61` by a multiply-high, a shift, a multiply and
/// a subtraction.
///
/// The lanes are in `vpackssdw`'s order (per 128-bit half: four lanes of the first vector,
/// then four of the second); `bits` undoes exactly that order by unpacking each half with
/// zeros, so no lane crosses a half.
#[derive(Clone, Copy)]
pub(crate) struct W16(__m256i);

impl HashLanes<Pair<F8>> for W16 {
    /// The index before the Euclidean fix-up, as [`Int16Hash`](crate::lane::Int16Hash):
    /// `v = i + o + h` in `-61..=121` as a 16-bit two's complement, whose `vpmullw` square
    /// is `v^2 <= 14641` exactly.
    const SIGNED_INDEX: bool = true;
    /// The signs by `vpshufb` ([`F8::hash_bit_to_sign`], from [`sign_bits`](Self::sign_bits)):
    /// `fill3` 30.4 -> 29.4 and `fill4` 65.5 -> 63.0 instructions per sample (`cargo bench
    /// --bench instructions`; then from `bits` and a shift by 24);
    /// one vector's float hash keeps the shifts (there the four tables cost spills:
    /// `fill4_d` 173.6 -> 187.7).
    #[inline(always)]
    fn byte_signs(_dims: usize) -> bool {
        true
    }
    const JOINT: bool = true;

    #[inline(always)]
    fn index(i: Pair<F8>) -> Self {
        // SAFETY: see the module docs (F8 values exist only inside the AVX2 entry). The
        // indices are integers in -61..=60, so the conversion is exact and the signed
        // saturating pack keeps them.
        W16(unsafe { _mm256_packs_epi32(_mm256_cvttps_epi32(i.0.0), _mm256_cvttps_epi32(i.1.0)) })
    }
    #[inline(always)]
    fn zero() -> Self {
        W16(unsafe { _mm256_setzero_si256() })
    }
    #[inline(always)]
    fn step(i: Self, o: u32, h: Self) -> Self {
        // SAFETY: see the module docs (W16 values exist only inside the AVX2 entry).
        W16(unsafe { step16(i.0, o, h.0) })
    }
    /// In 2D, the kernel's signed index `r = l - 61q` (`kernel::axis_r`) in 16-bit
    /// wrapping arithmetic, as [`Int16Hash::index_at`](crate::lane::Int16Hash) computes it:
    /// from the integer floor (`vcvttps2dq` of the clamped floor, exact) and the low 16
    /// bits of the quotient's rounding sum `l/61 + 1.5 * 2^23` (the integer that
    /// `axis_r`'s `vroundps` gives; `1.5 * 2^23` has none of its bits there), then packed as
    /// [`index`](HashLanes::index) packs. So the same index, with no float operation after
    /// the quotient: the float route has three there (`l - 61q` by a multiplication and a
    /// subtraction, then the conversion), the integer one a 16-bit multiply, a subtraction
    /// and a mask, with the floor's conversion beside them. A seed's offset as
    /// `kernel::shift` adds it (61 off from 33 up). In 3D and 4D the float route: the
    /// integer one ran slower there (`cd compare && COMPARE_FILTER=scat COMPARE_IMPL="AVX2
    /// cap" cargo bench --bench compare`, x86-64-v3, Zen 3, docs/performance-zen3.md).
    #[inline(always)]
    fn index_at(i: Pair<F8>, x: Pair<F8>, o: Option<u32>, dims: usize) -> Self {
        if dims != 2 {
            return Self::index(i);
        }
        // The low 16 bits of `r` in each dword, the others 0.
        #[inline(always)]
        fn low(x: F8) -> __m256i {
            // (The floor and clamp of `axis_r`, so computed once.)
            let l = x.fraction_and_floor().1;
            // SAFETY: see the module docs. `l` is an integer within +-2^24, so its
            // conversion is exact; `|l / 61| < 2^22`, so the sum rounds it to an integer.
            unsafe {
                let q = _mm256_add_ps(
                    _mm256_mul_ps(l.0, _mm256_set1_ps(INV61)),
                    _mm256_set1_ps(ROUND),
                );
                let r = _mm256_sub_epi16(
                    _mm256_cvttps_epi32(l.0),
                    _mm256_mullo_epi16(_mm256_castps_si256(q), _mm256_set1_epi16(61)),
                );
                _mm256_and_si256(r, _mm256_set1_epi32(0xFFFF))
            }
        }
        // SAFETY: see the module docs. Each dword is below 2^16, which the unsigned
        // saturating pack keeps.
        let r = unsafe { _mm256_packus_epi32(low(x.0), low(x.1)) };
        W16(match o {
            // `r + o` in -33..=92 (`o <= 60`).
            // SAFETY: see the module docs.
            Some(o) => unsafe {
                let v = _mm256_add_epi16(r, _mm256_set1_epi16(o as i16));
                let wrap = _mm256_and_si256(
                    _mm256_cmpgt_epi16(v, _mm256_set1_epi16(32)),
                    _mm256_set1_epi16(61),
                );
                _mm256_sub_epi16(v, wrap)
            },
            None => r,
        })
    }
    /// `v*v` reduced only by `64 = 3 (mod 61)`, as
    /// [`Int16Hash::first`](crate::lane::Int16Hash): `vv - 61 (vv >> 6)`, a shift, a
    /// multiply and a subtraction, where the exact step has a multiply-high before them.
    /// For `|v| = |i + o| <= 33` (the kernel's indices, `-33..=32`) `vv <= 1089` and the
    /// result is at most 114, so the next step's `v` lies in `-33..=147`, whose square is
    /// exact in 16 bits, where [`MOD61_MUL`]'s reduction is exact.
    #[inline(always)]
    fn first(i: Self, o: u32) -> Self {
        // SAFETY: see the module docs (W16 values exist only inside the AVX2 entry).
        unsafe {
            let v = _mm256_add_epi16(i.0, _mm256_set1_epi16(o as i16));
            let vv = _mm256_mullo_epi16(v, v);
            let t = _mm256_srli_epi16::<6>(vv);
            W16(_mm256_sub_epi16(vv, _mm256_mullo_epi16(t, _mm256_set1_epi16(61))))
        }
    }
    #[inline(always)]
    fn bits(self) -> (B8, B8) {
        unsafe {
            let zero = _mm256_setzero_si256();
            (B8(_mm256_unpacklo_epi16(self.0, zero)), B8(_mm256_unpackhi_epi16(self.0, zero)))
        }
    }
    /// The lanes of [`bits`](HashLanes::bits), each hash (below 128, so its low byte)
    /// moved to the lane's top byte and the other bytes 0, as [`F8::hash_bit_to_sign`]
    /// reads it: one `vpshufb` per vector, where `bits` and the shift left by 24 the
    /// lookup needs are two.
    #[inline(always)]
    fn sign_bits(self) -> (B8, B8) {
        // SAFETY: see the module docs; each table is 32 bytes, the width of the load.
        unsafe {
            let [lo, hi] = &SIGN_BYTES;
            (
                B8(_mm256_shuffle_epi8(self.0, _mm256_loadu_si256(lo.as_ptr().cast()))),
                B8(_mm256_shuffle_epi8(self.0, _mm256_loadu_si256(hi.as_ptr().cast()))),
            )
        }
    }
}

/// The `vpshufb` controls of [`W16::sign_bits`], for the first vector's lanes and the
/// second's: in each 128-bit half, byte 3 of dword `d` takes the low byte of 16-bit lane
/// `d` (the first vector, `vpackssdw`'s order: [`W16`]) or `d + 4` (the second), and the
/// other bytes take 0 (control bit 7 set).
const SIGN_BYTES: [[u8; 32]; 2] = {
    let mut t = [[0x80u8; 32]; 2];
    let mut v = 0;
    while v < 2 {
        let mut half = 0;
        while half < 2 {
            let mut d = 0;
            while d < 4 {
                t[v][16 * half + 4 * d + 3] = (2 * (d + 4 * v)) as u8;
                d += 1;
            }
            half += 1;
        }
        v += 1;
    }
    t
};

/// One hash step `P(i + o + h)` on 16 `u16` lanes of a 256-bit register: `v*v` by a 16-bit
/// multiply, `mod 61` by [`MOD61_MUL`]'s multiply-high, a shift, a multiply and a
/// subtraction. [`W16`]'s step, and that of AVX-512BW's one-vector hash (`avx512::Y16`).
///
/// # Safety
///
/// The CPU must have AVX2: callers run inside the AVX2 entry, or inside the AVX-512BW
/// entry, whose `avx512f` implies `avx2`.
#[inline(always)]
pub(crate) unsafe fn step16(i: __m256i, o: u32, h: __m256i) -> __m256i {
    // SAFETY: the caller's (AVX2 is present).
    unsafe {
        let v = _mm256_add_epi16(_mm256_add_epi16(i, _mm256_set1_epi16(o as i16)), h);
        let vv = _mm256_mullo_epi16(v, v);
        let q = _mm256_srli_epi16::<{ MOD61_SHIFT as i32 }>(_mm256_mulhi_epu16(
            vv,
            _mm256_set1_epi16(MOD61_MUL as i16),
        ));
        _mm256_sub_epi16(vv, _mm256_mullo_epi16(q, _mm256_set1_epi16(61)))
    }
}

/// The AVX2 instruction set: its lanes are those of a `-C target-cpu=x86-64-v3` build
/// (four vectors side by side in 1D and 2D, two in 3D and 4D, one for the 4D fills with a
/// gradient and for the grids; see the native choice in `dispatch.rs`).
pub(crate) enum Avx2 {}

impl Isa for Avx2 {
    type V1 = Pair<Pair<F8>>;
    type V2 = Pair<Pair<F8>>;
    type V3 = Pair<F8>;
    type V4 = Pair<F8>;
    type D1 = Pair<Pair<F8>>;
    type D2 = Pair<Pair<F8>>;
    type D3 = Pair<F8>;
    type D4 = F8;
    type Grid = F8;
    type W1 = Self::V1;
    type W2 = Self::V2;
    type W3 = Self::V3;
}

impl Dispatched for Avx2 {
    #[inline]
    fn available() -> bool {
        crate::cpu::avx2()
    }

    #[inline]
    fn try_run<J: Job<Avx2>>(job: J) -> Option<J> {
        if !Self::available() {
            return Some(job);
        }
        // SAFETY: `cpu::avx2()` found AVX2 on this CPU and operating system.
        unsafe { entry(job) };
        None
    }
}

/// The one AVX2 entry point: the job's generic code, inlined here, compiled for AVX2.
#[target_feature(enable = "avx2")]
fn entry<J: Job<Avx2>>(job: J) {
    job.run();
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::{Avx2, F8, W16};
    use crate::lane::{Dispatched, HashLanes, Job, Lane, Pair, hash_check};
    use std::vec::Vec;

    /// [`hash_check::run`] inside the AVX2 entry: one vector (the float hash) and two side
    /// by side (the 16-bit hash).
    struct Steps<'a>(&'a mut [Vec<u32>; 2]);

    impl Job<Avx2> for Steps<'_> {
        #[inline(always)]
        fn run(self) {
            hash_check::run::<F8>(&mut self.0[0]);
            hash_check::run::<Pair<F8>>(&mut self.0[1]);
        }
    }

    /// Where the CPU lacks AVX2: fails if `MNOISE_REQUIRE_DISPATCH` names AVX2 or better
    /// (CI on such a CPU), else says that `what` was not tested.
    fn not_run(what: &str) {
        let need = std::env::var("MNOISE_REQUIRE_DISPATCH").unwrap_or_default();
        assert!(need.is_empty() || need == "build", "AVX2 required but this CPU does not run it");
        std::eprintln!("no AVX2 on this CPU: {what} not tested");
    }

    /// [`F8::hash_bit_to_sign`] of [`W16::sign_bits`] against the shifts of `bit_to_sign` of
    /// [`W16::bits`], inside the AVX2 entry: every hash below 128 in every lane of both
    /// vectors, bits 0 to 3.
    struct Signs<'a>(&'a mut Vec<(u32, u32, u32, u32)>);

    impl Job<Avx2> for Signs<'_> {
        #[inline(always)]
        fn run(self) {
            for base in 0..128u32 {
                // Lane `k` holds `(base + 7k) % 128`, so every lane sees every value.
                let v: [f32; 16] = core::array::from_fn(|k| ((base + 7 * k as u32) % 128) as f32);
                let w = W16::index(Pair(F8::load(&v[..8]), F8::load(&v[8..])));
                let (bits, signs) = (w.bits(), w.sign_bits());
                for bit in 0..4 {
                    for (half, (b, s)) in [(bits.0, signs.0), (bits.1, signs.1)].into_iter().enumerate() {
                        let (mut got, mut want) = ([0u32; 8], [0u32; 8]);
                        F8::store_bits(F8::hash_bit_to_sign(s, bit), &mut got);
                        F8::store_bits(F8::bit_to_sign(b, bit), &mut want);
                        for k in 0..8 {
                            self.0.push((v[8 * half + k] as u32, bit, got[k], want[k]));
                        }
                    }
                }
            }
        }
    }

    /// [`W16::index_at`] against [`W16::index`] of the kernel's signed index
    /// (`kernel::axis_r`), inside the AVX2 entry, for 2D: each pair `(index, index_at)` of
    /// 16-bit lanes, without a seed's offset and with each of `OFFSETS` (the kernel's own
    /// index then shifted by the test itself).
    struct IndexAt<'a>(&'a [f32], &'a mut Vec<(f32, i16, i16)>);

    const OFFSETS: [u32; 5] = [1, 7, 32, 33, 60];

    impl Job<Avx2> for IndexAt<'_> {
        #[inline(always)]
        fn run(self) {
            for c in self.0.chunks_exact(16) {
                let x = Pair(F8::load(&c[..8]), F8::load(&c[8..]));
                let r = crate::kernel::axis_r(x, 2).1;
                let mut rs = [0f32; 16];
                r.store(&mut rs);
                let lanes = |w: W16| {
                    let (a, b) = w.bits();
                    let mut v = [0u32; 16];
                    F8::store_bits(a, &mut v[..8]);
                    F8::store_bits(b, &mut v[8..]);
                    v.map(|u| u as u16 as i16)
                };
                let want = lanes(W16::index(r));
                let got = lanes(W16::index_at(r, x, None, 2));
                for k in 0..16 {
                    self.1.push((c[k], want[k], got[k]));
                }
                for o in OFFSETS {
                    let got = lanes(W16::index_at(r, x, Some(o), 2));
                    for k in 0..16 {
                        // `kernel::shift` of the signed index: 61 off from 33 up.
                        let v = rs[k] as i16 + o as i16;
                        let want = if v >= 33 { v - 61 } else { v };
                        self.1.push((c[k], want, got[k]));
                    }
                }
            }
        }
    }

    /// The coordinates of [`avx2_index_at_every_kind`]: the kernel's index tests' (with
    /// more neighbours of the multiples of 61, where the quotient's rounding turns), the
    /// non-finite values, padded to whole pairs of vectors.
    fn index_coordinates() -> Vec<f32> {
        let mut c = crate::kernel::test_inputs::index_coordinates(&[-32, -31, -30, -1, 0, 1, 30, 31, 32]);
        c.extend([f32::NAN, f32::INFINITY, f32::NEG_INFINITY]);
        while !c.len().is_multiple_of(16) {
            c.push(0.5);
        }
        c
    }

    /// The 2D index by the integer route equals the kernel's float one on every kind of
    /// coordinate, with and without a seed's offsets (so the 2D fills' bits do not depend
    /// on the route; the conformance tests check them too).
    #[test]
    fn avx2_index_at_every_kind() {
        let c = index_coordinates();
        let mut got = Vec::new();
        if Avx2::try_run(IndexAt(&c, &mut got)).is_some() {
            return not_run("the AVX2 2D index");
        }
        assert_eq!(got.len(), c.len() * (1 + OFFSETS.len()));
        for (c, want, got) in got {
            assert_eq!(got, want, "index_at({c:e})");
            assert!((-33..=32).contains(&got), "index_at({c:e}) = {got}");
        }
    }

    /// [`W16::first`] on every index the kernel gives (`-33..=32`) and both corner
    /// offsets, then [`W16::step`] on every such index and offset after it, inside the AVX2
    /// entry: `(r, o, first, s, o2, step)` for each.
    struct First<'a>(&'a mut Vec<(i32, u32, u32, i32, u32, u32)>);

    impl Job<Avx2> for First<'_> {
        #[inline(always)]
        fn run(self) {
            let splat = |v: i32| W16::index(Pair(F8::splat(v as f32), F8::splat(v as f32)));
            let lane0 = |w: W16| {
                let mut v = [0u32; 8];
                F8::store_bits(w.bits().0, &mut v);
                v[0]
            };
            for r in -33..=32 {
                for o in 0..=1 {
                    let h = W16::first(splat(r), o);
                    for s in -33..=32 {
                        for o2 in 0..=1 {
                            let step = W16::step(splat(s), o2, h);
                            self.0.push((r, o, lane0(h), s, o2, lane0(step)));
                        }
                    }
                }
            }
        }
    }

    /// `first` leaves the reduction to the next step, which gives the reference chain
    /// (the indices mod 61) for every argument; its own result is congruent to `P(r + o)`
    /// and at most 114.
    #[test]
    fn avx2_first_step_every_index() {
        let mut got = Vec::new();
        if Avx2::try_run(First(&mut got)).is_some() {
            return not_run("the AVX2 first chain step");
        }
        assert_eq!(got.len(), 66 * 2 * 66 * 2);
        for (r, o, h, s, o2, step) in got {
            let ph = crate::hash::perm(r.rem_euclid(61) as u32 + o);
            assert!(h <= 114, "first({r}, {o}) = {h}");
            assert_eq!(h % 61, ph, "first({r}, {o})");
            let want = crate::hash::perm(s.rem_euclid(61) as u32 + o2 + ph);
            assert_eq!(step, want, "step({s}, {o2}, first({r}, {o}))");
        }
    }

    #[test]
    fn avx2_hash_bit_to_sign_every_byte() {
        let mut got = Vec::new();
        if Avx2::try_run(Signs(&mut got)).is_some() {
            return not_run("the AVX2 sign lookup");
        }
        assert_eq!(got.len(), 128 * 4 * 16);
        for (v, bit, g, w) in got {
            assert_eq!(g, w, "hash_bit_to_sign of sign_bits({v}), bit {bit}");
            assert_eq!(w, ((v >> bit) & 1) << 31, "bit_to_sign of bits({v}), bit {bit}");
        }
    }

    /// Both AVX2 hash domains give `P(i + o + h)` for every argument, where the CPU has
    /// AVX2; with `MNOISE_REQUIRE_DISPATCH` naming AVX2 or better (CI on such a CPU) it
    /// fails where it cannot run.
    #[test]
    fn avx2_hash_every_argument() {
        let mut got = [Vec::new(), Vec::new()];
        if Avx2::try_run(Steps(&mut got)).is_some() {
            return not_run("the AVX2 hash");
        }
        hash_check::check("F8", 8, &got[0]);
        hash_check::check("Pair<F8>", 16, &got[1]);
        // The 16-bit domain: exactly the integer.
        assert!(got[1].iter().all(|&b| b < 61));
    }
}
