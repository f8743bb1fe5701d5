"""The events' own moving vehicles, for agents that read the world (the expert).

Most events drive NPCs of the traffic (``world.traffic.vehicles``); an event whose
vehicle must leave its lane (Scenario6's overtaker) moves a mocap car of its own,
which ``world.traffic`` does not list. ``EventVehicles`` finds those bodies (mocap
bodies with a VEHICLE (10) geom that are not traffic NPCs) and gives their state
in the traffic's terms, so a privileged agent can treat them as vehicles::

    ev = EventVehicles(world)
    pos, yaw, speed, length, width, active = ev.update()   # once per step

Frames: world x east, y north, yaw counter-clockwise from +x [rad]. A body parked
below the road (z < ``HIDDEN_BELOW``, waiting for its trigger or done) is inactive.
"""

from __future__ import annotations

import mujoco
import numpy as np

from worlds import semantics

HIDDEN_BELOW = -10.0  # [m] a body this far below the road is out of play
_VEHICLE = int(semantics.SemanticClass.VEHICLE)


class EventVehicles:
    """Event-owned vehicles of a compiled world (see the module docstring).

    Args:
        world: the ``sim.world.World``.

    Attributes:
        names: body names, ``(K,)``.
        length, width: ``(K,)`` footprint sizes [m] (from the geoms' boxes).
    """

    def __init__(self, world) -> None:
        self.world = world
        model = world.model
        tr = world.traffic
        crowd = set(tr.vehicles.names) if tr is not None else set()
        cls = model.geom_user[:, 0] if model.nuser_geom else np.zeros(model.ngeom)
        names, mocap, length, width = [], [], [], []
        for b in range(model.nbody):
            mid = int(model.body_mocapid[b])
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or ""
            if mid < 0 or name in crowd:
                continue
            g0, ng = int(model.body_geomadr[b]), int(model.body_geomnum[b])
            geoms = np.arange(g0, g0 + ng)
            car = geoms[cls[geoms] == _VEHICLE] if ng else geoms
            if not len(car):
                continue
            half = model.geom_size[car, :2] + np.abs(model.geom_pos[car, :2])
            names.append(name)
            mocap.append(mid)
            length.append(2.0 * float(half[:, 0].max()))
            width.append(2.0 * float(half[:, 1].max()))
        self.names = tuple(names)
        self._mocap = np.array(mocap, dtype=np.int64)
        self.length = np.array(length)
        self.width = np.array(width)
        self._prev: tuple[float, np.ndarray] | None = None

    def __len__(self) -> int:
        return len(self.names)

    def update(self):
        """The vehicles' state now (call once per control step).

        Returns:
            ``(pos (K, 3) [m], yaw (K,) [rad], speed (K,) [m/s], length (K,),
            width (K,), active (K,) bool)``; the speed is the displacement since
            the previous call over the time passed (0 on the first call).
        """
        d, t = self.world.data, float(self.world.time)
        pos = d.mocap_pos[self._mocap].copy()
        q = d.mocap_quat[self._mocap]
        yaw = 2.0 * np.arctan2(q[:, 3], q[:, 0])
        active = pos[:, 2] > HIDDEN_BELOW
        speed = np.zeros(len(self))
        if self._prev is not None and t > self._prev[0]:
            step = np.hypot(*(pos[:, :2] - self._prev[1][:, :2]).T)
            speed = step / (t - self._prev[0])
            speed[self._prev[1][:, 2] <= HIDDEN_BELOW] = 0.0  # just appeared
        self._prev = (t, pos)
        speed[~active] = 0.0
        return pos, yaw, speed, self.length, self.width, active
