"""Route and global scores: DS = RC x IP, CARLA leaderboard 1.0 penalties.

Two modes, the same driving score:

- ``"paper"`` (default, the paper's text): RC excludes the share of the completed
  route driven outside the route lanes, ``RC = RC_dist x (1 - p/100)``; IP has only
  the per-event penalty factors.
- ``"lb1"`` (CARLA leaderboard 1.0's statistics manager): ``RC = RC_dist`` and IP
  carries the off-lane share as a factor ``(1 - p/100)``.

Here ``RC_dist`` is the route completion of the criteria (100 once the goal is
reached) and ``p`` the outside-route-lanes percentage. IP is the product of the
factors in CARLA's order (the criteria's: outside lanes, collisions, red lights,
stop signs; by time within each), so it agrees with CARLA's to the last bit. A
route that never drove (set-up failed) scores RC 0, IP 1.0, DS 0, as CARLA's
statistics manager gives it. Per route ``DS_i = max(RC_i x IP_i, 0)``;
globally the mean of each score over the routes (summed in index order, as CARLA),
the sample standard deviation (n - 1; None for one route, "NaN" in the JSON) and
the infractions per km, ``sum_i count_i / km_i`` under one of three revisions of
CARLA's rule (``PER_KM_RULES``), with ``RC_dist`` as CARLA's ``score_route``:

- ``"lb1-0.9.10"`` (default; the statistics manager of the CARLA 0.9.10-era
  leaderboard, which TransFuser and the paper's code ship): ``km_i = max(RC_i x
  L_i / 1000, 0.001)`` with RC in percent (no /100, so every rate of a driven route
  is 100x too small) and every route counted: an infraction on an RC 0 route adds
  1000 to its rate.
- ``"lb1-2021"`` (the leaderboard-1.0 branch from January 2021): ``km_i =
  max(RC_i / 100 x L_i / 1000, 0.001)``, every route counted.
- ``"lb1-final"`` (the branch's final revision, June 2023): routes with RC 0 are
  skipped, ``km_i = RC_i / 100 x L_i / 1000``.

``L_i`` is the keypoint-polyline length of route i [m].

Version History:
    1: first version: LB1.0 penalties (pedestrian 0.50, vehicle 0.60, static 0.65,
       red light 0.70, stop 0.80), paper and lb1 modes, LB1-final per-km rates.
    2: IP 1.0 for never-driven routes; IP multiplied in CARLA's order; sums in
       index order; the per-km rule chosen from ``PER_KM_RULES`` (default
       lb1-0.9.10); the route timeout fires when more than T has passed since the
       route's first tick (was: T since t = 0, two ticks early).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from leaderboard.criteria import registry
from leaderboard.criteria.base import Infraction, InfractionType
from leaderboard.criteria.registry import DEFAULT_IP_ORDER

SCORING_VERSION = 2
SCORING_MODES = ("paper", "lb1")
PER_KM_RULES = ("lb1-0.9.10", "lb1-2021", "lb1-final")
PER_KM_DEFAULT = "lb1-0.9.10"
MIN_KM = 0.001  # [km] the floor of a route's km in the lb1-0.9.10 / lb1-2021 rules

# Per-event penalty factors, CARLA's results keys (in the results-file order) and
# the order of the IP product, as the registered criteria declare them
# (``leaderboard.criteria.registry``; live views: a registered criterion shows up).
PENALTIES = registry.PENALTIES
INFRACTION_KEYS = registry.INFRACTION_KEYS
KEY_OF = registry.KEY_OF
_CRITERION_ORDER = registry.IP_ORDER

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
    """The ``scoring_version`` string written to results, e.g. ``"paper-v2"``."""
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


def check_per_km(rule: str) -> str:
    """Return ``rule`` or raise ``ValueError`` listing ``PER_KM_RULES``."""
    if rule not in PER_KM_RULES:
        raise ValueError(
            f"per-km rule: expected one of {list(PER_KM_RULES)}: got {rule!r}; to "
            f"fix, pass --per-km {PER_KM_DEFAULT} (the paper's) or lb1-final"
        )
    return rule


def keypoint_length(keypoints: np.ndarray) -> float:
    """CARLA's ``compute_route_length``: 3D polyline length of the keypoints [m].

    As CARLA: the coordinates as ``carla.Location`` holds them (float32), the
    segment lengths summed in order in double precision.

    Args:
        keypoints: ``(K, 3)`` [m].
    """
    k = np.asarray(keypoints, dtype=np.float64).reshape(-1, 3)
    k = k.astype(np.float32).astype(np.float64).tolist()
    length = 0.0
    for (ax, ay, az), (bx, by, bz) in zip(k[:-1], k[1:], strict=True):
        dx, dy, dz = bx - ax, by - ay, bz - az
        length += math.sqrt(dx * dx + dy * dy + dz * dz)
    return length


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

    With no events (a route that never drove) RC is 0, IP 1.0 and DS 0.

    Args:
        infractions: the route's events (``criteria.detect_all``, in step order),
            including the ROUTE_COMPLETION summary and ROUTE_COMPLETED when reached.
        route_length: keypoint polyline length [m].
        mode: "paper" or "lb1".
    """
    check_mode(mode)
    order = _CRITERION_ORDER
    ordered = sorted(infractions, key=lambda e: order.get(e.type, DEFAULT_IP_ORDER))
    ip = 1.0
    rc_dist = 0.0
    completed = False
    pct = 0.0
    messages: dict[str, list[str]] = {k: [] for k in INFRACTION_KEYS}
    for ev in infractions:
        if ev.type in KEY_OF:
            messages[KEY_OF[ev.type]].append(ev.message)
    for ev in ordered:
        if ev.type in PENALTIES:
            ip *= PENALTIES[ev.type]
        elif ev.type == InfractionType.OUTSIDE_ROUTE_LANES_INFRACTION:
            p = float(ev.data["percentage"])
            pct += p
            if mode == "lb1":
                ip *= 1 - p / 100
        elif ev.type == InfractionType.ROUTE_COMPLETED:
            completed = True
        elif ev.type == InfractionType.ROUTE_COMPLETION and not completed:
            rc_dist = float(ev.data.get("route_completed", 0.0))
    if completed:
        rc_dist = 100.0
    rc = rc_dist if mode == "lb1" else rc_dist * (1.0 - pct / 100.0)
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
        per_km: CARLA key -> infractions per km (under ``per_km_rule``).
        n_routes: number of routes.
        total_length: summed keypoint lengths [m].
        km_driven: summed km driven (``RC_dist / 100 x L / 1000`` per route).
        per_km_rule: the per-km rule (one of ``PER_KM_RULES``).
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
    per_km_rule: str = PER_KM_DEFAULT

    def paper_table(self) -> dict[str, float]:
        """The paper's table columns: DS, RC, IP and the per-km rates."""
        vals = {
            "score_composed": self.ds,
            "score_route": self.rc,
            "score_penalty": self.ip,
        }
        vals.update(self.per_km)
        return {name: float(vals[key]) for name, key in PAPER_COLUMNS}


def route_km(score: RouteScore, rule: str = PER_KM_DEFAULT) -> float | None:
    """The km a route's infractions are divided by, None if the rule skips it.

    Args:
        score: the route's scores (``rc_distance`` [%] is CARLA's ``score_route``).
        rule: one of ``PER_KM_RULES``.
    """
    rc, length = score.rc_distance, score.route_length
    if rule == "lb1-0.9.10":
        return max(rc * length / 1000.0, MIN_KM)
    if rule == "lb1-2021":
        return max(rc / 100 * length / 1000.0, MIN_KM)
    check_per_km(rule)
    km = rc / 100 * length / 1000.0
    return km if rc != 0 and km > 0 else None


def per_km_rates(
    scores: Sequence[RouteScore], rule: str = PER_KM_DEFAULT
) -> dict[str, float]:
    """CARLA key -> the sum over routes of ``count_i / km_i`` (``route_km``)."""
    check_per_km(rule)
    out = {k: 0.0 for k in INFRACTION_KEYS}
    for s in scores:
        km = route_km(s, rule)
        if km is None:
            continue
        for k in INFRACTION_KEYS:
            out[k] += s.counts.get(k, 0) / km
    return out


def _mean_std(x: Sequence[float], n: int) -> tuple[float, float | None]:
    """CARLA's mean over ``n`` routes and sample std, summed in order.

    Missing routes (``len(x) < n``) count as 0 in the mean and not in the std's sum
    of squares, as CARLA's ``compute_global_statistics``.
    """
    total = 0.0
    for v in x:
        total += v
    mean = total / float(n)
    if n < 2:
        return mean, None
    sq = 0.0
    for v in x:
        sq += math.pow(v - mean, 2)
    return mean, math.sqrt(sq / float(n - 1))


def aggregate(
    scores: Sequence[RouteScore],
    total_routes: int | None = None,
    per_km: str = PER_KM_DEFAULT,
) -> GlobalScore:
    """Global scores over routes (CARLA's ``compute_global_statistics``).

    Args:
        scores: the routes' scores, in index order.
        total_routes: divisor of the means (default ``len(scores)``).
        per_km: the per-km rule (one of ``PER_KM_RULES``).
    """
    n = len(scores) if total_routes is None else int(total_routes)
    if n <= 0:
        raise ValueError(
            "aggregate: expected at least one route: got 0; to fix, score routes first"
        )
    ds, ds_std = _mean_std([s.ds for s in scores], n)
    rc, rc_std = _mean_std([s.rc for s in scores], n)
    ip, ip_std = _mean_std([s.ip for s in scores], n)
    total_length = 0.0
    km_driven = 0.0
    for s in scores:
        total_length += s.route_length
        km_driven += s.km_driven
    return GlobalScore(
        ds=ds,
        rc=rc,
        ip=ip,
        ds_std=ds_std,
        rc_std=rc_std,
        ip_std=ip_std,
        per_km=per_km_rates(scores, per_km),
        n_routes=n,
        total_length=total_length,
        km_driven=km_driven,
        per_km_rule=per_km,
    )
