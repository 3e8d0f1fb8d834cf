//! Exhaustive sweeps, ignored by default (minutes in release; far longer in debug). CI
//! runs them optimised, with everything else: `cargo test --release -- --include-ignored`
//! (these alone: `cargo test --release --test suite exhaustive:: -- --ignored`; the floor sweep
//! of every lane width is a unit test in `src/lane.rs`).
//!
//! - `noise1` on all 2^32 f32 bit patterns: the scalar reference against the table scalar
//!   path and the 4- and 8-lane kernels of both strategies, bit for bit (NaN == NaN);
//!   `noise1_d` (value and derivative) against the 8-lane table kernel, its value against
//!   `noise1`; and `fill1` (the default source and each `HashSource`) on the best
//!   run-time dispatch path of the CPU, so the lane types of `src/avx2.rs` and
//!   `src/avx512.rs` see every coordinate too.
//! - 2D, 3D and 4D: every lattice cell of one period (and a shifted copy) at a fixed
//!   sub-cell point, all paths against the scalar reference, and 2D/3D against the
//!   independent reference of `tests/common`.

use crate::common;
use common::{reference, same_bits};
use mnoise::wide::{f32x4, f32x8};
use mnoise::{HashSource, ModifiedNoise, compute, table};

/// Checks the kernels on the 8 inputs with bit patterns `bits` and returns the reference.
fn check8(bits: [u32; 8]) -> [f32; 8] {
    let x: [f32; 8] = bits.map(f32::from_bits);
    let r = x.map(mnoise::noise1);
    let t = x.map(table::noise1);
    let lo = f32x4::from([x[0], x[1], x[2], x[3]]);
    let hi = f32x4::from([x[4], x[5], x[6], x[7]]);
    let x8 = f32x8::from(x);
    let c4 = [
        compute::noise1_x4(lo).to_array(),
        compute::noise1_x4(hi).to_array(),
    ]
    .concat();
    let t4 = [
        table::noise1_x4(lo).to_array(),
        table::noise1_x4(hi).to_array(),
    ]
    .concat();
    let c8 = compute::noise1_x8(x8).to_array();
    let t8 = table::noise1_x8(x8).to_array();
    // The derivative: the scalar `noise1_d` against the table kernel on 8 lanes, and its
    // value against `noise1`.
    let (dv8, dg8) = ModifiedNoise::default()
        .with_hash(HashSource::Table)
        .noise1_d(x8);
    let (dv8, dg8) = (dv8.to_array(), dg8[0].to_array());
    for i in 0..8 {
        let (v, [g]) = mnoise::noise1_d(x[i]);
        assert!(
            same_bits(v, r[i]) && same_bits(dv8[i], v) && same_bits(dg8[i], g),
            "noise1_d({:e} = {:08x}) = ({v:e}, {g:e}), x8 table ({:e}, {:e}), noise1 {:e}",
            x[i],
            bits[i],
            dv8[i],
            dg8[i],
            r[i]
        );
    }
    for i in 0..8 {
        for (name, v) in [
            ("table", t[i]),
            ("compute x4", c4[i]),
            ("table x4", t4[i]),
            ("compute x8", c8[i]),
            ("table x8", t8[i]),
        ] {
            assert!(
                same_bits(v, r[i]),
                "{name} noise1({:e} = {:08x}) = {v:e}, reference {:e}",
                x[i],
                bits[i],
                r[i]
            );
        }
    }
    r
}

/// Inputs per block of the sweep: the fills run on whole blocks.
const BLOCK: usize = 4096;

#[test]
#[ignore = "exhaustive: 2^32 inputs; run with --release --ignored"]
fn noise1_all_bit_patterns() {
    let threads = std::thread::available_parallelism()
        .map_or(2, |n| n.get())
        .min(8) as u64;
    let total = 1u64 << 32;
    std::thread::scope(|s| {
        for t in 0..threads {
            s.spawn(move || {
                let block = BLOCK as u64;
                let (a, b) = (
                    total * t / threads / block * block,
                    total * (t + 1) / threads / block * block,
                );
                let (mut x, mut r, mut out) = (vec![0f32; BLOCK], [0f32; BLOCK], [0f32; BLOCK]);
                let mut v = a;
                while v < b {
                    for j in (0..BLOCK).step_by(8) {
                        let base = (v + j as u64) as u32;
                        let bits = std::array::from_fn(|i| base + i as u32);
                        r[j..j + 8].copy_from_slice(&check8(bits));
                        for i in 0..8 {
                            x[j + i] = f32::from_bits(bits[i]);
                        }
                    }
                    // The fills on the best dispatch path this CPU has (AVX-512 or AVX2
                    // lanes where present), with the default source and with each one.
                    for hash in [None, Some(HashSource::Compute), Some(HashSource::Table)] {
                        match hash {
                            None => mnoise::fill1(&x, &mut out),
                            Some(h) => mnoise::fill1_with(h, &x, &mut out),
                        }
                        .unwrap();
                        for i in 0..BLOCK {
                            assert!(
                                same_bits(out[i], r[i]),
                                "fill1 ({hash:?}, {:?}) at {:e} = {:08x}: {:e}, reference {:e}",
                                mnoise::dispatch(),
                                x[i],
                                x[i].to_bits(),
                                out[i],
                                r[i]
                            );
                        }
                    }
                    v += block;
                }
            });
        }
    });
    eprintln!("fills swept on {:?}", mnoise::dispatch());
}

fn cells<const N: usize>(shift: f32, sub: [f32; 4], f: impl Fn([f32; 4]) + Sync) {
    let cells = 61usize.pow(N as u32);
    let threads = std::thread::available_parallelism()
        .map_or(2, |n| n.get())
        .min(8);
    std::thread::scope(|s| {
        for t in 0..threads {
            let f = &f;
            s.spawn(move || {
                for c in (t..cells).step_by(threads) {
                    let mut p = [0f32; 4];
                    let mut r = c;
                    for k in 0..N {
                        p[k] = (r % 61) as f32 + shift + sub[k];
                        r /= 61;
                    }
                    f(p);
                }
            });
        }
    });
}

macro_rules! all_paths {
    ($p:expr, $dim:literal, $s:ident, $x4:ident, $x8:ident, [$($k:literal),+], $indep:expr) => {{
        let p: [f32; 4] = $p;
        let r = mnoise::$s($(p[$k]),+);
        let v4 = |f: fn($(all_paths!(@t $k f32x4)),+) -> f32x4| f($(f32x4::splat(p[$k])),+).to_array();
        let v8 = |f: fn($(all_paths!(@t $k f32x8)),+) -> f32x8| f($(f32x8::splat(p[$k])),+).to_array();
        let mut got = vec![("table", table::$s($(p[$k]),+))];
        got.extend(v4(compute::$x4).map(|v| ("compute x4", v)));
        got.extend(v4(table::$x4).map(|v| ("table x4", v)));
        got.extend(v8(compute::$x8).map(|v| ("compute x8", v)));
        got.extend(v8(table::$x8).map(|v| ("table x8", v)));
        if $indep {
            got.push(("independent reference", reference::noise(&p[..$dim])));
        }
        for (name, v) in got {
            assert!(same_bits(v, r), "{name} noise{}({:?}) = {v:e}, reference {r:e}", $dim, &p[..$dim]);
        }
    }};
    (@t $k:literal $t:ty) => { $t };
}

#[test]
#[ignore = "exhaustive: every lattice cell of one period; run with --release --ignored"]
fn every_cell_2d_3d_4d() {
    let sub = [0.3125, 0.625, 0.15625, 0.84375];
    for shift in [0.0, -61.0] {
        cells::<2>(shift, sub, |p| {
            all_paths!(p, 2, noise2, noise2_x4, noise2_x8, [0, 1], true)
        });
        cells::<3>(shift, sub, |p| {
            all_paths!(p, 3, noise3, noise3_x4, noise3_x8, [0, 1, 2], true)
        });
    }
    cells::<4>(0.0, sub, |p| {
        all_paths!(p, 4, noise4, noise4_x4, noise4_x8, [0, 1, 2, 3], false)
    });
}
