"""DrivingDataset on hand-written route folders (real PNG/JSON/NPY files)."""

import math

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from policy.collect.writer import FrameWriter, write_done  # noqa: E402
from policy.data import layout  # noqa: E402
from policy.data.dataset import DrivingDataset, command_index  # noqa: E402


def _meas(x, y, theta, xc, yc, command=4, speed=2.0, **kw):
    m = {k: 0 for k in layout.MEASUREMENT_KEYS}
    m.update(x=x, y=y, theta=theta, speed=speed, x_command=xc, y_command=yc)
    m.update(command=command, steer=0.1, throttle=0.5, brake=0.0, weather={})
    m.update(kw)
    return m


def _route(root, name, n, step, theta, command=4, done=True, rng=None):
    """A drive along ``step`` per frame (metric frame) with a target 10 m right."""
    rng = rng or np.random.default_rng(0)
    rd = root / "Town01_tiny" / name
    w = FrameWriter(rd)
    right = np.array([-math.sin(theta), math.cos(theta)]) if theta == theta else None
    for i in range(n):
        p = np.asarray(step, float) * i + np.array([100.0, -40.0])
        tp = p + 10.0 * (right if right is not None else np.array([0.0, 1.0]))
        rgb = rng.integers(0, 256, (300, 400, 3), dtype=np.uint8)
        depth = rng.uniform(0.5, 999.0, (300, 400)).astype(np.float32)
        seg = rng.integers(0, 28, (300, 400)).astype(np.uint8)
        lidar = np.array([[10.0, -2.0, -2.4, 7.0]] * 3, np.float32)
        m = _meas(p[0], p[1], theta, tp[0], tp[1], command=command,
                  is_red_light_present=int(i == 1), brake=float(i == 1))  # fmt: skip
        w.write(i, rgb, depth, seg, lidar, m)
    if done:
        w.write_done({"frames": n})
    else:
        w.close()
    return rd


@pytest.fixture(scope="module")
def data_root(tmp_path_factory):
    root = tmp_path_factory.mktemp("data")
    _route(root, "north_route0_rep0", 7, (1.0, 0.0), 0.0)  # 2 m/s north, 0.5 s
    _route(root, "east_route1_rep0", 6, (0.0, 1.0), math.pi / 2, command=-1)
    _route(root, "open_route2_rep0", 9, (1.0, 0.0), 0.0, done=False)
    return root


def test_items_shapes_dtypes(data_root):
    ds = DrivingDataset(data_root, image_size=128, with_lidar=True)
    assert len(ds) == (7 - 4) + (6 - 4)  # the open route is ignored
    it = ds[0]
    shapes = {k: tuple(v.shape) for k, v in it.items()}
    assert shapes == {
        "rgb": (3, 128, 128), "depth": (1, 128, 128), "seg": (128, 128),
        "lidar": (2, 256, 256), "speed": (1,), "target_point": (2,), "command": (),
        "waypoints": (4, 2), "steer": (), "throttle": (), "brake": (),
        "red_light": (), "stop_sign": (),
    }  # fmt: skip
    assert it["rgb"].dtype == torch.float32 and float(it["rgb"].max()) <= 255.0
    assert it["depth"].dtype == torch.float32 and it["seg"].dtype == torch.int64
    assert it["command"].dtype == torch.int64 and it["waypoints"].dtype == torch.float32
    assert int(it["seg"].min()) == -1 and int(it["seg"].max()) == 22  # 23..27 -> -1
    assert 0.5 <= float(it["depth"].min()) and float(it["depth"].max()) <= 999.0
    assert float(it["lidar"].sum()) == pytest.approx(3 / 5)
    batch = torch.utils.data.default_collate([ds[0], ds[1]])
    assert tuple(batch["rgb"].shape) == (2, 3, 128, 128)


def test_waypoints_target_and_labels(data_root):
    ds = DrivingDataset(data_root, image_size=64)
    want = [[0.0, 1.0], [0.0, 2.0], [0.0, 3.0], [0.0, 4.0]]
    for i, (_, t) in enumerate(ds.samples):
        it = ds[i]
        np.testing.assert_allclose(it["waypoints"].numpy(), want, atol=1e-5)
        np.testing.assert_allclose(it["target_point"].numpy(), [10.0, 0.0], atol=1e-5)
        assert float(it["speed"][0]) == 2.0
        assert int(it["command"]) == 3  # LANEFOLLOW 4 -> 3, VOID -1 -> 3
        assert float(it["red_light"]) == float(t == 1) == float(it["brake"])
        assert float(it["steer"]) == pytest.approx(0.1)
    got = [command_index(c) for c in (1, 2, 3, 4, 5, 6, -1, 0)]
    assert got == [0, 1, 2, 3, 4, 5, 3, 3]


def test_cache_returns_same_arrays_and_pred_len(data_root):
    ds = DrivingDataset(data_root / "Town01_tiny" / "north_route0_rep0", 64, pred_len=3)
    assert len(ds) == 7 - 3
    a, b = ds[2], ds[2]
    assert torch.equal(a["rgb"], b["rgb"]) and len(ds._cache) == 1
    assert tuple(a["waypoints"].shape) == (3, 2)


def test_nan_theta_is_zero(tmp_path):
    rd = tmp_path / "Town01_tiny" / "nan_route0_rep0"
    (rd / "measurements").mkdir(parents=True)
    import json

    for i in range(5):
        th = float("nan") if i == 0 else 0.0
        m = _meas(float(i), 0.0, th, 0.0, 10.0)
        (rd / "measurements" / f"{i:04d}.json").write_text(json.dumps(m))
    write_done(rd, {"frames": 5})
    ds = DrivingDataset(tmp_path, 64)
    np.testing.assert_allclose(ds._wp[0], [[0, 1], [0, 2], [0, 3], [0, 4]], atol=1e-6)
    np.testing.assert_allclose(ds._tp[0], [10.0, 0.0], atol=1e-6)


def test_no_data_is_a_clear_error(tmp_path):
    with pytest.raises(ValueError, match="policy collect"):
        DrivingDataset(tmp_path, 64)


def _wait_route(root, n_drive=3, n_wait=12, n_go=5):
    """Drive 2 m/frame, stand at a red light for ``n_wait`` frames, drive on."""
    rd = root / "Town01_tiny" / "wait_route0_rep0"
    w = FrameWriter(rd)
    rgb = np.zeros((300, 400, 3), np.uint8)
    depth = np.full((300, 400), 20.0, np.float32)
    seg = np.zeros((300, 400), np.uint8)
    x = 100.0
    for i in range(n_drive + n_wait + n_go):
        waiting = n_drive <= i < n_drive + n_wait
        m = _meas(x, -40.0, 0.0, x + 20.0, -40.0, speed=0.0 if waiting else 4.0,
                  brake=float(waiting), is_red_light_present=int(waiting))  # fmt: skip
        w.write(i, rgb, depth, seg, None, m)
        if not waiting or i == n_drive + n_wait - 1:
            x += 2.0
    w.write_done({"frames": n_drive + n_wait + n_go})
    return rd


def test_stationary_waits_thinned_one_in_n(tmp_path):
    _wait_route(tmp_path)  # 20 frames, 16 samples (pred_len 4)
    full = DrivingDataset(tmp_path, 32)
    thin = DrivingDataset(tmp_path, 32, stationary_keep=4)
    assert len(full) == 16 and full.dropped == 0
    frames = [t for _, t in thin.samples]
    # frames 3..14 stand; 3 starts the wait (kept); 11..14 see the ego move off
    # within 4 frames (their waypoints leave it: kept); redundant 4..10 -> 1 in 4
    assert frames == [0, 1, 2, 3, 7, 11, 12, 13, 14, 15]
    assert thin.dropped == 6
    assert DrivingDataset(tmp_path, 32, stationary_keep=4).samples == thin.samples
    b = thin.brake_labels()
    assert b.tolist() == [0, 0, 0, 1, 1, 1, 1, 1, 1, 0]
    with pytest.raises(ValueError, match="stationary_keep"):
        DrivingDataset(tmp_path, 32, stationary_keep=0)
