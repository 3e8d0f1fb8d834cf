//! What the paper claims of the noise's quality, measured, with Perlin's improved noise
//! as the yardstick: most of the energy in one octave (power spectra of long 1D and 2D
//! runs), the value histogram and range. Run with `--nocapture` to see the numbers:
//! `cargo test --release --test suite quality:: -- --nocapture`.

use mnoise::perlin::improved;

/// In-place radix-2 FFT of (re, im).
fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * std::f64::consts::PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (wr, wi) = ((ang * k as f64).cos(), (ang * k as f64).sin());
                let (a, b) = (start + k, start + k + len / 2);
                let (xr, xi) = (re[b] * wr - im[b] * wi, re[b] * wi + im[b] * wr);
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
        len <<= 1;
    }
}

/// Given power per frequency (cycles per unit, ascending, DC excluded), the largest share
/// of the total energy inside one octave `[f, 2f)`, and the `f` where it is found.
fn best_octave(freqs: &[f64], power: &[f64]) -> (f64, f64) {
    let total: f64 = power.iter().sum();
    let mut best = (0.0, 0.0);
    for (i, &f) in freqs.iter().enumerate() {
        let e: f64 = freqs[i..]
            .iter()
            .zip(&power[i..])
            .take_while(|(g, _)| **g < 2.0 * f)
            .map(|(_, p)| p)
            .sum();
        if e / total > best.0 {
            best = (e / total, f);
        }
    }
    best
}

const STEP: f64 = 1.0 / 8.0;

fn spectrum_1d(f: impl Fn(f32) -> f32) -> (f64, f64) {
    let n = 1 << 15;
    let mut re: Vec<f64> = (0..n).map(|i| f((i as f64 * STEP) as f32) as f64).collect();
    let mut im = vec![0.0; n];
    fft(&mut re, &mut im);
    let freqs: Vec<f64> = (1..n / 2).map(|k| k as f64 / (n as f64 * STEP)).collect();
    let power: Vec<f64> = (1..n / 2).map(|k| re[k] * re[k] + im[k] * im[k]).collect();
    best_octave(&freqs, &power)
}

fn spectrum_2d(f: impl Fn(f32, f32) -> f32) -> (f64, f64) {
    let n = 256;
    let mut re = vec![0.0; n * n];
    let mut im = vec![0.0; n * n];
    for j in 0..n {
        for i in 0..n {
            re[j * n + i] = f((i as f64 * STEP) as f32, (j as f64 * STEP) as f32) as f64;
        }
    }
    for j in 0..n {
        fft(&mut re[j * n..(j + 1) * n], &mut im[j * n..(j + 1) * n]);
    }
    let (mut cr, mut ci) = (vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        for j in 0..n {
            cr[j] = re[j * n + i];
            ci[j] = im[j * n + i];
        }
        fft(&mut cr, &mut ci);
        for j in 0..n {
            re[j * n + i] = cr[j];
            im[j * n + i] = ci[j];
        }
    }
    // Radial power: bin by |k| (in units of the fundamental).
    let mut bins = vec![0.0; n / 2];
    for j in 0..n {
        for i in 0..n {
            let (ki, kj) = (
                if i <= n / 2 { i } else { n - i } as f64,
                if j <= n / 2 { j } else { n - j } as f64,
            );
            let r = (ki * ki + kj * kj).sqrt().round() as usize;
            if (1..n / 2).contains(&r) {
                bins[r] += re[j * n + i].powi(2) + im[j * n + i].powi(2);
            }
        }
    }
    let freqs: Vec<f64> = (1..n / 2).map(|k| k as f64 / (n as f64 * STEP)).collect();
    best_octave(&freqs, &bins[1..])
}

struct Stats {
    mean: f64,
    std: f64,
    min: f64,
    max: f64,
    hist: [usize; 10],
}

fn stats(bound: f64, f: impl Fn(f32, f32) -> f32) -> Stats {
    let mut v = Vec::new();
    for j in 0..700 {
        for i in 0..700 {
            v.push(f(i as f32 * 0.0871 + 0.013, j as f32 * 0.0913 + 0.029) as f64);
        }
    }
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let std = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
    let mut hist = [0; 10];
    for x in &v {
        let b = (((x / bound) + 1.0) * 5.0).floor().clamp(0.0, 9.0) as usize;
        hist[b] += 1;
    }
    let min = v.iter().cloned().fold(f64::MAX, f64::min);
    let max = v.iter().cloned().fold(f64::MIN, f64::max);
    Stats {
        mean,
        std,
        min,
        max,
        hist,
    }
}

#[test]
fn energy_is_concentrated_in_one_octave() {
    let m1 = spectrum_1d(mnoise::noise1);
    let p1 = spectrum_1d(|x| improved::noise3(x.into(), 0.0, 0.0) as f32);
    let m2 = spectrum_2d(mnoise::noise2);
    let p2 = spectrum_2d(|x, y| improved::noise3(x.into(), y.into(), 0.0) as f32);
    println!("share of the energy in the best octave [f, 2f) (f in cycles per lattice unit):");
    println!(
        "  1D  mNoise {:.3} at f = {:.3}   Perlin improved {:.3} at f = {:.3}",
        m1.0, m1.1, p1.0, p1.1
    );
    println!(
        "  2D  mNoise {:.3} at f = {:.3}   Perlin improved {:.3} at f = {:.3}",
        m2.0, m2.1, p2.0, p2.1
    );
    // Band-limited noise: most of the energy in one octave, around one cycle per lattice
    // unit or below, as for Perlin's noise.
    for (what, (share, f)) in [("1D", m1), ("2D", m2)] {
        assert!(
            share > 0.5,
            "{what}: only {share} of the energy in one octave"
        );
        assert!((0.2..1.5).contains(&f), "{what}: best octave starts at {f}");
    }
}

#[test]
fn histogram_and_range() {
    let m = stats(1.0, mnoise::noise2);
    let p = stats(1.0, |x, y| {
        improved::noise3(x.into(), y.into(), 0.37) as f32
    });
    for (name, s) in [("mNoise 2D", &m), ("Perlin improved", &p)] {
        println!(
            "{name:<16} mean {:+.4} std {:.4} min {:+.4} max {:+.4} histogram over [-1, 1] in tenths: {:?}",
            s.mean, s.std, s.min, s.max, s.hist
        );
    }
    assert!(m.mean.abs() < 0.02, "mean {}", m.mean);
    assert!(m.min >= -1.0 && m.max <= 1.0);
    assert!(m.std > 0.1 && m.std < 0.5, "std {}", m.std);
}
