"""Poses of the NPC vehicles from their lane positions, written to the mocap bodies.

The heading (and pitch) is the chord between the path points ``0.3 L`` ahead and
behind, as a car's body spans its axles; during a lane change the pose is shifted
onto the lateral path (``lane_change.offsets``). Functions of the ``Vehicles``
(``veh``), split out of ``sim.traffic.vehicles``.
"""

from __future__ import annotations

import numpy as np

from sim.traffic import lane_change
from sim.traffic.actors import PARK_Z

_PARKED = np.array([0.0, 0.0, PARK_Z])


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
    g, n = veh.graph, veh.n
    s = veh.s + veh.speed * tau
    lane, nxt, length = veh.lane, veh.path[:, 1], veh._lane_len
    dw = veh._dw
    ln3, s3 = veh._ln3, veh._s3
    sa, sb = s + dw, s - dw
    over, ahead, behind, past = s > length, sa > length, sb < 0.0, sb > length
    ln3[:n] = np.where(over, nxt, lane)
    ln3[n : 2 * n] = np.where(ahead, nxt, lane)
    ln3[2 * n :] = np.where(behind, veh.prev, np.where(past, nxt, lane))
    s3[:n] = s - over * length
    s3[n : 2 * n] = sa - ahead * length
    s3[2 * n :] = sb + behind * veh._prev_len - past * length
    draw(veh, g.xyz(ln3, s3), tau)


def draw(veh, xyz: np.ndarray, tau: float = 0.0) -> None:
    """Poses from ``(3N, 3)`` centre, ahead and behind points.

    Sets ``pos``, ``yaw``, ``pitch`` and the mocap bodies' poses; vehicles in
    a lane change are shifted onto their lateral path (``lane_change``).
    """
    n = veh.n
    d = xyz[n : 2 * n] - xyz[2 * n :]
    yaw = np.arctan2(d[:, 1], d[:, 0])
    pos = xyz[:n]
    if veh.lc.n_changing or veh._offset_drawn:
        lane_change.offsets(veh, pos, yaw, tau)
    veh.yaw = yaw
    if veh._n_parked:
        pos[~veh.active] = _PARKED
    veh.pos = pos
    quat = veh._quat
    if np.count_nonzero(d[:, 2]):
        veh.pitch = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
        h = np.empty((2, n))
        h[0], h[1] = 0.5 * veh.yaw, -0.5 * veh.pitch
        c, sn = np.cos(h), np.sin(h)
        cy, cp, sy, sp = c[0], c[1], sn[0], sn[1]
        veh._pitched = True
        quat[:, 0] = cy * cp
        quat[:, 1] = -sy * sp
        quat[:, 2] = cy * sp
        quat[:, 3] = sy * cp
    else:  # level: a rotation about z only
        veh.pitch = veh._zeros.copy()
        h = 0.5 * veh.yaw
        quat[:, 0] = np.cos(h)
        if veh._pitched:
            quat[:, 1:3] = 0.0
            veh._pitched = False
        quat[:, 3] = np.sin(h)
    veh.data.mocap_pos[veh._rows] = pos
    veh.data.mocap_quat[veh._rows] = quat


def write(veh) -> None:
    """Poses from the lane positions to the mocap bodies.

    The heading (and pitch) is the chord between the path points ``0.3 L``
    ahead and behind, as a car's body spans its axles: entering a curve the
    rear still follows the lane behind.
    """
    if veh.n == 0:
        return
    g, s, lane, n = veh.graph, veh.s, veh.lane, veh.n
    dw = veh._dw
    sf, sr = s + dw, s - dw
    ahead = sf > veh._lane_len
    behind = sr < 0.0
    ln3 = veh._ln3
    ln3[:n] = lane
    ln3[n : 2 * n] = np.where(ahead, veh.path[:, 1], lane)
    ln3[2 * n :] = np.where(behind, veh.prev, lane)
    s3 = veh._s3
    s3[:n] = s
    s3[n : 2 * n] = sf - ahead * veh._lane_len
    s3[2 * n :] = sr + behind * veh._prev_len
    draw(veh, g.xyz(ln3, s3))
