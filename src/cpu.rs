//! What the CPU and the operating system support, for the run-time dispatch (x86-64):
//! CPUID and XGETBV, run once, the answer cached.
//!
//! # Safety
//!
//! `CPUID` exists on every x86-64 CPU; `XGETBV` is executed only after CPUID reported
//! OSXSAVE (the operating system enabled it). Nothing else here is `unsafe`.

#![allow(unsafe_code)]

use core::sync::atomic::{AtomicU8, Ordering};

/// Bits of [`STATE`]: detection ran; AVX2 usable; AVX-512F and BW usable; AVX-512F, BW
/// and VBMI usable; the CPU is the one whose gathers won ([`gathers_fast`]); an AMD CPU of
/// family 26 (Zen 5) or later.
const CHECKED: u8 = 1;
const AVX2: u8 = 2;
const AVX512BW: u8 = 4;
const AVX512VBMI: u8 = 8;
const GATHERS_FAST: u8 = 16;
const AMD_ZEN5: u8 = 32;

/// 0: not checked yet; else `CHECKED` and the usable features.
static STATE: AtomicU8 = AtomicU8::new(0);

#[inline]
fn features() -> u8 {
    match STATE.load(Ordering::Relaxed) {
        0 => {
            let s = detect() | CHECKED;
            STATE.store(s, Ordering::Relaxed);
            s
        }
        s => s,
    }
}

/// Whether this CPU and operating system run AVX2 code.
#[inline]
pub(crate) fn avx2() -> bool {
    features() & AVX2 != 0
}

/// Whether this CPU and operating system run AVX-512F and AVX-512BW code.
#[cfg_attr(not(any(test, not(target_feature = "avx512f"))), allow(dead_code))]
#[inline]
pub(crate) fn avx512bw() -> bool {
    features() & AVX512BW != 0
}

/// Whether this CPU and operating system run AVX-512F, AVX-512BW and AVX-512 VBMI code.
#[cfg_attr(not(any(test, not(target_feature = "avx512vbmi"))), allow(dead_code))]
#[inline]
pub(crate) fn avx512vbmi() -> bool {
    features() & AVX512VBMI != 0
}

/// Whether the CPU is Intel's family 6 model 167 (CPUID vendor `GenuineIntel`), the one
/// CPU whose gathers were measured faster than the compute in some dimensions (the
/// dispatch's choice of hash source: the Xeon of docs/performance-xeon.md, AVX2 in 2D and
/// 3D, AVX-512 in 2D). On every other CPU measured (AMD's Zen 2 to Zen 5, Intel's Ice
/// Lake-SP, family 6 model 106) the compute wins in every dimension.
#[inline]
pub(crate) fn gathers_fast() -> bool {
    features() & GATHERS_FAST != 0
}

/// Whether the CPU is AMD's of family 26 (`0x1A`, Zen 5) or later: the first AMD cores
/// that run a 512-bit operation in one pass (Zen 4 takes two), where the AVX-512 batch
/// fills were measured faster with four vectors side by side (`avx512.rs`).
#[cfg_attr(not(any(test, not(target_feature = "avx512vbmi"))), allow(dead_code))]
#[inline]
pub(crate) fn amd_zen5_or_later() -> bool {
    features() & AMD_ZEN5 != 0
}

/// CPUID and XGETBV: the CPU has the instructions, and the operating system saves their
/// registers (OSXSAVE, and XCR0 with the SSE and AVX state bits; for AVX-512 also the
/// opmask, ZMM_Hi256 and Hi16_ZMM bits).
#[allow(unused_unsafe)] // `__cpuid` is a safe function on newer compilers
fn detect() -> u8 {
    use core::arch::x86_64::{__cpuid, __cpuid_count};
    // SAFETY: CPUID exists on every x86-64 CPU.
    let l0 = unsafe { __cpuid(0) };
    // "AuthenticAMD" and "GenuineIntel" in EBX, EDX, ECX.
    let amd = (l0.ebx, l0.edx, l0.ecx) == (0x6874_7541, 0x6974_6E65, 0x444D_4163);
    let intel = (l0.ebx, l0.edx, l0.ecx) == (0x756E_6547, 0x4965_6E69, 0x6C65_746E);
    if l0.eax < 7 {
        return 0;
    }
    let l1 = unsafe { __cpuid(1) };
    // The family: the base family (EAX bits 8-11), plus the extended family (bits 20-27)
    // where the base is 15; the model: EAX bits 4-7, plus the extended model (bits 16-19)
    // as its high four bits where the base family is 6 or 15 (as AMD's and Intel's manuals
    // define them).
    let base = (l1.eax >> 8) & 0xF;
    let family = if base == 0xF { base + ((l1.eax >> 20) & 0xFF) } else { base };
    let model = if base == 6 || base == 0xF {
        ((l1.eax >> 4) & 0xF) | (((l1.eax >> 16) & 0xF) << 4)
    } else {
        (l1.eax >> 4) & 0xF
    };
    let vendor = if amd && family >= 0x1A { AMD_ZEN5 } else { 0 }
        | if intel && family == 6 && model == 167 { GATHERS_FAST } else { 0 };
    let (osxsave, avx) = (l1.ecx & (1 << 27) != 0, l1.ecx & (1 << 28) != 0);
    if !(osxsave && avx) {
        return vendor;
    }
    // SAFETY: OSXSAVE is set, so XGETBV is enabled.
    let xcr0 = unsafe { xcr0() };
    if xcr0 & 0b110 != 0b110 {
        return vendor;
    }
    let l7 = unsafe { __cpuid_count(7, 0) };
    let mut s = vendor;
    if l7.ebx & (1 << 5) != 0 {
        s |= AVX2;
    }
    // AVX512F is EBX bit 16, AVX512BW EBX bit 30, AVX512_VBMI ECX bit 1 (the
    // `avx512vbmi` target feature implies `avx512bw`, so the VBMI entry may use both).
    if l7.ebx & (1 << 16) != 0 && l7.ebx & (1 << 30) != 0 && xcr0 & 0b1110_0110 == 0b1110_0110 {
        s |= AVX512BW;
        if l7.ecx & (1 << 1) != 0 {
            s |= AVX512VBMI;
        }
    }
    s
}

/// XCR0, the register of the state components the operating system saves.
#[target_feature(enable = "xsave")]
unsafe fn xcr0() -> u64 {
    // SAFETY: the caller checked OSXSAVE; the function enables the `xsave` feature.
    unsafe { core::arch::x86_64::_xgetbv(0) }
}

#[cfg(test)]
mod tests {
    extern crate std;

    /// The detection agrees with the standard library's.
    #[test]
    fn detection_matches_std() {
        assert_eq!(super::avx2(), std::is_x86_feature_detected!("avx2"));
        assert_eq!(
            super::avx512bw(),
            std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("avx512bw")
        );
        assert_eq!(
            super::avx512vbmi(),
            std::is_x86_feature_detected!("avx512f")
                && std::is_x86_feature_detected!("avx512bw")
                && std::is_x86_feature_detected!("avx512vbmi")
        );
        // The vendor, family and model, against Linux's account of them (where there is
        // one): "cpu family : 26" on a Zen 5, "model : 167" on the Xeon of the gathers.
        if let Ok(info) = std::fs::read_to_string("/proc/cpuinfo") {
            let field = |name: &str| {
                info.lines()
                    .find(|l| l.split(':').next().is_some_and(|k| k.trim() == name))
                    .and_then(|l| l.split(':').nth(1))
                    .map(|v| std::string::String::from(v.trim()))
            };
            let vendor = field("vendor_id");
            let family: Option<u32> = field("cpu family").and_then(|v| v.parse().ok());
            let model: Option<u32> = field("model").and_then(|v| v.parse().ok());
            if let (Some(vendor), Some(family), Some(model)) = (vendor, family, model) {
                assert_eq!(
                    super::amd_zen5_or_later(),
                    vendor == "AuthenticAMD" && family >= 26,
                    "vendor or family from CPUID and /proc/cpuinfo differ"
                );
                assert_eq!(
                    super::gathers_fast(),
                    vendor == "GenuineIntel" && family == 6 && model == 167,
                    "vendor, family or model from CPUID and /proc/cpuinfo differ"
                );
            }
        }
    }
}
