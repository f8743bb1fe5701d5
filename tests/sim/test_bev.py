"""The BEV raster: geometry of each layer in pixels, at a known pose of Town05."""

import numpy as np
import pytest

from sim.bev import CHANNELS, HISTORY, BevConfig, BevRenderer, colorize
from worlds import catalog

PPM = 5.0
N = 192


@pytest.fixture(scope="module")
def town():
    rm = catalog.load_roadmap("Town05", 0)
    # a long straight lane outside junctions: its middle point and heading
    lane = max(
        (ln for ln in rm.lanes if ln.junction_id < 0),
        key=lambda ln: (
            ln.length if np.ptp(np.unwrap(ln.heading_at(ln.s)), axis=0) < 0.01 else 0.0
        ),
    )
    s = 0.5 * lane.length
    p = lane.position_at(s)[:2]
    return rm, lane, p, float(lane.heading_at(s)), BevRenderer(rm, BevConfig(N, PPM))


def _fwd_left(yaw):
    return np.array([np.cos(yaw), np.sin(yaw)]), np.array([-np.sin(yaw), np.cos(yaw)])


def test_road_and_lane_edges_at_the_ego(town):
    rm, lane, p, yaw, r = town
    r.reset()
    r.push(np.zeros((0, 5)), np.zeros((0, 3)))
    bev = r.render(p, yaw)
    assert bev.shape == (len(CHANNELS), N, N) and bev.dtype == np.uint8
    cx, cy = N // 2, int(0.75 * N)
    assert bev[0, cy, cx] == 255  # on the road
    # lane boundaries half a lane width to each side (1 px tolerance)
    half = 0.5 * lane.width * PPM
    row = bev[1, cy]
    for side in (-1, 1):
        c = int(round(cx + side * half))
        assert row[c - 1 : c + 2].max() == 255
    assert row[cx - 3 : cx + 4].max() == 0  # no marking under the ego
    assert bev[2].max() == 0 and bev[3].max() == 0  # no route, no vehicles


def test_vehicle_box_lands_where_and_as_big_as_it_is(town):
    rm, lane, p, yaw, r = town
    f, left = _fwd_left(yaw)
    r.reset()
    car = np.r_[p + 10.0 * f + 5.0 * left, yaw, 4.5, 2.0]
    r.push(car[None], np.zeros((0, 3)))
    v = r.render(p, yaw)[3]
    rows, cols = np.nonzero(v == 255)
    assert len(rows) == pytest.approx(4.5 * 2.0 * PPM**2, rel=0.2)  # 225 px
    assert rows.mean() == pytest.approx(0.75 * N - 10.0 * PPM, abs=1.0)  # ahead
    assert cols.mean() == pytest.approx(N / 2 - 5.0 * PPM, abs=1.0)  # left
    assert np.ptp(rows) + 1 == pytest.approx(4.5 * PPM, abs=2)  # length along
    assert np.ptp(cols) + 1 == pytest.approx(2.0 * PPM, abs=2)


def test_history_fades_at_5_10_15_steps_back(town):
    rm, lane, p, yaw, r = town
    f, _ = _fwd_left(yaw)
    r.reset()
    for k in range(max(HISTORY) + 1):  # a pedestrian walking 0.5 m per step
        w = np.r_[p + (2.0 + 0.5 * k) * f, yaw]
        r.push(np.zeros((0, 5)), w[None])
    ch = r.render(p, yaw)[4]
    top = max(HISTORY)
    for back, val in zip(HISTORY, (255, 191, 127, 63), strict=True):
        ahead = 2.0 + 0.5 * (top - back)
        row = int(round(0.75 * N - ahead * PPM))
        assert ch[row, N // 2] == val


def test_route_and_light_states(town):
    rm, lane, p, yaw, r = town
    f, _ = _fwd_left(yaw)
    r.reset()
    r.push(np.zeros((0, 5)), np.zeros((0, 3)))
    route = p[None] + np.arange(0, 20)[:, None] * f[None]
    bev = r.render(p, yaw, route)
    cx, cy = N // 2, int(0.75 * N)
    assert bev[2, cy - 50 : cy + 1, cx].min() == 255  # 10 m of route ahead
    assert bev[2, cy - 120, cx] == 0  # it ends after 19 m
    # light layer: the stop lines near a light, by state
    seg = r.light_segs[0]
    owner = int(r.light_owner[0])
    mid = seg.mean(0)
    for state, val in ((0, 255), (1, 170), (2, 85)):
        lights = np.full(len(rm.traffic_lights), 2, np.int8)
        lights[owner] = state
        img = r.render(mid, 0.0, None, lights)[5]
        assert img[cy, cx] == val
    rgb = colorize(bev)
    assert rgb.shape == (N, N, 3) and rgb.dtype == np.uint8
