"""AgentBlockedTest = ActorSpeedAboveThresholdTest(0.1 m/s, 180 s), ends the route.

The timer runs from the last step whose speed (norm of the velocity) was >= 0.1 m/s
(or from the first step); blocked once more than 180 s passed below the threshold.
"""

from __future__ import annotations

import numpy as np

SPEED_THRESHOLD = 0.1  # [m/s]
BELOW_THRESHOLD_MAX_TIME = 180.0  # [s]


class BlockedTracker:
    """Incremental AgentBlockedTest."""

    def __init__(self) -> None:
        self.t_last_valid: float | None = None
        self.failed = False

    def update(self, t: float, speed: float) -> bool:
        """Advance with sim time [s] and speed [m/s]; True once blocked."""
        if self.failed:
            return True
        if speed < SPEED_THRESHOLD and self.t_last_valid is not None:
            if t - self.t_last_valid > BELOW_THRESHOLD_MAX_TIME:
                self.failed = True
        else:
            self.t_last_valid = float(t)
        return self.failed


def speed_norm(vel: np.ndarray) -> np.ndarray:
    """``(T,)`` speed [m/s] as CARLA's ``get_velocity``: the velocity's norm."""
    v = np.asarray(vel, dtype=np.float64)
    return np.sqrt((v * v).sum(-1))


def agent_blocked(log, end: int | None = None) -> int | None:
    """First row at which the agent counts as blocked, or None."""
    tr = BlockedTracker()
    last = len(log) - 1 if end is None else min(end, len(log) - 1)
    speed = speed_norm(log.vel)
    t = log.t
    for i in range(last + 1):
        if tr.update(float(t[i]), float(speed[i])):
            return i
    return None
