"""NPC lane changes: gap acceptance in numbers, the signal, the lateral path,
passing a static obstacle, lane changes per km on Town04/Town06, and the safety
runs (no overlaps, no red-light crossings) with lane changes on."""

import math

import numpy as np
import pytest

from sim.traffic import TrafficConfig
from sim.traffic.geometry import box_corners, boxes_overlap, overlapping_pairs
from sim.traffic.lane_change import CLEAR_U
from sim.world import World

DT = 0.05
LANE, LEFT = 159, 158  # Town05: a 485 m lane and its left neighbour
V = 8.0  # [m/s]


@pytest.fixture(scope="module")
def town05():
    w = World("Town05", traffic=TrafficConfig(n_vehicles=3, n_pedestrians=0))
    yield w
    w.close()


def _setup(w, want_left=True):
    """Vehicle 0 at 8 m/s on LANE (s = 100 m), every other vehicle parked.

    Its desired speed is 8 m/s (free road: no acceleration); with ``want_left``
    it plans a turn from the left lane (a mandatory move).
    """
    tr = w.traffic
    v, g = tr.vehicles, tr.vehicles.graph
    tr.reset(np.random.default_rng(0), [])
    for i in range(v.n):
        v.park(i)
    v.place(0, LANE, 100.0, speed=V)
    v.lc.allowed[0] = True
    v.factor[:] = V / v.v0_lane[LANE]
    v._refresh_v0()
    if want_left:
        v.lc.want[0], v.lc.want_conn[0] = LEFT, int(g.succ[LEFT, 0])
    return tr, v, g


def _put_beside(v, g, i, gap, ahead):
    """Vehicle ``i`` on LEFT at 8 m/s, ``gap`` [m] bumper to bumper ahead/behind."""
    h = 0.5 * (v.length[0] + v.length[i])
    s = v.s[0] * g.length[LEFT] / g.length[LANE] + (h + gap if ahead else -h - gap)
    v.place(i, LEFT, float(s), speed=V)


def _run(tr, v, seconds, drive=(1,), obstacle=None):
    out = dict(blinker=[], lane=[], offset=[], pos=[], overlaps=0, speed=[], s=[])
    act = {v.names[i]: np.array([0.0]) for i in drive}  # constant speed
    for k in range(int(round(seconds / DT))):
        tr.step(k * DT, DT, [], act)
        out["blinker"].append(int(v.blinker[0]))
        out["lane"].append(int(v.lane[0]))
        out["offset"].append(float(v.lane_offset[0]))
        out["pos"].append(v.pos[0, :2].copy())
        out["speed"].append(float(v.speed[0]))
        out["s"].append(float(v.s[0]))
        out["overlaps"] += len(overlapping_pairs(v.corners(), v.active))
        if obstacle is not None:
            a = box_corners(v.pos[:1, :2], v.yaw[:1], v.length[:1], v.width[:1])
            out["overlaps"] += int(boxes_overlap(a, obstacle)[0])
    return {k: np.array(x) if isinstance(x, list) else x for k, x in out.items()}


def _accepted_gap(v):
    """Least bumper gap [m] at equal speeds with a follower that may brake 3 m/s^2.

    IDM at v = v0: a = -accel (s* / gap)^2 with s* = min_gap + v headway.
    """
    q = v.config.idm
    s_star = q.min_gap + V * q.headway
    return s_star * math.sqrt(q.accel / v.lc_params.safe_decel)


@pytest.mark.parametrize("ahead", [False, True])
def test_gap_acceptance_in_numbers(town05, ahead):
    """A planned move to the left waits, signalling, while the vehicle that would
    follow (or lead) in the left lane is closer than the accepted gap (11.43 m
    at 8 m/s: the follower would brake harder than 3 m/s^2), and goes with 1 m
    more."""
    gap0 = _accepted_gap(town05.traffic.vehicles)
    assert gap0 == pytest.approx(11.43, abs=0.01)
    tr, v, g = _setup(town05)
    _put_beside(v, g, 1, gap0 - 1.0, ahead)
    r = _run(tr, v, 6.0)
    assert (r["lane"] == LANE).all()  # refused for 6 s ...
    assert (r["blinker"][10:] == 1).all()  # ... signalling left all along
    assert r["overlaps"] == 0
    tr, v, g = _setup(town05)
    _put_beside(v, g, 1, gap0 + 1.0, ahead)
    r = _run(tr, v, 6.0)
    assert r["lane"][-1] == LEFT
    assert r["overlaps"] == 0


def test_signal_then_a_smooth_lateral_path(town05):
    """Blinker at least 1 s before the move, off after it; the drawn centre moves
    continuously from the old lane centre to the new one along a quintic path."""
    tr, v, g = _setup(town05)
    r = _run(tr, v, 8.0, drive=())
    k_sig = int(np.argmax(r["blinker"] != 0))
    k_move = int(np.argmax(r["lane"] == LEFT))
    assert r["blinker"][k_sig] == 1  # left
    assert (k_move - k_sig) * DT >= v.lc_params.signal_time - 1e-9
    assert r["blinker"][-1] == 0 and v.lc.from_lane[0] == -1
    assert v.lc.count == 1
    off = r["offset"][k_move:]
    width = float(g.width[LANE])
    assert off[0] == pytest.approx(-width, abs=0.05)  # starts on the old centre
    assert off[-1] == 0.0
    assert (np.diff(off) >= -1e-9).all()  # monotone towards the new centre
    step = np.linalg.norm(np.diff(r["pos"], axis=0), axis=1)
    assert step.max() < V * DT * 1.05 + 0.02  # no jump at the start or end
    # The path: 24 m long (3 s at 8 m/s); CLEAR_U of it leaves the old lane.
    n_path = int(np.argmax(off == 0.0))
    assert n_path * DT * V == pytest.approx(v.lc_params.duration * V, abs=1.0)
    u = np.arange(len(off)) * DT * V / (v.lc_params.duration * V)
    q = 10 * u**3 - 15 * u**4 + 6 * u**5
    sel = u < 1.0
    assert np.abs(off[sel] - (-width) * (1 - q[sel])).max() < 0.15
    assert CLEAR_U < 1.0


def _static_box(g, s):
    xyz = g.xyz(np.array([LANE]), np.array([s]))[0]
    a = g.xyz(np.array([LANE]), np.array([s + 1.0]))[0]
    yaw = math.atan2(a[1] - xyz[1], a[0] - xyz[0])
    return xyz, yaw


def test_npc_passes_a_static_obstacle_or_waits_behind_it(town05):
    """A 4.5 x 2 m box on LANE at s = 180 m: with the left lane free the NPC
    passes it by the left lane without stopping; with a car beside it, it stops
    behind the box, then pulls out once the car is by and passes."""
    tr, v, g = _setup(town05, want_left=False)
    xyz, yaw = _static_box(g, 180.0)
    v.set_static_obstacles(xyz[None], [yaw], [4.5], [2.0])
    box = box_corners(xyz[None, :2], np.array([yaw]), np.array([4.5]), np.array([2.0]))
    try:
        r = _run(tr, v, 14.0, drive=(), obstacle=box)
        assert r["overlaps"] == 0
        assert r["lane"][-1] == LEFT and v.s[0] > 185.0  # passed it
        assert r["speed"].min() > 4.0  # without stopping
        tr, v, g = _setup(town05, want_left=False)
        _put_beside(v, g, 1, -0.5 * (v.length[0] + v.length[1]), ahead=True)
        r = _run(tr, v, 40.0, obstacle=box)
        assert r["overlaps"] == 0
        stopped = r["speed"] < 0.1
        assert stopped.any()  # waited behind the box ...
        k = int(np.argmax(stopped))
        gap = 180.0 - 2.25 - (r["s"][k] + 0.5 * v.length[0])
        print(f"stopped {gap:.2f} m behind the box")
        assert r["lane"][k] == LANE
        assert 1.0 < gap < 3.0  # ... about IDM's standstill gap (2 m) behind it
        assert r["lane"][-1] == LEFT and v.s[0] > 185.0  # ... then passed it
    finally:
        v.set_static_obstacles(np.zeros((0, 3)), [], [], [])


def _lane_changes(town, seconds):
    with World(town, traffic=TrafficConfig(n_pedestrians=0)) as w:
        tr, v = w.traffic, w.traffic.vehicles
        egos = [e.state() for e in w.egos]
        tr.reset(np.random.default_rng(0), egos)
        overlaps = 0
        for k in range(int(round(seconds / DT))):
            tr.step(k * DT, DT, egos)
            pairs = overlapping_pairs(v.corners(), v.active)
            if len(pairs):
                dz = np.abs(v.pos[pairs[:, 0], 2] - v.pos[pairs[:, 1], 2])
                overlaps += int((dz < 2.0).sum())
        g = v.graph
        multi = ((g.left >= 0) | (g.right >= 0)) & ~g.is_conn
        km = float(g.length[multi].sum()) / 1000.0
        return v.lc.count, v.lc.count_turn, km, overlaps


@pytest.mark.parametrize("town", ["Town04", "Town06"])
def test_npcs_change_lanes_on_multi_lane_towns(town):
    """60 s of full traffic: lane changes per km of multi-lane road, no overlap."""
    n, n_turn, km, overlaps = _lane_changes(town, 60.0)
    print(
        f"{town}: {n} lane changes ({n_turn} for planned turns) in 60 s on "
        f"{km:.1f} km of multi-lane road: {n / km:.1f} per km"
    )
    assert overlaps == 0
    assert n / km > 5.0
    assert 0 < n_turn < n


@pytest.mark.slow
def test_five_minutes_of_town03():
    """Town03's full traffic for 5 min with lane changes: no overlaps, no red-light
    crossings, traffic flows (the Town05 run is test_traffic's)."""
    from tests._support.traffic_run import simulate

    with World("Town03", traffic=TrafficConfig(n_pedestrians=0)) as w:
        r = simulate(w, 300.0, seed=0, checks=True)
        n = w.traffic.vehicles.lc.count
    print(
        f"Town03 5 min: {n} lane changes, {r['green_cross']} green crossings, "
        f"{r['red_stops']} red stops, mean speed {r['mean_speed']:.2f} m/s"
    )
    assert r["red_cross"] == 0
    assert r["overlaps"] == 0
    assert r["max_r"] < 0.05
    assert r["green_cross"] > 300
    assert r["mean_speed"] > 2.0
    assert n > 0
