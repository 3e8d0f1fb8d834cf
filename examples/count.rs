//! Instructions per sample of the batch fills where valgrind cannot count them (aarch64
//! NEON), under QEMU: `python3 benches/count_qemu.py` builds this example for
//! `aarch64-unknown-linux-gnu`, runs it under `qemu-aarch64 -singlestep -d exec,nochain`
//! (every executed instruction logged) and counts the instructions between the calls of
//! `mnoise_count_mark` that bracket each case.
//!
//! Run on its own (`cargo run --release --example count`), it runs the cases and prints
//! their names and a checksum.

use mnoise::HashSource;
use std::hint::black_box;

/// Points per case.
const N: usize = 1024;

/// The sources counted, with their labels.
const SOURCES: [(HashSource, &str); 2] = [
    (HashSource::Compute, "compute"),
    (HashSource::Table, "table"),
];

/// The marker the counting script looks for, called before and after each case.
#[unsafe(no_mangle)]
#[inline(never)]
pub extern "C" fn mnoise_count_mark() {
    black_box(());
}

fn main() {
    // Points in [-100, 100), from a fixed linear congruential sequence.
    let mut state = 0x2545_f491_u32;
    let mut next = || {
        state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (state >> 8) as f32 / (1u32 << 24) as f32 * 200.0 - 100.0
    };
    let axes: [Vec<f32>; 4] = core::array::from_fn(|_| (0..N).map(|_| next()).collect());
    let [xs, ys, zs, ws] = [&axes[0][..], &axes[1][..], &axes[2][..], &axes[3][..]];
    let mut out = vec![0f32; N];
    let mut names = Vec::new();
    let mut sum = 0f32;
    // The loop's and the marker's own cost, subtracted by the script.
    mnoise_count_mark();
    mnoise_count_mark();
    names.push("baseline".to_string());
    for dim in 1..=4 {
        for (source, label) in SOURCES {
            let run = |out: &mut [f32]| match dim {
                1 => mnoise::fill1_with(source, xs, out),
                2 => mnoise::fill2_with(source, xs, ys, out),
                3 => mnoise::fill3_with(source, xs, ys, zs, out),
                _ => mnoise::fill4_with(source, xs, ys, zs, ws, out),
            };
            // Once outside the markers, so that the count has no first-call effects.
            run(&mut out).expect("equal lengths");
            mnoise_count_mark();
            run(black_box(&mut out)).expect("equal lengths");
            mnoise_count_mark();
            sum += out.iter().sum::<f32>();
            names.push(format!("fill{dim}_with {label}"));
        }
    }
    // The fills that take no source (the choice of `dispatch::auto_source`).
    for dim in 1..=4 {
        let run = |out: &mut [f32]| match dim {
            1 => mnoise::fill1(xs, out),
            2 => mnoise::fill2(xs, ys, out),
            3 => mnoise::fill3(xs, ys, zs, out),
            _ => mnoise::fill4(xs, ys, zs, ws, out),
        };
        run(&mut out).expect("equal lengths");
        mnoise_count_mark();
        run(black_box(&mut out)).expect("equal lengths");
        mnoise_count_mark();
        sum += out.iter().sum::<f32>();
        names.push(format!("fill{dim} (no source given)"));
    }
    // The fills with a gradient (their default source is `HashSource::default()`).
    let mut grads = [vec![0f32; N], vec![0f32; N], vec![0f32; N], vec![0f32; N]];
    for dim in 1..=4 {
        for (source, label) in SOURCES {
            let noise = mnoise::ModifiedNoise::new(0).with_hash(source);
            let run = |out: &mut [f32], g: &mut [Vec<f32>; 4]| {
                let [a, b, c, d] = g;
                match dim {
                    1 => noise.fill1_d(xs, out, [a]),
                    2 => noise.fill2_d(xs, ys, out, [a, b]),
                    3 => noise.fill3_d(xs, ys, zs, out, [a, b, c]),
                    _ => noise.fill4_d(xs, ys, zs, ws, out, [a, b, c, d]),
                }
            };
            run(&mut out, &mut grads).expect("equal lengths");
            mnoise_count_mark();
            run(black_box(&mut out), &mut grads).expect("equal lengths");
            mnoise_count_mark();
            sum += out.iter().sum::<f32>() + grads.iter().flatten().sum::<f32>();
            names.push(format!("ModifiedNoise::fill{dim}_d {label}"));
        }
    }
    for name in &names {
        println!("{name}");
    }
    eprintln!("{N} points per case, checksum {sum}");
}
