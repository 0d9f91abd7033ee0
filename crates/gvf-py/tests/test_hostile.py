"""Hostile values from Python: containers that contain themselves or nest without end, complex
numbers where real ones are meant, pickled sweeps, a `client` that is not one, accumulators
given twice, thread counts past the limit."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import gvf
from repo_paths import REPO


CASE1 = REPO / "scenarios" / "paper-case1-static-sinusoid.toml"
CASE2 = REPO / "scenarios" / "paper-case2-moving-circle.toml"

GRID = """
[sweep]
[sweep.start]
x = [55.0, 95.0, 3]
y = [-30.0, 10.0, 2]
"""


def case1(sweep: str = GRID) -> str:
    return CASE1.read_text().replace("duration = 250.0", "duration = 30.0") + sweep


def nested(depth: int, kind: str):
    """A dict (or list, or tuple) `depth` levels deep."""
    inner: object = 1.0
    for _ in range(depth):
        inner = {"a": inner} if kind == "dict" else [inner] if kind == "list" else (inner,)
    return inner


FROM_DICT = [gvf.Scenario.from_dict, gvf.Sweep.from_dict]


@pytest.mark.parametrize("from_dict", FROM_DICT, ids=["Scenario", "Sweep"])
def test_a_dict_that_contains_itself_is_a_scenario_error(from_dict):
    d: dict = {}
    d["a"] = d
    looped: list = []
    looped.append(looped)
    both: dict = {"obstacles": [{"center": looped}]}
    for value in (d, {"name": "x", "obstacles": looped}, both):
        with pytest.raises(gvf.ScenarioError, match="nested deeper than 32 levels"):
            from_dict(value)


@pytest.mark.parametrize("from_dict", FROM_DICT, ids=["Scenario", "Sweep"])
@pytest.mark.parametrize("kind", ["dict", "list", "tuple"])
@pytest.mark.parametrize("depth", [33, 40, 1000, 20000])
def test_nesting_past_the_limit_is_a_scenario_error(from_dict, kind, depth):
    with pytest.raises(gvf.ScenarioError, match="nested deeper than 32 levels") as e:
        from_dict({"obstacles": nested(depth - 1, kind)})
    assert str(e.value).startswith("obstacles")


@pytest.mark.parametrize("depth", [1, 5, 31])
def test_nesting_within_the_limit_reaches_the_schema(depth):
    # Deep but within the limit: the schema, not the depth check, refuses it.
    with pytest.raises(gvf.ScenarioError) as e:
        gvf.Scenario.from_dict({"obstacles": nested(depth - 1, "list")})
    assert "nested deeper" not in str(e.value)


COMPLEX = [np.complex64(5j), np.complex128(7 + 2j), np.clongdouble(1 + 1j), np.complex128(3 + 0j), 2j]


@pytest.mark.parametrize("z", COMPLEX, ids=lambda z: type(z).__name__ + repr(complex(z)))
def test_complex_numbers_are_refused_where_real_ones_are_meant(z):
    s = gvf.Scenario.from_toml(CASE2)
    sim = gvf.Simulator(s)
    calls = {
        "x": lambda: sim.set_state(z, 2.0, 3.0),
        "psi": lambda: sim.set_state(7.0, 2.0, z),
        "add": lambda: sim.step(add=z),
        "rate": lambda: sim.step(rate=z),
        "radius": lambda: gvf.Circle(z),
        "a": lambda: gvf.Ellipse(z, 2.0),
    }
    for name, call in calls.items():
        with pytest.raises(TypeError, match=f"^{name}: expected a real number"):
            call()


def test_real_numpy_scalars_still_pass():
    for x in (np.float32(6.0), np.float64(6.0), np.int64(6), np.longdouble(6.0)):
        assert gvf.Circle(x) == gvf.Circle(6.0)


def test_a_sweep_and_its_result_pickle():
    s = gvf.Sweep.from_toml(case1())
    back = pickle.loads(pickle.dumps(s))
    assert back.text == s.text and len(back) == len(s) and back.columns == s.columns
    r = s.run(progress=False)
    r2 = pickle.loads(pickle.dumps(r))
    assert r2.summary == r.summary and len(r2) == len(r)
    for k in r.table:
        assert r2.table[k].tobytes() == r.table[k].tobytes(), k
    assert r2.scenario(3).source == r.scenario(3).source


@pytest.mark.parametrize("client", [3, "tcp://127.0.0.1:8786", object(), [1]])
def test_a_client_that_is_not_one_is_a_type_error_before_any_work(client):
    # Run 1 is invalid (slower than the target): validation would say so, were it reached.
    vary = '\n[target]\nvelocity = [0.0, 0.0]\n[sweep]\n[[sweep.vary]]\nkey = "target.velocity[0]"\nvalues = [0.0, 30.0]\n'
    s = gvf.Sweep.from_toml(case1(vary))
    with pytest.raises(gvf.ScenarioError, match="run 1 of 2"):
        s.run(progress=False)
    with pytest.raises(TypeError, match="^client: expected a dask.distributed.Client"):
        s.run(client=client, progress=False)


def test_accumulators_count_each_run_once():
    s = gvf.Sweep.from_toml(case1())
    inner = s._inner
    a, acc_a = inner.run_range(0, 3)
    b, acc_b = inner.run_range(3, 6)
    whole = inner.summary([acc_a, acc_b])
    assert '"completed":6' in whole.replace(" ", "")
    for bad in ([acc_a, acc_a], [acc_b, acc_a], [acc_a, acc_b, acc_b], [acc_b, acc_b]):
        with pytest.raises(ValueError, match=r"accumulators\[\d\]: .*(twice|order)"):
            inner.summary(bad)
    forged = acc_a.replace('"held":[[0,3]]', '"held":[[0,30]]')
    assert forged != acc_a
    with pytest.raises(ValueError, match=r"accumulators\[0\]"):
        inner.summary([forged])


@pytest.mark.parametrize("threads", [0, 1025, 3000, 65535])
def test_thread_counts_past_the_limit_are_refused(threads):
    s = gvf.Sweep.from_toml(case1())
    with pytest.raises(ValueError, match="^threads: must be between 1 and 1024"):
        s.run(threads=threads, progress=False)


@pytest.mark.parametrize("radius", [1e52, 1e150, 1e300])
def test_a_radius_past_the_magnitude_limit_is_a_value_error_naming_it(radius):
    with pytest.raises(ValueError, match="radius: must not exceed the largest length"):
        gvf.Guidance(gvf.Circle(radius)).course_rate(0.0, 1.0, 2.0, 0.0)


@pytest.mark.parametrize(
    "edit, key",
    [
        (lambda d: d["path"].update(radius=1e150), "path.radius"),
        (lambda d: d["obstacles"][0].update(center=[1e60, 0.0]), "obstacles[0].center"),
    ],
)
def test_a_scenario_past_the_magnitude_limit_names_the_key(edit, key):
    d = gvf.Scenario.from_toml(CASE2).to_dict()
    edit(d)
    with pytest.raises(gvf.ScenarioError, match=key.replace("[", r"\[").replace("]", r"\]")):
        gvf.Scenario.from_dict(d)


@pytest.mark.parametrize("x, beyond", [(0.0, False), (1e50, False), (1e52, True), (1e100, True)])
def test_evaluation_says_out_of_range_as_the_c_flag_does(x, beyond):
    """``out_of_range`` is the core's flag (C's GVF_FLAG_OUT_OF_RANGE): set beyond the largest
    length, clear within it; an obstacle that moved beyond range raises it too."""
    ev = gvf.Guidance(gvf.Circle(60.0)).course_rate(0.0, x, 0.0, 1.0)
    assert ev.out_of_range is beyond, ev
    far = gvf.Obstacle(center=(0.0, 0.0), reactive_radius=8.0, repulsive_radius=3.0, velocity=(0.5, 0.0))
    g = gvf.Guidance(gvf.Circle(60.0), obstacles=[far])
    assert g.course_rate(0.0, 100.0, 0.0, 1.0).out_of_range is False
    moved = g.course_rate(1e300, 100.0, 0.0, 1.0)
    assert moved.out_of_range is True and np.isfinite(moved.rate), moved


@pytest.mark.parametrize("x", [1e52, 1e100, 1e200, 1e300])
def test_a_state_past_the_magnitude_limit_never_gives_a_nan_rate(x):
    """A finite rate (0 where the law overflowed), or, where even the path's value overflows,
    the ValueError that says so: never NaN."""
    for limit in [None, 0.5]:
        g = gvf.Guidance(gvf.Circle(60.0), max_turn_rate=limit)
        try:
            ev = g.course_rate(0.0, x, 0.0, 1.0)
        except ValueError as e:
            assert x > 1e150 and "not finite" in str(e), str(e)
        else:
            assert np.isfinite(ev.rate) and np.isfinite(ev.r_pd), ev


def _real_arguments():
    """Every numeric argument of the public constructors and calls, by keyword, with a valid
    value of each: ``(name, call(**kwargs), kwargs)``, so that each can be replaced in turn."""
    law = gvf.Guidance(gvf.Circle(6.0))
    sim = gvf.Simulator(gvf.Scenario.from_toml(CASE2))
    return [
        ("Line", gvf.Line, dict(point=(1.0, 2.0), angle=0.3, offset=(0.0, 1.0), rotation=0.2)),
        ("Circle", gvf.Circle, dict(radius=6.0, offset=(0.0, 1.0), rotation=0.2)),
        ("Ellipse", gvf.Ellipse, dict(a=6.0, b=4.0, offset=(0.0, 1.0), rotation=0.2)),
        ("Sinusoid", gvf.Sinusoid, dict(amplitude=3.0, wavenumber=0.1, phase=0.5, offset=(0.0, 1.0), rotation=0.2)),
        ("Target", gvf.Target, dict(position=(1.0, 2.0), velocity=(0.3, 0.0), heading=0.1, turn_rate=0.01)),
        ("Obstacle", gvf.Obstacle, dict(center=(30.0, 20.0), reactive_radius=8.0, repulsive_radius=3.0, velocity=(0.1, 0.0), k_o1=0.1, k_o2=1.0)),
        ("Gains", gvf.Gains, dict(k_p1=0.1, k_p2=1.0, k_o1=0.1, k_o2=1.0)),
        ("Blend", gvf.Blend, dict(l_p=100.0, l_o=1.0)),
        ("Guidance", lambda **k: gvf.Guidance(gvf.Circle(6.0), **k), dict(speed=1.0, wind=(0.1, 0.0), max_turn_rate=0.5)),
        ("course_rate", law.course_rate, dict(t=0.0, x=1.0, y=2.0, psi=0.3)),
        ("set_state", sim.set_state, dict(x=1.0, y=2.0, psi=0.3)),
        ("step", sim.step, dict(add=0.01)),
    ]


def _variants(value, z):
    """``z`` in place of the number ``value``, or of each component of a pair."""
    if isinstance(value, tuple):
        return [(z, value[1]), (value[0], z), np.array([value[0], z])]
    return [z]


@pytest.mark.parametrize("z", [np.complex64(5j), np.complex128(7 + 2j), np.complex128(3 + 0j), 2j])
def test_a_complex_number_in_any_numeric_argument_is_a_type_error(z):
    """Generated from the table above: each numeric argument (and each component of each pair)
    of each call in turn a complex number, the others valid: a `TypeError`, never a silently
    dropped imaginary part; with the valid values the call succeeds."""
    for name, call, kwargs in _real_arguments():
        call(**kwargs)
        for key, value in kwargs.items():
            for bad in _variants(value, z):
                with pytest.raises(TypeError):
                    call(**{**kwargs, key: bad})
                    pytest.fail(f"{name}({key}={bad!r}) accepted a complex number")


def test_every_parameter_object_a_dask_task_takes_pickles_to_an_equal_one():
    """The values a task ships (paths of every kind, target, obstacle, gains, blend, guidance,
    scenario): each pickles to an equal object that evaluates the same."""
    objects = [
        gvf.Line((1.0, 2.0), 0.3, offset=(0.5, 0.0), rotation=0.1),
        gvf.Circle(6.0),
        gvf.Ellipse(6.0, 4.0),
        gvf.Sinusoid(3.0, 0.1, phase=0.2),
        gvf.Expr("x*x + y*y - r*r", {"r": 5.0}),
        gvf.Target(velocity=(0.3, 0.0), turn_rate=0.01),
        gvf.Obstacle((30.0, 20.0), 8.0, 3.0, k_o1=0.2, k_o2=0.5),
        gvf.Gains(k_p1=0.5),
        gvf.Blend(l_p=50.0),
        gvf.Guidance(gvf.Ellipse(6.0, 4.0), max_turn_rate=0.5, direction=-1),
        gvf.Scenario.from_toml(CASE2),
    ]
    for o in objects:
        back = pickle.loads(pickle.dumps(o))
        assert back == o and repr(back) == repr(o), repr(o)
    law = objects[9]
    back = pickle.loads(pickle.dumps(law))
    assert back.course_rate(1.0, 3.0, 4.0, 0.2).rate == law.course_rate(1.0, 3.0, 4.0, 0.2).rate
