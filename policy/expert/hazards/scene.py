"""The expert's view of one actors snapshot: its obstacles and its walkers.

Every rule reads the world through this one view of ``World.actors()`` (built
once per control step): NPC vehicles and pedestrians, the scenario events'
actors (mocap cars and walkers, parked cars), the actors and props of authored
scenarios and the other egos, whoever owns them. The expert's own ego is left
out; rows out of play (parked under the town, hidden until a trigger) too.

* obstacles: every other active actor that is not a pedestrian (vehicles,
  cyclists, props, other egos);
* walkers: every active pedestrian-class actor.

Indices are snapshot rows (stable within a world). Rows of NPC vehicles map to
their ``sim.traffic`` index for the rules that need the lane graph (junction
grants, overtaking, lights holding a vehicle).
"""

from __future__ import annotations

import math

import numpy as np

from sim.actors import ActorsState, Owner
from worlds.semantics import SemanticClass

_PEDESTRIAN = int(SemanticClass.PEDESTRIAN)
_TRAFFIC_VEHICLE = "traffic/vehicle/"


class _WorldIndex:
    """Per-world lookups (the snapshot's ids tuple is the same object per world)."""

    def __init__(self, snap: ActorsState, own: int) -> None:
        n = len(snap.ids)
        self.ids = snap.ids
        self.own = own
        self.traffic_k = np.full(n, -1, dtype=np.int64)
        rows = []
        for r, aid in enumerate(snap.ids):
            if aid.startswith(_TRAFFIC_VEHICLE) and snap.owner[r] == Owner.TRAFFIC:
                self.traffic_k[r] = int(aid[len(_TRAFFIC_VEHICLE) :])
                rows.append(r)
        order = np.argsort(self.traffic_k[rows], kind="stable")
        self.vehicle_row = np.asarray(rows, dtype=np.int64)[order]
        self.walker = np.asarray(snap.semantic) == _PEDESTRIAN
        others = np.ones(n, dtype=bool)
        if 0 <= own < n:
            others[own] = False
        self.obstacle = others & ~self.walker
        self.walker &= others
        self.traffic = self.traffic_k >= 0
        # Obstacles count from this far beyond the look-ahead range (their half
        # length; 0 for NPC vehicles, whose centre must be within range).
        self.reach = np.where(self.traffic, 0.0, np.asarray(snap.half_extent)[:, 0])
        self.neg_reach = -self.reach
        self.max_reach = float(self.reach.max()) if n else 0.0


class Scene:
    """One control step's obstacles and walkers (module docstring).

    The rows near the ego (centre within ``radius``, in play) and their offsets
    from it are found once here, over the whole snapshot, for all the rules; a
    rule then tests its own exact conditions on those few rows.

    Attributes:
        snap: the ``ActorsState``.
        own: the expert's ego row (-1: not listed).
        index: the per-world lookups (``obstacle``, ``walker``, ``traffic`` masks,
            ``reach`` (N,) [m]).
        pose: ``(x, y, yaw)`` of the ego the offsets are from [m, m, rad].
        radius: the near rows' centres are closer than this [m].
        near: ``(K,)`` those rows (ascending).
        dx, dy: ``(K,)`` offsets of their centres from the ego [m].
        dist: ``(K,)`` their length [m]; along: ``(K,)`` along the ego heading [m].
        traffic_k: ``(N,)`` NPC vehicle index of each row (-1: not an NPC vehicle).
        is_traffic: ``(N,)`` bool, the row is an NPC vehicle.
    """

    def __init__(
        self, snap: ActorsState, index: _WorldIndex, pose, radius: float
    ) -> None:
        self.snap = snap
        self.own = index.own
        self.index = index
        self.traffic_k = index.traffic_k
        self.is_traffic = index.traffic
        self.active = snap.active
        self.pose, self.radius = pose, radius
        x, y, yaw = pose
        pos = snap.pos
        dx = pos[:, 0] - x
        dy = pos[:, 1] - y
        dist = np.hypot(dx, dy)
        self.near = near = np.flatnonzero((dist < radius) & self.active)
        self.dx, self.dy, self.dist = dx[near], dy[near], dist[near]
        self.along = self.dx * math.cos(yaw) + self.dy * math.sin(yaw)
        self._obstacles = self._walkers = None

    def at(self, pose, radius: float) -> Scene:
        """This scene, or one from ``pose`` reaching ``radius`` where this does not."""
        if pose == self.pose and radius <= self.radius:
            return self
        return Scene(self.snap, self.index, pose, max(radius, self.radius))

    @property
    def obstacles(self) -> np.ndarray:
        """``(K,)`` rows of every active non-pedestrian actor (ascending)."""
        if self._obstacles is None:
            self._obstacles = np.flatnonzero(self.index.obstacle & self.active)
        return self._obstacles

    @property
    def walkers(self) -> np.ndarray:
        """``(M,)`` rows of every active pedestrian (ascending)."""
        if self._walkers is None:
            self._walkers = np.flatnonzero(self.index.walker & self.active)
        return self._walkers

    def vehicle_row(self, k: int) -> int:
        """Row of NPC vehicle ``k``."""
        return int(self.index.vehicle_row[k])

    def speed(self, row: int, traffic=None) -> float:
        """Speed of a row [m/s] (an NPC vehicle's own speed where it is one)."""
        k = int(self.traffic_k[row])
        if k >= 0 and traffic is not None:
            return float(traffic.vehicles.speed[k])
        v = self.snap.vel[row]
        return math.hypot(float(v[0]), float(v[1]))

    def actor_id(self, row: int) -> str:
        """Stable id of a row ("" for -1)."""
        return self.snap.ids[row] if row >= 0 else ""


class SceneReader:
    """Builds the ``Scene`` of each step, caching the per-world lookups."""

    def __init__(self) -> None:
        self._index: _WorldIndex | None = None

    def read(self, world, pose, radius: float) -> Scene:
        """The scene of ``world`` now (its ``actors()`` snapshot).

        Args:
            world: the ``sim.world.World``.
            pose: ``(x, y, yaw)`` of the expert's ego [m, m, rad].
            radius: the farthest the rules look (``walkers.walker_reach``) [m];
                the obstacles' half lengths are added.
        """
        snap = world.actors()
        idx = self._index
        if idx is None or idx.ids is not snap.ids:
            own = -1
            egos = getattr(world, "egos", [world.ego])
            k = next((i for i, e in enumerate(egos) if e is world.ego), 0)
            if f"ego/{k}" in snap.ids:
                own = snap.ids.index(f"ego/{k}")
            idx = self._index = _WorldIndex(snap, own)
        return Scene(snap, idx, pose, radius + idx.max_reach + 1.0)


def box_distance(
    points: np.ndarray, pos: np.ndarray, yaw: np.ndarray, half: np.ndarray
) -> np.ndarray:
    """Distance from each point to each oriented box (0 inside).

    Args:
        points: ``(W, 2)`` [m].
        pos: ``(C, 2+)`` box centres [m].
        yaw: ``(C,)`` box headings [rad].
        half: ``(C, 2)`` half length, half width [m].

    Returns:
        ``(C, W)`` [m].
    """
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    dx = points[None, :, 0] - pos[:, 0:1]
    dy = points[None, :, 1] - pos[:, 1:2]
    lx = np.abs(dx * c + dy * s) - half[:, 0:1]
    ly = np.abs(-dx * s + dy * c) - half[:, 1:2]
    return np.hypot(np.maximum(lx, 0.0), np.maximum(ly, 0.0))
