"""Pedestrians and static props on the sidewalk: around them, or wait, in numbers."""

from __future__ import annotations

import functools

import mujoco
import numpy as np
from dm_control import mjcf

from sim.traffic.actors import add_pedestrian_bodies
from sim.traffic.pedestrians import Pedestrians
from sim.traffic.pedestrians.params import RADIUS
from sim.traffic.pedestrians.props import CLEARANCE
from worlds import towns

DT = 0.05
WALKWAY = 2  # a straight Tiny sidewalk walkway heading east, 74 m long


@functools.cache
def _rm():
    return towns.generate("Tiny", 0)[0]


def _peds(n: int) -> Pedestrians:
    root = mjcf.RootElement(model="peds")
    root.size.nuser_geom = 1
    names = add_pedestrian_bodies(root, n, np.random.default_rng(0))
    model = mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    p = Pedestrians(model, mujoco.MjData(model), _rm(), names)
    p.reset(np.random.default_rng(0))
    return p


def _walkers_behind(p: Pedestrians, s_prop: float, rng) -> np.ndarray:
    """Put every walker on ``WALKWAY`` between 2 m and 8 m before ``s_prop``."""
    s = np.linspace(s_prop - 20.0, s_prop - 3.0, p.n)
    p.lateral[:] = rng.uniform(0.2, 1.0, p.n)
    p.speed[:] = rng.uniform(1.0, 1.6, p.n)
    for i in range(p.n):
        p.place(i, WALKWAY, float(s[i]))
    return s


def _prop_on(p: Pedestrians, s: float, lateral: float, yaw_off: float, half):
    """A box at arc length ``s`` [m], ``lateral`` [m] right of the walkway line."""
    g = p.graph
    _, _, xyz, d = g.locate(np.array([WALKWAY]), np.array([s]))
    right = np.array([d[0, 1], -d[0, 0]])
    c = xyz[0].copy()
    c[:2] += lateral * right
    yaw = float(np.arctan2(d[0, 1], d[0, 0])) + yaw_off
    return c, yaw, np.asarray(half, dtype=float)


def _box_distance(xy: np.ndarray, c, yaw: float, half) -> np.ndarray:
    """Distance [m] of points ``(K, 2)`` to an oriented box (0 inside)."""
    d = xy - c[:2]
    co, si = np.cos(yaw), np.sin(yaw)
    lx = co * d[:, 0] + si * d[:, 1]
    ly = co * d[:, 1] - si * d[:, 0]
    ex = np.maximum(np.abs(lx) - half[0], 0.0)
    ey = np.maximum(np.abs(ly) - half[1], 0.0)
    return np.hypot(ex, ey)


def _run(p, c, yaw, half, seconds):
    """Step ``seconds``; the closest any walker came to the box, the walkers'
    arc lengths on ``WALKWAY`` each step (nan once off it) and the largest turn
    [rad] of a walker on it from the walkway's heading."""
    closest = np.inf
    track, turned = [], 0.0
    head = float(
        np.arctan2(
            p.graph.dir[p.graph.start[WALKWAY], 1],
            p.graph.dir[p.graph.start[WALKWAY], 0],
        )
    )
    for k in range(int(round(seconds / DT))):
        p.step(k * DT, DT, None, None, [])
        on = p.walkway == WALKWAY
        closest = min(closest, float(_box_distance(p.pos[:, :2], c, yaw, half).min()))
        track.append(np.where(on, p.s, np.nan))
        dy = (p.yaw[on] - head + np.pi) % (2.0 * np.pi) - np.pi
        turned = max(turned, float(np.abs(dy).max(initial=0.0)))
    return closest, np.array(track), turned


def test_walkers_step_around_a_prop_and_keep_walking():
    """A 0.6 m box turned 0.3 rad in the right half of a sidewalk: 30 walkers
    walking at it keep at least CLEARANCE - 2 cm from it and all get past it
    within 40 s; without the prop the same walkers walk through it."""
    rng = np.random.default_rng(1)
    p = _peds(30)
    c, yaw, half = _prop_on(p, 40.0, 0.6, 0.3, (0.3, 0.3))
    start = _walkers_behind(p, 40.0, rng)
    assert p.set_props(c[None], np.array([yaw]), half[None]) == 2  # both directions
    closest, track, turned = _run(p, c, yaw, half, 40.0)
    past = ~np.isnan(track[0]) & (
        np.isnan(track[-1]) | (np.nan_to_num(track[-1]) > 40.0 + 1.0)
    )
    progress = np.nanmax(track, axis=0) - start
    print(
        f"around a prop: closest {closest:.3f} m (clearance {CLEARANCE} m), "
        f"{past.sum()}/{p.n} past it, progress min {progress.min():.1f} m, "
        f"turned up to {turned:.2f} rad"
    )
    assert closest >= CLEARANCE - 0.02 and closest >= RADIUS
    assert past.all()  # nobody stuck behind it
    assert 0.2 < turned < 0.8  # they face the side step, never across the walkway
    # the same walkers without the prop: some walk through the box
    q = _peds(30)
    _walkers_behind(q, 40.0, np.random.default_rng(1))
    assert q.set_props(np.zeros((0, 3)), np.zeros(0), np.zeros((0, 2))) == 0
    without, _, straight = _run(q, c, yaw, half, 40.0)
    assert without == 0.0 and straight < 0.02, (without, straight)


def test_walkers_wait_before_a_prop_across_the_sidewalk():
    """A box across the whole sidewalk: no way around; the walkers stop
    CLEARANCE before it and stay there."""
    rng = np.random.default_rng(2)
    p = _peds(12)
    c, yaw, half = _prop_on(p, 40.0, 0.0, 0.0, (0.4, 1.8))
    _walkers_behind(p, 40.0, rng)
    assert p.set_props(c[None], np.array([yaw]), half[None]) == 2
    sa = float(p.props.sa[p.props.w == WALKWAY][0])
    assert not p.props.passable[p.props.w == WALKWAY][0]  # no way around
    closest, track, _ = _run(p, c, yaw, half, 30.0)
    print(f"wait: closest {closest:.3f} m, front walker at {np.nanmax(track):.2f} m")
    assert closest >= CLEARANCE - 0.02
    assert np.nanmax(track) <= sa + 1e-6  # nobody past the stop point
    assert np.isclose(np.nanmax(track[-1]), sa)  # the first one waits right there
    assert np.array_equal(np.isnan(track[-1]), np.isnan(track[0]))  # all still on it


SCENARIO = """\
<mujoco model="crate_on_sidewalk">
  <custom>
    <text name="mjtown" data='{{
      "name": "crate_on_sidewalk", "description": "A crate on a sidewalk.",
      "town": "Tiny", "placement": {{"x": {x:.4f}, "y": {y:.4f}, "yaw": {yaw:.4f}}}
    }}'/>
  </custom>
  <worldbody>
    <geom name="crate" class="static" type="box" size="0.35 0.3 0.4" pos="0 0 0.4"/>
  </worldbody>
</mujoco>
"""


def test_world_walkers_step_around_an_authored_prop(tmp_path):
    """An authored crate on a Tiny sidewalk, through ``World``: the snapshot's
    static prop becomes a walkway block; the town's walkers placed before it
    pass it at least CLEARANCE - 2 cm away within 25 s."""
    from scenarios.authoring.loader import load_scenario
    from sim.traffic import TrafficConfig
    from sim.types import Control
    from sim.world import World

    p = _peds(1)
    c, yaw, _ = _prop_on(p, 40.0, 0.6, 0.2, (0.35, 0.3))
    path = tmp_path / "crate.xml"
    path.write_text(
        SCENARIO.format(x=c[0], y=c[1], yaw=np.degrees(yaw)), encoding="utf-8"
    )
    scn = load_scenario(path)
    w = World(
        "Tiny",
        traffic=TrafficConfig(n_vehicles=0, n_pedestrians=8),
        mjcf_hooks=[scn.mjcf_hook],
    )
    try:
        w.reset(seed=0)
        scn.setup(w)
        snap = w.actors()
        k = snap.index("authored/crate_on_sidewalk/crate")
        assert not snap.moving[k]
        box_c, box_yaw, box_half = snap.pos[k], snap.yaw[k], snap.half_extent[k]
        np.testing.assert_allclose(box_half, (0.35, 0.3), atol=1e-6)
        peds = w.traffic.pedestrians
        assert peds.props is not None and peds.props.n == 2
        _walkers_behind(peds, 40.0, np.random.default_rng(3))
        closest, passed = np.inf, np.zeros(peds.n, dtype=bool)
        for _ in range(int(25.0 / w.config.control_dt)):
            w.step_physics(Control(brake=1.0))
            xy = w.traffic.pedestrians.pos[:, :2]
            closest = min(
                closest, float(_box_distance(xy, box_c, box_yaw, box_half).min())
            )
            passed |= (peds.walkway != WALKWAY) | (peds.s > 41.0)
        print(f"world: closest {closest:.3f} m, {passed.sum()}/{peds.n} past")
        assert closest >= CLEARANCE - 0.02 and passed.all()
    finally:
        w.close()
