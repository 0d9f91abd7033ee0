"""Parametric paths from Python: the run's w columns and report part, the level-set-only objects
refusing them, and a bad key named."""

import numpy as np
import pytest

import gvf
from repo_paths import REPO

TREFOIL = REPO / "scenarios" / "parametric-trefoil.toml"


def test_run_has_w_columns_and_the_parametric_report():
    s = gvf.Scenario.from_toml(TREFOIL)
    r = s.run()
    for v in r:
        sig = v.signals
        n = len(sig["t"])
        for k in ("w", "w_dot", "point_x", "point_y", "chi_w"):
            assert sig[k].shape == (n,), k
        # phi is the distance to the curve point g(w), logged beside it.
        d = np.hypot(sig["x"] - sig["point_x"], sig["y"] - sig["point_y"])
        assert np.allclose(d, sig["phi"], rtol=1e-9, atol=1e-9)
        p = v.report["parametric"]
        assert p["law"] == "exact" and p["singular_steps"] == 0
        assert p["final_w"] == sig["w"][-1] and p["final_distance_m"] < 0.05
        assert (sig["chi_w"] > 0).all()
    assert r.objectives_met


def test_level_set_objects_refuse_it():
    s = gvf.Scenario.from_toml(TREFOIL)
    with pytest.raises(ValueError, match="path.kind"):
        gvf.Simulator(s)


def test_a_bad_key_is_named():
    d = gvf.Scenario.from_toml(TREFOIL).to_dict()
    d["path"]["k"] = [0.0, 0.008]
    with pytest.raises(ValueError, match=r"^path\.k: "):
        gvf.Scenario.from_dict(d)
