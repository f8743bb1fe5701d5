"""DoubleGreen: both conflicting approaches of a junction green (a signal error).

Description:
    The paper's adversarial case. At the trigger (before a signalised junction) the
    ego's light and the light of a crossing approach are both forced GREEN for
    ``hold`` seconds, and an NPC on that approach drives straight through on its
    green, timed to be crossing as the ego arrives. Tests: vehicle collisions (the
    ego must not trust its green); red lights are not at stake (the ego's is green).
"""

from __future__ import annotations

from scenarios.events.crossing import CrossingEvent
from scenarios.events.registry import register_event
from sim.traffic.signals import LightState


@register_event
class DoubleGreen(CrossingEvent):
    """Conflicting greens with a crossing NPC; see the module docstring."""

    name = "DoubleGreen"
    description = "both conflicting approaches green, an NPC crossing"
    infractions_tested = ("collisions_vehicle",)
    needs_signal = True

    def _suits(self, lane: int, connector: int) -> bool:
        rm = self.road_map
        other = rm.lanes[connector].turn == "straight"
        light = next((t.id for t in rm.traffic_lights if lane in t.lanes), -1)
        return other and light >= 0 and light != self.ego_light

    def _signals(self, world, t: float) -> None:
        self.hold_light(world, self.ego_light, LightState.GREEN, t + self.hold)
        self.hold_light(world, self.other_light, LightState.GREEN, t + self.hold)
