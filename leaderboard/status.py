"""Route and entry statuses by CARLA leaderboard 1.0's rules.

``route_status`` turns a judged route (and a run-time failure, if any) into its
status as CARLA's statistics manager does (the only place a route status is
made); ``entry_status`` gives the run's status at the end as CARLA's
``save_global_record`` and evaluator do. The enums are ``leaderboard.types``'.
"""

from __future__ import annotations

from collections.abc import Iterable

from leaderboard.criteria.base import StopReason
from leaderboard.types import EntryStatus, RouteStatus


def route_status(judgement, failure: str = "") -> RouteStatus:
    """A route's status, CARLA's statistics-manager rule.

    "Completed" if the goal was reached, whatever else happened. Otherwise
    "Failed", then " - " and the last assigned of: ``failure`` (the run-time
    failure), the timeout, a route deviation, a block (CARLA assigns the crash
    message, then the timeout node, then the criteria in order; the last wins).
    Plain "Failed" when none applies (the log just ended).

    Args:
        judgement: the route's ``criteria.Judgement`` (``completed``, ``fired``),
            or None for a route that never drove (set-up, sensors, world build).
        failure: "" or the text after "Failed - " of a run-time failure
            ("Agent crashed", "Simulation crashed", "Physics diverged").
    """
    if judgement is not None and judgement.completed:
        return RouteStatus.COMPLETED
    fired = set(judgement.fired) if judgement is not None else set()
    status = RouteStatus(f"Failed - {failure}") if failure else RouteStatus.FAILED
    for reason, st in (
        (StopReason.TIMEOUT, RouteStatus.TIMED_OUT),
        (StopReason.ROUTE_DEVIATION, RouteStatus.DEVIATED),
        (StopReason.BLOCKED, RouteStatus.BLOCKED),
    ):
        if reason in fired:
            status = st
    return status


def entry_status(
    statuses: Iterable[RouteStatus],
    progress: tuple[int, int],
    crashed: bool = False,
    rejected: bool = False,
) -> EntryStatus:
    """The entry's status at the end of a run (CARLA's rules).

    Rejected or Crashed if the run stopped so; "Finished with missing data" if
    fewer records than routes or progress short of the total; "Finished with agent
    errors" if any route's status contains "Agent"; else "Finished".

    Args:
        statuses: the records' route statuses.
        progress: ``(next route index, total routes)``.
        crashed: the run stopped on a simulation crash.
        rejected: the run stopped on invalid sensors.
    """
    statuses = list(statuses)
    if rejected:
        return EntryStatus.REJECTED
    if crashed:
        return EntryStatus.CRASHED
    total = progress[1]
    if len(statuses) != total or progress[0] != total:
        return EntryStatus.FINISHED_MISSING_DATA
    if any(RouteStatus(s).is_agent_error for s in statuses):
        return EntryStatus.FINISHED_AGENT_ERRORS
    return EntryStatus.FINISHED
