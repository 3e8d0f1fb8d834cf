//! Instruction counts of the kernels and fills under callgrind: steady on a shared,
//! noisy machine, where wall time is not. `cargo bench --bench instructions` prints
//! instructions per sample for every case (it re-runs itself under
//! `valgrind --tool=callgrind`, counting only inside the measured function).
//!
//! Needs valgrind on the PATH (Debian: `apt-get install valgrind`); without it the bench
//! fails (exit code 2) rather than pass having counted nothing.

mod common;
use common::Points;
use mnoise::wide::{f32x4, f32x8};
use mnoise::{Grid, HashSource, ModifiedNoise, compute, table};
use std::hint::black_box;
use std::process::Command;

const N: usize = 1 << 14;

const CASES: &[&str] = &[
    "1D scalar compute",
    "1D scalar table",
    "1D x4 compute",
    "1D x4 table",
    "1D x8 compute",
    "1D x8 table",
    "2D scalar compute",
    "2D scalar table",
    "2D x4 compute",
    "2D x4 table",
    "2D x8 compute",
    "2D x8 table",
    "3D scalar compute",
    "3D scalar table",
    "3D x4 compute",
    "3D x4 table",
    "3D x8 compute",
    "3D x8 table",
    "4D scalar compute",
    "4D scalar table",
    "4D x4 compute",
    "4D x4 table",
    "4D x8 compute",
    "4D x8 table",
    "fill3 compute",
    "fill3 table",
    "3D scalar seeded compute",
    "3D x8 seeded compute",
    "fill3 seeded compute",
    "fill3 seeded table",
    "grid3 64^3 1/16 seeded compute",
    "fill1 compute",
    "fill1 deriv compute",
    "fill2 compute",
    "fill2 deriv compute",
    "fill3 deriv compute",
    "fill4 compute",
    "fill4 deriv compute",
    "grid2 512x512 1/16 deriv compute",
    "grid3 64^3 1/16 deriv compute",
    "grid2 512x512 1/16 compute",
    "grid2 512x512 1/16 table",
    "grid2 512x512 1/8 compute",
    "grid2 512x512 1/4 compute",
    "grid3 64^3 1/16 compute",
    "grid3 64^3 1/16 table",
    "grid3 64^3 1/8 compute",
    "grid3 64^3 1/4 compute",
    // Issue 12: a 3-octave fBm grid (lacunarity 2, as in the peer comparison) against the
    // one-octave grid above.
    "grid3 64^3 1/16 fBm 3 octaves compute",
    "grid2 512x512 1/16 fBm 3 octaves compute",
    // Their gradient grids (`Fractal::fill_gridN_d`).
    "grid3 64^3 1/16 fBm 3 octaves deriv",
    "grid2 512x512 1/16 fBm 3 octaves deriv",
    // Every hash source of the fills, per path valgrind can run and dimension (the README's
    // "Lookup vs compute" table): `fillN_with` with `limit_dispatch`.
    "source build 1D compute",
    "source build 1D table",
    "source build 2D compute",
    "source build 2D table",
    "source build 3D compute",
    "source build 3D table",
    "source build 4D compute",
    "source build 4D table",
    "source AVX2 1D compute",
    "source AVX2 1D table",
    "source AVX2 2D compute",
    "source AVX2 2D table",
    "source AVX2 3D compute",
    "source AVX2 3D table",
    "source AVX2 4D compute",
    "source AVX2 4D table",
    // The fractal's scalar call in a loop over points (`Fractal::eval2` / `eval3`, the
    // `compare` bench's `loop Fractal::evalN` rows), 3 octaves of lacunarity 2 as in the fBm grids.
    "2D scalar fBm 3 octaves",
    "3D scalar fBm 3 octaves",
    // The fractal's batch fill (`Fractal::fill2` / `fill3`, the `compare` bench's `scat2`
    // and `scat3` fBm rows), the same fractal.
    "fill2 fBm 3 octaves",
    "fill3 fBm 3 octaves",
    // The same with the gradient (`Fractal::fill2_d` / `fill3_d`).
    "fill2 fBm 3 octaves deriv",
    "fill3 fBm 3 octaves deriv",
    // The scalar functions in a plain loop over points (`compare`'s `loop noiseN` rows):
    // what the compiler makes of the loop (on x86 it vectorizes it), per point.
    "2D scalar loop",
    "3D scalar loop",
];

macro_rules! lanes {
    ($V:ident, $W:literal, $m:ident, $dim:expr, $p:expr, $out:expr, $n1:ident, $n2:ident, $n3:ident, $n4:ident) => {{
        let l = |k: usize, i: usize| $V::from(<[f32; $W]>::try_from(&$p.c[k][i..i + $W]).unwrap());
        for i in (0..N).step_by($W) {
            let (x, y, z, w) = (l(0, i), l(1, i), l(2, i), l(3, i));
            let v = match $dim {
                1 => $m::$n1(x),
                2 => $m::$n2(x, y),
                3 => $m::$n3(x, y, z),
                _ => $m::$n4(x, y, z, w),
            };
            $out[i..i + $W].copy_from_slice(&v.to_array());
        }
    }};
}

/// The measured work of one case: fills `out`, returns the number of samples.
#[inline(never)]
fn measured(case: &str, p: &Points, out: &mut [f32], g: &mut [Vec<f32>; 3]) -> usize {
    let dim = case.as_bytes()[0].wrapping_sub(b'0') as usize;
    let [x, y, z, w] = &p.c;
    if let Some(rest) = case.strip_prefix("source ") {
        // "source PATH ND SOURCE": the fill of values with that source, on that path.
        let words: Vec<&str> = rest.split(' ').collect();
        let cap = match words[0] {
            "build" => mnoise::Dispatch::Build,
            _ => mnoise::Dispatch::Avx2,
        };
        let h = if words[2] == "table" {
            HashSource::Table
        } else {
            HashSource::Compute
        };
        mnoise::limit_dispatch(cap);
        match words[1] {
            "1D" => mnoise::fill1_with(h, &x[..N], &mut out[..N]),
            "2D" => mnoise::fill2_with(h, &x[..N], &y[..N], &mut out[..N]),
            "3D" => mnoise::fill3_with(h, &x[..N], &y[..N], &z[..N], &mut out[..N]),
            _ => mnoise::fill4_with(h, &x[..N], &y[..N], &z[..N], &w[..N], &mut out[..N]),
        }
        .unwrap();
        return N;
    }
    if case.ends_with(" scalar loop") {
        // (One loop per dimension, written as `compare` writes it.)
        let o = &mut out[..N];
        if dim == 2 {
            for i in 0..o.len() {
                o[i] = mnoise::noise2(x[i], y[i]);
            }
        } else {
            for i in 0..o.len() {
                o[i] = mnoise::noise3(x[i], y[i], z[i]);
            }
        }
        return N;
    }
    if case.ends_with(" scalar fBm 3 octaves") {
        let f = mnoise::Fractal::fbm(3).with_lacunarity(2.0);
        for i in 0..N {
            out[i] = match dim {
                2 => f.eval2(x[i], y[i]),
                _ => f.eval3(x[i], y[i], z[i]),
            };
        }
        return N;
    }
    if case.starts_with("fill") && case.ends_with(" fBm 3 octaves deriv") {
        let f = mnoise::Fractal::fbm(3).with_lacunarity(2.0);
        let [a, b, c] = g;
        match case.as_bytes()[4] {
            b'2' => f.fill2_d(&x[..N], &y[..N], &mut out[..N], [&mut a[..N], &mut b[..N]]),
            _ => f.fill3_d(
                &x[..N],
                &y[..N],
                &z[..N],
                &mut out[..N],
                [&mut a[..N], &mut b[..N], &mut c[..N]],
            ),
        }
        .unwrap();
        return N;
    }
    if case.starts_with("fill") && case.ends_with(" fBm 3 octaves") {
        let f = mnoise::Fractal::fbm(3).with_lacunarity(2.0);
        match case.as_bytes()[4] {
            b'2' => f.fill2(&x[..N], &y[..N], &mut out[..N]).unwrap(),
            _ => f.fill3(&x[..N], &y[..N], &z[..N], &mut out[..N]).unwrap(),
        }
        return N;
    }
    if let Some((rest, what)) = case.split_once(" 1/16 fBm 3 octaves ") {
        let f = mnoise::Fractal::fbm(3).with_lacunarity(2.0);
        let deriv = what == "deriv";
        let [a, b, c] = g;
        if rest == "grid3 64^3" {
            let g = Grid::new([64, 64, 64])
                .with_step([1.0 / 16.0; 3])
                .with_origin([0.25, -3.5, 7.0]);
            let m = 64 * 64 * 64;
            if deriv {
                f.fill_grid3_d(&g, &mut out[..m], [&mut a[..m], &mut b[..m], &mut c[..m]])
                    .unwrap();
            } else {
                f.fill_grid3(&g, &mut out[..m]).unwrap();
            }
            return m;
        }
        let g = Grid::new([512, 512])
            .with_step([1.0 / 16.0; 2])
            .with_origin([0.25, -3.5]);
        let m = 512 * 512;
        if deriv {
            f.fill_grid2_d(&g, &mut out[..m], [&mut a[..m], &mut b[..m]])
                .unwrap();
        } else {
            f.fill_grid2(&g, &mut out[..m]).unwrap();
        }
        return 512 * 512;
    }
    if case == "fill1 compute" {
        mnoise::fill1_with(HashSource::Compute, &x[..N], &mut out[..N]).unwrap();
        return N;
    }
    if case == "fill2 compute" {
        mnoise::fill2_with(HashSource::Compute, &x[..N], &y[..N], &mut out[..N]).unwrap();
        return N;
    }
    if case == "fill4 compute" {
        mnoise::fill4_with(
            HashSource::Compute,
            &x[..N],
            &y[..N],
            &z[..N],
            &w[..N],
            &mut out[..N],
        )
        .unwrap();
        return N;
    }
    if case.contains("deriv") {
        // Value and gradient (`fillN_d`, `fill_gridN_d`): the cost of the analytic gradient.
        // (The gradient outputs are allocated by the caller: an allocation here was
        // counted, 2.1M instructions of `memcpy` for `vec![vec![..]; 3]`.)
        let n = ModifiedNoise::default().with_hash(HashSource::Compute);
        let [a, b, c] = g;
        let g2 = Grid::new([512, 512])
            .with_step([1.0 / 16.0; 2])
            .with_origin([0.25, -3.5]);
        let g3 = Grid::new([64, 64, 64])
            .with_step([1.0 / 16.0; 3])
            .with_origin([0.25, -3.5, 7.0]);
        return if case.starts_with("fill1") {
            n.fill1_d(&x[..N], &mut out[..N], [&mut a[..N]]).unwrap();
            N
        } else if case.starts_with("fill2") {
            n.fill2_d(&x[..N], &y[..N], &mut out[..N], [&mut a[..N], &mut b[..N]])
                .unwrap();
            N
        } else if case.starts_with("fill3") {
            n.fill3_d(
                &x[..N],
                &y[..N],
                &z[..N],
                &mut out[..N],
                [&mut a[..N], &mut b[..N], &mut c[..N]],
            )
            .unwrap();
            N
        } else if case.starts_with("fill4") {
            // A fourth gradient output: the first one's buffer, split.
            let (a, d) = a.split_at_mut(N);
            n.fill4_d(
                &x[..N],
                &y[..N],
                &z[..N],
                &w[..N],
                &mut out[..N],
                [a, &mut b[..N], &mut c[..N], &mut d[..N]],
            )
            .unwrap();
            N
        } else if case.starts_with("grid2") {
            let m = 512 * 512;
            n.fill_grid2_d(&g2, &mut out[..m], [&mut a[..m], &mut b[..m]])
                .unwrap();
            m
        } else {
            let m = 64 * 64 * 64;
            n.fill_grid3_d(&g3, &mut out[..m], [&mut a[..m], &mut b[..m], &mut c[..m]])
                .unwrap();
            m
        };
    }
    if case.contains("seeded") {
        // The seeded counterparts of the unseeded cases: the cost of a seed.
        let h = if case.ends_with("table") {
            HashSource::Table
        } else {
            HashSource::Compute
        };
        let n = ModifiedNoise::new(black_box(0x5eed)).with_hash(h);
        if case.starts_with("3D scalar") {
            for i in 0..N {
                out[i] = n.noise3(x[i], y[i], z[i]);
            }
        } else if case.starts_with("3D x8") {
            let l =
                |k: usize, i: usize| f32x8::from(<[f32; 8]>::try_from(&p.c[k][i..i + 8]).unwrap());
            for i in (0..N).step_by(8) {
                let v = n.noise3(l(0, i), l(1, i), l(2, i));
                out[i..i + 8].copy_from_slice(&v.to_array());
            }
        } else if case.starts_with("fill3") {
            n.fill3(&x[..N], &y[..N], &z[..N], &mut out[..N]).unwrap();
        } else {
            let g = Grid::new([64, 64, 64])
                .with_step([1.0 / 16.0; 3])
                .with_origin([0.25, -3.5, 7.0]);
            n.fill_grid3(&g, &mut out[..64 * 64 * 64]).unwrap();
            return 64 * 64 * 64;
        }
        return N;
    }
    match case.split_at(case.find(' ').unwrap_or(0)).1.trim() {
        "scalar compute" | "scalar table" => {
            let t = case.ends_with("table");
            for i in 0..N {
                out[i] = match (t, dim) {
                    (false, 1) => compute::noise1(x[i]),
                    (false, 2) => compute::noise2(x[i], y[i]),
                    (false, 3) => compute::noise3(x[i], y[i], z[i]),
                    (false, _) => compute::noise4(x[i], y[i], z[i], w[i]),
                    (true, 1) => table::noise1(x[i]),
                    (true, 2) => table::noise2(x[i], y[i]),
                    (true, 3) => table::noise3(x[i], y[i], z[i]),
                    (true, _) => table::noise4(x[i], y[i], z[i], w[i]),
                };
            }
            N
        }
        "x4 compute" => {
            lanes!(
                f32x4, 4, compute, dim, p, out, noise1_x4, noise2_x4, noise3_x4, noise4_x4
            );
            N
        }
        "x4 table" => {
            lanes!(
                f32x4, 4, table, dim, p, out, noise1_x4, noise2_x4, noise3_x4, noise4_x4
            );
            N
        }
        "x8 compute" => {
            lanes!(
                f32x8, 8, compute, dim, p, out, noise1_x8, noise2_x8, noise3_x8, noise4_x8
            );
            N
        }
        "x8 table" => {
            lanes!(
                f32x8, 8, table, dim, p, out, noise1_x8, noise2_x8, noise3_x8, noise4_x8
            );
            N
        }
        "compute" | "table" => {
            let h = if case.ends_with("table") {
                HashSource::Table
            } else {
                HashSource::Compute
            };
            mnoise::fill3_with(h, &x[..N], &y[..N], &z[..N], &mut out[..N]).unwrap();
            N
        }
        grid => {
            let h = if grid.ends_with("table") {
                HashSource::Table
            } else {
                HashSource::Compute
            };
            // The step: 1/16, or 1/8 and 1/4 (the steps of the fBm cases' second and
            // third octaves, to set those cases against the sum of their octaves).
            let step = match grid.split(' ').nth(1) {
                Some("1/8") => 1.0 / 8.0,
                Some("1/4") => 1.0 / 4.0,
                _ => 1.0 / 16.0,
            };
            if grid.starts_with("512x512") {
                mnoise::fill_grid2_with(
                    h,
                    &Grid::new([512, 512])
                        .with_step([step; 2])
                        .with_origin([0.25, -3.5]),
                    &mut out[..512 * 512],
                )
                .unwrap();
                512 * 512
            } else {
                mnoise::fill_grid3_with(
                    h,
                    &Grid::new([64, 64, 64])
                        .with_step([step; 3])
                        .with_origin([0.25, -3.5, 7.0]),
                    &mut out[..64 * 64 * 64],
                )
                .unwrap();
                64 * 64 * 64
            }
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--case") {
        let case = &args[i + 1];
        let p = Points::new(N + 8, 3);
        let mut out = vec![0.0f32; 1 << 18];
        let mut g = [0; 3].map(|_| vec![0.0f32; 1 << 18]);
        let n = measured(black_box(case), black_box(&p), &mut out, &mut g);
        println!(
            "samples {n} checksum {} fills {:?}",
            common::checksum(black_box(&out[..n])),
            mnoise::dispatch()
        );
        return;
    }
    if Command::new("valgrind").arg("--version").output().is_err() {
        // A failure, not a skip: a run that counted nothing must not pass (in CI or not).
        eprintln!(
            "instructions: valgrind is not installed (Debian: apt-get install valgrind); nothing measured"
        );
        std::process::exit(2);
    }
    let me = std::env::current_exe().expect("own path");
    println!("instructions per sample (callgrind, inside the measured function only)");
    println!(
        "target features: avx={} sse4.1={}, RUSTFLAGS at build time: {:?}",
        cfg!(target_feature = "avx"),
        cfg!(target_feature = "sse4.1"),
        option_env!("RUSTFLAGS").unwrap_or("")
    );
    println!("| case | Ir/sample |");
    println!("|---|---:|");
    for case in CASES {
        let out = Command::new("valgrind")
            .args([
                "--tool=callgrind",
                "--callgrind-out-file=/dev/null",
                "--toggle-collect=*instructions*measured*",
            ])
            .arg(&me)
            .args(["--case", case])
            .output()
            .expect("valgrind runs");
        let err = String::from_utf8_lossy(&out.stderr);
        let stdout = String::from_utf8_lossy(&out.stdout);
        let collected: f64 = err
            .lines()
            .find_map(|l| l.split("Collected :").nth(1))
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("{case}: no count in valgrind's output:\n{err}"));
        let samples: f64 = stdout
            .split_whitespace()
            .nth(1)
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| {
                panic!(
                    "{case}: the measured binary did not finish under valgrind (valgrind 3.19 \
                     cannot run AVX-512 code, e.g. -C target-cpu=x86-64-v4):\n{err}"
                )
            });
        // Where the fills ran under valgrind (its emulated CPU has no AVX-512, so a
        // default build's fills count on the AVX2 lanes).
        let fills = stdout.split_whitespace().nth(5).unwrap_or("?");
        if case.starts_with("source AVX2") && fills != "Avx2" {
            // A row must be what it says: the AVX2 rows need the AVX2 lanes.
            panic!("{case}: ran on {fills}, not on the AVX2 lanes (a build without dispatch?)");
        }
        println!("| {case} | {:.1} |", collected / samples);
        if Some(case) == CASES.last() {
            println!("(fills dispatched to: {fills})");
        }
    }
}
