"""Vectorised planar geometry of vehicle footprints: corners and box overlap."""

from __future__ import annotations

import numpy as np


def box_corners(
    xy: np.ndarray, yaw: np.ndarray, length: np.ndarray, width: np.ndarray
) -> np.ndarray:
    """Corners of oriented boxes.

    Args:
        xy: ``(N, 2)`` centres [m].
        yaw: ``(N,)`` headings [rad].
        length: ``(N,)`` box lengths along the heading [m].
        width: ``(N,)`` box widths [m].

    Returns:
        ``(N, 4, 2)`` corners [m], counter-clockwise from front-left.
    """
    c, s = np.cos(yaw), np.sin(yaw)
    hl, hw = 0.5 * np.asarray(length), 0.5 * np.asarray(width)
    fx, fy = c * hl, s * hl  # half-length along the heading
    lx, ly = -s * hw, c * hw  # half-width to the left
    x, y = xy[:, 0], xy[:, 1]
    cx = np.stack([x + fx + lx, x - fx + lx, x - fx - lx, x + fx - lx], axis=1)
    cy = np.stack([y + fy + ly, y - fy + ly, y - fy - ly, y + fy - ly], axis=1)
    return np.stack([cx, cy], axis=-1)


def boxes_overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Separating-axis test between pairs of convex quadrilaterals.

    Args:
        a: ``(K, 4, 2)`` corners of the first box of each pair [m].
        b: ``(K, 4, 2)`` corners of the second box [m].

    Returns:
        ``(K,)`` bool, True where the pair's boxes overlap (touching counts as not).
    """
    ea = a[:, 1] - a[:, 0]
    eb = b[:, 1] - b[:, 0]
    fa = a[:, 2] - a[:, 1]
    fb = b[:, 2] - b[:, 1]
    axes = np.stack([ea, fa, eb, fb], axis=1)  # (K, 4, 2), edge directions
    axes = np.stack([-axes[..., 1], axes[..., 0]], axis=-1)  # normals
    pa = np.einsum("kcd,kad->kac", a, axes)  # (K, 4 axes, 4 corners)
    pb = np.einsum("kcd,kad->kac", b, axes)
    sep = (pa.max(-1) <= pb.min(-1)) | (pb.max(-1) <= pa.min(-1))  # (K, 4)
    return ~sep.any(-1)


def overlapping_pairs(
    corners: np.ndarray, active: np.ndarray | None = None
) -> np.ndarray:
    """All pairs of overlapping boxes among a set.

    Args:
        corners: ``(N, 4, 2)`` box corners [m].
        active: optional ``(N,)`` bool; inactive boxes are ignored.

    Returns:
        ``(P, 2)`` int index pairs ``i < j`` whose boxes overlap.
    """
    n = len(corners)
    centre = corners.mean(1)
    radius = np.linalg.norm(corners[:, 0] - centre, axis=1)
    d = np.linalg.norm(centre[:, None] - centre[None], axis=-1)
    near = d < radius[:, None] + radius[None]
    near &= np.triu(np.ones((n, n), dtype=bool), 1)
    if active is not None:
        near &= active[:, None] & active[None]
    i, j = np.nonzero(near)
    if len(i) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    hit = boxes_overlap(corners[i], corners[j])
    return np.stack([i[hit], j[hit]], axis=1)


# Half-width classes of vehicles for obstacle look-ups [m]: a lane point counts as
# blocked for a vehicle of class c when an obstacle comes within HW_CLASS[c] of it
# (bicycles and motorbikes 0.4, cars and vans 1.0, trucks 1.25).
HW_CLASS = np.array([0.4, 1.0, 1.25])
EGO_MARGIN = 0.3  # clearance vehicles keep from an ego's box [m]
PED_REACH = 0.6  # a pedestrian's radius (0.3 m) plus clearance (0.3 m) [m]


def ego_points(graph, pos: np.ndarray, yaw: np.ndarray, half: tuple[float, float]):
    """Lane centre-line points covered by ego boxes.

    Args:
        graph: the ``LaneGraph``.
        pos: ``(E, 3)`` ego box centres [m].
        yaw: ``(E,)`` ego headings [rad].
        half: half length and half width of an ego [m].

    Returns:
        ``(ego, point, d)``: ``(H,)`` ego index, index into ``graph.pts`` and the
        distance [m] from the point to the box, less ``EGO_MARGIN``, for points
        with ``d < HW_CLASS[-1]`` at the ego's level (within 2.5 m).
    """
    hl, hw = half
    q, pt = graph.points_near(pos[:, :2], float(np.hypot(hl, hw)) + 1.6)
    p = graph.pts[pt]
    c, s = np.cos(yaw)[q], np.sin(yaw)[q]
    dx, dy = p[:, 0] - pos[q, 0], p[:, 1] - pos[q, 1]
    lx = np.maximum(np.abs(c * dx + s * dy) - hl, 0.0)
    ly = np.maximum(np.abs(c * dy - s * dx) - hw, 0.0)
    d = np.sqrt(lx * lx + ly * ly) - EGO_MARGIN
    ok = (d < HW_CLASS[-1]) & (np.abs(p[:, 2] - pos[q, 2]) < 2.5)
    return q[ok], pt[ok], d[ok]


def ped_points(graph, pos: np.ndarray):
    """Lane centre-line points near pedestrians (or their predicted positions).

    Args:
        graph: the ``LaneGraph``.
        pos: ``(Q, 3)`` pedestrian positions (feet) [m].

    Returns:
        ``(point, d)``: index into ``graph.pts`` and distance less ``PED_REACH``
        [m], for points with ``d < HW_CLASS[-1]`` within 2 m in height.
    """
    q, pt = graph.points_near(pos[:, :2], HW_CLASS[-1] + PED_REACH)
    p = graph.pts[pt]
    dx, dy = p[:, 0] - pos[q, 0], p[:, 1] - pos[q, 1]
    d = np.sqrt(dx * dx + dy * dy) - PED_REACH
    ok = (d < HW_CLASS[-1]) & (np.abs(p[:, 2] - pos[q, 2]) < 2.0)
    return pt[ok], d[ok]
