"""Turn a road-network spec (``worlds.network.spec``) into a ``RoadMap``.

``build_roadmap`` lays out lanes (directed centre lines, right-hand traffic),
junction connector lanes, signals, spawn points, surfaces and walkways.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass, field, replace

import numpy as np

from worlds.network import geom as G
from worlds.network import junction, surface, walkways
from worlds.network.spec import (
    MIN_ROAD_RADIUS,
    NetworkSpec,
    NodeSpec,
    RoadSpec,
    lane_offsets,
)
from worlds.roadmap import GeoReference, Lane, Road, RoadMap


@dataclass
class RoadGeom:
    """Working geometry of one road: dense reference line and trims."""

    spec: RoadSpec
    ref: np.ndarray  # (N, 2) dense reference polyline a -> b
    s: np.ndarray  # (N,)
    trim_a: float = 0.0
    trim_b: float = 0.0
    curved: bool = False
    z_ref: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def length(self) -> float:
        """Full reference length node to node [m]."""
        return float(self.s[-1])

    def at(self, s: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Reference points ``(..., 2)`` and left normals ``(..., 2)`` at ``s``."""
        s = np.clip(s, 0.0, self.length)
        p = np.stack([np.interp(s, self.s, self.ref[:, k]) for k in range(2)], -1)
        e = 0.25
        q0 = np.stack(
            [
                np.interp(np.clip(s - e, 0, self.length), self.s, self.ref[:, k])
                for k in range(2)
            ],
            -1,
        )
        q1 = np.stack(
            [
                np.interp(np.clip(s + e, 0, self.length), self.s, self.ref[:, k])
                for k in range(2)
            ],
            -1,
        )
        d = q1 - q0
        d = d / np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-12)
        n = np.stack([-d[..., 1], d[..., 0]], -1)
        return p, n

    def z_at(self, s: float | np.ndarray) -> np.ndarray:
        """Road height [m] at reference arc length ``s``."""
        return np.interp(s, self.s, self.z_ref)


def _reference(
    spec: RoadSpec, pa: np.ndarray, pb: np.ndarray
) -> tuple[np.ndarray, bool]:
    a = pa + np.asarray(spec.a_off)
    b = pb + np.asarray(spec.b_off)
    if spec.arc_center is not None:
        return G.arc(np.asarray(spec.arc_center), a, b, step=0.25), True
    if spec.via:
        pts = np.vstack([a, np.asarray(spec.via, dtype=np.float64), b])
        return G.fillet_polyline(pts, spec.radius, step=0.25, end_keep=22.0), True
    return np.vstack([a, b]), False


def jittered_nodes(spec: NetworkSpec, rng: np.random.Generator) -> dict[str, NodeSpec]:
    """Nodes by name, displaced by their seeded jitter."""
    out = {}
    for nd in spec.nodes:
        dx, dy = rng.uniform(-1.0, 1.0, size=2) * nd.jitter
        out[nd.name] = replace(nd, x=nd.x + float(dx), y=nd.y + float(dy))
    return out


def road_geoms(spec: NetworkSpec, nodes: dict[str, NodeSpec]) -> list[RoadGeom]:
    """Dense reference lines of all roads."""
    out = []
    for rs in spec.roads:
        for nm in (rs.a, rs.b):
            if nm not in nodes:
                raise ValueError(
                    f"road {rs.a}->{rs.b}: expected a known node, got {nm!r}; to fix, "
                    "add the node to the town spec"
                )
        na, nb = nodes[rs.a], nodes[rs.b]
        ref, curved = _reference(rs, np.array([na.x, na.y]), np.array([nb.x, nb.y]))
        ref = G.resample(ref, 0.25)
        out.append(RoadGeom(rs, ref, G.arclength(ref), curved=curved))
    return out


def build_roadmap(
    spec: NetworkSpec, town: str, seed: int, *, geo: GeoReference | None = None
) -> RoadMap:
    """Turn a network spec into a validated ``RoadMap``.

    Args:
        spec: the town's road graph.
        town: canonical town name (goes into ``RoadMap.town``).
        seed: seed of the position jitter.
        geo: GNSS anchor (default latitude 0, longitude 0).

    Returns:
        The road map (``validate()`` passes).
    """
    rng = np.random.default_rng([seed, zlib.crc32(town.encode())])
    nodes = jittered_nodes(spec, rng)
    roads = road_geoms(spec, nodes)
    arms = junction.node_arms(spec, roads)
    for nm, node_arms in arms.items():
        junction.solve_trim(nodes[nm], node_arms, roads)
    for rg in roads:
        rs = rg.spec
        za, zb = nodes[rs.a].z, nodes[rs.b].z
        if rg.length - rg.trim_a - rg.trim_b < 4.0:
            raise ValueError(
                f"road {rs.a}->{rs.b}: expected >= 4 m between its junction areas, "
                f"got {rg.length - rg.trim_a - rg.trim_b:.1f} m; to fix, move the "
                "nodes apart"
            )
        rg.z_ref = G.elevation_profile(
            rg.s, za, zb, rs.deck, rs.grade, rg.trim_a + 5.0, rg.trim_b + 5.0
        )
        if len(rg.s) > 1:
            g = np.abs(np.diff(rg.z_ref)) / np.maximum(np.diff(rg.s), 1e-9)
            if g.max() > rs.grade + 0.01:
                raise ValueError(
                    f"road {rs.a}->{rs.b}: expected grade <= {rs.grade}, got "
                    f"{g.max():.3f}; to fix, lengthen the road or lower its deck"
                )

    lanes: list[dict] = []
    road_objs: list[Road] = []
    road_lanes: list[tuple[list[int], list[int]]] = []
    for ri, rg in enumerate(roads):
        rs = rg.spec
        step = 1.0 if rg.curved else 2.0
        s0, s1 = rg.trim_a, rg.length - rg.trim_b
        n = max(2, int(math.ceil((s1 - s0) / step - 1e-9)) + 1)
        ss = np.linspace(s0, s1, n)
        p, nrm = rg.at(ss)
        z = rg.z_at(ss)
        fo, bo = lane_offsets(rs)
        fids, bids = [], []
        for off in fo:
            c = np.column_stack([p + nrm * off, z])
            fids.append(len(lanes))
            lanes.append(_lane(len(lanes), ri, c, rs))
        for off in bo:
            c = np.column_stack([p + nrm * off, z])[::-1].copy()
            bids.append(len(lanes))
            lanes.append(_lane(len(lanes), ri, c, rs))
        for ids in (fids, bids):
            for k, lid in enumerate(ids):
                lanes[lid]["left"] = ids[k - 1] if k > 0 else -1
                lanes[lid]["right"] = ids[k + 1] if k + 1 < len(ids) else -1
        elevated = bool(rs.deck > 0.5 or rg.z_ref.max() > 0.5)
        road_lanes.append((fids, bids))
        road_objs.append(Road(ri, tuple(fids + bids), rs.kind, elevated))

    for d in lanes:
        r = G.min_radius(d["centerline"])
        if r < MIN_ROAD_RADIUS:
            rs = roads[d["road_id"]].spec
            raise ValueError(
                f"road {rs.a}->{rs.b}: expected lane radii >= {MIN_ROAD_RADIUS} m, got "
                f"{r:.1f} m; to fix, give its corners more room or a larger radius"
            )
    jres = junction.build_junctions(spec, nodes, roads, arms, road_lanes, lanes)
    lane_objs = tuple(
        Lane(
            id=d["id"],
            road_id=d["road_id"],
            junction_id=d["junction_id"],
            centerline=d["centerline"],
            width=d["width"],
            speed_limit=d["speed_limit"],
            successors=tuple(sorted(set(d["succ"]))),
            predecessors=tuple(sorted(set(d["pred"]))),
            left=d["left"],
            right=d["right"],
            turn=d["turn"],
            kind=d["kind"],
        )
        for d in lanes
    )
    surfaces = surface.build_surfaces(spec, nodes, roads, arms, jres.junctions, jres.z)
    spawns = surface.spawn_points(lane_objs)
    walks = walkways.build_walkways(
        surfaces, jres.crosswalks, jres.junctions, lane_objs
    )
    allp = np.vstack(
        [s.polygon[:, :2] for s in surfaces if s.cls == 7]
        + [j.polygon for j in jres.junctions]
    )
    bounds = (
        float(allp[:, 0].min()),
        float(allp[:, 1].min()),
        float(allp[:, 0].max()),
        float(allp[:, 1].max()),
    )
    rm = RoadMap(
        town=town,
        seed=seed,
        bounds=tuple(round(b, 3) for b in bounds),
        lanes=lane_objs,
        roads=tuple(road_objs),
        junctions=tuple(jres.junctions),
        stop_lines=tuple(jres.stop_lines),
        crosswalks=tuple(jres.crosswalks),
        traffic_lights=tuple(jres.lights),
        stop_signs=tuple(jres.stop_signs),
        spawn_points=tuple(spawns),
        surfaces=tuple(surfaces),
        walkways=walks,
        geo=geo or GeoReference(),
    )
    rm.validate()
    return rm


def _lane(lid: int, road_id: int, c: np.ndarray, rs: RoadSpec) -> dict:
    return {
        "id": lid,
        "road_id": road_id,
        "junction_id": -1,
        "centerline": np.round(c, 3),
        "width": rs.width,
        "speed_limit": round(rs.speed, 3),
        "succ": [],
        "pred": [],
        "left": -1,
        "right": -1,
        "turn": "none",
        "kind": rs.kind,
    }
