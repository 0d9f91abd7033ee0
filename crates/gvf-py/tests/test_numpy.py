"""NumPy in: any memory layout read as NumPy indexes it, NumPy scalars and arrays accepted wherever
a number or a pair is, outputs too large to allocate refused with an exception naming the shapes
(never an abort), and more dimensions than supported refused (never a panic)."""

import numpy as np
import pytest
from numpy.lib.stride_tricks import as_strided

import gvf


def guidance():
    return gvf.Guidance(
        gvf.Circle(20.0),
        obstacles=[gvf.Obstacle((10.0, 5.0), 8.0, 3.0), gvf.Obstacle((-15.0, 0.0), 6.0, 2.0, circulation="auto")],
    )


@pytest.mark.parametrize(
    "layout",
    [
        lambda a: np.asfortranarray(a),
        lambda a: a.T.copy().T,  # Fortran-contiguous view
        lambda a: np.ascontiguousarray(a[::-1])[::-1],  # negative strides
    ],
    ids=["fortran", "transposed", "reversed"],
)
def test_any_memory_layout_is_read_in_logical_order(layout):
    g = guidance()
    rng = np.random.default_rng(1)
    x = rng.uniform(-30, 30, (4, 3))
    y = rng.uniform(-30, 30, (4, 3))
    psi = rng.uniform(-3, 3, (4, 3))
    xl, yl, pl = layout(x), layout(y), layout(psi)
    assert np.array_equal(xl, x)
    out = g.course_rates(2.0, xl, yl, pl)
    for i in range(4):
        for j in range(3):
            e = g.course_rate(2.0, x[i, j], y[i, j], psi[i, j])
            assert out["phi"][i, j] == e.phi and out["rate"][i, j] == e.rate
    phi, grad, _ = gvf.Circle(20.0).eval(xl, yl)
    assert np.array_equal(phi, x**2 + y**2 - 400.0)
    assert np.array_equal(grad[..., 0], 2 * x)


def test_fortran_order_grid_reads_each_element_at_its_index():
    g = guidance()
    x = np.arange(6.0).reshape(3, 2).T
    y = np.zeros((2, 3))
    out = g.course_rates(0.0, x, y, 0.0)
    assert out["phi"][0, 1] == g.course_rate(0.0, x[0, 1], 0.0, 0.0).phi == 2.0**2 - 400.0


def test_huge_outputs_raise_memory_error_naming_the_shapes():
    g = guidance()
    with pytest.raises(MemoryError, match=r"\(100000, 100000\).*x \(100000, 1\), y \(1, 100000\)"):
        g.course_rates(0, np.zeros((100000, 1)), np.zeros((1, 100000)), 0)
    view = as_strided(np.zeros(1), shape=(2**40,), strides=(0,))
    with pytest.raises(MemoryError, match=r"\(1099511627776,\)"):
        g.course_rates(0, view, 0, 0)
    with pytest.raises(MemoryError, match=r"\(1099511627776,\)"):
        gvf.Circle(5.0).eval(view, 0.0)
    # The process survives and still computes.
    assert g.course_rates(0, np.zeros(3), 0, 0)["rate"].shape == (3,)


def test_too_many_dimensions_is_a_value_error():
    g = guidance()
    deep = np.zeros((1,) * 33)
    with pytest.raises(ValueError, match="x: at most 32 dimensions"):
        g.course_rates(0, deep, 0, 0)
    with pytest.raises(ValueError, match="y: at most 32 dimensions"):
        gvf.Circle(5.0).eval(0.0, deep)
    assert g.course_rates(0, np.zeros((1,) * 32), 0, 0, fields="rate")["rate"].shape == (1,) * 32
    # Outputs that add a dimension (per obstacle; gradients and Hessians) cannot exceed 32.
    with pytest.raises(ValueError, match="33 dimensions"):
        g.course_rates(0, np.zeros((1,) * 32), 0, 0, fields="phi_o")
    for ndim in (31, 32):
        with pytest.raises(ValueError, match="dimensions"):
            gvf.Circle(5.0).eval(np.zeros((1,) * ndim), 0.0)
    assert gvf.Circle(5.0).eval(np.zeros((1,) * 30), 0.0)[2].shape == (1,) * 30 + (2, 2)


def test_numpy_scalars_and_arrays_wherever_a_number_or_pair_is():
    o = gvf.Obstacle(np.array([1.0, 2.0]), np.int64(5), np.float32(2.0), velocity=np.array([0.1, 0]))
    assert o.center == (1.0, 2.0) and o.reactive_radius == 5.0 and o.velocity == (0.1, 0.0)
    t = gvf.Target(position=np.array([3, 4]), velocity=np.zeros(2), heading=np.float64(0.5))
    assert t.position == (3.0, 4.0) and t.heading == 0.5
    assert gvf.Circle(np.int64(6), offset=np.array([1.0, 1.0])).radius == 6.0
    assert gvf.Gains(k_p1=np.float32(0.5)).k_p1 == 0.5
    g = gvf.Guidance(gvf.Circle(6.0), wind=np.array([0.1, 0.0]), speed=np.int32(2))
    assert g.wind == (0.1, 0.0) and g.speed == 2.0
    e = g.course_rate(np.float64(0), np.int64(3), np.float32(1), np.array(0.2))
    assert e.rate == g.course_rate(0.0, 3.0, 1.0, 0.2).rate
    with pytest.raises(ValueError, match=r"center: .*shape \(3,\)"):
        gvf.Obstacle(np.zeros(3), 5, 2)
    with pytest.raises(TypeError, match="center"):
        gvf.Obstacle(np.array(["a", "b"]), 5, 2)


def test_from_dict_accepts_numpy_values(case2_path):
    d = gvf.Scenario.from_toml(case2_path).to_dict()
    ref = gvf.Scenario.from_dict(d).to_dict()
    d["path"]["radius"] = np.int64(int(d["path"]["radius"]))
    d["vehicles"][0]["position"] = np.array(d["vehicles"][0]["position"])
    d["simulation"]["dt"] = np.float64(d["simulation"]["dt"])
    d["obstacles"] = tuple(d["obstacles"])
    assert gvf.Scenario.from_dict(d).to_dict() == ref
    d["path"]["radius"] = np.float64("nan")
    with pytest.raises(gvf.ScenarioError, match=r"^path\.radius: "):
        gvf.Scenario.from_dict(d)
