//! The `par_*` fills (feature `rayon`) against the serial fills, bit for bit: random points
//! and grids, lengths around and between the split sizes (also lengths that do not divide
//! into parts), tiles, seeds, fractals, gradients; each on rayon's global pool and on pools
//! of 1, 2 and 3 threads (CI runs this file with `RAYON_NUM_THREADS` = 1, 2 and 3, and then
//! on the global pool only).

use mnoise::par::MIN_WORK;
use mnoise::{Fractal, FractalKind, Grid, ModifiedNoise};

/// xorshift64*: a fixed stream, so a failure reproduces.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Mostly points in [-100, 100); one in 64 an arbitrary bit pattern (NaN, infinities,
    /// huge values), so the tails and special values cross the split points too.
    fn coord(&mut self) -> f32 {
        let r = self.next();
        if r.is_multiple_of(64) {
            f32::from_bits((r >> 32) as u32)
        } else {
            ((r >> 40) as f32 / (1u64 << 24) as f32) * 200.0 - 100.0
        }
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

fn same(a: &[f32], b: &[f32], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert_eq!(
            x.to_bits(),
            y.to_bits(),
            "{what}: sample {i} of {}",
            a.len()
        );
    }
}

/// Lengths below, at and above the serial threshold of a fill of `weight` per sample (see
/// `par::MIN_WORK`), and ones that do not divide evenly.
fn lengths(weight: usize) -> Vec<usize> {
    let m = MIN_WORK / weight;
    vec![0, 1, 63, 2 * m - 1, 2 * m, 2 * m + 1, 3 * m + 37, 6 * m + 5]
}

/// Runs `f` on rayon's global pool, and when `RAYON_NUM_THREADS` does not set that pool's
/// size (CI runs this file once per size), on pools of 1, 2 and 3 threads too.
fn on_pools(f: impl Fn() + Sync) {
    f();
    if std::env::var_os("RAYON_NUM_THREADS").is_some() {
        return;
    }
    for threads in 1..=3 {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(&f);
    }
}

#[test]
fn global_pool_has_the_requested_threads() {
    // CI sets RAYON_NUM_THREADS to 1, 2 and 3: check the setting took, so that those runs
    // test what they say.
    if let Ok(n) = std::env::var("RAYON_NUM_THREADS") {
        let n: usize = n.parse().expect("RAYON_NUM_THREADS is a number");
        assert_eq!(rayon::current_num_threads(), n);
    }
}

macro_rules! points_case {
    ($rng:ident, $n:ident, $dim:literal, $par:ident, $fill:ident, [$($x:ident),+]) => {{
        $(let $x: Vec<f32> = (0..$n).map(|_| $rng.coord()).collect();)+
        let noise = ModifiedNoise::new($rng.next() as u32);
        let fractal = Fractal::new(FractalKind::Fbm, 1 + $rng.below(4) as u32).with_seed($rng.next() as u32);
        let what = concat!(stringify!($par), " ", $dim, "D");
        let mut want = [vec![0.0; $n], vec![0.0; $n], vec![0.0; $n]];
        mnoise::$fill($(&$x,)+ &mut want[0]).unwrap();
        noise.$fill($(&$x,)+ &mut want[1]).unwrap();
        fractal.$fill($(&$x,)+ &mut want[2]).unwrap();
        on_pools(|| {
            let mut got = vec![f32::NAN; $n];
            mnoise::$par($(&$x,)+ &mut got).unwrap();
            same(&want[0], &got, what);
            noise.$par($(&$x,)+ &mut got).unwrap();
            same(&want[1], &got, "ModifiedNoise");
            fractal.$par($(&$x,)+ &mut got).unwrap();
            same(&want[2], &got, "Fractal");
        });
    }};
}

macro_rules! points_d_case {
    ($rng:ident, $n:ident, $dim:literal, $par_d:ident, $fill_d:ident, [$($x:ident),+]) => {{
        $(let $x: Vec<f32> = (0..$n).map(|_| $rng.coord()).collect();)+
        let noise = ModifiedNoise::new($rng.next() as u32);
        let fractal = Fractal::new(FractalKind::DampedFbm, 1 + $rng.below(4) as u32);
        let mut want = [vec![0.0; $n], vec![0.0; $n]];
        let mut gw: [[Vec<f32>; $dim]; 2] = core::array::from_fn(|_| core::array::from_fn(|_| vec![0.0; $n]));
        let [w0, w1] = &mut want;
        let [g0, g1] = &mut gw;
        noise.$fill_d($(&$x,)+ w0, g0.each_mut().map(|g| &mut g[..])).unwrap();
        fractal.$fill_d($(&$x,)+ w1, g1.each_mut().map(|g| &mut g[..])).unwrap();
        on_pools(|| {
            let mut got = vec![f32::NAN; $n];
            let mut gg: [Vec<f32>; $dim] = core::array::from_fn(|_| vec![f32::NAN; $n]);
            noise.$par_d($(&$x,)+ &mut got, gg.each_mut().map(|g| &mut g[..])).unwrap();
            same(&want[0], &got, concat!("ModifiedNoise::", stringify!($par_d)));
            for k in 0..$dim {
                same(&gw[0][k], &gg[k], "ModifiedNoise gradient");
            }
            fractal.$par_d($(&$x,)+ &mut got, gg.each_mut().map(|g| &mut g[..])).unwrap();
            same(&want[1], &got, concat!("Fractal::", stringify!($par_d)));
            for k in 0..$dim {
                same(&gw[1][k], &gg[k], "Fractal gradient");
            }
        });
    }};
}

#[test]
fn par_point_fills_equal_the_serial_fills() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    // (The weights per sample of `par::MIN_WORK`'s docs: 1, 2, 4, 8.)
    for n in lengths(1) {
        points_case!(rng, n, 1, par_fill1, fill1, [xs]);
    }
    for n in lengths(2) {
        points_case!(rng, n, 2, par_fill2, fill2, [xs, ys]);
    }
    for n in lengths(4) {
        points_case!(rng, n, 3, par_fill3, fill3, [xs, ys, zs]);
    }
    for n in lengths(8) {
        points_case!(rng, n, 4, par_fill4, fill4, [xs, ys, zs, ws]);
    }
}

#[test]
fn par_point_fills_with_gradient_equal_the_serial_fills() {
    let mut rng = Rng(0xD1B5_4A32_D192_ED03);
    // (Twice the value fills' weights, with a gradient.)
    for n in lengths(2) {
        points_d_case!(rng, n, 1, par_fill1_d, fill1_d, [xs]);
    }
    for n in lengths(4) {
        points_d_case!(rng, n, 2, par_fill2_d, fill2_d, [xs, ys]);
    }
    for n in lengths(8) {
        points_d_case!(rng, n, 3, par_fill3_d, fill3_d, [xs, ys, zs]);
    }
    for n in lengths(16) {
        points_d_case!(rng, n, 4, par_fill4_d, fill4_d, [xs, ys, zs, ws]);
    }
}

/// A random grid of `N` axes with about `total` samples: random spacing (some zero or
/// negative), origin and start, sometimes a start near `i32::MAX` on the last axis (where
/// the split must keep to the whole grid's coordinates) or a tile of a larger grid.
fn random_grid<const N: usize>(rng: &mut Rng, total: usize) -> Grid<N> {
    let side = (total as f64).powf(1.0 / N as f64).ceil() as usize;
    let size: [usize; N] = core::array::from_fn(|_| side / 2 + rng.below(side as u64) as usize + 1);
    let step: [f32; N] = core::array::from_fn(|_| match rng.below(8) {
        0 => 0.0,
        1 => -0.37,
        _ => 1.0 / (1 + rng.below(40)) as f32,
    });
    let origin: [f32; N] = core::array::from_fn(|_| (rng.below(2000) as f32 - 1000.0) * 0.173);
    let mut start: [i32; N] = core::array::from_fn(|_| rng.below(200) as i32 - 100);
    match rng.below(4) {
        0 => start[N - 1] = i32::MAX - rng.below(size[N - 1] as u64 + 3) as i32,
        1 => start[N - 1] = i32::MIN + rng.below(5) as i32,
        _ => {}
    }
    Grid::new(size)
        .with_step(step)
        .with_origin(origin)
        .tile(start, size)
}

macro_rules! grid_case {
    ($rng:ident, $total:expr, $dim:literal, $par:ident, $fill:ident, $par_d:ident, $fill_d:ident) => {{
        let grid: Grid<$dim> = random_grid(&mut $rng, $total);
        let n = grid.len().unwrap();
        let noise = ModifiedNoise::new($rng.next() as u32);
        let fractal = Fractal::new(FractalKind::Ridged, 1 + $rng.below(4) as u32);
        let what = format!("{} {:?}", stringify!($par), grid);
        let mut want: [Vec<f32>; 5] = core::array::from_fn(|_| vec![0.0; n]);
        let mut gw: [[Vec<f32>; $dim]; 2] = core::array::from_fn(|_| core::array::from_fn(|_| vec![0.0; n]));
        let [w0, w1, w2, w3, w4] = &mut want;
        let [g0, g1] = &mut gw;
        mnoise::$fill(&grid, w0).unwrap();
        noise.$fill(&grid, w1).unwrap();
        fractal.$fill(&grid, w2).unwrap();
        noise.$fill_d(&grid, w3, g0.each_mut().map(|g| &mut g[..])).unwrap();
        fractal.$fill_d(&grid, w4, g1.each_mut().map(|g| &mut g[..])).unwrap();
        on_pools(|| {
            let mut got = vec![f32::NAN; n];
            mnoise::$par(&grid, &mut got).unwrap();
            same(&want[0], &got, &what);
            noise.$par(&grid, &mut got).unwrap();
            same(&want[1], &got, &what);
            fractal.$par(&grid, &mut got).unwrap();
            same(&want[2], &got, &what);
            let mut gg: [Vec<f32>; $dim] = core::array::from_fn(|_| vec![f32::NAN; n]);
            noise.$par_d(&grid, &mut got, gg.each_mut().map(|g| &mut g[..])).unwrap();
            same(&want[3], &got, &what);
            for k in 0..$dim {
                same(&gw[0][k], &gg[k], &what);
            }
            fractal.$par_d(&grid, &mut got, gg.each_mut().map(|g| &mut g[..])).unwrap();
            same(&want[4], &got, &what);
            for k in 0..$dim {
                same(&gw[1][k], &gg[k], &what);
            }
        });
    }};
}

#[test]
fn par_grid_fills_equal_the_serial_fills() {
    let mut rng = Rng(0x0123_4567_89AB_CDEF);
    for round in 0..3 {
        // Below the threshold, around it, and several parts (value grid weights: 1, 1, 2,
        // 4 per sample; the gradient grids weigh more, so they split sooner).
        let times = [1, 2, 5][round];
        let t = |weight: usize| times * MIN_WORK / weight;
        grid_case!(
            rng,
            t(1),
            1,
            par_fill_grid1,
            fill_grid1,
            par_fill_grid1_d,
            fill_grid1_d
        );
        grid_case!(
            rng,
            t(1),
            2,
            par_fill_grid2,
            fill_grid2,
            par_fill_grid2_d,
            fill_grid2_d
        );
        grid_case!(
            rng,
            t(2),
            3,
            par_fill_grid3,
            fill_grid3,
            par_fill_grid3_d,
            fill_grid3_d
        );
        grid_case!(
            rng,
            t(4),
            4,
            par_fill_grid4,
            fill_grid4,
            par_fill_grid4_d,
            fill_grid4_d
        );
    }
}

#[test]
fn par_fills_refuse_what_the_serial_fills_refuse() {
    let xs = vec![0.5; 3 * MIN_WORK];
    let ys = vec![0.5; 3 * MIN_WORK - 1];
    let mut out = vec![7.0; 3 * MIN_WORK];
    let e = mnoise::par_fill2(&xs, &ys, &mut out).unwrap_err();
    assert_eq!(e.function, "par_fill2");
    assert_eq!(&e.inputs[..2], &[3 * MIN_WORK, 3 * MIN_WORK - 1]);
    assert!(out.iter().all(|&v| v == 7.0), "nothing written");

    let grid = Grid::new([300, 300]);
    let mut out = vec![7.0; 300 * 299];
    let e = ModifiedNoise::new(1)
        .par_fill_grid2(&grid, &mut out)
        .unwrap_err();
    assert_eq!(e.function, "ModifiedNoise::par_fill_grid2");
    assert!(out.iter().all(|&v| v == 7.0), "nothing written");

    let mut g = [vec![0.0; 300 * 300], vec![0.0; 300 * 300 - 1]];
    let mut out = vec![7.0; 300 * 300];
    let [a, b] = &mut g;
    let e = Fractal::new(FractalKind::Fbm, 3)
        .par_fill_grid2_d(&grid, &mut out, [a, b])
        .unwrap_err();
    assert_eq!(e.function, "Fractal::par_fill_grid2_d");
    assert!(out.iter().all(|&v| v == 7.0), "nothing written");
}
