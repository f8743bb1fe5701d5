"""policy.data geometry, preprocessing and the LiDAR histogram: numbers by hand."""

import math

import numpy as np
import pytest

from policy.data import geometry as G
from policy.data import lidar_bev as L
from policy.data.preprocess import crop_box, prepare_camera, seg_labels
from scenarios.routes.planner import RoadOption
from worlds.roadmap import GeoReference


def test_to_ego_facing_north_right_is_east():
    ego = np.array([100.0, 50.0])  # (x north, y east) [m]
    pts = ego + np.array([[0.0, 10.0], [5.0, 0.0], [-3.0, -2.0]])
    got = G.to_ego(pts, ego, 0.0)
    np.testing.assert_allclose(got, [[10.0, 0.0], [0.0, 5.0], [-2.0, -3.0]], atol=1e-12)


def test_to_ego_facing_east_north_is_left():
    ego = np.zeros(2)
    got = G.to_ego(np.array([[7.0, 0.0], [0.0, 4.0]]), ego, math.pi / 2)
    np.testing.assert_allclose(got, [[-7.0, 0.0], [0.0, 4.0]], atol=1e-12)


def test_nan_theta_is_zero_and_bearing_positive_right():
    assert G.compass_to_theta(float("nan")) == 0.0
    np.testing.assert_allclose(G.to_ego([3.0, 4.0], [0, 0], float("nan")), [4.0, 3.0])
    assert G.bearing_deg([0.0, 0.0], 0.0, [10.0, 10.0]) == pytest.approx(45.0)
    assert G.bearing_deg([0.0, 0.0], 0.0, [10.0, -10.0]) == pytest.approx(-45.0)


def test_gnss_to_xy_matches_world_axes():
    # mjtown world: x east, y north; TF metric frame: x north, y east.
    geo = GeoReference()
    xy = G.world_to_xy(np.array([[100.0, 0.0, 0.0], [0.0, 200.0, 0.0]]), geo)
    np.testing.assert_allclose(xy[0], [0.0, 100.0], atol=1e-4)
    np.testing.assert_allclose(xy[1], [200.0, 0.0], atol=200 * 5e-5)
    lat_lon = geo.to_geodetic(np.array([0.0, 1000.0, 0.0]))
    assert G.gnss_to_xy(lat_lon)[0] == pytest.approx(1000.0, rel=5e-5)


def test_compass_of_world_heading_gives_forward_in_ego_frame():
    from sim.sensors.navigation import compass

    for yaw in (0.0, 0.7, 2.0, -2.5):  # world yaw, CCW from east
        c, s = math.cos(yaw), math.sin(yaw)
        xmat = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
        theta = G.compass_to_theta(compass(xmat))
        ahead = G.world_to_xy(np.array([10 * c, 10 * s, 0.0]))
        np.testing.assert_allclose(G.to_ego(ahead, [0, 0], theta), [0, 10], atol=1e-3)


def test_route_planner_over_gps_plan_pops_and_returns_next():
    geo = GeoReference()
    world = np.array([[0.0, 10.0 * k, 0.0] for k in range(6)])  # north, 10 m apart
    gps = geo.to_geodetic(world)
    plan = [(tuple(g), RoadOption.LANEFOLLOW) for g in gps]
    plan[3] = (plan[3][0], RoadOption.LEFT)
    rp = G.RoutePlanner(4.0, 50.0)
    rp.set_route(plan)
    pt, cmd = rp.run_step([0.0, 0.0])
    assert pt[0] == pytest.approx(10.0, rel=1e-4) and cmd == 4
    pt, cmd = rp.run_step([21.0, 0.0])  # within 4 m of the point at 20 m: popped
    assert pt[0] == pytest.approx(30.0, rel=1e-4) and cmd == int(RoadOption.LEFT)
    assert len(rp) == 4


def test_crop_box_and_prepare_camera_crop_rows_22_cols_72():
    assert crop_box(300, 400, 256) == (22, 72)
    rows, cols = np.mgrid[0:300, 0:400]
    rgb = np.stack([rows % 256, cols % 256, np.zeros_like(rows)], -1).astype(np.uint8)
    depth = (rows * 1000 + cols).astype(np.float32)
    seg = (cols % 23).astype(np.uint8)
    r, d, s = prepare_camera(rgb, depth, seg, crop=256)
    assert r.shape == (256, 256, 3) and d.shape == (256, 256) and s.shape == (256, 256)
    assert d[0, 0] == 22 * 1000 + 72 and d[-1, -1] == 277 * 1000 + 327
    assert r[0, 0, 0] == 22 and r[0, 0, 1] == 72
    r2, d2, s2 = prepare_camera(rgb, depth, seg, crop=256, size=128)
    assert r2.shape == (128, 128, 3) and r2.dtype == np.uint8
    assert d2.dtype == np.float32 and s2.dtype == np.uint8
    assert set(np.unique(d2)) <= set(np.unique(d))  # nearest: no blending
    np.testing.assert_array_equal(
        seg_labels(np.array([0, 22, 23, 27])), [0, 22, -1, -1]
    )


def _bins(x_right, ahead):
    ix = int(math.floor((x_right + 32.0) * 256 / 65.0))
    iy = int(math.floor((-ahead + 32.0) * 8.0))
    return ix, iy


def test_lidar_histogram_hand_placed_points():
    # LiDAR frame: x forward, y left, z up (sensor 2.5 m above the ground).
    below = [10.0, -2.0, -2.4]  # 10 m ahead, 2 m right, 0.1 m above ground
    above = [5.0, 3.0, 0.0]  # 5 m ahead, 3 m left, at sensor height
    pts = np.array([below] * 2 + [above] * 7 + [[-1.0, 0.0, 0.0], [40.0, 0, 0]])
    h = L.lidar_to_histogram(np.c_[pts, np.zeros(len(pts))].astype(np.float32))
    assert h.shape == (2, 256, 256) and h.dtype == np.float32
    ix, iy = _bins(2.0, 10.0)
    assert (ix, iy) == (133, 176)
    assert h[0, ix, iy] == pytest.approx(2 / 5)
    jx, jy = _bins(-3.0, 5.0)
    assert (jx, jy) == (114, 216)
    assert h[1, jx, jy] == pytest.approx(1.0)  # 7 counts clipped at 5
    assert h.sum() == pytest.approx(2 / 5 + 1.0)  # behind and > 32 m ahead: dropped
    edge = L.lidar_to_histogram(np.array([[0.0, -33.0, 0.0]]))  # x_right = 33
    assert edge[1, 255, 255] == pytest.approx(0.2)
