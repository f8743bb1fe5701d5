"""The grid LiDAR against ``mj_multiRay`` in towns with traffic, in numbers.

At several instants of a drive (NPC vehicles, pedestrians, a second ego in view) the
grid caster must hit the same geom as ``mj_multiRay`` on every ray (so classes are
identical) at a distance within 1e-6 m, and full sweeps (noise, ground labels) must
agree point for point.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from sim import suites
from sim.lane_follower import LaneFollower
from sim.sensors.lidar import Lidar
from sim.traffic import TrafficConfig
from sim.world import World
from worlds.semantics import SemanticClass as C


def _lidars(world: World) -> list[Lidar]:
    return [r for s in world._suites for _, r in s._others if isinstance(r, Lidar)]


def _compare(lidar: Lidar) -> dict[int, int]:
    """Assert grid == mj_multiRay for this instant; return hits per class."""
    g, d = (a.copy() for a in lidar.cast("grid"))
    assert lidar.last_method == "grid"
    pairs = lidar.last_pairs
    ref_g, ref_d = (a.copy() for a in lidar.cast("multiray"))
    assert np.array_equal(g, ref_g)
    hit = g >= 0
    assert hit.sum() > 10_000
    assert np.abs(d[hit] - ref_d[hit]).max() < 1e-6
    # a few pairs per ray (an NPC right under the sensor: 3.5), not rays x geoms
    assert pairs < 4 * lidar.grid.n
    cls = lidar.geom_class[g[hit]]
    return {int(c): int((cls == c).sum()) for c in np.unique(cls)}


def _same_sweeps(world: World, lidar: Lidar) -> None:
    """Full sweeps with noise and ground labels agree between the two casters."""
    spec = dataclasses.replace(lidar.spec, noise_std=0.02)
    out = []
    for method in ("grid", "multiray"):
        one = Lidar(world.model, world.data, spec, lidar.site_id, lidar.geom_class,
                    lidar.exclude_body, lidar.labeler, np.random.default_rng(3),
                    scene=lidar.scene, method=method)  # fmt: skip
        out.append(one.sweep())
    a, b = out
    assert a.shape == b.shape and a.shape[0] > 10_000
    assert np.array_equal(a[:, 3], b[:, 3])
    assert np.abs(a[:, :3] - b[:, :3]).max() < 1e-4
    assert {C.ROAD, C.SIDEWALK} <= set(a[:, 3].astype(int).tolist())


def _drive(world: World, steps: int) -> None:
    drivers = [LaneFollower(world.road_map, np.random.default_rng(i))
               for i in range(len(world.egos))]  # fmt: skip
    for _ in range(steps):
        world.advance([f(e.state()) for f, e in zip(drivers, world.egos, strict=True)])


def test_tiny_with_traffic_and_two_egos():
    traffic = TrafficConfig(n_vehicles=12, n_pedestrians=12)
    with World("Tiny", sensors=suites.lidar64(), n_egos=2, traffic=traffic) as world:
        world.reset(seed=0, spawn=[0, 1])
        seen: dict[int, int] = {}
        other_ego = 0
        for _ in range(3):
            _drive(world, 30)
            for lidar, ego in zip(_lidars(world), world.egos[::-1], strict=True):
                for c, k in _compare(lidar).items():
                    seen[c] = seen.get(c, 0) + k
                g = lidar.cast("grid")[0]
                body = lidar.scene.model.geom_bodyid[g[g >= 0]]
                other_ego += int((body == ego.chassis_body_id).sum())
                own = lidar.exclude_body
                assert not (body == own).any()
        assert seen.get(C.VEHICLE, 0) > 200 and seen.get(C.PEDESTRIAN, 0) > 20
        assert other_ego > 50  # each ego's LiDAR sees the other's chassis
        _same_sweeps(world, _lidars(world)[0])


@pytest.fixture(scope="module")
def town05():
    with World("Town05", sensors=suites.lidar64(), traffic=TrafficConfig()) as world:
        yield world


# spawn 180: an NPC stands right under the sensor (2 m away)
@pytest.mark.parametrize("spawn, drive", [(0, 40), (120, 0), (180, 0)])
def test_town05_with_traffic(town05, spawn, drive):
    town05.reset(seed=0, spawn=spawn)
    _drive(town05, drive)
    (lidar,) = _lidars(town05)
    seen = _compare(lidar)
    assert seen.get(C.VEHICLE, 0) > 100
    assert seen.get(C.BUILDING, 0) > 1_000
    if spawn != 180:
        assert seen.get(C.PEDESTRIAN, 0) > 20
    if spawn == 0:
        _same_sweeps(town05, lidar)
