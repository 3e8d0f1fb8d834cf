#![allow(clippy::needless_range_loop)]
//! Every run-time dispatch path gives the bits of the scalar reference: the fills (values,
//! gradients, grids, tiles, seeds, both hash sources, every fractal kind) run once per
//! `Dispatch` cap, each against per-point scalar evaluation.
//!
//! One test function, because the cap is global (`limit_dispatch`); this file is its own
//! test binary. `MNOISE_REQUIRE_DISPATCH=build|avx2|avx512|avx512vbmi` (set by CI to the CPU's best)
//! makes the test fail if that path could not be run, so that it cannot pass by testing
//! only the build's own lanes. The AVX-512 VBMI path runs twice, with two vectors side by
//! side and with four (`set_avx512_vectors`), whichever the CPU takes by default.

mod common;
use common::fractal::{eval_d, scalar};
use common::*;
use mnoise::{Dispatch, Fractal, FractalKind, Grid, HashSource};

/// The fuzz targets' fill check (batches, gradients, grids, tiles, seeds) on a fixed stream.
fn noise_fills(rng: &mut Rng) {
    for round in 0..120 {
        let bytes = fill_bytes(rng, round);
        props::fuzz_fills(&bytes);
    }
}

fn fractal_fills(rng: &mut Rng, what: Dispatch) {
    for kind in [
        FractalKind::Fbm,
        FractalKind::Turbulence,
        FractalKind::Ridged,
        FractalKind::DampedFbm,
    ] {
        for hash in [HashSource::Compute, HashSource::Table] {
            let f = Fractal::new(kind, 3).with_hash(hash).with_seed(0x5eed);
            for dim in 1..=4 {
                let pts = random_and_edge_points(rng, 150, dim);
                let n = pts.len();
                let cols: Vec<Vec<f32>> = (0..dim)
                    .map(|k| pts.iter().map(|p| p[k]).collect())
                    .collect();
                let mut val = vec![0.0; n];
                let mut dval = vec![0.0; n];
                let mut g = vec![vec![0.0; n]; 4];
                let [g0, g1, g2, g3] = &mut g[..] else {
                    unreachable!()
                };
                match dim {
                    1 => {
                        f.fill1(&cols[0], &mut val).unwrap();
                        f.fill1_d(&cols[0], &mut dval, [g0]).unwrap();
                    }
                    2 => {
                        f.fill2(&cols[0], &cols[1], &mut val).unwrap();
                        f.fill2_d(&cols[0], &cols[1], &mut dval, [g0, g1]).unwrap();
                    }
                    3 => {
                        f.fill3(&cols[0], &cols[1], &cols[2], &mut val).unwrap();
                        f.fill3_d(&cols[0], &cols[1], &cols[2], &mut dval, [g0, g1, g2])
                            .unwrap();
                    }
                    _ => {
                        f.fill4(&cols[0], &cols[1], &cols[2], &cols[3], &mut val)
                            .unwrap();
                        f.fill4_d(
                            &cols[0],
                            &cols[1],
                            &cols[2],
                            &cols[3],
                            &mut dval,
                            [g0, g1, g2, g3],
                        )
                        .unwrap();
                    }
                }
                for i in 0..n {
                    let p = &pts[i][..dim];
                    let want = scalar(&f, dim, p);
                    let (v, d) = eval_d::<f32>(&f, dim, p);
                    let at = fmt_point(dim, &pts[i]);
                    assert!(same_bits(val[i], want), "{what:?} {f:?} fill{dim} at {at}");
                    assert!(same_bits(dval[i], v), "{what:?} {f:?} fill{dim}_d at {at}");
                    for k in 0..dim {
                        assert!(
                            same_bits(g[k][i], d[k]),
                            "{what:?} {f:?} fill{dim}_d d/d{k} at {at}"
                        );
                    }
                }
            }
            // Grids: the value grid engine and the gradient grids, 2D and 3D.
            let g2 = Grid::new([37, 5])
                .with_step([1.0 / 16.0, 0.3])
                .with_origin([0.1, -4.0]);
            let mut o2 = vec![0.0; 37 * 5];
            f.fill_grid2(&g2, &mut o2).unwrap();
            let g3 = Grid::new([21, 4, 3])
                .with_step([0.2, 0.13, 0.5])
                .with_origin([0.5, -1.0, 7.0]);
            let mut o3 = vec![0.0; 21 * 12];
            let mut d3 = vec![f32::NAN; 21 * 12];
            let mut gr = vec![vec![f32::NAN; 21 * 12]; 3];
            let [a, b, c] = &mut gr[..] else {
                unreachable!()
            };
            f.fill_grid3(&g3, &mut o3).unwrap();
            f.fill_grid3_d(&g3, &mut d3, [a, b, c]).unwrap();
            let mut d2 = vec![f32::NAN; 37 * 5];
            let mut gr2 = vec![vec![f32::NAN; 37 * 5]; 2];
            let [gx, gy] = &mut gr2[..] else {
                unreachable!()
            };
            f.fill_grid2_d(&g2, &mut d2, [gx, gy]).unwrap();
            for (i, v) in o2.iter().enumerate() {
                let p = [g2.coord(0, i % 37), g2.coord(1, i / 37)];
                assert!(same_bits(*v, scalar(&f, 2, &p)), "{what:?} {f:?} grid2 {i}");
                let (v, d) = eval_d::<f32>(&f, 2, &p);
                assert!(same_bits(d2[i], v), "{what:?} {f:?} grid2_d {i}");
                for k in 0..2 {
                    assert!(
                        same_bits(gr2[k][i], d[k]),
                        "{what:?} {f:?} grid2_d d/d{k} {i}"
                    );
                }
            }
            for i in 0..o3.len() {
                let p = [
                    g3.coord(0, i % 21),
                    g3.coord(1, (i / 21) % 4),
                    g3.coord(2, i / 84),
                ];
                assert!(
                    same_bits(o3[i], scalar(&f, 3, &p)),
                    "{what:?} {f:?} grid3 {i}"
                );
                let (v, d) = eval_d::<f32>(&f, 3, &p);
                assert!(same_bits(d3[i], v), "{what:?} {f:?} grid3_d {i}");
                for k in 0..3 {
                    assert!(
                        same_bits(gr[k][i], d[k]),
                        "{what:?} {f:?} grid3_d d/d{k} {i}"
                    );
                }
            }
        }
    }
}

/// The value fills at every length from 0 to 140 (two loop iterations of the widest
/// batch, 64 lanes, and a tail), in every dimension, unseeded and seeded, with both
/// hash sources, against the scalar functions: the loop ends of every batch width, also
/// those of the fills that hash one vector ahead (`fill::fill_points`).
fn fill_lengths(rng: &mut Rng, what: Dispatch) {
    for dim in 1..=4 {
        for hash in [HashSource::Compute, HashSource::Table] {
            for seed in [0, 0x5eed] {
                let n = mnoise::ModifiedNoise::new(seed).with_hash(hash);
                for len in 0..=140 {
                    let cols: Vec<Vec<f32>> = (0..dim)
                        .map(|_| (0..len).map(|_| rng.coord()).collect())
                        .collect();
                    let mut out = vec![f32::NAN; len];
                    match dim {
                        1 => n.fill1(&cols[0], &mut out),
                        2 => n.fill2(&cols[0], &cols[1], &mut out),
                        3 => n.fill3(&cols[0], &cols[1], &cols[2], &mut out),
                        _ => n.fill4(&cols[0], &cols[1], &cols[2], &cols[3], &mut out),
                    }
                    .expect("equal lengths");
                    for i in 0..len {
                        let p: Vec<f32> = cols.iter().map(|c| c[i]).collect();
                        assert!(
                            same_bits(out[i], props::seeded(&n, dim, &p)),
                            "{what:?} {hash:?} seed {seed:#x} fill{dim} of {len} [{i}] at {p:?}"
                        );
                    }
                }
            }
        }
    }
}

/// The fractal fills, values and values with the gradient, at lengths about the blocks of
/// their octave loop (1024 points: each octave a pass over a block, the sums kept in the
/// outputs) and the batch widths, with 1 to 4 octaves, in every dimension, seeded and not,
/// with both hash sources, against the scalar evaluation.
fn fractal_lengths(rng: &mut Rng, what: Dispatch) {
    for kind in [
        FractalKind::Fbm,
        FractalKind::Turbulence,
        FractalKind::Ridged,
        FractalKind::DampedFbm,
    ] {
        for (octaves, hash, seed) in [
            (1, HashSource::Compute, 0),
            (2, HashSource::Table, 0x5eed),
            (3, HashSource::Compute, 0x5eed),
            (4, HashSource::Table, 0),
        ] {
            let f = Fractal::new(kind, octaves)
                .with_hash(hash)
                .with_seed(seed)
                .with_lacunarity(1.9)
                .with_gain(0.6);
            for dim in 1..=4 {
                for len in [0, 1, 63, 65, 129, 1023, 1024, 1025, 2048 + 71] {
                    let cols: Vec<Vec<f32>> = (0..dim)
                        .map(|_| (0..len).map(|_| rng.coord()).collect())
                        .collect();
                    let mut out = vec![f32::NAN; len];
                    match dim {
                        1 => f.fill1(&cols[0], &mut out),
                        2 => f.fill2(&cols[0], &cols[1], &mut out),
                        3 => f.fill3(&cols[0], &cols[1], &cols[2], &mut out),
                        _ => f.fill4(&cols[0], &cols[1], &cols[2], &cols[3], &mut out),
                    }
                    .expect("equal lengths");
                    for i in 0..len {
                        let p: Vec<f32> = cols.iter().map(|c| c[i]).collect();
                        assert!(
                            same_bits(out[i], scalar(&f, dim, &p)),
                            "{what:?} {f:?} fill{dim} of {len} [{i}] at {p:?}"
                        );
                    }
                    props::check_fill_d(
                        &f,
                        &cols,
                        |p| eval_d::<f32>(&f, dim, p),
                        format_args!("{what:?} {f:?} of {len}"),
                    );
                }
            }
        }
    }
}

/// Every path, least capable first.
const ALL: [Dispatch; 4] = [
    Dispatch::Build,
    Dispatch::Avx2,
    Dispatch::Avx512,
    Dispatch::Avx512Vbmi,
];

#[test]
fn every_dispatch_path_gives_the_same_bits() {
    let mut ran = Vec::new();
    let mut four = Vec::new();
    for cap in ALL {
        let now = mnoise::limit_dispatch(cap);
        assert!(now <= cap, "limit {cap:?} but the fills run on {now:?}");
        assert_eq!(now, mnoise::dispatch());
        if ran.contains(&now) {
            continue;
        }
        // The default hash source follows the path (Compute on dispatched AVX lanes).
        if now != Dispatch::Build {
            assert_eq!(HashSource::default(), HashSource::Compute);
        }
        // The VBMI path with two vectors side by side and with four (whichever the CPU
        // takes by default, the other forced), both tested on any CPU that has it.
        let vbmi = now == Dispatch::Avx512Vbmi;
        for vectors in if vbmi { &[2, 4][..] } else { &[0][..] } {
            if vbmi {
                assert_eq!(mnoise::set_avx512_vectors(*vectors), *vectors);
            }
            let mut rng = Rng(0xD15 + now as u64);
            fill_lengths(&mut rng, now);
            fractal_lengths(&mut rng, now);
            noise_fills(&mut rng);
            fractal_fills(&mut rng, now);
        }
        assert!(mnoise::set_avx512_vectors(0) >= 2);
        ran.push(now);
        if vbmi {
            four.push(now);
        }
    }
    mnoise::limit_dispatch(Dispatch::Avx512Vbmi);
    eprintln!("dispatch paths tested: {ran:?}, with two and four vectors: {four:?}");
    if let Ok(need) = std::env::var("MNOISE_REQUIRE_DISPATCH") {
        let need = match need.as_str() {
            "build" => Dispatch::Build,
            "avx2" => Dispatch::Avx2,
            "avx512" => Dispatch::Avx512,
            "avx512vbmi" => Dispatch::Avx512Vbmi,
            other => panic!(
                "MNOISE_REQUIRE_DISPATCH={other}: expected build, avx2, avx512 or avx512vbmi"
            ),
        };
        // The required path and every path below it (the CPU has them all).
        for path in ALL.into_iter().filter(|&p| p <= need) {
            assert!(
                ran.contains(&path),
                "{need:?} was required, so {path:?} too, but only {ran:?} ran"
            );
        }
    }
}
