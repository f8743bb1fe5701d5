"""NPC traffic: densities, MJCF actors, a 5-minute Town05 run, braking, stop signs.

NPC junction grants treat an ego inside the junction, or about to enter it, as a
user.
"""

import mujoco
import numpy as np
import pytest

from sim.traffic import TrafficConfig, vehicle_count
from sim.traffic.geometry import box_corners, boxes_overlap, overlapping_pairs
from sim.traffic.manager import VEH_EVERY
from sim.traffic.rules import claims
from sim.traffic.spawning import _removable, _visible
from sim.types import Control, VehicleState
from sim.world import World
from tests._support.traffic_run import DT, egos_of, simulate
from worlds import catalog, semantics


@pytest.fixture(scope="module")
def town05():
    w = World("Town05", traffic=TrafficConfig(n_pedestrians=0))
    yield w
    w.close()


@pytest.fixture(scope="module")
def run5(town05):
    return simulate(town05, 300.0, seed=0, checks=True)


def test_poses_between_vehicle_steps_stay_on_the_path(town05):
    """Between vehicle steps the poses are drawn further along the path at each
    vehicle's speed: the centre on the lane point there and the heading of the
    chord over the body span, as a vehicle step draws them."""
    tr = town05.traffic
    v, g = tr.vehicles, tr.vehicles.graph
    egos = egos_of(town05)
    tr.reset(np.random.default_rng(3), egos)
    worst, worst_yaw, n = 0.0, 0.0, 0
    for k in range(1200):
        tr.step(k * DT, DT, egos)
        if k % VEH_EVERY == VEH_EVERY - 1:
            continue  # a stepped call: poses exact
        s = v.s + v.speed * DT * (k % VEH_EVERY + 1)
        over = s > v._lane_len
        lane = np.where(over, v.path[:, 1], v.lane)
        s = np.where(over, s - v._lane_len, s)
        exact = g.xyz(lane, s)
        straight = v.active & (v.lc.from_lane < 0)  # not in a lane change
        err = np.linalg.norm((v.pos - exact)[:, :2], axis=1)[straight]
        # Chord heading of the body span there (as Vehicles._write_poses draws).
        a, b = g.xyz(lane, s + v._dw), g.xyz(lane, np.maximum(s - v._dw, 0.0))
        inside = (s + v._dw < g.length[lane]) & (s - v._dw > 0.0) & straight
        chord = np.arctan2(a[:, 1] - b[:, 1], a[:, 0] - b[:, 0])
        dyaw = np.abs(np.mod(v.yaw - chord + np.pi, 2 * np.pi) - np.pi)[inside]
        worst, n = max(worst, float(err.max())), n + 1
        worst_yaw = max(worst_yaw, float(dyaw.max(initial=0.0)))
        np.testing.assert_allclose(town05.data.mocap_pos[v.mocap], v.pos)
    assert n == 1200 - 1200 // VEH_EVERY
    assert worst < 1e-9
    assert worst_yaw < 1e-9


def test_default_densities():
    want = {
        "Tiny": 6,
        "Town01": 117,
        "Town02": 53,
        "Town03": 120,
        "Town04": 200,
        "Town05": 120,
        "Town06": 150,
        "Town07": 107,
        "Town10": 120,
    }
    for town, n in want.items():
        rm = catalog.load_roadmap(town)
        got = vehicle_count(rm, TrafficConfig())
        assert got == n, town
        assert got <= rm.total_lane_length / 37.5 + 1e-9
    rm = catalog.load_roadmap("Tiny")
    assert vehicle_count(rm, TrafficConfig(n_vehicles=3)) == 3


def test_mjcf_actors(town05):
    m = town05.model
    v = town05.traffic.vehicles
    town05.traffic.cull.restore()  # the bits as built (culling clears far ones)
    assert v.n == 120 and v.names[7] == "npc_7"
    assert len(set(v.kind.tolist())) == 5  # car, van, truck, motorbike, bicycle
    for name in v.names:
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)
        assert m.body_mocapid[b] >= 0
        geoms = np.nonzero(m.geom_bodyid == b)[0]
        assert 2 <= len(geoms) <= 3
        assert (m.geom_user[geoms, 0] == semantics.SemanticClass.VEHICLE).all()
        assert (m.geom_group[geoms] == semantics.GROUP_DYNAMIC).all()
        assert (m.geom_contype[geoms] == semantics.OBSTACLE_BIT).all()
        assert (m.geom_conaffinity[geoms] == semantics.OBSTACLE_BIT).all()
    # Sizes by kind: car 4.5 m, truck 8 m, bicycle 1.8 m long.
    np.testing.assert_allclose(v.length[v.kind == 0], 4.5)
    np.testing.assert_allclose(v.length[v.kind == 2], 8.0)
    np.testing.assert_allclose(v.length[v.kind == 4], 1.8)


def test_spawn_keeps_clear_of_the_ego(town05):
    v = town05.traffic.vehicles
    town05.traffic.reset(np.random.default_rng(4), egos_of(town05))
    ego = town05.ego.state().position
    assert v.active.all()
    d = np.linalg.norm(v.pos[:, :2] - ego[:2], axis=1)
    assert d.min() > 15.0
    assert len(overlapping_pairs(v.corners(), v.active)) == 0
    # Mocap bodies sit where the vehicles are.
    np.testing.assert_allclose(town05.data.mocap_pos[v.mocap], v.pos)


def test_five_minutes_of_town05(run5):
    assert run5["red_cross"] == 0
    assert run5["green_cross"] > 300  # traffic flows through the junctions
    assert run5["red_stops"] > 100  # ...and stops at red lights
    assert run5["overlaps"] == 0
    assert run5["max_r"] < 0.5
    assert run5["max_r"] < 0.05  # on the centre line (1 m resampling chords)
    assert run5["mean_speed"] > 2.0


def test_same_seed_same_trajectories(town05, run5):
    again = simulate(town05, 60.0, seed=0)
    n = len(again["pos"])
    assert np.array_equal(again["pos"], run5["pos"][:n])  # bit for bit
    other = simulate(town05, 60.0, seed=1)
    assert not np.array_equal(other["pos"], again["pos"])
    assert np.abs(other["pos"][-1] - again["pos"][-1]).max() > 10.0


def _tiny(n=1):
    return World("Tiny", traffic=TrafficConfig(n_vehicles=n, n_pedestrians=0))


def test_npc_brakes_for_the_ego_in_its_lane():
    w = _tiny(1)
    rm = w.road_map
    spawn = max(range(len(rm.spawn_points)), key=lambda i: rm.spawn_points[i].s)
    w.reset(seed=0, spawn=spawn)
    sp = rm.spawn_points[spawn]
    v = w.traffic.vehicles
    v.place(0, sp.lane_id, sp.s - 40.0, speed=8.0)
    brake = Control(brake=1.0)
    body = mujoco.mj_name2id(w.model, mujoco.mjtObj.mjOBJ_BODY, v.names[0])
    npc_geoms = set(np.nonzero(w.model.geom_bodyid == body)[0].tolist())
    touched = 0
    for _ in range(int(15.0 / DT)):
        w.step_physics(brake)
        c = w.ego.contacts()
        touched += sum(int(g) in npc_geoms for g in c[:, 0])
    ego = w.ego.state()
    gap = np.hypot(*(ego.position[:2] - v.pos[0, :2])) - 0.5 * (4.9 + v.length[0])
    assert touched == 0
    assert v.speed[0] < 0.05
    assert 1.0 < gap < 4.0  # stopped right behind the ego (IDM gap 2 m)
    w.close()


def _inside(poly, p):
    e = np.roll(poly, -1, axis=0) - poly
    c = e[:, 0] * (p[1] - poly[:, 1]) - e[:, 1] * (p[0] - poly[:, 0])
    return bool((c >= 0).all() or (c <= 0).all())


def test_stop_sign_full_stop_then_go():
    w = _tiny(1)
    rm = w.road_map
    tr, v, g = w.traffic, w.traffic.vehicles, w.traffic.vehicles.graph
    sign = rm.stop_signs[0]
    lane = sign.lanes[0]
    tr.reset(np.random.default_rng(0), [])
    v.place(0, lane, g.length[lane] - 40.0, speed=8.0)
    inside_speeds, entered_at, t = [], None, 0.0
    for _ in range(int(30.0 / DT)):
        tr.step(t, DT, [])
        t += DT
        if v.lane[0] != lane:
            entered_at = t
            assert g.is_conn[v.lane[0]]
            break
        c, s = np.cos(v.yaw[0]), np.sin(v.yaw[0])
        front = v.pos[0, :2] + 0.5 * v.length[0] * np.array([c, s])
        if _inside(sign.trigger, front) or _inside(sign.trigger, v.pos[0, :2]):
            inside_speeds.append(v.speed[0])
    assert inside_speeds and min(inside_speeds) < 0.1  # a full stop in the area
    assert entered_at is not None and entered_at < 25.0  # then it goes
    w.close()


def _state(pos, yaw):
    z = np.zeros(3)
    return VehicleState(np.asarray(pos, float), float(yaw), 0.0, 0.0, z, z, z, 0.0, 0.0)


def _drive_to_stop_sign(ego_in_junction: bool):
    """An NPC approaches the Tiny stop-sign junction; optionally an ego stands on a
    connector that crosses the NPC's, away from the NPC's own path."""
    w = World("Tiny", traffic=TrafficConfig(n_vehicles=1, n_pedestrians=0))
    try:
        rm, tr = w.road_map, w.traffic
        v, g = tr.vehicles, tr.vehicles.graph
        lane = rm.stop_signs[0].lanes[0]
        tr.reset(np.random.default_rng(0), [])
        v.place(0, lane, g.length[lane] - 40.0, speed=8.0)
        conn = int(v.path[0, 1])  # the connector the NPC will take
        egos = []
        if ego_in_junction:
            cand = np.nonzero(g.conflict[conn] & g.is_conn)[0]
            own = g.xyz(np.full(64, conn), np.linspace(0, g.length[conn], 64))
            best, far = None, -1.0
            for j in cand:  # the conflicting connector point farthest from ours
                s = np.linspace(0.0, g.length[j], 32)
                p = g.xyz(np.full(32, j), s)
                d = np.min(np.hypot(*(p[:, None, :2] - own[None, :, :2]).T), axis=0)
                k = int(np.argmax(d))
                if d[k] > far:
                    far, best = float(d[k]), (int(j), float(s[k]))
            j, s = best
            p0 = g.xyz(np.array([j]), np.array([s]))[0]
            p1 = g.xyz(np.array([j]), np.array([min(s + 0.5, g.length[j])]))[0]
            yaw = float(np.arctan2(p1[1] - p0[1], p1[0] - p0[0]))
            egos = [_state(p0, yaw)]
        entered, held = None, []
        t = 0.0
        for _ in range(int(30.0 / DT)):
            tr.step(t, DT, egos)
            t += DT
            lanes, owners = claims(v)
            held.append(set(lanes[owners < 0].tolist()))
            if v.lane[0] != lane:
                entered = t
                break
        return entered, held, egos
    finally:
        w.close()


def test_npc_waits_at_its_line_while_an_ego_is_in_the_junction():
    free, _, _ = _drive_to_stop_sign(ego_in_junction=False)
    assert free is not None and free < 25.0  # without the ego it enters in time
    blocked, held, egos = _drive_to_stop_sign(ego_in_junction=True)
    assert egos  # the ego stands on a connector crossing the NPC's connector
    assert any(h for h in held)  # its connector counts as held (owner -1)
    assert blocked is None  # the NPC never takes its grant in 30 s


def test_driven_npc_follows_its_action(town05):
    tr = town05.traffic
    tr.reset(np.random.default_rng(0), egos_of(town05))
    v = tr.vehicles
    for _ in range(VEH_EVERY * 34):  # whole vehicle periods: the next step is 1 dt
        tr.step(0.0, DT, egos_of(town05))
    i = int(np.argmax(v.speed))
    v0 = v.speed[i]
    assert v0 > 1.0
    tr.step(5.0, DT, egos_of(town05), {v.names[i]: np.array([-20.0])})  # clipped to -8
    assert v.speed[i] == pytest.approx(max(v0 - 8.0 * DT, 0.0))


def test_stuck_vehicles_respawn_only_out_of_view(town05):
    tr = town05.traffic
    egos = egos_of(town05)
    tr.reset(np.random.default_rng(2), egos)
    v = tr.vehicles
    vis = _visible(v, v.pos[:, :2], egos)
    gone = _removable(v, v.pos[:, :2], egos)
    far = np.nonzero(~vis)[0][0]  # > 80 m and out of the view cone
    near = np.nonzero(~gone)[0][0]  # in the forward view cone
    v.stuck[[far, near]] = 61.0
    before = v.pos.copy()
    for k in range(VEH_EVERY):  # the vehicles step once every VEH_EVERY steps
        tr.step(1.0 + k * DT, DT, egos)
    assert v.respawns == 1
    assert np.linalg.norm(v.pos[far, :2] - before[far, :2]) > 5.0
    assert not _visible(v, v.pos[far : far + 1, :2], egos)[0]
    assert np.linalg.norm(v.pos[far, :2] - egos[0].position[:2]) > 80.0
    assert np.linalg.norm(v.pos[near, :2] - before[near, :2]) < 1.0  # left alone


def test_removal_rule_clears_queues_behind_the_ego_only(town05):
    v = town05.traffic.vehicles
    ego = town05.ego.state()
    h = np.array([np.cos(ego.yaw), np.sin(ego.yaw)])
    left = np.array([-h[1], h[0]])
    p = ego.position[:2]
    pts = np.array(
        [
            p - 8.0 * h,  # right behind: stays
            p - 30.0 * h,  # queued behind, out of the cameras' cone: may go
            p + 30.0 * h,  # ahead, in view: stays
            p + 30.0 * h + 40.0 * left,  # 53 deg off the axis: inside the cone
            p + 30.0 * h + 60.0 * left,  # 63 deg: outside the cone
            p + 300.0 * h,  # ahead beyond the view range: may go
        ]
    )
    got = _removable(v, pts, [ego])
    assert got.tolist() == [False, True, False, False, True, True]


def test_routes_avoid_a_parked_ego_and_keep_minute_speeds(town05):
    """10 min of Town05 with the ego parked in a lane right after a junction.

    Without route avoidance the queue behind the ego spills back into the junction
    and the mean NPC speed decays below 2 m/s; with it every 60 s window keeps
    more than 2 m/s and the ego's lane is marked blocked.
    """
    tr = town05.traffic
    v = tr.vehicles
    egos = egos_of(town05)
    tr.reset(np.random.default_rng(0), egos)
    per = int(round(60.0 / DT))
    speeds = np.zeros(10 * per)
    for k in range(len(speeds)):
        tr.step(k * DT, DT, egos)
        speeds[k] = v.speed[v.active].mean()
    windows = speeds.reshape(10, per).mean(1)
    ego = town05.ego.state()
    lane, _, _ = town05.road_map.locate(ego.position[:2], ego.yaw)
    assert v.blocked[lane]
    assert (v.active & (v.lane == lane)).sum() <= 2  # no queue in the ego's lane
    assert windows.min() >= 2.0, windows.round(2).tolist()
    assert v.active.all()


def test_world_steps_traffic_with_physics():
    w = _tiny(None)
    v = w.traffic.vehicles
    assert v.n == 6
    start = v.pos.copy()
    lamps = w.traffic.signals._lamp_ids
    colours = set()
    for _ in range(int(20.0 / DT)):
        w.step_physics(Control(brake=1.0))
        colours.add(tuple(np.round(w.model.geom_rgba[lamps[0, 0]], 2)))
    np.testing.assert_allclose(w.data.mocap_pos[v.mocap], v.pos)
    assert np.linalg.norm(v.pos - start, axis=1).max() > 20.0
    assert len(colours) == 2  # the red lamp went on and off
    w.close()


def test_npc_overlapping_the_ego_makes_a_contact():
    w = _tiny(1)
    ego = w.ego.state()
    lane, s, _ = w.road_map.locate(ego.position[:2], ego.yaw)
    v = w.traffic.vehicles
    v.place(0, lane, s + 0.5 * (4.9 + v.length[0]) - 0.3)  # 0.3 m into the nose
    mujoco.mj_forward(w.model, w.data)
    classes = w.ego.contacts()[:, 1]
    assert (classes == semantics.SemanticClass.VEHICLE).any()
    w.close()


def test_box_overlap_geometry():
    xy = np.array([[0.0, 0.0], [4.0, 0.0], [4.6, 0.0], [0.0, 1.95]])
    c = box_corners(xy, np.zeros(4), np.full(4, 4.5), np.full(4, 1.9))
    hit = boxes_overlap(c[[0, 0, 0]], c[[1, 2, 3]])
    assert hit.tolist() == [True, False, False]
    rot = box_corners(np.array([[3.5, 2.0]]), np.array([np.pi / 4]), [4.5], [1.9])
    assert boxes_overlap(c[:1], rot)[0]


@pytest.mark.parametrize(
    "lateral, vy, stops", [(0.0, 0.0, True), (2.6, -1.5, True), (2.6, 1.5, False)]
)
def test_npc_yields_to_pedestrians_on_or_stepping_onto_its_path(lateral, vy, stops):
    from types import SimpleNamespace

    w = _tiny(1)
    tr, v, g = w.traffic, w.traffic.vehicles, w.traffic.vehicles.graph
    tr.reset(np.random.default_rng(0), [])
    lane = int(np.argmax(np.where(g.is_conn, 0.0, g.length)))  # longest road lane
    v.place(0, lane, 10.0, speed=8.0)
    ln = w.road_map.lanes[lane]
    h = ln.heading_at(60.0)
    left = np.array([-np.sin(h), np.cos(h)])
    p = ln.position_at(60.0)
    p[:2] += lateral * left
    vel = (vy * left)[None]  # towards the lane centre when vy < 0 (from the left)
    peds = SimpleNamespace(pos=p[None], vel=vel)
    for k in range(int(12.0 / DT)):
        v.step(k * DT, DT, tr.signals, [], peds)
    front = v.s[0] + 0.5 * v.length[0]
    if stops:
        assert v.speed[0] < 0.05
        assert 1.0 < 60.0 - front < 6.0
    else:
        assert v.lane[0] != lane or v.s[0] > 60.0  # drove past
    w.close()


def _ego_through_junction_2():
    """Tiny junction 2 (no lights, no signs): a stand-in ego (it yields to
    nobody) drives lane 7 -> connector 30 at 6 m/s from its front 7.55 m before
    the line (inside its braking distance); an NPC on lane 4 bound for the
    crossing connector 29 arrives from 25.75 m at 8 m/s.

    Returns:
        ``(entered, cleared, held, overlaps, (v, d))``: when the NPC entered its
        connector and the ego's tail left its own [s], whether connector 30 was
        held (owner -1) while the ego's front was over 1 m short of its line
        (its box over no connector), steps with the
        boxes overlapping, and the NPC's speed [m/s] and front-to-line distance
        [m] when the ego had cleared.
    """
    w = _tiny(1)
    tr, v, g = w.traffic, w.traffic.vehicles, w.traffic.vehicles.graph
    npc_lane, npc_conn, ego_lane, ego_conn = 4, 29, 7, 30
    assert g.conflict[npc_conn, ego_conn]
    tr.reset(np.random.default_rng(0), [])
    v.place(0, npc_lane, g.length[npc_lane] - 28.0, speed=8.0, path=(npc_conn,))
    route = [ego_lane, ego_conn, int(g.succ[ego_conn, 0])]
    k, s, t, v_ego = 0, g.length[ego_lane] - 10.0, 0.0, 6.0
    overlaps, entered, cleared, held, at_clear = 0, None, None, False, None
    z = np.zeros(3)
    for _ in range(int(15.0 / DT)):
        while s > g.length[route[k]] and k < 2:
            s -= g.length[route[k]]
            k += 1
        p0 = g.xyz(np.array([route[k]]), np.array([s]))[0]
        p1 = g.xyz(np.array([route[k]]), np.array([s + 0.5]))[0]
        yaw = float(np.arctan2(p1[1] - p0[1], p1[0] - p0[0]))
        vel = np.array([v_ego * np.cos(yaw), v_ego * np.sin(yaw), 0.0])
        ego = VehicleState(p0, yaw, 0.0, 0.0, vel, z, z, v_ego, 0.0)
        tr.step(t, DT, [ego])
        t += DT
        s += v_ego * DT
        box = box_corners(
            p0[None, :2], np.array([yaw]), np.array([4.9]), np.array([2.1])
        )
        overlaps += int(boxes_overlap(box, v.corners()[:1])[0])
        if k == 0 and g.length[ego_lane] - s - 2.45 > 1.0:  # front 1 m short
            lanes, owners = claims(v)
            held |= ego_conn in set(lanes[owners < 0].tolist())
        if entered is None and v.lane[0] != npc_lane:
            entered = t
        if cleared is None and k == 2 and s > 2.5:  # its tail off the connector
            cleared = t
            d_line = g.length[npc_lane] - v.s[0] - 0.5 * v.length[0]
            at_clear = (float(v.speed[0]), float(d_line))
    w.close()
    return entered, cleared, held, overlaps, at_clear


def test_npc_waits_for_an_ego_about_to_enter_a_crossing_connector(monkeypatch):
    from sim.traffic import obstacles

    entered, cleared, held, overlaps, (v, d) = _ego_through_junction_2()
    assert held  # claimed before the ego's box was over a connector
    assert overlaps == 0
    assert entered > cleared  # the NPC entered only after the ego had cleared
    assert entered - cleared < 3.0  # and then soon (measured 2.25 s)
    assert v < 1.0 and 0.0 < d < 2.0  # stopping at its line when it cleared
    # Without the claim (the old rule) it took its grant at once and entered
    # before the ego had cleared (measured 4.35 s vs 6.45 s).
    monkeypatch.setattr(obstacles, "ENTRY_SPEED", np.inf)
    entered, cleared, held, _, _ = _ego_through_junction_2()
    assert not held and entered < cleared
