"""The law from Python: single evaluations, batches equal to single ones, threads, latches."""

import math

import numpy as np
import pytest

import gvf
from repo_paths import CASE2


PER_OBSTACLE = {"phi_o", "region", "obstacle_s_p", "m_od_x", "m_od_y"}


def case2_guidance(**kw):
    return gvf.Guidance(
        gvf.Circle(6.0),
        target=gvf.Target(velocity=(0.3, 0.0)),
        obstacles=[gvf.Obstacle((30, 20), 8, 3), gvf.Obstacle((40, 50), 6, 2)],
        gains=gvf.Gains(0.1, 1.0, 0.1, 1.0),
        blend=gvf.Blend(100.0, 1.0),
        speed=1.0,
        **kw,
    )


def test_single_evaluation_fields():
    g = case2_guidance()
    e = g.course_rate(0.0, 30.0, 13.0, 0.5)
    assert e.dominant == 0
    assert 0.0 < e.w_p < 1.0
    assert e.phi == pytest.approx(30**2 + 13**2 - 36)
    assert len(e.obstacles) == 2
    o1, o2 = e.obstacles
    assert o1.region == "reactive" and o2.region == "safe"
    assert o1.phi_o == pytest.approx(49 - 64)
    assert e.rate == pytest.approx(e.w_p * e.r_pd + (1 - e.w_p) * e.r_od, rel=1e-12)
    assert isinstance(e.m_pd, tuple) and len(e.m_pd) == 2
    assert not (e.singular or e.infeasible or e.saturated)
    far = g.course_rate(0.0, -40.0, -40.0, 0.0)
    assert far.dominant is None and far.w_p == 1.0 and far.rate == far.r_pd


def test_singular_centre_is_not_nan():
    g = gvf.Guidance(gvf.Circle(6.0))
    e = g.course_rate(0.0, 0.0, 0.0, 0.0)
    assert e.singular and e.r_pd == 0.0 and not math.isnan(e.rate)


def test_saturation():
    g = case2_guidance(max_turn_rate=0.1)
    e = g.course_rate(0.0, 30.0, 13.0, 0.5)
    assert e.saturated and e.rate == -0.1 and abs(e.rate_unlimited) > 0.1


def random_states(n, seed=1):
    rng = np.random.default_rng(seed)
    x = rng.uniform(-10, 60, n)
    y = rng.uniform(-10, 60, n)
    psi = rng.uniform(-math.pi, math.pi, n)
    return x, y, psi


KEYS = {
    "rate": "rate",
    "rate_unlimited": "rate_unlimited",
    "r_pd": "r_pd",
    "r_od": "r_od",
    "w_p": "w_p",
    "phi": "phi",
    "heading_error": "heading_error",
    "singular": "singular",
    "infeasible": "infeasible",
    "saturated": "saturated",
}


@pytest.mark.parametrize(
    "guidance",
    [
        case2_guidance(),
        case2_guidance(max_turn_rate=0.5, wind=(0.2, -0.1), direction=-1),
        gvf.Guidance(
            gvf.Expr("y - A*sin(2*pi*x/L)", {"A": 20, "L": 25}),
            obstacles=[gvf.Obstacle((35, 5), 10, 3, circulation="auto"), gvf.Obstacle((65, -18), 12, 5, velocity=(0.1, 0.2), k_o1=0.001)],
            gains=gvf.Gains(1.0, 1.0, 0.001, 0.5),
        ),
        gvf.Guidance(gvf.Ellipse(20, 10, rotation=0.3), target=gvf.Target(velocity=(0.2, 0.1), heading=0.2, turn_rate=0.05)),
    ],
    ids=["case2", "case2-wind-limit", "expr-auto", "rotating-ellipse"],
)
def test_batch_equals_single_exactly(guidance):
    x, y, psi = random_states(500)
    t = np.linspace(0.0, 100.0, 500)
    out = guidance.course_rates(t, x, y, psi)
    for i in range(len(x)):
        e = guidance.course_rate(float(t[i]), float(x[i]), float(y[i]), float(psi[i]))
        for attr, key in KEYS.items():
            assert getattr(e, attr) == out[key][i], (attr, i)
        assert (e.dominant if e.dominant is not None else -1) == out["dominant"][i]
        assert e.m_pd == (out["m_pd_x"][i], out["m_pd_y"][i])
        assert e.m_pr == (out["m_pr_x"][i], out["m_pr_y"][i])


def test_batch_shapes_dtypes_and_broadcasting():
    g = case2_guidance()
    X, Y = np.meshgrid(np.linspace(0, 60, 7), np.linspace(0, 60, 5))
    out = g.course_rates(12.5, X, Y, 0.3)
    assert set(out) >= {"rate", "r_pd", "r_od", "w_p", "phi", "m_pd_x", "m_pd_y", "singular", "dominant"}
    for k, v in out.items():
        assert v.shape == ((5, 7, 2) if k in PER_OBSTACLE else (5, 7)), k
    assert out["rate"].dtype == np.float64
    assert out["dominant"].dtype == np.int64
    assert out["singular"].dtype == np.bool_
    e = g.course_rate(12.5, float(X[2, 3]), float(Y[2, 3]), 0.3)
    assert out["rate"][2, 3] == e.rate
    # Lists, ints and non-contiguous views are accepted.
    out2 = g.course_rates([0, 1], [10, 20], [5, 5], [0, 1])
    assert out2["rate"].shape == (2,)
    out3 = g.course_rates(12.5, X[:, ::2], Y[:, ::2], 0.3)
    assert (out3["rate"] == out["rate"][:, ::2]).all()
    # Scalars give 0-d arrays.
    out4 = g.course_rates(0.0, 10.0, 10.0, 0.0)
    assert out4["rate"].shape == ()
    # Empty batches.
    assert g.course_rates(0.0, np.zeros(0), np.zeros(0), np.zeros(0))["rate"].shape == (0,)


def test_threads_do_not_change_results():
    g = case2_guidance()
    x, y, psi = random_states(60_001, seed=7)
    one = g.course_rates(0.0, x, y, psi, threads=1)
    two = g.course_rates(0.0, x, y, psi, threads=2)
    many = g.course_rates(0.0, x, y, psi, threads=7)
    auto = g.course_rates(0.0, x, y, psi)
    for k in one:
        assert np.array_equal(one[k], two[k]) and np.array_equal(one[k], many[k]) and np.array_equal(one[k], auto[k]), k


def test_latches():
    obs = [gvf.Obstacle((0, 0), 8, 3, circulation="auto")]
    g = gvf.Guidance(gvf.Line(point=(0, 20), angle=0.0), obstacles=obs)
    free = g.course_rate(0.0, 5.0, 0.0, 0.0)
    latched = g.update_latches(0.0, 5.0, 0.0, 0.0)
    assert latched in ([1], [-1])
    assert free.obstacles[0].sign == latched[0]
    flipped = g.course_rate(0.0, 5.0, 0.0, 0.0, latches=[-latched[0]])
    assert flipped.obstacles[0].sign == -latched[0]
    assert g.update_latches(0.0, 50.0, 0.0, 0.0, latches=latched) == [0]
    assert g.course_rate(0.0, 5.0, 0.0, 0.0, latches=[None]).obstacles[0].sign == free.obstacles[0].sign


def test_target_state_and_accessors():
    tgt = gvf.Target(position=(1.0, 2.0), velocity=(0.3, 0.0))
    s = tgt.state_at(10.0)
    assert s.position == pytest.approx((4.0, 2.0)) and s.velocity == (0.3, 0.0) and s.heading == 0.0
    g = case2_guidance(max_turn_rate=0.7, direction=-1)
    assert g.speed == 1.0 and g.direction == -1 and g.max_turn_rate == 0.7
    assert len(g.obstacles) == 2 and g.obstacles[1].reactive_radius == 6.0
    assert isinstance(g.path, gvf.Circle)
    assert g.gains.k_p1 == 0.1 and g.blend.l_p == 100.0
    assert g.target.velocity == (0.3, 0.0)
    assert gvf.Blend().path_weight(1.0, -10.0) == 1.0


def test_scenario_guidance_equals_own():

    if not CASE2.is_file():
        pytest.skip("no case-2 scenario")
    sg = gvf.Scenario.from_toml(CASE2).guidance("uav1")
    g = case2_guidance()
    x, y, psi = random_states(2000, seed=3)
    a = sg.course_rates(3.0, x, y, psi)
    b = g.course_rates(3.0, x, y, psi)
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    assert sg.path == gvf.Circle(6.0) and sg == g


def test_fields_select_outputs():
    g = case2_guidance()
    x, y, psi = random_states(30_000, seed=5)
    full = g.course_rates(0.0, x, y, psi)
    only = g.course_rates(0.0, x, y, psi, fields=["rate", "phi"])
    assert set(only) == {"rate", "phi"}
    assert np.array_equal(only["rate"], full["rate"]) and np.array_equal(only["phi"], full["phi"])
    one = g.course_rates(0.0, x, y, psi, fields="heading_error", threads=2)
    assert set(one) == {"heading_error"} and np.array_equal(one["heading_error"], full["heading_error"])
    with pytest.raises(ValueError, match="fields"):
        g.course_rates(0.0, x, y, psi, fields=["rate", "nope"])
    with pytest.raises(TypeError, match="fields"):
        g.course_rates(0.0, x, y, psi, fields=3)


def test_batch_field_outputs_per_obstacle():
    g = case2_guidance(wind=(0.2, 0.1))
    x, y, psi = random_states(400, seed=11)
    x = x.reshape(20, 20)
    y = y.reshape(20, 20)
    psi = psi.reshape(20, 20)
    out = g.course_rates(4.0, x, y, psi)
    for k in ("phi_o", "region", "obstacle_s_p", "m_od_x", "m_od_y"):
        assert out[k].shape == (20, 20, 2), k
    assert out["region"].dtype == np.uint8
    codes = {"safe": 0, "reactive": 1, "repulsive": 2}
    for i in range(0, 20, 3):
        for j in range(0, 20, 4):
            e = g.course_rate(4.0, x[i, j], y[i, j], psi[i, j])
            for k, o in enumerate(e.obstacles):
                assert out["phi_o"][i, j, k] == o.phi_o
                assert out["region"][i, j, k] == codes[o.region]
                assert out["obstacle_s_p"][i, j, k] == o.s_p
                assert (out["m_od_x"][i, j, k], out["m_od_y"][i, j, k]) == o.m_od
    assert set(np.unique(out["region"])) <= {0, 1, 2}


def test_desired_heading_zeroes_the_heading_error():
    wind = (0.2, -0.1)
    g = case2_guidance(wind=wind)
    X, Y = np.meshgrid(np.linspace(-40, 80, 25), np.linspace(-40, 80, 25))
    t = 7.0
    out = g.course_rates(t, X, Y, 0.0, fields=["psi_d", "course_x", "course_y", "phi_o"])
    # Undefined (NaN) only where the field vanishes: at the obstacles' centres (n_o = 0).
    undefined = np.isnan(out["psi_d"])
    centres = [o.center_at(t) for o in g.obstacles]
    assert undefined.sum() == 2
    for px, py in zip(X[undefined], Y[undefined]):
        assert min(np.hypot(px - cx, py - cy) for cx, cy in centres) < 1e-9
    assert np.allclose(np.hypot(out["course_x"], out["course_y"])[~undefined], 1.0)
    # The course is the ground velocity of flying psi_d in the wind.
    gx = g.speed * np.cos(out["psi_d"]) + wind[0]
    gy = g.speed * np.sin(out["psi_d"]) + wind[1]
    assert np.allclose(np.arctan2(gy, gx)[~undefined], np.arctan2(out["course_y"], out["course_x"])[~undefined])
    # Where no obstacle is active, flying psi_d zeroes the path law's heading error.
    safe = (out["phi_o"] >= 0).all(axis=-1) & ~undefined
    assert safe.sum() > 100
    he = g.course_rates(t, X[safe], Y[safe], out["psi_d"][safe], fields="heading_error")["heading_error"]
    assert np.abs(he).max() < 1e-9
    # Deep inside a repulsive circle only the avoidance law acts: psi_d aligns the velocity
    # relative to the obstacle with m_od.
    o = g.obstacles[0]
    cx, cy = o.center_at(t)
    px, py = cx + 0.3 * o.repulsive_radius, cy + 0.5 * o.repulsive_radius
    inner = g.course_rates(t, px, py, 0.0)
    psi_d = float(inner["psi_d"])
    m_or = np.array([np.cos(psi_d), np.sin(psi_d)]) * g.speed + np.array(wind) - np.array(o.velocity)
    m_od = np.array([inner["m_od_x"][0], inner["m_od_y"][0]])
    assert inner["region"][0] == 2
    cross = m_od[0] * m_or[1] - m_od[1] * m_or[0]
    assert abs(cross) / (np.linalg.norm(m_od) * np.linalg.norm(m_or)) < 1e-9 and m_od @ m_or > 0
