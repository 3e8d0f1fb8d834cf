//! mnoise on a Cortex-M4F (thumbv7em-none-eabihf), no allocator, public API only.
//!
//! 1. Fills a 60-pixel LED-strip brightness buffer with animated 2D noise, as firmware
//!    would (a grid fill: one row of 60 samples per frame).
//! 2. Checks every conformance vector of `tests/data/` on the scalar, 4-lane and 8-lane
//!    paths of both hash strategies and through the batch fill, and every derivative
//!    vector (value and gradient) on the scalar `noiseN_d` and on 4 and 8 lanes of both
//!    hash sources; exits non-zero on the first mismatch.
//!
//! Run under QEMU: `cargo run --release` in this folder (see the README).
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use mnoise::wide::{f32x4, f32x8};
use mnoise::{Grid, HashSource, ModifiedNoise, compute, table};
use panic_semihosting as _;

const DATA: [&str; 4] = [
    include_str!("../../../tests/data/noise1.txt"),
    include_str!("../../../tests/data/noise2.txt"),
    include_str!("../../../tests/data/noise3.txt"),
    include_str!("../../../tests/data/noise4.txt"),
];

const DDATA: [&str; 4] = [
    include_str!("../../../tests/data/dnoise1.txt"),
    include_str!("../../../tests/data/dnoise2.txt"),
    include_str!("../../../tests/data/dnoise3.txt"),
    include_str!("../../../tests/data/dnoise4.txt"),
];

fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// Every path at one point; `Err(path)` names the first one that differs.
fn check(dim: usize, p: [f32; 4], want: f32) -> Result<(), &'static str> {
    let [x, y, z, w] = p;
    let lanes4 = |v: f32| f32x4::splat(v);
    let lanes8 = |v: f32| f32x8::splat(v);
    let (x4, y4, z4, w4) = (lanes4(x), lanes4(y), lanes4(z), lanes4(w));
    let (x8, y8, z8, w8) = (lanes8(x), lanes8(y), lanes8(z), lanes8(w));
    let got: [(&str, f32); 6] = match dim {
        1 => [
            ("compute scalar", compute::noise1(x)),
            ("table scalar", table::noise1(x)),
            ("compute x4", compute::noise1_x4(x4).to_array()[3]),
            ("table x4", table::noise1_x4(x4).to_array()[1]),
            ("compute x8", compute::noise1_x8(x8).to_array()[7]),
            ("table x8", table::noise1_x8(x8).to_array()[5]),
        ],
        2 => [
            ("compute scalar", compute::noise2(x, y)),
            ("table scalar", table::noise2(x, y)),
            ("compute x4", compute::noise2_x4(x4, y4).to_array()[3]),
            ("table x4", table::noise2_x4(x4, y4).to_array()[1]),
            ("compute x8", compute::noise2_x8(x8, y8).to_array()[7]),
            ("table x8", table::noise2_x8(x8, y8).to_array()[5]),
        ],
        3 => [
            ("compute scalar", compute::noise3(x, y, z)),
            ("table scalar", table::noise3(x, y, z)),
            ("compute x4", compute::noise3_x4(x4, y4, z4).to_array()[3]),
            ("table x4", table::noise3_x4(x4, y4, z4).to_array()[1]),
            ("compute x8", compute::noise3_x8(x8, y8, z8).to_array()[7]),
            ("table x8", table::noise3_x8(x8, y8, z8).to_array()[5]),
        ],
        _ => [
            ("compute scalar", compute::noise4(x, y, z, w)),
            ("table scalar", table::noise4(x, y, z, w)),
            (
                "compute x4",
                compute::noise4_x4(x4, y4, z4, w4).to_array()[3],
            ),
            ("table x4", table::noise4_x4(x4, y4, z4, w4).to_array()[1]),
            (
                "compute x8",
                compute::noise4_x8(x8, y8, z8, w8).to_array()[7],
            ),
            ("table x8", table::noise4_x8(x8, y8, z8, w8).to_array()[5]),
        ],
    };
    for (name, v) in got {
        if !same(v, want) {
            return Err(name);
        }
    }
    Ok(())
}

/// Value and gradient (`[v, d/dx, ..]`, unused entries 0) of every derivative path at one
/// point; `Err(path)` names the first one that differs from `want`.
fn check_d(dim: usize, p: [f32; 4], want: [f32; 5]) -> Result<(), &'static str> {
    let [x, y, z, w] = p;
    let pack = |v: f32, g: &[f32]| {
        let mut r = [0f32; 5];
        r[0] = v;
        r[1..=g.len()].copy_from_slice(g);
        r
    };
    let scalar = match dim {
        1 => {
            let (v, g) = mnoise::noise1_d(x);
            pack(v, &g)
        }
        2 => {
            let (v, g) = mnoise::noise2_d(x, y);
            pack(v, &g)
        }
        3 => {
            let (v, g) = mnoise::noise3_d(x, y, z);
            pack(v, &g)
        }
        _ => {
            let (v, g) = mnoise::noise4_d(x, y, z, w);
            pack(v, &g)
        }
    };
    let mut got = [("scalar noiseN_d", scalar); 7];
    for (h, hash) in [HashSource::Compute, HashSource::Table]
        .into_iter()
        .enumerate()
    {
        let n = ModifiedNoise::default().with_hash(hash);
        let (x4, y4, z4, w4) = (
            f32x4::splat(x),
            f32x4::splat(y),
            f32x4::splat(z),
            f32x4::splat(w),
        );
        let (x8, y8, z8, w8) = (
            f32x8::splat(x),
            f32x8::splat(y),
            f32x8::splat(z),
            f32x8::splat(w),
        );
        let lane4 = |v: f32x4, g: &[f32x4]| {
            let mut r = [0f32; 5];
            r[0] = v.to_array()[2];
            for (o, c) in r[1..].iter_mut().zip(g) {
                *o = c.to_array()[2];
            }
            r
        };
        let lane8 = |v: f32x8, g: &[f32x8]| {
            let mut r = [0f32; 5];
            r[0] = v.to_array()[6];
            for (o, c) in r[1..].iter_mut().zip(g) {
                *o = c.to_array()[6];
            }
            r
        };
        let (r4, r8) = match dim {
            1 => {
                let ((a, ga), (b, gb)) = (n.noise1_d(x4), n.noise1_d(x8));
                (lane4(a, &ga), lane8(b, &gb))
            }
            2 => {
                let ((a, ga), (b, gb)) = (n.noise2_d(x4, y4), n.noise2_d(x8, y8));
                (lane4(a, &ga), lane8(b, &gb))
            }
            3 => {
                let ((a, ga), (b, gb)) = (n.noise3_d(x4, y4, z4), n.noise3_d(x8, y8, z8));
                (lane4(a, &ga), lane8(b, &gb))
            }
            _ => {
                let a = n.noise4_d(x4, y4, z4, w4);
                let b = n.noise4_d(x8, y8, z8, w8);
                (lane4(a.0, &a.1), lane8(b.0, &b.1))
            }
        };
        let names = [["compute x4", "compute x8"], ["table x4", "table x8"]][h];
        got[1 + 2 * h] = (names[0], r4);
        got[2 + 2 * h] = (names[1], r8);
        // The gradient fill, on one point.
        let (mut v, mut g) = ([0f32; 1], [[0f32; 1]; 4]);
        let [g0, g1, g2, g3] = &mut g;
        let r = match dim {
            1 => n.fill1_d(&[x], &mut v, [g0]),
            2 => n.fill2_d(&[x], &[y], &mut v, [g0, g1]),
            3 => n.fill3_d(&[x], &[y], &[z], &mut v, [g0, g1, g2]),
            _ => n.fill4_d(&[x], &[y], &[z], &[w], &mut v, [g0, g1, g2, g3]),
        };
        if r.is_err() {
            return Err("fillN_d refused equal lengths");
        }
        got[5 + h] = (
            ["compute fillN_d", "table fillN_d"][h],
            [v[0], g[0][0], g[1][0], g[2][0], g[3][0]],
        );
    }
    for (name, r) in got {
        if !r.iter().zip(&want).take(dim + 1).all(|(a, b)| same(*a, *b)) {
            return Err(name);
        }
    }
    Ok(())
}

fn hex(s: &str) -> u32 {
    u32::from_str_radix(s, 16).unwrap_or_else(|_| panic!("bad hex {s}"))
}

/// The cases of a data file of dimension `dim` with `outs` expected results per line: the
/// point (unused coordinates 0) and the results (`nan` as NaN; unused entries 0).
fn cases(text: &str, dim: usize, outs: usize) -> impl Iterator<Item = ([f32; 4], [f32; 5])> + '_ {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(move |line| {
            let mut fields = line.split_whitespace();
            let mut p = [0f32; 4];
            for c in p.iter_mut().take(dim) {
                *c = f32::from_bits(hex(fields.next().unwrap_or("0")));
            }
            let mut want = [0f32; 5];
            for o in want.iter_mut().take(outs) {
                *o = match fields.next() {
                    Some("nan") => f32::NAN,
                    Some(b) => f32::from_bits(hex(b)),
                    None => panic!("short line: {line}"),
                };
            }
            (p, want)
        })
}

/// A 3D grid (runs of z samples in one lattice cell, corner partial sums), with and without
/// its gradient, against the point functions. Not inlined, so that its stack frame (the 3D
/// grid scratch) is its own and `main`'s stays that of the 2D strip.
#[inline(never)]
fn check_grid3() {
    // A 3D grid (runs of z samples in one lattice cell, corner partial sums) likewise.
    let grid = Grid::new([7, 3, 9])
        .with_step([0.3, -0.7, 0.15])
        .with_origin([-1.1, 2.5, 0.4]);
    let mut vol = [0.0f32; 7 * 3 * 9];
    mnoise::fill_grid3(&grid, &mut vol).unwrap();
    for (i, v) in vol.iter().enumerate() {
        let (x, y, z) = (
            grid.coord(0, i % 7),
            grid.coord(1, (i / 7) % 3),
            grid.coord(2, i / 21),
        );
        if v.to_bits() != mnoise::noise3(x, y, z).to_bits() {
            hprintln!("MISMATCH fill_grid3 sample {}", i);
            debug::exit(debug::EXIT_FAILURE);
        }
    }
    // And the same 3D grid with its gradient.
    let (mut gx, mut gy, mut gz) = ([0.0f32; 189], [0.0f32; 189], [0.0f32; 189]);
    ModifiedNoise::default()
        .fill_grid3_d(&grid, &mut vol, [&mut gx, &mut gy, &mut gz])
        .unwrap();
    for i in 0..vol.len() {
        let (x, y, z) = (
            grid.coord(0, i % 7),
            grid.coord(1, (i / 7) % 3),
            grid.coord(2, i / 21),
        );
        let (v, g) = mnoise::noise3_d(x, y, z);
        let got = [vol[i], gx[i], gy[i], gz[i]];
        if got
            .iter()
            .zip([v, g[0], g[1], g[2]])
            .any(|(a, b)| a.to_bits() != b.to_bits())
        {
            hprintln!("MISMATCH fill_grid3_d sample {}", i);
            debug::exit(debug::EXIT_FAILURE);
        }
    }
}

#[entry]
fn main() -> ! {
    // 1. An LED strip: 60 pixels, brightness 0..=255, three frames of drifting noise.
    let mut strip = [0.0f32; 60];
    let mut bytes = [0u8; 60];
    for frame in 0..3 {
        let grid = Grid::new([60, 1])
            .with_step([0.1, 0.0])
            .with_origin([0.0, frame as f32 * 0.05]);
        mnoise::fill_grid2(&grid, &mut strip).unwrap();
        for (i, (b, v)) in bytes.iter_mut().zip(&strip).enumerate() {
            // The grid engine on this target's scalar lanes gives the point function's bits.
            let want = mnoise::noise2(grid.coord(0, i), grid.coord(1, 0));
            if v.to_bits() != want.to_bits() {
                hprintln!("MISMATCH fill_grid2 frame {} pixel {}", frame, i);
                debug::exit(debug::EXIT_FAILURE);
            }
            *b = ((v + 1.0) * 127.5) as u8;
        }
        hprintln!("frame {}: {:?}", frame, &bytes[..12]);
    }
    check_grid3();
    hprintln!("grids: 180 + 189 samples (and 189 gradients) equal the point functions");

    // 2. The conformance vectors on every path, and through the batch fill in blocks.
    let mut checked = 0u32;
    for (d, text) in DATA.iter().enumerate() {
        let dim = d + 1;
        let mut block = [[0f32; 4]; 16];
        let mut expect = [0f32; 16];
        let mut n = 0;
        for (p, [want, ..]) in cases(text, dim, 1) {
            if let Err(path) = check(dim, p, want) {
                hprintln!("MISMATCH noise{} {:?} on {}", dim, &p[..dim], path);
                debug::exit(debug::EXIT_FAILURE);
            }
            block[n] = p;
            expect[n] = want;
            n += 1;
            if n == block.len() {
                batch(dim, &block, &expect);
                n = 0;
            }
            checked += 1;
        }
        batch(dim, &block[..n], &expect[..n]);
    }
    hprintln!(
        "conformance: {} vectors, 6 paths each and the batch fills (no source, compute, table): all equal",
        checked
    );

    // 3. The derivative vectors: value and gradient, on 7 paths each (the scalar function, 4
    // and 8 lanes and the gradient fill of both sources).
    let mut checked_d = 0u32;
    for (d, text) in DDATA.iter().enumerate() {
        let dim = d + 1;
        for (p, want) in cases(text, dim, dim + 1) {
            if let Err(path) = check_d(dim, p, want) {
                hprintln!("MISMATCH noise{}_d {:?} on {}", dim, &p[..dim], path);
                debug::exit(debug::EXIT_FAILURE);
            }
            checked_d += 1;
        }
    }
    if checked_d == 0 {
        hprintln!("no derivative vectors read");
        debug::exit(debug::EXIT_FAILURE);
    }
    hprintln!(
        "derivatives: {} vectors, 7 paths each: value and gradient all equal",
        checked_d
    );
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::wfi();
    }
}

/// The batch fill over a block of conformance points.
fn batch(dim: usize, pts: &[[f32; 4]], expect: &[f32]) {
    let col = |k: usize| {
        let mut c = [0f32; 16];
        for (v, p) in c.iter_mut().zip(pts) {
            *v = p[k];
        }
        c
    };
    let (xs, ys, zs, ws) = (col(0), col(1), col(2), col(3));
    let n = pts.len();
    // The fill without a source, then each source.
    for hash in [None, Some(HashSource::Compute), Some(HashSource::Table)] {
        let mut out = [0f32; 16];
        let out = &mut out[..n];
        let (x, y, z, w) = (&xs[..n], &ys[..n], &zs[..n], &ws[..n]);
        let r = match (dim, hash) {
            (1, None) => mnoise::fill1(x, out),
            (2, None) => mnoise::fill2(x, y, out),
            (3, None) => mnoise::fill3(x, y, z, out),
            (_, None) => mnoise::fill4(x, y, z, w, out),
            (1, Some(h)) => mnoise::fill1_with(h, x, out),
            (2, Some(h)) => mnoise::fill2_with(h, x, y, out),
            (3, Some(h)) => mnoise::fill3_with(h, x, y, z, out),
            (_, Some(h)) => mnoise::fill4_with(h, x, y, z, w, out),
        };
        r.unwrap();
        for (i, (o, e)) in out.iter().zip(expect).enumerate() {
            if !same(*o, *e) {
                hprintln!(
                    "MISMATCH batch fill ({:?}) noise{} at {:?}",
                    hash,
                    dim,
                    &pts[i][..dim]
                );
                debug::exit(debug::EXIT_FAILURE);
            }
        }
    }
}
