"""Route and junction geometry shared by the events and the scenario generator.

All positions are in the mjtown world frame (x east, y north, z up, metres); route
arc lengths are ``DenseRoute.s_cum`` [m].
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from scenarios.routes.planner import DenseRoute
from worlds.roadmap import RoadMap

CONFLICT_DISTANCE = 2.5  # [m] connectors whose centre lines come this close cross
_SAMPLE = 0.5  # [m] connector sampling step


@dataclass(frozen=True)
class JunctionEntry:
    """Where a route enters a junction.

    Attributes:
        k: index of the first dense route point on the connector.
        s: route arc length of that point [m].
        incoming: the road lane before the junction.
        connector: the junction connector the route drives.
        junction: junction id.
    """

    k: int
    s: float
    incoming: int
    connector: int
    junction: int


def index_at(route: DenseRoute, s: float) -> int:
    """Index of the last dense point at or before route arc length ``s`` [m]."""
    k = int(np.searchsorted(route.s_cum, s, side="right")) - 1
    return int(np.clip(k, 0, len(route) - 1))


def lane_s(road_map: RoadMap, route: DenseRoute, k: int) -> tuple[int, float]:
    """Lane id and arc length on it [m] of dense route point ``k``."""
    lane = int(route.lanes[k])
    s, _ = road_map.lanes[lane].local_coordinates(route.points[k, :2])
    return lane, float(s)


def right_normal(yaw: float) -> np.ndarray:
    """``(2,)`` unit vector to the right of heading ``yaw`` [rad]."""
    return np.array([math.sin(yaw), -math.cos(yaw)])


def junction_entries(route: DenseRoute, road_map: RoadMap) -> list[JunctionEntry]:
    """Every junction the route enters from a road lane, in route order."""
    lanes = road_map.lanes
    out = []
    ids = route.lanes
    for k in range(1, len(ids)):
        a, b = int(ids[k - 1]), int(ids[k])
        if a == b or lanes[b].junction_id < 0 or lanes[a].junction_id >= 0:
            continue
        if b not in lanes[a].successors:
            continue
        out.append(JunctionEntry(k, float(route.s_cum[k]), a, b, lanes[b].junction_id))
    return out


def lanes_after(route: DenseRoute, road_map: RoadMap, k: int, n: int = 4) -> tuple:
    """Up to ``n`` route lanes after point ``k``'s lane, each succeeding the last."""
    lanes = road_map.lanes
    cur = int(route.lanes[k])
    out: list[int] = []
    for lid in route.lanes[k + 1 :]:
        lid = int(lid)
        if lid == cur:
            continue
        if lid not in lanes[cur].successors:
            break
        out.append(lid)
        cur = lid
        if len(out) == n:
            break
    return tuple(out)


@functools.lru_cache(maxsize=4096)
def _samples(road_map: RoadMap, lane: int) -> tuple[np.ndarray, np.ndarray]:
    ln = road_map.lanes[lane]
    k = max(2, int(math.ceil(ln.length / _SAMPLE)) + 1)
    s = np.linspace(0.0, ln.length, k)
    return s, ln.position_at(s)


def crossing(road_map: RoadMap, a: int, b: int) -> tuple[float, float, float]:
    """Closest approach of two lanes' centre lines.

    Returns:
        ``(s_a, s_b, distance)``: arc lengths on each [m] and the 3D distance [m].
    """
    sa, pa = _samples(road_map, a)
    sb, pb = _samples(road_map, b)
    d = np.linalg.norm(pa[:, None, :] - pb[None, :, :], axis=-1)
    i, j = np.unravel_index(int(np.argmin(d)), d.shape)
    return float(sa[i]), float(sb[j]), float(d[i, j])


def conflicts(road_map: RoadMap, a: int, b: int) -> bool:
    """True if connectors ``a`` and ``b`` cross (not merely diverge or merge)."""
    la, lb = road_map.lanes[a], road_map.lanes[b]
    if a == b or set(la.predecessors) & set(lb.predecessors):
        return False
    if set(la.successors) & set(lb.successors):
        return False
    return crossing(road_map, a, b)[2] < CONFLICT_DISTANCE


def light_of(road_map: RoadMap, lane: int) -> int:
    """Id of the traffic light controlling incoming ``lane``, -1 if none."""
    for t in road_map.traffic_lights:
        if lane in t.lanes:
            return t.id
    return -1


def incoming(road_map: RoadMap, junction: int) -> list[int]:
    """Road lanes that lead into ``junction``, sorted by id."""
    j = road_map.junctions[junction]
    out = {p for c in j.lanes for p in road_map.lanes[c].predecessors}
    return sorted(p for p in out if road_map.lanes[p].junction_id < 0)


def side_of(yaw: float, origin: np.ndarray, point: np.ndarray) -> str:
    """Side ("left", "right", "front") of ``point`` from ``origin`` facing ``yaw``."""
    d = np.asarray(point, float)[:2] - np.asarray(origin, float)[:2]
    fwd = np.array([math.cos(yaw), math.sin(yaw)])
    lat = fwd[0] * d[1] - fwd[1] * d[0]
    along = float(fwd @ d)
    if along > 2.0 * abs(lat):
        return "front"
    return "left" if lat > 0 else "right"


def heading_change(route: DenseRoute, k0: int, k1: int) -> float:
    """Largest heading change [rad] between route points ``k0`` and ``k1``."""
    k1 = min(k1, len(route) - 1)
    h = np.unwrap(route.yaw[k0 : k1 + 1])
    return float(np.abs(h - h[0]).max()) if len(h) else 0.0


class Progress:
    """The ego's arc length along a route: a forward-only windowed nearest point.

    Args:
        route: the dense route.
        window: points searched ahead of the current one.
    """

    def __init__(self, route: DenseRoute, window: int = 40) -> None:
        self.route, self.window = route, window
        self.k = 0
        self.s = 0.0

    def reset(self, xy: np.ndarray) -> None:
        """Start at the route point nearest ``xy``."""
        d = np.linalg.norm(self.route.points[:, :2] - np.asarray(xy)[:2], axis=1)
        self.k = int(np.argmin(d))
        self.update(xy)

    def update(self, xy: np.ndarray) -> float:
        """Advance to the nearest point in the window; return the arc length [m]."""
        r = self.route
        hi = min(len(r), self.k + self.window)
        x, y = float(xy[0]), float(xy[1])
        p = r.points[self.k : hi]
        dx, dy = p[:, 0] - x, p[:, 1] - y
        self.k += int(np.argmin(dx * dx + dy * dy))
        yaw = float(r.yaw[self.k])
        px, py = r.points[self.k, 0], r.points[self.k, 1]
        off = (x - px) * math.cos(yaw) + (y - py) * math.sin(yaw)
        self.s = float(r.s_cum[self.k]) + min(max(float(off), -1.0), 1.0)
        return self.s


def opposite_lane(road_map: RoadMap, lane: int, xy: np.ndarray) -> tuple[int, float]:
    """The lane across the centre line from ``lane`` (the oncoming one beside it).

    Among the lanes of the same road that drive the other way at ``xy``, the one
    nearest ``lane``'s left edge.

    Args:
        road_map: the town.
        lane: a road lane (not a connector).
        xy: ``(2,)`` a point on ``lane`` [m].

    Returns:
        ``(lane id, lateral distance [m])``: the lateral distance from ``xy`` to the
        oncoming lane's centre line (positive: on its left, as it should be);
        ``(-1, nan)`` when the road has no oncoming lane there.
    """
    ln = road_map.lanes[lane]
    if ln.road_id < 0:
        return -1, math.nan
    s, _ = ln.local_coordinates(np.asarray(xy, float)[None, :2])
    yaw = float(ln.heading_at(float(s[0])))
    best, best_d = -1, math.inf
    for o in road_map.lanes:
        if o.road_id != ln.road_id or o.id == lane:
            continue
        so, lat = o.local_coordinates(np.asarray(xy, float)[None, :2])
        if not 0.0 <= float(so[0]) <= o.length:
            continue
        dh = (float(o.heading_at(float(so[0]))) - yaw) % (2 * math.pi)
        if abs(dh - math.pi) > math.radians(30.0) or float(lat[0]) <= 0.0:
            continue
        if float(lat[0]) < best_d:
            best, best_d = o.id, float(lat[0])
    return (best, best_d) if best >= 0 else (-1, math.nan)
