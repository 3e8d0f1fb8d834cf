//! The dispatch layer, at the top of the crate's internals: which lanes each instruction
//! set runs the fills on, which instruction set runs a fill, and the default hash source
//! per CPU. Everything below it (the lane types, the kernel, the fills) is written once,
//! generic over its lanes, and knows nothing of dispatch; the public fills (`entry.rs`)
//! call [`run`].
//!
//! The instruction sets: [`Native`], the build's own lanes (`wide`, whose backend is fixed
//! when it is compiled), and, with the `runtime-dispatch` feature on an x86-64 build
//! without AVX2, [`Avx2`] (the lanes of `avx2.rs`), chosen once the CPU was found to
//! have it. Elsewhere `Avx2` is another name for `Native`, so that a fill's bounds are the
//! same on every build.

use crate::fill::HashSource;
#[cfg(any(target_arch = "x86_64", target_arch = "x86"))]
use crate::lane::Pair;
use crate::lane::{Isa, Job, Widest};

/// The build's own lanes.
pub(crate) enum Native {}

/// x86: vectors side by side ([`Pair`]), so that the hash chains of independent vectors
/// overlap (on one vector the kernel is latency-bound). The widths were chosen by timing
/// one, two and four vectors with the peer comparison, x86-64-v3, edited by hand; no
/// committed command reproduces that comparison, so its figures are not kept here.
/// 1D and 2D: four vectors with AVX (two with SSE2 or AVX-512); 3D: four vectors with
/// SSE2 (two with AVX or AVX-512); 4D (not measured separately): two vectors everywhere,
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
        type D3 = Three;
        type D4 = Widest;
        type Grid = Widest;
    }
}

/// Targets without x86 vectors keep one vector (their lanes are arrays, or unmeasured).
#[cfg(not(any(target_arch = "x86_64", target_arch = "x86")))]
impl Isa for Native {
    type V1 = Widest;
    type V2 = Widest;
    type V3 = Widest;
    type V4 = Widest;
    type D1 = Widest;
    type D2 = Widest;
    type D3 = Widest;
    type D4 = Widest;
    type Grid = Widest;
}

runtime_dispatch! {
    yes: {
        pub(crate) use crate::avx2::Avx2;

        /// Runs `job` on AVX2 where the CPU has it, else on the build's lanes.
        #[cfg_attr(not(debug_assertions), inline(always))]
        #[cfg_attr(debug_assertions, inline)]
        pub(crate) fn run<J: Job<Native> + Job<Avx2>>(job: J) {
            if let Some(job) = crate::avx2::try_run(job) {
                Job::<Native>::run(job);
            }
        }

        /// Whether the fills run on AVX2.
        #[inline]
        fn on_avx2() -> bool {
            crate::avx2::available()
        }
    }
    no: {
        /// No dispatch in this build: the fills run on its own lanes.
        pub(crate) type Avx2 = Native;

        /// Runs `job` on the build's lanes.
        #[cfg_attr(not(debug_assertions), inline(always))]
        #[cfg_attr(debug_assertions, inline)]
        pub(crate) fn run<J: Job<Native> + Job<Avx2>>(job: J) {
            Job::<Native>::run(job);
        }

        /// Whether the fills run on AVX2 by run-time dispatch (never, in this build).
        #[inline]
        fn on_avx2() -> bool {
            false
        }
    }
}

impl Default for HashSource {
    /// [`HashSource::DEFAULT`], or `Compute` where the fills run on AVX2 by run-time
    /// dispatch.
    #[inline]
    fn default() -> Self {
        if on_avx2() {
            HashSource::Compute
        } else {
            HashSource::DEFAULT
        }
    }
}
