"""Adversarial scenario events: CARLA's leaderboard scenarios and our own.

Registered events (``EVENTS``, one module each):

* ``Scenario2`` (``lead_brake``): the vehicle ahead brakes hard.
* ``Scenario3`` (``object_crossing``): a pedestrian steps out from behind a parked car.
* ``Scenario4`` (``turn_across``): an oncoming vehicle turns left across the ego.
* ``Scenario7`` (``red_light_runner``): a crossing vehicle runs its red light.
* ``DoubleGreen`` (``double_green``): conflicting approaches green, an NPC crossing.

``ScenarioEvents.build(route, configs, town, rng, mode)`` matches a scenario file's
configurations (``scenarios.scenario_file``) to a route.
"""

from scenarios.events import (  # noqa: F401  # noqa: F401  (registration order)
    double_green,
    geometry,
    lead_brake,
    object_crossing,
    red_light_runner,
    registry,
    triggers,
    turn_across,
)
from scenarios.events.base import EventNotApplicable, EventState, ScenarioEvent
from scenarios.events.registry import EVENTS, load, names, register_event
from scenarios.events.runner import MODES, ScenarioEvents, match

__all__ = [
    "EVENTS",
    "MODES",
    "EventNotApplicable",
    "EventState",
    "ScenarioEvent",
    "ScenarioEvents",
    "load",
    "match",
    "names",
    "register_event",
]
