//! The dispatch layer, at the top of the crate's internals: which lanes each instruction
//! set runs the fills on, which instruction set runs a fill, and the default hash source
//! per CPU. Everything below it (the lane types, the kernel, the fills) is written once,
//! generic over its lanes, and knows nothing of dispatch; the public fills (`entry.rs`)
//! call [`run`].
//!
//! The instruction sets: [`Native`], the build's own lanes (`wide`, whose backend is fixed
//! when it is compiled), and, with the `runtime-dispatch` feature on x86-64,
//! [`Avx512Vbmi`] (the lanes of `avx512.rs` with the hash from a register table, for
//! builds without VBMI), [`Avx512`] (the same lanes with the hash in 16-bit integer lanes, AVX-512BW, for
//! builds without AVX-512) and [`Avx2`] (the lanes of `avx2.rs`, for every build: also on
//! `x86-64-v3` they hash faster than the build's `wide` lanes), each
//! chosen once the CPU was found to have it.
//! Where a build cannot dispatch to one, its name is another name for `Native`, so that a
//! fill's bounds are the same on every build.

use core::sync::atomic::{AtomicU8, Ordering};

use crate::fill::HashSource;
#[cfg(any(
    target_arch = "x86_64",
    target_arch = "x86",
    all(target_arch = "wasm32", target_feature = "simd128"),
    all(target_arch = "aarch64", target_feature = "neon")
))]
use crate::lane::Pair;
use crate::lane::{Dispatched, Isa, Job, Widest};

/// The build's own lanes.
pub(crate) enum Native {}

/// x86: vectors side by side ([`Pair`]), so that the hash chains of independent vectors
/// overlap (on one vector the kernel is latency-bound). The widths were chosen by timing
/// one, two and four vectors with the peer comparison, x86-64-v3, edited by hand; no
/// committed command reproduces that comparison, so its figures are not kept here.
/// (The dispatched lanes choose their own: `avx2.rs`, `avx512.rs`, whose VBMI lanes take
/// four in 1D to 3D on a Zen 5.) 1D and 2D: four vectors with AVX (two with SSE2 or
/// AVX-512); 3D: four vectors with SSE2 (two with AVX or AVX-512), and two with a gradient
/// everywhere: on four, SSE2's 16 registers spill (`fill3_d` on SSE2, `cargo bench
/// --no-default-features --bench instructions`: 472.3 instructions per sample on four
/// `f32x8`, 180.6 on two, 174.8 on one; `cargo bench --no-default-features --bench fills -- fill3_d`, 1M points, three
/// runs alternated on a Zen 4: 25.0 to 32.3 ms on four, 18.4 to 20.1 on two, 19.2 to 19.3
/// on one); 4D (not measured separately): two vectors everywhere,
/// and one with a gradient: on two, LLVM keeps the 4D state in memory (`fill4_d` on AVX2:
/// 521.8 instructions per sample on two `f32x8`, 211.2 on one; `fill4` 99.6 and 103.0;
/// `cargo bench --bench instructions`).
#[cfg(any(target_arch = "x86_64", target_arch = "x86"))]
mod native {
    use super::{Isa, Native, Pair, Widest};

    #[cfg(all(target_feature = "avx", not(target_feature = "avx512f")))]
    type Low = Pair<Pair<Widest>>;
    #[cfg(not(all(target_feature = "avx", not(target_feature = "avx512f"))))]
    type Low = Pair<Widest>;
    #[cfg(not(target_feature = "avx"))]
    type Three = Pair<Pair<Widest>>;
    #[cfg(target_feature = "avx")]
    type Three = Pair<Widest>;

    impl Isa for Native {
        type V1 = Low;
        type V2 = Low;
        type V3 = Three;
        type V4 = Pair<Widest>;
        type D1 = Low;
        type D2 = Low;
        type D3 = Pair<Widest>;
        type D4 = Widest;
        type Grid = Widest;
        type W1 = Self::V1;
        type W2 = Self::V2;
        type W3 = Self::V3;
    }
}

/// The build's lanes on targets without x86 vectors: the value fills' (`V1..V4`, which the
/// fractal fills take too) as given, one vector for the fills with a gradient and the
/// grids (not measured with more).
#[cfg(not(any(target_arch = "x86_64", target_arch = "x86")))]
macro_rules! native_isa {
    ($v1:ty, $v2:ty, $v3:ty, $v4:ty) => {
        native_isa!($v1, $v2, $v3, $v4; Widest);
    };
    ($v1:ty, $v2:ty, $v3:ty, $v4:ty; $d:ty) => {
        impl Isa for Native {
            type V1 = $v1;
            type V2 = $v2;
            type V3 = $v3;
            type V4 = $v4;
            type D1 = $d;
            type D2 = $d;
            type D3 = $d;
            type D4 = $d;
            type Grid = Widest;
            type W1 = Self::V1;
            type W2 = Self::V2;
            type W3 = Self::V3;
        }
    };
}

// wasm32 with simd128: vectors side by side, as on x86, so that two `f32x4` vectors hash in
// the eight `u16` lanes of one (`U16Hash`) and the chains of independent vectors overlap.
// The widths were chosen by timing one, two and four vectors under node's V8 (`cargo bench
// --bench wall`, wasm32-wasip1 with simd128, on an AMD Zen 5; builds edited by hand;
// README, "In the browser"): four in 1D and 2D (two took 1.1x their time), two in 3D (four
// about 1.5x), one in 4D (two 1.2x: the 4D state of two vectors does not fit the sixteen
// vector registers of x86-64).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
native_isa!(Pair<Pair<Widest>>, Pair<Pair<Widest>>, Pair<Widest>, Widest);

// aarch64 NEON: the same, the widths chosen by instructions per sample under qemu-user (no
// aarch64 CPU to time on; `python3 benches/count_qemu.py`, builds edited by hand; README,
// "Lookup vs compute"): with the compute, one / two / four vectors took 14.6 / 10.7 / 10.3
// in 1D, 35.9 / 28.6 / 30.6 in 2D, 79.1 / 63.1 / 78.8 in 3D, 177.9 / 143.1 / 161.5 in 4D
// (32 registers hold more than x86's 16, so two vectors fit in 4D too).
#[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
native_isa!(Pair<Pair<Widest>>, Pair<Widest>, Pair<Widest>, Pair<Widest>);

// 32-bit Arm (thumbv7em and the other Cortex-M targets, armv7): `wide`'s lanes are arrays
// there and hash in `f32`, so the fills run on the scalar lane, which hashes in integers
// (`IntHash`, one-cycle multiplies). On the Cortex-M4F the fills on `f32x4` executed 2.0x
// to 2.3x the instructions of the scalar functions with the compute, 1.2x to 1.7x with the
// table; on `f32` the value fills take 0.44x to 0.55x their count before (table 0.65x to
// 0.86x), the gradient fills 0.35x to 0.63x (table 0.42x to 0.88x) (`cd examples/firmware
// && cargo build --release --bin count && python3 tools/count.py`, its `fill` rows;
// README, "On a microcontroller").
#[cfg(target_arch = "arm")]
native_isa!(f32, f32, f32, f32; f32);

// wasm32 without simd128: the scalar lane in 3D and 4D, the arrays in 1D and 2D (`cargo
// bench --bench wall` under node, builds edited by hand, then the commits before and after
// run in turn twice: 3D 0.49x to 0.65x the time, 4D 0.51x to 0.55x; on the scalar lane 1D
// and 2D were up to 1.6x slower on 4096 points, level on 1M); the fills with a gradient
// were not timed and keep the arrays.
#[cfg(all(target_arch = "wasm32", not(target_feature = "simd128")))]
native_isa!(Widest, Widest, f32, f32);

// The other targets keep one vector (their lanes are arrays, or not measured).
#[cfg(not(any(
    target_arch = "x86_64",
    target_arch = "x86",
    target_arch = "arm",
    target_arch = "wasm32",
    all(target_arch = "aarch64", target_feature = "neon")
)))]
native_isa!(Widest, Widest, Widest, Widest);

/// Where the fills run: the build's own lanes, or lanes chosen at run time.
///
/// With the `runtime-dispatch` feature (on by default), an x86-64 build runs the batch and
/// grid fills on AVX-512 lanes with the hash read from a register table (VBMI's
/// `vpermi2b`) when the build lacks VBMI and the CPU has it, else on AVX-512 lanes with the
/// hash in 16-bit integer lanes (AVX-512F and BW) when the build lacks AVX-512 and the CPU
/// has them, else on the crate's own AVX2 lanes (16-bit
/// hash, gathers; also in `x86-64-v3` builds, where they are faster than `wide`'s) when
/// the CPU has AVX2, else on the build's own lanes.
/// Every path gives the same bits (the tests check each one); only the speed differs.
/// [`limit_dispatch`] caps the choice, for benchmarks and for testing each path on one
/// machine. The lane functions (`noise3_x8`, ...) always use the build's own lanes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[non_exhaustive]
pub enum Dispatch {
    /// The lanes the build was compiled for (`wide`'s backend for its target features).
    Build,
    /// The crate's AVX2 lanes (the hash of two vectors in 16-bit lanes, table reads by
    /// gathers), chosen at run time on an AVX2 CPU, also by `x86-64-v3` builds.
    Avx2,
    /// AVX-512 lanes with the hash in 16-bit integer lanes (AVX-512F and BW: one vector's in
    /// a 256-bit register, two side by side in one 512-bit register), chosen at run time (an
    /// x86-64 build without AVX-512 on a CPU with them: Skylake-SP and later; a CPU with
    /// AVX-512F but not BW, a Xeon Phi, takes the AVX2 path).
    Avx512,
    /// AVX-512 lanes with the hash `P` read from a 128-byte table held in two registers
    /// (`vpermi2b`: AVX-512F, BW and VBMI), chosen at run time (an x86-64 build without
    /// VBMI, also `x86-64-v4`, on a CPU with them: Ice Lake and later, Zen 4 and later).
    Avx512Vbmi,
}

/// The cap set by [`limit_dispatch`], as `Dispatch as u8`.
static LIMIT: AtomicU8 = AtomicU8::new(Dispatch::Avx512Vbmi as u8);

/// Caps the run-time dispatch at `max` for every later fill, in every thread
/// (`Dispatch::Build`: no run-time dispatch). The values do not change, only the speed: a
/// benchmark or a test can run each path on one machine. Returns where the fills run from
/// now on, as [`dispatch`] does.
///
/// ```
/// use mnoise::Dispatch;
/// let before = mnoise::dispatch();
/// assert_eq!(mnoise::limit_dispatch(Dispatch::Build), Dispatch::Build);
/// mnoise::limit_dispatch(Dispatch::Avx512Vbmi); // the default: no cap
/// assert_eq!(mnoise::dispatch(), before);
/// ```
#[inline]
pub fn limit_dispatch(max: Dispatch) -> Dispatch {
    LIMIT.store(max as u8, Ordering::Relaxed);
    dispatch()
}

/// Sets how many 16-lane vectors side by side the value batch fills of one to three
/// dimensions (`fill1..3`, their seeded and `Fractal` forms) evaluate on the AVX-512 VBMI
/// path ([`Dispatch::Avx512Vbmi`]), for every later fill, in every thread: `0` for the
/// choice per CPU (the default: four on AMD's Zen 5 and later, where four were measured
/// faster, two elsewhere), `1` to `3` for two, `4` or more for four. As with
/// [`limit_dispatch`], the values do not change, only the speed: a benchmark or a test can
/// run both on one machine. Returns how many that path takes from now on on this CPU: 2
/// where it is not reached at all (no AVX-512 VBMI, or a build that does not dispatch to
/// it). The other paths' widths are fixed ([`Dispatch::Avx512`]: two).
///
/// ```
/// assert_eq!(mnoise::set_avx512_vectors(1), 2);
/// let n = mnoise::set_avx512_vectors(4); // 4 where this CPU has the VBMI path
/// assert!(n == 2 || n == 4);
/// mnoise::set_avx512_vectors(0); // the default: chosen per CPU
/// ```
#[inline]
pub fn set_avx512_vectors(n: usize) -> usize {
    let n = match n {
        0 => 0,
        1..=3 => 2,
        _ => 4,
    };
    if four_vectors(n) && Avx512Vbmi::available() {
        4
    } else {
        2
    }
}

dispatch_cfg! {
    vbmi: {
        /// Sets the VBMI path's vectors side by side (0, 2 or 4); whether it takes four.
        #[inline]
        fn four_vectors(n: u8) -> bool {
            crate::avx512::set_vectors(n);
            crate::avx512::wide()
        }
    } else {
        /// No AVX-512 VBMI path to dispatch to in this build.
        #[inline]
        fn four_vectors(_: u8) -> bool {
            false
        }
    }
}

/// Where the fills run now: the most capable path that this build can dispatch to, that
/// this CPU supports and that [`limit_dispatch`] allows.
#[inline]
#[must_use]
pub fn dispatch() -> Dispatch {
    if allowed(Dispatch::Avx512Vbmi) && Avx512Vbmi::available() {
        Dispatch::Avx512Vbmi
    } else if allowed(Dispatch::Avx512) && Avx512::available() {
        Dispatch::Avx512
    } else if allowed(Dispatch::Avx2) && Avx2::available() {
        Dispatch::Avx2
    } else {
        Dispatch::Build
    }
}

#[inline]
fn allowed(d: Dispatch) -> bool {
    LIMIT.load(Ordering::Relaxed) >= d as u8
}

dispatch_cfg! {
    vbmi: {
        pub(crate) use crate::avx512::Avx512Vbmi;
    } else {
        /// No AVX-512 VBMI dispatch in this build: another name for the build's lanes.
        pub(crate) type Avx512Vbmi = Native;
    }
}

dispatch_cfg! {
    avx512: {
        pub(crate) use crate::avx512::Avx512;
    } else {
        /// No AVX-512 dispatch in this build: another name for the build's lanes.
        pub(crate) type Avx512 = Native;
    }
}

dispatch_cfg! {
    avx2: {
        pub(crate) use crate::avx2::Avx2;
    } else {
        /// No AVX2 dispatch in this build: another name for the build's lanes.
        pub(crate) type Avx2 = Native;
    }
}

/// The build's own lanes, as the stand-in for an instruction set the build cannot
/// dispatch to: never available.
impl Dispatched for Native {
    #[inline]
    fn available() -> bool {
        false
    }

    #[inline]
    fn try_run<J: Job<Native>>(job: J) -> Option<J> {
        Some(job)
    }
}

/// Runs `job` on `I` if the cap allows `level` and the CPU has it; gives it back if not.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn try_on<I: Dispatched, J: Job<I>>(level: Dispatch, job: J) -> Option<J> {
    if allowed(level) {
        I::try_run(job)
    } else {
        Some(job)
    }
}

/// Runs `job` on the most capable instruction set [`dispatch`] allows: the one generic
/// entry point per instruction set is in its lane module (`avx512.rs`, `avx2.rs`).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn run<J: Job<Native> + Job<Avx2> + Job<Avx512> + Job<Avx512Vbmi>>(job: J) {
    let Some(job) = try_on::<Avx512Vbmi, J>(Dispatch::Avx512Vbmi, job) else {
        return;
    };
    let Some(job) = try_on::<Avx512, J>(Dispatch::Avx512, job) else {
        return;
    };
    let Some(job) = try_on::<Avx2, J>(Dispatch::Avx2, job) else {
        return;
    };
    Job::<Native>::run(job);
}

/// The hash source of the value fills of dimension `dim` (1 to 4) that have none fixed
/// (the free `fill1..4` and `ModifiedNoise`'s fills without `with_hash`): per path and
/// dimension, the faster one in the `sources` workloads of the peer comparison (`cd compare
/// && cargo bench`; README, "Lookup vs compute"). Build lanes: [`HashSource::DEFAULT`],
/// but on aarch64 per dimension, from the instruction counts of `python3
/// benches/count_qemu.py` (no aarch64 CPU to time on; README, "Lookup vs compute"), and
/// on wasm32 with simd128 per dimension, from `cargo bench --bench wall` under node.
/// The values do not depend on it.
#[inline]
pub(crate) fn auto_source(dim: usize) -> HashSource {
    use HashSource::{Compute as C, Table as T};
    /// The build's lanes: NEON's compute executes fewer instructions in every dimension
    /// (on its vectors side by side, since commit 218022c: 9.4, 25.9, 59.1 and 134.4 per
    /// sample against the table's 14.5, 27.7, 69.8 and 199.8); on wasm32 with simd128 the
    /// compute is faster in 1D (1.3x to 1.9x since 218022c's signed index) and 4D (1.4x),
    /// the table in 2D and 3D (`cargo bench --bench wall` under node); elsewhere one
    /// source for every dimension.
    const BUILD: [HashSource; 4] = if cfg!(all(target_arch = "aarch64", target_feature = "neon")) {
        [C, C, C, C]
    } else if cfg!(all(target_arch = "wasm32", target_feature = "simd128")) {
        [C, T, T, C]
    } else {
        [HashSource::DEFAULT; 4]
    };
    let by_dim = match dispatch() {
        Dispatch::Build => BUILD,
        // Gathers of the packed tables won in 2D and 3D on AVX2 and in 2D on the VBMI lanes
        // on one CPU, the Xeon of docs/performance-xeon.md. Everywhere else measured the
        // compute (the 16-bit compute, the register table) wins in every dimension: AMD's
        // Zen 2 to Zen 5 (the Zen 4's gathers 1.45 to 1.62 ns in 2D against the register
        // table's 1.13 to 1.20, docs/performance-zen4.md) and Intel's Ice Lake-SP, where
        // the AVX-512BW lanes' 16-bit compute beats their gathers too (README, "Lookup vs
        // compute").
        Dispatch::Avx2 if gathers_fast() => [C, T, T, C],
        Dispatch::Avx512Vbmi if gathers_fast() => [C, T, C, C],
        Dispatch::Avx2 | Dispatch::Avx512 | Dispatch::Avx512Vbmi => [C, C, C, C],
    };
    by_dim[dim.clamp(1, 4) - 1]
}

dispatch_cfg! {
    avx2: {
        /// Whether this CPU's gathers beat the compute in some dimensions
        /// ([`crate::cpu::gathers_fast`]).
        #[inline]
        fn gathers_fast() -> bool {
            crate::cpu::gathers_fast()
        }
    } else {
        /// (No AVX2 dispatch in this build.)
        #[inline]
        fn gathers_fast() -> bool {
            false
        }
    }
}

impl Default for HashSource {
    /// [`HashSource::DEFAULT`], or `Compute` where the fills run on AVX2 or AVX-512 by
    /// run-time dispatch.
    #[inline]
    fn default() -> Self {
        if dispatch() != Dispatch::Build {
            HashSource::Compute
        } else {
            HashSource::DEFAULT
        }
    }
}
