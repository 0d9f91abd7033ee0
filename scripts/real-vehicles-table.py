#!/usr/bin/env python3
"""The avoidance modes on real vehicles: lagged, sampled turn rates (docs/real-vehicles.md).

    scripts/real-vehicles-table.py [--run] DIR SWEEP...

SWEEP names a sweep file `scenarios/sweeps/SWEEP.toml` (fixed-wing-case2-lag0.5,
fixed-wing-case2-lag1.0, boat-case1, boat-case1-turbulence) whose table and summary are read
from `DIR/SWEEP.csv` and `DIR/SWEEP.json`, or made first with `--run`, exactly as
scripts/hybrid-table.py does (same environment: GVF_CLI, GVF_SWEEP_THREADS). The rows are
grouped by the table's columns `obstacles[*].circulation` and `vehicles[0].lag_compensation`;
each group's outcome is hybrid-table.py's (converged and outside every reactive area, entries
and of those from avoidable starts, for the vehicle's model, median effort), plus:

- circling: runs that end inside a reactive area (a circling deadlock);
- final distance: median and 90th percentile of the runs' `final_distance_m` (m), what a
  convergence tolerance has to allow for (in turbulence it is the gust-driven error).

Standard library only.
"""

import importlib.util
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("hybrid_table", os.path.join(HERE, "hybrid-table.py"))
hybrid = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(hybrid)

COMPENSATION = "vehicles[0].lag_compensation"


def percentile(values, p):
    values = sorted(values)
    return values[min(len(values) - 1, int(p * len(values)))]


def circling(rows):
    return sum(any(r[f"obstacles[{j}].final_region"] != "safe" for j in hybrid.obstacles(r))
               for r in rows)


def main():
    args = sys.argv[1:]
    run = "--run" in args
    args = [a for a in args if a != "--run"]
    if len(args) < 2:
        sys.exit(__doc__.split("\n\n")[1])
    out_dir, sweeps = args[0], args[1:]
    os.makedirs(out_dir, exist_ok=True)
    print("| campaign | lag compensation | mode | converged and outside | circling "
          "| entries (avoidable) | median effort | final distance median / p90 |")
    print("|---|---|---|---|---|---|---|---|")
    for name in sweeps:
        campaign, rows = hybrid.table(out_dir, name, run, (hybrid.CIRCULATION, COMPENSATION))
        for comp, by_comp in hybrid.groups(rows, COMPENSATION).items():
            for mode, group in hybrid.groups(by_comp, hybrid.CIRCULATION).items():
                o = hybrid.outcome(group)
                dist = [float(r["final_distance_m"]) for r in group]
                print(f"| {campaign} | {'on' if comp == 'true' else 'off'} | `{mode}` "
                      f"| {100 * o['converged'] / o['runs']:.1f} % of {o['runs']} "
                      f"| {circling(group)} "
                      f"| {o['entries']} ({o['avoidable']}) "
                      f"| {o['effort']:.2f} "
                      f"| {percentile(dist, 0.5):.3f} / {percentile(dist, 0.9):.3f} |")


if __name__ == "__main__":
    main()
