"""Junction yield: yield to NPCs on or granted a connector crossing the ego's own.

The NPCs' own admission rule (``sim.traffic.rules``) holds back NPCs from
connectors the ego is on or about to enter, but not those already granted:
entering while a crossing NPC holds its grant ends with both stopped in the
box. Claims count for ``patience`` s of waiting, occupants always. The ego's
own claims (owner -1 in ``rules.claims``) are not yielded to. The stop point is
the NPCs' setback before the entry, which keeps the front corners clear of
crossing connectors.
"""

from __future__ import annotations

import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.hazards.approach import stop_profile
from sim import car_constants as cc
from sim.traffic import rules


class JunctionYieldRule:
    """The junction yield (module docstring).

    State: how long the ego has waited at the current entry [s].

    Args:
        config: the expert's settings (``junction`` and ``approach`` groups).
    """

    def __init__(self, config: ExpertConfig) -> None:
        self.config = config.junction
        self.approach = config.approach
        self.reset()

    def reset(self) -> None:
        """Forget the wait (a new route)."""
        self._yield_t = 0.0

    def step(self, agent, x: float, y: float, s_ego: float, speed, dt):
        """Yield before the next junction entry ahead of the front.

        Args:
            agent: the ``ExpertAgent`` (world, route events).
            x: ego position east [m].
            y: ego position north [m].
            s_ego: ego route arc length [m].
            speed: ego speed [m/s].
            dt: control step [s].

        Returns:
            ``(vehicle index or -1, brake, cap)``.
        """
        tr, ev, cfg = agent.world.traffic, agent._events, self.config
        if not cfg.enabled or tr is None or len(ev.entry_s) == 0:
            return -1, False, None
        ap = self.approach
        front = s_ego + 0.5 * cc.LENGTH
        k = int(np.searchsorted(ev.entry_s, front, side="right"))
        if k >= len(ev.entry_s):
            return -1, False, None
        d = float(ev.entry_s[k]) - front
        if d > max(cfg.range, speed * speed / (2 * ap.decel) + 3):
            self._yield_t = 0.0
            return -1, False, None
        v = tr.vehicles
        lanes, owners = rules.claims(v)
        hit = ev.entry_conf[k][lanes] & (owners >= 0)  # not the ego's own
        if self._yield_t > cfg.patience:  # occupants only
            hit &= (v.lane[owners] == lanes) | (v.prev[owners] == lanes)
        if not hit.any():
            self._yield_t = 0.0
            return -1, False, None
        if speed < ap.stop_speed:
            self._yield_t += dt
        who = owners[hit]
        near = who[np.argmin(np.hypot(v.pos[who, 0] - x, v.pos[who, 1] - y))]
        brake, cap = stop_profile(d - float(ev.entry_gap[k]), ap)
        return int(near), brake, cap
