#!/usr/bin/env python3
"""The comparison table of the avoidance modes (docs/hybrid-avoidance.md).

    scripts/hybrid-table.py [--run] DIR SWEEP...

SWEEP names a sweep file `scenarios/sweeps/SWEEP.toml` (hybrid-case1-grid, hybrid-case1-random,
hybrid-case2-starts, hybrid-crossing, hybrid-overlap) whose table and summary are read from
`DIR/SWEEP.csv` and `DIR/SWEEP.json`, as `gvf-cli sweep FILE --out DIR/SWEEP.csv --summary
DIR/SWEEP.json` writes them. With `--run`, each missing table is made first, one sweep at a time
(`cargo run --release -p gvf-cli -- sweep ...`, or the binary $GVF_CLI names, on every core; set
GVF_SWEEP_THREADS to use fewer). The rows are grouped by the table's own columns: the turn-rate
limit (`vehicles[0].max_turn_rate`, empty where unset) and every obstacle's circulation
(`obstacles[*].circulation`), each in the order the table first shows it; the campaign is the
summary's scenario name. Prints one Markdown row per limit and circulation:

- converged: O1 and outside every reactive area at the end (all obstacles' final region safe);
- entries: runs that entered a repulsive circle; avoidable: of those, the runs that entered one
  from a start avoidable for that obstacle (the table's `obstacles[j].avoidable`);
- effort: median of `control_effort` (∫ r² dt), and its ratio to `ccw`'s;
- max |r|: median and maximum of the runs' `max_abs_turn_rate`, and the maximum's ratio to `ccw`'s;
- switches: median and maximum of the runs' `switches` (the hybrid mode's changes of mode).

Standard library only.
"""

import csv
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
LIMIT = "vehicles[0].max_turn_rate"
CIRCULATION = "obstacles[*].circulation"


def table(out_dir, name, run):
    path = os.path.join(out_dir, f"{name}.csv")
    summary = os.path.join(out_dir, f"{name}.json")
    if not os.path.exists(path):
        if not run:
            sys.exit(f"error: {path}: no such table (make it with --run)")
        cli = [os.environ["GVF_CLI"]] if os.environ.get("GVF_CLI") else [
            "cargo", "run", "-q", "--release", "-p", "gvf-cli", "--"]
        cmd = cli + ["sweep",
               os.path.join(ROOT, "scenarios", "sweeps", f"{name}.toml"),
               "--out", path, "--summary", summary, "-q"]
        if os.environ.get("GVF_SWEEP_THREADS"):
            cmd += ["--threads", os.environ["GVF_SWEEP_THREADS"]]
        subprocess.run(cmd, check=True, cwd=ROOT)
    with open(summary) as f:
        campaign = json.load(f)["scenario"]
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for column in (LIMIT, CIRCULATION):
        if rows and column not in rows[0]:
            sys.exit(f"error: {path}: no column {column}")
    return campaign, rows


def groups(rows, column):
    """The rows by the values of `column`, in the order the table first shows them."""
    out = {}
    for r in rows:
        out.setdefault(r[column], []).append(r)
    return out


def obstacles(row):
    j = 0
    while f"obstacles[{j}].final_region" in row:
        yield j
        j += 1


def outcome(rows):
    def entered(r, j):
        return int(r[f"obstacles[{j}].repulsive_entries"]) > 0

    def avoidable_entry(r):
        return any(entered(r, j) and r[f"obstacles[{j}].avoidable"] == "true"
                   for j in obstacles(r))

    max_rate = [float(r["max_abs_turn_rate"]) for r in rows]
    switches = [int(r["switches"]) for r in rows]
    return {
        "runs": len(rows),
        "converged": sum(r["O1"] == "true"
                         and all(r[f"obstacles[{j}].final_region"] == "safe"
                                 for j in obstacles(r)) for r in rows),
        "entries": sum(any(entered(r, j) for j in obstacles(r)) for r in rows),
        "avoidable": sum(avoidable_entry(r) for r in rows),
        "effort": statistics.median(float(r["control_effort"]) for r in rows),
        "rate_median": statistics.median(max_rate),
        "rate_max": max(max_rate),
        "switches_median": statistics.median(switches),
        "switches_max": max(switches),
    }


def main():
    args = sys.argv[1:]
    run = "--run" in args
    args = [a for a in args if a != "--run"]
    if len(args) < 2:
        sys.exit(__doc__.split("\n\n")[1])
    out_dir, sweeps = args[0], args[1:]
    os.makedirs(out_dir, exist_ok=True)
    print("| campaign | `max_turn_rate` | mode | converged and outside | entries (avoidable) "
          "| median effort (× `ccw`) | max \\|r\\| median / max (max × `ccw`) | switches median / max |")
    print("|---|---|---|---|---|---|---|---|")
    for name in sweeps:
        campaign, rows = table(out_dir, name, run)
        for value, limited in groups(rows, LIMIT).items():
            limit = f"{float(value)} rad/s" if value else "none"
            res = {m: outcome(r) for m, r in groups(limited, CIRCULATION).items()}
            ccw = res["ccw"]
            for mode, o in res.items():
                print(f"| {campaign} | {limit} | `{mode}` "
                      f"| {100 * o['converged'] / o['runs']:.1f} % of {o['runs']} "
                      f"| {o['entries']} ({o['avoidable']}) "
                      f"| {o['effort']:.2f} ({o['effort'] / ccw['effort']:.2f}) "
                      f"| {o['rate_median']:.2f} / {o['rate_max']:.1f} "
                      f"({o['rate_max'] / ccw['rate_max']:.2f}) "
                      f"| {o['switches_median']:g} / {o['switches_max']} |")


if __name__ == "__main__":
    main()
