"""Tiny inline worlds for the sensor tests (PyMJCF), independent of sim.car.

The "vehicle" is a body ``ego/chassis`` with a freejoint at the origin facing +x and a
collision box (group 3, class VEHICLE) that LiDAR must exclude; sensors mount on it.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from dm_control import mjcf

from sim.sensors import mount_sensors
from worlds.semantics import SemanticClass as C

WALL_X = 11.3  # [m] world x of the wall's front face: 10 m ahead of a camera at x=1.3


def build(
    specs,
    wall: bool = True,
    wall_x: float = WALL_X,
    sphere: tuple[float, float, float] | None = None,
    skybox: bool = True,
    far_boxes: int = 0,
):
    """Compile a world with the ego and the given sensor specs.

    Returns:
        ``(model, data, chassis_body_id)``.
    """
    arena = mjcf.RootElement(model="world")
    arena.size.nuser_geom = 1
    arena.statistic.extent = 100
    arena.statistic.center = [0, 0, 0]
    vis = arena.visual
    getattr(vis, "global").offwidth = 400
    getattr(vis, "global").offheight = 300
    vis.quality.offsamples = 0
    vis.quality.numslices = 8
    vis.quality.numstacks = 3
    vis.map.znear = 0.001
    vis.map.zfar = 3
    if skybox:
        arena.asset.add(
            "texture", type="skybox", builtin="gradient", rgb1=[0.4, 0.6, 0.8],
            rgb2=[0, 0, 0], width=32, height=32,
        )  # fmt: skip
    wb = arena.worldbody
    wb.add("light", pos=[0, 0, 50], dir=[0, 0, -1], directional=True)
    wb.add(
        "geom", name="ground", type="plane", size=[200, 200, 50], group=0,
        user=[C.GROUND], rgba=[0.3, 0.5, 0.3, 1],
    )  # fmt: skip
    if wall:
        # A visual box (group 1) and its collision twin (group 3), as the towns do.
        size = [0.2, 3.0, 4.0]
        pos = [wall_x + 0.2, 0.0, 4.0]
        wb.add(
            "geom", name="wall_vis", type="box", size=size, pos=pos, group=1,
            contype=0, conaffinity=0, user=[C.BUILDING], rgba=[0.6, 0.6, 0.6, 1],
        )  # fmt: skip
        wb.add(
            "geom", name="wall_col", type="box", size=size, pos=pos, group=3,
            user=[C.BUILDING],
        )  # fmt: skip
    if sphere is not None:
        wb.add(
            "geom", name="ball", type="sphere", size=[0.15], pos=list(sphere), group=0,
            contype=0, conaffinity=0, user=[C.STATIC], rgba=[1, 0, 0, 1],
        )  # fmt: skip
    for i in range(far_boxes):  # a row of static boxes to be distance-culled
        wb.add(
            "geom", name=f"far_{i}", type="box", size=[1, 1, 1],
            pos=[-20.0 - 10.0 * i, 8.0, 1.0], group=1, contype=0, conaffinity=0,
            user=[C.BUILDING],
        )  # fmt: skip

    car = mjcf.RootElement(model="ego")
    car.size.nuser_geom = 1
    chassis = car.worldbody.add("body", name="chassis")
    chassis.add(
        "geom", name="body_col", type="box", size=[2.2, 0.9, 0.7], pos=[0, 0, 1.0],
        group=3, mass=1500, user=[C.VEHICLE], contype=0, conaffinity=0,
    )  # fmt: skip
    mount_sensors(chassis, specs)
    arena.attach(car).add("freejoint")  # on the attachment frame, as add_free_entity
    model = mujoco.MjModel.from_xml_string(arena.to_xml_string(), arena.get_assets())
    model.opt.gravity[:] = 0  # the ego floats: poses are set by hand
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "ego/chassis")
    return model, data, bid


def set_pose(model, data, xyz=(0.0, 0.0, 0.0), yaw: float = 0.0, vel=(0, 0, 0)) -> None:
    """Place the ego at ``xyz`` with heading ``yaw`` [rad], then ``mj_forward``."""
    data.qpos[0:3] = xyz
    data.qpos[3:7] = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
    data.qvel[:] = 0.0
    data.qvel[0:3] = vel
    mujoco.mj_forward(model, data)


def project(K: np.ndarray, p_cam: np.ndarray) -> np.ndarray:
    """Image point (u, v) of a camera-frame point (X right, Y down, Z forward)."""
    x = K @ p_cam
    return x[:2] / x[2]
