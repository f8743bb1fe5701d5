"""Road-network graph specs (nodes and roads) and their conversion to a ``RoadMap``.

A town is a ``NetworkSpec``: junction nodes and the roads between them, each with
lane counts, widths, speed limit, kind, an optional curved course and an optional
elevated deck. ``build_roadmap`` turns it into lanes (directed centre lines,
right-hand traffic), junction connector lanes, signals, spawn points and surfaces.

Conventions: a road runs from node ``a`` to node ``b``; its "forward" lanes drive
a -> b on the right of the reference line, its "backward" lanes b -> a on the left.
Lane index ``k`` counts from the reference line outwards (k = 0 is the leftmost
lane of its direction).
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass, field, replace

import numpy as np

from worlds import net_geom as G
from worlds.roadmap import GeoReference, Lane, Road, RoadMap

URBAN_SPEED = 30 / 3.6  # [m/s]
RURAL_SPEED = 50 / 3.6
HIGHWAY_SPEED = 90 / 3.6
RAMP_SPEED = 50 / 3.6
MIN_ROAD_RADIUS = 8.0  # [m] tightest bend of a lane outside junctions


@dataclass(frozen=True)
class NodeSpec:
    """A junction node.

    Attributes:
        name: unique name.
        x, y, z: position [m] (z: road height at the junction).
        control: "signal", "stop" (all approaches), "stop_minor" (the stem of a T)
            or "none" (yield: roundabouts, merges).
        kind: junction kind; "" picks "cross" / "t" / "merge" from the degree.
        jitter: largest seeded displacement of x and y [m].
        trim: distance [m] from the node at which roads end (junction area
            size); 0 = automatic from the road widths. Grown until every
            connector's radius is >= ``MIN_RADIUS``.
    """

    name: str
    x: float
    y: float
    z: float = 0.0
    control: str = "signal"
    kind: str = ""
    jitter: float = 0.0
    trim: float = 0.0


@dataclass(frozen=True)
class RoadSpec:
    """A road between two nodes.

    Attributes:
        a, b: node names (start, end).
        fwd, bwd: lane counts a -> b and b -> a.
        width: lane width [m].
        speed: speed limit [m/s].
        kind: "urban", "rural", "highway", "ramp" or "bridge".
        via: corner points ``((x, y), ...)`` between a and b, filleted with
            ``radius``; empty for a straight road.
        radius: fillet radius of the corners [m].
        arc_center: if set, the road is a counter-clockwise arc around it.
        deck: height of an elevated middle part [m] (0 = at grade).
        grade: ramp grade up to the deck (rise / run).
        median: gap between the two directions [m].
        a_off, b_off: displacement of the road ends from the nodes [m] (ramps
            that join a carriageway beside its centre line).
        sidewalks: "auto" (both sides on urban / rural / bridge roads), "both",
            "left", "right" or "none".
    """

    a: str
    b: str
    fwd: int = 1
    bwd: int = 1
    width: float = 3.5
    speed: float = URBAN_SPEED
    kind: str = "urban"
    via: tuple[tuple[float, float], ...] = ()
    radius: float = 20.0
    arc_center: tuple[float, float] | None = None
    deck: float = 0.0
    grade: float = 0.05
    median: float = 0.0
    a_off: tuple[float, float] = (0.0, 0.0)
    b_off: tuple[float, float] = (0.0, 0.0)
    sidewalks: str = "auto"

    @property
    def w_right(self) -> float:
        """Extent of the carriageway right of the reference line [m]."""
        return self.median / 2 + self.fwd * self.width

    @property
    def w_left(self) -> float:
        """Extent of the carriageway left of the reference line [m]."""
        return self.median / 2 + self.bwd * self.width

    def has_sidewalk(self, side: str) -> bool:
        """Whether the road has a sidewalk on ``side`` ("left" / "right")."""
        if self.sidewalks == "auto":
            return self.kind in ("urban", "rural", "bridge")
        return self.sidewalks in ("both", side)


@dataclass(frozen=True)
class AreaSpec:
    """A flat ground region (water, field) drawn as a fan polygon.

    Attributes:
        cls: semantic class id.
        polygon: ``((x, y), ...)`` star-shaped outline [m].
    """

    cls: int
    polygon: tuple[tuple[float, float], ...]


@dataclass(frozen=True)
class NetworkSpec:
    """A whole town's road graph.

    Attributes:
        nodes: the junction nodes.
        roads: the roads.
        areas: water and fields.
        crosswalks: draw zebra crossings at controlled junctions.
        sidewalk_width: [m].
        bridges_over: roads crossing these area classes become kind "bridge".
    """

    nodes: tuple[NodeSpec, ...]
    roads: tuple[RoadSpec, ...]
    areas: tuple[AreaSpec, ...] = ()
    crosswalks: bool = True
    sidewalk_width: float = 3.0
    bridges_over: tuple[int, ...] = (21,)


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


def lane_offsets(spec: RoadSpec) -> tuple[list[float], list[float]]:
    """Lateral offsets [m] of the forward and backward lane centres (k = 0 first)."""
    fwd = [-(spec.median / 2 + spec.width * (k + 0.5)) for k in range(spec.fwd)]
    bwd = [spec.median / 2 + spec.width * (k + 0.5) for k in range(spec.bwd)]
    return fwd, bwd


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
    from worlds import net_junction, net_surface, net_walkways

    rng = np.random.default_rng([seed, zlib.crc32(town.encode())])
    nodes = jittered_nodes(spec, rng)
    roads = road_geoms(spec, nodes)
    arms = net_junction.node_arms(spec, roads)
    for nm, node_arms in arms.items():
        net_junction.solve_trim(nodes[nm], node_arms, roads)
    for rg in roads:
        rs = rg.spec
        za, zb = nodes[rs.a].z, nodes[rs.b].z
        if rg.length - rg.trim_a - rg.trim_b < 4.0:
            raise ValueError(
                f"road {rs.a}->{rs.b}: expected >= 4 m between its junction areas, got "
                f"{rg.length - rg.trim_a - rg.trim_b:.1f} m; to fix, move the nodes apart"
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
        for k, off in enumerate(fo):
            c = np.column_stack([p + nrm * off, z])
            fids.append(len(lanes))
            lanes.append(_lane(len(lanes), ri, c, rs))
        for k, off in enumerate(bo):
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
    jres = net_junction.build_junctions(spec, nodes, roads, arms, road_lanes, lanes)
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
    surfaces = net_surface.build_surfaces(
        spec, nodes, roads, arms, jres.junctions, jres.z
    )
    spawns = net_surface.spawn_points(lane_objs)
    walkways = net_walkways.build_walkways(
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
        walkways=walkways,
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
