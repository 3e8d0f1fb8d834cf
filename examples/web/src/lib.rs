//! mnoise for a web page: `extern "C"` exports over the module's linear memory, no binding
//! generator. The page (`www/main.js`) calls `frame` and reads the RGBA pixels it returns a
//! pointer to; the `noiseN_bits` exports take and return f32 bit patterns, so a test can
//! compare the browser's results with the conformance data exactly (NaN payloads included).
//!
//! Exporting needs `#[unsafe(no_mangle)]` (an unsafe attribute: symbol names must not
//! clash, and these are unique); there is no other unsafe code here, and none in mnoise.

use mnoise::{Fractal, Grid, shaders};
use std::sync::Mutex;

/// The frame buffer: RGBA pixels, and the noise field they are drawn from.
struct Frame {
    rgba: Vec<u32>,
    field: Vec<f32>,
}

static FRAME: Mutex<Frame> = Mutex::new(Frame {
    rgba: Vec::new(),
    field: Vec::new(),
});

fn gray(v: f32) -> u32 {
    let g = (v.clamp(0.0, 1.0) * 255.0) as u32;
    0xFF00_0000 | g << 16 | g << 8 | g
}

fn rgb(c: [f32; 3]) -> u32 {
    let b = |v: f32| (v.clamp(0.0, 1.0) * 255.0) as u32;
    0xFF00_0000 | b(c[2]) << 16 | b(c[1]) << 8 | b(c[0])
}

/// Renders one `w` x `h` frame at time `t` and returns the address of its RGBA pixels
/// (valid until the next call). `mode`: 0 a 2D slice of 3D noise moving through z, 1 fBm
/// of 3D noise with `octaves` octaves, 2 wood, 3 marble. `freq` is in lattice cells per
/// 100 pixels.
#[unsafe(no_mangle)]
pub extern "C" fn frame(mode: u32, w: u32, h: u32, t: f32, freq: f32, octaves: u32) -> *const u32 {
    let (w, h) = (w.clamp(1, 4096) as usize, h.clamp(1, 4096) as usize);
    let step = freq / 100.0;
    let mut f = FRAME.lock().unwrap_or_else(|e| e.into_inner());
    let Frame { rgba, field } = &mut *f;
    rgba.resize(w * h, 0);
    field.resize(w * h, 0.0);
    let grid = Grid::new([w, h, 1])
        .with_step([step, step, 0.0])
        .with_origin([0.0, 0.0, t]);
    match mode {
        0 => {
            mnoise::fill_grid3(&grid, field).expect("sizes match");
            for (p, v) in rgba.iter_mut().zip(field.iter()) {
                *p = gray(0.5 + v / 3.0);
            }
        }
        1 => {
            Fractal::fbm(octaves)
                .fill_grid3(&grid, field)
                .expect("sizes match");
            for (p, v) in rgba.iter_mut().zip(field.iter()) {
                *p = gray(0.5 + 0.5 * v);
            }
        }
        _ => {
            for j in 0..h {
                for i in 0..w {
                    let (x, y) = (grid.coord(0, i), grid.coord(1, j));
                    rgba[i + w * j] = if mode == 2 {
                        rgb(shaders::wood(x - 1.5, y - 1.0, t))
                    } else {
                        rgb(shaders::marble(x, y, t))
                    };
                }
            }
        }
    }
    rgba.as_ptr()
}

/// 4 where this build uses simd128 vectors, 1 where it runs `wide`'s scalar fallback.
#[unsafe(no_mangle)]
pub extern "C" fn simd_lanes() -> u32 {
    if cfg!(target_feature = "simd128") {
        4
    } else {
        1
    }
}

macro_rules! bits_exports {
    ($($name:ident: $f:ident($($x:ident),+);)*) => {$(
        #[doc = concat!("`mnoise::", stringify!($f), "` on f32 bit patterns, returning the result's bits.")]
        #[unsafe(no_mangle)]
        pub extern "C" fn $name($($x: u32),+) -> u32 {
            mnoise::$f($(f32::from_bits($x)),+).to_bits()
        }
    )*};
}

bits_exports! {
    noise1_bits: noise1(x);
    noise2_bits: noise2(x, y);
    noise3_bits: noise3(x, y, z);
    noise4_bits: noise4(x, y, z, w);
}

/// The 8-lane path and the batch fill at one point (`dim` 1 to 4), as bits: the browser
/// test checks them as well as the scalar exports.
#[unsafe(no_mangle)]
pub extern "C" fn lanes_bits(dim: u32, x: u32, y: u32, z: u32, w: u32) -> u32 {
    use mnoise::wide::f32x8;
    let v = [x, y, z, w].map(|b| f32x8::splat(f32::from_bits(b)));
    let lane = match dim {
        1 => mnoise::noise1_x8(v[0]),
        2 => mnoise::noise2_x8(v[0], v[1]),
        3 => mnoise::noise3_x8(v[0], v[1], v[2]),
        _ => mnoise::noise4_x8(v[0], v[1], v[2], v[3]),
    }
    .to_array()[5];
    let c = [x, y, z, w].map(|b| [f32::from_bits(b); 3]);
    let mut out = [0.0f32; 3];
    let r = match dim {
        1 => mnoise::fill1(&c[0], &mut out),
        2 => mnoise::fill2(&c[0], &c[1], &mut out),
        3 => mnoise::fill3(&c[0], &c[1], &c[2], &mut out),
        _ => mnoise::fill4(&c[0], &c[1], &c[2], &c[3], &mut out),
    };
    // The two must agree (NaN with NaN); a disagreement returns a marker no noise value
    // has (a signalling NaN with payload 0xBAD).
    let same = |a: f32, b: f32| (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits();
    if r.is_err() || !same(lane, out[2]) {
        0x7F80_0BAD
    } else {
        lane.to_bits()
    }
}

/// Component `k` of the value and gradient at one point (`dim` 1 to 4; `k` 0 the value,
/// `k` 1..=dim the derivative along axis `k - 1`), as bits, from the scalar `noiseN_d`
/// after checking it against the 8-lane `ModifiedNoise::noiseN_d` and the derivative batch
/// fill (a disagreement returns the marker of `lanes_bits`).
#[unsafe(no_mangle)]
pub extern "C" fn dnoise_bits(dim: u32, k: u32, x: u32, y: u32, z: u32, w: u32) -> u32 {
    use mnoise::ModifiedNoise;
    use mnoise::wide::f32x8;
    let p = [x, y, z, w].map(f32::from_bits);
    let v = p.map(f32x8::splat);
    let n = ModifiedNoise::default();
    let mut scalar = [0f32; 5];
    let mut lane = [0f32; 5];
    let mut put = |s: (f32, &[f32]), l: (f32x8, &[f32x8])| {
        scalar[0] = s.0;
        scalar[1..=s.1.len()].copy_from_slice(s.1);
        lane[0] = l.0.to_array()[3];
        for (o, c) in lane[1..].iter_mut().zip(l.1) {
            *o = c.to_array()[3];
        }
    };
    match dim {
        1 => {
            let (s, l) = (mnoise::noise1_d(p[0]), n.noise1_d(v[0]));
            put((s.0, &s.1), (l.0, &l.1));
        }
        2 => {
            let (s, l) = (mnoise::noise2_d(p[0], p[1]), n.noise2_d(v[0], v[1]));
            put((s.0, &s.1), (l.0, &l.1));
        }
        3 => {
            let s = mnoise::noise3_d(p[0], p[1], p[2]);
            let l = n.noise3_d(v[0], v[1], v[2]);
            put((s.0, &s.1), (l.0, &l.1));
        }
        _ => {
            let s = mnoise::noise4_d(p[0], p[1], p[2], p[3]);
            let l = n.noise4_d(v[0], v[1], v[2], v[3]);
            put((s.0, &s.1), (l.0, &l.1));
        }
    }
    // The batch fill with derivatives, on 3 copies of the point (a tail).
    let c = p.map(|v| [v; 3]);
    let mut out = [0f32; 3];
    let mut g = [[0f32; 3]; 4];
    let [g0, g1, g2, g3] = &mut g;
    let r = match dim {
        1 => n.fill1_d(&c[0], &mut out, [g0]),
        2 => n.fill2_d(&c[0], &c[1], &mut out, [g0, g1]),
        3 => n.fill3_d(&c[0], &c[1], &c[2], &mut out, [g0, g1, g2]),
        _ => n.fill4_d(&c[0], &c[1], &c[2], &c[3], &mut out, [g0, g1, g2, g3]),
    };
    let mut fill = [out[2], 0.0, 0.0, 0.0, 0.0];
    for (o, c) in fill[1..].iter_mut().zip(&g) {
        *o = c[2];
    }
    let same = |a: f32, b: f32| (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits();
    let k = (k as usize).min(dim.clamp(1, 4) as usize);
    if r.is_err() || !same(scalar[k], lane[k]) || !same(scalar[k], fill[k]) {
        0x7F80_0BAD
    } else {
        scalar[k].to_bits()
    }
}
