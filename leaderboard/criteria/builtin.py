"""CARLA leaderboard 1.0's eight criteria as registered ``Criterion`` objects.

Registered in judging order (collisions, red lights, stop signs, outside route
lanes, then the four that end a route: deviation, timeout, blocked, completion),
which is also the order of CARLA's results keys. ``ip_order`` is CARLA's criteria
order (route_scenario's ``_create_test_criteria``: completion, outside lanes,
collisions, red lights, stop signs, deviation, blocked), the order of the
infraction-penalty product. Penalties: pedestrian 0.50, vehicle 0.60, static
0.65, red light 0.70, stop 0.80 (the outside-lanes share is scored apart, in RC or
IP by the scoring mode).
"""

from __future__ import annotations

from leaderboard.criteria.base import (
    COMPLETED_MESSAGE,
    TIMEOUT_MESSAGE,
    Infraction,
    InfractionType,
    StopReason,
    blocked_message,
    completion_message,
    deviation_message,
)
from leaderboard.criteria.collision import collisions
from leaderboard.criteria.outside_lanes import outside_route_lanes
from leaderboard.criteria.red_light import red_lights
from leaderboard.criteria.registry import Context, Kind, register
from leaderboard.criteria.stop_sign import stop_signs

T = InfractionType


def _end(ctx: Context):
    """``(row, t, pos)`` of the judged route's last row."""
    e = ctx.end
    return e, float(ctx.log.t[e]), ctx.log.pos[e].copy()


@register
class Collision:
    """CollisionTest: contacts with pedestrians, vehicles and everything else."""

    name = "collision"
    kinds = (
        Kind(T.COLLISION_PEDESTRIAN, "collisions_pedestrian", 0.50),
        Kind(T.COLLISION_VEHICLE, "collisions_vehicle", 0.60),
        Kind(T.COLLISION_STATIC, "collisions_layout", 0.65),
    )
    terminating = False
    ip_order = 2

    def detect(self, ctx: Context) -> list[Infraction]:
        """See ``criteria.collision.collisions``."""
        return collisions(ctx.log, ctx.end)


@register
class RedLight:
    """RunningRedLightTest."""

    name = "red_light"
    kinds = (Kind(T.TRAFFIC_LIGHT_INFRACTION, "red_light", 0.70),)
    terminating = False
    ip_order = 3

    def detect(self, ctx: Context) -> list[Infraction]:
        """See ``criteria.red_light.red_lights``."""
        return red_lights(ctx.log, ctx.road_map, ctx.end)


@register
class StopSign:
    """RunningStopTest."""

    name = "stop_sign"
    kinds = (Kind(T.STOP_INFRACTION, "stop_infraction", 0.80),)
    terminating = False
    ip_order = 4

    def detect(self, ctx: Context) -> list[Infraction]:
        """See ``criteria.stop_sign.stop_signs``."""
        return stop_signs(
            ctx.log, ctx.road_map, ctx.route, ctx.route_index, ctx.end, lanes=ctx.lanes
        )


@register
class OutsideRouteLanes:
    """OutsideRouteLanesTest; leaves its per-row flags in ``outside_flags``."""

    name = "outside_route_lanes"
    kinds = (Kind(T.OUTSIDE_ROUTE_LANES_INFRACTION, "outside_route_lanes"),)
    terminating = False
    ip_order = 1

    def detect(self, ctx: Context) -> list[Infraction]:
        """See ``criteria.outside_lanes.outside_route_lanes``."""
        events, flags = outside_route_lanes(
            ctx.log, ctx.road_map, ctx.route, ctx.end, lanes=ctx.lanes
        )
        ctx.outputs["outside_flags"] = flags
        return events


class _Fired:
    """A route-ending criterion: one event on the last row if it fired there."""

    terminating = True
    reason: StopReason
    kind: InfractionType

    def detect(self, ctx: Context) -> list[Infraction]:
        """The event, if the monitor's ``fired`` holds this criterion's reason."""
        if ctx.end < 0 or self.reason not in ctx.monitor.fired:
            return []
        return [self.event(ctx, *_end(ctx))]

    def event(self, ctx, end, t, p) -> Infraction:
        """The event at the last row."""
        raise NotImplementedError


@register
class InRoute(_Fired):
    """InRouteTest: the route deviation."""

    name = "in_route"
    kinds = (Kind(T.ROUTE_DEVIATION, "route_dev"),)
    ip_order = 5
    reason, kind = StopReason.ROUTE_DEVIATION, T.ROUTE_DEVIATION

    def event(self, ctx, end, t, p) -> Infraction:
        """CARLA's deviation event (``x``, ``y``, ``z``)."""
        return Infraction.located(self.kind, end, t, p, deviation_message(p))


@register
class Timeout(_Fired):
    """The route's timeout node (a criterion here, so the events are one list)."""

    name = "timeout"
    kinds = (Kind(T.ROUTE_TIMEOUT, "route_timeout"),)
    ip_order = 7
    reason, kind = StopReason.TIMEOUT, T.ROUTE_TIMEOUT

    def event(self, ctx, end, t, p) -> Infraction:
        """The timeout event, with the route's budget [s]."""
        data = {"timeout": ctx.monitor.timeout_s}
        return Infraction(self.kind, end, t, p, TIMEOUT_MESSAGE, data)


@register
class Blocked(_Fired):
    """ActorSpeedAboveThresholdTest: the agent got blocked."""

    name = "blocked"
    kinds = (Kind(T.VEHICLE_BLOCKED, "vehicle_blocked"),)
    ip_order = 6
    reason, kind = StopReason.BLOCKED, T.VEHICLE_BLOCKED

    def event(self, ctx, end, t, p) -> Infraction:
        """CARLA's blocked event (``x``, ``y``, ``z``)."""
        return Infraction.located(self.kind, end, t, p, blocked_message(p))


@register
class RouteCompletion:
    """RouteCompletionTest: the completion summary, and the goal when reached."""

    name = "route_completion"
    kinds = (Kind(T.ROUTE_COMPLETION), Kind(T.ROUTE_COMPLETED))
    terminating = True
    ip_order = 0

    def detect(self, ctx: Context) -> list[Infraction]:
        """ROUTE_COMPLETION on the last row, plus ROUTE_COMPLETED if reached."""
        if ctx.end < 0:
            return []
        end, t, p = _end(ctx)
        mon = ctx.monitor
        out = [
            Infraction(
                T.ROUTE_COMPLETION,
                end,
                t,
                p,
                completion_message(mon.rc),
                {"route_completed": mon.rc},
            )
        ]
        if mon.completion.completed:
            out.append(Infraction(T.ROUTE_COMPLETED, end, t, p, COMPLETED_MESSAGE, {}))
        return out
