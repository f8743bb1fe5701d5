"""RouteCompletionTest (scenario_runner 0.9.10): a windowed arc-length index.

Each step the ego passes route point ``k`` (of the window ``index .. index + 2``) when
``dot(ego - point_k, forward_k) > 0``; RC = 100 x ``s_cum[index] / s_cum[-1]``. The
route is completed (RC := 100) when RC > 99 % and the ego is within 10 m of the last
point. Skipping more than 2 points ahead does not advance the index.
"""

from __future__ import annotations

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
        p = np.asarray(pos, dtype=np.float64)
        lo, hi = self.index, min(self.index + WINDOW + 1, n)
        dots = ((p - self.points[lo:hi]) * self.forward[lo:hi]).sum(1)
        passed = np.flatnonzero(dots > 0.0)
        if len(passed):
            self.index = lo + int(passed[-1])
            self.rc = 100.0 * self.accum[self.index] / self.total if self.total else 0.0
        goal = float(np.linalg.norm(p - self.points[-1]))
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
