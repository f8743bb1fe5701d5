"""Ground surfaces and road markings as render meshes.

Surfaces (roads, junctions, sidewalks, water, fields) are triangulated from
``RoadMap.surfaces``; markings (lane lines, stop lines, zebra crossings) are thin
quads derived from the lanes. Heights above the surface polygon keep the layers
apart: road +0.02 m, markings +0.03 m, fields and water +0.01 m.
"""

from __future__ import annotations

import numpy as np

from worlds.dressing import geom as g
from worlds.roadmap import Lane, RoadMap
from worlds.scenery import MeshPart
from worlds.semantics import SemanticClass as C

ROAD_Z = 0.02  # [m] road and junction surfaces above their polygon
MARK_Z = 0.03  # [m] markings above the lane centre line
FLAT_Z = 0.01  # [m] fields, water, other flat ground

ASPHALT = (0.22, 0.22, 0.24, 1.0)
SIDEWALK = (0.62, 0.62, 0.6, 1.0)
WATER = (0.18, 0.32, 0.55, 1.0)
FIELD_GREEN = (0.36, 0.5, 0.22, 1.0)
FIELD_BROWN = (0.5, 0.4, 0.26, 1.0)
GROUND_BROWN = (0.45, 0.38, 0.3, 1.0)
OTHER = (0.5, 0.5, 0.5, 1.0)
WHITE = (0.92, 0.92, 0.9, 1.0)
YELLOW = (0.92, 0.74, 0.1, 1.0)

LINE_W = 0.15  # [m] lane line width
DASH, GAP = 3.0, 6.0  # [m]


def _ribbon_simplified(poly: np.ndarray, tol: float = 0.05) -> np.ndarray:
    m = len(poly) // 2
    left, right = poly[:m], poly[::-1][:m]
    keep = g.simplify(np.concatenate([left, right], axis=1), tol)
    left, right = left[keep], right[keep]
    return np.concatenate([left, right[::-1]])


def surface_meshes(rm: RoadMap, rng: np.random.Generator) -> list[MeshPart]:
    """Render meshes of all ``rm.surfaces``, one part per (class, colour)."""
    buckets: dict[tuple[int, tuple], list] = {}
    for s in rm.surfaces:
        poly = np.asarray(s.polygon, dtype=np.float64)
        if poly.shape[1] == 2:
            poly = np.concatenate([poly, np.zeros((len(poly), 1))], axis=1)
        if len(poly) < 3:
            continue
        if s.shape == "ribbon" and len(poly) >= 4 and len(poly) % 2 == 0:
            poly = _ribbon_simplified(poly)
            v, f = g.ribbon(poly)
        else:
            v, f = g.fan(poly)
        cls = int(s.cls)
        if cls == C.ROAD:
            rgba, dz = ASPHALT, ROAD_Z
        elif cls == C.SIDEWALK:
            rgba, dz = SIDEWALK, ROAD_Z + 0.005
        elif cls == C.WATER:
            rgba, dz = WATER, FLAT_Z
        elif cls == C.TERRAIN:
            rgba, dz = (FIELD_GREEN if rng.random() < 0.6 else FIELD_BROWN), FLAT_Z
        elif cls == C.GROUND:
            rgba, dz = GROUND_BROWN, FLAT_Z
        else:
            rgba, dz = OTHER, FLAT_Z
        parts = buckets.setdefault((cls, rgba), [])
        if s.height > 0:
            top = v.copy()
            top[:, 2] += s.height
            parts.append((top, f))
            parts.append(g.walls(poly, s.height))
        else:
            v = v.copy()
            v[:, 2] += dz
            parts.append((v, f))
    out = []
    for (cls, rgba), parts in buckets.items():
        v, f = g.concat(parts)
        f = g.nondegenerate(v, f)
        if len(f):
            out.append(MeshPart(v, f, cls, rgba))
    return out


def _dashes(line: np.ndarray, width: float) -> tuple[np.ndarray, np.ndarray]:
    s = g.arclength(line)
    length = s[-1]
    s0 = np.arange(GAP / 2, max(length - 1.0, 0.0), DASH + GAP)
    if len(s0) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int32)
    s1 = np.minimum(s0 + DASH, length)
    p0, p1 = g.interp(line, s0), g.interp(line, s1)
    d = p1[:, :2] - p0[:, :2]
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    n = np.zeros_like(p0)
    n[:, 0], n[:, 1] = -d[:, 1] * width / 2, d[:, 0] * width / 2
    v = np.stack([p0 - n, p1 - n, p1 + n, p0 + n], 1).reshape(-1, 3)
    b = 4 * np.arange(len(s0))
    f = np.concatenate([np.stack([b, b + 1, b + 2], 1), np.stack([b, b + 2, b + 3], 1)])
    return v, g.face_up(v, f)


def _solid(line: np.ndarray, width: float) -> tuple[np.ndarray, np.ndarray]:
    keep = g.simplify(line, 0.03)
    return g.band(line[keep], width)


def _edge(lane: Lane, side: float) -> np.ndarray:
    """Lane edge polyline (side +1 left, -1 right), raised to marking height."""
    e = g.offset(lane.centerline, side * lane.width / 2)
    e[:, 2] += MARK_Z
    return e


def lane_markings(rm: RoadMap) -> list[MeshPart]:
    """Lane lines: dashed white between same-direction lanes, centre lines, edges."""
    white, yellow = [], []
    by_road: dict[int, list[Lane]] = {}
    for ln in rm.lanes:
        if ln.junction_id < 0 and len(ln.centerline) >= 2 and ln.length > 0.5:
            by_road.setdefault(ln.road_id, []).append(ln)
    for lanes in by_road.values():
        leftmost = [ln for ln in lanes if ln.left < 0]
        for ln in lanes:
            if ln.right < 0:
                white.append(_solid(_edge(ln, -1.0), LINE_W))
            if ln.left >= 0:
                white.append(_dashes(_edge(ln, 1.0), LINE_W))
        if len(leftmost) == 1:
            white.append(_solid(_edge(leftmost[0], 1.0), LINE_W))
            continue
        done: set[int] = set()
        for a in leftmost:
            if a.id in done:
                continue
            ea = _edge(a, 1.0)
            mate = None
            for b in leftmost:
                if b.id != a.id and b.id not in done:
                    eb = _edge(b, 1.0)
                    mid = ea[len(ea) // 2, :2]
                    if np.min(np.linalg.norm(eb[:, :2] - mid, axis=1)) < 0.6:
                        mate = b
                        break
            if mate is not None:
                done |= {a.id, mate.id}
                for side in (-1.0, 1.0):
                    yellow.append(_solid(g.offset(ea, side * 0.1), 0.12))
            else:
                done.add(a.id)
                yellow.append(_solid(ea, LINE_W))
    out = []
    for parts, rgba in ((white, WHITE), (yellow, YELLOW)):
        v, f = g.concat(parts)
        if len(f):
            out.append(MeshPart(v, f, int(C.ROAD_LINE), rgba))
    return out


def _z_near(points: np.ndarray, xy: np.ndarray) -> float:
    """Height [m] of the lane centre-line vertex nearest ``xy``."""
    if len(points) == 0:
        return 0.0
    i = int(np.argmin(((points[:, :2] - xy[:2]) ** 2).sum(axis=1)))
    return float(points[i, 2])


def stop_and_crosswalks(rm: RoadMap) -> list[MeshPart]:
    """White stop bars (0.4 m, upstream of each stop line) and zebra stripes."""
    parts = []
    for sl in rm.stop_lines:
        lane = rm.lanes[sl.lane_id]
        h = lane.heading_at(lane.length)
        t = np.array([np.cos(h), np.sin(h), 0.0]) * 0.4
        z = float(lane.centerline[-1, 2]) + MARK_Z
        a = np.array([*sl.start, z])
        b = np.array([*sl.end, z])
        v = np.stack([a - t, b - t, b, a])
        parts.append((v, g.face_up(v, np.array([[0, 1, 2], [0, 2, 3]]))))
    lane_pts = (
        np.concatenate([ln.centerline for ln in rm.lanes])
        if rm.lanes
        else np.zeros((0, 3))
    )
    for cw in rm.crosswalks:
        p = np.asarray(cw.polygon, dtype=np.float64)[:, :2]
        if len(p) != 4:
            continue
        e0, e1 = p[1] - p[0], p[2] - p[1]
        if np.linalg.norm(e0) >= np.linalg.norm(e1):
            origin, long_ax, short_ax = p[0], e0, e1
        else:
            origin, long_ax, short_ax = p[1], e1, -e0
        length = float(np.linalg.norm(long_ax))
        u = long_ax / max(length, 1e-9)
        z = _z_near(lane_pts, p.mean(axis=0)) + MARK_Z
        starts = np.arange(0.25, length - 0.5, 1.0)
        for a in starts:
            q0 = origin + u * a + short_ax * 0.05
            q1 = origin + u * (a + 0.5) + short_ax * 0.05
            q2 = q1 + short_ax * 0.9
            q3 = q0 + short_ax * 0.9
            v = np.array([[*q0, z], [*q1, z], [*q2, z], [*q3, z]])
            parts.append((v, g.face_up(v, np.array([[0, 1, 2], [0, 2, 3]]))))
    v, f = g.concat(parts)
    return [MeshPart(v, f, int(C.ROAD_LINE), WHITE)] if len(f) else []
