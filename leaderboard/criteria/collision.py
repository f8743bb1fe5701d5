"""CollisionTest (scenario_runner 0.9.10) over the log's contact table.

The other object's semantic class decides the type: pedestrian -> COLLISION_PEDESTRIAN,
vehicle -> COLLISION_VEHICLE, any other non-drivable class -> COLLISION_STATIC.
Drivable surfaces (road, road line, sidewalk, ground, bridge deck, terrain, rail
track) are no collision: CARLA ignores sidewalk contacts, and ``CarHandle.contacts``
already drops wheel-on-surface contacts.

Debouncing, per step (remembered points are the ego's position at each counted
collision; distances in 2D):

1. remembered points farther than 5 m from the ego are forgotten;
2. the last actor id is forgotten 5 s after its collision;
3. a contact with the last actor id is ignored;
4. a contact while the ego is within 3 m of a remembered point is ignored.

As CARLA's static world (actor id 0), ``"static:*"`` actors never become the last id,
so static contacts are debounced by distance only. Each event's data names the
other party by its id in the world's actor snapshot (``"other"``, the log's
``contact_other``: e.g. ``"authored/broken_truck/truck"``), beside CARLA's ``id``.
"""

from __future__ import annotations

import numpy as np

from leaderboard.criteria.base import Infraction, InfractionType, collision_message
from worlds.semantics import SemanticClass as C

MIN_AREA_OF_COLLISION = 3.0  # [m] closer than this to a counted one: ignored
MAX_AREA_OF_COLLISION = 5.0  # [m] farther than this: forgotten
MAX_ID_TIME = 5.0  # [s] the last actor id is remembered this long

DRIVABLE_CLASSES = frozenset(
    int(c)
    for c in (
        C.ROAD_LINE,
        C.ROAD,
        C.SIDEWALK,
        C.GROUND,
        C.BRIDGE,
        C.RAIL_TRACK,
        C.TERRAIN,
    )
)
IGNORED_CLASSES = DRIVABLE_CLASSES | {int(C.UNLABELED), int(C.SKY)}

# CARLA-like type ids for the messages.
_TYPE_ID = {
    int(C.PEDESTRIAN): "walker.pedestrian",
    int(C.VEHICLE): "vehicle",
    int(C.TRAFFIC_SIGN): "traffic.traffic_sign",
    int(C.TRAFFIC_LIGHT): "traffic.traffic_light",
}


def collision_type(cls: int) -> InfractionType | None:
    """The infraction type of a contact with a geom of class ``cls`` (or None)."""
    if cls == C.PEDESTRIAN:
        return InfractionType.COLLISION_PEDESTRIAN
    if cls == C.VEHICLE:
        return InfractionType.COLLISION_VEHICLE
    if cls in IGNORED_CLASSES or not 0 <= cls < len(C):
        return None
    return InfractionType.COLLISION_STATIC


def type_id(cls: int) -> str:
    """CARLA-like ``type_id`` of a class, e.g. "vehicle", "static.building"."""
    return _TYPE_ID.get(int(cls), "static." + C(int(cls)).name.lower())


def collisions(log, end: int | None = None) -> list[Infraction]:
    """Counted collisions of a log, in order.

    Args:
        log: an ``EpisodeLog``.
        end: last row judged (inclusive; default the last row).
    """
    steps = log.contact_step
    if len(steps) == 0:
        return []
    last = len(log) - 1 if end is None else min(end, len(log) - 1)
    cls_all, actors, pos, t = log.contact_class, log.contact_actor, log.pos, log.t
    others = log.contact_other
    order = np.argsort(steps, kind="stable")
    registered: list[np.ndarray] = []
    last_id: str | None = None
    collision_time = 0.0
    out: list[Infraction] = []
    k, n = 0, len(order)
    # Only steps with contacts matter, but forgetting happens every step: the
    # remembered points can only be dropped while the ego is > 5 m away, so replay
    # the forgetting on every row between contact steps.
    prev = 0
    while k < n:
        step = int(steps[order[k]])
        if step > last:
            break
        for i in range(prev, step + 1):
            ego = pos[i, :2]
            registered = [
                p for p in registered if np.hypot(*(ego - p)) <= MAX_AREA_OF_COLLISION
            ]
            if last_id is not None and t[i] - collision_time > MAX_ID_TIME:
                last_id = None
        prev = step + 1
        ego3 = pos[step]
        while k < n and int(steps[order[k]]) == step:
            c = order[k]
            k += 1
            actor = str(actors[c])
            kind = collision_type(int(cls_all[c]))
            if last_id is not None and actor == last_id:
                continue
            if any(
                np.hypot(*(ego3[:2] - p)) <= MIN_AREA_OF_COLLISION for p in registered
            ):
                continue
            if kind is None:
                continue
            collision_time = float(t[step])
            tid = type_id(int(cls_all[c]))
            out.append(
                Infraction(
                    kind,
                    step,
                    collision_time,
                    ego3.copy(),
                    collision_message(tid, actor, ego3),
                    {
                        "type": tid,
                        "id": actor,
                        "x": float(ego3[0]),
                        "y": float(ego3[1]),
                        "z": float(ego3[2]),
                        "time": collision_time,
                        "class": int(cls_all[c]),
                        "other": str(others[c]),
                    },
                )
            )
            registered.append(ego3[:2].copy())
            if not actor.startswith("static:"):
                last_id = actor
    return out
