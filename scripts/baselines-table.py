#!/usr/bin/env python3
"""The comparison tables of gvf and the baseline laws (docs/baselines.md).

    scripts/baselines-table.py [--run] DIR

Reads `DIR/NAME.csv`, the tables of `gvf-cli sweep scenarios/sweeps/NAME.toml --out DIR/NAME.csv
--summary DIR/NAME.json`, for NAME in baselines-line, baselines-loiter, baselines-case2 and
baselines-line-excess. With `--run`, each missing table is made first (`cargo run --release -p
gvf-cli -- sweep ...`, or the binary $GVF_CLI names; GVF_SWEEP_THREADS sets the threads).

Prints one Markdown table per sweep, one row per law (and wind, where it is varied):

- converged: runs that met O1 (within `metrics.convergence_tolerance` of the path from some
  time to the end), of all runs;
- t_c: median convergence time of the converged runs, s;
- RMS e, max e: medians over the converged runs of the cross-track error's RMS and maximum
  from the convergence time on, m;
- final e: median distance to the path at the end over all runs, m;
- effort: median of `control_effort` (the integral of r^2 dt), rad^2/s;
- max |r|: median of `max_abs_turn_rate`, rad/s; saturated: median share of the run at the
  turn-rate limit.

Standard library only.
"""

import csv
import os
import statistics
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
SWEEPS = ["baselines-line", "baselines-loiter", "baselines-case2", "baselines-line-excess"]
LAWS = ["gvf", "l1", "npfg", "nelson", "carrot"]


def table(out_dir, name, run):
    path = os.path.join(out_dir, f"{name}.csv")
    if not os.path.exists(path):
        if not run:
            sys.exit(f"error: {path}: no such table (make it with --run)")
        cli = [os.environ["GVF_CLI"]] if os.environ.get("GVF_CLI") else [
            "cargo", "run", "-q", "--release", "-p", "gvf-cli", "--"]
        cmd = cli + ["sweep", os.path.join(ROOT, "scenarios", "sweeps", f"{name}.toml"),
                     "--out", path, "--summary", os.path.join(out_dir, f"{name}.json"), "-q"]
        if os.environ.get("GVF_SWEEP_THREADS"):
            cmd += ["--threads", os.environ["GVF_SWEEP_THREADS"]]
        subprocess.run(cmd, check=True, cwd=ROOT)
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def median(values, fmt):
    values = [float(v) for v in values if v != ""]
    return fmt.format(statistics.median(values)) if values else "-"


def wind_key(rows):
    keys = [k for k in rows[0] if k.startswith("wind.velocity[")]
    return keys[0] if keys else None


def print_table(name, rows):
    wind = wind_key(rows)
    head = (["law"] + (["wind, m/s"] if wind else [])
            + ["converged", "t_c, s", "RMS e, m", "max e, m", "final e, m", "effort",
               "max abs r, rad/s", "saturated"])
    print(f"{name} ({len(rows)} runs)\n")
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    winds = sorted({float(r[wind]) for r in rows}) if wind else [None]
    for w in winds:
        for law in LAWS:
            sel = [r for r in rows if r["law"] == law and (w is None or float(r[wind]) == w)]
            if not sel:
                continue
            conv = [r for r in sel if r["O1"] == "true"]
            cells = [law] + ([f"{w:g}"] if wind else []) + [
                f"{len(conv)}/{len(sel)}",
                median([r["convergence_time_s"] for r in conv], "{:.1f}"),
                median([r["cross_track_rms_m"] for r in conv], "{:.3f}"),
                median([r["cross_track_max_m"] for r in conv], "{:.3f}"),
                median([r["final_distance_m"] for r in sel], "{:.3g}"),
                median([r["control_effort"] for r in sel], "{:.3f}"),
                median([r["max_abs_turn_rate"] for r in sel], "{:.3f}"),
                median([r["saturated_fraction"] for r in sel], "{:.1%}"),
            ]
            print("| " + " | ".join(cells) + " |")
    print()


def main(argv):
    run = "--run" in argv
    args = [a for a in argv if a != "--run"]
    if len(args) != 1:
        sys.exit(__doc__)
    os.makedirs(args[0], exist_ok=True)
    for name in SWEEPS:
        print_table(name, table(args[0], name, run))


if __name__ == "__main__":
    main(sys.argv[1:])
