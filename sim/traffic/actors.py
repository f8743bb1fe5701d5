"""MJCF mocap bodies of the NPC vehicles and pedestrians.

Each vehicle is a mocap body ``npc_{i}`` with two or three box geoms (body, cabin or
cargo, and for cars and vans a dark glass band), class 10 (VEHICLE), group 0
(rendered and LiDAR-visible), contype = conaffinity = ``OBSTACLE_BIT``: the ego's
chassis collides with it; mocap bodies never touch the static world or each other.
Each pedestrian is a mocap body ``ped_{i}`` (a capsule torso and a sphere head,
class 4 PEDESTRIAN, the same group and bits; origin at the feet). Bodies start
parked at ``PARK_Z``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from dm_control import mjcf

from sim.traffic.config import (
    VEHICLE_TYPES,
    TrafficConfig,
    pedestrian_count,
    vehicle_count,
)
from worlds import semantics
from worlds.roadmap import RoadMap

PARK_Z = -50.0  # height of inactive actors [m]
_VEHICLE = int(semantics.SemanticClass.VEHICLE)
_PED = int(semantics.SemanticClass.PEDESTRIAN)
_BITS = semantics.OBSTACLE_BIT

# Paint colours (RGBA) of NPC vehicles.
PAINTS = (
    (0.75, 0.75, 0.78, 1.0),
    (0.1, 0.1, 0.12, 1.0),
    (0.9, 0.9, 0.88, 1.0),
    (0.55, 0.08, 0.08, 1.0),
    (0.12, 0.22, 0.45, 1.0),
    (0.2, 0.35, 0.2, 1.0),
    (0.85, 0.6, 0.1, 1.0),
    (0.4, 0.4, 0.42, 1.0),
    (0.5, 0.3, 0.15, 1.0),
    (0.25, 0.5, 0.7, 1.0),
)
_GLASS = (0.08, 0.1, 0.13, 1.0)
_RIDER = (0.2, 0.18, 0.25, 1.0)


@dataclass(frozen=True)
class ActorLayout:
    """What ``add_actors`` put into the MJCF, for ``Traffic`` to drive.

    Attributes:
        vehicle_names: mocap body names ``npc_{i}``.
        kind: per vehicle: 0 car, 1 van, 2 truck, 3 motorbike, 4 bicycle.
        dims: per vehicle (length, width, height) [m].
        colour: per vehicle paint RGBA.
        pedestrian_names: mocap body names ``ped_{i}`` (empty without
            walkways).
    """

    vehicle_names: tuple[str, ...]
    kind: tuple[int, ...]
    dims: tuple[tuple[float, float, float], ...]
    colour: tuple[tuple[float, float, float, float], ...]
    pedestrian_names: tuple[str, ...] = ()


def _box(body, size, pos, rgba) -> None:
    # Named: PyMJCF names unnamed elements at export with a tree search each.
    body.add(
        "geom",
        name=f"{body.name}_g{len(body.geom)}",
        type="box",
        size=[0.5 * size[0], 0.5 * size[1], 0.5 * size[2]],
        pos=pos,
        rgba=rgba,
        group=semantics.GROUP_DYNAMIC,
        contype=_BITS,
        conaffinity=_BITS,
        user=[_VEHICLE],
        mass=1.0,
    )


def _vehicle_geoms(body, kind: int, length: float, width: float, height: float, rgba):
    if kind in (0, 1):  # car, van: lower body, glass band, roof
        lower = 0.55 * height if kind == 0 else 0.6 * height
        _box(
            body,
            (length, width, lower - 0.25),
            (0, 0, 0.25 + 0.5 * (lower - 0.25)),
            rgba,
        )
        cab_l = 0.55 * length if kind == 0 else 0.8 * length
        cab_x = -0.05 * length if kind == 0 else -0.08 * length
        glass_h = 0.6 * (height - lower)
        _box(
            body,
            (cab_l, width - 0.1, glass_h),
            (cab_x, 0, lower + 0.5 * glass_h),
            _GLASS,
        )
        roof_h = height - lower - glass_h
        _box(
            body, (cab_l, width - 0.1, roof_h), (cab_x, 0, height - 0.5 * roof_h), rgba
        )
    elif kind == 2:  # truck: cab and cargo box
        cab = 2.2
        _box(
            body,
            (cab, width, height * 0.8),
            (0.5 * (length - cab), 0, 0.4 + 0.4 * height - 0.2),
            rgba,
        )
        _box(
            body,
            (length - cab - 0.2, width, height - 0.6),
            (-0.5 * (cab + 0.2), 0, 0.6 + 0.5 * (height - 0.6)),
            (0.85, 0.85, 0.82, 1.0),
        )
    else:  # motorbike, bicycle: frame and rider
        _box(body, (length, width * 0.5, 0.7), (0, 0, 0.15 + 0.35), rgba)
        _box(
            body,
            (0.5, width, height - 0.85),
            (-0.1, 0, 0.85 + 0.5 * (height - 0.85)),
            _RIDER,
        )


BODY_RADIUS = 0.25  # [m] pedestrian capsule radius
BODY_HEIGHT = 1.45  # [m] capsule top above the feet
HEAD_RADIUS = 0.12  # [m]
# Pedestrian clothing and skin colours (RGBA).
CLOTHES = (
    (0.15, 0.2, 0.45, 1.0),
    (0.55, 0.1, 0.1, 1.0),
    (0.2, 0.2, 0.22, 1.0),
    (0.8, 0.75, 0.6, 1.0),
    (0.2, 0.45, 0.25, 1.0),
    (0.85, 0.55, 0.1, 1.0),
    (0.45, 0.3, 0.55, 1.0),
    (0.9, 0.9, 0.9, 1.0),
    (0.35, 0.22, 0.12, 1.0),
    (0.3, 0.55, 0.75, 1.0),
)
SKIN = ((0.96, 0.8, 0.69, 1.0), (0.82, 0.62, 0.48, 1.0), (0.55, 0.38, 0.26, 1.0))


def add_pedestrian_bodies(
    root: mjcf.RootElement, n: int, rng: np.random.Generator
) -> tuple[str, ...]:
    """Add ``n`` pedestrian mocap bodies to a PyMJCF root (before compiling).

    Args:
        root: the world's root.
        n: number of pedestrians (>= 0).
        rng: picks the clothing and skin colours.

    Returns:
        The body names ``("ped_0", ..., f"ped_{n-1}")``; bodies start parked at
        z = ``PARK_Z`` with their origin at the feet.

    Raises:
        ValueError: a negative ``n``.
    """
    if n < 0:
        raise ValueError(f"expected n >= 0 pedestrians: got {n!r}")
    cloth = rng.integers(0, len(CLOTHES), size=n)
    skin = rng.integers(0, len(SKIN), size=n)
    names = []
    common = dict(
        group=semantics.GROUP_DYNAMIC,
        contype=_BITS,
        conaffinity=_BITS,
        user=[_PED],
    )
    for i in range(n):
        body = root.worldbody.add(
            "body", name=f"ped_{i}", mocap="true", pos=[0.0, 0.0, PARK_Z]
        )
        r = BODY_RADIUS
        body.add(
            "geom",
            name=f"ped_{i}_torso",  # named: PyMJCF names unnamed ones quadratically
            type="capsule",
            fromto=[0.0, 0.0, r, 0.0, 0.0, BODY_HEIGHT - r],
            size=[r],
            rgba=CLOTHES[int(cloth[i])],
            **common,
        )
        body.add(
            "geom",
            name=f"ped_{i}_head",
            type="sphere",
            pos=[0.0, 0.0, BODY_HEIGHT + HEAD_RADIUS * 0.9],
            size=[HEAD_RADIUS],
            rgba=SKIN[int(skin[i])],
            **common,
        )
        names.append(f"ped_{i}")
    return tuple(names)


def add_actors(
    root: mjcf.RootElement, road_map: RoadMap, config: TrafficConfig
) -> ActorLayout:
    """Add the NPC vehicle (and pedestrian) mocap bodies to a town's PyMJCF root.

    Vehicle types and colours are drawn from ``config.layout_seed`` (MJCF time).

    Args:
        root: the world's root, before compiling.
        road_map: the town.
        config: traffic settings (counts, layout seed).

    Returns:
        The layout: names, types and sizes, for ``Traffic``.
    """
    n = vehicle_count(road_map, config)
    rng = np.random.default_rng([config.layout_seed, 1])
    w = np.array([t.weight for t in VEHICLE_TYPES])
    types = rng.choice(len(VEHICLE_TYPES), size=n, p=w / w.sum())
    paints = rng.integers(0, len(PAINTS), size=n)
    names, kinds, dims, cols = [], [], [], []
    for i in range(n):
        vt = VEHICLE_TYPES[int(types[i])]
        rgba = PAINTS[int(paints[i])]
        body = root.worldbody.add(
            "body", name=f"npc_{i}", mocap="true", pos=[0.0, 0.0, PARK_Z]
        )
        _vehicle_geoms(body, vt.kind, vt.length, vt.width, vt.height, rgba)
        names.append(f"npc_{i}")
        kinds.append(vt.kind)
        dims.append((vt.length, vt.width, vt.height))
        cols.append(rgba)
    peds: tuple[str, ...] = ()
    n_ped = pedestrian_count(road_map, config)
    if n_ped:
        peds = add_pedestrian_bodies(
            root, n_ped, np.random.default_rng([config.layout_seed, 2])
        )
    return ActorLayout(tuple(names), tuple(kinds), tuple(dims), tuple(cols), peds)
