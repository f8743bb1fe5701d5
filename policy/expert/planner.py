"""TransFuser's ``RoutePlanner``: the next route target for a position, vectorised.

TF21 (``team_code/planner.py``) keeps the route in a deque and
each step pops the points within ``min_distance`` of the ego (the farthest such
point among those whose preceding route length stays within ``max_distance``),
then returns ``route[1]``. Here the route is an array with a head index instead
of a deque (the same pops), and one addition for recovery:
``catch_up`` (default on) also advances the head to the window point nearest the
ego when no point is within ``min_distance`` and that point is nearer than the
head, so a car pushed off the route steers back onto it ahead of itself rather
than turning around for a point it has passed.

GNSS plans: ``gps_to_xy`` converts (lat, lon) with TF's CARLA 0.9.10 scale, or
``GeoReference.to_world`` when a road map is at hand. ``smooth_lane_changes``
spreads the dense route's lane-change jumps for steering.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

# TF21 planner.py constants (CARLA 0.9.10): metres per degree of (lat, lon).
GPS_SCALE = np.array([111324.60662786, 111319.490945])
NEAR_PLANNER = (4.0, 50.0)  # (min_distance, max_distance) on the dense route [m]
FAR_PLANNER = (7.5, 25.0)  # on the downsampled plan [m]


def gps_to_xy(latlon: np.ndarray) -> np.ndarray:
    """``(K, 2)`` (lat, lon) [deg] to TF's metric frame ``(K, 2)`` [m] (mean 0)."""
    return np.asarray(latlon, dtype=np.float64)[:, :2] * GPS_SCALE


class RoutePlanner:
    """Next target along a route (TF21 semantics plus ``catch_up``).

    Args:
        min_distance: points this close to the ego are passed [m].
        max_distance: route length examined ahead of the head [m].
        catch_up: advance to the nearest window point when none is within
            ``min_distance`` (see the module docstring).

    Attributes:
        points: ``(K, 2)`` route points [m]; commands: ``(K,)`` int RoadOptions.
        head: index of ``route[0]`` (the last passed point).
    """

    def __init__(
        self, min_distance: float, max_distance: float, catch_up: bool = True
    ) -> None:
        if not (min_distance > 0.0 and max_distance > 0.0):
            raise ValueError(
                "expected min_distance > 0 and max_distance > 0 [m]: got "
                f"{min_distance!r}, {max_distance!r}"
            )
        self.min_distance = float(min_distance)
        self.max_distance = float(max_distance)
        self.catch_up = bool(catch_up)
        self.points = np.zeros((0, 2))
        self.commands = np.zeros(0, dtype=np.int64)
        self._cum = np.zeros(0)
        self._px: list[float] = []
        self._py: list[float] = []
        self._cl: list[float] = []
        self.head = 0

    def set_route(
        self, points: np.ndarray, commands: Sequence[int] | None = None
    ) -> None:
        """Replace the route.

        Args:
            points: ``(K, 2)`` or ``(K, 3)`` [m], K >= 1.
            commands: ``(K,)`` RoadOption values (default LANEFOLLOW, 4).

        Raises:
            ValueError: an empty route or mismatched lengths.
        """
        pts = np.asarray(points, dtype=np.float64)
        if pts.ndim != 2 or len(pts) < 1 or pts.shape[1] < 2:
            raise ValueError(
                f"expected route points (K, 2) with K >= 1: got shape {pts.shape}; "
                "to fix, pass the plan's positions"
            )
        cmd = np.full(len(pts), 4, np.int64) if commands is None else commands
        cmd = np.asarray(cmd, dtype=np.int64)
        if cmd.shape != (len(pts),):
            raise ValueError(
                f"expected {len(pts)} commands: got shape {cmd.shape}; to fix, give "
                "one RoadOption per point"
            )
        self.points = np.ascontiguousarray(pts[:, :2])
        self.commands = cmd
        seg = np.hypot(*np.diff(self.points, axis=0).T) if len(pts) > 1 else []
        self._cum = np.concatenate([[0.0], np.cumsum(seg)])
        self._px = self.points[:, 0].tolist()  # Python floats for the step loop
        self._py = self.points[:, 1].tolist()
        self._cl = self._cum.tolist()
        self.head = 0

    def replace_points(self, points: np.ndarray) -> None:
        """Move the route's points (same count and commands; the head is kept).

        Args:
            points: ``(K, 2+)`` [m], K as the current route.
        """
        pts = np.ascontiguousarray(np.asarray(points, dtype=np.float64)[:, :2])
        if pts.shape != self.points.shape:
            raise ValueError(
                f"expected {self.points.shape} points: got {pts.shape}; to fix, "
                "call set_route for a new route"
            )
        head = self.head
        self.set_route(pts, self.commands)
        self.head = head

    def __len__(self) -> int:
        """Points left (``route[head:]``), as the length of TF's deque."""
        return len(self.points) - self.head

    def run_step(self, pos: Sequence[float]) -> tuple[np.ndarray, int]:
        """Pop passed points and return the target.

        Args:
            pos: ``(2,)`` ego position [m].

        Returns:
            ``(point (2,), command)``: ``route[1]`` after the pops (``route[0]``
            when one point is left).
        """
        n, k = len(self.points), self.head
        if n - k <= 1:
            return self.points[k], int(self.commands[k])
        x, y = float(pos[0]), float(pos[1])
        # TF loop: point i is examined while the route length up to i-1 <= max.
        # A Python loop over the window (~50 points on the dense route; numpy's
        # per-call overhead costs more): the farthest point within min_distance
        # (first of equals), else (catch_up) the nearest one (first of equals).
        px, py, cl = self._px, self._py, self._cl
        limit = cl[k] + self.max_distance
        near_d, near_j = math.inf, -1
        in_d, in_j = -math.inf, -1
        lo_d = self.min_distance
        hypot = math.hypot
        for j in range(k + 1, n):
            if cl[j - 1] > limit:
                break
            d = hypot(px[j] - x, py[j] - y)
            if d <= lo_d:
                if d > in_d:
                    in_d, in_j = d, j
            elif d < near_d:
                near_d, near_j = d, j
        to_pop = 0
        if in_j >= 0:
            to_pop = in_j - k
        elif self.catch_up and near_j >= 0:
            if near_d < hypot(px[k] - x, py[k] - y):
                to_pop = near_j - k
        self.head = min(k + to_pop, max(n - 2, k))
        i = self.head + 1
        return self.points[i], int(self.commands[i])


def smooth_lane_changes(
    points: np.ndarray, options: np.ndarray, length: float
) -> np.ndarray:
    """Spread each lane-change jump of a dense route over the preceding points.

    The dense route jumps sideways by a lane width between the last point on the
    old lane and the first on the new one (CARLA's and ours); steering at a 4 m
    target through that jump overshoots. The ``length`` [m] of points before each
    jump are shifted towards the new lane linearly (0 at the start, full at the
    jump), so the change is a diagonal ending where the route reaches the new
    lane.

    Args:
        points: ``(N, 2)`` dense points [m], 1 m apart.
        options: ``(N,)`` RoadOptions (CHANGELANELEFT 5 / RIGHT 6 mark the jumps).
        length: blend length [m]; 0 keeps the points.

    Returns:
        ``(N, 2)`` points (a copy).
    """
    out = np.array(points, dtype=np.float64)[:, :2]
    n_blend = int(round(length))
    if n_blend < 1 or len(out) < 3:
        return out
    change = np.isin(options, (5, 6))
    for i in np.flatnonzero(change[1:] & change[:-1]) + 1:
        a, b = out[i - 1], out[i]
        t = a - out[i - 2] if i >= 2 else b - a
        t = t / max(float(np.hypot(*t)), 1e-9)
        jump = b - a
        lat = jump - float(jump @ t) * t  # sideways part of the jump
        k0 = max(i - n_blend, 0)
        w = (np.arange(k0, i) - (i - n_blend) + 1) / n_blend  # (0, 1]
        out[k0:i] += w[:, None] * lat[None, :]
    return out
