//! Exhaustive sweeps, ignored by default (minutes in release; far longer in debug). CI
//! runs them optimised, with everything else: `cargo test --release -- --include-ignored`
//! (these alone: `cargo test --release --test suite exhaustive:: -- --ignored`; the floor
//! sweep of every lane width is a unit test in `src/lane.rs`).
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

/// Panics at the first input where `got` and `want` differ in bits (NaN == NaN). (`name`
/// is formatted only then.)
fn check_block(name: impl std::fmt::Display, x: &[f32], got: &[f32], want: &[f32]) {
    if let Some(i) = (0..x.len()).find(|&i| !same_bits(got[i], want[i])) {
        panic!(
            "{name} at {:e} = {:08x}: {:e}, reference {:e}",
            x[i],
            x[i].to_bits(),
            got[i],
            want[i]
        );
    }
}

/// Inputs per block of the sweep: every path runs on a whole block, one path after another
/// (not 8 inputs through every path: 153 s instead of 179 for this test on a 2-vCPU Zen 4).
const BLOCK: usize = 4096;

/// `out` from `f` on each `W` consecutive inputs of `x` (a `W`-lane kernel on arrays).
fn by_vectors<const W: usize>(x: &[f32], out: &mut [f32], f: impl Fn([f32; W]) -> [f32; W]) {
    for (o, c) in out.chunks_exact_mut(W).zip(x.chunks_exact(W)) {
        o.copy_from_slice(&f(*c.first_chunk::<W>().unwrap()));
    }
}

/// Every path of `noise1` on the block `x`, against the scalar reference.
fn check_noise1_block(
    x: &[f32; BLOCK],
    r: &mut [f32; BLOCK],
    g: &mut [f32; BLOCK],
    out: &mut [f32; BLOCK],
) {
    for i in 0..BLOCK {
        r[i] = mnoise::noise1(x[i]);
    }
    for i in 0..BLOCK {
        out[i] = table::noise1(x[i]);
    }
    check_block("table noise1", x, out, r);
    // The derivative: the scalar `noise1_d`'s value against `noise1`; its derivative and
    // value against the table kernel on 8 lanes (below).
    for i in 0..BLOCK {
        let (v, [d]) = mnoise::noise1_d(x[i]);
        out[i] = v;
        g[i] = d;
    }
    check_block("noise1_d value", x, out, r);
    for (name, f) in [
        ("compute x4", compute::noise1_x4 as fn(f32x4) -> f32x4),
        ("table x4", table::noise1_x4),
    ] {
        by_vectors::<4>(x, out, |c| f(f32x4::from(c)).to_array());
        check_block(name, x, out, r);
    }
    for (name, f) in [
        ("compute x8", compute::noise1_x8 as fn(f32x8) -> f32x8),
        ("table x8", table::noise1_x8),
    ] {
        by_vectors::<8>(x, out, |c| f(f32x8::from(c)).to_array());
        check_block(name, x, out, r);
    }
    let table_d = ModifiedNoise::default().with_hash(HashSource::Table);
    let mut d8 = [0f32; BLOCK];
    for ((o, d), c) in out
        .chunks_exact_mut(8)
        .zip(d8.chunks_exact_mut(8))
        .zip(x.chunks_exact(8))
    {
        let (v, [dv]) = table_d.noise1_d(f32x8::from(*c.first_chunk::<8>().unwrap()));
        o.copy_from_slice(&v.to_array());
        d.copy_from_slice(&dv.to_array());
    }
    check_block("table x8 noise1_d value", x, out, r);
    check_block(
        "table x8 noise1_d derivative (against the scalar noise1_d's)",
        x,
        &d8,
        g,
    );
    // The fills on the best dispatch path this CPU has (AVX-512 or AVX2 lanes where
    // present), with the default source and with each one.
    for hash in [None, Some(HashSource::Compute), Some(HashSource::Table)] {
        match hash {
            None => mnoise::fill1(x, out),
            Some(h) => mnoise::fill1_with(h, x, out),
        }
        .unwrap();
        check_block(
            format_args!("fill1 ({hash:?}, {:?})", mnoise::dispatch()),
            x,
            out,
            r,
        );
    }
}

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
                let mut x = [0f32; BLOCK];
                let (mut r, mut g, mut out) = ([0f32; BLOCK], [0f32; BLOCK], [0f32; BLOCK]);
                let mut v = a;
                while v < b {
                    for (i, x) in x.iter_mut().enumerate() {
                        *x = f32::from_bits((v + i as u64) as u32);
                    }
                    check_noise1_block(&x, &mut r, &mut g, &mut out);
                    v += block;
                }
            });
        }
    });
    eprintln!("fills swept on {:?}", mnoise::dispatch());
}

/// Every lattice cell of one period in `N` dimensions, `shift` plus `sub` within each, as
/// groups of 8 points (distinct cells, one per lane; the last group is filled up with its
/// first cell), shared among the cores.
fn cells<const N: usize>(shift: f32, sub: [f32; 4], f: impl Fn(&[[f32; 4]; 8]) + Sync) {
    let cells = 61usize.pow(N as u32);
    let groups = cells.div_ceil(8);
    let threads = std::thread::available_parallelism()
        .map_or(2, |n| n.get())
        .min(8);
    std::thread::scope(|s| {
        for t in 0..threads {
            let f = &f;
            s.spawn(move || {
                for g in (t..groups).step_by(threads) {
                    let p: [[f32; 4]; 8] = std::array::from_fn(|j| {
                        let mut c = g * 8 + j;
                        if c >= cells {
                            c = g * 8;
                        }
                        let mut p = [0f32; 4];
                        for k in 0..N {
                            p[k] = (c % 61) as f32 + shift + sub[k];
                            c /= 61;
                        }
                        p
                    });
                    f(&p);
                }
            });
        }
    });
}

macro_rules! all_paths {
    ($p:expr, $dim:literal, $s:ident, $x4:ident, $x8:ident, [$($k:literal),+], $indep:expr) => {{
        let p: &[[f32; 4]; 8] = $p;
        let r = p.map(|p| mnoise::$s($(p[$k]),+));
        let half = |h: usize, k: usize| f32x4::from(std::array::from_fn(|j| p[h * 4 + j][k]));
        let v4 = |f: fn($(all_paths!(@t $k f32x4)),+) -> f32x4| {
            [f($(half(0, $k)),+).to_array(), f($(half(1, $k)),+).to_array()].concat()
        };
        let v8 = |f: fn($(all_paths!(@t $k f32x8)),+) -> f32x8| {
            f($(f32x8::from(p.map(|p| p[$k]))),+).to_array()
        };
        let mut got = vec![("table", p.map(|p| table::$s($(p[$k]),+)).to_vec())];
        got.push(("compute x4", v4(compute::$x4)));
        got.push(("table x4", v4(table::$x4)));
        got.push(("compute x8", v8(compute::$x8).to_vec()));
        got.push(("table x8", v8(table::$x8).to_vec()));
        if $indep {
            got.push(("independent reference", p.map(|p| reference::noise(&p[..$dim])).to_vec()));
        }
        for (name, v) in got {
            for j in 0..8 {
                assert!(
                    same_bits(v[j], r[j]),
                    "{name} noise{}({:?}) (lane {j}) = {:e}, reference {:e}",
                    $dim,
                    &p[j][..$dim],
                    v[j],
                    r[j]
                );
            }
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
