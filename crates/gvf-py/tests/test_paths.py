"""Paths: values, derivatives (against finite differences), placement, array evaluation."""

import math

import numpy as np
import pytest

import gvf

PATHS = [
    gvf.Line(point=(1.0, -2.0), angle=0.3),
    gvf.Circle(6.0),
    gvf.Ellipse(8.0, 3.0, offset=(1.0, 2.0), rotation=0.4),
    gvf.Sinusoid(20.0, wavelength=25.0),
    gvf.Sinusoid(2.0, wavenumber=0.5, phase=0.1, rotation=-0.7),
    gvf.Expr("x^2/a^2 + y^2 - 1", {"a": 2.0}),
    gvf.Expr("y - A*sin(2*pi*x/L)", {"A": 20, "L": 25}, offset=(3.0, -1.0)),
]


def test_version():
    assert isinstance(gvf.__version__, str) and gvf.__version__.count(".") == 2


@pytest.mark.parametrize("path", PATHS, ids=repr)
def test_derivatives_match_finite_differences(path):
    h = 1e-5
    for x, y in [(0.3, 0.7), (-4.0, 2.5), (7.0, -3.0)]:
        phi, g, hess = path.eval(x, y)
        assert isinstance(phi, float) and g.shape == (2,) and hess.shape == (2, 2)
        gx = (path.eval(x + h, y)[0] - path.eval(x - h, y)[0]) / (2 * h)
        gy = (path.eval(x, y + h)[0] - path.eval(x, y - h)[0]) / (2 * h)
        np.testing.assert_allclose(g, [gx, gy], rtol=1e-6, atol=1e-6)
        hx = (path.eval(x + h, y)[1] - path.eval(x - h, y)[1]) / (2 * h)
        hy = (path.eval(x, y + h)[1] - path.eval(x, y - h)[1]) / (2 * h)
        np.testing.assert_allclose(hess, np.column_stack([hx, hy]), rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize("path", PATHS, ids=repr)
def test_array_eval_equals_scalar_eval(path):
    xs, ys = np.meshgrid(np.linspace(-5, 5, 4), np.linspace(-3, 3, 3))
    phi, g, hess = path.eval(xs, ys)
    assert phi.shape == (3, 4) and g.shape == (3, 4, 2) and hess.shape == (3, 4, 2, 2)
    for i in range(3):
        for j in range(4):
            p, gg, hh = path.eval(float(xs[i, j]), float(ys[i, j]))
            assert phi[i, j] == p
            assert (g[i, j] == gg).all() and (hess[i, j] == hh).all()
    # Broadcasting a scalar y against an array x.
    phi2, _, _ = path.eval(xs[0], 1.5)
    assert phi2.shape == (4,)


def test_known_values():
    assert gvf.Circle(6.0).eval(1.0, 2.0)[0] == 1 + 4 - 36
    assert gvf.Line(point=(0, 0), angle=0.0).eval(3.0, 2.0)[0] == 2.0
    s = gvf.Sinusoid(20.0, wavelength=25.0)
    assert s.wavenumber == pytest.approx(2 * math.pi / 25)
    assert s.eval(25 / 4, 0.0)[0] == pytest.approx(-20.0)
    e = gvf.Expr("y - A*sin(k*x + p)", {"A": 20.0, "k": 0.25, "p": 0.5})
    b = gvf.Sinusoid(20.0, wavenumber=0.25, phase=0.5)
    for (a, c) in zip(e.eval(3.0, -1.0), b.eval(3.0, -1.0)):
        np.testing.assert_allclose(a, c, rtol=1e-12, atol=1e-12)


def test_attributes_and_repr():
    c = gvf.Circle(6.0, offset=(1.0, 2.0), rotation=0.5)
    assert c.radius == 6.0 and c.offset == (1.0, 2.0) and c.rotation == 0.5
    assert isinstance(c, gvf.Path)
    assert "Circle(6.0" in repr(c)
    assert gvf.Ellipse(3.0, 2.0).a == 3.0
    assert gvf.Expr("x + y", {}).phi == "x + y"
