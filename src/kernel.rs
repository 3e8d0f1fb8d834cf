//! The one noise kernel: generic over the lane width (`L`), the hash strategy (`S`) and the
//! dimension (`N`). Every public function is an instance of [`noise`].
//!
//! The order of every floating-point operation is the one docs/SPEC.md section 3 fixes; the
//! hash arithmetic is exact (all values are small integers held in `f32`), so its order
//! is free.
//!
//! Inlining: the kernel and the fills around it are `#[inline(always)]` in optimized
//! builds (so that each fill is one loop on its lanes, inside its `#[target_feature]`
//! entry where there is one) and only `#[inline]` with `debug_assertions`. Unoptimized,
//! everything forced inline gives every temporary of every inlined variant its own stack
//! slot: in the debug build, the AVX2 derivative fill reserved 2.1 MB of stack (its
//! `sub $N, %rsp` in `objdump -d` of the test binary), and `cargo test` overflowed a
//! test thread's 2 MiB stack. The lane types' own methods stay `#[inline(always)]`.

use crate::hash::{CELLS, PERIOD, ROW};
use crate::lane::{HashLanes, INV61, Lane, Pair};

/// Most corners a kernel has (4D).
pub(crate) const MAX_CORNERS: usize = 16;

/// `[f::<.., 0>(args), .., f::<.., 15>(args)]`: one call per corner with the corner index
/// as a const parameter, so that nothing depends on the unroller.
macro_rules! per_corner {
    ($f:ident::<$($g:ty),*>($($arg:expr),*)) => {
        [
            $f::<$($g,)* 0>($($arg),*), $f::<$($g,)* 1>($($arg),*),
            $f::<$($g,)* 2>($($arg),*), $f::<$($g,)* 3>($($arg),*),
            $f::<$($g,)* 4>($($arg),*), $f::<$($g,)* 5>($($arg),*),
            $f::<$($g,)* 6>($($arg),*), $f::<$($g,)* 7>($($arg),*),
            $f::<$($g,)* 8>($($arg),*), $f::<$($g,)* 9>($($arg),*),
            $f::<$($g,)* 10>($($arg),*), $f::<$($g,)* 11>($($arg),*),
            $f::<$($g,)* 12>($($arg),*), $f::<$($g,)* 13>($($arg),*),
            $f::<$($g,)* 14>($($arg),*), $f::<$($g,)* 15>($($arg),*),
        ]
    };
}
pub(crate) use per_corner;

/// Per-axis terms of one coordinate.
///
/// (`pub` in this private module, like [`Strategy`], so that `Lane::blend_kernel` can name
/// it; nothing outside the crate can.)
#[derive(Clone, Copy)]
pub struct Axis<L> {
    /// Distance to the lower lattice plane, `c - floor(c)`.
    pub(crate) f: L,
    /// Distance to the upper lattice plane, `f - 1`.
    pub(crate) f1: L,
    /// Quintic fade of `f`.
    pub(crate) s: L,
    /// Lattice index `floor(clamp(c)) mod 61`, an integer in `0..=60` held in an `f32`;
    /// finite also for NaN input (whose result is NaN anyway).
    pub(crate) i: L,
}

impl<L: Lane> Axis<L> {
    /// All terms zero (an initial value for arrays).
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    pub(crate) fn zero() -> Self {
        let zero = L::splat(0.0);
        Axis {
            f: zero,
            f1: zero,
            s: zero,
            i: zero,
        }
    }
}

/// The per-axis terms of coordinate `c` (docs/SPEC.md sections 1 and 3), for a kernel of
/// `dims` axes ([`Lane::add61_if_negative`] may take its form from it).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn axis<L: Lane>(c: L, dims: usize) -> Axis<L> {
    axis_r(c, dims).0
}

/// [`axis`], and its index before the Euclidean fix-up: an integer in `-61..=60`, congruent
/// to [`Axis::i`] mod 61 (for hash domains that take it, [`HashLanes::SIGNED_INDEX`]; the
/// compiler drops whichever of the two is unused).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn axis_r<L: Lane>(c: L, dims: usize) -> (Axis<L>, L) {
    let (f, l) = c.fraction_and_floor();
    let f1 = f - L::splat(1.0);
    let s = ((f * f) * f) * ((f * ((f * L::splat(6.0)) - L::splat(15.0))) + L::splat(10.0));
    // Euclidean `l mod 61`, exact: `q` is the rounded quotient of `n`, a value within 1
    // of `l` (`Lane::near_floor`: `l`, or the clamped `c` where that is ready sooner), off
    // by at most 0.033 before rounding (|n/61| < 2^18.1), so `n - 61q` lies in
    // -31.5..=31.5 and `r = l - 61q` is exact (integers below 2^24) and in -33..=32.
    let q = (c.near_floor(l) * L::splat(INV61)).round_small();
    let r = l - q * L::splat(61.0);
    let i = r.add61_if_negative(dims);
    (Axis { f, f1, s, i }, r)
}

/// `v mod 61` for integer-valued lanes `0 <= v <= 121`; for `-61 <= v < 0`, `v` itself
/// (congruent, as a signed index needs: [`shift`]).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn wrap61<L: Lane>(v: L) -> L {
    v - L::select_ge(v, L::splat(61.0), L::splat(61.0), L::splat(0.0))
}

/// Where [`Strategy::corners`]' indices are the kernel's: the coordinates, and the seed's
/// offsets if any.
pub(crate) type At<'a, L, const N: usize> = Option<(&'a [L; N], Option<&'a [u32; 4]>)>;

/// How the corner hashes of a cell are obtained.
///
/// (`pub` in this private module, like [`Lane`], so that `Lane::noise_kernel` can name it;
/// nothing outside the crate can.)
pub trait Strategy {
    /// Bit of `corners()[c]` that holds the x gradient sign of corner `c`; the y, z and w
    /// signs follow in the next bits.
    const BASE: [u32; MAX_CORNERS];
    /// Whether [`corners`](Self::corners) gives one hash per corner in `0..=60` in the
    /// low bits of its lanes (so its signs may be read by [`Lane::hash_bit_to_sign`]).
    const ONE_HASH: bool;
    /// Whether the value fills may hash one vector ahead with this strategy, where the
    /// lanes ask for it ([`Lane::ahead`]): the compute's chains are long enough to gain;
    /// the gathers were level or slower (AVX2 3D, AVX-512 3D; `cd compare &&
    /// COMPARE_FILTER=sources cargo bench --bench compare`, docs/performance-zen5.md).
    const AHEAD: bool;

    /// The hashes of the `2^N` corners of the cell with lattice indices `i` (each in
    /// `0..=60`; in `-61..=60` where [`signed_index`](Self::signed_index)). Corner `c` has
    /// offset `(c >> k) & 1` on axis `k`. `at`: where `i` are the kernel's indices (signed
    /// ones in `-33..=32`: [`axis_r`], [`shift`]), the coordinates they are of and the
    /// seed's offsets they are shifted by, for [`HashLanes::index_at`] and
    /// [`HashLanes::first`]; `None` for other indices (a grid's). `lookup`: the signs are
    /// read by [`Lane::hash_bit_to_sign`] ([`sign_lookup`]), so a one-hash strategy lays the
    /// hashes out by [`HashLanes::sign_bits`], else by [`HashLanes::bits`].
    fn corners<L: Lane, const N: usize>(
        i: &[L; N],
        at: At<'_, L, N>,
        lookup: bool,
    ) -> [L::Bits; MAX_CORNERS];

    /// Whether [`corners`](Self::corners) takes the indices before the Euclidean fix-up
    /// (in `-61..=60`, [`axis_r`]) instead of [`Axis::i`]: where the hash domain's steps
    /// depend on the index mod 61 only ([`HashLanes::SIGNED_INDEX`]).
    #[inline(always)]
    fn signed_index<L: Lane>() -> bool {
        false
    }
}

/// The hash evaluated in the lanes: no memory reads.
pub(crate) enum Compute {}

impl Strategy for Compute {
    const BASE: [u32; MAX_CORNERS] = [0; MAX_CORNERS];
    const ONE_HASH: bool = true;
    const AHEAD: bool = true;

    #[inline(always)]
    fn signed_index<L: Lane>() -> bool {
        <L::Hash as HashLanes<L>>::SIGNED_INDEX
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn corners<L: Lane, const N: usize>(
        i: &[L; N],
        at: At<'_, L, N>,
        lookup: bool,
    ) -> [L::Bits; MAX_CORNERS] {
        // Each corner's chain on its own, innermost (last axis) first; the corner is a
        // const parameter, so the code is straight-line and the chain prefixes that corners
        // share are computed once (common subexpressions of pure arithmetic). `first`: the
        // indices are the kernel's, so a chain of two or more may start with `first`.
        #[cfg_attr(not(debug_assertions), inline(always))]
        #[cfg_attr(debug_assertions, inline)]
        fn chain<L: Lane, const N: usize, const C: usize>(
            i: &[L::Hash; N],
            first: bool,
            lookup: bool,
        ) -> L::Bits {
            let mut h = L::Hash::zero();
            if const { C < 1 << N } {
                // The last axis' step, then the others' (the loop of one step less).
                let o = ((C >> (N - 1)) & 1) as u32;
                h = if first && const { N > 1 } {
                    L::Hash::first(i[N - 1], o)
                } else {
                    L::Hash::step(i[N - 1], o, h)
                };
                for k in (0..N - 1).rev() {
                    h = L::Hash::step(i[k], ((C >> k) & 1) as u32, h);
                }
            }
            if lookup { h.sign_bits() } else { h.bits() }
        }
        // The indices in the lanes' hash domain (plain loop, as in `cell`).
        let mut ix = [L::Hash::zero(); N];
        for k in 0..N {
            ix[k] = match at {
                Some((x, off)) => L::Hash::index_at(i[k], x[k], off.map(|o| o[k]), N),
                None => L::Hash::index(i[k]),
            };
        }
        per_corner!(chain::<L, N>(&ix, at.is_some(), lookup))
    }
}

/// The hash read from the baked tables: one packed 2D cell per (z, w) corner pair, plus
/// one row entry per 3D/4D chain step (the paper's "3D from two 2D lookups").
pub(crate) enum Table {}

impl Strategy for Table {
    const BASE: [u32; MAX_CORNERS] = [0, 4, 8, 12, 0, 4, 8, 12, 0, 4, 8, 12, 0, 4, 8, 12];
    const ONE_HASH: bool = false;
    const AHEAD: bool = false;

    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn corners<L: Lane, const N: usize>(
        i: &[L; N],
        at: At<'_, L, N>,
        lookup: bool,
    ) -> [L::Bits; MAX_CORNERS] {
        // (`lookup` is never set: the packed entries are not one hash per corner.)
        let _ = (at, lookup);
        let row0 = i[0] * L::splat(PERIOD as f32);
        let mut out = [L::splat(0.0).to_bits(); MAX_CORNERS];
        if N == 1 {
            // H1(x) = H2(x, 0): the y = 0 corners of cell (x, 0).
            let e = row0.gather(&CELLS);
            out[0] = e;
            out[1] = e;
            return out;
        }
        // One packed 2D cell per corner combination `j` of the axes 2.. (axis 2 at bit 0):
        // H3(x, y, z) = H2(x, (y + P(z)) mod 61), and H4 one step deeper. As in
        // `Compute`, loops with constant trip counts, shared lookups merged by the compiler.
        for j in 0..1 << N.saturating_sub(2) {
            let mut acc = L::splat(0.0);
            for k in (2..N).rev() {
                let row = wrap61(i[k] + acc).gather(&ROW);
                acc = L::field_to_f32(row, 8 * ((j >> (k - 2)) & 1) as u32, 0xFF);
            }
            let y = if N == 2 { i[1] } else { wrap61(i[1] + acc) };
            let e = (row0 + y).gather(&CELLS);
            for c in 0..4 {
                out[4 * j + c] = e;
            }
        }
        out
    }
}

/// The value of corner `C`: its signed distances summed left to right,
/// `((dx + dy) + dz) + dw`; zero for the corners a dimension does not have.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn corner<L: Lane, S: Strategy, const N: usize, const C: usize>(
    ax: &[Axis<L>; N],
    h: &[L::Bits; MAX_CORNERS],
    lookup: bool,
) -> L {
    // (Plain code, no closures, in the kernel: a closure cannot be `#[inline(always)]` on
    // stable Rust, and the AVX2 path of `avx2.rs` needs the kernel inlined into its
    // `#[target_feature]` entry function.)
    if const { C >= 1 << N } {
        return L::splat(0.0);
    }
    let mut sum = corner_term::<L, S, C>(&ax[0], h, 0, lookup);
    if const { N <= 2 } {
        for (k, a) in ax.iter().enumerate().skip(1) {
            sum = sum + corner_term::<L, S, C>(a, h, k, lookup);
        }
    } else {
        // An index loop in 3D and 4D: with one codegen unit (and so with LTO) LLVM left
        // the iterator loop above rolled in `noise3`, which kept the corner hashes in
        // memory and a loop of `noise3` over points unvectorized (43 ns per point instead
        // of 13, `compare`'s scalar-loop row with `--profile bench-lto`). In 1D and 2D the
        // iterator loop is kept: the index loop cost 1 to 2% in the 2D loop.
        #[allow(clippy::needless_range_loop)]
        for k in 1..N {
            sum = sum + corner_term::<L, S, C>(&ax[k], h, k, lookup);
        }
    }
    sum
}

/// Corner `C`'s distance on axis `k`, signed by its gradient component.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn corner_term<L: Lane, S: Strategy, const C: usize>(
    a: &Axis<L>,
    h: &[L::Bits; MAX_CORNERS],
    k: usize,
    lookup: bool,
) -> L {
    let d = if (C >> k) & 1 == 0 { a.f } else { a.f1 };
    d.flip(sign::<L, S, C>(h, k, lookup))
}

/// Corner `C`'s gradient sign on axis `k`, as a sign-bit mask; with `lookup`
/// ([`sign_lookup`]) by [`Lane::hash_bit_to_sign`].
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn sign<L: Lane, S: Strategy, const C: usize>(
    h: &[L::Bits; MAX_CORNERS],
    k: usize,
    lookup: bool,
) -> L::Bits {
    let bit = S::BASE[C] + k as u32;
    if lookup {
        L::hash_bit_to_sign(h[C], bit)
    } else {
        L::bit_to_sign(h[C], bit)
    }
}

/// Whether the kernel reads the gradient signs by [`Lane::hash_bit_to_sign`]: where `S`
/// gives one hash per corner ([`Strategy::ONE_HASH`]) in a domain of `L` that asks for it
/// in a kernel of `N` axes ([`HashLanes::byte_signs`]).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn sign_lookup<L: Lane, S: Strategy, const N: usize>() -> bool {
    S::ONE_HASH && <L::Hash as HashLanes<L>>::byte_signs(N)
}

/// `a + t*(b - a)`.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn lerp<L: Lane>(t: L, a: L, b: L) -> L {
    a + t * (b - a)
}

/// The lattice index `i` shifted by a seed's offset `o` (`0..61`): `(i + o) mod 61`
/// (docs/SPEC.md section 6). A signed index ([`Strategy::signed_index`], the kernel's
/// `-33..=32`, [`axis_r`]) stays one in that range, congruent to that: `i + o` lies in
/// `-33..=92`, and 61 comes off from 33 up (from 61 up for a Euclidean one, as [`wrap61`]).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn shift<L: Lane, S: Strategy>(i: L, o: u32) -> L {
    // `wrap61`'s form, with the signed index's threshold.
    let from = if S::signed_index::<L>() { 33.0 } else { 61.0 };
    let v = i + L::splat(o as f32);
    v - L::select_ge(v, L::splat(from), L::splat(61.0), L::splat(0.0))
}

/// The offsets as the kernel takes them: `None` for a seed without offsets (seed 0), so
/// that such calls do no index shift at all.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn seed_offsets(off: &[u32; 4]) -> Option<&[u32; 4]> {
    (*off != [0; 4]).then_some(off)
}

/// The per-axis terms of the point `p` and the corner hashes of its cell (laid out as `S`
/// lays them out), with the lattice offsets `off` of a seed, or none (`None`: the unseeded
/// noise, with no index shift at all, so that the unseeded paths compile to what they were
/// without seeds).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn cell<L: Lane, S: Strategy, const N: usize>(
    p: [L; N],
    off: Option<&[u32; 4]>,
) -> ([Axis<L>; N], [L::Bits; MAX_CORNERS]) {
    // Plain loops, not `array::map`: `map` is not always inlined, and then the arrays
    // go through memory (measured: a quarter of the scalar instructions).
    let mut ax = [Axis::zero(); N];
    let mut idx = [L::splat(0.0); N];
    for k in 0..N {
        let (a, r) = axis_r(p[k], N);
        ax[k] = a;
        idx[k] = if S::signed_index::<L>() { r } else { a.i };
    }
    if let Some(off) = off {
        for k in 0..N {
            idx[k] = shift::<L, S>(idx[k], off[k]);
        }
    }
    (
        ax,
        S::corners::<L, N>(&idx, Some((&p, off)), sign_lookup::<L, S, N>()),
    )
}

/// Modified noise of dimension `N` at the point `p`, lane by lane, with the lattice
/// offsets `off` of a seed (`None` for the unseeded noise).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn noise<L: Lane, S: Strategy, const N: usize>(p: [L; N], off: Option<&[u32; 4]>) -> L {
    L::noise_kernel::<S, N>(p, off)
}

/// [`noise`] on one vector of lanes (every lane type but [`Pair`]).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn noise_whole<L: Lane, S: Strategy, const N: usize>(
    p: [L; N],
    off: Option<&[u32; 4]>,
) -> L {
    let (ax, h) = cell::<L, S, N>(p, off);
    blend_whole::<L, S, N>(&ax, &h)
}

/// [`noise`] on two vectors side by side ([`Pair`]): their cells together (so that the
/// hash runs in `L`'s pair domain, the AVX2 and SSE2 lanes' 16-bit lanes), then each half
/// blended on its own ([`blend_split`]).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn noise_split<L: Lane, S: Strategy, const N: usize>(
    p: [Pair<L>; N],
    off: Option<&[u32; 4]>,
) -> Pair<L> {
    let (ax, h) = cell::<Pair<L>, S, N>(p, off);
    blend_split::<L, S, N>(&ax, &h)
}

/// The value of one vector from its cell's axis terms and corner hashes ([`blend`] with
/// the kernel's choice of sign reading).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn blend_whole<L: Lane, S: Strategy, const N: usize>(
    ax: &[Axis<L>; N],
    h: &[L::Bits; MAX_CORNERS],
) -> L {
    blend::<L, S, N>(ax, h, sign_lookup::<L, S, N>())
}

/// The value of two vectors side by side ([`Pair`]) from their cells' axis terms and
/// corner hashes: each half blended on its own, so that one half's corner values are live
/// at a time, not both. The operations are those of [`blend_whole`] on each half, so are
/// the bits. With the AVX2 lanes, fewer stack spills: `fill3` 37.4 to 36.4 instructions
/// per sample, `fill2` 17.5 to 16.9 (`cargo bench --bench instructions`).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn blend_split<L: Lane, S: Strategy, const N: usize>(
    ax: &[Axis<Pair<L>>; N],
    h: &[<Pair<L> as Lane>::Bits; MAX_CORNERS],
) -> Pair<L> {
    let mut a0 = [Axis::zero(); N];
    let mut a1 = [Axis::zero(); N];
    for k in 0..N {
        let a = ax[k];
        a0[k] = Axis {
            f: a.f.0,
            f1: a.f1.0,
            s: a.s.0,
            i: a.i.0,
        };
        a1[k] = Axis {
            f: a.f.1,
            f1: a.f1.1,
            s: a.s.1,
            i: a.i.1,
        };
    }
    let z = L::splat(0.0).to_bits();
    let mut h0 = [z; MAX_CORNERS];
    let mut h1 = [z; MAX_CORNERS];
    for c in 0..MAX_CORNERS {
        h0[c] = h[c].0;
        h1[c] = h[c].1;
    }
    let lookup = sign_lookup::<Pair<L>, S, N>();
    let v0 = blend::<L, S, N>(&a0, &h0, lookup);
    let v1 = blend::<L, S, N>(&a1, &h1, lookup);
    Pair(v0, v1)
}

/// The corner hashes of the cell of `p` (laid out as `S` lays them out), with a seed's
/// lattice offsets `off`: the first half of [`noise`], for fills that hash one vector
/// ahead ([`noise_ahead`]).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn hashes<L: Lane, S: Strategy, const N: usize>(
    p: [L; N],
    off: Option<&[u32; 4]>,
) -> [L::Bits; MAX_CORNERS] {
    cell::<L, S, N>(p, off).1
}

/// [`noise`] at `p` from the corner hashes of its cell ([`hashes`] of `p` with the same
/// offsets): the same operations, so the same bits.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn noise_ahead<L: Lane, S: Strategy, const N: usize>(
    p: [L; N],
    h: &[L::Bits; MAX_CORNERS],
) -> L {
    let mut ax = [Axis::zero(); N];
    for k in 0..N {
        ax[k] = axis(p[k], N);
    }
    L::blend_kernel::<S, N>(&ax, h)
}

/// Modified noise of dimension `N` at `p` and its analytic gradient (docs/SPEC.md section
/// 5): the same kernel, carrying each corner's gradient components through the same
/// interpolations. The value has the bits of [`noise`].
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn noise_d<L: Lane, S: Strategy, const N: usize>(
    p: [L; N],
    off: Option<&[u32; 4]>,
) -> (L, [L; N]) {
    let (ax, h) = cell::<L, S, N>(p, off);
    let lookup = sign_lookup::<L, S, N>();
    let v = per_corner!(corner::<L, S, N>(&ax, &h, lookup));
    let zero = L::splat(0.0);
    let mut g = [[zero; MAX_CORNERS]; N];
    for (k, gk) in g.iter_mut().enumerate() {
        *gk = per_corner!(corner_slope::<L, S, N>(&h, k, lookup));
    }
    let (mut s, mut ds) = ([zero; N], [zero; N]);
    for k in 0..N {
        s[k] = ax[k].s;
        ds[k] = fade_slope(ax[k].f, ax[k].f1);
    }
    interpolate_carry::<L, N, true>(&s, &ds, v, g)
}

/// The fade's derivative `30 f^2 (f - 1)^2`, from `f` and `f1 = f - 1` (the kernel's
/// operations for every path with a gradient, the grid engine's too).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn fade_slope<L: Lane>(f: L, f1: L) -> L {
    let ff1 = f * f1;
    (ff1 * ff1) * L::splat(30.0)
}

/// Corner `C`'s gradient component on axis `k`: `+1` or `-1` by its hash bit (the derivative
/// of its signed distance); zero for the corners a dimension does not have.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn corner_slope<L: Lane, S: Strategy, const N: usize, const C: usize>(
    h: &[L::Bits; MAX_CORNERS],
    k: usize,
    lookup: bool,
) -> L {
    if const { C >= 1 << N } {
        return L::splat(0.0);
    }
    L::splat(1.0).flip(sign::<L, S, C>(h, k, lookup))
}

/// The noise value from the per-axis terms and the corner hashes (laid out as `S` lays
/// them out): corner values, then interpolation.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn blend<L: Lane, S: Strategy, const N: usize>(
    ax: &[Axis<L>; N],
    h: &[L::Bits; MAX_CORNERS],
    lookup: bool,
) -> L {
    let v = per_corner!(corner::<L, S, N>(ax, h, lookup));
    let mut s = [L::splat(0.0); N];
    for k in 0..N {
        s[k] = ax[k].s;
    }
    interpolate::<L, N>(&s, v)
}

/// The noise value from the corner values `v` (corner `c` has offset `(c >> k) & 1` on
/// axis `k`) and the fades `s`: along x first (pairs of corners differing in bit 0), then
/// y, z, w.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn interpolate<L: Lane, const N: usize>(s: &[L; N], v: [L; MAX_CORNERS]) -> L {
    let zero = L::splat(0.0);
    interpolate_carry::<L, N, false>(s, &[zero; N], v, [[zero; MAX_CORNERS]; N]).0
}

/// The one interpolation: the values `v`, and with `D` the gradient components `g[k]` of
/// every corner, carried along (docs/SPEC.md section 5: `diff = vB - vA`, `v = vA +
/// t*diff`, `G_k = GA_k + t*(GB_k - GA_k)` for every `k`, then `G_a += ds_a * diff` on the
/// axis `a` interpolated). Without `D` the gradient terms are not computed at all.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn interpolate_carry<L: Lane, const N: usize, const D: bool>(
    s: &[L; N],
    ds: &[L; N],
    mut v: [L; MAX_CORNERS],
    mut g: [[L; MAX_CORNERS]; N],
) -> (L, [L; N]) {
    // (Constant trip counts with a guard, so that everything unrolls to straight code.)
    for (a, &t) in s.iter().enumerate() {
        for j in 0..MAX_CORNERS / 2 {
            if j < 1 << (N - 1 - a) {
                let diff = v[2 * j + 1] - v[2 * j];
                v[j] = v[2 * j] + t * diff;
                if D {
                    for gk in g.iter_mut() {
                        gk[j] = lerp(t, gk[2 * j], gk[2 * j + 1]);
                    }
                    g[a][j] = g[a][j] + ds[a] * diff;
                }
            }
        }
    }
    let mut grad = [L::splat(0.0); N];
    if D {
        for (d, gk) in grad.iter_mut().zip(&g) {
            *d = gk[0];
        }
    }
    (v[0], grad)
}

/// Test inputs shared by the lattice index tests of the kernel and of the lane modules.
#[cfg(test)]
pub(crate) mod test_inputs {
    extern crate std;
    use crate::lane::CLAMP;
    use std::vec::Vec;

    /// The finite coordinates of the lattice index tests: every integer near zero with
    /// fractions, every multiple of 61 offset by each of `near` up to `+-2^24`, the
    /// clamp's ends and huge values.
    pub(crate) fn index_coordinates(near: &[i64]) -> Vec<f32> {
        let clamp = CLAMP as i64;
        let mut c = Vec::new();
        for l in -20_000..=20_000 {
            for frac in [0.0f32, 0.25, 0.5, 0.75, 1.0 - f32::EPSILON / 2.0] {
                c.push(l as f32 + frac);
            }
        }
        let mut k = -clamp / 61 - 1;
        while k * 61 <= clamp + 61 {
            for d in near {
                let l = k * 61 + d;
                if l.abs() <= clamp {
                    c.push(l as f32);
                }
            }
            k += 1;
        }
        c.extend([
            CLAMP,
            -CLAMP,
            1e30,
            -1e30,
            f32::MAX,
            f32::MIN,
            8_388_607.5,
            -8_388_607.5,
        ]);
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lane::{CLAMP, HashLanes, Int16Hash};
    use wide::{f32x4, f32x8};

    /// A seed's shift keeps every index congruent, and a signed one in the kernel's
    /// `-33..=32` (which `HashLanes::first` needs), an unsigned one in `0..=60`.
    #[test]
    fn shift_every_index_and_offset() {
        fn check<L: Lane, S: Strategy>(lo: i32, hi: i32, get: impl Fn(L) -> f32) {
            for i in lo..=hi {
                for o in 0..61u32 {
                    let v = get(shift::<L, S>(L::splat(i as f32), o));
                    let want = (i + o as i32).rem_euclid(61);
                    assert_eq!((v as i32).rem_euclid(61), want, "shift({i}, {o})");
                    if S::signed_index::<L>() {
                        assert!((-33.0..=32.0).contains(&v), "signed shift({i}, {o}) = {v}");
                    } else {
                        assert!((0.0..=60.0).contains(&v), "shift({i}, {o}) = {v}");
                    }
                }
            }
        }
        // The indices each form takes: the kernel's signed ones, or the Euclidean ones.
        let range = |s: bool| if s { (-33, 32) } else { (0, 60) };
        let (lo, hi) = range(Compute::signed_index::<f32>());
        check::<f32, Compute>(lo, hi, |v| v);
        check::<f32, Table>(0, 60, |v| v);
        let (lo, hi) = range(Compute::signed_index::<f32x8>());
        check::<f32x8, Compute>(lo, hi, |v| v.to_array()[7]);
    }

    #[test]
    fn wrap61_every_input() {
        for v in 0..=121u32 {
            assert_eq!(wrap61(v as f32), (v % 61) as f32);
            assert_eq!(
                wrap61(f32x4::splat(v as f32)).to_array(),
                [(v % 61) as f32; 4]
            );
        }
    }

    fn index_ref(c: f32) -> f32 {
        let l = c.clamp(-CLAMP, CLAMP).floor() as i64;
        l.rem_euclid(61) as f32
    }

    /// The scalar signed index before the fix-up: congruent to the index, in -33..=32
    /// (which `HashLanes::first` needs), and the same from `Int16Hash::index_at`.
    fn check_signed_index(c: f32, want: f32) {
        let (_, r) = axis_r(c, 2);
        assert!((-33.0..=32.0).contains(&r), "signed index of {c:e}: {r}");
        assert_eq!(
            (r as i64).rem_euclid(61) as f32,
            want,
            "signed index of {c:e}"
        );
        let (at, of_r) = (Int16Hash::index_at(r, c, None, 2), Int16Hash::index(r));
        assert_eq!(at.bits(), of_r.bits(), "Int16Hash::index_at({c:e})");
        // Shifted by every seed offset, as the kernel shifts `r`.
        for o in [1, 7, 32, 33, 60] {
            let s = shift::<f32, Compute>(r, o);
            let at = Int16Hash::index_at(s, c, Some(o), 2).bits() as u16 as i16;
            assert_eq!(f32::from(at), s, "Int16Hash::index_at({c:e}, {o})");
        }
    }

    fn check_index(c: f32) {
        let want = index_ref(c);
        check_signed_index(c, want);
        // The scalar lane's two forms of the last step (x86: 1D/2D and 3D/4D).
        for dims in [2, 3] {
            let i = axis(c, dims).i;
            assert_eq!(i.to_bits(), want.to_bits(), "{dims}D index of {c:e}");
        }
        for lane in axis(f32x4::splat(c), 3).i.to_array() {
            assert_eq!(lane.to_bits(), want.to_bits(), "x4 index of {c:e}");
        }
        for lane in axis(f32x8::splat(c), 3).i.to_array() {
            assert_eq!(lane.to_bits(), want.to_bits(), "x8 index of {c:e}");
        }
    }

    /// The float Euclidean `mod 61` is exact over the whole clamped range: every integer
    /// near zero, every multiple of 61 and its neighbours up to +-2^24, and the ends.
    #[test]
    fn lattice_index_mod61() {
        for c in super::test_inputs::index_coordinates(&[-1, 0, 1]) {
            check_index(c);
        }
        // Non-finite coordinates still give an index in range (the value is NaN).
        for c in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            for dims in [2, 3] {
                let i = axis(c, dims).i;
                assert!((0.0..=60.0).contains(&i), "{dims}D index of {c} is {i}");
            }
            for lane in axis(f32x8::splat(c), 3).i.to_array() {
                assert!((0.0..=60.0).contains(&lane), "x8 index of {c} is {lane}");
            }
        }
    }

    /// The signed index near every multiple of 61 up to `+-2^24`, and near every point
    /// halfway between two (where the quotient's rounding turns, so where the index has its
    /// ends), with fractions where the spacing has them: the scalar lane's index (whose
    /// quotient is taken from the clamped coordinate, not from its floor). Slow in debug
    /// builds, so run with the exhaustive tests: `cargo test --release -- --ignored`.
    #[test]
    #[ignore = "slow in debug: run with --release --ignored"]
    fn signed_index_every_multiple() {
        let mut k = -(CLAMP as i64) / 61 - 1;
        while k * 61 <= CLAMP as i64 + 61 {
            for d in [-32, -31, -30, -29, -1, 0, 1, 29, 30, 31, 32] {
                let l = k * 61 + d;
                if l.abs() <= CLAMP as i64 {
                    for frac in [0.0f32, 0.25, 0.5, 0.75, 1.0 - f32::EPSILON / 2.0] {
                        let c = l as f32 + frac;
                        check_signed_index(c, index_ref(c));
                    }
                }
            }
            k += 1;
        }
    }
}
