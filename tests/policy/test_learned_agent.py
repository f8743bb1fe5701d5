"""Learned leaderboard agents and task-wise evaluation, on real checkpoints."""

import json
import math

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from leaderboard.agents import (  # noqa: E402
    GpsPoint,
    Track,
    load_agent,
    sensor_specs,
    validate_sensors,
)
from policy import evaluate as ev  # noqa: E402
from policy.agents.learned import AgentConfigError, read_agent_config  # noqa: E402
from policy.models import build_model  # noqa: E402
from policy.train.checkpoint import save_checkpoint  # noqa: E402
from scenarios.routes.planner import RoadOption  # noqa: E402
from sim.sensors import specs as S  # noqa: E402
from worlds.roadmap import GeoReference  # noqa: E402


@pytest.fixture(scope="module")
def aim_ckpt(tmp_path_factory):
    torch.manual_seed(0)
    model = build_model("aim", preset="cpu", image_size=64)
    path = tmp_path_factory.mktemp("ckpt") / "aim.pth"
    save_checkpoint(path, model, loss_weights=None, epoch=0)
    return path


def _plan(points_xy):
    geo = GeoReference()
    xyz = np.c_[np.asarray(points_xy, float), np.zeros(len(points_xy))]
    gps = geo.to_geodetic(xyz)
    opt = RoadOption.LANEFOLLOW
    return (
        [(GpsPoint(*map(float, g)), opt) for g in gps],
        [((float(x), float(y), 0.0, 0.0), opt) for x, y, _ in xyz],
    )


def _inputs(yaw_compass=0.0, speed=3.0, xy=(0.0, 0.0), seed=0):
    rng = np.random.default_rng(seed)
    gps = GeoReference().to_geodetic(np.array([xy[0], xy[1], 0.0]))
    imu = np.zeros(7)
    imu[-1] = yaw_compass
    return {
        "rgb": (0, rng.integers(0, 255, (300, 400, 3), dtype=np.uint8)),
        "gps": (0, gps),
        "imu": (0, imu),
        "speed": (0, {"speed": float(speed)}),
    }


def test_agent_config_errors_are_one_line(tmp_path):
    with pytest.raises(AgentConfigError, match="expected --agent-config"):
        read_agent_config("")
    with pytest.raises(AgentConfigError, match="does not exist"):
        read_agent_config(str(tmp_path / "none.pth"))
    bad = tmp_path / "a.json"
    bad.write_text('{"policy": "one_of"}')
    with pytest.raises(AgentConfigError, match='field "checkpoint"'):
        read_agent_config(str(bad))


def test_json_config_resolves_relative_checkpoint(aim_ckpt):
    cfg = aim_ckpt.parent / "agent.json"
    cfg.write_text(json.dumps({"checkpoint": aim_ckpt.name, "model_every": 2}))
    got = read_agent_config(str(cfg))
    assert got["checkpoint"] == str(aim_ckpt.resolve()) and got["model_every"] == 2


def test_aim_agent_sensors_target_point_and_control(aim_ckpt):
    agent = load_agent("aim")(str(aim_ckpt))
    assert agent.track == Track.SENSORS
    specs = sensor_specs(agent.sensors())
    validate_sensors(specs, agent.track)  # the sensors track accepts its suite
    kinds = sorted(s.type for s in specs)
    assert kinds == sorted([S.CAMERA_RGB, S.GNSS, S.IMU, S.SPEEDOMETER])
    rgb = next(s for s in specs if s.type == S.CAMERA_RGB)
    assert (rgb.width, rgb.height, rgb.fov, rgb.x, rgb.z) == (400, 300, 100, 1.3, 2.3)
    # A straight plan north, points every 30 m: CARLA's downsampling (>= 50 m)
    # keeps (0, 0) and the end (0, 90); the ego at the origin facing north.
    gps, world = _plan([(0.0, 0.0), (0.0, 30.0), (0.0, 60.0), (0.0, 90.0)])
    agent.set_global_plan(gps, world)
    c = agent.run_step(_inputs(yaw_compass=0.0), 0.0)
    assert all(math.isfinite(v) for v in (c.steer, c.throttle, c.brake))
    assert -1.0 <= c.steer <= 1.0 and 0.0 <= c.throttle <= 0.75
    tx, ty = agent.debug["target"]
    assert tx == pytest.approx(0.0, abs=0.05)  # straight ahead: nothing lateral
    assert ty == pytest.approx(90.0, abs=0.05)  # the next kept point, 90 m ahead
    # Facing east (compass pi/2) the same point is 90 m to the LEFT (x < 0).
    agent2 = load_agent("aim")(str(aim_ckpt))
    agent2.set_global_plan(gps, world)
    agent2.run_step(_inputs(yaw_compass=math.pi / 2), 0.0)
    tx, ty = agent2.debug["target"]
    assert tx == pytest.approx(-90.0, abs=0.05) and ty == pytest.approx(0.0, abs=0.05)


def test_agent_refuses_another_models_checkpoint(aim_ckpt):
    with pytest.raises(AgentConfigError, match="expected a tf checkpoint: got aim"):
        load_agent("tf")(str(aim_ckpt))


def test_model_every_reuses_outputs_between_network_runs(aim_ckpt, tmp_path):
    cfg = tmp_path / "every.json"
    cfg.write_text(json.dumps({"checkpoint": str(aim_ckpt), "model_every": 3}))
    agent = load_agent("aim")(str(cfg))
    gps, world = _plan([(0.0, 0.0), (0.0, 20.0), (0.0, 40.0)])
    agent.set_global_plan(gps, world)
    runs = []
    for k in range(6):
        agent.run_step(_inputs(seed=k), 0.05 * k)
        runs.append(agent.last_out["waypoints"].copy())
    assert np.array_equal(runs[0], runs[1]) and np.array_equal(runs[1], runs[2])
    assert not np.array_equal(runs[2], runs[3])  # new images at tick 3
    # the camera renders only on the network's ticks: 20 Hz / 3
    rgb = next(s for s in sensor_specs(agent.sensors()) if s.type == S.CAMERA_RGB)
    assert rgb.rate_hz == pytest.approx(20.0 / 3.0)
    plain = load_agent("aim")(str(aim_ckpt))
    rgb = next(s for s in sensor_specs(plain.sensors()) if s.type == S.CAMERA_RGB)
    assert rgb.rate_hz == 0.0  # 0: refreshed on every tick


def test_seg_iou_and_flag_accuracy_numbers():
    labels = np.zeros((1, 2, 2), np.int64)
    labels[0, 0, 0] = 1
    probs = np.zeros((1, 23, 2, 2))
    probs[0, 0] = 0.9  # class 0 predicted everywhere: right on 3 pixels
    # intersection 3 (class 0), union 4 (class 0) + 1 (class 1 truth) = 5
    assert ev.seg_iou(probs, labels)[0] == pytest.approx(3 / 5)
    labels[0, 0, 0] = -1  # ignored pixel: no truth class there
    assert ev.seg_iou(probs, labels)[0] == pytest.approx(3 / 4)
    acc = ev.flag_accuracy(np.array([0.2, 0.7, 0.6, 1.6]), np.array([0, 0, 1, 1]))
    assert acc.tolist() == [1.0, 0.0, 1.0, 0.0]


def test_summary_mean_and_std_over_runs(tmp_path):
    runs = {
        "run1": {"wp_mae": np.array([1.0, 3.0])},
        "run2": {"wp_mae": np.array([4.0])},
        "run3": {"wp_mae": np.array([5.0, 7.0])},
    }
    table = ev.summarise(runs)
    assert table["runs"]["run1"]["wp_mae"] == 2.0
    assert table["mean"]["wp_mae"] == pytest.approx((2 + 4 + 6) / 3)
    assert table["std"]["wp_mae"] == pytest.approx(2.0)  # sample std of 2, 4, 6
    assert table["std_over"] == "runs"
    one = ev.summarise({"r": {"wp_mae": np.array([1.0, 3.0])}})
    assert one["std"]["wp_mae"] == pytest.approx(math.sqrt(2.0))
    paths = ev.write_reports(table, tmp_path, "aim")
    lines = paths[1].read_text().splitlines()
    assert lines[0] == "run,frames,wp_mae" and lines[-2].startswith("mean,,4.0")


def test_cilrs_agent_sets_up_and_drives_on_its_own_controls(tmp_path):
    torch.manual_seed(0)
    path = tmp_path / "cilrs.pth"
    save_checkpoint(path, build_model("cilrs", "cpu", image_size=64), loss_weights=None,
                    epoch=0)  # fmt: skip
    agent = load_agent("cilrs")(str(path))
    assert agent.pid is None and agent.cw is None
    gps, world = _plan([(0.0, 0.0), (0.0, 60.0)])
    agent.set_global_plan(gps, world)
    c = agent.run_step(_inputs(), 0.0)
    out = agent.last_out["controls"]
    assert c.steer == pytest.approx(float(out[0])) and c.throttle == pytest.approx(
        float(out[1])
    )
