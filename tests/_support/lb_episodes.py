"""Hand-built road map and JSON episode fixtures for the leaderboard tests.

The map: an eastbound lane 0 (x 0 -> 100, y 0, 3.5 m wide) into junction 0 (connector
lane 2, x 100 -> 120) with traffic light 0 at its stop line (x = 100), lane 3
(x 120 -> 400) into junction 1 (connector 4, x 400 -> 420) with stop sign 0 (trigger
box x 396 -> 400 across lane 3), then lane 5 (x 420 -> 520); a westbound lane 1 at
y = 3.5 over the whole length.

A fixture's rows come from keyframes ``[t, x, y, yaw_deg]`` interpolated at 20 Hz
(``t = i / 20``); velocities are backward differences; ``lights`` gives
``[t_from, t_to, state]`` spans for light 0 (green elsewhere); ``contacts`` gives
``[t, class, actor]`` rows.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from leaderboard.record import EpisodeHeader, EpisodeLog
from scenarios.routes.planner import GlobalRoutePlanner
from worlds.roadmap import Junction, Lane, RoadMap, StopLine, StopSign, TrafficLight

FIXTURES = Path(__file__).resolve().parents[1] / "leaderboard" / "fixtures"
W = 3.5


def _lane(i, road, junction, x0, x1, y=0.0, succ=(), pred=()):
    n = int(abs(x1 - x0) / 2.0) + 1  # 2 m spacing (the planner grids segment starts)
    c = np.stack([np.linspace(x0, x1, n), np.full(n, y), np.zeros(n)], 1)
    return Lane(
        i,
        road,
        junction,
        c,
        W,
        10.0,
        tuple(succ),
        tuple(pred),
        turn="straight" if junction >= 0 else "none",
    )


def tiny_map() -> RoadMap:
    """The hand-built straight road with one light and one stop sign."""
    lanes = (
        _lane(0, 0, -1, 0.0, 100.0, succ=(2,)),
        _lane(1, 1, -1, 520.0, 0.0, y=W),
        _lane(2, -1, 0, 100.0, 120.0, succ=(3,), pred=(0,)),
        _lane(3, 2, -1, 120.0, 400.0, succ=(4,), pred=(2,)),
        _lane(4, -1, 1, 400.0, 420.0, succ=(5,), pred=(3,)),
        _lane(5, 3, -1, 420.0, 520.0, pred=(4,)),
    )
    box = np.array([[396.0, -1.75], [400.0, -1.75], [400.0, 1.75], [396.0, 1.75]])
    return RoadMap(
        town="LeaderboardTest",
        seed=0,
        bounds=(0.0, -10.0, 520.0, 10.0),
        lanes=lanes,
        junctions=(
            Junction(0, (110.0, 0.0), np.zeros((0, 2)), (2,), True),
            Junction(1, (410.0, 0.0), np.zeros((0, 2)), (4,), False),
        ),
        stop_lines=(
            StopLine(0, 0, 0, (100.0, -1.75), (100.0, 1.75)),
            StopLine(1, 3, 1, (400.0, -1.75), (400.0, 1.75)),
        ),
        traffic_lights=(TrafficLight(0, 0, 0, (0,), (0,), (102.0, -3.0, 5.0), np.pi),),
        stop_signs=(StopSign(0, 1, (3,), (400.0, -2.5, 0.0), np.pi, box),),
    )


_MAP: RoadMap | None = None


def road_map() -> RoadMap:
    """The (shared) hand-built map."""
    global _MAP
    if _MAP is None:
        _MAP = tiny_map()
    return _MAP


def build_log(spec: dict) -> EpisodeLog:
    """An ``EpisodeLog`` from a fixture dict."""
    rm = road_map()
    kp = np.asarray(spec["route"], dtype=np.float64)
    route = GlobalRoutePlanner(rm).plan(kp)
    header = EpisodeHeader(
        town=rm.town,
        route_id=str(spec.get("route_id", 0)),
        index=int(spec.get("index", 0)),
    )
    log = EpisodeLog(header, route, kp, n_lights=len(rm.traffic_lights))
    key = np.asarray(spec["keyframes"], dtype=np.float64)  # (K, 4)
    n = int(round(key[-1, 0] * 20)) + 1
    t = np.arange(n) / 20.0
    x = np.interp(t, key[:, 0], key[:, 1])
    y = np.interp(t, key[:, 0], key[:, 2])
    yaw = np.radians(np.interp(t, key[:, 0], key[:, 3]))
    pos = np.stack([x, y, np.zeros(n)], 1)
    vel = np.zeros((n, 3))
    vel[1:] = np.diff(pos, axis=0) * 20.0
    vel[0] = vel[1] if n > 1 else 0.0
    lights = np.full((n, len(rm.traffic_lights)), 2, dtype=np.int8)
    for a, b, state in spec.get("lights", []):
        lights[(t >= a) & (t < b), 0] = state
    contacts: dict[int, list] = {}
    for tc, cls, actor in spec.get("contacts", []):
        i = int(round(tc * 20))
        contacts.setdefault(i, []).append((1000 + len(contacts), cls, actor, pos[i]))
    for i in range(n):
        fwd = np.array([np.cos(yaw[i]), np.sin(yaw[i]), 0.0])
        log.append(
            t[i],
            pos[i],
            yaw[i],
            float(vel[i] @ fwd),
            vel[i],
            (0.0, 0.5, 0.0),
            lights[i],
            contacts.get(i),
            0.001,
        )
    return log.freeze()


def load_fixture(name: str) -> dict:
    """A fixture's JSON dict."""
    with open(FIXTURES / f"{name}.json", encoding="utf-8") as f:
        return json.load(f)


def fixture_names() -> list[str]:
    """All fixture stems."""
    return sorted(p.stem for p in FIXTURES.glob("*.json"))
