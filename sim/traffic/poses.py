"""Poses of the NPC vehicles from their lane positions, written to the mocap bodies.

The heading (and pitch) is the chord between the path points ``0.3 L`` ahead and
behind, as a car's body spans its axles; during a lane change the pose is shifted
onto the lateral path (``lane_change.offsets``). Functions of the ``Vehicles``
(``veh``), split out of ``sim.traffic.vehicles``.

Between vehicle steps the traffic manager draws the vehicles ``speed * tau``
further along their paths (``draw_ahead``) at the same ``tau`` values every
period. A vehicle step therefore draws its own poses and those of the previous
period's ``tau`` values in one batch (one centre-line look-up, one set of
trigonometric calls, one lateral-offset evaluation); ``draw_ahead`` then only
copies a prepared pose to the mocap bodies. The batch is exactly what drawing
each pose on its own gives (the same element-wise operations); it is dropped
when the lane state changes between steps (``place``, ``park``).
"""

from __future__ import annotations

import numpy as np

from sim.traffic import lane_change
from sim.traffic.actors import PARK_Z

_PARKED = np.array([0.0, 0.0, PARK_Z])
_MAX_TAUS = 4  # draw-ahead poses prepared per vehicle step, at most


class _Drawn:
    """Poses prepared for ``draw_ahead`` at given ``tau`` values.

    Attributes:
        rows: ``{tau: (pos, yaw, pitch, quat, off)}``: ``(N, 3)``, ``(N,)``,
            ``(N,)``, ``(N, 4)`` and the lateral offsets of the changing vehicles
            (None when none changes).
        state: the bytes of the arc lengths and speeds they were drawn from.
        gen: ``veh._pose_gen`` when drawn.
    """

    __slots__ = ("rows", "state", "gen")

    def __init__(self, rows: dict, state: bytes, gen: int):
        self.rows, self.state, self.gen = rows, state, gen


def _state(veh) -> bytes:
    return veh.s.tobytes() + veh.speed.tobytes()


def draw_ahead(veh, tau: float) -> None:
    """Draw every vehicle ``speed * tau`` further along its path (between steps).

    ``pos``, ``yaw``, ``pitch`` and the mocap poses become those of ``s +
    speed * tau`` (on this lane or the next), drawn as ``_write_poses`` does
    (heading from the chord over the body span); the lane state is untouched.
    The caller keeps the previous ``pos``/``yaw``/``pitch`` to restore them.

    Args:
        veh: the ``Vehicles``.
        tau: time since the last vehicle step [s].
    """
    if veh.n == 0:
        return
    veh._taus_seen.append(tau)
    got = veh._drawn
    row = None
    if got is not None and got.gen == veh._pose_gen and got.state == _state(veh):
        row = got.rows.get(tau)
    if row is None:
        ln, ss = _ahead_points(veh, np.array([tau]))
        xyz = veh.graph.xyz(ln, ss)
        row = _rows(veh, xyz, np.array([tau]))[0]
    _apply(veh, row)


def _ahead_points(
    veh, taus: np.ndarray, exact0: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Lanes and arc lengths ``(T, 3, N)`` of the centre, ahead and behind points.

    For each ``tau`` [s] of ``taus`` ``(T,)``: at ``s + speed * tau``, on this
    lane or the next (``draw_ahead``). With ``exact0`` row 0 is at ``s`` itself
    (``write``'s points when no vehicle is past its lane's end).
    """
    n, t = veh.n, len(taus)
    s = veh.s + veh.speed * taus[:, None]  # (T, N)
    if exact0:
        s[0] = veh.s
    lane, nxt, length = veh.lane, veh.path[:, 1], veh._lane_len
    dw = veh._dw
    sa, sb = s + dw, s - dw
    over, ahead, behind, past = s > length, sa > length, sb < 0.0, sb > length
    ln = np.empty((t, 3, n), dtype=np.int64)
    ss = np.empty((t, 3, n))
    ln[:, 0] = np.where(over, nxt, lane)
    ln[:, 1] = np.where(ahead, nxt, lane)
    ln[:, 2] = np.where(behind, veh.prev, np.where(past, nxt, lane))
    ss[:, 0] = s - over * length
    ss[:, 1] = sa - ahead * length
    ss[:, 2] = sb + behind * veh._prev_len - past * length
    return ln, ss


def _rows(veh, xyz: np.ndarray, taus: np.ndarray) -> list[tuple]:
    """Poses from ``(R, 3, N, 3)`` centre, ahead and behind points.

    Row ``r`` is drawn ``taus[r]`` [s] after the last vehicle step; vehicles in
    a lane change are shifted onto their lateral path (``lane_change``).

    Returns:
        ``R`` tuples ``(pos, yaw, pitch, quat, off)`` (``_Drawn.rows``).
    """
    d = xyz[:, 1] - xyz[:, 2]  # (R, N, 3)
    yaw = np.arctan2(d[..., 1], d[..., 0])
    pos = xyz[:, 0]
    off = None
    if veh.lc.n_changing:
        off = lane_change.offsets(veh, xyz, yaw, taus)
    if veh._n_parked:
        pos[:, ~veh.active] = _PARKED
    level = ~d[..., 2].any(1)  # (R,) no pitch anywhere: a rotation about z only
    pitch = np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))
    h = np.empty((2,) + yaw.shape)
    h[0], h[1] = 0.5 * yaw, -0.5 * pitch
    c, sn = np.cos(h), np.sin(h)
    cy, cp, sy, sp = c[0], c[1], sn[0], sn[1]
    quat = np.empty(yaw.shape + (4,))
    quat[..., 0] = cy * cp
    quat[..., 1] = -sy * sp
    quat[..., 2] = cy * sp
    quat[..., 3] = sy * cp
    if level.any():
        pitch[level] = 0.0
        quat[level, :, 1:3] = 0.0
    return [
        (pos[r], yaw[r], pitch[r], quat[r], None if off is None else off[r])
        for r in range(len(taus))
    ]


def _apply(veh, row: tuple) -> None:
    """Make ``row`` (``_rows``) the drawn pose: arrays and mocap bodies."""
    pos, yaw, pitch, quat, off = row
    if off is not None:
        veh.lane_offset[veh.lc.idx] = off
    veh._offset_drawn = off is not None
    veh.pos, veh.yaw, veh.pitch = pos, yaw, pitch
    veh.data.mocap_pos[veh._rows] = pos
    veh.data.mocap_quat[veh._rows] = quat


def write(veh, predict: bool = False) -> None:
    """Poses from the lane positions to the mocap bodies.

    The heading (and pitch) is the chord between the path points ``0.3 L``
    ahead and behind, as a car's body spans its axles: entering a curve the
    rear still follows the lane behind. The poses ``draw_ahead`` will need
    (at the ``tau`` values of the last period) are drawn in the same batch.

    Args:
        veh: the ``Vehicles``.
        predict: a vehicle step: the ``tau`` values ``draw_ahead`` was called
            with since the last one become those prepared from now on.
    """
    if veh.n == 0:
        return
    if predict and veh._taus_seen:
        veh._taus = tuple(dict.fromkeys(veh._taus_seen))[:_MAX_TAUS]
        veh._taus_seen = []
    s, lane, n = veh.s, veh.lane, veh.n
    taus = np.array((0.0,) + veh._taus)
    if not np.count_nonzero(s > veh._lane_len):  # the same points in one batch
        _batch(veh, *_ahead_points(veh, taus, exact0=True), taus)
        return
    dw = veh._dw
    sf, sr = s + dw, s - dw
    ahead = sf > veh._lane_len
    behind = sr < 0.0
    ln = np.empty((len(taus), 3, n), dtype=np.int64)
    ss = np.empty((len(taus), 3, n))
    ln[0, 0] = lane
    ln[0, 1] = np.where(ahead, veh.path[:, 1], lane)
    ln[0, 2] = np.where(behind, veh.prev, lane)
    ss[0, 0] = s
    ss[0, 1] = sf - ahead * veh._lane_len
    ss[0, 2] = sr + behind * veh._prev_len
    if len(taus) > 1:
        ln[1:], ss[1:] = _ahead_points(veh, taus[1:])
    _batch(veh, ln, ss, taus)


def _batch(veh, ln: np.ndarray, ss: np.ndarray, taus: np.ndarray) -> None:
    """Draw row 0 of the points ``(R, 3, N)`` now; keep the others for later."""
    rows = _rows(veh, veh.graph.xyz(ln, ss), taus)
    _apply(veh, rows[0])
    veh._drawn = None
    if len(rows) > 1:
        veh._drawn = _Drawn(
            dict(zip(veh._taus, rows[1:], strict=True)), _state(veh), veh._pose_gen
        )
