"""CARLA compatibility: the carla stand-in, autonomous_agent, and a CARLA agent file."""

import importlib
import math
import os
import subprocess
import sys

import pytest

from leaderboard import agents as ag
from leaderboard.autoagents import autonomous_agent
from leaderboard.autoagents.autonomous_agent import Track
from tests._support.lb_cli import REPO, cmd, load

CARLA_AGENT = REPO / "tests" / "leaderboard" / "fixtures" / "carla_agent.py"


@pytest.fixture(scope="module")
def carla():
    assert ag.use_carla_shim()  # no real CARLA here: the stand-in
    mod = importlib.import_module("carla")
    assert mod.__file__ == str(ag.CARLA_SHIM_DIR / "carla" / "__init__.py")
    return mod


def test_vehicle_control_defaults_and_fields(carla):
    c = carla.VehicleControl()
    assert (c.throttle, c.steer, c.brake, c.hand_brake, c.reverse) == (
        0.0, 0.0, 0.0, False, False,
    )  # fmt: skip
    c = carla.VehicleControl(0.5, -0.25, 0.0, True)  # CARLA's positional order
    assert (c.throttle, c.steer, c.brake, c.hand_brake) == (0.5, -0.25, 0.0, True)
    assert c.manual_gear_shift is False and c.gear == 0


def test_transform_rotates_like_carla(carla):
    # yaw 90 deg (left-handed: x forward turns to +y, i.e. right): forward is +y.
    t = carla.Transform(carla.Location(10.0, 20.0, 1.0), carla.Rotation(yaw=90.0))
    f = t.get_forward_vector()
    assert (round(f.x, 12), round(f.y, 12), round(f.z, 12)) == (0.0, 1.0, 0.0)
    p = t.transform(carla.Location(2.0, 0.0, 0.0))  # 2 m ahead
    assert (round(p.x, 9), round(p.y, 9), round(p.z, 9)) == (10.0, 22.0, 1.0)
    r = carla.Rotation(pitch=30.0, yaw=0.0, roll=0.0)
    f = r.get_forward_vector()
    assert math.isclose(f.x, math.sqrt(3) / 2) and math.isclose(f.z, 0.5)
    u = carla.Rotation(roll=90.0).get_up_vector()
    assert (round(u.x, 12), round(u.y, 12), round(u.z, 12)) == (0.0, 1.0, 0.0)
    a, b = carla.Location(0.0, 3.0, 0.0), carla.Location(4.0, 0.0, 12.0)
    assert a.distance(b) == 13.0 and a.distance_2d(b) == 5.0
    v = (b - a) * 2.0
    assert isinstance(v, carla.Location) and (v.x, v.y, v.z) == (8.0, -6.0, 24.0)
    assert carla.Vector3D(3.0, 4.0, 0.0).make_unit_vector().x == 0.6


def test_autonomous_agent_is_carla_shaped():
    assert autonomous_agent.AutonomousAgent is ag.AutonomousAgent
    assert Track.SENSORS == "sensors" and {"sensors": 1}[Track.SENSORS] == 1
    assert str(Track.RGBD) == "rgbd" and f"{Track.PRIVILEGED}" == "privileged"
    assert Track.MAP.value == "map" and "map" not in ag.TRACKS

    class A(autonomous_agent.AutonomousAgent):
        def setup(self, path_to_conf_file):
            self.conf = path_to_conf_file
            self.track = Track.SENSORS

    a = A("cfg.json")  # CARLA: Agent(path_to_conf_file) calls setup
    assert a.conf == "cfg.json" and a._global_plan is None
    assert a.get_ros_version() == -1


class SetupOnly:
    """An agent class that does not subclass AutonomousAgent: no __init__ args."""

    def setup(self, path):
        self.path = path

    def run_step(self, input_data, timestamp):
        return None


def test_construct_agent_calls_carla_style_and_keeps_setup_only_classes():
    a = ag.construct_agent(SetupOnly, "x.json")
    assert isinstance(a, SetupOnly) and a.path == "x.json"
    c = ag.construct_agent(ag.ConstantAgent, "")
    assert c.config_path == "" and c.control.throttle == 0.5


def test_speedometer_reads_as_carla_dict():
    import numpy as np

    v = ag.carla_reading("sensor.speedometer", np.array([3.25]))
    assert v == {"speed": 3.25} and type(v["speed"]) is float
    arr = np.zeros(3)
    assert ag.carla_reading("sensor.other.gnss", arr) is arr


def test_carla_agent_file_completes_smoke_unchanged_without_mujoco_gl(tmp_path):
    env = {k: v for k, v in os.environ.items()
           if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}  # fmt: skip
    env["PYTHONPATH"] = str(REPO)
    ckpt = tmp_path / "r.json"
    p = subprocess.run(
        cmd("run", "--routes", "smoke", "--agent", str(CARLA_AGENT),
            "--checkpoint", str(ckpt), "-q"),
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    d = load(ckpt)
    recs = d["_checkpoint"]["records"]
    # A blind plan follower in traffic: it reaches every route's end.
    assert [r["status"] for r in recs] == ["Completed"] * 3
    assert [r["scores"]["score_route"] for r in recs] == [100.0] * 3
    assert d["sensors"] == ["carla_camera", "carla_gnss", "carla_imu",
                            "carla_speedometer"]  # fmt: skip
    assert d["track"] == "sensors" and d["entry_status"] == "Finished"
    assert "carla" not in sys.modules or sys.modules["carla"].__file__.startswith(
        str(ag.CARLA_SHIM_DIR)
    )
