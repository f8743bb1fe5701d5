"""Vectorised geometry of the expert's hazard rules (numpy over many objects at once).

TransFuser's 2021 autopilot tests, with route-aware refinements that the privileged
expert can afford (each documented where it applies):

* ``vehicle_cone``: TF's cone. Ahead range ``s1 = max(10, 3 |v|)`` [m]; a vehicle
  is skipped if its heading differs by more than 60 deg unless it is within 15 deg
  of the ego's heading and closer than ``s1``; skipped beyond 30 deg or ``s1``.
* ``in_corridor``: footprint samples of each vehicle within a lateral distance of
  the route points ahead (the ego's swept corridor).
* ``walker_segments``: TF's 2x2 segment test (ego 10 m along its heading; walker
  from 3 m behind, 8 m along its yaw, scaled by its speed below 0.05 m/s).
* ``points_in_quads``: point-in-convex-quadrilateral (stop-sign trigger boxes).
* ``boxes_overlap``: separating-axis test of one oriented box against many (the
  creep safety box).

Frames: world x east, y north, yaw counter-clockwise from +x [rad].
"""

from __future__ import annotations

import math

import numpy as np

_COS15, _COS30, _COS60 = (math.cos(math.radians(a)) for a in (15.0, 30.0, 60.0))
_U: dict[int, np.ndarray] = {}  # footprint_samples' fractions along the length


def vehicle_cone(
    ego_xy: np.ndarray,
    ego_yaw: float,
    s1: float,
    pos: np.ndarray,
    yaw: np.ndarray,
    mask: np.ndarray | None = None,
) -> np.ndarray:
    """TF21's ``_is_vehicle_hazard`` rules for every vehicle at once.

    Args:
        ego_xy: ``(2,)`` ego position [m].
        ego_yaw: ego heading [rad].
        s1: look-ahead distance [m] (TF: ``max(10, 3 |v_ego|)``).
        pos: ``(N, 2+)`` vehicle positions [m].
        yaw: ``(N,)`` vehicle headings [rad].
        mask: ``(N,)`` bool, vehicles to consider (e.g. ``active``).

    Returns:
        ``(N,)`` bool, the vehicles TF would brake for.
    """
    dx = pos[:, 0] - ego_xy[0]
    dy = pos[:, 1] - ego_xy[1]
    dist = np.hypot(dx, dy)
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    cos_to = (dx * c + dy * s) / (dist + 1e-4)  # cos(angle to car)
    cos_head = np.cos(yaw - ego_yaw)  # cos(angle between headings)
    near = dist <= s1
    keep = near & (cos_to >= _COS30) & ((cos_head >= _COS60) | (cos_to > _COS15))
    return keep if mask is None else keep & mask


def footprint_samples(
    pos: np.ndarray, yaw: np.ndarray, length: np.ndarray, width: np.ndarray, m: int = 7
) -> np.ndarray:
    """Points on the two long edges and the axis of each footprint.

    Args:
        pos: ``(C, 2+)`` centres [m].
        yaw: ``(C,)`` headings [rad].
        length: ``(C,)`` footprint lengths [m].
        width: ``(C,)`` footprint widths [m].
        m: samples along the length (spacing ``length / (m - 1)``).

    Returns:
        ``(C, 3 m, 2)`` points [m]: left edge, axis and right edge.
    """
    u = _U.get(m)
    if u is None:
        u = _U[m] = np.linspace(-0.5, 0.5, m)  # (m,)
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    along = u[None, :] * length[:, None]  # (C, m)
    half = 0.5 * width[:, None]
    out = np.empty((len(yaw), 3, m, 2))
    for k, side in enumerate((1.0, 0.0, -1.0)):
        lat = side * half
        out[:, k, :, 0] = pos[:, :1] + along * c - lat * s
        out[:, k, :, 1] = pos[:, 1:2] + along * s + lat * c
    return out.reshape(len(yaw), 3 * m, 2)


def in_corridor(samples: np.ndarray, path: np.ndarray, half_width: float) -> np.ndarray:
    """Which objects have a sample within ``half_width`` of a path point.

    Args:
        samples: ``(C, P, 2)`` points of each object [m].
        path: ``(W, 2)`` path points [m] (1 m apart on the dense route).
        half_width: corridor half-width [m].

    Returns:
        ``(C,)`` bool.
    """
    if len(path) == 0 or samples.shape[0] == 0:
        return np.zeros(samples.shape[0], dtype=bool)
    d2 = (samples[:, :, None, 0] - path[None, None, :, 0]) ** 2 + (
        samples[:, :, None, 1] - path[None, None, :, 1]
    ) ** 2  # (C, P, W)
    return (d2.reshape(len(samples), -1) <= half_width * half_width).any(1)


def walker_segments(
    ego_xy: np.ndarray,
    ego_yaw: float,
    pos: np.ndarray,
    yaw: np.ndarray,
    speed: np.ndarray,
    ego_length: float = 10.0,
    mask: np.ndarray | None = None,
) -> np.ndarray:
    """TF21's ``_is_walker_hazard``: does each walker's segment cross the ego's?

    Ego segment: from its position, ``ego_length`` [m] along its heading. Walker
    segment: from 3 m behind it, 8 m along its yaw, both scaled by its speed if the
    speed is below 0.05 m/s (so a standing walker is a point and, as in TF, is
    never detected here: ``expert`` adds a corridor test). A near-parallel pair
    (``|det| < 1e-3``) does not collide.

    Returns:
        ``(M,)`` bool.
    """
    v1x, v1y = ego_length * math.cos(ego_yaw), ego_length * math.sin(ego_yaw)
    hx, hy = np.cos(yaw), np.sin(yaw)
    slow = speed < 0.05
    hx = np.where(slow, hx * speed, hx)
    hy = np.where(slow, hy * speed, hy)
    bx = pos[:, 0] - 3.0 * hx - ego_xy[0]
    by = pos[:, 1] - 3.0 * hy - ego_xy[1]
    v2x, v2y = 8.0 * hx, 8.0 * hy
    det = v2x * v1y - v1x * v2y  # det([v1, -v2])
    ok = np.abs(det) >= 1e-3
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    t1 = (v2x * by - v2y * bx) * inv
    t2 = (v1x * by - v1y * bx) * inv
    hit = ok & (t1 >= 0) & (t1 <= 1) & (t2 >= 0) & (t2 <= 1)
    return hit if mask is None else hit & mask


def points_in_quads(points: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """Which points lie in which convex quadrilaterals (either winding).

    Args:
        points: ``(P, 2)`` [m].
        quads: ``(Q, 4, 2)`` corners in order [m].

    Returns:
        ``(Q, P)`` bool.
    """
    a = quads  # (Q, 4, 2)
    e = np.roll(a, -1, axis=1) - a  # (Q, 4, 2) edges
    rx = points[None, None, :, 0] - a[:, :, None, 0]  # (Q, 4, P)
    ry = points[None, None, :, 1] - a[:, :, None, 1]
    cross = e[:, :, None, 0] * ry - e[:, :, None, 1] * rx
    return (cross >= 0).all(1) | (cross <= 0).all(1)


def boxes_overlap(
    centre: np.ndarray,
    yaw: float,
    half_l: float,
    half_w: float,
    pos: np.ndarray,
    yaws: np.ndarray,
    half_ls: np.ndarray,
    half_ws: np.ndarray,
) -> np.ndarray:
    """Separating-axis test of one oriented box against ``N`` others.

    Args:
        centre: ``(2,)`` box centre [m].
        yaw: its heading [rad].
        half_l: its half length [m].
        half_w: its half width [m].
        pos: ``(N, 2+)`` other centres [m].
        yaws: ``(N,)`` their headings [rad].
        half_ls: ``(N,)`` their half lengths [m].
        half_ws: ``(N,)`` their half widths [m].

    Returns:
        ``(N,)`` bool, True where the boxes overlap.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    cn, sn = np.cos(yaws), np.sin(yaws)
    dx, dy = pos[:, 0] - centre[0], pos[:, 1] - centre[1]
    # axes of box A (c, s), (-s, c); of boxes B (cn, sn), (-sn, cn)
    ab_cc = np.abs(c * cn + s * sn)  # |a_x . b_x| = |a_y . b_y|
    ab_cs = np.abs(-c * sn + s * cn)  # |a_x . b_y| = |a_y . b_x|
    sep = np.abs(dx * c + dy * s) > half_l + half_ls * ab_cc + half_ws * ab_cs
    sep |= np.abs(-dx * s + dy * c) > half_w + half_ls * ab_cs + half_ws * ab_cc
    sep |= np.abs(dx * cn + dy * sn) > half_ls + half_l * ab_cc + half_w * ab_cs
    sep |= np.abs(-dx * sn + dy * cn) > half_ws + half_l * ab_cs + half_w * ab_cc
    return ~sep
