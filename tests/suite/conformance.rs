//! The conformance vectors in `tests/data/noise{1..4}.txt`, made from the contract
//! (`docs/SPEC.md`) by an independent implementation, on every path of the crate.

use crate::common;
use common::*;

fn check(dim: usize) {
    let cases = conformance(dim);
    let pts: Vec<Point> = cases.iter().map(|c| c.point).collect();
    let expect: Vec<f32> = cases.iter().map(|c| c.expect).collect();
    assert_all_paths(dim, &pts, &expect, "conformance");
    // Also with every possible partial last vector and lane alignment.
    for skip in 1..8 {
        assert_all_paths(dim, &pts[skip..], &expect[skip..], "conformance (shifted)");
    }
    // The test's own straight-from-the-spec reference agrees with the data too, so it is a
    // trustworthy oracle for the random-stream tests.
    for c in &cases {
        let r = reference::noise(&c.point[..dim]);
        assert!(
            same_bits(r, c.expect),
            "reference noise{dim}({})",
            fmt_point(dim, &c.point)
        );
    }
}

#[test]
fn conformance_1d() {
    check(1);
}

#[test]
fn conformance_2d() {
    check(2);
}

#[test]
fn conformance_3d() {
    check(3);
}

#[test]
fn conformance_4d() {
    check(4);
}
