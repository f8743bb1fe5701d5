"""A tiny flat world (a ground plane and optional boxes) for tests and benchmarks."""

from __future__ import annotations

from collections.abc import Sequence

from dm_control import mjcf

from sim.config import SimConfig
from worlds import semantics

_GROUND = int(semantics.SemanticClass.GROUND)
_BUILDING = int(semantics.SemanticClass.BUILDING)
# Classes of actors (mocap NPCs and pedestrians): group 0, drawn and seen by LiDAR.
_ACTOR_CLASSES = (
    int(semantics.SemanticClass.VEHICLE),
    int(semantics.SemanticClass.PEDESTRIAN),
)


def flat_world(
    size: float = 200.0,
    walls: Sequence[tuple] = (),
    *,
    timestep: float = SimConfig().physics_dt,
) -> mjcf.RootElement:
    """Build a flat world: a ground plane and optional static boxes.

    Visual settings are those of the towns (statistic extent 100, so znear 0.1 m and
    zfar 300 m; offscreen 800x600).

    Args:
        size: side of the square ground plane [m].
        walls: boxes, each ``(x, y, z, half_x, half_y, half_z)`` [m] (centre and
            half-sizes) with an optional 7th item, the semantic class (default 1,
            BUILDING). Vehicle and pedestrian boxes (stand-ins for NPCs) go in group 0,
            all other classes in group 3 (static collision); all have OBSTACLE_BIT.
        timestep: MuJoCo timestep [s].

    Returns:
        The world's ``mjcf.RootElement`` (model ``"flat_world"``); attach cars to it.

    Raises:
        ValueError: a wall tuple without 6 or 7 items.
    """
    root = mjcf.RootElement(model="flat_world")
    root.size.nuser_geom = 1
    root.option.timestep = timestep
    root.option.integrator = "implicitfast"
    root.statistic.center = [0, 0, 0]
    root.statistic.extent = 100
    vis = root.visual
    getattr(vis, "global").offwidth = 800
    getattr(vis, "global").offheight = 600
    vis.quality.set_attributes(offsamples=0, numslices=8, numstacks=3, shadowsize=1024)
    vis.map.set_attributes(znear=0.001, zfar=3, fogstart=0.3, fogend=1.2)
    vis.headlight.set_attributes(
        ambient=[0.35] * 3, diffuse=[0.4] * 3, specular=[0.1] * 3
    )
    half = 0.5 * size
    root.worldbody.add(
        "geom",
        name="ground",
        type="plane",
        size=[half, half, 50],
        rgba=[0.35, 0.35, 0.35, 1],
        user=[_GROUND],
        group=semantics.GROUP_DYNAMIC,
        contype=semantics.GROUND_BIT,
        conaffinity=semantics.GROUND_BIT,
    )
    for i, wall in enumerate(walls):
        if len(wall) not in (6, 7):
            raise ValueError(
                f"expected a wall (x, y, z, half_x, half_y, half_z[, class]): got "
                f"{wall!r}; to fix, give the box centre and half-sizes in metres"
            )
        cls = int(wall[6]) if len(wall) == 7 else _BUILDING
        group = (
            semantics.GROUP_DYNAMIC
            if cls in _ACTOR_CLASSES
            else semantics.GROUP_STATIC_COLLISION
        )
        root.worldbody.add(
            "geom",
            name=f"wall_{i}",
            type="box",
            pos=list(wall[:3]),
            size=list(wall[3:6]),
            user=[cls],
            group=group,
            contype=semantics.OBSTACLE_BIT,
            conaffinity=semantics.OBSTACLE_BIT,
            rgba=[*(semantics.PALETTE[cls] / 255.0), 1.0],
        )
    return root
