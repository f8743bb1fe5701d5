"""InRouteTest (scenario_runner 0.9.10): route deviation, which ends the route.

Each step, the nearest (2D) of the route points ``index .. index + 5``; the ego
deviates when that distance is >= 30 m, or when the route distance advanced while
>= 15 m away (``offroad_min = offroad_max / 2``) exceeds 30 % of the route length.
"""

from __future__ import annotations

import math

import numpy as np

OFFROAD_MAX = 30.0  # [m]
OFFROAD_MIN = OFFROAD_MAX / 2  # [m]
MAX_ROUTE_PERCENTAGE = 30.0  # [%]
WINDOW = 5


class InRouteTracker:
    """Incremental InRouteTest.

    Args:
        route: the dense route (``points (N, 3)``, ``s_cum (N,)``).
    """

    def __init__(self, route) -> None:
        self.points = np.asarray(route.points, dtype=np.float64).reshape(-1, 3)
        self.accum = np.asarray(route.s_cum, dtype=np.float64)
        self._px = self.points[:, 0].tolist()  # Python floats: a 6-point window
        self._py = self.points[:, 1].tolist()
        self._acc = self.accum.tolist()
        self._total = float(self.accum[-1]) if len(self.accum) else 0.0
        self.index = 0
        self.out_distance = 0.0  # [m] route advanced while not in the safe band
        self.in_safe_route = True
        self.failed = False

    def update(self, pos) -> bool:
        """Advance with the ego position ``(3,)`` [m]; True once deviated."""
        if self.failed or len(self.points) == 0:
            return self.failed
        x, y = float(pos[0]), float(pos[1])
        lo, hi = self.index, min(self.index + WINDOW + 1, len(self._px))
        px, py = self._px, self._py
        closest, shortest = lo, math.inf
        for k in range(lo, hi):
            d = math.hypot(x - px[k], y - py[k])
            if d <= shortest:  # ties: the later point, as CARLA
                closest, shortest = k, d
        off_route = True
        if shortest < OFFROAD_MAX:
            off_route = False
            self.in_safe_route = shortest < OFFROAD_MIN
        if closest != self.index:
            new = self._acc[closest] - self._acc[self.index]
            if not self.in_safe_route:
                self.out_distance += new
                total = self._total
                if (
                    total > 0
                    and 100.0 * self.out_distance / total > MAX_ROUTE_PERCENTAGE
                ):
                    off_route = True
            self.index = closest
        self.failed = off_route
        return self.failed


def route_deviation(log, route=None, end: int | None = None) -> int | None:
    """First row at which the ego deviated from the route, or None."""
    tr = InRouteTracker(log.route if route is None else route)
    last = len(log) - 1 if end is None else min(end, len(log) - 1)
    pos = log.pos
    for i in range(last + 1):
        if tr.update(pos[i]):
            return i
    return None
