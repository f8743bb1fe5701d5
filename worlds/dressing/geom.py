"""Polyline and triangle helpers for dressing a town (pure numpy, no MuJoCo).

Conventions: polylines are ``(N, 2)`` or ``(N, 3)`` float64 [m]; the left normal of
a direction ``(dx, dy)`` is ``(-dy, dx)``; faces are ``(M, 3)`` int32, counter-
clockwise seen from outside (from above for ground surfaces).
"""

from __future__ import annotations

import math

import numpy as np


def arclength(p: np.ndarray) -> np.ndarray:
    """``(N,)`` cumulative xy arc length [m] of a polyline ``(N, D)``."""
    seg = np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(seg)])


def interp(p: np.ndarray, s: np.ndarray | float) -> np.ndarray:
    """Points at arc lengths ``s`` along ``p``: ``(K, D)`` (or ``(D,)``)."""
    sp = arclength(p)
    s = np.clip(s, 0.0, sp[-1])
    return np.stack([np.interp(s, sp, p[:, k]) for k in range(p.shape[1])], axis=-1)


def tangents(p: np.ndarray) -> np.ndarray:
    """``(N, 2)`` unit xy tangents at the vertices (averaged at interior vertices)."""
    d = np.diff(p[:, :2], axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    t = np.empty((len(p), 2))
    t[0], t[-1] = d[0], d[-1]
    if len(p) > 2:
        t[1:-1] = d[:-1] + d[1:]
    return t / np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-9)


def left_normals(p: np.ndarray) -> np.ndarray:
    """``(N, 2)`` unit left normals at the vertices of ``p``."""
    t = tangents(p)
    return np.stack([-t[:, 1], t[:, 0]], axis=1)


def offset(p: np.ndarray, d: float | np.ndarray) -> np.ndarray:
    """Offset a polyline ``d`` [m] to its left (negative: right); keeps z."""
    out = np.array(p, dtype=np.float64, copy=True)
    out[:, :2] += left_normals(p) * np.reshape(d, (-1, 1))
    return out


def simplify(p: np.ndarray, tol: float, z_weight: float = 1.0) -> np.ndarray:
    """Douglas-Peucker: indices of the vertices to keep (always first and last).

    Args:
        p: ``(N, D)`` polyline.
        tol: maximum deviation [m] of dropped vertices from the kept chords.
        z_weight: scale of the z coordinate (D == 3) in the deviation.

    Returns:
        ``(K,)`` sorted int indices.
    """
    q = np.array(p, dtype=np.float64)
    if q.shape[1] == 3:
        q[:, 2] *= z_weight
    keep = np.zeros(len(q), dtype=bool)
    keep[[0, -1]] = True
    stack = [(0, len(q) - 1)]
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            continue
        seg = q[b] - q[a]
        rel = q[a + 1 : b] - q[a]
        n2 = float(seg @ seg)
        if n2 < 1e-12:
            dist = np.linalg.norm(rel, axis=1)
        else:
            t = np.clip(rel @ seg / n2, 0.0, 1.0)
            dist = np.linalg.norm(rel - t[:, None] * seg, axis=1)
        i = int(np.argmax(dist))
        if dist[i] > tol:
            m = a + 1 + i
            keep[m] = True
            stack += [(a, m), (m, b)]
    return np.flatnonzero(keep)


def strip(left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate the band between two ``(M, 3)`` edges into an upward mesh."""
    m = len(left)
    v = np.concatenate([left, right])
    i = np.arange(m - 1)
    f = np.concatenate(
        [np.stack([i, m + i, m + i + 1], 1), np.stack([i, m + i + 1, i + 1], 1)]
    )
    return v, face_up(v, f)


def band(p: np.ndarray, width: float, z: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """A flat band of ``width`` [m] centred on polyline ``p`` (N, 3), raised ``z``."""
    half = 0.5 * width
    left, right = offset(p, half), offset(p, -half)
    left[:, 2] += z
    right[:, 2] += z
    return strip(left, right)


def face_up(v: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Flip triangles whose normal points down, so all face +z."""
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    f = f.copy()
    down = n[:, 2] < 0
    f[down] = f[down][:, ::-1]
    return f


def nondegenerate(v: np.ndarray, f: np.ndarray, eps: float = 1e-6) -> np.ndarray:
    """Drop triangles with area below ``eps`` [m^2]."""
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    return f[0.5 * np.linalg.norm(n, axis=1) > eps]


def ribbon(poly: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate a "ribbon" polygon (K = 2M; point i pairs with K-1-i)."""
    k = len(poly)
    m = k // 2
    left, right = poly[:m], poly[::-1][:m]
    return strip(left, right)


def fan(poly: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate a star-shaped polygon around its vertex mean."""
    k = len(poly)
    c = poly.mean(axis=0, keepdims=True)
    v = np.concatenate([poly, c])
    i = np.arange(k)
    f = np.stack([i, (i + 1) % k, np.full(k, k)], 1)
    return v, face_up(v, f)


def walls(poly: np.ndarray, height: float) -> tuple[np.ndarray, np.ndarray]:
    """Vertical outward-facing walls along a closed outline ``(K, 3)``, up ``height``.

    Every wall quad has its own 4 vertices, so shading stays flat.
    """
    area = 0.5 * np.sum(
        poly[:, 0] * np.roll(poly[:, 1], -1) - np.roll(poly[:, 0], -1) * poly[:, 1]
    )
    p0, p1 = poly, np.roll(poly, -1, axis=0)
    keep = np.linalg.norm((p1 - p0)[:, :2], axis=1) > 1e-4
    p0, p1 = p0[keep], p1[keep]
    up = np.array([0.0, 0.0, height])
    quads = np.stack([p0, p1, p1 + up, p0 + up], 1)  # (E, 4, 3)
    if area < 0:  # clockwise outline: reverse so the walls face outward
        quads = quads[:, ::-1]
    e = len(quads)
    v = quads.reshape(-1, 3)
    b = 4 * np.arange(e)
    f = np.concatenate([np.stack([b, b + 1, b + 2], 1), np.stack([b, b + 2, b + 3], 1)])
    return v, f


def rect(center: np.ndarray, yaw: float, half: tuple[float, float]) -> np.ndarray:
    """``(4, 2)`` corners of a rectangle, counter-clockwise."""
    c, s = math.cos(yaw), math.sin(yaw)
    ax, ay = np.array([c, s]) * half[0], np.array([-s, c]) * half[1]
    o = np.asarray(center, dtype=np.float64)[:2]
    return np.stack([o - ax - ay, o + ax - ay, o + ax + ay, o - ax + ay])


def concat(parts: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    """Concatenate meshes ``[(V, F), ...]`` into one ``(V, F)``."""
    vs, fs, n = [], [], 0
    for v, f in parts:
        vs.append(v)
        fs.append(f + n)
        n += len(v)
    if not vs:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int32)
    return np.concatenate(vs), np.concatenate(fs).astype(np.int32)


def quat_mul(a: tuple, b: tuple) -> tuple[float, float, float, float]:
    """Hamilton product of quaternions (w, x, y, z)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def quat_from_axes(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float, float]:
    """Quaternion (w, x, y, z) of the frame with unit axes ``x`` and ``y`` (z = x*y)."""
    z = np.cross(x, y)
    m = np.stack([x, y, z], axis=1)  # columns are the frame axes
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = (
            0.25 * s,
            (m[2, 1] - m[1, 2]) / s,
            (m[0, 2] - m[2, 0]) / s,
            (m[1, 0] - m[0, 1]) / s,
        )
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = (
            (m[2, 1] - m[1, 2]) / s,
            0.25 * s,
            (m[0, 1] + m[1, 0]) / s,
            (m[0, 2] + m[2, 0]) / s,
        )
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = (
            (m[0, 2] - m[2, 0]) / s,
            (m[0, 1] + m[1, 0]) / s,
            0.25 * s,
            (m[1, 2] + m[2, 1]) / s,
        )
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = (
            (m[1, 0] - m[0, 1]) / s,
            (m[0, 2] + m[2, 0]) / s,
            (m[1, 2] + m[2, 1]) / s,
            0.25 * s,
        )
    n = math.sqrt(sum(c * c for c in q))
    return tuple(float(c) / n for c in q)


def segment_frame(
    p0: np.ndarray, p1: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Axes of a box laid along the 3-D segment p0->p1, its y axis kept horizontal.

    Returns:
        ``(x, y, z)`` unit axes ``(3,)`` each: along the segment, horizontal left,
        and up-ish (perpendicular to the segment).
    """
    d = np.asarray(p1, dtype=np.float64) - np.asarray(p0, dtype=np.float64)
    x = d / max(np.linalg.norm(d), 1e-9)
    y = np.array([-x[1], x[0], 0.0])
    y /= max(np.linalg.norm(y), 1e-9)
    return x, y, np.cross(x, y)
