"""The expert passes a stopped car: by the opposite lane (Tiny's two-way lane 3,
waiting for an oncoming car first) and by the neighbour lane (Town05's lanes
159/158), with and without steering noise, never touching anything."""

import math

import numpy as np
import pytest

from policy.expert import ExpertConfig
from policy.expert.overtake import PASSING
from policy.expert.rollout import drive_route
from scenarios.routes import planner
from sim import car_constants as cc
from sim.traffic import TrafficConfig
from sim.traffic.geometry import box_corners, boxes_overlap
from sim.world import World

DT = 0.05
HOLD = {"npc_0": np.array([-8.0])}  # the blocker stays at rest


@pytest.fixture(scope="module")
def tiny():
    w = World("Tiny", traffic=TrafficConfig(n_vehicles=2, n_pedestrians=1))
    yield w
    w.close()


def _min_clearance(w, v, i):
    """Does the ego's box (grown by 0.3 m) touch vehicle ``i``'s box?"""
    st = w.ego.state()
    ego = box_corners(
        st.position[None, :2],
        np.array([st.yaw]),
        np.array([cc.LENGTH + 0.6]),
        np.array([cc.WIDTH + 0.6]),
    )
    other = box_corners(
        v.pos[i : i + 1, :2], v.yaw[i : i + 1], v.length[i : i + 1], v.width[i : i + 1]
    )
    return bool(boxes_overlap(ego, other)[0])


def _drive_tiny(w, oncoming_at=None, config=None, seed=0):
    rm = w.road_map
    lane = rm.lanes[3]
    route = planner.GlobalRoutePlanner(rm).plan(
        [lane.position_at(30.0), lane.position_at(120.0)]
    )
    v = w.traffic.vehicles
    rows = []

    def setup(w):
        w.traffic.pedestrians.park(0)
        v.park(1)
        v.place(0, 3, 80.0)

    def actions(step, w):
        if oncoming_at is not None and step == int(oncoming_at / DT):
            v.place(1, 2, 0.0, speed=6.0)  # lane 2: lane 3's opposite, westwards
        return HOLD

    def log(step, agent, w):
        st = w.ego.state()
        s, r = lane.local_coordinates(st.position[:2])
        rel = v.pos[1, :2] - st.position[:2]
        along = rel[0] * math.cos(st.yaw) + rel[1] * math.sin(st.yaw)
        rows.append(
            (
                step * DT,
                float(s),
                float(r),
                st.speed,
                agent.overtake.phase,
                along if v.active[1] else np.nan,
                _min_clearance(w, v, 0) or (v.active[1] and _min_clearance(w, v, 1)),
            )
        )

    res = drive_route(
        w,
        route,
        seed=seed,
        setup=setup,
        callback=log,
        npc_actions=actions,
        max_time=60.0,
        config=config,
    )
    return res, np.array(rows, dtype=np.float64)


def test_passes_a_stopped_car_by_the_opposite_lane(tiny):
    res, a = _drive_tiny(tiny)
    t, s, r, speed, phase, _, touch = a.T
    assert res.completed and res.collisions == ()
    assert not touch.any()  # never within 0.3 m of the stopped car
    k0 = int(np.argmax(phase == PASSING))
    stood = (speed[:k0] < 1.0) & (s[:k0] > 60.0)
    assert stood.sum() * DT >= 3.0 - 1e-9  # waited 3 s behind it first
    assert 3.0 < r.max() < 4.8  # in the opposite lane (3.5 m left)
    assert abs(r[-1]) < 1.0 and s[-1] > 110.0  # back in its lane, past it
    assert res.sim_time < 30.0  # not blocked (180 s)


def test_waits_for_an_oncoming_car_before_the_opposite_lane(tiny):
    """An oncoming car placed 60 m ahead when the ego is about to pull out: the
    manoeuvre starts only once the oncoming car has gone by."""
    res, a = _drive_tiny(tiny, oncoming_at=11.5)
    t, s, r, speed, phase, along, touch = a.T
    assert res.completed and res.collisions == ()
    assert not touch.any()
    k0 = int(np.argmax(phase == PASSING))
    assert t[k0] > 13.0  # it would have gone at ~12 s without the oncoming car
    assert along[k0] < 0.0  # the oncoming car is behind the ego by then
    assert (r[: int(12.0 / DT)] < 0.5).all()


def test_passing_survives_steering_noise(tiny):
    """Steering noise of 0.1 (ten times TF's): passes without contact, twice alike."""
    cfg = ExpertConfig(steer_noise=0.1, seed=3)
    res, a = _drive_tiny(tiny, config=cfg)
    assert res.completed and res.collisions == ()
    assert not a[:, 6].any()
    res2, a2 = _drive_tiny(tiny, config=cfg)
    assert np.array_equal(a[:, :4], a2[:, :4])  # deterministic


def test_passes_by_the_neighbour_lane_on_town05():
    with World("Town05", traffic=TrafficConfig(n_vehicles=1, n_pedestrians=0)) as w:
        rm = w.road_map
        lane = rm.lanes[159]
        assert lane.left == 158
        route = planner.GlobalRoutePlanner(rm).plan(
            [lane.position_at(60.0), lane.position_at(260.0)]
        )
        v = w.traffic.vehicles
        rows = []

        def log(step, agent, w):
            st = w.ego.state()
            s, r = lane.local_coordinates(st.position[:2])
            rows.append(
                (float(s), float(r), agent.overtake.side, _min_clearance(w, v, 0))
            )

        res = drive_route(
            w,
            route,
            setup=lambda w: v.place(0, 159, 150.0),
            callback=log,
            npc_actions=HOLD,
            max_time=60.0,
        )
        s = np.array([x[0] for x in rows])
        r = np.array([x[1] for x in rows])
        sides = {x[2] for x in rows} - {""}
        assert res.completed and res.collisions == ()
        assert not any(x[3] for x in rows)
        assert sides == {"left"}
        width = float(v.graph.width[159])
        assert width - 0.5 < r.max() < width + 1.3  # in lane 158 beside it
        assert abs(r[-1]) < 1.0 and s[-1] > 250.0


def test_passes_a_slow_leader_by_the_neighbour_lane_on_town05():
    """A leader at 3 m/s (the expert cruises at 7) with a faster car (12.5 m/s)
    beside it, as Scenario5: after following it 5 s the expert passes it by
    the left lane behind the faster car, holding the offset until it is by."""
    with World("Town05", traffic=TrafficConfig(n_vehicles=2, n_pedestrians=0)) as w:
        rm = w.road_map
        lane = rm.lanes[159]
        route = planner.GlobalRoutePlanner(rm).plan(
            [lane.position_at(60.0), lane.position_at(420.0)]
        )
        v = w.traffic.vehicles
        rows = []

        def setup(w):
            v.place(0, 159, 110.0, speed=3.0)
            v.place(1, 158, 111.0, speed=12.5)

        def log(step, agent, w):
            st = w.ego.state()
            s, r = lane.local_coordinates(st.position[:2])
            touch = _min_clearance(w, v, 0) or _min_clearance(w, v, 1)
            rows.append((float(s), float(r), agent.overtake.side, touch, v.s[0]))

        keep = {"npc_0": np.array([0.0]), "npc_1": np.array([0.0])}
        res = drive_route(
            w, route, setup=setup, callback=log, npc_actions=keep, max_time=80.0
        )
        s = np.array([x[0] for x in rows])
        r = np.array([x[1] for x in rows])
        side = np.array([x[2] for x in rows])
        assert res.completed and res.collisions == ()
        assert not any(x[3] for x in rows)
        assert set(side) - {""} == {"left"}
        k0 = int(np.argmax(side == "left"))
        assert k0 * DT > 5.0  # followed it first
        k1 = len(side) - int(np.argmax(side[::-1] == "left"))
        assert s[k1 - 1] > rows[k1 - 1][4] + 4.0  # back in lane ahead of it
        assert r.max() > 3.0 and abs(r[-1]) < 1.0
