"""Signal controller: phase timing, exclusivity, walk phase, lamp colours, overrides."""

import numpy as np
import pytest

from sim.traffic import LightState, SignalController, SignalTiming
from sim.traffic.signals import DIM_RGBA, LIT_RGBA
from sim.world import World
from worlds import catalog

DT = 0.05


@pytest.fixture(scope="module")
def town05_map():
    return catalog.load_roadmap("Town05")


@pytest.fixture(scope="module")
def tiny_world():
    w = World("Tiny")
    yield w
    w.close()


def _run(ctrl, t_end, t0=0.0):
    ts = t0 + np.arange(int(round((t_end - t0) / DT))) * DT
    states, walk = [], []
    for t in ts:
        ctrl.step(t)
        states.append(ctrl.states.copy())
        walk.append(ctrl.walk_open.copy())
    return ts, np.array(states), np.array(walk)


def _runs(seq):
    """Run lengths of equal values: list of (value, length)."""
    out, start = [], 0
    for i in range(1, len(seq) + 1):
        if i == len(seq) or seq[i] != seq[start]:
            out.append((int(seq[start]), i - start))
            start = i
    return out


def test_cycle_timing_per_approach(town05_map):
    ctrl = SignalController(None, town05_map)
    ctrl.reset(np.random.default_rng(3))
    cycle = ctrl.cycle.max()
    _, st, _ = _run(ctrl, 3 * cycle)
    greens, yellows = [], []
    for lid in range(ctrl.n_lights):
        runs = _runs(st[:, lid])[1:-1]  # drop partial first and last runs
        greens += [n * DT for v, n in runs if v == LightState.GREEN]
        yellows += [n * DT for v, n in runs if v == LightState.YELLOW]
        # Order: green is always followed by yellow, yellow by red.
        vals = [v for v, _ in runs]
        for a, b in zip(vals, vals[1:], strict=False):
            assert (a, b) in {(2, 1), (1, 0), (0, 2)}
    assert len(greens) > 100
    np.testing.assert_allclose(greens, 10.0, atol=DT + 1e-9)
    np.testing.assert_allclose(yellows, 3.0, atol=DT + 1e-9)
    # A 3-approach junction cycles in 3 x (10 + 3 + 1) + 6 + 1 = 49 s.
    lights = town05_map.traffic_lights
    n_app = {
        j.id: len({t.approach for t in lights if t.junction_id == j.id})
        for j in town05_map.junctions
    }
    j3 = [j for j, n in n_app.items() if n == 3]
    assert j3 and np.allclose(ctrl.cycle[j3], 49.0)


def test_conflicting_approaches_never_green_together(town05_map):
    ctrl = SignalController(None, town05_map)
    ctrl.reset(np.random.default_rng(5))
    _, st, walk = _run(ctrl, 150.0)
    lights = town05_map.traffic_lights
    junction = np.array([t.junction_id for t in lights])
    approach = np.array([t.approach for t in lights])
    go = st != LightState.RED  # green or yellow
    for j in np.unique(junction):
        mine = junction == j
        # Per time step: how many distinct approaches show green/yellow.
        n_app = [len(set(approach[mine & row])) for row in go]
        assert max(n_app) == 1
        # Walk only while every vehicle light of the junction is red.
        assert not (walk[:, j] & go[:, mine].any(1)).any()
        # ...and each walk phase lasts 6 s.
        runs = [n * DT for v, n in _runs(walk[:, j])[1:-1] if v]
        assert runs
        np.testing.assert_allclose(runs, 6.0, atol=DT + 1e-9)
    unsignalised = [jn.id for jn in town05_map.junctions if not jn.signalized]
    assert walk[:, unsignalised].all()


def test_offsets_differ_per_junction_and_follow_the_seed(town05_map):
    a = SignalController(None, town05_map)
    b = SignalController(None, town05_map)
    a.reset(np.random.default_rng(1))
    b.reset(np.random.default_rng(1))
    np.testing.assert_array_equal(a.offsets, b.offsets)
    sig = a.cycle > 0
    assert len(np.unique(np.round(a.offsets[sig], 6))) == sig.sum()
    b.reset(np.random.default_rng(2))
    assert not np.array_equal(a.offsets, b.offsets)


def test_time_to_change_predicts_the_next_change(town05_map):
    ctrl = SignalController(None, town05_map)
    ctrl.reset(np.random.default_rng(0))
    ctrl.step(7.0)
    ttc = ctrl.times_to_change().copy()
    before = ctrl.states.copy()
    ctrl.step(7.0 + ttc.min() - 0.01)
    np.testing.assert_array_equal(ctrl.states, before)
    lid = int(np.argmin(ttc))
    ctrl.step(7.0 + ttc[lid] + 0.01)
    assert ctrl.states[lid] != before[lid]
    assert 0.0 < ctrl.time_to_change(0) <= ctrl.cycle.max()


def test_lamp_rgba_follows_state(tiny_world):
    m = tiny_world.model
    ctrl = SignalController(m, tiny_world.road_map)
    ctrl.reset(np.random.default_rng(0))
    ids = ctrl._lamp_ids
    assert (ids >= 0).all() and ids.shape == (4, 3)
    seen = set()
    for t in np.arange(0.0, 60.0, 0.5):
        ctrl.step(t)
        for lid in range(ctrl.n_lights):
            s = ctrl.states[lid]
            seen.add(int(s))
            for k in range(3):
                want = LIT_RGBA[k] if k == s else DIM_RGBA[k]
                np.testing.assert_allclose(m.geom_rgba[ids[lid, k]], want, atol=1e-6)
    assert seen == {0, 1, 2}
    # Lit lamps are bright: red (1, 0, 0), yellow (1, 0.8, 0), green (0, 1, 0).
    np.testing.assert_allclose(LIT_RGBA[:, :3], [[1, 0, 0], [1, 0.8, 0], [0, 1, 0]])


def test_override_until_time_and_until_cleared(tiny_world):
    m = tiny_world.model
    ctrl = SignalController(m, tiny_world.road_map, SignalTiming())
    ctrl.reset(np.random.default_rng(0))
    ref = SignalController(None, tiny_world.road_map)
    ref.reset(np.random.default_rng(0))
    ctrl.step(1.0)
    ctrl.override(2, LightState.GREEN, until=20.0)
    for t in np.arange(1.0, 20.0, 0.25):
        ctrl.step(t)
        assert ctrl.state_of(2) == LightState.GREEN
        np.testing.assert_allclose(m.geom_rgba[ctrl._lamp_ids[2, 2]], LIT_RGBA[2])
        assert not ctrl.walk_open[tiny_world.road_map.traffic_lights[2].junction_id]
    for t in np.arange(20.0, 60.0, 0.25):  # expired: back to the schedule
        ctrl.step(t)
        ref.step(t)
        np.testing.assert_array_equal(ctrl.states, ref.states)
    ctrl.override(0, LightState.RED)  # no end: until cleared
    for t in np.arange(60.0, 160.0, 0.5):
        ctrl.step(t)
        assert ctrl.states[0] == LightState.RED
    ctrl.override(0, None)
    for t in np.arange(160.0, 220.0, 0.5):
        ctrl.step(t)
        ref.step(t)
        np.testing.assert_array_equal(ctrl.states, ref.states)
    with pytest.raises(ValueError, match="traffic-light id"):
        ctrl.override(99, LightState.RED)


def test_light_for_lane(town05_map):
    ctrl = SignalController(None, town05_map)
    for t in town05_map.traffic_lights:
        for lane in t.lanes:
            assert ctrl.light_for_lane(lane) == t.id
    connector = next(ln.id for ln in town05_map.lanes if ln.junction_id >= 0)
    assert ctrl.light_for_lane(connector) == -1
