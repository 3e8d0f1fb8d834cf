//! How many 8-lane `f32` additions and multiplications this CPU completes per nanosecond:
//! the rates that bound the grid loops (README, "Grids at the floor").
//! `cd compare && cargo bench --bench ports`.
//!
//! Each case runs 12 independent chains of one AVX instruction (`vaddps`, `vmulps`, or six
//! chains of each), so that throughput, not latency, bounds it; the `latency` case runs one
//! dependent chain of `vaddps`. The operand is a `black_box`ed 0.0 (additions) or 1.0
//! (multiplications), so the values never change and the compiler cannot fold the chains.
//! Best of 9 rounds of about 50 ms each. Then the floors that follow from the addition rate:
//! the grid loops' additions and subtractions per vector of 8 samples (counted in their
//! disassembly, see the README) over the rate.

#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::{__m256, _mm256_add_ps, _mm256_mul_ps, _mm256_set1_ps};
    use std::hint::black_box;
    use std::time::Instant;

    /// Chains per case: more than the pipes times the latency (2 x 3 on Zen 3).
    const CHAINS: usize = 12;

    #[target_feature(enable = "avx")]
    fn run(kind: u8, steps: u64) -> f32 {
        let add = _mm256_set1_ps(black_box(0.0));
        let mul = _mm256_set1_ps(black_box(1.0));
        let mut acc = [_mm256_set1_ps(black_box(1.0)); CHAINS];
        for _ in 0..steps {
            match kind {
                0 => {
                    for a in acc.iter_mut() {
                        *a = _mm256_add_ps(*a, add);
                    }
                }
                1 => {
                    for a in acc.iter_mut() {
                        *a = _mm256_mul_ps(*a, mul);
                    }
                }
                2 => {
                    for (k, a) in acc.iter_mut().enumerate() {
                        *a = if k % 2 == 0 {
                            _mm256_add_ps(*a, add)
                        } else {
                            _mm256_mul_ps(*a, mul)
                        };
                    }
                }
                _ => acc[0] = _mm256_add_ps(acc[0], add),
            }
        }
        let lanes: [[f32; 8]; CHAINS] = unsafe { core::mem::transmute::<[__m256; CHAINS], _>(acc) };
        lanes.iter().flatten().sum()
    }

    /// Nanoseconds per instruction of case `kind` (per step of the one chain for `latency`).
    fn per_op(kind: u8) -> f64 {
        let ops = if kind == 3 { 1.0 } else { CHAINS as f64 };
        let mut steps = 1u64 << 16;
        // Grow the step count until a run takes about 50 ms.
        loop {
            let t = Instant::now();
            // SAFETY: `main` runs this module only where AVX is detected.
            black_box(unsafe { run(black_box(kind), steps) });
            if t.elapsed().as_secs_f64() > 0.05 {
                break;
            }
            steps *= 2;
        }
        let mut best = f64::INFINITY;
        for _ in 0..9 {
            let t = Instant::now();
            // SAFETY: as above.
            black_box(unsafe { run(black_box(kind), steps) });
            best = best.min(t.elapsed().as_secs_f64() * 1e9 / (steps as f64 * ops));
        }
        best
    }

    pub fn main() {
        if !std::is_x86_feature_detected!("avx") {
            eprintln!("ports: this CPU has no AVX");
            std::process::exit(2);
        }
        let cpu = std::fs::read_to_string("/proc/cpuinfo")
            .ok()
            .and_then(|s| {
                s.lines()
                    .find(|l| l.starts_with("model name"))
                    .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
            })
            .unwrap_or_else(|| "unknown".into());
        println!("CPU: {cpu}");
        let add = per_op(0);
        let mul = per_op(1);
        let mixed = per_op(2);
        let lat = per_op(3);
        println!("| case | ns per instruction | instructions per ns |");
        println!("|---|---:|---:|");
        for (name, t) in [
            ("vaddps ymm, 12 chains", add),
            ("vmulps ymm, 12 chains", mul),
            ("vaddps and vmulps, 6 chains each", mixed),
            ("vaddps ymm, one dependent chain (latency)", lat),
        ] {
            println!("| {name} | {t:.4} | {:.2} |", 1.0 / t);
        }
        println!();
        println!("floors from the addition rate (additions and subtractions per 8 samples):");
        for (name, adds) in [("grid 2D", 10.0), ("grid 3D", 22.0)] {
            println!(
                "  {name}: {adds} per vector, {:.3} ns per sample",
                adds * add / 8.0
            );
        }
    }
}

#[cfg(target_arch = "x86_64")]
fn main() {
    x86::main();
}

#[cfg(not(target_arch = "x86_64"))]
fn main() {
    eprintln!("ports: x86-64 only");
}
