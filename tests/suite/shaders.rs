//! The shaders (`mnoise::shaders`) against an independent, straight-line evaluation of the
//! formulas docs/SPEC.md section 9 documents (written from that text, not from
//! `src/shaders.rs`: no `Fractal`, only `noise3` and `libm`), bit for bit, on random points
//! and edge values; and their stated ranges and NaN behaviour.

// The two comparisons of section 8, in order, as the text writes them (not `clamp`).
#![allow(clippy::manual_clamp)]

use mnoise::{noise3, shaders};

/// Section 9's turbulence: 4 octaves of `|noise3|` at frequencies 1, 2, 4, 8 with
/// amplitudes 1, 0.5, 0.25, 0.125, summed in order from +0, times `1 / (1.5 * 1.875)`,
/// clamped by `1 < r` then `r < 0`.
fn turbulence(x: f32, y: f32, z: f32) -> f32 {
    let mut sum = 0.0f32;
    let mut total = 0.0f32;
    for (freq, amp) in [(1.0f32, 1.0f32), (2.0, 0.5), (4.0, 0.25), (8.0, 0.125)] {
        let n = noise3(x * freq, y * freq, z * freq);
        sum += amp * n.abs();
        total += amp;
    }
    assert_eq!(total, 1.875);
    let norm = 1.0 / (1.5f32 * total);
    let mut r = sum * norm;
    if 1.0 < r {
        r = 1.0;
    }
    if r < 0.0 {
        r = 0.0;
    }
    r
}

fn mix(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    [0, 1, 2].map(|j| a[j] + t * (b[j] - a[j]))
}

fn clamp01(v: f32) -> f32 {
    if v.is_nan() {
        v
    } else if v > 1.0 {
        1.0
    } else if v >= 0.0 {
        v
    } else {
        0.0
    }
}

fn marble(x: f32, y: f32, z: f32) -> [f32; 3] {
    let t = turbulence(x, y, z);
    let s = 0.5 + (0.5 * libm::sinf((3.0 * x) + (12.0 * t)));
    let s = 1.0 - (((1.0 - s) * (1.0 - s)) * (1.0 - s));
    mix([0.16, 0.14, 0.22], [0.94, 0.92, 0.88], s).map(clamp01)
}

fn wood(x: f32, y: f32, z: f32) -> [f32; 3] {
    let r = libm::sqrtf((x * x) + (y * y));
    let g = (8.0 * r) + (2.0 * noise3(x * 2.0, y * 2.0, z * 0.5));
    let ring = g - libm::floorf(g);
    let t = ((ring * ring) * ring) * ring;
    mix([0.87, 0.66, 0.42], [0.52, 0.30, 0.14], t).map(clamp01)
}

fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// Edge coordinates: zeros, tiny and huge magnitudes, integers, non-finite values.
const EDGES: [f32; 22] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    -0.5,
    1e-45,
    -1e-45,
    1e-30,
    -1e-7,
    61.0,
    -61.0,
    4096.5,
    16_777_216.0,
    -16_777_217.0,
    1e19,
    3e38,
    f32::MAX,
    f32::MIN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
];

/// Random points in several ranges, then every combination of three edge values.
fn points() -> Vec<[f32; 3]> {
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    };
    let mut v = Vec::new();
    for scale in [1.0f32, 4.0, 100.0, 1e4, 1e7] {
        for _ in 0..4000 {
            v.push([next() * scale, next() * scale, next() * scale]);
        }
    }
    for a in EDGES {
        for b in EDGES {
            for c in EDGES {
                v.push([a, b, c]);
            }
        }
    }
    v
}

#[test]
fn shaders_match_the_documented_formulas() {
    let pts = points();
    for &[x, y, z] in &pts {
        let n = shaders::noise(x, y, z);
        assert!(same(n, noise3(x, y, z)), "noise({x:e}, {y:e}, {z:e})");
        let (t, tr) = (shaders::turbulence(x, y, z), turbulence(x, y, z));
        assert!(
            same(t, tr),
            "turbulence({x:e}, {y:e}, {z:e}) = {t:e}, want {tr:e}"
        );
        for (name, got, want) in [
            ("marble", shaders::marble(x, y, z), marble(x, y, z)),
            ("wood", shaders::wood(x, y, z), wood(x, y, z)),
        ] {
            for j in 0..3 {
                assert!(
                    same(got[j], want[j]),
                    "{name}({x:e}, {y:e}, {z:e})[{j}] = {:e}, want {:e}",
                    got[j],
                    want[j]
                );
            }
        }
    }
}

#[test]
fn ranges_and_nan() {
    let mut nan_seen = [0usize; 2];
    for &[x, y, z] in &points() {
        let finite = x.is_finite() && y.is_finite() && z.is_finite();
        let n = shaders::noise(x, y, z);
        assert!(n.is_nan() || (-1.5..=1.5).contains(&n), "noise = {n}");
        assert_eq!(n.is_nan(), !finite, "noise({x:e}, {y:e}, {z:e}) = {n}");
        let t = shaders::turbulence(x, y, z);
        assert!(t.is_nan() || (0.0..=1.0).contains(&t), "turbulence = {t}");
        // NaN exactly for non-finite input or an octave coordinate that overflows (x * 8).
        let overflow = [x, y, z].iter().any(|c| !(c * 8.0).is_finite());
        assert_eq!(
            t.is_nan(),
            overflow,
            "turbulence({x:e}, {y:e}, {z:e}) = {t}"
        );
        let m = shaders::marble(x, y, z);
        let w = shaders::wood(x, y, z);
        for (k, (c, why)) in [
            (m, t.is_nan()),
            (w, {
                let rr = x * x + y * y;
                !finite || !rr.is_finite()
            }),
        ]
        .into_iter()
        .enumerate()
        {
            if c.iter().any(|v| v.is_nan()) {
                assert!(c.iter().all(|v| v.is_nan()), "partly NaN colour {c:?}");
                nan_seen[k] += 1;
            } else {
                assert!(c.iter().all(|v| (0.0..=1.0).contains(v)), "colour {c:?}");
            }
            assert_eq!(
                c[0].is_nan(),
                why,
                "shader {k} at ({x:e}, {y:e}, {z:e}): {c:?}"
            );
        }
    }
    // The edge values include NaN and overflowing coordinates: both NaN cases occurred.
    assert!(nan_seen[0] > 0 && nan_seen[1] > 0, "{nan_seen:?}");
}
