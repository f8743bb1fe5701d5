"""Houses and farm detail: gable roofs on low box buildings, hay bales on fields.

Both are visual only (merged meshes): a roof is 6 triangles in one roof colour,
a bale an 8-sided cylinder lying on a field.
"""

from __future__ import annotations

import math

import numpy as np

from worlds.dressing import raster as R
from worlds.scenery import MeshPart, Prim
from worlds.semantics import SemanticClass as C

ROOF = (0.38, 0.3, 0.28, 1.0)
HAY = (0.8, 0.68, 0.38, 1.0)


def _yaw(p: Prim) -> float:
    return 2.0 * math.atan2(p.quat[3], p.quat[0])


def gable_roofs(prims: list[Prim], max_height: float = 10.0) -> list[MeshPart]:
    """A gable roof on every box building up to ``max_height`` [m].

    The ridge runs along the longer side, rising 0.35 x the shorter half width.

    Args:
        prims: building box prims (others are ignored).
        max_height: taller buildings keep flat roofs.

    Returns:
        One roof mesh part (class BUILDING), or none.
    """
    vs, fs, n = [], [], 0
    for p in prims:
        if p.kind != "box" or p.cls != C.BUILDING or not p.visual:
            continue
        hw, hd, hh = p.size
        if 2 * hh > max_height:
            continue
        yaw = _yaw(p)
        if hd > hw:
            hw, hd, yaw = hd, hw, yaw + math.pi / 2
        top = p.pos[2] + hh
        rise = 0.7 * hd
        a, b, c, d = (-hw, -hd, top), (hw, -hd, top), (hw, hd, top), (-hw, hd, top)
        r0, r1 = (-hw, 0.0, top + rise), (hw, 0.0, top + rise)
        quads = [(a, b, r1, r0), (c, d, r0, r1)]
        tris = [(d, a, r0), (b, c, r1)]
        loc = np.array(
            [q for quad in quads for q in quad] + [t for tri in tris for t in tri]
        )
        cs, sn = math.cos(yaw), math.sin(yaw)
        v = np.stack(
            [
                p.pos[0] + cs * loc[:, 0] - sn * loc[:, 1],
                p.pos[1] + sn * loc[:, 0] + cs * loc[:, 1],
                loc[:, 2],
            ],
            1,
        )
        f = np.array(
            [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7], [8, 9, 10], [11, 12, 13]]
        )
        vs.append(v)
        fs.append(f + n)
        n += len(v)
    if not vs:
        return []
    return [MeshPart(np.concatenate(vs), np.concatenate(fs), int(C.BUILDING), ROOF)]


def hay_bales(
    raster: R.Raster, rng: np.random.Generator, count: int = 80
) -> list[Prim]:
    """Round bales (r 0.75 m, 1.2 m long) lying on open fields, visual only.

    Args:
        raster: occupancy raster; a bale needs field under it and nothing else
            within 1.5 m.
        rng: random generator.
        count: the most bales.
    """
    field = np.argwhere(raster.grid == R.FIELD)
    if not len(field):
        return []
    prims: list[Prim] = []
    picks = rng.choice(len(field), size=min(len(field), count * 4), replace=False)
    for i in picks:
        if len(prims) >= count:
            break
        y, x = field[i]
        xy = np.array([raster.x0 + x * raster.res, raster.y0 + y * raster.res])
        r = int(round(1.5 / raster.res))
        win = raster.grid[max(y - r, 0) : y + r + 1, max(x - r, 0) : x + r + 1]
        if np.any(win != R.FIELD):
            continue
        raster.fill(xy + np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]), R.PROP)
        yaw = rng.uniform(0, math.pi)
        # lying cylinder: its axis (local z) turned into the horizontal plane
        q = (
            math.cos(yaw / 2) * math.cos(math.pi / 4),
            -math.sin(yaw / 2) * math.sin(math.pi / 4),
            math.cos(yaw / 2) * math.sin(math.pi / 4),
            math.sin(yaw / 2) * math.cos(math.pi / 4),
        )
        prims.append(
            Prim(
                "cylinder",
                (xy[0], xy[1], 0.75),
                (0.75, 0.6),
                int(C.STATIC),
                HAY,
                quat=q,
            )
        )
    return prims
