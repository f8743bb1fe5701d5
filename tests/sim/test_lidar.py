"""LiDAR ranges and classes, and ground labels from road-map surfaces, in numbers."""

from __future__ import annotations

import numpy as np
import pytest

from sim.sensors import GroundLabeler, SensorSpec, SensorSuite
from sim.sensors.lidar import Lidar, ray_directions
from tests._support.sensor_worlds import build, set_pose
from worlds.roadmap import Surface
from worlds.semantics import SemanticClass as C

LIDAR = "sensor.lidar.ray_cast"


def strip(cls, y0, y1, x0=-60.0, x1=60.0, shape="ribbon"):
    """A rectangle between y0 and y1 (ribbon: left edge, then right reversed)."""
    poly = np.array([[x0, y1, 0], [x1, y1, 0], [x1, y0, 0], [x0, y0, 0]], dtype=float)
    return Surface(cls=cls, polygon=poly, shape=shape)


ROAD_MAP_SURFACES = [
    strip(C.SIDEWALK, -6.0, -3.5),
    strip(C.ROAD, -3.5, 3.5),
    strip(C.SIDEWALK, 3.5, 6.0),
]


def test_ray_directions_cover_the_fov():
    s = SensorSpec(type=LIDAR, id="l", channels=64, points_per_channel=1000)
    d = ray_directions(s)
    assert d.shape == (64000, 3)
    assert np.allclose(np.linalg.norm(d, axis=1), 1.0)
    el = np.degrees(np.arcsin(d[:, 2]))
    assert el.max() == pytest.approx(10.0) and el.min() == pytest.approx(-30.0)
    assert np.allclose(d[0], [np.cos(np.radians(10)), 0, np.sin(np.radians(10))])


def test_ground_labeler_classifies_strips():
    g = GroundLabeler(ROAD_MAP_SURFACES, resolution=0.25)
    xy = np.array([[0.0, 0.0], [10.0, 3.3], [10.0, 3.7], [-20.0, -5.9], [0.0, 6.4],
                   [0.0, 50.0], [500.0, 0.0]])  # fmt: skip
    assert g.classify(xy).tolist() == [C.ROAD, C.ROAD, C.SIDEWALK, C.SIDEWALK,
                                       C.TERRAIN, C.TERRAIN, C.TERRAIN]  # fmt: skip
    # Boundaries are within one cell: sample finely across y = 3.5.
    ys = np.linspace(2.5, 4.5, 201)
    lab = g.classify(np.stack([np.full_like(ys, 1.0), ys], 1))
    wrong = ys[(lab == C.ROAD) != (ys < 3.5)]
    assert len(wrong) == 0 or np.abs(wrong - 3.5).max() <= 0.25


def test_ground_labeler_fan_and_painter_order():
    # A fan (junction square) painted over a road strip wins where they overlap.
    square = np.array([[-5, -5, 0], [5, -5, 0], [5, 5, 0], [-5, 5, 0]], dtype=float)
    g = GroundLabeler([strip(C.ROAD, -3, 3), Surface(C.SIDEWALK, square, "fan")])
    assert g.classify(np.array([[0.0, 0.0], [20.0, 0.0], [0.0, 4.0]])).tolist() == [
        C.SIDEWALK, C.ROAD, C.SIDEWALK
    ]  # fmt: skip
    empty = GroundLabeler([])
    assert empty.classify(np.zeros((3, 2))).tolist() == [C.TERRAIN] * 3


def test_ray_at_wall_5m():
    spec = SensorSpec(type=LIDAR, id="lidar", channels=1, upper_fov=0.0, lower_fov=0.0,
                      points_per_channel=360)  # fmt: skip
    model, data, chassis = build([spec], wall_x=1.3 + 5.0)
    suite = SensorSuite(model, data, [spec], exclude_body=chassis)
    pts = suite.read(0.0)["lidar"]
    assert pts.dtype == np.float32 and pts.shape[1] == 4
    ahead = pts[np.argmin(np.abs(np.arctan2(pts[:, 1], pts[:, 0])))]
    assert np.linalg.norm(ahead[:3]) == pytest.approx(5.0, abs=0.02)
    assert ahead[3] == C.BUILDING
    # Horizontal rays at 2.5 m height see only the 8 m wall, within +-31 deg.
    assert set(pts[:, 3].tolist()) == {C.BUILDING}
    assert np.abs(np.degrees(np.arctan2(pts[:, 1], pts[:, 0]))).max() < 31.0


def test_chassis_excluded_and_ground_labelled():
    spec = SensorSpec(type=LIDAR, id="lidar", channels=32, points_per_channel=360)
    model, data, chassis = build([spec], wall=False)
    # Without exclusion the rays below the horizon hit the roof box (class VEHICLE).
    raw = SensorSuite(model, data, [spec]).read(0.0)["lidar"]
    assert np.any(raw[:, 3] == C.VEHICLE)
    suite = SensorSuite(model, data, [spec], exclude_body=chassis,
                        ground_labeler=GroundLabeler(ROAD_MAP_SURFACES))  # fmt: skip
    pts = suite.read(0.0)["lidar"]
    assert not np.any(pts[:, 3] == C.VEHICLE)
    # Ground hits lie 2.5 m below the sensor; the sensor sits at world (1.3, 0).
    assert np.allclose(pts[:, 2], -2.5, atol=1e-3)
    y = pts[:, 1]  # world y (no rotation)
    cls = pts[:, 3]
    road, side, terr = (
        np.abs(y) < 3.2,
        (np.abs(y) > 3.8) & (np.abs(y) < 5.7),
        np.abs(y) > 6.3,
    )
    assert road.sum() > 100 and side.sum() > 100 and terr.sum() > 100
    assert np.all(cls[road] == C.ROAD)
    assert np.all(cls[side] == C.SIDEWALK)
    assert np.all(cls[terr] == C.TERRAIN)
    # Without a labeler the plane keeps its own class.
    plain = SensorSuite(model, data, [spec], exclude_body=chassis).read(0.0)["lidar"]
    assert set(plain[:, 3].tolist()) == {C.GROUND}


def test_lidar_follows_the_vehicle_and_rate():
    spec = SensorSpec(
        type=LIDAR,
        id="lidar",
        channels=1,
        upper_fov=0.0,
        lower_fov=0.0,
        points_per_channel=720,
    )  # fmt: skip  (rate = rotation 10 Hz)
    model, data, chassis = build([spec], wall_x=1.3 + 5.0)
    suite = SensorSuite(model, data, [spec], exclude_body=chassis)
    first = suite.read(0.0)["lidar"]
    set_pose(model, data, (2.0, 0.0, 0.0))
    assert suite.read(0.05)["lidar"] is first  # 10 Hz: not yet
    second = suite.read(0.1)["lidar"]
    r0 = np.linalg.norm(first[:, :3], axis=1).min()
    r1 = np.linalg.norm(second[:, :3], axis=1).min()
    assert r0 == pytest.approx(5.0, abs=0.02) and r1 == pytest.approx(3.0, abs=0.02)


def test_lidar_noise_and_threads_agree():
    spec = SensorSpec(type=LIDAR, id="lidar", channels=8, points_per_channel=180)
    model, data, chassis = build([spec])
    sid = model.site("ego/site_lidar").id
    cls = model.geom_user[:, 0].astype(np.int32)
    one = Lidar(model, data, spec, sid, cls, chassis, threads=1).sweep()
    two = Lidar(model, data, spec, sid, cls, chassis, threads=2, method="multiray")
    ref = two.sweep()
    two.close()
    assert np.array_equal(one[:, 3], ref[:, 3])
    assert np.abs(one[:, :3] - ref[:, :3]).max() < 1e-5
    ref_1 = Lidar(model, data, spec, sid, cls, chassis, method="multiray").sweep()
    assert np.array_equal(ref, ref_1)
    noisy = SensorSpec(type=LIDAR, id="lidar", channels=8, points_per_channel=180,
                       noise_std=0.05)  # fmt: skip
    a = SensorSuite(model, data, [noisy], exclude_body=chassis, seed=1).read(0.0)[
        "lidar"
    ]
    b = SensorSuite(model, data, [noisy], exclude_body=chassis, seed=1).read(0.0)[
        "lidar"
    ]
    assert np.array_equal(a, b)
    dr = np.linalg.norm(a[:, :3], axis=1) - np.linalg.norm(one[:, :3], axis=1)
    assert dr.std() == pytest.approx(0.05, rel=0.25)
