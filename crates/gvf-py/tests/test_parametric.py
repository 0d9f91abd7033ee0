"""gvf.Parametric: the parametric law on built-in and formula curves, in the plane and in space,
on single states and on NumPy grids with w; bad input names its key."""

from __future__ import annotations

import math

import numpy as np
import pytest

import gvf

TREFOIL = {"radius": 160.0, "amplitude": 80.0, "w1": 0.005, "w2": 0.0075}
ELLIPSE3D = {"radius": 80.0, "z_low": 40.0, "z_high": 80.0, "alpha": 0.7}


def test_formula_curves_are_the_builtins():
    builtin = gvf.Parametric("trefoil", TREFOIL, k=(0.008, 0.008), speed=12.0)
    formula = gvf.Parametric(
        "formula",
        {"R": 160.0, "r": 80.0, "a": 0.005, "b": 0.0075},
        x="(R + r*cos(b*w))*cos(a*w)",
        y="(R + r*cos(b*w))*sin(a*w)",
        k=(0.008, 0.008),
        speed=12.0,
    )
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-500, 500, 200), rng.uniform(-500, 500, 200)
    psi, w = rng.uniform(-3, 3, 200), rng.uniform(-2000, 2000, 200)
    a = builtin.course_rates(0.0, x, y, psi, w)
    b = formula.course_rates(0.0, x, y, psi, w)
    for key in ("rate", "w_dot", "chi_x", "chi_w"):
        np.testing.assert_allclose(a[key], b[key], rtol=1e-9, atol=1e-12)
    assert builtin.dimension == 2 and builtin.period == pytest.approx(2 * math.pi * 2 / 0.005)


def test_course_rates_is_course_rate_on_a_grid_with_w():
    law = gvf.Parametric("ellipse3d", ELLIPSE3D, pace=0.01, k=(0.01, 0.01, 0.01), speed=12.0, max_climb_rate=3.0)
    xs, ys = np.meshgrid(np.linspace(-200, 200, 7), np.linspace(-150, 150, 5))
    ws = np.linspace(0, 600, 3)[:, None, None]
    grid = law.course_rates(1.5, xs, ys, 0.3, ws, z=60.0)
    assert grid["rate"].shape == (3, 5, 7) and grid["singular"].dtype == np.bool_
    for i, j, k in [(0, 0, 0), (1, 2, 3), (2, 4, 6)]:
        one = law.course_rate(1.5, xs[j, k], ys[j, k], 0.3, ws[i, 0, 0], z=60.0)
        for key in ("rate", "rate_unlimited", "w_dot", "climb_rate", "climb_rate_unlimited"):
            assert grid[key][i, j, k] == one[key]
        assert (grid["point_z"][i, j, k], grid["chi_w"][i, j, k]) == (one["point"][2], one["chi"][3])
        assert grid["climb_saturated"][i, j, k] == one["climb_saturated"]
    assert np.all(np.abs(grid["climb_rate"]) <= 3.0)


def test_flies_to_the_3d_path():
    law = gvf.Parametric("helix", {"radius": 150.0, "altitude": 100.0, "rise": 5.0}, pace=1 / 150, k=(0.008, 0.008, 0.008), speed=12.0, max_climb_rate=5.0)
    assert law.dimension == 3 and law.period is None
    x, y, z, psi = 400.0, -300.0, 20.0, 2.0
    w = law.nearest_w(x, y, z, start=-3000.0, stop=3000.0)
    dt = 0.02  # the caller's Euler step, as firmware integrates
    for k in range(40_000):
        out = law.course_rate(k * dt, x, y, psi, w, z=z)
        assert not out["singular"]
        x += 12.0 * math.cos(psi) * dt
        y += 12.0 * math.sin(psi) * dt
        z += out["climb_rate"] * dt
        psi += out["rate"] * dt
        w += out["w_dot"] * dt
    err = law.course_rate(800.0, x, y, psi, w, z=z)["error"]
    assert math.hypot(*err) < 0.15


def test_paparazzi_law_and_points():
    law = gvf.Parametric("trefoil", {"radius": 160.0, "amplitude": 80.0, "w1": 0.02, "w2": 0.03}, k=(0.001, 0.001), law="paparazzi", speed=12.0)
    exact = gvf.Parametric("trefoil", {"radius": 160.0, "amplitude": 80.0, "w1": 0.02, "w2": 0.03}, pace=0.01, k=(0.001, 0.001), speed=12.0)
    a, b = law.course_rate(0.0, 100.0, 50.0, 0.4, 30.0), exact.course_rate(0.0, 100.0, 50.0, 0.4, 30.0)
    # The same field (ẇ), a different Jacobian (the rate): docs/parametric.md.
    assert a["w_dot"] == pytest.approx(b["w_dot"], rel=1e-9)
    assert a["rate"] != pytest.approx(b["rate"], rel=1e-6)
    pts = exact.points(np.linspace(0, exact.period, 5))
    assert pts.shape == (5, 2)
    np.testing.assert_allclose(pts[0], pts[-1], atol=1e-9)


@pytest.mark.parametrize(
    ("kind", "params", "kwargs", "message"),
    [
        ("trefoil", {**TREFOIL, "radius": -1.0}, {}, "params.radius: must be greater than zero"),
        ("trefoil", {**TREFOIL, "amplitude": 200.0}, {}, "params.amplitude"),
        ("trefoil", {"radius": 160.0}, {}, "params.amplitude: missing"),
        ("ellipse3d", {**ELLIPSE3D, "z_low": 90.0}, {"k": (0.01, 0.01, 0.01)}, "params.z_low: must not exceed z_high"),
        ("lissajous3d", {"amplitude": (80, 80, 80), "frequency": (1, 1, 1), "phase": (0, 0, 0), "altitude": 10.0}, {"k": (0.01, 0.01, 0.01)}, "params.phase: must give a regular curve"),
        ("lissajous", {"amplitude": (80, 80), "frequency": (1, 1)}, {}, "params.phase: missing"),
        ("spline", {"waypoints": [(0, 0), (1, 1)]}, {}, "params.waypoints: must have 3 to 64 waypoints"),
        ("ellipse3d", ELLIPSE3D, {"k": (0.01, 0.01)}, "k: expected 3 gains"),
        ("ellipse", {"a": 100.0, "b": 50.0}, {"delta": 1.5}, "delta: must be smaller than 1"),
        ("ellipse", {"a": 100.0, "b": 50.0}, {"law": "pprz"}, "law: unknown law"),
        ("ellipse", {"a": 100.0, "b": 50.0}, {"max_climb_rate": 2.0}, "max_climb_rate: applies to curves in space only"),
        ("ellipse", {"a": 100.0, "b": 50.0}, {"pace": 0.0}, "pace: must be greater than zero"),
        ("knot", {}, {}, "kind: unknown curve"),
        ("formula", {}, {"x": "w", "y": "sqrt(w)"}, "x, y: must give a finite curve"),
        ("formula", {}, {"x": "cos(w)", "y": "q*w"}, "formula:"),
    ],
)
def test_bad_input_names_the_key(kind, params, kwargs, message):
    with pytest.raises(ValueError, match="^" + message.replace("(", r"\(").replace(")", r"\)")):
        gvf.Parametric(kind, params, **kwargs)


def test_state_must_fit_the_dimension():
    plane = gvf.Parametric("ellipse", {"a": 100.0, "b": 50.0})
    space = gvf.Parametric("ellipse3d", ELLIPSE3D, k=(0.01, 0.01, 0.01))
    with pytest.raises(ValueError, match="^z: a planar curve takes no altitude"):
        plane.course_rate(0.0, 1.0, 2.0, 0.0, 0.0, z=3.0)
    with pytest.raises(ValueError, match="^z: a curve in space needs the altitude z"):
        space.course_rates(0.0, [1.0], [2.0], 0.0, 0.0)
    with pytest.raises(ValueError, match="^w"):
        plane.course_rates(0.0, [1.0], [2.0], 0.0, [math.nan])
