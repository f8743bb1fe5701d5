"""Scenario10 (CARLA NoSignalJunctionCrossing): a crossing car, no traffic lights.

Description:
    The ego goes through a junction without traffic lights; an NPC from a side
    approach (left or right) drives across at CARLA's 15 m/s, timed to reach the
    ego's path just before the ego (``CrossingEvent``'s timing, CARLA's
    ``SyncArrival``), and does not stop for its stop sign
    (``law_abiding = False``): the ego must negotiate the crossing. Tests: vehicle
    collisions.

Differs from CARLA 0.9.10 (``srunner/scenarios/no_signal_junction_crossing.py``):

* CARLA's version is written for one Town03 junction (trigger regions in fixed
  world coordinates); here any junction without lights on the route, the NPC's
  approach from the map (or from ``other_actors``), the straight crossing movement
  first, else a turn that crosses the ego's path (T junctions).
* CARLA's NPC keeps 15 m/s until a fixed region, then brakes to a stop and is
  destroyed when the ego leaves; here the NPC's IDM desired speed is 15 m/s (so it
  still slows for a leader or a turn) and it drives on after the junction with its
  usual speed restored; the event ends when it has left the junction.
"""

from __future__ import annotations

import math

from scenarios.events.crossing import CrossingEvent
from scenarios.events.registry import register_event

SIDE_TOLERANCE = math.radians(35.0)  # [rad] off a right-angle approach
NPC_SPEED = 15.0  # [m/s] CARLA's _other_actor_target_velocity


@register_event
class NoSignalCrossing(CrossingEvent):
    """CARLA Scenario 10; see the module docstring."""

    name = "Scenario10"
    description = "a car crosses a junction without lights in front of the ego"
    infractions_tested = ("collisions_vehicle",)
    no_signal = True
    law_abiding = False
    npc_speed = NPC_SPEED

    def _suits(self, lane: int, connector: int) -> bool:
        return abs(abs(self._approach_turn(lane)) - 0.5 * math.pi) < SIDE_TOLERANCE

    def _prefer_actors(self, options):
        ranked = super()._prefer_actors(options)
        straight = [o for o in ranked if self.road_map.lanes[o[1]].turn == "straight"]
        return straight + [o for o in ranked if o not in straight]
