"""Route timeout (leaderboard 1.0 ``_estimate_route_timeout``), sim time.

``timeout = int(0.8 s/m x dense route length + 5 s)``; the route times out at the
first step whose elapsed sim time reaches it (scenario_runner's ``Timeout`` node).
"""

from __future__ import annotations

SECONDS_GIVEN_PER_METERS = 0.8  # [s/m]
INITIAL_SECONDS_DELAY = 5.0  # [s]


def route_timeout_seconds(route) -> int:
    """The route's time budget [s] from its dense (1 m) length."""
    return int(SECONDS_GIVEN_PER_METERS * float(route.length) + INITIAL_SECONDS_DELAY)


def route_timeout(log, route=None, end: int | None = None, t_start: float = 0.0):
    """First row with ``t - t_start >= timeout``, or None.

    Args:
        log: an ``EpisodeLog`` (``t`` is sim time since the route started [s]).
        route: the dense route (default ``log.route``).
        end: last row judged (inclusive).
        t_start: sim time at the route's start [s].
    """
    limit = route_timeout_seconds(log.route if route is None else route)
    t = log.t
    last = len(log) - 1 if end is None else min(end, len(log) - 1)
    for i in range(last + 1):
        if t[i] - t_start >= limit:
            return i
    return None
