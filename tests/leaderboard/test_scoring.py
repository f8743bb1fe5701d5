"""Scoring: penalties, paper vs lb1 (same DS), aggregate mean / sample std / per km."""

from __future__ import annotations

import math

import numpy as np
import pytest
from lb_episodes import build_log, fixture_names, load_fixture, road_map

from leaderboard.criteria import judge
from leaderboard.criteria.base import Infraction, InfractionType
from leaderboard.scoring import (
    PENALTIES,
    SCORING_VERSION,
    RouteScore,
    aggregate,
    keypoint_length,
    score_infractions,
    score_route,
    scoring_tag,
)


def _ev(t, **data):
    return Infraction(t, 0, 0.0, np.zeros(3), t.name, data)


def test_penalty_table():
    assert {k.name: v for k, v in PENALTIES.items()} == {
        "COLLISION_PEDESTRIAN": 0.50,
        "COLLISION_VEHICLE": 0.60,
        "COLLISION_STATIC": 0.65,
        "TRAFFIC_LIGHT_INFRACTION": 0.70,
        "STOP_INFRACTION": 0.80,
    }
    assert scoring_tag("lb1") == f"lb1-v{SCORING_VERSION}"
    with pytest.raises(ValueError, match="expected one of"):
        scoring_tag("lb2")


def test_penalties_multiply():
    T = InfractionType
    evs = [
        _ev(T.COLLISION_PEDESTRIAN),
        _ev(T.COLLISION_VEHICLE),
        _ev(T.COLLISION_STATIC),
        _ev(T.TRAFFIC_LIGHT_INFRACTION),
        _ev(T.STOP_INFRACTION),
        _ev(T.STOP_INFRACTION),
        _ev(T.ROUTE_COMPLETION, route_completed=50.0),
    ]
    s = score_infractions(evs, 1000.0)
    ip = 0.5 * 0.6 * 0.65 * 0.7 * 0.8 * 0.8  # 0.08736
    assert s.ip == pytest.approx(ip)
    assert s.rc == 50.0
    assert s.ds == pytest.approx(50.0 * ip)  # 4.368
    assert s.km_driven == pytest.approx(0.5)


def test_completed_overrides_rc():
    T = InfractionType
    s = score_infractions(
        [_ev(T.ROUTE_COMPLETION, route_completed=99.5), _ev(T.ROUTE_COMPLETED)], 10.0
    )
    assert s.rc == 100.0 and s.completed


def test_offroad_share_paper_vs_lb1():
    T = InfractionType
    evs = [
        _ev(T.ROUTE_COMPLETION, route_completed=80.0),
        _ev(T.COLLISION_VEHICLE),
        _ev(T.OUTSIDE_ROUTE_LANES_INFRACTION, percentage=25.0, distance=20.0),
    ]
    paper = score_infractions(evs, 1000.0, "paper")
    lb1 = score_infractions(evs, 1000.0, "lb1")
    assert (paper.rc, paper.ip) == pytest.approx((60.0, 0.6))  # 80 x 0.75
    assert (lb1.rc, lb1.ip) == pytest.approx((80.0, 0.45))  # 0.6 x 0.75
    assert paper.ds == pytest.approx(36.0) and lb1.ds == pytest.approx(36.0)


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
    g = aggregate([s])
    assert g.ds_std is None and g.rc_std is None and g.ip_std is None
    for k, v in spec["expected"]["per_km"].items():
        assert g.per_km[k] == pytest.approx(v, rel=1e-9), k


def _score(ds, rc_d, length, vehicles):
    return RouteScore(
        rc=rc_d,
        ip=ds / rc_d if rc_d else 0.0,
        ds=ds,
        rc_distance=rc_d,
        outside_percentage=0.0,
        completed=rc_d == 100,
        route_length=length,
        counts={"collisions_vehicle": vehicles},
    )


def test_aggregate_three_routes():
    # DS 100, 42, 0 (RC 100, 50, 0) on 1000, 500, 2000 m routes; 1, 2, 5 vehicle hits.
    s = [
        _score(100.0, 100.0, 1000.0, 1),
        _score(42.0, 50.0, 500.0, 2),
        _score(0.0, 0.0, 2000.0, 5),
    ]
    g = aggregate(s)
    assert g.ds == pytest.approx(142.0 / 3)  # 47.333
    assert g.rc == pytest.approx(50.0)
    # sample std of DS: deviations 52.667, -5.333, -47.333; sum sq 5042.667 / 2
    assert g.ds_std == pytest.approx(
        math.sqrt(((100 - 142 / 3) ** 2 + (42 - 142 / 3) ** 2 + (142 / 3) ** 2) / 2)
    )
    assert g.ds_std == pytest.approx(50.2129, abs=1e-4)
    assert g.rc_std == pytest.approx(50.0)  # 100, 50, 0
    # per km: 1 / 1.0 km + 2 / 0.25 km; the RC 0 route is skipped
    assert g.per_km["collisions_vehicle"] == pytest.approx(9.0)
    assert g.km_driven == pytest.approx(1.25)
    assert g.total_length == pytest.approx(3500.0)
    t = g.paper_table()
    assert list(t)[:3] == ["DS", "RC", "IP"] and t[
        "Collision Vehicle"
    ] == pytest.approx(9.0)


def test_aggregate_simple_std():
    s = [
        _score(100.0, 100.0, 1000.0, 0),
        _score(42.0, 100.0, 1000.0, 0),
        _score(20.0, 100.0, 1000.0, 0),
    ]
    g = aggregate(s)
    assert g.ds == pytest.approx(54.0)
    assert g.ds_std == pytest.approx(math.sqrt(1708.0))  # (46^2 + 12^2 + 34^2) / 2
