"""Ground surfaces and spawn points of the road network.

Surfaces: carriageways, junction areas, sidewalks, water and fields.
"""

from __future__ import annotations

import math

import numpy as np

from worlds.network import geom as G
from worlds.roadmap import Lane, SpawnPoint, Surface

ROAD, SIDEWALK = 7, 8
SIDEWALK_HEIGHT = 0.15  # [m]
SPAWN_SPACING = 25.0  # [m]
SPAWN_END_GAP = 10.0  # [m] from the lane ends (junctions)


def _ribbon(left: np.ndarray, right: np.ndarray) -> np.ndarray:
    return np.round(np.vstack([left, right[::-1]]), 3)


def _road_samples(rg):
    step = 1.0 if rg.curved else 2.0
    s0, s1 = rg.trim_a, rg.length - rg.trim_b
    n = max(2, int(math.ceil((s1 - s0) / step - 1e-9)) + 1)
    ss = np.linspace(s0, s1, n)
    p, nrm = rg.at(ss)
    return p, nrm, rg.z_at(ss)


def build_surfaces(spec, nodes, roads, arms, junctions, junction_z) -> list[Surface]:
    """All surfaces: road ribbons, junction fans, sidewalks, corners, areas."""
    out: list[Surface] = []
    sw = spec.sidewalk_width
    side_pieces: list[Surface] = []
    for rg in roads:
        rs = rg.spec
        p, n, z = _road_samples(rg)
        left = np.column_stack([p + n * rs.w_left, z])
        right = np.column_stack([p - n * rs.w_right, z])
        out.append(Surface(ROAD, _ribbon(left, right), "ribbon", 0.0))
        if rs.has_sidewalk("left"):
            outer = np.column_stack([p + n * (rs.w_left + sw), z])
            side_pieces.append(
                Surface(SIDEWALK, _ribbon(outer, left), "ribbon", SIDEWALK_HEIGHT)
            )
        if rs.has_sidewalk("right"):
            outer = np.column_stack([p - n * (rs.w_right + sw), z])
            side_pieces.append(
                Surface(SIDEWALK, _ribbon(right, outer), "ribbon", SIDEWALK_HEIGHT)
            )
    for j, z in zip(junctions, junction_z, strict=True):
        poly = np.column_stack([j.polygon, np.full(len(j.polygon), z)])
        out.append(Surface(ROAD, np.round(poly, 3), "fan", 0.0))
    out.extend(side_pieces)
    for nm, node_arms in arms.items():
        out.extend(_corners(nodes[nm], node_arms, roads, sw))
    for ar in spec.areas:
        poly = np.asarray(ar.polygon, dtype=np.float64)
        poly = np.column_stack([poly, np.zeros(len(poly))])
        out.append(Surface(ar.cls, np.round(poly, 3), "fan", 0.0))
    return out


def _kerbs(arm, rg):
    """(away heading, left kerb point, right kerb point, z, has_left, has_right)."""
    rs = rg.spec
    trim = rg.trim_a if arm.end == "a" else rg.trim_b
    s = trim if arm.end == "a" else rg.length - trim
    p, n = rg.at(np.array([s]))
    p, n = p[0], n[0]
    z = float(rg.z_at(s))
    lft, rgt = p + n * rs.w_left, p - n * rs.w_right
    d = math.atan2(-n[0], n[1])
    if arm.end == "a":
        return d, lft, rgt, z, rs.has_sidewalk("left"), rs.has_sidewalk("right")
    return d + math.pi, rgt, lft, z, rs.has_sidewalk("right"), rs.has_sidewalk("left")


def _corners(node, node_arms, roads, sw: float) -> list[Surface]:
    """Sidewalk pieces joining the kerbs of neighbouring arms around a node."""
    if len(node_arms) < 2:
        return []
    ks = [_kerbs(a, roads[a.road]) for a in node_arms]
    order = sorted(range(len(ks)), key=lambda i: G.wrap(ks[i][0]) % (2 * math.pi))
    out = []
    for idx, i in enumerate(order):
        j = order[(idx + 1) % len(order)]
        ha, la, _, za, has_la, _ = ks[i]
        hb, _, rb, zb, _, has_rb = ks[j]
        gap = (hb - ha) % (2 * math.pi)
        if not (has_la and has_rb) or gap < math.radians(25) or gap > math.radians(200):
            continue
        if np.linalg.norm(la - rb) > 80.0:
            continue
        ctrl = G.bezier_connector(la, ha + math.pi, rb, hb)
        dense, _ = G.bezier_eval(ctrl, np.linspace(0.0, 1.0, 121))
        inner = G.resample(dense, 1.0)
        nrm = G.normals(inner)
        outer = inner - nrm * sw
        zz = np.linspace(za, zb, len(inner))
        out.append(
            Surface(
                SIDEWALK,
                _ribbon(np.column_stack([inner, zz]), np.column_stack([outer, zz])),
                "ribbon",
                SIDEWALK_HEIGHT,
            )
        )
    return out


def spawn_points(lanes: tuple[Lane, ...]) -> list[SpawnPoint]:
    """Poses every ~25 m along non-junction lanes, >= 10 m from their ends."""
    out = []
    for ln in lanes:
        if ln.junction_id >= 0:
            continue
        free = ln.length - 2 * SPAWN_END_GAP
        if free < 0:
            continue
        n = int(free // SPAWN_SPACING) + 1
        s0 = SPAWN_END_GAP + (free - (n - 1) * SPAWN_SPACING) / 2
        for k in range(n):
            s = s0 + k * SPAWN_SPACING
            p = ln.position_at(s)
            out.append(
                SpawnPoint(
                    x=round(float(p[0]), 3),
                    y=round(float(p[1]), 3),
                    z=round(float(p[2]), 3),
                    yaw=round(float(ln.heading_at(s)), 4),
                    lane_id=ln.id,
                    s=round(float(s), 3),
                )
            )
    return out
