//! The `par_*` fills against the serial fills, side by side in one run (feature `rayon`):
//! `cargo bench --features rayon --bench par`. Prints a table: ns per sample of the serial
//! fill, of the parallel fill, the speed-up, and writing the buffer alone with one thread
//! and with every thread (the memory bound). The last two columns are the machine's
//! ceiling for the speed-up: as many copies of the serial fill as rayon has threads, each
//! into a buffer of its own, run at once (ns per sample over all of them), and the serial
//! time over that. No split of one fill can beat independent copies of it, so where the
//! ceiling is below the thread count, the cores (or the memory they share) are what stop it.
//!
//! Each row runs its variants alternately, 9 rounds; each round times as many calls as fit
//! in 40 ms; the table gives the median round. Before timing, the parallel fill must equal
//! the serial one bit for bit. `PAR_FILTER` (a substring) selects rows.

mod common;
use common::{Points, assert_bits};
use mnoise::{Fractal, FractalKind, Grid};
use rayon::prelude::*;
use std::hint::black_box;
use std::time::Instant;

type Fill<'a> = Box<dyn Fn(&mut [f32]) + Sync + 'a>;

/// The median over 9 rounds of the ns per sample of each `f` on the first `len` samples of
/// `out`.
fn time(out: &mut [f32], fs: &[(&Fill, usize)]) -> Vec<f64> {
    let mut rounds: Vec<Vec<f64>> = vec![Vec::new(); fs.len()];
    for _ in 0..9 {
        for (k, &(f, len)) in fs.iter().enumerate() {
            let t0 = Instant::now();
            let mut calls = 0u32;
            while t0.elapsed().as_secs_f64() < 0.04 {
                f(black_box(&mut out[..len]));
                calls += 1;
            }
            rounds[k].push(t0.elapsed().as_secs_f64() * 1e9 / (f64::from(calls) * len as f64));
        }
    }
    rounds
        .into_iter()
        .map(|mut r| {
            r.sort_by(f64::total_cmp);
            r[r.len() / 2]
        })
        .collect()
}

fn row(name: &str, n: usize, serial: Fill, par: Fill) {
    if std::env::var("PAR_FILTER").is_ok_and(|f| !name.contains(&f)) {
        return;
    }
    let threads = rayon::current_num_threads();
    let (mut want, mut out) = (vec![0.0f32; n], vec![0.0f32; n * threads]);
    serial(&mut want);
    par(&mut out[..n]);
    assert_bits(name, &out[..n], &want);
    let write: Fill = Box::new(|o| o.fill(black_box(0.5)));
    let par_write: Fill = Box::new(|o| {
        o.par_chunks_mut(1 << 16)
            .for_each(|c| c.fill(black_box(0.5)))
    });
    // One copy of the serial fill per thread, each on its own `n` samples.
    let copies: Fill = Box::new(|o| o.par_chunks_mut(n).for_each(&*serial));
    let t = time(
        &mut out,
        &[
            (&serial, n),
            (&par, n),
            (&write, n),
            (&par_write, n),
            (&copies, n * threads),
        ],
    );
    println!(
        "| {name} | {:.3} | {:.3} | {:.2}x | {:.3} | {:.3} | {:.3} | {:.2}x |",
        t[0],
        t[1],
        t[0] / t[1],
        t[2],
        t[3],
        t[4],
        t[0] / t[4]
    );
}

fn main() {
    // `cargo test` runs benches with `--bench` absent: nothing to do then.
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    println!("rayon threads: {}", rayon::current_num_threads());
    println!();
    println!(
        "| workload | serial ns/sample | par ns/sample | speed-up | write only | write only, par \
         | serial copies at once | ceiling |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|");
    let fbm = Fractal::new(FractalKind::Fbm, 3);

    // The three workloads.
    let g2 = Grid::new([1024, 1024]).with_step([1.0 / 16.0; 2]);
    let g3 = Grid::new([128, 128, 128]).with_step([1.0 / 16.0; 3]);
    row(
        "grid2 1024^2",
        1 << 20,
        Box::new(|o| mnoise::fill_grid2(&g2, o).unwrap()),
        Box::new(|o| mnoise::par_fill_grid2(&g2, o).unwrap()),
    );
    row(
        "grid3 128^3",
        1 << 21,
        Box::new(|o| mnoise::fill_grid3(&g3, o).unwrap()),
        Box::new(|o| mnoise::par_fill_grid3(&g3, o).unwrap()),
    );
    let p = Points::new(1 << 20, 7);
    let (xs, ys, zs) = (&p.c[0][..], &p.c[1][..], &p.c[2][..]);
    row(
        "scat3 1M",
        1 << 20,
        Box::new(|o| mnoise::fill3(xs, ys, zs, o).unwrap()),
        Box::new(|o| mnoise::par_fill3(xs, ys, zs, o).unwrap()),
    );
    row(
        "scat3 1M fBm 3 oct",
        1 << 20,
        Box::new(|o| fbm.fill3(xs, ys, zs, o).unwrap()),
        Box::new(|o| fbm.par_fill3(xs, ys, zs, o).unwrap()),
    );
    row(
        "grid3 128^3 fBm 3 oct",
        1 << 21,
        Box::new(|o| fbm.fill_grid3(&g3, o).unwrap()),
        Box::new(|o| fbm.par_fill_grid3(&g3, o).unwrap()),
    );

    // Small fills around the split size (`par::MIN_SAMPLES`): below twice it the parallel
    // fill is the serial call.
    for n in [16384usize, 32768, 65536, 131072, 262144, 524288] {
        let (xs, ys, zs) = (&p.c[0][..n], &p.c[1][..n], &p.c[2][..n]);
        row(
            &format!("scat3 {n}"),
            n,
            Box::new(move |o| mnoise::fill3(xs, ys, zs, o).unwrap()),
            Box::new(move |o| mnoise::par_fill3(xs, ys, zs, o).unwrap()),
        );
    }
    for side in [128usize, 256, 362, 512, 724] {
        let g = Grid::new([side, side]).with_step([1.0 / 16.0; 2]);
        row(
            &format!("grid2 {side}^2"),
            side * side,
            Box::new(move |o| mnoise::fill_grid2(&g, o).unwrap()),
            Box::new(move |o| mnoise::par_fill_grid2(&g, o).unwrap()),
        );
    }
}
