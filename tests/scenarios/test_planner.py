"""Global route planner: dense routes on lane centres, RoadOptions, lane changes."""

import cv2
import numpy as np
import pytest

from scenarios.routes import route_sets
from scenarios.routes.planner import (
    GlobalRoutePlanner,
    RoadOption,
    RoutePlanningError,
    plan_route,
    planner_for,
)
from scenarios.routes.route_file import read_routes
from worlds.roadmap import Lane, RoadMap

CHANGE = (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT)


def _straight_map() -> RoadMap:
    """Two 100 m lanes: 0 eastbound at y=0, 1 westbound at y=20, not connected."""
    xs = np.linspace(0.0, 100.0, 51)
    east = np.stack([xs, np.zeros_like(xs), np.zeros_like(xs)], 1)
    west = np.stack([xs[::-1], np.full_like(xs, 20.0), np.zeros_like(xs)], 1)
    lanes = (Lane(0, 0, -1, east, 3.5, 10.0), Lane(1, 1, -1, west, 3.5, 10.0))
    return RoadMap("Inline", 0, (0.0, -5.0, 100.0, 25.0), lanes)


def _check_dense(grp: GlobalRoutePlanner, route, keypoints) -> None:
    lanes = grp.road_map.lanes
    # every point on its lane's centre line
    for lid in np.unique(route.lanes):
        m = route.lanes == lid
        _, r = lanes[lid].local_coordinates(route.points[m, :2])
        assert np.abs(r).max() <= 0.05
    # 1 m apart except across a lane-change jump
    step = np.linalg.norm(np.diff(route.points, axis=0), axis=1)
    jump = np.isin(route.options[:-1], CHANGE) & np.isin(route.options[1:], CHANGE)
    assert np.abs(step[~jump] - 1.0).max() <= 0.05
    assert np.all(step[jump] > 2.0)  # a jump is a lane width sideways
    # connects start to goal
    kp = np.asarray(keypoints)
    assert np.linalg.norm(route.points[0] - kp[0]) <= 2.0
    assert np.linalg.norm(route.points[-1] - kp[-1]) <= 2.0
    np.testing.assert_allclose(route.s_cum[-1], route.length)
    assert len(route.yaw) == len(route.options) == len(route.lanes) == len(route)


def test_straight_lane_is_sampled_every_metre():
    grp = GlobalRoutePlanner(_straight_map())
    route = grp.plan([(10.0, 0.3, 0.0), (60.0, -0.2, 0.0)])
    assert len(route) == 51
    np.testing.assert_allclose(route.points[:, 0], np.arange(10.0, 61.0), atol=1e-9)
    np.testing.assert_allclose(route.points[:, 1], 0.0, atol=1e-9)
    assert route.length == pytest.approx(50.0, abs=1e-9)
    assert set(route.options.tolist()) == {RoadOption.LANEFOLLOW}
    np.testing.assert_allclose(route.yaw, 0.0, atol=1e-12)
    pairs = grp.trace_route((10.0, 0.0), (12.5, 0.0))
    assert [p[0][0] for p in pairs] == pytest.approx([10.0, 11.0, 12.0])
    assert all(p[1] is RoadOption.LANEFOLLOW for p in pairs)


def test_no_path_and_off_road_errors_name_the_keypoint():
    grp = GlobalRoutePlanner(_straight_map())
    with pytest.raises(RoutePlanningError, match=r"keypoint 1 at \(50\.00, 20\.00\)"):
        grp.plan([(10.0, 0.0, 0.0), (50.0, 20.0, 0.0)])  # lanes not connected
    with pytest.raises(RoutePlanningError, match="keypoint 2 at .*45.0 m away"):
        grp.plan([(10.0, 0.0, 0.0), (50.0, 0.0, 0.0), (50.0, -45.0, 0.0)])
    with pytest.raises(RoutePlanningError, match="K >= 2"):
        grp.plan([(10.0, 0.0, 0.0)])
    with pytest.raises(RoutePlanningError, match="keypoint 1 .* expected a lane path"):
        grp.plan([(60.0, 0.0, 0.0), (10.0, 0.0, 0.0)])  # backwards on a dead end


def test_random_routes_in_tiny_lie_on_lanes():
    grp = planner_for("Tiny")
    sp = grp.road_map.spawn_points
    rng = np.random.default_rng(3)
    for _ in range(15):
        a, b = rng.choice(len(sp), 2, replace=False)
        kp = [(sp[a].x, sp[a].y, sp[a].z), (sp[b].x, sp[b].y, sp[b].z)]
        route = grp.plan(kp, [sp[a].yaw, sp[b].yaw])
        _check_dense(grp, route, kp)


def test_left_turn_in_tiny_gives_left_points_inside_the_junction():
    grp = planner_for("Tiny")
    rm = grp.road_map
    # hand-picked: south-west through Tiny's cross junction, a left turn
    kp = [(-7.85, 2.09, 0.0), (-41.85, -33.58, 0.0)]
    route = grp.plan(kp)
    _check_dense(grp, route, kp)
    left = route.options == RoadOption.LEFT
    connector = rm.lanes[int(route.lanes[left][0])]
    assert connector.junction_id >= 0 and connector.turn == "left"
    assert left.sum() == pytest.approx(connector.length, abs=1.0)  # 1 m apart
    assert np.all(route.lanes[left] == connector.id)
    poly = rm.junctions[connector.junction_id].polygon.astype(np.float32)
    for p in route.points[left]:
        assert cv2.pointPolygonTest(poly, (float(p[0]), float(p[1])), True) >= -0.5
    # outside the junction the route follows lanes
    assert set(route.options[~left].tolist()) == {RoadOption.LANEFOLLOW}
    assert route.options[0] == route.options[-1] == RoadOption.LANEFOLLOW


@pytest.mark.parametrize("town", ["Town04", "Town06"])
def test_highways_need_lane_changes(town):
    grp = planner_for(town)
    sp = grp.road_map.spawn_points
    rng = np.random.default_rng(0)
    changes = 0
    for _ in range(12):
        a, b = rng.choice(len(sp), 2, replace=False)
        kp = [(sp[a].x, sp[a].y, sp[a].z), (sp[b].x, sp[b].y, sp[b].z)]
        route = grp.plan(kp, [sp[a].yaw, sp[b].yaw])
        _check_dense(grp, route, kp)
        changes += int(np.isin(route.options, CHANGE).sum()) // 2
    assert changes >= 1
    # without lane-change edges some lane cannot reach another
    n = len(grp.road_map.lanes)
    reach = {0}
    todo = [0]
    while todo:
        for s in grp.road_map.lanes[todo.pop()].successors:
            if s not in reach:
                reach.add(s)
                todo.append(s)
    assert len(reach) < n


def test_downsample_keeps_every_option_change_and_50_m():
    kp = read_routes(route_sets.DATA_DIR / "town04_long.xml")[1]
    route = plan_route(kp)
    assert np.isin(route.options, CHANGE).any()  # this route changes lanes
    idx = route.downsample(50.0)
    changes = np.nonzero(np.diff(route.options) != 0)[0] + 1
    assert set(changes.tolist()) <= set(idx.tolist())
    assert idx[0] == 0 and idx[-1] == len(route) - 1
    assert np.all(np.diff(idx) > 0)
    gaps = np.diff(route.s_cum[idx])
    assert gaps.max() <= 50.0 + 1.05 + 4.0  # > 50 m triggers; a jump may add a lane
    assert len(idx) < len(route) / 20


def test_yaw_hint_picks_the_lane_direction():
    grp = planner_for("Tiny")
    lane = next(ln for ln in grp.road_map.lanes if ln.junction_id < 0)
    p = lane.position_at(lane.length / 2)
    h = float(lane.heading_at(lane.length / 2))
    assert grp.match(p, h)[0] == lane.id
    other, _ = grp.match(p + 0.0, h + np.pi)
    assert other != lane.id  # the opposite-direction lane of the same road
    assert grp.road_map.lanes[other].road_id == lane.road_id
