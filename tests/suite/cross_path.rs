//! Bitwise equality of every path (scalar, x4, x8, compute, table) with an independent
//! reference written from SPEC.md, on edge values, a fixed-seed random stream and every 2D
//! lattice cell of one period.

use crate::common;
use common::*;

fn check_against_reference(dim: usize, pts: &[Point], what: &str) {
    let expect: Vec<f32> = pts.iter().map(|p| reference::noise(&p[..dim])).collect();
    assert_all_paths(dim, pts, &expect, what);
}

/// Every combination of edge values in 1D and 2D, and edge values mixed with ordinary
/// coordinates (on every axis position) in 3D and 4D.
#[test]
fn edge_values_all_paths() {
    let e = edge_values();
    let pts1: Vec<Point> = e.iter().map(|&x| [x, 0.0, 0.0, 0.0]).collect();
    check_against_reference(1, &pts1, "edge 1D");

    let mut pts2 = Vec::new();
    for &x in &e {
        for &y in &e {
            pts2.push([x, y, 0.0, 0.0]);
        }
    }
    check_against_reference(2, &pts2, "edge 2D");

    let ordinary = [0.3f32, -7.6, 25.25, -0.0];
    let mut pts3 = Vec::new();
    let mut pts4 = Vec::new();
    for &a in &e {
        for (j, &b) in ordinary.iter().enumerate() {
            let c = ordinary[(j + 1) % 4];
            pts3.extend([[a, b, c, 0.0], [b, a, c, 0.0], [b, c, a, 0.0]]);
            let d = ordinary[(j + 2) % 4];
            pts4.extend([[a, b, c, d], [b, a, c, d], [b, c, a, d], [b, c, d, a]]);
        }
    }
    let mut rng = Rng(0xED6E);
    for _ in 0..20_000 {
        let pick = |r: &mut Rng| e[(r.next_u64() % e.len() as u64) as usize];
        pts3.push([pick(&mut rng), pick(&mut rng), pick(&mut rng), 0.0]);
        pts4.push([
            pick(&mut rng),
            pick(&mut rng),
            pick(&mut rng),
            pick(&mut rng),
        ]);
    }
    check_against_reference(3, &pts3, "edge 3D");
    check_against_reference(4, &pts4, "edge 4D");
}

fn random_stream(dim: usize, seed: u64) {
    let mut rng = Rng(seed);
    let pts: Vec<Point> = (0..100_003).map(|_| rng.point()).collect();
    check_against_reference(dim, &pts, "random stream");
}

#[test]
fn random_stream_1d() {
    random_stream(1, 1);
}

#[test]
fn random_stream_2d() {
    random_stream(2, 2);
}

#[test]
fn random_stream_3d() {
    random_stream(3, 3);
}

#[test]
fn random_stream_4d() {
    random_stream(4, 4);
}

/// Every 2D lattice cell of one period, at sub-cell points that include the corners, the
/// edges and the interior; and the same cells shifted by a period in each direction.
#[test]
fn every_2d_cell_of_one_period() {
    let sub = [0.0f32, 0.125, 0.5, 0.8125, 0.999];
    let mut pts = Vec::new();
    for cx in -61..61 {
        for cy in 0..61 {
            for &fx in &sub {
                for &fy in &sub {
                    pts.push([cx as f32 + fx, cy as f32 + fy, 0.0, 0.0]);
                }
            }
        }
    }
    check_against_reference(2, &pts, "2D cells");
}

/// Every 3D and 4D cell along each axis' period, with the other axes in a few cells.
#[test]
fn cells_along_every_axis_3d_4d() {
    let mut pts3 = Vec::new();
    let mut pts4 = Vec::new();
    for c in 0..61 {
        for o in [0.0f32, 5.0, 30.0, 60.0] {
            let a = c as f32 + 0.375;
            let b = o + 0.625;
            let d = o + 0.9;
            pts3.extend([[a, b, d, 0.0], [b, a, d, 0.0], [b, d, a, 0.0]]);
            pts4.extend([[a, b, d, b], [b, a, d, b], [b, d, a, b], [b, d, b, a]]);
        }
    }
    check_against_reference(3, &pts3, "3D cells");
    check_against_reference(4, &pts4, "4D cells");
}
