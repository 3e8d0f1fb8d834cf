#![allow(clippy::needless_range_loop)]
//! fBm, turbulence, ridged and damped fBm: bit-identical on scalar, lanes, batch and grid,
//! and within their stated ranges (`tests/fractal_reference.rs` checks them against an
//! independent reference).

use crate::common;
use common::fractal::{lanes4, lanes8, scalar};
use common::*;
use mnoise::wide::{f32x4, f32x8};
use mnoise::{Fractal, FractalKind, Grid, HashSource};

fn fractals() -> Vec<Fractal> {
    let mut v = Vec::new();
    for kind in [
        FractalKind::Fbm,
        FractalKind::Turbulence,
        FractalKind::Ridged,
        FractalKind::DampedFbm,
    ] {
        for (octaves, lac, gain) in [
            (1, 2.0, 0.5),
            (3, 2.0, 0.5),
            (5, 1.7, 0.8),
            (2, 3.0, -0.5),
            (0, 2.0, 0.5),
            (40, 2.0, 0.5),
        ] {
            let base = Fractal::new(kind, octaves);
            for hash in [HashSource::Compute, HashSource::Table] {
                for seed in [0, 0x5eed] {
                    v.push(
                        base.with_lacunarity(lac)
                            .with_gain(gain)
                            .with_hash(hash)
                            .with_seed(seed),
                    );
                }
            }
        }
    }
    v
}

#[test]
fn every_path_gives_the_same_bits() {
    let mut rng = Rng(0xF8AC);
    let edges = edge_values();
    for f in fractals() {
        let reference = f.with_hash(HashSource::Compute);
        for dim in 1..=4 {
            let n = 203;
            let pts: Vec<Point> = (0..n)
                .map(|i| {
                    if i % 17 == 0 {
                        [edges[i % edges.len()]; 4]
                    } else {
                        rng.point()
                    }
                })
                .collect();
            let want: Vec<f32> = pts
                .iter()
                .map(|p| scalar(&reference, dim, &p[..dim]))
                .collect();
            let got: Vec<f32> = pts.iter().map(|p| scalar(&f, dim, &p[..dim])).collect();
            // Lanes.
            let mut l4 = Vec::new();
            for c in pts.chunks(4) {
                let v: Vec<f32x4> = (0..dim)
                    .map(|k| f32x4::from(std::array::from_fn(|i| c[i % c.len()][k])))
                    .collect();
                l4.extend_from_slice(&lanes4(&f, dim, &v).to_array()[..c.len()]);
            }
            let mut l8 = Vec::new();
            for c in pts.chunks(8) {
                let v: Vec<f32x8> = (0..dim)
                    .map(|k| f32x8::from(std::array::from_fn(|i| c[i % c.len()][k])))
                    .collect();
                l8.extend_from_slice(&lanes8(&f, dim, &v).to_array()[..c.len()]);
            }
            // Batch.
            let cols: Vec<Vec<f32>> = (0..dim)
                .map(|k| pts.iter().map(|p| p[k]).collect())
                .collect();
            let mut batch = vec![0.0; n];
            match dim {
                1 => f.fill1(&cols[0], &mut batch),
                2 => f.fill2(&cols[0], &cols[1], &mut batch),
                3 => f.fill3(&cols[0], &cols[1], &cols[2], &mut batch),
                _ => f.fill4(&cols[0], &cols[1], &cols[2], &cols[3], &mut batch),
            }
            .unwrap();
            for i in 0..n {
                for (what, v) in [
                    ("scalar", got[i]),
                    ("x4", l4[i]),
                    ("x8", l8[i]),
                    ("batch", batch[i]),
                ] {
                    assert!(
                        same_bits(v, want[i]),
                        "{f:?} {what} {dim}D at {}: {v:e} vs {:e}",
                        fmt_point(dim, &pts[i]),
                        want[i]
                    );
                }
            }
        }
    }
}

#[test]
fn grid_paths_give_the_same_bits() {
    for f in fractals() {
        let g1 = Grid::new([77]).with_step([0.07]).with_origin([-3.3]);
        let g2 = Grid::new([70, 9])
            .with_step([1.0 / 16.0, 0.3])
            .with_origin([0.1, 40.0])
            .tile([5, -9], [70, 9]);
        let g3 = Grid::new([19, 6, 4])
            .with_step([0.2, 0.13, 0.5])
            .with_origin([0.5, -1.0, 7.0]);
        let g4 = Grid::new([11, 3, 3, 3])
            .with_step([0.2, 0.13, 0.5, 0.7])
            .with_origin([0.5, -1.0, 7.0, 2.0]);
        // The buffers' old contents must not leak into any value.
        let mut o1 = vec![f32::NAN; 77];
        f.fill_grid1(&g1, &mut o1).unwrap();
        let mut o2 = vec![f32::NAN; 630];
        f.fill_grid2(&g2, &mut o2).unwrap();
        let mut o3 = vec![f32::NAN; 19 * 6 * 4];
        f.fill_grid3(&g3, &mut o3).unwrap();
        let mut o4 = vec![f32::NAN; 11 * 27];
        f.fill_grid4(&g4, &mut o4).unwrap();
        fn check<const N: usize>(f: &Fractal, g: &Grid<N>, out: &[f32]) {
            for (i, v) in out.iter().enumerate() {
                let mut r = i;
                let mut p = [0f32; 4];
                for k in 0..N {
                    p[k] = g.coord(k, r % g.size[k]);
                    r /= g.size[k];
                }
                let want = scalar(f, N, &p[..N]);
                assert!(
                    same_bits(*v, want),
                    "{f:?} grid {N}D sample {i}: {v:e} vs {want:e}"
                );
            }
        }
        check(&f, &g1, &o1);
        check(&f, &g2, &o2);
        check(&f, &g3, &o3);
        check(&f, &g4, &o4);
    }
}

/// Every fractal stays in its range at 3000 points in `dim` dimensions (NaN where an
/// octave's coordinate overflows). (One test per dimension, so that the test threads share
/// the work: in a debug build this was the slowest test of the file.)
fn ranges_hold(dim: usize) {
    let mut rng = Rng(0x2A26E ^ dim as u64);
    for f in fractals() {
        let (lo, hi) = if matches!(f.kind, FractalKind::Fbm | FractalKind::DampedFbm) {
            (-1.0, 1.0)
        } else {
            (0.0, 1.0)
        };
        for _ in 0..3000 {
            let p = rng.point();
            let v = scalar(&f, dim, &p[..dim]);
            // Octave coordinates are p * freq_o; where that overflows, the octave (and
            // the sum) is NaN, as for infinite input.
            let fmax =
                (1..f.octaves.clamp(1, 32)).fold(1.0f32, |a, _| a * f.lacunarity.abs().max(1.0));
            if p[..dim].iter().all(|c| (c * fmax).is_finite()) {
                assert!(
                    (lo..=hi).contains(&v),
                    "{f:?} {dim}D at {}: {v}",
                    fmt_point(dim, &p)
                );
            } else {
                assert!(v.is_nan() || f.octaves == 0, "{f:?} {dim}D: {v}");
            }
        }
    }
}

#[test]
fn ranges_hold_1d() {
    ranges_hold(1);
}

#[test]
fn ranges_hold_2d() {
    ranges_hold(2);
}

#[test]
fn ranges_hold_3d() {
    ranges_hold(3);
}

#[test]
fn ranges_hold_4d() {
    ranges_hold(4);
}

#[test]
fn exact_values_of_small_fractals() {
    // No octaves: 0. One octave of fBm is the noise divided by its bound.
    assert_eq!(Fractal::fbm(0).eval2(0.3, 0.4), 0.0);
    assert_eq!(Fractal::fbm(1).eval1(0.5), 1.0);
    assert_eq!(
        Fractal::turbulence(1).eval2(0.3, 0.6),
        mnoise::noise2(0.3, 0.6).abs()
    );
    // Ridged is 1 where the noise is 0 (at lattice points).
    assert_eq!(Fractal::ridged(1).eval3(2.0, 3.0, 4.0), 1.0);
}

#[test]
fn length_errors() {
    let f = Fractal::fbm(3);
    let e = f.fill2(&[1.0; 3], &[1.0; 2], &mut [0.0; 3]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "mnoise::Fractal::fill2: lengths differ: xs 3, ys 2, out 3"
    );
    let e = f
        .fill_grid2(
            &Grid::new([2, 2]).with_step([1.0; 2]).with_origin([0.0; 2]),
            &mut [0.0; 3],
        )
        .unwrap_err();
    assert_eq!(e.out, 3);
}

/// With lacunarity 2 every octave is 0 at the integer points, so fBm was flat there (a
/// heightmap at step 1/16 had a 0 at every 16th sample of each axis). The constructors'
/// lacunarity (2π/3) must not have that: at integer points away from the origin, fBm of 2
/// to 8 octaves is nonzero somewhere on every axis line and nonzero at most points. The
/// dyadic sum, asked for explicitly, still is 0 there (the property the default avoids).
#[test]
fn default_fbm_is_not_zero_on_the_lattice() {
    assert_eq!(Fractal::fbm(4).lacunarity.to_bits(), 0x4006_0A92);
    assert_eq!(mnoise::DEFAULT_LACUNARITY.to_bits(), 0x4006_0A92);
    for octaves in 2..=8 {
        let f = Fractal::fbm(octaves);
        let dyadic = f.with_lacunarity(2.0);
        let (mut zeros, mut points) = (0, 0);
        for dim in 1..=4 {
            for k in 1..=16i32 {
                for axis in 0..dim {
                    let mut p = [0f32; 4];
                    p[axis] = k as f32;
                    let p = &p[..dim];
                    assert_eq!(scalar(&dyadic, dim, p), 0.0, "lacunarity 2 at {p:?}");
                    let v = scalar(&f, dim, p);
                    points += 1;
                    zeros += usize::from(v == 0.0);
                }
            }
        }
        // Through the grid fill: every 16th sample of a step-1/16 2D grid, which with
        // lacunarity 2 were all 0.
        let g = Grid::new([33, 33]).with_step([1.0 / 16.0; 2]);
        let mut out = vec![0.0; 33 * 33];
        f.fill_grid2(&g, &mut out).unwrap();
        let mut dy = vec![0.0; 33 * 33];
        dyadic.fill_grid2(&g, &mut dy).unwrap();
        let lattice = [(16, 0), (32, 0), (0, 16), (16, 16), (32, 32), (16, 32)];
        for (i, j) in lattice {
            assert_eq!(dy[i + 33 * j], 0.0, "lacunarity 2 grid at ({i}, {j})");
            assert_ne!(out[i + 33 * j], 0.0, "fbm({octaves}) grid at ({i}, {j})");
        }
        assert!(
            zeros * 10 < points,
            "fbm({octaves}): {zeros} of {points} integer points are 0"
        );
    }
    // The origin is 0 for any lacunarity: every octave is 0 there.
    assert_eq!(Fractal::fbm(5).eval2(0.0, 0.0), 0.0);
}
