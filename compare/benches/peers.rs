// Plain timing harness: mnoise vs. peer noise crates.
//
// Frequency mapping (all implementations evaluate the same number of lattice cells per
// sample; every lattice has unit spacing in the peer's own noise space):
//   * grids: 16 samples per lattice cell per axis. mnoise: Grid step 1/16.
//     quick-noise: `.frequency(1/16)` (sample i at i*freq). simdnoise: `.with_freq(1/16)`
//     (sample i at i*freq). fastnoise-lite: `set_frequency(Some(1/16))` on integer coords.
//     noise-functions: `Perlin.frequency(1/16)` on integer coords. noise (0.9): `Perlin` has
//     no frequency, so the coordinate i/16 is passed (PlaneMapBuilder: bounds 0..32 over 512).
//   * scattered points: coordinates in [-100,100) are passed as lattice coordinates, i.e.
//     frequency 1 everywhere (quick-noise `.frequency(1.0)`, fastnoise-lite
//     `set_frequency(Some(1.0))`, noise-functions plain `Perlin`, noise plain `Perlin`).
//   * fBm: 3 octaves, lacunarity 2, gain/persistence 0.5 everywhere (noise's default
//     lacunarity is 2.0944 and simdnoise's defaults are lacunarity 0.5 / gain 2.0, so both
//     are set explicitly).
//   * simdnoise has no Perlin: its "gradient" noise is simplex; same input scaling, but a
//     simplex lattice cell covers 1/sqrt(3) of the area (2D) / 1/2 of the volume (3D) of a
//     unit square/cube, so it is NOT the same cell count; listed for reference.
use std::hint::black_box;
use std::io::Write;
use std::time::Instant;

use fastnoise_lite::{FastNoiseLite, FractalType, NoiseType};
use noise::{MultiFractal, NoiseFn};
use noise_functions::{Noise as _, Perlin as NfPerlin};
use quick_noise::simd::{SimdSliceIterExt, dispatch_simd};
use quick_noise::{BatchNoise, Fbm as QnFbm, Perlin as QnPerlin};

const RUNS: usize = 9;
const MIN_RUN_NS: u128 = 20_000_000; // each run repeats the call until >= 20 ms

const G2: usize = 512;
const G3: usize = 64;
const STEP: f32 = 1.0 / 16.0;

// ---------------------------------------------------------------------------------------
// fixed-seed point generator (splitmix64), coordinates in [-100, 100)
struct SplitMix(u64);
impl SplitMix {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn coord(&mut self) -> f32 {
        // 24 random bits -> [0,1) exactly, then [-100, 100)
        let u = (self.next_u64() >> 40) as f32 * (1.0 / 16_777_216.0);
        -100.0 + 200.0 * u
    }
}

struct Points {
    x: Vec<f32>,
    y: Vec<f32>,
    z: Vec<f32>,
    w: Vec<f32>,
}
fn points(n: usize, seed: u64) -> Points {
    let mut r = SplitMix(seed);
    let mut p = Points { x: Vec::with_capacity(n), y: Vec::with_capacity(n), z: Vec::with_capacity(n), w: Vec::new() };
    for _ in 0..n {
        p.x.push(r.coord());
        p.y.push(r.coord());
        p.z.push(r.coord());
    }
    // (w drawn after x, y, z, so that the 2D and 3D points are those of before.)
    for _ in 0..n {
        p.w.push(r.coord());
    }
    p
}

// ---------------------------------------------------------------------------------------
// timing
struct Row {
    workload: String,
    name: &'static str,
    api: &'static str,
    ns: f64,
    checksum: f64,
    stable: bool,
    lattice0: Option<f32>,
}

fn checksum(out: &[f32]) -> f64 {
    let mut s = 0.0f64;
    for (i, &v) in out.iter().enumerate() {
        s += v as f64 * (1.0 + (i & 7) as f64);
    }
    s
}

/// One implementation of a workload, waiting to be timed with the others ([`flush`]).
struct Pending<'a> {
    workload: String,
    name: &'static str,
    api: &'static str,
    lattice: Option<&'a dyn Fn(&[f32]) -> f32>,
    f: Box<dyn FnMut(&mut [f32]) + 'a>,
}

/// Queues `f` (which fills its argument) for timing; [`flush`] times the queue.
fn bench<'a>(
    workload: &str,
    name: &'static str,
    api: &'static str,
    lattice: Option<&'a dyn Fn(&[f32]) -> f32>,
    f: impl FnMut(&mut [f32]) + 'a,
) -> Pending<'a> {
    Pending { workload: workload.to_string(), name, api, lattice, f: Box::new(f) }
}

/// The `mnoise` row and its twins with the run-time dispatch capped (`limit_dispatch`
/// around each fill): at AVX-512F and BW (the hash in 16-bit lanes, where the uncapped row
/// reads it from a VBMI register table) and at AVX2; all timed side by side in the same rounds.
fn mnoise_rows<'a>(
    workload: &str,
    api: &'static str,
    lattice: Option<&'a dyn Fn(&[f32]) -> f32>,
    f: impl FnMut(&mut [f32]) + Clone + 'a,
) -> [Pending<'a>; 3] {
    let capped = |cap: mnoise::Dispatch, mut g: Box<dyn FnMut(&mut [f32]) + 'a>| {
        move |o: &mut [f32]| {
            mnoise::limit_dispatch(cap);
            g(o);
            mnoise::limit_dispatch(mnoise::Dispatch::Avx512Vbmi);
        }
    };
    [
        bench(workload, "mnoise", api, lattice, f.clone()),
        bench(workload, "mnoise (AVX-512BW cap)", api, lattice, capped(mnoise::Dispatch::Avx512, Box::new(f.clone()))),
        bench(workload, "mnoise (AVX2 cap)", api, lattice, capped(mnoise::Dispatch::Avx2, Box::new(f))),
    ]
}

/// Where this CPU's VBMI batch fills take four vectors side by side (`set_avx512_vectors`),
/// the `mnoise` row again with two, timed in the same rounds: the gain of the four.
fn two_vectors_row<'a>(
    workload: &str,
    api: &'static str,
    mut f: impl FnMut(&mut [f32]) + 'a,
) -> Option<Pending<'a>> {
    let four = mnoise::set_avx512_vectors(0) == 4;
    four.then(|| {
        bench(workload, "mnoise (2 vectors)", api, None, move |o: &mut [f32]| {
            mnoise::set_avx512_vectors(2);
            f(o);
            mnoise::set_avx512_vectors(0);
        })
    })
}

/// Times the queued implementations of one workload round-robin: RUNS rounds, each running
/// every implementation once (repeating its fill for at least MIN_RUN_NS) in an order
/// shuffled per round, best round per implementation. Interleaving makes a slow phase of a
/// shared machine hit all of them alike, so the ratios hold even when the absolute numbers
/// drift.
fn flush(pending: Vec<Pending>, out: &mut [f32], log: &mut dyn Write, rows: &mut Vec<Row>) {
    // COMPARE_FILTER: a substring of the workloads to run; COMPARE_IMPL: of the implementations.
    let skip = |var: &str, s: &str| std::env::var(var).is_ok_and(|f| !s.contains(f.as_str()));
    let mut queue: Vec<Pending> = pending.into_iter().filter(|p| !(skip("COMPARE_FILTER", &p.workload) || skip("COMPARE_IMPL", p.name))).collect();
    let n = out.len();
    // warm-up + calibration
    let reps: Vec<usize> = queue
        .iter_mut()
        .map(|p| {
            let t = Instant::now();
            (p.f)(out);
            let one = t.elapsed().as_nanos().max(1);
            ((MIN_RUN_NS / one) as usize).clamp(1, 100_000)
        })
        .collect();
    let mut best = vec![f64::INFINITY; queue.len()];
    let mut sums = vec![Vec::with_capacity(RUNS); queue.len()];
    let mut lattice0 = vec![None; queue.len()];
    // Each round runs the implementations in another order (a fixed pseudo-random
    // shuffle), so that none always runs first or always after the same one: on the Xeon,
    // the first of a round of 1M-point fills (after the slowest peer of the previous round)
    // ran 5 to 12% slower than the same fill elsewhere in the round.
    let mut order: Vec<usize> = (0..queue.len()).collect();
    let mut rng = SplitMix(0x5EED_0DE5);
    for run in 0..RUNS {
        for k in (1..order.len()).rev() {
            order.swap(k, (rng.next_u64() % (k as u64 + 1)) as usize);
        }
        for &i in &order {
            let p = &mut queue[i];
            out.iter_mut().for_each(|v| *v = f32::NAN);
            let t = Instant::now();
            for _ in 0..reps[i] {
                (p.f)(black_box(&mut out[..]));
            }
            let dt = t.elapsed().as_nanos() as f64;
            let cs = checksum(black_box(&out[..]));
            sums[i].push(cs);
            let ns = dt / (reps[i] * n) as f64;
            writeln!(log, "{} | {} | run {run} | reps {} | {ns:.3} ns/sample | checksum {cs:.6}", p.workload, p.name, reps[i]).unwrap();
            best[i] = best[i].min(ns);
            if run == RUNS - 1 {
                lattice0[i] = p.lattice.map(|l| l(out));
            }
        }
    }
    for (i, p) in queue.iter().enumerate() {
        let s = &sums[i];
        let stable = s.iter().all(|&c| c.to_bits() == s[0].to_bits()) && s[0].is_finite();
        eprintln!("  {:<22} {:<34} {:9.3} ns/sample  checksum {:.6}", p.workload, p.name, best[i], s[0]);
        rows.push(Row { workload: p.workload.clone(), name: p.name, api: p.api, ns: best[i], checksum: s[0], stable, lattice0: lattice0[i] });
    }
}

// max |value| at lattice points of a grid with 16 samples per cell (Perlin-style noise is 0
// there): confirms the 1/16 frequency mapping.
fn lattice0_2d(out: &[f32]) -> f32 {
    let mut m = 0.0f32;
    for j in (0..G2).step_by(16) {
        for i in (0..G2).step_by(16) {
            m = m.max(out[i + G2 * j].abs());
        }
    }
    m
}
fn lattice0_3d(out: &[f32]) -> f32 {
    let mut m = 0.0f32;
    for k in (0..G3).step_by(16) {
        for j in (0..G3).step_by(16) {
            for i in (0..G3).step_by(16) {
                m = m.max(out[i + G3 * (j + G3 * k)].abs());
            }
        }
    }
    m
}

// ---------------------------------------------------------------------------------------
// quick-noise, runtime dispatch (dispatch_simd picks Avx512/Avx2/Sse/Scalar at run time)
#[dispatch_simd(A)]
fn qn_dyn_grid2(octaves: usize, out: &mut [f32]) {
    quick_noise::Grid::<2, A>::new(G2, G2)
        .builder::<QnFbm, QnPerlin>()
        .octaves(octaves)
        .frequency(STEP)
        .lacunarity(2.0)
        .persistence(0.5)
        .fill(out);
}
#[dispatch_simd(A)]
fn qn_dyn_grid3(octaves: usize, out: &mut [f32]) {
    quick_noise::Grid::<3, A>::new(G3, G3, G3)
        .builder::<QnFbm, QnPerlin>()
        .octaves(octaves)
        .frequency(STEP)
        .lacunarity(2.0)
        .persistence(0.5)
        .fill(out);
}
#[dispatch_simd(A)]
fn qn_dyn_batch2(octaves: usize, xs: &[f32], ys: &[f32], out: &mut [f32]) {
    BatchNoise::<2, QnFbm, QnPerlin>::builder(xs.simd_iter::<A>(), ys.simd_iter::<A>())
        .octaves(octaves)
        .frequency(1.0)
        .lacunarity(2.0)
        .persistence(0.5)
        .fill(out);
}
#[dispatch_simd(A)]
fn qn_dyn_batch3(octaves: usize, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
    BatchNoise::<3, QnFbm, QnPerlin>::builder(xs.simd_iter::<A>(), ys.simd_iter::<A>(), zs.simd_iter::<A>())
        .octaves(octaves)
        .frequency(1.0)
        .lacunarity(2.0)
        .persistence(0.5)
        .fill(out);
}
fn qn_detected() -> &'static str {
    use quick_noise::simd::{Architecture, DETECTED_ARCH};
    match *DETECTED_ARCH {
        Architecture::Avx512 => "Avx512",
        Architecture::Avx2 => "Avx2",
        Architecture::Sse => "Sse",
        Architecture::Scalar128 => "Scalar128",
    }
}
fn qn_static() -> &'static str {
    std::any::type_name::<quick_noise::simd::StaticArch>()
}

// quick-noise, static dispatch (StaticArch from the compile-time target features)
fn qn_st_grid2(octaves: usize, out: &mut [f32]) {
    quick_noise::Grid::<2>::new(G2, G2)
        .builder::<QnFbm, QnPerlin>()
        .octaves(octaves)
        .frequency(STEP)
        .lacunarity(2.0)
        .persistence(0.5)
        .fill(out);
}
fn qn_st_grid3(octaves: usize, out: &mut [f32]) {
    quick_noise::Grid::<3>::new(G3, G3, G3)
        .builder::<QnFbm, QnPerlin>()
        .octaves(octaves)
        .frequency(STEP)
        .lacunarity(2.0)
        .persistence(0.5)
        .fill(out);
}
fn qn_st_batch2(octaves: usize, xs: &[f32], ys: &[f32], out: &mut [f32]) {
    BatchNoise::<2, QnFbm, QnPerlin>::builder(xs.simd_iter_static(), ys.simd_iter_static())
        .octaves(octaves)
        .frequency(1.0)
        .lacunarity(2.0)
        .persistence(0.5)
        .fill(out);
}
fn qn_st_batch3(octaves: usize, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
    BatchNoise::<3, QnFbm, QnPerlin>::builder(xs.simd_iter_static(), ys.simd_iter_static(), zs.simd_iter_static())
        .octaves(octaves)
        .frequency(1.0)
        .lacunarity(2.0)
        .persistence(0.5)
        .fill(out);
}

// ---------------------------------------------------------------------------------------
// simdnoise: lanes called directly (AVX2 if detected, else SSE2), for scattered points
#[cfg(target_arch = "x86_64")]
mod sn {
    use std::arch::x86_64::*;
    #[target_feature(enable = "avx2")]
    pub unsafe fn avx2_2(oct: u8, xs: &[f32], ys: &[f32], out: &mut [f32]) {
        unsafe {
            let (lac, gain) = (_mm256_set1_ps(2.0), _mm256_set1_ps(0.5));
            for ((x, y), o) in xs.chunks_exact(8).zip(ys.chunks_exact(8)).zip(out.chunks_exact_mut(8)) {
                let (x, y) = (_mm256_loadu_ps(x.as_ptr()), _mm256_loadu_ps(y.as_ptr()));
                let v = if oct == 1 {
                    simdnoise::avx2::simplex_2d(x, y, 0)
                } else {
                    simdnoise::avx2::fbm_2d(x, y, lac, gain, oct, 0)
                };
                _mm256_storeu_ps(o.as_mut_ptr(), v);
            }
        }
    }
    #[target_feature(enable = "avx2")]
    pub unsafe fn avx2_3(oct: u8, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
        unsafe {
            let (lac, gain) = (_mm256_set1_ps(2.0), _mm256_set1_ps(0.5));
            for (((x, y), z), o) in
                xs.chunks_exact(8).zip(ys.chunks_exact(8)).zip(zs.chunks_exact(8)).zip(out.chunks_exact_mut(8))
            {
                let (x, y, z) =
                    (_mm256_loadu_ps(x.as_ptr()), _mm256_loadu_ps(y.as_ptr()), _mm256_loadu_ps(z.as_ptr()));
                let v = if oct == 1 {
                    simdnoise::avx2::simplex_3d(x, y, z, 0)
                } else {
                    simdnoise::avx2::fbm_3d(x, y, z, lac, gain, oct, 0)
                };
                _mm256_storeu_ps(o.as_mut_ptr(), v);
            }
        }
    }
    pub unsafe fn sse2_2(oct: u8, xs: &[f32], ys: &[f32], out: &mut [f32]) {
        unsafe {
            let (lac, gain) = (_mm_set1_ps(2.0), _mm_set1_ps(0.5));
            for ((x, y), o) in xs.chunks_exact(4).zip(ys.chunks_exact(4)).zip(out.chunks_exact_mut(4)) {
                let (x, y) = (_mm_loadu_ps(x.as_ptr()), _mm_loadu_ps(y.as_ptr()));
                let v = if oct == 1 {
                    simdnoise::sse2::simplex_2d(x, y, 0)
                } else {
                    simdnoise::sse2::fbm_2d(x, y, lac, gain, oct, 0)
                };
                _mm_storeu_ps(o.as_mut_ptr(), v);
            }
        }
    }
    pub unsafe fn sse2_3(oct: u8, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
        unsafe {
            let (lac, gain) = (_mm_set1_ps(2.0), _mm_set1_ps(0.5));
            for (((x, y), z), o) in
                xs.chunks_exact(4).zip(ys.chunks_exact(4)).zip(zs.chunks_exact(4)).zip(out.chunks_exact_mut(4))
            {
                let (x, y, z) = (_mm_loadu_ps(x.as_ptr()), _mm_loadu_ps(y.as_ptr()), _mm_loadu_ps(z.as_ptr()));
                let v = if oct == 1 {
                    simdnoise::sse2::simplex_3d(x, y, z, 0)
                } else {
                    simdnoise::sse2::fbm_3d(x, y, z, lac, gain, oct, 0)
                };
                _mm_storeu_ps(o.as_mut_ptr(), v);
            }
        }
    }
    #[target_feature(enable = "avx2")]
    pub unsafe fn avx2_4(xs: &[f32], ys: &[f32], zs: &[f32], ws: &[f32], out: &mut [f32]) {
        unsafe {
            for ((((x, y), z), w), o) in xs
                .chunks_exact(8)
                .zip(ys.chunks_exact(8))
                .zip(zs.chunks_exact(8))
                .zip(ws.chunks_exact(8))
                .zip(out.chunks_exact_mut(8))
            {
                let l = |s: &[f32]| _mm256_loadu_ps(s.as_ptr());
                let v = simdnoise::avx2::simplex_4d(l(x), l(y), l(z), l(w), 0);
                _mm256_storeu_ps(o.as_mut_ptr(), v);
            }
        }
    }
    pub unsafe fn sse2_4(xs: &[f32], ys: &[f32], zs: &[f32], ws: &[f32], out: &mut [f32]) {
        unsafe {
            for ((((x, y), z), w), o) in xs
                .chunks_exact(4)
                .zip(ys.chunks_exact(4))
                .zip(zs.chunks_exact(4))
                .zip(ws.chunks_exact(4))
                .zip(out.chunks_exact_mut(4))
            {
                let l = |s: &[f32]| _mm_loadu_ps(s.as_ptr());
                let v = simdnoise::sse2::simplex_4d(l(x), l(y), l(z), l(w), 0);
                _mm_storeu_ps(o.as_mut_ptr(), v);
            }
        }
    }
    pub fn batch4(xs: &[f32], ys: &[f32], zs: &[f32], ws: &[f32], out: &mut [f32]) {
        if is_x86_feature_detected!("avx2") {
            unsafe { avx2_4(xs, ys, zs, ws, out) }
        } else {
            unsafe { sse2_4(xs, ys, zs, ws, out) }
        }
    }
    pub fn batch2(oct: u8, xs: &[f32], ys: &[f32], out: &mut [f32]) {
        if is_x86_feature_detected!("avx2") {
            unsafe { avx2_2(oct, xs, ys, out) }
        } else {
            unsafe { sse2_2(oct, xs, ys, out) }
        }
    }
    pub fn batch3(oct: u8, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
        if is_x86_feature_detected!("avx2") {
            unsafe { avx2_3(oct, xs, ys, zs, out) }
        } else {
            unsafe { sse2_3(oct, xs, ys, zs, out) }
        }
    }
}

// ---------------------------------------------------------------------------------------
fn fnl(freq: f32, octaves: u32) -> FastNoiseLite {
    let mut n = FastNoiseLite::new();
    n.set_noise_type(Some(NoiseType::Perlin));
    n.set_frequency(Some(freq));
    if octaves > 1 {
        n.set_fractal_type(Some(FractalType::FBm));
        n.set_fractal_octaves(Some(octaves as i32));
        n.set_fractal_lacunarity(Some(2.0));
        n.set_fractal_gain(Some(0.5));
    }
    n
}
fn noise_fbm(octaves: usize) -> noise::Fbm<noise::Perlin> {
    noise::Fbm::<noise::Perlin>::new(0)
        .set_octaves(octaves)
        .set_frequency(1.0)
        .set_lacunarity(2.0)
        .set_persistence(0.5)
}

pub fn main() {
    let mut log = std::fs::File::create(std::env::var("COMPARE_LOG").unwrap_or("target/compare-runs.log".into())).unwrap();
    let build = if cfg!(target_feature = "avx512f") {
        "f32x16 (AVX-512; batches 2 side by side)"
    } else if cfg!(target_feature = "avx") {
        "f32x8 (AVX; batches 4 side by side in 1D/2D, 2 in 3D/4D)"
    } else {
        "f32x4 (SSE2; batches 4 side by side in 3D, 2 otherwise)"
    };
    eprintln!(
        "quick-noise: StaticArch = {}, runtime-detected = {}; mnoise fills: {:?} (build lanes {build})",
        qn_static(),
        qn_detected(),
        mnoise::dispatch(),
    );
    let mut rows: Vec<Row> = Vec::new();
    let l2: &dyn Fn(&[f32]) -> f32 = &lattice0_2d;
    let l3: &dyn Fn(&[f32]) -> f32 = &lattice0_3d;

    for &oct in &[1u32, 3] {
        // The `noise` crate's sources (declared before any queue that borrows them).
        let nf_perlin = noise::Perlin::new(0);
        let nf_fbm = noise_fbm(oct as usize);
        // Lacunarity 2 as for the peers (not the constructors' 2π/3).
        let fr = mnoise::Fractal::fbm(oct).with_lacunarity(2.0);
        let tag = if oct == 1 { "1 oct" } else { "fBm 3 oct" };
        let lat2 = if oct == 1 { Some(l2) } else { None };
        let lat3 = if oct == 1 { Some(l3) } else { None };

        // ---------------- 2D grid 512x512 @ 1/16
        let w = format!("grid2 512^2 {tag}");
        let mut pend: Vec<Pending> = Vec::new();
        let mut out = vec![0.0f32; G2 * G2];
        let g = mnoise::Grid::new([G2, G2]).with_step([STEP; 2]).with_origin([0.0, 0.0]);
        pend.extend(if oct == 1 {
            mnoise_rows(&w, "fill_grid2", lat2, move |o| mnoise::fill_grid2(&g, o).unwrap())
        } else {
            mnoise_rows(&w, "Fractal::fill_grid2", lat2, move |o| fr.fill_grid2(&g, o).unwrap())
        });
        if oct == 1 {
            // The floor of any grid fill: writing the buffer alone (issue 12's baseline).
            pend.push(bench(&w, "write only", "slice fill", None, |o| o.fill(black_box(0.5))));
            // A fractal of one octave: the plain grid's noise, and on each vector the
            // octave's operations (amplitude, sum, normalization, clamp) after it.
            pend.push(bench(&w, "mnoise (Fractal, 1 octave)", "Fractal::fill_grid2", None, move |o| {
                fr.fill_grid2(&g, o).unwrap()
            }));
        } else {
            // What the fBm's octaves cost as plain grids: one-octave grids at its three
            // frequencies (steps 1/16, 1/8, 1/4), one after the other into the buffer.
            pend.push(bench(&w, "mnoise (its octaves as grids)", "3 x fill_grid2", None, move |o| {
                for f in [1.0, 2.0, 4.0] {
                    let g = mnoise::Grid::new([G2, G2]).with_step([STEP * f; 2]);
                    mnoise::fill_grid2(&g, o).unwrap();
                }
            }));
        }
        {
            // The same grid with its gradient (two more outputs).
            let (mut gx, mut gy) = (vec![0.0f32; G2 * G2], vec![0.0f32; G2 * G2]);
            pend.push(bench(&w, "mnoise (with gradient)", "fill_grid2_d", None, move |o| {
                if oct == 1 {
                    mnoise::ModifiedNoise::new(0).fill_grid2_d(&g, o, [&mut gx, &mut gy]).unwrap()
                } else {
                    fr.fill_grid2_d(&g, o, [&mut gx, &mut gy]).unwrap()
                }
            }));
        }
        pend.push(bench(&w, "quick-noise (static)", "Grid builder fill", lat2, move |o| {
            qn_st_grid2(oct as usize, o)
        }));
        pend.push(bench(&w, "quick-noise (runtime dispatch)", "Grid builder fill", lat2, move |o| {
            qn_dyn_grid2(oct as usize, o)
        }));
        pend.push(bench(&w, "simdnoise (simplex!)", "NoiseBuilder generate", None, move |o| {
            let v = if oct == 1 {
                simdnoise::NoiseBuilder::gradient_2d(G2, G2).with_freq(STEP).generate().0
            } else {
                simdnoise::NoiseBuilder::fbm_2d(G2, G2)
                    .with_freq(STEP)
                    .with_octaves(oct as u8)
                    .with_lacunarity(2.0)
                    .with_gain(0.5)
                    .generate()
                    .0
            };
            o.copy_from_slice(&v);
        }));
        {
            let n = fnl(STEP, oct);
            pend.push(bench(&w, "fastnoise-lite", "loop get_noise_2d", lat2, move |o| {
                for j in 0..G2 {
                    for i in 0..G2 {
                        o[i + G2 * j] = n.get_noise_2d(i as f32, j as f32);
                    }
                }
            }));
        }
        pend.push(if oct == 1 {
            let n = NfPerlin.frequency(STEP);
            bench(&w, "noise-functions", "loop sample2", lat2, move |o| {
                for j in 0..G2 {
                    for i in 0..G2 {
                        o[i + G2 * j] = n.sample2([i as f32, j as f32]);
                    }
                }
            })
        } else {
            let n = NfPerlin.fbm(oct, 0.5, 2.0).frequency(STEP);
            bench(&w, "noise-functions", "loop sample2", lat2, move |o| {
                for j in 0..G2 {
                    for i in 0..G2 {
                        o[i + G2 * j] = n.sample2([i as f32, j as f32]);
                    }
                }
            })
        });
        let src: &dyn NoiseFn<f64, 2> = if oct == 1 { &nf_perlin } else { &nf_fbm };
        pend.push(bench(&w, "noise", "loop NoiseFn::get (f64)", lat2, move |o| {
            for j in 0..G2 {
                for i in 0..G2 {
                    o[i + G2 * j] = src.get([i as f64 / 16.0, j as f64 / 16.0]) as f32;
                }
            }
        }));
        pend.push(bench(&w, "noise", "PlaneMapBuilder::new_fn build", lat2, move |o| {
            let m = noise::utils::PlaneMapBuilder::new_fn(|q: [f64; 2]| src.get(q))
                .set_size(G2, G2)
                .set_x_bounds(0.0, G2 as f64 / 16.0)
                .set_y_bounds(0.0, G2 as f64 / 16.0)
                .build();
            for (d, s) in o.iter_mut().zip(m.iter()) {
                *d = *s as f32;
            }
        }));
        if oct == 1 {
            pend.push(bench(&w, "mnoise::perlin::improved (z=0)", "loop noise3 (f64)", lat2, move |o| {
                for j in 0..G2 {
                    for i in 0..G2 {
                        o[i + G2 * j] = mnoise::perlin::improved::noise3(i as f64 / 16.0, j as f64 / 16.0, 0.0) as f32;
                    }
                }
            }));
        }

        flush(pend, &mut out, &mut log, &mut rows);

        // ---------------- 3D grid 64^3 @ 1/16
        let w = format!("grid3 64^3 {tag}");
        let mut pend: Vec<Pending> = Vec::new();
        let mut out = vec![0.0f32; G3 * G3 * G3];
        let g = mnoise::Grid::new([G3; 3]).with_step([STEP; 3]).with_origin([0.0; 3]);
        pend.extend(if oct == 1 {
            mnoise_rows(&w, "fill_grid3", lat3, move |o| mnoise::fill_grid3(&g, o).unwrap())
        } else {
            mnoise_rows(&w, "Fractal::fill_grid3", lat3, move |o| fr.fill_grid3(&g, o).unwrap())
        });
        if oct == 1 {
            pend.push(bench(&w, "write only", "slice fill", None, |o| o.fill(black_box(0.5))));
            pend.push(bench(&w, "mnoise (Fractal, 1 octave)", "Fractal::fill_grid3", None, move |o| {
                fr.fill_grid3(&g, o).unwrap()
            }));
        } else {
            pend.push(bench(&w, "mnoise (its octaves as grids)", "3 x fill_grid3", None, move |o| {
                for f in [1.0, 2.0, 4.0] {
                    let g = mnoise::Grid::new([G3; 3]).with_step([STEP * f; 3]);
                    mnoise::fill_grid3(&g, o).unwrap();
                }
            }));
        }
        {
            let n = G3 * G3 * G3;
            let (mut gx, mut gy, mut gz) = (vec![0.0f32; n], vec![0.0f32; n], vec![0.0f32; n]);
            pend.push(bench(&w, "mnoise (with gradient)", "fill_grid3_d", None, move |o| {
                if oct == 1 {
                    mnoise::ModifiedNoise::new(0)
                        .fill_grid3_d(&g, o, [&mut gx, &mut gy, &mut gz])
                        .unwrap()
                } else {
                    fr.fill_grid3_d(&g, o, [&mut gx, &mut gy, &mut gz]).unwrap()
                }
            }));
        }
        pend.push(bench(&w, "quick-noise (static)", "Grid builder fill", lat3, move |o| {
            qn_st_grid3(oct as usize, o)
        }));
        pend.push(bench(&w, "quick-noise (runtime dispatch)", "Grid builder fill", lat3, move |o| {
            qn_dyn_grid3(oct as usize, o)
        }));
        pend.push(bench(&w, "simdnoise (simplex!)", "NoiseBuilder generate", None, move |o| {
            let v = if oct == 1 {
                simdnoise::NoiseBuilder::gradient_3d(G3, G3, G3).with_freq(STEP).generate().0
            } else {
                simdnoise::NoiseBuilder::fbm_3d(G3, G3, G3)
                    .with_freq(STEP)
                    .with_octaves(oct as u8)
                    .with_lacunarity(2.0)
                    .with_gain(0.5)
                    .generate()
                    .0
            };
            o.copy_from_slice(&v);
        }));
        {
            let n = fnl(STEP, oct);
            pend.push(bench(&w, "fastnoise-lite", "loop get_noise_3d", lat3, move |o| {
                for k in 0..G3 {
                    for j in 0..G3 {
                        for i in 0..G3 {
                            o[i + G3 * (j + G3 * k)] = n.get_noise_3d(i as f32, j as f32, k as f32);
                        }
                    }
                }
            }));
        }
        pend.push(if oct == 1 {
            let n = NfPerlin.frequency(STEP);
            bench(&w, "noise-functions", "loop sample3", lat3, move |o| {
                for k in 0..G3 {
                    for j in 0..G3 {
                        for i in 0..G3 {
                            o[i + G3 * (j + G3 * k)] = n.sample3([i as f32, j as f32, k as f32]);
                        }
                    }
                }
            })
        } else {
            let n = NfPerlin.fbm(oct, 0.5, 2.0).frequency(STEP);
            bench(&w, "noise-functions", "loop sample3", lat3, move |o| {
                for k in 0..G3 {
                    for j in 0..G3 {
                        for i in 0..G3 {
                            o[i + G3 * (j + G3 * k)] = n.sample3([i as f32, j as f32, k as f32]);
                        }
                    }
                }
            })
        });
        let src: &dyn NoiseFn<f64, 3> = if oct == 1 { &nf_perlin } else { &nf_fbm };
        pend.push(bench(&w, "noise", "loop NoiseFn::get (f64)", lat3, move |o| {
            for k in 0..G3 {
                for j in 0..G3 {
                    for i in 0..G3 {
                        o[i + G3 * (j + G3 * k)] =
                            src.get([i as f64 / 16.0, j as f64 / 16.0, k as f64 / 16.0]) as f32;
                    }
                }
            }
        }));
        if oct == 1 {
            pend.push(bench(&w, "mnoise::perlin::improved", "loop noise3 (f64)", lat3, move |o| {
                for k in 0..G3 {
                    for j in 0..G3 {
                        for i in 0..G3 {
                            o[i + G3 * (j + G3 * k)] =
                                mnoise::perlin::improved::noise3(i as f64 / 16.0, j as f64 / 16.0, k as f64 / 16.0)
                                    as f32;
                        }
                    }
                }
            }));
        }

        flush(pend, &mut out, &mut log, &mut rows);

        // ---------------- scattered points
        for &n in &[4096usize, 1 << 20] {
            let p = points(n, 0x5EED_0000 + n as u64);
            let (xs, ys, zs, ws) = (&p.x[..], &p.y[..], &p.z[..], &p.w[..]);
            let nm = if n == 4096 { "4096" } else { "1M" };
            let mut out = vec![0.0f32; n];

            // 2D
            let w = format!("scat2 {nm} {tag}");
            let mut pend: Vec<Pending> = Vec::new();
            pend.extend(if oct == 1 {
                mnoise_rows(&w, "fill2", None, move |o| mnoise::fill2(xs, ys, o).unwrap())
            } else {
                mnoise_rows(&w, "Fractal::fill2", None, move |o| fr.fill2(xs, ys, o).unwrap())
            });
            pend.extend(if oct == 1 {
                two_vectors_row(&w, "fill2", move |o| mnoise::fill2(xs, ys, o).unwrap())
            } else {
                two_vectors_row(&w, "Fractal::fill2", move |o| fr.fill2(xs, ys, o).unwrap())
            });
            if oct == 1 {
                for (name, api, h) in [
                    ("mnoise (compute hash)", "fill2_with(Compute, ..)", mnoise::HashSource::Compute),
                    ("mnoise (table hash)", "fill2_with(Table, ..)", mnoise::HashSource::Table),
                ] {
                    pend.push(bench(&w, name, api, None, move |o| mnoise::fill2_with(h, xs, ys, o).unwrap()));
                }
            }
            pend.push(if oct == 1 {
                bench(&w, "mnoise (scalar loop)", "loop noise2", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = mnoise::noise2(xs[i], ys[i]);
                    }
                })
            } else {
                bench(&w, "mnoise (scalar loop)", "loop Fractal::eval2", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = fr.eval2(xs[i], ys[i]);
                    }
                })
            });
            if oct == 1 {
                pend.push(bench(&w, "mnoise (scalar loop, table)", "loop table::noise2", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = mnoise::table::noise2(xs[i], ys[i]);
                    }
                }));
            }
            pend.push(bench(&w, "quick-noise (static)", "BatchNoise builder fill", None, move |o| {
                qn_st_batch2(oct as usize, xs, ys, o)
            }));
            pend.push(bench(&w, "quick-noise (runtime dispatch)", "BatchNoise builder fill", None, move |o| {
                qn_dyn_batch2(oct as usize, xs, ys, o)
            }));
            pend.push(bench(&w, "simdnoise (simplex!)", "avx2::simplex_2d/fbm_2d lanes", None, move |o| {
                sn::batch2(oct as u8, xs, ys, o)
            }));
            let f = fnl(1.0, oct);
            pend.push(bench(&w, "fastnoise-lite", "loop get_noise_2d", None, move |o| {
                for i in 0..o.len() {
                    o[i] = f.get_noise_2d(xs[i], ys[i]);
                }
            }));
            pend.push(if oct == 1 {
                bench(&w, "noise-functions", "loop sample2", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = NfPerlin.sample2([xs[i], ys[i]]);
                    }
                })
            } else {
                let f = NfPerlin.fbm(oct, 0.5, 2.0);
                bench(&w, "noise-functions", "loop sample2", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = f.sample2([xs[i], ys[i]]);
                    }
                })
            });
            let src: &dyn NoiseFn<f64, 2> = if oct == 1 { &nf_perlin } else { &nf_fbm };
            pend.push(bench(&w, "noise", "loop NoiseFn::get (f64)", None, move |o| {
                for i in 0..o.len() {
                    o[i] = src.get([xs[i] as f64, ys[i] as f64]) as f32;
                }
            }));

            flush(pend, &mut out, &mut log, &mut rows);

            // 3D
            let w = format!("scat3 {nm} {tag}");
            let mut pend: Vec<Pending> = Vec::new();
            pend.extend(if oct == 1 {
                mnoise_rows(&w, "fill3", None, move |o| mnoise::fill3(xs, ys, zs, o).unwrap())
            } else {
                mnoise_rows(&w, "Fractal::fill3", None, move |o| fr.fill3(xs, ys, zs, o).unwrap())
            });
            pend.extend(if oct == 1 {
                two_vectors_row(&w, "fill3", move |o| mnoise::fill3(xs, ys, zs, o).unwrap())
            } else {
                two_vectors_row(&w, "Fractal::fill3", move |o| fr.fill3(xs, ys, zs, o).unwrap())
            });
            if oct == 1 {
                for (name, api, h) in [
                    ("mnoise (compute hash)", "fill3_with(Compute, ..)", mnoise::HashSource::Compute),
                    ("mnoise (table hash)", "fill3_with(Table, ..)", mnoise::HashSource::Table),
                ] {
                    pend.push(bench(&w, name, api, None, move |o| mnoise::fill3_with(h, xs, ys, zs, o).unwrap()));
                }
            }
            pend.push(if oct == 1 {
                bench(&w, "mnoise (scalar loop)", "loop noise3", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = mnoise::noise3(xs[i], ys[i], zs[i]);
                    }
                })
            } else {
                bench(&w, "mnoise (scalar loop)", "loop Fractal::eval3", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = fr.eval3(xs[i], ys[i], zs[i]);
                    }
                })
            });
            if oct == 1 {
                pend.push(bench(&w, "mnoise (scalar loop, table)", "loop table::noise3", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = mnoise::table::noise3(xs[i], ys[i], zs[i]);
                    }
                }));
            }
            pend.push(bench(&w, "quick-noise (static)", "BatchNoise builder fill", None, move |o| {
                qn_st_batch3(oct as usize, xs, ys, zs, o)
            }));
            pend.push(bench(&w, "quick-noise (runtime dispatch)", "BatchNoise builder fill", None, move |o| {
                qn_dyn_batch3(oct as usize, xs, ys, zs, o)
            }));
            pend.push(bench(&w, "simdnoise (simplex!)", "avx2::simplex_3d/fbm_3d lanes", None, move |o| {
                sn::batch3(oct as u8, xs, ys, zs, o)
            }));
            let f = fnl(1.0, oct);
            pend.push(bench(&w, "fastnoise-lite", "loop get_noise_3d", None, move |o| {
                for i in 0..o.len() {
                    o[i] = f.get_noise_3d(xs[i], ys[i], zs[i]);
                }
            }));
            pend.push(if oct == 1 {
                bench(&w, "noise-functions", "loop sample3", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = NfPerlin.sample3([xs[i], ys[i], zs[i]]);
                    }
                })
            } else {
                let f = NfPerlin.fbm(oct, 0.5, 2.0);
                bench(&w, "noise-functions", "loop sample3", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = f.sample3([xs[i], ys[i], zs[i]]);
                    }
                })
            });
            let src: &dyn NoiseFn<f64, 3> = if oct == 1 { &nf_perlin } else { &nf_fbm };
            pend.push(bench(&w, "noise", "loop NoiseFn::get (f64)", None, move |o| {
                for i in 0..o.len() {
                    o[i] = src.get([xs[i] as f64, ys[i] as f64, zs[i] as f64]) as f32;
                }
            }));
            if oct == 1 {
                pend.push(bench(&w, "mnoise::perlin::improved", "loop noise3 (f64)", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = mnoise::perlin::improved::noise3(xs[i] as f64, ys[i] as f64, zs[i] as f64) as f32;
                    }
                }));
            }
            flush(pend, &mut out, &mut log, &mut rows);

            // 4D (one octave; the peers with 4D: simdnoise, noise-functions, noise)
            if oct == 1 {
                let w = format!("scat4 {nm} {tag}");
                let mut pend: Vec<Pending> = Vec::new();
                pend.extend(mnoise_rows(&w, "fill4", None, move |o| mnoise::fill4(xs, ys, zs, ws, o).unwrap()));
                pend.push(bench(&w, "mnoise (scalar loop)", "loop noise4", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = mnoise::noise4(xs[i], ys[i], zs[i], ws[i]);
                    }
                }));
                pend.push(bench(&w, "simdnoise (simplex!)", "avx2::simplex_4d lanes", None, move |o| {
                    sn::batch4(xs, ys, zs, ws, o)
                }));
                pend.push(bench(&w, "noise-functions", "loop sample4", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = NfPerlin.sample4([xs[i], ys[i], zs[i], ws[i]]);
                    }
                }));
                let src: &dyn NoiseFn<f64, 4> = &nf_perlin;
                pend.push(bench(&w, "noise", "loop NoiseFn::get (f64)", None, move |o| {
                    for i in 0..o.len() {
                        o[i] = src.get([xs[i] as f64, ys[i] as f64, zs[i] as f64, ws[i] as f64]) as f32;
                    }
                }));
                flush(pend, &mut out, &mut log, &mut rows);
            }

            // The fBm with its gradient (`Fractal::fill2_d`, `fill3_d`; no peer has one):
            // mnoise's rows alone, each with gradient buffers of its own (the checksum is
            // of the values).
            if oct != 1 {
                for dim in [2usize, 3] {
                    let w = format!("scat{dim} {nm} {tag} deriv");
                    let mut pend: Vec<Pending> = Vec::new();
                    let mut g: [Vec<f32>; 3] = std::array::from_fn(|_| vec![0.0; n]);
                    let api = if dim == 2 { "Fractal::fill2_d" } else { "Fractal::fill3_d" };
                    let fill = move |o: &mut [f32]| {
                        let [a, b, c] = &mut g;
                        if dim == 2 { fr.fill2_d(xs, ys, o, [a, b]) } else { fr.fill3_d(xs, ys, zs, o, [a, b, c]) }
                            .unwrap()
                    };
                    pend.extend(mnoise_rows(&w, api, None, fill.clone()));
                    pend.extend(two_vectors_row(&w, api, fill));
                    flush(pend, &mut out, &mut log, &mut rows);
                }
            }

            // Every hash source on every path this CPU has (one octave, 4096 points): the
            // fill with a dispatch cap and a `HashSource`; the name says what runs.
            if oct == 1 && n == 4096 {
                use mnoise::{Dispatch as D, HashSource as H};
                // The build's lanes are named by the build (SSE2 on the default target).
                let lanes = if cfg!(target_feature = "avx512f") {
                    "build AVX-512"
                } else if cfg!(target_feature = "avx2") {
                    "build AVX2"
                } else {
                    "SSE2"
                };
                let named = |what: &str| -> &'static str { Box::leak(format!("{lanes} {what}").into_boxed_str()) };
                // (The SSE2 lanes hash two vectors side by side in 16-bit lanes; AVX builds'
                // own lanes in `f32`.)
                let compute = if cfg!(target_feature = "avx") { "f32 compute" } else { "i16 compute" };
                let sources: [(&str, D, H); 7] = [
                    (named(compute), D::Build, H::Compute),
                    (named("memory table, scalar loads"), D::Build, H::Table),
                    ("AVX2 i16 compute", D::Avx2, H::Compute),
                    ("AVX2 memory table, gathers", D::Avx2, H::Table),
                    ("AVX-512BW i16 compute", D::Avx512, H::Compute),
                    ("AVX-512 memory table, gathers", D::Avx512, H::Table),
                    ("AVX-512 VBMI register table", D::Avx512Vbmi, H::Compute),
                ];
                for dim in 1..=4 {
                    let w = format!("sources {dim}D {nm}");
                    let mut pend: Vec<Pending> = Vec::new();
                    // (Only the paths this CPU and build reach: a row must be what it says.)
                    for (name, cap, h) in sources.into_iter().filter(|s| mnoise::limit_dispatch(s.1) == s.1) {
                        pend.push(bench(&w, name, "fillN_with + limit_dispatch", None, move |o| {
                            mnoise::limit_dispatch(cap);
                            match dim {
                                1 => mnoise::fill1_with(h, xs, o),
                                2 => mnoise::fill2_with(h, xs, ys, o),
                                3 => mnoise::fill3_with(h, xs, ys, zs, o),
                                _ => mnoise::fill4_with(h, xs, ys, zs, ws, o),
                            }
                            .unwrap();
                            mnoise::limit_dispatch(D::Avx512Vbmi);
                        }));
                    }
                    mnoise::limit_dispatch(D::Avx512Vbmi);
                    flush(pend, &mut out, &mut log, &mut rows);
                }
            }
        }
    }

    // ---------------- table
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| c.lines().find(|l| l.starts_with("model name")).map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string()))
        .unwrap_or_else(|| "unknown".into());
    println!("CPU: {cpu}; RUSTFLAGS at build time: {:?}", option_env!("RUSTFLAGS").unwrap_or(""));
    println!(
        "quick-noise StaticArch = {}, runtime-detected = {}; mnoise fills: {:?}, {} vectors side by side on AVX-512 VBMI in 1D-3D (build lanes {build}); \"mnoise (AVX-512BW cap)\", \"mnoise (AVX2 cap)\": the same fill with limit_dispatch(Avx512), limit_dispatch(Avx2); \"mnoise (2 vectors)\": with set_avx512_vectors(2)",
        qn_static(),
        qn_detected(),
        mnoise::dispatch(),
        mnoise::set_avx512_vectors(0),
    );
    println!("best of {RUNS} rounds, each running every implementation of a workload once; ratio = peer ns / mnoise ns (>1: mnoise faster); in the `sources` workloads, ns / the first row's ns\n");
    println!("| workload | implementation | API | ns/sample | ratio | checksum (run 1) | 9 runs same | max abs at lattice pts |");
    println!("|---|---|---|---:|---:|---:|:-:|---:|");
    // The ratio's base: the workload's `mnoise` row, or (the `sources` workloads) its first.
    let mut base = f64::NAN;
    let mut last = "";
    for r in rows.iter().filter(|r| !r.ns.is_nan()) {
        if r.workload != last {
            last = &r.workload;
            base = r.ns;
        }
        if r.name == "mnoise" {
            base = r.ns;
        }
        println!(
            "| {} | {} | `{}` | {:.3} | {:.2} | {:.4} | {} | {} |",
            r.workload,
            r.name,
            r.api,
            r.ns,
            r.ns / base,
            r.checksum,
            if r.stable { "yes" } else { "NO" },
            r.lattice0.map(|v| format!("{v:.2e}")).unwrap_or_else(|| "-".into())
        );
    }
}
