"""Stop-sign rule: a full stop in each stop-sign trigger box the route passes.

The ego approaches the box along the approach profile, stops fully with its
centre or front in the box until slower than ``stop_speed``, then ignores that
sign until it no longer affects the ego (TF's "affected": the ego or one of the
``lookahead`` 1-m route points ahead in the box). Signs farther than ``range``
from the ego are ignored.
"""

from __future__ import annotations

import math

import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.hazards import geometry as G
from policy.expert.hazards.approach import stop_profile
from sim import car_constants as cc


class StopSignRule:
    """The stop-sign hazard (module docstring).

    State: which of the route's sign visits are done.

    Args:
        config: the expert's settings (``stop_signs`` and ``approach`` groups).
    """

    def __init__(self, config: ExpertConfig) -> None:
        self.config = config.stop_signs
        self.approach = config.approach
        self.reset(0)

    def reset(self, n_visits: int) -> None:
        """A new route passing ``n_visits`` sign boxes: none done."""
        self._done = np.zeros(n_visits, dtype=bool)

    def hazard(self, agent, x, y, yaw, speed, s_ego):
        """Brake for a sign, or cap the approach speed.

        Args:
            agent: the ``ExpertAgent`` (route, its index, route events).
            x: ego position east [m].
            y: ego position north [m].
            yaw: ego heading [rad].
            speed: ego speed [m/s].
            s_ego: ego route arc length [m].

        Returns:
            ``(brake, cap)``: brake now; approach speed cap [m/s] or None.
        """
        ev, cfg, ap = agent._events, self.config, self.approach
        if len(ev.sign_id) == 0:
            return False, None
        lo = np.searchsorted(ev.sign_s, s_ego - 10.0)
        if lo >= len(ev.sign_s) or ev.sign_s[lo] > s_ego + cfg.range + 5:
            return False, None  # no box of the route within reach
        near = np.hypot(ev.sign_xy[:, 0] - x, ev.sign_xy[:, 1] - y) < cfg.range
        if not near.any():
            return False, None
        r, i = agent.route, agent._idx
        ahead = r.points[i + 1 : i + 1 + cfg.lookahead, :2]
        front = (
            x + 0.5 * cc.LENGTH * math.cos(yaw),
            y + 0.5 * cc.LENGTH * math.sin(yaw),
        )
        pts = np.vstack([[x, y], front, ahead])
        idx = np.flatnonzero(near)
        inside = G.points_in_quads(pts, ev.sign_quad[idx])  # (k, P)
        affected = inside[:, [0] + list(range(2, len(pts)))].any(1)
        brake, cap = False, None
        for k, e in enumerate(idx):
            if not affected[k] or self._done[e]:
                continue
            in_box = bool(inside[k, 0] or inside[k, 1])
            if speed < ap.stop_speed and in_box:
                self._done[e] = True  # stop completed: ignore this visit
                continue
            d_box = float(ev.sign_s[e]) - (s_ego + 0.5 * cc.LENGTH)
            now, v = stop_profile(d_box, ap)
            if in_box or now:
                brake = True
            else:
                cap = v if cap is None else min(cap, v)
        return brake, cap
