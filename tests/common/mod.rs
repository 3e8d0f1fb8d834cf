//! Shared test support: every evaluation path of the crate behind one interface, an
//! independent straight-from-the-spec reference, the conformance data, edge values and a
//! fixed-seed generator.
#![allow(dead_code, clippy::needless_range_loop)]

use mnoise::wide::{f32x4, f32x8};

pub mod props;
#[allow(unused_imports)]
pub use props::fractal;
#[allow(unused_imports)] // not every test file uses it
pub use props::scalar;

/// A point of up to four coordinates; a dimension-`n` function reads the first `n`.
pub type Point = [f32; 4];

/// `n` random points, then one per edge value with that value on axis `i % dim`.
pub fn random_and_edge_points(rng: &mut Rng, n: usize, dim: usize) -> Vec<Point> {
    let mut pts: Vec<Point> = (0..n).map(|_| rng.point()).collect();
    for (i, &e) in edge_values().iter().enumerate() {
        let mut p = rng.point();
        p[i % dim] = e;
        pts.push(p);
    }
    pts
}

/// The input of `props::fuzz_fills` for round `round` of a fixed stream: `16 + (round % 7) *
/// 40` words, mostly ordinary coordinates, every fifth an arbitrary bit pattern (the
/// control words stay random).
pub fn fill_bytes(rng: &mut Rng, round: usize) -> Vec<u8> {
    let len = 16 + (round % 7) * 40;
    let mut bytes = Vec::with_capacity(len * 4);
    for i in 0..len {
        let v = if i % 5 == 0 {
            rng.next_u64() as u32
        } else {
            rng.coord().to_bits()
        };
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    bytes
}

/// Every public path: name and a function evaluating a whole slice of points.
pub struct Path {
    pub name: &'static str,
    pub eval: fn(usize, &[Point]) -> Vec<f32>,
}

fn scalar_with(dim: usize, pts: &[Point], f: [fn(&[f32]) -> f32; 4]) -> Vec<f32> {
    pts.iter().map(|p| f[dim - 1](&p[..dim])).collect()
}

/// Packs the points into `W`-lane vectors; the partial last vector is padded with points
/// from the start of the slice (so padding lanes compute real, different values).
fn lanes_with<const W: usize, V: Copy>(
    dim: usize,
    pts: &[Point],
    mk: fn([f32; W]) -> V,
    out: fn(V) -> [f32; W],
    f: [fn(&[V]) -> V; 4],
) -> Vec<f32> {
    let mut res = Vec::with_capacity(pts.len());
    for start in (0..pts.len()).step_by(W) {
        let mut coords = [[0f32; W]; 4];
        for lane in 0..W {
            let p = pts[(start + lane) % pts.len()];
            for k in 0..4 {
                coords[k][lane] = p[k];
            }
        }
        let v: Vec<V> = coords[..dim].iter().map(|c| mk(*c)).collect();
        let r = out(f[dim - 1](&v));
        let take = (pts.len() - start).min(W);
        res.extend_from_slice(&r[..take]);
    }
    res
}

macro_rules! scalar_path {
    ($name:literal, $m:path) => {{
        use $m as m;
        fn eval(dim: usize, pts: &[Point]) -> Vec<f32> {
            scalar_with(
                dim,
                pts,
                [
                    |p| m::noise1(p[0]),
                    |p| m::noise2(p[0], p[1]),
                    |p| m::noise3(p[0], p[1], p[2]),
                    |p| m::noise4(p[0], p[1], p[2], p[3]),
                ],
            )
        }
        Path { name: $name, eval }
    }};
}

macro_rules! lane_path {
    ($name:literal, $m:path, $V:ty, $W:literal, $n1:ident, $n2:ident, $n3:ident, $n4:ident) => {{
        use $m as m;
        fn eval(dim: usize, pts: &[Point]) -> Vec<f32> {
            lanes_with::<$W, $V>(
                dim,
                pts,
                <$V as From<[f32; $W]>>::from,
                <$V>::to_array,
                [
                    |v| m::$n1(v[0]),
                    |v| m::$n2(v[0], v[1]),
                    |v| m::$n3(v[0], v[1], v[2]),
                    |v| m::$n4(v[0], v[1], v[2], v[3]),
                ],
            )
        }
        Path { name: $name, eval }
    }};
}

/// All paths of the crate. The first is the scalar reference.
pub fn paths() -> Vec<Path> {
    vec![
        scalar_path!("reference (top-level scalar)", mnoise),
        scalar_path!("compute scalar", mnoise::compute),
        scalar_path!("table scalar", mnoise::table),
        lane_path!(
            "top-level x4",
            mnoise,
            f32x4,
            4,
            noise1_x4,
            noise2_x4,
            noise3_x4,
            noise4_x4
        ),
        lane_path!(
            "top-level x8",
            mnoise,
            f32x8,
            8,
            noise1_x8,
            noise2_x8,
            noise3_x8,
            noise4_x8
        ),
        lane_path!(
            "compute x4",
            mnoise::compute,
            f32x4,
            4,
            noise1_x4,
            noise2_x4,
            noise3_x4,
            noise4_x4
        ),
        lane_path!(
            "compute x8",
            mnoise::compute,
            f32x8,
            8,
            noise1_x8,
            noise2_x8,
            noise3_x8,
            noise4_x8
        ),
        lane_path!(
            "table x4",
            mnoise::table,
            f32x4,
            4,
            noise1_x4,
            noise2_x4,
            noise3_x4,
            noise4_x4
        ),
        lane_path!(
            "table x8",
            mnoise::table,
            f32x8,
            8,
            noise1_x8,
            noise2_x8,
            noise3_x8,
            noise4_x8
        ),
    ]
}

/// Bit-pattern equality where any NaN equals any NaN.
pub fn same_bits(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

pub fn fmt_point(dim: usize, p: &Point) -> String {
    p[..dim]
        .iter()
        .map(|c| format!("{c:e} ({:08x})", c.to_bits()))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Asserts that every path gives `expect[i]` (bitwise, NaN == NaN) at `pts[i]`.
pub fn assert_all_paths(dim: usize, pts: &[Point], expect: &[f32], what: &str) {
    for path in paths() {
        let got = (path.eval)(dim, pts);
        assert_eq!(got.len(), pts.len());
        for (i, (&g, &e)) in got.iter().zip(expect).enumerate() {
            assert!(
                same_bits(g, e),
                "{what}: {} noise{dim}({}) = {g:e} ({:08x}), expected {e:e} ({:08x})",
                path.name,
                fmt_point(dim, &pts[i]),
                g.to_bits(),
                e.to_bits()
            );
        }
    }
}

/// One conformance case.
pub struct Case {
    pub point: Point,
    pub expect: f32,
}

/// Reads `tests/data/noise{dim}.txt`: `dim` hex input bit patterns, then the output bits
/// or `nan`, per line; `#` starts a comment line.
pub fn conformance(dim: usize) -> Vec<Case> {
    read_cases(&format!("noise{dim}.txt"), 0, dim, 1)
        .into_iter()
        .map(|c| Case {
            point: c.point,
            expect: c.expect[0],
        })
        .collect()
}

/// One line of a conformance file: leading integers (hex), the point, the expected bits.
pub struct Line {
    pub lead: Vec<u32>,
    pub point: Point,
    pub expect: Vec<f32>,
}

/// Reads `tests/data/{name}`: per line `lead` hex integers (a seed), `dim` hex input bit
/// patterns, then `outs` expected output bit patterns (hex or `nan`); `#` starts a comment
/// line.
pub fn read_cases(name: &str, lead: usize, dim: usize, outs: usize) -> Vec<Line> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut cases = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(fields.len(), lead + dim + outs, "{path}:{}: {line}", n + 1);
        let bits = |s: &str| {
            u32::from_str_radix(s, 16).unwrap_or_else(|e| panic!("{path}:{}: {s}: {e}", n + 1))
        };
        let mut point = [0f32; 4];
        for k in 0..dim {
            point[k] = f32::from_bits(bits(fields[lead + k]));
        }
        let expect = fields[lead + dim..]
            .iter()
            .map(|&f| {
                if f == "nan" {
                    f32::NAN
                } else {
                    f32::from_bits(bits(f))
                }
            })
            .collect();
        cases.push(Line {
            lead: fields[..lead].iter().map(|&f| bits(f)).collect(),
            point,
            expect,
        });
    }
    assert!(cases.len() >= 100, "{path}: only {} cases", cases.len());
    cases
}

/// Coordinates where paths are most likely to disagree.
pub fn edge_values() -> Vec<f32> {
    let mut v = vec![
        0.0,
        -0.0,
        f32::from_bits(1),
        -f32::from_bits(1),
        f32::MIN_POSITIVE,
        -f32::MIN_POSITIVE,
        f32::from_bits(0x007f_ffff),
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
        -f32::NAN,
        f32::from_bits(0x7fc0_1234),
        f32::MAX,
        f32::MIN,
        1e30,
        -1e30,
        0.5,
        -0.5,
        60.5,
        61.0,
        -61.0,
        122.0,
        1e-45,
        -1e-45,
        1e-30,
        -1e-30,
    ];
    for e in [23, 24, 31] {
        let b = 2f32.powi(e);
        for x in [b, -b] {
            v.extend([x, next_up(x), next_down(x)]);
        }
    }
    for k in [
        -3.0f32, -2.0, -1.0, 1.0, 2.0, 3.0, 7.0, 60.0, 1000.0, -1000.0, 65536.0,
    ] {
        v.extend([k, next_up(k), next_down(k)]);
    }
    v
}

pub fn next_up(x: f32) -> f32 {
    if x.is_nan() || x == f32::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f32::from_bits(1);
    }
    let b = x.to_bits();
    f32::from_bits(if x > 0.0 { b + 1 } else { b - 1 })
}

pub fn next_down(x: f32) -> f32 {
    -next_up(-x)
}

/// A fixed-seed SplitMix64 generator.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A coordinate from a mix of distributions: arbitrary bit patterns, small values,
    /// values near lattice planes, and moderately large values.
    pub fn coord(&mut self) -> f32 {
        let r = self.next_u64();
        let u = (r >> 32) as u32;
        match r & 7 {
            0 => f32::from_bits(u),
            1 | 2 => (u as f32 / 4_294_967_296.0 - 0.5) * 256.0,
            3 => {
                let k = ((u >> 8) % 400) as f32 - 200.0;
                let eps = [0.0, 1e-7, -1e-7, 1e-4, -1e-4, 0.5][(u & 0xff) as usize % 6];
                k + eps
            }
            4 => (u as f32 / 4_294_967_296.0 - 0.5) * 2.0e5,
            5 => ((u as i32) as f32) * 1e-3,
            _ => (u as f32 / 4_294_967_296.0 - 0.5) * 16.0,
        }
    }

    pub fn point(&mut self) -> Point {
        [self.coord(), self.coord(), self.coord(), self.coord()]
    }
}

/// An independent implementation of SPEC.md, written straight from its text with integer
/// arithmetic for the hash: the oracle for points outside the conformance data.
pub mod reference {
    fn p(v: i64) -> i64 {
        (v * v).rem_euclid(61)
    }

    fn index(c: f32) -> i64 {
        if c.is_nan() {
            return 0;
        }
        let c = c.clamp(-16_777_216.0, 16_777_216.0);
        (c.floor() as i64).rem_euclid(61)
    }

    fn fade(f: f32) -> f32 {
        ((f * f) * f) * ((f * ((f * 6.0) - 15.0)) + 10.0)
    }

    fn lerp(t: f32, a: f32, b: f32) -> f32 {
        a + t * (b - a)
    }

    /// Noise of dimension `p.len()` (1 to 4).
    pub fn noise(pt: &[f32]) -> f32 {
        noise_seeded(0, pt)
    }

    /// lowbias32, written out from SPEC.md section 6 in 64-bit arithmetic.
    pub fn mix32(s: u32) -> u32 {
        let mut s = u64::from(s);
        s ^= s >> 16;
        s = (s * 0x7feb_352d) & 0xFFFF_FFFF;
        s ^= s >> 15;
        s = (s * 0x846c_a68b) & 0xFFFF_FFFF;
        s ^= s >> 16;
        s as u32
    }

    /// Seeded noise of dimension `p.len()`: every lattice index shifted by the seed's
    /// offset `(mix32(seed) / 61^k) mod 61` on axis `k` before hashing.
    pub fn noise_seeded(seed: u32, pt: &[f32]) -> f32 {
        noise_d_seeded(seed, pt).0
    }

    /// Seeded noise and its gradient (SPEC section 5): every corner carries its value and
    /// its gradient components (+-1); each interpolation along axis `a` with weight `t`
    /// computes `diff = vB - vA`, `v = vA + t*diff`, `G_k = GA_k + t*(GB_k - GA_k)`, then
    /// `G_a += ds_a*diff`, with `ds = ((f*f1)*(f*f1))*30`.
    pub fn noise_d_seeded(seed: u32, pt: &[f32]) -> (f32, Vec<f32>) {
        let n = pt.len();
        let m = i64::from(mix32(seed));
        let f: Vec<f32> = pt.iter().map(|&c| c - c.floor()).collect();
        let idx: Vec<i64> = pt
            .iter()
            .enumerate()
            .map(|(k, &c)| (index(c) + (m / 61i64.pow(k as u32)) % 61) % 61)
            .collect();
        // Corner values in the order x fastest.
        let mut vals: Vec<(f32, Vec<f32>)> = (0..1usize << n)
            .map(|corner| {
                let off = |k: usize| ((corner >> k) & 1) as i64;
                // H = P(x + P(y + P(z + P(w)))), innermost = last axis.
                let mut h = 0;
                for k in (0..n).rev() {
                    h = p(idx[k] + off(k) + h);
                }
                let mut sum = 0.0f32;
                let mut grad = Vec::new();
                for k in 0..n {
                    let d = if off(k) == 0 { f[k] } else { f[k] - 1.0 };
                    let (d, g) = if (h >> k) & 1 == 0 {
                        (d, 1.0)
                    } else {
                        (-d, -1.0)
                    };
                    sum = if k == 0 { d } else { sum + d };
                    grad.push(g);
                }
                (sum, grad)
            })
            .collect();
        for a in 0..n {
            let s = fade(f[a]);
            let f1 = f[a] - 1.0;
            let ds = ((f[a] * f1) * (f[a] * f1)) * 30.0;
            vals = vals
                .chunks(2)
                .map(|c| {
                    let ((va, ga), (vb, gb)) = (&c[0], &c[1]);
                    let diff = vb - va;
                    let mut g: Vec<f32> = ga.iter().zip(gb).map(|(&x, &y)| lerp(s, x, y)).collect();
                    g[a] += ds * diff;
                    (va + s * diff, g)
                })
                .collect();
        }
        vals.swap_remove(0)
    }
}
