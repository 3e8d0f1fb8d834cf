//! How many 8-lane and 16-lane `f32` additions and multiplications this CPU completes per
//! nanosecond: the rates that bound the grid loops (README, "Grids at the floor").
//! `cd compare && cargo bench --bench ports`.
//!
//! Each case runs 12 independent chains of one AVX instruction (`vaddps`, `vmulps`, or six
//! chains of each), so that throughput, not latency, bounds it; the `latency` case runs one
//! dependent chain of `vaddps`. The operand is a `black_box`ed 0.0 (additions) or 1.0
//! (multiplications), so the values never change and the compiler cannot fold the chains.
//! Each case on 256-bit (`ymm`) vectors, and where the CPU has AVX-512F on 512-bit (`zmm`)
//! ones too (the rate of the AVX-512 grid loops). Best of 9 rounds of about 50 ms each. Then
//! the floors that follow from the addition rate: the grid loops' additions and subtractions
//! per vector (counted in their disassembly, see the README) over the rate.

#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::{
        __m256, __m512, _mm256_add_ps, _mm256_mul_ps, _mm256_set1_ps, _mm512_add_ps, _mm512_mul_ps,
        _mm512_set1_ps,
    };
    use std::hint::black_box;
    use std::time::Instant;

    /// Chains per case: more than the pipes times the latency (2 x 3 on Zen 3).
    const CHAINS: usize = 12;

    /// `fn $name(kind, steps)`: case `kind` (0 additions, 1 multiplications, 2 both, 3 one
    /// dependent chain of additions) on one vector type, `steps` times.
    macro_rules! chains {
        ($name:ident, $feature:literal, $V:ty, $lanes:literal, $set1:ident, $add:ident, $mul:ident) => {
            #[target_feature(enable = $feature)]
            fn $name(kind: u8, steps: u64) -> f32 {
                let add = $set1(black_box(0.0));
                let mul = $set1(black_box(1.0));
                let mut acc = [$set1(black_box(1.0)); CHAINS];
                for _ in 0..steps {
                    match kind {
                        0 => {
                            for a in acc.iter_mut() {
                                *a = $add(*a, add);
                            }
                        }
                        1 => {
                            for a in acc.iter_mut() {
                                *a = $mul(*a, mul);
                            }
                        }
                        2 => {
                            for (k, a) in acc.iter_mut().enumerate() {
                                *a = if k % 2 == 0 {
                                    $add(*a, add)
                                } else {
                                    $mul(*a, mul)
                                };
                            }
                        }
                        _ => acc[0] = $add(acc[0], add),
                    }
                }
                let lanes: [[f32; $lanes]; CHAINS] =
                    unsafe { core::mem::transmute::<[$V; CHAINS], _>(acc) };
                lanes.iter().flatten().sum()
            }
        };
    }
    chains!(
        run_ymm,
        "avx",
        __m256,
        8,
        _mm256_set1_ps,
        _mm256_add_ps,
        _mm256_mul_ps
    );
    chains!(
        run_zmm,
        "avx512f",
        __m512,
        16,
        _mm512_set1_ps,
        _mm512_add_ps,
        _mm512_mul_ps
    );

    /// Case `kind` (as for `chains!`) on `ymm` or, with `zmm`, on 512-bit vectors.
    fn run(zmm: bool, kind: u8, steps: u64) -> f32 {
        if zmm {
            // SAFETY: `main` runs the zmm cases only where AVX-512F is detected.
            unsafe { run_zmm(kind, steps) }
        } else {
            // SAFETY: `main` runs this module only where AVX is detected.
            unsafe { run_ymm(kind, steps) }
        }
    }

    /// Nanoseconds per instruction of case `kind` (per step of the one chain for `latency`).
    fn per_op(zmm: bool, kind: u8) -> f64 {
        let ops = if kind == 3 { 1.0 } else { CHAINS as f64 };
        let mut steps = 1u64 << 16;
        // Grow the step count until a run takes about 50 ms.
        loop {
            let t = Instant::now();
            black_box(run(zmm, black_box(kind), steps));
            if t.elapsed().as_secs_f64() > 0.05 {
                break;
            }
            steps *= 2;
        }
        let mut best = f64::INFINITY;
        for _ in 0..9 {
            let t = Instant::now();
            black_box(run(zmm, black_box(kind), steps));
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
        let zmm = std::is_x86_feature_detected!("avx512f");
        println!("| case | ns per instruction | instructions per ns |");
        println!("|---|---:|---:|");
        let mut add = [f64::NAN; 2];
        for (w, reg) in [(false, "ymm"), (true, "zmm")] {
            if w && !zmm {
                println!("| (no AVX-512F: no zmm cases) | | |");
                continue;
            }
            add[w as usize] = per_op(w, 0);
            for (name, t) in [
                (format!("vaddps {reg}, 12 chains"), add[w as usize]),
                (format!("vmulps {reg}, 12 chains"), per_op(w, 1)),
                (
                    format!("vaddps and vmulps {reg}, 6 chains each"),
                    per_op(w, 2),
                ),
                (
                    format!("vaddps {reg}, one dependent chain (latency)"),
                    per_op(w, 3),
                ),
            ] {
                println!("| {name} | {t:.4} | {:.2} |", 1.0 / t);
            }
        }
        println!();
        println!("floors from the addition rate (additions and subtractions per vector, as");
        println!("counted in the AVX2 loops; the AVX-512 loops have the same per vector):");
        for (name, adds) in [("grid 2D", 10.0), ("grid 3D", 22.0)] {
            print!(
                "  {name}: {adds} per vector, {:.3} ns per sample on ymm",
                adds * add[0] / 8.0
            );
            if zmm {
                print!(", {:.3} on zmm", adds * add[1] / 16.0);
            }
            println!();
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
