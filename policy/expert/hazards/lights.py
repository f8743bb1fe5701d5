"""Light rule: the light of the route's next stop line ahead of the front.

Obeyed while the ego's front is before the line and within ``range``: red
always, yellow unless the line is within braking distance (then the ego commits
and drives through). TF brakes once inside the light's trigger volume at the
line; here the expert approaches a stop point before the line (the junction
entry's setback, at least ``gap``) along the approach profile and brakes fully
there.
"""

from __future__ import annotations

import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.hazards.approach import stop_profile
from sim import car_constants as cc
from sim.traffic.signals import LightState


class LightRule:
    """The light hazard (module docstring).

    State: the stop line committed to on yellow (-1: none).

    Args:
        config: the expert's settings (``lights`` and ``approach`` groups).
    """

    def __init__(self, config: ExpertConfig) -> None:
        self.config = config.lights
        self.approach = config.approach
        self.reset()

    def reset(self) -> None:
        """Forget the yellow commitment (a new route)."""
        self._yellow_go = -1

    def hazard(self, agent, s_ego: float, speed: float):
        """Red or yellow light of the next stop line ahead of the front.

        Args:
            agent: the ``ExpertAgent`` (world, route events).
            s_ego: ego route arc length [m].
            speed: ego speed [m/s].

        Returns:
            ``(present, brake, cap)``: the light stops us; brake now (the front is
            at its stop point); approach speed cap [m/s] or None.
        """
        tr, ev, cfg = agent.world.traffic, agent._events, self.config
        if tr is None or len(ev.light_id) == 0:
            return False, False, None
        front = s_ego + 0.5 * cc.LENGTH
        k = int(np.searchsorted(ev.light_s, front, side="right"))
        if k >= len(ev.light_id):
            return False, False, None
        d = float(ev.light_s[k]) - front  # > 0: the line is ahead
        if d > cfg.range:
            return False, False, None
        state = int(tr.signals.states[ev.light_id[k]])
        if state == LightState.GREEN:
            self._yellow_go = -1
            return False, False, None
        if self._yellow_go == k:
            return False, False, None  # committed on yellow: drive through
        if state == LightState.YELLOW:
            stop = speed * speed / (2.0 * cfg.brake_decel) + 0.5
            if speed > 1.0 and d < stop:  # cannot stop before the line: commit
                self._yellow_go = k
                return False, False, None
        gap = self.entry_gap(ev, float(ev.light_s[k]))
        brake, cap = stop_profile(d - gap, self.approach)
        return True, brake, cap

    def entry_gap(self, ev, s_line: float) -> float:
        """Stop point before the junction entry at ``s_line`` [m] (NPC setback)."""
        if len(ev.entry_s):
            j = int(np.argmin(np.abs(ev.entry_s - s_line)))
            if abs(float(ev.entry_s[j]) - s_line) < 3.0:
                return float(ev.entry_gap[j])
        return self.config.gap
