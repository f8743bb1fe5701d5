"""The expert passes a static lane closure (a taper of cones and a barrier) as one.

Tiny, lane 3 (straight east, two-way: lane 2 is its opposite lane, 3.5 m to the
left): an authored closure at s 65 m on lane 3, cones from the right edge across
the lane (s 59..63 m), a 3 m barrier across it (s 65 m) and cones along its left
edge (s 68, 71 m, 1.35 m left of the centre). Offsets r are to the left of lane
3's centre [m]; clearances are between the ego's box and the members' boxes.
"""

import json
import math

import numpy as np
import pytest

from policy.expert import ExpertConfig
from policy.expert import closure as C
from policy.expert.overtake import PASSING
from policy.expert.rollout import drive_route
from scenarios.authoring.loader import load_scenario
from scenarios.routes import planner
from scenarios.routes.planner import planner_for
from sim import car_constants as cc
from sim.traffic import TrafficConfig
from sim.traffic.geometry import box_corners, boxes_overlap
from sim.world import World

DT = 0.05
S_OBJ = 65.0  # [m] along lane 3
CONES = [(-6.0, -1.4), (-4.0, -0.55), (-2.0, 0.3), (3.0, 1.35), (6.0, 1.35)]


def _cone(k, x, y):
    return (
        f'<geom name="cone_{k}" class="cone" type="cylinder" size="0.18 0.35" '
        f'pos="{x} {y} 0.35"/>'
    )


BARRIER = (
    '<geom name="board" class="barrier" type="box" size="0.1 1.5 0.25" pos="0 0 0.85"/>'
)
# A barrier across both lanes of the road (7 m): nothing passable.
WALL = (
    '<geom name="wall" class="barrier" type="box" size="0.1 3.6 0.5" pos="0 1.75 0.5"/>'
)


def _scenario(tmp_path, name: str, body: str):
    lane = planner_for("Tiny").road_map.lanes[3]
    p = lane.position_at(S_OBJ)
    meta = {
        "name": name,
        "description": "expert closure test",
        "town": "Tiny",
        "placement": {
            "x": float(p[0]),
            "y": float(p[1]),
            "yaw": math.degrees(lane.heading_at(S_OBJ)),
        },
    }
    xml = (
        f'<mujoco model="{name}"><custom><text name="mjtown" '
        f"data='{json.dumps(meta)}'/></custom><worldbody>{body}</worldbody></mujoco>"
    )
    path = tmp_path / f"{name}.xml"
    path.write_text(xml, encoding="utf-8")
    return load_scenario(path)


def _touch(st, snap, rows, grow: float) -> bool:
    """The ego's box grown by ``grow`` on every side overlaps a box of ``rows``."""
    if not len(rows):
        return False
    n = len(rows)
    ego = box_corners(
        np.repeat(st.position[None, :2], n, 0),
        np.full(n, st.yaw),
        np.full(n, cc.LENGTH + 2 * grow),
        np.full(n, cc.WIDTH + 2 * grow),
    )
    he = snap.half_extent[rows]
    other = box_corners(snap.pos[rows, :2], snap.yaw[rows], 2 * he[:, 0], 2 * he[:, 1])
    return bool(boxes_overlap(ego, other).any())


def _gap(st, snap, rows) -> float:
    """Smallest distance from the ego's outline (32 points) to the boxes of ``rows``."""
    u = np.linspace(-0.5, 0.5, 9)[:-1]
    hl, hw = 0.5 * cc.LENGTH, 0.5 * cc.WIDTH
    loc = np.concatenate(
        [
            np.stack([2 * hl * u, np.full(8, hw)], 1),
            np.stack([np.full(8, hl), -2 * hw * u], 1),
            np.stack([-2 * hl * u, np.full(8, -hw)], 1),
            np.stack([np.full(8, -hl), 2 * hw * u], 1),
        ]
    )
    c, s = math.cos(st.yaw), math.sin(st.yaw)
    pts = st.position[:2] + loc @ np.array([[c, s], [-s, c]])
    d = C.box_distance(pts, snap.pos[rows], snap.yaw[rows], snap.half_extent[rows])
    return float(d.min())


def _drive(scn, oncoming_at=None, max_time=45.0):
    w = World(
        "Tiny",
        traffic=TrafficConfig(n_vehicles=2, n_pedestrians=1),
        mjcf_hooks=[scn.mjcf_hook],
    )
    rows = []
    try:
        lane = w.road_map.lanes[3]
        route = planner.GlobalRoutePlanner(w.road_map).plan(
            [lane.position_at(30.0), lane.position_at(120.0)]
        )
        v = w.traffic.vehicles

        def setup(world):
            v.park(0)
            v.park(1)
            world.traffic.pedestrians.park(0)
            scn.setup(world)

        def move(step, world):
            scn.step(world, world.time, world.ego.state())
            if oncoming_at is not None and step == int(oncoming_at / DT):
                v.place(1, 2, 0.0, speed=6.0)  # lane 2, westwards, towards the ego

        def log(step, agent, world):
            st = world.ego.state()
            s, r = lane.local_coordinates(st.position[:2])
            snap = agent.scene.snap
            mine = np.array(
                [k for k, a in enumerate(snap.ids) if a.startswith("authored/")]
            )
            d_npc, along = np.inf, np.nan
            if oncoming_at is not None and step >= int(oncoming_at / DT):
                rel = v.pos[1, :2] - st.position[:2]
                d_npc = float(np.hypot(*rel))
                along = rel[0] * math.cos(st.yaw) + rel[1] * math.sin(st.yaw)
            rows.append(
                (
                    step * DT,
                    float(s),
                    float(r),
                    st.speed,
                    agent.overtake.phase,
                    _touch(st, snap, mine, 0.3),
                    d_npc,
                    along,
                )
            )

        res = drive_route(
            w,
            route,
            setup=setup,
            callback=log,
            npc_actions=move,
            max_time=max_time,
            config=ExpertConfig(),
        )
    finally:
        w.close()
    return res, np.array(rows, dtype=np.float64)


@pytest.fixture(scope="module")
def taper(tmp_path_factory):
    body = "".join(_cone(k, x, y) for k, (x, y) in enumerate(CONES)) + BARRIER
    return _scenario(tmp_path_factory.mktemp("closure"), "closure", body)


def test_passes_a_closure_by_the_opposite_lane_and_returns(taper):
    res, a = _drive(taper)
    t, s, r, speed, phase, touch, _, _ = a.T
    assert res.completed and res.collisions == ()
    assert not touch.any()  # never within 0.3 m of a cone or the barrier
    k0 = int(np.argmax(phase == PASSING))
    assert k0 > 0 and (speed[:k0] < 1.0).sum() * DT >= 3.0 - 1e-9  # waited 3 s
    # Offset: the widest member reaches 1.53 m left, + half the ego + 0.8 m
    # = 3.23 m (the lane centres are 3.5 m apart); measured peak 4.07 m.
    assert 2.9 < r.max() < 4.4
    back = (s > S_OBJ + 25.0) & (s < 110.0)
    assert back.any() and np.abs(r[back]).max() < 0.7  # back in its lane
    assert s[-1] > 110.0 and res.sim_time < 40.0  # not blocked (180 s)


def test_waits_for_the_oncoming_gap_before_the_opposite_lane(taper):
    """An oncoming car on lane 2 (from its start, 6 m/s) while the ego waits:
    the ego pulls out only once every oncoming car is behind it or needs more
    than the manoeuvre at 4 m/s + 4 s to reach its return, and keeps more than
    2 m from the car."""
    res, a = _drive(taper, oncoming_at=6.0)
    t, s, r, speed, phase, touch, d_npc, along = a.T
    assert res.completed and res.collisions == ()
    assert not touch.any()
    k0 = int(np.argmax(phase == PASSING))
    gone = int(np.argmax(along < 0.0))  # the oncoming car passes the ego
    assert 0 < gone < k0  # it came while the ego waited; the ego let it by
    span = S_OBJ + 6.18 + 2.0 + 10.0 - s[k0]  # [m] ego to the end of the return
    assert along[k0] < 0.0 or along[k0] / 6.0 > span / 4.0 + 4.0
    out = r > 1.0  # the ego reaches into the opposite lane
    assert out.any() and d_npc[out].min() > 2.0
    back = (s > S_OBJ + 25.0) & (s < 110.0)
    assert np.abs(r[back]).max() < 0.7


def test_stops_where_the_closure_blocks_every_lane(tmp_path):
    scn = _scenario(tmp_path, "wall", WALL)
    res, a = _drive(scn, max_time=25.0)
    t, s, r, speed, phase, touch, _, _ = a.T
    assert res.collisions == ()
    assert not (phase == PASSING).any()
    gap = (S_OBJ - 0.1) - (s + 0.5 * cc.LENGTH)
    # Static obstacles count from 4 m beyond the range: it stops ~10 m back.
    assert abs(speed[-1]) < 0.1 and 6.0 < gap[-1] < 12.0 and gap.min() > 6.0


def test_closure_members_and_span(taper):
    """The taper, the barrier and the edge cones chain into one closure (gaps
    < 12 m); the members' span is the first cone's rear to the last one's front
    along the route [m]; with a 1 m chaining gap the first cone is alone."""
    w = World(
        "Tiny",
        traffic=TrafficConfig(n_vehicles=1, n_pedestrians=1),
        mjcf_hooks=[taper.mjcf_hook],
    )
    out = {}
    try:
        lane = w.road_map.lanes[3]
        route = planner.GlobalRoutePlanner(w.road_map).plan(
            [lane.position_at(30.0), lane.position_at(120.0)]
        )

        def setup(world):
            world.traffic.vehicles.park(0)
            world.traffic.pedestrians.park(0)
            taper.setup(world)

        def log(step, agent, world):
            if out:
                return
            snap = agent.scene.snap
            first = snap.ids.index("authored/closure/cone_0")
            rows, lo, hi = C.closure(agent, first, agent._pts, 1.75, 12.0)
            out["names"] = sorted(snap.ids[k].rsplit("/", 1)[1] for k in rows)
            out["span"] = (lo, hi)
            out["alone"] = len(C.closure(agent, first, agent._pts, 1.75, 1.0)[0])

        drive_route(w, route, setup=setup, callback=log, max_time=0.2)
    finally:
        w.close()
    names = ["board"] + [f"cone_{k}" for k in range(len(CONES))]
    assert out["names"] == names
    lo, hi = out["span"]
    assert lo == pytest.approx(S_OBJ - 30.0 - 6.0 - 0.18, abs=0.15)
    assert hi == pytest.approx(S_OBJ - 30.0 + 6.0 + 0.18, abs=0.15)
    assert out["alone"] == 1


def test_passes_the_broken_truck_by_the_left_lane_on_town05():
    """scenarios/examples/broken_truck.xml (Town05 lane 39, its left neighbour
    lane 38 runs the same way 3.5 m left): the expert passes the 8 m truck by
    the left lane, never within 0.2 m of it, more than 0.5 m from the pedestrian
    who stepped out in front of the truck, and returns to lane 39."""
    scn = load_scenario("scenarios/examples/broken_truck.xml")
    w = World(
        "Town05",
        traffic=TrafficConfig(n_vehicles=1, n_pedestrians=0),
        mjcf_hooks=[scn.mjcf_hook],
    )
    rows = []
    try:
        lane = w.road_map.lanes[39]
        route = planner.GlobalRoutePlanner(w.road_map).plan(
            [lane.position_at(5.0), lane.position_at(63.0)]
        )

        def setup(world):
            world.traffic.vehicles.park(0)
            scn.setup(world)

        def move(step, world):
            scn.step(world, world.time, world.ego.state())

        def log(step, agent, world):
            st = world.ego.state()
            s, r = lane.local_coordinates(st.position[:2])
            snap = agent.scene.snap
            truck = np.array([snap.ids.index("authored/broken_truck/truck")])
            walker = snap.ids.index("authored/broken_truck/walker")
            d_walker = _gap(st, snap, np.array([walker]))
            side = agent.overtake.side
            rows.append((float(s), float(r), _gap(st, snap, truck), d_walker, side))

        res = drive_route(
            w, route, setup=setup, callback=log, npc_actions=move, max_time=40.0
        )
    finally:
        w.close()
    s = np.array([x[0] for x in rows])
    r = np.array([x[1] for x in rows])
    assert res.completed and res.collisions == ()
    # The ego's outline never within 0.2 m of the truck (measured 1.00 m: it
    # pulls out from ~10 m behind it).
    assert min(x[2] for x in rows) > 0.2
    assert {x[4] for x in rows} - {""} == {"left"}
    # Offset 1.25 (truck half width) + 0.9 + 0.8 = 2.95 m; measured peak 3.72.
    assert 2.6 < r.max() < 4.4
    # The ego's outline keeps 0.5 m from the pedestrian's box (measured 0.86 m).
    assert min(x[3] for x in rows) > 0.5
    assert s[-1] > 55.0 and abs(r[-1]) < 1.0
