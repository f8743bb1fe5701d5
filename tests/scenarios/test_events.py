"""Adversarial events: each registered event triggers and plays out in Tiny.

The ego follows the demo route (east road straight through the signalised junction)
at 7 m/s ignoring everything; each event is staged there (``event_sheet.demo``).
"""

import functools

import mujoco
import numpy as np
import pytest

from scenarios.event_sheet import demo, demo_config, demo_route
from scenarios.events import EventState, ScenarioEvents, geometry, registry
from scenarios.events.lead_brake import GAP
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
