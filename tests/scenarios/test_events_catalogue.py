"""CARLA's Scenario1, 5, 6, 8, 9 and 10, each staged on its demo route.

Every event also runs through ``test_events.py``'s parametrised trigger test (it
fires on the exact step the ego's route distance crosses its trigger and ends
DONE). Here: each plays out as its module says, in numbers. The ego is
``event_sheet.RouteFollower`` at 7 m/s, blind to everything.
"""

import functools
import math

import mujoco
import numpy as np
import pytest

from scenarios.event_sheet import demo
from scenarios.events import EventState, geometry
from scenarios.events import control_loss as cl
from scenarios.events import maneuver_opposite as mo
from scenarios.events import other_leading as ol
from scenarios.routes.planner import planner_for
from sim.car_constants import HALF_LENGTH as EGO_HALF
from sim.traffic.signals import LightState

DT = 0.05


def _first(mask) -> int:
    idx = np.flatnonzero(mask)
    assert len(idx), "expected the condition to hold at some step"
    return int(idx[0])


@functools.cache
def played(name: str, stop_on_enter: bool = False, seconds: float = 45.0) -> dict:
    """Run event ``name`` to DONE recording, per step, the ego, the event's NPCs,
    the lights, the agent's and the applied controls."""
    d = demo(name)
    w, ev, events = d.world, d.event, d.events
    veh = w.traffic.vehicles
    rec: dict[str, list] = {
        k: []
        for k in (
            "t",
            "state",
            "s",
            "xy",
            "speed",
            "lane",
            "npc_s",
            "v",
            "lights",
            "steer0",
            "steer1",
            "thr0",
            "thr1",
            "npcs",
            "car",
            "contacts",
            "c",
        )
    }
    car = None
    if hasattr(ev, "car"):
        b = mujoco.mj_name2id(w.model, mujoco.mjtObj.mjOBJ_BODY, ev.car)
        car = int(w.model.body_mocapid[b])
        car_geoms = set(range(w.model.body_geomadr[b], w.model.body_geomadr[b] + 3))
    try:
        for _ in range(int(seconds / DT)):
            t = w.time
            actions = events.step(w)
            c0 = d.driver(w.ego.state())
            c1 = events.change_control(c0)
            w.advance([c1], actions)
            i = ev.vehicle
            rec["t"].append(t)
            rec["state"].append(int(ev.state))
            rec["s"].append(events.progress.s)
            st = w.ego.state()
            rec["xy"].append(st.position[:2].copy())
            rec["speed"].append(float(st.speed))
            rec["lane"].append(int(veh.lane[i]) if i >= 0 else -1)
            rec["npc_s"].append(float(veh.s[i]) if i >= 0 else np.nan)
            rec["v"].append(float(veh.speed[i]) if i >= 0 else np.nan)
            rec["lights"].append(w.traffic.signals.states.copy())
            rec["steer0"].append(c0.steer)
            rec["steer1"].append(c1.steer)
            rec["thr0"].append(c0.throttle)
            rec["thr1"].append(c1.throttle)
            rec["npcs"].append(
                np.c_[veh.lane, veh.s, veh.speed, veh.pos[:, :2], veh.active]
            )
            con = w.observe().contacts
            if car is not None:
                q = w.data.mocap_quat[car]
                yaw = 2.0 * math.atan2(q[3], q[0])
                rec["car"].append([*w.data.mocap_pos[car], yaw])
                hit = len(con) and bool(set(con[:, 0].tolist()) & car_geoms)
                rec["contacts"].append(bool(hit))
                rec["c"].append(getattr(ev, "c", np.nan))
                if stop_on_enter and ev.entered is not None:
                    d.driver.speed = 0.0  # the ego brakes once it sees it
            if ev.state == EventState.DONE:
                break
        out = {k: np.array(v) for k, v in rec.items()}
        out["event"] = ev
        out["route"] = d.route
        return out
    finally:
        w.close()


# -- Scenario1 -------------------------------------------------------------------


def test_scenario1_noise_has_carlas_amplitude_over_its_stretch():
    r = played("Scenario1")
    ev = r["event"]
    n = ev.magnitude
    # CARLA's ChangeNoiseParameters: one |N(0, 0.01)| draw, offsets from it.
    assert 0.0 <= n < 0.05
    assert ev.steer_noise == pytest.approx(min(0.0, -(n - 0.001)), abs=1e-12)
    assert ev.throttle_noise == pytest.approx(n + 0.045, abs=1e-12)
    # The stretch: 10 m past the trigger to 10 m before the junction (before the
    # 70 m point on this route), then 30 m more.
    entry = geometry.junction_entries(r["route"], planner_for("Tiny").road_map)[0]
    assert ev.s_on == pytest.approx(ev.s_trigger + 10.0)
    assert entry.s - 10.0 < ev.s_trigger + cl.JITTER_TO
    assert ev.s_off == pytest.approx(entry.s - 10.0 + 30.0)
    ds = r["steer1"] - r["steer0"]
    dthr = r["thr1"] - r["thr0"]
    on = (r["s"] >= ev.s_on) & (r["s"] < ev.s_off)
    seen = on  # r["s"] is the distance the events (and the control) saw
    np.testing.assert_allclose(ds[seen], ev.steer_noise, atol=1e-12)
    unclipped = seen & (r["thr0"] + ev.throttle_noise <= 1.0)
    assert unclipped.sum() > 100
    np.testing.assert_allclose(dthr[unclipped], ev.throttle_noise, atol=1e-12)
    assert np.all(r["thr1"][seen & ~unclipped] == 1.0)  # clipped to the range
    assert np.all(ds[~seen] == 0.0) and np.all(dthr[~seen] == 0.0)
    # Duration: the stretch (55.5 m here) at the ego's speed.
    stretch = ev.s_off - ev.s_on
    v = r["speed"][seen].mean()
    assert seen.sum() * DT == pytest.approx(stretch / v, abs=0.15)
    assert r["state"][-1] == EventState.DONE


# -- Scenario5 -------------------------------------------------------------------


def test_scenario5_slow_leader_at_35m_and_a_faster_neighbour_at_36m():
    r = played("Scenario5")
    ev = r["event"]
    route = r["route"]
    rm = planner_for("Town05").road_map
    k = _first(r["state"] >= EventState.TRIGGERED)
    a, b = ev.vehicles
    npcs = r["npcs"][k]
    assert int(npcs[a, 0]) == ev.lane and int(npcs[b, 0]) == ev.other_lane
    assert rm.lanes[ev.lane].left == ev.other_lane  # the left neighbour
    # Centres 35 m and 36 m along the route past the trigger.
    for i, ahead in ((a, ol.FIRST_AHEAD), (b, ol.SECOND_AHEAD)):
        d = np.linalg.norm(route.points[:, :2] - npcs[i, 3:5], axis=1)
        s = float(route.s_cum[int(np.argmin(d))])
        assert s - ev.s_trigger == pytest.approx(ahead, abs=1.0)
    # The leader slows to 55/3.2 km/h and holds it; the neighbour goes faster.
    v_a = np.array([x[a, 2] for x in r["npcs"][k:]])
    v_b = np.array([x[b, 2] for x in r["npcs"][k:]])
    assert ol.FIRST_SPEED == pytest.approx(4.774, abs=1e-3)
    assert v_a[int(1.0 / DT) :].max() <= ol.FIRST_SPEED + 0.3
    # On free road it holds that speed (for seconds).
    assert (np.abs(v_a - ol.FIRST_SPEED) < 0.02).sum() * DT >= 3.0
    assert v_b.max() >= 2.0 * ol.FIRST_SPEED
    assert v_b.max() <= ol.SECOND_SPEED + 1e-6


# -- Scenario6 -------------------------------------------------------------------


def _car_corners(car: np.ndarray) -> np.ndarray:
    length, width = 4.5, 1.9
    c, s = np.cos(car[:, 3])[:, None], np.sin(car[:, 3])[:, None]
    lx = 0.5 * length * np.array([1.0, -1.0, -1.0, 1.0])
    ly = 0.5 * width * np.array([1.0, 1.0, -1.0, -1.0])
    return np.stack([car[:, :1] + lx * c - ly * s, car[:, 1:2] + lx * s + ly * c], -1)


def test_scenario6_overtaker_enters_the_ego_lane_35m_ahead():
    r = played("Scenario6")
    ev = r["event"]
    route = r["route"]
    rm = planner_for("Tiny").road_map
    lane = rm.lanes[ev.lane]
    k = _first(r["state"] >= EventState.TRIGGERED)
    assert (r["car"][:k, 2] < -40.0).all()  # hidden until the trigger
    # The broken-down car: in the oncoming lane, 30 m ahead, standing still.
    obs = r["npcs"][k][ev._obstacle]
    assert int(obs[0]) == ev.opposite
    d = np.linalg.norm(route.points[:, :2] - obs[3:5], axis=1)
    ahead = route.s_cum[int(np.argmin(d))] - ev.s_trigger
    assert ahead == pytest.approx(mo.OBSTACLE_AHEAD, abs=1.0)
    assert max(x[ev._obstacle, 2] for x in r["npcs"][k:]) == 0.0
    # The step its footprint first reaches into the ego's lane.
    _, lat = lane.local_coordinates(_car_corners(r["car"]).reshape(-1, 2))
    inside = (lat.reshape(-1, 4) < 0.5 * lane.width).any(1) & (r["car"][:, 2] > -40)
    e = _first(inside)
    front = r["car"][e, :2] + 2.25 * np.array(
        [math.cos(r["car"][e, 3]), math.sin(r["car"][e, 3])]
    )
    dd = np.linalg.norm(route.points[:, :2] - front, axis=1)
    gap = float(route.s_cum[int(np.argmin(dd))]) - (r["s"][e] + EGO_HALF)
    assert gap == pytest.approx(mo.ENTER_GAP, abs=1.0)
    assert ev.entered[1] == pytest.approx(mo.ENTER_GAP, abs=0.7)
    # Coming towards the ego at CARLA's 5.56 m/s (along the road) as it pulls out.
    out = _first(r["c"] <= ev.c_out)
    v_along = -np.diff(r["c"][out : e + 5]) / DT
    assert len(v_along) >= 5
    np.testing.assert_allclose(v_along, mo.SPEED, atol=1e-6)
    # It pulled out after the obstacle's rear + 1.5 m + 8 m of lane change.
    assert ev.c_out == pytest.approx(ev.s_obstacle + 2.3 + 1.5 + 8.0 + 2.25)


def test_scenario6_overtaker_pulls_back_for_a_braking_ego():
    r = played("Scenario6", stop_on_enter=True)
    ev = r["event"]
    rm = planner_for("Tiny").road_map
    assert r["state"][-1] == EventState.DONE
    assert not r["contacts"].any()
    # Back in its own lane past the ego, then hidden at the end.
    opp = rm.lanes[ev.opposite]
    shown = r["car"][:, 2] > -40.0
    last = np.flatnonzero(shown)[-1]
    _, lat = opp.local_coordinates(r["car"][last : last + 1, :2])
    assert abs(float(lat[0])) < 0.05
    assert r["speed"][-1] < 0.5  # the ego stopped (and creeps at most)


# -- Scenario8, 9, 10 --------------------------------------------------------------


def test_scenario8_ego_turns_left_across_an_oncoming_car_on_green():
    r = played("Scenario8")
    ev = r["event"]
    rm = planner_for("Tiny").road_map
    assert rm.lanes[ev.entry.connector].turn == "left"
    assert rm.lanes[ev.other_connector].turn == "straight"
    assert abs(abs(ev._approach_turn(ev.other_lane)) - math.pi) < math.radians(35)
    assert geometry.conflicts(rm, ev.entry.connector, ev.other_connector)
    k = _first(r["lane"] == ev.other_connector)
    assert r["lights"][k, ev.ego_light] == LightState.GREEN
    assert r["lights"][k, ev.other_light] == LightState.GREEN
    assert 0.0 < ev.s_ego_cross - r["s"][k] < 25.0
    # CARLA's 6.9 m/s: its IDM desired speed.
    k0 = _first(r["state"] >= EventState.TRIGGERED)
    assert np.nanmax(r["v"][k0:]) == pytest.approx(6.9, abs=0.1)
    assert np.nanmax(r["v"][k0:]) <= 6.9 + 1e-6


def test_scenario9_ego_turns_right_into_traffic_from_its_left():
    r = played("Scenario9")
    ev = r["event"]
    rm = planner_for("Tiny").road_map
    assert rm.lanes[ev.entry.connector].turn == "right"
    assert rm.lanes[ev.other_connector].turn == "straight"
    assert ev._approach_turn(ev.other_lane) == pytest.approx(-math.pi / 2, abs=0.6)
    # The two movements end on the same lane (a merge).
    a, b = rm.lanes[ev.entry.connector], rm.lanes[ev.other_connector]
    assert set(a.successors) & set(b.successors)
    k = _first(r["lane"] == ev.other_connector)
    assert r["lights"][k, ev.ego_light] == LightState.GREEN
    assert r["lights"][k, ev.other_light] == LightState.GREEN
    # At the merge point just before the ego would be (0.8 s ahead at 7 m/s).
    on = r["lane"] == ev.other_connector
    at = _first(
        (on & (r["npc_s"] >= ev.s_other_cross - 1.0)) | (r["lane"] == ev.exit_lane)
    )
    assert 0.0 < ev.t_expected - r["t"][at] < 2.0
    k0 = _first(r["state"] >= EventState.TRIGGERED)
    assert np.nanmax(r["v"][k0:]) == pytest.approx(6.9, abs=0.1)
    assert np.nanmax(r["v"][k0:]) <= 6.9 + 1e-6


def test_scenario10_car_crosses_a_junction_without_lights_at_speed():
    r = played("Scenario10")
    ev = r["event"]
    rm = planner_for("Tiny").road_map
    assert ev.ego_light < 0 and ev.other_light < 0
    assert not any(ev.entry.junction == t.junction_id for t in rm.traffic_lights)
    assert abs(abs(ev._approach_turn(ev.other_lane)) - math.pi / 2) < 0.6
    assert geometry.conflicts(rm, ev.entry.connector, ev.other_connector)
    k = _first(r["lane"] == ev.other_connector)
    assert r["lane"][k - 1] == ev.other_lane
    # It did not stop for its stop sign: at its line well above a creep.
    assert r["v"][k] > 8.0
    assert np.nanmax(r["v"]) <= 15.0 + 1e-6
    assert 0.0 < ev.s_ego_cross - r["s"][k] < 30.0


# -- the committed scenario files --------------------------------------------------


def test_town05_file_places_all_eleven_types_along_town05_long():
    from scenarios import scenario_file
    from scenarios.events import registry
    from scenarios.events.runner import match
    from scenarios.routes import route_sets
    from scenarios.routes.planner import plan_route
    from scenarios.routes.route_file import read_routes

    assert len(registry.names()) == 11
    configs = scenario_file.read(scenario_file.all_file("Town05"))
    assert {c.type for c in configs} == set(registry.names())
    routes = [
        plan_route(r) for r in read_routes(route_sets.DATA_DIR / "town05_long.xml")
    ]
    along = {c.type for c in configs if any(match(d, c) >= 0 for d in routes)}
    assert along == set(registry.names())


def test_event_vehicles_lists_the_overtaker_with_its_state():
    from scenarios.events.actors import EventVehicles

    d = demo("Scenario6")
    w, ev = d.world, d.event
    try:
        cars = EventVehicles(w)
        assert cars.names == (ev.car,)  # not the traffic NPCs, not the walkers
        assert cars.length[0] == pytest.approx(4.5)
        assert cars.width[0] == pytest.approx(1.9)
        assert cars.ids == (w.actors().ids[int(cars.rows[0])],)
        assert cars.ids[0].startswith("event/")
        seen = []
        for _ in range(int(20.0 / DT)):
            d.step()
            pos, yaw, speed, _, _, active = cars.update()
            seen.append((bool(active[0]), float(speed[0]), ev.speed, ev.state))
            if active[0]:
                np.testing.assert_allclose(pos[0], w.data.mocap_pos[ev._mocap])
            if ev.entered is not None and w.time > ev.entered[0] + 1.0:
                break
        act = np.array([s[0] for s in seen])
        assert not act[0] and act[-1]  # hidden before the trigger, then in play
        k = _first(act)
        assert seen[k][1] == 0.0  # no speed from the jump out of hiding
        # Pulling out: CARLA's 5.56 m/s along the road plus the lateral move (3.5 m
        # over 8 m: at most sqrt(1 + (pi/2 * 3.5/8)^2) = 1.22 times that).
        v = np.array([s[1] for s in seen[-10:]])
        assert (v >= mo.SPEED - 1e-6).all() and (v < mo.SPEED * 1.23).all()
    finally:
        w.close()
