//! The private lane abstraction: one kernel, written once, runs on `f32` (the scalar
//! reference), [`wide::f32x4`], [`wide::f32x8`] and [`wide::f32x16`] (the fills' lanes
//! where the build has AVX-512).
//!
//! Only operations that were measured to give identical bits on every `wide` backend are
//! used here (measured per backend; the README's "Determinism"): `floor`, plain `+ - *`, comparisons with `select`,
//! `trunc_int` of small non-negative integers, and integer bit operations. No fused multiply-add,
//! no `min`/`max` (their sign of zero differs), no `round_int`.

use core::ops::{Add, Div, Mul, Sub};
use wide::bytemuck::cast;
use wide::{f32x4, f32x8, f32x16, u32x4, u32x8, u32x16};

/// The sign bit of a binary32.
pub(crate) const SIGN: u32 = 0x8000_0000;
dispatch_cfg! {
    vbmi: {
        /// The most lanes any `Lane` type has (the size of scratch buffers for one vector):
        /// four AVX-512 vectors side by side (`avx512.rs`).
        pub(crate) const MAX_LANES: usize = 64;
    } else {
        /// The most lanes any `Lane` type has (the size of scratch buffers for one vector):
        /// two 16-lane vectors side by side.
        pub(crate) const MAX_LANES: usize = 32;
    }
}
/// The lattice index is taken from the coordinate clamped to +-2^24 (docs/SPEC.md section 1).
pub(crate) const CLAMP: f32 = 16_777_216.0;

/// [`Lane::add61_if_negative`] by a compare and a select: its default, and the scalar x86
/// form's in 1D and 2D.
#[inline(always)]
fn add61_by_select<L: Lane>(r: L) -> L {
    r + L::select_lt(r, L::splat(0.0), L::splat(61.0), L::splat(0.0))
}

/// A vector of `f32` lanes and its `u32` companion: `f32` (1 lane), `f32x4`, `f32x8`,
/// `f32x16`, the AVX2 dispatch's `F8`, and [`Pair`]s of them (up to [`MAX_LANES`] lanes).
///
/// `pub` only so that the public, sealed [`Lanes`](crate::Lanes) can name it as its
/// supertrait: this module is private, so no one outside the crate can name or implement it.
pub trait Lane:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// The unsigned integer lanes of the same width (bit patterns, table entries).
    type Bits: Copy;
    /// The domain these lanes compute the lattice hash in ([`HashLanes`]): the `f32`
    /// lanes themselves ([`FloatHash`]) unless an instruction set has a cheaper way.
    type Hash: HashLanes<Self>;
    /// The hash domain of two vectors side by side ([`Pair`]): their two domains side by
    /// side, unless one register holds both halves' hashes (the AVX2 lanes' 16-bit lanes).
    type PairHash: HashLanes<Pair<Self>>;

    fn splat(v: f32) -> Self;
    /// IEEE-754 `floor` (also of -0, NaN and infinities).
    fn floor(self) -> Self;
    /// `if a < b { t } else { f }`, lane by lane (false for NaN).
    fn select_lt(a: Self, b: Self, t: Self, f: Self) -> Self;
    /// `if a <= b { t } else { f }`, lane by lane (false for NaN).
    fn select_le(a: Self, b: Self, t: Self, f: Self) -> Self;
    /// `if a >= b { t } else { f }`, lane by lane (false for NaN).
    fn select_ge(a: Self, b: Self, t: Self, f: Self) -> Self;
    /// The bit pattern of each lane.
    fn to_bits(self) -> Self::Bits;
    /// `self` with its sign bit flipped where `sign` has bit 31 set (exact negation).
    fn flip(self, sign: Self::Bits) -> Self;
    /// Bit `bit` of `b`, moved to bit 31, all other bits clear.
    fn bit_to_sign(b: Self::Bits, bit: u32) -> Self::Bits;
    /// [`bit_to_sign`](Self::bit_to_sign) for a hash's bits as its hash domain's
    /// [`HashLanes::sign_bits`] lays them out (by default [`HashLanes::bits`]: the
    /// computed hash, `0..=60`, in the low bits): `bit < 4`. The default is
    /// `bit_to_sign`; a lane type with a byte lookup may read the bit by it, from the
    /// layout its domains give (the AVX2 lanes: the hash in the top byte of each lane).
    #[inline(always)]
    fn hash_bit_to_sign(b: Self::Bits, bit: u32) -> Self::Bits {
        Self::bit_to_sign(b, bit)
    }
    /// `(b >> shift) & mask` as an `f32`; the result must be below 2^23.
    fn field_to_f32(b: Self::Bits, shift: u32, mask: u32) -> Self;
    /// `table[i]` for each lane, where `i` is an exact integer-valued `f32` in range.
    fn gather(self, table: &[u16]) -> Self::Bits;

    /// Number of lanes.
    const LANES: usize;
    /// The first `LANES` values of `s` (callers pass at least that many; zeros otherwise).
    fn load(s: &[f32]) -> Self;
    /// Writes the lanes to the first `LANES` elements of `out` (nothing if it is shorter).
    fn store(self, out: &mut [f32]);
    /// The first `LANES` values of `s` as bits (callers pass at least that many).
    fn load_bits(s: &[u32]) -> Self::Bits;
    /// Writes the bits to the first `LANES` elements of `out` (nothing if it is shorter).
    fn store_bits(b: Self::Bits, out: &mut [u32]);
    /// The floats with bit patterns `b`.
    fn from_bits(b: Self::Bits) -> Self;
    /// `|self|`: the sign bit cleared (exact, also for zeros and NaN).
    fn abs(self) -> Self;

    /// `self` clamped to `[lo, hi]` where `lo <= hi` are finite, with NaN giving `hi`:
    /// `select_ge(select_le(self, hi, self, hi), lo, .., lo)`, the default. (A lane type
    /// whose `min(x, hi)` returns `hi` for a NaN `x` and whose `max` returns its first
    /// operand for equal zeros overrides it with those.)
    #[inline(always)]
    fn clamp_nan_high(self, lo: Self, hi: Self) -> Self {
        let l = Self::select_le(self, hi, self, hi);
        Self::select_ge(l, lo, l, lo)
    }
    /// The floor terms of one axis (docs/SPEC.md sections 1 and 3): the fraction `self -
    /// floor(self)` (of the unclamped coordinate, with its bits) and `floor(clamp(self))`,
    /// the floor of the coordinate clamped to `+-CLAMP` (an integer, whose zero may be
    /// either; NaN gives `CLAMP`). By [`floor`] and [`clamp_nan_high`] by default.
    ///
    /// [`floor`]: Self::floor
    /// [`clamp_nan_high`]: Self::clamp_nan_high
    #[inline(always)]
    fn fraction_and_floor(self) -> (Self, Self) {
        let fl = self.floor();
        let l = fl.clamp_nan_high(Self::splat(-CLAMP), Self::splat(CLAMP));
        (self - fl, l)
    }
    /// A value within 1 of `l = floor(clamp(self))` (the second term of
    /// [`fraction_and_floor`](Self::fraction_and_floor), given as `l`), finite and within
    /// `+-CLAMP`, from which the kernel takes its lattice index's quotient by 61 (`axis_r`):
    /// `l` itself by default. A lane type whose `fraction_and_floor` clamps before it
    /// floors gives the clamped coordinate, which is ready before `l` is, so that the
    /// quotient is computed beside the floor instead of after it.
    #[inline(always)]
    fn near_floor(self, l: Self) -> Self {
        l
    }
    /// `x` rounded to the nearest integer, ties to even, for `|x| < 2^22` (the kernel's
    /// quotients): `(x + 1.5 * 2^23) - 1.5 * 2^23` by default, exact there; a lane type
    /// with a rounding instruction may use it (the same integer; a zero result may be -0,
    /// which every caller only multiplies and subtracts from a nonzero or equal operand).
    #[inline(always)]
    fn round_small(self) -> Self {
        (self + Self::splat(ROUND)) - Self::splat(ROUND)
    }

    /// `self + 61` in the lanes where `self < 0`, `self` elsewhere (-0 is not below 0), for
    /// integer-valued lanes in `-61..=60`: the last step of the kernel's Euclidean `mod 61`,
    /// in a kernel of `dims` axes (a lane type may choose its form by it). A compare and a
    /// select by default.
    #[inline(always)]
    fn add61_if_negative(self, dims: usize) -> Self {
        let _ = dims;
        add61_by_select(self)
    }

    /// The kernel's value on these lanes ([`kernel::noise`](crate::kernel::noise)): one
    /// vector's kernel, and for a [`Pair`] both halves' cells at once, then each half's
    /// blend on its own ([`kernel::noise_split`](crate::kernel::noise_split)).
    #[inline(always)]
    fn noise_kernel<S: crate::kernel::Strategy, const N: usize>(
        p: [Self; N],
        off: Option<&[u32; 4]>,
    ) -> Self {
        crate::kernel::noise_whole::<Self, S, N>(p, off)
    }
    /// Whether a value fill on `vectors` of these lanes side by side, in a kernel of `dims`
    /// axes, hashes one vector ahead ([`fill_points`](crate::fill::fill_points)): where
    /// measured faster. Not by default; a [`Pair`] asks its halves with twice `vectors`.
    #[inline(always)]
    fn ahead(vectors: usize, dims: usize) -> bool {
        let _ = (vectors, dims);
        false
    }
    /// Whether a fractal's fill on `vectors` of these lanes side by side, in `dims` axes,
    /// its value (`grads` false) or its value and gradient (`grads` true), runs octave by
    /// octave over blocks of points (`fractal::octave_blocks`, whose octaves are fills of
    /// their own, hashing ahead where [`ahead`](Self::ahead)) rather than all octaves per
    /// vector: where measured faster. By default the value fills where the lanes hash
    /// ahead (the blocks' gain); a [`Pair`] asks its halves with twice `vectors`.
    #[inline(always)]
    fn octave_blocks(vectors: usize, dims: usize, grads: bool) -> bool {
        !grads && Self::ahead(vectors, dims)
    }
    /// The kernel's value on these lanes from a cell's axis terms and corner hashes (the
    /// second half of [`noise_kernel`](Self::noise_kernel), for fills that hash one vector
    /// ahead): one vector's blend, and for a [`Pair`] each half's on its own.
    #[inline(always)]
    fn blend_kernel<S: crate::kernel::Strategy, const N: usize>(
        ax: &[crate::kernel::Axis<Self>; N],
        h: &[Self::Bits; crate::kernel::MAX_CORNERS],
    ) -> Self {
        crate::kernel::blend_whole::<Self, S, N>(ax, h)
    }
}

/// The lattice hash `P(v) = v*v mod 61` (docs/SPEC.md section 1) on the lanes `L`, in
/// whatever domain `L` computes it best: the kernel's corner chains are written against
/// this trait, so the hash domain is a choice of the lane type, not of the kernel.
///
/// Every implementation is exact for the arguments the kernel gives it (`0 <= i + o + h <=
/// 121`, or from -61 where [`HashLanes::SIGNED_INDEX`]) and so gives the SPEC's bits; each
/// is tested on all of them.
pub trait HashLanes<L: Lane>: Copy {
    /// Whether [`index`](Self::index) also takes the kernel's index before its Euclidean
    /// fix-up, an integer in `-61..=60` congruent to the index mod 61: a domain whose steps
    /// square their argument exactly (`(v + 61)^2 = v^2 mod 61`) may, and saves the fix-up.
    const SIGNED_INDEX: bool = false;
    /// Whether a kernel of `dims` axes reads the gradient signs from this domain's
    /// [`bits`](Self::bits) by [`Lane::hash_bit_to_sign`] instead of [`Lane::bit_to_sign`]
    /// (the same bits; the faster one, per domain and dimension): not by default.
    #[inline(always)]
    fn byte_signs(dims: usize) -> bool {
        let _ = dims;
        false
    }
    /// Whether this is a pair domain that holds both halves of a [`Pair`] in one register
    /// (so that two vectors hash for about the price of one): where it is, the grid
    /// engine hashes two vectors of columns at a time (`grid::refresh_with`).
    const JOINT: bool = false;
    /// The lattice index `i` (an integer in `0..=60` held in the `f32` lanes; in `-61..=60`
    /// where [`SIGNED_INDEX`](Self::SIGNED_INDEX)).
    fn index(i: L) -> Self;
    /// The start of a chain (a hash of 0).
    fn zero() -> Self;
    /// One chain step, `P(i + o + h)`, for an index `i` from [`index`](Self::index) or
    /// [`index_at`](Self::index_at), a corner offset `o` in `{0, 1}` and a previous hash
    /// `h` (in `0..=60`, or from [`first`](Self::first)).
    fn step(i: Self, o: u32, h: Self) -> Self;
    /// The kernel's index `i` of the axis at coordinate `x`, shifted by a seed's lattice
    /// offset `o` where there is one (`i` is the shifted index; a signed one lies in
    /// `-33..=32`: `kernel::axis_r`, `kernel::shift`): `index(i)` by default. A domain may
    /// compute the same index mod 61, in the same range, from `x` and `o` by a shorter
    /// route (the scalar lane's [`Int16Hash`]: from the integer floor, beside the float one),
    /// and may choose by the kernel's number of axes `dims`.
    #[inline(always)]
    fn index_at(i: L, x: L, o: Option<u32>, dims: usize) -> Self {
        let _ = (x, o, dims);
        Self::index(i)
    }
    /// The first step of a chain of two or more from indices of [`index_at`](Self::index_at),
    /// `P(i + o)`, to be given only to [`step`](Self::step) as its `h`: a domain may reduce
    /// it only partly (congruent mod 61, in a range its `step` takes). `step(i, o, zero())`
    /// by default.
    #[inline(always)]
    fn first(i: Self, o: u32) -> Self {
        Self::step(i, o, Self::zero())
    }
    /// The hash as bits whose low six bits hold it (the kernel reads the gradient signs
    /// from bits 0 to 3).
    fn bits(self) -> L::Bits;
    /// The hash laid out as [`Lane::hash_bit_to_sign`] takes it, for a kernel that reads
    /// the signs by it ([`byte_signs`](Self::byte_signs)): [`bits`](Self::bits) by
    /// default; a domain may place it where its lane type's byte lookup reads it in one
    /// operation ([`W16`](crate::avx2) in the top byte of each lane).
    #[inline(always)]
    fn sign_bits(self) -> L::Bits {
        self.bits()
    }
}

/// 1/61 rounded to binary32.
pub(crate) const INV61: f32 = 1.0 / 61.0;
/// Adding and subtracting 1.5 * 2^23 rounds any |x| < 2^22 to the nearest integer.
pub(crate) const ROUND: f32 = 12_582_912.0;
/// 2^23: `2^23 + v` has `v` in its low mantissa bits for an integer `0 <= v < 2^23`.
pub(crate) const TWO23: f32 = 8_388_608.0;

/// The hash in the `f32` lanes themselves: every value an integer held exactly in an `f32`.
#[derive(Clone, Copy)]
pub struct FloatHash<L>(L);

/// `P(v) = v*v mod 61` on integer-valued lanes `0 <= v <= 121`, exactly.
///
/// `v*v <= 14641` is exact; `vv/61 - (0.5 - 0.5/61)` lies within 0.4919 of the quotient
/// `floor(vv/61)` (the computed value within 3e-5 of that), so rounding it to nearest gives
/// the quotient and `vv - 61q` is the remainder, all exact.
#[inline(always)]
fn perm<L: Lane>(v: L) -> L {
    const BIAS: f32 = 0.5 / 61.0 - 0.5;
    let vv = v * v;
    let q = ((vv * L::splat(INV61)) + L::splat(BIAS)).round_small();
    vv - q * L::splat(61.0)
}

impl<L: Lane> HashLanes<L> for FloatHash<L> {
    #[inline(always)]
    fn index(i: L) -> Self {
        FloatHash(i)
    }
    #[inline(always)]
    fn zero() -> Self {
        FloatHash(L::splat(0.0))
    }
    #[inline(always)]
    fn step(i: Self, o: u32, h: Self) -> Self {
        FloatHash(perm((i.0 + L::splat(o as f32)) + h.0))
    }
    #[inline(always)]
    fn bits(self) -> L::Bits {
        (self.0 + L::splat(TWO23)).to_bits()
    }
}

/// The hash in a `u32`, for the scalar lane: `v*v % 61` by the integer unit (a multiply,
/// and `% 61` by a constant, which the compiler turns into a multiply-high and a
/// multiply-subtract), no conversions to and from `f32` inside a chain. Every step is
/// exact: `v <= 121`, so `v*v <= 14641`.
#[cfg_attr(not(any(target_arch = "arm", test)), allow(dead_code))]
#[derive(Clone, Copy)]
pub struct IntHash(u32);

impl HashLanes<f32> for IntHash {
    #[inline(always)]
    fn index(i: f32) -> Self {
        // `i` is an integer in `0..=60` (also for NaN input, see `kernel::axis`); `as`
        // saturates, so even a broken invariant gives an in-range `u32`, not UB.
        IntHash(i as u32)
    }
    #[inline(always)]
    fn zero() -> Self {
        IntHash(0)
    }
    #[inline(always)]
    fn step(i: Self, o: u32, h: Self) -> Self {
        // `i, h <= 60` and `o <= 1` (the trait's contract, tested on every argument), so
        // nothing here can overflow, for any input coordinate.
        let v = i.0 + o + h.0;
        IntHash(v * v % 61)
    }
    #[inline(always)]
    fn bits(self) -> u32 {
        self.0
    }
}

/// The hash in a `u16`, for the scalar lane on x86: the index taken from the low bits of
/// `i + 1.5 * 2^23` (one addition, where `i as u32` saturates, which SSE2 cannot do in a
/// vector) and `v*v mod 61` in 16 bits by [`MOD61_MUL`] (a multiply, a multiply-high, a
/// shift, a multiply and a subtraction). LLVM vectorizes loops around the scalar functions
/// (and a call's corner chains) into `pmullw` / `pmulhuw` on eight 16-bit lanes, with about
/// half the latency of the float hash's seven dependent operations per step: the chains are
/// what bounds such a loop, whose iterations are too long for the out-of-order window to
/// overlap (`compare`'s `mnoise (scalar loop)` rows, README "The project's speed targets").
///
/// It takes the kernel's index before the sign fix-up ([`HashLanes::SIGNED_INDEX`]): `i` in
/// `-61..=60` as a 16-bit two's complement (the low bits of `i + 1.5 * 2^23`), so `v = i +
/// o + h` lies in `-61..=121` and `v*v` modulo 2^16 is `v^2 <= 14641`, exactly, in wrapping
/// 16-bit arithmetic; the quotient by [`MOD61_MUL`] is exact for every `u16` (the unit test
/// `mod61_by_multiply_high`), so every step gives `h <= 60` whatever bits it is given,
/// and none can panic.
#[cfg_attr(
    not(any(target_arch = "x86", target_arch = "x86_64", test)),
    allow(dead_code)
)]
#[derive(Clone, Copy)]
pub struct Int16Hash(u16);

impl HashLanes<f32> for Int16Hash {
    const SIGNED_INDEX: bool = true;

    #[inline(always)]
    fn index(i: f32) -> Self {
        // `i` is an integer in `-61..=60` (`kernel::axis`): `1.5 * 2^23 + i` is exact (the
        // spacing is 1 there) and its bits are those of `1.5 * 2^23` plus `i`, so their low
        // 16 bits are `i` in two's complement.
        Int16Hash((i + ROUND).to_bits() as u16)
    }
    #[inline(always)]
    fn zero() -> Self {
        Int16Hash(0)
    }
    #[inline(always)]
    fn step(i: Self, o: u32, h: Self) -> Self {
        let v = i.0.wrapping_add(o as u16).wrapping_add(h.0);
        let vv = v.wrapping_mul(v);
        let q = ((u32::from(vv) * u32::from(MOD61_MUL)) >> (16 + MOD61_SHIFT)) as u16;
        Int16Hash(vv - q * 61)
    }
    /// With SSE2: the kernel's `r = l - 61q` in 16-bit wrapping arithmetic, from the
    /// integer floor of `fraction_and_floor` (the same code, [`clamped_floor`], so computed
    /// once) and the low bits of the quotient's rounding sum `c/61 + 1.5 * 2^23` (`axis_r`
    /// rounds the same sum), both exact: `r` is small, so its low 16 bits are `r`, as
    /// [`index`](HashLanes::index) gives. A seed's offset as `kernel::shift` does it
    /// (61 off from 33 up). In a loop of `noise2` the float route (`r`, then `r + 1.5 *
    /// 2^23`) was four dependent operations after the float floor.
    #[cfg(target_feature = "sse2")]
    #[inline(always)]
    fn index_at(i: f32, x: f32, o: Option<u32>, dims: usize) -> Self {
        let _ = (i, dims);
        let (c, l) = clamped_floor(x);
        let q = ((c * INV61) + ROUND).to_bits() as u16;
        let r = (l as u16).wrapping_sub(q.wrapping_mul(61));
        Int16Hash(match o {
            // `r + o` in -33..=92 (`o <= 60`), as a 16-bit two's complement.
            Some(o) => {
                let v = r.wrapping_add(o as u16);
                v.wrapping_sub(if (v as i16) >= 33 { 61 } else { 0 })
            }
            None => r,
        })
    }
    /// `v*v` reduced only by `64 = 3 (mod 61)`: `(vv & 63) + 3 * (vv >> 6)`, a shift, a
    /// mask and additions where the exact reduction has two multiplies. For `|v| = |i + o|
    /// <= 33` (`index_at`'s `-33..=32`) `vv <= 1089` and the result is at most 111, so the
    /// next step's `v` lies in `-33..=144` and its square (`<= 20736`) is exact in 16 bits,
    /// where [`MOD61_MUL`]'s reduction is exact (unit test `int16_hash_first_step`).
    #[inline(always)]
    fn first(i: Self, o: u32) -> Self {
        let v = i.0.wrapping_add(o as u16);
        let vv = v.wrapping_mul(v);
        Int16Hash((vv & 63) + 3 * (vv >> 6))
    }
    #[inline(always)]
    fn bits(self) -> u32 {
        u32::from(self.0)
    }
}

impl<L: Lane> HashLanes<Pair<L>> for Pair<L::Hash> {
    const SIGNED_INDEX: bool = <L::Hash as HashLanes<L>>::SIGNED_INDEX;
    /// Two domains side by side (the AVX2 lanes' 1D and 2D fills, with and without a
    /// gradient, on `Pair<W16>`) read their signs as one does from 2D up, by shifts in
    /// 1D. In 2D the shifts executed fewer instructions (`fill2` 14.38 -> 14.29 per
    /// sample, `cargo bench --bench instructions`) but ran slower: x86-64-v3 builds of
    /// the compare bench before and after this choice (`COMPARE_FILTER=scat2`, Zen 3),
    /// alternated six times, medians of 4096 / 1M points 1.536 / 1.518 ns with shifts
    /// against 1.429 / 1.453 with `vpshufb`, the 3-octave fBm 4.672 / 4.796 against
    /// 4.596 / 4.486. 1D was not timed and keeps the fewer instructions (`fill1` 5.32 ->
    /// 5.10, `fill1_d` 7.65 -> 7.24 with shifts).
    #[inline(always)]
    fn byte_signs(dims: usize) -> bool {
        dims >= 2 && <L::Hash as HashLanes<L>>::byte_signs(dims)
    }

    #[inline(always)]
    fn index(i: Pair<L>) -> Self {
        Pair(L::Hash::index(i.0), L::Hash::index(i.1))
    }
    #[inline(always)]
    fn zero() -> Self {
        Pair(L::Hash::zero(), L::Hash::zero())
    }
    #[inline(always)]
    fn step(i: Self, o: u32, h: Self) -> Self {
        Pair(L::Hash::step(i.0, o, h.0), L::Hash::step(i.1, o, h.1))
    }
    #[inline(always)]
    fn index_at(i: Pair<L>, x: Pair<L>, o: Option<u32>, dims: usize) -> Self {
        Pair(
            L::Hash::index_at(i.0, x.0, o, dims),
            L::Hash::index_at(i.1, x.1, o, dims),
        )
    }
    #[inline(always)]
    fn first(i: Self, o: u32) -> Self {
        Pair(L::Hash::first(i.0, o), L::Hash::first(i.1, o))
    }
    #[inline(always)]
    fn bits(self) -> (L::Bits, L::Bits) {
        (self.0.bits(), self.1.bits())
    }
    #[inline(always)]
    fn sign_bits(self) -> (L::Bits, L::Bits) {
        (self.0.sign_bits(), self.1.sign_bits())
    }
}

/// `c`, the coordinate `x` clamped to `+-CLAMP` (NaN to `CLAMP`), and `floor(c)` as an
/// integer, by truncation through `i32`: the parts of the scalar lane's
/// [`fraction_and_floor`](Lane::fraction_and_floor), in one place so that its other users
/// ([`near_floor`](Lane::near_floor), [`Int16Hash::index_at`]) compute them once with it.
#[cfg(any(
    all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2"
    ),
    target_arch = "aarch64"
))]
#[inline(always)]
fn clamped_floor(x: f32) -> (f32, i32) {
    // The clamp written out here (not `clamp_nan_high`), since the conversion's soundness
    // rests on it: a NaN fails `<=` and becomes `CLAMP`.
    let c = if x <= CLAMP { x } else { CLAMP };
    let c = if c >= -CLAMP { c } else { -CLAMP };
    // SAFETY: `c` is finite and in `-2^24..=2^24` (the two lines above), so its
    // truncation is representable in an `i32`, which is all `to_int_unchecked` asks.
    // (`c as i32` saturates, which SSE2 cannot do in a vector: in a loop of `noise2`
    // LLVM made it four scalar conversions, each with two compares and selects.
    // aarch64's conversion saturates by itself, so `as i32` is one instruction there.)
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    #[allow(unsafe_code)]
    let t = unsafe { c.to_int_unchecked::<i32>() };
    #[cfg(target_arch = "aarch64")]
    let t = c as i32;
    // `t - 1` where `t > c`; `|t| <= 2^24`, so neither this nor the conversions round.
    (c, t - i32::from(t as f32 > c))
}

impl Lane for f32 {
    type Bits = u32;
    /// The integer hash on 32-bit Arm (Cortex-M and the like), where the compiler keeps
    /// scalar code scalar: `examples/firmware/tools/count.py` counts 7 to 12% fewer
    /// instructions per call on a Cortex-M4F and the functions take 15% less flash. On x86
    /// the 16-bit one ([`Int16Hash`]), which LLVM vectorizes in loops around the scalar
    /// functions (it did not vectorize `IntHash`, whose `i as u32` saturates: a `noise2`
    /// loop took 13.0 ns per point with it, 8.4 with the float hash, Xeon); against the
    /// float hash, `compare`'s `mnoise (scalar loop)` rows on a Zen 4 (default build, both
    /// builds' binaries alternated twice): `noise2` 7.39 to 7.54 -> 6.48 to 6.64 ns,
    /// `noise3` 13.0 to 13.1 -> 10.5 to 10.7, `noise4` 22.8 to 23.2 -> 18.4 to 18.6; taking
    /// the index before its sign fix-up (`SIGNED_INDEX`), then `noise2` 6.50 to 6.62 ->
    /// 5.98 to 6.11. The float hash elsewhere (aarch64, wasm32: not measured with the
    /// integer ones).
    #[cfg(target_arch = "arm")]
    type Hash = IntHash;
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    type Hash = Int16Hash;
    #[cfg(not(any(target_arch = "arm", target_arch = "x86", target_arch = "x86_64")))]
    type Hash = FloatHash<f32>;
    type PairHash = Pair<Self::Hash>;

    #[inline(always)]
    fn splat(v: f32) -> Self {
        v
    }
    #[inline(always)]
    fn floor(self) -> Self {
        // IEEE floor, inline (libm's `floorf` is an out-of-line call): for |x| < 2^23,
        // round `x` to an integer `t`, step down where that rounded up, and give a zero
        // result the sign of `x` (floor(-0) = -0; a nonzero result already has it).
        // |x| >= 2^23, infinities and NaN are their own floor.
        let bits = self.to_bits();
        let sign = bits & SIGN;
        // On x86, `t` by adding and subtracting 2^23 with the sign of `x` (the sum lies in
        // [2^23, 2^24) in magnitude, where the spacing is 1, so the first step rounds to an
        // integer and the second is exact), and no branch: |x| >= 2^23 is the last line's
        // select. Rust's `as i32` saturates, which SSE2 cannot do in a vector, so LLVM
        // split loops around the scalar functions into one conversion per lane: a `noise2`
        // loop took 8.6 ns per point that way, 6.2 this way (`compare`'s `mnoise (scalar
        // loop)` row, Xeon, default build). SSE2 only: x87 arithmetic (i586) keeps excess
        // precision, where the addition would not round.
        #[cfg(all(
            any(target_arch = "x86", target_arch = "x86_64"),
            target_feature = "sse2"
        ))]
        let t = {
            let big = f32::from_bits(0x4B00_0000 | sign);
            (self + big) - big
        };
        // Elsewhere by truncation through i32 (exact for |x| < 2^23) after an early return,
        // one instruction on Arm, where the additions and the select cost 3 to 17
        // instructions per call more (the Cortex-M4F counts of
        // `examples/firmware/tools/count.py`); the last line's select then folds away.
        #[cfg(not(all(
            any(target_arch = "x86", target_arch = "x86_64"),
            target_feature = "sse2"
        )))]
        let t = {
            if bits & !SIGN >= 0x4B00_0000 {
                return self;
            }
            (self as i32) as f32
        };
        let r = if t > self { t - 1.0 } else { t };
        let r = f32::from_bits(r.to_bits() | sign);
        if bits & !SIGN < 0x4B00_0000 { r } else { self }
    }
    /// On x86 with SSE2 and on aarch64, without [`floor`](Lane::floor): the clamp first,
    /// then the clamped value's floor by truncation through `i32`, and the fraction from
    /// the clamped value. In loops around the scalar functions LLVM makes the truncation
    /// one `cvttps2dq` (x86) or `fcvtzs` (aarch64) for four lanes, where x86's
    /// [`floor`](Lane::floor) (additions, sign work and selects) and the clamp after it took
    /// about 20 instructions per axis and vector. Before -> after: x86 instructions per
    /// call (`cargo bench --bench instructions`, SSE2) 1D 75.1 -> 63.1, 2D 177.1 -> 158.1,
    /// 3D 297.1 -> 285.1, 4D 513.1 -> 508.1; a loop of `noise2` 6.1-6.8 -> 5.4-6.0 ns per
    /// point (`compare`'s `mnoise (scalar loop)` rows, Zen 4, default build, the two builds
    /// alternated three times); aarch64 instructions per point of the loops
    /// (`benches/count_qemu.py`, `loop noise1..4`) 14.5 -> 13.8, 37.5 -> 35.9, 83.5 ->
    /// 80.2, 186.9 -> 182.8. Not on 32-bit Arm (its `floor` is already a conversion) nor
    /// wasm32 (not measured there).
    ///
    /// The same bits as the default, for every input:
    /// - `|x| <= 2^24` (finite): `c = x`; `t` is `trunc(c)`, exact; where `t > c` (`c`
    ///   negative and not an integer) the floor is `t - 1`, elsewhere `t`; so `l =
    ///   floor(x)`, but for `x = -0`, where it is `+0` (the same integer). `c - l` is then
    ///   `x - floor(x)`, rounded once as the default's, but for `x = -0`, where it is `-0`
    ///   against the default's `+0`; adding `x - x = +0` turns that `-0` into `+0` and
    ///   leaves every other value as it is (the default's fraction is never `-0`: a
    ///   difference is `-0` only for `-0 - +0`).
    /// - `|x| > 2^24` (finite): `x` is an integer, so the default's fraction is `+0`, and
    ///   here `c = l = +-2^24`, `(c - l) + (x - x) = +0`.
    /// - infinities and NaN: `x - x` is NaN, as the default's fraction (`inf - inf`); `l`
    ///   is `2^24` for a NaN (`c` is), and `floor(clamp(+-inf)) = +-2^24`.
    ///
    /// The unit tests compare it with its definition (on `libm::floorf`) on a spread of bit
    /// patterns, and the exhaustive one on all 2^32 (`cargo test --release -- --ignored`).
    #[cfg(any(
        all(
            any(target_arch = "x86", target_arch = "x86_64"),
            target_feature = "sse2"
        ),
        target_arch = "aarch64"
    ))]
    #[inline(always)]
    fn fraction_and_floor(self) -> (Self, Self) {
        let (c, l) = clamped_floor(self);
        let l = l as f32;
        // `self - self`: `+0`, or NaN for a non-finite `self` (not foldable in IEEE).
        #[allow(clippy::eq_op)]
        let zero_or_nan = self - self;
        ((c - l) + zero_or_nan, l)
    }
    /// The clamped coordinate `c` of [`fraction_and_floor`](Lane::fraction_and_floor)
    /// (the same code, so one computation of it after inlining): `l <= c < l + 1`.
    #[cfg(any(
        all(
            any(target_arch = "x86", target_arch = "x86_64"),
            target_feature = "sse2"
        ),
        target_arch = "aarch64"
    ))]
    #[inline(always)]
    fn near_floor(self, _l: Self) -> Self {
        clamped_floor(self).0
    }
    #[inline(always)]
    fn select_lt(a: Self, b: Self, t: Self, f: Self) -> Self {
        if a < b { t } else { f }
    }
    /// On x86 with SSE2, in kernels of 3 and 4 axes, by arithmetic on the sign instead of a
    /// select: `(r + 30.5) - 30.5` with the second 30.5 taking the sign of `r + 0.5`
    /// (negative exactly where the integer `r` is, and positive for -0; every step is exact
    /// at these magnitudes). In LTO builds LLVM turned the select into a branch on the
    /// coordinates' signs, which random points mispredict: a loop of `noise3` over 1M random
    /// points took 56 ns per point that way, 44 this way (`compare`'s `mnoise (scalar loop)`
    /// row, `--profile bench-lto`, Xeon). A mask from an arithmetic shift of that sign is
    /// matched back into the select (and the branch: 58 ns); arithmetic on it is not. It
    /// costs 2 instructions per axis more than a compare and a select (`cargo bench --bench
    /// instructions`), and a 2D loop, which LLVM vectorizes in every profile, 2% more time
    /// (6.13 to 6.25 ns -> 6.26 to 6.36), so 1D and 2D keep the select, as other targets do.
    #[cfg(all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2"
    ))]
    #[inline(always)]
    fn add61_if_negative(self, dims: usize) -> Self {
        if dims < 3 {
            return add61_by_select(self);
        }
        let half = f32::from_bits(30.5f32.to_bits() | ((self + 0.5).to_bits() & SIGN));
        (self + 30.5) - half
    }
    #[inline(always)]
    fn select_le(a: Self, b: Self, t: Self, f: Self) -> Self {
        if a <= b { t } else { f }
    }
    #[inline(always)]
    fn select_ge(a: Self, b: Self, t: Self, f: Self) -> Self {
        if a >= b { t } else { f }
    }
    #[inline(always)]
    fn to_bits(self) -> u32 {
        f32::to_bits(self)
    }
    #[inline(always)]
    fn flip(self, sign: u32) -> Self {
        f32::from_bits(f32::to_bits(self) ^ sign)
    }
    #[inline(always)]
    fn bit_to_sign(b: u32, bit: u32) -> u32 {
        (b << (31 - bit)) & SIGN
    }
    #[inline(always)]
    fn field_to_f32(b: u32, shift: u32, mask: u32) -> Self {
        ((b >> shift) & mask) as f32
    }
    const LANES: usize = 1;
    #[inline(always)]
    fn load(s: &[f32]) -> Self {
        s.first().copied().unwrap_or(0.0)
    }
    #[inline(always)]
    fn store(self, out: &mut [f32]) {
        if let Some(o) = out.first_mut() {
            *o = self;
        }
    }
    #[inline(always)]
    fn load_bits(s: &[u32]) -> u32 {
        s.first().copied().unwrap_or(0)
    }
    #[inline(always)]
    fn store_bits(b: u32, out: &mut [u32]) {
        if let Some(o) = out.first_mut() {
            *o = b;
        }
    }
    #[inline(always)]
    fn from_bits(b: u32) -> Self {
        f32::from_bits(b)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f32::from_bits(f32::to_bits(self) & !SIGN)
    }
    #[inline(always)]
    fn gather(self, table: &[u16]) -> u32 {
        // `as usize` saturates (NaN -> 0), so even a broken invariant cannot index out of
        // bounds silently: it would panic on the bounds check, which the tests exclude.
        u32::from(table[self as usize])
    }
}

/// `floor(x / 61) = (x * MOD61_MUL) >> (16 + MOD61_SHIFT)` for every `0 <= x <= 14641`:
/// `MOD61_MUL = ceil(2^20 / 61)` is 0.23 above `2^20/61`, which adds at most
/// `14641 * 0.23 / 2^20 < 0.004` to a quotient whose fraction is at most 60/61 (the unit
/// test `mod61_by_multiply_high` checks every `x` as well). The 16-bit hashes (`U16Hash`
/// here, the AVX2 lanes' `W16`) take `v*v mod 61` as a multiply-high by it, a shift, a
/// multiply and a subtraction.
// (Unused on targets with neither: the scalar lanes of thumbv7em and wasm without simd128;
// x86's scalar lane uses it too, `Int16Hash`.)
#[allow(dead_code)]
pub(crate) const MOD61_MUL: u16 = 17_190;
/// See [`MOD61_MUL`].
#[allow(dead_code)]
pub(crate) const MOD61_SHIFT: u32 = 4;

/// The items of the first block where `wide`'s conditions hold, those of the second
/// elsewhere: the one place they are written. `u16_lanes`: `wide`'s 128-bit integer lanes
/// are SIMD registers (SSE2, NEON on aarch64, simd128), so two `f32x4` vectors hash side
/// by side in the eight `u16` lanes of one ([`U16Hash`]). `split_f32x8`: moreover its
/// `f32x8` is two 128-bit registers (not with AVX, whose `f32x8` is one 256-bit register
/// and hashes as fast in `f32`), so one `f32x8` hashes there too.
macro_rules! wide_cfg {
    (u16_lanes: $($blocks:tt)*) => {
        wide_cfg!(@when [any(target_feature = "sse2",
            all(target_arch = "aarch64", target_feature = "neon"),
            target_feature = "simd128")] $($blocks)*);
    };
    (split_f32x8: $($blocks:tt)*) => {
        wide_cfg!(@when [any(all(target_feature = "sse2", not(target_feature = "avx")),
            all(target_arch = "aarch64", target_feature = "neon"),
            target_feature = "simd128")] $($blocks)*);
    };
    (@when [$c:meta] { $($yes:item)* } else { $($no:item)* }) => {
        $(#[cfg($c)] $yes)*
        $(#[cfg(not($c))] $no)*
    };
}

wide_cfg! {
    u16_lanes: {
        /// The hash of eight lanes, two `u32x4` halves side by side in the eight `u16` lanes of
        /// one `u16x8`: lane `j` of the first half in the low 16 bits of 32-bit lane `j`, lane `j`
        /// of the second in the high 16 bits (so packing and unpacking are two bit operations
        /// each, on every `wide` backend, and no 16-bit lane ever mixes the halves). Each step is
        /// one pass of 16-bit integer operations for all eight lanes, exact: `v = i + o + h` lies
        /// in `-61..=121` (it takes the kernel's signed index, [`HashLanes::SIGNED_INDEX`]), so
        /// the wrapping `v*v` is `v^2 <= 14641`, and `mod 61` is by [`MOD61_MUL`]. With `f32` lanes of 128 bits, the
        /// float hash of the same eight lanes takes two passes of seven operations.
        #[derive(Clone, Copy)]
        pub struct U16Hash(wide::u16x8);

        impl U16Hash {
            /// The hash lanes of two halves of integer-valued lanes `-61..=60`, each as a
            /// 16-bit two's complement.
            #[inline(always)]
            fn pack(a: f32x4, b: f32x4) -> Self {
                // `trunc_int` of small integers is exact on every backend.
                let (a, b): (u32x4, u32x4) = (cast(a.trunc_int()), cast(b.trunc_int()));
                U16Hash(cast((a & u32x4::splat(0xFFFF)) | (b << 16)))
            }
            #[inline(always)]
            fn step(self, o: u32, h: Self) -> Self {
                let v = (self.0 + wide::u16x8::splat(o as u16)) + h.0;
                let vv = v * v;
                let q = vv.mul_keep_high(wide::u16x8::splat(MOD61_MUL)) >> MOD61_SHIFT;
                U16Hash(vv - q * wide::u16x8::splat(61))
            }
            /// The two halves' hashes, each in the low bits of its `u32` lanes.
            #[inline(always)]
            fn unpack(self) -> (u32x4, u32x4) {
                let c: u32x4 = cast(self.0);
                (c & u32x4::splat(0xFFFF), c >> 16)
            }
        }
    } else {}
}

wide_cfg! {
    u16_lanes: {
    /// Two `f32x4` vectors side by side (the x86 build lanes' [`Pair`]s).
    impl HashLanes<Pair<f32x4>> for U16Hash {
        const SIGNED_INDEX: bool = true;
        const JOINT: bool = true;

        #[inline(always)]
        fn index(i: Pair<f32x4>) -> Self {
            U16Hash::pack(i.0, i.1)
        }
        #[inline(always)]
        fn zero() -> Self {
            U16Hash(wide::u16x8::splat(0))
        }
        #[inline(always)]
        fn step(i: Self, o: u32, h: Self) -> Self {
            i.step(o, h)
        }
        #[inline(always)]
        fn bits(self) -> (u32x4, u32x4) {
            self.unpack()
        }
    }
    } else {}
}

wide_cfg! {
    split_f32x8: {
    /// One `f32x8`, its two 128-bit halves side by side.
    impl HashLanes<f32x8> for U16Hash {
        const SIGNED_INDEX: bool = true;

        #[inline(always)]
        fn index(i: f32x8) -> Self {
            let [a, b]: [f32x4; 2] = cast(i);
            U16Hash::pack(a, b)
        }
        #[inline(always)]
        fn zero() -> Self {
            U16Hash(wide::u16x8::splat(0))
        }
        #[inline(always)]
        fn step(i: Self, o: u32, h: Self) -> Self {
            i.step(o, h)
        }
        #[inline(always)]
        fn bits(self) -> u32x8 {
            let (a, b) = self.unpack();
            cast([a, b])
        }
    }
    } else {}
}

macro_rules! impl_lane {
    ($f:ident, $u:ident, $n:literal, $hash:ty, $pair:ty) => {
        impl Lane for $f {
            type Bits = $u;
            type Hash = $hash;
            type PairHash = $pair;

            #[inline(always)]
            fn splat(v: f32) -> Self {
                $f::splat(v)
            }
            #[inline(always)]
            fn floor(self) -> Self {
                $f::floor(self)
            }
            #[inline(always)]
            fn select_lt(a: Self, b: Self, t: Self, f: Self) -> Self {
                a.simd_lt(b).select(t, f)
            }
            #[inline(always)]
            fn select_le(a: Self, b: Self, t: Self, f: Self) -> Self {
                a.simd_le(b).select(t, f)
            }
            #[inline(always)]
            fn select_ge(a: Self, b: Self, t: Self, f: Self) -> Self {
                a.simd_ge(b).select(t, f)
            }
            #[inline(always)]
            fn to_bits(self) -> $u {
                cast(self)
            }
            #[inline(always)]
            fn flip(self, sign: $u) -> Self {
                self ^ cast::<$u, $f>(sign)
            }
            #[inline(always)]
            fn bit_to_sign(b: $u, bit: u32) -> $u {
                (b << (31 - bit)) & $u::splat(SIGN)
            }
            #[inline(always)]
            fn field_to_f32(b: $u, shift: u32, mask: u32) -> Self {
                // A value v < 2^23 ORed into the mantissa of 2^23 is the float 2^23 + v.
                let v = (b >> shift) & $u::splat(mask);
                cast::<$u, $f>(v | $u::splat(TWO23.to_bits())) - $f::splat(TWO23)
            }
            const LANES: usize = $n;
            #[inline(always)]
            fn load(s: &[f32]) -> Self {
                s.first_chunk::<$n>()
                    .map_or($f::splat(0.0), |a| $f::from(*a))
            }
            #[inline(always)]
            fn store(self, out: &mut [f32]) {
                if let Some(o) = out.first_chunk_mut::<$n>() {
                    *o = self.to_array();
                }
            }
            #[inline(always)]
            fn load_bits(s: &[u32]) -> $u {
                s.first_chunk::<$n>().map_or($u::splat(0), |a| $u::from(*a))
            }
            #[inline(always)]
            fn store_bits(b: $u, out: &mut [u32]) {
                if let Some(o) = out.first_chunk_mut::<$n>() {
                    *o = b.to_array();
                }
            }
            #[inline(always)]
            fn from_bits(b: $u) -> Self {
                cast(b)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                self & cast::<$u, $f>($u::splat(!SIGN))
            }
            #[inline(always)]
            fn gather(self, table: &[u16]) -> $u {
                let idx: [i32; $n] = self.trunc_int().to_array();
                // `i as usize` of a negative i would be huge and fail the bounds check;
                // the kernel only passes indices in range (tested exhaustively).
                $u::from(idx.map(|i| u32::from(table[i as usize])))
            }
        }
    };
}

/// The native lanes of the build: `f32x16` where the target has 512-bit vectors
/// (AVX-512F), `f32x8` where it has 256-bit vectors (AVX), else `f32x4`.
#[cfg(target_feature = "avx512f")]
pub(crate) type Widest = wide::f32x16;
#[cfg(all(target_feature = "avx", not(target_feature = "avx512f")))]
pub(crate) type Widest = wide::f32x8;
#[cfg(not(target_feature = "avx"))]
pub(crate) type Widest = wide::f32x4;

/// A dimension, to pick per-dimension types (lanes, grid scratch) by type.
pub(crate) struct Dim<const N: usize>;

/// The lanes one instruction set runs the fills on (the dispatch layer implements it once
/// per instruction set; the fills are written against it). The batch lanes are vectors
/// side by side ([`Pair`]) where that was measured faster, per dimension, for the value
/// fills (`V1..V4`) and for the fills with a gradient (`D1..D4`, more live state per lane).
pub(crate) trait Isa {
    type V1: Lane;
    type V2: Lane;
    type V3: Lane;
    type V4: Lane;
    type D1: Lane;
    type D2: Lane;
    type D3: Lane;
    type D4: Lane;
    /// The lanes of the value grid fills (one vector).
    type Grid: Lane;
    /// The value batch lanes of 1 to 3 dimensions on CPUs that run more vectors side by
    /// side faster ([`wide_batches`](Self::wide_batches)); instruction sets without such a
    /// choice name `V1..V3` again, so that nothing is compiled twice.
    type W1: Lane;
    type W2: Lane;
    type W3: Lane;
    /// Whether the value batch fills of 1 to 3 dimensions run on `W1..W3` on this CPU (a
    /// run-time answer; `false` where the `W` lanes are the `V` lanes).
    #[inline(always)]
    fn wide_batches() -> bool {
        false
    }
}

/// The batch lanes of an instruction set for dimension `N` with `G` extra outputs (`0`: a
/// value fill; `N`: a fill with a gradient).
pub(crate) trait Batch<const N: usize, const G: usize> {
    type L: Lane;
    /// The lanes used instead of `L` where [`Isa::wide_batches`] (else `L` again).
    type W: Lane;
    /// [`Isa::wide_batches`].
    fn wide() -> bool;
}

macro_rules! batch {
    ($($n:literal, $g:literal => $t:ident, $w:ident;)*) => {$(
        impl<I: Isa> Batch<$n, $g> for I {
            type L = I::$t;
            type W = I::$w;
            #[inline(always)]
            fn wide() -> bool {
                I::wide_batches()
            }
        }
    )*};
}
batch! {
    1, 0 => V1, W1; 2, 0 => V2, W2; 3, 0 => V3, W3; 4, 0 => V4, V4;
    1, 1 => D1, D1; 2, 2 => D2, D2; 3, 3 => D3, D3; 4, 4 => D4, D4;
}

/// An instruction set the fills may be dispatched to at run time: its lane module
/// implements it (the build's own lanes implement it as never available, for builds that
/// cannot dispatch).
pub(crate) trait Dispatched: Isa + Sized {
    /// Whether this CPU and operating system run its code.
    fn available() -> bool;
    /// Runs `job` on these lanes if they are available; gives it back if not.
    fn try_run<J: Job<Self>>(job: J) -> Option<J>;
}

/// A fill ready to run, on the lanes of instruction set `I`. The dispatch layer runs it on
/// one instruction set (inside a `#[target_feature]` function for a dispatched one); the
/// fill's code is the same generic code for all of them.
pub(crate) trait Job<I> {
    fn run(self);
}

/// Two vectors of `L` evaluated side by side. The kernel on one vector is a few long
/// dependency chains (the hash of a 3D corner is three `P` steps of six dependent operations
/// each); two independent halves let the CPU overlap them. Every operation is `L`'s, lane
/// by lane, so the bits are `L`'s.
/// (The fills of x86, aarch64 NEON and wasm32 simd128 use it: `dispatch.rs`.)
#[cfg_attr(
    not(any(
        target_arch = "x86_64",
        target_arch = "x86",
        all(target_arch = "wasm32", target_feature = "simd128"),
        all(target_arch = "aarch64", target_feature = "neon")
    )),
    allow(dead_code)
)]
#[derive(Clone, Copy)]
pub struct Pair<L>(pub(crate) L, pub(crate) L);

impl<L: Lane> Add for Pair<L> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Pair(self.0 + o.0, self.1 + o.1)
    }
}

impl<L: Lane> Sub for Pair<L> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Pair(self.0 - o.0, self.1 - o.1)
    }
}

impl<L: Lane> Mul for Pair<L> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Pair(self.0 * o.0, self.1 * o.1)
    }
}

impl<L: Lane> Div for Pair<L> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        Pair(self.0 / o.0, self.1 / o.1)
    }
}

impl<L: Lane> Lane for Pair<L> {
    type Bits = (L::Bits, L::Bits);
    type Hash = L::PairHash;
    type PairHash = Pair<Self::Hash>;

    #[inline(always)]
    fn splat(v: f32) -> Self {
        Pair(L::splat(v), L::splat(v))
    }
    #[inline(always)]
    fn floor(self) -> Self {
        Pair(self.0.floor(), self.1.floor())
    }
    #[inline(always)]
    fn select_lt(a: Self, b: Self, t: Self, f: Self) -> Self {
        Pair(
            L::select_lt(a.0, b.0, t.0, f.0),
            L::select_lt(a.1, b.1, t.1, f.1),
        )
    }
    #[inline(always)]
    fn select_le(a: Self, b: Self, t: Self, f: Self) -> Self {
        Pair(
            L::select_le(a.0, b.0, t.0, f.0),
            L::select_le(a.1, b.1, t.1, f.1),
        )
    }
    #[inline(always)]
    fn select_ge(a: Self, b: Self, t: Self, f: Self) -> Self {
        Pair(
            L::select_ge(a.0, b.0, t.0, f.0),
            L::select_ge(a.1, b.1, t.1, f.1),
        )
    }
    #[inline(always)]
    fn to_bits(self) -> Self::Bits {
        (self.0.to_bits(), self.1.to_bits())
    }
    #[inline(always)]
    fn flip(self, sign: Self::Bits) -> Self {
        Pair(self.0.flip(sign.0), self.1.flip(sign.1))
    }
    #[inline(always)]
    fn bit_to_sign(b: Self::Bits, bit: u32) -> Self::Bits {
        (L::bit_to_sign(b.0, bit), L::bit_to_sign(b.1, bit))
    }
    #[inline(always)]
    fn hash_bit_to_sign(b: Self::Bits, bit: u32) -> Self::Bits {
        (L::hash_bit_to_sign(b.0, bit), L::hash_bit_to_sign(b.1, bit))
    }
    #[inline(always)]
    fn clamp_nan_high(self, lo: Self, hi: Self) -> Self {
        Pair(
            self.0.clamp_nan_high(lo.0, hi.0),
            self.1.clamp_nan_high(lo.1, hi.1),
        )
    }
    #[inline(always)]
    fn round_small(self) -> Self {
        Pair(self.0.round_small(), self.1.round_small())
    }
    #[inline(always)]
    fn field_to_f32(b: Self::Bits, shift: u32, mask: u32) -> Self {
        Pair(
            L::field_to_f32(b.0, shift, mask),
            L::field_to_f32(b.1, shift, mask),
        )
    }
    #[inline(always)]
    fn gather(self, table: &[u16]) -> Self::Bits {
        (self.0.gather(table), self.1.gather(table))
    }
    const LANES: usize = 2 * L::LANES;
    #[inline(always)]
    fn noise_kernel<S: crate::kernel::Strategy, const N: usize>(
        p: [Self; N],
        off: Option<&[u32; 4]>,
    ) -> Self {
        crate::kernel::noise_split::<L, S, N>(p, off)
    }
    #[inline(always)]
    fn blend_kernel<S: crate::kernel::Strategy, const N: usize>(
        ax: &[crate::kernel::Axis<Self>; N],
        h: &[Self::Bits; crate::kernel::MAX_CORNERS],
    ) -> Self {
        crate::kernel::blend_split::<L, S, N>(ax, h)
    }
    #[inline(always)]
    fn ahead(vectors: usize, dims: usize) -> bool {
        L::ahead(2 * vectors, dims)
    }
    #[inline(always)]
    fn octave_blocks(vectors: usize, dims: usize, grads: bool) -> bool {
        L::octave_blocks(2 * vectors, dims, grads)
    }
    #[inline(always)]
    fn load(s: &[f32]) -> Self {
        match s.get(L::LANES..Self::LANES) {
            Some(hi) => Pair(L::load(s), L::load(hi)),
            None => Self::splat(0.0),
        }
    }
    #[inline(always)]
    fn store(self, out: &mut [f32]) {
        if out.len() >= Self::LANES {
            let (lo, hi) = out.split_at_mut(L::LANES);
            self.0.store(lo);
            self.1.store(hi);
        }
    }
    #[inline(always)]
    fn load_bits(s: &[u32]) -> Self::Bits {
        match s.get(L::LANES..Self::LANES) {
            Some(hi) => (L::load_bits(s), L::load_bits(hi)),
            None => Self::splat(0.0).to_bits(),
        }
    }
    #[inline(always)]
    fn store_bits(b: Self::Bits, out: &mut [u32]) {
        if out.len() >= Self::LANES {
            let (lo, hi) = out.split_at_mut(L::LANES);
            L::store_bits(b.0, lo);
            L::store_bits(b.1, hi);
        }
    }
    #[inline(always)]
    fn from_bits(b: Self::Bits) -> Self {
        Pair(L::from_bits(b.0), L::from_bits(b.1))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Pair(self.0.abs(), self.1.abs())
    }
}

wide_cfg! {
    u16_lanes: {
        impl_lane!(f32x4, u32x4, 4, FloatHash<f32x4>, U16Hash);
    } else {
        impl_lane!(f32x4, u32x4, 4, FloatHash<f32x4>, Pair<FloatHash<f32x4>>);
    }
}
wide_cfg! {
    split_f32x8: {
        impl_lane!(f32x8, u32x8, 8, U16Hash, Pair<U16Hash>);
    } else {
        impl_lane!(f32x8, u32x8, 8, FloatHash<f32x8>, Pair<FloatHash<f32x8>>);
    }
}
impl_lane!(
    f32x16,
    u32x16,
    16,
    FloatHash<f32x16>,
    Pair<FloatHash<f32x16>>
);

/// The test of a [`HashLanes`] implementation: every chain step the kernel can ask for,
/// `P(i + o + h)` for `i, h` in `0..=60` and `o` in `{0, 1}` (so every argument in
/// `0..=121`), and the first step of a chain (`h` = [`HashLanes::zero`]). `run` is generic
/// code, for a lane module's test to call inside its entry point; `check` compares.
#[cfg(test)]
pub(crate) mod hash_check {
    extern crate std;
    use super::{HashLanes, Lane, MAX_LANES};
    use std::vec::Vec;

    /// The lane `k` index of round `base`: `base + k`, or `base` past 60.
    fn index(base: i32, k: usize) -> i32 {
        let v = base + k as i32;
        if v <= 60 { v } else { base }
    }

    /// The first index a hash domain takes: -61 where it takes the kernel's signed index
    /// ([`HashLanes::SIGNED_INDEX`]), else 0.
    fn lowest(signed: bool) -> i32 {
        if signed { -61 } else { 0 }
    }

    /// The rounds of [`run_hash`] from index `lo` on `lanes` lanes, each of 2 offsets and
    /// 62 previous hashes (none, and 0..=60).
    fn rows(lanes: usize, lo: i32) -> usize {
        (60 - lo) as usize / lanes + 1
    }

    /// Runs every step on `L`'s own hash, with the indices `i` across the lanes; appends
    /// the bits of every lane of every step to `out`; returns the number of lanes.
    #[inline(always)]
    pub(crate) fn run<L: Lane>(out: &mut Vec<u32>) -> usize {
        run_hash::<L, L::Hash>(out)
    }

    /// [`run`] on the hash `H` of lanes `L` (one `L` need not use): the indices `0..=60`,
    /// and from -61 where `H` takes signed ones.
    #[inline(always)]
    pub(crate) fn run_hash<L: Lane, H: HashLanes<L>>(out: &mut Vec<u32>) -> usize {
        for base in (lowest(H::SIGNED_INDEX)..=60).step_by(L::LANES) {
            let i: [f32; MAX_LANES] = core::array::from_fn(|k| index(base, k) as f32);
            let ix = H::index(L::load(&i));
            for o in 0..=1 {
                for h in [None].into_iter().chain((0..=60u32).map(Some)) {
                    let hx = match h {
                        None => H::zero(),
                        Some(h) => H::index(L::splat(h as f32)),
                    };
                    let mut b = [0u32; MAX_LANES];
                    L::store_bits(H::step(ix, o, hx).bits(), &mut b);
                    out.extend_from_slice(&b[..L::LANES]);
                }
            }
        }
        L::LANES
    }

    /// Checks what [`run`] gave on `lanes` lanes: the low six bits are the hash of the
    /// index mod 61, and the bits above them are the same in every lane of every step.
    /// Whether the run began at a signed index is read from its length (the two lengths
    /// differ for every width up to 61 lanes; any other length fails).
    pub(crate) fn check(name: &str, lanes: usize, got: &[u32]) {
        let step = 2 * 62 * lanes;
        let lo = if got.len() == rows(lanes, -61) * step {
            -61
        } else {
            0
        };
        assert_eq!(got.len(), rows(lanes, lo) * step, "{name}: steps");
        let mut rows = got.chunks_exact(lanes);
        let high = got[0] & !0x3F;
        for base in (lo..=60).step_by(lanes) {
            for o in 0..=1u32 {
                for h in [None].into_iter().chain((0..=60u32).map(Some)) {
                    let row = rows.next().expect("too few steps");
                    for (k, &b) in row.iter().enumerate() {
                        let i = index(base, k);
                        let v = (i + o as i32 + h.unwrap_or(0) as i32).rem_euclid(61) as u32;
                        let want = crate::hash::perm(v);
                        assert_eq!(b & 0x3F, want, "{name}: P({i} + {o} + {h:?}), lane {k}");
                        assert_eq!(b & !0x3F, high, "{name}: stray bits, lane {k}");
                    }
                }
            }
        }
        assert!(rows.next().is_none(), "{name}: too many steps");
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;

    fn same(want: f32, got: f32) -> bool {
        (want.is_nan() && got.is_nan()) || want.to_bits() == got.to_bits()
    }

    /// The hash on every width (the integer hash of the scalar lane, the float hash of the
    /// vectors, and two vectors side by side).
    #[test]
    fn hash_every_argument_every_width() {
        for (name, run) in [
            (
                "f32",
                hash_check::run::<f32> as fn(&mut std::vec::Vec<u32>) -> usize,
            ),
            ("f32x4", hash_check::run::<f32x4>),
            ("f32x8", hash_check::run::<f32x8>),
            ("f32x16", hash_check::run::<f32x16>),
            ("Pair<f32x4>", hash_check::run::<Pair<f32x4>>),
            ("Pair<f32x8>", hash_check::run::<Pair<f32x8>>),
            ("Pair<Pair<f32x4>>", hash_check::run::<Pair<Pair<f32x4>>>),
            // The float hash of every width also where a width hashes in `u16` lanes.
            (
                "FloatHash<f32x4>",
                hash_check::run_hash::<f32x4, FloatHash<f32x4>>,
            ),
            (
                "FloatHash<f32x8>",
                hash_check::run_hash::<f32x8, FloatHash<f32x8>>,
            ),
        ] {
            let mut got = std::vec::Vec::new();
            let lanes = run(&mut got);
            hash_check::check(name, lanes, &got);
        }
    }

    /// The reduction of the 16-bit hashes is exact for every `u16` (so for every `v*v` they
    /// can see, up to 121^2, and more: [`Int16Hash`] relies on it for any bits).
    #[test]
    fn mod61_by_multiply_high() {
        for x in 0..=u32::from(u16::MAX) {
            assert_eq!(
                (x * u32::from(MOD61_MUL)) >> (16 + MOD61_SHIFT),
                x / 61,
                "{x}"
            );
        }
    }

    /// The integer hashes (the scalar lane's on 32-bit Arm and on x86) on every argument,
    /// on any host.
    #[test]
    fn int_hash_every_argument() {
        let mut got = std::vec::Vec::new();
        let lanes = hash_check::run_hash::<f32, IntHash>(&mut got);
        hash_check::check("IntHash", lanes, &got);
        let mut got = std::vec::Vec::new();
        let lanes = hash_check::run_hash::<f32, Int16Hash>(&mut got);
        hash_check::check("Int16Hash", lanes, &got);
    }

    /// [`Int16Hash`] on the signed indices the kernel gives it (`-61..=60`, before the
    /// Euclidean fix-up): every step equals the reference hash of the index mod 61.
    #[test]
    fn int16_hash_signed_index() {
        for r in -61..=60i32 {
            let i = Int16Hash::index(r as f32);
            for o in 0..=1u32 {
                for h in [None].into_iter().chain((0..=60u32).map(Some)) {
                    let hx = h.map_or(Int16Hash::zero(), |h| Int16Hash::index(h as f32));
                    let want = crate::hash::perm(r.rem_euclid(61) as u32 + o + h.unwrap_or(0));
                    let got = Int16Hash::step(i, o, hx).bits();
                    assert_eq!(got, want, "r {r}, o {o}, h {h:?}");
                }
            }
        }
    }

    /// [`Int16Hash::first`] on every index `index_at` can give (`-33..=32`), then every
    /// step after it on every such index: each equals the reference chain of the indices
    /// mod 61, as `first` does nothing but leave the reduction to that step.
    #[test]
    fn int16_hash_first_step() {
        for r in -33..=32i32 {
            let i = Int16Hash::index(r as f32);
            for o in 0..=1u32 {
                let h = Int16Hash::first(i, o);
                let ph = crate::hash::perm(r.rem_euclid(61) as u32 + o);
                assert!(h.bits() <= 111, "first({r}, {o}) = {}", h.bits());
                assert_eq!(h.bits() % 61, ph, "first({r}, {o})");
                for s in -33..=32i32 {
                    for o2 in 0..=1u32 {
                        let got = Int16Hash::step(Int16Hash::index(s as f32), o2, h).bits();
                        let want = crate::hash::perm(s.rem_euclid(61) as u32 + o2 + ph);
                        assert_eq!(got, want, "step({s}, {o2}, first({r}, {o}))");
                    }
                }
            }
        }
    }

    /// [`Int16Hash`] cannot overflow whatever bits its index is given (every `f32` lane
    /// value a broken invariant could pass): in a debug build of the tests, whose
    /// arithmetic is checked for overflow, and by the hash staying in `0..=60`.
    #[test]
    fn int16_hash_any_index() {
        for bits in (0..=u32::MAX)
            .step_by(4099)
            .chain([0x7FC0_0000, 0xFF80_0000, 0x7F80_0000])
        {
            let i = Int16Hash::index(f32::from_bits(bits));
            let mut h = Int16Hash::zero();
            for o in [0, 1, 1, 0] {
                h = Int16Hash::step(i, o, h);
                assert!(h.bits() <= 60, "{bits:#x}");
            }
        }
    }

    /// The last step of the kernel's `mod 61` on every value it can see (the integers
    /// `-61..=60` and -0), on the scalar lane (on x86 its own form in 3D and 4D) and the
    /// vectors.
    #[test]
    fn add61_if_negative_every_value() {
        let xs = [-0.0f32].into_iter().chain((-61..=60).map(|r| r as f32));
        for x in xs {
            let want = if x < 0.0 { x + 61.0 } else { x + 0.0 };
            let w = want.to_bits();
            for dims in 1..=4 {
                assert_eq!(x.add61_if_negative(dims).to_bits(), w, "f32 {x:?}, {dims}D");
            }
            let x8 = f32x8::splat(x).add61_if_negative(3).to_array();
            let x16 = f32x16::splat(x).add61_if_negative(3).to_array();
            assert!(
                x8.iter().chain(&x16).all(|v| v.to_bits() == w),
                "vector {x:?}"
            );
        }
    }

    /// Every width's floor against `libm::floorf` on 16 consecutive patterns from `b`, and
    /// [`Lane::fraction_and_floor`] (every width's with `widths`).
    fn check16(b: u32, widths: bool) {
        let xs: [f32; 16] = core::array::from_fn(|k| f32::from_bits(b.wrapping_add(k as u32)));
        let want = xs.map(libm::floorf);
        let (mut x4, mut x8) = ([0f32; 16], [0f32; 16]);
        for (o, c) in x4.chunks_exact_mut(4).zip(xs.chunks_exact(4)) {
            o.copy_from_slice(&Lane::floor(f32x4::from(*c.first_chunk::<4>().unwrap())).to_array());
        }
        for (o, c) in x8.chunks_exact_mut(8).zip(xs.chunks_exact(8)) {
            o.copy_from_slice(&Lane::floor(f32x8::from(*c.first_chunk::<8>().unwrap())).to_array());
        }
        let x16 = Lane::floor(f32x16::from(xs)).to_array();
        for k in 0..16 {
            let x = xs[k];
            let bits = x.to_bits();
            assert!(same(want[k], Lane::floor(x)), "floor({x:e} = {bits:08x})");
            assert!(same(want[k], x4[k]), "x4 floor({x:e} = {bits:08x})");
            assert!(same(want[k], x8[k]), "x8 floor({x:e} = {bits:08x})");
            assert!(same(want[k], x16[k]), "x16 floor({x:e} = {bits:08x})");
        }
        check_fraction_and_floor(&xs, &want, widths);
    }

    /// [`Lane::fraction_and_floor`] against its definition on the floors `fl` of `xs`
    /// (`libm::floorf`): the fraction's bits, and the clamped floor as a value (a zero may
    /// have either sign); of `f32`, and with `widths` of every width (whose default is
    /// checked through `floor`, so the exhaustive sweep leaves them out to save time).
    fn check_fraction_and_floor(xs: &[f32; 16], fl: &[f32; 16], widths: bool) {
        let check = |name: &str, k: usize, (f, l): (f32, f32)| {
            let (x, fl) = (xs[k], fl[k]);
            let want_l = if fl.is_nan() {
                CLAMP
            } else {
                fl.clamp(-CLAMP, CLAMP)
            };
            let bits = x.to_bits();
            assert!(
                same(x - fl, f),
                "{name} fraction({x:e} = {bits:08x}): {f:e}"
            );
            assert!(
                l == want_l,
                "{name} clamped floor({x:e} = {bits:08x}): {l:e}"
            );
        };
        for (k, x) in xs.iter().enumerate() {
            check("f32", k, x.fraction_and_floor());
        }
        if !widths {
            return;
        }
        macro_rules! width {
            ($t:ty, $n:literal) => {
                for (j, c) in xs.chunks_exact($n).enumerate() {
                    let (f, l) = <$t>::from(*c.first_chunk::<$n>().unwrap()).fraction_and_floor();
                    let (f, l) = (f.to_array(), l.to_array());
                    for k in 0..$n {
                        check(stringify!($t), j * $n + k, (f[k], l[k]));
                    }
                }
            };
        }
        width!(f32x4, 4);
        width!(f32x8, 8);
        width!(f32x16, 16);
    }

    /// Every floor (scalar, and each lane width on this build's backend) agrees with
    /// `libm::floorf` on a spread of bit patterns: every pattern with a stride, and floats
    /// with exponent near the integers, densely.
    #[test]
    fn floor_matches_libm() {
        let mut b = 0u32;
        loop {
            check16(b, true);
            check16(b ^ SIGN, true);
            match b.checked_add(65_521 * 16) {
                Some(n) => b = n,
                None => break,
            }
        }
        for e in 126u32..=150 {
            for m in (0..1u32 << 23).step_by(251 * 16) {
                check16((e << 23) | m, true);
                check16(SIGN | (e << 23) | m, true);
            }
        }
        for x in [
            0.0f32,
            -0.0,
            1e-45,
            -1e-45,
            0.5,
            -0.5,
            0.999_999_94,
            -0.999_999_94,
            8_388_607.5,
            -8_388_607.5,
            8_388_608.0,
            -8_388_608.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ] {
            check16(x.to_bits(), true);
        }
    }

    /// All 2^32 patterns, every width; slow in debug, so run on demand:
    /// `cargo test --release -- --ignored`.
    #[test]
    #[ignore = "exhaustive: run with --release --ignored"]
    fn floor_matches_libm_exhaustive() {
        // One share of the 2^28 blocks of 16 per core (no other test of this binary is slow).
        let threads = std::thread::available_parallelism()
            .map_or(2, |n| n.get())
            .min(8) as u64;
        let blocks = 1u64 << 28;
        std::thread::scope(|s| {
            for t in 0..threads {
                s.spawn(move || {
                    for block in blocks * t / threads..blocks * (t + 1) / threads {
                        check16((block * 16) as u32, false);
                    }
                });
            }
        });
    }
}
