//! Instruction-count probe: the scalar functions on 64 points each, and the batch fills of
//! the same 64 points, between calls to a marker function, so that `tools/count.py` (which
//! runs this binary under QEMU with every executed instruction logged) can count the
//! instructions of each case. Prints the case names in order; the instructions are counted
//! outside the binary, not here.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use mnoise::{HashSource, ModifiedNoise, compute, table};
use panic_semihosting as _;

const N: usize = 64;

/// The marker: `tools/count.py` splits the instruction log at each call of this function.
#[inline(never)]
#[unsafe(no_mangle)]
pub extern "C" fn mnoise_count_mark(case: u32) {
    black_box(case);
}

/// Runs `f` on the N points between two marks.
#[inline(always)]
fn case(name: &str, k: &mut u32, p: &[[f32; 4]; N], f: impl Fn([f32; 4]) -> f32) {
    hprintln!("{}", name);
    let mut acc = 0.0f32;
    mnoise_count_mark(*k);
    for q in p {
        acc += f(*black_box(q));
    }
    mnoise_count_mark(*k + 1);
    black_box(acc);
    *k += 2;
}

/// Runs the fill `f` once on the N points (as four coordinate arrays) between two marks.
#[inline(always)]
fn fill_case(
    name: &str,
    source: &str,
    k: &mut u32,
    c: &[[f32; N]; 4],
    mut f: impl FnMut(&[[f32; N]; 4], &mut [f32; N]) -> Result<(), mnoise::LengthMismatch>,
) {
    hprintln!("{} {} (per point)", name, source);
    let mut out = [0.0f32; N];
    mnoise_count_mark(*k);
    let r = f(black_box(c), &mut out);
    mnoise_count_mark(*k + 1);
    black_box(out);
    assert!(r.is_ok(), "{name}: equal lengths");
    *k += 2;
}

#[entry]
fn main() -> ! {
    // Points in [-100, 100) from a fixed LCG (outside the counted code).
    let mut s = 0x2545_f491u32;
    let mut next = || {
        s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (s >> 8) as f32 / (1u32 << 24) as f32 * 200.0 - 100.0
    };
    let mut p = [[0.0f32; 4]; N];
    for q in p.iter_mut() {
        *q = [next(), next(), next(), next()];
    }
    let k = &mut 0;
    case("baseline (loop only)", k, &p, |q| q[0]);
    case("noise1 compute", k, &p, |q| compute::noise1(q[0]));
    case("noise1 table", k, &p, |q| table::noise1(q[0]));
    case("noise2 compute", k, &p, |q| compute::noise2(q[0], q[1]));
    case("noise2 table", k, &p, |q| table::noise2(q[0], q[1]));
    case("noise3 compute", k, &p, |q| {
        compute::noise3(q[0], q[1], q[2])
    });
    case("noise3 table", k, &p, |q| table::noise3(q[0], q[1], q[2]));
    case("noise4 compute", k, &p, |q| {
        compute::noise4(q[0], q[1], q[2], q[3])
    });
    case("noise4 table", k, &p, |q| {
        table::noise4(q[0], q[1], q[2], q[3])
    });
    let mut c = [[0.0f32; N]; 4];
    for (i, q) in p.iter().enumerate() {
        for a in 0..4 {
            c[a][i] = q[a];
        }
    }
    for (name, h) in [
        ("compute", HashSource::Compute),
        ("table", HashSource::Table),
    ] {
        fill_case("fill1", name, k, &c, |c, o| mnoise::fill1_with(h, &c[0], o));
        fill_case("fill2", name, k, &c, |c, o| {
            mnoise::fill2_with(h, &c[0], &c[1], o)
        });
        fill_case("fill3", name, k, &c, |c, o| {
            mnoise::fill3_with(h, &c[0], &c[1], &c[2], o)
        });
        fill_case("fill4", name, k, &c, |c, o| {
            mnoise::fill4_with(h, &c[0], &c[1], &c[2], &c[3], o)
        });
    }
    // With the gradient (its components written to a scratch array, one axis after the
    // other: the gradient fills take one output slice per axis).
    let mut g = [[0.0f32; N]; 4];
    for (name, h) in [
        ("compute", HashSource::Compute),
        ("table", HashSource::Table),
    ] {
        let n = ModifiedNoise::new(0).with_hash(h);
        fill_case("fill1_d", name, k, &c, |c, o| {
            let [g0, ..] = &mut g;
            n.fill1_d(&c[0], o, [g0])
        });
        fill_case("fill2_d", name, k, &c, |c, o| {
            let [g0, g1, ..] = &mut g;
            n.fill2_d(&c[0], &c[1], o, [g0, g1])
        });
        fill_case("fill3_d", name, k, &c, |c, o| {
            let [g0, g1, g2, _] = &mut g;
            n.fill3_d(&c[0], &c[1], &c[2], o, [g0, g1, g2])
        });
        fill_case("fill4_d", name, k, &c, |c, o| {
            let [g0, g1, g2, g3] = &mut g;
            n.fill4_d(&c[0], &c[1], &c[2], &c[3], o, [g0, g1, g2, g3])
        });
    }
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::wfi();
    }
}
