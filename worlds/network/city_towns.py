"""Road-graph specs of the city towns (Town03, Town05, Town10)."""

from __future__ import annotations

import math

from worlds.network.grid import grid, node_name
from worlds.network.spec import HIGHWAY_SPEED, NetworkSpec, NodeSpec, RoadSpec


def town10() -> NetworkSpec:
    """Town10: downtown, a dense grid of two-lane-each-way avenues, ~350 x 300 m.

    Traffic lights at every junction.
    """
    xs = (-175.0, -90.0, 0.0, 90.0, 175.0)
    ys = (-150.0, -50.0, 50.0, 150.0)

    def lanes(axis, k):
        # Perimeter and the two outer columns are one lane each way: they link
        # the left-lane and right-lane classes of the avenues.
        if axis == "v":
            return 2 if k == 2 else 1
        return 1 if k in (0, len(ys) - 1) else 2

    nodes, roads = grid(xs, ys, lanes=lanes, corner_radius=25.0)
    return NetworkSpec(tuple(nodes), tuple(roads))


def town05() -> NetworkSpec:
    """Town05: a 5 x 5 block grid (~500 x 520 m) with two-lane avenues.

    Lights at the crossings, and an elevated highway (deck 7 m) crossing the grid
    north-south.
    """
    xs = (-250.0, -150.0, -50.0, 50.0, 150.0, 250.0)
    ys = (-260.0, -140.0, -45.0, 45.0, 140.0, 260.0)
    avenue_cols, avenue_rows = {2, 3}, {2, 3}

    def lanes(axis, k):
        return 2 if k in (avenue_cols if axis == "v" else avenue_rows) else 1

    def control(i, j):
        edge = i in (0, 5) or j in (0, 5)
        return "stop_minor" if edge and (i + j) % 3 == 0 else "signal"

    nodes, roads = grid(xs, ys, lanes=lanes, control=control, corner_radius=25.0)
    # Split the north and south perimeter roads at the highway's ramp junctions.
    hw = []
    for j, nm in ((0, "hs"), (5, "hn")):
        a, b = node_name(2, j), node_name(3, j)
        roads = [rd for rd in roads if not (rd.a == a and rd.b == b)]
        nodes.append(NodeSpec(nm, 0.0, ys[j], control="signal", jitter=0.5))
        roads += [RoadSpec(a, nm), RoadSpec(nm, b)]
        hw.append(nm)
    roads.append(
        RoadSpec(
            "hs",
            "hn",
            fwd=2,
            bwd=2,
            width=3.75,
            speed=HIGHWAY_SPEED,
            kind="highway",
            deck=7.0,
            grade=0.055,
            median=1.0,
        )
    )
    return NetworkSpec(tuple(nodes), tuple(roads))


def town03() -> NetworkSpec:
    """Town03: dense urban grid ~470 x 470 m with two-lane main roads.

    A central roundabout and an elevated road passing over three streets (an
    underpass).
    """
    c = (-235.0, -120.0, 0.0, 120.0, 235.0)
    main = {1, 2, 3}

    def lanes(axis, k):
        return 2 if k in main else 1

    nodes, roads = grid(c, c, lanes=lanes, skip=frozenset({(2, 2)}), corner_radius=25.0)
    # Roundabout: a two-lane counter-clockwise ring, four yield junctions.
    rr = 24.0
    ring = []
    for q in range(4):
        ang = q * math.pi / 2
        nm = f"ring{q}"
        nodes.append(
            NodeSpec(
                nm,
                rr * math.cos(ang),
                rr * math.sin(ang),
                control="none",
                kind="roundabout",
                trim=9.0,
            )
        )
        ring.append(nm)
    for q in range(4):
        roads.append(
            RoadSpec(
                ring[q],
                ring[(q + 1) % 4],
                fwd=2,
                bwd=0,
                arc_center=(0.0, 0.0),
                sidewalks="right",
            )
        )
    arms = {0: (3, 2), 1: (2, 3), 2: (1, 2), 3: (2, 1)}
    for q, (i, j) in arms.items():
        roads.append(RoadSpec(ring[q], node_name(i, j), fwd=2, bwd=2))
    # Underpass: an elevated street at x = -60 from the south edge to the north edge.
    for j, nm in ((0, "us"), (4, "un")):
        a, b = node_name(1, j), node_name(2, j)
        roads = [rd for rd in roads if not (rd.a == a and rd.b == b)]
        nodes.append(NodeSpec(nm, -60.0, c[j], control="signal", jitter=0.5))
        roads += [RoadSpec(a, nm), RoadSpec(nm, b)]
    roads.append(RoadSpec("us", "un", deck=6.5, grade=0.058))
    return NetworkSpec(tuple(nodes), tuple(roads))
