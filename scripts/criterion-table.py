#!/usr/bin/env python3
"""A Markdown table of pairs of criterion benchmarks, from the estimates of their last run.

    scripts/criterion-table.py GROUP/A,B...

For each argument, one row: the criterion group GROUP, the median time of its benchmarks A and
B (criterion's `target/criterion/GROUP/NAME/new/estimates.json`, the median's point estimate)
and B / A. Run the benchmarks first (`cargo bench -p CRATE --bench BENCH -- FILTER`); a pair
without estimates is an error naming it. Standard library only.
"""

import json
import os
import sys

CRITERION = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "target", "criterion")


def median_ns(group, name):
    path = os.path.join(CRITERION, group, name, "new", "estimates.json")
    try:
        with open(path) as f:
            return json.load(f)["median"]["point_estimate"]
    except FileNotFoundError:
        sys.exit(f"error: {group}/{name}: no estimates at {path} (run its benchmark first)")


def duration(ns):
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return f"{ns / scale:.3g} {unit}"
    return f"{ns:.3g} ns"


def main():
    pairs = sys.argv[1:]
    if not pairs or any(p.count("/") != 1 or p.split("/")[1].count(",") != 1 for p in pairs):
        sys.exit(__doc__.split("\n\n")[1])
    rows = []
    for p in pairs:
        group, names = p.split("/")
        a, b = names.split(",")
        rows.append((group, a, b, median_ns(group, a), median_ns(group, b)))
    print("| criterion group | A | B | median A | median B | B / A |")
    print("|---|---|---|---|---|---|")
    for group, a, b, ta, tb in rows:
        print(f"| `{group}` | `{a}` | `{b}` | {duration(ta)} | {duration(tb)} | {tb / ta:.2f} |")


if __name__ == "__main__":
    main()
