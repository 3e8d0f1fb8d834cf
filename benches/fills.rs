//! Question 2: what filling a buffer costs: grid fills and batch fills against per-point
//! loops of the scalar and 8-lane functions, and against only writing the output (the
//! memory limit). `cargo bench --bench fills`.
//!
//! Every variant fills the same buffer; before timing it must equal the scalar reference
//! at every sample, and after timing its checksum must be unchanged.

mod common;
use common::{Points, assert_bits, checksum};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mnoise::wide::f32x8;
use mnoise::{Grid, HashSource, ModifiedNoise};
use std::cell::RefCell;
use std::hint::black_box;

/// A named way to fill the buffer.
type Variant<'a> = (&'a str, Box<dyn Fn(&mut [f32])>);

fn run(c: &mut Criterion, group: &str, want: &[f32], variants: Vec<Variant>) {
    let sum = checksum(want);
    let mut g = c.benchmark_group(group);
    g.throughput(Throughput::Elements(want.len() as u64));
    let mut out = vec![0.0f32; want.len()];
    for (name, f) in variants {
        f(&mut out);
        assert_bits(&format!("{group}/{name}"), &out, want);
        g.bench_function(name, |b| b.iter(|| f(black_box(&mut out))));
        assert_eq!(checksum(&out), sum, "{group}/{name}: checksum after timing");
    }
    // Writing the buffer and nothing else: the memory limit of any fill.
    g.bench_function("write only", |b| {
        b.iter(|| black_box(&mut out).fill(black_box(0.5)))
    });
    g.finish();
}

fn grids(c: &mut Criterion) {
    let step = 1.0 / 16.0;
    let g2 = Grid::new([512, 512])
        .with_step([step; 2])
        .with_origin([0.25, -3.5]);
    let g3 = Grid::new([64, 64, 64])
        .with_step([step; 3])
        .with_origin([0.25, -3.5, 7.0]);
    let coords2: [Vec<f32>; 2] = std::array::from_fn(|k| {
        (0..512 * 512)
            .map(|i| g2.coord(k, [i % 512, i / 512][k]))
            .collect()
    });
    let coords3: [Vec<f32>; 3] = std::array::from_fn(|k| {
        (0..64 * 64 * 64)
            .map(|i| g3.coord(k, [i % 64, (i / 64) % 64, i / 4096][k]))
            .collect()
    });
    let want2: Vec<f32> = (0..512 * 512)
        .map(|i| mnoise::noise2(coords2[0][i], coords2[1][i]))
        .collect();
    let want3: Vec<f32> = (0..64 * 64 * 64)
        .map(|i| mnoise::noise3(coords3[0][i], coords3[1][i], coords3[2][i]))
        .collect();
    let (c2, c3) = (coords2.clone(), coords3.clone());
    run(
        c,
        "grid 2D 512x512 step 1/16",
        &want2,
        vec![
            (
                "fill_grid2",
                Box::new(move |o| mnoise::fill_grid2(&g2, o).unwrap()),
            ),
            (
                "fill_grid2 table",
                Box::new(move |o| mnoise::fill_grid2_with(HashSource::Table, &g2, o).unwrap()),
            ),
            (
                "fill2 on the coordinates",
                Box::new(move |o| mnoise::fill2(&c2[0], &c2[1], o).unwrap()),
            ),
            (
                "per-point noise2 loop",
                Box::new(move |o| {
                    for j in 0..512 {
                        for i in 0..512 {
                            o[i + 512 * j] = mnoise::noise2(g2.coord(0, i), g2.coord(1, j));
                        }
                    }
                }),
            ),
        ],
    );
    run(
        c,
        "grid 3D 64^3 step 1/16",
        &want3,
        vec![
            (
                "fill_grid3",
                Box::new(move |o| mnoise::fill_grid3(&g3, o).unwrap()),
            ),
            (
                "fill_grid3 table",
                Box::new(move |o| mnoise::fill_grid3_with(HashSource::Table, &g3, o).unwrap()),
            ),
            (
                "fill3 on the coordinates",
                Box::new(move |o| mnoise::fill3(&c3[0], &c3[1], &c3[2], o).unwrap()),
            ),
            (
                "per-point noise3_x8 loop",
                Box::new(move |o| {
                    for (i, chunk) in o.chunks_exact_mut(8).enumerate() {
                        let l = |k: usize| {
                            f32x8::from(
                                <[f32; 8]>::try_from(&coords3[k][8 * i..8 * i + 8]).unwrap(),
                            )
                        };
                        chunk.copy_from_slice(&mnoise::noise3_x8(l(0), l(1), l(2)).to_array());
                    }
                }),
            ),
        ],
    );
}

fn batches(c: &mut Criterion) {
    let p = Points::new(1 << 20, 7);
    let want = p.reference(3);
    let [x, y, z, _] = p.c;
    let (x1, y1, z1) = (x.clone(), y.clone(), z.clone());
    let (x2, y2, z2) = (x.clone(), y.clone(), z.clone());
    let (x3, y3, z3) = (x.clone(), y.clone(), z.clone());
    let grads = RefCell::new([(); 3].map(|_| vec![0.0f32; x.len()]));
    run(
        c,
        "batch 3D 1M scattered",
        &want,
        vec![
            (
                "fill3",
                Box::new(move |o| mnoise::fill3(&x, &y, &z, o).unwrap()),
            ),
            (
                "fill3 other source",
                Box::new(move |o| {
                    let other = if HashSource::default() == HashSource::Table {
                        HashSource::Compute
                    } else {
                        HashSource::Table
                    };
                    mnoise::fill3_with(other, &x1, &y1, &z1, o).unwrap()
                }),
            ),
            (
                // The value is checked here, the gradient in the tests.
                "fill3_d (value and gradient)",
                Box::new(move |o| {
                    let mut g = grads.borrow_mut();
                    let [gx, gy, gz] = &mut *g;
                    ModifiedNoise::default()
                        .fill3_d(&x3, &y3, &z3, o, [gx, gy, gz])
                        .unwrap()
                }),
            ),
            (
                "per-point noise3 loop",
                Box::new(move |o| {
                    for i in 0..o.len() {
                        o[i] = mnoise::noise3(x2[i], y2[i], z2[i]);
                    }
                }),
            ),
        ],
    );
}

criterion_group!(benches, grids, batches);
criterion_main!(benches);
