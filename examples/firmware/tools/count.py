#!/usr/bin/env python3
"""Instructions per call of the scalar functions on an emulated Cortex-M4F.

Runs the `count` binary (src/bin/count.rs) under qemu-system-arm with one guest instruction
per translation block and every executed block logged (`-singlestep -d exec,nochain`), then
counts the log lines between consecutive calls of `mnoise_count_mark`. Prints one row per
case: instructions per call, with the loop's own cost (the `baseline` case) subtracted; for
the batch fills (one call on all the points) instructions per point, the call included.

Usage (in examples/firmware): cargo build --release --bin count && python3 tools/count.py
A dynamic count, not cycles: on a Cortex-M4 most instructions take one cycle, loads two,
and a taken branch two to four.
"""
import re
import subprocess
import sys
import tempfile

ELF = "target/thumbv7em-none-eabihf/release/count"
N = 64  # points per case, as in src/bin/count.rs


def main():
    syms = subprocess.run(["readelf", "-sW", ELF], check=True, capture_output=True, text=True).stdout
    mark = [int(l.split()[1], 16) & ~1 for l in syms.splitlines() if l.endswith(" mnoise_count_mark")]
    if len(mark) != 1:
        sys.exit("mnoise_count_mark not found in " + ELF)
    with tempfile.NamedTemporaryFile(suffix=".log") as log:
        run = subprocess.run(
            ["qemu-system-arm", "-cpu", "cortex-m4", "-machine", "mps2-an386", "-nographic",
             "-semihosting-config", "enable=on,target=native", "-singlestep",
             "-d", "exec,nochain", "-D", log.name, "-kernel", ELF],
            capture_output=True, text=True, timeout=600)
        if run.returncode != 0:
            sys.exit("qemu failed: " + run.stdout + run.stderr)
        names = [l for l in run.stdout.splitlines() if l.strip()]
        pc = re.compile(r"\[[0-9a-f]+/([0-9a-f]+)/")
        hits, n = [], 0
        with open(log.name) as f:
            for line in f:
                m = pc.search(line)
                if not m:
                    continue
                n += 1
                if int(m.group(1), 16) == mark[0]:
                    hits.append(n)
    if len(hits) != 2 * len(names):
        sys.exit(f"{len(hits)} marks for {len(names)} cases")
    counts = [(hits[2 * i + 1] - hits[2 * i]) / N for i in range(len(names))]
    base = counts[0]
    print("| case | instructions per call |")
    print("|---|---:|")
    for name, c in zip(names[1:], counts[1:]):
        # A fill is one call for all the points: no loop of the probe's to subtract.
        print(f"| {name} | {c if name.startswith('fill') else c - base:.1f} |")
    print(f"(loop and marker: {base:.1f} per point, subtracted from the scalar cases)")


main()
