"""The rules a walking pedestrian follows: stop, queue, accept a gap, turn.

Each rule is a function of the ``Pedestrians`` arrays and this step's
``Obstacles``, vectorised over everybody:

* ``blocked``: who stops because a vehicle or ego footprint is less than
  ``STOP_DISTANCE`` in front (within the walker's width) or overlaps the feet;
* ``follow_cap``: the largest step behind a pedestrian walking the same way less
  than ``FOLLOW_GAP`` ahead in the same lane (``SAME_LANE``), 0 closer than
  ``STOP_GAP``; pedestrians with other lateral offsets pass each other;
* ``gap_ok``: gap acceptance at unsignalised crossings: no vehicle or ego whose
  footprint, stretched ``GAP_TIME`` x speed + ``GAP_MARGIN`` ahead, reaches the
  crosswalk;
* ``choose``: the next walkway at a walkway end (a seeded random successor,
  turning back only at dead ends or with ``P_UTURN``).
"""

from __future__ import annotations

import numpy as np

from sim.traffic.pedestrians.neighbours import Obstacles, pairs
from sim.traffic.pedestrians.params import (
    FOLLOW_GAP,
    GAP_MARGIN,
    GAP_TIME,
    P_UTURN,
    RADIUS,
    SAME_LANE,
    STOP_DISTANCE,
    STOP_GAP,
)

__all__ = ["blocked", "choose", "follow_cap", "gap_ok"]


def blocked(peds, ob: Obstacles, dirs=None) -> np.ndarray | None:
    """Who must stop for a vehicle or ego: ``(M,)`` bool, or None for nobody.

    True where a footprint is less than ``STOP_DISTANCE`` ahead (along
    ``dirs (M, 2)``, default the walking directions, within the pedestrian's
    width) or overlaps the feet; only candidate pairs are tested, all of them
    once one is within ``HIT_REACH`` of its footprint's box.
    """
    c = pairs(peds, ob, True)
    if len(c.vi) == 0:
        return None
    rel = peds.pos.take(c.vi, 0)
    rel -= ob.pos().take(c.vj, 0)  # (K, 3) from the obstacle
    dx, dy = rel[:, 0], rel[:, 1]
    yaw = ob.yaw().take(c.vj)
    co, si = np.cos(yaw), np.sin(yaw)
    lx = co * dx
    lx += si * dy  # in the box frame
    ly = co * dy
    ly -= si * dx
    near = np.abs(lx) < c.vlim_l
    near &= np.abs(ly) < c.vlim_w
    if not np.count_nonzero(near):
        return None
    hl, hw = c.vhl, c.vhw
    ex = np.minimum(np.maximum(lx, -hl), hl)
    ex -= lx
    ey = np.minimum(np.maximum(ly, -hw), hw)
    ey -= ly
    wx = co * ex
    wx -= si * ey  # to the nearest box point, world frame
    wy = si * ex
    wy += co * ey
    d = (peds.direction if dirs is None else dirs).take(c.vi, 0)
    d0, d1 = d[:, 0], d[:, 1]
    along = wx * d0
    along += wy * d1
    lat = wy * d0
    lat -= wx * d1
    hit = along > 0.0
    hit &= along < STOP_DISTANCE
    hit &= np.abs(lat, out=lat) < RADIUS + 0.2
    wx *= wx
    wy *= wy
    wx += wy
    hit |= wx < 1e-6
    hit &= near
    hit &= np.abs(rel[:, 2]) < 2.5
    act = ob.active()
    if act is not None:
        hit &= act.take(c.vj)
    if not np.count_nonzero(hit):
        return None
    out = np.zeros(peds.n, dtype=bool)
    out[c.vi[hit]] = True
    return out


def follow_cap(peds, mask, dt: float, ob: Obstacles) -> np.ndarray | None:
    """Largest step [m] behind a pedestrian walking the same way just ahead.

    ``(M,)``, inf where free, or None for nobody; among the scripted ``mask``
    (None: everybody).
    """
    c = pairs(peds, ob, False)
    if len(c.pi) == 0:
        return None
    p = peds.pos
    rel = p.take(c.pj, 0)
    rel -= p.take(c.pi, 0)  # (K, 3) from i to j
    dx, dy = rel[:, 0], rel[:, 1]
    d2 = dx * dx
    d2 += dy * dy
    near = d2 < FOLLOW_GAP * FOLLOW_GAP
    if mask is not None:
        near &= mask.take(c.pi)
        near &= mask.take(c.pj)
    if not np.count_nonzero(near):
        return None
    di, dj = peds.direction.take(c.pi, 0), peds.direction.take(c.pj, 0)
    along = dx * di[:, 0]
    along += dy * di[:, 1]
    lat = di[:, 0] * dy
    lat -= di[:, 1] * dx
    same = di[:, 0] * dj[:, 0]
    same += di[:, 1] * dj[:, 1]
    near &= along > 1e-3
    near &= np.abs(lat, out=lat) < SAME_LANE
    near &= same > 0.5
    near &= np.abs(rel[:, 2]) < 1.0
    k = near.nonzero()[0]
    if len(k) == 0:
        return None
    ii, jj, along = c.pi.take(k), c.pj.take(k), along.take(k)
    if len(k) > 1:
        # converging walkers that both see the other ahead: the lower index goes
        mat = peds.pair_mask
        mat[ii, jj] = True
        keep = ~(mat[jj, ii] & (ii < jj))
        mat[ii, jj] = False
        ii, jj, along = ii[keep], jj[keep], along[keep]
    v = peds.vel.take(jj, 0)
    vj = np.hypot(v[:, 0], v[:, 1])
    vj *= dt
    vj[along < STOP_GAP] = 0.0
    cap = np.full(peds.n, np.inf)
    np.minimum.at(cap, ii, vj)
    return cap


def gap_ok(peds, w: np.ndarray, ob: Obstacles) -> np.ndarray:
    """Gap acceptance at the crossings ``w (K,)``: True where it is clear.

    Clear: no vehicle or ego footprint, stretched ``GAP_TIME`` x speed +
    ``GAP_MARGIN`` ahead when moving, reaches the crosswalk (its box in the
    crosswalk's frame, grown by 0.3 m). Only obstacles whose centre is close
    enough for that are tested.
    """
    g, c = peds.graph, peds.candidates
    if ob.n == 0:
        return np.ones(len(w), dtype=bool)
    pos, v = ob.pos(), ob.speed()
    ext = v * GAP_TIME
    ext += GAP_MARGIN
    ext[v <= 0.3] = 0.3
    # The stretched box lies within hl + hw + ext of the centre, its
    # crosswalk-frame bounding box within sqrt(2) times that.
    rr = ext + c.hl
    rr += c.hw
    rr = rr[None] * np.sqrt(2.0) + g.cw_radius[w][:, None]  # (K, Q)
    dx = pos[None, :, 0] - g.cw_centre[w, 0][:, None]
    dy = pos[None, :, 1] - g.cw_centre[w, 1][:, None]
    near = dx * dx + dy * dy < rr * rr
    near &= np.abs(pos[None, :, 2] - g.cw_z[w][:, None]) < 3.0
    act = ob.active()
    if act is not None:
        near &= act[None]
    j = near.any(0).nonzero()[0]
    if len(j) == 0:
        return np.ones(len(w), dtype=bool)
    xy, hl, hw, ext, yaw = pos[j, :2], c.hl[j], c.hw[j], ext[j], ob.yaw()[j]
    co, si = np.cos(yaw), np.sin(yaw)
    fx = np.stack([hl + ext, hl + ext, -hl, -hl], 1)  # (N, 4) local corners
    fy = np.stack([hw, -hw, hw, -hw], 1)
    cx = xy[:, None, 0] + co[:, None] * fx - si[:, None] * fy
    cy = xy[:, None, 1] + si[:, None] * fx + co[:, None] * fy
    o, uu, box = g.cw_origin[w], g.cw_u[w], g.cw_box[w]  # (K, 2), (K, 2), (K, 4)
    rx = cx[None] - o[:, None, None, 0]  # (K, N, 4)
    ry = cy[None] - o[:, None, None, 1]
    pu = rx * uu[:, None, None, 0] + ry * uu[:, None, None, 1]
    pv = rx * uu[:, None, None, 1] - ry * uu[:, None, None, 0]
    mg = 0.3
    hit = (
        (pu.max(-1) > box[:, None, 0] - mg)
        & (pu.min(-1) < box[:, None, 1] + mg)
        & (pv.max(-1) > box[:, None, 2] - mg)
        & (pv.min(-1) < box[:, None, 3] + mg)
    )
    hit &= near[:, j]
    return ~hit.any(1)


def choose(g, w: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Random successors of walkways ``w`` (``u``: ``(K, 2)`` uniforms).

    Args:
        g: the ``WalkGraph``.
        w: ``(K,)`` walkway ids.
        u: ``(K, 2)`` uniforms in [0, 1): turn back below ``P_UTURN``, which
            other successor.
    """
    succ = g.succ[w]
    other = (succ >= 0) & (succ != g.twin[w][:, None])
    n_o = other.sum(1)
    k = np.minimum((u[:, 1] * np.maximum(n_o, 1)).astype(np.int64), n_o - 1)
    col = np.argmax(np.cumsum(other, 1) > k[:, None], axis=1)
    back = (n_o == 0) | (u[:, 0] < P_UTURN)
    return np.where(back, g.twin[w], succ[np.arange(len(w)), col])
