//! Question 1: what one evaluation costs, per dimension (1D to 4D), per width (scalar, 4
//! and 8 lanes) and per hash strategy (compute, table). `cargo bench --bench kernels`.
//!
//! Every variant evaluates the same 4096 scattered points into a buffer; before timing,
//! the buffer must equal the scalar reference bit for bit, and after timing its checksum
//! must still be the reference's.

mod common;
use common::{Points, assert_bits, checksum};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mnoise::wide::{f32x4, f32x8};
use mnoise::{compute, table};
use std::hint::black_box;

const N: usize = 4096;

fn scalar(m: u8, dim: usize, p: &Points, out: &mut [f32]) {
    let [x, y, z, w] = &p.c;
    for i in 0..out.len() {
        out[i] = match (m, dim) {
            (0, 1) => compute::noise1(x[i]),
            (0, 2) => compute::noise2(x[i], y[i]),
            (0, 3) => compute::noise3(x[i], y[i], z[i]),
            (0, _) => compute::noise4(x[i], y[i], z[i], w[i]),
            (_, 1) => table::noise1(x[i]),
            (_, 2) => table::noise2(x[i], y[i]),
            (_, 3) => table::noise3(x[i], y[i], z[i]),
            (_, _) => table::noise4(x[i], y[i], z[i], w[i]),
        };
    }
}

macro_rules! lanes_fn {
    ($name:ident, $V:ident, $W:literal, $n1:ident, $n2:ident, $n3:ident, $n4:ident) => {
        fn $name(m: u8, dim: usize, p: &Points, out: &mut [f32]) {
            let l = |k: usize, i: usize| $V::from(*p.c[k][i..].first_chunk::<$W>().unwrap());
            for i in (0..out.len()).step_by($W) {
                let (x, y, z, w) = (l(0, i), l(1, i), l(2, i), l(3, i));
                let v = match (m, dim) {
                    (0, 1) => compute::$n1(x),
                    (0, 2) => compute::$n2(x, y),
                    (0, 3) => compute::$n3(x, y, z),
                    (0, _) => compute::$n4(x, y, z, w),
                    (_, 1) => table::$n1(x),
                    (_, 2) => table::$n2(x, y),
                    (_, 3) => table::$n3(x, y, z),
                    (_, _) => table::$n4(x, y, z, w),
                };
                out[i..i + $W].copy_from_slice(&v.to_array());
            }
        }
    };
}
lanes_fn!(lanes4, f32x4, 4, noise1_x4, noise2_x4, noise3_x4, noise4_x4);
lanes_fn!(lanes8, f32x8, 8, noise1_x8, noise2_x8, noise3_x8, noise4_x8);

fn kernels(c: &mut Criterion) {
    let p = Points::new(N, 1);
    type Path = fn(u8, usize, &Points, &mut [f32]);
    let paths: [(&str, Path); 3] = [("scalar", scalar), ("x4", lanes4), ("x8", lanes8)];
    for dim in 1..=4 {
        let want = p.reference(dim);
        let sum = checksum(&want);
        let mut g = c.benchmark_group(format!("kernel {dim}D"));
        g.throughput(Throughput::Elements(N as u64));
        for (m, strategy) in [(0u8, "compute"), (1, "table")] {
            for (width, f) in paths {
                let name = format!("{width} {strategy}");
                let mut out = vec![0.0; N];
                f(m, dim, &p, &mut out);
                assert_bits(&name, &out, &want);
                g.bench_function(&name, |b| {
                    b.iter(|| f(black_box(m), dim, black_box(&p), &mut out))
                });
                assert_eq!(checksum(&out), sum, "{name}: checksum after timing");
            }
        }
        g.finish();
    }
}

criterion_group!(benches, kernels);
criterion_main!(benches);
