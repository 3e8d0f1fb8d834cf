//! The `noise` crate's traits on `ModifiedNoise` (feature `noise`; `cargo test --features
//! noise --test noise_rs`): `get` is the crate's noise at the coordinates rounded to `f32`,
//! `Seedable` sets the seed, and noise-rs's fractals and map builders run over it.

mod common;
use common::Rng;
use mnoise::ModifiedNoise;
use noise::utils::{NoiseMapBuilder, PlaneMapBuilder};
use noise::{Fbm, MultiFractal, NoiseFn, Seedable};

#[test]
fn get_is_the_f32_noise() {
    let mut rng = Rng(0x401);
    for seed in [0u32, 1, 99, u32::MAX] {
        let n = ModifiedNoise::new(seed);
        for _ in 0..2000 {
            let p: [f64; 4] = std::array::from_fn(|_| f64::from(rng.coord()) + 1e-9);
            let q = p.map(|c| c as f32);
            let same = |a: f64, b: f32| (a.is_nan() && b.is_nan()) || a == f64::from(b);
            assert!(same(n.get([p[0], p[1]]), n.noise2(q[0], q[1])));
            assert!(same(n.get([p[0], p[1], p[2]]), n.noise3(q[0], q[1], q[2])));
            assert!(same(
                n.get([p[0], p[1], p[2], p[3]]),
                n.noise4(q[0], q[1], q[2], q[3])
            ));
        }
    }
    assert!(ModifiedNoise::default().get([f64::NAN, 0.5]).is_nan());
}

#[test]
fn seedable_sets_the_seed() {
    let n = ModifiedNoise::default().set_seed(1234);
    assert_eq!(Seedable::seed(&n), 1234);
    assert_eq!(n, ModifiedNoise::new(1234));
    assert_eq!(
        n.get([0.3, 0.7]),
        f64::from(mnoise::ModifiedNoise::new(1234).noise2(0.3f32, 0.7))
    );
}

/// noise-rs's fBm over mnoise: one octave is the seeded source times noise-rs's scaling
/// (persistence 1 makes that factor 1), and the seed changes the field.
#[test]
fn noise_rs_fbm_over_mnoise() {
    let one = Fbm::<ModifiedNoise>::new(5)
        .set_octaves(1)
        .set_persistence(1.0);
    let src = ModifiedNoise::new(5);
    let mut rng = Rng(0x402);
    for _ in 0..500 {
        let p = [f64::from(rng.coord()), f64::from(rng.coord())];
        let (a, b) = (one.get(p), src.get(p));
        assert!((a.is_nan() && b.is_nan()) || a == b, "at {p:?}: {a} vs {b}");
    }
    let a = Fbm::<ModifiedNoise>::new(1);
    let b = Fbm::<ModifiedNoise>::new(2);
    assert_ne!(a.get([0.3, 0.4, 0.5]), b.get([0.3, 0.4, 0.5]));
    let map = PlaneMapBuilder::new(&a).set_size(32, 16).build();
    let (w, h) = map.size();
    assert_eq!((w, h), (32, 16));
    let vals: Vec<f64> = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| map.get_value(x, y))
        .collect();
    assert!(vals.iter().all(|v| v.is_finite() && v.abs() <= 1.5));
    assert!(vals.iter().any(|&v| v != 0.0));
}
