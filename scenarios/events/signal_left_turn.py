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

from scenarios.events.registry import register_event
from scenarios.events.signal_turn import SignalizedTurn

ONCOMING_TOLERANCE = math.radians(35.0)  # [rad] off exactly opposite headings


@register_event
class SignalizedLeftTurn(SignalizedTurn):
    """CARLA Scenario 8; see the module docstring."""

    name = "Scenario8"
    description = "the ego turns left across oncoming traffic with right of way"
    ego_turn = "left"

    def _approach_suits(self, lane: int) -> bool:
        return abs(abs(self._approach_turn(lane)) - math.pi) < ONCOMING_TOLERANCE
