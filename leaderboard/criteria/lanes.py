"""Nearest-lane queries for the criteria (CARLA's ``map.get_waypoint``), vectorised."""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np

from worlds.roadmap import RoadMap

_GRID = 8.0  # [m] grid cell of the segment index
_REACH = 10.0  # [m] search radius before falling back to all segments
_CHUNK = 1 << 20  # points x segments per batched distance matrix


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

    def _candidates_block(self, key: np.ndarray) -> np.ndarray:
        """``_candidates`` of a point of cell range ``key`` (lo x, lo y, hi x, hi y)."""
        lo0, lo1, hi0, hi1 = (int(v) for v in key)
        parts = [
            self._grid[(i, j)]
            for i in range(lo0, hi0 + 1)
            for j in range(lo1, hi1 + 1)
            if (i, j) in self._grid
        ]
        return np.concatenate(parts) if parts else self._all

    def _nearest_many(
        self, p: np.ndarray, k: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``_nearest_one`` of each of the ``(P, 3)`` points ``p`` over ``k``.

        Same arithmetic and the same tie-break (distance, then lane id, then order in
        ``k``) as ``_nearest_one``, on a ``(P, K)`` matrix.
        """
        a, d, dd = self.a[k], self.d[k], self.dd[k]
        rx = p[:, 0:1] - a[:, 0]
        ry = p[:, 1:2] - a[:, 1]
        t = np.clip((rx * d[:, 0] + ry * d[:, 1]) / dd, 0.0, 1.0)
        ex, ey = rx - t * d[:, 0], ry - t * d[:, 1]
        ez = p[:, 2:3] - (a[:, 2] + t * d[:, 2])
        dist2 = ex * ex + ey * ey + ez * ez
        best = dist2.min(axis=1, keepdims=True)
        lane = np.where(dist2 == best, self.lane[k], np.iinfo(np.int64).max)
        j = np.argmin(lane, axis=1)  # first (in k order) of the least lane at best
        r = np.arange(len(p))
        return k[j], t[r, j], np.sqrt(dist2[r, j])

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
        if n:
            lo = np.floor((p[:, :2] - _REACH - 2.0) / _GRID).astype(int)
            hi = np.floor((p[:, :2] + _REACH + 2.0) / _GRID).astype(int)
            block = np.concatenate([lo, hi], 1)
            keys, inv = np.unique(block, axis=0, return_inverse=True)
            inv = inv.reshape(-1)
            for b in range(len(keys)):
                rows = np.flatnonzero(inv == b)
                k = self._candidates_block(keys[b])
                step = max(1, _CHUNK // max(len(k), 1))
                for c in range(0, len(rows), step):
                    rc = rows[c : c + step]
                    j, t, dd = self._nearest_many(p[rc], k)
                    seg[rc], tt[rc], dist[rc] = j, t, dd
                    if k is not self._all:
                        for r in rc[dd > _REACH]:
                            seg[r], tt[r], dist[r] = self._nearest_one(p[r], self._all)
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
