"""RunningStopTest (scenario_runner 0.9.10) on the road map's stop signs.

A sign (within 50 m of the ego) affects the ego when the ego or one of the 20 points
1 m apart ahead of it lies inside the sign's trigger box; mjtown takes those points
on the dense route after the ego's route index (CARLA walks the map lane with
``waypoint.next(1.0)``: the same points while the ego is on its route). Signs are
only scanned while the ego points along its lane. Once a sign is targeted: the stop
counts when the speed (velocity norm) drops below 0.1 m/s; the ego "entered" when its
position is in the box; when it is no longer affected, an infraction if it entered
without stopping; then the sign is released.
"""

from __future__ import annotations

import numpy as np

from leaderboard.criteria.base import Infraction, InfractionType, stop_message
from leaderboard.criteria.blocked import speed_norm
from leaderboard.criteria.lanes import lane_index

PROXIMITY_THRESHOLD = 50.0  # [m]
SPEED_THRESHOLD = 0.1  # [m/s]
WAYPOINT_STEP = 1.0  # [m] (the dense route's spacing)
MULTI_STEP = 20
_SLACK = 1e-6  # [m] pre-filter margin over PROXIMITY_THRESHOLD (rounding)


def inside_box(points: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """Strictly-inside test of ``(K, 2)`` points in the rectangle ``corners (4, 2)``.

    CARLA's ``point_inside_boundingbox``: with A, B, D the corners 0, 1, 3,
    ``0 < AM.AB < AB.AB`` and ``0 < AM.AD < AD.AD``.
    """
    c = np.asarray(corners, dtype=np.float64)
    a, ab, ad = c[0], c[1] - c[0], c[3] - c[0]
    am = np.asarray(points, dtype=np.float64).reshape(-1, 2) - a
    u, v = am @ ab, am @ ad
    return (u > 0) & (u < ab @ ab) & (v > 0) & (v < ad @ ad)


def stop_signs(
    log, road_map, route=None, route_index=None, end=None, lanes=None
) -> list[Infraction]:
    """Stop signs run, in order.

    Args:
        log: an ``EpisodeLog``.
        road_map: the town's road map.
        route: the dense route (default ``log.route``).
        route_index: ``(T,)`` route index per row (``route_completion``'s); default
            computed.
        end: last row judged (inclusive).
        lanes: ``lane_index(road_map).query(log.pos[: end + 1])`` if already
            computed (``judge`` shares one query between the criteria).
    """
    signs = road_map.stop_signs
    if not signs:
        return []
    route = log.route if route is None else route
    last = len(log) - 1 if end is None else min(end, len(log) - 1)
    if route_index is None:
        from leaderboard.criteria.route_completion import route_completion

        route_index = route_completion(log, route, last)[2]
    pts = np.asarray(route.points, dtype=np.float64).reshape(-1, 3)
    sign_xyz = np.array([s.position for s in signs], dtype=np.float64)
    pos, yaw, t = log.pos, log.yaw, log.t
    speed = speed_norm(log.vel)
    idx = lane_index(road_map)
    if last < 0:
        lane_yaw = np.zeros(0)
    else:
        lane_yaw = (idx.query(pos[: last + 1]) if lanes is None else lanes).yaw

    def affected(i: int, s: int) -> bool:
        if np.linalg.norm(sign_xyz[s] - pos[i]) > PROXIMITY_THRESHOLD:
            return False
        k = int(max(route_index[i], 0))
        ahead = pts[k + 1 : k + 1 + MULTI_STEP, :2]
        cand = np.vstack([pos[i, :2][None], ahead])
        return bool(inside_box(cand, signs[s].trigger).any())

    # Rows with a sign about 50 m away (a superset: ``affected`` decides).
    gap = np.linalg.norm(pos[: last + 1, None, :] - sign_xyz[None], axis=2)
    near = gap <= PROXIMITY_THRESHOLD + _SLACK  # (T, S)
    near_any = near.any(axis=1)

    out: list[Infraction] = []
    target: int | None = None
    stopped = entered = False
    for i in range(last + 1):
        if target is None:
            if not near_any[i]:
                continue
            if np.cos(yaw[i] - lane_yaw[i]) > 0:  # ignore all on a wrong lane
                for s in np.flatnonzero(near[i]).tolist():
                    if affected(i, s):
                        target = s
                        break
            continue
        if not stopped and speed[i] < SPEED_THRESHOLD:
            stopped = True
        if not entered and inside_box(pos[i, :2], signs[target].trigger)[0]:
            entered = True
        if not affected(i, target):
            if entered and not stopped:
                sg = signs[target]
                out.append(
                    Infraction.located(
                        InfractionType.STOP_INFRACTION,
                        i,
                        float(t[i]),
                        sg.position,
                        stop_message(sg.id, sg.position),
                        id=sg.id,
                        time=float(t[i]),
                    )  # fmt: skip
                )
            target, stopped, entered = None, False, False
    return out
