"""What NPC vehicles brake for besides each other: egos, pedestrians, static boxes.

Egos and pedestrians (where they are and where they will be in 1 s and 2 s) and
static obstacles (``set_static``: props, broken-down vehicles) block lane
centre-line points of a (half-width class, lane) table (``geometry.HW_CLASS``)
found through a 4 m grid (``LaneGraph.points_near``); ``find`` gives each
vehicle the gap to the first blocked point on its path lanes and its speed.
Functions of the ``Vehicles`` (``veh``), split out of ``sim.traffic.vehicles``.
"""

from __future__ import annotations

import numpy as np

from sim.traffic import geometry, lane_change

OBSTACLE_RANGE = 80.0  # egos and pedestrians farther ahead on the path are ignored [m]
EGO_LENGTH, EGO_WIDTH = 4.9, 2.1  # sim.car_constants
# An ego about to enter a junction holds the connectors after its lane: moving
# faster than ENTRY_SPEED [m/s] with its front within v^2 / (2 ENTRY_DECEL) +
# ENTRY_MARGIN [m] of the lane end (its braking distance, and a little).
ENTRY_SPEED = 1.0
ENTRY_DECEL = 3.0  # [m/s^2]
ENTRY_MARGIN = 2.0  # [m]
_ALIGN = np.cos(np.radians(35.0))  # lane heading within this of the ego's yaw


def set_static(veh, xyz, yaw, length, width) -> None:
    """Static boxes that block lanes (props, broken-down vehicles).

    NPCs stop behind them (as for a standing pedestrian) or pass them by a
    neighbour lane (``lane_change``); they stay across ``reset``. An empty
    ``xyz`` removes them.

    Args:
        veh: the ``Vehicles``.
        xyz: ``(K, 3)`` box centres at road level [m].
        yaw: ``(K,)`` headings [rad].
        length: ``(K,)`` box lengths [m].
        width: ``(K,)`` box widths [m].
    """
    xyz = np.asarray(xyz, dtype=np.float64).reshape(-1, 3)
    yaw = np.asarray(yaw, dtype=np.float64).reshape(-1)
    length = np.broadcast_to(np.asarray(length, dtype=np.float64), yaw.shape)
    width = np.broadcast_to(np.asarray(width, dtype=np.float64), yaw.shape)
    pts, ds = [], []
    for k in range(len(xyz)):
        half = (0.5 * float(length[k]), 0.5 * float(width[k]))
        _, pt, d = geometry.ego_points(veh.graph, xyz[k : k + 1], yaw[k : k + 1], half)
        pts.append(pt)
        ds.append(d)
    veh._static_hits = (np.concatenate(pts), np.concatenate(ds)) if pts else None
    veh._table = None


def table(veh, egos, peds) -> None:
    """Sorted table of the lane points that egos and pedestrians block.

    Each covered centre-line point (``geometry.ego_points``, ``ped_points``;
    pedestrians where they are and where they will be in 1 s and 2 s) enters
    once per vehicle half-width class it blocks, keyed by
    ``(class * n_lanes + lane) * _BIG + s``. Pedestrian entries are reused
    while the pedestrians have not moved, ego entries while the egos have not.
    """
    g = veh.graph
    ekey = tuple(
        (
            round(float(e.position[0]), 3),
            round(float(e.position[1]), 3),
            round(float(e.yaw), 4),
            round(float(e.speed), 2),
        )
        for e in egos
    )
    if ekey != veh._ego_key:
        veh._ego_key = ekey
        if egos:
            pos = np.array([e.position for e in egos], dtype=np.float64)
            yaw = np.array([e.yaw for e in egos], dtype=np.float64)
            q, pt, d = geometry.ego_points(
                g, pos, yaw, (0.5 * EGO_LENGTH, 0.5 * EGO_WIDTH)
            )
            veh._ego_hits = (pt, d, q)
            lanes = g.pt_lane[pt[d <= 0.0]]
            under = lanes[g.is_conn[lanes]]
            veh.ego_connectors = np.unique(
                np.concatenate([under, _entering(g, egos, q, pt, d, yaw)])
            )
        else:
            veh._ego_hits = None
            veh.ego_connectors = np.zeros(0, dtype=np.int64)
        veh._table = None
    pp = None
    if peds is not None and len(getattr(peds, "pos", ())):
        pp = peds.pos
    if pp is None:
        if veh._ped_pos is not None:
            veh._ped_pos, veh._ped_hits, veh._table = None, None, None
    elif veh._ped_pos is None or not np.array_equal(pp, veh._ped_pos):
        veh._ped_pos = np.array(pp, dtype=np.float64)
        veh._ped_hits = _ped_points(veh, veh._ped_pos, peds)
        veh._table = None
    if veh._table is None:
        veh._table = _build(veh, egos)


def _entering(g, egos, q, pt, d, yaw) -> np.ndarray:
    """Connectors after the lane of each ego about to enter a junction.

    An ego moving faster than ``ENTRY_SPEED`` whose box covers a lane into a
    junction (heading within 35 degrees of the lane's) with its front within
    its braking distance (``ENTRY_DECEL``) plus ``ENTRY_MARGIN`` of the lane end
    holds every connector from that lane end (which one its route takes is
    not known here).

    Args:
        g: the ``LaneGraph``.
        egos: ``VehicleState`` of every ego.
        q: ``(H,)`` ego index of each covered point (``geometry.ego_points``).
        pt: ``(H,)`` the points (indices into ``g.pts``).
        d: ``(H,)`` their distance to the ego's box [m] (<= 0: under it).
        yaw: ``(E,)`` ego headings [rad].

    Returns:
        ``(K,)`` connector lane ids (may repeat).
    """
    speed = np.array([abs(float(e.speed)) for e in egos])
    on = (d <= 0.0) & (speed[q] > ENTRY_SPEED)
    if not np.count_nonzero(on):
        return np.zeros(0, dtype=np.int64)
    q, pt = q[on], pt[on]
    lane = g.pt_lane[pt]
    v = speed[q]
    # A covered point within braking distance of its lane's end: then so is
    # the front (the farthest covered point).
    near = g.length[lane] - g.pt_s[pt] <= v * v / (2.0 * ENTRY_DECEL) + ENTRY_MARGIN
    near &= g.enters_junction[lane]
    if not np.count_nonzero(near):
        return np.zeros(0, dtype=np.int64)
    q, pt, lane = q[near], pt[near], lane[near]
    dp = g._dp[pt, :2]
    along = dp[:, 0] * np.cos(yaw[q]) + dp[:, 1] * np.sin(yaw[q])
    ok = along > _ALIGN * np.hypot(dp[:, 0], dp[:, 1])
    succ = g.succ[np.unique(lane[ok])].ravel()
    return succ[succ >= 0]


def _ped_points(veh, pp: np.ndarray, peds):
    m = len(pp)
    pv = np.asarray(getattr(peds, "vel", np.zeros((m, 2))), dtype=np.float64)
    q = np.empty((3 * m, 3))
    q[:m] = pp
    q[m:, 2] = np.tile(pp[:, 2], 2)
    q[m : 2 * m, :2] = pp[:, :2] + pv
    q[2 * m :, :2] = pp[:, :2] + 2.0 * pv
    q = q[veh.graph.on_road(q)]
    if len(q) == 0:
        return None
    return geometry.ped_points(veh.graph, q)


def _build(veh, egos):
    """Per (class, lane): nearest and farthest blocked arc length, and who.

    Returns ``(first, last, who, ego_vel)``: ``(C * n_lanes,)`` min and max
    ``s`` [m] of blocked points (inf / -inf where none), the ego index of the
    row (-1: a pedestrian, then speed 0) and ``(E, 2)`` ego velocities.
    """
    g = veh.graph
    rows, ss, who = [], [], []
    if veh._ego_hits is not None:
        pt, d, q = veh._ego_hits
        rows.append(d)
        ss.append(pt)
        who.append(q)
    for hits in (veh._ped_hits, veh._static_hits):
        if hits is not None:
            pt, d = hits
            rows.append(d)
            ss.append(pt)
            who.append(np.full(len(pt), -1))
    if len(rows) > 1:
        d, pt, w = (np.concatenate(x) for x in (rows, ss, who))
    elif rows:
        d, pt, w = rows[0], ss[0], who[0]
    else:
        return None
    if len(pt) == 0:
        return None
    # A point blocking class c blocks every wider class too.
    m = d[None] < geometry.HW_CLASS[:, None]  # (C, H)
    row = (veh._cls_base + g.pt_lane[pt][None])[m]
    es = np.broadcast_to(g.pt_s[pt], m.shape)[m]
    w = np.broadcast_to(w, m.shape)[m]
    first, last, owner = veh._first, veh._last, veh._owner
    old = veh._rows_set
    first[old], last[old], owner[old] = np.inf, -np.inf, -2
    np.minimum.at(first, row, es)
    np.maximum.at(last, row, es)
    owner[row] = w  # egos first, pedestrians (-1, speed 0) last: they win
    veh._rows_set = row
    vel = np.array([e.velocity[:2] for e in egos], dtype=np.float64)
    return first, last, owner, vel.reshape(-1, 2)


def find(veh, egos, peds, cum) -> tuple[np.ndarray, np.ndarray]:
    """Gap [m] and speed [m/s] of the first ego or pedestrian on the path.

    The gap is from the front to the first blocked lane point on the path
    lanes (within ``OBSTACLE_RANGE``); the speed is the ego's along our
    heading (0 for pedestrians). On the current lane only points ahead of
    the front (less 0.5 m) count; where a lane has blocked points both behind
    and ahead of it, the gap is 0 (conservative).
    """
    table(veh, egos, peds)
    tab = veh._table
    n = veh.n
    if tab is None:
        return np.full(n, np.inf), np.zeros(n)
    first, last, owner, vel = tab
    front = veh.s + veh._half
    qrow = veh._cls_row + veh.path  # (N, P)
    gk = first[qrow] + cum
    f0 = gk[:, 0]
    here = f0 < front - 0.5
    if np.count_nonzero(here):
        ahead = last[qrow[:, 0]] >= front - 0.5
        f0[here] = np.where(ahead[here], front[here], np.inf)
    k = gk.argmin(1)
    ar = veh._ar
    gap = gk[ar, k] - front
    np.maximum(gap, 0.0, out=gap)
    if veh.lc.n_changing:
        lane_change.old_lane_obstacles(veh, first, last, gap)
    gap[gap > OBSTACLE_RANGE] = np.inf
    who = owner[qrow[ar, k]]
    e = who >= 0
    if not np.count_nonzero(e):
        return gap, veh._zeros.copy()
    w = vel[np.maximum(who, 0)]
    ve = w[:, 0] * np.cos(veh.yaw) + w[:, 1] * np.sin(veh.yaw)
    return gap, np.where(e & (gap < np.inf), np.maximum(ve, 0.0), 0.0)
