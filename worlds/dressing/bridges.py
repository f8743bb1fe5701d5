"""Bridge decks and pillars under elevated roads.

Decks are tilted boxes laid along each elevated road's longest lane (simplified),
spanning all its lanes, top face exactly at the lane height (they carry the ground
bit, so wheels drive on them); pillars stand every ``PILLAR_SPACING`` metres where
the deck is high.
"""

from __future__ import annotations

import numpy as np

from worlds.dressing import geom as g
from worlds.dressing import raster as R
from worlds.roadmap import RoadMap
from worlds.scenery import Prim
from worlds.semantics import SemanticClass as C

CONCRETE = (0.58, 0.56, 0.52, 1.0)
DECK_T = 0.5  # [m] deck thickness
EDGE = 0.9  # [m] deck beyond the outer lane edges (room for the guard rails)
PILLAR_SPACING = 30.0  # [m]
PILLAR_R = 0.6  # [m]


def bridges(rm: RoadMap, raster: R.Raster) -> list[Prim]:
    """Deck boxes and pillars for every ``Road.elevated`` road."""
    prims: list[Prim] = []
    pillars: list[np.ndarray] = []
    for road in rm.roads:
        if not road.elevated or not road.lanes:
            continue
        lanes = [rm.lanes[i] for i in road.lanes]
        ref = max(lanes, key=lambda ln: ln.length)
        c = ref.centerline
        if c[:, 2].max() < 0.05:
            continue
        # the road's cross-section relative to the reference lane (left positive)
        lo, hi = -ref.width / 2, ref.width / 2
        for ln in lanes:
            _, r = ref.local_coordinates(ln.position_at(ln.length / 2)[:2])
            lo, hi = min(lo, r - ln.width / 2), max(hi, r + ln.width / 2)
        lo, hi = lo - EDGE, hi + EDGE
        half_w, shift = (hi - lo) / 2, (hi + lo) / 2
        keep = g.simplify(c, 0.1, z_weight=20.0)
        for i, j in zip(keep[:-1], keep[1:], strict=False):
            p0, p1 = c[i], c[j]
            if max(p0[2], p1[2]) < 0.05:
                continue
            x, y, z = g.segment_frame(p0, p1)
            length = float(np.linalg.norm(p1 - p0))
            mid = 0.5 * (p0 + p1) + y * shift - z * (DECK_T / 2)
            prims.append(
                Prim(
                    "box",
                    tuple(mid),
                    (length / 2 + 0.05, half_w, DECK_T / 2),
                    int(C.BRIDGE),
                    CONCRETE,
                    quat=g.quat_from_axes(x, y),
                    collide=True,
                    ground=True,
                )
            )
        s = np.arange(PILLAR_SPACING / 2, ref.length, PILLAR_SPACING)
        mid_line = g.offset(c, shift)
        for p in g.interp(mid_line, s):
            top = p[2] - DECK_T
            if top < 2.0:
                continue
            if any(np.linalg.norm(q - p[:2]) < 6.0 for q in pillars):
                continue
            if raster.at(p[None])[0] & (R.ROAD | R.WATER):
                continue
            pillars.append(p[:2])
            prims.append(
                Prim(
                    "cylinder",
                    (p[0], p[1], top / 2),
                    (PILLAR_R, top / 2),
                    int(C.BRIDGE),
                    CONCRETE,
                    collide=True,
                )
            )
    return prims
