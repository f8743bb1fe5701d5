"""Keypoints as dense as CARLA's route files, on the path sparse keypoints plan.

CARLA's routes files give a keypoint about every 38 m (``routes_town05_long.xml``:
332 keypoints on 12.30 km over 10 routes), and the leaderboard measures a route's
km on the keypoint polyline, so sparse keypoints that cut corners under-count the
km driven (by 7-16 % with mjtown's 50-100 m keypoints). ``densify_keypoints`` adds
keypoints taken from the planned dense route itself: on both sides of every
lane-change jump (the dense length counts the sideways jump); then so that no leg
is longer than ``KEYPOINT_SPACING``; then, while the keypoint polyline falls short
of the dense route by more than ``CHORD_TOLERANCE``, at the middle of the leg that
falls shortest (a turn; never below ``MIN_LEG``). Each added keypoint snaps back
onto its own lane and station as written to a file (2-decimal metres, 0.1 deg),
and every leg is re-planned to check that the dense route does not change by a
single bit; a leg whose added keypoints would change it keeps fewer or none.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from scenarios.routes.planner import (
    DenseRoute,
    GlobalRoutePlanner,
    RoadOption,
    RoutePlanningError,
)
from scenarios.routes.route_file import Route, dumps, parse_routes

KEYPOINT_SPACING = 45.0  # [m] the longest leg after densification
CHORD_TOLERANCE = 0.012  # the chords may fall short of the dense length by this
MIN_LEG = 4.0  # [m] legs are never split below twice this


def _as_written(xyz: np.ndarray, yaw: np.ndarray) -> Route:
    """The keypoints as a routes file holds them (its rounding), K >= 1."""
    xyz, yaw = np.atleast_2d(xyz), np.atleast_1d(yaw)
    pad = len(xyz) == 1  # a Route needs two points
    if pad:
        xyz, yaw = xyz.repeat(2, 0), yaw.repeat(2)
    (r,) = parse_routes(dumps([Route(0, "Tiny", xyz, yaw)]))
    if pad:
        r = Route(0, "Tiny", r.waypoints, r.yaw)  # both rows the same point
    return r


def _along(route: DenseRoute, kp: np.ndarray) -> list[int]:
    """Dense-route index of each keypoint, in order (nearest after the previous)."""
    out, start = [], 0
    for k, p in enumerate(kp):
        d = np.linalg.norm(route.points[start:] - p, axis=1)
        if k == len(kp) - 1:
            i = start + int(np.argmin(d))
        else:
            near = np.flatnonzero(d < 1.5)
            i = start + int(near[0]) if len(near) else start + int(np.argmin(d))
            while i + 1 < len(route.points) and np.linalg.norm(
                route.points[i + 1] - p
            ) < np.linalg.norm(route.points[i] - p):
                i += 1
        out.append(i)
        start = i
    return out


_CHANGE = (int(RoadOption.CHANGELANELEFT), int(RoadOption.CHANGELANERIGHT))


def _snaps_back(planner: GlobalRoutePlanner, route: DenseRoute, i: int) -> bool:
    """Dense point ``i`` as a keypoint snaps back onto its own lane and station."""
    r = _as_written(route.points[i], route.yaw[i])
    try:
        lane, s = planner.match(r.waypoints[0], float(r.yaw[0]))
    except RoutePlanningError:
        return False
    if lane != int(route.lanes[i]):
        return False
    got = planner.road_map.lanes[lane].position_at(s)
    return bool(np.linalg.norm(got - route.points[i]) < 0.05)


def _usable(planner: GlobalRoutePlanner, route: DenseRoute, i: int) -> bool:
    """Dense point ``i`` may be a keypoint: off lane changes, and it snaps back."""
    if np.isin(route.options[max(i - 2, 0) : i + 3], _CHANGE).any():
        return False
    return _snaps_back(planner, route, i)


def _lane_change_flanks(planner, route: DenseRoute) -> list[int]:
    """The points either side of each lane-change jump, where both snap back.

    The dense route jumps sideways at a lane change; keypoints on both sides
    keep the jump in the keypoint polyline (the dense length counts it).
    """
    out = []
    lanes, opts = route.lanes, route.options
    for j in np.flatnonzero(lanes[1:] != lanes[:-1]) + 1:
        if int(opts[j]) in _CHANGE and int(opts[j - 1]) in _CHANGE:
            # (not the landing point: it may round to just before its station)
            a, b = int(j - 1), int(j + 1)
            if _snaps_back(planner, route, a) and _snaps_back(planner, route, b):
                out += [a, b]
    return out


def _error(route: DenseRoute, a: int, b: int) -> float:
    """How much shorter the chord from dense point ``a`` to ``b`` is than the arc."""
    arc = float(route.s_cum[b] - route.s_cum[a])
    return arc - float(np.linalg.norm(route.points[b] - route.points[a]))


def _cut_near(planner, route, lo: int, hi: int, target: float) -> int | None:
    """The usable dense index in ``[lo, hi]`` nearest arc length ``target`` [m]."""
    i0 = int(np.clip(np.searchsorted(route.s_cum, target), lo, hi))
    for i in sorted(range(lo, hi + 1), key=lambda j: (abs(j - i0), j)):
        if _usable(planner, route, i):
            return i
    return None


def _cuts(planner, route, at: list[int]) -> list[int]:
    """Dense indices of the keypoints to add (sorted, none of ``at``).

    First every leg longer than ``KEYPOINT_SPACING`` is cut evenly; then, while
    the chords fall short of the route's length by more than
    ``CHORD_TOLERANCE``, the leg that falls shortest is cut at its middle.
    """
    m = int(MIN_LEG)
    legs: list[tuple[int, int]] = []
    flanks = [i for i in _lane_change_flanks(planner, route) if at[0] < i < at[-1]]
    anchors = sorted(set(at) | set(flanks))
    for a, b in zip(anchors[:-1], anchors[1:], strict=True):
        arc = float(route.s_cum[b] - route.s_cum[a])
        n = math.ceil(arc / KEYPOINT_SPACING)
        prev = a
        for k in range(1, n):
            target = float(route.s_cum[a]) + arc * k / n
            i = _cut_near(planner, route, prev + m, b - m, target)
            if i is not None:
                legs.append((prev, i))
                prev = i
        legs.append((prev, b))
    heap = [(-_error(route, a, b), a, b) for a, b in legs]
    heapq.heapify(heap)
    short = sum(-e for e, _, _ in heap)
    cuts = {a for a, _ in legs[1:]} | {legs[0][0]}
    while heap and short > CHORD_TOLERANCE * route.length:
        e, a, b = heapq.heappop(heap)
        if b - a < 2 * m:
            continue
        mid = 0.5 * float(route.s_cum[a] + route.s_cum[b])
        i = _cut_near(planner, route, a + m, b - m, mid)
        if i is None:
            continue
        ea, eb = _error(route, a, i), _error(route, i, b)
        short += e + ea + eb
        heapq.heappush(heap, (-ea, a, i))
        heapq.heappush(heap, (-eb, i, b))
        cuts.add(i)
    return sorted(cuts - set(at))


def _same(x: DenseRoute, y: DenseRoute) -> bool:
    return (
        x.points.shape == y.points.shape
        and np.array_equal(x.points, y.points)
        and np.array_equal(x.options, y.options)
        and np.array_equal(x.lanes, y.lanes)
    )


def _plans_as(planner, leg, ly, route, ins, want) -> bool:
    """Keypoints ``ins`` (dense indices) inside a leg keep the leg's plan."""
    w = _as_written(route.points[ins], route.yaw[ins])
    got = planner.plan(
        np.vstack([leg[:1], w.waypoints, leg[1:]]),
        np.concatenate([ly[:1], w.yaw, ly[1:]]),
    )
    return got.pieces == want.pieces and _same(got, want)


def densify_keypoints(
    planner: GlobalRoutePlanner, xyz: np.ndarray, yaw: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Keypoints about as dense as CARLA's, on the path the sparse ones plan.

    The added keypoints are dense route points that snap back onto their lane,
    off lane changes (see the module docstring for where they go). A sparse leg
    whose added keypoints would change the plan keeps none.

    Args:
        planner: the town's planner.
        xyz: ``(K, 3)`` sparse keypoints [m].
        yaw: ``(K,)`` their headings [rad].

    Returns:
        ``(xyz (M, 3), yaw (M,))``, M >= K, the sparse keypoints among them; as
        written to a file they plan the same dense route as the sparse ones.
    """
    sparse = _as_written(xyz, yaw)
    route = planner.plan(sparse.waypoints, sparse.yaw)
    at = _along(route, sparse.waypoints)
    cuts = np.array(_cuts(planner, route, at), dtype=np.int64)
    flanks = np.array(_lane_change_flanks(planner, route), dtype=np.int64)
    pts, yws = [np.asarray(xyz[:1])], [np.asarray(yaw[:1])]
    for k in range(len(at) - 1):
        add = cuts[(cuts > at[k]) & (cuts < at[k + 1])]
        leg, ly = sparse.waypoints[k : k + 2], sparse.yaw[k : k + 2]
        want = planner.plan(leg, ly)
        plain = add[~np.isin(add, flanks)]
        for ins in (add, plain) if len(plain) < len(add) else (add,):
            if len(ins) and _plans_as(planner, leg, ly, route, ins, want):
                pts.append(route.points[ins])
                yws.append(route.yaw[ins])
                break
        pts.append(np.asarray(xyz[k + 1 : k + 2]))
        yws.append(np.asarray(yaw[k + 1 : k + 2]))
    out_xyz, out_yaw = np.vstack(pts), np.concatenate(yws)
    dense = _as_written(out_xyz, out_yaw)
    if not _same(planner.plan(dense.waypoints, dense.yaw), route):
        return np.asarray(xyz), np.asarray(yaw)
    return out_xyz, out_yaw
