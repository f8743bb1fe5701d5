"""Scoring: CARLA's formulas on hand-computed numbers, every criterion, every rule.

Each expected number below is worked out by hand in the comment beside it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from leaderboard.criteria import judge
from leaderboard.criteria.base import Infraction, InfractionType
from leaderboard.scoring import (
    PENALTIES,
    PER_KM_DEFAULT,
    PER_KM_RULES,
    SCORING_VERSION,
    RouteScore,
    aggregate,
    keypoint_length,
    per_km_rates,
    route_km,
    score_infractions,
    score_route,
    scoring_tag,
)
from tests._support.lb_episodes import build_log, fixture_names, load_fixture, road_map

T = InfractionType


def _ev(t, step=0, **data):
    return Infraction(t, step, 0.0, np.zeros(3), t.name, data)


def test_penalty_table():
    assert {k.name: v for k, v in PENALTIES.items()} == {
        "COLLISION_PEDESTRIAN": 0.50,
        "COLLISION_VEHICLE": 0.60,
        "COLLISION_STATIC": 0.65,
        "TRAFFIC_LIGHT_INFRACTION": 0.70,
        "STOP_INFRACTION": 0.80,
    }
    assert scoring_tag("lb1") == f"lb1-v{SCORING_VERSION}" == "lb1-v2"
    with pytest.raises(ValueError, match="expected one of"):
        scoring_tag("lb2")
    assert PER_KM_RULES == ("lb1-0.9.10", "lb1-2021", "lb1-final")
    assert PER_KM_DEFAULT == "lb1-0.9.10"  # the paper's code's rule
    with pytest.raises(ValueError, match="per-km rule: expected one of"):
        per_km_rates([], "lb2")


# (event, CARLA key, IP, the route's DS at RC 50 %) for every criterion.
CRITERIA = [
    (T.COLLISION_PEDESTRIAN, "collisions_pedestrian", 0.50, 25.0),  # 50 x 0.5
    (T.COLLISION_VEHICLE, "collisions_vehicle", 0.60, 30.0),  # 50 x 0.6
    (T.COLLISION_STATIC, "collisions_layout", 0.65, 32.5),  # 50 x 0.65
    (T.TRAFFIC_LIGHT_INFRACTION, "red_light", 0.70, 35.0),  # 50 x 0.7
    (T.STOP_INFRACTION, "stop_infraction", 0.80, 40.0),  # 50 x 0.8
    (T.ROUTE_DEVIATION, "route_dev", 1.0, 50.0),  # ends the route, no factor
    (T.VEHICLE_BLOCKED, "vehicle_blocked", 1.0, 50.0),  # ends the route, no factor
    (T.ROUTE_TIMEOUT, "route_timeout", 1.0, 50.0),  # ends the route, no factor
]


@pytest.mark.parametrize(("kind", "key", "ip", "ds"), CRITERIA)
@pytest.mark.parametrize("mode", ["paper", "lb1"])
def test_each_criterion_hand_computed(kind, key, ip, ds, mode):
    evs = [_ev(kind, 3), _ev(T.ROUTE_COMPLETION, 9, route_completed=50.0)]
    s = score_infractions(evs, 1000.0, mode)
    assert (s.rc, s.ip, s.ds) == (50.0, ip, ds)  # exact: one product each
    assert s.counts[key] == 1 and sum(s.counts.values()) == 1
    assert s.messages[key] == [kind.name]
    assert s.km_driven == 0.5  # 50 / 100 x 1000 / 1000
    g = {r: aggregate([s], per_km=r).per_km[key] for r in PER_KM_RULES}
    assert g["lb1-final"] == 2.0  # 1 / 0.5 km
    assert g["lb1-2021"] == 2.0  # 1 / max(0.5, 0.001)
    assert g["lb1-0.9.10"] == 0.02  # 1 / max(50 x 1000 / 1000, 0.001) = 1 / 50


@pytest.mark.parametrize("mode", ["paper", "lb1"])
def test_outside_lanes_hand_computed(mode):
    evs = [
        _ev(T.ROUTE_COMPLETION, 9, route_completed=80.0),
        _ev(T.OUTSIDE_ROUTE_LANES_INFRACTION, 9, percentage=25.0, distance=200.0),
    ]
    s = score_infractions(evs, 1000.0, mode)
    if mode == "lb1":
        assert (s.rc, s.ip) == (80.0, 0.75)  # IP x (1 - 25 / 100)
    else:
        assert (s.rc, s.ip) == (60.0, 1.0)  # RC 80 x 0.75
    assert s.ds == 60.0 and s.outside_percentage == 25.0
    assert s.km_driven == 0.8  # RC_dist 80 % either way
    assert s.counts["outside_route_lanes"] == 1


def test_completion_hand_computed():
    evs = [_ev(T.ROUTE_COMPLETION, 5, route_completed=99.5), _ev(T.ROUTE_COMPLETED, 5)]
    s = score_infractions(evs, 10.0)
    assert s.rc == 100.0 and s.completed and s.ip == 1.0 and s.ds == 100.0


def test_never_driven_scores_ip_one():
    # CARLA's statistics manager on a route with no scenario: RC 0, IP 1.0, DS 0.
    for mode in ("paper", "lb1"):
        s = score_infractions((), 1234.5, mode)
        assert (s.rc, s.ip, s.ds, s.rc_distance) == (0.0, 1.0, 0.0, 0.0)
        assert s.route_length == 1234.5 and not s.completed
    g = aggregate([score_infractions((), 100.0), _full(100.0, 1.0, 1000.0)])
    assert g.ip == 1.0  # (1.0 + 1.0) / 2: a set-up failure does not drag IP down
    assert g.ds == 50.0 and g.rc == 50.0


def test_penalties_multiply_in_carla_order():
    # Step order: red light, stop, vehicle, outside-lanes summary at the end.
    evs = [
        _ev(T.TRAFFIC_LIGHT_INFRACTION, 1),
        _ev(T.STOP_INFRACTION, 2),
        _ev(T.COLLISION_VEHICLE, 3),
        _ev(T.COLLISION_PEDESTRIAN, 4),
        _ev(T.COLLISION_STATIC, 5),
        _ev(T.STOP_INFRACTION, 6),
        _ev(T.ROUTE_COMPLETION, 9, route_completed=50.0),
        _ev(T.OUTSIDE_ROUTE_LANES_INFRACTION, 9, percentage=30.0),
    ]
    s = score_infractions(evs, 1000.0, "lb1")
    # CARLA: completion, outside lanes, collisions (by time), red light, stops.
    want = 1.0
    for f in (1 - 30.0 / 100, 0.6, 0.5, 0.65, 0.7, 0.8, 0.8):
        want *= f
    assert s.ip == want  # bit-exact: the same products in the same order
    assert s.ip == pytest.approx(0.7 * 0.6 * 0.5 * 0.65 * 0.7 * 0.8 * 0.8)  # 0.061152
    assert s.ds == pytest.approx(50.0 * 0.061152)  # 3.0576
    paper = score_infractions(evs, 1000.0, "paper")
    assert paper.rc == 35.0  # 50 x 0.7
    assert paper.ip == pytest.approx(0.6 * 0.5 * 0.65 * 0.7 * 0.8 * 0.8)  # 0.08736
    assert paper.ds == pytest.approx(s.ds, rel=1e-15)


@pytest.mark.parametrize("name", fixture_names())
def test_paper_and_lb1_same_ds_on_fixtures(name):
    spec = load_fixture(name)
    log = build_log(spec)
    evs = judge(log, road_map()).infractions
    paper, lb1 = score_route(log, evs, "paper"), score_route(log, evs, "lb1")
    assert paper.ds == pytest.approx(lb1.ds, rel=1e-12, abs=1e-12)
    e = spec["expected"]
    if "rc_lb1" in e:
        assert lb1.rc == pytest.approx(e["rc_lb1"]) and lb1.ip == pytest.approx(
            e["ip_lb1"]
        )
    assert paper.route_length == pytest.approx(keypoint_length(spec["route"]))


@pytest.mark.parametrize("name", fixture_names())
def test_per_km_one_route(name):
    spec = load_fixture(name)
    log = build_log(spec)
    s = score_route(log, judge(log, road_map()).infractions)
    g = aggregate([s], per_km="lb1-final")
    assert g.ds_std is None and g.rc_std is None and g.ip_std is None
    old = aggregate([s], per_km="lb1-0.9.10")
    for k, v in spec["expected"]["per_km"].items():  # the fixtures' numbers: final
        assert g.per_km[k] == pytest.approx(v, rel=1e-9), k
        # every fixture route drove (RC > 0): the 0.9.10 rule lacks the / 100
        assert old.per_km[k] == pytest.approx(v / 100, rel=1e-9), k


def _full(rc, ip, length, **counts):
    return RouteScore(
        rc=rc,
        ip=ip,
        ds=rc * ip,
        rc_distance=rc,
        outside_percentage=0.0,
        completed=rc == 100,
        route_length=length,
        counts=counts,
    )


# A: RC 100 on 1000 m, 1 vehicle hit and 2 red lights; B: RC 50 on 500 m, 1
# pedestrian; C: never moved (RC 0) on 2000 m, 1 static hit and the timeout.
ROUTES = [
    _full(100.0, 0.6 * 0.7 * 0.7, 1000.0, collisions_vehicle=1, red_light=2),
    _full(50.0, 0.5, 500.0, collisions_pedestrian=1),
    _full(0.0, 0.65, 2000.0, collisions_layout=1, route_timeout=1),
]
PER_KM = {
    # final: km 1.0 and 0.25; C skipped.
    "lb1-final": {"collisions_vehicle": 1.0, "red_light": 2.0,
                  "collisions_pedestrian": 4.0, "collisions_layout": 0.0,
                  "route_timeout": 0.0},
    # 2021: km max(1.0, 0.001), max(0.25, 0.001), max(0, 0.001): C adds 1000 each.
    "lb1-2021": {"collisions_vehicle": 1.0, "red_light": 2.0,
                 "collisions_pedestrian": 4.0, "collisions_layout": 1000.0,
                 "route_timeout": 1000.0},
    # 0.9.10: km = RC x L / 1000 with RC in %: 100, 25 and the 0.001 floor.
    "lb1-0.9.10": {"collisions_vehicle": 0.01, "red_light": 0.02,
                   "collisions_pedestrian": 0.04, "collisions_layout": 1000.0,
                   "route_timeout": 1000.0},
}  # fmt: skip


@pytest.mark.parametrize("rule", PER_KM_RULES)
def test_per_km_rules_hand_computed(rule):
    g = aggregate(ROUTES, per_km=rule)
    assert g.per_km_rule == rule
    for k, v in PER_KM[rule].items():
        assert g.per_km[k] == pytest.approx(v, rel=1e-12), (rule, k)
    for k in ("stop_infraction", "outside_route_lanes", "route_dev", "vehicle_blocked"):
        assert g.per_km[k] == 0.0
    assert [route_km(s, rule) for s in ROUTES] == {
        "lb1-final": [1.0, 0.25, None],
        "lb1-2021": [1.0, 0.25, 0.001],
        "lb1-0.9.10": [100.0, 25.0, 0.001],
    }[rule]
    # The same means whatever the rule: DS (42 + 25 + 0) / 3, IP (0.294+0.5+0.65)/3
    assert g.ds == pytest.approx((100 * 0.294 + 25.0) / 3)  # 18.1333
    assert g.ip == pytest.approx((0.294 + 0.5 + 0.65) / 3)  # 0.48133
    assert g.rc == 50.0 and g.km_driven == 1.25 and g.total_length == 3500.0


def test_per_km_floor_on_a_short_drive():
    # RC 0.01 % of 5 m: 0.5 mm driven; one collision.
    s = _full(0.01, 0.6, 5.0, collisions_vehicle=1)
    got = {r: per_km_rates([s], r)["collisions_vehicle"] for r in PER_KM_RULES}
    assert got["lb1-0.9.10"] == 1000.0  # 0.01 x 5 / 1000 = 5e-5 km < the floor
    assert got["lb1-2021"] == 1000.0  # 5e-7 km < the floor
    assert got["lb1-final"] == pytest.approx(2.0e6)  # 1 / 5e-7 km, no floor


def test_aggregate_three_routes():
    # DS 100, 42, 0 (RC 100, 50, 0) on 1000, 500, 2000 m routes; 1, 2, 5 vehicle hits.
    s = [
        _full(100.0, 1.0, 1000.0, collisions_vehicle=1),
        _full(50.0, 0.84, 500.0, collisions_vehicle=2),
        _full(0.0, 0.6**5, 2000.0, collisions_vehicle=5),
    ]
    g = aggregate(s, per_km="lb1-final")
    assert g.ds == pytest.approx(142.0 / 3)  # 47.333
    assert g.rc == pytest.approx(50.0)
    # sample std of DS: deviations 52.667, -5.333, -47.333; sum sq 5042.667 / 2
    assert g.ds_std == pytest.approx(50.2129, abs=1e-4)
    assert g.rc_std == pytest.approx(50.0)  # 100, 50, 0
    # per km: 1 / 1.0 km + 2 / 0.25 km; the RC 0 route is skipped
    assert g.per_km["collisions_vehicle"] == pytest.approx(9.0)
    # 0.9.10: 1 / 100 + 2 / 25 + 5 / 0.001
    old = aggregate(s)
    assert old.per_km["collisions_vehicle"] == pytest.approx(0.01 + 0.08 + 5000.0)
    assert g.km_driven == pytest.approx(1.25)
    assert g.total_length == pytest.approx(3500.0)
    t = g.paper_table()
    assert list(t)[:3] == ["DS", "RC", "IP"]
    assert t["Collision Vehicle"] == pytest.approx(9.0)


def test_aggregate_simple_std_and_missing_routes():
    s = [_full(100.0, 1.0, 1000.0), _full(100.0, 0.42, 1000.0)]
    s.append(_full(100.0, 0.2, 1000.0))
    g = aggregate(s)
    assert g.ds == pytest.approx(54.0)
    assert g.ds_std == pytest.approx(math.sqrt(1708.0))  # (46^2 + 12^2 + 34^2) / 2
    # CARLA with 4 routes planned and 3 records: mean over 4 (DS 162 / 4 = 40.5),
    # the std's sum of squares over the 3 records, divided by 4 - 1:
    # (59.5^2 + 1.5^2 + 20.5^2) / 3 = (3540.25 + 2.25 + 420.25) / 3 = 1320.9167
    g4 = aggregate(s, total_routes=4)
    assert g4.ds == 40.5 and g4.n_routes == 4
    assert g4.ds_std == pytest.approx(math.sqrt(3962.75 / 3))


def test_keypoint_length_is_carlas():
    # 3-4-0 and 0-0-12 legs: 5 + 12 m; float32 coordinates as carla.Location.
    assert keypoint_length([[0, 0, 0], [3, 4, 0], [3, 4, 12]]) == 17.0
    kp = [[0.1, 0.2, 0.0], [100.37, -5.11, 0.25]]
    f = np.float32
    dx, dy, dz = (float(f(b)) - float(f(a)) for a, b in zip(*kp, strict=True))
    assert keypoint_length(kp) == math.sqrt(dx * dx + dy * dy + dz * dz)
    assert keypoint_length([[1.0, 2.0, 3.0]]) == 0.0
