"""Criteria on hand-built episodes: every number of each fixture's expected block."""

from __future__ import annotations

import numpy as np
import pytest

from leaderboard.criteria import InfractionType, OnlineMonitor, StopReason, judge
from leaderboard.criteria.blocked import agent_blocked
from leaderboard.criteria.collision import collision_type
from leaderboard.criteria.in_route import route_deviation
from leaderboard.criteria.red_light import segments_intersect
from leaderboard.criteria.route_completion import route_completion
from leaderboard.criteria.timeout import route_timeout, route_timeout_seconds
from leaderboard.scoring import INFRACTION_KEYS, score_route
from leaderboard.status import route_status
from tests._support.lb_episodes import build_log, fixture_names, load_fixture, road_map
from worlds.semantics import SemanticClass as C

NAMES = fixture_names()
_CACHE: dict = {}


def judged(name):
    if name not in _CACHE:
        spec = load_fixture(name)
        log = build_log(spec)
        _CACHE[name] = (spec, log, judge(log, road_map()))
    return _CACHE[name]


@pytest.mark.parametrize("name", NAMES)
def test_fixture_scores(name):
    spec, log, j = judged(name)
    e = spec["expected"]
    s = score_route(log, j.infractions)
    assert s.rc == pytest.approx(e["rc"], abs=1e-9)
    assert s.ip == pytest.approx(e["ip"], abs=1e-12)
    assert s.ds == pytest.approx(e["ds"], abs=1e-9)
    assert route_status(j).value == e["status"]
    assert j.stop.value == e["stop"]
    if "end_t" in e:
        assert log.t[j.end_step] == pytest.approx(e["end_t"], abs=1e-9)
    assert dict(s.counts) == e["counts"]
    for key, msgs in e.get("messages", {}).items():
        assert s.messages[key] == msgs
    for typ, times in e.get("infraction_t", {}).items():
        got = [ev.t for ev in j.infractions if ev.type.name == typ]
        assert got == pytest.approx(times, abs=1e-9)
    if "percentage" in e:
        assert s.outside_percentage == pytest.approx(e["percentage"], abs=1e-9)
    if "timeout_s" in e:
        assert j.timeout_s == e["timeout_s"]


@pytest.mark.parametrize("name", NAMES)
def test_online_monitor_agrees_with_offline(name):
    spec, log, j = judged(name)
    mon = OnlineMonitor(log.route, road_map())
    stop_at, reason = None, None
    for i in range(len(log)):
        reason = mon.update(log.row(i))
        if reason is not None:
            stop_at = i
            break
    assert stop_at == j.end_step
    assert reason == j.stop
    rc, done, index = route_completion(log, end=stop_at)
    assert mon.rc == pytest.approx(rc) == pytest.approx(j.rc)
    assert mon.index == index[stop_at]
    np.testing.assert_array_equal(index[: stop_at + 1], j.route_index[: stop_at + 1])
    offline = {
        StopReason.ROUTE_DEVIATION: route_deviation(log),
        StopReason.BLOCKED: agent_blocked(log),
        StopReason.TIMEOUT: route_timeout(log),
    }
    for r, step in offline.items():
        if r in mon.fired:
            assert step == stop_at
        elif step is not None:
            assert step > stop_at  # fires later on the (cut) log
    if done:
        assert StopReason.COMPLETED in mon.fired


def test_route_completion_index_is_windowed():
    spec, log, j = judged("clean")
    # 10 m/s: the ego passes one 1 m point every other step; point k at x = k + 2.
    assert j.route_index[0] == 0
    x = log.pos[: j.end_step + 1, 0]
    expected = np.clip(np.ceil(x - 2.0) - 1, 0, None).astype(int)
    np.testing.assert_array_equal(j.route_index[: j.end_step + 1], expected)


def test_timeout_seconds():
    spec, log, j = judged("timeout")
    assert log.route.length == pytest.approx(198.0)
    assert route_timeout_seconds(log.route) == 163  # int(0.8 * 198 + 5) = int(163.4)


def _standstill_rows(monitor, t0, n, substeps=False):
    """Feed ``n`` 20 Hz rows from sim time ``t0`` at the route's start (moving
    slowly, so only the timeout can fire); the 0-based row that stopped, or None.

    ``substeps`` sums the time as MuJoCo does (5 x 0.01 s per row), with its
    float noise.
    """
    pos, vel = np.array([2.0, 0.0, 0.0]), np.array([0.5, 0.0, 0.0])
    t = t0
    for i in range(n):
        if i:
            if substeps:
                for _ in range(5):
                    t += 0.01
            else:
                t = t0 + i / 20.0
        if monitor.update_values(t, pos, vel) is not None:
            return i
    return None


@pytest.mark.parametrize("t0", [0.0, 0.05, 12.35])
@pytest.mark.parametrize("substeps", [False, True])
def test_timeout_fires_more_than_t_after_the_first_tick(t0, substeps):
    spec, log, j = judged("timeout")
    for limit in (7, 19, 163):
        mon = OnlineMonitor(log.route, road_map(), timeout_s=limit)
        # CARLA's TimeOut: the clock starts on the first tick and succeeds when
        # elapsed > T: on row 20 T + 1, the (20 T + 2)-th agent step.
        assert _standstill_rows(mon, t0, 20 * limit + 5, substeps) == 20 * limit + 1
        assert mon.stop == StopReason.TIMEOUT and mon.fired == (StopReason.TIMEOUT,)
        assert mon.t_first == t0


def test_timeout_fixture_boundary():
    spec, log, j = judged("timeout")
    # row 3261 is 163.05 s after row 0: the first more than 163 s after it
    assert j.end_step == 3261 and log.t[j.end_step] == pytest.approx(163.05)
    assert route_timeout(log) == 3261
    assert route_timeout(log, end=3260) is None


def test_red_light_event_fields():
    spec, log, j = judged("collision_and_red_light")
    (ev,) = [
        e for e in j.infractions if e.type == InfractionType.TRAFFIC_LIGHT_INFRACTION
    ]
    assert ev.data["id"] == 0
    assert log.pos[ev.step, 0] == pytest.approx(102.0)  # tail close point at 100.04


def test_completion_summary_events():
    spec, log, j = judged("route_deviation")
    types = [e.type for e in j.infractions]
    assert InfractionType.ROUTE_COMPLETION in types
    assert InfractionType.ROUTE_COMPLETED not in types
    (rc,) = [e for e in j.infractions if e.type == InfractionType.ROUTE_COMPLETION]
    assert rc.data["route_completed"] == pytest.approx(100 * 47 / 198)
    assert rc.message == "Agent has completed > 23.74% of the route"


def test_collision_classes():
    assert collision_type(int(C.PEDESTRIAN)) == InfractionType.COLLISION_PEDESTRIAN
    assert collision_type(int(C.VEHICLE)) == InfractionType.COLLISION_VEHICLE
    for c in (
        C.BUILDING,
        C.POLE,
        C.FENCE,
        C.WALL,
        C.TRAFFIC_LIGHT,
        C.STATIC,
        C.VEGETATION,
    ):
        assert collision_type(int(c)) == InfractionType.COLLISION_STATIC
    for c in (C.ROAD, C.ROAD_LINE, C.SIDEWALK, C.GROUND, C.BRIDGE, C.TERRAIN):
        assert collision_type(int(c)) is None


def test_segments_intersect():
    assert segments_intersect((0, 0), (2, 0), (1, -1), (1, 1))
    assert segments_intersect((0, 0), (1, 0), (1, -1), (1, 1))  # touching counts
    assert not segments_intersect((0, 0), (0.99, 0), (1, -1), (1, 1))


def test_every_key_has_a_fixture():
    seen = set()
    for name in NAMES:
        seen |= {k for k, v in load_fixture(name)["expected"]["counts"].items() if v}
    assert seen >= set(INFRACTION_KEYS) - {"collisions_pedestrian"}
