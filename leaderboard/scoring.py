"""Route and global scores: DS = RC x IP, CARLA leaderboard 1.0 penalties.

Two modes, the same driving score:

- ``"paper"`` (default, the paper's text): RC excludes the share of the completed
  route driven outside the route lanes, ``RC = RC_dist x (1 - p/100)``; IP has only
  the per-event penalty factors.
- ``"lb1"`` (CARLA leaderboard 1.0's statistics manager): ``RC = RC_dist`` and IP
  carries the off-lane share as a factor ``(1 - p/100)``.

Here ``RC_dist`` is the route completion of the criteria (100 once the goal is
reached) and ``p`` the outside-route-lanes percentage. Per route
``DS_i = max(RC_i x IP_i, 0)``; globally the mean of each score over the routes, the
sample standard deviation (n - 1; None for one route, "NaN" in the JSON, as CARLA),
and infractions per km as leaderboard 1.0's final revision: the sum over routes with
RC > 0 of ``count_i / km_i``, ``km_i = RC_dist_i / 100 x keypoint length_i / 1000``.

Version History:
    1: first version: LB1.0 penalties (pedestrian 0.50, vehicle 0.60, static 0.65,
       red light 0.70, stop 0.80), paper and lb1 modes, LB1-final per-km rates.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from leaderboard.criteria.base import Infraction, InfractionType

SCORING_VERSION = 1
SCORING_MODES = ("paper", "lb1")

PENALTIES: Mapping[InfractionType, float] = {
    InfractionType.COLLISION_PEDESTRIAN: 0.50,
    InfractionType.COLLISION_VEHICLE: 0.60,
    InfractionType.COLLISION_STATIC: 0.65,
    InfractionType.TRAFFIC_LIGHT_INFRACTION: 0.70,
    InfractionType.STOP_INFRACTION: 0.80,
}

# CARLA's results keys for each counted type, in the results-file order.
INFRACTION_KEYS: Mapping[str, InfractionType] = {
    "collisions_pedestrian": InfractionType.COLLISION_PEDESTRIAN,
    "collisions_vehicle": InfractionType.COLLISION_VEHICLE,
    "collisions_layout": InfractionType.COLLISION_STATIC,
    "red_light": InfractionType.TRAFFIC_LIGHT_INFRACTION,
    "stop_infraction": InfractionType.STOP_INFRACTION,
    "outside_route_lanes": InfractionType.OUTSIDE_ROUTE_LANES_INFRACTION,
    "route_dev": InfractionType.ROUTE_DEVIATION,
    "route_timeout": InfractionType.ROUTE_TIMEOUT,
    "vehicle_blocked": InfractionType.VEHICLE_BLOCKED,
}
KEY_OF: Mapping[InfractionType, str] = {v: k for k, v in INFRACTION_KEYS.items()}

# The paper's table (Table "Performance Comparison"), plus the LB1 stop reasons.
PAPER_COLUMNS = (
    ("DS", "score_composed"),
    ("RC", "score_route"),
    ("IP", "score_penalty"),
    ("Collision Pedestrian", "collisions_pedestrian"),
    ("Collision Vehicle", "collisions_vehicle"),
    ("Collision Others", "collisions_layout"),
    ("Violation Red", "red_light"),
    ("Violation Stop", "stop_infraction"),
    ("Offroad", "outside_route_lanes"),
    ("Route deviation", "route_dev"),
    ("Timeout", "route_timeout"),
    ("Blocked", "vehicle_blocked"),
)


def scoring_tag(mode: str = "paper") -> str:
    """The ``scoring_version`` string written to results, e.g. ``"paper-v1"``."""
    check_mode(mode)
    return f"{mode}-v{SCORING_VERSION}"


def check_mode(mode: str) -> str:
    """Return ``mode`` or raise ``ValueError`` listing the modes."""
    if mode not in SCORING_MODES:
        raise ValueError(
            f"scoring mode: expected one of {SCORING_MODES}: got {mode!r}; to fix, "
            "pass --scoring paper or --scoring lb1"
        )
    return mode


def keypoint_length(keypoints: np.ndarray) -> float:
    """CARLA's ``compute_route_length``: 3D polyline length of the keypoints [m]."""
    k = np.asarray(keypoints, dtype=np.float64).reshape(-1, 3)
    return (
        float(np.linalg.norm(np.diff(k, axis=0), axis=1).sum()) if len(k) > 1 else 0.0
    )


@dataclass(frozen=True)
class RouteScore:
    """One route's scores.

    Attributes:
        rc: route completion as scored [%] (``score_route``).
        ip: infraction penalty in [0, 1] (``score_penalty``).
        ds: driving score [%] (``score_composed`` = max(rc x ip, 0)).
        rc_distance: route completion of the criteria [%] (the km driven use it).
        outside_percentage: share of the covered route outside route lanes [%].
        completed: the goal was reached.
        route_length: keypoint polyline length [m].
        counts: CARLA key -> number of events.
        messages: CARLA key -> message strings.
        mode: "paper" or "lb1".
    """

    rc: float
    ip: float
    ds: float
    rc_distance: float
    outside_percentage: float
    completed: bool
    route_length: float
    counts: Mapping[str, int] = field(default_factory=dict)
    messages: Mapping[str, list[str]] = field(default_factory=dict)
    mode: str = "paper"

    @property
    def km_driven(self) -> float:
        """``rc_distance / 100 x route_length / 1000`` [km]."""
        return self.rc_distance / 100.0 * self.route_length / 1000.0


def score_infractions(
    infractions: Sequence[Infraction], route_length: float, mode: str = "paper"
) -> RouteScore:
    """Score a route from its traffic events (as CARLA's statistics manager).

    Args:
        infractions: the route's events (``criteria.detect_all``), including the
            ROUTE_COMPLETION summary and ROUTE_COMPLETED when reached.
        route_length: keypoint polyline length [m].
        mode: "paper" or "lb1".
    """
    check_mode(mode)
    factor = 1.0
    rc_dist = 0.0
    completed = False
    pct = 0.0
    messages: dict[str, list[str]] = {k: [] for k in INFRACTION_KEYS}
    for ev in infractions:
        if ev.type in PENALTIES:
            factor *= PENALTIES[ev.type]
        if ev.type == InfractionType.OUTSIDE_ROUTE_LANES_INFRACTION:
            pct += float(ev.data["percentage"])
        if ev.type in KEY_OF:
            messages[KEY_OF[ev.type]].append(ev.message)
        if ev.type == InfractionType.ROUTE_COMPLETED:
            completed = True
        elif ev.type == InfractionType.ROUTE_COMPLETION and not completed:
            rc_dist = float(ev.data.get("route_completed", 0.0))
    if completed:
        rc_dist = 100.0
    keep = 1.0 - pct / 100.0
    if mode == "lb1":
        rc, ip = rc_dist, factor * keep
    else:
        rc, ip = rc_dist * keep, factor
    return RouteScore(
        rc=rc,
        ip=ip,
        ds=max(rc * ip, 0.0),
        rc_distance=rc_dist,
        outside_percentage=pct,
        completed=completed,
        route_length=float(route_length),
        counts={k: len(v) for k, v in messages.items()},
        messages=messages,
        mode=mode,
    )


def score_route(
    log, infractions: Sequence[Infraction], mode: str = "paper"
) -> RouteScore:
    """Score a route of ``log`` (its keypoints give the route length)."""
    return score_infractions(infractions, keypoint_length(log.keypoints), mode)


@dataclass(frozen=True)
class GlobalScore:
    """Scores over routes.

    Attributes:
        ds, rc, ip: means of the routes' scores.
        ds_std, rc_std, ip_std: sample standard deviations (n - 1), None for n < 2.
        per_km: CARLA key -> infractions per km (LB1 final).
        n_routes: number of routes.
        total_length: summed keypoint lengths [m].
        km_driven: summed km driven.
    """

    ds: float
    rc: float
    ip: float
    ds_std: float | None
    rc_std: float | None
    ip_std: float | None
    per_km: Mapping[str, float]
    n_routes: int
    total_length: float
    km_driven: float

    def paper_table(self) -> dict[str, float]:
        """The paper's table columns: DS, RC, IP and the per-km rates."""
        vals = {
            "score_composed": self.ds,
            "score_route": self.rc,
            "score_penalty": self.ip,
        }
        vals.update(self.per_km)
        return {name: float(vals[key]) for name, key in PAPER_COLUMNS}


def _std(x: np.ndarray) -> float | None:
    return float(np.std(x, ddof=1)) if len(x) > 1 else None


def aggregate(
    scores: Sequence[RouteScore], total_routes: int | None = None
) -> GlobalScore:
    """Global scores over routes (CARLA's ``compute_global_statistics``).

    Args:
        scores: the routes' scores.
        total_routes: divisor of the means (default ``len(scores)``).
    """
    n = len(scores) if total_routes is None else int(total_routes)
    if n <= 0:
        raise ValueError(
            "aggregate: expected at least one route: got 0; to fix, score routes first"
        )
    rc = np.array([s.rc for s in scores], dtype=np.float64)
    ip = np.array([s.ip for s in scores], dtype=np.float64)
    ds = np.array([s.ds for s in scores], dtype=np.float64)
    per_km = {k: 0.0 for k in INFRACTION_KEYS}
    for s in scores:
        km = s.km_driven
        if s.rc_distance > 0 and km > 0:
            for k in INFRACTION_KEYS:
                per_km[k] += s.counts.get(k, 0) / km
    std = (lambda x: _std(x)) if n == len(scores) else (lambda x: _std_n(x, n))
    return GlobalScore(
        ds=float(ds.sum() / n),
        rc=float(rc.sum() / n),
        ip=float(ip.sum() / n),
        ds_std=std(ds),
        rc_std=std(rc),
        ip_std=std(ip),
        per_km=per_km,
        n_routes=n,
        total_length=float(sum(s.route_length for s in scores)),
        km_driven=float(sum(s.km_driven for s in scores)),
    )


def _std_n(x: np.ndarray, n: int) -> float | None:
    """CARLA's std with the mean over ``n`` routes (missing routes count as 0)."""
    if n < 2:
        return None
    mean = x.sum() / n
    return math.sqrt(float(((x - mean) ** 2).sum()) / (n - 1))
