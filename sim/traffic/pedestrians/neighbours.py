"""Who a pedestrian may interact with: this step's obstacles and cached pairs.

``Obstacles`` gathers the NPC vehicles and the egos of one step (arrays built on
first use); ``Candidates`` keeps the pedestrian - pedestrian and pedestrian -
obstacle pairs that can interact before anybody moved more than ``PED_MARGIN`` /
``OBSTACLE_MARGIN`` (one distance matrix when recomputed), so the stop and queue
rules test a few dozen pairs instead of every one.
"""

from __future__ import annotations

import numpy as np

from sim import car_constants as cc
from sim.traffic.actors import PARK_Z
from sim.traffic.pedestrians.params import (
    FOLLOW_GAP,
    HIT_REACH,
    OBSTACLE_MARGIN,
    PED_MARGIN,
)

__all__ = ["Candidates", "Obstacles", "pairs"]


class Obstacles:
    """This step's vehicles then egos, each array built on first use.

    ``pos() (Q, 3)``, ``yaw() (Q,)``, ``active() (Q,)`` (None: all), ``speed()
    (Q,)``: views of the vehicle arrays when there is no ego, else ``buf``'s
    arrays filled in.
    """

    __slots__ = (
        "vehicles", "egos", "n", "nv", "_buf", "_pos", "_yaw", "_act", "_speed",
    )  # fmt: skip

    def __init__(self, vehicles, egos, buf: dict) -> None:
        self.vehicles, self.egos, self._buf = vehicles, egos or (), buf
        vp = getattr(vehicles, "pos", None) if vehicles is not None else None
        self.nv = 0 if vp is None else len(vp)
        self.n = self.nv + len(self.egos)
        self._pos = self._yaw = self._act = self._speed = None

    def _fill(self, key: str, shape: tuple, vals, ego_vals) -> np.ndarray:
        """``vals`` (vehicles) then ``ego_vals`` in ``buf[key]``."""
        b = self._buf.get(key)
        if b is None or b.shape != shape:
            b = self._buf[key] = np.zeros(shape, dtype=np.asarray(ego_vals[0]).dtype)
        if self.nv:
            b[: self.nv] = vals
        for k, e in enumerate(ego_vals):
            b[self.nv + k] = e
        return b

    def pos(self) -> np.ndarray:
        """``(Q, 3)`` footprint centres [m]."""
        if self._pos is None:
            vp = None
            if self.nv:
                vp = np.asarray(self.vehicles.pos, dtype=np.float64)
            if not self.egos:
                self._pos = vp if self.nv else np.zeros((0, 3))
            else:
                ego = [np.asarray(e.position, dtype=np.float64) for e in self.egos]
                self._pos = self._fill("pos", (self.n, 3), vp, ego)
        return self._pos

    def yaw(self) -> np.ndarray:
        """``(Q,)`` headings [rad]."""
        if self._yaw is None:
            vy = None
            if self.nv:
                vy = np.asarray(self.vehicles.yaw, dtype=np.float64)
            if not self.egos:
                self._yaw = vy if self.nv else np.zeros(0)
            else:
                ego = [float(e.yaw) for e in self.egos]
                self._yaw = self._fill("yaw", (self.n,), vy, np.array(ego))
        return self._yaw

    def active(self) -> np.ndarray | None:
        """``(Q,)`` placed in the town, or None (no vehicles: all)."""
        if self._act is None and self.nv:
            act = getattr(self.vehicles, "active", None)
            if act is None:
                act = self.pos()[: self.nv, 2] > PARK_Z + 10.0
            act = np.asarray(act, dtype=bool)
            if self.egos:
                act = self._fill("act", (self.n,), act, np.ones(len(self.egos), bool))
            self._act = act
        return self._act

    def speed(self) -> np.ndarray:
        """``(Q,)`` forward speeds [m/s]."""
        if self._speed is None:
            sp = [np.array([e.speed for e in self.egos], dtype=np.float64)]
            if self.nv:
                sp.insert(0, np.asarray(self.vehicles.speed, dtype=np.float64))
            self._speed = np.concatenate(sp)
        return self._speed


class Candidates:
    """Pairs that may interact before anybody moves more than the margins.

    Pedestrian pairs closer than ``FOLLOW_GAP + 2 PED_MARGIN`` and pedestrian -
    obstacle pairs closer than the footprint's circumradius ``+ HIT_REACH +
    PED_MARGIN + OBSTACLE_MARGIN`` when computed: a superset of the pairs that can
    queue or stop while no pedestrian moved more than ``PED_MARGIN`` and no
    obstacle more than ``OBSTACLE_MARGIN`` since (``valid``, checked every step).
    Inactive obstacles are kept (they may come back where they are).
    """

    __slots__ = (
        "vehicles", "length", "width", "q", "hl", "hw", "thr2",
        "snap_p", "snap_o", "dp", "do", "pi", "pj", "vi", "vj", "vhl", "vhw",
        "vlim_l", "vlim_w",
    )  # fmt: skip

    def __init__(self, peds, ob: Obstacles) -> None:
        v = ob.vehicles
        self.vehicles = v
        self.length = getattr(v, "length", None)
        self.width = getattr(v, "width", None)
        self.q = q = ob.n
        nv = q - (len(ob.egos) if ob.egos else 0)
        hl, hw = np.full(q, 0.5 * cc.LENGTH), np.full(q, 0.5 * cc.WIDTH)
        if nv:
            hl[:nv] = 0.5 * np.broadcast_to(
                np.asarray(4.5 if self.length is None else self.length), (nv,)
            )
            hw[:nv] = 0.5 * np.broadcast_to(
                np.asarray(1.9 if self.width is None else self.width), (nv,)
            )
        self.hl, self.hw = hl, hw
        reach = np.hypot(hl, hw) + HIT_REACH
        m = peds.n
        self.thr2 = np.concatenate(
            [
                np.full(m, (FOLLOW_GAP + 2.0 * PED_MARGIN) ** 2),
                (reach + PED_MARGIN + OBSTACLE_MARGIN) ** 2,
            ]
        )
        self.dp, self.do = np.zeros((m, 2)), np.zeros((q, 2))
        self.refresh(peds, ob)

    def same_obstacles(self, ob: Obstacles) -> bool:
        """The same obstacle set (object, count, sizes) as at construction."""
        v = ob.vehicles
        return (
            v is self.vehicles
            and ob.n == self.q
            and getattr(v, "length", None) is self.length
            and getattr(v, "width", None) is self.width
        )

    def valid(self, peds, ob: Obstacles, obstacles: bool) -> bool:
        """Still a superset: nobody moved too far since ``refresh``.

        The obstacles are only checked if ``obstacles`` (for their pairs).
        """
        dp = np.subtract(peds.pos[:, :2], self.snap_p, out=self.dp)
        dp *= dp
        if (dp[:, 0] + dp[:, 1]).max(initial=0.0) > PED_MARGIN * PED_MARGIN:
            return False
        if obstacles and self.q:
            do = np.subtract(ob.pos()[:, :2], self.snap_o, out=self.do)
            do *= do
            if (do[:, 0] + do[:, 1]).max() > OBSTACLE_MARGIN * OBSTACLE_MARGIN:
                return False
        return True

    def refresh(self, peds, ob: Obstacles) -> None:
        """Recompute the pairs from the current positions (one distance matrix)."""
        m = peds.n
        self.snap_p = peds.pos[:, :2].copy()
        self.snap_o = ob.pos()[:, :2].copy()
        allxy = np.concatenate([self.snap_p, self.snap_o])  # (M + Q, 2)
        d2 = np.subtract.outer(self.snap_p[:, 0], allxy[:, 0])
        d2 *= d2
        dy = np.subtract.outer(self.snap_p[:, 1], allxy[:, 1])
        dy *= dy
        d2 += dy
        k = (d2 < self.thr2).ravel().nonzero()[0]
        ii = k // (m + self.q)
        jj = k - ii * (m + self.q)
        ped = jj < m
        sel = ped & (ii != jj)
        self.pi, self.pj = ii[sel], jj[sel]
        sel = ~ped
        self.vi, self.vj = ii[sel], jj[sel] - m
        self.vhl, self.vhw = self.hl[self.vj], self.hw[self.vj]
        self.vlim_l = self.vhl + HIT_REACH
        self.vlim_w = self.vhw + HIT_REACH


def pairs(peds, ob: Obstacles, obstacles: bool) -> Candidates:
    """The candidate pairs, valid for this step (``obstacles``: those too)."""
    c = peds.candidates
    if c is None or not c.same_obstacles(ob):
        c = peds.candidates = Candidates(peds, ob)
    elif not c.valid(peds, ob, obstacles):
        c.refresh(peds, ob)
    return c
