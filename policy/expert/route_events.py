"""What the expert's route passes: stop lines, stop-sign boxes, junction entries.

Stop lines carry their light; junction entries the connectors that cross the
route's own.

Built once per route from the road map (and the NPC lane graph's setbacks and
conflicts where traffic runs). Arc lengths are along the dense route [m].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from policy.expert.hazards import geometry as G


@dataclass
class RouteEvents:
    """What the dense route passes.

    Attributes:
        light_id: ``(E,)`` light ids of the stop lines the route crosses.
        light_s: ``(E,)`` route arc length of each stop line [m].
        sign_id: ``(F,)`` stop-sign ids, one per visit of a trigger box.
        sign_quad: ``(F, 4, 2)`` trigger boxes [m].
        sign_s: ``(F,)`` arc length of the first route point in the box [m].
        sign_xy: ``(F, 2)`` box centres [m].
        entry_s: ``(J,)`` arc length where the route enters a junction [m].
        entry_gap: ``(J,)`` stop point before that entry [m].
        entry_conf: J ``(n_lanes,)`` bool masks: connectors conflicting with ours.
    """

    light_id: np.ndarray
    light_s: np.ndarray
    sign_id: np.ndarray
    sign_quad: np.ndarray
    sign_s: np.ndarray
    sign_xy: np.ndarray
    entry_s: np.ndarray
    entry_gap: np.ndarray
    entry_conf: list


def route_events(road_map, route, traffic, light_gap: float) -> RouteEvents:
    """Stop lines with lights, stop-sign boxes and junction entries along ``route``.

    Args:
        road_map: the town's ``RoadMap``.
        route: the dense route (``scenarios.routes.planner.DenseRoute``).
        traffic: the world's traffic (its lane graph), or None.
        light_gap: least stop point before a junction entry [m].
    """
    rm, r = road_map, route
    lane_light = {ln: t.id for t in rm.traffic_lights for ln in t.lanes}
    line_of = {sl.lane_id: sl for sl in rm.stop_lines}
    lanes = np.asarray(r.lanes)
    ends = np.flatnonzero(lanes[1:] != lanes[:-1])  # last index on a lane
    lid, ls = [], []
    for e in ends:
        lane = int(lanes[e])
        nxt = rm.lanes[int(lanes[e + 1])]
        if lane not in lane_light or nxt.junction_id < 0:
            continue
        sl = line_of.get(lane)
        if sl is not None:
            mid = 0.5 * (np.asarray(sl.start) + np.asarray(sl.end))
        else:
            mid = rm.lanes[lane].centerline[-1, :2]
        h = float(r.yaw[e])
        along = (mid[0] - r.points[e, 0]) * math.cos(h) + (
            mid[1] - r.points[e, 1]
        ) * math.sin(h)
        lid.append(lane_light[lane])
        ls.append(float(r.s_cum[e]) + along)
    sid, quads, ss, cxy = [], [], [], []
    route_lanes = set(lanes.tolist())
    pts = r.points[:, :2]
    for sign in rm.stop_signs:
        if not route_lanes.intersection(sign.lanes):
            continue
        quad = np.asarray(sign.trigger, dtype=np.float64)[:, :2]
        inside = G.points_in_quads(pts, quad[None])[0]
        inside &= np.isin(lanes, sign.lanes)
        if not inside.any():
            continue
        # one event per visit (a route may pass a box twice)
        idx = np.flatnonzero(inside)
        starts = idx[np.r_[True, np.diff(idx) > 1]]
        for i0 in starts:
            sid.append(sign.id)
            quads.append(quad)
            ss.append(float(r.s_cum[i0]))
            cxy.append(quad.mean(0))
    es, eg, ec = [], [], []
    graph = None if traffic is None else traffic.vehicles.graph
    for e in ends:
        lane, nxt = int(lanes[e]), int(lanes[e + 1])
        if rm.lanes[lane].junction_id >= 0 or rm.lanes[nxt].junction_id < 0:
            continue
        conns = [nxt]
        j = e + 1
        while j + 1 < len(lanes) and rm.lanes[int(lanes[j + 1])].junction_id >= 0:
            j += 1
            if int(lanes[j]) != conns[-1]:
                conns.append(int(lanes[j]))
        h = float(r.yaw[e])
        end = rm.lanes[lane].centerline[-1, :2]
        along = (end[0] - r.points[e, 0]) * math.cos(h) + (
            end[1] - r.points[e, 1]
        ) * math.sin(h)
        es.append(float(r.s_cum[e]) + along)
        gap = light_gap
        if graph is not None:
            gap = max(gap, float(graph.setback[lane]))
            ec.append(graph.conflict[conns].any(0))
        else:
            ec.append(np.zeros(len(rm.lanes), dtype=bool))
        eg.append(gap)
    order = np.argsort(ss, kind="stable")
    return RouteEvents(
        light_id=np.asarray(lid, dtype=np.int64),
        light_s=np.asarray(ls),
        sign_id=np.asarray(sid, dtype=np.int64)[order],
        sign_quad=np.asarray(quads).reshape(-1, 4, 2)[order],
        sign_s=np.asarray(ss)[order],
        sign_xy=np.asarray(cxy).reshape(-1, 2)[order],
        entry_s=np.asarray(es),
        entry_gap=np.asarray(eg),
        entry_conf=ec,
    )
