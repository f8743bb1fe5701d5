"""The shared part of the signalised-junction turn events (Scenario8, Scenario9).

The ego turns at a signalised junction while an NPC goes straight through from
another approach, timed to conflict by ``CrossingEvent``; both approaches are held
GREEN for ``hold`` seconds, so the ego must yield to a vehicle that has the right
of way. A subclass names the ego's turn (``ego_turn``) and the NPC's approach
(``_approach_suits``).
"""

from __future__ import annotations

from scenarios.events.base import EventNotApplicable
from scenarios.events.crossing import CrossingEvent
from sim.traffic.signals import LightState

NPC_SPEED = 6.9  # [m/s] CARLA's _target_vel


class SignalizedTurn(CrossingEvent):
    """A turn of the ego at a signalised junction with both greens held."""

    ego_turn = ""  # "left" | "right": the ego's movement through the junction
    infractions_tested = ("collisions_vehicle",)
    needs_signal = True
    npc_speed = NPC_SPEED
    hold = 20.0  # [s] both greens held, then handed back through yellow

    def _plan(self) -> None:
        super()._plan()
        if self.road_map.lanes[self.entry.connector].turn != self.ego_turn:
            raise EventNotApplicable(
                f"{self.name}: the ego does not turn {self.ego_turn}"
            )

    def _suits(self, lane: int, connector: int) -> bool:
        rm = self.road_map
        if rm.lanes[self.entry.connector].turn != self.ego_turn:
            return False
        if rm.lanes[connector].turn != "straight":
            return False
        return self._approach_suits(lane)

    def _approach_suits(self, lane: int) -> bool:
        """Whether the NPC's incoming ``lane`` is the approach this event uses."""
        raise NotImplementedError

    def _signals(self, world, t: float) -> None:
        for light in (self.ego_light, self.other_light):
            self.hold_light(world, light, LightState.GREEN, t + self.hold)
