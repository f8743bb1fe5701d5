"""From a driven route to its record: criteria, scoring and the status text.

The runner calls ``judge`` with the frozen ``EpisodeLog`` (or ``failed`` when there
is nothing to judge); both return a ``types.RouteResult`` whose ``record`` is the
``RouteRecord`` JSON (CARLA 1.0 keys plus mjtown's). The status comes from
``status.route_status`` alone; a route that never drove scores RC 0, IP 1.0, DS 0
(CARLA's statistics manager on a route with no scenario).
"""

from __future__ import annotations

import logging

from leaderboard import criteria, results, scoring
from leaderboard.status import route_status
from leaderboard.types import DIVERGED, RouteResult

log = logging.getLogger(__name__)


_SENSOR_ICONS = {
    "sensor.camera.rgb": "carla_camera",
    "sensor.camera.depth": "carla_camera",
    "sensor.camera.semantic_segmentation": "carla_camera",
    "sensor.lidar.ray_cast": "carla_lidar",
    "sensor.lidar.ray_cast_semantic": "carla_lidar",
    "sensor.other.gnss": "carla_gnss",
    "sensor.other.imu": "carla_imu",
    "sensor.speedometer": "carla_speedometer",
}


def sensor_icons(specs) -> list[str]:
    """CARLA's ``sensors`` list of a suite (icon names, in spec order)."""
    return [_SENSOR_ICONS.get(s.type, s.type) for s in specs]


def _ids(job, route, config) -> dict:
    return {
        "town": route.town,
        "seed": int(job.seed),
        "weather": job.weather or "route",
        "scenarios": config.scenario_set,
    }


def _extra(job, message: str, **kw) -> dict:
    d = {
        "repetition": int(job.repetition),
        "condition": int(job.condition),
        "base_seed": int(job.base_seed),
    }
    if message:
        d["message"] = message
    d.update(kw)
    return d


def failed(job, route, config, reason: str, message: str, fatal: str):
    """A route that never drove (planning, agent set-up, sensors, world build).

    Args:
        job: the job.
        route: its route.
        config: the run's configuration.
        reason: the failure text after "Failed - ".
        message: one line on what happened.
        fatal: "" to go on with the next route, "Rejected" or "Crashed" to stop.
    """
    length = scoring.keypoint_length(route.waypoints)
    rec = results.RouteRecord.from_score(
        route.id,
        job.index,
        route_status(None, reason),
        scoring.score_infractions((), length, config.scoring),
        extra=_extra(job, message),
        **_ids(job, route, config),
    )
    log.warning("route %s (%d): %s: %s", route.id, job.index, reason, message)
    return RouteResult(job.index, rec.to_json(), fatal=fatal, message=message)


def judge(
    job, route, config, ep, road_map, stop, failure, message, wall: float, monitor=None
):
    """Judge a driven route: criteria on the log, scores, status, record.

    ``monitor`` is the runner's ``OnlineMonitor`` (reused by ``criteria.judge`` when
    it saw every row, instead of a replay).
    """
    j = criteria.judge(ep, road_map, monitor=monitor)
    score = scoring.score_route(ep, list(j.infractions), mode=config.scoring)
    h = ep.state_hash()
    rec = results.RouteRecord.from_score(
        route.id,
        job.index,
        route_status(j, failure),
        score,
        duration_system=float(wall),
        duration_game=float(ep.duration),
        state_hash=h,
        physics_diverged=failure == DIVERGED,
        extra=_extra(job, message, steps=len(ep)),
        **_ids(job, route, config),
    )
    if failure:
        log.warning("route %s (%d): %s: %s", route.id, job.index, failure, message)
    d = rec.to_json()
    hits = collisions(j.infractions)
    if hits:  # who was hit (additive: CARLA's messages are unchanged)
        d["collisions"] = hits
    return RouteResult(job.index, d, state_hash=h, steps=len(ep), message=message)


def collisions(infractions) -> list[dict]:
    """The other party of every counted collision, for the results record.

    Each is ``{"step", "t", "type", "other", "owner", "class"}``: the log row, the
    simulated time [s], the infraction type, the other party's actor-snapshot id
    (``"traffic/vehicle/3"``, ``"authored/broken_truck/truck"``; ``"static:<geom>"``
    for the town's own geometry), its owner (the id's first part: "ego",
    "traffic", "event", "authored", or "town") and its semantic class id.
    """
    out = []
    for ev in infractions:
        other = ev.data.get("other") if isinstance(ev.data, dict) else None
        if other is None:
            continue
        owner = "town" if other.startswith("static:") else other.split("/", 1)[0]
        out.append(
            {
                "step": int(ev.step),
                "t": float(ev.t),
                "type": ev.type.value,
                "other": other,
                "owner": owner,
                "class": int(ev.data.get("class", -1)),
            }
        )
    return out
