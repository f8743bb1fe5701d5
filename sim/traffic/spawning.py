"""Where NPC vehicles start and respawn: free spots away from (and unseen by) egos.

Initial placement takes the road map's spawn points in random order (then random
positions along lanes outside junctions if those run out), keeps ``ego_clearance``
from every ego and never overlaps another vehicle (boxes inflated by 3 m in length
and 0.4 m in width). A vehicle stuck for ``stuck_time`` (less than
``stuck_progress`` of progress, not counting red lights; or parked because nothing
was free) is moved only where it cannot be seen going and coming: it must be outside
every ego's forward camera cone (``view_half_angle``, within ``view_range``) and
farther than ``removal_clearance``; it reappears only at a spawn point farther than
``respawn_clearance`` from every ego and outside every cone, clear of every vehicle
(boxes inflated by 20 m in length).
"""

from __future__ import annotations

import numpy as np

from sim.traffic.geometry import box_corners, boxes_overlap

_CHECK_EVERY = 1.0  # respawn checks per simulated second
_SPAWN_PAD = (3.0, 0.4)  # box inflation at the start (length, width) [m]
_RESPAWN_PAD = (20.0, 0.4)  # box inflation for respawns: room for approaching cars


def _candidate_poses(veh, lanes: np.ndarray, s: np.ndarray):
    g = veh.graph
    xyz = g.xyz(lanes, s)
    ahead = g.xyz(lanes, s + 0.5)
    behind = g.xyz(lanes, s - 0.5)
    d = ahead - behind
    return xyz, np.arctan2(d[:, 1], d[:, 0])


def _visible(veh, xy: np.ndarray, egos) -> np.ndarray:
    """``(K,)`` bool: a point is near an ego or in its forward camera cone."""
    cfg = veh.config
    vis = np.zeros(len(xy), dtype=bool)
    for e in egos:
        p = np.asarray(e.position, dtype=np.float64)[:2]
        rel = xy - p
        dist = np.hypot(rel[:, 0], rel[:, 1])
        bearing = np.arctan2(rel[:, 1], rel[:, 0]) - e.yaw
        bearing = (bearing + np.pi) % (2 * np.pi) - np.pi
        vis |= dist < cfg.respawn_clearance
        vis |= (dist < cfg.view_range) & (np.abs(bearing) < cfg.view_half_angle)
    return vis


def _removable(veh, xy: np.ndarray, egos) -> np.ndarray:
    """``(K,)`` bool: a vehicle here may vanish unseen.

    Outside every ego's forward camera cone (within ``view_range``) and farther
    than ``removal_clearance`` from every ego: a stuck queue behind a parked ego
    can be cleared, except the vehicle right behind it.
    """
    cfg = veh.config
    ok = np.ones(len(xy), dtype=bool)
    for e in egos:
        p = np.asarray(e.position, dtype=np.float64)[:2]
        rel = xy - p
        dist = np.hypot(rel[:, 0], rel[:, 1])
        bearing = np.arctan2(rel[:, 1], rel[:, 0]) - e.yaw
        bearing = (bearing + np.pi) % (2 * np.pi) - np.pi
        ok &= dist > cfg.removal_clearance
        ok &= (dist >= cfg.view_range) | (np.abs(bearing) >= cfg.view_half_angle)
    return ok


def _fits(veh, lane: int, s: float, i: int) -> float | None:
    """Arc length at which vehicle ``i`` lies wholly on ``lane`` near ``s``."""
    g = veh.graph
    half = 0.5 * veh.length[i]
    lo, hi = half + 0.5, g.length[lane] - half - 1.0
    if hi < lo:
        return None
    return float(np.clip(s, lo, hi))


def _free(veh, xy, yaw, i, corners, mask, pad) -> bool:
    if not mask.any():
        return True
    box = box_corners(
        xy[None],
        np.array([yaw]),
        veh.length[i : i + 1] + pad[0],
        veh.width[i : i + 1] + pad[1],
    )
    others = corners[mask]
    return not boxes_overlap(np.repeat(box, len(others), axis=0), others).any()


def initial_placement(veh, rng: np.random.Generator, egos) -> list[tuple[int, float]]:
    """Choose a free ``(lane, s)`` for every vehicle; ``(-1, 0)`` where none fits."""
    g, rm, n = veh.graph, veh.road_map, veh.n
    pts = [p for p in rm.spawn_points if not g.is_conn[p.lane_id]]
    order = rng.permutation(len(pts))
    c_lane = np.array([pts[k].lane_id for k in order], dtype=np.int64)
    c_s = np.array([pts[k].s for k in order])
    roads = np.nonzero(~g.is_conn)[0]
    w = g.length[roads] / g.length[roads].sum()
    extra = rng.choice(roads, size=4 * n + 8, p=w)
    c_lane = np.concatenate([c_lane, extra])
    c_s = np.concatenate([c_s, rng.uniform(0.0, 1.0, len(extra)) * g.length[extra]])
    xyz, yaw = _candidate_poses(veh, c_lane, c_s)
    ok = np.ones(len(c_lane), dtype=bool)
    for e in egos:
        p = np.asarray(e.position, dtype=np.float64)
        ok &= np.hypot(*(xyz[:, :2] - p[:2]).T) > veh.config.ego_clearance
    corners = np.zeros((n, 4, 2))
    placed = np.zeros(n, dtype=bool)
    out: list[tuple[int, float]] = [(-1, 0.0)] * n
    cand = list(np.nonzero(ok)[0])
    for i in range(n):
        for ci in range(len(cand)):
            c = cand[ci]
            s = _fits(veh, int(c_lane[c]), float(c_s[c]), i)
            if s is None:
                continue
            p, h = _candidate_poses(veh, c_lane[c : c + 1], np.array([s]))
            if not _free(veh, p[0, :2], h[0], i, corners, placed, _SPAWN_PAD):
                continue
            out[i] = (int(c_lane[c]), s)
            corners[i] = box_corners(
                p[:, :2],
                h,
                veh.length[i : i + 1] + _SPAWN_PAD[0],
                veh.width[i : i + 1] + _SPAWN_PAD[1],
            )[0]
            placed[i] = True
            del cand[ci]
            break
    return out


def maybe_respawn(veh, t: float, egos) -> None:
    """Once per simulated second, move stuck or parked vehicles out of view."""
    slot = int(t / _CHECK_EVERY)
    if slot == veh.respawn_slot:
        return
    veh.respawn_slot = slot
    todo = np.nonzero(~veh.active | (veh.stuck > veh.config.stuck_time))[0]
    if len(todo) == 0:
        return
    if egos:
        todo = todo[_removable(veh, veh.pos[todo, :2], egos) | ~veh.active[todo]]
    if len(todo) == 0:
        return
    rm, g = veh.road_map, veh.graph
    pts = [p for p in rm.spawn_points if not g.is_conn[p.lane_id]]
    if not pts:
        return
    c_lane = np.array([p.lane_id for p in pts], dtype=np.int64)
    c_s = np.array([p.s for p in pts])
    xyz, yaw = _candidate_poses(veh, c_lane, c_s)
    hidden = ~_visible(veh, xyz[:, :2], egos) if egos else np.ones(len(pts), bool)
    order = veh.rng.permutation(len(pts))
    order = order[hidden[order]]
    for i in todo:
        corners = box_corners(veh.pos[:, :2], veh.yaw, veh.length, veh.width)
        mask = veh.active.copy()
        mask[i] = False
        for c in order:
            s = _fits(veh, int(c_lane[c]), float(c_s[c]), i)
            if s is None:
                continue
            p, h = _candidate_poses(veh, c_lane[c : c + 1], np.array([s]))
            if _free(veh, p[0, :2], h[0], i, corners, mask, _RESPAWN_PAD):
                veh._place(int(i), int(c_lane[c]), s)
                veh.pos[i], veh.yaw[i] = p[0], h[0]
                veh.respawns += 1
                break
