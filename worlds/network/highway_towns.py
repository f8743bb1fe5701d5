"""Road-graph specs of the highway towns (Town04, Town06).

Each carriageway of a divided highway is its own one-way road whose reference line
is its left (median-side) edge; ramps join beside the rightmost lane through
"merge" junctions (``a_off`` / ``b_off`` put the ramp's end beside the carriageway).
"""

from __future__ import annotations

from worlds.network.grid import grid, node_name
from worlds.network.spec import (
    HIGHWAY_SPEED,
    RAMP_SPEED,
    NetworkSpec,
    NodeSpec,
    RoadSpec,
)

HW_W = 3.75  # [m] highway lane width


def _hw(a, b, n, via=(), radius=80.0, arc_center=None):
    return RoadSpec(
        a,
        b,
        fwd=n,
        bwd=0,
        width=HW_W,
        speed=HIGHWAY_SPEED,
        kind="highway",
        via=via,
        radius=radius,
        arc_center=arc_center,
    )


def _ramp(a, b, via, a_off=(0.0, 0.0), b_off=(0.0, 0.0), deck=0.0, radius=25.0):
    return RoadSpec(
        a,
        b,
        fwd=1,
        bwd=0,
        width=HW_W,
        speed=RAMP_SPEED,
        kind="ramp",
        via=via,
        radius=radius,
        a_off=a_off,
        b_off=b_off,
        deck=deck,
        grade=0.055,
    )


def _merge(name, x, y):
    return NodeSpec(name, x, y, control="none", kind="merge", trim=15.0)


def town06() -> NetworkSpec:
    """Town06: a 1.5 km four-lane-each-way highway.

    Two carriageways joined by turnaround loops at both ends, with exits and
    entries to small side streets.
    """
    n = 4
    off = n * HW_W  # ramp reference beside the rightmost lane
    nodes = [
        _merge("ew", -700.0, -30.0),
        _merge("x1", -300.0, -30.0),
        _merge("m1", 100.0, -30.0),
        _merge("ee", 700.0, -30.0),
        _merge("we", 700.0, 30.0),
        _merge("x2", 300.0, 30.0),
        _merge("m2", -100.0, 30.0),
        _merge("ww", -700.0, 30.0),
    ]
    loop = dict(
        fwd=n, bwd=0, width=HW_W, speed=RAMP_SPEED, kind="ramp", sidewalks="none"
    )
    roads = [
        _hw("ew", "x1", n),
        _hw("x1", "m1", n),
        _hw("m1", "ee", n),
        RoadSpec("ee", "we", arc_center=(700.0, 0.0), **loop),
        _hw("we", "x2", n),
        _hw("x2", "m2", n),
        _hw("m2", "ww", n),
        RoadSpec("ww", "ew", arc_center=(-700.0, 0.0), **loop),
    ]
    # Side streets south of the eastbound and (mirrored) north of the westbound.
    for sgn, tag, xn, mn in ((1.0, "s", "x1", "m1"), (-1.0, "n", "x2", "m2")):
        a, b = f"{tag}1", f"{tag}2"
        nodes += [
            NodeSpec(a, sgn * -150.0, sgn * -120.0, control="stop", jitter=1.0),
            NodeSpec(b, sgn * 50.0, sgn * -120.0, control="stop", jitter=1.0),
        ]
        roads += [
            RoadSpec(a, b),
            RoadSpec(
                a, b, via=((sgn * -150.0, sgn * -200.0), (sgn * 50.0, sgn * -200.0))
            ),
            _ramp(
                xn,
                a,
                via=((sgn * -230.0, sgn * -45.0), (sgn * -150.0, sgn * -60.0)),
                a_off=(0.0, -sgn * off),
                radius=40.0,
            ),
            _ramp(b, mn, via=((sgn * 50.0, sgn * -45.0),), b_off=(0.0, -sgn * off)),
        ]
    return NetworkSpec(tuple(nodes), tuple(roads), crosswalks=True)


def town04() -> NetworkSpec:
    """Town04: a divided three-lane-each-way highway loop (~620 x 500 m).

    The loop runs around a small town grid; the inner carriageway has at-grade
    ramps, the outer one elevated flyover ramps (deck 7 m) that cross the highway
    into the town.
    """
    n = 3
    off = n * HW_W
    xo, yo, xi, yi = 301.0, 241.0, 299.0, 239.0  # carriageway reference rectangles
    nodes = [
        _merge("om", 150.0, yo),
        _merge("ox", -150.0, yo),
        _merge("ix", 150.0, -yi),
        _merge("im", -150.0, -yi),
    ]
    roads = [
        # Outer carriageway, counter-clockwise; inner, clockwise.
        _hw("om", "ox", n),
        _hw(
            "ox", "om", n, via=((-xo, yo), (-xo, -yo), (xo, -yo), (xo, yo)), radius=81.0
        ),
        _hw("ix", "im", n),
        _hw(
            "im", "ix", n, via=((-xi, -yi), (-xi, yi), (xi, yi), (xi, -yi)), radius=79.0
        ),
    ]
    xs = (-150.0, -75.0, 0.0, 75.0, 150.0)
    ys = (-80.0, 0.0, 80.0)
    gn, gr = grid(
        xs,
        ys,
        lanes=lambda axis, k: 1,
        skip=frozenset({(1, 1), (2, 1), (3, 1)}),
        control=lambda i, j: "signal" if i == 2 else "stop",
        jitter=1.0,
    )
    nodes += gn
    roads += gr + [RoadSpec(node_name(2, 0), node_name(2, 2))]
    up = yo + off
    roads += [
        # Inner carriageway: exit to the south-east of the town, entry from its west.
        _ramp("ix", node_name(3, 0), via=((75.0, -yi + off),), a_off=(0.0, off)),
        _ramp(node_name(1, 0), "im", via=((-75.0, -yi + off),), b_off=(0.0, off)),
        # Outer carriageway: flyovers crossing the highway at 7 m.
        _ramp(
            "ox",
            node_name(1, 2),
            via=((-220.0, up), (-220.0, 310.0), (-75.0, 310.0)),
            a_off=(0.0, off),
            deck=7.0,
        ),
        _ramp(
            node_name(3, 2),
            "om",
            via=((75.0, 310.0), (220.0, 310.0), (220.0, up)),
            b_off=(0.0, off),
            deck=7.0,
        ),
    ]
    return NetworkSpec(tuple(nodes), tuple(roads))
