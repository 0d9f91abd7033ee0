#!/usr/bin/env python3
"""Worst-case stack depth (bytes) of an ELF from the given root functions.

Frames come from the .stack_sizes section (rustc -Z emit-stack-sizes, kept by the linker), the
call graph from the disassembly (llvm-objdump: direct `bl`/`b` to a symbol). It refuses
recursion and names functions with indirect calls (their callees are not counted).
Usage: stack-depth.py [-v] ELF ROOT... (used by scripts/size-cortex-m.sh); -v prints the deepest
chain, one frame a line, on stderr.
"""
import re
import subprocess
import sys


def run(*cmd):
    return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout


def main():
    flags = [a for a in sys.argv[1:] if a.startswith("-")]
    elf, *roots = [a for a in sys.argv[1:] if not a.startswith("-")]
    frames = {}
    for m in re.finditer(r"Functions: \[([^\]]+)\]\s*Size: (0x[0-9A-Fa-f]+)",
                         run("llvm-readobj", "--stack-sizes", elf)):
        for f in m.group(1).split(", "):
            frames[f] = int(m.group(2), 16)
    calls, indirect, cur = {}, set(), None
    local = ("$", ".L")  # ARM mapping symbols and local labels are not functions
    for line in run("llvm-objdump", "-d", "--no-show-raw-insn", elf).splitlines():
        m = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
        if m:
            if not m.group(1).startswith(local):
                cur = m.group(1)
                calls.setdefault(cur, set())
            continue
        m = re.search(r"\s(?:bl|blx|b|b\.w)\s+0x[0-9a-f]+ <([^>+]+)(?:\+0x[0-9a-f]+)?>", line)
        if cur and m and not m.group(1).startswith(local) and m.group(1) != cur:
            calls[cur].add(m.group(1))
        elif cur and re.search(r"\sblx\s+r\d", line):
            indirect.add(cur)
    memo, deepest = {}, {}

    def worst(f, chain=()):
        if f in chain:
            sys.exit(f"recursion through {f}")
        if f not in memo:
            below = max(calls.get(f, ()), key=lambda g: worst(g, chain + (f,)), default=None)
            memo[f] = frames.get(f, 0) + (worst(below) if below else 0)
            deepest[f] = below
        return memo[f]

    root = max(roots, key=worst)
    print(worst(root))
    if "-v" in flags:
        f = root
        while f:
            print(f"{frames.get(f, 0):6} {f}", file=sys.stderr)
            f = deepest[f]
    if indirect:
        print("indirect calls (callees not counted) in: " + ", ".join(sorted(indirect)),
              file=sys.stderr)


if __name__ == "__main__":
    main()
