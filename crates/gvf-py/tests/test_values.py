"""Value semantics: every parameter class and Scenario compares by value, pickles and copies
(multiprocessing, Dask), and the parameter classes print as the Python call that builds them."""

import copy
import pickle

import numpy as np
import pytest

import gvf
from repo_paths import REPO

VALUES = [
    gvf.Gains(),
    gvf.Gains(k_p1=0.5, k_o2=2.0),
    gvf.Blend(l_o=2.0),
    gvf.Target(),
    gvf.Target(position=(1.0, 2.0), velocity=(0.3, 0.0), heading=0.2, turn_rate=0.01),
    gvf.Obstacle((1.0, 2.0), 3.0, 1.0),
    gvf.Obstacle((1.0, 2.0), 3.0, 1.0, velocity=(0.1, 0.0), circulation="auto", k_o1=0.2),
    gvf.Line(),
    gvf.Line(point=(0.0, 3.0), angle=0.5, offset=(1.0, 0.0)),
    gvf.Circle(5.0, offset=(1.0, 2.0)),
    gvf.Ellipse(3.0, 2.0, rotation=0.1),
    gvf.Sinusoid(20.0, wavelength=25.0, phase=0.3),
    gvf.Expr("y"),
    gvf.Expr("x^2 + y^2 - A", {"A": 4.0}, rotation=1.0),
    gvf.Guidance(gvf.Circle(6.0)),
    gvf.Guidance(
        gvf.Circle(6.0),
        target=gvf.Target(velocity=(0.3, 0.0)),
        obstacles=[gvf.Obstacle((30, 20), 8, 3, k_o1=0.01, k_o2=0.5)],
        gains=gvf.Gains(k_p1=0.2),
        blend=gvf.Blend(l_p=50.0),
        speed=1.5,
        wind=(0.1, 0.0),
        direction=-1,
        max_turn_rate=0.5,
    ),
]


@pytest.mark.parametrize("v", VALUES, ids=repr)
def test_equal_copy_pickle_and_repr_round_trip(v):
    twin = eval(repr(v), vars(gvf))
    assert twin == v and not (twin != v)
    assert twin is not v
    assert copy.copy(v) == v and copy.deepcopy(v) == v
    for protocol in (2, pickle.HIGHEST_PROTOCOL):
        assert pickle.loads(pickle.dumps(v, protocol)) == v
    assert "Some(" not in repr(v)


def test_different_values_differ():
    for i, a in enumerate(VALUES):
        for j, b in enumerate(VALUES):
            assert (a == b) == (i == j), (a, b)
    assert gvf.Circle(5.0) != gvf.Ellipse(5.0, 5.0)
    assert gvf.Gains() != "Gains()"


def test_pickled_guidance_computes_the_same():
    g = VALUES[-1]
    h = pickle.loads(pickle.dumps(g))
    x = np.linspace(-20, 20, 101)
    a, b = g.course_rates(3.0, x, 5.0, 0.2), h.course_rates(3.0, x, 5.0, 0.2)
    for k in a:
        assert np.array_equal(a[k], b[k]), k


def test_scenario_values(case2_path):
    s = gvf.Scenario.from_toml(case2_path)
    assert pickle.loads(pickle.dumps(s)) == s and copy.deepcopy(s) == s
    assert gvf.Scenario.from_dict(s.to_dict()) == s
    d = s.to_dict()
    d["gains"]["k_p1"] = 0.2
    assert gvf.Scenario.from_dict(d) != s
    assert repr(s) == '<gvf.Scenario "paper-case2-moving-circle": 1 vehicle, 2 obstacles>'
    g = s.guidance()
    assert g.path == gvf.Circle(6.0)
    assert g.obstacles[0].k_o1 is None and g.gains.k_o1 == 0.1
    assert pickle.loads(pickle.dumps(g)) == g


def test_guidance_from_every_shipped_scenario_has_its_path():

    for f in sorted((REPO / "scenarios").glob("*.toml")):
        s = gvf.Scenario.from_toml(f)
        if s.to_dict()["path"]["kind"] == "parametric":
            # A parametric path is no level set: gvf.Guidance refuses it, naming the key.
            with pytest.raises(ValueError, match="path.kind"):
                s.guidance()
            continue
        g = s.guidance()
        assert isinstance(g.path, gvf.Path), f
        # The path object rebuilds the same level set.
        x, y = np.meshgrid(np.linspace(-50, 50, 9), np.linspace(-40, 40, 7))
        phi, _, _ = g.path.eval(x, y)
        rebuilt = gvf.Guidance(g.path, target=g.target, obstacles=g.obstacles, gains=g.gains, blend=g.blend,
                               speed=g.speed, wind=g.wind, direction=g.direction, max_turn_rate=g.max_turn_rate)
        a = g.course_rates(1.0, x, y, 0.3, fields="phi")["phi"]
        b = rebuilt.course_rates(1.0, x, y, 0.3, fields="phi")["phi"]
        assert np.allclose(a, b, rtol=1e-12, atol=1e-12), f
