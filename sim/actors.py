"""One read-only snapshot of everything in a town that an agent must not hit.

``World.actors()`` returns an ``ActorsState``: one row per actor — the egos, the
NPC vehicles and pedestrians of ``sim.traffic``, the scenario events' own bodies
(mocap cars and walkers, parked cars) and the actors and props of authored MJCF
scenarios — with its stable id, CARLA semantic class, owner, footprint (an oriented
box in the ground plane covering the actor's collision geoms), velocity, and the
traffic-light states. It is built at most once per control step; every array is
read-only.

Rows never change order within a world: row ``i`` is the same actor in every
snapshot of that world (``ids`` is the same tuple object), so a consumer may keep
row indices. Actors out of play (NPCs parked under the town, an event's walker
hidden until its trigger) stay listed with ``active == False``.

Actors are found in the compiled model (``sim.actor_table``), so nothing imports
``scenarios``:

- egos and traffic from the ``World``;
- every other body in the world body with collision geoms (the town's own static
  geometry lives in the world body itself and is not listed): a mocap body is a
  moving actor, any other body a static prop;
- an authored scenario's static fragment (a body named ``"<scenario>/"``) gives one
  prop per top-level collision geom and per top-level child body;
- ids and owners come from a declaration made at MJCF time (``declare``), else
  from the names the event props (``ev<k>_<event>_<role>``) and the authored
  loader (``<scenario>_<actor>`` with a fragment ``"<scenario>_<actor>/"``) use.

Frames: world x east, y north, z up; yaw counter-clockwise from +x [rad].
"""

from __future__ import annotations

import dataclasses
import enum
import json

import numpy as np

HIDDEN_BELOW = -10.0  # [m] an actor whose origin is this far down is out of play
TEXT_PREFIX = "mjtown_actor:"  # <custom><text name=...> of a declared actor


class Owner(enum.IntEnum):
    """Who moves (or placed) an actor."""

    EGO = 0
    TRAFFIC = 1
    EVENT = 2
    AUTHORED = 3


@dataclasses.dataclass(frozen=True)
class Signals:
    """Traffic-light states at the snapshot (empty arrays in a town without traffic).

    Attributes:
        light_ids: ``(L,)`` int64 ids of ``road_map.traffic_lights``.
        state: ``(L,)`` int8 ``sim.traffic.signals.LightState`` (0 red, 1 yellow,
            2 green) per light.
        lane_state: ``(n_lanes,)`` int8 state of the light controlling each lane
            (green where no light does; empty without traffic).
        walk_open: ``(J,)`` bool per junction: pedestrians may cross.
    """

    light_ids: np.ndarray
    state: np.ndarray
    lane_state: np.ndarray
    walk_open: np.ndarray


@dataclasses.dataclass(frozen=True)
class ActorsState:
    """Every actor of a world at one control step (numpy arrays, read-only).

    Attributes:
        ids: ``N`` stable ids, e.g. ``"ego/0"``, ``"traffic/vehicle/12"``,
            ``"traffic/walker/3"``, ``"event/Scenario3/walker"``,
            ``"authored/<scenario>/<name>"``.
        semantic: ``(N,)`` int16 CARLA semantic class (4 pedestrian, 10 vehicle, ...).
        owner: ``(N,)`` int8 ``Owner``.
        pos: ``(N, 3)`` float64 [m] footprint centre in the world frame; z is the
            actor's origin height (road level for vehicles and walkers) or, for a
            static prop, the bottom of its collision geoms.
        yaw: ``(N,)`` float64 [rad] heading of the footprint box.
        vel: ``(N, 3)`` float64 [m/s] world-frame velocity.
        speed: ``(N,)`` float64 [m/s] signed speed along ``yaw`` (an NPC's lane
            speed, an ego's forward speed; a walker's ``|vel|``).
        half_extent: ``(N, 2)`` float64 [m] half length (along yaw), half width.
        moving: ``(N,)`` bool: can move (a vehicle stopped at a light is moving).
        active: ``(N,)`` bool: in play (False: parked below the town or hidden).
        row: ``(N,)`` int64 row of each actor in the world's full snapshot.
        signals: the traffic-light states.
        time: simulation time of the snapshot [s].

    ``sim.actor_table`` builds it without the dataclass ``__init__`` (about 20 us
    less per step) and fills the traffic vehicles' ``vel`` (their ``speed`` along
    ``yaw``) on its first read; the values are the same either way.
    """

    ids: tuple[str, ...]
    semantic: np.ndarray
    owner: np.ndarray
    pos: np.ndarray
    yaw: np.ndarray
    vel: np.ndarray
    speed: np.ndarray
    half_extent: np.ndarray
    moving: np.ndarray
    active: np.ndarray
    row: np.ndarray
    signals: Signals
    time: float

    @classmethod
    def _make(cls, vel_rows: slice | None = None, **fields) -> ActorsState:
        """An instance from ``fields`` without ``__init__``.

        Args:
            vel_rows: the rows of ``fields["vel"]`` still to fill from ``speed``
                and ``yaw`` (on the first read of ``vel``).
            **fields: every field.
        """
        obj = object.__new__(cls)
        if vel_rows is not None and vel_rows.stop > vel_rows.start:
            fields["_vel_fill"] = (fields.pop("vel"), vel_rows)
        obj.__dict__.update(fields)
        return obj

    def __getattr__(self, name: str):
        """Fill ``vel`` on its first read (called only for missing attributes)."""
        d = self.__dict__
        if name != "vel" or "_vel_fill" not in d:
            raise AttributeError(name)
        vel, r = d.pop("_vel_fill")
        y, sp = self.yaw[r], self.speed[r]
        vel[r, 0] = sp * np.cos(y)
        vel[r, 1] = sp * np.sin(y)
        d["vel"] = _frozen(vel)
        return vel

    def __len__(self) -> int:
        return len(self.ids)

    def where(self, mask) -> ActorsState:
        """The subset of rows selected by a ``(N,)`` bool mask or an index array."""
        idx = np.asarray(mask)
        if idx.dtype == bool:
            idx = np.flatnonzero(idx)
        arrays = {
            f: _frozen(getattr(self, f)[idx])
            for f in (
                "semantic",
                "owner",
                "pos",
                "yaw",
                "vel",
                "speed",
                "half_extent",
                "moving",
                "active",
                "row",
            )
        }
        ids = tuple(self.ids[int(i)] for i in idx)
        return ActorsState._make(
            ids=ids, signals=self.signals, time=self.time, **arrays
        )

    def index(self, actor_id: str) -> int:
        """Row of ``actor_id`` in this snapshot.

        Raises:
            KeyError: no such actor.
        """
        try:
            return self.ids.index(actor_id)
        except ValueError:
            raise KeyError(f"no actor {actor_id!r} in the snapshot") from None

    def corners(self) -> np.ndarray:
        """Footprint corners in the world frame.

        Returns:
            ``(N, 4, 2)`` [m]: front-left, front-right, rear-right, rear-left.
        """
        c, s = np.cos(self.yaw), np.sin(self.yaw)
        hl, hw = self.half_extent[:, 0], self.half_extent[:, 1]
        sx = np.array([1.0, 1.0, -1.0, -1.0])
        sy = np.array([1.0, -1.0, -1.0, 1.0])
        lx = hl[:, None] * sx  # (N, 4)
        ly = hw[:, None] * sy
        x = self.pos[:, 0:1] + c[:, None] * lx - s[:, None] * ly
        y = self.pos[:, 1:2] + s[:, None] * lx + c[:, None] * ly
        return np.stack([x, y], axis=-1)


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


def declare(root, body: str, actor_id: str, owner: Owner | int) -> None:
    """Name an actor in a PyMJCF model before it compiles (for ``World.actors``).

    Args:
        root: the world's ``mjcf.RootElement``.
        body: name of the actor's body in the world body (a mocap body for a
            moving actor; for an authored static fragment, the name of its
            attachment frame, and the id is then a prefix of its props' ids).
        actor_id: the stable id, e.g. ``"event/Scenario3/walker"``.
        owner: ``Owner.EVENT`` or ``Owner.AUTHORED`` (or another ``Owner``).
    """
    data = json.dumps({"id": str(actor_id), "owner": int(owner)})
    root.custom.add("text", name=f"{TEXT_PREFIX}{body}", data=data)
