//! AVX-512 lanes for the run-time dispatch of x86-64 builds: the lane type, two ways of
//! computing the hash on it, and one entry point per instruction set that runs any fill
//! ([`Job`]) on them. The dispatch layer (`dispatch.rs`) decides when.
//!
//! [`F16`] implements [`Lane`] with AVX-512F intrinsics, each the 16-lane form of the
//! operation the AVX2 lanes (`avx2.rs`) use: `vrndscaleps` with round-down for floor (the
//! IEEE floor, as `vroundps`) and to nearest for the `mod 61` quotient, `vminps` and
//! `vmaxps` for the index clamp (a NaN gives the upper bound, as with `avx2.rs`), ordered
//! compares into a mask register and a masked blend for `select`, `vcvttps2dq`, plain
//! `+ - * /`, integer shifts and bit operations. So its
//! bits are those of every other path; the tests check them on every machine that has
//! AVX-512F. Its marker `K` picks the hash domain:
//!
//! - `F16<Bw>` (instruction set [`Avx512`], for builds without AVX-512F: the default
//!   target and `x86-64-v3`): the hash in 16-bit integer lanes (AVX-512BW), as the AVX2
//!   lanes' two vectors side by side do: one vector's in the 16 `u16` lanes of a 256-bit
//!   register ([`Y16`]), two side by side in the 32 of one 512-bit register ([`W32`]);
//! - `F16<Vbmi>` (instruction set [`Avx512Vbmi`], for builds without VBMI, also
//!   `x86-64-v4`): [`H16`], the hash in `i32` lanes with `P` read from a 128-byte table
//!   held in two registers by one `vpermi2b` per step, the "lookup that needs no memory".
//!   Exact by construction (the table holds `P`), and tested on every argument.
//!
//! # Safety
//!
//! The intrinsics are `unsafe` to call where their features are not known to be present.
//! The invariant that makes every `unsafe` block here sound: a value of type `F16<Bw>`
//! or [`Y16`] or [`W32`] exists only while code runs inside `entry_bw`, the
//! `#[target_feature(enable = "avx512f,avx512bw")]` entry of [`Avx512`] (AVX-512F implies
//! AVX2, which `Y16`'s steps, `avx2::step16`, use), and a value of type `F16<Vbmi>` or [`H16`] only inside
//! `entry_vbmi`, the `#[target_feature(enable = "avx512f,avx512bw,avx512vbmi")]` entry of
//! [`Avx512Vbmi`]; [`B16`] values exist only inside one of the two. `F16`'s own methods use
//! AVX-512F only (present in both entries); the one VBMI intrinsic is in `H16`'s methods,
//! the BW ones in `Y16`'s and `W32`'s (BW is present in both entries).
//! The types are private to this module; outside it they are named only as the lanes of
//! the two instruction sets, and a [`Job`] on those lanes runs only through
//! `Dispatched::try_run`, which calls the entry after `cpu::avx512bw()` (F and BW) or
//! `cpu::avx512vbmi()` (F, BW and VBMI), each of which also checks the operating system's
//! register state, returned `true`. Loads and stores go through `first_chunk` or read the 128-byte
//! table in two 64-byte halves, so they stay in bounds.

#![allow(unsafe_code)]

use core::arch::x86_64::{
    __m512, __m512i, _CMP_GE_OQ, _CMP_LE_OQ, _CMP_LT_OQ, _MM_FROUND_NO_EXC,
    _MM_FROUND_TO_NEAREST_INT, _MM_FROUND_TO_NEG_INF, _mm_cvtsi32_si128, _mm512_add_epi32, _mm512_add_ps, _mm512_i32gather_epi32, _mm512_max_epi32, _mm512_min_epi32, _mm512_permutex2var_epi8, _mm512_and_si512,
    _mm512_castps_si512, _mm512_castsi512_ps, _mm512_cmp_ps_mask, _mm512_cvttps_epi32,
    _mm512_div_ps, _mm512_loadu_epi32, _mm512_loadu_ps, _mm512_mask_blend_ps, _mm512_max_ps, _mm512_min_ps, _mm512_mul_ps,
    _mm512_or_si512, _mm512_roundscale_ps, _mm512_set1_epi32, _mm512_set1_ps, _mm512_sll_epi32,
    _mm512_srl_epi32, _mm512_storeu_epi32, _mm512_storeu_ps, _mm512_sub_ps, _mm512_xor_si512,
};
use core::marker::PhantomData;
use core::sync::atomic::{AtomicU8, Ordering};
use core::ops::{Add, Div, Mul, Sub};

use crate::lane::{Dispatched, HashLanes, Isa, Job, Lane, Pair, SIGN};
dispatch_cfg! {
    avx512: {
        use crate::lane::{MOD61_MUL, MOD61_SHIFT};
        use core::arch::x86_64::{
            __m256i, _mm256_setzero_si256, _mm512_add_epi16,
            _mm512_cvtepi32_epi16, _mm512_cvtepu16_epi32, _mm512_mulhi_epu16, _mm512_mullo_epi16,
            _mm512_packus_epi32, _mm512_set1_epi16, _mm512_setzero_si512, _mm512_srli_epi16,
            _mm512_sub_epi16, _mm512_unpackhi_epi16, _mm512_unpacklo_epi16,
        };
    } else {}
}

/// 16 `f32` lanes in one AVX-512 register.
#[derive(Clone, Copy)]
pub(crate) struct F16<K>(__m512, PhantomData<K>);

/// 16 `u32` lanes in one AVX-512 register.
#[derive(Clone, Copy)]
pub(crate) struct B16(__m512i);

/// How [`F16`] lanes compute the lattice hash: a marker type, one per instruction set.
pub(crate) trait Kind: Copy + 'static {
    /// One vector's hash.
    type Hash: HashLanes<F16<Self>>;
    /// The hash of two vectors side by side.
    type PairHash: HashLanes<Pair<F16<Self>>>;
    /// [`Lane::ahead`] for these lanes.
    #[inline(always)]
    fn ahead(vectors: usize, dims: usize) -> bool {
        let _ = (vectors, dims);
        false
    }
    /// [`Lane::octave_blocks`] for these lanes: by default the value fills where they hash
    /// ahead, and the fills with the gradient in 2D and 3D (faster at 4096 points, level at
    /// 1M; 4D not measured; docs/performance-zen5.md).
    #[inline(always)]
    fn octave_blocks(vectors: usize, dims: usize, grads: bool) -> bool {
        if grads {
            dims == 2 || dims == 3
        } else {
            Self::ahead(vectors, dims)
        }
    }
}

dispatch_cfg! {
    avx512: {
        /// AVX-512F and BW: the hash in 16-bit integer lanes ([`Y16`], [`W32`]).
        #[derive(Clone, Copy)]
        pub(crate) enum Bw {}

        impl Kind for Bw {
            type Hash = Y16;
            type PairHash = W32;
            #[inline(always)]
            fn ahead(vectors: usize, dims: usize) -> bool {
                vectors == 2 && (dims == 2 || dims == 3)
            }
        }
    } else {}
}

/// AVX-512 VBMI: the hash in `i32` lanes, `P` read from a register table ([`H16`]).
#[derive(Clone, Copy)]
pub(crate) enum Vbmi {}

impl Kind for Vbmi {
    type Hash = H16;
    type PairHash = Pair<H16>;
    /// The value fills in 2D, and in 3D with two vectors side by side (with four in 3D
    /// the blocks were slower on 1M points); the fills with the gradient in 2D and 3D, as
    /// [`Kind`]'s default (docs/performance-zen5.md).
    #[inline(always)]
    fn octave_blocks(vectors: usize, dims: usize, grads: bool) -> bool {
        dims == 2 || (dims == 3 && (grads || vectors <= 2))
    }
}

impl<K> F16<K> {
    #[inline(always)]
    fn new(v: __m512) -> Self {
        F16(v, PhantomData)
    }
}

/// `F16` from a binary intrinsic.
macro_rules! binop {
    ($tr:ident, $f:ident, $intr:ident) => {
        impl<K: Kind> $tr for F16<K> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                // SAFETY: see the module docs (F16 exists only inside the AVX-512 entry).
                // `vdivps` is IEEE division, correctly rounded, as on every other path.
                F16::new(unsafe { $intr(self.0, o.0) })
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
impl<K: Kind> Lane for F16<K> {
    type Bits = B16;
    type Hash = K::Hash;
    type PairHash = K::PairHash;
    #[inline(always)]
    fn ahead(vectors: usize, dims: usize) -> bool {
        K::ahead(vectors, dims)
    }
    #[inline(always)]
    fn octave_blocks(vectors: usize, dims: usize, grads: bool) -> bool {
        K::octave_blocks(vectors, dims, grads)
    }

    #[inline(always)]
    fn splat(v: f32) -> Self {
        F16::new(unsafe { _mm512_set1_ps(v) })
    }
    #[inline(always)]
    fn floor(self) -> Self {
        const DOWN: i32 = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;
        F16::new(unsafe { _mm512_roundscale_ps::<DOWN>(self.0) })
    }
    #[inline(always)]
    fn clamp_nan_high(self, lo: Self, hi: Self) -> Self {
        // As in `avx2.rs`: `vminps(x, hi)` returns its second operand where either is NaN,
        // so a NaN gives `hi`, as the default's `x <= hi` select; equal operands (the
        // bounds are nonzero) give the same value either way. `vmaxps` then sees no NaN.
        // Two operations where the default's compares and blends are four.
        F16::new(unsafe { _mm512_max_ps(_mm512_min_ps(self.0, hi.0), lo.0) })
    }
    #[inline(always)]
    fn round_small(self) -> Self {
        // `vrndscaleps` to nearest, ties to even (as `vroundps` in `avx2.rs`): the integer
        // the default's `1.5 * 2^23` addition gives for `|x| < 2^22`, in one operation
        // instead of two (a zero result may be -0 where the default gives +0; see the
        // trait).
        const NEAREST: i32 = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
        F16::new(unsafe { _mm512_roundscale_ps::<NEAREST>(self.0) })
    }
    #[inline(always)]
    fn select_lt(a: Self, b: Self, t: Self, f: Self) -> Self {
        F16::new(unsafe { _mm512_mask_blend_ps(_mm512_cmp_ps_mask::<_CMP_LT_OQ>(a.0, b.0), f.0, t.0) })
    }
    #[inline(always)]
    fn select_le(a: Self, b: Self, t: Self, f: Self) -> Self {
        F16::new(unsafe { _mm512_mask_blend_ps(_mm512_cmp_ps_mask::<_CMP_LE_OQ>(a.0, b.0), f.0, t.0) })
    }
    #[inline(always)]
    fn select_ge(a: Self, b: Self, t: Self, f: Self) -> Self {
        F16::new(unsafe { _mm512_mask_blend_ps(_mm512_cmp_ps_mask::<_CMP_GE_OQ>(a.0, b.0), f.0, t.0) })
    }
    #[inline(always)]
    fn to_bits(self) -> B16 {
        B16(unsafe { _mm512_castps_si512(self.0) })
    }
    #[inline(always)]
    fn flip(self, sign: B16) -> Self {
        F16::new(unsafe { _mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(self.0), sign.0)) })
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
            F16::new(_mm512_sub_ps(f, _mm512_set1_ps(TWO23)))
        }
    }
    #[inline(always)]
    fn gather(self, table: &[u16]) -> B16 {
        // One `vpgatherdd` of 32 bits at `table[i]`, clamped as in `avx2.rs`'s `gather`.
        let Some(last) = table.len().checked_sub(2) else {
            return B16(splat_u(0));
        };
        unsafe {
            let i = _mm512_min_epi32(
                _mm512_max_epi32(_mm512_cvttps_epi32(self.0), splat_u(0)),
                splat_u(last as u32),
            );
            let g = _mm512_i32gather_epi32::<2>(i, table.as_ptr().cast());
            B16(_mm512_and_si512(g, splat_u(0xFFFF)))
        }
    }
    const LANES: usize = 16;
    #[inline(always)]
    fn load(s: &[f32]) -> Self {
        match s.first_chunk::<16>() {
            Some(a) => F16::new(unsafe { _mm512_loadu_ps(a.as_ptr()) }),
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
        F16::new(unsafe { _mm512_castsi512_ps(b.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F16::new(unsafe { _mm512_castsi512_ps(_mm512_and_si512(_mm512_castps_si512(self.0), splat_u(!SIGN))) })
    }
}

/// `P(v)` for `v` in `0..128`, the register table of [`H16`].
static P_BYTES: [u8; 128] = {
    let mut t = [0u8; 128];
    let mut v = 0;
    while v < 128 {
        t[v] = crate::hash::perm(v as u32) as u8;
        v += 1;
    }
    t
};

/// The hash in 16 `i32` lanes, `P` read from a 128-byte table held in two registers
/// (`vpermi2b`, AVX-512 VBMI).
#[derive(Clone, Copy)]
pub(crate) struct H16(__m512i);

impl HashLanes<F16<Vbmi>> for H16 {
    #[inline(always)]
    fn index(i: F16<Vbmi>) -> Self {
        H16(unsafe { _mm512_cvttps_epi32(i.0) })
    }
    #[inline(always)]
    fn zero() -> Self {
        H16(splat_u(0))
    }
    #[inline(always)]
    fn step(i: Self, o: u32, h: Self) -> Self {
        unsafe {
            let v = _mm512_add_epi32(_mm512_add_epi32(i.0, splat_u(o)), h.0);
            let lo = _mm512_loadu_epi32(P_BYTES.as_ptr().cast());
            let hi = _mm512_loadu_epi32(P_BYTES[64..].as_ptr().cast());
            H16(_mm512_permutex2var_epi8(lo, v, hi))
        }
    }
    #[inline(always)]
    fn bits(self) -> B16 {
        B16(self.0)
    }
}

dispatch_cfg! {
    avx512: {
        /// One [`F16`] vector's hash in the 16 `u16` lanes of a 256-bit register, so that
        /// a step is seven short-latency 16-bit operations (as `avx2.rs`'s `W16`): `v*v` (at
        /// most 121^2 = 14641, so it fits) and `v*v mod 61` by a multiply-high, a shift, a
        /// multiply and a subtraction. The lanes are the vector's, in order (`vpmovdw`,
        /// `vpmovzxwd`).
        #[derive(Clone, Copy)]
        pub(crate) struct Y16(__m256i);

        impl HashLanes<F16<Bw>> for Y16 {
            #[inline(always)]
            fn index(i: F16<Bw>) -> Self {
                // SAFETY: see the module docs (F16<Bw> values exist only inside the BW
                // entry). The indices are integers in 0..=60, so both conversions are exact.
                Y16(unsafe { _mm512_cvtepi32_epi16(_mm512_cvttps_epi32(i.0)) })
            }
            #[inline(always)]
            fn zero() -> Self {
                Y16(unsafe { _mm256_setzero_si256() })
            }
            #[inline(always)]
            fn step(i: Self, o: u32, h: Self) -> Self {
                // SAFETY: see the module docs (Y16 values exist only inside the BW entry,
                // whose `avx512f` implies the AVX2 that `step16` needs).
                Y16(unsafe { crate::avx2::step16(i.0, o, h.0) })
            }
            #[inline(always)]
            fn bits(self) -> B16 {
                B16(unsafe { _mm512_cvtepu16_epi32(self.0) })
            }
        }

        /// The hash of two [`F16`] vectors side by side in the 32 `u16` lanes of one
        /// register (AVX-512BW): the steps of [`Y16`] for both at once.
        ///
        /// The lanes are in `vpackusdw`'s order (per 128-bit quarter: four lanes of the
        /// first vector, then four of the second); `bits` undoes exactly that order by
        /// unpacking each quarter with zeros, so no lane crosses a quarter.
        #[derive(Clone, Copy)]
        pub(crate) struct W32(__m512i);

        impl HashLanes<Pair<F16<Bw>>> for W32 {
            #[inline(always)]
            fn index(i: Pair<F16<Bw>>) -> Self {
                // SAFETY: as in `Y16::index`; the unsigned saturating pack keeps 0..=60.
                W32(unsafe {
                    _mm512_packus_epi32(_mm512_cvttps_epi32(i.0.0), _mm512_cvttps_epi32(i.1.0))
                })
            }
            #[inline(always)]
            fn zero() -> Self {
                W32(unsafe { _mm512_setzero_si512() })
            }
            #[inline(always)]
            fn step(i: Self, o: u32, h: Self) -> Self {
                unsafe {
                    let v = _mm512_add_epi16(_mm512_add_epi16(i.0, _mm512_set1_epi16(o as i16)), h.0);
                    let vv = _mm512_mullo_epi16(v, v);
                    let q = _mm512_srli_epi16::<{ MOD61_SHIFT }>(_mm512_mulhi_epu16(
                        vv,
                        _mm512_set1_epi16(MOD61_MUL as i16),
                    ));
                    W32(_mm512_sub_epi16(vv, _mm512_mullo_epi16(q, _mm512_set1_epi16(61))))
                }
            }
            #[inline(always)]
            fn bits(self) -> (B16, B16) {
                unsafe {
                    let zero = _mm512_setzero_si512();
                    (B16(_mm512_unpacklo_epi16(self.0, zero)), B16(_mm512_unpackhi_epi16(self.0, zero)))
                }
            }
        }
    } else {}
}

/// How many vectors side by side the VBMI batch fills take, as set by [`set_vectors`]:
/// 0 for the choice per CPU, else 2 or 4 (for benchmarks, and for tests on any CPU).
static VECTORS: AtomicU8 = AtomicU8::new(0);

/// Sets [`VECTORS`]: 0 (the choice per CPU), 2 or 4.
#[inline]
pub(crate) fn set_vectors(n: u8) {
    VECTORS.store(n, Ordering::Relaxed);
}

/// Whether the value batch fills of 1 to 3 dimensions on the VBMI lanes take four vectors
/// side by side (`W1..W3`) instead of two (`V1..V3`): on AMD's Zen 5 and later, unless
/// [`set_vectors`] fixed the number. The Zen 5 runs a 512-bit operation in one pass, and
/// with two vectors the kernel's chains (the floor, the fade, the hash steps, the
/// interpolations) leave its pipes idle: `compare`'s `mnoise (2 vectors)` row, eight runs,
/// took 1.14x to 1.42x the four's time in 2D and 3D and 1.15x to 1.35x in the fBm but one
/// slow run (docs/performance-zen5.md). Four were slower in 4D (spills) and with a gradient
/// (more live state), so those keep two, as do the other CPUs: on the Zen 4 (two passes per
/// 512-bit operation) four were mixed (faster in 2D on 4096 points and in 3D, slower on 1M
/// points in 2D and in the 3D fBm), and the Xeon chose two.
#[inline]
pub(crate) fn wide() -> bool {
    match VECTORS.load(Ordering::Relaxed) {
        0 => crate::cpu::amd_zen5_or_later(),
        n => n == 4,
    }
}

/// The `wide` of an instruction set that has no wider batch lanes.
#[cfg_attr(target_feature = "avx512f", allow(dead_code))]
#[inline(always)]
fn never() -> bool {
    false
}

/// Defines an AVX-512 instruction set: its lanes are those of a `-C target-cpu=x86-64-v4`
/// build (two vectors side by side in the batch fills, one for the 4D fills with a gradient
/// and for the grids; see the native choice in `dispatch.rs`), on `F16<$kind>`, and `$wide`
/// for the value batch fills of 1D to 3D where `$wide_fn()` says so; its one entry point,
/// compiled for `$features`; and its dispatch, behind `$detect`.
macro_rules! avx512_isa {
    ($(#[$doc:meta])* $isa:ident, $kind:ident, $entry:ident, $detect:path, $features:literal,
        wide: $wide:ty, $wide_fn:path) => {
        $(#[$doc])*
        pub(crate) enum $isa {}

        impl Isa for $isa {
            type V1 = Pair<F16<$kind>>;
            type V2 = Pair<F16<$kind>>;
            type V3 = Pair<F16<$kind>>;
            type V4 = Pair<F16<$kind>>;
            type D1 = Pair<F16<$kind>>;
            type D2 = Pair<F16<$kind>>;
            type D3 = Pair<F16<$kind>>;
            type D4 = F16<$kind>;
            type Grid = F16<$kind>;
            type W1 = $wide;
            type W2 = $wide;
            type W3 = $wide;
            #[inline(always)]
            fn wide_batches() -> bool {
                $wide_fn()
            }
        }

        impl Dispatched for $isa {
            #[inline]
            fn available() -> bool {
                $detect()
            }

            #[inline]
            fn try_run<J: Job<$isa>>(job: J) -> Option<J> {
                if !Self::available() {
                    return Some(job);
                }
                // SAFETY: the detection found the entry's features on this CPU and
                // operating system.
                unsafe { $entry::run(job) };
                None
            }
        }

        /// The instruction set's one entry point, in a module of its own so that rustc
        /// gives its code a codegen unit of its own (instances of a generic function go to
        /// the unit of the module that defines it; with both entries in this module, one
        /// unit held half the library and kept one core busy after the others were done).
        mod $entry {
            use crate::lane::Job;

            /// The job's generic code, inlined here, compiled for the instruction set's
            /// features.
            #[target_feature(enable = $features)]
            pub(super) fn run<J: Job<super::$isa>>(job: J) {
                job.run();
            }
        }
    };
}

dispatch_cfg! {
    avx512: {
        avx512_isa!(
            /// AVX-512F and BW, the hash in 16-bit lanes: for x86-64 builds without AVX-512.
            Avx512, Bw, entry_bw, crate::cpu::avx512bw, "avx512f,avx512bw",
            // (Two only: a Zen 5 has VBMI, so it reaches these lanes only under
            // `limit_dispatch`, and four would compile every 1D-3D batch fill again.)
            wide: Pair<F16<Bw>>, never
        );
    } else {}
}

avx512_isa!(
    /// AVX-512 with VBMI, the hash from a register table ([`H16`]): for x86-64 builds
    /// without VBMI (also `x86-64-v4`, which has AVX-512F but not VBMI).
    Avx512Vbmi, Vbmi, entry_vbmi, crate::cpu::avx512vbmi, "avx512f,avx512bw,avx512vbmi",
    wide: Pair<Pair<F16<Vbmi>>>, wide
);

#[cfg(all(test, not(target_feature = "avx512f")))]
mod bw_tests {
    extern crate std;
    use super::{Avx512, Bw, F16};
    use crate::lane::{Dispatched, Job, Pair, hash_check};
    use std::vec::Vec;

    /// [`hash_check::run`] inside the BW entry, on one vector ([`super::Y16`]) and on two
    /// side by side ([`super::W32`]).
    struct Steps<'a>(&'a mut [Vec<u32>; 2]);

    impl Job<Avx512> for Steps<'_> {
        #[inline(always)]
        fn run(self) {
            hash_check::run::<F16<Bw>>(&mut self.0[0]);
            hash_check::run::<Pair<F16<Bw>>>(&mut self.0[1]);
        }
    }

    /// The 16-bit hash gives `P(i + o + h)` for every argument, where the CPU has AVX-512F
    /// and BW; with `MNOISE_REQUIRE_DISPATCH` naming an AVX-512 path (CI on such a CPU) it
    /// fails where it cannot run.
    #[test]
    fn bw_hash_every_argument() {
        let mut got = [Vec::new(), Vec::new()];
        if Avx512::try_run(Steps(&mut got)).is_some() {
            let need = std::env::var("MNOISE_REQUIRE_DISPATCH").unwrap_or_default();
            assert!(
                !need.starts_with("avx512"),
                "AVX-512BW required but this CPU does not run it"
            );
            std::eprintln!("no AVX-512BW on this CPU: the 16-bit AVX-512 hash not tested");
            return;
        }
        hash_check::check("F16<Bw>", 16, &got[0]);
        hash_check::check("Pair<F16<Bw>>", 32, &got[1]);
        // The 16-bit domain: exactly the integer.
        assert!(got.iter().flatten().all(|&b| b < 61));
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::{Avx512Vbmi, F16, Vbmi};
    use crate::lane::{Dispatched, Job, Pair, hash_check};
    use std::vec::Vec;

    /// [`hash_check::run`] inside the VBMI entry, on one vector and on two side by side.
    struct Steps<'a>(&'a mut [Vec<u32>; 2]);

    impl Job<Avx512Vbmi> for Steps<'_> {
        #[inline(always)]
        fn run(self) {
            hash_check::run::<F16<Vbmi>>(&mut self.0[0]);
            hash_check::run::<Pair<F16<Vbmi>>>(&mut self.0[1]);
        }
    }

    /// The register-table hash gives `P(i + o + h)` for every argument, where the CPU has
    /// VBMI; with `MNOISE_REQUIRE_DISPATCH=avx512vbmi` (CI on such a CPU) it fails where it
    /// cannot run.
    #[test]
    fn register_table_hash_every_argument() {
        let mut got = [Vec::new(), Vec::new()];
        if Avx512Vbmi::try_run(Steps(&mut got)).is_some() {
            assert_ne!(
                std::env::var("MNOISE_REQUIRE_DISPATCH").as_deref(),
                Ok("avx512vbmi"),
                "VBMI required but this CPU does not run it"
            );
            std::eprintln!("no AVX-512 VBMI on this CPU: the register-table hash not tested");
            return;
        }
        hash_check::check("F16<Vbmi>", 16, &got[0]);
        hash_check::check("Pair<F16<Vbmi>>", 32, &got[1]);
        // Exactly the integer: the domain is i32, nothing above the hash.
        assert!(got.iter().flatten().all(|&b| b < 61));
    }
}
