"""Scenario9 (CARLA SignalizedJunctionRightTurn): the ego turns right, traffic comes.

Description:
    The ego turns right at a signalised junction; an NPC from the ego's left goes
    straight through on a green, into the road the ego turns onto, timed to reach
    the merge (or crossing) point just before the ego (``CrossingEvent``'s timing,
    CARLA's ``SyncArrival``). Both approaches are forced GREEN for ``hold`` seconds,
    so the ego turns on its green into a stream that does not stop: it must yield.
    The NPC drives at CARLA's 6.9 m/s (its IDM desired speed). Tests: vehicle
    collisions.

Differs from CARLA 0.9.10 (``srunner/scenarios/signalized_junction_right_turn.py``):

* CARLA forces the ego's light RED (a right turn on red, legal where it was
  written) and the crossing approach green. Our red-light criterion, as the
  leaderboard's, counts any stop-line crossing on red, so a red light would make
  the turn an infraction or make the ego wait until the NPC has long gone; the
  ego's light is forced GREEN instead (the crossing approach's too: a signal
  conflict, as ``DoubleGreen``).
* CARLA's NPC stops (brake 0.5) 10 m before the end of its plan and the scenario
  ends when the ego has driven 40 m; here the NPC drives on under IDM and the event
  ends when it has left the junction.
* Merging paths count as conflicting here (the ego's right turn and the straight
  movement from its left end on the same lane), which ``geometry.conflicts``
  alone excludes.
"""

from __future__ import annotations

import math

from scenarios.events import geometry
from scenarios.events.registry import register_event
from scenarios.events.signal_turn import SignalizedTurn

SIDE_TOLERANCE = math.radians(35.0)  # [rad] off a right-angle approach


@register_event
class SignalizedRightTurn(SignalizedTurn):
    """CARLA Scenario 9; see the module docstring."""

    name = "Scenario9"
    description = "the ego turns right as traffic from its left comes"
    ego_turn = "right"

    def _conflicts(self, ego_connector: int, connector: int) -> bool:
        rm = self.road_map
        a, b = rm.lanes[ego_connector], rm.lanes[connector]
        merge = bool(set(a.successors) & set(b.successors))
        return merge or geometry.conflicts(rm, ego_connector, connector)

    def _approach_suits(self, lane: int) -> bool:
        if geometry.light_of(self.road_map, lane) < 0:
            return False
        # From the ego's left: its heading is the ego's turned 90 deg clockwise.
        return abs(self._approach_turn(lane) + 0.5 * math.pi) < SIDE_TOLERANCE
