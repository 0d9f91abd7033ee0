#!/usr/bin/env python3
"""The cost of a step per vehicle model against the unicycle's (docs/vehicle-models.md, "Cost").

    scripts/plants-bench.py [--run]

Reads criterion's estimates of `cargo bench -p gvf-sim --bench plants` (the group `step`, one
benchmark per model: the runner's whole step on the fixed-wing case 2 x 15, 6000 steps per
iteration; and the group `step-from-states`, one step from each of the same 600 states) from
target/criterion/GROUP/NAME/new/estimates.json and prints one Markdown row per model and group:
the mean time per step (ns) and its ratio to the unicycle's. With `--run`, runs the bench
first (`--warm-up-time 1 --measurement-time 5`).

Standard library only.
"""

import json
import os
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
STEPS = 6000
MODELS = [
    "unicycle",
    "fixed-wing",
    "fixed-wing-20hz",
    "boat-20hz",
    "fixed-wing-20hz-noise-latency",
    "fixed-wing-turbulence",
]


GROUPS = [("step", STEPS, MODELS), ("step-from-states", 600, MODELS[:4])]


def mean_ns(group, steps, name):
    path = os.path.join(ROOT, "target", "criterion", group, name, "new", "estimates.json")
    with open(path, encoding="utf-8") as f:
        return json.load(f)["mean"]["point_estimate"] / steps


def main(argv):
    if argv[1:] == ["--run"]:
        subprocess.run(
            ["cargo", "bench", "-p", "gvf-sim", "--bench", "plants", "--",
             "--warm-up-time", "1", "--measurement-time", "5"],
            cwd=ROOT, check=True)
    elif argv[1:]:
        sys.exit(__doc__)
    print("| bench | model | ns per step | ratio to the unicycle |")
    print("|---|---|---|---|")
    for group, steps, models in GROUPS:
        base = mean_ns(group, steps, "unicycle")
        for name in models:
            t = mean_ns(group, steps, name)
            print(f"| {group} | {name} | {t:.0f} | {t / base:.2f} |")


if __name__ == "__main__":
    main(sys.argv)
