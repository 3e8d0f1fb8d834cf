//! The "using noise" examples: 3D noise, 3D turbulence, wood and marble, as functions of a
//! point returning a value or an RGB colour (components in `[0, 1]`).
//!
//! They follow the classic formulations of Perlin ("An Image Synthesizer", SIGGRAPH 1985)
//! that Olano's paper evaluates with modified noise: turbulence as a sum of `|noise|`
//! octaves, marble as a sine of `x` perturbed by turbulence, wood as rings around the z
//! axis perturbed by noise. The constants and colours are this crate's choice. Results are
//! deterministic on every target (`libm`'s `sinf` and `sqrtf` are plain software).

use crate::Fractal;

/// 3D modified noise, `[-1.5, 1.5]` (the same as [`noise3`](crate::noise3)).
#[inline]
#[must_use]
pub fn noise(x: f32, y: f32, z: f32) -> f32 {
    crate::noise3(x, y, z)
}

/// Perlin's turbulence of 3D noise, 4 octaves (lacunarity 2, gain 0.5), normalized to
/// `[0, 1]`: [`Fractal::turbulence`]`(4).with_lacunarity(2.0)`.
#[inline]
#[must_use]
pub fn turbulence(x: f32, y: f32, z: f32) -> f32 {
    // Perlin's dyadic octaves, not the constructors' default lacunarity.
    Fractal::turbulence(4).with_lacunarity(2.0).eval3(x, y, z)
}

fn mix(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
    ]
}

fn clamp01(v: f32) -> f32 {
    if v > 1.0 {
        1.0
    } else if v >= 0.0 {
        v
    } else {
        0.0
    }
}

/// Marble: veins where `sin(3x + 12 turbulence)` is low, white stone elsewhere.
/// NaN input gives a NaN colour.
#[inline]
#[must_use]
pub fn marble(x: f32, y: f32, z: f32) -> [f32; 3] {
    const VEIN: [f32; 3] = [0.16, 0.14, 0.22];
    const STONE: [f32; 3] = [0.94, 0.92, 0.88];
    let t = turbulence(x, y, z);
    let s = 0.5 + 0.5 * libm::sinf(3.0 * x + 12.0 * t);
    // Sharpen the veins: most of the surface is stone.
    let s = 1.0 - (1.0 - s) * (1.0 - s) * (1.0 - s);
    mix(VEIN, STONE, s).map(|c| if c.is_nan() { c } else { clamp01(c) })
}

/// Wood: growth rings around the z axis, `fract(8 r + 2 noise)` with `r` the distance from
/// the axis, early wood light and late wood dark. NaN input gives a NaN colour.
#[inline]
#[must_use]
pub fn wood(x: f32, y: f32, z: f32) -> [f32; 3] {
    const EARLY: [f32; 3] = [0.87, 0.66, 0.42];
    const LATE: [f32; 3] = [0.52, 0.30, 0.14];
    let r = libm::sqrtf(x * x + y * y);
    let g = 8.0 * r + 2.0 * crate::noise3(x * 2.0, y * 2.0, z * 0.5);
    let ring = g - libm::floorf(g);
    // Late wood is a thin band at the end of each ring.
    let t = ring * ring * ring * ring;
    mix(EARLY, LATE, t).map(|c| if c.is_nan() { c } else { clamp01(c) })
}
