#!/usr/bin/env python3
"""Plot the `sources` workloads of a benchmark run as a grouped bar chart (PNG).

Reads RUN.txt, the stdout of a benchmark, and uses only its markdown table rows
whose first cell is "sources {D}D ..." (D = dimension); the cells are workload,
implementation, api, ns/sample, ratio, checksum, ...  Every other line is ignored.
Writes OUT.png: one group of bars per dimension (1D..4D), one bar per
implementation (in order of first appearance), log10 y axis in ns per sample.
Standard library only (the PNG is written with zlib + struct, text with an
embedded 5x7 bitmap font).  Exits with status 1 (no PNG) if there are no rows.

Usage: python3 sources_plot.py RUN.txt OUT.png [TITLE]
"""
import math
import re
import struct
import sys
import zlib

DEFAULT_TITLE = "ns per sample by hash source and dimension, 4096 scattered points"

# 5 columns per glyph; 7 rows above the baseline, optional rows 8-9 are descenders.
FONT_SRC = """
A .###. #...# #...# #...# ##### #...# #...#   B ####. #...# #...# ####. #...# #...# ####.
C .###. #...# #.... #.... #.... #...# .###.   D ###.. #..#. #...# #...# #...# #..#. ###..
E ##### #.... #.... ####. #.... #.... #####   F ##### #.... #.... ####. #.... #.... #....
G .###. #...# #.... #.### #...# #...# .####   H #...# #...# #...# ##### #...# #...# #...#
I .###. ..#.. ..#.. ..#.. ..#.. ..#.. .###.   J ..### ...#. ...#. ...#. ...#. #..#. .##..
K #...# #..#. #.#.. ##... #.#.. #..#. #...#   L #.... #.... #.... #.... #.... #.... #####
M #...# ##.## #.#.# #.#.# #...# #...# #...#   N #...# #...# ##..# #.#.# #..## #...# #...#
O .###. #...# #...# #...# #...# #...# .###.   P ####. #...# #...# ####. #.... #.... #....
Q .###. #...# #...# #...# #.#.# #..#. .##.#   R ####. #...# #...# ####. #.#.. #..#. #...#
S .#### #.... #.... .###. ....# ....# ####.   T ##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#..
U #...# #...# #...# #...# #...# #...# .###.   V #...# #...# #...# #...# .#.#. .#.#. ..#..
W #...# #...# #...# #.#.# #.#.# #.#.# .#.#.   X #...# #...# .#.#. ..#.. .#.#. #...# #...#
Y #...# #...# #...# .#.#. ..#.. ..#.. ..#..   Z ##### ....# ...#. ..#.. .#... #.... #####
a ..... ..... .###. ....# .#### #...# .####   b #.... #.... #.##. ##..# #...# #...# ####.
c ..... ..... .###. #.... #.... #...# .###.   d ....# ....# .##.# #..## #...# #...# .####
e ..... ..... .###. #...# ##### #.... .###.   f ..##. .#..# .#... ###.. .#... .#... .#...
g ..... ..... .#### #...# #...# #...# .#### ....# .###.
h #.... #.... #.##. ##..# #...# #...# #...#   i ..#.. ..... .##.. ..#.. ..#.. ..#.. .###.
j ...#. ..... ..##. ...#. ...#. ...#. ...#. #..#. .##..
k #.... #.... #..#. #.#.. ##... #.#.. #..#.   l .##.. ..#.. ..#.. ..#.. ..#.. ..#.. .###.
m ..... ..... ##.#. #.#.# #.#.# #...# #...#   n ..... ..... #.##. ##..# #...# #...# #...#
o ..... ..... .###. #...# #...# #...# .###.   r ..... ..... #.##. ##..# #.... #.... #....
p ..... ..... ####. #...# #...# #...# ####. #.... #....
q ..... ..... .#### #...# #...# #...# .#### ....# ....#
s ..... ..... .#### #.... .###. ....# ####.   t .#... .#... ###.. .#... .#... .#..# ..##.
u ..... ..... #...# #...# #...# #..## .##.#   v ..... ..... #...# #...# #...# .#.#. ..#..
w ..... ..... #...# #...# #.#.# #.#.# .#.#.   x ..... ..... #...# .#.#. ..#.. .#.#. #...#
y ..... ..... #...# #...# #...# #...# .#### ....# .###.
z ..... ..... ##### ...#. ..#.. .#... #####   0 .###. #...# #..## #.#.# ##..# #...# .###.
1 ..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###.   2 .###. #...# ....# ...#. ..#.. .#... #####
3 ##### ...#. ..#.. ...#. ....# #...# .###.   4 ...#. ..##. .#.#. #..#. ##### ...#. ...#.
5 ##### #.... ####. ....# ....# #...# .###.   6 ..##. .#... #.... ####. #...# #...# .###.
7 ##### ....# ...#. ..#.. .#... .#... .#...   8 .###. #...# #...# .###. #...# #...# .###.
9 .###. #...# #...# .#### ....# ...#. .##..   . ..... ..... ..... ..... ..... .##.. .##..
, ..... ..... ..... ..... ..... .##.. ..#.. .#...
- ..... ..... ..... .###. ..... ..... .....   / ..... ....# ...#. ..#.. .#... #.... .....
( ...#. ..#.. .#... .#... .#... ..#.. ...#.   ) .#... ..#.. ...#. ...#. ...#. ..#.. .#...
: ..... .##.. .##.. ..... .##.. .##.. .....   + ..... ..#.. ..#.. ##### ..#.. ..#.. .....
% ##... ##..# ...#. ..#.. .#... #..## ...##   ^ ..#.. .#.#. #...# ..... ..... ..... .....
_ ..... ..... ..... ..... ..... ..... ..... #####
= ..... ..... ##### ..... ##### ..... .....   ! ..#.. ..#.. ..#.. ..#.. ..#.. ..... ..#..
? .###. #...# ....# ...#. ..#.. ..... ..#..   ' ..#.. ..#.. .#... ..... ..... ..... .....
< ...#. ..#.. .#... #.... .#... ..#.. ...#.   > .#... ..#.. ...#. ....# ...#. ..#.. .#...
[ .###. .#... .#... .#... .#... .#... .###.   ] .###. ...#. ...#. ...#. ...#. ...#. .###.
* ..... ..#.. #.#.# .###. #.#.# ..#.. .....   # .#.#. .#.#. ##### .#.#. ##### .#.#. .#.#.
"""


def parse_font(src):
    font, key = {}, None
    for tok in src.split():
        if len(tok) == 1:
            key = tok
            font[key] = []
        else:
            font[key].append(tok)
    return font


FONT = parse_font(FONT_SRC)
BOX = ["#####"] + ["#...#"] * 5 + ["#####"]  # drawn for characters not in FONT

# Okabe-Ito palette (black last: used only if there are more than 7 implementations).
PALETTE = [(230, 159, 0), (86, 180, 233), (0, 158, 115), (240, 228, 66),
           (0, 114, 178), (213, 94, 0), (204, 121, 167), (0, 0, 0)]
INK, GRID, AXIS, WHITE = (20, 20, 20), (215, 215, 215), (90, 90, 90), (255, 255, 255)


class Canvas:
    def __init__(self, w, h, bg=WHITE):
        self.w, self.h = w, h
        self.buf = bytearray(bytes(bg) * (w * h))

    def rect(self, x0, y0, x1, y1, col):
        """Fill the pixels x0 <= x < x1, y0 <= y < y1 (clipped)."""
        x0, x1 = max(0, int(x0)), min(self.w, int(x1))
        y0, y1 = max(0, int(y0)), min(self.h, int(y1))
        if x0 >= x1:
            return
        row = bytes(col) * (x1 - x0)
        for y in range(y0, y1):
            off = (y * self.w + x0) * 3
            self.buf[off:off + len(row)] = row

    def text(self, x, y, s, scale=1, col=INK, vertical=False):
        """Draw s with its top-left at (x, y); vertical: rotated 90 degrees
        counter-clockwise, reading upwards from (x, y) = bottom-left corner."""
        for i, ch in enumerate(s):
            if ch == " ":
                continue
            for gy, row in enumerate(FONT.get(ch, BOX)):
                for gx, bit in enumerate(row):
                    if bit != "#":
                        continue
                    u, v = (i * 6 + gx) * scale, gy * scale
                    if vertical:
                        self.rect(x + v, y - u - scale, x + v + scale, y - u, col)
                    else:
                        self.rect(x + u, y + v, x + u + scale, y + v + scale, col)

    def save_png(self, path):
        stride = self.w * 3
        raw = b"".join(b"\x00" + bytes(self.buf[y * stride:(y + 1) * stride])
                       for y in range(self.h))

        def chunk(tag, data):
            return (struct.pack(">I", len(data)) + tag + data
                    + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))
        with open(path, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n"
                    + chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h, 8, 2, 0, 0, 0))
                    + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def text_w(s, scale):
    return max(0, len(s) * 6 * scale - scale)


def parse_run(path):
    """Return (dims, impls, {(dim, impl): ns}) from the `sources` table rows."""
    dims, impls, data = set(), [], {}
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            if not line.lstrip().startswith("|"):
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) < 4:
                continue
            m = re.match(r"sources\s+(\d+)D\b", cells[0])
            if not m:
                continue
            try:
                ns = float(cells[3])
            except ValueError:
                continue
            if not (ns > 0 and math.isfinite(ns)):
                continue
            dim, impl = int(m.group(1)), cells[1]
            if impl not in impls:
                impls.append(impl)
            dims.add(dim)
            data.setdefault((dim, impl), ns)
    return sorted(dims), impls, data


def fmt_value(v):
    """2 significant digits, trailing zero kept: 30, 2.4, 5.0, 0.43, 0.70."""
    r = float("%.2g" % v)
    return "%.*f" % (max(0, 1 - math.floor(math.log10(r))), r)


def nice_ticks(a, b):
    """The 1-2-5 values (..., 0.2, 0.5, 1, 2, 5, 10, ...) from a to b."""
    return [m * 10.0 ** e for e in range(math.floor(math.log10(a)) - 1, math.ceil(math.log10(b)) + 1)
            for m in (1, 2, 5) if a * 0.999 <= m * 10.0 ** e <= b * 1.001]


def legend_layout(impls, scale, avail):
    """Largest column count (column-major fill) whose total width fits avail."""
    n = len(impls)
    for ncols in range(n, 0, -1):
        rows = -(-n // ncols)
        cols = [impls[c * rows:(c + 1) * rows] for c in range(ncols)]
        if any(not c for c in cols):
            continue
        widths = [8 * scale + 6 + max(text_w(s, scale) for s in c) + 12 * scale for c in cols]
        if sum(widths) - 12 * scale <= avail or ncols == 1:
            return rows, cols, widths
    return n, [impls], [avail]


def draw(dims, impls, data, title, W=1000, H=560):
    cv = Canvas(W, H)
    cv.text((W - text_w(title, 2)) // 2, 12, title, 2)
    # Legend below the plot: scale 2 if it fits in <= 4 rows, else scale 1.
    lscale = 2
    rows, cols, widths = legend_layout(impls, 2, W - 40)
    if rows > 4:
        lscale = 1
        rows, cols, widths = legend_layout(impls, 1, W - 40)
    row_h = 11 * lscale
    leg_h = rows * row_h
    left, right, top = 84, W - 12, 44
    bottom = H - 14 - leg_h - 40
    # Log scale from the 1-2-5 tick below min/1.25 to the one above max*1.5.
    vals = list(data.values())
    lo = max(nice_ticks(min(vals) / 13, min(vals) / 1.25))
    hi = min(nice_ticks(max(vals) * 1.5, max(vals) * 13))
    llo, lhi = math.log10(lo), math.log10(hi)

    def ypix(v):
        return bottom - (math.log10(v) - llo) / (lhi - llo) * (bottom - top)
    for t in nice_ticks(lo, hi):
        y = int(round(ypix(t)))
        cv.rect(left, y, right, y + 1, GRID)
        cv.rect(left - 5, y, left, y + 1, AXIS)
        lab = "%g" % float("%.3g" % t)
        cv.text(left - 9 - text_w(lab, 2), y - 7, lab, 2)
    ylab = "ns/sample (log)"
    cv.text(10, (top + bottom) // 2 + text_w(ylab, 2) // 2, ylab, 2, vertical=True)
    # Bars.
    n = len(impls)
    gw = (right - left) / len(dims)
    bw = min(gw * 0.92 / n, 70)
    labels = {k: fmt_value(v) for k, v in data.items()}
    vscale = 2 if all(text_w(s, 2) <= bw - 2 for s in labels.values()) else 1
    for gi, dim in enumerate(dims):
        g0 = left + gi * gw + (gw - bw * n) / 2
        for i, impl in enumerate(impls):
            if (dim, impl) not in data:
                continue
            v = data[(dim, impl)]
            x0, x1 = int(round(g0 + i * bw)) + 1, int(round(g0 + (i + 1) * bw)) - 1
            y0 = int(round(ypix(v)))
            cv.rect(x0, y0, x1, bottom, AXIS)
            cv.rect(x0 + 1, y0 + 1, x1 - 1, bottom, PALETTE[i % len(PALETTE)])
            s = labels[(dim, impl)]
            cv.text((x0 + x1) // 2 - text_w(s, vscale) // 2, y0 - 4 - 7 * vscale, s, vscale)
        glab = "%dD" % dim
        cx = int(left + gi * gw + gw / 2)
        cv.text(cx - text_w(glab, 2) // 2, bottom + 10, glab, 2)
    cv.rect(left, top, left + 1, bottom + 1, AXIS)
    cv.rect(left, bottom, right, bottom + 1, AXIS)
    # Legend.
    total = sum(widths) - 12 * lscale
    x = (W - total) // 2
    ly = H - 10 - leg_h
    for c, col_items in enumerate(cols):
        for r, name in enumerate(col_items):
            idx = impls.index(name)
            y = ly + r * row_h
            sq = 7 * lscale
            cv.rect(x, y, x + sq, y + sq, AXIS)
            cv.rect(x + 1, y + 1, x + sq - 1, y + sq - 1, PALETTE[idx % len(PALETTE)])
            cv.text(x + 8 * lscale + 6, y, name, lscale)
        x += widths[c]
    return cv


def main(argv):
    if len(argv) not in (3, 4):
        sys.stderr.write("usage: python3 sources_plot.py RUN.txt OUT.png [TITLE]\n")
        return 2
    try:
        dims, impls, data = parse_run(argv[1])
    except OSError as e:
        sys.stderr.write("sources_plot: cannot read %s: %s\n" % (argv[1], e))
        return 1
    if not data:
        sys.stderr.write("sources_plot: no 'sources {D}D' table rows with a numeric "
                         "ns/sample in %s; no PNG written\n" % argv[1])
        return 1
    title = argv[3] if len(argv) == 4 else DEFAULT_TITLE
    draw(dims, impls, data, title).save_png(argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
