"""The draw-ahead poses prepared by a vehicle step are exactly those drawn on demand.

A vehicle step draws its own poses and those ``draw_ahead`` will need in one batch
(``sim.traffic.poses``); between steps ``draw_ahead`` copies them. Checked bit for
bit against drawing each pose on its own, on Town05 with lane changes under way,
and after ``place`` / ``park`` / a direct speed change between two steps.
"""

from __future__ import annotations

import numpy as np

from sim.traffic import TrafficConfig, poses
from sim.world import World

DT = 0.05


def _drawn(v) -> tuple[bytes, ...]:
    d = v.data
    return tuple(
        np.ascontiguousarray(a).tobytes()
        for a in (v.pos, v.yaw, v.pitch, v.lane_offset, d.mocap_pos, d.mocap_quat)
    )


def _on_demand(v, tau: float) -> tuple[bytes, ...]:
    """The pose at ``tau`` drawn on its own (no prepared batch), then restored."""
    kept, seen = v._drawn, list(v._taus_seen)
    v._drawn = None
    poses.draw_ahead(v, tau)
    out = _drawn(v)
    v._drawn, v._taus_seen = kept, seen
    return out


def test_prepared_draws_equal_draws_on_demand():
    with World("Town05", traffic=TrafficConfig(n_vehicles=80, n_pedestrians=0)) as w:
        tr, v = w.traffic, w.traffic.vehicles
        egos = [e.state() for e in w.egos]
        tr.reset(np.random.default_rng(3), egos)
        checked = hits = changing = 0
        for k in range(int(60.0 / DT)):
            if k == 401:  # between two vehicle steps: by hand, as events do
                v.place(5, int(v.lane[7]), float(v.s[7]) + 20.0, speed=6.0)
            if k == 602:
                v.park(9)
            if k == 803:
                v.speed[11] *= 0.5
            tr.step(k * DT, DT, egos)
            if tr._vtick == 0:  # a vehicle step: nothing drawn ahead
                continue
            tau = DT * tr._vtick
            hits += v._drawn is not None and tau in v._drawn.rows
            changing += v.lc.n_changing > 0
            assert _drawn(v) == _on_demand(v, tau), f"step {k}"
            checked += 1
        print(f"{checked} draws checked, {hits} prepared, {changing} with lane changes")
        assert checked > 700 and hits > 0.9 * checked and changing > 50
