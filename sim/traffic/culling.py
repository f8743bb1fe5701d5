"""Collision culling: actors far from every ego leave MuJoCo's collision broadphase.

Mocap actors only ever touch an ego (never the static world or each other), so an
NPC vehicle or pedestrian farther than ``CULL_RADIUS`` from every ego cannot make a
contact during the next control step; its geoms (and its body) get
``contype = conaffinity = 0`` until it comes back within the radius. MuJoCo skips
such bodies in the broadphase: with Town05's ~160 actors this takes the collision
stage from ~0.11 to ~0.04 ms per control step (5 substeps). The contacts and hence
the physics are exactly those without culling.

The radius covers the largest centre-to-centre distance at which an ego and an
actor can touch (truck half-diagonal 4.2 m + ego 2.9 m) plus what both can travel
in the control steps between updates (``Traffic`` updates on vehicle and
pedestrian steps: at most 3 control steps, 0.15 s, 7.5 m at a 50 m/s closing
speed), with a margin of 5 m.
"""

from __future__ import annotations

import mujoco
import numpy as np

CULL_RADIUS = 20.0  # [m], horizontal centre-to-centre distance to the nearest ego


class CollisionCull:
    """Clears and restores the collision bits of mocap actors by ego distance.

    Args:
        model: the compiled world (its ``geom_contype``/``conaffinity`` and
            ``body_contype``/``conaffinity`` are edited in place).
        body_ids: ``(A,)`` body ids of the mocap actors to manage.
        radius: actors within this horizontal distance of an ego collide [m].
    """

    def __init__(
        self, model: mujoco.MjModel, body_ids: np.ndarray, radius: float = CULL_RADIUS
    ) -> None:
        b = np.asarray(body_ids, dtype=np.int64).reshape(-1)
        self.model = model
        self.radius2 = float(radius) ** 2
        self.bodies = b
        self.mocap = model.body_mocapid[b] if len(b) else np.zeros(0, np.int64)
        m0 = int(self.mocap[0]) if len(b) else 0
        consecutive = np.array_equal(self.mocap, np.arange(m0, m0 + len(b)))
        self._rows = slice(m0, m0 + len(b)) if consecutive else self.mocap
        num = model.body_geomnum[b]
        adr = model.body_geomadr[b]
        self.owner = np.repeat(np.arange(len(b)), num)
        starts = np.repeat(adr - np.cumsum(num) + num, num)
        self.geoms = (starts + np.arange(len(self.owner))).astype(np.int64)
        self.geom_bits = (
            model.geom_contype[self.geoms].copy(),
            model.geom_conaffinity[self.geoms].copy(),
        )
        self.body_bits = (
            model.body_contype[b].copy(),
            model.body_conaffinity[b].copy(),
        )
        self.on = np.ones(len(b), dtype=bool)

    def enable(self, k: int) -> None:
        """Give actor ``k`` (index into ``body_ids``) its collision bits back now.

        For actors moved between steps (``place``): always safe, the next
        ``update`` culls it again if it is far.
        """
        near = self.on.copy()
        near[int(k)] = True
        self._set(near)

    def restore(self) -> None:
        """Give every managed actor its collision bits back."""
        self._set(np.ones(len(self.bodies), dtype=bool))

    def update(self, mocap_pos: np.ndarray, egos) -> None:
        """Cull actors farther than the radius from every ego (all on if none).

        Args:
            mocap_pos: ``data.mocap_pos`` as written for the coming physics step.
            egos: ``VehicleState`` of every ego (``position (3,)``).
        """
        if not len(self.bodies):
            return
        if not egos:
            near = np.ones(len(self.bodies), dtype=bool)
        else:
            rows = mocap_pos[self._rows]
            x, y = rows[:, 0], rows[:, 1]
            near = None
            for e in egos:
                p = e.position
                dx, dy = x - float(p[0]), y - float(p[1])
                dx *= dx
                dy *= dy
                dx += dy
                hit = dx < self.radius2
                near = hit if near is None else near | hit
        self._set(near)

    def _set(self, near: np.ndarray) -> None:
        changed = near != self.on
        if not changed.any():
            return
        m = self.model
        k = np.flatnonzero(changed)
        keep = near[k]
        b = self.bodies[k]
        m.body_contype[b] = np.where(keep, self.body_bits[0][k], 0)
        m.body_conaffinity[b] = np.where(keep, self.body_bits[1][k], 0)
        gm = changed[self.owner]
        g = self.geoms[gm]
        gkeep = near[self.owner[gm]]
        m.geom_contype[g] = np.where(gkeep, self.geom_bits[0][gm], 0)
        m.geom_conaffinity[g] = np.where(gkeep, self.geom_bits[1][gm], 0)
        self.on = near.copy()
