"""A minimal lane follower: pure pursuit along the lane graph at a set speed.

Not the expert (that one reads lights and traffic): this drives benchmarks, tests
and demo videos through a town, choosing successors with a seeded generator.
"""

from __future__ import annotations

import bisect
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
        self._cache: dict[int, tuple[list, list, list]] = {}
        self._seg, self._seg_lane = 0, -1

    def _extend(self, lane_id: int) -> None:
        self._path = [lane_id]
        while sum(self.map.lanes[i].length for i in self._path) < 60.0:
            succ = self.map.lanes[self._path[-1]].successors
            if not succ:
                break
            self._path.append(int(succ[self.rng.integers(len(succ))]))

    def _pts(self, lane_id: int) -> tuple[list, list, list]:
        """Centre-line x, y and arc length of a lane as Python lists (cached)."""
        got = self._cache.get(lane_id)
        if got is None:
            lane = self.map.lanes[lane_id]
            got = (lane.centerline[:, 0].tolist(), lane.centerline[:, 1].tolist(),
                   lane.s.tolist())  # fmt: skip
            self._cache[lane_id] = got
        return got

    def _project(self, lane_id: int, x: float, y: float) -> tuple[float, float]:
        """(s, r) on a lane, searching segments near the last hit (pure Python)."""
        xs, ys, ss = self._pts(lane_id)
        n = len(xs) - 1
        lo = max(0, self._seg - 2) if lane_id == self._seg_lane else 0
        hi = min(n, lo + 12) if lane_id == self._seg_lane else n
        best = (math.inf, 0.0, 0.0, 0)
        for j in range(lo, hi):
            ax, ay = xs[j], ys[j]
            dx, dy = xs[j + 1] - ax, ys[j + 1] - ay
            dd = dx * dx + dy * dy or 1e-12
            t = min(1.0, max(0.0, ((x - ax) * dx + (y - ay) * dy) / dd))
            ex, ey = x - ax - t * dx, y - ay - t * dy
            d2 = ex * ex + ey * ey
            if d2 < best[0]:
                r = math.copysign(math.sqrt(d2), dx * ey - dy * ex)
                best = (d2, ss[j] + t * math.sqrt(dd), r, j)
        self._seg, self._seg_lane = best[3], lane_id
        return best[1], best[2]

    def _position(self, lane_id: int, s: float) -> tuple[float, float]:
        xs, ys, ss = self._pts(lane_id)
        s = min(max(s, 0.0), ss[-1])
        j = min(max(bisect.bisect_right(ss, s) - 1, 0), len(ss) - 2)
        seg = ss[j + 1] - ss[j] or 1e-12
        t = (s - ss[j]) / seg
        return xs[j] + t * (xs[j + 1] - xs[j]), ys[j] + t * (ys[j + 1] - ys[j])

    def __call__(self, state: VehicleState) -> Control:
        """Control for the current ego state."""
        x, y = float(state.position[0]), float(state.position[1])
        if not self._path:
            self._extend(self.map.locate((x, y), state.yaw)[0])
        s, r = self._project(self._path[0], x, y)
        while s >= self.map.lanes[self._path[0]].length - 0.3 and len(self._path) > 1:
            self._path.pop(0)
            self._extend(self._path[0])
            s, r = self._project(self._path[0], x, y)
        if abs(r) > 4.0:  # pushed off the lane: find where we are again
            self._extend(self.map.locate((x, y), state.yaw)[0])
            self._seg_lane = -1
            s, r = self._project(self._path[0], x, y)
        tx, ty = self._point_ahead(s + self.lookahead)
        alpha = math.atan2(ty - y, tx - x) - state.yaw
        alpha = (alpha + math.pi) % (2 * math.pi) - math.pi
        wheel = math.atan2(2 * self.wheelbase * math.sin(alpha), self.lookahead)
        steer = min(1.0, max(-1.0, -wheel / self.max_steer))
        err = self.speed - state.speed
        throttle = min(1.0, max(0.0, 0.3 * err + 0.35)) if err > 0 else 0.0
        brake = min(1.0, max(0.0, -0.5 * err)) if err < -0.5 else 0.0
        return Control(steer=steer, throttle=throttle, brake=brake)

    def _point_ahead(self, s: float) -> tuple[float, float]:
        for lid in self._path:
            length = self.map.lanes[lid].length
            if s <= length:
                return self._position(lid, s)
            s -= length
        last = self._path[-1]
        return self._position(last, self.map.lanes[last].length)
