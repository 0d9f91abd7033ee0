#!/usr/bin/env python3
"""The tables of docs/parametric.md: the convergence sweep and Paparazzi's offset per speed.

    scripts/parametric-tables.py [sweep|paparazzi]...

Runs gvf-core's examples `parametric_sweep` and `paparazzi_offset` (release build, feature
`parametric`) and prints their Markdown tables, each under a heading. Standard library only.
"""

import subprocess
import sys

EXAMPLES = {"sweep": "parametric_sweep", "paparazzi": "paparazzi_offset"}


def main(args):
    names = args or list(EXAMPLES)
    for name in names:
        if name not in EXAMPLES:
            sys.exit(f"error: {name}: not a table (sweep, paparazzi)")
    for name in names:
        out = subprocess.run(
            ["cargo", "run", "--release", "-q", "-p", "gvf-core", "--features", "parametric",
             "--example", EXAMPLES[name]],
            check=True, capture_output=True, text=True,
        ).stdout
        print(f"## {name}\n\n{out.strip()}\n")


if __name__ == "__main__":
    main(sys.argv[1:])
