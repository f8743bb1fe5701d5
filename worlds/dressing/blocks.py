"""Perimeter blocks: continuous street walls of row buildings around city blocks.

A *block* is an enclosed patch of open ground in the occupancy raster: free of
roads, sidewalks, decks, water and fields, and not touching the raster border.
Each block's outline is simplified to a polygon; along every edge a row of
buildings stands side by side (their fronts on one line, ``setback`` behind the
outline), corner buildings close the corners, and a share ``1 - frontage`` of the
slots stays open as gardens with a tree. Each contiguous run of a row gets one
collision box (front on the street line, the run's smallest depth and height), so
the collision count follows the block edges, not the buildings. Windows are thin
dark quads 4 cm proud of the street facades (render triangles only), and block
interiors can be paved.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from worlds.dressing import geom as g
from worlds.dressing import raster as R
from worlds.dressing.windows import GLASS, facade_windows
from worlds.scenery import MeshPart, Prim, TownStyle, yaw_quat
from worlds.semantics import SemanticClass as C

FREE = R.ROAD | R.SIDEWALK | R.ELEVATED | R.WATER | R.FIELD
BLOCKED = FREE | R.PROP | R.BUILDING
MIN_AREA = 1200.0  # [m^2] smaller islands (roundabouts, medians) stay empty
MIN_INRADIUS = 7.0  # [m]
MIN_KERB = 0.3  # share of a block's 2 m rim that must be sidewalk
LONG_EDGE = 12.0  # [m] shorter outline edges (rounded corners) get no row
FACADES = (
    (0.76, 0.7, 0.6, 1.0),
    (0.62, 0.62, 0.64, 1.0),
    (0.64, 0.38, 0.3, 1.0),
    (0.52, 0.56, 0.62, 1.0),
    (0.82, 0.8, 0.74, 1.0),
)
TOWERS = ((0.38, 0.46, 0.54, 1.0), (0.3, 0.3, 0.32, 1.0), (0.58, 0.64, 0.7, 1.0))
PAVING = (0.56, 0.56, 0.54, 1.0)
TRUNK = (0.36, 0.26, 0.18, 1.0)
CANOPY = (0.22, 0.42, 0.16, 1.0)


@dataclass(frozen=True, eq=False)
class Block:
    """An enclosed city block.

    Attributes:
        polygon: ``(K, 2)`` outline [m], counter-clockwise, about 0.25 m inside the
            surrounding sidewalks and roads.
        area: [m^2].
        inradius: radius [m] of the largest disc inside the block.
    """

    polygon: np.ndarray
    area: float
    inradius: float


def _signed_area(p: np.ndarray) -> float:
    return 0.5 * float(
        np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
    )


def find_blocks(ras: R.Raster, tol: float = 1.0) -> list[Block]:
    """Enclosed blocks of free ground in ``ras``, in raster scan order.

    Args:
        ras: the occupancy raster (roads, sidewalks, decks, water and fields set).
        tol: outline simplification tolerance [m].

    Returns:
        Blocks of at least ``MIN_AREA`` m^2 and ``MIN_INRADIUS`` m, mostly
        bordered by sidewalks (so roundabout islands and medians are left out).
    """
    free = ((ras.grid & np.uint8(FREE)) == 0).astype(np.uint8)
    n, lab, stats, _ = cv2.connectedComponentsWithStats(free, connectivity=4)
    h, w = free.shape
    res = ras.res
    out = []
    for i in range(1, n):
        x, y, bw, bh, area = (int(v) for v in stats[i])
        if x == 0 or y == 0 or x + bw >= w or y + bh >= h:
            continue
        if area * res * res < MIN_AREA:
            continue
        sub = np.pad((lab[y : y + bh, x : x + bw] == i).astype(np.uint8), 1)
        y0, y1, x0, x1 = max(y - 4, 0), y + bh + 4, max(x - 4, 0), x + bw + 4
        near = (lab[y0:y1, x0:x1] == i).astype(np.uint8)
        ring = cv2.dilate(near, np.ones((9, 9), np.uint8)) > near
        if ((ras.grid[y0:y1, x0:x1][ring] & R.SIDEWALK) > 0).mean() < MIN_KERB:
            continue
        inr = float(cv2.distanceTransform(sub, cv2.DIST_L2, 5).max()) * res
        if inr < MIN_INRADIUS:
            continue
        cs, _ = cv2.findContours(sub, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        c = max(cs, key=cv2.contourArea)
        c = cv2.approxPolyDP(c, tol / res, True)[:, 0, :].astype(np.float64)
        if len(c) < 3:
            continue
        xy = np.stack(
            [ras.x0 + (c[:, 0] + x - 1) * res, ras.y0 + (c[:, 1] + y - 1) * res], 1
        )
        if _signed_area(xy) < 0:
            xy = xy[::-1]
        out.append(Block(xy, area * res * res, inr))
    return out


def triangulate(poly: np.ndarray) -> np.ndarray:
    """Ear-clipping triangulation of a simple counter-clockwise polygon ``(K, 2)``.

    Returns:
        ``(K - 2, 3)`` int32 vertex indices, counter-clockwise.
    """
    idx = list(range(len(poly)))
    tris = []

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    guard = 0
    while len(idx) > 3 and guard < 10 * len(poly):
        guard += 1
        m = len(idx)
        for k in range(m):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % m]
            a, b, c = poly[i0], poly[i1], poly[i2]
            if cross(a, b, c) <= 1e-9:
                continue
            ok = True
            for j in idx:
                if j in (i0, i1, i2):
                    continue
                p = poly[j]
                if cross(a, b, p) >= 0 and cross(b, c, p) >= 0 and cross(c, a, p) >= 0:
                    ok = False
                    break
            if ok:
                tris.append((i0, i1, i2))
                del idx[k]
                break
        else:  # no ear found (degenerate outline): fan the rest
            break
    for k in range(1, len(idx) - 1):
        tris.append((idx[0], idx[k], idx[k + 1]))
    return np.asarray(tris, dtype=np.int32).reshape(-1, 3)


def grow(poly: np.ndarray, d: float) -> np.ndarray:
    """A counter-clockwise polygon ``(K, 2)`` with every edge moved out by ``d`` [m]."""
    e = np.roll(poly, -1, axis=0) - poly
    e /= np.maximum(np.linalg.norm(e, axis=1, keepdims=True), 1e-9)
    n_out = np.stack([e[:, 1], -e[:, 0]], 1)
    n_prev = np.roll(n_out, 1, axis=0)
    bis = n_out + n_prev
    bis /= np.maximum(np.linalg.norm(bis, axis=1, keepdims=True), 1e-9)
    cos_half = np.maximum((bis * n_out).sum(axis=1), 0.5)  # miter capped at 2 d
    return poly + bis * (d / cos_half)[:, None]


def paving(blocks: list[Block], z: float = 0.012, out: float = 1.2) -> list[MeshPart]:
    """One grey ground (class GROUND) mesh covering every block.

    Each outline grows by ``out`` [m] so no grass shows along the kerbs; the
    extra rim lies under the 0.15 m sidewalks.
    """
    vs, fs, off = [], [], 0
    for b in blocks:
        f = triangulate(b.polygon)
        poly = grow(b.polygon, out)
        vs.append(np.c_[poly, np.full(len(poly), z)])
        fs.append(f + off)
        off += len(poly)
    if not vs:
        return []
    return [MeshPart(np.concatenate(vs), np.concatenate(fs), int(C.GROUND), PAVING)]


def _meet(p0, u0, q0, u1) -> tuple[float, float] | None:
    """``(s, t)`` where ``p0 + u0 s`` meets ``q0 + u1 t`` (None: parallel)."""
    det = u0[0] * (-u1[1]) - u0[1] * (-u1[0])
    if abs(det) < math.sin(math.radians(15.0)):
        return None
    r = q0 - p0
    s = (r[0] * (-u1[1]) - r[1] * (-u1[0])) / det
    t = (u0[0] * r[1] - u0[1] * r[0]) / det
    return s, t


def _cuts(p, u, nl, lengths, long, depth, sb) -> dict[int, tuple[float, float]]:
    """(start, end) [m] along each long edge so corner rows meet without overlap.

    Row ``i`` ends where its front or back line meets the next row's front line;
    the next row starts where row ``i``'s back line meets its front line.
    """
    out = {}
    m = len(long)
    for a, i in enumerate(long):
        j, n = long[a - 1], long[(a + 1) % m]
        start, end = 0.0, float(lengths[i])
        fi = p[i] + nl[i] * sb
        hit = _meet(p[j] + nl[j] * (sb + depth[j]), u[j], fi, u[i])
        if hit is not None and m > 1:
            start = hit[1]
        fn = p[n] + nl[n] * sb
        ends = [
            _meet(fi, u[i], fn, u[n]),
            _meet(p[i] + nl[i] * (sb + depth[i]), u[i], fn, u[n]),
        ]
        if m > 1 and all(e is not None for e in ends):
            end = min(e[0] for e in ends)
        out[i] = (
            float(np.clip(start, 0.0, lengths[i])),
            float(np.clip(end, 0.0, lengths[i])),
        )
    return out


@dataclass
class _Placed:
    s0: float
    s1: float
    depth: float
    height: float
    rgba: tuple


def _tree(xy: np.ndarray, rng: np.random.Generator) -> list[Prim]:
    th = rng.uniform(2.4, 3.4)
    r = rng.uniform(2.0, 3.0)
    return [
        Prim(
            "cylinder", (xy[0], xy[1], th / 2), (0.18, th / 2), int(C.VEGETATION), TRUNK
        ),
        Prim("sphere", (xy[0], xy[1], th + 0.7 * r), (r,), int(C.VEGETATION), CANOPY),
    ]


def block_rows(
    blocks: list[Block],
    raster: R.Raster,
    style: TownStyle,
    rng: np.random.Generator,
    center: np.ndarray,
    radius: float,
) -> tuple[list[Prim], list[MeshPart]]:
    """Row buildings along every edge of every block.

    Args:
        blocks: from ``find_blocks``.
        raster: occupancy raster; placed footprints and then each whole block are
            marked ``BUILDING``.
        style: the town style (``frontage``, ``row_width``, heights, depths,
            ``setback``, ``downtown``, ``windows``).
        rng: random generator.
        center: ``(2,)`` town centre [m] (downtown towers cluster there).
        radius: town half-diagonal [m].

    Returns:
        ``(prims, meshes)``: visual building boxes, one collision box per
        contiguous run, garden trees; window quads.
    """
    prims: list[Prim] = []
    windows: list[tuple[np.ndarray, np.ndarray]] = []
    sb = float(style.setback)
    wr = style.row_width
    for blk in blocks:
        p = blk.polygon
        k = len(p)
        e = np.roll(p, -1, axis=0) - p
        lengths = np.linalg.norm(e, axis=1)
        u_all = e / np.maximum(lengths[:, None], 1e-9)
        nl_all = np.stack([-u_all[:, 1], u_all[:, 0]], 1)
        long = [i for i in range(k) if lengths[i] >= LONG_EDGE]
        cen = float(np.linalg.norm(p.mean(axis=0) - center) / max(radius, 1.0))
        tower_zone = style.downtown and cen < 0.4
        d_max = max(4.0, 0.92 * blk.inradius - sb)
        depth = np.minimum(rng.uniform(*style.building_depth, size=k), d_max)
        cuts = _cuts(p, u_all, nl_all, lengths, long, depth, sb)
        for i in long:
            u, nl = u_all[i], nl_all[i]
            yaw = math.atan2(u[1], u[0])
            start, s_end = cuts[i]
            s = start
            row: list[_Placed] = []
            while s_end - s >= 4.0:
                w = rng.uniform(*wr)
                if s_end - (s + w) < 0.6 * wr[0]:
                    w = s_end - s
                corner = s + w >= s_end - 1e-9
                gap = not corner and rng.random() > style.frontage
                d = depth[i] * (1.0 if corner or s == start else rng.uniform(0.75, 1.0))
                if tower_zone and rng.random() < (0.5 if corner else 0.2):
                    h = rng.uniform(30.0, 80.0) * (1.0 - 0.8 * cen)
                    h = max(h, style.building_height[1] * 0.6)
                    pal = TOWERS
                else:
                    h = rng.uniform(*style.building_height)
                    pal = FACADES
                rgba = pal[int(rng.integers(len(pal)))]
                if gap:
                    if w >= 6.0:
                        xy = p[i] + u * (s + w / 2) + nl * (sb + min(4.0, d / 2))
                        if not raster.hits(g.rect(xy, 0.0, (1.0, 1.0)), BLOCKED):
                            prims += _tree(xy, rng)
                    s += w
                    continue
                for a0, a1 in _tries(s, s + w, corner):
                    c = p[i] + u * (0.5 * (a0 + a1)) + nl * (sb + d / 2)
                    half = (0.5 * (a1 - a0), d / 2)
                    test = g.rect(c, yaw, (half[0] - 0.6, half[1] - 0.1))
                    if raster.hits(test, BLOCKED):
                        continue
                    raster.fill(g.rect(c, yaw, half), R.BUILDING)
                    row.append(_Placed(a0, a1, d, h, rgba))
                    break
                s += w
            prims += _row_prims(row, p[i], u, nl, yaw, sb, pal_tower=TOWERS)
            if style.windows:
                for n, b in enumerate(row):
                    if b.s1 - b.s0 < 3.0:
                        continue
                    c = p[i] + u * (0.5 * (b.s0 + b.s1)) + nl * (sb + b.depth / 2)
                    faces = (0, 1)  # the street front and the courtyard back
                    if b.rgba in TOWERS:
                        faces = (0, 1, 2, 3)
                    elif n == 0 and b.s0 <= start + 1e-6:
                        faces = (0, 1, 3)  # the corner building's side street
                    elif n == len(row) - 1 and b.s1 >= s_end - 1e-6:
                        faces = (0, 1, 2)
                    windows.append(
                        facade_windows(
                            c,
                            yaw,
                            (b.s1 - b.s0) / 2,
                            b.depth / 2,
                            b.height,
                            faces,
                            tower=b.rgba in TOWERS,
                        )
                    )
        raster.fill(p, R.BUILDING)
    meshes = []
    v, f = g.concat([w for w in windows if len(w[1])])
    if len(f):
        meshes.append(MeshPart(v, f, int(C.BUILDING), GLASS))
    return prims, meshes


def _tries(s0: float, s1: float, corner: bool):
    """Candidate (start, end) spans: as drawn, then shortened from either end."""
    steps = (0.0, 1.0, 2.0, 3.0, 4.5, 6.0, 8.0)
    out = [(s0 + k, s1) for k in steps]
    if corner:
        out += [(s0, s1 - k) for k in steps[1:]] + [(s0 + k, s1 - k) for k in steps[1:]]
    return [(a, b) for a, b in out if b - a >= 4.0]


def _row_prims(row, a, u, nl, yaw, sb, pal_tower) -> list[Prim]:
    """Visual boxes of a row, and one collision box per contiguous run."""
    prims: list[Prim] = []
    q = yaw_quat(yaw)
    runs: list[list[_Placed]] = []
    for b in row:
        if runs and abs(runs[-1][-1].s1 - b.s0) < 1e-6:
            runs[-1].append(b)
        else:
            runs.append([b])
    for b in row:
        c = a + u * (0.5 * (b.s0 + b.s1)) + nl * (sb + b.depth / 2)
        prims.append(
            Prim(
                "box",
                (c[0], c[1], b.height / 2),
                ((b.s1 - b.s0) / 2, b.depth / 2, b.height / 2),
                int(C.BUILDING),
                b.rgba,
                quat=q,
            )
        )
        if b.rgba in pal_tower and b.height > 30.0:  # a plant room on the roof
            prims.append(
                Prim(
                    "box",
                    (c[0], c[1], b.height + 1.5),
                    (0.3 * (b.s1 - b.s0), 0.3 * b.depth, 1.5),
                    int(C.BUILDING),
                    (0.3, 0.3, 0.32, 1.0),
                    quat=q,
                )
            )
    for run in runs:
        s0, s1 = run[0].s0, run[-1].s1
        d = min(b.depth for b in run)
        h = min(b.height for b in run)
        c = a + u * (0.5 * (s0 + s1)) + nl * (sb + d / 2)
        prims.append(
            Prim(
                "box",
                (c[0], c[1], h / 2),
                ((s1 - s0) / 2, d / 2, h / 2),
                int(C.BUILDING),
                run[0].rgba,
                quat=q,
                collide=True,
                visual=False,
            )
        )
    return prims
