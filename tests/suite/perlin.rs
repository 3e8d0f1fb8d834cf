#![allow(clippy::approx_constant)] // 3.14 is the reference's own test point
//! The comparison noises against their published reference implementations.

use mnoise::perlin::{Original, corner, improved};

fn data(name: &str) -> Vec<Vec<String>> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{path}: {e}"))
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(String::from).collect())
        .collect()
}

/// Values printed by Perlin's Java `ImprovedNoise` (raw bits of the double).
#[test]
fn improved_matches_the_java_reference() {
    let rows = data("perlin_improved.txt");
    assert!(rows.len() >= 40);
    for r in rows {
        let p: Vec<f64> = r[..3].iter().map(|s| s.parse().unwrap()).collect();
        let want = u64::from_str_radix(&r[4], 16).unwrap();
        let got = improved::noise3(p[0], p[1], p[2]);
        assert_eq!(
            got.to_bits(),
            want,
            "noise3({p:?}) = {got}, Java printed {}",
            r[3]
        );
    }
    assert_eq!(improved::noise3(3.14, 42.0, 7.0), 0.13691995878400012);
    assert!(improved::noise3(f64::NAN, 0.0, 0.0).is_nan());
}

/// Values printed by Perlin's original C code with glibc's `random()`.
#[test]
fn original_matches_the_c_reference_on_glibc() {
    let o = Original::new();
    let rows = data("perlin_original_glibc.txt");
    let mut checked = 0;
    for r in rows {
        match r[0].as_str() {
            "noise3" => {
                let p: Vec<f32> = r[1..4].iter().map(|s| s.parse().unwrap()).collect();
                let want = u32::from_str_radix(&r[5], 16).unwrap();
                let got = o.noise3(p[0], p[1], p[2]);
                assert_eq!(
                    got.to_bits(),
                    want,
                    "noise3({p:?}) = {got}, C printed {}",
                    r[4]
                );
            }
            "noise2" => {
                let got = o.noise2(r[1].parse().unwrap(), r[2].parse().unwrap());
                assert_eq!(got, r[3].parse::<f32>().unwrap(), "noise2 {r:?}");
            }
            "noise1" => {
                let got = o.noise1(r[1].parse().unwrap());
                assert_eq!(f64::from(got), r[2].parse::<f64>().unwrap(), "noise1 {r:?}");
            }
            other => panic!("unknown row {other}"),
        }
        checked += 1;
    }
    assert!(checked >= 17);
}

/// Corner gradients with Perlin's hash: zero at lattice points, bounded, period 256, and
/// the slice z = 0 of 3D is the 2D noise only where the hash allows (it does not chain
/// through P(0) = 0), so only the basic properties are checked.
#[test]
fn corner_with_perlin_hash_basics() {
    for i in 0..2000 {
        let (x, y, z) = (
            i as f32 / 64.0 - 100.0,
            i as f32 / 32.0,
            (i % 97) as f32 * 0.61,
        );
        let v2 = corner::noise2(x, y);
        let v3 = corner::noise3(x, y, z);
        assert!(v2.abs() <= 1.0 && v3.abs() <= 1.5, "{x} {y} {z}: {v2} {v3}");
        assert_eq!(
            corner::noise2(x + 256.0, y).to_bits(),
            corner::noise2(x, y).to_bits()
        );
    }
    assert_eq!(corner::noise3(3.0, -4.0, 5.0), 0.0);
    assert_eq!(corner::noise2(3.0, -4.0), 0.0);
}
