"""Adversarial scenario events: CARLA's leaderboard scenarios and our own.

Registered events (``EVENTS``, one module each), CARLA's ten and our own:

* ``Scenario1`` (``control_loss``): noise on the ego's steering and throttle.
* ``Scenario2`` (``lead_brake``): the vehicle ahead brakes hard.
* ``Scenario3`` (``object_crossing``): a pedestrian steps out from behind a parked car.
* ``Scenario4`` (``turn_across``): an oncoming vehicle turns left across the ego.
* ``Scenario5`` (``other_leading``): slow vehicles ahead in the ego lane and the next.
* ``Scenario6`` (``maneuver_opposite``): an oncoming car overtakes into the ego lane.
* ``Scenario7`` (``red_light_runner``): a crossing vehicle runs its red light.
* ``Scenario8`` (``signal_left_turn``): the ego turns left across oncoming traffic.
* ``Scenario9`` (``signal_right_turn``): the ego turns right, crossing traffic comes.
* ``Scenario10`` (``no_signal_crossing``): a crossing car at a junction without lights.
* ``DoubleGreen`` (``double_green``): conflicting approaches green, an NPC crossing.

``ScenarioEvents.build(route, configs, town, rng, mode)`` matches a scenario file's
configurations (``scenarios.scenario_file``) to a route; ``ScenarioEvents.step``
gives the NPC actions and ``ScenarioEvents.change_control`` the ego's control as
the events let it through. ``EventVehicles(world)`` lists the events' own moving
cars (Scenario6's overtaker), which ``world.traffic`` does not.
"""

from scenarios.events import (  # noqa: F401  (registration order)
    control_loss,
    double_green,
    geometry,
    lead_brake,
    maneuver_opposite,
    no_signal_crossing,
    object_crossing,
    other_leading,
    red_light_runner,
    registry,
    signal_left_turn,
    signal_right_turn,
    triggers,
    turn_across,
)
from scenarios.events.actors import EventVehicles
from scenarios.events.base import EventNotApplicable, EventState, ScenarioEvent
from scenarios.events.registry import EVENTS, load, names, register_event
from scenarios.events.runner import MODES, ScenarioEvents, match

__all__ = [
    "EVENTS",
    "MODES",
    "EventNotApplicable",
    "EventState",
    "EventVehicles",
    "ScenarioEvent",
    "ScenarioEvents",
    "load",
    "match",
    "names",
    "register_event",
]
