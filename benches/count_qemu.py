#!/usr/bin/env python3
"""Instructions per sample of the batch fills on aarch64 NEON, counted under qemu-user.

Builds examples/count.rs for aarch64-unknown-linux-gnu, runs it under qemu-aarch64 with
one guest instruction per translation block and every executed block logged
(`-singlestep -d exec,nochain`), and counts the log lines between consecutive calls of
`mnoise_count_mark`. Prints one row per case: instructions per sample, with the markers'
own cost (the `baseline` case) subtracted. A dynamic count, not time.

Usage (at the crate's root): python3 benches/count_qemu.py (honours CARGO_TARGET_DIR)
Needs: rustup target aarch64-unknown-linux-gnu, aarch64-linux-gnu-gcc (the linker) and
qemu-aarch64 (Debian: qemu-user gcc-aarch64-linux-gnu libc6-dev-arm64-cross).
"""
import os
import re
import subprocess
import sys
import tempfile

TARGET = "aarch64-unknown-linux-gnu"
ELF = f"{os.environ.get('CARGO_TARGET_DIR', 'target')}/{TARGET}/release/examples/count"
N = 1024  # points per case, as in examples/count.rs


def main():
    env = dict(os.environ, CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER="aarch64-linux-gnu-gcc")
    subprocess.run(["cargo", "build", "--release", "--example", "count", "--target", TARGET],
                   check=True, env=env)
    syms = subprocess.run(["readelf", "-sW", ELF], check=True, capture_output=True, text=True).stdout
    mark = [int(l.split()[1], 16) for l in syms.splitlines() if l.endswith(" mnoise_count_mark")]
    if len(mark) != 1:
        sys.exit("mnoise_count_mark not found in " + ELF)
    with tempfile.NamedTemporaryFile(suffix=".log") as log:
        run = subprocess.run(
            ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu", "-singlestep",
             "-d", "exec,nochain", "-D", log.name, ELF],
            capture_output=True, text=True, timeout=1200)
        if run.returncode != 0:
            sys.exit("qemu failed: " + run.stdout + run.stderr)
        names = [l for l in run.stdout.splitlines() if l.strip()]
        # The example is position-independent: find the marker by its offset in the page.
        pc = re.compile(r"\[[0-9a-f]+/([0-9a-f]+)/")
        pcs = []
        with open(log.name) as f:
            for line in f:
                m = pc.search(line)
                if m:
                    pcs.append(int(m.group(1), 16))
    # The load address: the one executed address congruent to the marker's offset that
    # is hit exactly twice per case.
    hits = None
    for base in sorted({p - mark[0] for p in pcs if (p - mark[0]) % 4096 == 0}):
        h = [i for i, p in enumerate(pcs) if p == mark[0] + base]
        if len(h) == 2 * len(names):
            hits = h
            break
    if hits is None:
        sys.exit(f"no address of mnoise_count_mark was hit {2 * len(names)} times")
    counts = [(hits[2 * i + 1] - hits[2 * i]) for i in range(len(names))]
    base = counts[0]
    print(f"instructions per sample, {TARGET} (qemu-aarch64), {N} points in [-100, 100)")
    print("| case | instructions per sample |")
    print("|---|---:|")
    for name, c in zip(names[1:], counts[1:]):
        print(f"| {name} | {(c - base) / N:.1f} |")
    print(f"(markers: {base} instructions per case, subtracted)")


main()
