//! Instruction-count probe: the scalar functions on 64 points each, between calls to a
//! marker function, so that `tools/count.py` (which runs this binary under QEMU with every
//! executed instruction logged) can count the instructions of each case. Prints the case
//! names in order; the instructions are counted outside the binary, not here.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use mnoise::{compute, table};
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
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::wfi();
    }
}
