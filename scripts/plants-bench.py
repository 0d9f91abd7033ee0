#!/usr/bin/env python3
"""The cost of a step per vehicle model against the unicycle's (docs/vehicle-models.md, "Cost").

    scripts/plants-bench.py [--run]

Reads criterion's estimates of `cargo bench -p gvf-sim --bench plants` (the group `step`, one
benchmark per model: the runner's whole step on the fixed-wing case 2 x 15, 6000 steps per
iteration) from target/criterion/step/NAME/new/estimates.json and prints one Markdown row per
model: the mean time per step (ns) and its ratio to the unicycle's. With `--run`, runs the bench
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


def mean_ns(name):
    path = os.path.join(ROOT, "target", "criterion", "step", name, "new", "estimates.json")
    with open(path, encoding="utf-8") as f:
        return json.load(f)["mean"]["point_estimate"] / STEPS


def main(argv):
    if argv[1:] == ["--run"]:
        subprocess.run(
            ["cargo", "bench", "-p", "gvf-sim", "--bench", "plants", "--",
             "--warm-up-time", "1", "--measurement-time", "5"],
            cwd=ROOT, check=True)
    elif argv[1:]:
        sys.exit(__doc__)
    base = mean_ns("unicycle")
    print("| model | ns per step | ratio to the unicycle |")
    print("|---|---|---|")
    for name in MODELS:
        t = mean_ns(name)
        print(f"| {name} | {t:.0f} | {t / base:.2f} |")


if __name__ == "__main__":
    main(sys.argv)
