"""Scenario7 (CARLA SignalJunctionCrossingRoute): a vehicle runs its red light.

Description:
    At the trigger (before a signalised junction) the ego's light is forced GREEN and
    the light of a crossing approach RED for ``hold`` seconds; an NPC on that
    approach ignores its red (``law_abiding = False``) and drives straight across,
    timed to cross the ego's path just before the ego gets there. Tests: vehicle
    collisions (the ego must yield even on green).
"""

from __future__ import annotations

from scenarios.events.crossing import CrossingEvent
from scenarios.events.registry import register_event
from sim.traffic.signals import LightState


@register_event
class RedLightRunner(CrossingEvent):
    """CARLA Scenario 7; see the module docstring."""

    name = "Scenario7"
    description = "a crossing vehicle runs its red light"
    infractions_tested = ("collisions_vehicle",)
    needs_signal = True
    law_abiding = False

    def _suits(self, lane: int, connector: int) -> bool:
        rm = self.road_map
        light = next((t.id for t in rm.traffic_lights if lane in t.lanes), -1)
        straight = rm.lanes[connector].turn == "straight"
        return straight and light >= 0 and light != self.ego_light

    def _signals(self, world, t: float) -> None:
        self.hold_light(world, self.ego_light, LightState.GREEN, t + self.hold)
        self.hold_light(world, self.other_light, LightState.RED, t + self.hold)
