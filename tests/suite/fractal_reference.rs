#![allow(clippy::needless_range_loop)]
//! Fractals against an independent reference: a straight-line evaluation of the order of
//! operations documented on `Fractal` (and in docs/SPEC.md section 8), on the tests' own
//! noise reference, not on the crate's code. Every kind, every octave count 0..=32,
//! dyadic and non-dyadic lacunarities, positive, negative and non-dyadic gains, seeds, on
//! every path: scalar, 4 and 8 lanes, batch, grid, and the derivative paths.

use crate::common;
use common::fractal::{eval_d, lanes4 as x4, lanes8 as x8, scalar as value};
use common::*;
use mnoise::wide::{f32x4, f32x8};
use mnoise::{Fractal, FractalKind, Grid, HashSource};

/// The documented fractal, value and gradient, straight from the text.
fn reference_fractal(f: &Fractal, p: &[f32]) -> (f32, Vec<f32>) {
    let n = p.len();
    let r2n = 2.0 / n as f32;
    let octaves = f.octaves.min(32);
    let (mut freq, mut amp) = (1.0f32, 1.0f32);
    let (mut sum, mut total) = (0.0f32, 0.0f32);
    let mut grad = vec![0.0f32; n];
    let mut acc = vec![0.0f32; n];
    for _ in 0..octaves {
        let q: Vec<f32> = p.iter().map(|&c| c * freq).collect();
        let (v, g) = reference::noise_d_seeded(f.seed, &q);
        let term = match f.kind {
            FractalKind::Fbm => v,
            FractalKind::Turbulence => v.abs(),
            FractalKind::Ridged => {
                let r = 1.0 - v.abs() * r2n;
                r * r
            }
            _ => {
                let mut dd = 0.0f32;
                for k in 0..n {
                    acc[k] += g[k];
                    dd = if k == 0 {
                        acc[0] * acc[0]
                    } else {
                        dd + acc[k] * acc[k]
                    };
                }
                v / (1.0 + dd)
            }
        };
        sum += amp * term;
        total += amp.abs();
        let c = amp * freq;
        let c = match f.kind {
            FractalKind::Fbm | FractalKind::Turbulence => c,
            FractalKind::Ridged => c * ((1.0 - v.abs() * r2n) * (-2.0 * r2n)),
            _ => f32::NAN,
        };
        let sign = if f.kind != FractalKind::Fbm && v.is_sign_negative() {
            -1.0
        } else {
            1.0
        };
        for k in 0..n {
            grad[k] += c * (g[k] * sign);
        }
        freq *= f.lacunarity;
        amp *= f.gain;
    }
    let bound = if f.kind == FractalKind::Ridged {
        1.0
    } else {
        n as f32 * 0.5
    };
    let norm = if octaves > 0 {
        1.0 / (bound * total)
    } else {
        0.0
    };
    let lo = if matches!(f.kind, FractalKind::Fbm | FractalKind::DampedFbm) {
        -1.0
    } else {
        0.0
    };
    let mut r = sum * norm;
    if 1.0 < r {
        r = 1.0;
    }
    if r < lo {
        r = lo;
    }
    (r, grad.iter().map(|g| g * norm).collect())
}

/// The batch fills, values and with derivatives.
fn fills(f: &Fractal, dim: usize, pts: &[Point]) -> (Vec<f32>, Vec<f32>, Vec<Vec<f32>>) {
    let cols: Vec<Vec<f32>> = (0..dim)
        .map(|k| pts.iter().map(|p| p[k]).collect())
        .collect();
    let n = pts.len();
    let mut v = vec![0.0; n];
    match dim {
        1 => f.fill1(&cols[0], &mut v),
        2 => f.fill2(&cols[0], &cols[1], &mut v),
        3 => f.fill3(&cols[0], &cols[1], &cols[2], &mut v),
        _ => f.fill4(&cols[0], &cols[1], &cols[2], &cols[3], &mut v),
    }
    .unwrap();
    let mut vd = vec![0.0; n];
    let mut g = vec![vec![0.0; n]; 4];
    let [a, b, c, d] = &mut g[..] else {
        unreachable!()
    };
    match dim {
        1 => f.fill1_d(&cols[0], &mut vd, [a]),
        2 => f.fill2_d(&cols[0], &cols[1], &mut vd, [a, b]),
        3 => f.fill3_d(&cols[0], &cols[1], &cols[2], &mut vd, [a, b, c]),
        _ => f.fill4_d(
            &cols[0],
            &cols[1],
            &cols[2],
            &cols[3],
            &mut vd,
            [a, b, c, d],
        ),
    }
    .unwrap();
    g.truncate(dim);
    (v, vd, g)
}

fn check_out(what: &str, got: (f32, &[f32]), want: &(f32, Vec<f32>)) {
    assert!(
        same_bits(got.0, want.0),
        "{what}: value {:e} vs reference {:e}",
        got.0,
        want.0
    );
    for (k, (g, w)) in got.1.iter().zip(&want.1).enumerate() {
        assert!(same_bits(*g, *w), "{what}: d/d{k} {g:e} vs reference {w:e}");
    }
}

/// Every path of `f` in `dim` dimensions at `pts` against the reference.
fn check_paths(f: &Fractal, dim: usize, pts: &[Point]) {
    let want: Vec<(f32, Vec<f32>)> = pts
        .iter()
        .map(|p| reference_fractal(f, &p[..dim]))
        .collect();
    let (batch, batch_d, batch_g) = fills(f, dim, pts);
    for (i, p) in pts.iter().enumerate() {
        let what = format!("{f:?} {dim}D at ({})", fmt_point(dim, p));
        // The value of the derivative paths is the value's, but the value functions give
        // no gradient: compare their value alone.
        assert!(
            same_bits(value(f, dim, &p[..dim]), want[i].0),
            "{what}: scalar {:e} vs {:e}",
            value(f, dim, &p[..dim]),
            want[i].0
        );
        assert!(same_bits(batch[i], want[i].0), "{what}: batch");
        let (v, g) = eval_d(f, dim, &p[..dim]);
        check_out(&format!("{what}: scalar _d"), (v, &g), &want[i]);
        let gb: Vec<f32> = batch_g.iter().map(|c| c[i]).collect();
        check_out(&format!("{what}: batch _d"), (batch_d[i], &gb), &want[i]);
    }
    for (c, chunk) in pts.chunks(8).enumerate() {
        let lane = |k: usize, i: usize| chunk[i % chunk.len()][k];
        let v8: Vec<f32x8> = (0..dim)
            .map(|k| f32x8::from(std::array::from_fn(|i| lane(k, i))))
            .collect();
        let v4: Vec<f32x4> = (0..dim)
            .map(|k| f32x4::from(std::array::from_fn(|i| lane(k, i))))
            .collect();
        let a8 = x8(f, dim, &v8).to_array();
        let a4 = x4(f, dim, &v4).to_array();
        let (d8, g8) = eval_d(f, dim, &v8);
        let (d4, g4) = eval_d(f, dim, &v4);
        for i in 0..chunk.len() {
            let w = &want[8 * c + i];
            let what = format!("{f:?} {dim}D lane {i} of vector {c}");
            assert!(same_bits(a8[i], w.0), "{what}: x8");
            let g: Vec<f32> = g8.iter().map(|v| v.to_array()[i]).collect();
            check_out(&format!("{what}: x8 _d"), (d8.to_array()[i], &g), w);
            if i < 4 {
                assert!(same_bits(a4[i], w.0), "{what}: x4");
                let g: Vec<f32> = g4.iter().map(|v| v.to_array()[i]).collect();
                check_out(&format!("{what}: x4 _d"), (d4.to_array()[i], &g), w);
            }
        }
    }
}

/// A grid of `f` in `N` dimensions, values and with derivatives, against the reference.
fn check_grid<const N: usize>(f: &Fractal, g: &Grid<N>) {
    let len = g.len().unwrap();
    // NaN-filled: a fill must not read what was in its outputs.
    let mut out = vec![f32::NAN; len];
    let mut outd = vec![f32::NAN; len];
    let mut grads = vec![vec![f32::NAN; len]; N];
    let mut it = grads.iter_mut();
    let gr: [&mut [f32]; N] = std::array::from_fn(|_| it.next().unwrap().as_mut_slice());
    macro_rules! fill {
        ($($n:literal: $v:ident $d:ident),*) => {
            match N {
                $($n => {
                    let g: &Grid<$n> = unsafe_free_cast(g);
                    f.$v(g, &mut out).unwrap();
                    f.$d(g, &mut outd, gr_cast(gr)).unwrap();
                })*
                _ => unreachable!(),
            }
        };
    }
    fill!(1: fill_grid1 fill_grid1_d, 2: fill_grid2 fill_grid2_d, 3: fill_grid3 fill_grid3_d, 4: fill_grid4 fill_grid4_d);
    for i in 0..len {
        let mut r = i;
        let p: Vec<f32> = (0..N)
            .map(|k| {
                let t = r % g.size[k];
                r /= g.size[k];
                g.coord(k, t)
            })
            .collect();
        let want = reference_fractal(f, &p);
        let what = format!("{f:?} grid {N}D sample {i} at {p:?}");
        assert!(
            same_bits(out[i], want.0),
            "{what}: {:e} vs {:e}",
            out[i],
            want.0
        );
        let gi: Vec<f32> = grads.iter().map(|c| c[i]).collect();
        check_out(&format!("{what} _d"), (outd[i], &gi), &want);
    }
}

/// `&Grid<N>` as `&Grid<M>` where `N == M` (checked), without unsafe code: through `Any`.
fn unsafe_free_cast<const N: usize, const M: usize>(g: &Grid<N>) -> &Grid<M> {
    (g as &dyn std::any::Any)
        .downcast_ref::<Grid<M>>()
        .expect("same dimension")
}

/// `[&mut [f32]; N]` as `[&mut [f32]; M]` where `N == M` (checked).
fn gr_cast<const N: usize, const M: usize>(g: [&mut [f32]; N]) -> [&mut [f32]; M] {
    let v: Vec<&mut [f32]> = g.into_iter().collect();
    v.try_into().unwrap_or_else(|_| panic!("same dimension"))
}

fn kinds() -> [FractalKind; 4] {
    [
        FractalKind::Fbm,
        FractalKind::Turbulence,
        FractalKind::Ridged,
        FractalKind::DampedFbm,
    ]
}

/// Every octave count 0..=32 with the defaults, every kind, every dimension.
#[test]
fn every_octave_count() {
    let mut rng = Rng(0x0C7A);
    for octaves in 0..=33 {
        for kind in kinds() {
            let f = Fractal::new(kind, octaves);
            for dim in 1..=4 {
                let pts: Vec<Point> = (0..12).map(|_| rng.point()).collect();
                check_paths(&f, dim, &pts);
            }
        }
    }
}

/// Lacunarities and gains, dyadic and not, negative gains, seeds and both hash sources,
/// on points and on grids (with tiles).
#[test]
fn lacunarities_gains_seeds() {
    let mut rng = Rng(0x1AC);
    let edges = edge_values();
    for (lac, gain) in [
        (2.0, 0.5),
        (1.9731, 0.5),
        (2.5, 0.61),
        (3.0, -0.5),
        (1.0, 1.0),
        (0.7, 1.3),
        (-2.0, 0.5),
    ] {
        for octaves in [1, 3, 6] {
            for kind in kinds() {
                for (seed, hash) in [
                    (0, HashSource::Compute),
                    (0x5eed, HashSource::Table),
                    (7, HashSource::Compute),
                ] {
                    let f = Fractal::new(kind, octaves)
                        .with_lacunarity(lac)
                        .with_gain(gain)
                        .with_seed(seed)
                        .with_hash(hash);
                    for dim in 1..=4 {
                        let mut pts: Vec<Point> = (0..13).map(|_| rng.point()).collect();
                        pts.push([edges[rng.next_u64() as usize % edges.len()]; 4]);
                        check_paths(&f, dim, &pts);
                    }
                    let o = [rng.coord() * 0.01, 3.3, -7.25, 0.5];
                    check_grid(&f, &Grid::new([11]).with_step([0.37]).with_origin([o[0]]));
                    check_grid(
                        &f,
                        &Grid::new([9, 4])
                            .with_step([0.21, -0.5])
                            .with_origin([o[0], o[1]])
                            .tile([3, -2], [9, 4]),
                    );
                    check_grid(
                        &f,
                        &Grid::new([5, 3, 2])
                            .with_step([0.3, 0.7, 1.1])
                            .with_origin([o[0], o[1], o[2]]),
                    );
                    check_grid(
                        &f,
                        &Grid::new([3, 2, 2, 2])
                            .with_step([0.3, 0.7, 1.1, -0.9])
                            .with_origin(o),
                    );
                }
            }
        }
    }
}
