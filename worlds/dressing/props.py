"""Street furniture: frontages, trees, lamps, signals, signs, fences, guard rails.

A *frontage* is a kerb line with the outside of the road on its right; buildings,
trees, lamps and fences are placed at offsets along it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from worlds.dressing import geom as g
from worlds.dressing import raster as R
from worlds.roadmap import RoadMap, StopSign, TrafficLight
from worlds.scenery import Prim, yaw_quat
from worlds.semantics import SemanticClass as C

POLE_GREY = (0.4, 0.4, 0.42, 1.0)
TRUNK = (0.36, 0.26, 0.18, 1.0)
CANOPY = ((0.22, 0.42, 0.16, 1.0),)  # one colour bin: fewer merged meshes
HOUSING = (0.12, 0.12, 0.12, 1.0)
LAMP_DIM = ((0.3, 0.05, 0.05, 1.0), (0.3, 0.25, 0.05, 1.0), (0.05, 0.3, 0.1, 1.0))
SIGN_RED = (0.75, 0.08, 0.08, 1.0)
FENCE = (0.45, 0.33, 0.22, 1.0)
RAIL = (0.7, 0.72, 0.74, 1.0)
RAIL_POST = RAIL  # same colour bin as the beam: no extra draw calls
LAMP_HEAD = POLE_GREY  # same colour bin as the pole


@dataclass(frozen=True, eq=False)
class Frontage:
    """A kerb line, outside of the road to its right.

    Attributes:
        line: ``(N, 3)`` kerb polyline [m].
        kind: lane kind ("urban", "highway", "rural", "ramp", "bridge").
        elevated: the road is on a deck.
        sidewalk: width of the sidewalk found beyond the kerb [m] (0 if none).
    """

    line: np.ndarray
    kind: str
    elevated: bool
    sidewalk: float

    def at(self, s: np.ndarray, out: float) -> tuple[np.ndarray, np.ndarray]:
        """Points ``out`` [m] beyond the kerb at arc lengths ``s``, and normals.

        Returns:
            ``(K, 3)`` points and ``(K, 2)`` unit outward normals.
        """
        s = np.clip(np.atleast_1d(s), 0.0, self.length)
        sp, n = self._s, self._n
        p = np.stack([np.interp(s, sp, self.line[:, k]) for k in range(3)], axis=-1)
        nk = np.stack([np.interp(s, sp, n[:, 0]), np.interp(s, sp, n[:, 1])], 1)
        nk /= np.maximum(np.linalg.norm(nk, axis=1, keepdims=True), 1e-9)
        p[:, :2] += nk * out
        return p, nk

    @cached_property
    def _s(self) -> np.ndarray:
        return g.arclength(self.line)

    @cached_property
    def _n(self) -> np.ndarray:
        return -g.left_normals(self.line)

    @cached_property
    def length(self) -> float:
        """Kerb length [m]."""
        return float(self._s[-1])


def frontages(rm: RoadMap, raster: R.Raster) -> list[Frontage]:
    """Kerb lines of all roads outside junctions (right kerbs; left of one-way)."""
    elevated = {r.id for r in rm.roads if r.elevated}
    per_road: dict[int, int] = {}
    for ln in rm.lanes:
        if ln.junction_id < 0 and ln.left < 0:
            per_road[ln.road_id] = per_road.get(ln.road_id, 0) + 1
    out = []
    for ln in rm.lanes:
        if ln.junction_id >= 0 or ln.length < 2.0:
            continue
        lines = []
        if ln.right < 0:
            lines.append(g.offset(ln.centerline, -ln.width / 2))
        if ln.left < 0 and per_road.get(ln.road_id, 0) == 1:
            lines.append(g.offset(ln.centerline, ln.width / 2)[::-1])
        for line in lines:
            f = Frontage(line, ln.kind, ln.road_id in elevated, 0.0)
            s = np.linspace(0.0, f.length, max(3, int(f.length / 4)))
            d = np.arange(0.25, 8.0, 0.25)
            p, n = f.at(s, 0.0)
            q = p[None, :, :2] + d[:, None, None] * n[None]  # (D, K, 2)
            hit = (raster.at(q.reshape(-1, 2)) & R.SIDEWALK).reshape(len(d), -1) > 0
            frac = hit.mean(axis=1) > 0.5
            width = 0.0
            if frac[0] or frac[1] or frac[2]:
                first_gap = np.flatnonzero(~frac[3:])
                last = 3 + (first_gap[0] if len(first_gap) else len(d) - 3) - 1
                width = float(d[last] + 0.125)
            out.append(Frontage(line, ln.kind, f.elevated, width))
    return out


def _free(raster: R.Raster, xy: np.ndarray, r: float, flags: int) -> bool:
    return not raster.hits(g.rect(xy, 0.0, (r, r)), flags)


def trees_and_lamps(
    fronts: list[Frontage],
    raster: R.Raster,
    rng: np.random.Generator,
    tree_spacing: float,
    lamp_spacing: float,
    rural: bool,
    regular: bool = False,
) -> list[Prim]:
    """Street trees (trunk collides, canopy visual) and lamp posts along kerbs.

    With ``regular``, trees stand at a fixed rhythm (no jitter, none skipped),
    a quarter spacing out of step with the lamps.
    """
    prims: list[Prim] = []
    block = R.ROAD | R.ELEVATED | R.WATER | R.BUILDING | R.PROP | R.JUNCTION
    for f in fronts:
        if f.elevated or f.length < 8.0:
            continue
        highway = f.kind in ("highway", "ramp")
        if lamp_spacing > 0 and (f.sidewalk > 0 or highway):
            out = 0.7 if f.sidewalk > 0 else 1.5
            for s in np.arange(lamp_spacing / 2, f.length, lamp_spacing):
                p, n = f.at(s, out)
                p, n = p[0], n[0]
                if not _free(raster, p, 0.3, block):
                    continue
                raster.fill(g.rect(p, 0.0, (1.0, 1.0)), R.PROP)
                h = 7.5
                prims.append(
                    Prim(
                        "cylinder",
                        (p[0], p[1], h / 2),
                        (0.09, h / 2),
                        int(C.POLE),
                        POLE_GREY,
                        collide=True,
                    )
                )
                tip = p[:2] - n * 1.6
                mid = 0.5 * (p[:2] + tip)
                yaw = math.atan2(n[1], n[0])
                prims.append(
                    Prim(
                        "box",
                        (mid[0], mid[1], h - 0.1),
                        (0.8, 0.05, 0.05),
                        int(C.POLE),
                        POLE_GREY,
                        quat=yaw_quat(yaw),
                    )
                )
                prims.append(
                    Prim(
                        "box",
                        (tip[0], tip[1], h - 0.2),
                        (0.3, 0.15, 0.08),
                        int(C.POLE),
                        LAMP_HEAD,
                        quat=yaw_quat(yaw),
                    )
                )
        if tree_spacing <= 0:
            continue
        if highway:  # loose rows of trees well off the verge
            for s in np.arange(tree_spacing / 2, f.length, tree_spacing * 1.5):
                s = s + rng.uniform(-0.4, 0.4) * tree_spacing
                p, _ = f.at(np.clip(s, 0, f.length), rng.uniform(9.0, 18.0))
                p = p[0]
                if rng.random() < 0.3 or not _free(raster, p, 0.8, block | R.SIDEWALK):
                    continue
                raster.fill(g.rect(p, 0.0, (1.5, 1.5)), R.PROP)
                th, r = rng.uniform(2.6, 3.8), rng.uniform(2.2, 3.4)
                prims.append(
                    Prim(
                        "cylinder",
                        (p[0], p[1], th / 2),
                        (0.2, th / 2),
                        int(C.VEGETATION),
                        TRUNK,
                        collide=True,
                    )
                )
                prims.append(
                    Prim(
                        "sphere",
                        (p[0], p[1], th + 0.7 * r),
                        (r,),
                        int(C.VEGETATION),
                        CANOPY[0],
                    )
                )
            continue
        spacing = tree_spacing * (2.0 if rural else 1.0)
        first = spacing / 4 if regular else spacing / 3
        for s in np.arange(first, f.length, spacing):
            if not regular:
                s = s + rng.uniform(-0.2, 0.2) * spacing
                if rng.random() < 0.2:
                    continue
            if f.sidewalk >= 2.5 and not rural:
                out = min(1.0, 0.4 * f.sidewalk)  # street tree on the sidewalk
            else:
                out = f.sidewalk + rng.uniform(2.5, 6.0)  # beyond a narrow one
            p, _ = f.at(np.clip(s, 0, f.length), out)
            p = p[0]
            if not _free(raster, p, 0.6, block):
                continue
            raster.fill(g.rect(p, 0.0, (1.5, 1.5)), R.PROP)
            th = rng.uniform(2.4, 3.6)
            r = rng.uniform(1.5, 2.5) if out < 2.0 else rng.uniform(2.0, 3.2)
            prims.append(
                Prim(
                    "cylinder",
                    (p[0], p[1], th / 2),
                    (rng.uniform(0.14, 0.22), th / 2),
                    int(C.VEGETATION),
                    TRUNK,
                    collide=True,
                )
            )
            canopy = CANOPY[int(rng.integers(len(CANOPY)))]
            prims.append(
                Prim(
                    "sphere",
                    (p[0], p[1], th + 0.7 * r),
                    (r,),
                    int(C.VEGETATION),
                    canopy,
                )
            )
    return prims


def bushes(
    fronts: list[Frontage], raster: R.Raster, rng: np.random.Generator, setback: float
) -> list[Prim]:
    """Low hedges and bushes (visual only) in the setback before buildings."""
    prims: list[Prim] = []
    block = R.ROAD | R.ELEVATED | R.WATER | R.BUILDING | R.PROP | R.SIDEWALK
    for f in fronts:
        if f.elevated or f.kind in ("highway", "ramp") or f.length < 10:
            continue
        out = f.sidewalk + max(setback, 1.0) * 0.5 + 0.5
        for s in np.arange(5.0, f.length - 5.0, 11.0):
            if rng.random() < 0.5:
                continue
            p, _ = f.at(s + rng.uniform(-2, 2), out)
            p = p[0]
            r = rng.uniform(0.5, 0.9)
            if not _free(raster, p, r, block):
                continue
            prims.append(
                Prim(
                    "sphere", (p[0], p[1], 0.6 * r), (r,), int(C.VEGETATION), CANOPY[0]
                )
            )
    return prims


def traffic_light(
    rm: RoadMap, tl: TrafficLight, names: tuple[str, str, str]
) -> list[Prim]:
    """Pole (collides), arm, housing and three named lamps for one signal head."""
    lanes = [rm.lanes[i] for i in tl.lanes] or [rm.lanes[0]]
    lane = next((ln for ln in lanes if ln.right < 0), lanes[0])
    h = float(lane.heading_at(lane.length))
    rn = np.array([math.sin(h), -math.cos(h)])
    end = lane.centerline[-1]
    kerb = end[:2] + rn * (lane.width / 2 + 0.8)
    head = np.asarray(tl.position, dtype=np.float64)
    ground = float(end[2]) if end[2] > 0.5 else 0.0
    hz = head[2] if head[2] - ground > 1.5 else ground + 3.2
    fwd = np.array([math.cos(tl.yaw), math.sin(tl.yaw)])
    prims = []
    if np.linalg.norm(head[:2] - kerb) < 1.5:
        base = head[:2] - fwd * 0.25
        top = hz - 0.55
        prims.append(
            Prim(
                "cylinder",
                (base[0], base[1], ground + (top - ground) / 2),
                (0.1, (top - ground) / 2),
                int(C.POLE),
                POLE_GREY,
                collide=True,
            )
        )
    else:
        top = hz + 0.5
        prims.append(
            Prim(
                "cylinder",
                (kerb[0], kerb[1], ground + (top - ground) / 2),
                (0.12, (top - ground) / 2),
                int(C.POLE),
                POLE_GREY,
                collide=True,
            )
        )
        d = head[:2] - kerb
        mid = kerb + d / 2
        prims.append(
            Prim(
                "box",
                (mid[0], mid[1], top - 0.05),
                (np.linalg.norm(d) / 2 + 0.1, 0.06, 0.06),
                int(C.POLE),
                POLE_GREY,
                quat=yaw_quat(math.atan2(d[1], d[0])),
            )
        )
    q = yaw_quat(tl.yaw)
    prims.append(
        Prim(
            "box",
            (head[0], head[1], hz),
            (0.15, 0.22, 0.55),
            int(C.TRAFFIC_LIGHT),
            HOUSING,
            quat=q,
        )
    )
    for k, (name, rgba) in enumerate(zip(names, LAMP_DIM, strict=False)):
        c = head[:2] + fwd * 0.14
        prims.append(
            Prim(
                "sphere",
                (c[0], c[1], hz + 0.32 - 0.32 * k),
                (0.12,),
                int(C.TRAFFIC_LIGHT),
                rgba,
                name=name,
            )
        )
    return prims


def stop_sign(ss: StopSign) -> list[Prim]:
    """A pole (collides) and an octagonal plate facing ``ss.yaw``."""
    x, y, z = (float(c) for c in ss.position)
    z = z if z > 0.5 else 0.0
    fwd = np.array([math.cos(ss.yaw), math.sin(ss.yaw)])
    q = g.quat_mul(
        yaw_quat(ss.yaw), (math.cos(math.pi / 4), 0.0, math.sin(math.pi / 4), 0.0)
    )
    plate = np.array([x, y]) + fwd * 0.06
    return [
        Prim(
            "cylinder",
            (x, y, z + 1.25),
            (0.04, 1.25),
            int(C.POLE),
            POLE_GREY,
            collide=True,
        ),
        Prim(
            "cylinder",
            (plate[0], plate[1], z + 2.3),
            (0.38, 0.015),
            int(C.TRAFFIC_SIGN),
            SIGN_RED,
            quat=q,
        ),
    ]


def _segment_box(p0, p1, half_w, half_h, lift, cls, rgba, **kw) -> Prim:
    """A box from p0 to p1 (3-D), ``half_w`` wide, its bottom ``lift`` [m] above."""
    x, y, z = g.segment_frame(p0, p1)
    length = float(np.linalg.norm(np.asarray(p1) - np.asarray(p0)))
    c = 0.5 * (np.asarray(p0) + np.asarray(p1)) + z * (lift + half_h)
    return Prim(
        "box",
        tuple(c),
        (length / 2, half_w, half_h),
        cls,
        rgba,
        quat=g.quat_from_axes(x, y),
        **kw,
    )


def _runs(ok: np.ndarray) -> list[tuple[int, int]]:
    """``[(start, stop), ...]`` index ranges of True runs."""
    d = np.diff(np.concatenate([[0], ok.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1), strict=False))


def fences_and_rails(
    fronts: list[Frontage], raster: R.Raster, fences: bool
) -> list[Prim]:
    """Guard rails along highways and decks; fences along rural kerbs."""
    prims: list[Prim] = []
    for f in fronts:
        rail = f.kind in ("highway", "ramp") or f.elevated
        if not rail and not (fences and (f.kind == "rural" or f.sidewalk == 0)):
            continue
        out = 0.6 if rail else f.sidewalk + 1.6
        s = np.arange(0.0, f.length, 1.0)
        if len(s) < 6:
            continue
        p, _ = f.at(s, out)
        block = R.JUNCTION | R.BUILDING | R.WATER
        if not rail:
            block |= R.ROAD | R.ELEVATED | R.PROP
        ok = (raster.at(p) & block) == 0
        for a, b in _runs(ok):
            if b - a < 6:
                continue
            run = p[a:b]
            keep = g.simplify(run, 0.25, z_weight=5.0)
            for i, j in zip(keep[:-1], keep[1:], strict=False):
                p0, p1 = run[i], run[j]
                if rail:  # solid collision box; a beam on posts to look at
                    cls = int(C.GUARD_RAIL)
                    prims.append(
                        _segment_box(
                            p0, p1, 0.06, 0.4, 0.0, cls, RAIL, collide=True,
                            visual=False,
                        )
                    )  # fmt: skip
                    prims.append(_segment_box(p0, p1, 0.05, 0.16, 0.45, cls, RAIL))
                    seg = np.linalg.norm(p1[:2] - p0[:2])
                    for t in np.arange(0.0, 1.0 + 1e-9, 6.0 / max(seg, 6.0)):
                        q = p0 + (p1 - p0) * t
                        prims.append(
                            Prim(
                                "box",
                                (q[0], q[1], q[2] + 0.375),
                                (0.06, 0.06, 0.375),
                                cls,
                                RAIL_POST,
                            )
                        )
                    continue
                prims.append(
                    _segment_box(
                        p0,
                        p1,
                        0.05,
                        0.55,
                        0.0,
                        int(C.FENCE),
                        FENCE,
                        collide=True,
                        visual=False,
                    )
                )
                for lift in (0.45, 0.9):
                    prims.append(
                        _segment_box(p0, p1, 0.03, 0.05, lift, int(C.FENCE), FENCE)
                    )
                seg = np.linalg.norm(p1[:2] - p0[:2])
                for t in np.arange(0.0, 1.0 + 1e-9, 3.0 / max(seg, 3.0)):
                    q = p0 + (p1 - p0) * t
                    prims.append(
                        Prim(
                            "box",
                            (q[0], q[1], q[2] + 0.55),
                            (0.05, 0.05, 0.55),
                            int(C.FENCE),
                            FENCE,
                        )
                    )
    return prims
