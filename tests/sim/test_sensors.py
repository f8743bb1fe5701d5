"""Sensor specs, cameras, GNSS / IMU / speedometer, rates and noise, in numbers."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from sim.sensors import (
    SensorSpec,
    SensorSuite,
    carla_depth_decode,
    carla_depth_encode,
    from_carla,
    mount_sensors,
    sensor_rotation,
)
from tests._support.sensor_worlds import build, project, set_pose
from worlds.errors import InvalidSensorConfigError
from worlds.roadmap import GeoReference
from worlds.semantics import SemanticClass as C

RGB = "sensor.camera.rgb"
DEPTH = "sensor.camera.depth"
SEG = "sensor.camera.semantic_segmentation"
M_PER_DEG_LAT = 6378135.0 * math.pi / 180.0  # CARLA's sphere: 111319.5 m per degree


def cams(**kw):
    return [
        SensorSpec(type=RGB, id="rgb", **kw),
        SensorSpec(type=DEPTH, id="depth", **kw),
        SensorSpec(type=SEG, id="seg", **kw),
    ]


def suite_or_skip(model, data, specs, **kw) -> SensorSuite:
    try:
        return SensorSuite(model, data, specs, **kw)
    except (mujoco.FatalError, RuntimeError, AttributeError, ImportError) as exc:
        pytest.skip(f"no GL context: {exc}")


# ------------------------------------------------------------------------ specs
def test_paper_defaults_and_fovy():
    s = SensorSpec(type=RGB, id="rgb")
    assert (s.x, s.y, s.z, s.width, s.height, s.fov) == (1.3, 0.0, 2.3, 400, 300, 100.0)
    assert s.rate_hz == 0.0
    assert s.fovy == pytest.approx(
        math.degrees(2 * math.atan(math.tan(math.radians(50)) * 0.75)), abs=1e-12
    )
    assert s.fovy == pytest.approx(83.58, abs=0.01)
    lid = SensorSpec(type="sensor.lidar.ray_cast", id="lidar")
    assert (lid.x, lid.y, lid.z) == (1.3, 0.0, 2.5)
    assert (lid.channels, lid.range, lid.upper_fov, lid.lower_fov) == (
        64,
        85.0,
        10.0,
        -30.0,
    )
    assert lid.rate_hz == 10.0 and lid.points_per_channel == 938
    assert SensorSpec(type="sensor.other.gnss", id="g").z == 0.0


def test_dict_round_trip_and_strictness():
    specs = [
        SensorSpec(type=RGB, id="rgb", yaw=60.0, noise_std=2.0),
        SensorSpec(type="sensor.lidar.ray_cast_semantic", id="sl", channels=32),
        SensorSpec(type="sensor.other.imu", id="imu", noise_gyro_std=0.01),
    ]
    for s in specs:
        d = s.to_dict()
        assert SensorSpec.from_dict(d) == s
        assert set(d) == set(s.fields())
    assert "channels" not in specs[0].to_dict() and "width" not in specs[2].to_dict()
    with pytest.raises(InvalidSensorConfigError, match="to fix"):
        SensorSpec.from_dict({"type": RGB, "id": "x", "lens_k": 1.0})


def test_from_carla_flips_handedness():
    s = from_carla(
        {"type": RGB, "x": 1.3, "y": 0.5, "z": 2.3, "roll": 1.0, "pitch": -5.0,
         "yaw": -60.0, "width": 400, "height": 300, "fov": 100, "id": "rgb_left"}
    )  # fmt: skip
    assert (s.x, s.y, s.z, s.roll, s.pitch, s.yaw) == (1.3, -0.5, 2.3, 1.0, -5.0, 60.0)
    lid = from_carla(
        {"type": "sensor.lidar.ray_cast", "id": "lidar", "x": 1.3, "y": 0.0, "z": 2.5,
         "yaw": -90.0, "channels": 64, "range": 85, "rotation_frequency": 10,
         "points_per_second": 600000, "upper_fov": 10, "lower_fov": -30}
    )  # fmt: skip
    assert lid.yaw == 90.0 and lid.points_per_channel == 938 and lid.rate_hz == 10.0
    gps = from_carla({"type": "sensor.other.gnss", "id": "gps", "sensor_tick": 0.01})
    assert gps.rate_hz == pytest.approx(100.0)
    spd = from_carla(
        {"type": "sensor.speedometer", "id": "speed", "reading_frequency": 20}
    )
    assert spd.rate_hz == 20.0


@pytest.mark.parametrize(
    "kw",
    [
        dict(type="sensor.camera.fisheye", id="x"),
        dict(type=RGB, id="a/b"),
        dict(type=RGB, id=""),
        dict(type=RGB, id="x", width=0),
        dict(type=RGB, id="x", width=300.5),
        dict(type=RGB, id="x", fov=180.0),
        dict(type=RGB, id="x", x=float("nan")),
        dict(type=RGB, id="x", rate_hz=-1.0),
        dict(type=SEG, id="x", noise_std=1.0),
        dict(type="sensor.other.gnss", id="x", noise_accel_std=0.1),
        dict(type="sensor.lidar.ray_cast", id="x", channels=0),
        dict(type="sensor.lidar.ray_cast", id="x", range=-5.0),
        dict(type="sensor.lidar.ray_cast", id="x", upper_fov=-40.0),
        dict(
            type="sensor.lidar.ray_cast", id="x", channels=4096, points_per_channel=4096
        ),
    ],
)
def test_invalid_specs_raise(kw):
    with pytest.raises(InvalidSensorConfigError, match=r"expected .*: got .*; to fix"):
        SensorSpec(**kw)


def test_duplicate_ids_rejected():
    from dm_control import mjcf

    body = mjcf.RootElement(model="ego").worldbody.add("body", name="b")
    specs = [SensorSpec(type=RGB, id="cam"), SensorSpec(type=DEPTH, id="cam")]
    with pytest.raises(InvalidSensorConfigError, match="unique"):
        mount_sensors(body, specs)


def test_one_camera_per_distinct_pose():
    specs = cams() + [SensorSpec(type=RGB, id="rgb_left", yaw=60.0)]
    model, _, _ = build(specs)
    assert model.ncam == 2
    names = {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_CAMERA, i) for i in range(2)}
    assert names == {"ego/cam_rgb", "ego/cam_rgb_left"}
    assert model.cam_fovy[0] == pytest.approx(
        SensorSpec(type=RGB, id="r").fovy, abs=1e-9
    )


def test_missing_mount_is_an_error():
    model, data, _ = build([])
    with pytest.raises(InvalidSensorConfigError, match="mount_sensors"):
        SensorSuite(model, data, [SensorSpec(type="sensor.other.gnss", id="gps")])


# ------------------------------------------------------------------ depth codec
def test_carla_depth_round_trip():
    rng = np.random.default_rng(0)
    d = np.concatenate([rng.uniform(0, 1000, 5000), [0.0, 1000.0, 1e-3, 999.99]])
    d = d.reshape(-1, 2)
    rgb = carla_depth_encode(d)
    assert rgb.dtype == np.uint8 and rgb.shape == (*d.shape, 3)
    err = np.abs(carla_depth_decode(rgb) - d).max()
    assert err <= 1000.0 / (2**24 - 1)
    assert carla_depth_encode(np.array([[1000.0]])).tolist() == [[[255, 255, 255]]]


# ----------------------------------------------------------- navigation sensors
def nav_specs(**kw):
    return [
        SensorSpec(type="sensor.other.gnss", id="gps", **kw),
        SensorSpec(type="sensor.other.imu", id="imu", **kw),
        SensorSpec(type="sensor.speedometer", id="speed", **kw),
    ]


def test_gnss_moves_north_by_the_right_amount():
    model, data, _ = build(nav_specs(), wall=False)
    suite = SensorSuite(model, data, nav_specs())
    set_pose(model, data, (10.0, 20.0, 0.0))
    a = suite.read(0.0)["gps"]
    set_pose(model, data, (10.0, 120.0, 0.0))
    b = suite.read(0.05)["gps"]
    assert a.dtype == np.float64 and a.shape == (3,)
    dlat = b[0] - a[0]
    assert dlat == pytest.approx(100.0 / 111319.5, rel=1e-3)
    assert dlat == pytest.approx(100.0 / M_PER_DEG_LAT, rel=1e-6)
    assert b[1] == pytest.approx(a[1], abs=1e-12) and b[2] == pytest.approx(a[2])
    set_pose(model, data, (110.0, 120.0, 3.0))
    c = suite.read(0.1)["gps"]
    assert (c[1] - b[1]) * M_PER_DEG_LAT == pytest.approx(100.0, rel=1e-3)
    assert c[2] == pytest.approx(3.0)


@pytest.mark.parametrize(
    "yaw, expected",
    [(math.pi / 2, 0.0), (0.0, math.pi / 2), (math.pi, 3 * math.pi / 2)],
)
def test_compass(yaw, expected):
    model, data, _ = build(nav_specs(), wall=False)
    suite = SensorSuite(model, data, nav_specs())
    set_pose(model, data, yaw=yaw)
    c = suite.read(0.0)["imu"][6]
    assert min(abs(c - expected), 2 * math.pi - abs(c - expected)) < 1e-9


def test_imu_and_speedometer_read_motion():
    model, data, _ = build(nav_specs(), wall=False)
    suite = SensorSuite(model, data, nav_specs())
    # Facing north, moving north at 7 m/s: forward speed +7.
    set_pose(model, data, yaw=math.pi / 2, vel=(0.0, 7.0, 0.0))
    data.qvel[5] = 0.3  # yaw rate [rad/s]
    mujoco.mj_forward(model, data)
    r = suite.read(0.0)
    assert r["speed"].shape == (1,) and r["speed"][0] == pytest.approx(7.0, abs=1e-9)
    assert r["imu"].shape == (7,)
    assert r["imu"][5] == pytest.approx(0.3, abs=1e-9)  # gyro z


def test_rate_10hz_refreshes_every_other_20hz_read():
    specs = [SensorSpec(type="sensor.other.gnss", id="gps", rate_hz=10.0)]
    model, data, _ = build(specs, wall=False)
    suite = SensorSuite(model, data, specs)
    fresh = []
    prev = None
    for k in range(8):
        set_pose(model, data, (0.0, 10.0 * k, 0.0))
        lat = suite.read(0.05 * k)["gps"][0]
        fresh.append(prev is None or lat != prev)
        prev = lat
    assert fresh == [True, False] * 4


def test_noise_reproducible_and_off_by_default():
    noisy = [
        SensorSpec(type="sensor.other.gnss", id="gps", noise_lat_std=1e-5),
        SensorSpec(type="sensor.other.imu", id="imu", noise_accel_std=0.2),
        SensorSpec(type="sensor.speedometer", id="speed", noise_std=0.1),
    ]
    model, data, _ = build(noisy, wall=False)
    set_pose(model, data, (5.0, 7.0, 0.0))

    def run(specs, seed, n=200):
        s = SensorSuite(model, data, specs, seed=seed)
        return np.array(
            [np.concatenate(list(s.read(0.05 * k).values())) for k in range(n)]
        )

    a, b, c = run(noisy, 7), run(noisy, 7), run(noisy, 8)
    assert np.array_equal(a, b)
    noisy_cols = [0, 3, 4, 5, 10]  # lat, accel xyz, speed
    assert not np.any(a[:, noisy_cols] == c[:, noisy_cols])
    # Standard deviations as requested (200 samples: within 20 %).
    assert a[:, 0].std() == pytest.approx(1e-5, rel=0.2)  # lat [deg]
    assert a[:, 3:6].std() == pytest.approx(0.2, rel=0.2)  # accel [m/s^2]
    assert a[:, 10].std() == pytest.approx(0.1, rel=0.2)  # speed [m/s]
    # Off by default: exact values, identical for any seed.
    clean = run(nav_specs(), 7, n=3)
    assert np.array_equal(clean, run(nav_specs(), 99, n=3))
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "ego/site_gps")
    assert np.array_equal(clean[0, :3], GeoReference().to_geodetic(data.site_xpos[sid]))
    assert np.array_equal(clean[0, 3:6], np.zeros(3)) and clean[0, 10] == 0.0


# --------------------------------------------------------------------- cameras
@pytest.mark.render
def test_depth_wall_and_one_pass_matches_mj_ray():
    specs = cams()
    model, data, _ = build(specs)
    with suite_or_skip(model, data, specs) as suite:
        r = suite.read(0.0)
        depth = r["depth"]
        assert depth.dtype == np.float32 and depth.shape == (300, 400)
        assert r["rgb"].dtype == np.uint8 and r["rgb"].shape == (300, 400, 3)
        assert depth[150, 200] == pytest.approx(10.0, rel=1e-2)
        assert depth[150, 200] == pytest.approx(10.0, abs=2e-3)
        # Exact reverse-Z linearisation: compare with rays through pixel centres.
        K = suite.camera_intrinsics("depth")
        cid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, "ego/cam_rgb")
        pos, rot = data.cam_xpos[cid], data.cam_xmat[cid].reshape(3, 3)
        groups, gid, errs = (
            np.array([1, 1, 1, 0, 0, 0], np.uint8),
            np.zeros(1, np.int32),
            [],
        )
        for v, u in [(150, 200), (100, 230), (280, 30), (290, 390), (200, 120)]:
            x = (u + 0.5 - K[0, 2]) / K[0, 0]
            y = (v + 0.5 - K[1, 2]) / K[1, 1]
            ray = rot @ np.array([x, -y, -1.0])  # camera frame: x right, y up, -z fwd
            # vec has unit length along the optical axis: mj_ray's t is planar depth
            dist = mujoco.mj_ray(model, data, pos, ray, groups, 1, -1, gid)
            assert dist > 0
            errs.append(abs(depth[v, u] - dist))
        print("depth vs mj_ray, max error [m]:", max(errs))
        assert max(errs) < 1e-3
        # Sky reads the fixed sky depth.
        assert depth[5, 20] == 1000.0


@pytest.mark.render
def test_segmentation_classes_at_known_pixels():
    specs = cams()
    model, data, _ = build(specs)
    with suite_or_skip(model, data, specs) as suite:
        r = suite.read(0.0)
        seg = r["seg"]
        assert seg.dtype == np.int32 and seg.shape == (300, 400)
        assert seg[150, 200] == C.BUILDING  # the wall, 10 m ahead
        assert seg[295, 200] == C.GROUND  # the plane just ahead
        assert seg[5, 200] == C.SKY  # above the 8 m wall
        assert seg[100, 10] == C.SKY  # above the horizon, left of the wall
        # Where seg says sky, depth says sky; where it says wall, depth is ~10 m.
        assert np.all(r["depth"][seg == C.SKY] == 1000.0)
        assert np.all(np.abs(r["depth"][seg == C.BUILDING] - 10.0) < 5.0)
        assert {int(c) for c in np.unique(seg)} == {C.BUILDING, C.SKY, C.GROUND}


@pytest.mark.render
@pytest.mark.parametrize("fov", [100.0, 60.0])
def test_intrinsics_predict_where_a_sphere_images(fov):
    # Camera frame (X right, Y down, Z fwd) -> world: (Z, -X, -Y) + camera position.
    p_cam = np.array([-5.0, -3.0, 8.0]) if fov == 100.0 else np.array([2.0, 1.5, 8.0])
    cam_world = np.array([1.3, 0.0, 2.3])
    sphere = cam_world + np.array([p_cam[2], -p_cam[0], -p_cam[1]])
    specs = [SensorSpec(type=SEG, id="seg", fov=fov)]
    model, data, _ = build(specs, wall=False, sphere=tuple(sphere))
    with suite_or_skip(model, data, specs) as suite:
        seg = suite.read(0.0)["seg"]
        vs, us = np.nonzero(seg == C.STATIC)
        assert len(us) >= 4
        u, v = us.mean() + 0.5, vs.mean() + 0.5  # pixel centres
        pu, pv = project(suite.camera_intrinsics("seg"), p_cam)
        assert abs(u - pu) < 1.0 and abs(v - pv) < 1.0


@pytest.mark.render
def test_only_requested_passes_and_rates():
    specs = [
        SensorSpec(type=RGB, id="rgb", rate_hz=20.0),
        SensorSpec(type=SEG, id="seg", rate_hz=10.0),
    ]
    model, data, _ = build(specs)
    with suite_or_skip(model, data, specs) as suite:
        seen = [suite.read(0.05 * k) for k in range(4)]
        assert set(seen[0]) == {"rgb", "seg"}
        assert seen[1]["seg"] is seen[0]["seg"]  # 10 Hz: kept at t = 0.05
        assert seen[2]["seg"] is not seen[0]["seg"]
        assert seen[1]["rgb"] is not seen[0]["rgb"]


@pytest.mark.render
def test_culling_hides_far_static_geoms_and_restores_alpha():
    specs = [SensorSpec(type=SEG, id="seg", yaw=180.0)]  # looking back at the boxes
    model, data, _ = build(specs, wall=False, far_boxes=12)
    alpha = model.geom_rgba[:, 3].copy()
    with suite_or_skip(model, data, specs, cull_distance=60.0) as suite:
        suite.read(0.0)
        cam = suite._cameras[0][0]
        shown = {
            int(cam.renderer.scene.geoms[i].objid)
            for i in range(cam.renderer.scene.ngeom)
        }
        names = {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in shown}
        far = {f"far_{i}" for i in range(12)}
        visible_far = names & far
        # Box i (centre (-20 - 10 i, 8, 1), rbound sqrt 3) is hidden when its nearest
        # point is beyond 60 m from the camera at (1.3, 0, 2.3): boxes 0-3 stay.
        d = [
            math.dist((1.3, 0, 2.3), (-20 - 10 * i, 8, 1)) - math.sqrt(3)
            for i in range(12)
        ]
        assert visible_far == {f"far_{i}" for i in range(12) if d[i] <= 60.0}
        assert len(visible_far) == 4
    assert np.array_equal(model.geom_rgba[:, 3], alpha)


@pytest.mark.render
def test_rgb_noise_reproducible():
    specs = [SensorSpec(type=RGB, id="rgb", noise_std=3.0)]
    model, data, _ = build(specs)
    with suite_or_skip(model, data, specs, seed=3) as s1:
        a = s1.read(0.0)["rgb"]
    with suite_or_skip(model, data, specs, seed=3) as s2:
        b = s2.read(0.0)["rgb"]
    clean_specs = [SensorSpec(type=RGB, id="rgb")]
    with suite_or_skip(model, data, clean_specs) as s3:
        c = s3.read(0.0)["rgb"]
    assert np.array_equal(a, b)
    diff = a.astype(float) - c
    assert 2.0 < diff.std() < 4.0


def test_mount_angles_follow_the_convention():
    def fwd(**kw):
        return sensor_rotation(SensorSpec(type=RGB, id="c", **kw)) @ [1.0, 0.0, 0.0]

    assert np.allclose(fwd(yaw=90.0), [0, 1, 0])  # yaw turns left
    assert np.allclose(fwd(pitch=30.0), [math.cos(math.pi / 6), 0, 0.5])  # pitch up
    left = sensor_rotation(SensorSpec(type=RGB, id="c", roll=90.0)) @ [0.0, 1.0, 0.0]
    assert np.allclose(left, [0, 0, 1])  # roll right-handed about x


@pytest.mark.render
def test_camera_looking_down_and_left():
    specs = [
        SensorSpec(type=DEPTH, id="down", pitch=-90.0),
        SensorSpec(type=SEG, id="left", yaw=90.0, pitch=-10.0),
    ]
    model, data, _ = build(specs)
    with suite_or_skip(model, data, specs) as suite:
        r = suite.read(0.0)
        assert r["down"][150, 200] == pytest.approx(2.3, abs=1e-3)  # mount z
        # Looking left (+y), the wall (ahead, +x) is out of view: ground and sky only.
        assert set(np.unique(r["left"]).tolist()) == {C.GROUND, C.SKY}


def test_reset_reseeds_and_restarts_schedules():
    specs = [
        SensorSpec(type="sensor.speedometer", id="speed", noise_std=0.1, rate_hz=10)
    ]
    model, data, _ = build(specs, wall=False)
    suite = SensorSuite(model, data, specs, seed=4)
    a = [suite.read(0.1 * k)["speed"][0] for k in range(3)]
    suite.reset(seed=4)
    assert [suite.read(0.1 * k)["speed"][0] for k in range(3)] == a
    suite.reset(seed=5)
    assert suite.read(0.0)["speed"][0] != a[0]
