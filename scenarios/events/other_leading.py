"""Scenario5 (CARLA OtherLeadingVehicle): slow vehicles ahead on a multi-lane road.

Description:
    On a road with another lane in the ego's direction, when the ego reaches the
    trigger an NPC is placed ``FIRST_AHEAD`` (35 m) along the route past the
    trigger in the ego's lane, and a second one ``SECOND_AHEAD`` (36 m) on the
    neighbouring lane (the left one when there is one, as CARLA's
    ``get_left_lane``, else the right). Both are placed at the ego's speed; the
    leader slows to ``FIRST_SPEED`` (55/3.2 km/h = 4.77 m/s: CARLA's leader is
    within 55 m of the ego at once, so it decelerates straight away) and the
    neighbour drives at ``SECOND_SPEED`` (45 km/h = 12.5 m/s). Both reach their
    speeds as IDM desired speeds (``Vehicles.factor``), so they still brake for
    what is ahead of them (CARLA's ``avoid_collision``). The event is DONE when the
    ego has driven ``EGO_DRIVE`` (140 m) past the trigger or after ``timeout``; the
    two NPCs then get their own desired speeds back. Tests: vehicle collisions;
    the ego must follow the slow leader or change lanes behind the neighbour.

Differs from CARLA 0.9.10 (``srunner/scenarios/other_leading_vehicle.py``):

* CARLA spawns the two vehicles when the route is loaded and destroys them at the
  end; here free NPCs of the traffic are taken at the trigger and handed back.
* CARLA's ``WaypointFollower`` sets speeds through a PID on the local planner;
  here the IDM reaches them (the leader decelerates at most at the IDM's comfort
  deceleration).
* A left neighbour that drives the other way is never taken (on a two-lane road
  CARLA's ``get_left_lane`` is the oncoming lane): the event needs a
  same-direction neighbour.
"""

from __future__ import annotations

import math

import numpy as np

from scenarios.events import geometry
from scenarios.events.base import EventNotApplicable, ScenarioEvent
from scenarios.events.registry import register_event

FIRST_AHEAD = 35.0  # [m] route distance trigger -> leader centre (CARLA's)
SECOND_AHEAD = FIRST_AHEAD + 1.0  # [m] trigger -> neighbour centre (CARLA's)
FIRST_SPEED = 55.0 / 3.2 / 3.6  # [m/s] the leader's speed after decelerating
SECOND_SPEED = 45.0 / 3.6  # [m/s] the neighbour's speed
EGO_DRIVE = 4.0 * FIRST_AHEAD  # [m] the ego drives this far past the trigger: DONE
ROOM = SECOND_AHEAD + 25.0  # [m] straight road on one lane pair after the trigger
MIN_PLACE_SPEED = 5.0  # [m/s] placement speed when the ego is slower


@register_event
class OtherLeadingVehicle(ScenarioEvent):
    """CARLA Scenario 5; see the module docstring.

    Attributes:
        lane: the ego's lane at the leader's position.
        other_lane: the same-direction neighbour lane.
        s_first, s_second: arc lengths on those lanes of the two NPCs' centres at
            placement [m].
        vehicles: indices of the two NPCs (leader, neighbour) once placed.
    """

    name = "Scenario5"
    description = "slow vehicles ahead in the ego lane and the next one"
    infractions_tested = ("collisions_vehicle",)
    timeout = 80.0  # CARLA's
    sheet_delay = 8.0

    def _plan(self) -> None:
        r, rm = self.route, self.road_map
        if float(r.s_cum[-1]) - self.s_trigger < ROOM:
            raise EventNotApplicable(
                f"{self.name}: expected {ROOM:.0f} m of route after the trigger"
            )
        k0 = self.k
        k1 = geometry.index_at(r, self.s_trigger + ROOM)
        lanes = {int(x) for x in r.lanes[k0 : k1 + 1]}
        if len(lanes) != 1 or rm.lanes[int(r.lanes[k0])].junction_id >= 0:
            raise EventNotApplicable(
                f"{self.name}: expected one road lane for {ROOM:.0f} m"
            )
        if geometry.heading_change(r, k0, k1) > math.radians(30.0):
            raise EventNotApplicable(f"{self.name}: the road bends too much")
        self.lane = int(r.lanes[k0])
        ln = rm.lanes[self.lane]
        self.other_lane = ln.left if ln.left >= 0 else ln.right
        if self.other_lane < 0:
            raise EventNotApplicable(
                f"{self.name}: expected a neighbour lane in the ego's direction"
            )
        k_a = geometry.index_at(r, self.s_trigger + FIRST_AHEAD)
        k_b = geometry.index_at(r, self.s_trigger + SECOND_AHEAD)
        self.s_first = geometry.lane_s(rm, r, k_a)[1]
        other = rm.lanes[self.other_lane]
        s_b, _ = other.local_coordinates(r.points[k_b, :2])
        self.s_second = float(s_b)
        if not 5.0 < self.s_second < other.length - 5.0:
            raise EventNotApplicable(
                f"{self.name}: the neighbour lane does not reach {SECOND_AHEAD:.0f} m"
            )
        self.vehicles: list[int] = []

    def _setup(self, world) -> None:
        self.vehicles = []
        self._factors: list[float] = []

    def _start(self, world, t: float, ego) -> None:
        veh = self._vehicles(world)
        v = max(float(ego.speed), MIN_PLACE_SPEED)
        rm = self.road_map
        # Room on both lanes from behind the ego to past the NPCs.
        s_ego_lane = geometry.lane_s(rm, self.route, self.k)[1]
        for lane in (self.lane, self.other_lane):
            s0, _ = rm.lanes[lane].local_coordinates(self.route.points[self.k, :2])
            lo = min(float(s0), s_ego_lane) - 10.0
            self.clear_lane(world, lane, lo, max(self.s_first, self.s_second) + 30.0)
        path = geometry.lanes_after(self.route, rm, self.k)
        for lane, s, speed, ahead in (
            (self.lane, self.s_first, FIRST_SPEED, path),
            (self.other_lane, self.s_second, SECOND_SPEED, ()),
        ):
            i = self.take_vehicle(world, ego, lane, s, car=True)
            self._factors.append(float(veh.factor[i]))
            veh.factor[i] = speed / max(float(veh.v0_lane[lane]), 0.1)
            self.place_vehicle(world, lane, s, v, ahead)
            self.vehicles.append(i)
        self.vehicle = -1  # both are released by finish

    def _act(self, world, t: float, ego) -> dict[str, np.ndarray]:
        if self.s_ego - self.s_fired >= EGO_DRIVE:
            self.finish(world)
        return {}

    def finish(self, world) -> None:
        """DONE; both NPCs get their own desired speeds and rules back."""
        if world.traffic is not None:
            veh = world.traffic.vehicles
            for i, f in zip(self.vehicles, self._factors, strict=True):
                self.set_speed_factor(world, i, f)
                veh.law_abiding[i] = world.traffic.config.law_abiding
                self._taken.discard(i)
        super().finish(world)
