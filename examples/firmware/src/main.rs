//! mnoise on a Cortex-M4F (thumbv7em-none-eabihf), no allocator, public API only.
//!
//! 1. Fills a 60-pixel LED-strip brightness buffer with animated 2D noise, as firmware
//!    would (a grid fill: one row of 60 samples per frame).
//! 2. Checks every conformance vector of `tests/data/` on the scalar, 4-lane and 8-lane
//!    paths of both hash strategies and through the batch fill, and exits non-zero on the
//!    first mismatch.
//!
//! Run under QEMU: `cargo run --release` in this folder (see the README).
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use mnoise::wide::{f32x4, f32x8};
use mnoise::{Grid, compute, table};
use panic_semihosting as _;

const DATA: [&str; 4] = [
    include_str!("../../../tests/data/noise1.txt"),
    include_str!("../../../tests/data/noise2.txt"),
    include_str!("../../../tests/data/noise3.txt"),
    include_str!("../../../tests/data/noise4.txt"),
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

fn hex(s: &str) -> u32 {
    u32::from_str_radix(s, 16).unwrap_or_else(|_| panic!("bad hex {s}"))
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
        for (b, v) in bytes.iter_mut().zip(&strip) {
            *b = ((v + 1.0) * 127.5) as u8;
        }
        hprintln!("frame {}: {:?}", frame, &bytes[..12]);
    }

    // 2. The conformance vectors on every path, and through the batch fill in blocks.
    let mut checked = 0u32;
    for (d, text) in DATA.iter().enumerate() {
        let dim = d + 1;
        let mut block = [[0f32; 4]; 16];
        let mut expect = [0f32; 16];
        let mut n = 0;
        for line in text
            .lines()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        {
            let mut fields = line.split_whitespace();
            let mut p = [0f32; 4];
            for c in p.iter_mut().take(dim) {
                *c = f32::from_bits(hex(fields.next().unwrap_or("0")));
            }
            let want = match fields.next() {
                Some("nan") => f32::NAN,
                Some(b) => f32::from_bits(hex(b)),
                None => panic!("short line: {line}"),
            };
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
        "conformance: {} vectors, 6 paths each and the batch fill: all equal",
        checked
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
    let mut out = [0f32; 16];
    let out = &mut out[..n];
    let r = match dim {
        1 => mnoise::fill1(&xs[..n], out),
        2 => mnoise::fill2(&xs[..n], &ys[..n], out),
        3 => mnoise::fill3(&xs[..n], &ys[..n], &zs[..n], out),
        _ => mnoise::fill4(&xs[..n], &ys[..n], &zs[..n], &ws[..n], out),
    };
    r.unwrap();
    for (i, (o, e)) in out.iter().zip(expect).enumerate() {
        if !same(*o, *e) {
            hprintln!("MISMATCH batch fill noise{} at {:?}", dim, &pts[i][..dim]);
            debug::exit(debug::EXIT_FAILURE);
        }
    }
}
