"""The events' own moving vehicles, for agents that read the world (the expert).

Most events drive NPCs of the traffic (``world.traffic.vehicles``); an event whose
vehicle must leave its lane (Scenario6's overtaker) moves a mocap car of its own,
which ``world.traffic`` does not list. ``EventVehicles`` picks those from the
world's actor snapshot (``World.actors()``: rows owned by an event, of class
VEHICLE (10), that move) and gives their state in the traffic's terms, so a
privileged agent can treat them as vehicles::

    ev = EventVehicles(world)
    pos, yaw, speed, length, width, active = ev.update()   # once per step

Frames: world x east, y north, yaw counter-clockwise from +x [rad]. A body parked
below the road (waiting for its trigger or done) is inactive.
"""

from __future__ import annotations

import numpy as np

from sim.actors import Owner
from worlds import semantics

_VEHICLE = int(semantics.SemanticClass.VEHICLE)


class EventVehicles:
    """Event-owned vehicles of a compiled world (see the module docstring).

    Args:
        world: the ``sim.world.World``.

    Attributes:
        ids: ``(K,)`` their ids in the actor snapshot (``"event/<event>/<role>"``).
        names: ``(K,)`` their mocap body names (the events' own handles).
        rows: ``(K,)`` int64 their rows in the snapshot.
        length, width: ``(K,)`` footprint sizes [m] (the snapshot's footprint).
    """

    def __init__(self, world) -> None:
        self.world = world
        tab = world.actor_table
        m0 = tab.n_egos + tab.n_vehicles + tab.n_walkers
        rows = np.arange(m0, m0 + tab.n_mocap, dtype=np.int64)  # mocap actors
        keep = (tab.owner[rows] == Owner.EVENT) & (tab.semantic[rows] == _VEHICLE)
        self.rows = rows[keep]
        model = world.model
        body_of_mocap = np.full(model.nmocap, -1, dtype=np.int64)
        mb = np.flatnonzero(model.body_mocapid >= 0)
        body_of_mocap[model.body_mocapid[mb]] = mb
        mocap = tab.mocap_rows[self.rows - m0]
        self.ids = tuple(tab.ids[int(r)] for r in self.rows)
        self.names = tuple(model.body(int(body_of_mocap[m])).name for m in mocap)
        self.length = 2.0 * tab.half_extent[self.rows, 0]
        self.width = 2.0 * tab.half_extent[self.rows, 1]

    def __len__(self) -> int:
        return len(self.names)

    def update(self):
        """The vehicles' state now (call once per control step).

        Returns:
            ``(pos (K, 3) [m], yaw (K,) [rad], speed (K,) [m/s], length (K,),
            width (K,), active (K,) bool)``: the snapshot's footprint centre,
            heading and ``|vel|`` (0 on the step a car comes out of hiding).
        """
        s = self.world.actors()
        r = self.rows
        active = s.active[r].copy()
        speed = np.hypot(s.vel[r, 0], s.vel[r, 1])
        speed[~active] = 0.0
        return s.pos[r].copy(), s.yaw[r].copy(), speed, self.length, self.width, active
