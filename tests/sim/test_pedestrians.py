"""Pedestrians: MJCF bodies, walking the walkway graph, crossings, contacts."""

from __future__ import annotations

import dataclasses
import functools
import time
from types import SimpleNamespace

import mujoco
import numpy as np
import pytest
from dm_control import mjcf

from sim.car import Car, CarHandle
from sim.sensors import GroundLabeler
from sim.traffic.actors import PARK_Z, add_pedestrian_bodies
from sim.traffic.pedestrians import Pedestrians
from sim.traffic.pedestrians.behaviour import blocked, gap_ok
from sim.traffic.pedestrians.neighbours import Obstacles, pairs
from sim.traffic.pedestrians.params import (
    GAP_MARGIN,
    GAP_TIME,
    RADIUS,
    STOP_DISTANCE,
)
from sim.traffic.signals import SignalController
from sim.traffic.walkgraph import POSE_TOL
from sim.types import Pose2D, VehicleState
from tests._support.flat_world import flat_world
from worlds import semantics, towns

DT = 0.05
SIDEWALK = semantics.SemanticClass.SIDEWALK
KERB_TOL = 0.25  # [m] zebra end to corner kerb gap (see tests/worlds/test_walkways)


@functools.cache
def _rm(name: str):
    return towns.generate(name, 0)[0]


@functools.cache
def _labeler(name: str) -> GroundLabeler:
    return GroundLabeler(_rm(name).surfaces)


def _model(n: int, root: mjcf.RootElement | None = None):
    if root is None:
        root = mjcf.RootElement(model="peds")
        root.size.nuser_geom = 1
    names = add_pedestrian_bodies(root, n, np.random.default_rng(0))
    model = mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    return model, mujoco.MjData(model), names


def _peds(town: str, n: int, seed: int = 0, **kw) -> Pedestrians:
    model, data, names = _model(n)
    p = Pedestrians(model, data, _rm(town), names, None, **kw)
    p.reset(np.random.default_rng(seed))
    return p


def _signals(rm, open_: bool = True):
    """Stand-in signal state (test data): every crossing open or closed."""
    nj = len(rm.junctions)
    return SimpleNamespace(
        walk_open=np.full(nj, open_), states=np.zeros(len(rm.traffic_lights))
    )


def _cars(pos, yaw, speed, length=4.5, width=1.9):
    """Stand-in NPC vehicle arrays (test data)."""
    n = len(pos)
    return SimpleNamespace(
        pos=np.asarray(pos, dtype=np.float64).reshape(n, 3),
        yaw=np.asarray(yaw, dtype=np.float64).reshape(n),
        speed=np.asarray(speed, dtype=np.float64).reshape(n),
        length=np.full(n, length),
        width=np.full(n, width),
    )


@functools.cache
def _cw_arrays(name: str):
    polys = np.array([c.polygon for c in _rm(name).crosswalks])
    return polys, np.roll(polys, -1, axis=1) - polys


def _cw_dist(name: str, p: np.ndarray) -> np.ndarray:
    """``(K,)`` distance [m] from points to the nearest crosswalk polygon."""
    pa, pd = _cw_arrays(name)
    if len(pa) == 0:
        return np.full(len(p), np.inf)
    rel = p[:, None, None, :2] - pa[None]  # (K, C, 4, 2)
    cr = pd[None, ..., 0] * rel[..., 1] - pd[None, ..., 1] * rel[..., 0]
    inside = (cr >= 0).all(2) | (cr <= 0).all(2)
    t = np.clip((rel * pd[None]).sum(-1) / (pd**2).sum(-1)[None], 0.0, 1.0)
    e = rel - t[..., None] * pd[None]
    d = np.sqrt((e**2).sum(-1)).min(2)
    return np.where(inside, 0.0, d).min(1)


def _off_surface(name: str, p: np.ndarray) -> np.ndarray:
    """``(K,)`` [m]: 0 on a sidewalk, else the distance to the nearest crosswalk."""
    on_sw = _labeler(name).classify(p) == SIDEWALK
    out = np.zeros(len(p))
    if (~on_sw).any():
        out[~on_sw] = _cw_dist(name, p[~on_sw])
    return out


# ---------------------------------------------------------------------- bodies
def test_bodies():
    model, data, names = _model(12)
    assert names == tuple(f"ped_{i}" for i in range(12))
    colours = set()
    for nm in names:
        b = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm)
        assert model.body_mocapid[b] >= 0
        geoms = np.flatnonzero(model.geom_bodyid == b)
        assert len(geoms) == 2
        cap, head = geoms
        assert model.geom_type[cap] == mujoco.mjtGeom.mjGEOM_CAPSULE
        assert model.geom_type[head] == mujoco.mjtGeom.mjGEOM_SPHERE
        assert model.geom_size[cap, 0] == pytest.approx(0.25)
        # feet at the body origin, head top at ~1.7 m
        bottom = model.geom_pos[cap, 2] - model.geom_size[cap, 1] - 0.25
        top = model.geom_pos[head, 2] + model.geom_size[head, 0]
        assert bottom == pytest.approx(0.0, abs=1e-9)
        assert 1.6 < top < 1.8
        assert (model.geom_user[geoms, 0] == semantics.SemanticClass.PEDESTRIAN).all()
        assert (model.geom_group[geoms] == semantics.GROUP_DYNAMIC).all()
        assert (model.geom_contype[geoms] == semantics.OBSTACLE_BIT).all()
        assert (model.geom_conaffinity[geoms] == semantics.OBSTACLE_BIT).all()
        assert model.body_pos[b, 2] == PARK_Z
        gname = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, int(cap))
        assert gname == f"{nm}_torso"  # named: PyMJCF export is quadratic otherwise
        colours.add(tuple(model.geom_rgba[cap]))
    assert len(colours) >= 4
    with pytest.raises(ValueError, match="n >= 0"):
        add_pedestrian_bodies(mjcf.RootElement(), -1, np.random.default_rng(0))


def test_reset_spreads_them_on_sidewalks():
    p = _peds("Town05", 40)
    assert p.active.all()
    assert (_labeler("Town05").classify(p.pos) == SIDEWALK).all()
    d = np.linalg.norm(p.pos[:, None, :2] - p.pos[None, :, :2], axis=2)
    np.fill_diagonal(d, np.inf)
    assert d.min(1).min() > 5.0  # one stratum each along ~10 km of sidewalk
    ext = p.pos[:, :2].max(0) - p.pos[:, :2].min(0)
    assert (ext > 300.0).all()  # spread over the town
    assert ((p.speed >= 1.0) & (p.speed <= 1.6)).all()
    np.testing.assert_allclose(p.data.mocap_pos, p.pos)
    q = p.data.mocap_quat
    np.testing.assert_allclose(2 * np.arctan2(q[:, 3], q[:, 0]), p.yaw, atol=1e-9)
    again = _peds("Town05", 40)
    np.testing.assert_array_equal(again.pos, p.pos)


def test_no_walkways_parks_everyone():
    rm = dataclasses.replace(_rm("Tiny"), walkways=())
    model, data, names = _model(3)
    p = Pedestrians(model, data, rm, names, None)
    p.reset(np.random.default_rng(0))
    p.step(0.0, DT, None, None, [], None)
    assert not p.active.any()
    assert (data.mocap_pos[:, 2] == PARK_Z).all()


# ---------------------------------------------------------------------- walking
def _run(p, name, seconds, signals=None, vehicles=None, check=True, on_step=None):
    """Step; return positions ``(T, M, 3)`` and the largest off-surface distance."""
    n = int(round(seconds / DT))
    pos = np.zeros((n, p.n, 3))
    worst = 0.0
    for k in range(n):
        t = k * DT
        if signals is not None and hasattr(signals, "step"):
            signals.step(t)
        p.step(t, DT, signals, vehicles, [], None)
        pos[k] = p.pos
        if check:
            worst = max(worst, float(_off_surface(name, p.pos).max()))
        if on_step is not None:
            on_step(k, t)
    return pos, worst


def _signal_run(name, n, seconds, seed=0):
    rm = _rm(name)
    p = _peds(name, n, seed)
    sig = SignalController(None, rm)
    sig.reset(np.random.default_rng(seed + 1))
    g = p.graph
    stats = dict(entries=0, closed=0, signalised=0, waits=0)
    prev = p.on_crosswalk.copy()

    def on_step(k, t):
        nonlocal prev
        new = p.on_crosswalk & ~prev
        for i in np.flatnonzero(new):
            w = p.walkway[i]
            stats["entries"] += 1
            if g.signalised[w]:
                stats["signalised"] += 1
                stats["closed"] += int(not sig.walk_open[g.junction[w]])
        stats["waits"] += int(p.waiting.sum())
        prev = p.on_crosswalk.copy()

    t0 = time.perf_counter()
    pos, worst = _run(p, name, seconds, sig, None, True, on_step)
    stats["wall"] = time.perf_counter() - t0
    return p, pos, worst, stats


def test_tiny_minute_on_sidewalks_and_crosswalks():
    p, pos, worst, st = _signal_run("Tiny", 10, 60.0)
    assert worst <= KERB_TOL, worst
    assert st["closed"] == 0
    assert st["entries"] >= 3
    assert np.linalg.norm(pos[-1] - pos[0], axis=1).min() > 1.0
    print(f"Tiny 60 s: kerb gap {worst:.3f} m, entries {st}")


@pytest.mark.slow
def test_town05_five_minutes_on_sidewalks_and_crosswalks():
    p, pos, worst, st = _signal_run("Town05", 40, 300.0)
    assert worst <= KERB_TOL, worst
    assert st["closed"] == 0  # never onto a signalised crossing outside the walk phase
    assert st["signalised"] >= 30
    walked = np.linalg.norm(np.diff(pos[:, :, :2], axis=0), axis=2).sum(0)
    assert walked.min() > 60.0  # nobody got stuck for good
    print(
        f"Town05 300 s, 40 pedestrians: largest off-surface distance {worst:.3f} m, "
        f"crossings entered {st['entries']} ({st['signalised']} signalised, "
        f"{st['closed']} while closed), walked {walked.min():.0f}..{walked.max():.0f} "
        f"m, wall {st['wall']:.1f} s"
    )


def test_closed_crossings_are_never_entered():
    rm = _rm("Tiny")
    p = _peds("Tiny", 10)
    closed = _signals(rm, open_=False)
    sig_j = np.array([j.signalized for j in rm.junctions])
    entered = np.zeros(p.n, dtype=bool)
    waited = 0
    for k in range(int(120.0 / DT)):
        p.step(k * DT, DT, closed, None, [], None)
        on = p.on_crosswalk
        entered |= on & p.graph.signalised[np.maximum(p.walkway, 0)]
        waited += int(p.waiting.sum())
    assert not entered.any()
    assert sig_j.any() and waited > 0


def _unsignalised_crossing(rm):
    """A crossing walkway of an unsignalised junction and the road lane leading
    into its crosswalk (the approach of the vehicles it must watch)."""
    for w in rm.walkways:
        if w.kind != "crosswalk" or rm.junctions[w.junction_id].signalized:
            continue
        mid = 0.5 * (w.polyline[2, :2] + w.polyline[3, :2])
        for lid in w.lanes:
            pre = rm.lanes[rm.lanes[lid].predecessors[0]]
            if np.linalg.norm(pre.centerline[-1, :2] - mid) < 6.0:
                return w, pre, rm.lanes[lid]
    raise AssertionError("no unsignalised crossing with an approach lane")


def test_waits_for_a_gap_at_an_unsignalised_crossing():
    rm = _rm("Tiny")
    w, approach, conn = _unsignalised_crossing(rm)
    p = _peds("Tiny", 1)
    g = p.graph
    p.place(0, w.id, g.s_wait[w.id] - 0.3)
    # a car 30 m before the crosswalk at 8 m/s (inside 8 x 4 + 5 = 37 m), through it
    after = rm.lanes[conn.successors[0]]
    path = np.vstack([approach.centerline, conn.centerline[1:], after.centerline[1:]])
    ss = np.concatenate(
        [[0.0], np.cumsum(np.linalg.norm(np.diff(path[:, :2], axis=0), axis=1))]
    )
    s_car = approach.length - 30.0
    v = 8.0
    entered_at, passed_at = None, None
    mid = 0.5 * (w.polyline[2, :2] + w.polyline[3, :2])
    for k in range(int(10.0 / DT)):
        xyz = np.array([np.interp(s_car, ss, path[:, j]) for j in range(3)])
        ahead = np.array([np.interp(s_car + 1.0, ss, path[:, j]) for j in range(2)])
        d = (ahead - xyz[:2]) / np.linalg.norm(ahead - xyz[:2])
        cars = _cars([xyz], [np.arctan2(d[1], d[0])], [v])
        p.step(k * DT, DT, None, cars, [], None)
        rear = xyz[:2] - 2.25 * d
        if passed_at is None and np.dot(rear - mid, d) > 2.0:
            passed_at = k * DT
        if p.on_crosswalk[0] and entered_at is None:
            entered_at = k * DT
        s_car += v * DT
    assert passed_at is not None and entered_at is not None
    assert entered_at > passed_at  # waited while the car approached
    assert entered_at - passed_at < 1.0  # and went once it had passed
    # without a car the same pedestrian steps off at once
    p.place(0, w.id, g.s_wait[w.id] - 0.3)
    for k in range(20):
        p.step(k * DT, DT, None, None, [], None)
    assert p.on_crosswalk[0]


def test_walking_speed():
    rm = _rm("Town05")
    p = _peds("Town05", 1, seed=3)
    pos, _ = _run(p, "Town05", 60.0, _signals(rm, True), None, check=False)
    walked = np.linalg.norm(np.diff(pos[:, 0, :2], axis=0), axis=1).sum()
    expect = p.speed[0] * (60.0 - DT)
    assert abs(walked - expect) < 0.1 * expect, (walked, expect)
    # several people: each at its own speed
    p = _peds("Town05", 8, seed=4)
    pos, _ = _run(p, "Town05", 60.0, _signals(rm, True), None, check=False)
    walked = np.linalg.norm(np.diff(pos[:, :, :2], axis=0), axis=2).sum(0)
    ratio = walked / (p.speed * (60.0 - DT))
    assert (np.abs(ratio - 1.0) < 0.1).all(), ratio
    print(f"walked / (speed x 60 s): {np.round(ratio, 3)}")


def test_same_seed_same_trajectories():
    rm = _rm("Tiny")
    runs = []
    for seed in (5, 5, 6):
        p = _peds("Tiny", 8, seed)
        sig = SignalController(None, rm)
        sig.reset(np.random.default_rng(seed))
        runs.append(_run(p, "Tiny", 30.0, sig, None, check=False)[0])
    np.testing.assert_array_equal(runs[0], runs[1])
    assert np.abs(runs[0][-1] - runs[2][-1]).max() > 5.0


def test_stops_for_a_vehicle_in_front():
    rm = _rm("Tiny")
    p = _peds("Tiny", 1, seed=2)
    p.step(0.0, DT, _signals(rm), None, [], None)
    yaw = p.yaw[0]
    fwd = np.array([np.cos(yaw), np.sin(yaw)])
    for gap, moves in ((1.0, False), (STOP_DISTANCE + 0.5, True)):
        start = p.pos[0].copy()
        # a car broadside ahead: its near side `gap` in front of the pedestrian
        centre = start[:2] + fwd * (gap + 0.95)
        car = _cars([[*centre, start[2]]], [yaw + np.pi / 2], [0.0])
        for k in range(10):
            p.step(k * DT, DT, _signals(rm), car, [], None)
        moved = np.linalg.norm(p.pos[0, :2] - start[:2])
        assert (moved > 0.3) == moves, (gap, moved)


def test_stops_for_an_ego_in_front():
    rm = _rm("Tiny")
    p = _peds("Tiny", 1, seed=2)
    p.step(0.0, DT, _signals(rm), None, [], None)
    yaw = p.yaw[0]
    fwd = np.array([np.cos(yaw), np.sin(yaw)])
    z3 = np.zeros(3)
    for gap, moves in ((1.0, False), (STOP_DISTANCE + 0.5, True)):
        start = p.pos[0].copy()
        # the ego broadside ahead (half width 1.05 m), its side `gap` in front
        centre = [*(start[:2] + fwd * (gap + 1.05)), start[2]]
        ego = VehicleState(np.array(centre), yaw + np.pi / 2, 0, 0, z3, z3, z3, 0, 0)
        for k in range(10):
            p.step(k * DT, DT, _signals(rm), None, [ego], None)
        moved = np.linalg.norm(p.pos[0, :2] - start[:2])
        assert (moved > 0.3) == moves, (gap, moved)


def test_actions_override_then_rejoin():
    rm = _rm("Tiny")
    p = _peds("Tiny", 2, seed=1)
    start = p.pos[0].copy()
    for k in range(20):  # 1 s at (1, 0) m/s
        p.step(k * DT, DT, _signals(rm), None, [], {"ped_0": np.array([1.0, 0.0])})
    np.testing.assert_allclose(p.pos[0, :2] - start[:2], [1.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(p.vel[0], [1.0, 0.0], atol=1e-9)
    assert p.walkway[0] == -1
    p.step(1.0, DT, _signals(rm), None, [], {"ped_0": np.array([30.0, 40.0])})
    np.testing.assert_allclose(np.hypot(*p.vel[0]), 2.5, atol=1e-9)  # clipped
    for k in range(200):  # no more actions: walks back onto its sidewalk
        p.step(1.0 + k * DT, DT, _signals(rm), None, [], None)
    assert p.walkway[0] >= 0
    assert _labeler("Tiny").classify(p.pos[:1])[0] == SIDEWALK


def test_walking_back_stops_for_a_vehicle():
    rm = _rm("Tiny")
    p = _peds("Tiny", 2, seed=1)
    for k in range(40):  # 2 s off the sidewalk at 1.5 m/s
        p.step(k * DT, DT, _signals(rm), None, [], {"ped_0": np.array([0.0, 1.5])})
    p.step(2.0, DT, _signals(rm), None, [], None)  # heads back to its sidewalk
    vec = p.target[0, :2] - p.pos[0, :2]
    assert p.free[0] and np.linalg.norm(vec) > 1.0
    d = vec / np.linalg.norm(vec)
    start = p.pos[0].copy()
    # a car broadside on the way back, its side 0.8 m in front
    centre = [*(start[:2] + d * 1.75), start[2]]
    car = _cars([centre], [np.arctan2(d[1], d[0]) + np.pi / 2], [0.0])
    for k in range(10):
        p.step(k * DT, DT, _signals(rm), car, [], None)
    assert np.linalg.norm(p.pos[0, :2] - start[:2]) < 1e-9
    for k in range(200):  # gone: walks on and rejoins
        p.step(k * DT, DT, _signals(rm), None, [], None)
    assert p.walkway[0] >= 0 and not p.free[0]


def test_pedestrians_queue_instead_of_overlapping():
    rm = _rm("Tiny")
    p = _peds("Tiny", 2, seed=0)
    w = int(np.argmax(np.where(p.graph.is_cross, 0.0, p.graph.length)))
    p.place(0, w, 10.0)
    p.place(1, w, 5.0)
    p.speed[:] = (1.0, 1.6)  # the one behind is faster
    p.lateral[:] = 0.5  # same lateral offset: same lane on the sidewalk
    gaps = []
    for k in range(int(10.0 / DT)):
        p.step(k * DT, DT, _signals(rm), None, [], None)
        gaps.append(np.linalg.norm(p.pos[0, :2] - p.pos[1, :2]))
        if p.walkway[0] != w or p.walkway[1] != w:
            break
    assert min(gaps) > 0.5
    assert gaps[-1] < 1.0  # caught up and followed


def test_jaywalk_hook():
    rm = _rm("Tiny")
    lab = _labeler("Tiny")
    for prob, expect in ((0.0, False), (1.0, True)):
        p = _peds("Tiny", 6, seed=2, allow_jaywalk=prob)
        on_road = np.zeros(p.n, dtype=bool)
        for k in range(int(60.0 / DT)):
            p.step(k * DT, DT, _signals(rm), None, [], None)
            road = lab.classify(p.pos) == semantics.SemanticClass.ROAD
            on_road |= road & (_cw_dist("Tiny", p.pos) > KERB_TOL)
        assert on_road.any() == expect
    assert (p.walkway >= 0).sum() >= 1  # jaywalkers rejoin the sidewalks


# ------------------------------------------------------- fast paths vs reference
def test_tabulated_poses_match_the_walkway_geometry():
    """The pose pieces (``seg_tab``) against ``WalkGraph.pose`` (walkway point +
    mitred lateral offset with ramps), at random places incl. walkway ends."""
    n = 300
    p = _peds("Town05", n)
    g = p.graph
    rng = np.random.default_rng(1)
    w = rng.integers(0, g.n, n)
    s = rng.random(n) * g.length[w]
    s[:30], s[30:60] = 0.0, g.length[w[30:60]]
    p.lateral[:] = rng.uniform(0.2, 1.0, n)
    for i in range(n):
        p.place(i, int(w[i]), float(s[i]))
    ref, d = g.pose(w, s, p.lateral)
    err = np.linalg.norm(p.pos - ref, axis=1)
    assert err.max() <= POSE_TOL + 1e-9, err.max()
    np.testing.assert_allclose(p.direction, d, atol=1e-12)
    np.testing.assert_allclose(p.yaw, np.arctan2(d[:, 1], d[:, 0]), atol=1e-12)
    print(f"tabulated pose error: max {err.max() * 1e3:.3f} mm over {n} places")


def _blocked_all_pairs(pos, d, cars) -> np.ndarray:
    """Reference stop rule over every pedestrian x vehicle pair (no prefilter)."""
    dx = pos[:, None, 0] - cars.pos[None, :, 0]  # (K, N)
    dy = pos[:, None, 1] - cars.pos[None, :, 1]
    hl, hw = 0.5 * cars.length[None], 0.5 * cars.width[None]
    c, s = np.cos(cars.yaw)[None], np.sin(cars.yaw)[None]
    lx, ly = c * dx + s * dy, c * dy - s * dx
    ex, ey = np.clip(lx, -hl, hl) - lx, np.clip(ly, -hw, hw) - ly
    wx, wy = c * ex - s * ey, s * ex + c * ey
    along = wx * d[:, None, 0] + wy * d[:, None, 1]
    lat = np.abs(wy * d[:, None, 0] - wx * d[:, None, 1])
    hit = (along > 0) & (along < STOP_DISTANCE) & (lat < RADIUS + 0.2)
    hit |= wx * wx + wy * wy < 1e-6
    hit &= np.abs(pos[:, None, 2] - cars.pos[None, :, 2]) < 2.5
    return hit.any(1)


def test_stop_decisions_match_all_pairs():
    """Candidate pairs (kept while nobody moves past the margins) give the same
    stops as testing all 40 x 120 pairs, over 300 steps of moving traffic."""
    rm = _rm("Town05")
    p = _peds("Town05", 40)
    rng = np.random.default_rng(2)
    near = np.repeat(np.arange(40), 2)  # two cars around each pedestrian
    pos = np.zeros((120, 3))
    pos[:80] = p.pos[near] + rng.uniform(-5.0, 5.0, (80, 3)) * [1.0, 1.0, 0.0]
    sp = [rm.spawn_points[i] for i in rng.choice(len(rm.spawn_points), 40)]
    pos[80:] = [[q.x, q.y, q.z] for q in sp]
    yaw = rng.uniform(-np.pi, np.pi, 120)
    cars = _cars(pos, yaw, np.full(120, 2.0))
    vel = rng.uniform(-2.0, 2.0, (120, 2))  # [m/s], a random walk around them
    hits = stepped = 0
    for k in range(300):
        p.step(k * DT, DT, None, cars, [], None)
        cars.pos[:, :2] += vel * DT
        cars.yaw += 0.1 * DT
        got = blocked(p, Obstacles(cars, [], {}))
        got = np.zeros(p.n, dtype=bool) if got is None else got
        want = _blocked_all_pairs(p.pos, p.direction, cars)
        np.testing.assert_array_equal(got, want)
        hits += int(want.sum())
        stepped += 1
    assert hits > 50, hits  # the test saw stops (about 1 in 10 pedestrian steps)
    print(f"stop decisions: {hits} stops in {stepped} steps, all equal")


def _gap_ok_all(g, w, cars) -> np.ndarray:
    """Reference gap acceptance over every vehicle (no prefilter)."""
    hl, hw, v = 0.5 * cars.length, 0.5 * cars.width, cars.speed
    ext = np.where(v > 0.3, v * GAP_TIME + GAP_MARGIN, 0.3)
    c, s = np.cos(cars.yaw), np.sin(cars.yaw)
    fx = np.stack([hl + ext, hl + ext, -hl, -hl], 1)
    fy = np.stack([hw, -hw, hw, -hw], 1)
    cx = cars.pos[:, None, 0] + c[:, None] * fx - s[:, None] * fy
    cy = cars.pos[:, None, 1] + s[:, None] * fx + c[:, None] * fy
    o, uu, box = g.cw_origin[w], g.cw_u[w], g.cw_box[w]
    rx = cx[None] - o[:, None, None, 0]
    ry = cy[None] - o[:, None, None, 1]
    pu = rx * uu[:, None, None, 0] + ry * uu[:, None, None, 1]
    pv = rx * uu[:, None, None, 1] - ry * uu[:, None, None, 0]
    hit = (
        (pu.max(-1) > box[:, None, 0] - 0.3)
        & (pu.min(-1) < box[:, None, 1] + 0.3)
        & (pv.max(-1) > box[:, None, 2] - 0.3)
        & (pv.min(-1) < box[:, None, 3] + 0.3)
    )
    hit &= np.abs(cars.pos[None, :, 2] - g.xyz[g.start[w] + 2, 2][:, None]) < 3.0
    return ~hit.any(1)


def test_gap_acceptance_matches_all_vehicles():
    """Gap acceptance with the distance prefilter equals testing every vehicle,
    at every crossing of Town05, for cars around the crossings."""
    p = _peds("Town05", 2)
    g = p.graph
    cross = np.flatnonzero(g.is_cross)
    rng = np.random.default_rng(3)
    clear = total = 0
    for _ in range(5):
        at = g.cw_centre[rng.choice(cross, 120)]
        pos = np.c_[at + rng.uniform(-40.0, 40.0, (120, 2)), np.zeros(120)]
        pos[:, 2] = g.cw_z[rng.choice(cross, 120)]
        cars = _cars(pos, rng.uniform(-np.pi, np.pi, 120), rng.uniform(0, 12, 120))
        ob = Obstacles(cars, [], {})
        pairs(p, ob, True)
        got = gap_ok(p, cross, ob)
        want = _gap_ok_all(g, cross, cars)
        np.testing.assert_array_equal(got, want)
        clear += int(want.sum())
        total += len(want)
    assert 0.2 * total < clear < 0.8 * total, (clear, total)
    print(f"gap acceptance: {clear} of {total} crossings clear, all equal")


# ---------------------------------------------------------------------- contacts
def test_pedestrian_in_the_ego_chassis_is_a_contact():
    root = flat_world()
    car = Car("ego")
    car.attach(root, Pose2D(0.0, 0.0, 0.0))
    model, data, names = _model(3, root)
    ego = CarHandle(model, data, "ego")
    p = Pedestrians(model, data, _rm("Tiny"), names, None)
    p.reset(np.random.default_rng(0))
    x, y, _ = p.pos[1]
    ego.set_pose(Pose2D(float(x) + 1.5, float(y), 0.0, 0.0))  # ped at the bonnet
    mujoco.mj_forward(model, data)
    c = ego.contacts()
    assert (c[:, 1] == semantics.SemanticClass.PEDESTRIAN).any()
    ped_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "ped_1")
    assert set(model.geom_bodyid[c[c[:, 1] == 4, 0]].tolist()) == {ped_body}
    # pedestrians never touch the ground plane or each other
    geom = data.contact.geom
    ped_geoms = np.flatnonzero(model.geom_user[:, 0] == 4)
    car_geoms = set(ego.geom_ids.tolist())
    for a, b in geom:
        if a in ped_geoms or b in ped_geoms:
            assert (a in car_geoms) or (b in car_geoms)


# ---------------------------------------------------------------------- traffic
def test_through_traffic_on_a_flat_world():
    """The real ``Traffic`` (T1) with the Tiny road map on a flat world."""
    from sim.traffic import Traffic, TrafficConfig, add_actors

    rm = _rm("Tiny")
    root = flat_world()
    cfg = TrafficConfig(n_vehicles=6, n_pedestrians=6)
    layout = add_actors(root, rm, cfg)
    model = mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    data = mujoco.MjData(model)
    tr = Traffic(model, data, rm, layout, cfg)
    assert tr.pedestrians is not None and tr.n_pedestrians == 6
    tr.reset(np.random.default_rng(0), [])
    worst = 0.0
    closed = 0
    g = tr.pedestrians.graph
    prev = tr.pedestrians.on_crosswalk.copy()
    for k in range(int(60.0 / DT)):
        tr.step(k * DT, DT, [], None)
        ped = tr.pedestrians
        worst = max(worst, float(_off_surface("Tiny", ped.pos).max()))
        new = ped.on_crosswalk & ~prev
        w = np.maximum(ped.walkway, 0)
        closed += int(
            (new & g.signalised[w] & ~tr.signals.walk_open[g.junction[w]]).sum()
        )
        prev = ped.on_crosswalk.copy()
    assert worst <= KERB_TOL and closed == 0
    np.testing.assert_allclose(
        data.mocap_pos[tr.pedestrians.writer.mocap], tr.pedestrians.pos
    )


def test_step_cost_report():
    """Step cost of 40 pedestrians with 120 NPC vehicles on Town05 (no assert)."""
    rm = _rm("Town05")
    p = _peds("Town05", 40)
    sig = SignalController(None, rm)
    sig.reset(np.random.default_rng(0))
    rng = np.random.default_rng(0)
    sp = [rm.spawn_points[i] for i in rng.choice(len(rm.spawn_points), 120)]
    cars = _cars([[s.x, s.y, s.z] for s in sp], [s.yaw for s in sp], np.full(120, 8.0))
    for k in range(100):
        p.step(k * DT, DT, sig, cars, [], None)
    n = 400
    t0 = time.perf_counter()
    for k in range(n):
        p.step(k * DT, DT, sig, cars, [], None)
    ms = (time.perf_counter() - t0) / n * 1e3
    t0 = time.perf_counter()
    for k in range(n):
        p.step(k * DT, DT, sig, None, [], None)
    ms0 = (time.perf_counter() - t0) / n * 1e3
    print(
        f"Pedestrians.step, 40 pedestrians: {ms:.3f} ms with 120 vehicles, "
        f"{ms0:.3f} ms without"
    )


def test_a_walker_facing_a_standing_car_turns_back():
    """A stand-off (the car waits for the walker, the walker for the car) ends."""
    from sim.traffic.pedestrians.params import TURN_BACK_TIME

    rm = _rm("Tiny")
    p = _peds("Tiny", 1, seed=2)
    p.step(0.0, DT, _signals(rm), None, [], None)
    g = p.graph
    w0 = int(p.walkway[0])
    yaw = p.yaw[0]
    fwd = np.array([np.cos(yaw), np.sin(yaw)])
    start = p.pos[0].copy()
    centre = start[:2] + fwd * (1.0 + 0.95)  # its side 1 m ahead, standing
    car = _cars([[*centre, start[2]]], [yaw + np.pi / 2], [0.0])
    co, si = np.cos(yaw + np.pi / 2), np.sin(yaw + np.pi / 2)

    def clearance(q):  # walker centre to the car box [m]
        d = q[:2] - centre
        lx, ly = abs(co * d[0] + si * d[1]), abs(co * d[1] - si * d[0])
        return float(np.hypot(max(lx - 2.25, 0.0), max(ly - 0.95, 0.0)))

    held, worst, rejoined = 0.0, np.inf, -1
    for k in range(int(12.0 / DT)):
        before = p.pos[0].copy()
        p.step((k + 1) * DT, DT, _signals(rm), car, [], None)
        worst = min(worst, clearance(p.pos[0]))
        if np.linalg.norm(p.pos[0, :2] - before[:2]) < 1e-9:
            held += DT  # standing
        if p.free[0]:
            rejoined = -2
        elif rejoined == -2:
            rejoined = int(p.walkway[0])  # the walkway it rejoined
    assert TURN_BACK_TIME - 0.5 <= held <= TURN_BACK_TIME + 0.5  # waited, then went
    assert worst > RADIUS  # never touched the car
    assert clearance(p.pos[0]) > 4.0  # walked away from it
    assert rejoined == g.twin[w0]  # back on the graph, the other way
