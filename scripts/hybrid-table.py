#!/usr/bin/env python3
"""The acceptance table of the `hybrid` avoidance mode (README, "Hybrid avoidance, measured").

    scripts/hybrid-table.py [--run] DIR CAMPAIGN...

CAMPAIGN is case1-grid, case1-random, case2-starts, crossing or overlap. For each, without and
with a turn-rate limit, the sweep files `scenarios/sweeps/hybrid-CAMPAIGN[-limited][-ccw|-auto].toml`
(every obstacle `ccw`, `auto`, `hybrid`; case 2 without a limit takes `case2-starts-ccw.toml`
and `case2-starts-auto.toml`) are read from `DIR/NAME.csv`, the tables of
`gvf-cli sweep FILE --out DIR/NAME.csv --summary DIR/NAME.json`. With `--run`, each missing table
is made first, one sweep at a time (`cargo run --release -p gvf-cli -- sweep ...`, or the binary
$GVF_CLI names, on every core; set GVF_SWEEP_THREADS to use fewer). Prints one Markdown row per mode:

- converged: O1 and outside every reactive area at the end (all obstacles' final region safe);
- entries: runs that entered a repulsive circle; avoidable: of those, the runs that entered one
  from a start avoidable for that obstacle (the table's `obstacles[j].avoidable`);
- effort: median of `control_effort` (∫ r² dt), and its ratio to `ccw`'s;
- max |r|: median and maximum of the runs' `max_abs_turn_rate`, and the maximum's ratio to `ccw`'s;
- switches: median and maximum of the runs' `switches` (the hybrid mode's changes of mode).

Standard library only.
"""

import csv
import os
import statistics
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
LIMIT = {"case1-grid": 1.5, "case1-random": 1.5}  # the others: 0.5 rad/s


def sweep_name(campaign, limited, mode):
    if campaign == "case2-starts" and not limited and mode != "hybrid":
        return f"case2-starts-{mode}"
    name = f"hybrid-{campaign}" + ("-limited" if limited else "")
    return name if mode == "hybrid" else f"{name}-{mode}"


def table(out_dir, name, run):
    path = os.path.join(out_dir, f"{name}.csv")
    if not os.path.exists(path):
        if not run:
            sys.exit(f"error: {path}: no such table (make it with --run)")
        cli = [os.environ["GVF_CLI"]] if os.environ.get("GVF_CLI") else [
            "cargo", "run", "-q", "--release", "-p", "gvf-cli", "--"]
        cmd = cli + ["sweep",
               os.path.join(ROOT, "scenarios", "sweeps", f"{name}.toml"),
               "--out", path, "--summary", os.path.join(out_dir, f"{name}.json"), "-q"]
        if os.environ.get("GVF_SWEEP_THREADS"):
            cmd += ["--threads", os.environ["GVF_SWEEP_THREADS"]]
        subprocess.run(cmd, check=True, cwd=ROOT)
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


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
    out_dir, campaigns = args[0], args[1:]
    os.makedirs(out_dir, exist_ok=True)
    print("| campaign | `max_turn_rate` | mode | converged and outside | entries (avoidable) "
          "| median effort (× `ccw`) | max \\|r\\| median / max (max × `ccw`) | switches median / max |")
    print("|---|---|---|---|---|---|---|---|")
    for campaign in campaigns:
        for limited in (False, True):
            limit = f"{LIMIT.get(campaign, 0.5)} rad/s" if limited else "none"
            res = {m: outcome(table(out_dir, sweep_name(campaign, limited, m), run))
                   for m in ("ccw", "auto", "hybrid")}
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
