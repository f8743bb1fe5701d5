"""Buildings: boxes lining the roads behind sidewalk and setback.

Each building is a box (visual + collision) whose footprint is checked against an
occupancy raster so it never covers a road, junction, sidewalk, deck, water or
another building.
"""

from __future__ import annotations

import math

import numpy as np

from worlds.dressing import geom as g
from worlds.dressing import raster as R
from worlds.dressing.props import Frontage
from worlds.scenery import Prim, TownStyle, yaw_quat
from worlds.semantics import SemanticClass as C

URBAN = (
    (0.72, 0.66, 0.56, 1.0),
    (0.6, 0.6, 0.62, 1.0),
    (0.62, 0.36, 0.28, 1.0),
    (0.5, 0.54, 0.6, 1.0),
)
TOWER = ((0.36, 0.44, 0.52, 1.0), (0.3, 0.3, 0.32, 1.0), (0.56, 0.62, 0.68, 1.0))
HOUSE = (
    (0.86, 0.82, 0.72, 1.0),
    (0.72, 0.66, 0.56, 1.0),
    (0.62, 0.36, 0.28, 1.0),
    (0.9, 0.88, 0.82, 1.0),
)
BARN = ((0.56, 0.16, 0.12, 1.0), (0.44, 0.32, 0.22, 1.0))
FARMHOUSE = ((0.9, 0.88, 0.82, 1.0), (0.82, 0.76, 0.56, 1.0))

BLOCK = R.ROAD | R.SIDEWALK | R.ELEVATED | R.WATER | R.BUILDING | R.JUNCTION | R.PROP


def _kind(style: TownStyle, centrality: float, rng: np.random.Generator):
    """(width, depth, height ranges, palette, gap range) of the next building."""
    if style.rural:
        if rng.random() < 0.4:
            return (14, 22), (10, 16), (6, 10), BARN, (15, 60)
        return (8, 12), (8, 10), (5, 8), FARMHOUSE, (15, 60)
    if style.downtown and centrality < 0.35:
        return (16, 30), (16, 28), (30, 80), TOWER, (0.5, 2.0)
    if style.frontage > 0 and not style.downtown:  # houses and gardens at the edges
        return (8, 12), (8, 11), (5.0, 8.0), HOUSE, (3.0, 12.0)
    return (8, 20), style.building_depth, style.building_height, URBAN, (0.0, 1.5)


def buildings(
    fronts: list[Frontage],
    raster: R.Raster,
    style: TownStyle,
    rng: np.random.Generator,
    center: np.ndarray,
    radius: float,
    width_scale: float = 1.0,
) -> list[Prim]:
    """Place buildings along the frontages.

    Args:
        fronts: kerb lines.
        raster: occupancy raster; placed footprints are marked ``BUILDING``.
        style: the town style.
        rng: random generator.
        center: ``(2,)`` town centre [m] (towers cluster there when downtown).
        radius: town half-diagonal [m].
        width_scale: >= 1 widens buildings to stay within a geom budget.

    Returns:
        One box prim per building (visual + collision).
    """
    prims: list[Prim] = []
    for f in fronts:
        if f.elevated or f.kind in ("highway", "ramp") or f.length < 8.0:
            continue
        front = (f.sidewalk if f.sidewalk > 0 else 2.5) + style.setback
        if style.rural:
            front += 6.0
        s = rng.uniform(0.0, 4.0)
        while s < f.length - 6.0:
            mid, _ = f.at(s, front)
            cen = float(np.linalg.norm(mid[0, :2] - center) / max(radius, 1.0))
            wr, dr, hr, palette, gap = _kind(style, cen, rng)
            w = rng.uniform(*wr) * width_scale
            s1 = min(s + w, f.length)
            if s1 - s < 6.0 or rng.random() > style.building_density:
                s = s1 + rng.uniform(*gap)
                continue
            (a, b), (na, nb) = f.at(np.array([s, s1]), front)
            chord = b[:2] - a[:2]
            yaw = math.atan2(chord[1], chord[0])
            n_out = np.array([math.sin(yaw), -math.cos(yaw)])
            width = float(np.linalg.norm(chord))
            depth = rng.uniform(*dr)
            placed = False
            for d in (depth, 0.6 * depth):
                if d < 6.0 and d != depth:
                    break
                c = 0.5 * (a[:2] + b[:2]) + n_out * (d / 2)
                fp = g.rect(c, yaw, (width / 2 + 0.3, d / 2 + 0.3))
                if raster.hits(fp, BLOCK):
                    continue
                h = rng.uniform(*hr)
                raster.fill(g.rect(c, yaw, (width / 2, d / 2)), R.BUILDING)
                rgba = palette[int(rng.integers(len(palette)))]
                prims.append(
                    Prim(
                        "box",
                        (c[0], c[1], h / 2),
                        (width / 2, d / 2, h / 2),
                        int(C.BUILDING),
                        rgba,
                        quat=yaw_quat(yaw),
                        collide=True,
                    )
                )
                placed = True
                break
            s = s1 + (rng.uniform(*gap) if placed else 1.0)
    return prims
