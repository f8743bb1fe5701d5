"""Scenario8 (CARLA SignalizedJunctionLeftTurn): the ego turns left across oncoming.

Description:
    The ego turns left at a signalised junction; an NPC from the opposite approach
    goes straight through on its own green, timed to reach the ego's path just
    before the ego does (``CrossingEvent``'s timing). Both approaches are forced
    GREEN for ``hold`` seconds: a permissive left turn, the oncoming vehicle has the
    right of way and the ego must yield. The NPC drives at CARLA's 6.9 m/s (its IDM
    desired speed) and obeys the rules otherwise. Tests: vehicle collisions.

Differs from CARLA 0.9.10 (``srunner/scenarios/signalized_junction_left_turn.py``):

* CARLA sends a stream of oncoming cars (an actor source, one every 15 m) until the
  ego has driven 110 m; here one NPC, timed to conflict (the town's own traffic
  supplies the rest); the event ends when it has left the junction.
* CARLA holds both greens for its 80 s timeout; here ``hold`` (20 s), then the
  lights hand back through yellow (``ScenarioEvent.hold_light``).
* The oncoming approach comes from the map (the opposite incoming lane), or from
  the configuration's ``other_actors`` when they snap to one.
"""

from __future__ import annotations

import math

from scenarios.events.base import EventNotApplicable
from scenarios.events.crossing import CrossingEvent
from scenarios.events.registry import register_event
from sim.traffic.signals import LightState

ONCOMING_TOLERANCE = math.radians(35.0)  # [rad] off exactly opposite headings
NPC_SPEED = 6.9  # [m/s] CARLA's _target_vel


@register_event
class SignalizedLeftTurn(CrossingEvent):
    """CARLA Scenario 8; see the module docstring."""

    name = "Scenario8"
    description = "the ego turns left across oncoming traffic with right of way"
    infractions_tested = ("collisions_vehicle",)
    needs_signal = True
    npc_speed = NPC_SPEED
    hold = 20.0

    def _plan(self) -> None:
        super()._plan()
        if self.road_map.lanes[self.entry.connector].turn != "left":
            raise EventNotApplicable(f"{self.name}: the ego does not turn left")

    def _suits(self, lane: int, connector: int) -> bool:
        if self.road_map.lanes[self.entry.connector].turn != "left":
            return False
        if self.road_map.lanes[connector].turn != "straight":
            return False
        return abs(abs(self._approach_turn(lane)) - math.pi) < ONCOMING_TOLERANCE

    def _signals(self, world, t: float) -> None:
        for light in (self.ego_light, self.other_light):
            self.hold_light(world, light, LightState.GREEN, t + self.hold)
