"""The expert in Tiny: speeds, lateral error, stops for cars, walkers, lights, signs.

Tiny's geometry used here: lane 3 runs straight east from s ~ 30 m to its stop sign
box (s 123-127 m); lane 1 runs west into the signalised junction 0 (light 0, stop
line at its end); lane 0 runs east into junction 1 (stop sign 1).
"""

import math

import numpy as np
import pytest

from leaderboard.agents import AutonomousAgent, load_agent
from policy.expert import ExpertAgent, ExpertConfig
from policy.expert.hazards import geometry as H
from policy.expert.overtake import OvertakeConfig
from policy.expert.rollout import drive_route
from scenarios.routes import planner, suites
from sim import car_constants as cc
from sim.traffic import LightState, TrafficConfig
from sim.world import World

HALF_L = 0.5 * cc.LENGTH
# Waiting and creeping behind a stopped car where passing it is not an option
# (passing: tests/policy/test_expert_overtake.py).
NO_PASSING = ExpertConfig(overtake=OvertakeConfig(enabled=False))


@pytest.fixture(scope="module")
def world():
    """Tiny with one NPC and one pedestrian (parked or placed by each test)."""
    w = World("Tiny", traffic=TrafficConfig(n_vehicles=1, n_pedestrians=1))
    yield w
    w.close()


@pytest.fixture(scope="module")
def grp(world):
    return planner.GlobalRoutePlanner(world.road_map)


def _park_all(w):
    w.traffic.vehicles.park(0)
    w.traffic.pedestrians.park(0)


def _lane_s(w, lane_id):
    ln = w.road_map.lanes[lane_id]
    s, r = ln.local_coordinates(w.ego.state().position[:2])
    return float(s), float(r)


def test_builtin_and_interface():
    cls = load_agent("expert")
    assert cls is ExpertAgent and issubclass(cls, AutonomousAgent)
    agent = cls()
    assert agent.track == "privileged" and agent.privileged is True
    assert agent.sensors() == []


def test_straight_route_speed_and_lateral_error(world, grp):
    lane = world.road_map.lanes[3]
    route = grp.plan([lane.position_at(30.0), lane.position_at(100.0)])
    rows = []

    def log(step, agent, w):
        s, r = _lane_s(w, 3)
        rows.append((s, r, w.ego.state().speed))

    res = drive_route(world, route, setup=_park_all, callback=log)
    a = np.array(rows)
    cruise = (a[:, 0] > 55.0) & (a[:, 0] < 95.0)  # after the run-up
    assert res.completed and res.collisions == ()
    assert np.abs(a[cruise, 1]).max() < 0.5
    assert np.abs(a[cruise, 2] - 7.0).max() < 0.3


def test_slows_to_turn_speed_in_the_curve(world, grp):
    """Lane 9 (junction 0 to junction 2) has bends: the expert takes them at ~4 m/s."""
    lane = world.road_map.lanes[9]
    route = grp.plan([lane.position_at(5.0), lane.position_at(185.0)])
    rows = []
    heading = lane.heading_at(lane.s[:-1])
    curv = np.abs(np.diff(np.unwrap(heading))) / np.diff(lane.s[:-1]).clip(1e-6)
    assert curv.max() > 0.05  # the lane has a bend

    def log(step, agent, w):
        s, r = _lane_s(w, 9)
        k = int(np.clip(np.searchsorted(lane.s, s) - 1, 0, len(curv) - 1))
        rows.append((s, w.ego.state().speed, curv[k], agent.target_speed, r))

    res = drive_route(world, route, setup=_park_all, callback=log)
    a = np.array(rows)
    assert res.completed and res.collisions == ()
    bend = a[:, 2] > 0.05
    assert bend.any()
    # braking starts as the bend comes into the near target: ~4 m/s through it
    assert np.median(a[bend, 1]) == pytest.approx(4.0, abs=0.1)
    assert a[bend, 1].mean() == pytest.approx(4.0, abs=0.3) and a[bend, 1].max() < 6.5
    assert np.abs(a[bend, 4]).max() < 1.0
    straight = (a[:, 2] < 1e-3) & (a[:, 3] == 7.0)
    assert a[straight, 1].max() == pytest.approx(7.0, abs=0.3)


def test_stops_behind_a_stopped_car(world, grp):
    lane = world.road_map.lanes[3]
    route = grp.plan([lane.position_at(30.0), lane.position_at(100.0)])
    v = world.traffic.vehicles
    rows, ids = [], []

    def setup(w):
        w.traffic.pedestrians.park(0)
        v.place(0, 3, 80.0)

    def log(step, agent, w):
        rows.append((_lane_s(w, 3)[0], w.ego.state().speed, agent.is_vehicle_present))
        ids.append(agent.hazard_ids[0])

    res = drive_route(
        world,
        route,
        setup=setup,
        callback=log,
        npc_actions={"npc_0": np.array([-8.0])},  # hold it at rest
        max_time=18.0,  # stopped before the 20 s creep fallback
        config=NO_PASSING,
    )
    a = np.array(rows)
    gap = (80.0 - 0.5 * v.length[0]) - (a[:, 0] + HALF_L)
    assert v.speed[0] == 0.0 and res.collisions == ()
    assert abs(a[-1, 1]) < 0.1 and 2.0 < gap[-1] < 8.0
    assert gap.min() > 2.0 and a[-40:, 2].all()
    assert ids[-1] == "traffic/vehicle/0"  # the snapshot's row of the NPC


def test_creeps_when_blocked_for_long_but_never_touches(world, grp):
    lane = world.road_map.lanes[3]
    route = grp.plan([lane.position_at(30.0), lane.position_at(100.0)])
    v = world.traffic.vehicles
    rows = []

    def log(step, agent, w):
        rows.append((_lane_s(w, 3)[0], agent.creeping))

    res = drive_route(
        world,
        route,
        setup=lambda w: (w.traffic.pedestrians.park(0), v.place(0, 3, 80.0)),
        callback=log,
        npc_actions={"npc_0": np.array([-8.0])},
        max_time=40.0,
        config=NO_PASSING,
    )
    a = np.array(rows)
    gap = (80.0 - 0.5 * v.length[0]) - (a[:, 0] + HALF_L)
    assert res.collisions == ()
    assert a[:, 1].any()  # crept after 20 s
    assert 0.3 < gap[-1] < 2.0  # up to the 2 m safety box, not into the car


def test_stops_for_a_pedestrian_standing_on_the_path(world, grp):
    lane = world.road_map.lanes[3]
    route = grp.plan([lane.position_at(30.0), lane.position_at(100.0)])
    spot = lane.position_at(65.0)
    rows = []

    def setup(w):
        w.traffic.vehicles.park(0)
        p = w.traffic.pedestrians
        p.pos[0, :2] = spot[:2]
        p.free[0], p.walkway[0], p.vel[0] = True, -1, 0.0

    def log(step, agent, w):
        rows.append((_lane_s(w, 3)[0], w.ego.state().speed, agent.hazard_walker))

    res = drive_route(
        world,
        route,
        setup=setup,
        callback=log,
        npc_actions={"ped_0": np.array([0.0, 0.0])},
        max_time=15.0,
    )
    a = np.array(rows)
    gap = (65.0 - 0.3) - (a[:, 0] + HALF_L)
    assert res.collisions == () and gap.min() > 2.0
    assert abs(a[-1, 1]) < 0.1 and a[-1, 2] == world.actors().index("traffic/walker/0")
    assert np.hypot(*(world.traffic.pedestrians.pos[0, :2] - spot[:2])) < 0.01


def test_walker_segments_tf_rule():
    """Crossing walker 5 m ahead: hit; walking alongside or standing: no hit (TF)."""
    ego = np.array([0.0, 0.0])
    pos = np.array([[5.0, 2.0], [5.0, 2.0], [5.0, 0.0], [15.0, 2.0]])
    yaw = np.array([-math.pi / 2, 0.0, 0.0, -math.pi / 2])
    spd = np.array([1.2, 1.2, 0.0, 1.2])
    hit = H.walker_segments(ego, 0.0, pos, yaw, spd)
    assert hit.tolist() == [True, False, False, False]


def test_vehicle_cone_tf_angles():
    ego = np.array([0.0, 0.0])
    pos = np.array([[8.0, 0.0], [8.0, 3.0], [8.0, 5.0], [8.0, 1.0], [12.0, 0.0]])
    yaw = np.array([0.0, 0.0, 0.0, math.pi, 0.0])
    # 0: ahead; 1: 20.6 deg, same heading: hit; 2: 32 deg: no; 3: oncoming 7 deg: hit
    # (TF brakes for it); 4: beyond s1 = 10 m
    hit = H.vehicle_cone(ego, 0.0, 10.0, pos, yaw)
    assert hit.tolist() == [True, True, False, True, False]


def test_boxes_overlap_and_quads():
    hit = H.boxes_overlap(
        np.array([0.0, 0.0]),
        0.0,
        1.0,
        1.0,
        np.array([[2.4, 0.0], [2.6, 0.0], [2.2, 2.2]]),
        np.array([0.0, 0.0, math.pi / 4]),
        np.array([1.5, 1.5, 1.0]),
        np.array([0.5, 0.5, 0.2]),
    )
    assert hit.tolist() == [True, False, False]
    quad = np.array([[[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]]])
    pts = np.array([[1.0, 1.0], [4.5, 1.0], [3.9, 2.9]])
    assert H.points_in_quads(pts, quad)[0].tolist() == [True, False, True]
    assert H.points_in_quads(pts, quad[:, ::-1])[0].tolist() == [True, False, True]


def _stop_line(w, light_id):
    rm = w.road_map
    sl = rm.stop_lines[rm.traffic_lights[light_id].stop_lines[0]]
    mid = 0.5 * (np.asarray(sl.start) + np.asarray(sl.end))
    lane = rm.lanes[sl.lane_id]
    h = lane.heading_at(lane.length)
    return mid, np.array([math.cos(h), math.sin(h)])


def test_red_light_stop_before_the_line_then_go_on_green(world, grp):
    lane = world.road_map.lanes[1]  # west into junction 0, light 0
    assert world.traffic.signals.light_for_lane(1) == 0
    out = world.road_map.lanes[9]
    route = grp.plan([lane.position_at(20.0), out.position_at(20.0)])
    mid, n = _stop_line(world, 0)
    rows = []
    state = {"green_at": None}

    def setup(w):
        _park_all(w)
        w.traffic.signals.override(0, LightState.RED)

    def log(step, agent, w):
        st = w.ego.state()
        front = st.position[:2] + HALF_L * np.array(
            [math.cos(st.yaw), math.sin(st.yaw)]
        )
        d = float((mid - front) @ n)  # > 0: front before the line
        rows.append((w.time, d, st.speed, agent.is_red_light_present))
        if state["green_at"] is None and w.time > 3 and abs(st.speed) < 0.01:
            if all(abs(r[2]) < 0.1 for r in rows[-40:]):
                state["green_at"] = w.time
                w.traffic.signals.override(0, LightState.GREEN)

    res = drive_route(world, route, setup=setup, callback=log)
    a = np.array(rows)
    t_green = state["green_at"]
    assert t_green is not None
    red = a[:, 0] < t_green
    assert a[red, 1].min() > 0.0  # the front never passed the line on red
    stopped = red & (np.abs(a[:, 2]) < 0.1) & (a[:, 0] > 3.0)
    assert 0.0 < a[stopped, 1].min() < 6.0 and a[stopped, 3].all()
    assert res.completed and res.red_lights == () and res.collisions == ()
    world.traffic.signals.override(0, None)


def test_yellow_is_obeyed_far_from_the_line(world, grp):
    lane = world.road_map.lanes[1]
    route = grp.plan(
        [lane.position_at(20.0), world.road_map.lanes[9].position_at(20.0)]
    )
    mid, n = _stop_line(world, 0)
    rows = []

    def setup(w):
        _park_all(w)
        w.traffic.signals.override(0, LightState.YELLOW)

    def log(step, agent, w):
        st = w.ego.state()
        front = st.position[:2] + HALF_L * np.array(
            [math.cos(st.yaw), math.sin(st.yaw)]
        )
        rows.append((float((mid - front) @ n), st.speed))

    drive_route(world, route, setup=setup, callback=log, max_time=15.0)
    a = np.array(rows)
    assert a[:, 0].min() > 0.0 and abs(a[-1, 1]) < 0.1
    world.traffic.signals.override(0, None)


def test_full_stop_at_a_stop_sign_then_go(world, grp):
    rm = world.road_map
    sign = rm.stop_signs[1]
    assert sign.lanes == (0,)
    route = grp.plan([rm.lanes[0].position_at(20.0), rm.lanes[4].position_at(20.0)])
    quad = np.asarray(sign.trigger)[None]
    rows = []

    def log(step, agent, w):
        st = w.ego.state()
        front = st.position[:2] + HALF_L * np.array(
            [math.cos(st.yaw), math.sin(st.yaw)]
        )
        inside = H.points_in_quads(np.stack([st.position[:2], front]), quad)[0].any()
        rows.append((st.speed, inside, agent.is_stop_sign_present, w.time))

    res = drive_route(world, route, setup=_park_all, callback=log)
    a = np.array(rows)
    in_box = a[:, 1].astype(bool)
    assert in_box.any() and a[in_box, 0].min() < 0.1  # full stop in the box
    assert a[:, 2].any()
    assert res.completed and res.collisions == ()


def test_route_recovers_after_a_push(world, grp):
    """Teleported 3 m sideways and 5 deg off: back within 0.5 m in 30 m."""
    from sim.types import Pose2D

    lane = world.road_map.lanes[3]
    route = grp.plan([lane.position_at(30.0), lane.position_at(110.0)])
    rows = []

    def log(step, agent, w):
        if step == 60:
            st = w.ego.state()
            h = lane.heading_at(_lane_s(w, 3)[0])
            p = st.position[:2] + 3.0 * np.array([-math.sin(h), math.cos(h)])
            w.ego.set_pose(Pose2D(p[0], p[1], st.yaw + 0.09, float(st.position[2])))
        rows.append(_lane_s(w, 3))

    res = drive_route(world, route, setup=_park_all, callback=log)
    a = np.array(rows)
    assert a[61:, 1].max() > 2.0  # it was pushed
    after = a[:, 0] > a[61, 0] + 30.0
    assert after.any() and np.abs(a[after, 1]).max() < 0.5
    assert res.completed


@pytest.fixture(scope="module")
def traffic_world():
    w = World("Tiny", traffic=TrafficConfig())
    yield w
    w.close()


@pytest.mark.parametrize("seed", [0, 1])
def test_smoke_suite_with_traffic(traffic_world, seed):
    suite = suites.load("smoke")
    for route in suite.routes:
        dense = planner.plan_route(route)
        res = drive_route(traffic_world, dense, seed=seed)
        assert res.completed, (route.id, res)
        assert res.collisions == () and res.red_lights == ()
        assert res.sim_time < res.timeout


def test_flags_and_measurements_keys(world, grp):
    lane = world.road_map.lanes[3]
    route = grp.plan([lane.position_at(30.0), lane.position_at(60.0)])
    agent = ExpertAgent(config=ExpertConfig())
    drive_route(world, route, agent=agent, setup=_park_all, max_time=1.0)
    m = agent.measurements()
    for key in (
        "x_command",
        "y_command",
        "command",
        "target_speed",
        "is_vehicle_present",
        "is_pedestrian_present",
        "is_red_light_present",
        "is_stop_sign_present",
        "should_brake",
    ):
        assert key in m
    assert m["command"] == 4 and m["should_brake"] == 0
    assert np.allclose([m["x_command"], m["y_command"]], route.points[-1, :2])


def test_smooth_lane_changes_spreads_the_jump():
    from policy.expert.planner import smooth_lane_changes

    x = np.arange(40.0)
    pts = np.stack([x, np.where(x >= 20, 3.5, 0.0)], axis=1)
    opts = np.full(40, 4)
    opts[19:21] = 5  # CHANGELANELEFT on both sides of the jump
    out = smooth_lane_changes(pts, opts, 12.0)
    assert out[7, 1] == 0.0 and out[8, 1] == pytest.approx(3.5 / 12)
    assert out[19, 1] == pytest.approx(3.5) and out[20:, 1] == pytest.approx(3.5)
    assert np.allclose(out[:, 0], x)  # only sideways
    assert np.array_equal(smooth_lane_changes(pts, opts, 0.0), pts)


def test_empty_town_without_traffic():
    w = World("Tiny")
    try:
        route = planner.plan_route(suites.load("smoke").routes[0])
        res = drive_route(w, route)
        assert res.completed and res.collisions == ()
    finally:
        w.close()


def test_does_not_yield_to_its_own_junction_claim(world, grp):
    """Into unsignalised junction 2 from lane 7 (connector 30), an empty town.

    Once about to enter, the ego holds connectors 30 and 31 for the NPCs'
    grants (owner -1 in ``rules.claims``); the expert must not stop for them
    (its junction rule skips the ego's own claims; siblings of its connector
    do not conflict with it either).
    """
    g = world.traffic.vehicles.graph
    lane = world.road_map.lanes[7]
    out = world.road_map.lanes[int(g.succ[30, 0])]
    route = grp.plan([lane.position_at(lane.length - 45.0), out.position_at(15.0)])
    rows = []

    def log(step, agent, w):
        s, _ = _lane_s(w, 7)
        held = 30 in w.traffic.vehicles.ego_connectors.tolist()
        rows.append((lane.length - s - HALF_L, w.ego.state().speed, held))

    res = drive_route(world, route, setup=_park_all, callback=log)
    a = np.array(rows)
    near = (a[:, 0] > 0.5) & (a[:, 0] < 10.0)  # front 0.5-10 m before the line
    assert res.completed and res.collisions == ()
    assert a[near, 2].any()  # its claim was there
    assert a[near, 1].min() > 3.0  # and it drove on at turn speed
