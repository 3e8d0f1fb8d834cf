#!/usr/bin/env python3
"""Formats the result tables of `cargo bench --bench compare` (its stdout, one file per
run) as the README's peer tables: ns/sample, and in brackets peer time / mnoise time
(> 1: mnoise is faster).

    python3 readme_tables.py "title" run.txt

With `--sources`, the README's "Lookup vs compute" table instead: one row per hash source
and path of the run's `sources` workloads, ns/sample per dimension, and where the output of
`cargo bench --bench instructions` is given, instructions per sample in brackets (its
`source build ...` and `source AVX2 ...` cases: the build's lanes and the AVX2 lanes).

    python3 readme_tables.py --sources run.txt [instructions.txt]

With `--targets`, issue 10's and issue 12's ratios, one line per target and run: mnoise's
batches against the fastest peer (4096 / 1M points), the 3-octave fBm on 1M 3D points, the
scalar loop against noise-functions and fastnoise-lite, and the grids against the
write-only row (and the 3D fBm grid against the one-octave grid) of the same run; the
batch and fBm lines again for the capped rows (`[AVX-512BW cap]`, `[AVX2 cap]`).

    python3 readme_tables.py --targets run1.txt [run2.txt ...]
"""
import sys

WORKLOADS = [
    ("grid 2D 512^2", "grid2 512^2 1 oct"),
    ("grid 3D 64^3", "grid3 64^3 1 oct"),
    ("4096 points 2D", "scat2 4096 1 oct"),
    ("4096 points 3D", "scat3 4096 1 oct"),
    ("1M points 2D", "scat2 1M 1 oct"),
    ("1M points 3D", "scat3 1M 1 oct"),
    ("4096 points 4D", "scat4 4096 1 oct"),
    ("1M points 4D", "scat4 1M 1 oct"),
    ("grid 3D fBm 3 octaves", "grid3 64^3 fBm 3 oct"),
    ("1M points 3D fBm 3 octaves", "scat3 1M fBm 3 oct"),
]
IMPLS = [
    "mnoise",
    "mnoise (AVX-512BW cap)",
    "mnoise (AVX2 cap)",
    "mnoise (scalar loop)",
    "quick-noise (static)",
    "quick-noise (runtime dispatch)",
    "simdnoise (simplex!)",
    "fastnoise-lite",
    "noise-functions",
]


def sources(path, ir_path):
    ns, order = {}, []
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 4 and cells[0].startswith("sources ") and cells[3].replace(".", "", 1).isdigit():
            dim = cells[0].split()[1]
            ns[(cells[1], dim)] = float(cells[3])
            if cells[1] not in order:
                order.append(cells[1])
    if not ns:
        sys.exit(f"{path}: no `sources` rows")
    ir = {}
    if ir_path:
        for line in open(ir_path):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) == 2 and cells[0].startswith("source "):
                _, lanes, dim, src = cells[0].split()
                ir[(lanes, dim, src)] = float(cells[1])

    def ir_key(name):
        src = "table" if "table" in name and "register" not in name else "compute"
        if name.startswith("SSE2") or name.startswith("build"):
            return ("build", src)
        if name.startswith("AVX2"):
            return ("AVX2", src)
        return None

    dims = ["1D", "2D", "3D", "4D"]
    print("| source | " + " | ".join(dims) + " |")
    print("|---" * (len(dims) + 1) + "|")
    for name in order:
        k = ir_key(name)
        row = []
        for d in dims:
            v = ns.get((name, d))
            cell = "" if v is None else f"{v:.3g}"
            if k and (k[0], d, k[1]) in ir:
                cell += f" ({ir[(k[0], d, k[1])]:.1f})"
            best = min((ns[(n, d)] for n in order if (n, d) in ns), default=None)
            if v is not None and v == best:
                cell = f"**{cell}**"
            row.append(cell)
        print(f"| {name} | " + " | ".join(row) + " |")


PEERS = IMPLS[4:]


def read_ns(path):
    ns = {}
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 4 and cells[0] and cells[3].replace(".", "", 1).isdigit():
            ns[(cells[0], cells[1])] = float(cells[3])
    return ns


def targets(paths):
    """Prints, per run, the ratios issue 10's and issue 12's targets are stated in."""
    for path in paths:
        ns = read_ns(path)

        def get(w, i):
            v = ns.get((w, i))
            if v is None:
                sys.exit(f"{path}: no row for {i!r} in {w!r}")
            return v

        def fastest_peer(w):
            have = [(ns[(w, p)], p) for p in PEERS if (w, p) in ns]
            if not have:
                sys.exit(f"{path}: no peer rows in {w!r}")
            return min(have)

        print(f"{path}:")
        # The uncapped row, then the capped ones where the run has them (what a CPU with
        # AVX-512 but no VBMI, or with AVX2 alone, gets: the same fill, same rounds).
        for row in ("mnoise", "mnoise (AVX-512BW cap)", "mnoise (AVX2 cap)"):
            if row != "mnoise" and ("scat2 4096 1 oct", row) not in ns:
                continue
            tag = "" if row == "mnoise" else f" [{row[len('mnoise ('):-1]}]"
            for d in ("2D", "3D", "4D"):
                parts = []
                for n in ("4096", "1M"):
                    w = f"scat{d[0]} {n} 1 oct"
                    t, p = fastest_peer(w)
                    parts.append(f"{t / get(w, row):.2f}x ({p})")
                print(f"  batches {d}{tag}, 4096 / 1M points, fastest peer / mnoise: " + " / ".join(parts))
            w = "scat3 1M fBm 3 oct"
            t, p = fastest_peer(w)
            print(f"  fBm 3 octaves{tag}, 1M points 3D: {t / get(w, row):.2f}x ({p})")
        for d in ("2D", "3D"):
            parts = []
            for peer in ("noise-functions", "fastnoise-lite"):
                r = [get(f"scat{d[0]} {n} 1 oct", peer) / get(f"scat{d[0]} {n} 1 oct", "mnoise (scalar loop)")
                     for n in ("4096", "1M")]
                parts.append(f"{r[0]:.2f} / {r[1]:.2f}x {peer}")
            print(f"  scalar loop {d}, 4096 / 1M points: " + ", ".join(parts))
        for w, label in (("grid2 512^2 1 oct", "grid 2D"), ("grid3 64^3 1 oct", "grid 3D")):
            g, wr = get(w, "mnoise"), get(w, "write only")
            print(f"  {label}: {g:.3g} ns, {g / wr:.2f}x write-only ({wr:.3g} ns)")
        one, fbm = get("grid3 64^3 1 oct", "mnoise"), get("grid3 64^3 fBm 3 oct", "mnoise")
        octs = get("grid3 64^3 fBm 3 oct", "mnoise (its octaves as grids)")
        print(f"  grid 3D fBm 3 octaves: {fbm:.3g} ns, {fbm / one:.2f}x the one-octave grid, "
              f"{fbm / octs:.2f}x its octaves as grids ({octs:.3g} ns)")


def main():
    if sys.argv[1] == "--targets":
        targets(sys.argv[2:])
        return
    if sys.argv[1] == "--sources":
        sources(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None)
        return
    title, path = sys.argv[1], sys.argv[2]
    ns = read_ns(path)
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
