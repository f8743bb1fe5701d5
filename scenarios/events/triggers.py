"""When an event fires: the ego reaching a route distance, or a point.

As scenario_runner's ``InTriggerDistanceToLocationAlongRoute`` and
``InTriggerDistanceToLocation``; both read the ego's route arc length and position.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RouteDistanceTrigger:
    """Fires once the ego's arc length along the route reaches ``s``.

    Attributes:
        s: route arc length of the trigger point [m].
    """

    s: float

    def fired(self, s_ego: float, xy: np.ndarray) -> bool:
        """True when ``s_ego`` [m] is at or past the trigger point."""
        return s_ego >= self.s


@dataclass(frozen=True)
class PointTrigger:
    """Fires when the ego comes within ``radius`` of a point.

    Attributes:
        x, y: the point [m].
        radius: [m].
    """

    x: float
    y: float
    radius: float = 2.0

    def fired(self, s_ego: float, xy: np.ndarray) -> bool:
        """True when ``xy`` ``(2,)`` [m] is within ``radius`` of the point."""
        return float(np.hypot(xy[0] - self.x, xy[1] - self.y)) <= self.radius


Trigger = RouteDistanceTrigger | PointTrigger
