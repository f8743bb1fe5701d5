"""Road-network graph specs: the junction nodes and roads of a town, and speeds.

A town is a ``NetworkSpec``: junction nodes and the roads between them, each with
lane counts, widths, speed limit, kind, an optional curved course and an optional
elevated deck (``worlds.network.build`` turns it into a ``RoadMap``).

Conventions: a road runs from node ``a`` to node ``b``; its "forward" lanes drive
a -> b on the right of the reference line, its "backward" lanes b -> a on the left.
Lane index ``k`` counts from the reference line outwards (k = 0 is the leftmost
lane of its direction).
"""

from __future__ import annotations

from dataclasses import dataclass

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


def lane_offsets(spec: RoadSpec) -> tuple[list[float], list[float]]:
    """Lateral offsets [m] of the forward and backward lane centres (k = 0 first)."""
    fwd = [-(spec.median / 2 + spec.width * (k + 0.5)) for k in range(spec.fwd)]
    bwd = [spec.median / 2 + spec.width * (k + 0.5) for k in range(spec.bwd)]
    return fwd, bwd
