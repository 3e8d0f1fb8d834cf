#!/usr/bin/env python3
"""The pipe floor of a case of `cargo bench --bench instructions`: how many cycles per
sample its instructions need at the least on a CPU's execution pipes, by LLVM's scheduling
model of that CPU (`llvm-mca`), next to its instruction count.

    python3 benches/pipes.py [--mcpu znver3] [--ghz 3.17] [--lto] [--target-dir D] CASE...

(RUSTFLAGS as for any cargo build, e.g. `RUSTFLAGS="-C target-cpu=x86-64-v3"` with
`--target-dir target-v3`; `--lto` builds as the compare crate's `bench-lto` profile.)

For each case it runs the bench binary under callgrind with `--dump-instr=yes` (counting
only inside the measured function, as the bench does) and cuts the executed code into
runs of consecutive instructions that executed equally often (a loop body, the per-row
code of a grid, ...). What each instruction needs of which units (a pipe, a load unit,
...) comes from llvm-mca on 16 independent copies of it, which its scheduler spreads over
every unit the instruction may use; summed over the case (times the executions), that is
work per family of interchangeable units (the four FP pipes, the two FP load/store pipes,
...). The `floor` is the largest, over every set S of a family's units, of the work that
only S can do over the size of S (the least time in which any assignment of the work to
the units gets it done), or of the uops over the dispatch width (6 per cycle on Zen 3):
a lower bound on the cycles under the model. `busiest` names the set that sets it.
`simulated` is llvm-mca's own timing of each run repeated back to back, summed the same
way: an estimate, not a bound. Branches are left out (llvm-mca cannot take their
targets; they use no vector pipe).
With `--ghz` (the clock: `cd compare && cargo bench --bench ports`, whose latency case
takes 3 cycles per step on Zen 3), the cycles are also given in ns per sample.

Needs valgrind, objdump (binutils) and llvm-mca (Debian: `apt-get install valgrind
binutils llvm`; the binary may be called `llvm-mca-NN`). Exits with an error if a tool
is missing or a case counted nothing, rather than print an empty table.
"""

import argparse
import collections
import itertools
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def die(msg):
    print(f"pipes.py: {msg}", file=sys.stderr)
    sys.exit(2)


def find_mca():
    for name in ["llvm-mca"] + [f"llvm-mca-{v}" for v in range(30, 10, -1)]:
        path = shutil.which(name)
        if path:
            return path
    die("llvm-mca not found (Debian: apt-get install llvm)")


def build(lto, target_dir):
    """Builds the instructions bench and returns its executable."""
    cmd = ["cargo", "bench", "--bench", "instructions", "--no-run", "--message-format=json"]
    if lto:
        # The compare crate's bench-lto profile, given on the command line (the crate's
        # own Cargo.toml has none).
        cmd += ["--config", "profile.bench.lto=true", "--config", "profile.bench.codegen-units=1"]
    if target_dir:
        cmd += ["--target-dir", target_dir]
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        die("cargo bench --bench instructions --no-run failed:\n" + out.stderr)
    exe = None
    for line in out.stdout.splitlines():
        try:
            msg = json.loads(line)
        except json.JSONDecodeError:
            continue
        if msg.get("reason") == "compiler-artifact" and msg.get("executable") and \
                msg["target"]["name"] == "instructions":
            exe = msg["executable"]
    if not exe:
        die("no executable for the instructions bench in cargo's output")
    return exe


def counts(exe, case):
    """Runs `case` under callgrind: (executions per address of `exe`, samples)."""
    with tempfile.TemporaryDirectory() as tmp:
        cg = os.path.join(tmp, "cg.out")
        run = subprocess.run(
            ["valgrind", "--tool=callgrind", "--dump-instr=yes", "--dump-line=no",
             f"--callgrind-out-file={cg}", "--toggle-collect=*instructions*measured*",
             exe, "--case", case], capture_output=True, text=True)
        m = re.search(r"samples (\d+)", run.stdout + run.stderr)
        if run.returncode != 0 or not m:
            die(f"case {case!r}: the bench failed or printed no sample count:\n{run.stderr[-2000:]}")
        samples = int(m.group(1))
        exe_real = os.path.realpath(exe)
        per = collections.Counter()
        everything = 0
        names = {}
        ob_ok = False
        addr = 0
        skip_next = False
        with open(cg) as f:
            for line in f:
                line = line.strip()
                if not line:
                    continue
                mo = re.match(r"(c?)ob=\((\d+)\)\s*(.*)", line)
                if mo:
                    # `ob=(id) path` (or `cob=`, for a call's target) names an object
                    # the first time, `ob=(id)` alone after that.
                    if mo.group(3):
                        names[mo.group(2)] = mo.group(3)
                    if not mo.group(1):
                        path = names.get(mo.group(2), "")
                        ob_ok = bool(path) and os.path.realpath(path) == exe_real
                    continue
                if line.startswith("calls="):
                    skip_next = True  # the next cost line is the call's inclusive cost
                    continue
                if "=" in line.split()[0] or not (line[0] in "+-*" or line.startswith("0x")):
                    continue
                parts = line.split()
                a = parts[0]
                if a.startswith("0x"):
                    addr = int(a, 16)
                elif a.startswith("+"):
                    addr += int(a[1:])
                elif a.startswith("-"):
                    addr -= int(a[1:])
                if skip_next:
                    skip_next = False
                    continue
                if len(parts) >= 2:
                    everything += int(parts[1])
                    if ob_ok:
                        per[addr] += int(parts[1])
    if not per:
        die(f"case {case!r}: callgrind counted no instruction of the bench binary")
    return per, everything, samples


def disassemble(exe, lo, hi):
    """Address -> instruction text (AT&T, as llvm-mca reads it) for [lo, hi]."""
    out = subprocess.run(
        ["objdump", "-d", "--no-show-raw-insn", f"--start-address={lo:#x}",
         f"--stop-address={hi + 16:#x}", exe], capture_output=True, text=True)
    if out.returncode != 0:
        die("objdump failed: " + out.stderr)
    ins = {}
    order = []
    for line in out.stdout.splitlines():
        m = re.match(r"\s*([0-9a-f]+):\s+(.*)", line)
        if m:
            a = int(m.group(1), 16)
            text = m.group(2).split("#")[0].strip()
            ins[a] = text
            order.append(a)
    return ins, order


def runs(per, ins, order):
    """Maximal runs of consecutive instructions with the same execution count."""
    out = []
    cur = []
    for a in order:
        c = per.get(a, 0)
        if cur and c == per.get(cur[-1], 0) and c > 0:
            cur.append(a)
        else:
            if cur and per.get(cur[0], 0) > 0:
                out.append(cur)
            cur = [a]
    if cur and per.get(cur[0], 0) > 0:
        out.append(cur)
    return out


def usable(text):
    """The instruction as llvm-mca takes it; None for what it cannot (branches, calls)."""
    op = text.split()[0] if text else ""
    if not op or op.startswith("j") or op.startswith("call") or op.startswith("ret") \
            or "nop" in text or text.startswith("(bad)") or text.startswith("."):
        return None
    return text


def pressure(txt):
    """The `Resource pressure per iteration` line of llvm-mca's report: {unit: cycles}."""
    res = dict(re.findall(r"^\[([\d.]+)\]\s+-\s+(\S+)", txt, re.M))
    m = re.search(r"Resource pressure per iteration:\n(.*)\n(.*)\n", txt)
    heads = re.findall(r"\[([\d.]+)\]", m.group(1))
    out = {}
    for h, v in zip(heads, m.group(2).split()):
        # A resource of several units is listed once per unit, `[12.0]`, `[12.1]`.
        name = res.get(h, h) + ("." + h.split(".")[1] if "." in h else "")
        out[name] = 0.0 if v == "-" else float(v)
    return out


def run_mca(tool, mcpu, lines, iters):
    run = subprocess.run([tool, f"-mcpu={mcpu}", f"-iterations={iters}"],
                         input="\n".join(lines) + "\n", capture_output=True, text=True)
    if run.returncode != 0:
        die("llvm-mca failed:\n" + run.stderr[-2000:] + "\non:\n" + "\n".join(lines[:40]))
    return run.stdout


def mca(tool, mcpu, lines):
    """llvm-mca's schedule of a block repeated: (uops, dispatch width, cycles), per execution."""
    iters = 100
    txt = run_mca(tool, mcpu, lines, iters)
    uops = int(re.search(r"Total uOps:\s+(\d+)", txt).group(1)) / iters
    width = int(re.search(r"Dispatch Width:\s+(\d+)", txt).group(1))
    cycles = int(re.search(r"Total Cycles:\s+(\d+)", txt).group(1)) / iters
    return uops, width, cycles


def family(unit):
    """The units that can stand in for one another: `Zn3FPP0`..`Zn3FPP3` are one family
    (`Zn3FPP`), the units `.0`, `.1` of `Zn3FPP45` another."""
    if "." in unit:
        return unit.split(".")[0]
    return re.sub(r"\d+$", "", unit)


CALIBRATED = {}


def demands(tool, mcpu, text):
    """What one instruction needs, per family: [(family, allowed units, cycles)]. From
    llvm-mca on 16 independent copies of it (vector destinations renamed to 8 registers,
    vector sources to 8 others), so that its scheduler, never waiting on a chain, spreads
    the copies over every unit the instruction may use."""
    if text in CALIBRATED:
        return CALIBRATED[text]
    m = re.match(r"(\S+)\s*(.*)", text)
    op, args = m.group(1), m.group(2)
    parts = re.split(r",(?![^(]*\))", args) if args else []
    regs = [x for x in parts if re.fullmatch(r"%[xyz]mm\d+", x.strip())]
    # A zero or ones idiom (`vxorps %x, %x, %x`) is copied as it is.
    idiom = len(regs) > 1 and len(set(r.strip() for r in regs)) == 1
    copies = []
    for k in range(16):
        if idiom:
            copies.append(text)
            continue
        new = []
        src = 0
        for j, x in enumerate(parts):
            r = re.fullmatch(r"\s*%([xyz])mm\d+\s*", x)
            if r and j == len(parts) - 1:
                new.append(f"%{r.group(1)}mm{k % 8}")
            elif r:
                new.append(f"%{r.group(1)}mm{8 + src % 8}")
                src += 1
            else:
                new.append(x.strip())
        copies.append(f"{op} {','.join(new)}" if new else op)
    per = pressure(run_mca(tool, mcpu, copies, 50))
    fam = collections.defaultdict(lambda: [set(), 0.0])
    for unit, v in per.items():
        if v > 0:
            fam[family(unit)][0].add(unit)
            fam[family(unit)][1] += v / 16
    out = [(f, frozenset(u), c) for f, (u, c) in fam.items()]
    CALIBRATED[text] = out
    return out


def floor_of(need):
    """The least cycles in which the units can do `need` ({(family, allowed units): cycles}):
    over every set S of a family's units, the work that only S can do, over |S| (a
    fractional assignment meets all of these bounds at once, by Hall's theorem)."""
    best, where = 0.0, ""
    units = collections.defaultdict(set)
    for (f, allowed) in need:
        units[f] |= allowed
    for f, us in units.items():
        us = sorted(us)
        for r in range(1, len(us) + 1):
            for S in itertools.combinations(us, r):
                S = set(S)
                work = sum(c for (g, allowed), c in need.items() if g == f and allowed <= S)
                if work / len(S) > best:
                    best, where = work / len(S), "+".join(sorted(S))
    return best, where


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mcpu", default="znver3")
    ap.add_argument("--ghz", type=float, default=None)
    ap.add_argument("--runs", action="store_true", help="print every run's figures too")
    ap.add_argument("--lto", action="store_true",
                    help="build with lto = true, codegen-units = 1 (as compare's bench-lto)")
    ap.add_argument("--target-dir", default=None, help="cargo's --target-dir")
    ap.add_argument("cases", nargs="+")
    a = ap.parse_args()
    for tool in ["valgrind", "objdump"]:
        if not shutil.which(tool):
            die(f"{tool} not found")
    tool = find_mca()
    exe = build(a.lto, a.target_dir)
    ver = subprocess.run([tool, "--version"], capture_output=True, text=True).stdout
    ver = re.search(r"LLVM version (\S+)", ver)
    flags = os.environ.get("RUSTFLAGS", "")
    print(f"llvm-mca {ver.group(1) if ver else '?'} -mcpu={a.mcpu}; RUSTFLAGS={flags!r}"
          f"{', LTO' if a.lto else ''}; {os.path.relpath(exe, ROOT)}")
    print()
    ghz = f" | floor ns at {a.ghz} GHz | simulated ns" if a.ghz else ""
    print(f"| case | Ir/sample | covered | floor cycles/sample | busiest | simulated cycles/sample{ghz} |")
    print("|---|---:|---:|---:|---|---:|" + ("---:|---:|" if a.ghz else ""))
    for case in a.cases:
        per, total, samples = counts(exe, case)
        ins, order = disassemble(exe, min(per), max(per))
        need = collections.Counter()
        uops_tot = 0.0
        sim_tot = 0.0
        width = 1
        covered = 0
        for r in runs(per, ins, order):
            n = per[r[0]]
            lines = [t for t in (usable(ins[x]) for x in r) if t]
            covered += n * len(r)
            if not lines:
                continue
            uops, width, cycles = mca(tool, a.mcpu, lines)
            run_need = collections.Counter()
            for t in lines:
                for f, allowed, c in demands(tool, a.mcpu, t):
                    run_need[(f, allowed)] += c
            for k, v in run_need.items():
                need[k] += n * v
            uops_tot += n * uops
            sim_tot += n * cycles
            if a.runs and n * len(r) > total / 100:
                pipes, busy = floor_of(run_need)
                print(f"|   run {r[0]:#x}, {len(r)} instructions x {n} | | | "
                      f"{max(pipes, uops / width):.2f} per execution | {busy} | "
                      f"{cycles:.2f} per execution |" + (" | |" if a.ghz else ""))
        pipes, busiest = floor_of(need)
        floor = max(pipes, uops_tot / width)
        which = busiest if pipes >= uops_tot / width else f"dispatch ({width} wide)"
        row = (f"| {case} | {total / samples:.2f} | {100 * covered / total:.1f}% | "
               f"{floor / samples:.3f} | {which} | {sim_tot / samples:.3f} |")
        if a.ghz:
            row += f" {floor / samples / a.ghz:.3f} | {sim_tot / samples / a.ghz:.3f} |"
        print(row)


if __name__ == "__main__":
    main()
