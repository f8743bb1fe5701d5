"""Ray / primitive intersections, vectorised over (ray, geom) pairs.

Each function takes a batch of rays already mapped into the geom's local frame, as
columns: ``p = (px, py, pz)`` the ray origins and ``v = (vx, vy, vz)`` the unit
directions, each ``(K,)`` float64, and the geom sizes as MuJoCo stores them
(``geom_size`` columns ``s = (s0, s1, s2)``). It returns ``(dist, ok)``: ``(K,)``
float64 distance along the ray to the nearest surface point and ``(K,)`` bool, the
rays that hit (``dist`` is meaningless elsewhere).

The formulas and thresholds are MuJoCo's (``mj_ray``'s per-type functions), so
distances agree with ``mj_multiRay`` to rounding: a ray starting inside a geom
reports its exit, a plane is seen only from its front side and only within its
rendered rectangle (sizes <= 0: unbounded). Boxes use the slab form of the same
test (the nearest face crossing with the ray inside the other two slabs).
"""

from __future__ import annotations

import numpy as np

MINVAL = 1e-15  # mjMINVAL: directions shorter than this along an axis are parallel

Cols = tuple[np.ndarray, np.ndarray, np.ndarray]
Hits = tuple[np.ndarray, np.ndarray]


def _roots(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, ...]:
    """Both real roots of ``a x^2 + 2 b x + c = 0`` (``x0 <= x1``), -1 where none."""
    det = b * b - a * c
    ok = (det >= 0.0) & (a >= MINVAL)
    sq = np.sqrt(np.where(ok, det, 0.0))
    inv = 1.0 / np.where(ok, a, 1.0)
    x0 = np.where(ok, (-b - sq) * inv, -1.0)
    x1 = np.where(ok, (-b + sq) * inv, -1.0)
    return x0, x1


def _smallest(x0: np.ndarray, x1: np.ndarray) -> np.ndarray:
    """The smallest non-negative of two sorted roots, -1 where both are negative."""
    return np.where(x0 >= 0.0, x0, np.where(x1 >= 0.0, x1, -1.0))


def _nearer(best: np.ndarray, sol: np.ndarray, ok: np.ndarray) -> np.ndarray:
    """``best`` lowered to ``sol`` where ``ok`` and nearer."""
    return np.where(ok & (sol < best), sol, best)


def box(p: Cols, v: Cols, s: Cols, inside: bool = True) -> Hits:
    """Boxes of half-sizes ``s``.

    Args:
        p: ray origins, geom frame [m].
        v: ray directions, geom frame.
        s: half-sizes [m].
        inside: some origins may lie inside their box (then its exit counts);
            False skips that case (every origin outside).
    """
    lo = tuple(-si - pi for si, pi in zip(s, p, strict=True))
    hi = tuple(si - pi for si, pi in zip(s, p, strict=True))
    return box_slabs(lo, hi, v, inside)


def box_slabs(lo: Cols, hi: Cols, v: Cols, inside: bool = True) -> Hits:
    """Boxes given by their slabs seen from the ray origins.

    Args:
        lo: per axis, ``-s - p``: the lower face's offset from the origin [m].
        hi: per axis, ``s - p``: the upper face's offset [m].
        v: ray directions, geom frame.
        inside: as ``box``.
    """
    t_lo = t_hi = None
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for li, hi_i, vi in zip(lo, hi, v, strict=True):
            inv = 1.0 / vi  # +-inf along a parallel axis: the slab is all or none
            a = li * inv
            b = hi_i * inv
            near, far = np.minimum(a, b), np.maximum(a, b)
            t_lo = near if t_lo is None else np.maximum(t_lo, near)
            t_hi = far if t_hi is None else np.minimum(t_hi, far)
    if not inside:
        return t_lo, (t_lo >= 0.0) & (t_lo <= t_hi)
    dist = np.where(t_lo >= 0.0, t_lo, t_hi)
    return dist, (dist >= 0.0) & (t_lo <= t_hi)


def sphere(p: Cols, v: Cols, s: Cols) -> Hits:
    """Spheres of radius ``s[0]``."""
    a = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    b = v[0] * p[0] + v[1] * p[1] + v[2] * p[2]
    c = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - s[0] * s[0]
    x = _smallest(*_roots(a, b, c))
    return x, x >= 0.0


def _round_side(p: Cols, v: Cols, r: np.ndarray, h: np.ndarray) -> np.ndarray:
    """The round side of a z-axis cylinder of radius r between z = -h and h."""
    a = v[0] * v[0] + v[1] * v[1]
    b = v[0] * p[0] + v[1] * p[1]
    c = p[0] * p[0] + p[1] * p[1] - r * r
    sol = _smallest(*_roots(a, b, c))
    ok = (sol >= 0.0) & (np.abs(p[2] + sol * v[2]) <= h)
    return np.where(ok, sol, np.inf)


def capsule(p: Cols, v: Cols, s: Cols) -> Hits:
    """Capsules of radius ``s[0]``, half-length ``s[1]`` along z."""
    r, h = s[0], s[1]
    best = _round_side(p, v, r, h)
    a = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    for side in (1.0, -1.0):
        dz = p[2] - side * h
        b = v[0] * p[0] + v[1] * p[1] + v[2] * dz
        c = p[0] * p[0] + p[1] * p[1] + dz * dz - r * r
        for x in _roots(a, b, c):
            z = p[2] + x * v[2]
            cap = z >= h if side > 0 else z <= -h
            best = _nearer(best, x, (x >= 0.0) & cap)
    return best, np.isfinite(best)


def cylinder(p: Cols, v: Cols, s: Cols) -> Hits:
    """Cylinders of radius ``s[0]``, half-height ``s[1]`` along z."""
    r, h = s[0], s[1]
    best = _round_side(p, v, r, h)
    par = np.abs(v[2]) <= MINVAL
    with np.errstate(divide="ignore", invalid="ignore"):
        for side in (-1.0, 1.0):
            sol = (side * h - p[2]) / v[2]
            p0 = p[0] + sol * v[0]
            p1 = p[1] + sol * v[1]
            ok = ~par & (sol >= 0.0) & (p0 * p0 + p1 * p1 <= r * r)
            best = _nearer(best, sol, ok)
    return best, np.isfinite(best)


def ellipsoid(p: Cols, v: Cols, s: Cols) -> Hits:
    """Ellipsoids of semi-axes ``s``."""
    w = [1.0 / (si * si) for si in s]
    a = w[0] * v[0] * v[0] + w[1] * v[1] * v[1] + w[2] * v[2] * v[2]
    b = w[0] * v[0] * p[0] + w[1] * v[1] * p[1] + w[2] * v[2] * p[2]
    c = w[0] * p[0] * p[0] + w[1] * p[1] * p[1] + w[2] * p[2] * p[2] - 1.0
    x = _smallest(*_roots(a, b, c))
    return x, x >= 0.0


def plane(p: Cols, v: Cols, s: Cols, bounded: bool = True) -> Hits:
    """Planes z = 0 seen from +z, within ``|x| <= s[0]``, ``|y| <= s[1]``.

    Args:
        p: ray origins, plane frame [m].
        v: ray directions, plane frame.
        s: plane sizes (half-extents of the rectangle) [m].
        bounded: False skips the rectangle test (the caller knows every hit of
            interest lies inside it).
    """
    front = v[2] <= -MINVAL  # mj_ray rejects lvec[2] > -mjMINVAL
    with np.errstate(divide="ignore", invalid="ignore"):
        x = -p[2] / v[2]
    ok = front & (x >= 0.0)
    if bounded:
        for i in (0, 1):
            inside = np.abs(p[i] + x * v[i]) <= s[i]
            ok &= (s[i] <= 0.0) | inside
    return x, ok
