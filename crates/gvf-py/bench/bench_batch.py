"""Times ``Guidance.course_rates`` on 10^6 states of the paper's case 2 against a NumPy
implementation of the same law and a pure-Python loop (not a test; run it by hand):

    python crates/gvf-py/bench/bench_batch.py [--n 1000000]

Case 2 as ``scenarios/paper-case2-moving-circle.toml`` defines it: circle of 6 m in a target
frame moving east at 0.3 m/s, obstacles [30, 20, 8, 3] and [40, 50, 6, 2] (ccw), gains
k_p1 = 0.1, k_p2 = 1, k_o1 = 0.1, k_o2 = 1, l_p = 100, l_o = 1, u = 1 m/s, no wind. States are uniform in a box around both obstacles, so about a quarter fall
inside a reactive area (where the blending and the avoidance laws run).
"""

from __future__ import annotations

import argparse
import math
import os
import time
import tomllib
from pathlib import Path

import numpy as np

import gvf

CASE2 = tomllib.loads(
    (Path(__file__).resolve().parents[3] / "scenarios" / "paper-case2-moving-circle.toml").read_text()
)
U, VT = CASE2["vehicles"][0]["speed"], tuple(CASE2["target"]["velocity"])
R = CASE2["path"]["radius"]
K_P1, K_P2, K_O1, K_O2 = (CASE2["gains"][k] for k in ("k_p1", "k_p2", "k_o1", "k_o2"))
L_P, L_O = CASE2["blend"]["l_p"], CASE2["blend"]["l_o"]
OBSTACLES = [(*o["center"], o["reactive_radius"], o["repulsive_radius"]) for o in CASE2["obstacles"]]
BOX = (21.0, 47.0, 11.0, 57.0)


def guidance() -> gvf.Guidance:
    return gvf.Guidance(
        gvf.Circle(R),
        target=gvf.Target(velocity=VT),
        obstacles=[gvf.Obstacle((x, y), r1, r2) for x, y, r1, r2 in OBSTACLES],
        gains=gvf.Gains(K_P1, K_P2, K_O1, K_O2),
        blend=gvf.Blend(L_P, L_O),
        speed=U,
    )


def states(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    x = rng.uniform(BOX[0], BOX[1], n)
    y = rng.uniform(BOX[2], BOX[3], n)
    psi = rng.uniform(-math.pi, math.pi, n)
    t = rng.uniform(0.0, 100.0, n)
    return t, x, y, psi


def _rate_of(vx, vy, dx, dy, k2, mx, my, ux, uy, u):
    """Shared tail of (19) / (24): ‖m_r‖² (ψ̇ − k₂ m̂_d × m̂_r) / (u m_r · m), vectorised."""
    nd2 = vx * vx + vy * vy
    psi_dot = (vx * dy - vy * dx) / nd2
    nr2 = ux * ux + uy * uy
    sin_err = (vx * uy - vy * ux) / np.sqrt(nd2 * nr2)
    return nr2 * (psi_dot - k2 * sin_err) / (u * (ux * mx + uy * my))


def numpy_law(t, x, y, psi):
    """The composite law (guidance-math.md) for case 2 written with NumPy arrays."""
    mx, my = np.cos(psi), np.sin(psi)
    # Path law (13)-(19) with ψ_T = 0, ω_T = 0, v̇_T = 0: p = η − η_T(t), m_pr = u m − v_T.
    px, py = x - VT[0] * t, y - VT[1] * t
    ax, ay = U * mx - VT[0], U * my - VT[1]
    e = px * px + py * py - R * R
    nx, ny = 2.0 * px, 2.0 * py
    vx, vy = -ny - nx * (K_P1 * e), nx - ny * (K_P1 * e)  # m_pd = E n − k e n
    hx, hy = 2.0 * ax, 2.0 * ay  # H m_pr
    ndot = nx * ax + ny * ay
    dx = -hy - hx * (K_P1 * e) - nx * (K_P1 * ndot)
    dy = hx - hy * (K_P1 * e) - ny * (K_P1 * ndot)
    r_pd = _rate_of(vx, vy, dx, dy, K_P2, mx, my, ax, ay, U)
    # Obstacles (20)-(25) and blending (27)-(29).
    w_p = np.ones_like(x)
    sum_so = np.zeros_like(x)
    sum_so_r = np.zeros_like(x)
    for cx, cy, r1, r2 in OBSTACLES:
        qx, qy = x - cx, y - cy
        phi_o = qx * qx + qy * qy - r1 * r1
        c = r2 * r2 - r1 * r1
        active = phi_o < 0.0
        ox, oy = U * mx, U * my  # m_or (static obstacle, no wind)
        nox, noy = 2.0 * qx, 2.0 * qy
        vox, voy = -noy - nox * (K_O1 * phi_o), nox - noy * (K_O1 * phi_o)
        hox, hoy = 2.0 * ox, 2.0 * oy
        nd = nox * ox + noy * oy
        dox = -hoy - hox * (K_O1 * phi_o) - nox * (K_O1 * nd)
        doy = hox - hoy * (K_O1 * phi_o) - noy * (K_O1 * nd)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            r_od = _rate_of(vox, voy, dox, doy, K_O2, mx, my, ox, oy, U)
            inner = (phi_o < 0.0) & (phi_o > c)
            z = np.where(inner, L_P / (phi_o - c) - L_O / (-phi_o), 0.0)
            ez = np.exp(-np.abs(z))
            s_p = np.where(z > 0.0, ez / (1.0 + ez), 1.0 / (1.0 + ez))
        s_p = np.where(phi_o >= 0.0, 1.0, np.where(phi_o <= c, 0.0, s_p))
        s_o = np.where(active, 1.0 - s_p, 0.0)
        w_p *= s_p
        sum_so += s_o
        sum_so_r += np.where(active, s_o * r_od, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        blended = w_p * r_pd + (1.0 - w_p) * (sum_so_r / sum_so)
    return np.where(sum_so > 0.0, blended, r_pd)


def python_law(t, x, y, psi):
    """The same law for one state in pure Python (math module)."""
    mx, my = math.cos(psi), math.sin(psi)

    def rate(vx, vy, dx, dy, k2, ux, uy):
        nd2 = vx * vx + vy * vy
        nr2 = ux * ux + uy * uy
        psi_dot = (vx * dy - vy * dx) / nd2
        sin_err = (vx * uy - vy * ux) / math.sqrt(nd2 * nr2)
        return nr2 * (psi_dot - k2 * sin_err) / (U * (ux * mx + uy * my))

    px, py = x - VT[0] * t, y - VT[1] * t
    ax, ay = U * mx - VT[0], U * my - VT[1]
    e = px * px + py * py - R * R
    nx, ny = 2.0 * px, 2.0 * py
    hx, hy = 2.0 * ax, 2.0 * ay
    nd = nx * ax + ny * ay
    r_pd = rate(-ny - nx * K_P1 * e, nx - ny * K_P1 * e, -hy - hx * K_P1 * e - nx * K_P1 * nd, hx - hy * K_P1 * e - ny * K_P1 * nd, K_P2, ax, ay)
    w_p, sum_so, sum_so_r = 1.0, 0.0, 0.0
    for cx, cy, r1, r2 in OBSTACLES:
        qx, qy = x - cx, y - cy
        phi_o = qx * qx + qy * qy - r1 * r1
        if phi_o >= 0.0:
            continue
        c = r2 * r2 - r1 * r1
        ox, oy = U * mx, U * my
        nox, noy = 2.0 * qx, 2.0 * qy
        hox, hoy = 2.0 * ox, 2.0 * oy
        ndo = nox * ox + noy * oy
        r_od = rate(-noy - nox * K_O1 * phi_o, nox - noy * K_O1 * phi_o, -hoy - hox * K_O1 * phi_o - nox * K_O1 * ndo, hox - hoy * K_O1 * phi_o - noy * K_O1 * ndo, K_O2, ox, oy)
        if phi_o <= c:
            s_p = 0.0
        else:
            z = L_P / (phi_o - c) - L_O / (-phi_o)
            s_p = math.exp(-z) / (1.0 + math.exp(-z)) if z > 0 else 1.0 / (1.0 + math.exp(z))
        w_p *= s_p
        sum_so += 1.0 - s_p
        sum_so_r += (1.0 - s_p) * r_od
    return w_p * r_pd + (1.0 - w_p) * sum_so_r / sum_so if sum_so > 0.0 else r_pd


def best_of(f, repeat: int) -> float:
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--n-python", type=int, default=10_000)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    n = args.n
    g = guidance()
    t, x, y, psi = states(n)
    inside = np.zeros(n, bool)
    for cx, cy, r1, _ in OBSTACLES:
        inside |= (x - cx) ** 2 + (y - cy) ** 2 < r1 * r1
    print(f"gvf {gvf.__version__}, {n} states, {inside.mean():.1%} inside a reactive area, {os.cpu_count()} cores")

    ref = g.course_rates(t, x, y, psi, threads=1)["rate"]
    mine = numpy_law(t, x, y, psi)
    err = np.abs(mine - ref)
    tol = 1e-9 * np.maximum(1.0, np.abs(ref))
    print(f"NumPy law vs gvf: max |diff| {err.max():.2e}, max rel {np.max(err / np.maximum(1.0, np.abs(ref))):.2e}")
    assert np.all(err <= tol), "the NumPy implementation does not match gvf"
    tp, xp, yp, pp = (a[: args.n_python].tolist() for a in (t, x, y, psi))
    py_rates = [python_law(*s) for s in zip(tp, xp, yp, pp)]
    assert np.allclose(py_rates, ref[: args.n_python], rtol=1e-9, atol=1e-9), "the Python law does not match gvf"

    t1 = best_of(lambda: g.course_rates(t, x, y, psi, threads=1, fields="rate"), args.repeat)
    t2 = best_of(lambda: g.course_rates(t, x, y, psi, threads=2, fields="rate"), args.repeat)
    t1all = best_of(lambda: g.course_rates(t, x, y, psi, threads=1), args.repeat)
    t2all = best_of(lambda: g.course_rates(t, x, y, psi, threads=2), args.repeat)
    tn = best_of(lambda: numpy_law(t, x, y, psi), args.repeat)
    tpy = best_of(lambda: [python_law(*s) for s in zip(tp, xp, yp, pp)], 2) * n / args.n_python
    tcall = best_of(lambda: [g.course_rate(*s) for s in zip(tp, xp, yp, pp)], 2) * n / args.n_python

    def row(name, secs):
        print(f"  {name:<36} {secs * 1e9 / n:9.1f} ns/state   {secs:8.3f} s per {n}")

    print("time per state (best of runs):")
    row("gvf course_rates rate, 1 thread", t1)
    row("gvf course_rates rate, 2 threads", t2)
    row("gvf course_rates all columns, 1 thread", t1all)
    row("gvf course_rates all columns, 2 threads", t2all)
    row("NumPy vectorised law", tn)
    row(f"pure-Python loop (from {args.n_python})", tpy)
    row(f"gvf course_rate per call (from {args.n_python})", tcall)
    print("ratios:")
    print(f"  NumPy / gvf 1 thread           {tn / t1:6.1f}x")
    print(f"  NumPy / gvf 2 threads          {tn / t2:6.1f}x")
    print(f"  gvf 1 thread / 2 threads       {t1 / t2:6.2f}x")
    print(f"  NumPy / gvf all fields, 1 / 2 threads  {tn / t1all:4.1f}x / {tn / t2all:4.1f}x")
    print(f"  pure Python / gvf 1 thread     {tpy / t1:6.0f}x")


if __name__ == "__main__":
    main()
