"""Scenario2 (CARLA FollowLeadingVehicle): the vehicle ahead brakes hard.

Description:
    At the trigger an NPC car is placed 20-30 m (bumper to bumper) ahead of the ego in
    its lane, cruising at the ego's speed (at least ``MIN_SPEED``) along the route;
    after 1.5-2.5 s it brakes at -8 m/s^2 to a standstill, waits ``HOLD`` and is given
    back to the traffic script. Tests: vehicle collisions (rear-ending).
"""

from __future__ import annotations

import math

import numpy as np

from scenarios.events import geometry
from scenarios.events.base import EventNotApplicable, ScenarioEvent
from scenarios.events.registry import register_event
from sim import car_constants as car

GAP = (20.0, 30.0)  # [m] bumper to bumper at the trigger
MIN_SPEED = 6.0  # [m/s]
BRAKE = -8.0  # [m/s^2]
HOLD = 2.0  # [s] stopped before DONE


@register_event
class LeadBrake(ScenarioEvent):
    """CARLA Scenario 2; see the module docstring.

    Attributes:
        gap: bumper-to-bumper gap at placement [m].
        cruise: seconds of cruising before braking [s].
        phase: "cruise", "brake" or "hold".
    """

    name = "Scenario2"
    description = "the vehicle ahead brakes hard"
    infractions_tested = ("collisions_vehicle",)
    timeout = 15.0

    def _plan(self) -> None:
        self.gap = float(self.rng.uniform(*GAP))
        self.cruise = float(self.rng.uniform(1.5, 2.5))
        room = self.gap + 60.0
        if self.route.s_cum[-1] - self.s_trigger < room:
            raise EventNotApplicable(
                f"{self.name}: expected {room:.0f} m of route after the trigger"
            )
        k1 = geometry.index_at(self.route, self.s_trigger + self.gap + 10.0)
        if geometry.heading_change(self.route, self.k, k1) > math.radians(30.0):
            raise EventNotApplicable(f"{self.name}: the road bends too much")
        self.phase = ""

    def showcase_time(self) -> float | None:
        """2.4 s into the braking (the ego closing in)."""
        if self.t_trigger is None:
            return None
        return self.t_trigger + self.cruise + 2.4

    def _start(self, world, t: float, ego) -> None:
        veh = self._vehicles(world)
        i = self.take_vehicle(world, ego, car=True)
        s_centre = self.s_fired + car.HALF_LENGTH + self.gap + 0.5 * veh.length[i]
        k = geometry.index_at(self.route, s_centre)
        lane, s = geometry.lane_s(self.road_map, self.route, k)
        path = geometry.lanes_after(self.route, self.road_map, k)
        v = max(float(ego.speed), MIN_SPEED)
        self.place_vehicle(world, lane, s, v, path)
        # Nothing between the ego and the lead, nor just ahead of the lead.
        k0 = geometry.index_at(self.route, self.s_fired)
        k1 = geometry.index_at(self.route, s_centre + 25.0)
        for lid in {int(x) for x in self.route.lanes[k0 : k1 + 1]}:
            on = np.flatnonzero(self.route.lanes[k0 : k1 + 1] == lid) + k0
            ss = self.road_map.lanes[lid].local_coordinates(self.route.points[on, :2])[
                0
            ]
            self.clear_lane(world, lid, float(ss.min()) - 3.0, float(ss.max()) + 3.0)
        self.phase, self._t_phase = "cruise", t

    def _act(self, world, t: float, ego) -> dict[str, np.ndarray]:
        veh = world.traffic.vehicles
        i = self.vehicle
        if self.phase == "cruise" and t - self._t_phase >= self.cruise:
            self.phase, self._t_phase = "brake", t
        if self.phase == "brake" and veh.speed[i] <= 1e-3:
            self.phase, self._t_phase = "hold", t
        if self.phase == "hold" and t - self._t_phase >= HOLD:
            self.finish(world)
            return {}
        a = 0.0 if self.phase == "cruise" else BRAKE
        return {self.name_of(world, i): np.array([a])}
