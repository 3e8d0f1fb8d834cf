//! What the CPU and the operating system support, for the run-time dispatch (x86-64):
//! CPUID and XGETBV, run once, the answer cached.
//!
//! # Safety
//!
//! `CPUID` exists on every x86-64 CPU; `XGETBV` is executed only after CPUID reported
//! OSXSAVE (the operating system enabled it). Nothing else here is `unsafe`.

#![allow(unsafe_code)]

use core::sync::atomic::{AtomicU8, Ordering};

/// Bits of [`STATE`]: detection ran; AVX2 usable; AVX-512F usable; AVX-512F, BW and VBMI
/// usable; the vendor is AMD; an AMD CPU of family 26 (Zen 5) or later.
const CHECKED: u8 = 1;
const AVX2: u8 = 2;
const AVX512F: u8 = 4;
const AVX512VBMI: u8 = 8;
const AMD: u8 = 16;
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

/// Whether this CPU and operating system run AVX-512F code.
#[cfg_attr(not(any(test, not(target_feature = "avx512f"))), allow(dead_code))]
#[inline]
pub(crate) fn avx512f() -> bool {
    features() & AVX512F != 0
}

/// Whether this CPU and operating system run AVX-512F, AVX-512BW and AVX-512 VBMI code.
#[cfg_attr(not(any(test, not(target_feature = "avx512vbmi"))), allow(dead_code))]
#[inline]
pub(crate) fn avx512vbmi() -> bool {
    features() & AVX512VBMI != 0
}

/// Whether the CPU is AMD's (CPUID vendor `AuthenticAMD`): its AVX2 gathers are slower
/// than Intel's relative to the 16-bit compute (the dispatch's choice of hash source).
#[inline]
pub(crate) fn amd() -> bool {
    features() & AMD != 0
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
    // "AuthenticAMD" in EBX, EDX, ECX.
    let vendor = if (l0.ebx, l0.edx, l0.ecx) == (0x6874_7541, 0x6974_6E65, 0x444D_4163) {
        AMD
    } else {
        0
    };
    if l0.eax < 7 {
        return vendor;
    }
    let l1 = unsafe { __cpuid(1) };
    // The family: the base family (EAX bits 8-11), plus the extended family (bits 20-27)
    // where the base is 15 (as AMD's and Intel's manuals define it).
    let base = (l1.eax >> 8) & 0xF;
    let family = if base == 0xF { base + ((l1.eax >> 20) & 0xFF) } else { base };
    let vendor = if vendor == AMD && family >= 0x1A { vendor | AMD_ZEN5 } else { vendor };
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
    if l7.ebx & (1 << 16) != 0 && xcr0 & 0b1110_0110 == 0b1110_0110 {
        s |= AVX512F;
        // AVX512BW is EBX bit 30, AVX512_VBMI is ECX bit 1 (the `avx512vbmi` target
        // feature implies `avx512bw`, so the entry may use both).
        if l7.ebx & (1 << 30) != 0 && l7.ecx & (1 << 1) != 0 {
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
        assert_eq!(super::avx512f(), std::is_x86_feature_detected!("avx512f"));
        assert_eq!(
            super::avx512vbmi(),
            std::is_x86_feature_detected!("avx512f")
                && std::is_x86_feature_detected!("avx512bw")
                && std::is_x86_feature_detected!("avx512vbmi")
        );
        // The vendor, against Linux's account of it (where there is one).
        if let Ok(info) = std::fs::read_to_string("/proc/cpuinfo") {
            let amd = info
                .lines()
                .find(|l| l.starts_with("vendor_id"))
                .is_some_and(|l| l.ends_with("AuthenticAMD"));
            assert_eq!(super::amd(), amd, "vendor from CPUID and /proc/cpuinfo differ");
            // The family likewise ("cpu family : 26" on a Zen 5).
            let family: Option<u32> = info
                .lines()
                .find(|l| l.starts_with("cpu family"))
                .and_then(|l| l.split(':').nth(1))
                .and_then(|v| v.trim().parse().ok());
            if let Some(family) = family {
                assert_eq!(
                    super::amd_zen5_or_later(),
                    amd && family >= 26,
                    "family from CPUID and /proc/cpuinfo differ"
                );
            }
        }
    }
}
