#!/usr/bin/env python3
"""The simulator sweep table of docs/parametric.md ("Sweeps in the simulator").

    scripts/parametric-sim-table.py [SWEEP.toml ...]

Runs each sweep (default: scenarios/sweeps/parametric-trefoil-random.toml,
parametric-trefoil-crossings.toml and parametric-figure-eight-params.toml) with `gvf-cli sweep` (release build) into a temporary
directory and prints one Markdown row per sweep and target frame: runs, runs started on a
crossing point of the trefoil (0 for another curve), runs converged (final distance to f(w) below 5 cm), singular
steps over all runs, the worst final distance. Standard library only.
"""

import csv
import math
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT = ["scenarios/sweeps/parametric-trefoil-random.toml",
           "scenarios/sweeps/parametric-trefoil-crossings.toml",
           "scenarios/sweeps/parametric-figure-eight-params.toml"]
# The trefoil R = 160 m, r = 80 m, omega_2 / omega_1 = 3/2 crosses itself at radius R, at 60,
# 180 and 300 degrees.
CROSSINGS = [(160 * math.cos(math.radians(a)), 160 * math.sin(math.radians(a)))
             for a in (60, 180, 300)]
CONVERGED_M = 0.05


def on_crossing(x, y):
    return any(math.hypot(x - cx, y - cy) < 1e-6 for cx, cy in CROSSINGS)


def frame(row):
    if "target.velocity[0]" not in row:
        return "the scenario's"
    v = (float(row.get("target.velocity[0]", 0)), float(row.get("target.velocity[1]", 0)))
    r = float(row.get("target.turn_rate", 0))
    if v == (0.0, 0.0) and r == 0.0:
        return "static"
    parts = []
    if v != (0.0, 0.0):
        parts.append(f"moving ({v[0]:g}, {v[1]:g}) m/s")
    if r != 0.0:
        parts.append(f"turning {r:g} rad/s")
    return ", ".join(parts)


def rows_of(sweep, out):
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "gvf-cli", "--", "sweep",
                    str(ROOT / sweep), "--out", str(out), "-q"], check=True, cwd=ROOT)
    with open(out, newline="") as f:
        return list(csv.DictReader(f))


def main(args):
    sweeps = args or DEFAULT
    print("| sweep | frame | runs | from a crossing | converged | singular steps | worst final distance (m) |")
    print("|---|---|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for k, sweep in enumerate(sweeps):
            rows = rows_of(sweep, pathlib.Path(tmp) / f"{k}.csv")
            groups = {}
            for row in rows:
                groups.setdefault(frame(row), []).append(row)
            for name, group in groups.items():
                d = [float(r["final_distance_m"]) for r in group]
                crossing = sum(on_crossing(float(r["vehicles[0].position[0]"]),
                                           float(r["vehicles[0].position[1]"])) for r in group)
                singular = sum(int(r["singular_steps"]) for r in group)
                converged = sum(x < CONVERGED_M for x in d)
                print(f"| `{pathlib.Path(sweep).stem}` | {name} | {len(group)} | {crossing} | "
                      f"{converged} | {singular} | {max(d):.1e} |")


if __name__ == "__main__":
    main(sys.argv[1:])
