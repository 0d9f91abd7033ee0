"""What a Foxglove user sees in gvf's log: scenes that survive seeking, plottable state."""

from __future__ import annotations

import json
import math
import subprocess

import pytest

from check_mcap import decoded_messages
from gvf_cli import CASE2, CLI

#: The static scene is re-sent at least this often (s of log time).
SCENE_PERIOD_S = 10.0


@pytest.fixture(scope="module")
def case2(tmp_path_factory):
    out = tmp_path_factory.mktemp("log")
    log, report = out / "case2.mcap", out / "case2.json"
    p = subprocess.run(
        [CLI, "run", str(CASE2), "--output", str(log), "--report", str(report), "-q"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert p.returncode == 0, p.stderr
    by_topic = {}
    for topic, t, msg in decoded_messages(log):
        by_topic.setdefault(topic, []).append((t, msg))
    return by_topic, json.loads(report.read_text())


def test_every_scene_message_holds_the_whole_static_scene(case2):
    """After a seek the app restores a topic from its latest message, so each /scene message
    must hold every static entity, kept until replaced (zero lifetime), following its frame."""
    scenes = case2[0]["/scene"]
    assert scenes[0][0] == 0
    gaps = [b[0] - a[0] for a, b in zip(scenes, scenes[1:])]
    assert max(gaps) <= SCENE_PERIOD_S * 1e9
    for t, msg in scenes:
        ids = {e.id: e for e in msg.entities}
        assert set(ids) == {"path", "obstacle/O1", "obstacle/O2", "vehicle/uav1"}, (t, sorted(ids))
        for e in ids.values():
            assert not e.HasField("lifetime") or e.lifetime.ToNanoseconds() == 0
            assert e.frame_locked
        # Case 2's path: the circle of 6 m about the target.
        path_points = [p for line in ids["path"].lines for p in line.points]
        assert ids["path"].frame_id == "target" and len(path_points) > 30
        assert all(abs(math.hypot(p.x, p.y) - 6.0) < 0.05 for p in path_points)
        radii = sorted(round(math.hypot(line.points[0].x, line.points[0].y), 6) for line in ids["obstacle/O1"].lines)
        assert radii == [3.0, 8.0]


def test_every_trail_message_holds_the_whole_trail(case2):
    """Each /trails message draws the vehicle's trail from its start to where it is then."""
    by_topic = case2[0]
    where = {t: tr for t, m in by_topic["/tf"] for tr in m.transforms if tr.child_frame_id == "uav1"}
    start = where[0].translation
    trails = by_topic["/trails"]
    assert len(trails) >= 400
    for t, msg in trails:
        (e,) = msg.entities
        assert e.id == "trail/uav1" and e.frame_id == "world" and not e.frame_locked
        (line,) = e.lines
        first, last = line.points[0], line.points[-1]
        assert (first.x, first.y) == (start.x, start.y)
        assert (last.x, last.y) == (where[t].translation.x, where[t].translation.y)


def test_state_is_plottable_with_clearance_in_metres(case2):
    by_topic, report = case2
    states = [m for _, m in by_topic["/vehicle/uav1/state"]]
    assert len(states) == 4501
    (metrics,) = [v["metrics"] for v in report["vehicles"]]
    for j, (name, reactive, repulsive) in enumerate([("O1", 8.0, 3.0), ("O2", 6.0, 2.0)]):
        obs = [s.obstacles[j] for s in states]
        assert {o.name for o in obs} == {name}
        assert {o.mode for o in obs} == {0}  # blend: no hybrid obstacle in case 2
        seen = {o.region for o in obs}
        assert seen == {0, 1}, seen  # safe and reactive, never repulsive
        for o in obs:
            # Region and clearance agree: reactive exactly while within the reactive circle.
            assert (o.region == 1) == (o.clearance_m < reactive - repulsive - 1e-9) or abs(
                o.clearance_m - (reactive - repulsive)
            ) < 1e-6
        s, o = states[0], obs[0]
        assert abs(math.hypot(s.x - o.center.x, s.y - o.center.y) - repulsive - o.clearance_m) < 1e-9
        # The report's minimum is over every step, the log's over samples at 10 Hz (speed 1 m/s).
        logged_min = min(o.clearance_m for o in obs)
        assert metrics["min_clearance_m"][j] <= logged_min + 1e-9 <= metrics["min_clearance_m"][j] + 0.1
