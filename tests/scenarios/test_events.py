"""Adversarial events: each registered event triggers and plays out in Tiny.

The ego follows the demo route (east road straight through the signalised junction)
at 7 m/s ignoring everything; each event is staged there (``event_sheet.demo``).
Crossing events never lock the junction: a late NPC waits at its line, and an NPC
left standing inside the junction when the event ends is removed. Scenario3's
parked car stands beyond the rightmost lane, never in a lane (town05_long).
"""

import functools

import mujoco
import numpy as np
import pytest

from scenarios import scenario_file
from scenarios.event_sheet import demo, demo_config, demo_route
from scenarios.events import EventState, ScenarioEvents, geometry, registry
from scenarios.events.base import EventNotApplicable
from scenarios.events.crossing import LINE_MARGIN
from scenarios.events.lead_brake import GAP
from scenarios.events.object_crossing import CAR_OFFSET
from scenarios.events.props import CAR_SIZE
from scenarios.events.runner import match
from scenarios.routes import planner, suites
from scenarios.routes.planner import planner_for
from scenarios.scenario_file import EventConfig, Transform
from sim.car_constants import HALF_LENGTH
from sim.traffic.signals import LightState

NAMES = registry.names()
DT = 0.05


@functools.cache
def played(name: str) -> dict:
    """Run event ``name`` to DONE; per-step records as arrays."""
    d = demo(name)
    w, ev = d.world, d.event
    veh = w.traffic.vehicles
    rec = {k: [] for k in ("t", "state", "s", "xy", "lane", "npc_s", "v", "gap")}
    rec.update(lights=[], npc_xy=[], walker=[])
    walker = None
    if hasattr(ev, "walker"):
        b = mujoco.mj_name2id(w.model, mujoco.mjtObj.mjOBJ_BODY, ev.walker)
        walker = int(w.model.body_mocapid[b])
    try:
        for _ in range(int(45.0 / DT)):
            t = w.time
            d.step()
            i = ev.vehicle
            rec["t"].append(t)
            rec["state"].append(int(ev.state))
            rec["s"].append(d.events.progress.s)
            rec["xy"].append(w.ego.state().position[:2].copy())
            rec["lane"].append(int(veh.lane[i]) if i >= 0 else -1)
            rec["npc_s"].append(float(veh.s[i]) if i >= 0 else np.nan)
            rec["v"].append(float(veh.speed[i]) if i >= 0 else np.nan)
            rec["npc_xy"].append(
                veh.pos[i, :2].copy() if i >= 0 else np.full(2, np.nan)
            )
            rec["lights"].append(w.traffic.signals.states.copy())
            if walker is not None:
                rec["walker"].append(w.data.mocap_pos[walker, :2].copy())
            if ev.state == EventState.DONE:
                break
        out = {k: np.array(v) for k, v in rec.items()}
        out["event"] = ev
        out["model"] = w.model
        return out
    finally:
        w.close()


def _first(mask) -> int:
    idx = np.flatnonzero(mask)
    assert len(idx), "expected the condition to hold at some step"
    return int(idx[0])


@pytest.mark.parametrize("name", NAMES)
def test_event_triggers_at_its_distance_and_finishes(name):
    r = played(name)
    ev = r["event"]
    k = _first(r["state"] >= EventState.TRIGGERED)
    # Fired on the step the ego's route distance crossed the trigger.
    assert r["s"][k] >= ev.s_trigger
    assert r["s"][k - 1] < ev.s_trigger
    assert abs(ev.s_fired - ev.s_trigger) <= 7.5 * DT + 0.05
    assert r["state"][k] == EventState.TRIGGERED
    assert r["state"][k + 1] == EventState.RUNNING
    assert r["state"][-1] == EventState.DONE
    assert ev.t_trigger == pytest.approx(r["t"][k])
    assert set(ev.infractions_tested) <= {
        "collisions_pedestrian",
        "collisions_vehicle",
        "collisions_layout",
        "red_light",
    }


def test_scenario3_pedestrian_enters_the_ego_lane_within_a_second():
    r = played("Scenario3")
    ev = r["event"]
    lane = planner_for("Tiny").road_map.lanes[ev.lane]
    _, lat = lane.local_coordinates(r["walker"])
    k = _first(r["state"] >= EventState.TRIGGERED)
    assert abs(lat[k]) > 0.5 * lane.width + 1.0  # hidden beside the parked car
    enter = _first(np.abs(lat) < 0.5 * lane.width)
    dt_enter = r["t"][enter] - r["t"][k]
    # 1.2 m from the lane edge at 1.8-2.4 m/s: 0.5-0.67 s (+ one step).
    assert 0.45 <= dt_enter <= 0.75
    assert r["t"][enter] > r["t"][k]
    # The walker crosses both lanes and ends 1 m beyond the far lane's edge.
    assert lat[-1] == pytest.approx(1.5 * lane.width + 1.0, abs=0.05)
    # The parked car: three VEHICLE (10) geoms, group 0, colliding with the ego.
    m = r["model"]
    gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"{ev.prefix}_car_g0")
    assert gid >= 0 and m.geom_user[gid, 0] == 10 and m.geom_group[gid] == 0
    assert m.geom_contype[gid] == 2 and m.geom_conaffinity[gid] == 2


def test_the_parked_car_is_clear_of_every_lane_on_a_two_lane_road():
    route = suites.load("town05_long").routes[9]  # route id 25
    dense = planner.plan_route(route)
    rm = planner.road_map_for(route.town)
    cls = registry.load("Scenario3")
    seen_two_lane = 0
    for cfg in scenario_file.resolve("all", route.town):
        k = match(dense, cfg) if cfg.type == "Scenario3" else -1
        if k < 0:
            continue
        try:
            ev = cls(cfg, dense, k, rm, np.random.default_rng(0))
        except EventNotApplicable:
            continue
        ego_lane = rm.lanes[ev.lane]
        seen_two_lane += ego_lane.right >= 0
        # Signed lateral offsets of the car centre from every lane centre line.
        for ln in rm.lanes:
            if ln.junction_id >= 0:
                continue
            s, r = ln.local_coordinates(ev.car_xyz[None, :2])
            if not 0.0 <= float(s[0]) <= ln.length:
                continue
            if abs(float(ev.car_xyz[2]) - float(ln.position_at(float(s[0]))[2])) > 2:
                continue  # another level (a bridge above or below)
            clear = abs(float(r[0])) - 0.5 * ln.width - 0.5 * CAR_SIZE[1]
            assert clear >= CAR_OFFSET - 0.4 - 0.05, (k, ln.id, clear)
    assert seen_two_lane >= 3


def test_double_green_two_conflicting_greens_and_an_npc_crossing():
    r = played("DoubleGreen")
    ev = r["event"]
    rm = planner_for("Tiny").road_map
    lights = rm.traffic_lights
    assert lights[ev.ego_light].approach != lights[ev.other_light].approach
    both = (r["lights"][:, ev.ego_light] == LightState.GREEN) & (
        r["lights"][:, ev.other_light] == LightState.GREEN
    )
    assert both.sum() * DT >= 5.0  # both green together for seconds
    assert geometry.conflicts(rm, ev.entry.connector, ev.other_connector)
    k = _first(r["lane"] == ev.other_connector)  # the NPC enters the junction
    assert both[k]
    assert ev.crossed_on[0][1] == LightState.GREEN
    assert (r["lane"][k:] == ev.exit_lane).any()  # and leaves it
    # It crosses as the ego arrives: ego within 25 m of the crossing point.
    assert 0.0 < ev.s_ego_cross - r["s"][k] < 25.0


def test_red_light_runner_crosses_its_stop_line_on_red():
    r = played("Scenario7")
    ev = r["event"]
    k = _first(r["lane"] == ev.other_connector)
    assert r["lane"][k - 1] == ev.other_lane  # crossed the stop line this step
    assert r["lights"][k, ev.other_light] == LightState.RED
    assert r["lights"][k, ev.ego_light] == LightState.GREEN
    assert ev.crossed_on[0][1] == LightState.RED
    assert 0.0 < ev.s_ego_cross - r["s"][k] < 25.0
    rm = planner_for("Tiny").road_map
    assert geometry.conflicts(rm, ev.entry.connector, ev.other_connector)


def test_lead_vehicle_brakes_at_8_mps2_ahead_in_the_ego_lane():
    r = played("Scenario2")
    k = _first(r["state"] >= EventState.TRIGGERED)
    route = demo_route()
    # Placed ahead in the ego's lane, 20-30 m bumper to bumper.
    d = np.hypot(*(r["npc_xy"][k] - r["xy"][k]))
    gap = d - HALF_LENGTH - 2.25
    assert GAP[0] - 1.0 <= gap <= GAP[1] + 1.0
    kk = geometry.index_at(route, r["s"][k] + d)
    assert r["lane"][k] == route.lanes[kk]
    acc = np.diff(r["v"][k:]) / DT
    assert acc.min() == pytest.approx(-8.0, abs=0.05)
    assert acc.min() <= -6.0
    stopped = r["v"][k:] <= 1e-9
    assert stopped.sum() * DT >= 1.9  # held at a standstill (HOLD = 2 s)
    assert np.nanmax(r["v"][k:]) >= 6.0  # cruising first, at least MIN_SPEED


def test_turn_across_npc_occupies_a_connector_crossing_the_ego_connector():
    r = played("Scenario4")
    ev = r["event"]
    rm = planner_for("Tiny").road_map
    assert rm.lanes[ev.other_connector].turn == "left"
    assert rm.lanes[ev.entry.connector].turn == "straight"
    assert geometry.conflicts(rm, ev.entry.connector, ev.other_connector)
    k = _first(r["lane"] == ev.other_connector)
    assert 0.0 < ev.s_ego_cross - r["s"][k] < 25.0
    # Both approaches are green: a permissive left turn that fails to yield.
    assert r["lights"][k, ev.ego_light] == LightState.GREEN
    assert r["lights"][k, ev.other_light] == LightState.GREEN


# -- crossing events never lock the junction -------------------------------------------


@pytest.mark.parametrize("name", ["DoubleGreen", "Scenario7"])
def test_a_late_npc_waits_at_its_line_until_the_ego_has_passed(name):
    d = demo(name)
    w, ev = d.world, d.event
    veh = w.traffic.vehicles
    try:
        while ev.state == EventState.WAITING:
            d.step()
        i = ev.vehicle
        ln = ev.road_map.lanes[ev.other_lane]
        half = 0.5 * float(veh.length[i])
        path = (ev.other_connector, ev.exit_lane)
        # Late: out of the way until the ego's front is in the junction, then 12 m
        # before its line at 7 m/s (a stop needs ~2.1 m/s^2 < HOLD_DECEL).
        veh.place(i, ev.other_lane, ln.length - 60.0, speed=0.0, path=path)
        while not ev._ego_committed():
            actions = d.events.step(w)
            actions[veh.names[i]] = np.array([0.0])  # waits there
            w.advance([d.driver(w.ego.state())], actions)
        veh.place(i, ev.other_lane, ln.length - 12.0 - half, speed=7.0, path=path)
        front_gap, held_v, t_passed, t_entered = [], [], None, None
        for _ in range(int(30.0 / w.config.control_dt)):
            d.step()
            if ev.state == EventState.DONE:
                break
            lane, s = int(veh.lane[i]), float(veh.s[i])
            passed = ev.s_ego - HALF_LENGTH >= ev.s_ego_cross
            if t_passed is None and passed:
                t_passed = w.time
            if lane == ev.other_lane and ev._ego_committed():
                front_gap.append(ln.length - s - half)
                held_v.append(float(veh.speed[i]))
            if t_entered is None and lane == ev.other_connector:
                t_entered = w.time
        assert t_passed is not None and t_entered is not None
        assert t_entered > t_passed  # the NPC crossed only after the ego
        assert min(front_gap) > 0.0  # never over its line while the ego crossed
        assert min(front_gap) == pytest.approx(LINE_MARGIN, abs=0.6)
        assert min(held_v) < 2.0  # it braked from 7 m/s to wait there
        assert ev.state == EventState.DONE  # ... and then left the junction
    finally:
        w.close()


def _finish_with_npc_in_junction(speed: float):
    """DoubleGreen triggered, its NPC put on the crossing connector at ``speed``,
    then the event finished: returns (world, event, vehicles, npc index)."""
    d = demo("DoubleGreen")
    w, ev = d.world, d.event
    veh = w.traffic.vehicles
    while ev.state == EventState.WAITING:
        d.step()
    i = ev.vehicle
    veh.place(i, ev.other_connector, 3.0, speed=speed, path=(ev.exit_lane,))
    ev.finish(w)
    return w, ev, veh, i


def test_an_npc_standing_in_the_junction_at_the_end_is_removed():
    w, ev, veh, i = _finish_with_npc_in_junction(speed=0.0)
    try:
        assert ev.state == EventState.DONE
        assert not veh.active[i]  # removed, not handed back where it stands
        assert i not in ev._taken
    finally:
        w.close()


def test_a_moving_npc_in_the_junction_at_the_end_is_handed_back():
    w, ev, veh, i = _finish_with_npc_in_junction(speed=4.0)
    try:
        assert veh.active[i]
        assert np.isclose(veh.speed[i], 4.0)
        assert bool(veh.law_abiding[i]) == bool(w.traffic.config.law_abiding)
    finally:
        w.close()


def test_a_held_green_is_handed_back_through_yellow_not_straight_to_red():
    d = demo("DoubleGreen")
    w, ev = d.world, d.event
    sig = w.traffic.signals
    dt = w.config.control_dt
    try:
        while ev.state == EventState.WAITING:
            d.step()
        t_end = ev.t_trigger + ev.hold
        states = []
        while w.time < t_end + sig.timing.yellow + 2.0:
            d.step()
            states.append((w.time, int(sig.states[ev.ego_light])))
        t = np.array([s[0] for s in states])
        st = np.array([s[1] for s in states])
        held = t < t_end - dt
        assert (st[held] == 2).all()  # green for the whole hold
        # Every change after the hold is green -> yellow -> red (never green -> red).
        for a, b in zip(st[:-1], st[1:], strict=True):
            assert not (a == 2 and b == 0)
        after = st[t >= t_end + dt]
        assert (after == 0).any()  # seed 0: the plan is red by then
        k = int(np.flatnonzero(after == 0)[0])  # ... and 3 s of yellow came first
        yellow_s = (after[:k] == 1).sum() * dt
        assert yellow_s == pytest.approx(sig.timing.yellow, abs=2 * dt)
    finally:
        w.close()


# -- matching ------------------------------------------------------------------------


def test_matching_distance_yaw_spacing_and_modes():
    route = demo_route()
    cfg = demo_config("Scenario3", route)
    rng = np.random.default_rng(0)
    assert len(ScenarioEvents.build(route, [cfg], "Tiny", rng).events) == 1
    assert ScenarioEvents.build(route, [cfg], "Tiny", rng, mode="normal").events == []
    tf = cfg.transform

    def moved(dx=0.0, dyaw=0.0):
        t = Transform(tf.x + dx, tf.y, tf.z, tf.yaw + dyaw, tf.pitch)
        return EventConfig(cfg.type, t, (), "Tiny")

    # CARLA's 2 m (along the road a shift only moves the match) and our 15 deg.
    assert len(ScenarioEvents.build(route, [moved(dyaw=14.0)], "Tiny", rng).events)
    assert not ScenarioEvents.build(route, [moved(dyaw=20.0)], "Tiny", rng).events
    off = EventConfig(cfg.type, Transform(tf.x, tf.y + 2.5, 0, tf.yaw), (), "Tiny")
    assert not ScenarioEvents.build(route, [off], "Tiny", rng).events
    other_town = EventConfig(cfg.type, tf, (), "Town01")
    assert not ScenarioEvents.build(route, [other_town], "Tiny", rng).events
    # Two triggers closer than MIN_SPACING: one event is kept.
    two = [cfg, demo_config("Scenario2", route)]
    assert len(ScenarioEvents.build(route, two, "Tiny", rng).events) == 1
    both = [cfg, demo_config("DoubleGreen", route)]
    assert len(ScenarioEvents.build(route, both, "Tiny", rng).events) == 2


def test_registry_guards_duplicates_and_lists_names():
    assert {"Scenario2", "Scenario3", "Scenario4", "Scenario7", "DoubleGreen"} <= set(
        NAMES
    )
    with pytest.raises(ValueError, match="already registered"):
        registry.register_event(registry.load("Scenario3"))
    with pytest.raises(ValueError, match="Scenario3"):
        registry.load("Scenario99")


def test_modes_set_jaywalking_and_law_abiding():
    d = demo("Scenario3")
    try:
        w = d.world
        assert w.traffic.pedestrians.allow_jaywalk == pytest.approx(0.05)
        normal = ScenarioEvents.build(d.route, [], "Tiny", None, mode="normal")
        w.traffic.vehicles.law_abiding[:] = False
        normal.setup(w)
        assert normal.events == [] and normal.done
        assert w.traffic.pedestrians.allow_jaywalk == 0.0
        assert w.traffic.vehicles.law_abiding.all()
    finally:
        d.world.close()
