#!/usr/bin/env python3
"""The separation table of docs/cooperative.md: teams of four from random starts.

    scripts/team-table.py [RUNS]
    scripts/team-table.py --rates
    scripts/team-table.py --spaced [RUNS]
    scripts/team-table.py --convergence

Each run puts four vehicles (unicycles at 1 m/s, turn-rate limit 0.6 rad/s) at random starts
15 to 30 m from paper case 2's moving target (uniform bearing and heading, Python's `random`
seeded with the run's index, so every run is the same every time) on the circle of
`scenarios/team-case2-separation.toml`, and runs them twice with `gvf-cli run` (the binary
$GVF_CLI names, else `cargo run --release -p gvf-cli`):

- blind: a separation of 2 mm / 1 mm, which acts on nothing but makes the report measure every
  pair's least distance;
- seeing: `separation = { reactive_radius = 2.5, repulsive_radius = 1 }` (the scenario's).

Prints one Markdown row per case: runs, runs in which a pair came within 1 m, separations lost
(entries into 1 m, all runs), runs in which every vehicle converged (O1), the least distance
over all runs. RUNS defaults to 40.

With `--rates`, runs `scenarios/team-crossing.toml` with every vehicle's loop at each
`guidance_rate` (none, 50, 20, 10, 5 Hz; the line added after each `max_turn_rate`) and prints
one row per rate: the steps between ticks, the least distance, the separations lost.

With `--spaced`, runs the coordinated teams of `scenarios/team-case2-spaced.toml` (no obstacles;
the random starts above, 15 to 30 m from the target) at each gain `k` (0.5, 2, 5 m/rad; and at
2 m/rad with `spacing = "angle"`) and of
`scenarios/team-case2-spaced-obstacles.toml` (case 2's two obstacles; four starts drawn in the box
x in [0, 80], y in [-20, 80] m around them, outside both reactive circles, 2 m or more apart; the
scenario's gain) and prints one row per case: runs, runs whose spacing error is below 1 deg over
the last 10 % of the run, runs in which every vehicle converged (O1), the median and the largest
time from which the spacing error stays below 1 deg, the largest spacing error over the last
10 %, entries into an obstacle's repulsive circle (all runs and vehicles), the least distance
between two vehicles. RUNS defaults to 100.

With `--convergence`, prints the constants of docs/cooperative.md, "Convergence", for case 2's
circle (r = 6 m, u = 1 m/s, the target at 0.3 m/s, k = 2 m/rad, U = 1.5 m, four vehicles all
to all, lambda_2 = lambda_max = 4, a 50 Hz loop): the period P of the time phase (the integral
of r / c over the turn, 10^5 midpoints), Omega = 2 pi / P, the linear rate lambda_2 Omega k / r
and its time constant, the saturated rate 2 Omega U / r and the half turn it takes, and the
largest k of a stable sampled consensus, 2 r / (lambda_max Omega T).
Standard library only.
"""

import json
import math
import os
import random
import shlex
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
SCENARIO = os.path.join(ROOT, "scenarios", "team-case2-separation.toml")


def cli():
    if os.environ.get("GVF_CLI"):
        return shlex.split(os.environ["GVF_CLI"])
    return ["cargo", "run", "--quiet", "--release", "-p", "gvf-cli", "--"]


def scenario(index, reactive, repulsive):
    with open(SCENARIO, encoding="utf-8") as f:
        text = f.read()
    text = text[: text.index("[[vehicles]]")]
    rng = random.Random(index)
    for i in range(4):
        bearing, distance = rng.uniform(0, 2 * math.pi), rng.uniform(15, 30)
        x, y = distance * math.cos(bearing), distance * math.sin(bearing)
        text += (
            f'\n[[vehicles]]\nname = "uav{i + 1}"\nposition = [{x:.2f}, {y:.2f}]\n'
            f"heading = {rng.uniform(-math.pi, math.pi):.3f}\nspeed = 1.0\n"
            f"max_turn_rate = 0.6\n"
            f"separation = {{ reactive_radius = {reactive}, repulsive_radius = {repulsive} }}\n"
        )
    return text


def report(text, tmp):
    path = os.path.join(tmp, "team.toml")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    out = os.path.join(tmp, "team.json")
    subprocess.run(
        cli() + ["run", path, "-o", os.path.join(tmp, "team.mcap"), "--report", out, "-q"],
        check=True,
        cwd=ROOT,
    )
    with open(out, encoding="utf-8") as f:
        return json.load(f)


def rates():
    with open(os.path.join(ROOT, "scenarios", "team-crossing.toml"), encoding="utf-8") as f:
        text = f.read()
    dt = 0.02
    print("| `guidance_rate` | ticks every | least distance | separations lost |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for hz in (None, 50.0, 20.0, 10.0, 5.0):
            lines = "max_turn_rate = 0.6\n" + (f"guidance_rate = {hz}\n" if hz else "")
            team = report(text.replace("max_turn_rate = 0.6\n", lines), tmp)["team"]
            if hz:
                every = max(1, math.floor(1 / (hz * dt) + 0.5))  # as Rust rounds, half away from 0
                actual = 1 / (every * dt)
                shown = f"{every} step{'s' if every > 1 else ''}"
                if abs(actual - hz) > 1e-6 * hz:
                    shown += f" ({actual:.1f} Hz)"
                name = f"{hz:g} Hz"
            else:
                name, shown = "none (every RK4 stage)", ""
            print(
                f"| {name} | {shown} | {team['min_distance_m']:.2f} m | {team['separations_lost']} |"
            )


def spaced_scenario(index, gain, obstacles, spacing="time"):
    name = "team-case2-spaced-obstacles.toml" if obstacles else "team-case2-spaced.toml"
    with open(os.path.join(ROOT, "scenarios", name), encoding="utf-8") as f:
        text = f.read()
    head = text[: text.index("[[vehicles]]")]
    tail = text[text.index("[[obstacles]]") :] if obstacles else ""
    if gain is not None:
        head = head.replace("gain = 2.0", f"gain = {gain}")
    head = head.replace('topology = "all"', f'topology = "all"\nspacing = "{spacing}"')
    rng = random.Random(index)
    starts = []
    while len(starts) < 4:
        if obstacles:
            x, y = rng.uniform(0, 80), rng.uniform(-20, 80)
            if math.hypot(x - 30, y - 20) <= 8 or math.hypot(x - 40, y - 50) <= 6:
                continue
            if any(math.hypot(x - a, y - b) < 2 for a, b, _ in starts):
                continue
        else:
            bearing, distance = rng.uniform(0, 2 * math.pi), rng.uniform(15, 30)
            x, y = distance * math.cos(bearing), distance * math.sin(bearing)
        starts.append((x, y, rng.uniform(-math.pi, math.pi)))
    for i, (x, y, h) in enumerate(starts):
        head += (
            f'[[vehicles]]\nname = "uav{i + 1}"\nposition = [{x:.2f}, {y:.2f}]\n'
            f"heading = {h:.3f}\nspeed = 1.0\nmax_turn_rate = 0.6\n\n"
        )
    return head + tail


def spaced(runs):
    cases = [
        ("no obstacles, k = 0.5 m/rad", 0.5, False, "time"),
        ("no obstacles, k = 2 m/rad", 2.0, False, "time"),
        ("no obstacles, k = 5 m/rad", 5.0, False, "time"),
        ('no obstacles, k = 2 m/rad, spacing = "angle"', 2.0, False, "angle"),
        ("case 2's obstacles, k = 2 m/rad", None, True, "time"),
    ]
    print(
        "| case | runs | spaced (< 1 deg) | all converged (O1) | time to 1 deg, median (s) "
        "| time to 1 deg, largest (s) | largest error, last 10 % (deg) "
        "| obstacle repulsive entries | least distance between vehicles (m) |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, gain, obstacles, spacing in cases:
            ok = converged = entries = 0
            times, worst, least = [], 0.0, math.inf
            for i in range(runs):
                r = report(spaced_scenario(i, gain, obstacles, spacing), tmp)
                sp = r["team"]["spacing"]
                ok += sp["tail_error_deg"] < 1.0
                worst = max(worst, sp["tail_error_deg"])
                if sp.get("converged_at_s") is not None:
                    times.append(sp["converged_at_s"])
                converged += all(v["objectives"]["O1"] for v in r["vehicles"])
                entries += sum(
                    o["repulsive_entries"] for v in r["vehicles"] for o in v["metrics"]["obstacles"]
                )
                least = min(least, r["team"]["min_distance_m"])
            times.sort()
            median = f"{times[len(times) // 2]:.1f}" if times else "-"
            largest = f"{times[-1]:.1f}" if times else "-"
            shown = str(entries) if obstacles else "-"
            print(
                f"| {name} | {runs} | {ok} | {converged} | {median} | {largest} "
                f"| {worst:.3f} | {shown} | {least:.2f} |"
            )


def convergence():
    r, u, v, k, cap, lam, period = 6.0, 1.0, (0.3, 0.0), 2.0, 1.5, 4.0, 0.02
    n = 100000
    p = 0.0
    for i in range(n):
        th = 2 * math.pi * (i + 0.5) / n
        normal, tangent = (math.cos(th), math.sin(th)), (-math.sin(th), math.cos(th))
        along = v[0] * tangent[0] + v[1] * tangent[1]
        across = v[0] * normal[0] + v[1] * normal[1]
        c = -along + math.sqrt(u * u - across * across)
        p += r / c * 2 * math.pi / n
    omega = 2 * math.pi / p
    rate = lam * omega * k / r
    saturated = 2 * omega * cap / r
    print(f"P = {p:.1f} s, Omega = {omega:.3f} rad/s")
    print(f"linear rate {rate:.2f} /s (time constant {1 / rate:.1f} s)")
    print(f"saturated rate {saturated:.3f} rad/s (a half turn in {math.pi / saturated:.0f} s)")
    print(f"stable sampled consensus for k < {2 * r / (lam * omega * period):.0f} m/rad")


def main():
    if sys.argv[1:] == ["--convergence"]:
        convergence()
        return
    if sys.argv[1:] == ["--rates"]:
        rates()
        return
    if sys.argv[1:2] == ["--spaced"]:
        spaced(int(sys.argv[2]) if len(sys.argv) > 2 else 100)
        return
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 40
    cases = {"blind": (0.002, 0.001), "seeing (2.5 m / 1 m)": (2.5, 1.0)}
    print("| case | runs | runs within 1 m | separations lost | all converged | least distance (m) |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, (reactive, repulsive) in cases.items():
            within = lost = converged = 0
            least = math.inf
            for i in range(runs):
                r = report(scenario(i, reactive, repulsive), tmp)
                team = r["team"]
                d = team["min_distance_m"]
                within += d < 1.0
                lost += sum(p["repulsive_entries"] for p in team["pairs"] if repulsive == 1.0)
                converged += all(v["objectives"]["O1"] for v in r["vehicles"])
                least = min(least, d)
            shown_lost = str(lost) if repulsive == 1.0 else "-"
            print(f"| {name} | {runs} | {within} | {shown_lost} | {converged} | {least:.3f} |")


if __name__ == "__main__":
    main()
