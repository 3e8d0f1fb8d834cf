//! The picture gallery: writes PNG images of mnoise and the noises it is compared with,
//! then prints a small throughput table.
//!
//! `cargo run --release --example gallery [FOLDER]` (default `target/gallery`).

use mnoise::perlin::{Original, corner, improved};
use mnoise::wide::{f32x4, f32x8};
use mnoise::{Fractal, FractalKind, Grid, HashSource, shaders};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

const SIZE: usize = 256;

fn gray(v: f32) -> [u8; 3] {
    let g = (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    [g, g, g]
}

fn rgb(c: [f32; 3]) -> [u8; 3] {
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
}

fn save(dir: &Path, name: &str, w: usize, h: usize, px: &[[u8; 3]]) -> PathBuf {
    let path = dir.join(name);
    let file = std::fs::File::create(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), w as u32, h as u32);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().expect("PNG header");
    writer
        .write_image_data(px.as_flattened())
        .expect("PNG data");
    path
}

/// An image of `f` over `[0, span)^2`, one pixel per `span / SIZE`.
fn image(span: f32, f: impl Fn(f32, f32) -> [u8; 3]) -> Vec<[u8; 3]> {
    let mut px = Vec::with_capacity(SIZE * SIZE);
    for j in 0..SIZE {
        for i in 0..SIZE {
            let s = span / SIZE as f32;
            px.push(f(i as f32 * s, j as f32 * s));
        }
    }
    px
}

fn main() {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "target/gallery".into()),
    );
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut written = Vec::new();

    // The paper's comparison: the same region in four noises, side by side.
    let orig = Original::new();
    let span = 8.0;
    type Panel<'a> = (&'static str, Box<dyn Fn(f32, f32) -> f32 + 'a>);
    let panels: [Panel; 4] = [
        ("Perlin 1985", Box::new(|x, y| orig.noise2(x, y) / 0.7)),
        (
            "Perlin 2002",
            Box::new(|x, y| improved::noise3(x.into(), y.into(), 0.37) as f32),
        ),
        ("corner gradients, Perlin hash", Box::new(corner::noise2)),
        ("mNoise", Box::new(mnoise::noise2)),
    ];
    let imgs: Vec<Vec<[u8; 3]>> = panels
        .iter()
        .map(|(_, f)| image(span, |x, y| gray(0.5 + 0.5 * f(x, y))))
        .collect();
    let gap = 4;
    let w = 4 * SIZE + 3 * gap;
    let mut px = vec![[255u8; 3]; w * SIZE];
    for (k, img) in imgs.iter().enumerate() {
        for j in 0..SIZE {
            for i in 0..SIZE {
                px[j * w + k * (SIZE + gap) + i] = img[j * SIZE + i];
            }
        }
    }
    written.push(save(&dir, "comparison.png", w, SIZE, &px));

    // A 2D slice of 3D noise, filled as a grid (bit-identical to noise3 per pixel).
    let grid = Grid::new([SIZE, SIZE, 1])
        .with_step([span / SIZE as f32, span / SIZE as f32, 0.0])
        .with_origin([0.0, 0.0, 7.3]);
    let mut out = vec![0.0; SIZE * SIZE];
    mnoise::fill_grid3(&grid, &mut out).expect("grid size");
    let px: Vec<[u8; 3]> = out.iter().map(|&v| gray(0.5 + v / 3.0)).collect();
    written.push(save(&dir, "slice3d.png", SIZE, SIZE, &px));

    let px = image(span, |x, y| gray(shaders::turbulence(x, y, 0.7)));
    written.push(save(&dir, "turbulence.png", SIZE, SIZE, &px));
    let px = image(4.0, |x, y| gray(0.5 + 0.5 * Fractal::fbm(6).eval2(x, y)));
    written.push(save(&dir, "fbm.png", SIZE, SIZE, &px));
    let px = image(2.0, |x, y| rgb(shaders::wood(x - 1.0, y - 1.0, 0.3)));
    written.push(save(&dir, "wood.png", SIZE, SIZE, &px));
    let px = image(4.0, |x, y| rgb(shaders::marble(x, y, 0.5)));
    written.push(save(&dir, "marble.png", SIZE, SIZE, &px));

    // A lit terrain: a heightmap of fBm (6 octaves, one grid fill with derivatives), shaded
    // with normals from the analytic gradient: n = (-h*dh/dx, -h*dh/dy, 1), normalized.
    let terrain = Fractal::fbm(6).with_gain(0.5);
    let step = 4.0 / SIZE as f32;
    let tg = Grid::new([SIZE, SIZE])
        .with_step([step; 2])
        .with_origin([1.3, 0.7]);
    let (mut hgt, mut dx, mut dy) = (
        vec![0.0; SIZE * SIZE],
        vec![0.0; SIZE * SIZE],
        vec![0.0; SIZE * SIZE],
    );
    terrain
        .fill_grid2_d(&tg, &mut hgt, [&mut dx, &mut dy])
        .expect("grid size");
    let relief = 0.6;
    let light = {
        let l = [-0.6f32, -0.5, 0.62];
        let n = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
        l.map(|c| c / n)
    };
    let shade = |h: f32, gx: f32, gy: f32| -> [u8; 3] {
        let nrm = [-relief * gx, -relief * gy, 1.0];
        let len = (nrm[0] * nrm[0] + nrm[1] * nrm[1] + 1.0).sqrt();
        let lam = ((nrm[0] * light[0] + nrm[1] * light[1] + nrm[2] * light[2]) / len).max(0.0);
        // Colour by height: water, grass, rock, snow.
        let base = if h < -0.15 {
            [0.20, 0.35, 0.60]
        } else if h < 0.15 {
            [0.30, 0.55, 0.25]
        } else if h < 0.4 {
            [0.50, 0.45, 0.38]
        } else {
            [0.95, 0.95, 0.97]
        };
        rgb(base.map(|c| c * (0.25 + 0.75 * lam)))
    };
    let px: Vec<[u8; 3]> = (0..SIZE * SIZE)
        .map(|i| shade(hgt[i], dx[i], dy[i]))
        .collect();
    written.push(save(&dir, "terrain.png", SIZE, SIZE, &px));

    // Plain fBm against derivative-damped fBm (Quilez), same octaves, shaded the same way.
    let damped = Fractal::new(FractalKind::DampedFbm, 6);
    let mut px = vec![[255u8; 3]; (2 * SIZE + 4) * SIZE];
    for (k, f) in [Fractal::fbm(6), damped].iter().enumerate() {
        f.fill_grid2_d(&tg, &mut hgt, [&mut dx, &mut dy])
            .expect("grid size");
        // The damped kind has no analytic gradient: shade both with central differences of
        // the height map, so the two panels are lit alike.
        for j in 0..SIZE {
            for i in 0..SIZE {
                let at = |a: usize, b: usize| hgt[b.min(SIZE - 1) * SIZE + a.min(SIZE - 1)];
                let gx = (at(i + 1, j) - at(i.saturating_sub(1), j)) / (2.0 * step);
                let gy = (at(i, j + 1) - at(i, j.saturating_sub(1))) / (2.0 * step);
                px[j * (2 * SIZE + 4) + k * (SIZE + 4) + i] = shade(hgt[j * SIZE + i], gx, gy);
            }
        }
    }
    written.push(save(&dir, "damped.png", 2 * SIZE + 4, SIZE, &px));

    // The period made visible: two by two periods of 2D noise, period lines in red.
    let px_per_unit = 4;
    let side = 2 * mnoise::PERIOD as usize * px_per_unit;
    let mut px = Vec::with_capacity(side * side);
    for j in 0..side {
        for i in 0..side {
            let (x, y) = (i as f32 / px_per_unit as f32, j as f32 / px_per_unit as f32);
            let line = i % (61 * px_per_unit) == 0 || j % (61 * px_per_unit) == 0;
            px.push(if line {
                [220, 30, 30]
            } else {
                gray(0.5 + 0.5 * mnoise::noise2(x, y))
            });
        }
    }
    written.push(save(&dir, "tiling.png", side, side, &px));

    println!("wrote:");
    for p in &written {
        println!("  {}", p.display());
    }
    println!(
        "(comparison.png, left to right: {})",
        panels.map(|p| p.0).join(" | ")
    );

    throughput();
}

/// Samples per second of each path on this machine: wall clock, one thread, a rough
/// impression (the benchmarks are the measurement).
fn throughput() {
    const N: usize = 1 << 16;
    let xs: Vec<f32> = (0..N)
        .map(|i| (i as f32 * 0.618_034) % 97.0 - 48.0)
        .collect();
    let ys: Vec<f32> = xs.iter().map(|x| x * 0.7 + 3.1).collect();
    let zs: Vec<f32> = xs.iter().map(|x| x * 1.3 - 2.2).collect();
    let mut out = vec![0.0f32; N];
    let time = |f: &mut dyn FnMut() -> f32| {
        f();
        let mut best = f64::MAX;
        for _ in 0..5 {
            let t = Instant::now();
            black_box(f());
            best = best.min(t.elapsed().as_secs_f64());
        }
        N as f64 / best / 1e6
    };
    println!("\nthroughput on this machine (Msamples/s, best of 5, one thread):");
    println!("  {:<24} {:>8} {:>8}", "path", "2D", "3D");
    macro_rules! lanes {
        ($V:ident, $W:literal, $m:path, $f2:ident, $f3:ident) => {{
            use $m as m;
            let two = time(&mut || {
                let mut acc = $V::splat(0.0);
                for i in (0..N).step_by($W) {
                    let x = $V::from(*xs[i..].first_chunk::<$W>().unwrap());
                    let y = $V::from(*ys[i..].first_chunk::<$W>().unwrap());
                    acc += m::$f2(x, y);
                }
                acc.reduce_add()
            });
            let three = time(&mut || {
                let mut acc = $V::splat(0.0);
                for i in (0..N).step_by($W) {
                    let x = $V::from(*xs[i..].first_chunk::<$W>().unwrap());
                    let y = $V::from(*ys[i..].first_chunk::<$W>().unwrap());
                    let z = $V::from(*zs[i..].first_chunk::<$W>().unwrap());
                    acc += m::$f3(x, y, z);
                }
                acc.reduce_add()
            });
            (two, three)
        }};
    }
    let rows: Vec<(&str, (f64, f64))> = vec![
        (
            "scalar compute",
            (
                time(&mut || {
                    xs.iter()
                        .zip(&ys)
                        .map(|(&x, &y)| mnoise::noise2(x, y))
                        .sum()
                }),
                time(&mut || (0..N).map(|i| mnoise::noise3(xs[i], ys[i], zs[i])).sum()),
            ),
        ),
        (
            "scalar table",
            (
                time(&mut || {
                    xs.iter()
                        .zip(&ys)
                        .map(|(&x, &y)| mnoise::table::noise2(x, y))
                        .sum()
                }),
                time(&mut || {
                    (0..N)
                        .map(|i| mnoise::table::noise3(xs[i], ys[i], zs[i]))
                        .sum()
                }),
            ),
        ),
        (
            "x4 compute",
            lanes!(f32x4, 4, mnoise::compute, noise2_x4, noise3_x4),
        ),
        (
            "x4 table",
            lanes!(f32x4, 4, mnoise::table, noise2_x4, noise3_x4),
        ),
        (
            "x8 compute",
            lanes!(f32x8, 8, mnoise::compute, noise2_x8, noise3_x8),
        ),
        (
            "x8 table",
            lanes!(f32x8, 8, mnoise::table, noise2_x8, noise3_x8),
        ),
        (
            "batch fill (compute)",
            (
                time(&mut || {
                    mnoise::fill2_with(HashSource::Compute, &xs, &ys, &mut out).unwrap();
                    out[7]
                }),
                time(&mut || {
                    mnoise::fill3_with(HashSource::Compute, &xs, &ys, &zs, &mut out).unwrap();
                    out[7]
                }),
            ),
        ),
        (
            "batch fill (table)",
            (
                time(&mut || {
                    mnoise::fill2_with(HashSource::Table, &xs, &ys, &mut out).unwrap();
                    out[7]
                }),
                time(&mut || {
                    mnoise::fill3_with(HashSource::Table, &xs, &ys, &zs, &mut out).unwrap();
                    out[7]
                }),
            ),
        ),
        (
            "grid fill, step 1/16",
            (
                time(&mut || {
                    mnoise::fill_grid2(
                        &Grid::new([256, 256])
                            .with_step([1.0 / 16.0; 2])
                            .with_origin([0.5, 0.5]),
                        &mut out,
                    )
                    .unwrap();
                    out[7]
                }),
                time(&mut || {
                    mnoise::fill_grid3(
                        &Grid::new([64, 32, 32])
                            .with_step([1.0 / 16.0; 3])
                            .with_origin([0.5; 3]),
                        &mut out,
                    )
                    .unwrap();
                    out[7]
                }),
            ),
        ),
        (
            "Perlin improved (f64)",
            (
                time(&mut || {
                    (0..N)
                        .map(|i| improved::noise3(xs[i].into(), ys[i].into(), 0.0) as f32)
                        .sum()
                }),
                time(&mut || {
                    (0..N)
                        .map(|i| improved::noise3(xs[i].into(), ys[i].into(), zs[i].into()) as f32)
                        .sum()
                }),
            ),
        ),
    ];
    for (name, (a, b)) in rows {
        println!("  {name:<24} {a:>8.1} {b:>8.1}");
    }
    println!(
        "(built with RUSTFLAGS={:?})",
        option_env!("RUSTFLAGS").unwrap_or("")
    );
}
