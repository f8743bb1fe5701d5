"""Plane-geometry helpers of the road-network generator (pure numpy).

Polylines are ``(N, 2)`` or ``(N, 3)`` float64 arrays [m]; headings are radians
counter-clockwise from +x.
"""

from __future__ import annotations

import math

import numpy as np


def wrap(a: float) -> float:
    """Angle wrapped to ``[-pi, pi)`` [rad]."""
    return (a + math.pi) % (2 * math.pi) - math.pi


def unit(h: float) -> np.ndarray:
    """``(2,)`` unit vector of heading ``h`` [rad]."""
    return np.array([math.cos(h), math.sin(h)])


def arclength(p: np.ndarray) -> np.ndarray:
    """``(N,)`` cumulative xy arc length [m] of a polyline ``(N, D)``."""
    seg = np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(seg)])


def resample(p: np.ndarray, step: float) -> np.ndarray:
    """Resample a polyline at (at most) ``step`` [m], keeping both end points.

    Args:
        p: ``(N, D)`` polyline.
        step: largest spacing [m].

    Returns:
        ``(M, D)`` polyline with equal spacing <= ``step``.
    """
    s = arclength(p)
    n = max(2, int(math.ceil(s[-1] / step - 1e-9)) + 1)
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, p[:, k]) for k in range(p.shape[1])], axis=1)


def fillet_polyline(
    pts: np.ndarray, radius: float, step: float = 0.5, end_keep: float = 0.0
) -> np.ndarray:
    """A polyline through corner points with circular fillets at the inner corners.

    Args:
        pts: ``(K, 2)`` corner points, K >= 2.
        radius: fillet radius [m]; shrunk where a segment is too short.
        step: sampling of the arcs [m].
        end_keep: straight length [m] kept at both ends (for junction areas).

    Returns:
        ``(N, 2)`` densely sampled smooth polyline from ``pts[0]`` to ``pts[-1]``.
    """
    pts = np.asarray(pts, dtype=np.float64)
    if len(pts) == 2:
        return pts.copy()
    out = [pts[0]]
    seg_len = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    for i in range(1, len(pts) - 1):
        a, b, c = pts[i - 1], pts[i], pts[i + 1]
        d0 = (b - a) / seg_len[i - 1]
        d1 = (c - b) / seg_len[i]
        turn = wrap(math.atan2(d1[1], d1[0]) - math.atan2(d0[1], d0[0]))
        if abs(turn) < 1e-6:
            out.append(b)
            continue
        t = math.tan(abs(turn) / 2)
        # Each segment can give at most half of itself to a fillet (the ends full).
        lim0 = seg_len[i - 1] - end_keep if i == 1 else 0.5 * seg_len[i - 1]
        lim1 = seg_len[i] - end_keep if i == len(pts) - 2 else 0.5 * seg_len[i]
        r = min(radius, 0.999 * min(lim0, lim1) / t)
        p0 = b - d0 * r * t
        n0 = np.array([-d0[1], d0[0]]) * math.copysign(1.0, turn)
        centre = p0 + n0 * r
        a0 = math.atan2(p0[1] - centre[1], p0[0] - centre[0])
        m = max(2, int(math.ceil(abs(turn) * r / step)) + 1)
        ang = a0 + np.linspace(0.0, turn, m)
        out.extend(centre + r * np.stack([np.cos(ang), np.sin(ang)], axis=1))
    out.append(pts[-1])
    arr = np.asarray(out)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(arr, axis=0), axis=1) > 1e-6])
    return arr[keep]


def arc(
    center: np.ndarray, p0: np.ndarray, p1: np.ndarray, step: float = 0.5
) -> np.ndarray:
    """Counter-clockwise circular arc around ``center`` from ``p0`` to ``p1``.

    The radius varies linearly from ``|p0 - c|`` to ``|p1 - c|``.

    Returns:
        ``(N, 2)`` samples [m].
    """
    c = np.asarray(center, dtype=np.float64)
    r0 = float(np.linalg.norm(p0 - c))
    r1 = float(np.linalg.norm(p1 - c))
    a0 = math.atan2(p0[1] - c[1], p0[0] - c[0])
    a1 = math.atan2(p1[1] - c[1], p1[0] - c[0])
    da = (a1 - a0) % (2 * math.pi)
    m = max(2, int(math.ceil(da * max(r0, r1) / step)) + 1)
    t = np.linspace(0.0, 1.0, m)
    r = r0 + (r1 - r0) * t
    ang = a0 + da * t
    return c + r[:, None] * np.stack([np.cos(ang), np.sin(ang)], axis=1)


def normals(p: np.ndarray) -> np.ndarray:
    """``(N, 2)`` unit left normals of a polyline (central differences)."""
    d = np.gradient(p[:, :2], axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)
    return np.stack([-d[:, 1], d[:, 0]], axis=1)


def bezier_connector(
    p0: np.ndarray, h0: float, p1: np.ndarray, h1: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Control points of a cubic Bezier from ``p0`` (heading h0) to ``p1`` (h1).

    Where the two tangent lines meet ahead, the inner control points sit at the
    fraction of the distance to the meeting point that makes a circular arc exact
    for symmetric turns; otherwise a third of the chord.

    Returns:
        The four ``(2,)`` control points.
    """
    p0 = np.asarray(p0[:2], dtype=np.float64)
    p1 = np.asarray(p1[:2], dtype=np.float64)
    u0, u1 = unit(h0), unit(h1)
    chord = float(np.linalg.norm(p1 - p0))
    theta = abs(wrap(h1 - h0))
    k0 = k1 = chord / 3.0
    if theta > 0.05:
        det = u0[0] * (-u1[1]) - u0[1] * (-u1[0])
        if abs(det) > 1e-9:
            rhs = p1 - p0
            a = (rhs[0] * (-u1[1]) - rhs[1] * (-u1[0])) / det
            b = (u0[0] * rhs[1] - u0[1] * rhs[0]) / det
            if a > 0.1 and b > 0.1:
                alpha = (4.0 / 3.0) * math.tan(theta / 4) / math.tan(theta / 2)
                k0, k1 = alpha * a, alpha * b
    return p0, p0 + k0 * u0, p1 - k1 * u1, p1


def bezier_eval(ctrl, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points ``(K, 2)`` and curvature ``(K,)`` [1/m] of a cubic Bezier at ``t``."""
    b0, b1, b2, b3 = ctrl
    t = t[:, None]
    mt = 1 - t
    pts = mt**3 * b0 + 3 * mt**2 * t * b1 + 3 * mt * t**2 * b2 + t**3 * b3
    d1 = 3 * mt**2 * (b1 - b0) + 6 * mt * t * (b2 - b1) + 3 * t**2 * (b3 - b2)
    d2 = 6 * mt * (b2 - 2 * b1 + b0) + 6 * t * (b3 - 2 * b2 + b1)
    cross = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    speed = np.maximum(np.linalg.norm(d1, axis=1), 1e-9)
    return pts, cross / speed**3


def min_radius(p: np.ndarray) -> float:
    """Smallest circumradius [m] of consecutive point triples of a polyline."""
    if len(p) < 3:
        return math.inf
    a, b, c = p[:-2, :2], p[1:-1, :2], p[2:, :2]
    ab = np.linalg.norm(b - a, axis=1)
    bc = np.linalg.norm(c - b, axis=1)
    ca = np.linalg.norm(a - c, axis=1)
    cross = np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        r = ab * bc * ca / (2.0 * cross)
    r = np.where(cross < 1e-12, np.inf, r)
    return float(r.min())


def convex_hull(p: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull ``(K, 2)`` of points ``(N, 2)``.

    Andrew's monotone chain.
    """
    pts = sorted({(round(float(x), 4), round(float(y), 4)) for x, y in p[:, :2]})
    if len(pts) < 3:
        return np.asarray(pts, dtype=np.float64)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for q in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], q) <= 0:
            lower.pop()
        lower.append(q)
    upper: list = []
    for q in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], q) <= 0:
            upper.pop()
        upper.append(q)
    return np.asarray(lower[:-1] + upper[:-1], dtype=np.float64)


def convex_overlap(a: np.ndarray, b: np.ndarray, tol: float = 0.01) -> bool:
    """True if two convex polygons overlap by more than ``tol`` [m] (SAT)."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        for e in edges:
            n = np.array([-e[1], e[0]])
            nn = np.linalg.norm(n)
            if nn < 1e-9:
                continue
            n /= nn
            pa, pb = a @ n, b @ n
            if pa.max() - tol <= pb.min() or pb.max() - tol <= pa.min():
                return False
    return True


def elevation_profile(
    s: np.ndarray,
    z0: float,
    z1: float,
    deck: float,
    grade: float,
    flat0: float,
    flat1: float,
) -> np.ndarray:
    """Road height along its reference line [m].

    Flat at the end heights over ``flat0`` / ``flat1`` metres, then ramps of
    ``grade`` (rise / run) up to ``deck`` (if above the ends), smoothed with a 20 m
    window so no kink exceeds the grade.

    Args:
        s: ``(N,)`` arc lengths [m], equally spaced from 0 to L.
        z0: height at the start (s = 0) [m].
        z1: height at the end (s = L) [m].
        deck: height of an elevated middle part [m] (no deck if below the ends).
        grade: steepest slope of the ramps (rise / run).
        flat0: flat length at the start [m].
        flat1: flat length at the end [m].

    Returns:
        ``(N,)`` heights [m], exactly ``z0`` and ``z1`` at the two ends.
    """
    length = float(s[-1])
    up0 = z0 + grade * np.maximum(0.0, s - flat0)
    up1 = z1 + grade * np.maximum(0.0, (length - s) - flat1)
    top = max(deck, z0, z1)
    raw = np.minimum(np.minimum(up0, up1), top)
    if np.allclose(raw, raw[0]) or len(s) < 5:
        return raw
    ds = length / (len(s) - 1)
    k = max(1, int(round(10.0 / ds)))
    pad0 = raw[0] * np.ones(k)  # the ends are flat, so constant padding is exact
    pad1 = raw[-1] * np.ones(k)
    ext = np.concatenate([pad0, raw, pad1])
    ker = np.ones(2 * k + 1) / (2 * k + 1)
    sm = np.convolve(ext, ker, mode="valid")
    sm[0], sm[-1] = z0, z1
    return sm
