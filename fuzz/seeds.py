#!/usr/bin/env python3
"""Writes fuzz corpus seeds from the conformance data (tests/data/noise*.txt): each seed is
eight points of the data, as the little-endian f32 bit patterns the fuzz targets read.

usage: python3 fuzz/seeds.py   (from the repository root; writes fuzz/corpus/<target>/)
"""
import os
import struct

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
for dim in range(1, 5):
    rows = []
    with open(os.path.join(root, "tests", "data", f"noise{dim}.txt")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            bits = [int(v, 16) for v in line.split()[:dim]]
            rows.append(bits + [0] * (4 - dim))
    for target in (f"noise{dim}", "fills", "fractals"):
        out = os.path.join(root, "fuzz", "corpus", target)
        os.makedirs(out, exist_ok=True)
        for k in range(0, len(rows), 8):
            chunk = rows[k : k + 8]
            data = b"".join(struct.pack("<4I", *r) for r in chunk)
            if target != f"noise{dim}":
                # The fills' targets: a byte for the dispatch path (every path in turn), a
                # control word (this dimension; the other bits vary), then the points.
                ctl = dim - 1 + (k % 8) * 4 + (k * 8 % 1024)
                data = bytes([k // 8 % 8]) + struct.pack("<I", ctl) + data
            name = f"conformance-{dim}d-{k // 8:03d}"
            with open(os.path.join(out, name), "wb") as g:
                g.write(data)
