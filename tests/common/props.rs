//! Property checks shared by the fuzz targets (`fuzz/`, nightly, coverage-guided) and the
//! stable property test (`tests/suite/props.rs`, a fixed pseudo-random stream): every path gives
//! the reference's bits (NaN == NaN), lower dimensions are slices, the bound holds, and the
//! fills equal per-point evaluation at random lengths and tile splits.
#![allow(dead_code)]

use mnoise::wide::{f32x4, f32x8};
use mnoise::{Grid, HashSource, Lanes, ModifiedNoise};

fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// Reads `f32`s from the bytes, 4 at a time, cycling (zeros if there are none).
pub struct Floats<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Floats<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Floats { data, at: 0 }
    }

    pub fn next_u32(&mut self) -> u32 {
        if self.data.len() < 4 {
            return 0;
        }
        if self.at + 4 > self.data.len() {
            self.at = 0;
        }
        let b = &self.data[self.at..self.at + 4];
        self.at += 4;
        u32::from_le_bytes([b[0], b[1], b[2], b[3]])
    }

    pub fn next_f32(&mut self) -> f32 {
        f32::from_bits(self.next_u32())
    }
}

macro_rules! dims {
    ($dim:literal, $s:ident, $x4:ident, $x8:ident, [$($k:literal),+]) => {{
        fn run(p: &[[f32; 4]; 8]) {
            use mnoise::{compute, table};
            let scalar = |i: usize| mnoise::$s($(p[i][$k]),+);
            let r: [f32; 8] = std::array::from_fn(scalar);
            let lane4 = |h: usize| -> [f32x4; 4] {
                std::array::from_fn(|k| f32x4::from(std::array::from_fn(|i| p[4 * h + i][k])))
            };
            let lane8: [f32x8; 4] = std::array::from_fn(|k| f32x8::from(std::array::from_fn(|i| p[i][k])));
            let mut got: Vec<(&str, [f32; 8])> = Vec::new();
            got.push(("table scalar", std::array::from_fn(|i| table::$s($(p[i][$k]),+))));
            let (a, b) = (lane4(0), lane4(1));
            for (name, f) in [
                ("compute x4", compute::$x4 as fn($(replace!($k, f32x4)),+) -> f32x4),
                ("table x4", table::$x4),
                ("top-level x4", mnoise::$x4),
            ] {
                let (lo, hi) = (f($(a[$k]),+).to_array(), f($(b[$k]),+).to_array());
                got.push((name, std::array::from_fn(|i| if i < 4 { lo[i] } else { hi[i - 4] })));
            }
            for (name, f) in [
                ("compute x8", compute::$x8 as fn($(replace!($k, f32x8)),+) -> f32x8),
                ("table x8", table::$x8),
                ("top-level x8", mnoise::$x8),
            ] {
                got.push((name, f($(lane8[$k]),+).to_array()));
            }
            for (name, g) in got {
                for i in 0..8 {
                    assert!(same(g[i], r[i]), "{name} noise{}({:?}) = {:e}, reference {:e}", $dim, &p[i][..$dim], g[i], r[i]);
                }
            }
            for i in 0..8 {
                let c = &p[i][..$dim];
                if c.iter().all(|v| v.is_finite()) {
                    assert!(r[i].abs() <= $dim as f32 / 2.0, "|noise{}({c:?})| = {}", $dim, r[i]);
                } else {
                    assert!(r[i].is_nan(), "noise{}({c:?}) = {}, not NaN", $dim, r[i]);
                }
                // The slice identities: this point with zeros appended, in every higher
                // dimension, equals it as a value.
                let q = |k: usize| if k < $dim { p[i][k] } else { 0.0 };
                let up = [
                    mnoise::noise1(q(0)),
                    mnoise::noise2(q(0), q(1)),
                    mnoise::noise3(q(0), q(1), q(2)),
                    mnoise::noise4(q(0), q(1), q(2), q(3)),
                ];
                for (d, u) in up.iter().enumerate().skip($dim - 1) {
                    assert!(
                        (u.is_nan() && r[i].is_nan()) || *u == r[i],
                        "noise{}({c:?}) = {} but noise{} with zeros = {u}", $dim, r[i], d + 1
                    );
                }
            }
        }
        run
    }};
}

macro_rules! replace {
    ($_k:literal, $t:ty) => {
        $t
    };
}

/// Checks eight points of dimension `dim` (coordinates past `dim` are ignored).
pub fn check_points(dim: usize, p: &[[f32; 4]; 8]) {
    match dim {
        1 => dims!(1, noise1, noise1_x4, noise1_x8, [0])(p),
        2 => dims!(2, noise2, noise2_x4, noise2_x8, [0, 1])(p),
        3 => dims!(3, noise3, noise3_x4, noise3_x8, [0, 1, 2])(p),
        _ => dims!(4, noise4, noise4_x4, noise4_x8, [0, 1, 2, 3])(p),
    }
}

/// The fuzz entry for one dimension: eight points from the bytes.
pub fn fuzz_points(dim: usize, data: &[u8]) {
    let mut f = Floats::new(data);
    let p: [[f32; 4]; 8] = std::array::from_fn(|_| std::array::from_fn(|_| f.next_f32()));
    check_points(dim, &p);
    check_seeded(dim, f.next_u32(), &p);
}

/// `ModifiedNoise` of dimension `dim` at `p` on any lanes.
pub fn seeded<L: Lanes>(n: &ModifiedNoise, dim: usize, p: &[L]) -> L {
    match dim {
        1 => n.noise1(p[0]),
        2 => n.noise2(p[0], p[1]),
        3 => n.noise3(p[0], p[1], p[2]),
        _ => n.noise4(p[0], p[1], p[2], p[3]),
    }
}

/// `ModifiedNoise`'s value and gradient of dimension `dim` at `p` on any lanes.
pub fn seeded_d<L: Lanes>(n: &ModifiedNoise, dim: usize, p: &[L]) -> (L, Vec<L>) {
    match dim {
        1 => {
            let (v, g) = n.noise1_d(p[0]);
            (v, g.to_vec())
        }
        2 => {
            let (v, g) = n.noise2_d(p[0], p[1]);
            (v, g.to_vec())
        }
        3 => {
            let (v, g) = n.noise3_d(p[0], p[1], p[2]);
            (v, g.to_vec())
        }
        _ => {
            let (v, g) = n.noise4_d(p[0], p[1], p[2], p[3]);
            (v, g.to_vec())
        }
    }
}

/// Seed `seed` on eight points: every hash source on 1, 4 and 8 lanes gives the bits of the
/// seeded scalar noise (itself checked against the seeded conformance vectors), and a
/// seed is a whole-cell translation (the value at `p` equals the unseeded value at
/// `p + offsets` where those sums are exact: the points rounded to 1/64 in `[-1024, 1024)`).
pub fn check_seeded(dim: usize, seed: u32, p: &[[f32; 4]; 8]) {
    let n = ModifiedNoise::new(seed);
    let r: [f32; 8] = std::array::from_fn(|i| seeded(&n, dim, &p[i][..dim]));
    for h in [HashSource::Compute, HashSource::Table] {
        let m = n.with_hash(h);
        let x8: Vec<f32x8> = (0..dim)
            .map(|k| f32x8::from(std::array::from_fn(|i| p[i][k])))
            .collect();
        let v8 = seeded(&m, dim, &x8).to_array();
        for i in 0..8 {
            let x4: Vec<f32x4> = (0..dim)
                .map(|k| f32x4::from(std::array::from_fn(|j| p[(i + j) % 8][k])))
                .collect();
            let v4 = seeded(&m, dim, &x4).to_array()[0];
            let v1 = seeded(&m, dim, &p[i][..dim]);
            for (name, v) in [("scalar", v1), ("x4", v4), ("x8", v8[i])] {
                assert!(
                    same(v, r[i]),
                    "seed {seed:#x} {h:?} {name} noise{dim}({:?}) = {v:e}, scalar {:e}",
                    &p[i][..dim],
                    r[i]
                );
            }
            // The derivative paths: the value is the noise's, the gradient the same on
            // every width (and NaN everywhere for non-finite input).
            let (d1, g1) = seeded_d(&m, dim, &p[i][..dim]);
            let (d4, g4) = seeded_d(&m, dim, &x4);
            let (d8, g8) = seeded_d(&m, dim, &x8);
            assert!(
                same(d1, r[i]) && same(d4.to_array()[0], r[i]) && same(d8.to_array()[i], r[i]),
                "seed {seed:#x} {h:?} noise{dim}_d({:?}): value",
                &p[i][..dim]
            );
            for k in 0..dim {
                let (a, b, c) = (g1[k], g4[k].to_array()[0], g8[k].to_array()[i]);
                assert!(
                    same(a, b) && same(a, c),
                    "seed {seed:#x} {h:?} noise{dim}_d({:?}) d/d{k}: {a:e} {b:e} {c:e}",
                    &p[i][..dim]
                );
                if !p[i][..dim].iter().all(|v| v.is_finite()) {
                    assert!(a.is_nan(), "non-finite input, d/d{k} = {a}");
                }
            }
        }
    }
    let o = n.offsets();
    for q in p {
        let c: Vec<f32> = q[..dim]
            .iter()
            .map(|&v| {
                if v.is_finite() {
                    ((v * 64.0) as i32 % 65_536) as f32 / 64.0
                } else {
                    0.5
                }
            })
            .collect();
        let moved: Vec<f32> = c.iter().zip(o).map(|(&v, o)| v + o as f32).collect();
        let (a, b) = (seeded(&n, dim, &c), scalar(dim, &moved));
        assert!(
            same(a, b),
            "seed {seed:#x}: noise{dim}({c:?}) = {a:e}, unseeded at {moved:?} = {b:e}"
        );
    }
}

/// The scalar reference of dimension `dim` at `p` (its first `dim` coordinates).
pub fn scalar(dim: usize, p: &[f32]) -> f32 {
    match dim {
        1 => mnoise::noise1(p[0]),
        2 => mnoise::noise2(p[0], p[1]),
        3 => mnoise::noise3(p[0], p[1], p[2]),
        _ => mnoise::noise4(p[0], p[1], p[2], p[3]),
    }
}

/// A `Fractal`'s per-point paths of dimension `dim`, by lane type.
pub mod fractal {
    use mnoise::Fractal;
    use mnoise::wide::{f32x4, f32x8};

    pub fn scalar(f: &Fractal, dim: usize, p: &[f32]) -> f32 {
        match dim {
            1 => f.eval1(p[0]),
            2 => f.eval2(p[0], p[1]),
            3 => f.eval3(p[0], p[1], p[2]),
            _ => f.eval4(p[0], p[1], p[2], p[3]),
        }
    }

    pub fn lanes4(f: &Fractal, dim: usize, p: &[f32x4]) -> f32x4 {
        match dim {
            1 => f.eval1_x4(p[0]),
            2 => f.eval2_x4(p[0], p[1]),
            3 => f.eval3_x4(p[0], p[1], p[2]),
            _ => f.eval4_x4(p[0], p[1], p[2], p[3]),
        }
    }

    pub fn lanes8(f: &Fractal, dim: usize, p: &[f32x8]) -> f32x8 {
        match dim {
            1 => f.eval1_x8(p[0]),
            2 => f.eval2_x8(p[0], p[1]),
            3 => f.eval3_x8(p[0], p[1], p[2]),
            _ => f.eval4_x8(p[0], p[1], p[2], p[3]),
        }
    }

    /// Value and gradient on any lanes.
    pub fn eval_d<L: mnoise::Lanes>(f: &Fractal, dim: usize, p: &[L]) -> (L, Vec<L>) {
        match dim {
            1 => {
                let (v, g) = f.eval1_d(p[0]);
                (v, g.to_vec())
            }
            2 => {
                let (v, g) = f.eval2_d(p[0], p[1]);
                (v, g.to_vec())
            }
            3 => {
                let (v, g) = f.eval3_d(p[0], p[1], p[2]);
                (v, g.to_vec())
            }
            _ => {
                let (v, g) = f.eval4_d(p[0], p[1], p[2], p[3]);
                (v, g.to_vec())
            }
        }
    }
}

/// The fills with the gradient, `fill1_d..fill4_d`, of `ModifiedNoise` and `Fractal`
/// (which share no trait of the crate's) by dimension.
pub trait FillD {
    /// `fill{dim}_d` at the points of `cols` (one slice per axis).
    fn fill_d(&self, cols: &[Vec<f32>], val: &mut [f32], g: &mut [Vec<f32>]);
}

macro_rules! fill_d {
    ($t:ty) => {
        impl FillD for $t {
            fn fill_d(&self, c: &[Vec<f32>], val: &mut [f32], g: &mut [Vec<f32>]) {
                let [g0, g1, g2, g3, ..] = g else {
                    unreachable!()
                };
                match c.len() {
                    1 => self.fill1_d(&c[0], val, [g0]),
                    2 => self.fill2_d(&c[0], &c[1], val, [g0, g1]),
                    3 => self.fill3_d(&c[0], &c[1], &c[2], val, [g0, g1, g2]),
                    _ => self.fill4_d(&c[0], &c[1], &c[2], &c[3], val, [g0, g1, g2, g3]),
                }
                .expect("equal lengths");
            }
        }
    };
}
fill_d!(ModifiedNoise);
fill_d!(mnoise::Fractal);

/// `f`'s fill with the gradient at the points of `cols` (of dimension `cols.len()`) against
/// `want(p) -> (value, gradient)` at each point, bit for bit (NaN equal to NaN); `what`
/// names the case in a failure.
pub fn check_fill_d(
    f: &impl FillD,
    cols: &[Vec<f32>],
    want: impl Fn(&[f32]) -> (f32, Vec<f32>),
    what: impl std::fmt::Display,
) {
    let (dim, len) = (cols.len(), cols[0].len());
    let mut val = vec![f32::NAN; len];
    let mut g = vec![vec![f32::NAN; len]; 4];
    f.fill_d(cols, &mut val, &mut g);
    for i in 0..len {
        let p: Vec<f32> = cols.iter().map(|c| c[i]).collect();
        let (v, d) = want(&p);
        assert!(same(val[i], v), "{what} fill{dim}_d [{i}] value at {p:?}");
        for k in 0..dim {
            assert!(
                same(g[k][i], d[k]),
                "{what} fill{dim}_d [{i}] d/d{k} at {p:?}"
            );
        }
    }
}

/// The fuzz entry for the fills: a batch of a random length, and a random grid filled
/// whole and as tiles, against per-point scalar evaluation.
pub fn fuzz_fills(data: &[u8]) {
    let mut f = Floats::new(data);
    let ctl = f.next_u32();
    let dim = 1 + (ctl & 3) as usize;
    let hash = if ctl & 4 == 0 {
        HashSource::Compute
    } else {
        HashSource::Table
    };
    // Half the runs seeded (through `ModifiedNoise`), half through the free functions.
    let seed = if ctl & (1 << 10) == 0 {
        0
    } else {
        f.next_u32()
    };
    let n = ModifiedNoise::new(seed).with_hash(hash);
    // Batch.
    let len = ((ctl >> 3) & 127) as usize;
    let cols: Vec<Vec<f32>> = (0..dim)
        .map(|_| (0..len).map(|_| f.next_f32()).collect())
        .collect();
    let mut out = vec![0.0; len];
    match (dim, seed) {
        (1, 0) => mnoise::fill1_with(hash, &cols[0], &mut out),
        (2, 0) => mnoise::fill2_with(hash, &cols[0], &cols[1], &mut out),
        (3, 0) => mnoise::fill3_with(hash, &cols[0], &cols[1], &cols[2], &mut out),
        (_, 0) => mnoise::fill4_with(hash, &cols[0], &cols[1], &cols[2], &cols[3], &mut out),
        (1, _) => n.fill1(&cols[0], &mut out),
        (2, _) => n.fill2(&cols[0], &cols[1], &mut out),
        (3, _) => n.fill3(&cols[0], &cols[1], &cols[2], &mut out),
        _ => n.fill4(&cols[0], &cols[1], &cols[2], &cols[3], &mut out),
    }
    .expect("equal lengths");
    for i in 0..len {
        let p: Vec<f32> = cols.iter().map(|c| c[i]).collect();
        assert!(
            same(out[i], seeded(&n, dim, &p)),
            "fill{dim} seed {seed:#x} [{i}] at {p:?}"
        );
    }
    // The fill with derivatives, against the scalar `noiseN_d`.
    check_fill_d(
        &n,
        &cols,
        |p| seeded_d(&n, dim, p),
        format_args!("seed {seed:#x}"),
    );
    // Grid: small sizes, arbitrary origin and step, split into tiles at random offsets.
    let mut size = [1usize; 4];
    let mut origin = [0f32; 4];
    let mut step = [0f32; 4];
    let mut start = [0i32; 4];
    let mut split = [0usize; 4];
    for k in 0..dim {
        let c = f.next_u32();
        size[k] = 1 + (c % [90, 24, 8, 5][dim - 1]) as usize;
        split[k] = ((c >> 8) as usize) % size[k];
        start[k] = ((c >> 16) as i32 & 0x3FF) - 512;
        origin[k] = f.next_f32();
        step[k] = f.next_f32();
    }
    macro_rules! grid {
        ($n:literal, $fill:ident, $method:ident) => {{
            let fill = |g: &Grid<$n>, out: &mut [f32]| {
                if seed == 0 {
                    mnoise::$fill(hash, g, out)
                } else {
                    n.$method(g, out)
                }
            };
            let sz: [usize; $n] = size[..$n].try_into().unwrap();
            let g = Grid::<$n>::new(sz)
                .with_step(step[..$n].try_into().unwrap())
                .with_origin(origin[..$n].try_into().unwrap())
                .tile(start[..$n].try_into().unwrap(), sz);
            let total = g.len().unwrap();
            let mut whole = vec![0.0; total];
            fill(&g, &mut whole).unwrap();
            for (i, v) in whole.iter().enumerate() {
                let mut r = i;
                let p: Vec<f32> = (0..$n)
                    .map(|k| {
                        let t = r % g.size[k];
                        r /= g.size[k];
                        g.coord(k, t)
                    })
                    .collect();
                assert!(
                    same(*v, seeded(&n, $n, &p)),
                    "fill_grid{} seed {seed:#x} sample {i} of {g:?}",
                    $n
                );
            }
            // Two tiles along every axis: [0, split) and [split, size).
            for corner in 0..1usize << $n {
                let mut off = [0i32; $n];
                let mut sz = [0usize; $n];
                for k in 0..$n {
                    let hi = (corner >> k) & 1 == 1;
                    off[k] = if hi { split[k] as i32 } else { 0 };
                    sz[k] = if hi { g.size[k] - split[k] } else { split[k] };
                }
                let t = g.tile(off, sz);
                let mut part = vec![0.0; t.len().unwrap()];
                fill(&t, &mut part).unwrap();
                for (i, v) in part.iter().enumerate() {
                    let mut r = i;
                    let mut j = 0;
                    let mut stride = 1;
                    for k in 0..$n {
                        j += (r % sz[k] + off[k] as usize) * stride;
                        r /= sz[k];
                        stride *= g.size[k];
                    }
                    assert!(
                        same(*v, whole[j]),
                        "tile {off:?} {sz:?} sample {i} of {g:?}"
                    );
                }
            }
        }};
    }
    match dim {
        1 => grid!(1, fill_grid1_with, fill_grid1),
        2 => grid!(2, fill_grid2_with, fill_grid2),
        3 => grid!(3, fill_grid3_with, fill_grid3),
        _ => grid!(4, fill_grid4_with, fill_grid4),
    }
}

/// The fuzz entry for the fractals: a `Fractal` of any kind, 0 to 7 octaves or more than
/// [`MAX_OCTAVES`](mnoise::MAX_OCTAVES), usual or arbitrary lacunarity and gain, seeded or
/// not, either hash source; its batch fills (values, and values with the gradient) at
/// lengths up to 127 or about the fractal fills' blocks (1024 and 2048 points), and a small
/// grid (values and gradient), against per-point `evalN` and `evalN_d`. It fills on the
/// dispatch path the caller set (the fuzz target picks one per input).
pub fn fuzz_fractals(data: &[u8]) {
    use mnoise::{Fractal, FractalKind};
    let mut f = Floats::new(data);
    let ctl = f.next_u32();
    let dim = 1 + (ctl & 3) as usize;
    let hash = if ctl & 4 == 0 {
        HashSource::Compute
    } else {
        HashSource::Table
    };
    let kinds = [
        FractalKind::Fbm,
        FractalKind::Turbulence,
        FractalKind::Ridged,
        FractalKind::DampedFbm,
    ];
    let kind = kinds[(ctl >> 3 & 3) as usize];
    // 0 to 7 octaves; one input in 16 past the most a fractal sums (40 count as 32).
    let many = ctl >> 5 & 15 == 15;
    let octaves = if many { 40 } else { ctl >> 5 & 7 };
    let seed = if ctl & (1 << 9) == 0 { 0 } else { f.next_u32() };
    let (lacunarity, gain) = if ctl & (1 << 10) == 0 {
        let k = (ctl >> 11 & 3) as usize;
        (
            [2.0, 1.9, mnoise::DEFAULT_LACUNARITY, 0.5][k],
            [0.5, 0.6, -0.7, 1.25][k],
        )
    } else {
        (f.next_f32(), f.next_f32())
    };
    let fr = Fractal::new(kind, octaves)
        .with_hash(hash)
        .with_seed(seed)
        .with_lacunarity(lacunarity)
        .with_gain(gain);
    let at = (ctl >> 15) as usize;
    let len = match ctl >> 13 & 3 {
        _ if many => at & 63,
        0 | 1 => at & 127,
        // About the first block boundary, and past the second.
        2 => 1024 - 64 + (at & 127),
        _ => 2048 - 64 + (at & 255),
    };
    let cols: Vec<Vec<f32>> = (0..dim)
        .map(|_| (0..len).map(|_| f.next_f32()).collect())
        .collect();
    let point = |i: usize| -> Vec<f32> { cols.iter().map(|c| c[i]).collect() };
    let mut out = vec![f32::NAN; len];
    match dim {
        1 => fr.fill1(&cols[0], &mut out),
        2 => fr.fill2(&cols[0], &cols[1], &mut out),
        3 => fr.fill3(&cols[0], &cols[1], &cols[2], &mut out),
        _ => fr.fill4(&cols[0], &cols[1], &cols[2], &cols[3], &mut out),
    }
    .expect("equal lengths");
    for (i, v) in out.iter().enumerate() {
        let p = point(i);
        assert!(
            same(*v, fractal::scalar(&fr, dim, &p)),
            "{fr:?} fill{dim} of {len} [{i}] at {p:?}"
        );
    }
    check_fill_d(
        &fr,
        &cols,
        |p| fractal::eval_d(&fr, dim, p),
        format_args!("{fr:?} of {len}"),
    );
    // A small grid at an arbitrary origin and step, values and gradient.
    let mut size = [1usize; 4];
    let mut origin = [0f32; 4];
    let mut step = [0f32; 4];
    let mut start = [0i32; 4];
    for k in 0..dim {
        let c = f.next_u32();
        size[k] = 1 + (c % [70, 16, 6, 4][dim - 1]) as usize;
        start[k] = ((c >> 16) as i32 & 0x3FF) - 512;
        origin[k] = f.next_f32();
        step[k] = f.next_f32();
    }
    macro_rules! grid {
        ($n:literal, $grid:ident, $grid_d:ident) => {{
            let sz: [usize; $n] = size[..$n].try_into().unwrap();
            let g = Grid::<$n>::new(sz)
                .with_step(step[..$n].try_into().unwrap())
                .with_origin(origin[..$n].try_into().unwrap())
                .tile(start[..$n].try_into().unwrap(), sz);
            let total = g.len().unwrap();
            let mut vals = vec![f32::NAN; total];
            fr.$grid(&g, &mut vals).unwrap();
            let mut dv = vec![f32::NAN; total];
            let mut dg = vec![vec![f32::NAN; total]; $n];
            let grads: [&mut [f32]; $n] = {
                let mut it = dg.iter_mut();
                std::array::from_fn(|_| it.next().unwrap().as_mut_slice())
            };
            fr.$grid_d(&g, &mut dv, grads).unwrap();
            for i in 0..total {
                let mut r = i;
                let p: Vec<f32> = (0..$n)
                    .map(|k| {
                        let t = r % g.size[k];
                        r /= g.size[k];
                        g.coord(k, t)
                    })
                    .collect();
                let (v, d) = fractal::eval_d(&fr, $n, &p);
                assert!(
                    same(vals[i], fractal::scalar(&fr, $n, &p)),
                    "{fr:?} fill_grid{} sample {i} of {g:?}",
                    $n
                );
                assert!(
                    same(dv[i], v),
                    "{fr:?} fill_grid{}_d sample {i} value of {g:?}",
                    $n
                );
                for k in 0..$n {
                    assert!(
                        same(dg[k][i], d[k]),
                        "{fr:?} fill_grid{}_d sample {i} d/d{k} of {g:?}",
                        $n
                    );
                }
            }
        }};
    }
    match dim {
        1 => grid!(1, fill_grid1, fill_grid1_d),
        2 => grid!(2, fill_grid2, fill_grid2_d),
        3 => grid!(3, fill_grid3, fill_grid3_d),
        _ => grid!(4, fill_grid4, fill_grid4_d),
    }
}

/// For the fuzz targets of the fills: the first byte of the input picks the dispatch path
/// (its low two bits: the build's own lanes, AVX2, AVX-512F/BW, AVX-512 VBMI, capped at what
/// this CPU has) and the VBMI path's vectors side by side (bit 2: two or four), and `check`
/// gets the rest. Sets process-wide state, so it is for the single-threaded fuzz targets,
/// not for the stable tests (`tests/dispatch.rs` runs every path there).
pub fn on_path(data: &[u8], check: fn(&[u8])) {
    use mnoise::Dispatch;
    let (path, rest) = data.split_first().map_or((0, data), |(&p, r)| (p, r));
    let paths = [
        Dispatch::Build,
        Dispatch::Avx2,
        Dispatch::Avx512,
        Dispatch::Avx512Vbmi,
    ];
    mnoise::limit_dispatch(paths[usize::from(path & 3)]);
    mnoise::set_avx512_vectors(if path & 4 == 0 { 2 } else { 4 });
    check(rest);
}
