"""Windows: dark quads 4 cm proud of a box building's facades.

Cheap facade detail for merged meshes: every window is one quad (2 triangles) of
class BUILDING in one glass colour, so a tile's windows cost one draw call.
Ordinary buildings get a shop-front band on the ground floor and punched windows
on a 3 m bay grid above; towers get a glass band per 3.6 m floor.
"""

from __future__ import annotations

import math

import numpy as np

GLASS = (0.2, 0.24, 0.3, 1.0)
PROUD = 0.04  # [m] in front of the wall
FLOOR = 3.2  # [m] storey height of ordinary buildings
TOWER_FLOOR = 3.6  # [m]
BAY = 3.0  # [m]


def _grid(width: float, height: float, tower: bool, house: bool = False) -> np.ndarray:
    """``(Q, 4)`` windows as (t0, t1, z0, z1) [m] on a facade of that size."""
    rows = []
    if house:
        nb = int((width - 1.0) // BAY)
        z = np.arange(0.9, height - 1.9, FLOOR)
        if nb > 0 and len(z):
            bw = (width - 1.0) / nb
            t = 0.5 + bw * (np.arange(nb) + 0.5)
            tt, zz = np.meshgrid(t, z)
            tt, zz = tt.ravel(), zz.ravel()
            rows.append(np.stack([tt - 0.55, tt + 0.55, zz, zz + 1.3], 1))
    elif tower:
        z = np.arange(0.9, height - 2.4, TOWER_FLOOR)
        if width > 2.0:
            rows = [
                np.stack(
                    [np.full_like(z, 0.5), np.full_like(z, width - 0.5), z, z + 2.0], 1
                )
            ]
    else:
        if width >= 6.0:
            rows.append(np.array([[0.8, width - 0.8, 0.6, 3.0]]))
        nb = int((width - 1.0) // BAY)
        z = np.arange(4.0 + 0.9, height - 1.9, FLOOR)
        if nb > 0 and len(z):
            bw = (width - 1.0) / nb
            t = 0.5 + bw * (np.arange(nb) + 0.5)
            tt, zz = np.meshgrid(t, z)
            tt, zz = tt.ravel(), zz.ravel()
            rows.append(np.stack([tt - 0.65, tt + 0.65, zz, zz + 1.5], 1))
    return np.concatenate(rows) if rows else np.zeros((0, 4))


def facade_windows(
    center: np.ndarray,
    yaw: float,
    half_w: float,
    half_d: float,
    height: float,
    faces: tuple[int, ...] = (0,),
    tower: bool = False,
    house: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """Window quads of a box building standing on the ground.

    Args:
        center: ``(2,)`` footprint centre [m].
        yaw: heading of the box's local +x [rad].
        half_w: half size along local x [m].
        half_d: half size along local y [m].
        height: [m].
        faces: which walls: 0 local -y (the street front), 1 +y, 2 +x, 3 -x.
        tower: glass bands per floor instead of punched windows.
        house: punched windows from the ground floor up (no shop front).

    Returns:
        ``(V, 3)`` vertices and ``(F, 3)`` int32 faces, counter-clockwise seen
        from outside.
    """
    x = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    y = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
    c = np.array([center[0], center[1], 0.0])
    # (outward normal, along direction, half extent along the normal, face width)
    spec = {
        0: (-y, x, half_d, 2 * half_w),
        1: (y, -x, half_d, 2 * half_w),
        2: (x, y, half_w, 2 * half_d),
        3: (-x, -y, half_w, 2 * half_d),
    }
    vs, fs, n = [], [], 0
    up = np.array([0.0, 0.0, 1.0])
    for k in faces:
        o, t, ext, width = spec[k]
        q = _grid(width, height, tower, house)
        if not len(q):
            continue
        origin = c + o * (ext + PROUD) - t * (width / 2)
        corners = np.stack(
            [q[:, [0, 2]], q[:, [1, 2]], q[:, [1, 3]], q[:, [0, 3]]], 1
        )  # (Q, 4, 2): (along, up)
        v = origin + corners[..., :1] * t + corners[..., 1:] * up
        vs.append(v.reshape(-1, 3))
        b = n + 4 * np.arange(len(q))
        fs.append(
            np.concatenate(
                [np.stack([b, b + 1, b + 2], 1), np.stack([b, b + 2, b + 3], 1)]
            )
        )
        n += 4 * len(q)
    if not vs:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int32)
    return np.concatenate(vs), np.concatenate(fs).astype(np.int32)


def house_windows(prims: list, house_height: float = 9.0) -> list:
    """Window mesh parts for the street fronts (local -y) of box buildings.

    Buildings up to ``house_height`` [m] get house windows from the ground floor
    up; taller ones a shop front and punched windows above.
    """
    from worlds.scenery import MeshPart
    from worlds.semantics import SemanticClass as C

    parts = []
    for p in prims:
        if p.kind != "box" or p.cls != C.BUILDING or not p.visual:
            continue
        yaw = 2.0 * math.atan2(p.quat[3], p.quat[0])
        h = 2 * p.size[2]
        parts.append(
            facade_windows(
                p.pos[:2], yaw, p.size[0], p.size[1], h, (0,), house=h <= house_height
            )
        )
    vs, fs, n = [], [], 0
    for v, f in parts:
        if len(f):
            vs.append(v)
            fs.append(f + n)
            n += len(v)
    if not vs:
        return []
    return [MeshPart(np.concatenate(vs), np.concatenate(fs), int(C.BUILDING), GLASS)]
