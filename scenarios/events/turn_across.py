"""Scenario4: an oncoming vehicle turns left across the ego's straight path.

Description:
    The ego goes straight through a junction; an NPC from the opposite approach turns
    left across its path, timed to be in the ego's way as it arrives (it fails to
    yield). At a signalised junction both approaches are forced GREEN for ``hold``
    seconds (a permissive left turn). Tests: vehicle collisions. (CARLA's Scenario 4,
    VehicleTurningRoute, has a cyclist crossing after the ego's turn; this is the
    turn-across-path variant.)
"""

from __future__ import annotations

import math

from scenarios.events.base import EventNotApplicable
from scenarios.events.crossing import CrossingEvent
from scenarios.events.registry import register_event
from sim.traffic.signals import LightState


@register_event
class TurnAcross(CrossingEvent):
    """Oncoming left turn across the ego's path; see the module docstring."""

    name = "Scenario4"
    description = "an oncoming vehicle turns left across the ego's path"
    infractions_tested = ("collisions_vehicle",)

    def _plan(self) -> None:
        super()._plan()
        if self.road_map.lanes[self.entry.connector].turn != "straight":
            raise EventNotApplicable(f"{self.name}: the ego does not go straight")

    def _suits(self, lane: int, connector: int) -> bool:
        rm = self.road_map
        if rm.lanes[connector].turn != "left":
            return False
        a, inc = rm.lanes[lane], rm.lanes[self.entry.incoming]
        dh = a.heading_at(a.length) - inc.heading_at(inc.length)
        dh = (dh + math.pi) % (2 * math.pi) - math.pi
        return abs(abs(dh) - math.pi) < math.radians(35.0)

    def _signals(self, world, t: float) -> None:
        for light in (self.ego_light, self.other_light):
            self.hold_light(world, light, LightState.GREEN, t + self.hold)
