//! A 4096 x 4096 fBm heightmap on every core (feature `rayon`), checked against the serial
//! fill: `cargo run --release --features rayon --example par`.
//!
//! The parallel fill splits the grid into tiles along its last axis, fills each tile with the
//! serial code on rayon's pool, and gives the same bits as the serial fill (checked here).
use mnoise::{Fractal, FractalKind, Grid};
use std::time::Instant;

fn main() {
    let side = 4096;
    let grid = Grid::new([side, side]).with_step([1.0 / 256.0; 2]);
    let fbm = Fractal::new(FractalKind::Fbm, 6);
    let mut par = vec![0.0f32; side * side];
    let mut serial = vec![0.0f32; side * side];

    let t = Instant::now();
    fbm.par_fill_grid2(&grid, &mut par)
        .expect("one value per sample");
    let t_par = t.elapsed();
    let t = Instant::now();
    fbm.fill_grid2(&grid, &mut serial)
        .expect("one value per sample");
    let t_serial = t.elapsed();

    let same = par
        .iter()
        .zip(&serial)
        .all(|(a, b)| a.to_bits() == b.to_bits());
    assert!(same, "the parallel fill differs from the serial one");
    let (lo, hi) = par
        .iter()
        .fold((f32::MAX, f32::MIN), |(l, h), &v| (l.min(v), h.max(v)));
    println!(
        "{side}x{side} fBm (6 octaves) on {} threads: {:.1} ms, serial {:.1} ms, same bits; \
         heights in [{lo:.3}, {hi:.3}]",
        rayon::current_num_threads(),
        t_par.as_secs_f64() * 1e3,
        t_serial.as_secs_f64() * 1e3,
    );
}
