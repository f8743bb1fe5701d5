"""OutsideRouteLanesTest (scenario_runner 0.9.10): off-lane and wrong-way driving.

Per step, on the nearest lane centre line of any road (CARLA's
``get_waypoint(project_to_road=True)`` on Driving lanes):

- outside lanes: the distance to it > lane_width / 2 + 1.3 m;
- wrong lane, evaluated when the nearest lane changes: in a junction never; just
  after a junction, when the ego heading differs from the lane's by >= 120 deg;
  elsewhere, a lane-heading jump of 150-210 deg toggles it (onto the opposite lane
  and back).

The route distance covered is accumulated over dense route points passed (window of
the next 3, forward-vector test); the part covered while outside or on a wrong lane
is the wrong distance. At the end, one event with its percentage of the distance
covered (which the lb1 scoring uses as a (1 - p/100) factor on IP).
"""

from __future__ import annotations

import math

import numpy as np

from leaderboard.criteria.base import Infraction, InfractionType, outside_lanes_message
from leaderboard.criteria.lanes import lane_index

ALLOWED_OUT_DISTANCE = 1.3  # [m]
MAX_ALLOWED_VEHICLE_ANGLE = 120.0  # [deg]
MAX_ALLOWED_WAYPOINT_ANGLE = 150.0  # [deg]
WINDOW = 3


def outside_route_lanes(log, road_map, route=None, end=None, lanes=None):
    """The outside-route-lanes summary event of a log.

    Args:
        log: an ``EpisodeLog``.
        road_map: the town's road map.
        route: the dense route (default ``log.route``).
        end: last row judged (inclusive).
        lanes: ``lane_index(road_map).query(log.pos[: end + 1])`` if already
            computed (``judge`` shares one query between the criteria).

    Returns:
        ``(events, flags)``: a list with zero or one ``Infraction`` (data:
        ``distance`` [m], ``percentage`` [%], ``total_distance`` [m]) and the
        ``(T,)`` bool per-row "outside or wrong lane" flags (False after ``end``).
    """
    route = log.route if route is None else route
    n = len(log)
    last = n - 1 if end is None else min(end, n - 1)
    flags = np.zeros(n, dtype=bool)
    if last < 0:
        return [], flags
    pos, yaw = log.pos, log.yaw
    q = lane_index(road_map).query(pos[: last + 1]) if lanes is None else lanes
    outside = q.dist > q.width / 2 + ALLOWED_OUT_DISTANCE
    pts = np.asarray(route.points, dtype=np.float64).reshape(-1, 3)
    ryaw = np.asarray(route.yaw, dtype=np.float64)
    fwd = np.stack([np.cos(ryaw), np.sin(ryaw), np.zeros_like(ryaw)], 1)
    npts = len(pts)
    # Python floats for the per-row loop (the same arithmetic, no numpy calls).
    lanes, junction, qyaw = q.lane.tolist(), q.junction.tolist(), q.yaw.tolist()
    eyaw, out_l = yaw[: last + 1].tolist(), outside.tolist()
    P, F = pts.tolist(), fwd.tolist()  # noqa: N806
    pre_junction, pre_yaw = bool(junction[0]), float(qyaw[0])
    last_lane: int | None = None
    wrong = False
    current = 0
    total = wrong_dist = 0.0
    for i, (x, y, z) in enumerate(pos[: last + 1].tolist()):
        lane = int(lanes[i])
        if junction[i]:
            wrong = False
        elif lane != last_lane:
            if pre_junction:
                a = math.degrees(qyaw[i] - eyaw[i]) % 360.0
                wrong = not (
                    a < MAX_ALLOWED_VEHICLE_ANGLE
                    or a > 360.0 - MAX_ALLOWED_VEHICLE_ANGLE
                )
            else:
                a = math.degrees(pre_yaw - qyaw[i]) % 360.0
                if (
                    MAX_ALLOWED_WAYPOINT_ANGLE
                    <= a
                    <= 360.0 - MAX_ALLOWED_WAYPOINT_ANGLE
                ):
                    wrong = not wrong
                else:
                    wrong = False
        last_lane, pre_junction, pre_yaw = lane, bool(junction[i]), float(qyaw[i])
        bad = bool(out_l[i]) or wrong
        flags[i] = bad
        for k in range(current + 1, min(current + WINDOW + 1, npts)):
            pk, fk = P[k], F[k]
            if (x - pk[0]) * fk[0] + (y - pk[1]) * fk[1] + (z - pk[2]) * fk[2] > 0.0:
                pc = P[current]
                d = math.sqrt(
                    (pk[0] - pc[0]) ** 2 + (pk[1] - pc[1]) ** 2 + (pk[2] - pc[2]) ** 2
                )
                current = k
                total += d
                if bad:
                    wrong_dist += d
    if wrong_dist <= 0.0:
        return [], flags
    pct = wrong_dist / total * 100.0
    ev = Infraction(
        InfractionType.OUTSIDE_ROUTE_LANES_INFRACTION,
        last,
        float(log.t[last]),
        pos[last].copy(),
        outside_lanes_message(wrong_dist, pct),
        {"distance": wrong_dist, "percentage": pct, "total_distance": total},
    )
    return [ev], flags
