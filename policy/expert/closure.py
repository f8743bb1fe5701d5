"""A lane closure: the static obstacles that block the ego's lane together.

A closure is the blocking obstacle (a snapshot row that does not move: an
authored broken-down truck, a barrier, a cone) plus every other static obstacle
whose footprint reaches the ego's lane (its centre line +- ``lane_half``, in the
frame of the unshifted route), chained along the route with gaps shorter than
``gap`` (a taper of cones, a barrier and a works truck behind it are one
closure). The overtaking rule passes the whole span at once, keeps clear of its
members by its own path test (``path_clear``), and does not count the members
as traffic in the lane it passes by.
"""

from __future__ import annotations

import numpy as np

from policy.expert.hazards.scene import box_distance
from sim import car_constants as cc


def static_rows(agent) -> np.ndarray:
    """Snapshot rows of the obstacles that cannot move (not NPC vehicles)."""
    scene = agent.scene
    o = scene.obstacles[~scene.is_traffic[scene.obstacles]]
    snap = scene.snap
    if not len(o):
        return o
    spd = np.hypot(snap.vel[o, 0], snap.vel[o, 1])
    return o[~np.asarray(snap.moving)[o] & (spd < 0.1)]


def is_static(agent, i: int) -> bool:
    """Obstacle row ``i`` is a static obstacle (``static_rows``)."""
    return bool(np.isin(i, static_rows(agent)))


def route_frame(agent, rows: np.ndarray, base: np.ndarray):
    """Route arc length and lateral offset of ``rows`` on the unshifted route.

    Args:
        agent: the ``ExpertAgent``.
        rows: ``(C,)`` snapshot rows.
        base: ``(P, 2)`` the unshifted dense route points [m].

    Returns:
        ``(s, lat, e_lon, e_lat, ok)``, each ``(C,)``: arc length [m], offset to
        the left [m], footprint extent along / across the route [m], and whether
        the row lies within 5 m of the route from 30 points behind the ego to
        150 ahead.
    """
    snap, r = agent.scene.snap, agent.route
    lo = max(agent._idx - 30, 0)
    hi = min(agent._idx + 150, len(base))
    pts = base[lo:hi]
    n = len(rows)
    if not n or not len(pts):
        z = np.zeros(n)
        return z, z, z, z, np.zeros(n, dtype=bool)
    p = snap.pos[rows, :2]
    d2 = (pts[None, :, 0] - p[:, 0:1]) ** 2 + (pts[None, :, 1] - p[:, 1:2]) ** 2
    k = np.argmin(d2, axis=1)
    ok = d2[np.arange(n), k] <= 25.0
    j = lo + k
    h = r.yaw[j]
    c, s = np.cos(h), np.sin(h)
    dx, dy = p[:, 0] - base[j, 0], p[:, 1] - base[j, 1]
    along = dx * c + dy * s
    lat = -dx * s + dy * c
    rel = snap.yaw[rows] - h
    he = snap.half_extent[rows]
    e_lon = np.abs(np.cos(rel)) * he[:, 0] + np.abs(np.sin(rel)) * he[:, 1]
    e_lat = np.abs(np.sin(rel)) * he[:, 0] + np.abs(np.cos(rel)) * he[:, 1]
    return r.s_cum[j] + along, lat, e_lon, e_lat, ok


def closure(agent, i: int, base: np.ndarray, lane_half: float, gap: float):
    """The closure that static obstacle ``i`` belongs to (module docstring).

    Args:
        agent: the ``ExpertAgent``.
        i: the blocking obstacle's snapshot row.
        base: ``(P, 2)`` the unshifted dense route points [m].
        lane_half: half the ego lane's width [m].
        gap: members follow one another closer than this along the route [m].

    Returns:
        ``(rows, s_rear, s_front)``: the members (``i`` included) and the
        closure's route span [m], or None where ``i`` is off the route.
    """
    rows = static_rows(agent)
    if not np.isin(i, rows):
        rows = np.r_[rows, i]
    s, lat, e_lon, e_lat, ok = route_frame(agent, rows, base)
    me = int(np.flatnonzero(rows == i)[0])
    if not ok[me]:
        return None
    inside = ok & (np.abs(lat) - e_lat < lane_half)
    inside[me] = True
    rear, front = s - e_lon, s + e_lon
    lo, hi = float(rear[me]), float(front[me])
    member = np.zeros(len(rows), dtype=bool)
    member[me] = True
    grown = True
    while grown:
        add = inside & ~member & (rear < hi + gap) & (front > lo - gap)
        grown = bool(add.any())
        if grown:
            member |= add
            lo, hi = float(rear[member].min()), float(front[member].max())
    return rows[member], lo, hi


def path_clear(agent, pts: np.ndarray, yaw: np.ndarray, margin: float) -> bool:
    """The ego's footprint along ``pts`` keeps ``margin`` from every static obstacle.

    The footprint is approximated by three discs of radius ``WIDTH / 2`` on its
    long axis (centre and +-(LENGTH - WIDTH) / 2).

    Args:
        agent: the ``ExpertAgent``.
        pts: ``(W, 2)`` ego centre positions along the planned path [m].
        yaw: ``(W,)`` the path's headings there [rad].
        margin: clearance beyond the footprint [m].
    """
    rows = static_rows(agent)
    if not len(rows) or not len(pts):
        return True
    snap = agent.scene.snap
    a = 0.5 * (cc.LENGTH - cc.WIDTH)
    fwd = np.stack([np.cos(yaw), np.sin(yaw)], axis=1)
    samples = np.concatenate([pts, pts + a * fwd, pts - a * fwd])
    near = np.hypot(
        snap.pos[rows, 0:1] - samples[None, :, 0],
        snap.pos[rows, 1:2] - samples[None, :, 1],
    ).min(1) < 20.0 + snap.half_extent[rows].max(1)
    rows = rows[near]
    if not len(rows):
        return True
    d = box_distance(samples, snap.pos[rows], snap.yaw[rows], snap.half_extent[rows])
    return bool((d > 0.5 * cc.WIDTH + margin).all())


def heading_of(pts: np.ndarray) -> np.ndarray:
    """``(W,)`` headings [rad] of a polyline ``(W, 2)`` (forward differences)."""
    if len(pts) < 2:
        return np.zeros(len(pts))
    d = np.diff(pts, axis=0)
    h = np.arctan2(d[:, 1], d[:, 0])
    return np.r_[h, h[-1]] if len(h) else np.zeros(len(pts))


__all__ = ["closure", "heading_of", "is_static", "path_clear", "route_frame"]
