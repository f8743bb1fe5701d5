"""World API: every town loads with the ego and steps 10 s with zero MuJoCo warnings."""

import mujoco
import numpy as np
import pytest

from sim.config import SimConfig
from sim.types import Control
from sim.world import World
from worlds import catalog
from worlds.errors import TimestepError, WorldNotFoundError
from worlds.towns import TOWN_NAMES


def _random_controls(rng, n):
    # Quasi-random but drivable: smooth steer, mostly throttle, sometimes brake.
    steer = np.clip(np.cumsum(rng.normal(0, 0.15, n)), -1, 1)
    throttle = rng.uniform(0, 1, n)
    brake = (rng.uniform(0, 1, n) < 0.15).astype(float)
    return [
        Control(float(s), float(t), float(b))
        for s, t, b in zip(steer, throttle, brake, strict=True)
    ]


@pytest.mark.parametrize("town", TOWN_NAMES)
def test_town_steps_10s_without_warnings(town):
    xml = catalog.ensure_built(town)
    assert mujoco.MjModel.from_xml_path(str(xml)).ngeom > 0
    world = World(town)
    rng = np.random.default_rng(0)
    for spawn in (0, len(world.road_map.spawn_points) // 2):
        world.reset(seed=0, spawn=spawn)
        for c in _random_controls(rng, 100):  # 100 x 0.05 s = 5 s
            world.step_physics(c)
        assert world.time == pytest.approx(5.0)
        assert world.warnings() == {}
        assert np.isfinite(world.data.qpos).all()
    world.close()


def test_same_seed_same_trajectory_bit_for_bit():
    def trajectory():
        world = World("Tiny")
        world.reset(seed=3, spawn=1)
        rng = np.random.default_rng(3)
        out = []
        for c in _random_controls(rng, 80):
            world.step_physics(c)
            out.append(world.data.qpos.copy())
        world.close()
        return np.array(out)

    a, b = trajectory(), trajectory()
    assert a.shape[0] == 80
    assert np.array_equal(a, b)


def test_static_kinematics_once_changes_no_physics_contact_or_render():
    """World turns on MuJoCo's sleep mode (static geoms' kinematics once) with no
    tree allowed to sleep: the same states, geom poses, contacts and pixels as
    the plain model, with traffic pushing NPCs into the ego."""
    from sim.sensors import SensorSpec
    from sim.traffic import TrafficConfig

    spec = SensorSpec(type="sensor.camera.semantic_segmentation", id="seg",
                      width=64, height=48)  # fmt: skip

    def run(sleep: bool):
        world = World("Tiny", sensors=[spec], traffic=TrafficConfig(n_vehicles=6))
        m = world.model
        assert m.opt.enableflags & mujoco.mjtEnableBit.mjENBL_SLEEP
        assert (m.tree_sleep_policy == mujoco.mjtSleepPolicy.mjSLEEP_NEVER).all()
        if not sleep:
            m.opt.enableflags &= ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
        world.reset(seed=2, spawn=0)
        ego = world.ego.state()
        lane, s, _ = world.road_map.locate(ego.position[:2], ego.yaw)
        v = world.traffic.vehicles
        v.place(0, lane, s + 0.5 * (4.9 + v.length[0]) + 2.0)  # 2 m ahead
        q, g, contacts = [], [], 0
        for _ in range(200):  # full throttle into its rear
            obs = world.step(Control(throttle=1.0))
            q.append(world.data.qpos.copy())
            g.append(world.data.geom_xpos.copy())
            contacts += len(obs.contacts)
        seg = obs.sensors["seg"].copy()
        world.close()
        return np.array(q), np.array(g), contacts, seg

    a, b = run(True), run(False)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert a[2] == b[2] > 0
    assert np.array_equal(a[3], b[3])


def test_reset_restores_the_spawn_pose():
    world = World("Tiny")
    obs0 = world.reset(seed=0, spawn=2)
    for _ in range(40):
        world.step_physics(Control(throttle=1.0, steer=0.3))
    obs1 = world.reset(seed=0, spawn=2)
    assert np.allclose(obs0.ego.position, obs1.ego.position, atol=1e-9)
    sp = world.road_map.spawn_points[2]
    assert obs1.ego.position[0] == pytest.approx(sp.x, abs=0.05)
    assert obs1.ego.position[1] == pytest.approx(sp.y, abs=0.05)
    assert obs1.ego.yaw == pytest.approx(sp.yaw, abs=0.01)
    world.close()


def test_control_rate_is_an_integer_number_of_substeps():
    assert SimConfig(control_dt=0.05, physics_dt=0.01).substeps == 5
    assert SimConfig(control_dt=0.05, physics_dt=0.005).substeps == 10
    with pytest.raises(TimestepError, match="control_dt=0.05 s, physics_dt=0.03 s"):
        SimConfig(control_dt=0.05, physics_dt=0.03)


def test_unknown_town_names_the_choices():
    with pytest.raises(WorldNotFoundError, match="Town05"):
        World("Town99")


@pytest.mark.render
def test_world_weather_changes_rgb_but_not_segmentation():
    from scenarios.weather import load
    from sim import suites

    frames = {}
    for name in ("ClearNoon", "HardRainNoon"):
        world = World("Tiny", sensors=suites.paper_cameras(), weather=load(name))
        obs = world.reset(seed=0, spawn=8)
        frames[name] = obs.sensors
        world.close()
    clear, rain = frames["ClearNoon"], frames["HardRainNoon"]
    assert np.array_equal(clear["seg"], rain["seg"])
    assert np.array_equal(clear["depth"], rain["depth"])
    assert rain["rgb"].std() < 0.8 * clear["rgb"].std()  # rain and fog flatten it
