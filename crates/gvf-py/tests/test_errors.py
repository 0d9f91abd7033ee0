"""Every bad input raises ValueError / TypeError whose message names the parameter; nothing
crashes the interpreter."""

import math

import numpy as np
import pytest

import gvf
from repo_paths import CASE2

NAN = float("nan")
INF = float("inf")


@pytest.mark.parametrize(
    "make, exc, name",
    [
        (lambda: gvf.Circle(-1.0), ValueError, "radius"),
        (lambda: gvf.Circle(NAN), ValueError, "radius"),
        (lambda: gvf.Circle(6.0, offset=(NAN, 0.0)), ValueError, "offset"),
        (lambda: gvf.Circle(6.0, rotation=INF), ValueError, "rotation"),
        (lambda: gvf.Circle("6"), TypeError, "radius"),
        (lambda: gvf.Ellipse(0.0, 1.0), ValueError, "a:"),
        (lambda: gvf.Ellipse(1.0, -1.0), ValueError, "b:"),
        (lambda: gvf.Line(point=(0.0, NAN)), ValueError, "point"),
        (lambda: gvf.Line(angle=NAN), ValueError, "angle"),
        (lambda: gvf.Sinusoid(20.0), ValueError, "wavelength"),
        (lambda: gvf.Sinusoid(20.0, wavenumber=1.0, wavelength=2.0), ValueError, "wavelength"),
        (lambda: gvf.Sinusoid(20.0, wavelength=0.0), ValueError, "wavelength"),
        (lambda: gvf.Sinusoid(-1.0, wavelength=2.0), ValueError, "amplitude"),
        (lambda: gvf.Expr("x +* y"), ValueError, "phi"),
        (lambda: gvf.Expr("x + q"), ValueError, "phi"),
        (lambda: gvf.Expr("x + A", {"A": NAN}), ValueError, "params"),
        (lambda: gvf.Expr("x + A", {"x": 1.0}), ValueError, "params"),
        (lambda: gvf.Expr(3.0), TypeError, "phi"),
        (lambda: gvf.Obstacle((0, 0), 3, 8), ValueError, "repulsive_radius"),
        (lambda: gvf.Obstacle((0, 0), -3, 1), ValueError, "reactive_radius"),
        (lambda: gvf.Obstacle((NAN, 0), 3, 1), ValueError, "center"),
        (lambda: gvf.Obstacle((0, 0), 3, 1, velocity=(INF, 0)), ValueError, "velocity"),
        (lambda: gvf.Obstacle((0, 0), 3, 1, circulation="left"), ValueError, "circulation"),
        (lambda: gvf.Obstacle((0, 0), 3, 1, k_o1=-1.0), ValueError, "k_o1"),
        (lambda: gvf.Obstacle((0, 0, 0), 3, 1), ValueError, "center"),
        (lambda: gvf.Obstacle(5.0, 3, 1), TypeError, "center"),
        (lambda: gvf.Obstacle((0, "a"), 3, 1), TypeError, "center"),
        (lambda: gvf.Obstacle((0, 0), 3, 1, circulation=1), TypeError, "circulation"),
        (lambda: gvf.Gains(k_p1="x"), TypeError, "k_p1"),
        (lambda: gvf.Expr("x + A", {"A": "b"}), TypeError, "params"),
        (lambda: gvf.Expr("x + A", [1]), TypeError, "params"),
        (lambda: gvf.Sinusoid(1.0, wavenumber="k"), TypeError, "wavenumber"),
        (lambda: gvf.Line(point=None, angle=True), TypeError, "angle"),
        (lambda: gvf.Gains(k_p2=0.0), ValueError, "k_p2"),
        (lambda: gvf.Gains(k_p1=-1.0), ValueError, "k_p1"),
        (lambda: gvf.Gains(k_o1=NAN), ValueError, "k_o1"),
        (lambda: gvf.Blend(l_p=0.0), ValueError, "l_p"),
        (lambda: gvf.Blend(l_o=-1.0), ValueError, "l_o"),
        (lambda: gvf.Target(position=(NAN, 0)), ValueError, "position"),
        (lambda: gvf.Target(velocity=(0, INF)), ValueError, "velocity"),
        (lambda: gvf.Target(turn_rate=NAN), ValueError, "turn_rate"),
        (lambda: gvf.Target().state_at(NAN), ValueError, "t"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), speed=0.0), ValueError, "speed"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), target=gvf.Target(velocity=(2.0, 0.0))), ValueError, "speed"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), obstacles=[gvf.Obstacle((0, 0), 3, 1, velocity=(1.5, 0))]), ValueError, "speed"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), wind=(NAN, 0.0)), ValueError, "wind"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), direction=2), ValueError, "direction"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), direction=10**30), ValueError, "direction"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), direction=1.0), TypeError, "direction"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), obstacles=gvf.Obstacle((0, 0), 3, 1)), TypeError, "obstacles"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), max_turn_rate=-1.0), ValueError, "max_turn_rate"),
        (lambda: gvf.Guidance("circle"), TypeError, "path"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), obstacles=[1, 2]), TypeError, "obstacles[0]"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), gains=gvf.Blend()), TypeError, "gains"),
        (lambda: gvf.Guidance(gvf.Circle(6.0), target=(0, 0)), TypeError, "target"),
    ],
)
def test_constructor_errors(make, exc, name):
    with pytest.raises(exc) as info:
        make()
    assert name in str(info.value)


@pytest.fixture
def g():
    return gvf.Guidance(
        gvf.Circle(6.0),
        obstacles=[gvf.Obstacle((30, 20), 8, 3), gvf.Obstacle((40, 50), 6, 2, circulation="auto")],
    )


@pytest.mark.parametrize(
    "args, kwargs, exc, name",
    [
        ((NAN, 1.0, 2.0, 0.0), {}, ValueError, "t"),
        ((0.0, NAN, 2.0, 0.0), {}, ValueError, "x"),
        ((0.0, 1.0, INF, 0.0), {}, ValueError, "y"),
        ((0.0, 1.0, 2.0, NAN), {}, ValueError, "psi"),
        ((0.0, "1", 2.0, 0.0), {}, TypeError, "x"),
        ((0.0, 1.0, 2.0, 0.0), {"latches": [1]}, ValueError, "latches"),
        ((0.0, 1.0, 2.0, 0.0), {"latches": [1, 2]}, ValueError, "latches[1]"),
        ((0.0, 1.0, 2.0, 0.0), {"latches": [1, "ccw"]}, TypeError, "latches[1]"),
        ((0.0, 1.0, 2.0, 0.0), {"latches": 3}, TypeError, "latches"),
        ((0.0, 1.0, 2.0, 0.0), {"latches": "ab"}, TypeError, "latches"),
    ],
)
def test_course_rate_errors(g, args, kwargs, exc, name):
    with pytest.raises(exc) as info:
        g.course_rate(*args, **kwargs)
    assert name in str(info.value)
    with pytest.raises(exc):
        g.update_latches(*args, **kwargs)


@pytest.mark.parametrize(
    "args, kwargs, exc, name",
    [
        ((0.0, np.array([1.0, NAN]), np.zeros(2), np.zeros(2)), {}, ValueError, "x"),
        ((0.0, np.zeros(2), np.array([1.0, INF]), np.zeros(2)), {}, ValueError, "y"),
        ((0.0, np.zeros((2, 2)), np.zeros((2, 2)), np.full((2, 2), NAN)), {}, ValueError, "psi"),
        ((np.array([0.0, NAN]), np.zeros(2), np.zeros(2), np.zeros(2)), {}, ValueError, "t"),
        ((0.0, np.zeros(3), np.zeros(2), np.zeros(3)), {}, ValueError, "x, y"),
        ((np.zeros(4), np.zeros(3), np.zeros(3), np.zeros(3)), {}, ValueError, "t"),
        ((0.0, np.zeros(3), np.zeros(3), np.zeros(3)), {"threads": 0}, ValueError, "threads"),
        ((0.0, np.zeros(3), np.zeros(3), np.zeros(3)), {"threads": -1}, ValueError, "threads"),
        ((0.0, np.zeros(3), np.zeros(3), np.zeros(3)), {"threads": 1.5}, TypeError, "threads"),
        ((0.0, ["a", "b"], np.zeros(2), np.zeros(2)), {}, TypeError, "x"),
        ((0.0, "ab", np.zeros(2), np.zeros(2)), {}, TypeError, "x"),
        ((0.0, None, np.zeros(2), np.zeros(2)), {}, TypeError, "x"),
        ((0.0, np.zeros(2, dtype=complex), np.zeros(2), np.zeros(2)), {}, TypeError, "x"),
        ((0.0, np.array([object(), 1]), np.zeros(2), np.zeros(2)), {}, TypeError, "x"),
        ((0.0, [[1.0], [1.0, 2.0]], np.zeros(2), np.zeros(2)), {}, TypeError, "x"),
    ],
)
def test_course_rates_errors(g, args, kwargs, exc, name):
    with pytest.raises(exc) as info:
        g.course_rates(*args, **kwargs)
    assert name in str(info.value)


def test_eval_errors():
    c = gvf.Circle(6.0)
    with pytest.raises(TypeError, match="x"):
        c.eval("a", 1.0)
    with pytest.raises(ValueError, match="x, y"):
        c.eval(np.zeros(3), np.zeros(4))
    # NaN inputs to eval give NaN, not a crash.
    assert math.isnan(c.eval(NAN, 0.0)[0])


def test_formula_not_finite_at_state():
    g = gvf.Guidance(gvf.Expr("y - ln(x)"))
    with pytest.raises(ValueError, match="path"):
        g.course_rate(0.0, -1.0, 0.0, 0.0)
    out = g.course_rates(0.0, np.array([-1.0, 2.0]), np.zeros(2), np.zeros(2))
    assert math.isnan(out["phi"][0]) and math.isfinite(out["rate"][1])


def test_int_and_numpy_scalars_accepted():
    c = gvf.Circle(np.float64(6))
    assert c.radius == 6.0
    g = gvf.Guidance(gvf.Circle(6), speed=np.float32(1.0))
    assert g.course_rate(0, 10, 0, np.float64(1.0)).phi == 64.0


def test_write_mcap_type_error(tmp_path):

    if not CASE2.is_file():
        pytest.skip("no case-2 scenario")
    text = CASE2.read_text().replace("duration = 450.0", "duration = 1.0")
    r = gvf.Scenario.from_toml(text).run()
    with pytest.raises(TypeError, match="path"):
        r.write_mcap(3)
    with pytest.raises(TypeError, match="vehicle"):
        r[1.5]
