"""RunningRedLightTest (scenario_runner 0.9.10) on the road map's lights.

Per step and light: skip the last light run; skip lights whose centre (the mean of
their stop lines' midpoints, standing in for CARLA's trigger volume) is more than
15 m away; skip lights not RED in the log (yellow is no infraction). For each lane
the light controls: if the lane nearest the ego's far tail point is that lane and the
ego points along it, an infraction when the tail segment (0.8 x half-length behind
the centre to half-length + 1 m behind it) crosses the stop line (0.4 x lane width
either side of the lane's end point, across the lane).
"""

from __future__ import annotations

import weakref

import numpy as np

from leaderboard.criteria.base import Infraction, InfractionType, red_light_message
from leaderboard.criteria.lanes import lane_index
from leaderboard.record import RED

DISTANCE_LIGHT = 15.0  # [m]
_SLACK = 1e-6  # [m] pre-filter margin over DISTANCE_LIGHT (rounding)


def _cross(o, a, b) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def segments_intersect(p1, p2, q1, q2) -> bool:
    """True if the closed 2D segments p1-p2 and q1-q2 touch (shapely semantics)."""
    d1, d2 = _cross(q1, q2, p1), _cross(q1, q2, p2)
    d3, d4 = _cross(p1, p2, q1), _cross(p1, p2, q2)
    if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and d1 and d2 and d3 and d4:
        return True

    def on(o, a, b, d):
        return (
            d == 0
            and min(o[0], a[0]) <= b[0] <= max(o[0], a[0])
            and min(o[1], a[1]) <= b[1] <= max(o[1], a[1])
        )

    return (
        on(q1, q2, p1, d1)
        or on(q1, q2, p2, d2)
        or on(p1, p2, q1, d3)
        or on(p1, p2, q2, d4)
    )


def light_geometry(road_map):
    """Per light: ``(centre (3,), [(lane id, line a (2,), line b (2,), dir (2,))])``."""
    out = []
    lines = {sl.lane_id: sl for sl in road_map.stop_lines}
    for tl in road_map.traffic_lights:
        wps = []
        mids = []
        for lid in tl.lanes:
            lane = road_map.lanes[lid]
            end = lane.centerline[-1]
            h = float(lane.heading_at(lane.length))
            f = np.array([np.cos(h), np.sin(h)])
            left = np.array([-f[1], f[0]])
            half = 0.4 * lane.width
            wps.append((lid, end[:2] + half * left, end[:2] - half * left, f))
            sl = lines.get(lid)
            if sl is not None:
                mids.append(np.r_[0.5 * (np.add(sl.start, sl.end)), end[2]])
            else:
                mids.append(end)
        centre = np.mean(mids, axis=0) if mids else np.asarray(tl.position, float)
        out.append((centre, wps))
    return out


_GEOMETRY: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _geometry(road_map) -> tuple[list, np.ndarray, list[int]]:
    """``light_geometry``, the ``(L, 3)`` centres and the lights' lane ids (cached)."""
    hit = _GEOMETRY.get(road_map)
    if hit is None:
        geo = light_geometry(road_map)
        centres = np.array([g[0] for g in geo])
        lanes = [lid for g in geo for lid, *_ in g[1]]
        hit = _GEOMETRY[road_map] = (geo, centres, lanes)
    return hit


def red_lights(log, road_map, end: int | None = None) -> list[Infraction]:
    """Red lights run, in order.

    Args:
        log: an ``EpisodeLog`` (``lights[:, light.id]`` is that light's state).
        road_map: the town's road map.
        end: last row judged (inclusive).
    """
    if not road_map.traffic_lights or log.lights.shape[1] == 0:
        return []
    last = len(log) - 1 if end is None else min(end, len(log) - 1)
    geo, centres, light_lanes = _geometry(road_map)  # centres (L, 3)
    ext = 0.5 * float(log.header.ego_length)
    pos, yaw, lights, t = log.pos, log.yaw, log.lights, log.t
    idx = lane_index(road_map)
    out: list[Infraction] = []
    last_red: int | None = None
    # Rows with a red light about 15 m away (a superset: the exact per-row test
    # below decides), and their tail lanes in one batched query.
    gap = np.linalg.norm(pos[: last + 1, None, :] - centres[None], axis=2)
    red = lights[: last + 1, : len(geo)] == RED
    rows = np.flatnonzero(((gap <= DISTANCE_LIGHT + _SLACK) & red).any(axis=1))
    tail = np.empty((len(rows), 3))
    tail[:, 0] = pos[rows, 0] - (ext + 1.0) * np.cos(yaw[rows])
    tail[:, 1] = pos[rows, 1] - (ext + 1.0) * np.sin(yaw[rows])
    tail[:, 2] = pos[rows, 2]
    tail_lanes = idx.query(tail).lane
    # Only a tail on a light's lane can run it.
    on = np.isin(tail_lanes, light_lanes)
    rows, tail_lanes = rows[on], tail_lanes[on]
    for i, tail_lane in zip(rows.tolist(), tail_lanes.tolist(), strict=True):
        cand = np.flatnonzero((gap[i] <= DISTANCE_LIGHT) & red[i])
        if len(cand) == 0:
            continue
        f = np.array([np.cos(yaw[i]), np.sin(yaw[i])])
        close = pos[i, :2] - 0.8 * ext * f
        far = pos[i, :2] - (ext + 1.0) * f
        for li in cand:
            if last_red is not None and int(li) == last_red:
                continue
            for lid, a, b, d in geo[li][1]:
                if tail_lane != lid or float(f @ d) <= 0.0:
                    continue
                if segments_intersect(close, far, a, b):
                    tl = road_map.traffic_lights[int(li)]
                    out.append(
                        Infraction.located(
                            InfractionType.TRAFFIC_LIGHT_INFRACTION,
                            i,
                            float(t[i]),
                            tl.position,
                            red_light_message(tl.id, tl.position),
                            id=tl.id,
                            time=float(t[i]),
                            lane=lid,
                        )  # fmt: skip
                    )
                    last_red = int(li)
                    break
    return out
