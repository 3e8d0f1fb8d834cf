//! Analytic derivatives (docs/SPEC.md section 5): the derivative conformance vectors
//! (`tests/data/dnoise{1..4}.txt`, from an independent implementation) on every path and
//! lane position, the tests' own reference, the value equal to `noiseN` bit for bit, the
//! slices, the corner gradient at lattice points, and agreement with central differences
//! of a binary64 evaluation.

use crate::common;
use common::props::seeded_d as eval_d;
use common::*;
use mnoise::wide::{f32x4, f32x8};
use mnoise::{Grid, HashSource, ModifiedNoise};

/// The free scalar functions.
fn free_d(dim: usize, p: &[f32]) -> (f32, Vec<f32>) {
    match dim {
        1 => {
            let (v, g) = mnoise::noise1_d(p[0]);
            (v, g.to_vec())
        }
        2 => {
            let (v, g) = mnoise::noise2_d(p[0], p[1]);
            (v, g.to_vec())
        }
        3 => {
            let (v, g) = mnoise::noise3_d(p[0], p[1], p[2]);
            (v, g.to_vec())
        }
        _ => {
            let (v, g) = mnoise::noise4_d(p[0], p[1], p[2], p[3]);
            (v, g.to_vec())
        }
    }
}

/// One result: the value then the `dim` gradient components.
type Out = Vec<f32>;

/// Every path with seed `seed` at `pts`: per point `[value, d/dx, ..]`.
fn all_paths(seed: u32, dim: usize, pts: &[Point]) -> Vec<(String, Vec<Out>)> {
    let mut out = Vec::new();
    if seed == 0 {
        let free = pts
            .iter()
            .map(|p| {
                let (v, g) = free_d(dim, &p[..dim]);
                [vec![v], g].concat()
            })
            .collect();
        out.push(("free scalar".to_string(), free));
    }
    let base = ModifiedNoise::new(seed);
    for (name, n) in [
        ("auto", base),
        ("compute", base.with_hash(HashSource::Compute)),
        ("table", base.with_hash(HashSource::Table)),
    ] {
        let scalar = pts
            .iter()
            .map(|p| {
                let (v, g) = eval_d(&n, dim, &p[..dim]);
                [vec![v], g].concat()
            })
            .collect();
        out.push((format!("{name} scalar"), scalar));
        let mut x4 = Vec::new();
        let mut x8 = Vec::new();
        for start in (0..pts.len()).step_by(8) {
            let lane = |k: usize, i: usize| pts[(start + i) % pts.len()][k];
            let v8: Vec<f32x8> = (0..dim)
                .map(|k| f32x8::from(std::array::from_fn(|i| lane(k, i))))
                .collect();
            let (v, g) = eval_d(&n, dim, &v8);
            let (v, g): ([f32; 8], Vec<[f32; 8]>) =
                (v.to_array(), g.iter().map(|c| c.to_array()).collect());
            x8.extend((0..8).map(|i| [vec![v[i]], g.iter().map(|c| c[i]).collect()].concat()));
            for half in 0..2 {
                let v4: Vec<f32x4> = (0..dim)
                    .map(|k| f32x4::from(std::array::from_fn(|i| lane(k, 4 * half + i))))
                    .collect();
                let (v, g) = eval_d(&n, dim, &v4);
                let (v, g): ([f32; 4], Vec<[f32; 4]>) =
                    (v.to_array(), g.iter().map(|c| c.to_array()).collect());
                x4.extend((0..4).map(|i| [vec![v[i]], g.iter().map(|c| c[i]).collect()].concat()));
            }
        }
        x4.truncate(pts.len());
        x8.truncate(pts.len());
        out.push((format!("{name} x4"), x4));
        out.push((format!("{name} x8"), x8));
        out.push((format!("{name} fill"), fill_d(&n, dim, pts)));
    }
    out
}

/// The batch fill with derivatives.
fn fill_d(n: &ModifiedNoise, dim: usize, pts: &[Point]) -> Vec<Out> {
    let cols: Vec<Vec<f32>> = (0..dim)
        .map(|k| pts.iter().map(|p| p[k]).collect())
        .collect();
    let len = pts.len();
    let mut val = vec![0.0; len];
    let mut g = vec![vec![0.0; len]; 4];
    let [g0, g1, g2, g3] = &mut g[..] else {
        unreachable!()
    };
    match dim {
        1 => n.fill1_d(&cols[0], &mut val, [g0]),
        2 => n.fill2_d(&cols[0], &cols[1], &mut val, [g0, g1]),
        3 => n.fill3_d(&cols[0], &cols[1], &cols[2], &mut val, [g0, g1, g2]),
        _ => n.fill4_d(
            &cols[0],
            &cols[1],
            &cols[2],
            &cols[3],
            &mut val,
            [g0, g1, g2, g3],
        ),
    }
    .unwrap();
    (0..len)
        .map(|i| [vec![val[i]], (0..dim).map(|k| g[k][i]).collect()].concat())
        .collect()
}

fn assert_out(what: &str, got: &[f32], want: &[f32]) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (c, (&g, &w)) in got.iter().zip(want).enumerate() {
        assert!(
            same_bits(g, w),
            "{what}: component {c} is {g:e} ({:08x}), expected {w:e} ({:08x})",
            g.to_bits(),
            w.to_bits()
        );
    }
}

fn reference_out(seed: u32, p: &[f32]) -> Out {
    let (v, g) = reference::noise_d_seeded(seed, p);
    [vec![v], g].concat()
}

fn check_vectors(dim: usize) {
    let cases = read_cases(&format!("dnoise{dim}.txt"), 0, dim, dim + 1);
    let pts: Vec<Point> = cases.iter().map(|c| c.point).collect();
    for (i, c) in cases.iter().enumerate() {
        let what = format!("dnoise{dim}({})", fmt_point(dim, &c.point));
        assert_out(
            &format!("{what}: test reference"),
            &reference_out(0, &c.point[..dim]),
            &c.expect,
        );
        // The value is noiseN's.
        assert!(
            same_bits(c.expect[0], scalar(dim, &c.point[..dim])),
            "{what}: value"
        );
        // The case at position `i % 37` of a batch (every lane position, the fills' tails).
        let at = i % 37;
        let batch: Vec<Point> = (0..37)
            .map(|j| pts[(i + j + cases.len() - at) % cases.len()])
            .collect();
        for (path, got) in all_paths(0, dim, &batch) {
            for (j, (g, p)) in got.iter().zip(&batch).enumerate() {
                let want = if j == at {
                    c.expect.clone()
                } else {
                    reference_out(0, &p[..dim])
                };
                assert_out(&format!("{what}: {path} lane {j}"), g, &want);
            }
        }
    }
}

#[test]
fn derivative_vectors_1d() {
    check_vectors(1);
}

#[test]
fn derivative_vectors_2d() {
    check_vectors(2);
}

#[test]
fn derivative_vectors_3d() {
    check_vectors(3);
}

#[test]
fn derivative_vectors_4d() {
    check_vectors(4);
}

/// Random and edge points, seeded and not, on every path against the reference; the value
/// is `noiseN`'s (seeded: `ModifiedNoise::noiseN`'s).
#[test]
fn derivatives_against_the_reference() {
    let mut rng = Rng(0xD0D0);
    for dim in 1..=4 {
        let pts = random_and_edge_points(&mut rng, 400, dim);
        for seed in [0u32, 9, rng.next_u64() as u32] {
            let want: Vec<Out> = pts.iter().map(|p| reference_out(seed, &p[..dim])).collect();
            let n = ModifiedNoise::new(seed);
            for (p, w) in pts.iter().zip(&want) {
                let v = props::seeded(&n, dim, &p[..dim]);
                assert!(
                    same_bits(v, w[0]),
                    "value of noise{dim}_d is not noise{dim}'s"
                );
                if !p[..dim].iter().all(|c| c.is_finite()) {
                    assert!(w.iter().all(|c| c.is_nan()), "non-finite input: {w:?}");
                }
            }
            for (path, got) in all_paths(seed, dim, &pts) {
                for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                    assert_out(
                        &format!(
                            "seed {seed}: {path} noise{dim}_d({})",
                            fmt_point(dim, &pts[i])
                        ),
                        g,
                        w,
                    );
                }
            }
        }
    }
}

/// Slices: `noise(N+1)_d(.., 0)` has the value and the first N components of `noiseN_d`
/// (as values); at lattice points the gradient is the corner's gradient, `+-1` per axis.
#[test]
fn slices_and_lattice_points() {
    let mut rng = Rng(0x511CE);
    for _ in 0..20_000 {
        let p = rng.point();
        for dim in 1..4 {
            let (v, g) = free_d(dim, &p[..dim]);
            let mut q = p[..dim].to_vec();
            q.push(0.0);
            let (v2, g2) = free_d(dim + 1, &q);
            let eq = |a: f32, b: f32| (a.is_nan() && b.is_nan()) || a == b;
            assert!(eq(v, v2), "slice value {dim}D at {q:?}");
            for k in 0..dim {
                assert!(
                    eq(g[k], g2[k]),
                    "slice d/d{k} {dim}D at {q:?}: {} vs {}",
                    g[k],
                    g2[k]
                );
            }
        }
    }
    for dim in 1..=4 {
        for _ in 0..5_000 {
            let p: Vec<f32> = (0..dim)
                .map(|_| ((rng.next_u64() % 400) as f32) - 200.0)
                .collect();
            let (v, g) = free_d(dim, &p);
            assert_eq!(v, 0.0, "lattice value at {p:?}");
            assert!(
                g.iter().all(|c| c.abs() == 1.0),
                "lattice gradient {g:?} at {p:?}"
            );
        }
    }
}

/// The noise in binary64, written from the contract's formulas (real arithmetic, no
/// rounding to f32), for central differences.
fn noise_f64(p: &[f64]) -> f64 {
    let n = p.len();
    let idx: Vec<i64> = p
        .iter()
        .map(|&c| (c.floor() as i64).rem_euclid(61))
        .collect();
    let f: Vec<f64> = p.iter().map(|&c| c - c.floor()).collect();
    let perm = |v: i64| (v * v) % 61;
    let mut vals: Vec<f64> = (0..1usize << n)
        .map(|corner| {
            let off = |k: usize| ((corner >> k) & 1) as i64;
            let mut h = 0;
            for k in (0..n).rev() {
                h = perm(idx[k] + off(k) + h);
            }
            (0..n)
                .map(|k| {
                    let d = if off(k) == 0 { f[k] } else { f[k] - 1.0 };
                    if (h >> k) & 1 == 0 { d } else { -d }
                })
                .sum()
        })
        .collect();
    for &t in &f {
        let s = t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
        vals = vals.chunks(2).map(|c| c[0] + s * (c[1] - c[0])).collect();
    }
    vals[0]
}

/// Every component within 1e-5 of the central difference of the binary64 noise, for
/// coordinates of magnitude below 100 (kept 1e-3 away from lattice planes, where the
/// difference would straddle two cells).
#[test]
fn against_central_differences() {
    let mut rng = Rng(0xCE17);
    let h = 1e-6;
    for dim in 1..=4 {
        for _ in 0..20_000 {
            let p: Vec<f32> = (0..dim)
                .map(|_| {
                    let c = ((rng.next_u64() % 2_000_000) as f32 - 1_000_000.0) / 10_000.0;
                    let fr = c - c.floor();
                    if !(1e-3..=1.0 - 1e-3).contains(&fr) {
                        c + 0.01
                    } else {
                        c
                    }
                })
                .collect();
            let (_, g) = free_d(dim, &p);
            for k in 0..dim {
                let mut a: Vec<f64> = p.iter().map(|&c| f64::from(c)).collect();
                let mut b = a.clone();
                a[k] += h;
                b[k] -= h;
                let cd = (noise_f64(&a) - noise_f64(&b)) / (2.0 * h);
                assert!(
                    (f64::from(g[k]) - cd).abs() < 1e-5,
                    "noise{dim}_d({p:?}) d/d{k} = {} vs central difference {cd}",
                    g[k]
                );
            }
        }
    }
}

/// The value and gradient outputs that `fill` writes for grid `g` (one output and `N`
/// gradient outputs, each one value per sample) equal the scalar `noiseN_d` of `seed` at
/// every sample's coordinate.
fn check_grid_d<const N: usize>(
    what: &str,
    seed: u32,
    g: &Grid<N>,
    fill: impl FnOnce(&mut [f32], [&mut [f32]; N]),
) {
    let len = g.len().unwrap();
    let mut v = vec![0.0; len];
    let mut d: [Vec<f32>; N] = core::array::from_fn(|_| vec![0.0; len]);
    fill(&mut v, d.each_mut().map(|x| &mut x[..]));
    for i in 0..len {
        let mut r = i;
        let p: [f32; N] = core::array::from_fn(|k| {
            let t = r % g.size[k];
            r /= g.size[k];
            g.coord(k, t)
        });
        let got: Vec<f32> = core::iter::once(v[i])
            .chain(d.iter().map(|x| x[i]))
            .collect();
        assert_out(
            &format!("{what} sample {i}"),
            &got,
            &reference_out(seed, &p),
        );
    }
}

/// Grid fills with derivatives, whole and as tiles, equal the scalar `noiseN_d` at each
/// sample's coordinate.
#[test]
fn grids_with_derivatives() {
    let mut rng = Rng(0x6D);
    for seed in [0u32, 77] {
        for h in [HashSource::Compute, HashSource::Table] {
            let n = ModifiedNoise::new(seed).with_hash(h);
            let g3 = Grid::new([19, 5, 3])
                .with_step([0.21, -0.37, 0.5])
                .with_origin([rng.coord(), 1.5, -20.0])
                .tile([3, -7, 2], [19, 5, 3]);
            check_grid_d(&format!("seed {seed} {h:?} grid3_d"), seed, &g3, |v, d| {
                n.fill_grid3_d(&g3, v, d).unwrap()
            });
            // Rows wider than a column block (512 columns in 2D and 128 in 3D where there
            // is an OS), ending in a partial vector.
            for w in [129usize, 262] {
                let g = Grid::new([w, 2, 3])
                    .with_step([0.05, 0.3, 0.2])
                    .with_origin([-7.0, 2.5, 0.75]);
                check_grid_d(&format!("grid3_d {w} wide,"), seed, &g, |v, d| {
                    n.fill_grid3_d(&g, v, d).unwrap()
                });
            }
            for w in [513usize, 1030] {
                let g = Grid::new([w, 2])
                    .with_step([0.05, 0.3])
                    .with_origin([-7.0, 2.5]);
                check_grid_d(&format!("grid2_d {w} wide,"), seed, &g, |v, d| {
                    n.fill_grid2_d(&g, v, d).unwrap()
                });
            }
            let g2 = Grid::new([70, 4])
                .with_step([0.1, 0.3])
                .with_origin([-3.0, 9.0]);
            let mut v = vec![0.0; 280];
            let mut d = vec![vec![0.0; 280]; 2];
            let [dx, dy] = &mut d[..] else { unreachable!() };
            n.fill_grid2_d(&g2, &mut v, [dx, dy]).unwrap();
            // Tiles reproduce the whole grid.
            let t = g2.tile([33, 1], [37, 3]);
            let mut tv = vec![0.0; 111];
            let mut td = vec![vec![0.0; 111]; 2];
            let [tx, ty] = &mut td[..] else {
                unreachable!()
            };
            n.fill_grid2_d(&t, &mut tv, [tx, ty]).unwrap();
            for i in 0..280 {
                let p = [g2.coord(0, i % 70), g2.coord(1, i / 70)];
                assert_out(
                    "grid2_d",
                    &[v[i], d[0][i], d[1][i]],
                    &reference_out(seed, &p),
                );
            }
            for i in 0..111 {
                let j = (33 + i % 37) + 70 * (1 + i / 37);
                assert_out(
                    "grid2_d tile",
                    &[tv[i], td[0][i], td[1][i]],
                    &[v[j], d[0][j], d[1][j]],
                );
            }
            let g1 = Grid::new([41]).with_step([0.07]);
            let g4 = Grid::new([9, 2, 3, 2])
                .with_step([0.3, 0.7, -0.45, 1.3])
                .with_origin([1.5, -2.0, 30.25, -7.0]);
            let mut v1 = vec![0.0; 41];
            let mut d1 = vec![0.0; 41];
            n.fill_grid1_d(&g1, &mut v1, [&mut d1]).unwrap();
            for i in 0..41 {
                assert_out(
                    "grid1_d",
                    &[v1[i], d1[i]],
                    &reference_out(seed, &[g1.coord(0, i)]),
                );
            }
            let mut v4 = vec![0.0; 108];
            let mut d4 = vec![vec![0.0; 108]; 4];
            let [a, b, c, e] = &mut d4[..] else {
                unreachable!()
            };
            n.fill_grid4_d(&g4, &mut v4, [a, b, c, e]).unwrap();
            for i in 0..108 {
                let p = [
                    g4.coord(0, i % 9),
                    g4.coord(1, (i / 9) % 2),
                    g4.coord(2, (i / 18) % 3),
                    g4.coord(3, i / 54),
                ];
                let got = [v4[i], d4[0][i], d4[1][i], d4[2][i], d4[3][i]];
                assert_out("grid4_d", &got, &reference_out(seed, &p));
            }
        }
    }
}

/// A random grid: sizes from 1 to `max[k]` on axis `k`, steps
/// with long runs in one lattice cell (1/16, 1/997, 0) and short ones, origins from every
/// distribution of `Rng::coord` (NaN, infinities, huge values), random tile starts.
fn random_grid<const N: usize>(rng: &mut Rng, max: [usize; N]) -> Grid<N> {
    let mut g = Grid::new([1; N]);
    for (k, max) in max.into_iter().enumerate() {
        g.origin[k] = match rng.next_u64() % 3 {
            0 => rng.coord(),
            1 => (rng.next_u64() % 200) as f32 - 100.0,
            _ => ((rng.next_u64() % 100_000) as f32 - 50_000.0) / 64.0,
        };
        g.step[k] = [1.0 / 16.0, 0.37, -0.11, 1.0 / 997.0, 3.5, 0.0][rng.next_u64() as usize % 6];
        g.start[k] = (rng.next_u64() % 2000) as i32 - 1000;
        g.size[k] = 1 + (rng.next_u64() % max as u64) as usize;
    }
    g
}

/// Random grids with derivatives, in every dimension, seeds and both hash sources: every
/// sample's value and gradient equal the scalar reference at its coordinate.
#[test]
fn random_grids_with_derivatives() {
    macro_rules! check {
        ($rng:ident, $n:ident, $seed:ident, $dim:literal, $max:expr, $fill:ident) => {{
            let g = random_grid::<$dim>(&mut $rng, $max);
            let len = g.len().unwrap();
            let mut v = vec![f32::NAN; len];
            let mut d: [Vec<f32>; $dim] = std::array::from_fn(|_| vec![f32::NAN; len]);
            $n.$fill(&g, &mut v, d.each_mut().map(|x| &mut x[..]))
                .unwrap();
            for i in 0..len {
                let mut r = i;
                let mut p = [0f32; $dim];
                for k in 0..$dim {
                    p[k] = g.coord(k, r % g.size[k]);
                    r /= g.size[k];
                }
                let mut got = vec![v[i]];
                got.extend(d.iter().map(|x| x[i]));
                let what = format!("{} {g:?} sample {i}", stringify!($fill));
                assert_out(&what, &got, &reference_out($seed, &p));
            }
        }};
    }
    let mut rng = Rng(0x6D2);
    for round in 0..12 {
        let seed = [0u32, 77, 0xDEAD_BEEF][round % 3];
        for h in [HashSource::Compute, HashSource::Table] {
            let n = ModifiedNoise::new(seed).with_hash(h);
            // Widths past one column block (64 columns; 256 in 2D where there is an OS,
            // 16 in 4D) and lengths of the last axis past one run of its terms (32 samples).
            check!(rng, n, seed, 1, [300], fill_grid1_d);
            check!(rng, n, seed, 2, [600, 40], fill_grid2_d);
            check!(rng, n, seed, 3, [150, 6, 40], fill_grid3_d);
            check!(rng, n, seed, 4, [40, 3, 4, 40], fill_grid4_d);
        }
    }
}

/// Mismatched lengths are refused with an error naming every slice; nothing is written.
#[test]
fn derivative_fill_errors() {
    let n = ModifiedNoise::default();
    let xs = [0.5f32; 4];
    let mut v = [7.0f32; 4];
    let mut dx = [7.0f32; 3];
    let mut dy = [7.0f32; 4];
    let err = n.fill2_d(&xs, &xs, &mut v, [&mut dx, &mut dy]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "mnoise::ModifiedNoise::fill2_d: lengths differ: xs 4, ys 4, out 4, d/dx 3, d/dy 4"
    );
    assert_eq!(v, [7.0; 4]);
    let g = Grid::new([2, 2]);
    let err = n.fill_grid2_d(&g, &mut v, [&mut dx, &mut dy]).unwrap_err();
    assert!(err.to_string().contains("d/dx 3"), "{err}");
    assert_eq!(v, [7.0; 4]);
}
