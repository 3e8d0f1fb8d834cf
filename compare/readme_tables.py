#!/usr/bin/env python3
"""Formats the result tables of `cargo bench --bench compare` (its stdout, one file per
run) as the README's peer tables: ns/sample, and in brackets peer time / mnoise time
(> 1: mnoise is faster).

    python3 readme_tables.py "title" run.txt
"""
import sys

WORKLOADS = [
    ("grid 2D 512^2", "grid2 512^2 1 oct"),
    ("grid 3D 64^3", "grid3 64^3 1 oct"),
    ("4096 points 2D", "scat2 4096 1 oct"),
    ("4096 points 3D", "scat3 4096 1 oct"),
    ("1M points 2D", "scat2 1M 1 oct"),
    ("1M points 3D", "scat3 1M 1 oct"),
    ("grid 3D fBm 3 octaves", "grid3 64^3 fBm 3 oct"),
    ("1M points 3D fBm 3 octaves", "scat3 1M fBm 3 oct"),
]
IMPLS = [
    "mnoise",
    "mnoise (AVX-512F cap)",
    "mnoise (AVX2 cap)",
    "mnoise (scalar loop)",
    "quick-noise (static)",
    "quick-noise (runtime dispatch)",
    "simdnoise (simplex!)",
    "fastnoise-lite",
    "noise-functions",
]


def main():
    title, path = sys.argv[1], sys.argv[2]
    ns = {}
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 4 and cells[0] and cells[3].replace(".", "", 1).isdigit():
            ns[(cells[0], cells[1])] = float(cells[3])
    print(f"| {title} | " + " | ".join(IMPLS) + " |")
    print("|---" * (len(IMPLS) + 1) + "|")
    for label, w in WORKLOADS:
        base = ns.get((w, "mnoise"))
        row = []
        for i in IMPLS:
            v = ns.get((w, i))
            if v is None:
                row.append("")
            elif i == "mnoise":
                row.append(f"**{v:.3g}**")
            else:
                row.append(f"{v:.3g} ({v / base:.2f})")
        print(f"| {label} | " + " | ".join(row) + " |")


main()
