"""Agent interface: sensor rules per track, CARLA dict conversion, loading, the plan."""

import json
import math
import sys

import numpy as np
import pytest

from leaderboard import agents as ag
from leaderboard.agents import (
    AgentLoadError,
    AutonomousAgent,
    GpsPoint,
    downsample_route,
    load_agent,
    sensor_specs,
    validate_sensors,
)
from scenarios.routes import planner, suites
from sim.sensors.specs import SensorSpec
from tests._support.lb_cli import load, run_smoke, write_agent
from worlds.errors import InvalidSensorConfigError

RGB = "sensor.camera.rgb"


def spec(t=RGB, i="rgb", **kw):
    return SensorSpec(type=t, id=i, **kw)


def test_tracks_allow_their_types():
    depth = spec("sensor.camera.depth", "depth")
    seg = spec("sensor.camera.semantic_segmentation", "seg")
    base = [
        spec(),
        spec("sensor.lidar.ray_cast", "lidar"),
        spec("sensor.other.gnss", "gps"),
        spec("sensor.other.imu", "imu"),
        spec("sensor.speedometer", "v"),
    ]
    validate_sensors(base, "sensors")
    for extra in (depth, seg):
        with pytest.raises(InvalidSensorConfigError, match="on track 'sensors'"):
            validate_sensors([*base, extra], "sensors")
    validate_sensors([*base, depth, seg], "rgbd")
    sem = spec("sensor.lidar.ray_cast_semantic", "slidar")
    with pytest.raises(InvalidSensorConfigError, match="ray_cast_semantic"):
        validate_sensors([sem], "rgbd")
    validate_sensors([sem], "privileged")
    with pytest.raises(InvalidSensorConfigError, match="expected a track"):
        validate_sensors(base, "map")


def test_unique_ids_mount_radius_and_counts():
    with pytest.raises(InvalidSensorConfigError, match="unique sensor ids"):
        validate_sensors([spec(i="a"), spec(i="a")], "sensors")
    # 3 m from the origin: (1.8, 0, 2.4) is exactly 3.00 m; 2.41 is 3.008 m.
    validate_sensors([spec(x=1.8, y=0.0, z=2.4)], "sensors")
    with pytest.raises(InvalidSensorConfigError, match="within 3.0 m"):
        validate_sensors([spec(x=1.8, y=0.0, z=2.41)], "sensors")
    validate_sensors([spec(i=f"c{k}") for k in range(4)], "sensors")
    with pytest.raises(InvalidSensorConfigError, match="at most 4"):
        validate_sensors([spec(i=f"c{k}") for k in range(5)], "sensors")
    two_lidars = [
        spec("sensor.lidar.ray_cast", "l1"),
        spec("sensor.lidar.ray_cast_semantic", "l2"),
    ]
    with pytest.raises(InvalidSensorConfigError, match="kind 'lidar'"):
        validate_sensors(two_lidars, "privileged")
    with pytest.raises(InvalidSensorConfigError, match="at most 1"):
        validate_sensors(
            [spec("sensor.other.gnss", "g1"), spec("sensor.other.gnss", "g2")],
            "sensors",
        )


def test_carla_dicts_convert_left_handed_and_bad_entries_fail():
    (s,) = sensor_specs(
        [
            {
                "type": RGB,
                "id": "left",
                "x": 1.3,
                "y": -0.5,
                "z": 2.3,
                "yaw": -60.0,
                "width": 400,
                "height": 300,
                "fov": 100,
            }
        ]
    )
    assert (s.x, s.y, s.z, s.yaw) == (1.3, 0.5, 2.3, 60.0)
    assert s.width == 400 and s.fov == 100.0
    with pytest.raises(InvalidSensorConfigError, match="sensors\\(\\)\\[1\\]"):
        sensor_specs([s, "rgb"])
    with pytest.raises(InvalidSensorConfigError, match="a list"):
        sensor_specs({"type": RGB, "id": "x"})


def test_gps_point_reads_as_tuple_and_carla_dict():
    p = GpsPoint(48.1, 11.5, 520.0)
    assert p[0] == p["lat"] == p.lat == 48.1
    assert p["lon"] == 11.5 and p["z"] == p["alt"] == 520.0
    lat, lon, alt = p
    assert (lat, lon, alt) == (48.1, 11.5, 520.0)


def test_downsample_matches_the_planner_and_keeps_changes_and_the_last():
    suite = suites.load("smoke")
    for route in suite.routes:
        dense = planner.plan_route(route)
        keep = downsample_route(dense.as_pairs(), 50.0)
        assert keep == dense.downsample(50.0).tolist()
        opts = dense.options
        changes = [i for i in range(1, len(opts)) if opts[i] != opts[i - 1]]
        assert set(changes) <= set(keep)
        assert keep[0] == 0 and keep[-1] == len(dense) - 1
        gaps = np.diff(dense.s_cum[keep])
        assert gaps.max() <= 52.0  # > 50 m driven adds a point (1 m spacing)


def test_set_global_plan_stores_the_downsampled_plan():
    route = suites.load("smoke").routes[2]
    dense = planner.plan_route(route)
    a = AutonomousAgent("")
    pairs = dense.as_pairs()
    gps = [(GpsPoint(0.0, float(k), 0.0), o) for k, (_, o) in enumerate(pairs)]
    a.set_global_plan(gps, pairs)
    keep = dense.downsample(50.0).tolist()
    assert [g[0].lon for g in a._global_plan] == [float(k) for k in keep]
    assert len(a._global_plan_world_coord) == len(keep)
    x, y, z, yaw = a._global_plan_world_coord[-1][0]
    assert math.hypot(x - dense.points[-1, 0], y - dense.points[-1, 1]) == 0.0


def test_builtins_and_module_spec_load():
    assert load_agent("dummy") is ag.DummyAgent
    assert load_agent("constant") is ag.ConstantAgent
    assert load_agent("leaderboard.agents:ConstantAgent") is ag.ConstantAgent
    d = ag.DummyAgent("")
    specs = sensor_specs(d.sensors())
    validate_sensors(specs, d.track)
    assert [s.type for s in specs] == [
        "sensor.other.gnss",
        "sensor.other.imu",
        "sensor.speedometer",
    ]
    assert d.run_step({}, 0.0).throttle == 0.0


def test_constant_agent_reads_its_config(tmp_path):
    cfg = tmp_path / "c.json"
    cfg.write_text('{"throttle": 0.25, "steer": -0.1, "track": "rgbd"}')
    a = ag.ConstantAgent(str(cfg))
    c = a.run_step({}, 0.0)
    assert (c.steer, c.throttle, c.brake) == (-0.1, 0.25, 0.0)
    assert a.track == "rgbd"
    bad = tmp_path / "bad.json"
    bad.write_text("{throttle")
    with pytest.raises(ValueError, match="expected a JSON object"):
        ag.ConstantAgent(str(bad))


CARLA_STYLE = """
def get_entry_point():
    return "MyAgent"


class MyAgent(AutonomousAgent):
    def sensors(self):
        return [{"type": "sensor.other.gnss", "x": 0.0, "y": 0.0, "z": 0.0,
                 "id": "GPS"}]
"""


def test_file_agents_load_by_path_with_class_or_entry_point(tmp_path):
    f = write_agent(tmp_path / "my_agent.py", CARLA_STYLE)
    cls = load_agent(f"{f}:MyAgent")
    assert cls.__name__ == "MyAgent" and issubclass(cls, AutonomousAgent)
    assert load_agent(str(f)).__name__ == "MyAgent"  # get_entry_point()
    specs = sensor_specs(cls("").sensors())
    assert specs[0].id == "GPS"


def test_load_errors_name_the_spec_and_the_fix(tmp_path):
    with pytest.raises(AgentLoadError, match="built-in in"):
        load_agent("nosuchagent")
    with pytest.raises(AgentLoadError, match="existing agent file"):
        load_agent(str(tmp_path / "missing.py") + ":A")
    with pytest.raises(AgentLoadError, match="importable module"):
        load_agent("no_such_pkg_xyz.mod:A")
    boom = tmp_path / "boom.py"
    boom.write_text("raise ImportError('needs torch')\n")
    with pytest.raises(AgentLoadError, match="raised ImportError: needs torch"):
        load_agent(f"{boom}:A")
    assert not any("boom" in m for m in sys.modules)
    f = write_agent(tmp_path / "ok.py", CARLA_STYLE)
    with pytest.raises(AgentLoadError, match="a class 'Nope'.*MyAgent"):
        load_agent(f"{f}:Nope")
    with pytest.raises(AgentLoadError, match="agent class with run_step"):
        load_agent(f"{f}:get_entry_point")


def test_camera_pixel_budget_refuses_four_4096_cameras_in_one_line(tmp_path):
    hd = [spec(i=f"c{k}", width=1920, height=1080) for k in range(4)]
    validate_sensors(hd, "sensors")  # exactly ag.MAX_CAMERA_PIXELS
    assert ag.MAX_CAMERA_PIXELS == 8_294_400
    big = [spec(i=f"c{k}", width=4096, height=4096) for k in range(4)]
    with pytest.raises(InvalidSensorConfigError) as e:
        validate_sensors(big, "sensors")
    assert str(e.value) == (
        "expected at most 8294400 camera pixels per step in all: got 67108864 "
        "(4 camera(s), the largest 'c0' 4096x4096); to fix, lower the resolution "
        "or drop cameras"
    )
    # Through the CLI: the entry is Rejected at the first route, before any render.
    cfg = tmp_path / "agent.json"
    cams = [{"type": RGB, "id": f"cam{k}", "width": 4096, "height": 4096}
            for k in range(4)]  # fmt: skip
    cfg.write_text(json.dumps({"sensors": cams}))
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, "--agent-config", str(cfg))
    assert p.returncode == 1
    d = load(ckpt)
    assert d["entry_status"] == "Rejected"
    (rec,) = d["_checkpoint"]["records"]
    assert rec["status"] == "Failed - Agent's sensors were invalid"
    assert rec["message"].startswith("expected at most 8294400 camera pixels")
    assert "\n" not in rec["message"]
