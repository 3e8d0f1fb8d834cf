//! Seeds (SPEC section 6): the seeded conformance vectors (`tests/data/snoise{1..4}.txt`,
//! made by an independent implementation) on every path of `ModifiedNoise`, against the
//! tests' own straight-from-the-spec reference, the lattice-translation identity, seed 0
//! as the unseeded noise, and seeded grids, tiles and fractals.

use crate::common;
use common::*;
use mnoise::wide::{f32x4, f32x8};
use mnoise::{Fractal, Grid, HashSource, Lanes, ModifiedNoise};

/// The noise of dimension `dim` at `p` on any lane type.
fn eval<L: Lanes>(n: &ModifiedNoise, dim: usize, p: &[L]) -> L {
    match dim {
        1 => n.noise1(p[0]),
        2 => n.noise2(p[0], p[1]),
        3 => n.noise3(p[0], p[1], p[2]),
        _ => n.noise4(p[0], p[1], p[2], p[3]),
    }
}

/// The three hash settings of a seed.
fn variants(seed: u32) -> [(&'static str, ModifiedNoise); 3] {
    let n = ModifiedNoise::new(seed);
    [
        ("auto", n),
        ("compute", n.with_hash(HashSource::Compute)),
        ("table", n.with_hash(HashSource::Table)),
    ]
}

/// Every path of `ModifiedNoise` with seed `seed` at `pts`: scalar, 4 and 8 lanes (points
/// packed in order, the last vector padded with the first points), the batch fill.
fn all_paths(seed: u32, dim: usize, pts: &[Point]) -> Vec<(String, Vec<f32>)> {
    let mut out = Vec::new();
    for (name, n) in variants(seed) {
        let scalar = pts.iter().map(|p| eval(&n, dim, &p[..dim])).collect();
        out.push((format!("{name} scalar"), scalar));
        let mut x4 = Vec::new();
        let mut x8 = Vec::new();
        for start in (0..pts.len()).step_by(8) {
            let lane = |k: usize, i: usize| pts[(start + i) % pts.len()][k];
            let v8: Vec<f32x8> = (0..dim)
                .map(|k| f32x8::from(std::array::from_fn(|i| lane(k, i))))
                .collect();
            x8.extend(eval(&n, dim, &v8).to_array());
            for half in 0..2 {
                let v4: Vec<f32x4> = (0..dim)
                    .map(|k| f32x4::from(std::array::from_fn(|i| lane(k, 4 * half + i))))
                    .collect();
                x4.extend(eval(&n, dim, &v4).to_array());
            }
        }
        x4.truncate(pts.len());
        x8.truncate(pts.len());
        out.push((format!("{name} x4"), x4));
        out.push((format!("{name} x8"), x8));
        let cols: Vec<Vec<f32>> = (0..dim)
            .map(|k| pts.iter().map(|p| p[k]).collect())
            .collect();
        let mut fill = vec![0.0; pts.len()];
        match dim {
            1 => n.fill1(&cols[0], &mut fill),
            2 => n.fill2(&cols[0], &cols[1], &mut fill),
            3 => n.fill3(&cols[0], &cols[1], &cols[2], &mut fill),
            _ => n.fill4(&cols[0], &cols[1], &cols[2], &cols[3], &mut fill),
        }
        .unwrap();
        out.push((format!("{name} fill"), fill));
    }
    out
}

fn check_vectors(dim: usize) {
    let cases = read_cases(&format!("snoise{dim}.txt"), 1, dim, 1);
    let pts: Vec<Point> = cases.iter().map(|c| c.point).collect();
    for (i, c) in cases.iter().enumerate() {
        let seed = c.lead[0];
        let want = c.expect[0];
        let what = format!(
            "snoise{dim} seed {seed:#x} at ({})",
            fmt_point(dim, &c.point)
        );
        let r = reference::noise_seeded(seed, &c.point[..dim]);
        assert!(
            same_bits(r, want),
            "{what}: test reference {r:e}, vector {want:e}"
        );
        // The case's point at position `i % 37` of a batch of 37 points (the others are the
        // next cases' points, checked against the reference), so that it meets every lane
        // position and the fills' tails.
        let at = i % 37;
        let batch: Vec<Point> = (0..37)
            .map(|j| pts[(i + j + cases.len() - at) % cases.len()])
            .collect();
        assert_eq!(batch[at].map(f32::to_bits), c.point.map(f32::to_bits));
        for (path, got) in all_paths(seed, dim, &batch) {
            for (j, (&g, p)) in got.iter().zip(&batch).enumerate() {
                let e = if j == at {
                    want
                } else {
                    reference::noise_seeded(seed, &p[..dim])
                };
                assert!(
                    same_bits(g, e),
                    "{what}: {path} lane {j} ({}) = {g:e}, expected {e:e}",
                    fmt_point(dim, p)
                );
            }
        }
    }
}

#[test]
fn seeded_vectors_1d() {
    check_vectors(1);
}

#[test]
fn seeded_vectors_2d() {
    check_vectors(2);
}

#[test]
fn seeded_vectors_3d() {
    check_vectors(3);
}

#[test]
fn seeded_vectors_4d() {
    check_vectors(4);
}

/// Seed 0 and `ModifiedNoise::default()` are the unseeded noise on every path, and random
/// seeds on random and edge points agree with the reference.
#[test]
fn seeds_against_the_reference() {
    let mut rng = Rng(0x5EED);
    for dim in 1..=4 {
        let pts = random_and_edge_points(&mut rng, 300, dim);
        for seed in [0, 1, 2, 61, 0x5eed, rng.next_u64() as u32, u32::MAX] {
            let want: Vec<f32> = pts
                .iter()
                .map(|p| reference::noise_seeded(seed, &p[..dim]))
                .collect();
            if seed == 0 {
                let unseeded: Vec<f32> = pts.iter().map(|p| reference::noise(&p[..dim])).collect();
                assert!(want.iter().zip(&unseeded).all(|(a, b)| same_bits(*a, *b)));
                let d = ModifiedNoise::default();
                for (p, w) in pts.iter().zip(&want) {
                    assert!(same_bits(eval(&d, dim, &p[..dim]), *w));
                }
            }
            for (path, got) in all_paths(seed, dim, &pts) {
                for (i, (&g, &w)) in got.iter().zip(&want).enumerate() {
                    assert!(
                        same_bits(g, w),
                        "seed {seed:#x}: {path} noise{dim}({}) = {g:e}, reference {w:e}",
                        fmt_point(dim, &pts[i])
                    );
                }
            }
        }
    }
}

/// A seed is a translation by whole lattice cells: `noise_s(p) == noise(p + o)` where the
/// sums are exact (coordinates on a 1/256 grid, small enough).
#[test]
fn seed_is_a_lattice_translation() {
    let mut rng = Rng(0x7A11);
    for seed in [1u32, 7, 1000, 0xdead_beef, u32::MAX] {
        let n = ModifiedNoise::new(seed);
        let o = n.offsets();
        assert!(o.iter().all(|&d| d < 61));
        assert_ne!(o, [0; 4], "seed {seed} has no offset");
        for _ in 0..500 {
            let p: [f32; 4] =
                std::array::from_fn(|_| ((rng.next_u64() % 40_000) as f32 - 20_000.0) / 256.0);
            let q: [f32; 4] = std::array::from_fn(|k| p[k] + o[k] as f32);
            assert_eq!(n.noise1(p[0]).to_bits(), mnoise::noise1(q[0]).to_bits());
            assert_eq!(
                n.noise2(p[0], p[1]).to_bits(),
                mnoise::noise2(q[0], q[1]).to_bits()
            );
            assert_eq!(
                n.noise3(p[0], p[1], p[2]).to_bits(),
                mnoise::noise3(q[0], q[1], q[2]).to_bits()
            );
            assert_eq!(
                n.noise4(p[0], p[1], p[2], p[3]).to_bits(),
                mnoise::noise4(q[0], q[1], q[2], q[3]).to_bits()
            );
        }
    }
    // Different seeds give different fields.
    let a = ModifiedNoise::new(1).noise3(0.3f32, 0.4, 0.5);
    let b = ModifiedNoise::new(2).noise3(0.3f32, 0.4, 0.5);
    assert_ne!(a, b);
}

/// Seeded grid fills and their tiles equal the seeded scalar noise at each sample.
#[test]
fn seeded_grids_and_tiles() {
    let mut rng = Rng(0x6121);
    for seed in [0u32, 3, 0xabcd_ef01] {
        for (_, n) in variants(seed) {
            let g2 = Grid::new([37, 11])
                .with_step([0.173, -0.41])
                .with_origin([rng.coord(), rng.coord()])
                .tile([-5, 9], [37, 11]);
            let mut o2 = vec![0.0; 37 * 11];
            n.fill_grid2(&g2, &mut o2).unwrap();
            for (i, v) in o2.iter().enumerate() {
                let (x, y) = (g2.coord(0, i % 37), g2.coord(1, i / 37));
                let r = reference::noise_seeded(seed, &[x, y]);
                assert!(
                    same_bits(*v, r),
                    "seed {seed}: grid2 sample {i}: {v:e} vs {r:e}"
                );
            }
            let g1 = Grid::new([70]).with_step([0.3]).with_origin([-9.7]);
            let mut o1 = vec![0.0; 70];
            n.fill_grid1(&g1, &mut o1).unwrap();
            for (i, v) in o1.iter().enumerate() {
                let r = reference::noise_seeded(seed, &[g1.coord(0, i)]);
                assert!(same_bits(*v, r), "seed {seed}: grid1 sample {i}");
            }
            let g3 = Grid::new([13, 4, 5])
                .with_step([0.3, 0.7, -0.45])
                .with_origin([1.5, -2.0, 30.25]);
            let mut o3 = vec![0.0; 13 * 4 * 5];
            n.fill_grid3(&g3, &mut o3).unwrap();
            let g4 = Grid::new([9, 3, 2, 3])
                .with_step([0.3, 0.7, -0.45, 1.3])
                .with_origin([1.5, -2.0, 30.25, -7.0]);
            let mut o4 = vec![0.0; 9 * 3 * 2 * 3];
            n.fill_grid4(&g4, &mut o4).unwrap();
            for (i, v) in o3.iter().enumerate() {
                let p = [
                    g3.coord(0, i % 13),
                    g3.coord(1, (i / 13) % 4),
                    g3.coord(2, i / 52),
                ];
                let r = reference::noise_seeded(seed, &p);
                assert!(same_bits(*v, r), "seed {seed}: grid3 sample {i}");
            }
            for (i, v) in o4.iter().enumerate() {
                let p = [
                    g4.coord(0, i % 9),
                    g4.coord(1, (i / 9) % 3),
                    g4.coord(2, (i / 27) % 2),
                    g4.coord(3, i / 54),
                ];
                let r = reference::noise_seeded(seed, &p);
                assert!(same_bits(*v, r), "seed {seed}: grid4 sample {i}");
            }
        }
    }
}

/// A seeded fractal is the sum of seeded octaves: with one octave of fBm it is the seeded
/// noise times the normalization, and seed 0 is the unseeded fractal.
#[test]
fn seeded_fractals() {
    let mut rng = Rng(0xF5);
    for _ in 0..2000 {
        let p = rng.point();
        let seed = rng.next_u64() as u32;
        let one = Fractal::fbm(1).with_seed(seed);
        let n = ModifiedNoise::new(seed).noise3(p[0], p[1], p[2]);
        // fBm of one octave: n * (1 / (1.5 * 1)), clamped to [-1, 1].
        let want = (n * (1.0 / 1.5)).clamp(-1.0, 1.0);
        assert!(same_bits(one.eval3(p[0], p[1], p[2]), want), "seed {seed}");
        let f = Fractal::turbulence(3);
        assert_eq!(
            f.with_seed(0).eval2(p[0], p[1]).to_bits(),
            f.eval2(p[0], p[1]).to_bits()
        );
    }
}
