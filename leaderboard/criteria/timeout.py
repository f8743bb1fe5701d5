"""Route timeout (leaderboard 1.0 ``_estimate_route_timeout``), sim time.

``timeout = int(0.8 s/m x dense route length + 5 s)``. scenario_runner's
``TimeOut`` node starts its clock on the route's first tick and succeeds on the
first tick whose elapsed time is strictly greater (``elapsed > timeout``), so with
20 Hz ticks the route times out on row ``20 x timeout + 1`` (0-based), i.e. after
``20 x timeout + 2`` agent steps. Elapsed time is compared with a 1 us tolerance:
at the exact boundary CARLA's outcome would hang on the rounding of its summed
frame deltas; here it is the exact-arithmetic tick, whatever the float noise of the
logged time.
"""

from __future__ import annotations

SECONDS_GIVEN_PER_METERS = 0.8  # [s/m]
INITIAL_SECONDS_DELAY = 5.0  # [s]
TIME_TOLERANCE = 1e-6  # [s] float noise of summed sim time, far below one tick


def route_timeout_seconds(route) -> int:
    """The route's time budget [s] from its dense (1 m) length."""
    return int(SECONDS_GIVEN_PER_METERS * float(route.length) + INITIAL_SECONDS_DELAY)


def timed_out(t: float, t_first: float, limit: float) -> bool:
    """CARLA's ``TimeOut`` test: more than ``limit`` [s] since the first tick.

    Args:
        t: sim time of this row [s].
        t_first: sim time of the route's first row [s].
        limit: the time budget [s].
    """
    return t - t_first > limit + TIME_TOLERANCE


def route_timeout(log, route=None, end: int | None = None):
    """First row more than the budget after the first row, or None.

    Args:
        log: an ``EpisodeLog`` (``t`` is sim time [s]).
        route: the dense route (default ``log.route``).
        end: last row judged (inclusive).
    """
    limit = route_timeout_seconds(log.route if route is None else route)
    t = log.t
    last = len(log) - 1 if end is None else min(end, len(log) - 1)
    for i in range(last + 1):
        if timed_out(float(t[i]), float(t[0]), limit):
            return i
    return None
