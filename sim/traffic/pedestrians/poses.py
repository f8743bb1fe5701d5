"""Pedestrian poses: from (walkway, arc length) to positions, headings and mocap.

``pose`` places scripted pedestrians on their walkway: the walkway point plus a
per-person lateral offset to the right, faded in and out over the walkway ends
(the room column of ``WalkGraph.seg_tab``), so joins stay continuous; ``turn``
turns headings towards the walking direction at ``TURN_RATE``; ``MocapWriter``
writes the positions and headings to the mocap bodies (parked ones at
``PARK_Z``).
"""

from __future__ import annotations

import mujoco
import numpy as np

from sim.traffic.actors import PARK_Z
from sim.traffic.pedestrians.params import TURN_RATE
from sim.traffic.walkgraph import (
    SEG_CUM,
    SEG_DIR,
    SEG_DP,
    SEG_DR,
    SEG_DRR,
    SEG_HEADING,
    SEG_INV,
    SEG_P0,
    SEG_R0,
    SEG_RR0,
    WALK_BASE,
    WALK_S_EXIT,
    WALK_S_WAIT,
)

__all__ = ["MocapWriter", "pose", "turn", "wrap", "wrap_"]


def wrap(a: np.ndarray) -> np.ndarray:
    """Angles [rad] wrapped to [-pi, pi)."""
    return (a + np.pi) % (2.0 * np.pi) - np.pi


def wrap_(a: np.ndarray) -> np.ndarray:
    """``wrap`` in place (``a`` is a float array)."""
    a += np.pi
    np.remainder(a, 2.0 * np.pi, out=a)
    a -= np.pi
    return a


def pose(peds, rows, dt=None, init=False, w=None, s=None, wt=None) -> None:
    """Positions and headings of scripted pedestrians from (walkway, s).

    ``rows``: a slice or indices; ``w``, ``s``, ``wt`` (their walkways, arc
    lengths and ``walk_tab`` rows) when the caller has them; ``dt``: the
    time the heading turns for (None: no turn, ``init``: snap to the path).
    From the pose pieces of ``WalkGraph.seg_tab``, one column at a time (1-D
    numpy calls are the cheapest at a few dozen rows).
    """
    if not isinstance(rows, slice) and len(rows) == 0:
        return
    g = peds.graph
    if w is None:
        w, s = peds.walkway[rows], peds.s[rows]
    if wt is None:
        wt = g.walk_tab.take(w, 0)
    k = g.seg_glob.searchsorted(wt[:, WALK_BASE] + s, side="right")
    seg = g.seg_tab.take(k, 0)
    f = s - seg[:, SEG_CUM]  # the piece holds s: f in [0, 1]
    f *= seg[:, SEG_INV]
    off = seg[:, SEG_DRR] * f
    off += seg[:, SEG_RR0]
    off *= peds.lateral[rows]
    hd = seg[:, SEG_HEADING]
    if peds.props is not None:  # around static props on the sidewalk
        peds.props.deviate(w, s, off, hd)
    full = isinstance(rows, slice)
    pos = peds.pos
    for c in range(3):
        x = np.multiply(seg[:, SEG_DP + c], f, out=pos[:, c] if full else None)
        x += seg[:, SEG_P0 + c]
        if c < 2:
            r = seg[:, SEG_DR + c] * f
            r += seg[:, SEG_R0 + c]
            r *= off
            x += r
        if not full:
            pos[rows, c] = x
    if init:
        peds.yaw[rows] = hd
    elif dt is not None:
        turn(peds, rows, hd, dt)
    peds.direction[rows, 0] = seg[:, SEG_DIR]
    peds.direction[rows, 1] = seg[:, SEG_DIR + 1]
    oc = s > wt[:, WALK_S_WAIT]
    oc &= s < wt[:, WALK_S_EXIT]
    peds.on_crosswalk[rows] = oc


def turn(peds, rows, hd: np.ndarray, dt: float) -> None:
    """Turn the headings of ``rows`` towards ``hd`` for ``dt`` [s]."""
    lim = TURN_RATE * dt
    yaw = peds.yaw[rows]
    turn = wrap_(hd - yaw)
    np.minimum(np.maximum(turn, -lim, out=turn), lim, out=turn)
    turn += yaw
    peds.yaw[rows] = wrap_(turn)


class MocapWriter:
    """Writes pedestrian poses to their mocap bodies.

    Args:
        model, data: the compiled world.
        names: the pedestrian body names, in pedestrian order.

    Raises:
        KeyError: a name that is not a mocap body of the model.
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, names) -> None:
        self.data = data
        mids = []
        for nm in names:
            b = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm)
            mid = int(model.body_mocapid[b]) if b >= 0 else -1
            if mid < 0:
                raise KeyError(
                    f"expected a mocap body named {nm!r}: got none; to fix, add the "
                    "bodies with add_pedestrian_bodies before compiling"
                )
            mids.append(mid)
        m = len(mids)
        self.mocap = np.array(mids, dtype=np.int64)
        self._quat = np.zeros((m, 4))
        self._half = np.zeros(m)
        # Contiguous mocap rows: write through views (no fancy indexing).
        ok = m > 0 and bool(np.all(np.diff(self.mocap) == 1))
        a = int(self.mocap[0]) if m else 0
        self._mpos = data.mocap_pos[a : a + m] if ok else None
        self._mquat = data.mocap_quat[a : a + m] if ok else None
        if self._mquat is not None:
            self._mquat[:, 1:3] = 0.0  # turns about z only: x, y stay 0

    def write(self, peds, all_active: bool = False, quat: bool = True) -> None:
        """Write ``peds.pos`` and ``peds.yaw`` to the mocap bodies.

        Args:
            peds: the ``Pedestrians``; inactive ones get z = ``PARK_Z`` first.
            all_active: True when everybody is active (nothing to park).
            quat: False when no heading changed (the quaternions are kept).
        """
        if not all_active:
            peds.pos[~peds.active, 2] = PARK_Z
        if self._mpos is not None:
            self._mpos[:] = peds.pos
        else:
            self.data.mocap_pos[self.mocap] = peds.pos
        if not quat:
            return
        q = self._mquat if self._mquat is not None else self._quat
        half = np.multiply(peds.yaw, 0.5, out=self._half)
        np.cos(half, out=q[:, 0])  # about z: (cos, 0, 0, sin) of the half angle
        np.sin(half, out=q[:, 3])
        if self._mquat is None:
            self.data.mocap_quat[self.mocap] = q
