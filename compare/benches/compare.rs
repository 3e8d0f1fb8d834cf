//! Question 3: mnoise against the noise crates people use, on the same points, measured in
//! one run with the same RUSTFLAGS: `cd compare && cargo bench`. Prints a table of
//! ns/sample with the ratio of each peer to mnoise, the CPU and the RUSTFLAGS.
//!
//! A plain timing harness: per workload, 9 rounds that each run every implementation once
//! (repeating its fill for at least 20 ms), in an order shuffled per round (so that none
//! always runs first or after the same peer), best round per implementation, so that a slow
//! phase of a shared machine hits all implementations alike. A checksum per run keeps
//! anything from being optimized away, and all runs must agree. `COMPARE_FILTER` and
//! `COMPARE_IMPL` (substrings) select workloads and implementations. The peers are x86-64
//! only (simdnoise and quick-noise do not build elsewhere).

// The harness calls the peers as their READMEs do; clippy's style lints are not worth
// rewriting those calls for.
#[cfg(target_arch = "x86_64")]
#[allow(clippy::all, clippy::incompatible_msrv)]
mod peers {
    include!("peers.rs");
}

#[cfg(target_arch = "x86_64")]
fn main() {
    peers::main();
}

#[cfg(not(target_arch = "x86_64"))]
fn main() {
    eprintln!("compare: the peer crates build only on x86-64");
}
