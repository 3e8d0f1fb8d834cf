//! mnoise inside a noise-rs graph (feature `noise`): `noise::Fbm::<ModifiedNoise>` and a
//! `Billow` over it, mapped by noise-rs's `PlaneMapBuilder` and written as a greyscale PNG.
//!
//! `cargo run --release --features noise --example noise_rs` writes
//! `target/gallery/noise_rs_fbm.png` and prints its path.

use mnoise::ModifiedNoise;
use noise::utils::{NoiseMapBuilder, PlaneMapBuilder};
use noise::{Billow, Fbm, MultiFractal, NoiseFn};

const W: usize = 384;
const H: usize = 256;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // noise-rs's own fBm, with mnoise as its source: octave `i` gets seed `seed + i`.
    let fbm = Fbm::<ModifiedNoise>::new(7)
        .set_octaves(5)
        .set_frequency(1.0);
    // The same source as a billow, for the lower half.
    let billow = Billow::<ModifiedNoise>::new(7).set_octaves(4);
    // The source is the crate's noise, rounded to f32: its first octave is `noise2`.
    let source = ModifiedNoise::new(7);
    assert_eq!(
        source.get([0.3, 0.6]),
        f64::from(source.noise2(0.3f32, 0.6))
    );

    let top = PlaneMapBuilder::new(&fbm)
        .set_size(W, H / 2)
        .set_x_bounds(0.0, 12.0)
        .set_y_bounds(0.0, 4.0)
        .build();
    let bottom = PlaneMapBuilder::new(&billow)
        .set_size(W, H / 2)
        .set_x_bounds(0.0, 12.0)
        .set_y_bounds(4.0, 8.0)
        .build();
    let mut px = Vec::with_capacity(W * H);
    for (map, rows) in [(&top, H / 2), (&bottom, H / 2)] {
        for y in 0..rows {
            for x in 0..W {
                let v = map.get_value(x, y);
                px.push((((v.clamp(-1.0, 1.0) + 1.0) * 0.5) * 255.0).round() as u8);
            }
        }
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/gallery");
    std::fs::create_dir_all(&dir)?;
    let path = dir.join("noise_rs_fbm.png");
    let file = std::fs::File::create(&path)?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), W as u32, H as u32);
    enc.set_color(png::ColorType::Grayscale);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header()?.write_image_data(&px)?;
    let mean = px.iter().map(|&p| f64::from(p)).sum::<f64>() / px.len() as f64;
    println!(
        "{} ({W}x{H}: noise::Fbm<ModifiedNoise> above, noise::Billow<ModifiedNoise> below; mean grey {mean:.1})",
        path.display()
    );
    Ok(())
}
