//! The equalities of SPEC.md section 4, on every path: slices, period 61, zeros at lattice
//! points, the bound, and the paper's factorization of 3D noise into 2D terms.

use crate::common;
use common::*;

/// Slices hold as values (`-0 == +0`); NaN where the lower dimension is NaN.
fn slice_eq(lo: f32, hi: f32) -> bool {
    (lo.is_nan() && hi.is_nan()) || lo == hi
}

fn sample_points() -> Vec<Point> {
    let mut rng = Rng(0x511CE);
    let e = edge_values();
    let mut pts: Vec<Point> = (0..20_000).map(|_| rng.point()).collect();
    for &a in &e {
        for &b in &e {
            pts.push([a, b, e[(a.to_bits() as usize) % e.len()], 0.0]);
        }
    }
    pts
}

#[test]
fn lower_dimensions_are_slices() {
    let pts = sample_points();
    for path in paths() {
        let on = |dim: usize, keep: usize| {
            let p: Vec<Point> = pts
                .iter()
                .map(|p| {
                    let mut q = [0.0; 4];
                    q[..keep].copy_from_slice(&p[..keep]);
                    q
                })
                .collect();
            (path.eval)(dim, &p)
        };
        for keep in 1..=3 {
            let lo = on(keep, keep);
            for dim in keep + 1..=4 {
                let hi = on(dim, keep);
                for i in 0..pts.len() {
                    assert!(
                        slice_eq(lo[i], hi[i]),
                        "{}: noise{keep} = {:e} but noise{dim} with zeros = {:e} at {}",
                        path.name,
                        lo[i],
                        hi[i],
                        fmt_point(keep, &pts[i])
                    );
                }
            }
        }
    }
}

/// `noise(c + 61) == noise(c)` bitwise on every axis, for `c = k/256` with `|c| < 2^15`.
#[test]
fn period_61_on_every_axis() {
    let mut rng = Rng(61);
    for dim in 1..=4 {
        let mut base = Vec::new();
        let mut shifted = Vec::new();
        for _ in 0..4_000 {
            let mut p = [0.0f32; 4];
            for c in p.iter_mut().take(dim) {
                *c = ((rng.next_u64() % (1 << 23)) as i64 - (1 << 22)) as f32 / 256.0;
            }
            for axis in 0..dim {
                let mut q = p;
                q[axis] += 61.0;
                if q[axis].abs() < 32768.0 && p[axis].abs() < 32768.0 {
                    base.push(p);
                    shifted.push(q);
                }
            }
        }
        let expect: Vec<f32> = base.iter().map(|p| scalar(dim, &p[..dim])).collect();
        assert_all_paths(dim, &shifted, &expect, "period 61");
    }
}

/// At integer coordinates (including huge ones, which have no fraction) the value is 0.
#[test]
fn zero_at_lattice_points() {
    let ints = [
        0.0f32,
        -0.0,
        1.0,
        -1.0,
        7.0,
        60.0,
        61.0,
        -122.0,
        12345.0,
        8_388_608.0,
        1e30,
        -3e38,
    ];
    let mut rng = Rng(0);
    for dim in 1..=4 {
        let mut pts = Vec::new();
        for _ in 0..5_000 {
            let mut p = [0.0f32; 4];
            for c in p.iter_mut().take(dim) {
                *c = ints[(rng.next_u64() % ints.len() as u64) as usize];
            }
            pts.push(p);
        }
        for path in paths() {
            for (v, p) in (path.eval)(dim, &pts).iter().zip(&pts) {
                assert!(
                    *v == 0.0,
                    "{}: noise{dim}({}) = {v:e}",
                    path.name,
                    fmt_point(dim, p)
                );
            }
        }
    }
}

/// `|noiseN| <= N/2` for finite input, NaN for non-finite input; the bound is reached in
/// 1D and 2D.
#[test]
fn bound_and_nan() {
    let mut rng = Rng(0xB0);
    for dim in 1..=4 {
        let bound = dim as f32 / 2.0;
        let mut pts: Vec<Point> = (0..50_000).map(|_| rng.point()).collect();
        // Cell centres and near-corners, where extremes live.
        for c in 0..61 {
            for f in [0.5f32, 0.25, 0.75, 0.01, 0.99] {
                let v = c as f32 + f;
                pts.push([v, v, v, v]);
                pts.push([v, 0.5, 60.0 - v, v]);
            }
        }
        for path in paths() {
            for (v, p) in (path.eval)(dim, &pts).iter().zip(&pts) {
                let finite = p[..dim].iter().all(|c| c.is_finite());
                if finite {
                    assert!(
                        v.abs() <= bound,
                        "{}: |noise{dim}({})| = {v:e}",
                        path.name,
                        fmt_point(dim, p)
                    );
                } else {
                    assert!(
                        v.is_nan(),
                        "{}: noise{dim}({}) = {v:e}, not NaN",
                        path.name,
                        fmt_point(dim, p)
                    );
                }
            }
        }
    }
    // Reached: at cell centres the 1D value is +-0.5, and some 2D cell centre gives +-1.
    assert_eq!(mnoise::noise1(0.5).abs(), 0.5);
    let hit = (0..61)
        .any(|x| (0..61).any(|y| mnoise::noise2(x as f32 + 0.5, y as f32 + 0.5).abs() == 1.0));
    assert!(hit, "the 2D bound 1 is reached at some cell centre");
}

/// The paper's identity: 3D noise is a fade-weighted blend of two 2D noise terms plus the
/// z gradient contributions (SPEC.md section 4), equal up to rounding.
#[test]
fn factorization_of_3d_into_2d() {
    fn p(v: i64) -> i64 {
        (v * v).rem_euclid(61)
    }
    fn fade(t: f32) -> f32 {
        ((t * t) * t) * ((t * ((t * 6.0) - 15.0)) + 10.0)
    }
    // Fade-weighted bilinear blend of the z gradient components (bit 2 of H2) of the four
    // corners of the 2D cell of (x, y).
    fn g(x: f32, y: f32) -> f32 {
        let (xi, yi) = (x.floor() as i64, y.floor() as i64);
        let gz = |a: i64, b: i64| {
            let h = p(xi.rem_euclid(61) + a + p(yi.rem_euclid(61) + b));
            if h & 4 == 0 { 1.0 } else { -1.0 }
        };
        let (sx, sy) = (fade(x - x.floor()), fade(y - y.floor()));
        let l0 = gz(0, 0) + sx * (gz(1, 0) - gz(0, 0));
        let l1 = gz(0, 1) + sx * (gz(1, 1) - gz(0, 1));
        l0 + sy * (l1 - l0)
    }
    let check = |x: f32, y: f32, z: f32| {
        let z0 = (z.floor() as i64).rem_euclid(61);
        let fz = z - z.floor();
        let y1 = y + p(z0) as f32;
        let y2 = y + p(z0 + 1) as f32;
        let a = mnoise::noise2(x, y1) + g(x, y1) * fz;
        let b = mnoise::noise2(x, y2) + g(x, y2) * (fz - 1.0);
        let want = a + fade(fz) * (b - a);
        (mnoise::noise3(x, y, z) - want).abs()
    };
    let mut rng = Rng(0xFAC7);
    // Coordinates that are multiples of 2^-12 below 1000 in magnitude: `y + P(Z0)` is then
    // exact in f32, so only the evaluation's rounding separates the two sides.
    let mut worst = 0.0f32;
    for _ in 0..200_000 {
        let mut c = || ((rng.next_u64() % 8_000_000) as i64 - 4_000_000) as f32 / 4096.0;
        let (x, y, z) = (c(), c(), c());
        let err = check(x, y, z);
        worst = worst.max(err);
        assert!(
            err < 1e-5,
            "noise3({x}, {y}, {z}): factorization off by {err:e}"
        );
    }
    // Arbitrary f32 coordinates: `y + P(Z0)` itself rounds (by up to ulp(y)/2), which moves
    // the 2D sample point; the identity then holds only to that rounding times the slope.
    let mut worst_any = 0.0f32;
    for _ in 0..200_000 {
        let mut c =
            || ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 1998.0 - 999.0) as f32;
        let (x, y, z) = (c(), c(), c());
        worst_any = worst_any.max(check(x, y, z));
    }
    println!("factorization: worst error {worst:e} (exact y + P), {worst_any:e} (any f32)");
    assert!(
        worst_any < 2e-4,
        "factorization off by {worst_any:e} on arbitrary coordinates"
    );
}
