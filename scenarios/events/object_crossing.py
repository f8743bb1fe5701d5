"""Scenario3 (CARLA DynamicObjectCrossing): a pedestrian steps out from behind a car.

Description:
    A car is parked at the right edge of the ego's road (beyond the rightmost lane
    of the ego's direction, as CARLA's blocker, so it never stands in a lane the
    ego or the traffic drives) ``CAR_AHEAD`` metres past the trigger; a pedestrian
    stands hidden just beyond it. When the ego reaches the
    trigger, the pedestrian walks across the road (perpendicular to the lane, at
    1.8-2.4 m/s), reaching the ego's path about 1 s later, and stops on the far
    side. Tests: pedestrian collisions (the ego must brake).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from scenarios.events import geometry, props
from scenarios.events.base import EventNotApplicable, ScenarioEvent
from scenarios.events.registry import register_event

CAR_AHEAD = 16.0  # [m] from the trigger to the parked car's centre
CAR_OFFSET = 1.2  # [m] gap from the lane edge to the car's centre line side
WALKER_GAP = 0.7  # [m] from the car's front to the walker
HOLD = 1.5  # [s] standing on the far side before DONE


def _right_edge(road_map, lane: int) -> float:
    """Distance [m] from ``lane``'s centre line to its road's right edge.

    The edge of the rightmost same-direction neighbour; half the lane's width when
    it is the rightmost itself.
    """
    lanes = road_map.lanes
    d, seen = 0.5 * lanes[lane].width, {lane}
    j = lanes[lane].right
    while j >= 0 and j not in seen:
        d += lanes[j].width
        seen.add(j)
        j = lanes[j].right
    return d


@register_event
class ObjectCrossing(ScenarioEvent):
    """CARLA Scenario 3; see the module docstring.

    Attributes:
        car_xyz, car_yaw: parked car pose ([m], [rad]).
        start, target: ``(3,)`` walker start (hidden) and end points [m].
        speed: walking speed [m/s].
        lane: the ego's lane at the walker's crossing.
        walker: mocap body name of the walker.
    """

    name = "Scenario3"
    description = "pedestrian steps out from behind a parked car"
    infractions_tested = ("collisions_pedestrian",)
    has_props = True
    timeout = 12.0
    sheet_delay = 1.1

    def _plan(self) -> None:
        r, lanes = self.route, self.road_map.lanes
        k_car = geometry.index_at(r, self.s_trigger + CAR_AHEAD)
        k_walk = geometry.index_at(
            r, self.s_trigger + CAR_AHEAD + 0.5 * props.CAR_SIZE[0] + WALKER_GAP
        )
        ahead = r.s_cum[-1] - self.s_trigger
        if ahead < CAR_AHEAD + 15.0:
            raise EventNotApplicable(
                f"{self.name}: expected {CAR_AHEAD + 15:.0f} m of route after the "
                f"trigger: got {ahead:.0f} m"
            )
        for kk in (k_car, k_walk):
            if lanes[int(r.lanes[kk])].junction_id >= 0:
                raise EventNotApplicable(f"{self.name}: the crossing is in a junction")
        if geometry.heading_change(r, self.k, k_walk) > math.radians(20.0):
            raise EventNotApplicable(f"{self.name}: the road bends too much")
        self.lane = int(r.lanes[k_walk])
        half = 0.5 * lanes[self.lane].width
        yaw = float(r.yaw[k_car])
        n = geometry.right_normal(yaw)
        edge_car = _right_edge(self.road_map, int(r.lanes[k_car]))
        off = edge_car + CAR_OFFSET + 0.5 * props.CAR_SIZE[1] - 0.4
        self.car_xyz = r.points[k_car] + np.array([*(off * n), 0.0])
        self.car_yaw = yaw
        yaw_w = float(r.yaw[k_walk])
        nw = np.array([*geometry.right_normal(yaw_w), 0.0])
        edge = _right_edge(self.road_map, self.lane)
        self.start = r.points[k_walk] + (edge + CAR_OFFSET) * nw
        self.target = r.points[k_walk] - (3.0 * half + 1.0) * nw
        self.walk_yaw = math.atan2(-nw[1], -nw[0])
        self.speed = float(self.rng.uniform(1.8, 2.4))
        self.walker = f"{self.prefix}_walker"

    def add_props(self, root, road_map) -> None:
        """The parked car and the hidden walker."""
        props.add_parked_car(root, f"{self.prefix}_car", self.car_xyz, self.car_yaw)
        props.add_walker(root, self.walker, self.start, self.walk_yaw)

    def _setup(self, world) -> None:
        m = world.model
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, self.walker)
        if b < 0:
            raise EventNotApplicable(
                f"{self.name}: expected the walker body {self.walker!r} in the model: "
                "got none; to fix, build the World with mjcf_hooks=events.mjcf_hooks"
            )
        self._mocap = int(m.body_mocapid[b])
        self.pos = self.start.copy()
        self._arrived: float | None = None
        self._write(world)

    def _write(self, world) -> None:
        world.data.mocap_pos[self._mocap] = self.pos
        world.data.mocap_quat[self._mocap] = props.quat_yaw(self.walk_yaw)

    def _act(self, world, t: float, ego) -> dict[str, np.ndarray]:
        dt = world.config.control_dt
        d = self.target - self.pos
        dist = float(np.hypot(d[0], d[1]))
        if dist > 1e-6:
            step = min(self.speed * dt, dist)
            self.pos = self.pos + d * (step / dist)
        elif self._arrived is None:
            self._arrived = t
        self._write(world)
        if self._arrived is not None and t - self._arrived > HOLD:
            self.finish(world)
        return {}
