#![allow(clippy::needless_range_loop)]
//! Batch and grid fills: every value equals the scalar reference bit for bit, tails and
//! tiles included; mismatched lengths are refused.

use crate::common;
use common::*;
use mnoise::{Grid, HashSource};

const SOURCES: [HashSource; 2] = [HashSource::Compute, HashSource::Table];

fn batch(
    dim: usize,
    hash: Option<HashSource>,
    c: &[Vec<f32>],
    out: &mut [f32],
) -> Result<(), mnoise::LengthMismatch> {
    match (dim, hash) {
        (1, None) => mnoise::fill1(&c[0], out),
        (2, None) => mnoise::fill2(&c[0], &c[1], out),
        (3, None) => mnoise::fill3(&c[0], &c[1], &c[2], out),
        (4, None) => mnoise::fill4(&c[0], &c[1], &c[2], &c[3], out),
        (1, Some(h)) => mnoise::fill1_with(h, &c[0], out),
        (2, Some(h)) => mnoise::fill2_with(h, &c[0], &c[1], out),
        (3, Some(h)) => mnoise::fill3_with(h, &c[0], &c[1], &c[2], out),
        (_, Some(h)) => mnoise::fill4_with(h, &c[0], &c[1], &c[2], &c[3], out),
        _ => unreachable!(),
    }
}

#[test]
fn batch_fills_match_the_reference_at_every_length() {
    let mut rng = Rng(0xF111);
    let edges = edge_values();
    for dim in 1..=4 {
        for len in [
            0usize, 1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 32, 33, 63, 64, 65, 1000, 100_003,
        ] {
            let coords: Vec<Vec<f32>> = (0..dim)
                .map(|k| {
                    (0..len)
                        .map(|i| {
                            if i % 13 == k {
                                edges[(i / 13) % edges.len()]
                            } else {
                                rng.coord()
                            }
                        })
                        .collect()
                })
                .collect();
            for hash in [None, Some(HashSource::Compute), Some(HashSource::Table)] {
                let mut out = vec![f32::from_bits(0x7fc0_dead); len];
                batch(dim, hash, &coords, &mut out).unwrap();
                for i in 0..len {
                    let p: Vec<f32> = coords.iter().map(|c| c[i]).collect();
                    let want = scalar(dim, &p);
                    assert!(
                        same_bits(out[i], want),
                        "fill{dim} ({hash:?}) len {len} [{i}] at {p:?}: {} vs {want}",
                        out[i]
                    );
                }
            }
        }
    }
}

#[test]
fn batch_fill_of_a_million_points() {
    let n = 1_000_003;
    let xs: Vec<f32> = (0..n).map(|i| i as f32 * 0.013 - 4000.0).collect();
    let ys: Vec<f32> = (0..n).map(|i| (i % 977) as f32 * 0.37).collect();
    let mut out = vec![0.0; n];
    mnoise::fill2(&xs, &ys, &mut out).unwrap();
    for i in (0..n).step_by(997).chain(n - 20..n) {
        assert_eq!(
            out[i].to_bits(),
            mnoise::noise2(xs[i], ys[i]).to_bits(),
            "[{i}]"
        );
    }
}

#[test]
fn mismatched_lengths_are_refused_and_nothing_is_written() {
    let a = [0.5f32; 5];
    let b = [0.5f32; 4];
    let mut out = [7.0f32; 5];
    let e = mnoise::fill2(&a, &b, &mut out).unwrap_err();
    assert_eq!(e.inputs[..2], [5, 4]);
    assert_eq!((e.dims, e.out, e.function), (2, 5, "fill2"));
    assert_eq!(
        e.to_string(),
        "mnoise::fill2: lengths differ: xs 5, ys 4, out 5"
    );
    assert_eq!(out, [7.0; 5]);
    let mut short = [7.0f32; 3];
    let e = mnoise::fill3_with(HashSource::Table, &a, &a, &a, &mut short).unwrap_err();
    assert_eq!(
        e.to_string(),
        "mnoise::fill3_with: lengths differ: xs 5, ys 5, zs 5, out 3"
    );
    assert_eq!(short, [7.0; 3]);
    assert!(mnoise::fill1(&[], &mut []).is_ok());
}

fn grid_fill<const N: usize>(
    hash: Option<HashSource>,
    g: &Grid<N>,
    out: &mut [f32],
) -> Result<(), mnoise::GridMismatch> {
    // Dispatch on N through the untyped helpers below.
    let g: &dyn std::any::Any = g;
    if let Some(g) = g.downcast_ref::<Grid<1>>() {
        return match hash {
            None => mnoise::fill_grid1(g, out),
            Some(h) => mnoise::fill_grid1_with(h, g, out),
        };
    }
    if let Some(g) = g.downcast_ref::<Grid<2>>() {
        return match hash {
            None => mnoise::fill_grid2(g, out),
            Some(h) => mnoise::fill_grid2_with(h, g, out),
        };
    }
    if let Some(g) = g.downcast_ref::<Grid<3>>() {
        return match hash {
            None => mnoise::fill_grid3(g, out),
            Some(h) => mnoise::fill_grid3_with(h, g, out),
        };
    }
    let g = g.downcast_ref::<Grid<4>>().unwrap();
    match hash {
        None => mnoise::fill_grid4(g, out),
        Some(h) => mnoise::fill_grid4_with(h, g, out),
    }
}

/// The scalar reference at every sample, by the documented coordinate formula.
fn grid_reference<const N: usize>(g: &Grid<N>) -> Vec<f32> {
    let n = g.len().unwrap();
    (0..n)
        .map(|mut i| {
            let mut p = [0f32; 4];
            for k in 0..N {
                let t = i % g.size[k];
                i /= g.size[k];
                let index = g.start[k] as i64 + t as i64;
                p[k] = g.origin[k] + (index as f32) * g.step[k];
                assert_eq!(p[k].to_bits(), g.coord(k, t).to_bits());
            }
            scalar(N, &p[..N])
        })
        .collect()
}

fn check_grid<const N: usize>(g: &Grid<N>, what: &str) {
    let want = grid_reference(g);
    for hash in [None, Some(SOURCES[0]), Some(SOURCES[1])] {
        let mut out = vec![f32::from_bits(0x7fc0_dead); want.len()];
        grid_fill(hash, g, &mut out).unwrap();
        for (i, (o, w)) in out.iter().zip(&want).enumerate() {
            assert!(
                same_bits(*o, *w),
                "{what} {g:?} ({hash:?}) sample {i}: {o:e} vs {w:e}"
            );
        }
    }
}

fn random_grid<const N: usize>(rng: &mut Rng, max: usize) -> Grid<N> {
    let mut g = Grid::new([1; N]).with_step([0.0; N]).with_origin([0.0; N]);
    for k in 0..N {
        g.origin[k] = match rng.next_u64() % 4 {
            0 => 0.0,
            1 => rng.coord(),
            2 => (rng.next_u64() % 200) as f32 - 100.0,
            _ => ((rng.next_u64() % 100_000) as f32 - 50_000.0) / 64.0,
        };
        g.step[k] = match rng.next_u64() % 5 {
            0 => 1.0 / 16.0,
            1 => 0.37,
            2 => -0.11,
            3 => ((rng.next_u64() % 1000) as f32 + 1.0) / 997.0,
            _ => 3.5,
        };
        g.start[k] = (rng.next_u64() % 2000) as i32 - 1000;
        g.size[k] = 1 + (rng.next_u64() % max as u64) as usize;
    }
    g
}

#[test]
fn grid_fills_match_the_reference() {
    let mut rng = Rng(0x6121D);
    for _ in 0..30 {
        check_grid(&random_grid::<1>(&mut rng, 300), "1D");
        check_grid(&random_grid::<2>(&mut rng, 150), "2D");
        check_grid(&random_grid::<3>(&mut rng, 30), "3D");
        check_grid(&random_grid::<4>(&mut rng, 12), "4D");
    }
    // Widths around the column block and lane widths; edge coordinates.
    // (Blocks are 64 columns, 16 in 4D; 512 in 2D and 128 in 3D where there is an OS.)
    for w in [
        1usize, 7, 8, 9, 15, 16, 17, 31, 32, 33, 63, 64, 65, 129, 255, 256, 257, 511, 512, 513,
        1030,
    ] {
        check_grid(
            &Grid::new([w, 3])
                .with_step([1.0 / 16.0, 0.25])
                .with_origin([0.3, -2.0]),
            "widths",
        );
    }
    for w in [63usize, 64, 65, 127, 128, 129, 200, 257] {
        check_grid(
            &Grid::new([w, 3, 18])
                .with_step([1.0 / 16.0, 0.25, 1.0 / 16.0])
                .with_origin([0.3, -2.0, 5.5]),
            "3D widths",
        );
    }
    for &e in &edge_values() {
        check_grid(
            &Grid::new([9, 3, 2])
                .with_step([0.5, e, 0.0])
                .with_origin([e, 0.5, -3.0]),
            "edges",
        );
    }
}

#[test]
fn tiles_stitch_without_seams() {
    let whole = Grid::new([100, 37, 5])
        .with_step([1.0 / 16.0, 1.0 / 16.0, 0.3])
        .with_origin([-3.1, 17.25, 0.5]);
    let mut full = vec![0.0; whole.len().unwrap()];
    mnoise::fill_grid3(&whole, &mut full).unwrap();
    for (tx, ty, tz) in [
        (32usize, 16usize, 2usize),
        (7, 5, 3),
        (100, 37, 1),
        (64, 1, 5),
    ] {
        let mut z0 = 0;
        while z0 < 5 {
            let mut y0 = 0;
            while y0 < 37 {
                let mut x0 = 0;
                while x0 < 100 {
                    let size = [tx.min(100 - x0), ty.min(37 - y0), tz.min(5 - z0)];
                    let tile = whole.tile([x0 as i32, y0 as i32, z0 as i32], size);
                    let mut part = vec![0.0; tile.len().unwrap()];
                    mnoise::fill_grid3(&tile, &mut part).unwrap();
                    for (i, v) in part.iter().enumerate() {
                        let (x, y, z) = (
                            i % size[0],
                            (i / size[0]) % size[1],
                            i / (size[0] * size[1]),
                        );
                        let j = (x0 + x) + 100 * ((y0 + y) + 37 * (z0 + z));
                        assert_eq!(
                            v.to_bits(),
                            full[j].to_bits(),
                            "tile at ({x0},{y0},{z0}) sample {i}"
                        );
                    }
                    x0 += tx;
                }
                y0 += ty;
            }
            z0 += tz;
        }
    }
}

#[test]
fn grid_size_mismatch_is_refused() {
    let g = Grid::new([4, 5, 6])
        .with_step([1.0; 3])
        .with_origin([0.0; 3]);
    let mut out = vec![1.0f32; 100];
    let e = mnoise::fill_grid3(&g, &mut out).unwrap_err();
    assert_eq!(
        e.to_string(),
        "mnoise::fill_grid3: a grid of 4 x 5 x 6 = 120 samples needs an output of that length, got 100"
    );
    assert!(out.iter().all(|&v| v == 1.0));
    let huge = Grid::new([usize::MAX, 2])
        .with_step([1.0; 2])
        .with_origin([0.0; 2]);
    assert!(mnoise::fill_grid2(&huge, &mut out).is_err());
    let empty = Grid::new([0, 5]).with_step([1.0; 2]).with_origin([0.0; 2]);
    assert!(mnoise::fill_grid2(&empty, &mut []).is_ok());
}
