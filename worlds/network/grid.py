"""A helper that lays out a rectangular street grid as nodes and roads."""

from __future__ import annotations

from collections.abc import Callable, Sequence

from worlds.network.spec import URBAN_SPEED, NodeSpec, RoadSpec


def node_name(i: int, j: int) -> str:
    """Name of the grid node in column ``i``, row ``j``."""
    return f"g{i}_{j}"


def grid(
    xs: Sequence[float],
    ys: Sequence[float],
    *,
    lanes: Callable[[str, int], int] = lambda axis, k: 1,
    control: Callable[[int, int], str] = lambda i, j: "signal",
    skip: frozenset[tuple[int, int]] = frozenset(),
    corner_radius: float = 20.0,
    jitter: float = 1.5,
    width: float = 3.5,
    speed: float = URBAN_SPEED,
    kind: str = "urban",
) -> tuple[list[NodeSpec], list[RoadSpec]]:
    """Nodes at the grid points (minus the four corners and ``skip``) and the roads.

    The corners become rounded bends joining the two perimeter roads. A skipped
    node drops the roads into it (add its replacement roads yourself).

    Args:
        xs: column x coordinates [m], increasing.
        ys: row y coordinates [m], increasing.
        lanes: lanes per direction of row ``("h", j)`` or column ``("v", i)`` roads.
        control: junction control of node (i, j).
        skip: grid points without a node.
        corner_radius: radius of the corner bends [m].
        jitter: seeded node displacement [m] (perimeter nodes move half as much).
        width: lane width [m].
        speed: speed limit [m/s].
        kind: road kind (``RoadSpec.kind``).

    Returns:
        ``(nodes, roads)``.
    """
    nx, ny = len(xs), len(ys)
    corners = {(0, 0), (nx - 1, 0), (0, ny - 1), (nx - 1, ny - 1)}
    have = {
        (i, j)
        for i in range(nx)
        for j in range(ny)
        if (i, j) not in corners and (i, j) not in skip
    }
    nodes = []
    for j in range(ny):
        for i in range(nx):
            if (i, j) in have:
                edge = i in (0, nx - 1) or j in (0, ny - 1)
                nodes.append(
                    NodeSpec(
                        node_name(i, j),
                        float(xs[i]),
                        float(ys[j]),
                        control=control(i, j),
                        jitter=jitter * (0.5 if edge else 1.0),
                    )
                )
    roads = []

    def road(a, b, n, via=()):
        roads.append(
            RoadSpec(
                node_name(*a),
                node_name(*b),
                fwd=n,
                bwd=n,
                width=width,
                speed=speed,
                kind=kind,
                via=via,
                radius=corner_radius,
            )
        )

    for j in range(ny):
        for i in range(nx - 1):
            if (i, j) in have and (i + 1, j) in have:
                road((i, j), (i + 1, j), lanes("h", j))
    for i in range(nx):
        for j in range(ny - 1):
            if (i, j) in have and (i, j + 1) in have:
                road((i, j), (i, j + 1), lanes("v", i))
    for ci, cj in sorted(corners):
        hi = 1 if ci == 0 else nx - 2
        vj = 1 if cj == 0 else ny - 2
        a, b = (hi, cj), (ci, vj)
        if a in have and b in have:
            n = min(lanes("h", cj), lanes("v", ci))
            road(a, b, n, via=((float(xs[ci]), float(ys[cj])),))
    return nodes, roads
