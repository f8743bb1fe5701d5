"""Road-graph specs of the small towns (Tiny, Town01, Town02, Town07)."""

from __future__ import annotations

from worlds.network import AreaSpec, NetworkSpec, NodeSpec, RoadSpec


def tiny() -> NetworkSpec:
    """Tiny: a signalised cross junction and two stop-controlled T junctions, ~150 x 100 m."""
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
    """Town01: a small two-lane town of T junctions with traffic lights, ~400 x 330 m,
    crossed by a river (three bridges)."""
    p = {
        "S1": (-90, -165), "S2": (60, -165), "E1": (200, -40), "E2": (200, 60),
        "N1": (-90, 165), "W1": (-200, -40), "A": (-90, -100), "B": (-90, -40),
        "C": (-90, 60), "D": (60, 60), "E": (60, -40), "F": (60, -100),
    }
    nodes = tuple(NodeSpec(k, float(x), float(y), jitter=1.5) for k, (x, y) in p.items())
    r = RoadSpec
    roads = (
        r("S1", "S2"),
        r("S2", "E1", via=((200.0, -165.0),)),
        r("E1", "E2"),
        r("E2", "N1", via=((200.0, 165.0),)),
        r("N1", "W1", via=((-200.0, 165.0),)),
        r("W1", "S1", via=((-200.0, -165.0),)),
        r("S1", "A"), r("A", "B"), r("B", "C"), r("C", "N1"),
        r("W1", "B"), r("C", "D"), r("D", "E2"),
        r("S2", "F"), r("F", "E"), r("E", "D"), r("E", "E1"), r("A", "F"),
    )
    river = AreaSpec(21, ((-160.0, -220.0), (-142.0, -220.0), (-142.0, 220.0), (-160.0, 220.0)))
    return NetworkSpec(nodes, roads, areas=(river,))


def town02() -> NetworkSpec:
    """Town02: a smaller Town01, ~200 x 200 m, T junctions with traffic lights."""
    p = {
        "S1": (-30, -100), "E1": (100, -40), "N2": (40, 100), "N1": (-30, 100),
        "W1": (-100, 20), "A": (-30, 20), "B": (-30, -40), "C": (40, -40),
    }
    nodes = tuple(NodeSpec(k, float(x), float(y), jitter=1.0) for k, (x, y) in p.items())
    r = RoadSpec
    roads = (
        r("S1", "E1", via=((100.0, -100.0),), radius=15.0),
        r("E1", "N2", via=((100.0, 100.0),), radius=15.0),
        r("N2", "N1"),
        r("N1", "W1", via=((-100.0, 100.0),), radius=15.0),
        r("W1", "S1", via=((-100.0, -100.0),), radius=15.0),
        r("S1", "B"), r("B", "A"), r("A", "N1"), r("W1", "A"),
        r("B", "C"), r("C", "E1"), r("C", "N2"),
    )
    return NetworkSpec(nodes, roads)
