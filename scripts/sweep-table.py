#!/usr/bin/env python3
"""Markdown tables of the outcomes of the shipped sweeps (docs/results.md).

    scripts/sweep-table.py [--run] DIR NAME...            one row per sweep
    scripts/sweep-table.py [--run] DIR NAME --by KEY...   one row per value of the KEYs

NAME is a sweep file's stem in scenarios/sweeps/. Each sweep is read from DIR/NAME.json and
DIR/NAME.csv, the summary and the table of
`gvf-cli sweep scenarios/sweeps/NAME.toml --out DIR/NAME.csv --summary DIR/NAME.json`. With
`--run`, a missing one is made first (`cargo run --release -p gvf-cli -- sweep ...`, or the
binary $GVF_CLI names, on every core).

One row per sweep (from its summary): the runs, the rate and 95 % Wilson interval of the runs
that converged, that ended circling in a reactive band and that entered a repulsive circle, and
the least clearance (over every run that did not start inside a repulsive circle).

One row per combination of the KEYs' values (the table's columns, e.g. `gains.k_o1`), in the
order of the table: the runs, the count of each outcome and the least clearance over those of
its runs that did not start inside a repulsive circle.

Standard library only.
"""

import csv
import json
import os
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
OUTCOMES = ("converged", "circling", "repulsive", "rejoining", "diverged")


def load(out_dir, name, run):
    """The summary and the table of a sweep, made first with `run` when missing."""
    summary, table = (os.path.join(out_dir, f"{name}.{ext}") for ext in ("json", "csv"))
    if not (os.path.exists(summary) and os.path.exists(table)):
        if not run:
            sys.exit(f"error: {summary}: no such summary (make it with --run)")
        cli = [os.environ["GVF_CLI"]] if os.environ.get("GVF_CLI") else [
            "cargo", "run", "-q", "--release", "-p", "gvf-cli", "--"]
        subprocess.run(cli + ["sweep", os.path.join(ROOT, "scenarios", "sweeps", f"{name}.toml"),
                              "--out", table, "--summary", summary, "-q"], check=True, cwd=ROOT)
    with open(summary) as f:
        s = json.load(f)
    if not s["complete"]:
        sys.exit(f"error: {summary}: the sweep did not complete")
    with open(table, newline="") as f:
        return s, list(csv.DictReader(f))


def rate(s, outcome):
    o = next(o for o in s["outcomes"] if o["outcome"] == outcome)
    if o["count"] == 0:
        return "0"
    lo, hi = (100 * x for x in o["wilson95"])
    return f"{100 * o['rate']:.1f} % ({lo:.1f}–{hi:.1f})"


def least_clearance(rows):
    """The least clearance (m) over every obstacle of the rows that did not start inside a
    repulsive circle."""
    values = [float(r[k]) for r in rows if r["started_in_repulsive"] == "false"
              for k in r if k.startswith("obstacles[") and k.endswith("].min_clearance_m")]
    return f"{min(values):.2f} m" if values else "–"


def by_sweep(out_dir, names, run):
    summaries = {name: load(out_dir, name, run)[0] for name in names}
    print("| sweep | runs | converged | circling in a reactive band | entered a repulsive circle "
          "| least clearance |")
    print("|---|---|---|---|---|---|")
    for name, s in summaries.items():
        print(f"| `{name}.toml` | {s['runs']} | {rate(s, 'converged')} | {rate(s, 'circling')} "
              f"| {rate(s, 'repulsive')} | {s['least_clearance_m']['value']:.2f} m |")


def by_keys(out_dir, name, keys, run):
    _, rows = load(out_dir, name, run)
    missing = [k for k in keys if k not in rows[0]]
    if missing:
        sys.exit(f"error: {name}: no column {missing[0]!r} (varied: the columns after `index`)")
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in keys), []).append(r)
    print("| " + " | ".join(f"`{k}`" for k in keys) + " | runs | "
          + " | ".join(OUTCOMES) + " | least clearance |")
    print("|" + "---|" * (len(keys) + len(OUTCOMES) + 2))
    for values, group in groups.items():
        counts = [sum(r["outcome"] == o for r in group) for o in OUTCOMES]
        print("| " + " | ".join(values) + f" | {len(group)} | "
              + " | ".join(map(str, counts)) + f" | {least_clearance(group)} |")


def main():
    args = sys.argv[1:]
    run = "--run" in args
    args = [a for a in args if a != "--run"]
    keys = []
    if "--by" in args:
        i = args.index("--by")
        args, keys = args[:i], args[i + 1:]
    if len(args) < 2 or (keys and len(args) != 2) or "--by" in keys:
        sys.exit(__doc__.split("\n\n")[1])
    out_dir, names = args[0], args[1:]
    os.makedirs(out_dir, exist_ok=True)
    if keys:
        by_keys(out_dir, names[0], keys, run)
    else:
        by_sweep(out_dir, names, run)


if __name__ == "__main__":
    main()
