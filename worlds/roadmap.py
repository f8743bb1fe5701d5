"""The road map: lanes, junctions, signals and spawn points of a town, as pure data.

A ``RoadMap`` is what every semantic question reads (the planner, NPC traffic, the
criteria, GNSS): it is generated together with the MJCF world and saved beside it as
JSON. No MuJoCo import here.

Coordinates are the MuJoCo world frame: x east, y north, z up, metres; headings are
radians counter-clockwise from +x.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

ROADMAP_FORMAT = 1

# CARLA's GNSS model (carla/geom/GeoLocation.cpp): a spherical Mercator projection.
EARTH_RADIUS = 6378135.0  # [m]


def _round(a: np.ndarray, nd: int = 3) -> list:
    return np.round(np.asarray(a, dtype=np.float64), nd).tolist()


@dataclass(frozen=True, eq=False)
class Lane:
    """One directed lane: a centre line in the driving direction.

    Lanes inside a junction (``junction_id >= 0``) are connectors from an incoming
    lane to an outgoing one; ``turn`` says which way they go.

    Attributes:
        id: lane id, unique in the town (index into ``RoadMap.lanes``).
        road_id: id of the road the lane belongs to; -1 for junction connectors.
        junction_id: junction the connector lies in; -1 outside junctions.
        centerline: ``(N, 3)`` float64 [m], N >= 2, in the driving direction.
        width: lane width [m].
        speed_limit: [m/s].
        successors: ids of lanes that continue this one.
        predecessors: ids of lanes that lead into this one.
        left: id of the same-direction lane to the left, -1 if none.
        right: id of the same-direction lane to the right, -1 if none.
        turn: "straight", "left", "right" for connectors, "none" otherwise.
        kind: "urban", "highway", "rural", "ramp" or "bridge".
    """

    id: int
    road_id: int
    junction_id: int
    centerline: np.ndarray
    width: float
    speed_limit: float
    successors: tuple[int, ...] = ()
    predecessors: tuple[int, ...] = ()
    left: int = -1
    right: int = -1
    turn: str = "none"
    kind: str = "urban"

    @cached_property
    def _s(self) -> np.ndarray:
        seg = np.linalg.norm(np.diff(self.centerline[:, :2], axis=0), axis=1)
        return np.concatenate([[0.0], np.cumsum(seg)])

    @property
    def s(self) -> np.ndarray:
        """``(N,)`` arc length [m] at each centre-line point."""
        return self._s

    @property
    def length(self) -> float:
        """Length of the centre line [m] (in the xy plane)."""
        return float(self._s[-1])

    def position_at(self, s: float | np.ndarray) -> np.ndarray:
        """Centre-line point(s) at arc length ``s`` [m]: ``(3,)`` or ``(K, 3)``."""
        s = np.clip(s, 0.0, self.length)
        return np.stack(
            [np.interp(s, self._s, self.centerline[:, k]) for k in range(3)], axis=-1
        )

    def heading_at(self, s: float | np.ndarray) -> np.ndarray | float:
        """Driving direction [rad] at arc length ``s`` [m]."""
        d = np.diff(self.centerline[:, :2], axis=0)
        i = np.clip(np.searchsorted(self._s, s, side="right") - 1, 0, len(d) - 1)
        h = np.arctan2(d[i, 1], d[i, 0])
        return float(h) if np.ndim(h) == 0 else h

    def width_at(self, s: float | np.ndarray) -> float | np.ndarray:
        """Lane width [m] at ``s`` (constant along a lane)."""
        return self.width if np.ndim(s) == 0 else np.full(np.shape(s), self.width)

    @cached_property
    def _segments(self) -> tuple[np.ndarray, ...]:
        a = self.centerline[:-1, :2]
        d = self.centerline[1:, :2] - a
        dd = np.maximum(d[:, 0] ** 2 + d[:, 1] ** 2, 1e-12)
        return a[:, 0].copy(), a[:, 1].copy(), d[:, 0].copy(), d[:, 1].copy(), dd

    def local_coordinates(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Project points onto the centre line.

        Args:
            xy: ``(2,)`` or ``(K, 2)`` points [m].

        Returns:
            ``(s, r)``: arc length along the lane [m] and signed lateral offset [m],
            positive to the left of the driving direction; each ``()`` or ``(K,)``.
        """
        ax, ay, dx, dy, dd = self._segments  # (M,) each
        p = np.asarray(xy, dtype=np.float64)
        single = p.ndim == 1
        p = p.reshape(-1, p.shape[-1])
        px, py = p[:, :1], p[:, 1:2]  # (K, 1)
        rx, ry = px - ax, py - ay  # (K, M)
        t = np.clip((rx * dx + ry * dy) / dd, 0.0, 1.0)
        ex, ey = rx - t * dx, ry - t * dy  # (K, M) foot-to-point
        dist2 = ex * ex + ey * ey
        j = dist2.argmin(1)  # (K,)
        k = np.arange(len(p))
        s = self._s[j] + t[k, j] * np.sqrt(dd[j])
        cross = dx[j] * ey[k, j] - dy[j] * ex[k, j]
        r = np.copysign(np.sqrt(dist2[k, j]), cross)
        if single:
            return s[0], r[0]
        return s, r

    def to_json(self) -> dict:
        """Serialise to a JSON-ready dict (coordinates rounded to the millimetre)."""
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        d["centerline"] = _round(self.centerline)
        d["successors"] = list(self.successors)
        d["predecessors"] = list(self.predecessors)
        d["width"] = round(float(self.width), 3)
        d["speed_limit"] = round(float(self.speed_limit), 3)
        return d

    @classmethod
    def from_json(cls, d: dict) -> Lane:
        """Inverse of ``to_json``."""
        d = dict(d)
        d["centerline"] = np.asarray(d["centerline"], dtype=np.float64).reshape(-1, 3)
        d["successors"] = tuple(d["successors"])
        d["predecessors"] = tuple(d["predecessors"])
        return cls(**d)


@dataclass(frozen=True)
class Road:
    """A road between two junctions (or a junction and a dead end / map edge).

    Attributes:
        id: road id.
        lanes: ids of its lanes, both directions.
        kind: "urban", "highway", "rural", "ramp" or "bridge".
        elevated: True if the road is on a bridge or viaduct (deck above ground).
    """

    id: int
    lanes: tuple[int, ...]
    kind: str = "urban"
    elevated: bool = False


@dataclass(frozen=True)
class Junction:
    """A junction area.

    Attributes:
        id: junction id.
        center: ``(2,)`` [m].
        polygon: ``(K, 2)`` outline [m], counter-clockwise.
        lanes: ids of its connector lanes.
        signalized: True if traffic lights control it.
        kind: "cross", "t", "roundabout", "merge" (highway entry/exit) or "end".
    """

    id: int
    center: tuple[float, float]
    polygon: np.ndarray
    lanes: tuple[int, ...]
    signalized: bool
    kind: str = "cross"


@dataclass(frozen=True)
class StopLine:
    """Where an incoming lane enters a junction.

    Attributes:
        id: stop-line id.
        lane_id: the incoming lane; the line is at its end.
        junction_id: the junction it leads into.
        start: ``(2,)`` one end of the line [m] (right edge of the lane).
        end: ``(2,)`` other end [m] (left edge).
    """

    id: int
    lane_id: int
    junction_id: int
    start: tuple[float, float]
    end: tuple[float, float]


@dataclass(frozen=True)
class Crosswalk:
    """A zebra crossing.

    Attributes:
        id: crosswalk id.
        junction_id: junction it belongs to (-1 for a mid-block crossing).
        polygon: ``(4, 2)`` corners [m].
    """

    id: int
    junction_id: int
    polygon: np.ndarray


@dataclass(frozen=True)
class TrafficLight:
    """A signal controlling one approach of a junction (as a CARLA traffic-light actor).

    Attributes:
        id: light id.
        junction_id: the junction.
        approach: index of the approach within the junction (lights of one approach
            share a phase); the signal controller cycles approaches in this order.
        lanes: incoming lane ids it controls.
        stop_lines: ids of the stop lines of those lanes.
        position: ``(3,)`` position of the signal head [m].
        yaw: direction the head faces [rad] (towards the traffic it controls).
        lamps: MJCF geom names of the (red, yellow, green) lamps, whose colours the
            simulator sets at run time.
    """

    id: int
    junction_id: int
    approach: int
    lanes: tuple[int, ...]
    stop_lines: tuple[int, ...]
    position: tuple[float, float, float]
    yaw: float
    lamps: tuple[str, str, str] = ("", "", "")


@dataclass(frozen=True)
class StopSign:
    """A stop sign with its trigger area at the stop line.

    Attributes:
        id: sign id.
        junction_id: the junction.
        lanes: incoming lane ids it applies to.
        position: ``(3,)`` sign position [m].
        yaw: direction the sign faces [rad].
        trigger: ``(4, 2)`` trigger-area corners [m] on the lanes before the stop line.
    """

    id: int
    junction_id: int
    lanes: tuple[int, ...]
    position: tuple[float, float, float]
    yaw: float
    trigger: np.ndarray


@dataclass(frozen=True)
class SpawnPoint:
    """A pose on a lane where a vehicle can start.

    Attributes:
        x, y, z: position [m] (z of the road surface).
        yaw: heading [rad], along the lane.
        lane_id: lane it lies on.
        s: arc length along that lane [m].
    """

    x: float
    y: float
    z: float
    yaw: float
    lane_id: int
    s: float


@dataclass(frozen=True)
class GeoReference:
    """Anchor of the town's GNSS: the geodetic coordinates of the world origin.

    CARLA 0.9.10 towns use latitude 0, longitude 0, altitude 0.
    """

    latitude: float = 0.0
    longitude: float = 0.0
    altitude: float = 0.0

    def to_geodetic(self, xyz: np.ndarray) -> np.ndarray:
        """World positions to (latitude [deg], longitude [deg], altitude [m]).

        CARLA's Mercator transform, in a right-handed frame (y north).

        Args:
            xyz: ``(3,)`` or ``(K, 3)`` positions [m].

        Returns:
            Same shape: latitude, longitude, altitude.
        """
        p = np.asarray(xyz, dtype=np.float64)
        scale = math.cos(math.radians(self.latitude))
        mx = scale * math.radians(self.longitude) * EARTH_RADIUS + p[..., 0]
        my = (
            scale
            * EARTH_RADIUS
            * math.log(math.tan(math.radians(90 + self.latitude) / 2))
            + p[..., 1]
        )
        lon = np.degrees(mx / (EARTH_RADIUS * scale))
        lat = np.degrees(2 * np.arctan(np.exp(my / (EARTH_RADIUS * scale)))) - 90.0
        return np.stack([lat, lon, self.altitude + p[..., 2]], axis=-1)

    def to_world(self, geo: np.ndarray) -> np.ndarray:
        """Inverse of ``to_geodetic``: ``(..., 3)`` lat, lon, alt -> x, y, z [m]."""
        g = np.asarray(geo, dtype=np.float64)
        scale = math.cos(math.radians(self.latitude))
        mx0 = scale * math.radians(self.longitude) * EARTH_RADIUS
        my0 = (
            scale
            * EARTH_RADIUS
            * math.log(math.tan(math.radians(90 + self.latitude) / 2))
        )
        mx = np.radians(g[..., 1]) * EARTH_RADIUS * scale
        my = scale * EARTH_RADIUS * np.log(np.tan(np.radians(90 + g[..., 0]) / 2))
        return np.stack([mx - mx0, my - my0, g[..., 2] - self.altitude], axis=-1)


@dataclass(frozen=True)
class Surface:
    """A ground-surface region with a class: road, sidewalk, water, field, ...

    The builder turns surfaces into render meshes; LiDAR and the criteria rasterise
    them to label ground hits and to tell road from sidewalk.

    Attributes:
        cls: semantic class id (``worlds.semantics.SemanticClass``).
        polygon: ``(K, 3)`` outline [m] with per-vertex height.
        shape: how to triangulate it. "ribbon": K = 2M, the first M points are the
            left edge in order and the last M the right edge in reverse order, so
            point i pairs with point K-1-i (roads, sidewalks, markings along curves).
            "fan": star-shaped around its vertex mean (junction areas, plazas).
        height: extrusion height [m] above the polygon (0 = flat; sidewalks 0.15).
    """

    cls: int
    polygon: np.ndarray
    shape: str = "fan"
    height: float = 0.0


@dataclass(frozen=True)
class Walkway:
    """A pedestrian path: along a sidewalk, or across a road on a crosswalk.

    Walkways form a directed graph in both directions (every walkway has its
    reverse twin, so pedestrians can walk either way).

    Attributes:
        id: walkway id.
        polyline: ``(N, 3)`` [m], N >= 2, in walking direction, on the walking
            surface (sidewalk top at +0.15 m, crosswalk on the road).
        kind: "sidewalk" or "crosswalk".
        successors: walkway ids that continue from the last point.
        crosswalk_id: the ``Crosswalk`` it crosses (-1 for sidewalks).
        junction_id: junction of that crosswalk (-1 for sidewalks and mid-block).
        lanes: ids of the lanes the crosswalk crosses (empty for sidewalks); a
            pedestrian must not step onto it while a vehicle on them is close.
    """

    id: int
    polyline: np.ndarray
    kind: str
    successors: tuple[int, ...] = ()
    crosswalk_id: int = -1
    junction_id: int = -1
    lanes: tuple[int, ...] = ()


_ARRAY_FIELDS = {"polygon", "trigger", "polyline"}


def _dc_to_json(obj) -> dict:
    out = {}
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if isinstance(v, np.ndarray):
            v = _round(v)
        elif isinstance(v, tuple):
            v = [round(x, 3) if isinstance(x, float) else x for x in v]
        elif isinstance(v, float):
            v = round(v, 4)
        out[f.name] = v
    return out


def _dc_from_json(cls, d: dict):
    kw = {}
    for f in dataclasses.fields(cls):
        v = d[f.name]
        if f.name in _ARRAY_FIELDS:
            v = np.asarray(v, dtype=np.float64)
        elif isinstance(v, list):
            v = tuple(v)
        kw[f.name] = v
    return cls(**kw)


@dataclass(frozen=True, eq=False)
class RoadMap:
    """Everything semantic about a town.

    Attributes:
        town: town name, e.g. "Town05".
        seed: generator seed.
        bounds: ``(xmin, ymin, xmax, ymax)`` [m] of the drivable area.
        lanes: all lanes; ``lanes[i].id == i``.
        roads: all roads; ``roads[i].id == i``.
        junctions: all junctions; ``junctions[i].id == i``.
        stop_lines, crosswalks, traffic_lights, stop_signs: as their classes say.
        spawn_points: vehicle start poses, spread over the town.
        surfaces: ground regions with classes (road, sidewalk, ...), for labelling.
        walkways: the pedestrian path graph (sidewalks and crosswalks).
        geo: GNSS geo-reference.
    """

    town: str
    seed: int
    bounds: tuple[float, float, float, float]
    lanes: tuple[Lane, ...]
    roads: tuple[Road, ...] = ()
    junctions: tuple[Junction, ...] = ()
    stop_lines: tuple[StopLine, ...] = ()
    crosswalks: tuple[Crosswalk, ...] = ()
    traffic_lights: tuple[TrafficLight, ...] = ()
    stop_signs: tuple[StopSign, ...] = ()
    spawn_points: tuple[SpawnPoint, ...] = ()
    surfaces: tuple[Surface, ...] = ()
    walkways: tuple[Walkway, ...] = ()
    geo: GeoReference = field(default_factory=GeoReference)

    def validate(self) -> None:
        """Check ids and references; raise ``ValueError`` naming the first problem."""
        for kind, items in (
            ("lanes", self.lanes),
            ("roads", self.roads),
            ("junctions", self.junctions),
            ("stop_lines", self.stop_lines),
            ("crosswalks", self.crosswalks),
            ("traffic_lights", self.traffic_lights),
            ("stop_signs", self.stop_signs),
            ("walkways", self.walkways),
        ):
            for i, it in enumerate(items):
                if it.id != i:
                    raise ValueError(f"{kind}[{i}].id: expected {i}, got {it.id}")
        n = len(self.lanes)
        for lane in self.lanes:
            if lane.centerline.ndim != 2 or lane.centerline.shape[1] != 3:
                raise ValueError(f"lane {lane.id}: centerline must be (N, 3)")
            if len(lane.centerline) < 2:
                raise ValueError(f"lane {lane.id}: centerline needs >= 2 points")
            for j in (*lane.successors, *lane.predecessors):
                if not 0 <= j < n:
                    raise ValueError(f"lane {lane.id}: links to missing lane {j}")
            for j in lane.successors:
                if lane.id not in self.lanes[j].predecessors:
                    raise ValueError(
                        f"lane {lane.id} -> {j}: successor without matching predecessor"
                    )

    @property
    def total_lane_length(self) -> float:
        """Summed length of all lanes outside junctions [m]."""
        return float(sum(ln.length for ln in self.lanes if ln.junction_id < 0))

    @cached_property
    def _lane_points(self) -> tuple[np.ndarray, np.ndarray]:
        pts, owner = [], []
        for ln in self.lanes:
            pts.append(ln.centerline[:, :2])
            owner.append(np.full(len(ln.centerline), ln.id))
        return np.concatenate(pts), np.concatenate(owner)

    def nearest_lanes(self, xy: Sequence[float], k: int = 4) -> list[int]:
        """Ids of up to ``k`` lanes whose centre-line vertices are nearest ``xy``."""
        pts, owner = self._lane_points
        d = ((pts - np.asarray(xy, dtype=np.float64)[:2]) ** 2).sum(1)
        out: list[int] = []
        for i in np.argsort(d):
            if owner[i] not in out:
                out.append(int(owner[i]))
                if len(out) == k:
                    break
        return out

    def locate(
        self, xy: Sequence[float], yaw: float | None = None
    ) -> tuple[int, float, float]:
        """Find the lane a point is on.

        Args:
            xy: ``(2,)`` point [m].
            yaw: optional heading [rad]; lanes pointing against it are skipped.

        Returns:
            ``(lane_id, s, r)`` of the best lane: arc length and lateral offset [m].
        """
        best = (-1, 0.0, math.inf)
        for lid in self.nearest_lanes(xy, k=8):
            lane = self.lanes[lid]
            s, r = lane.local_coordinates(np.asarray(xy)[:2])
            if yaw is not None:
                dh = (lane.heading_at(s) - yaw + math.pi) % (2 * math.pi) - math.pi
                if abs(dh) > math.pi / 2:
                    continue
            if abs(r) < abs(best[2]):
                best = (lid, float(s), float(r))
        return best

    def to_json(self) -> dict:
        """Serialise to a JSON-ready dict (deterministic: fixed key order, rounding)."""
        return {
            "format": ROADMAP_FORMAT,
            "town": self.town,
            "seed": self.seed,
            "bounds": [round(float(b), 3) for b in self.bounds],
            "geo": dataclasses.asdict(self.geo),
            "lanes": [ln.to_json() for ln in self.lanes],
            "roads": [_dc_to_json(r) for r in self.roads],
            "junctions": [_dc_to_json(j) for j in self.junctions],
            "stop_lines": [_dc_to_json(s) for s in self.stop_lines],
            "crosswalks": [_dc_to_json(c) for c in self.crosswalks],
            "traffic_lights": [_dc_to_json(t) for t in self.traffic_lights],
            "stop_signs": [_dc_to_json(s) for s in self.stop_signs],
            "spawn_points": [_dc_to_json(p) for p in self.spawn_points],
            "surfaces": [_dc_to_json(s) for s in self.surfaces],
            "walkways": [_dc_to_json(w) for w in self.walkways],
        }

    def dumps(self) -> str:
        """The JSON text written to ``<town>.roadmap.json`` (byte-stable)."""
        return json.dumps(self.to_json(), separators=(",", ":"), sort_keys=False) + "\n"

    @classmethod
    def from_json(cls, d: dict) -> RoadMap:
        """Inverse of ``to_json``."""
        if d.get("format") != ROADMAP_FORMAT:
            raise ValueError(
                f"road map format: expected {ROADMAP_FORMAT}, got {d.get('format')!r}; "
                "to fix, rebuild the world with `python -m worlds build`"
            )

        def many(kind, key):
            return tuple(_dc_from_json(kind, x) for x in d[key])

        return cls(
            town=d["town"],
            seed=d["seed"],
            bounds=tuple(d["bounds"]),
            geo=GeoReference(**d["geo"]),
            lanes=tuple(Lane.from_json(x) for x in d["lanes"]),
            roads=many(Road, "roads"),
            junctions=many(Junction, "junctions"),
            stop_lines=many(StopLine, "stop_lines"),
            crosswalks=many(Crosswalk, "crosswalks"),
            traffic_lights=many(TrafficLight, "traffic_lights"),
            stop_signs=many(StopSign, "stop_signs"),
            spawn_points=many(SpawnPoint, "spawn_points"),
            surfaces=many(Surface, "surfaces"),
            walkways=many(Walkway, "walkways") if "walkways" in d else (),
        )

    @classmethod
    def load(cls, path) -> RoadMap:
        """Read a road map JSON file."""
        with open(path, encoding="utf-8") as f:
            return cls.from_json(json.load(f))


def lanes_by_id(lanes: Iterable[Lane]) -> dict[int, Lane]:
    """Index lanes by id."""
    return {ln.id: ln for ln in lanes}
