#!/usr/bin/env python3
"""Flat profile of one function's call tree from a QEMU execution log.

    firmware_profile.py ELF_SYMBOLS LOG ROOT [CALLER]

ELF_SYMBOLS: `llvm-nm -n ELF` output; LOG: `qemu-system-arm -d in_asm,exec,nochain -D LOG`;
ROOT: a substring of the (mangled) name of the function to profile; CALLER: substrings of the
names of the functions that call it, separated by `|` (default `cortex_m_rt_main|measure`:
the profile of ROOT ends when execution is back in one of them).

Each translation block's instructions (from the `in_asm` part of the log) are counted every
time it runs (`exec` lines), and attributed to the function that contains it; only while ROOT
runs. Prints the instructions per call of ROOT by function, with each function's share and
its calls per call of ROOT, and the total. Counting stops when execution is back in
a CALLER: whatever ROOT's caller runs between calls must be in a function of such a name (in
the `cost` binary the measurement loops are `measure`, `measure_step` or inlined into `main`).
"""
import bisect
import collections
import re
import sys


def main():
    symbols, log, root = sys.argv[1:4]
    callers = (sys.argv[4] if len(sys.argv) > 4 else "cortex_m_rt_main|measure").split("|")
    syms = []
    with open(symbols) as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 3 and parts[1] in "tT":
                syms.append((int(parts[0], 16) & ~1, parts[2]))
    syms.sort()
    starts = [a for a, _ in syms]
    entries = set(starts)

    def name(pc):
        i = bisect.bisect_right(starts, pc) - 1
        return syms[i][1] if i >= 0 else "?"

    roots = [a for a, n in syms if root in n]
    if not roots:
        sys.exit(f"no function matches {root!r}")
    size = {}
    block = None
    count = 0
    inside = False
    calls_of_root = 0
    per = collections.Counter()
    calls = collections.Counter()
    trace = re.compile(r"^Trace \d+: 0x[0-9a-f]+ \[[0-9a-f]+/([0-9a-f]+)/")
    with open(log) as f:
        for line in f:
            if line.startswith("Trace"):
                m = trace.match(line)
                if not m:
                    continue
                pc = int(m.group(1), 16)
                fn = name(pc)
                if pc in roots:
                    inside = True
                    calls_of_root += 1
                elif any(c in fn for c in callers):
                    inside = False
                if inside:
                    per[fn] += size.get(pc, 0)
                    if pc in entries:
                        calls[fn] += 1
            elif line.startswith("IN:"):
                block, count = None, 0
            elif line.startswith("0x"):
                # One instruction of the block being translated (a block translated again
                # gets its size afresh).
                pc = int(line.split(":")[0], 16)
                if block is None:
                    block = pc
                count += 1
                # A block translated again at the same address (QEMU's one-instruction blocks
                # around I/O under -icount) keeps the larger size: an overcount of those rare
                # runs, not an undercount of the common ones.
                size[block] = max(size.get(block, 0), count)
            else:
                block = None
    if calls_of_root == 0:
        sys.exit(f"{root!r} never ran")
    total = sum(per.values())
    print(f"{'per call':>9} {'share':>6} {'calls':>6}  function")
    for fn, n in per.most_common(25):
        print(f"{n / calls_of_root:9.0f} {100 * n / total:5.1f}% {calls[fn] / calls_of_root:6.2f}  {fn}")
    print(f"{total / calls_of_root:9.0f} instructions per call of {root}, {calls_of_root} calls")


if __name__ == "__main__":
    main()
