#!/usr/bin/env python3
"""Stack frames of the firmware's largest functions, read from their prologues.

Disassembles the release build of the firmware (`cargo build --release`, then this script,
in examples/firmware) with llvm-objdump and adds up, per function, what its first twelve
instructions take from the stack: the registers of `push` (4 bytes each) and `vpush` (8
each) and the immediates of `sub sp`. Prints the largest frames, largest first. A
function's frame, not the depth of a call chain: add the frames of the callers.

Usage: python3 tools/frames.py [ELF] [COUNT]   (default: the firmware binary, 12 rows)
"""
import re
import subprocess
import sys

ELF = sys.argv[1] if len(sys.argv) > 1 else "target/thumbv7em-none-eabihf/release/mnoise-firmware"
COUNT = int(sys.argv[2]) if len(sys.argv) > 2 else 12


def main():
    asm = subprocess.run(["llvm-objdump", "-d", "-C", "--triple=thumbv7em", "--no-show-raw-insn", ELF],
                         check=True, capture_output=True, text=True).stdout
    frames, fn, n = {}, None, 0
    for line in asm.splitlines():
        m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if m:
            fn, n = m.group(1), 0
            frames[fn] = 0
            continue
        if fn is None:
            continue
        n += 1
        f = line.split("\t")
        if n > 12 or len(f) < 3:
            continue
        op, args = f[1].strip(), f[2].strip()
        if op in ("push", "push.w"):
            frames[fn] += 4 * len(args.strip("{}").split(","))
        elif op == "vpush":
            frames[fn] += 8 * len(args.strip("{}").split(","))
        elif op in ("sub", "sub.w", "subw") and args.startswith("sp"):
            frames[fn] += int(re.search(r"#(\d+)", args).group(1))
    if not frames:
        sys.exit("no functions in " + ELF)
    print("| function | frame (bytes) |")
    print("|---|---:|")
    for name, size in sorted(frames.items(), key=lambda x: -x[1])[:COUNT]:
        print(f"| `{name}` | {size} |")


main()
