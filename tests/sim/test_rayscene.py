"""The LiDAR-only ray scene gives the same hits as the full model, with fewer geoms."""

import numpy as np

from sim import suites
from sim.sensors.lidar import Lidar
from sim.types import Control
from sim.world import World


def _lidar(world):
    return [r for s in world._suites for _, r in s._others if isinstance(r, Lidar)][0]


def test_ray_scene_matches_the_full_model():
    world = World("Tiny", sensors=suites.lidar64())
    world.reset(seed=0, spawn=3)
    for _ in range(10):
        world.step_physics(Control(throttle=0.5, steer=0.2))
    lidar = _lidar(world)
    scene = lidar.scene
    assert scene is not None
    assert scene.model.ngeom < world.model.ngeom
    assert scene.model.nmesh == 0
    with_scene = lidar.sweep()
    full = Lidar(
        world.model,
        world.data,
        lidar.spec,
        lidar.site_id,
        world.model.geom_user[:, 0].astype(np.int32),
        lidar.exclude_body,
        lidar.labeler,
    )
    without = full.sweep()
    assert len(with_scene) == len(without) > 10_000
    assert np.array_equal(with_scene, without)
    lidar.method = full.method = "multiray"
    assert np.array_equal(lidar.sweep(), full.sweep())
    world.close()
