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
