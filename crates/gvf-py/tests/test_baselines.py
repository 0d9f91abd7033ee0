"""The baseline laws from Python: `[guidance]` and per-vehicle `law` keys go through the same
serde path as TOML (dicts and sweeps), the report compares the laws, gvf-only objects refuse a
baseline vehicle, and `gvf.plot_comparison` draws every law from one start."""

import copy
import re

import pytest

import gvf

LINE = {
    "name": "line",
    "simulation": {"duration": 60.0, "dt": 0.02},
    "path": {"kind": "line", "angle": 0.0, "direction": -1},
    "wind": {"velocity": [0.0, 4.5]},
    "guidance": {"law": "npfg", "l1": {"period": 18.0}},
    "vehicles": [
        {"name": "a", "position": [0.0, 100.0], "heading": 0.0, "speed": 15.0},
        {"name": "b", "law": "l1", "position": [0.0, 100.0], "heading": 0.0, "speed": 15.0},
    ],
}


def test_dict_keys_are_the_toml_keys_and_the_report_compares():
    s = gvf.Scenario.from_dict(LINE)
    assert s.to_dict()["guidance"]["law"] == "npfg"
    assert s.to_dict()["vehicles"][1]["law"] == "l1"
    report = s.run(signals=False).report
    laws = [v["comparison"]["law"] for v in report["vehicles"]]
    assert laws == ["npfg", "l1"]
    for v in report["vehicles"]:
        assert v["objectives"]["O1"]
        assert v["comparison"]["cross_track_rms_m"] < 1.0
        assert not v["comparison"]["avoids_obstacles"]


def test_without_guidance_the_report_has_no_comparison(case2_result):
    assert "comparison" not in case2_result.report["vehicles"][0]


@pytest.mark.parametrize(
    "change, key",
    [
        (lambda d: d["guidance"].update(law="pid"), "guidance.law"),
        (lambda d: d["vehicles"][1].update(law="lqr"), "vehicles[1].law"),
        (lambda d: d["guidance"].update(carrot={"gain": 1.0}), "guidance.carrot"),
        (lambda d: d["guidance"]["l1"].update(lookahead=3.0), "guidance.l1.lookahead"),
        (lambda d: d.update(path={"kind": "ellipse", "semi_axes": [30.0, 20.0]}), "guidance.law"),
    ],
)
def test_bad_law_keys_name_the_key(change, key):
    d = copy.deepcopy(LINE)
    change(d)
    with pytest.raises(ValueError, match="^" + re.escape(key) + ":"):
        gvf.Scenario.from_dict(d)


def test_gvf_only_objects_refuse_a_baseline_vehicle():
    s = gvf.Scenario.from_dict(LINE)
    with pytest.raises(ValueError, match=r"^vehicles\[0\]\.law: gvf\.Guidance"):
        s.guidance(0)
    with pytest.raises(ValueError, match=r"^vehicles\[1\]\.law: gvf\.Simulator"):
        gvf.Simulator(s, 1)


def test_a_sweep_varies_the_law():
    d = {k: v for k, v in LINE.items() if k != "vehicles"}
    d = {**d, "guidance": {"law": "gvf"}, "gains": {"k_p1": 0.02}}
    d["vehicles"] = [LINE["vehicles"][0]]
    d["sweep"] = {
        "mode": "grid",
        "start": {"y": [-100.0, 100.0, 2]},
        "vary": [{"key": "guidance.law", "values": ["gvf", "l1", "npfg", "nelson", "carrot"]}],
    }
    table = gvf.Sweep.from_dict(d).run(progress=False).table
    assert sorted(set(table["law"])) == ["carrot", "gvf", "l1", "nelson", "npfg"]
    assert list(table["law"]) == list(table["guidance.law"])
    assert "cross_track_rms_m" in table


def test_plot_comparison_draws_every_law_from_one_start():
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    s = gvf.Scenario.from_dict({**LINE, "guidance": {"law": "gvf", "l1": {"period": 18.0}}, "gains": {"k_p1": 0.02}})
    result, fig = gvf.plot_comparison(s)
    names = [v.name for v in result.vehicles]
    assert names == list(gvf._plot.LAWS)
    starts = {(float(v.signals["x"][0]), float(v.signals["y"][0])) for v in result.vehicles}
    assert starts == {(0.0, 100.0)}
    assert len(fig.axes) >= 2
