"""A minimal lane follower: pure pursuit along the lane graph at a set speed.

Not the expert (that one reads lights and traffic): this drives benchmarks, tests
and demo videos through a town, choosing successors with a seeded generator.
"""

from __future__ import annotations

import math

import numpy as np

from sim.types import Control, VehicleState
from worlds.roadmap import RoadMap


class LaneFollower:
    """Follow lanes from the ego's current lane, turning at random at junctions.

    Args:
        road_map: the town's road map.
        rng: generator choosing successors.
        speed: target speed [m/s].
        lookahead: pure-pursuit distance [m].
        wheelbase: [m], for the pure-pursuit steering angle.
        max_steer: front-wheel angle at steer = 1 [rad].
    """

    def __init__(
        self,
        road_map: RoadMap,
        rng: np.random.Generator,
        speed: float = 7.0,
        lookahead: float = 7.0,
        wheelbase: float = 2.9,
        max_steer: float = 0.55,
    ) -> None:
        self.map = road_map
        self.rng = rng
        self.speed = speed
        self.lookahead = lookahead
        self.wheelbase = wheelbase
        self.max_steer = max_steer
        self._path: list[int] = []

    def _extend(self, lane_id: int) -> None:
        self._path = [lane_id]
        while sum(self.map.lanes[i].length for i in self._path) < 60.0:
            succ = self.map.lanes[self._path[-1]].successors
            if not succ:
                break
            self._path.append(int(succ[self.rng.integers(len(succ))]))

    def __call__(self, state: VehicleState) -> Control:
        """Control for the current ego state."""
        xy = state.position[:2]
        if not self._path:
            self._extend(self.map.locate(xy, state.yaw)[0])
        first = self.map.lanes[self._path[0]]
        s, r = first.local_coordinates(xy)
        while s >= first.length - 0.3 and len(self._path) > 1:
            self._path.pop(0)
            self._extend(self._path[0])
            first = self.map.lanes[self._path[0]]
            s, r = first.local_coordinates(xy)
        if abs(r) > 4.0:  # pushed off the lane: find where we are again
            self._extend(self.map.locate(xy, state.yaw)[0])
            first = self.map.lanes[self._path[0]]
            s, r = first.local_coordinates(xy)
        target = self._point_ahead(float(s) + self.lookahead)
        dx, dy = target[0] - xy[0], target[1] - xy[1]
        alpha = math.atan2(dy, dx) - state.yaw
        alpha = (alpha + math.pi) % (2 * math.pi) - math.pi
        wheel = math.atan2(2 * self.wheelbase * math.sin(alpha), self.lookahead)
        steer = float(np.clip(-wheel / self.max_steer, -1, 1))
        err = self.speed - state.speed
        throttle = float(np.clip(0.3 * err + 0.35, 0, 1)) if err > 0 else 0.0
        brake = float(np.clip(-0.5 * err, 0, 1)) if err < -0.5 else 0.0
        return Control(steer=steer, throttle=throttle, brake=brake)

    def _point_ahead(self, s: float) -> np.ndarray:
        for lid in self._path:
            lane = self.map.lanes[lid]
            if s <= lane.length:
                return lane.position_at(s)
            s -= lane.length
        last = self.map.lanes[self._path[-1]]
        return last.position_at(last.length)
