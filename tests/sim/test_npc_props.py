"""NPC vehicles and an authored static prop in their lane, through ``World``.

The prop is a 4.5 x 2 m box (a broken-down van) authored in MJCF and attached with
the scenario loader; ``World`` hands the snapshot's static props to the traffic
(``Traffic.set_static_obstacles``). With no neighbour lane (Tiny) or the
neighbour lane occupied (Town05) an NPC stops behind it; with the neighbour lane
free it passes by that lane. In numbers: the stop gap, the speed, the lateral
offset while passing, and no overlap with the box at any step.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim.traffic import TrafficConfig
from sim.traffic.geometry import box_corners, boxes_overlap
from sim.types import Control, Pose2D
from sim.world import World

HALF = (2.25, 1.0)  # the box's half length and half width [m]
V = 8.0  # [m/s]

SCENARIO = """\
<mujoco model="broken_van">
  <custom>
    <text name="mjtown" data='{{
      "name": "broken_van", "description": "A van broken down in its lane.",
      "town": "{town}", "placement": {{"x": {x:.4f}, "y": {y:.4f}, "yaw": {yaw:.4f}}}
    }}'/>
  </custom>
  <worldbody>
    <geom name="van" class="static" type="box" size="2.25 1.0 0.9" pos="0 0 0.9"/>
  </worldbody>
</mujoco>
"""


def _lane_pose(graph, lane: int, s: float) -> tuple[np.ndarray, float]:
    p = graph.xyz(np.array([lane, lane]), np.array([s, s + 1.0]))
    return p[0], math.atan2(p[1, 1] - p[0, 1], p[1, 0] - p[0, 0])


def _world(tmp_path, town: str, lane: int, s_box: float, n_vehicles: int):
    """``town`` with the van on ``lane`` at ``s_box`` [m]; the ego parked far away."""
    from scenarios.authoring.loader import load_scenario
    from sim.traffic.lanegraph import LaneGraph
    from worlds import catalog

    rm = catalog.load_roadmap(town)
    c, yaw = _lane_pose(LaneGraph(rm), lane, s_box)
    path = tmp_path / f"van_{town}.xml"
    path.write_text(
        SCENARIO.format(town=town, x=c[0], y=c[1], yaw=math.degrees(yaw)),
        encoding="utf-8",
    )
    scn = load_scenario(path)
    w = World(
        town,
        traffic=TrafficConfig(n_vehicles=n_vehicles, n_pedestrians=0),
        mjcf_hooks=[scn.mjcf_hook],
    )
    far = max(rm.spawn_points, key=lambda p: math.hypot(p.x - c[0], p.y - c[1]))
    w.reset(seed=0, spawn=Pose2D(far.x, far.y, far.yaw, far.z))
    scn.setup(w)
    return w, c, yaw


def _place(w, i: int, lane: int, s: float, speed: float = V) -> None:
    v = w.traffic.vehicles
    v.place(i, lane, s, speed=speed)
    v.lc.allowed[i] = True  # as traffic's own (place() makes it scenario-driven)
    v.factor[i] = speed / v.v0_lane[lane]
    v._refresh_v0()


def _drive(w, seconds: float, box, driven=()) -> dict:
    """Step the world; per step NPC 0's lane, s, speed, lane offset and overlaps."""
    v = w.traffic.vehicles
    out = dict(lane=[], s=[], speed=[], offset=[], overlaps=0)
    act = {v.names[i]: np.array([0.0]) for i in driven} or None
    for _ in range(int(round(seconds / w.config.control_dt))):
        w.advance([Control(brake=1.0)], act)
        out["lane"].append(int(v.lane[0]))
        out["s"].append(float(v.s[0]))
        out["speed"].append(float(v.speed[0]))
        out["offset"].append(float(v.lane_offset[0]))
        a = box_corners(v.pos[:, :2], v.yaw, v.length, v.width)[v.active]
        out["overlaps"] += int(boxes_overlap(a, np.repeat(box, len(a), 0)).sum())
    return {k: np.array(x) if isinstance(x, list) else x for k, x in out.items()}


def _box(c, yaw) -> np.ndarray:
    return box_corners(
        np.asarray(c)[None, :2],
        np.array([yaw]),
        np.array([2 * HALF[0]]),
        np.array([2 * HALF[1]]),
    )


def _check_snapshot(w, c) -> None:
    snap = w.actors()
    k = snap.index("authored/broken_van/van")
    assert not snap.moving[k]
    np.testing.assert_allclose(snap.half_extent[k], HALF, atol=1e-6)
    np.testing.assert_allclose(snap.pos[k, :2], c[:2], atol=1e-3)
    assert w.traffic.vehicles._static_hits is not None  # wired to the NPCs


STOP = 0.05  # "stopped" below this speed [m/s]


def _stop_gap(r, s_box: float, half_len: float) -> tuple[int, float]:
    """First step NPC 0 stands still, and its front's gap to the box's rear [m]."""
    stopped = r["speed"] < STOP
    assert stopped.any()
    k = int(np.argmax(stopped))
    return k, s_box - HALF[0] - (r["s"][k] + half_len)


def test_npc_stops_behind_a_prop_with_no_neighbour_lane(tmp_path):
    """Tiny's lane 0 (74.5 m, one lane): an NPC at 8 m/s stops 1-4 m behind the
    van at s = 50 m and stays there, 0 m/s, never overlapping it."""
    lane, s_box = 0, 50.0
    w, c, yaw = _world(tmp_path, "Tiny", lane, s_box, n_vehicles=1)
    try:
        _check_snapshot(w, c)
        v = w.traffic.vehicles
        assert v.graph.left[lane] < 0 and v.graph.right[lane] < 0
        _place(w, 0, lane, 10.0)
        r = _drive(w, 20.0, _box(c, yaw))
        k, gap = _stop_gap(r, s_box, 0.5 * float(v.length[0]))
        print(f"Tiny: stopped {gap:.2f} m behind the van after {k * 0.05:.2f} s")
        assert r["overlaps"] == 0
        assert 1.0 <= gap <= 4.0
        assert (r["lane"] == lane).all() and (r["speed"][k:] < STOP).all()
        assert r["s"][-1] - r["s"][k] < 0.1
    finally:
        w.close()


LANE, LEFT = 159, 158  # Town05: a 485 m lane and its left neighbour


@pytest.fixture(scope="module")
def town05_van(tmp_path_factory):
    s_box = 180.0
    w, c, yaw = _world(tmp_path_factory.mktemp("van"), "Town05", LANE, s_box, 2)
    yield w, c, yaw, s_box
    w.close()


def test_npc_passes_a_prop_by_the_free_neighbour_lane(town05_van):
    """Town05 lane 159, the left lane free: the NPC signals, moves over (lateral
    offset up to a lane width, towards 0 on the new lane), passes the van without
    stopping (> 4 m/s) and never overlaps it."""
    w, c, yaw, s_box = town05_van
    _check_snapshot(w, c)
    v = w.traffic.vehicles
    v.park(1)
    _place(w, 0, LANE, 100.0)
    r = _drive(w, 14.0, _box(c, yaw))
    width = float(v.graph.width[LANE])
    print(
        f"Town05 free: min speed {r['speed'].min():.2f} m/s, "
        f"offset {r['offset'].min():.2f} m"
    )
    assert r["overlaps"] == 0
    assert r["lane"][-1] == LEFT and r["s"][-1] > s_box + HALF[0] + 5.0
    assert r["speed"].min() > 4.0
    assert r["offset"].min() == pytest.approx(-width, abs=0.1)  # right of LEFT
    assert r["offset"][-1] == 0.0


def test_npc_waits_behind_a_prop_while_the_neighbour_lane_is_taken(town05_van):
    """The same van with a car standing beside it on the left lane: the NPC stops
    1-4 m behind the van on its own lane and waits there (< 0.05 m/s, less than
    0.1 m of creep in 15 s); once the car drives off, it pulls out and passes.
    No overlap with the van at any step."""
    w, c, yaw, s_box = town05_van
    v, g = w.traffic.vehicles, w.traffic.vehicles.graph
    _place(w, 0, LANE, 100.0)
    _place(w, 1, LEFT, s_box * float(g.length[LEFT] / g.length[LANE]), speed=0.0)
    r = _drive(w, 35.0, _box(c, yaw), driven=(1,))  # the car held at 0 m/s
    k, gap = _stop_gap(r, s_box, 0.5 * float(v.length[0]))
    print(f"Town05 taken: stopped {gap:.2f} m behind the van after {k * 0.05:.2f} s")
    assert r["overlaps"] == 0
    assert k * w.config.control_dt < 20.0
    assert (r["lane"] == LANE).all() and 1.0 <= gap <= 4.0
    assert (r["speed"][k:] < STOP).all() and r["s"][-1] - r["s"][k] < 0.1
    w.traffic.vehicles.factor[1] = 1.0
    go = {v.names[1]: np.array([2.0])}  # the car drives off at 2 m/s^2
    for _ in range(int(round(4.0 / w.config.control_dt))):
        w.advance([Control(brake=1.0)], go)
    r = _drive(w, 20.0, _box(c, yaw))
    assert r["overlaps"] == 0
    assert r["lane"][-1] == LEFT and r["s"][-1] > s_box + HALF[0]
