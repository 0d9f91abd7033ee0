"""gvf.plot draws the CLI's figure with matplotlib: world panel (trajectories, the path at
instants, obstacles) and the |phi| / distance panel on a log scale."""

import numpy as np
import pytest

import gvf

mpl = pytest.importorskip("matplotlib")
mpl.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def test_path_polylines_are_the_path_in_the_world(case2_path):
    s = gvf.Scenario.from_toml(case2_path)
    for t in (0.0, 100.0):
        lines = s.path_polylines(t)
        assert len(lines) == 1 and lines[0].shape[1] == 2
        cx, cy = s.guidance().target.state_at(t).position
        r = np.hypot(lines[0][:, 0] - cx, lines[0][:, 1] - cy)
        assert np.allclose(r, 6.0, atol=0.05)
        assert np.array_equal(lines[0][0], lines[0][-1])  # closed


def test_figure_model(case2_result):
    """The figure model is the run's: tracks are the signals, the moving target's path is shown
    at four instants, the obstacles are the scenario's and the box holds every track."""
    f = case2_result.figure()
    v, s = f["vehicles"][0], case2_result["uav1"].signals
    assert v["name"] == "uav1" and np.array_equal(v["xy"][:, 0], s["x"]) and np.array_equal(v["t"], s["t"])
    assert np.array_equal(v["distance"], s["distance"], equal_nan=True)
    assert f["target_moves"] and len(f["paths"]) == len(f["instants"]) == 4 and f["instants"][0] == 0.0
    assert [o["name"] for o in f["obstacles"]] == case2_result.scenario.obstacle_names
    assert [o["reactive"] for o in f["obstacles"]] == [o.reactive_radius for o in case2_result.scenario.guidance().obstacles]
    x0, x1, y0, y1 = f["bounds"]
    assert x0 <= s["x"].min() and s["x"].max() <= x1 and y0 <= s["y"].min() and s["y"].max() <= y1
    assert (v["o1"], v["o2"]) == (case2_result.report["vehicles"][0]["objectives"]["O1"], case2_result.report["vehicles"][0]["objectives"]["O2"])
    assert all(t0 <= t1 and region in ("reactive", "repulsive") for t0, t1, region in v["inside"])


def test_plot_figure(case2_result, tmp_path):
    fig = gvf.plot(case2_result)
    world, phi = fig.axes[:2]
    assert phi.get_yscale() == "log"
    labels = [l.get_label() for l in world.get_lines()]
    # The target moves: the path at four instants, and the target's track.
    assert sum(1 for l in labels if l.startswith("path at t = ")) == 4
    assert "target track" in labels and "vehicle uav1" in labels
    traj = next(l for l in world.get_lines() if l.get_label() == "vehicle uav1")
    assert np.array_equal(traj.get_xdata(), case2_result["uav1"].signals["x"])
    assert len(world.patches) == 2 * 2  # two static obstacles, two circles each
    assert "PASS" in fig._suptitle.get_text()
    out = tmp_path / "fig.png"
    fig.savefig(out)
    assert out.stat().st_size > 10_000
    plt.close(fig)


def test_plot_into_axes(case2_result):
    fig, ax = plt.subplots()
    assert gvf.plot(case2_result, ax=ax, instants=[0.0]) is ax
    assert sum(1 for l in ax.get_lines() if l.get_label() == "path") == 1
    plt.close(fig)
