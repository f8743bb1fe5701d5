"""The approach to a stop point shared by the light, stop-sign and junction rules.

The expert drives at most ``sqrt(2 a d)`` fast at ``d`` metres from the point
(``a`` the approach deceleration, floored at ``min_speed``) and brakes fully
once within ``tolerance`` of it.
"""

from __future__ import annotations

import math

from policy.expert.config import ApproachConfig


def stop_profile(d: float, cfg: ApproachConfig) -> tuple[bool, float | None]:
    """Brake now if ``d`` [m] to the stop point is ~0, else a speed cap [m/s].

    Returns:
        ``(brake, cap)``: ``(True, None)`` at the point, else ``(False, cap)``.
    """
    if d <= cfg.tolerance:
        return True, None
    v = math.sqrt(2.0 * cfg.decel * d)
    return False, max(cfg.min_speed, v)
