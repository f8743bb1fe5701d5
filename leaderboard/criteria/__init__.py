"""CARLA leaderboard 1.0 criteria as pure functions of (log, road map, route).

One criterion per module, with scenario_runner 0.9.10's numbers and messages:
``route_completion``, ``in_route`` (deviation), ``blocked``, ``timeout`` (the four that
end a route), ``collision``, ``red_light``, ``stop_sign``, ``outside_lanes``; each is
a registered ``Criterion`` (``criteria.builtin``, ``criteria.registry``: name,
infraction kinds with results key and penalty, terminating, ``detect(context)``).

``judge`` replays the terminating criteria row by row with the same ``OnlineMonitor``
the runner calls each step (so the two agree by construction), cuts the log at the
first stop, and runs every registered criterion's ``detect`` up to that row.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from leaderboard.criteria import builtin  # noqa: F401 - registers the eight
from leaderboard.criteria.base import Infraction, InfractionType, StopReason
from leaderboard.criteria.blocked import BlockedTracker
from leaderboard.criteria.in_route import InRouteTracker
from leaderboard.criteria.registry import Context, Criterion, Kind, criteria, register
from leaderboard.criteria.route_completion import RouteCompletionTracker
from leaderboard.criteria.timeout import route_timeout_seconds, timed_out

__all__ = [
    "Context",
    "Criterion",
    "Infraction",
    "InfractionType",
    "Judgement",
    "OnlineMonitor",
    "StopReason",
    "detect_all",
    "Kind",
    "criteria",
    "judge",
    "register",
]

# When several fire on one step, the first of these is the stop reason (CARLA:
# a reached target makes the route "Completed" whatever else happened).
_PRIORITY = (
    StopReason.COMPLETED,
    StopReason.ROUTE_DEVIATION,
    StopReason.BLOCKED,
    StopReason.TIMEOUT,
)


class OnlineMonitor:
    """The route-ending criteria, stepped by the runner after each control step.

    Example::

        mon = OnlineMonitor(route, road_map)
        ...
        log.append(...)
        reason = mon.update(log.row(-1))
        if reason is not None:
            break  # mon.fired lists every criterion that fired on this step

    CARLA's four (completion, deviation, blocked, timeout) are stepped here
    directly; a registered criterion with ``terminating = True`` and a
    ``tracker(route, road_map)`` method joins them: its tracker's
    ``update(t, pos, vel) -> bool`` is called on every row after the four, and
    when it returns True the criterion's ``stop_reason`` (any enum member) is
    added to ``fired``, after CARLA's reasons.

    Args:
        route: the dense route.
        road_map: the town's road map (unused by CARLA's four; given to trackers).
        timeout_s: the time budget [s]; default ``route_timeout_seconds(route)``.
            The route times out on the first row more than ``timeout_s`` after
            the first row it sees (CARLA's ``TimeOut`` node).
    """

    def __init__(self, route, road_map=None, timeout_s=None) -> None:
        self.route = route
        self.road_map = road_map
        self.timeout_s = (
            route_timeout_seconds(route) if timeout_s is None else timeout_s
        )
        self.t_first: float | None = None  # sim time of the first row [s]
        self.completion = RouteCompletionTracker(route)
        self.in_route = InRouteTracker(route)
        self.blocked = BlockedTracker()
        self.step = -1
        self.indices: list[int] = []  # dense-route index after each step
        self.fired: tuple[StopReason, ...] = ()
        self.stop: StopReason | None = None
        self._extra = [
            (c.stop_reason, c.tracker(route, road_map))
            for c in criteria()
            if c.terminating and callable(getattr(c, "tracker", None))
        ]

    @property
    def rc(self) -> float:
        """Route completion so far [%] (100 once completed)."""
        return self.completion.rc

    @property
    def index(self) -> int:
        """Current dense-route index."""
        return self.completion.index

    def update(self, row) -> StopReason | None:
        """Judge one step; returns why the route stops now, or None.

        Args:
            row: the step's record with ``t`` [s], ``pos (3,)`` [m], ``vel (3,)``
                [m/s] (``EpisodeLog.row(i)``).
        """
        return self.update_values(row.t, row.pos, row.vel)

    def update_values(self, t: float, pos, vel) -> StopReason | None:
        """``update`` from the row's values (the runner's per-step call, O(1)).

        Args:
            t: sim time [s].
            pos: ``(3,)`` position [m], as logged.
            vel: ``(3,)`` velocity [m/s], as logged.
        """
        if self.stop is not None:
            return self.stop
        self.step += 1
        t = float(t)
        if self.t_first is None:
            self.t_first = t
        vx, vy, vz = float(vel[0]), float(vel[1]), float(vel[2])
        fired = []
        if self.completion.update(pos):
            fired.append(StopReason.COMPLETED)
        self.indices.append(self.completion.index)
        if self.in_route.update(pos):
            fired.append(StopReason.ROUTE_DEVIATION)
        if self.blocked.update(t, math.sqrt(vx * vx + vy * vy + vz * vz)):
            fired.append(StopReason.BLOCKED)
        if timed_out(t, self.t_first, self.timeout_s):
            fired.append(StopReason.TIMEOUT)
        extra = []
        if self._extra:
            extra = [r for r, tr in self._extra if tr.update(t, pos, vel)]
        if fired or extra:
            self.fired = tuple(r for r in _PRIORITY if r in fired) + tuple(extra)
            self.stop = self.fired[0]
        return self.stop


@dataclass(frozen=True)
class Judgement:
    """Everything the criteria say about one route.

    Attributes:
        infractions: all traffic events by step (ROUTE_COMPLETION summary included,
            ROUTE_COMPLETED when reached).
        rc: route completion at the end [%] (CARLA's ``score_route``).
        completed: the goal was reached.
        end_step: last row judged (the stop row, else the log's last row).
        stop: why the route ended (``StopReason.NONE`` if the log just ended).
        fired: every route-ending criterion that fired on ``end_step``.
        route_index: ``(T,)`` dense-route index after each row (-1 after the end).
        timeout_s: the route's time budget [s].
        outside_flags: ``(T,)`` bool rows outside route lanes or on a wrong lane.
    """

    infractions: tuple[Infraction, ...]
    rc: float
    completed: bool
    end_step: int
    stop: StopReason
    fired: tuple[StopReason, ...]
    route_index: np.ndarray
    timeout_s: int
    outside_flags: np.ndarray


def judge(log, road_map, route=None, monitor=None) -> Judgement:
    """Run every criterion over a log.

    Args:
        log: an ``EpisodeLog``.
        road_map: the town's road map.
        route: the dense route (default ``log.route``).
        monitor: the ``OnlineMonitor`` the runner stepped over every row of this
            log (until its stop); its state is used instead of a replay, which
            would give the same (the same code on the same rows). Ignored unless
            it saw every row (or stopped on the last one).
    """
    route = log.route if route is None else route
    n = len(log)
    index = np.full(n, -1, dtype=np.int64)
    t, pos, vel = log.t, log.pos, log.vel
    end = n - 1
    if monitor is not None and monitor.step == n - 1 and len(monitor.indices) == n:
        mon = monitor
        index[:] = mon.indices
    else:
        mon = OnlineMonitor(route, road_map)
        for i in range(n):
            stop = mon.update_values(t[i], pos[i], vel[i])
            index[i] = mon.index
            if stop is not None:
                end = i
                break
    ctx = Context(log, road_map, route, index, end, mon)
    ev: list[Infraction] = []
    for criterion in criteria():
        ev += criterion.detect(ctx)
    flags = ctx.outputs.get("outside_flags")
    if flags is None:
        flags = np.zeros(n, dtype=bool)
    ev.sort(key=lambda e: e.step)
    return Judgement(
        infractions=tuple(ev),
        rc=float(mon.rc),
        completed=bool(mon.completion.completed),
        end_step=end,
        stop=mon.stop or StopReason.NONE,
        fired=mon.fired,
        route_index=index,
        timeout_s=int(mon.timeout_s),
        outside_flags=flags,
    )


def detect_all(log, road_map, route=None) -> list[Infraction]:
    """All traffic events of a log (``judge(...).infractions``)."""
    return list(judge(log, road_map, route).infractions)
