//! The value grids' time per sample by width: `cargo bench --bench grid_widths`. 2D grids
//! of 256^2 to 2048^2 and 3D grids of 64^3 and 128^3, step 1/16, on the fills' dispatch
//! path, best of 15 (2D) and 9 (3D) rounds of about 4M samples each. It shows what the
//! output's row stride does to a loop order (README, "Grids at the floor"): the widths
//! whose rows are a multiple of 4 KiB apart (1024, 2048) against the others.

use std::hint::black_box;
use std::time::Instant;

/// Best ns per sample of `fill` over `rounds` rounds of about 4M samples.
fn best(samples: usize, rounds: usize, mut fill: impl FnMut()) -> f64 {
    let reps = (1 << 22) / samples + 1;
    let mut best = f64::INFINITY;
    for _ in 0..rounds {
        let t = Instant::now();
        for _ in 0..reps {
            fill();
        }
        best = best.min(t.elapsed().as_secs_f64() * 1e9 / (reps * samples) as f64);
    }
    best
}

fn main() {
    println!("fills dispatched to: {:?}", mnoise::dispatch());
    println!("| grid | ns per sample |");
    println!("|---|---:|");
    for w in [256usize, 512, 768, 1024, 2048] {
        let g = mnoise::Grid::new([w, w]).with_step([1.0 / 16.0; 2]);
        let mut o = vec![0f32; w * w];
        let t = best(w * w, 15, || {
            mnoise::fill_grid2(&g, black_box(&mut o)).unwrap()
        });
        println!("| 2D {w}^2 | {t:.3} |");
    }
    for w in [64usize, 128] {
        let g = mnoise::Grid::new([w, w, w]).with_step([1.0 / 16.0; 3]);
        let mut o = vec![0f32; w * w * w];
        let t = best(w * w * w, 9, || {
            mnoise::fill_grid3(&g, black_box(&mut o)).unwrap()
        });
        println!("| 3D {w}^3 | {t:.3} |");
    }
}
