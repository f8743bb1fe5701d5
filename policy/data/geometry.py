"""GNSS, compass and ego-frame geometry shared by the collector, dataset and agents.

Frames (the paper's and TransFuser's, CARLA 0.9.10):

* **Metric GNSS frame** (``gnss_to_xy``): ``x = lat * 111324.60662786`` (north),
  ``y = lon * 111319.490945`` (east) [m], mean 0, as TF's ``RoutePlanner``. On mjtown
  (right-handed world, x east, y north, GeoReference at lat = lon = 0) this is
  ``(world y, world x)`` up to the Mercator scale (< 5e-5 relative).
* **theta** (``compass_to_theta``): the compass [rad], 0 facing north, pi/2 east;
  in the metric frame it is the heading measured from +x towards +y, so the
  forward unit vector is ``(cos theta, sin theta)`` and the right one
  ``(-sin theta, cos theta)``. NaN (CARLA's first tick) becomes 0.
* **Ego frame** (``to_ego``): origin at the ego, **x to the right, y forward** [m];
  TF's ``R(theta + pi/2).T @ (p - ego)`` followed by its ``y *= -1`` flip.

``RoutePlanner`` is TF's planner (``policy.expert.planner``: pops the points within
``min_distance``, returns ``route[1]``; plus its ``catch_up`` recovery) over a GNSS
plan: the learned agents use ``RoutePlanner(4.0, 50.0)`` on the leaderboard's
downsampled plan at test time; the collector records the far node of
``RoutePlanner(7.5, 25.0)`` on the same plan as ``x_command``/``y_command`` (TF's
train/test mismatch, which the paper's code inherits).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from policy.expert.planner import GPS_SCALE
from policy.expert.planner import RoutePlanner as _XYPlanner

__all__ = [
    "GPS_SCALE",
    "RoutePlanner",
    "bearing_deg",
    "compass_to_theta",
    "gnss_to_xy",
    "to_ego",
    "world_to_xy",
]


def gnss_to_xy(gnss: np.ndarray) -> np.ndarray:
    """GNSS ``(lat, lon[, alt])`` [deg] to the metric frame (module docstring).

    Args:
        gnss: ``(2,)``/``(3,)`` or ``(K, 2)``/``(K, 3)``.

    Returns:
        ``(2,)`` or ``(K, 2)`` float64 ``(x north, y east)`` [m].
    """
    g = np.asarray(gnss, dtype=np.float64)
    return g[..., :2] * GPS_SCALE


def world_to_xy(xyz: np.ndarray, geo=None) -> np.ndarray:
    """World positions [m] to the metric GNSS frame, through the GNSS conversion.

    Args:
        xyz: ``(3,)`` or ``(K, 3)`` world positions [m] (``(.., 2)`` gets z = 0).
        geo: ``worlds.roadmap.GeoReference`` (default lat = lon = 0, CARLA's).

    Returns:
        ``(2,)`` or ``(K, 2)`` [m], what a GNSS there would give via ``gnss_to_xy``.
    """
    from worlds.roadmap import GeoReference

    p = np.asarray(xyz, dtype=np.float64)
    if p.shape[-1] == 2:
        p = np.concatenate([p, np.zeros(p.shape[:-1] + (1,))], axis=-1)
    return gnss_to_xy((geo or GeoReference()).to_geodetic(p))


def compass_to_theta(compass: float) -> float:
    """Compass [rad] (0 north, pi/2 east) to ``theta`` [rad]; NaN -> 0 (TF)."""
    c = float(compass)
    return 0.0 if math.isnan(c) else c


def to_ego(points_xy: np.ndarray, ego_xy: Sequence[float], theta: float) -> np.ndarray:
    """Metric-frame points into the ego frame (x right, y forward) [m].

    Args:
        points_xy: ``(N, 2)`` or ``(2,)`` metric-frame points [m].
        ego_xy: ``(2,)`` ego position [m], same frame.
        theta: ego heading [rad] (``compass_to_theta``).

    Returns:
        ``(N, 2)`` (or ``(2,)``) float64: ``x`` to the right, ``y`` forward.

    Example:
        >>> to_ego([[1.0, 10.0]], [1.0, 0.0], 0.0)  # facing north, 10 m east
        array([[10.,  0.]])
    """
    p = np.asarray(points_xy, dtype=np.float64)
    th = compass_to_theta(theta)
    c, s = math.cos(th), math.sin(th)
    d = p - np.asarray(ego_xy, dtype=np.float64)[:2]
    right = -s * d[..., 0] + c * d[..., 1]
    fwd = c * d[..., 0] + s * d[..., 1]
    return np.stack([right, fwd], axis=-1)


def bearing_deg(ego_xy: Sequence[float], theta: float, target_xy) -> float:
    """TF's ``_get_angle_to``: bearing of a target [deg], positive to the right."""
    x, y = to_ego(np.asarray(target_xy, dtype=np.float64), ego_xy, theta)
    if x == 0.0 and y == 0.0:
        return 0.0
    return math.degrees(math.atan2(x, y))


def _plan_xy(plan) -> tuple[np.ndarray, np.ndarray]:
    """``[(gps, RoadOption), ...]`` (GpsPoint, dict or sequence) -> (K, 2), (K,)."""
    pts, cmds = [], []
    for g, opt in plan:
        if hasattr(g, "lat"):
            lat, lon = float(g.lat), float(g.lon)
        elif isinstance(g, dict):
            lat, lon = float(g["lat"]), float(g["lon"])
        else:
            lat, lon = float(g[0]), float(g[1])
        pts.append((lat, lon))
        cmds.append(int(opt))
    return gnss_to_xy(np.asarray(pts).reshape(-1, 2)), np.asarray(cmds, np.int64)


class RoutePlanner:
    """TF's ``RoutePlanner`` over a GNSS plan (module docstring).

    Args:
        min_distance: route points this close to the ego are passed [m].
        max_distance: route length examined ahead of the last passed point [m].
        catch_up: also advance to the nearest window point when the ego is off the
            route (``policy.expert.planner``); False is TF's exact rule.

    Example::

        planner = RoutePlanner(4.0, 50.0)
        planner.set_route(agent._global_plan)         # [(GpsPoint, RoadOption), ...]
        target, command = planner.run_step(gnss_to_xy(gps))
        target_ego = to_ego(target, gnss_to_xy(gps), compass_to_theta(compass))
    """

    def __init__(
        self, min_distance: float, max_distance: float, catch_up: bool = True
    ) -> None:
        self._p = _XYPlanner(min_distance, max_distance, catch_up=catch_up)
        self.min_distance = float(min_distance)
        self.max_distance = float(max_distance)

    def set_route(self, plan, gps: bool = True) -> None:
        """Set the route.

        Args:
            plan: ``[(gps point, RoadOption), ...]`` with gps points as
                ``GpsPoint``, ``{"lat", "lon"}`` dicts or ``(lat, lon[, alt])``
                (``gps=True``); or ``[((x, y, ...), RoadOption), ...]`` already in
                the metric frame (``gps=False``).
            gps: whether the plan's points are GNSS.

        Raises:
            ValueError: an empty plan.
        """
        if gps:
            pts, cmds = _plan_xy(plan)
        else:
            pts = np.asarray([[float(p[0]), float(p[1])] for p, _ in plan]).reshape(
                -1, 2
            )
            cmds = np.asarray([int(o) for _, o in plan], np.int64)
        self._p.set_route(pts, cmds)

    @property
    def points(self) -> np.ndarray:
        """``(K, 2)`` route points in the metric frame [m]."""
        return self._p.points

    def __len__(self) -> int:
        """Points left, as the length of TF's deque."""
        return len(self._p)

    def run_step(self, pos_xy: Sequence[float]) -> tuple[np.ndarray, int]:
        """Pop passed points; return ``(target (2,) [m], RoadOption)``."""
        pt, cmd = self._p.run_step(pos_xy)
        return np.array(pt, dtype=np.float64), int(cmd)
