"""MJCF props of events: a car (static, or mocap) and a walker (mocap).

Geoms carry their semantic class in ``user`` (VEHICLE 10, PEDESTRIAN 4), are in
geom group 0 (rendered, LiDAR-visible) and collide with the ego
(``contype = conaffinity = OBSTACLE_BIT``); every element is named.
"""

from __future__ import annotations

import math

import numpy as np

from worlds import semantics

CAR_SIZE = (4.5, 1.9, 1.5)  # length, width, height [m]
WALKER_RADIUS = 0.25  # [m]
WALKER_HEIGHT = 1.45  # [m] capsule top above the feet
_BITS = semantics.OBSTACLE_BIT


def _common(cls: int) -> dict:
    return dict(
        group=semantics.GROUP_DYNAMIC, contype=_BITS, conaffinity=_BITS, user=[cls]
    )


def quat_yaw(yaw: float) -> list[float]:
    """MuJoCo quaternion (w, x, y, z) of a heading ``yaw`` [rad] about +z."""
    return [math.cos(0.5 * yaw), 0.0, 0.0, math.sin(0.5 * yaw)]


def add_parked_car(
    root,
    name: str,
    xyz: np.ndarray,
    yaw: float,
    rgba=(0.55, 0.08, 0.08, 1.0),
    mocap: bool = False,
) -> None:
    """A car: lower body, glass band and roof boxes (as the NPC cars).

    Args:
        root: PyMJCF root.
        name: body name (geoms are ``{name}_g{k}``).
        xyz: ``(3,)`` centre of the footprint at road level [m].
        yaw: heading [rad].
        rgba: paint colour.
        mocap: a mocap body an event moves (default: static).
    """
    length, width, height = CAR_SIZE
    extra = {"mocap": "true"} if mocap else {}
    body = root.worldbody.add(
        "body", name=name, pos=[float(v) for v in xyz], quat=quat_yaw(yaw), **extra
    )
    lower = 0.55 * height
    cab_l, cab_x = 0.55 * length, -0.05 * length
    glass_h = 0.6 * (height - lower)
    roof_h = height - lower - glass_h
    boxes = (
        ((length, width, lower - 0.25), (0.0, 0.0, 0.25 + 0.5 * (lower - 0.25)), rgba),
        (
            (cab_l, width - 0.1, glass_h),
            (cab_x, 0.0, lower + 0.5 * glass_h),
            (0.08, 0.1, 0.13, 1.0),
        ),
        ((cab_l, width - 0.1, roof_h), (cab_x, 0.0, height - 0.5 * roof_h), rgba),
    )
    for k, (size, pos, colour) in enumerate(boxes):
        body.add(
            "geom",
            name=f"{name}_g{k}",
            type="box",
            size=[0.5 * v for v in size],
            pos=list(pos),
            rgba=list(colour),
            **_common(int(semantics.SemanticClass.VEHICLE)),
        )


def add_walker(root, name: str, xyz: np.ndarray, yaw: float) -> None:
    """A mocap pedestrian (capsule torso, sphere head), origin at the feet.

    Args:
        root: PyMJCF root.
        name: body name (geoms ``{name}_body``, ``{name}_head``).
        xyz: ``(3,)`` initial feet position [m].
        yaw: initial heading [rad].
    """
    body = root.worldbody.add(
        "body",
        name=name,
        mocap="true",
        pos=[float(v) for v in xyz],
        quat=quat_yaw(yaw),
    )
    r = WALKER_RADIUS
    ped = _common(int(semantics.SemanticClass.PEDESTRIAN))
    body.add(
        "geom",
        name=f"{name}_body",
        type="capsule",
        fromto=[0.0, 0.0, r, 0.0, 0.0, WALKER_HEIGHT - r],
        size=[r],
        rgba=[0.85, 0.55, 0.1, 1.0],
        **ped,
    )
    body.add(
        "geom",
        name=f"{name}_head",
        type="sphere",
        pos=[0.0, 0.0, WALKER_HEIGHT + 0.11],
        size=[0.12],
        rgba=[0.82, 0.62, 0.48, 1.0],
        **ped,
    )
