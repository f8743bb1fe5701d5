"""Road-graph specs of the small towns (Tiny, Town01, Town02, Town07)."""

from __future__ import annotations

from worlds.network import NetworkSpec, NodeSpec, RoadSpec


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
