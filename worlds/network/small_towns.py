"""Road-graph specs of the small towns (Tiny, Town01, Town02, Town07)."""

from __future__ import annotations

import math

from worlds.network.spec import RURAL_SPEED, AreaSpec, NetworkSpec, NodeSpec, RoadSpec


def tiny() -> NetworkSpec:
    """Tiny: a signalised cross and two stop-controlled T junctions, ~150 x 100 m."""
    nodes = (
        NodeSpec("J1", -45.0, 0.0, control="signal", jitter=1.0),
        NodeSpec("J2", 55.0, 0.0, control="stop", jitter=1.0),
        NodeSpec("J3", 10.0, -35.0, control="stop_minor", jitter=1.0),
    )
    roads = (
        RoadSpec("J1", "J2"),
        RoadSpec("J2", "J1", via=((55.0, 35.0), (-45.0, 35.0)), radius=15.0),
        RoadSpec("J2", "J3", via=((55.0, -35.0),), radius=15.0),
        RoadSpec("J3", "J1", via=((-45.0, -35.0),), radius=12.0),
        RoadSpec(
            "J3", "J1", via=((10.0, -70.0), (-85.0, -70.0), (-85.0, 0.0)), radius=15.0
        ),
    )
    return NetworkSpec(nodes, roads)


def town01() -> NetworkSpec:
    """Town01: a small two-lane town of T junctions with lights, ~400 x 330 m.

    A river crosses it (three bridges).
    """
    p = {
        "S1": (-90, -165),
        "S2": (60, -165),
        "E1": (200, -40),
        "E2": (200, 60),
        "N1": (-90, 165),
        "W1": (-200, -40),
        "A": (-90, -100),
        "B": (-90, -40),
        "C": (-90, 60),
        "D": (60, 60),
        "E": (60, -40),
        "F": (60, -100),
    }
    nodes = tuple(
        NodeSpec(k, float(x), float(y), jitter=1.5) for k, (x, y) in p.items()
    )
    r = RoadSpec
    roads = (
        r("S1", "S2"),
        r("S2", "E1", via=((200.0, -165.0),)),
        r("E1", "E2"),
        r("E2", "N1", via=((200.0, 165.0),)),
        r("N1", "W1", via=((-200.0, 165.0),)),
        r("W1", "S1", via=((-200.0, -165.0),)),
        r("S1", "A"),
        r("A", "B"),
        r("B", "C"),
        r("C", "N1"),
        r("W1", "B"),
        r("C", "D"),
        r("D", "E2"),
        r("S2", "F"),
        r("F", "E"),
        r("E", "D"),
        r("E", "E1"),
        r("A", "F"),
    )
    river = AreaSpec(
        21, ((-160.0, -220.0), (-142.0, -220.0), (-142.0, 220.0), (-160.0, 220.0))
    )
    return NetworkSpec(nodes, roads, areas=(river,))


def town02() -> NetworkSpec:
    """Town02: a smaller Town01, ~200 x 200 m, T junctions with traffic lights."""
    p = {
        "S1": (-30, -100),
        "E1": (100, -40),
        "N2": (40, 100),
        "N1": (-30, 100),
        "W1": (-100, 20),
        "A": (-30, 20),
        "B": (-30, -40),
        "C": (40, -40),
    }
    nodes = tuple(
        NodeSpec(k, float(x), float(y), jitter=1.0) for k, (x, y) in p.items()
    )
    r = RoadSpec
    roads = (
        r("S1", "E1", via=((100.0, -100.0),), radius=15.0),
        r("E1", "N2", via=((100.0, 100.0),), radius=15.0),
        r("N2", "N1"),
        r("N1", "W1", via=((-100.0, 100.0),), radius=15.0),
        r("W1", "S1", via=((-100.0, -100.0),), radius=15.0),
        r("S1", "B"),
        r("B", "A"),
        r("A", "N1"),
        r("W1", "A"),
        r("B", "C"),
        r("C", "E1"),
        r("C", "N2"),
    )
    return NetworkSpec(nodes, roads)


def town07() -> NetworkSpec:
    """Town07: rural, ~450 x 450 m, narrow curvy roads (3.0 m lanes).

    Stop signs and one signalised village crossing, fields and a pond.
    """
    ctl = {"V1": "signal", "V3": "stop_minor", "V5": "stop_minor"}
    p = {
        "V1": (0, 0),
        "V2": (-150, 60),
        "V3": (160, 40),
        "V4": (-40, -150),
        "V5": (120, -140),
        "V6": (-200, -120),
        "V7": (30, 170),
    }
    nodes = tuple(
        NodeSpec(k, float(x), float(y), control=ctl.get(k, "stop"), jitter=2.0)
        for k, (x, y) in p.items()
    )

    def r(a, b, *via):
        return RoadSpec(
            a, b, width=3.0, speed=RURAL_SPEED, kind="rural", via=via, radius=30.0
        )

    roads = (
        r("V1", "V2", (-60.0, -15.0), (-110.0, 55.0)),
        r("V1", "V3", (70.0, 25.0), (120.0, 20.0)),
        r("V1", "V4", (-10.0, -70.0)),
        r("V1", "V7", (20.0, 80.0), (-10.0, 130.0)),
        r("V2", "V7", (-140.0, 150.0), (-60.0, 190.0)),
        r("V3", "V7", (170.0, 130.0), (100.0, 190.0)),
        r("V3", "V5", (200.0, -50.0)),
        r("V4", "V5", (40.0, -180.0)),
        r("V4", "V6", (-120.0, -170.0)),
        r("V6", "V2", (-220.0, -20.0)),
        r("V6", "V5", (-195.0, -225.0), (130.0, -230.0)),
    )
    ang = [i * math.pi / 4 for i in range(8)]
    pond = AreaSpec(
        21, tuple((-70 + 22 * math.cos(a), 115 + 18 * math.sin(a)) for a in ang)
    )
    fields = (
        AreaSpec(22, ((50.0, 70.0), (140.0, 70.0), (140.0, 140.0), (50.0, 140.0))),
        AreaSpec(
            22, ((-180.0, -110.0), (-60.0, -110.0), (-60.0, -40.0), (-180.0, -40.0))
        ),
        AreaSpec(22, ((20.0, -120.0), (100.0, -120.0), (100.0, -60.0), (20.0, -60.0))),
    )
    return NetworkSpec(nodes, roads, areas=(pond, *fields), crosswalks=False)
