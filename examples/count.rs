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

/// One case: `fill` once outside the markers (so that the count has no first-call
/// effects), then once between them; its name appended to `names`.
fn case<E: core::fmt::Debug>(
    names: &mut Vec<String>,
    name: String,
    mut fill: impl FnMut() -> Result<(), E>,
) {
    fill().expect("equal lengths");
    mnoise_count_mark();
    black_box(fill()).expect("equal lengths");
    mnoise_count_mark();
    names.push(name);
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
    let mut grads = [vec![0f32; N], vec![0f32; N], vec![0f32; N], vec![0f32; N]];
    let mut names = Vec::new();
    // The markers' own cost, subtracted by the script.
    mnoise_count_mark();
    mnoise_count_mark();
    names.push("baseline".to_string());
    for dim in 1..=4 {
        for (source, label) in SOURCES {
            case(&mut names, format!("fill{dim}_with {label}"), || {
                let out = black_box(&mut out[..]);
                match dim {
                    1 => mnoise::fill1_with(source, xs, out),
                    2 => mnoise::fill2_with(source, xs, ys, out),
                    3 => mnoise::fill3_with(source, xs, ys, zs, out),
                    _ => mnoise::fill4_with(source, xs, ys, zs, ws, out),
                }
            });
        }
    }
    // The fills that take no source (the choice of `dispatch::auto_source`).
    for dim in 1..=4 {
        case(&mut names, format!("fill{dim} (no source given)"), || {
            let out = black_box(&mut out[..]);
            match dim {
                1 => mnoise::fill1(xs, out),
                2 => mnoise::fill2(xs, ys, out),
                3 => mnoise::fill3(xs, ys, zs, out),
                _ => mnoise::fill4(xs, ys, zs, ws, out),
            }
        });
    }
    // The fills with a gradient (their default source is `HashSource::default()`).
    for dim in 1..=4 {
        for (source, label) in SOURCES {
            let noise = mnoise::ModifiedNoise::new(0).with_hash(source);
            case(
                &mut names,
                format!("ModifiedNoise::fill{dim}_d {label}"),
                || {
                    let out = black_box(&mut out[..]);
                    let [a, b, c, d] = &mut grads;
                    match dim {
                        1 => noise.fill1_d(xs, out, [a]),
                        2 => noise.fill2_d(xs, ys, out, [a, b]),
                        3 => noise.fill3_d(xs, ys, zs, out, [a, b, c]),
                        _ => noise.fill4_d(xs, ys, zs, ws, out, [a, b, c, d]),
                    }
                },
            );
        }
    }
    // The scalar functions in a plain loop, as a user writes it (and as `compare`'s
    // `mnoise (scalar loop)` rows do): what the compiler makes of them on this target.
    for dim in 1..=4 {
        case(&mut names, format!("loop noise{dim}"), || {
            let o = black_box(&mut out[..]);
            match dim {
                1 => (0..o.len()).for_each(|i| o[i] = mnoise::noise1(xs[i])),
                2 => (0..o.len()).for_each(|i| o[i] = mnoise::noise2(xs[i], ys[i])),
                3 => (0..o.len()).for_each(|i| o[i] = mnoise::noise3(xs[i], ys[i], zs[i])),
                _ => (0..o.len()).for_each(|i| o[i] = mnoise::noise4(xs[i], ys[i], zs[i], ws[i])),
            }
            Ok::<(), ()>(())
        });
    }
    for name in &names {
        println!("{name}");
    }
    let sum: f32 = out.iter().chain(grads.iter().flatten()).sum();
    eprintln!("{N} points per case, checksum of the last outputs {sum}");
}
