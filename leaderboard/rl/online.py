"""The leaderboard's infraction criteria, one control step at a time.

``leaderboard.criteria`` judges a finished ``EpisodeLog`` in batch. A learner needs
the same events as they happen: ``OnlineInfractions.update`` takes the row just
appended and returns the events counted on it. Each tracker runs the per-row rule
of its batch criterion with the same arithmetic on the same logged values, so an
event is reported on the very row where ``criteria.judge`` places it (tested on
scripted drives):

- collisions (``criteria.collision``: 3 m / 5 m / 5 s debouncing);
- red lights (``criteria.red_light``: the tail segment crossing a red stop line);
- stop signs (``criteria.stop_sign``: entered the trigger box without stopping);
- outside route lanes / wrong lane (``criteria.outside_lanes``): per row the route
  distance covered and the part covered while outside, so the scored route
  completion ``RC_dist x (1 - wrong / covered)`` is known at every step.

The route-ending criteria (completion, deviation, blocked, timeout) stay with the
leaderboard's own ``criteria.OnlineMonitor``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from leaderboard.criteria import collision as col
from leaderboard.criteria import outside_lanes as ol
from leaderboard.criteria import red_light as rl
from leaderboard.criteria import stop_sign as ss
from leaderboard.criteria.base import InfractionType
from leaderboard.criteria.lanes import _GRID, _REACH, LaneIndex, lane_index
from leaderboard.record import RED


class PointLaneQuery:
    """``LaneIndex.query`` of one point at a time, with cached grid candidates.

    Gives exactly ``LaneIndex.query(p)``'s lane, distance, heading, width and
    junction flag (the same candidate set, the same ``_nearest_many`` arithmetic
    and fallback) at a fraction of the per-call cost.

    Args:
        index: the town's ``LaneIndex``.
    """

    def __init__(self, index: LaneIndex) -> None:
        self.index = index
        self._cand: dict[tuple[int, int, int, int], np.ndarray] = {}

    def __call__(self, p: np.ndarray) -> tuple[int, float, float, float, bool]:
        """``(lane, dist [m], yaw [rad], width [m], junction)`` of a ``(3,)`` point."""
        ix = self.index
        p = np.asarray(p, dtype=np.float64).reshape(1, 3)
        x, y = float(p[0, 0]), float(p[0, 1])
        key = (
            math.floor((x - _REACH - 2.0) / _GRID),
            math.floor((y - _REACH - 2.0) / _GRID),
            math.floor((x + _REACH + 2.0) / _GRID),
            math.floor((y + _REACH + 2.0) / _GRID),
        )
        k = self._cand.get(key)
        if k is None:
            k = self._cand[key] = ix._candidates_block(np.asarray(key))
        j, _, dd = ix._nearest_many(p, k)
        seg, dist = int(j[0]), float(dd[0])
        if k is not ix._all and dist > _REACH:
            seg, _, dist = ix._nearest_one(p[0], ix._all)
        lane = int(ix.lane[seg])
        return (
            lane,
            dist,
            float(ix.yaw[seg]),
            float(ix.width[lane]),
            bool(ix.junction[lane]),
        )


_TOWNS: dict[int, dict] = {}


def _town(road_map) -> dict:
    """Per road map (cached): the point lane query and the lights' geometry."""
    hit = _TOWNS.get(id(road_map))
    if hit is not None and hit["road_map"] is road_map:
        return hit
    geo = rl.light_geometry(road_map) if road_map.traffic_lights else []
    hit = _TOWNS[id(road_map)] = {
        "road_map": road_map,
        "query": PointLaneQuery(lane_index(road_map)),
        "geo": geo,
        "centres": np.array([g[0] for g in geo]) if geo else np.zeros((0, 3)),
        "light_lanes": {lid for g in geo for lid, *_ in g[1]},
    }
    return hit


@dataclass
class StepEvents:
    """What the criteria counted on one row.

    Attributes:
        events: infraction types counted on this row, in criterion order.
        covered: route distance covered on this row [m] (outside-lanes tracker).
        wrong: the part of ``covered`` driven outside the route lanes [m].
        outside: the row is outside its lane or on a wrong lane.
    """

    events: list[InfractionType] = field(default_factory=list)
    covered: float = 0.0
    wrong: float = 0.0
    outside: bool = False


class OnlineInfractions:
    """Every counted infraction of a route, row by row (see the module docstring).

    Args:
        route: the dense route.
        road_map: the town's road map.
        ego_length: ego length [m] (the log header's ``ego_length``).
    """

    def __init__(self, route, road_map, ego_length: float) -> None:
        self.route = route
        self.road_map = road_map
        town = _town(road_map)
        self.query = town["query"]
        self.ext = 0.5 * float(ego_length)
        # red lights
        self.geo, self.centres = town["geo"], town["centres"]
        self.light_lanes = town["light_lanes"]
        # stop signs
        self.signs = road_map.stop_signs
        self.sign_xyz = (
            np.array([s.position for s in self.signs], dtype=np.float64)
            if self.signs
            else np.zeros((0, 3))
        )
        self.pts = np.asarray(route.points, dtype=np.float64).reshape(-1, 3)
        ryaw = np.asarray(route.yaw, dtype=np.float64)
        fwd = np.stack([np.cos(ryaw), np.sin(ryaw), np.zeros_like(ryaw)], 1)
        self._P, self._F = self.pts.tolist(), fwd.tolist()
        self.reset()

    def reset(self) -> None:
        """Forget everything (a new episode on the same route)."""
        self.row = -1
        # collisions
        self.registered: list[np.ndarray] = []
        self.last_id: str | None = None
        self.collision_time = 0.0
        # red lights
        self.last_red: int | None = None
        # stop signs
        self.target: int | None = None
        self.stopped = self.entered = False
        # outside lanes
        self.pre_junction = False
        self.pre_yaw = 0.0
        self.last_lane: int | None = None
        self.wrong = False
        self.current = 0
        self.total = 0.0
        self.wrong_dist = 0.0
        self.counts: dict[InfractionType, int] = {}

    @property
    def outside_percentage(self) -> float:
        """Share of the covered route driven outside the route lanes so far [%]."""
        return self.wrong_dist / self.total * 100.0 if self.wrong_dist > 0 else 0.0

    def update(
        self,
        t: float,
        pos: np.ndarray,
        yaw: float,
        vel: np.ndarray,
        lights: np.ndarray | None,
        contact_classes: np.ndarray | None,
        contact_actors: list[str] | None,
        route_index: int,
    ) -> StepEvents:
        """Judge the row just logged.

        Args:
            t: sim time [s].
            pos: ``(3,)`` ego position [m] as logged.
            yaw: ego heading [rad].
            vel: ``(3,)`` velocity [m/s].
            lights: ``(L,)`` light states as logged (None without lights).
            contact_classes: ``(K,)`` semantic classes of this row's contacts.
            contact_actors: ``(K,)`` actor ids of this row's contacts.
            route_index: the ``OnlineMonitor``'s dense-route index after this row.
        """
        self.row += 1
        out = StepEvents()
        lane, dist, qyaw, width, junction = self.query(pos)
        self._collisions(t, pos, contact_classes, contact_actors, out)
        if lights is not None and len(self.geo):
            self._red_lights(pos, yaw, lights, out)
        if self.signs:
            self._stop_signs(pos, yaw, vel, qyaw, route_index, out)
        self._outside(pos, yaw, lane, dist, qyaw, width, junction, out)
        for e in out.events:
            self.counts[e] = self.counts.get(e, 0) + 1
        return out

    # ---------------------------------------------------------------- criteria
    def _collisions(self, t, pos, classes, actors, out: StepEvents) -> None:
        ego = pos[:2]
        if self.registered:
            self.registered = [
                p
                for p in self.registered
                if np.hypot(*(ego - p)) <= col.MAX_AREA_OF_COLLISION
            ]
        if self.last_id is not None and t - self.collision_time > col.MAX_ID_TIME:
            self.last_id = None
        if classes is None or not len(classes):
            return
        for cls, actor in zip(classes, actors, strict=True):
            actor = str(actor)
            kind = col.collision_type(int(cls))
            if self.last_id is not None and actor == self.last_id:
                continue
            if any(
                np.hypot(*(pos[:2] - p)) <= col.MIN_AREA_OF_COLLISION
                for p in self.registered
            ):
                continue
            if kind is None:
                continue
            self.collision_time = float(t)
            out.events.append(kind)
            self.registered.append(np.array(pos[:2], dtype=np.float64))
            if not actor.startswith("static:"):
                self.last_id = actor

    def _red_lights(self, pos, yaw, lights, out: StepEvents) -> None:
        gap = np.linalg.norm(pos[None, :] - self.centres, axis=1)
        red = lights[: len(self.geo)] == RED
        if not ((gap <= rl.DISTANCE_LIGHT + rl._SLACK) & red).any():
            return
        tail = np.array(
            [
                pos[0] - (self.ext + 1.0) * np.cos(yaw),
                pos[1] - (self.ext + 1.0) * np.sin(yaw),
                pos[2],
            ]
        )
        tail_lane = self.query(tail)[0]
        if tail_lane not in self.light_lanes:
            return
        cand = np.flatnonzero((gap <= rl.DISTANCE_LIGHT) & red)
        if len(cand) == 0:
            return
        f = np.array([np.cos(yaw), np.sin(yaw)])
        close = pos[:2] - 0.8 * self.ext * f
        far = pos[:2] - (self.ext + 1.0) * f
        for li in cand:
            if self.last_red is not None and int(li) == self.last_red:
                continue
            for lid, a, b, d in self.geo[li][1]:
                if tail_lane != lid or float(f @ d) <= 0.0:
                    continue
                if rl.segments_intersect(close, far, a, b):
                    out.events.append(InfractionType.TRAFFIC_LIGHT_INFRACTION)
                    self.last_red = int(li)
                    break

    def _affected(self, pos, s: int, route_index: int) -> bool:
        if np.linalg.norm(self.sign_xyz[s] - pos) > ss.PROXIMITY_THRESHOLD:
            return False
        k = int(max(route_index, 0))
        ahead = self.pts[k + 1 : k + 1 + ss.MULTI_STEP, :2]
        cand = np.vstack([pos[:2][None], ahead])
        return bool(ss.inside_box(cand, self.signs[s].trigger).any())

    def _stop_signs(self, pos, yaw, vel, lane_yaw, route_index, out) -> None:
        if self.target is None:
            gap = np.linalg.norm(pos[None, :] - self.sign_xyz, axis=1)
            near = gap <= ss.PROXIMITY_THRESHOLD + ss._SLACK
            if not near.any():
                return
            if np.cos(yaw - lane_yaw) > 0:
                for s in np.flatnonzero(near).tolist():
                    if self._affected(pos, s, route_index):
                        self.target = s
                        break
            return
        speed = float(np.sqrt((np.asarray(vel, dtype=np.float64) ** 2).sum()))
        if not self.stopped and speed < ss.SPEED_THRESHOLD:
            self.stopped = True
        trig = self.signs[self.target].trigger
        if not self.entered and ss.inside_box(pos[:2], trig)[0]:
            self.entered = True
        if not self._affected(pos, self.target, route_index):
            if self.entered and not self.stopped:
                out.events.append(InfractionType.STOP_INFRACTION)
            self.target, self.stopped, self.entered = None, False, False

    def _outside(self, pos, yaw, lane, dist, qyaw, width, junction, out) -> None:
        if self.row == 0:
            self.pre_junction, self.pre_yaw = junction, qyaw
        if junction:
            self.wrong = False
        elif lane != self.last_lane:
            if self.pre_junction:
                a = math.degrees(qyaw - yaw) % 360.0
                self.wrong = not (
                    a < ol.MAX_ALLOWED_VEHICLE_ANGLE
                    or a > 360.0 - ol.MAX_ALLOWED_VEHICLE_ANGLE
                )
            else:
                a = math.degrees(self.pre_yaw - qyaw) % 360.0
                if (
                    ol.MAX_ALLOWED_WAYPOINT_ANGLE
                    <= a
                    <= 360.0 - ol.MAX_ALLOWED_WAYPOINT_ANGLE
                ):
                    self.wrong = not self.wrong
                else:
                    self.wrong = False
        self.last_lane, self.pre_junction, self.pre_yaw = lane, junction, qyaw
        outside = dist > width / 2 + ol.ALLOWED_OUT_DISTANCE
        bad = bool(outside) or self.wrong
        out.outside = bad
        x, y, z = (float(v) for v in pos)
        P, F = self._P, self._F  # noqa: N806
        cur = self.current
        for k in range(cur + 1, min(cur + ol.WINDOW + 1, len(P))):
            pk, fk = P[k], F[k]
            if (x - pk[0]) * fk[0] + (y - pk[1]) * fk[1] + (z - pk[2]) * fk[2] > 0.0:
                pc = P[self.current]
                d = math.sqrt(
                    (pk[0] - pc[0]) ** 2 + (pk[1] - pc[1]) ** 2 + (pk[2] - pc[2]) ** 2
                )
                self.current = k
                self.total += d
                out.covered += d
                if bad:
                    self.wrong_dist += d
                    out.wrong += d
