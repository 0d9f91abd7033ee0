"""gvf.Simulator: stepping one vehicle from Python reproduces Scenario.run() bit for bit, and
accepts one's own rate (a controller) or an additive term (a disturbance)."""

import math
import time

import numpy as np
import pytest

import gvf
from repo_paths import REPO


def scenario(name, **simulation):

    s = gvf.Scenario.from_toml(REPO / "scenarios" / name)
    if not simulation:
        return s
    d = s.to_dict()
    d["simulation"].update(simulation)
    return gvf.Scenario.from_dict(d)


def run_stepper(sim):
    evs = []
    while not sim.done:
        evs.append(sim.step())
    return evs


@pytest.mark.parametrize("name", ["paper-case2-moving-circle.toml", "avoidance-auto.toml", "wind-turn-limit.toml", "rotating-ellipse-turning-target.toml"])
def test_stepping_reproduces_run_bit_for_bit(name):
    s = scenario(name, duration=60.0)
    result = s.run()
    for v in result:
        sim = gvf.Simulator(s, v.name)
        evs = run_stepper(sim)
        tr = sim.trajectory()
        sig = v.signals
        every = int(round(1.0 / (s.to_dict()["simulation"]["log_rate"] * sim.dt)))
        n = len(sig["t"])
        for k in ("t", "x", "y", "psi"):
            assert np.array_equal(tr[k][::every][:n], sig[k]), k
        rates = np.array([e.rate for e in evs])
        assert np.array_equal(rates[::every], sig["rate" if "rate" in sig else "r"][: len(rates[::every])])
        assert np.array_equal(tr["rate"], rates)
        assert sim.step_index == sim.steps and sim.t == pytest.approx(60.0)


def test_latches_are_the_hybrid_state():
    s = scenario("avoidance-auto.toml", duration=200.0)
    sim = gvf.Simulator(s)
    seen = set()
    while not sim.done:
        sim.step()
        seen.add(tuple(sim.latches))
    assert any(any(l != 0 for l in ls) for ls in seen), seen
    assert all(set(ls) <= {-1, 0, 1} for ls in seen)


def test_additive_zero_and_override():
    s = scenario("paper-case2-moving-circle.toml", duration=20.0)
    a, b = gvf.Simulator(s), gvf.Simulator(s)
    for _ in range(200):
        a.step()
        b.step(add=0.0)
    assert a.state == b.state
    # A constant extra turn rate bends the course: the heading differs.
    c = gvf.Simulator(s)
    for _ in range(200):
        c.step(add=0.05)
    assert c.state != a.state
    # rate=0 flies straight at airspeed plus the true wind (no wind here).
    d = gvf.Simulator(s)
    x0, y0, psi0 = d.state
    for _ in range(100):
        ev = d.step(rate=0.0)
    x1, y1, psi1 = d.state
    speed = s.to_dict()["vehicles"][0]["speed"]
    assert psi1 == pytest.approx(psi0) and math.hypot(x1 - x0, y1 - y0) == pytest.approx(speed * 100 * d.dt)
    assert isinstance(ev, gvf.Evaluation) and np.all(d.trajectory()["rate"] == 0.0)


def test_custom_controller_loop_converges():
    """A proportional heading controller on the guidance's desired heading (psi_d) follows the
    path too: the loop a researcher writes with their own controller."""
    s = scenario("paper-case2-moving-circle.toml", duration=150.0)
    sim = gvf.Simulator(s)
    g = sim.guidance()
    start = abs(sim.evaluate().phi)
    while not sim.done:
        x, y, psi = sim.state
        psi_d = float(g.course_rates(sim.t, x, y, psi, fields="psi_d")["psi_d"])
        err = math.atan2(math.sin(psi_d - psi), math.cos(psi_d - psi))
        sim.step(rate=max(-1.0, min(1.0, 2.0 * err)))
    # Within 0.25 m of the 6 m circle (|phi| ~ 2 r d), from far away.
    assert abs(sim.evaluate().phi) < 3.0 < 100.0 < start


def test_set_state_reset_and_errors():
    s = scenario("paper-case2-moving-circle.toml")
    sim = gvf.Simulator(s)
    sim.step()
    sim.set_state(1.0, 2.0, 0.5)
    assert sim.state == (1.0, 2.0, 0.5) and sim.step_index == 1
    e = sim.evaluate()
    assert e.phi == sim.guidance().course_rate(sim.t, 1.0, 2.0, 0.5).phi
    sim.reset()
    assert sim.step_index == 0 and sim.t == 0.0 and len(sim.trajectory()["rate"]) == 0
    with pytest.raises(ValueError, match="rate"):
        sim.step(rate=float("nan"))
    with pytest.raises(TypeError, match="add"):
        sim.step(add="x")
    with pytest.raises(ValueError, match="psi"):
        sim.set_state(0.0, 0.0, float("inf"))
    with pytest.raises(KeyError, match="nobody"):
        gvf.Simulator(s, "nobody")
    with pytest.raises(TypeError, match="scenario"):
        gvf.Simulator("scenarios/paper-case2-moving-circle.toml")
    assert "Simulator" in repr(sim)


def test_hybrid_state_is_exposed_and_stepping_matches_run():

    # The case-1 start that circles under "auto"; "hybrid" switches to circulate and back.
    d = gvf.Scenario.from_toml(REPO / "scenarios" / "paper-case1-static-sinusoid.toml").to_dict()
    d["vehicles"][0].update(position=[75.0, -7.5], heading=math.pi)
    for o in d["obstacles"]:
        o["circulation"] = "hybrid"
    s = gvf.Scenario.from_dict(d)
    sim = gvf.Simulator(s)
    modes, switches = set(), []
    while not sim.done:
        t = sim.t
        if sim.step(add=0.0).switched:
            switches.append(t)
        modes.update(sim.modes)
    assert modes == {"blend", "circulate"}, modes
    result = s.run()
    assert switches == pytest.approx(result.report["vehicles"][0]["metrics"]["switch_times_s"])
    sig = result[0].signals
    every = int(round(1.0 / (d["simulation"]["log_rate"] * sim.dt)))
    tr = sim.trajectory()
    n = len(sig["t"])
    assert np.array_equal(tr["x"][::every][:n], sig["x"]) and np.array_equal(tr["psi"][::every][:n], sig["psi"])


def test_result_of_a_stepped_trajectory_is_runs_report_and_log():
    s = scenario("paper-case2-moving-circle.toml", duration=120.0)
    sim = gvf.Simulator(s)
    while not sim.done:
        sim.step()
    mine, theirs = sim.result(), s.run()
    assert mine.report == theirs.report
    assert mine.mcap_bytes() == theirs.mcap_bytes()
    for k, v in theirs[0].signals.items():
        assert np.array_equal(mine[0].signals[k], v), k


def test_result_of_your_own_controller():
    s = scenario("avoidance-auto.toml", duration=60.0)
    sim = gvf.Simulator(s, 0)
    for _ in range(sim.steps):
        sim.step(rate=0.1)  # a constant turn: circles, never converges
    r = sim.result()
    rep = r.report["vehicles"][0]
    assert rep["objectives"]["O1"] is False
    assert rep["metrics"]["max_abs_turn_rate"] == pytest.approx(0.1)
    # The rate flown at every step; the last sample is the end state, where the law is shown.
    assert np.all(r[0].signals["rate"][:-1] == 0.1)
    assert "vehicle" in r.report_text and len(r.mcap_bytes()) > 1000
    # Half-way results are allowed: the run so far, ended at the current state.
    sim.reset()
    for _ in range(10):
        sim.step()
    assert list(sim.result()[0].signals["t"]) == pytest.approx([0.0, 0.1, 0.2])  # log every 5 steps of 0.02 s


def fixed_wing(**vehicle):
    d = scenario("paper-case2-moving-circle.toml", duration=60.0).to_dict()
    d["vehicles"][0].update(model="fixed-wing", max_bank=0.3, **vehicle)
    return gvf.Scenario.from_dict(d)


@pytest.mark.parametrize("vehicle", [{}, {"guidance_rate": 10.0, "latency": 0.1}, {"guidance_rate": 25.0, "noise": {"position": 0.5}}])
def test_stepping_a_fixed_wing_reproduces_its_run(vehicle):
    s = fixed_wing(**vehicle)
    result = s.run()
    sim = gvf.Simulator(s)
    assert sim.model == "fixed-wing" and sim.model_state == 0.0
    run_stepper(sim)
    mine = sim.result()
    assert mine.report == result.report
    assert np.array_equal(mine[0].signals["x"], result[0].signals["x"])
    assert 0.0 < abs(sim.model_state) <= 0.3
    assert result.report["vehicles"][0]["plant"]["model"] == "fixed-wing"


def test_rate_is_a_fixed_wings_bank_command_and_a_unicycles_turn_rate():
    sim = gvf.Simulator(fixed_wing())
    for _ in range(500):
        sim.step(rate=0.05)
    # The bank settles at atan(u r / g) (u = 1 m/s): the turn rate is then the command.
    assert sim.model_state == pytest.approx(math.atan(0.05 / 9.80665), rel=1e-6)
    uni = gvf.Simulator(scenario("paper-case2-moving-circle.toml", duration=60.0))
    assert uni.model == "unicycle"
    psi0 = uni.state[2]
    uni.step(rate=0.05)
    assert uni.state[2] - psi0 == pytest.approx(0.05 * uni.dt)
