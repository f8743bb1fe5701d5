"""RouteCompletionTest (scenario_runner 0.9.10): a windowed arc-length index.

Each step the ego passes route point ``k`` (of the window ``index .. index + 2``) when
``dot(ego - point_k, forward_k) > 0``; RC = 100 x ``s_cum[index] / s_cum[-1]``. The
route is completed (RC := 100) when RC > 99 % and the ego is within 10 m of the last
point. Skipping more than 2 points ahead does not advance the index.
"""

from __future__ import annotations

import math

import numpy as np

WINDOW = 2  # extra points checked after the current one (3 in all)
DISTANCE_THRESHOLD = 10.0  # [m] to the goal for success
COMPLETION_THRESHOLD = 99.0  # [%]


class RouteCompletionTracker:
    """Incremental route completion on a dense route.

    Args:
        route: the dense route (``points (N, 3)``, ``yaw (N,)``, ``s_cum (N,)``).
    """

    def __init__(self, route) -> None:
        self.points = np.asarray(route.points, dtype=np.float64).reshape(-1, 3)
        yaw = np.asarray(route.yaw, dtype=np.float64)
        self.forward = np.stack([np.cos(yaw), np.sin(yaw), np.zeros_like(yaw)], 1)
        self.accum = np.asarray(route.s_cum, dtype=np.float64)
        self.total = float(self.accum[-1]) if len(self.accum) else 0.0
        # Python floats for the per-step test (a 3-point window: numpy's per-call
        # overhead dominates). Same arithmetic order as the numpy form.
        self._px = self.points[:, 0].tolist()
        self._py = self.points[:, 1].tolist()
        self._fx = self.forward[:, 0].tolist()
        self._fy = self.forward[:, 1].tolist()
        self._acc = self.accum.tolist()
        self._goal = self.points[-1].tolist() if len(self.points) else [0.0] * 3
        self.index = 0
        self.rc = 0.0  # [%]
        self.completed = False

    def update(self, pos) -> bool:
        """Advance with the ego position ``(3,)`` [m]; True once completed."""
        if self.completed:
            return True
        n = len(self.points)
        if n == 0:
            return False
        x, y, z = float(pos[0]), float(pos[1]), float(pos[2])
        lo, hi = self.index, min(self.index + WINDOW + 1, n)
        px, py, fx, fy = self._px, self._py, self._fx, self._fy
        last = -1
        for k in range(lo, hi):  # the forward vectors are level (z = 0)
            if (x - px[k]) * fx[k] + (y - py[k]) * fy[k] > 0.0:
                last = k
        if last >= 0:
            self.index = last
            self.rc = 100.0 * self._acc[last] / self.total if self.total else 0.0
        gx, gy, gz = self._goal
        goal = math.sqrt((x - gx) ** 2 + (y - gy) ** 2 + (z - gz) ** 2)
        if (self.rc > COMPLETION_THRESHOLD or self.total == 0.0) and (
            goal < DISTANCE_THRESHOLD
        ):
            self.completed = True
            self.rc = 100.0
        return self.completed


def route_completion(log, route=None, end: int | None = None):
    """Route completion over a log.

    Args:
        log: an ``EpisodeLog``.
        route: the dense route (default ``log.route``).
        end: last row judged (inclusive; default the last row).

    Returns:
        ``(rc [%], completed, index)``: RC at ``end``, whether the goal was reached,
        and the ``(T,)`` int64 route index after each row (-1 after ``end``).
    """
    tr = RouteCompletionTracker(log.route if route is None else route)
    n = len(log)
    last = n - 1 if end is None else min(end, n - 1)
    index = np.full(n, -1, dtype=np.int64)
    pos = log.pos
    for i in range(last + 1):
        tr.update(pos[i])
        index[i] = tr.index
    return tr.rc, tr.completed, index
