"""Infraction types, records and CARLA's message strings (scenario_runner 0.9.10)."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any

import numpy as np


class InfractionType(enum.Enum):
    """CARLA's ``TrafficEventType`` names (srunner traffic_events.py), plus timeout.

    ``ROUTE_TIMEOUT`` is not a CARLA traffic event (the leaderboard reads its timeout
    node instead); it is one here so a route's events are one list.
    """

    NORMAL_DRIVING = "NORMAL_DRIVING"
    COLLISION_STATIC = "COLLISION_STATIC"
    COLLISION_VEHICLE = "COLLISION_VEHICLE"
    COLLISION_PEDESTRIAN = "COLLISION_PEDESTRIAN"
    ROUTE_DEVIATION = "ROUTE_DEVIATION"
    ROUTE_COMPLETION = "ROUTE_COMPLETION"
    ROUTE_COMPLETED = "ROUTE_COMPLETED"
    TRAFFIC_LIGHT_INFRACTION = "TRAFFIC_LIGHT_INFRACTION"
    WRONG_WAY_INFRACTION = "WRONG_WAY_INFRACTION"
    ON_SIDEWALK_INFRACTION = "ON_SIDEWALK_INFRACTION"
    STOP_INFRACTION = "STOP_INFRACTION"
    OUTSIDE_LANE_INFRACTION = "OUTSIDE_LANE_INFRACTION"
    OUTSIDE_ROUTE_LANES_INFRACTION = "OUTSIDE_ROUTE_LANES_INFRACTION"
    VEHICLE_BLOCKED = "VEHICLE_BLOCKED"
    ROUTE_TIMEOUT = "ROUTE_TIMEOUT"


class StopReason(enum.Enum):
    """Why a route ended before the log did (or ``NONE`` if it ran to its end)."""

    NONE = "none"
    COMPLETED = "completed"
    ROUTE_DEVIATION = "route_deviation"
    BLOCKED = "blocked"
    TIMEOUT = "timeout"


@dataclass(frozen=True)
class Infraction:
    """One traffic event of a route.

    Attributes:
        type: the event type.
        step: log row it happened at (the route's last row for summaries).
        t: simulation time [s].
        pos: ``(3,)`` where [m] (the ego, or the light / sign for those).
        message: CARLA's message string.
        data: CARLA's event dict (e.g. ``percentage`` for outside-lanes).
    """

    type: InfractionType
    step: int
    t: float
    pos: np.ndarray
    message: str
    data: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def located(
        cls, kind: InfractionType, step: int, t: float, pos, message: str, **extra
    ) -> Infraction:
        """An event at ``pos`` whose data carries CARLA's ``x``, ``y``, ``z`` keys."""
        p = np.asarray(pos, dtype=np.float64)
        data = {"x": p[0], "y": p[1], "z": p[2], **extra}
        return cls(kind, step, t, p, message, data)


def _r3(v: float) -> float:
    return round(float(v), 3)


def at(p) -> str:
    """CARLA's ``(x=.., y=.., z=..)`` with values rounded to 3 decimals."""
    return f"(x={_r3(p[0])}, y={_r3(p[1])}, z={_r3(p[2])})"


def collision_message(type_id: str, actor: str, p) -> str:
    """CollisionTest's message."""
    return (
        f"Agent collided against object with type={type_id} and id={actor} at {at(p)}"
    )


def red_light_message(light_id: int, p) -> str:
    """RunningRedLightTest's message (``p``: the light's location)."""
    return f"Agent ran a red light {light_id} at {at(p)}"


def stop_message(sign_id: int, p) -> str:
    """RunningStopTest's message (``p``: the sign's location)."""
    return f"Agent ran a stop with id={sign_id} at {at(p)}"


def outside_lanes_message(distance: float, percentage: float) -> str:
    """OutsideRouteLanesTest's message."""
    return (
        f"Agent went outside its route lanes for about {_r3(distance)} meters "
        f"({round(float(percentage), 2)}% of the completed route)"
    )


def deviation_message(p) -> str:
    """InRouteTest's message."""
    return f"Agent deviated from the route at {at(p)}"


def blocked_message(p) -> str:
    """ActorSpeedAboveThresholdTest's message."""
    return f"Agent got blocked at {at(p)}"


TIMEOUT_MESSAGE = "Route timeout."
COMPLETED_MESSAGE = "Destination was successfully reached"


def completion_message(rc: float) -> str:
    """RouteCompletionTest's running message."""
    return f"Agent has completed > {rc:.2f}% of the route"
