"""Nearest-lane queries for the criteria (CARLA's ``map.get_waypoint``), vectorised."""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np

from worlds.roadmap import RoadMap

_GRID = 8.0  # [m] grid cell of the segment index
_REACH = 10.0  # [m] search radius before falling back to all segments


@dataclass(frozen=True)
class LaneQuery:
    """The nearest lane centre line to each of T points.

    Attributes:
        lane: ``(T,)`` int64 lane id.
        s: ``(T,)`` arc length of the foot point on that lane [m].
        dist: ``(T,)`` 3D distance from the point to the foot point [m].
        yaw: ``(T,)`` lane heading at the foot [rad].
        width: ``(T,)`` lane width [m].
        junction: ``(T,)`` bool, the lane is a junction connector.
    """

    lane: np.ndarray
    s: np.ndarray
    dist: np.ndarray
    yaw: np.ndarray
    width: np.ndarray
    junction: np.ndarray


class LaneIndex:
    """Grid index over every lane's centre-line segments of a road map.

    Args:
        road_map: the town's road map.
    """

    def __init__(self, road_map: RoadMap) -> None:
        a, d, lane, s0 = [], [], [], []
        for ln in road_map.lanes:
            c = ln.centerline
            a.append(c[:-1])
            d.append(c[1:] - c[:-1])
            lane.append(np.full(len(c) - 1, ln.id))
            s0.append(ln.s[:-1])
        self.a = np.concatenate(a)  # (M, 3)
        self.d = np.concatenate(d)  # (M, 3)
        self.dd = np.maximum((self.d[:, :2] ** 2).sum(1), 1e-12)
        self.lane = np.concatenate(lane).astype(np.int64)
        self.s0 = np.concatenate(s0)
        self.yaw = np.arctan2(self.d[:, 1], self.d[:, 0])
        self.width = np.array([ln.width for ln in road_map.lanes])
        self.junction = np.array([ln.junction_id >= 0 for ln in road_map.lanes])
        cells = np.floor(self.a[:, :2] / _GRID).astype(np.int64)
        grid: dict[tuple[int, int], list[int]] = {}
        for k, (i, j) in enumerate(cells.tolist()):
            grid.setdefault((i, j), []).append(k)
        self._grid = {c: np.asarray(v, dtype=np.int64) for c, v in grid.items()}
        self._all = np.arange(len(self.a))

    def _candidates(self, xy: np.ndarray) -> np.ndarray:
        lo = np.floor((xy - _REACH - 2.0) / _GRID).astype(int)
        hi = np.floor((xy + _REACH + 2.0) / _GRID).astype(int)
        parts = [
            self._grid[(i, j)]
            for i in range(lo[0], hi[0] + 1)
            for j in range(lo[1], hi[1] + 1)
            if (i, j) in self._grid
        ]
        return np.concatenate(parts) if parts else self._all

    def _nearest_one(self, p: np.ndarray, k: np.ndarray) -> tuple[int, float, float]:
        a, d, dd = self.a[k], self.d[k], self.dd[k]
        rx, ry = p[0] - a[:, 0], p[1] - a[:, 1]
        t = np.clip((rx * d[:, 0] + ry * d[:, 1]) / dd, 0.0, 1.0)
        ex, ey = rx - t * d[:, 0], ry - t * d[:, 1]
        ez = p[2] - (a[:, 2] + t * d[:, 2])
        dist2 = ex * ex + ey * ey + ez * ez
        j = int(np.lexsort((self.lane[k], dist2))[0])
        return int(k[j]), float(t[j]), float(np.sqrt(dist2[j]))

    def query(self, points: np.ndarray) -> LaneQuery:
        """Nearest lane (3D distance to the centre line) of each point.

        Args:
            points: ``(T, 3)`` or ``(3,)`` [m].

        Returns:
            A ``LaneQuery`` of ``(T,)`` arrays (``(1,)`` for one point).
        """
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        n = len(p)
        seg = np.zeros(n, dtype=np.int64)
        tt = np.zeros(n)
        dist = np.zeros(n)
        for i in range(n):
            k = self._candidates(p[i, :2])
            j, t, dd = self._nearest_one(p[i], k)
            if dd > _REACH and k is not self._all:
                j, t, dd = self._nearest_one(p[i], self._all)
            seg[i], tt[i], dist[i] = j, t, dd
        lane = self.lane[seg]
        return LaneQuery(
            lane=lane,
            s=self.s0[seg] + tt * np.sqrt(self.dd[seg]),
            dist=dist,
            yaw=self.yaw[seg],
            width=self.width[lane],
            junction=self.junction[lane],
        )


_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def lane_index(road_map: RoadMap) -> LaneIndex:
    """The (cached per road map) lane index."""
    idx = _CACHE.get(road_map)
    if idx is None:
        idx = _CACHE[road_map] = LaneIndex(road_map)
    return idx


def wrap_deg(a: np.ndarray | float) -> np.ndarray | float:
    """Angle in degrees wrapped to [0, 360)."""
    return np.mod(a, 360.0)
