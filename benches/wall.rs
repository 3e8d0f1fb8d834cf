//! Wall time of the batch fills per hash source, with `std` alone (no criterion): the bench
//! for targets where criterion is not built, wasm32 above all, whose code a JIT compiles
//! (node's V8, the engine of Chromium), so that no instruction count describes it.
//!
//! ```sh
//! cargo bench --bench wall                      # the host
//! CARGO_TARGET_WASM32_WASIP1_RUNNER="node .ci/wasi-run.mjs" \
//!   RUSTFLAGS="-C target-feature=+simd128" cargo bench --bench wall --target wasm32-wasip1
//! ```
//!
//! (Without the RUSTFLAGS: the scalar wasm build.) Every case first checks its output
//! against the scalar functions bit for bit. Then, per number of points, 9 rounds in an
//! order shuffled per round, each case repeating its fill for at least 20 ms per round,
//! and each case's best round is printed, in ns per sample: read the ratios within one
//! run, as with `compare`'s (a shared machine drifts between runs). `WALL_FILTER=3D`
//! keeps the cases whose name contains it; a filter that matches nothing fails.

mod common;
use common::{Points, assert_bits, checksum};
use mnoise::HashSource;
use std::hint::black_box;
use std::time::{Duration, Instant};

/// A case: its name, the fill it times (writing `out` from the points) and the reference
/// it must equal (`want`: 1 to 4, the noise of that dimension; 5 and 6, fBm of 3 octaves in
/// 2D and 3D).
struct Case {
    name: String,
    want: usize,
    run: fn(&Points, &mut [f32]),
}

const FBM: mnoise::Fractal = mnoise::Fractal::fbm(3);

/// The scalar reference of case kind `want` at every point.
fn reference(p: &Points, want: usize) -> Vec<f32> {
    let [x, y, z, _] = &p.c;
    match want {
        5 => (0..p.len()).map(|i| FBM.eval2(x[i], y[i])).collect(),
        6 => (0..p.len()).map(|i| FBM.eval3(x[i], y[i], z[i])).collect(),
        d => p.reference(d),
    }
}

fn fbm_fill(dim: usize, p: &Points, out: &mut [f32]) {
    let [x, y, z, _] = &p.c;
    let r = match dim {
        2 => FBM.fill2(x, y, out),
        _ => FBM.fill3(x, y, z, out),
    };
    r.expect("equal lengths");
}

fn fill_default(dim: usize, p: &Points, out: &mut [f32]) {
    let [x, y, z, w] = &p.c;
    let r = match dim {
        1 => mnoise::fill1(x, out),
        2 => mnoise::fill2(x, y, out),
        3 => mnoise::fill3(x, y, z, out),
        _ => mnoise::fill4(x, y, z, w, out),
    };
    r.expect("equal lengths");
}

fn fill_with(dim: usize, s: HashSource, p: &Points, out: &mut [f32]) {
    let [x, y, z, w] = &p.c;
    let r = match dim {
        1 => mnoise::fill1_with(s, x, out),
        2 => mnoise::fill2_with(s, x, y, out),
        3 => mnoise::fill3_with(s, x, y, z, out),
        _ => mnoise::fill4_with(s, x, y, z, w, out),
    };
    r.expect("equal lengths");
}

fn scalar_loop(dim: usize, p: &Points, out: &mut [f32]) {
    let [x, y, z, w] = &p.c;
    for (i, o) in out.iter_mut().enumerate() {
        *o = match dim {
            1 => mnoise::noise1(x[i]),
            2 => mnoise::noise2(x[i], y[i]),
            3 => mnoise::noise3(x[i], y[i], z[i]),
            _ => mnoise::noise4(x[i], y[i], z[i], w[i]),
        };
    }
}

macro_rules! cases {
    ($($dim:literal),*) => {
        vec![$(
            Case { name: format!("{}D fill (no source given)", $dim), want: $dim,
                run: |p, o| fill_default($dim, p, o) },
            Case { name: format!("{}D fill, compute", $dim), want: $dim,
                run: |p, o| fill_with($dim, HashSource::Compute, p, o) },
            Case { name: format!("{}D fill, table", $dim), want: $dim,
                run: |p, o| fill_with($dim, HashSource::Table, p, o) },
            Case { name: format!("{}D scalar loop", $dim), want: $dim,
                run: |p, o| scalar_loop($dim, p, o) },
        )*
        Case { name: "2D fBm 3 octaves fill".into(), want: 5, run: |p, o| fbm_fill(2, p, o) },
        Case { name: "3D fBm 3 octaves fill".into(), want: 6, run: |p, o| fbm_fill(3, p, o) },
        ]
    };
}

/// The best of one round's repetitions would be noise; the mean over at least `MIN` is kept.
const MIN: Duration = Duration::from_millis(20);
const ROUNDS: usize = 9;

fn time(case: &Case, p: &Points, out: &mut [f32]) -> f64 {
    let start = Instant::now();
    let mut reps = 0u32;
    while reps == 0 || start.elapsed() < MIN {
        (case.run)(black_box(p), black_box(&mut *out));
        reps += 1;
    }
    start.elapsed().as_secs_f64() * 1e9 / (f64::from(reps) * p.len() as f64)
}

fn main() {
    let filter = std::env::var("WALL_FILTER").unwrap_or_default();
    let cases: Vec<Case> = cases!(1, 2, 3, 4)
        .into_iter()
        .filter(|c| c.name.contains(&filter))
        .collect();
    if cases.is_empty() {
        eprintln!("WALL_FILTER={filter:?} matches no case");
        std::process::exit(2);
    }
    let simd128 = cfg!(target_feature = "simd128");
    println!(
        "mnoise wall-time bench: target {} (simd128: {simd128}), fills on {:?}",
        std::env::consts::ARCH,
        mnoise::dispatch()
    );
    // A fixed-seed shuffle (no `rand`): the order of the cases differs per round.
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    for n in [4096, 1 << 20] {
        let p = Points::new(n, 7);
        let mut out = vec![0.0f32; n];
        let refs: Vec<Vec<f32>> = (1..=6).map(|k| reference(&p, k)).collect();
        for c in &cases {
            out.fill(f32::NAN);
            (c.run)(&p, &mut out);
            assert_bits(&c.name, &out, &refs[c.want - 1]);
        }
        let mut best = vec![f64::INFINITY; cases.len()];
        let mut order: Vec<usize> = (0..cases.len()).collect();
        for _ in 0..ROUNDS {
            for i in (1..order.len()).rev() {
                order.swap(i, (next() % (i as u64 + 1)) as usize);
            }
            for &i in &order {
                best[i] = best[i].min(time(&cases[i], &p, &mut out));
                assert_eq!(checksum(&out), checksum(&refs[cases[i].want - 1]));
            }
        }
        for (c, b) in cases.iter().zip(&best) {
            println!("{n:>8} points  {:<28} {b:8.3} ns/sample", c.name);
        }
    }
}
