"""Static props on the sidewalks: pedestrians step around them, or wait.

A static obstacle (an authored prop, a scenario's parked object: any oriented box
that does not move) that reaches into the walking band of a sidewalk walkway
becomes a *block* of that walkway: the box grown by ``CLEARANCE`` on every side,
projected on the walkway's frame (arc length ``s`` along it, offset to the right of
its line), as an interval ``[sa, sb]`` of ``s`` and ``[la, lb]`` of offsets.

A walker whose offset falls inside ``[la, lb]`` moves sideways to the nearer edge
of the interval that stays on the sidewalk (offsets within ``[-room, room]``, the
walkway's own room on either side of its line), faded in over ``RAMP`` before
``sa`` and out over ``RAMP`` after ``sb``: on ``[sa, sb]`` it is outside the grown
box, so its feet stay at least ``CLEARANCE`` from the prop. Where neither edge is
on the sidewalk it waits at ``sa`` (``hold``), ``CLEARANCE`` from the prop.

Each direction of a sidewalk is its own walkway (the twin walks the other half),
so blocks are made for both. Crossings are not blocked (vehicles and egos hold
walkers there). The blocks are computed once per set of props, one projection of
every prop on every sidewalk segment; a step only looks at walkers on blocked
walkways.
"""

from __future__ import annotations

import numpy as np

from sim.traffic.pedestrians.params import RADIUS

__all__ = ["CLEARANCE", "RAMP", "PropBlocks"]

CLEARANCE = RADIUS + 0.1  # [m] feet to prop surface, at least
RAMP = 1.5  # [m] sideways steps fade in and out over this arc length
_Z_REACH = 2.5  # [m] props this far above or below the walkway are ignored


class PropBlocks:
    """The blocks of a set of static props on a walkway graph.

    Args:
        graph: the ``WalkGraph``.
        pos: ``(K, 3)`` prop footprint centres [m] (z: their bottom).
        yaw: ``(K,)`` footprint headings [rad].
        half_extent: ``(K, 2)`` half length (along yaw) and half width [m].

    Attributes:
        w, sa, sb, la, lb: ``(B,)`` per block: the walkway, the arc length
            interval [m] and the offset interval [m] (right of the line) of the
            grown box.
        passable: ``(B,)`` a walker inside ``[la, lb]`` can step around on at least
            one side (False: no way around, walkers wait).
        blocked: ``(W,)`` walkways with at least one block.
        n: number of blocks B.
    """

    def __init__(self, graph, pos, yaw, half_extent) -> None:
        pos = np.asarray(pos, dtype=np.float64).reshape(-1, 3)
        yaw = np.asarray(yaw, dtype=np.float64).reshape(-1)
        half = np.asarray(half_extent, dtype=np.float64).reshape(-1, 2)
        g = graph
        c, s = np.cos(yaw), np.sin(yaw)
        hl, hw = half[:, 0] + CLEARANCE, half[:, 1] + CLEARANCE
        sx = np.array([1.0, 1.0, -1.0, -1.0])
        sy = np.array([1.0, -1.0, -1.0, 1.0])
        cx = (
            pos[:, None, 0]
            + c[:, None] * hl[:, None] * sx
            - s[:, None] * hw[:, None] * sy
        )
        cy = (
            pos[:, None, 1]
            + s[:, None] * hl[:, None] * sx
            + c[:, None] * hw[:, None] * sy
        )
        # Sidewalk segments: start vertex i, its walkway, frame and reach.
        owner = np.repeat(np.arange(g.n), g.count)
        last = np.zeros(len(g.xyz), dtype=bool)
        last[g.start + g.count - 1] = True
        i = np.flatnonzero(~last & ~g.is_cross[owner])
        ow = owner[i]
        p0, d = g.xyz[i, :2], g.dir[i]
        r = np.stack([d[:, 1], -d[:, 0]], 1)  # right of the walking direction
        room = g.room[ow]
        # (segments, props, 4 corners) in each segment's frame
        rx = cx[None] - p0[:, None, None, 0]
        ry = cy[None] - p0[:, None, None, 1]
        along = rx * d[:, None, None, 0] + ry * d[:, None, None, 1]
        lat = rx * r[:, None, None, 0] + ry * r[:, None, None, 1]
        a_lo, a_hi = along.min(-1), along.max(-1)
        l_lo, l_hi = lat.min(-1), lat.max(-1)
        seg_len = (g.cum[i + 1] - g.cum[i])[:, None]
        hit = (a_hi > 0.0) & (a_lo < seg_len)
        hit &= (l_hi > -room[:, None]) & (l_lo < room[:, None])
        hit &= np.abs(pos[None, :, 2] - g.xyz[i, 2][:, None]) < _Z_REACH
        si, pk = np.nonzero(hit)
        # One block per (walkway, prop): the union over its segments.
        key = ow[si] * len(pos) + pk
        uk, inv = np.unique(key, return_inverse=True)
        base = g.cum[i[si]]
        sa = np.full(len(uk), np.inf)
        sb = np.full(len(uk), -np.inf)
        la = np.full(len(uk), np.inf)
        lb = np.full(len(uk), -np.inf)
        np.minimum.at(sa, inv, base + a_lo[si, pk])
        np.maximum.at(sb, inv, base + a_hi[si, pk])
        np.minimum.at(la, inv, l_lo[si, pk])
        np.maximum.at(lb, inv, l_hi[si, pk])
        self.w = (uk // max(len(pos), 1)).astype(np.int64)
        self.sa, self.sb, self.la, self.lb = sa, sb, la, lb
        rm = g.room[self.w]
        left_ok = la >= -rm
        right_ok = lb <= rm
        self.passable = left_ok | right_ok
        self._left_ok, self._right_ok = left_ok, right_ok
        self.n = len(self.w)
        self._room = g.room
        self.blocked = np.zeros(g.n, dtype=bool)
        self.blocked[self.w] = True

    def _match(self, w: np.ndarray, s: np.ndarray, reach: float):
        """(row, block) pairs: walkers near a block of their walkway.

        Near: within ``reach`` [m] of the block's arc length interval.
        """
        k = self.blocked.take(w).nonzero()[0]
        if not len(k):
            return k, k
        on = w[k][:, None] == self.w[None]
        on &= s[k][:, None] > self.sa[None] - reach
        on &= s[k][:, None] < self.sb[None] + reach
        kk, bb = np.nonzero(on)
        return k[kk], bb

    def deviate(self, w: np.ndarray, s: np.ndarray, off: np.ndarray, heading=None):
        """Offsets [m] of walkers around the blocks.

        Args:
            w: ``(K,)`` walkway ids.
            s: ``(K,)`` arc lengths along them [m].
            off: ``(K,)`` nominal offsets [m] right of the line (changed in place).
            heading: optional ``(K,)`` walkway headings [rad], turned in place by
                the slope of the sideways step (walkers face where they go).

        Returns:
            ``off``.
        """
        rows, b = self._match(w, s, RAMP)
        if not len(rows):
            return off
        o = off[rows]
        la, lb = self.la[b], self.lb[b]
        inside = (o > la) & (o < lb)
        go_left = (o - la < lb - o) & self._left_ok[b]
        go_left |= ~self._right_ok[b]
        target = np.where(go_left, la, lb)
        inside &= self.passable[b]
        sv = s[rows]
        f = np.minimum(sv - (self.sa[b] - RAMP), (self.sb[b] + RAMP) - sv) / RAMP
        f = np.clip(f, 0.0, 1.0)
        shift = np.where(inside, (target - o) * f, 0.0)
        # Several blocks on one walker: the largest sideways step wins.
        big = np.zeros(len(off))
        order = np.argsort(np.abs(shift))
        big[rows[order]] = shift[order]
        off += big
        if heading is not None:
            # d shift / ds on the ramps: +-(target - o) / RAMP; right is clockwise
            ramp_in = sv < self.sa[b]
            ramp_out = sv > self.sb[b]
            slope = np.where(ramp_in, 1.0, np.where(ramp_out, -1.0, 0.0))
            slope *= np.where(inside & (f > 0.0), (target - o) / RAMP, 0.0)
            turn = np.zeros(len(off))
            turn[rows[order]] = -np.arctan(slope[order])
            heading += turn
        return off

    def hold(self, w: np.ndarray, s: np.ndarray, s_new: np.ndarray, lateral):
        """Hold walkers at ``sa`` before blocks with no way around.

        Args:
            w: ``(K,)`` walkway ids.
            s: ``(K,)`` arc lengths before the step [m].
            s_new: ``(K,)`` arc lengths after it [m] (changed in place).
            lateral: ``(K,)`` the walkers' offsets as fractions of the walkway's
                room: only walkers inside a block's offset interval wait.

        Returns:
            ``s_new`` and a ``(K,)`` mask of the held walkers.
        """
        held = np.zeros(len(s), dtype=bool)
        rows, b = self._match(w, s_new, RAMP)
        if not len(rows):
            return s_new, held
        stop = self.sa[b]
        o = lateral[rows] * self._room.take(w[rows])
        wait = ~self.passable[b] & (o > self.la[b]) & (o < self.lb[b])
        wait &= s[rows] <= stop + 1e-9
        wait &= s_new[rows] > stop
        if np.count_nonzero(wait):
            r = rows[wait]
            np.minimum.at(s_new, r, np.maximum(stop[wait], s[r]))
            held[r] = True
        return s_new, held
