"""Independent re-scoring: mjtown scores as CARLA's statistics manager, bit for bit.

``carla_stats`` restates CARLA leaderboard 1.0's statistics manager (three
revisions of its per-km rule) without mjtown's scoring code; every hand-built
episode, a never-driven route and two real runs (the committed expert baseline and
a fresh smoke run of a constant-throttle agent with collisions, a red light,
off-lane driving and deviations) are scored by both and compared with ``==``.
"""

from __future__ import annotations

import pytest

from leaderboard.criteria import judge
from leaderboard.results import GlobalRecord, Results, RouteRecord
from leaderboard.scoring import PER_KM_RULES, score_infractions, score_route
from leaderboard.status import route_status
from leaderboard.types import RouteStatus
from scenarios.routes.route_file import read_routes
from tests._support import carla_stats as cs
from tests._support.lb_cli import REPO, load, run_smoke
from tests._support.lb_episodes import build_log, fixture_names, load_fixture, road_map

REVISION = {"lb1-0.9.10": "0.9.10", "lb1-2021": "2021", "lb1-final": "final"}
BASELINE = REPO / "leaderboard" / "baselines" / "smoke_expert.json"
SMOKE = REPO / "scenarios" / "data" / "routes" / "smoke.xml"
_CACHE: dict = {}


def judged(name):
    if name not in _CACHE:
        spec = load_fixture(name)
        log = build_log(spec)
        _CACHE[name] = (spec, log, judge(log, road_map()))
    return _CACHE[name]


def carla_route(j, keypoints, failure=""):
    """CARLA's route record of a judged route (its events as CARLA's criteria)."""
    evs = [
        {"type": e.type.name, "message": e.message, "dict": e.data}
        for e in j.infractions
        if e.type.name != "ROUTE_TIMEOUT"
    ]
    timed_out = any(e.type.name == "ROUTE_TIMEOUT" for e in j.infractions)
    return cs.route_statistics(cs.criteria_of(evs), timed_out, keypoints, failure)


def assert_same_global(g: GlobalRecord, c: dict) -> None:
    sd = {"score_route": g.std_route, "score_penalty": g.std_penalty}
    sd["score_composed"] = g.std_composed
    for k, v in c["scores"].items():
        assert getattr(g, k) == v, k
        assert (sd[k] if sd[k] is not None else "NaN") == c["scores_std_dev"][k], k
    for k in cs.KEYS:
        assert g.infractions[k] == c["infractions"][k], k
    assert g.total_length == c["meta"]["total_length"]
    assert g.status == c["status"]
    assert [list(e) for e in g.exceptions] == [list(e) for e in c["meta"]["exceptions"]]


@pytest.mark.parametrize("name", fixture_names())
def test_route_scores_are_carlas(name):
    spec, log, j = judged(name)
    s = score_route(log, j.infractions, "lb1")
    c = carla_route(j, spec["route"])
    assert s.rc == c["scores"]["score_route"]
    assert s.ip == c["scores"]["score_penalty"]
    assert s.ds == c["scores"]["score_composed"]
    assert s.route_length == c["meta"]["route_length"]
    assert route_status(j).value == c["status"]
    for k in cs.KEYS:
        assert s.messages[k] == c["infractions"][k], k


def _fixture_records():
    mine, carla = [], []
    for i, name in enumerate(fixture_names()):
        spec, log, j = judged(name)
        s = score_route(log, j.infractions, "lb1")
        mine.append(RouteRecord.from_score(name, i, route_status(j), s))
        c = carla_route(j, spec["route"])
        carla.append(c | {"route_id": f"RouteScenario_{name}", "index": i})
    # a route whose agent could not be set up: it never drove
    i = len(mine)
    kp = [[2.0, 0.0, 0.0], [200.0, 0.0, 0.0]]
    setup = RouteStatus.AGENT_SETUP
    mine.append(RouteRecord.from_score("x", i, setup, score_infractions((), 198.0)))
    c = cs.route_statistics(None, False, kp, "Agent couldn't be set up")
    carla.append(c | {"route_id": "RouteScenario_x", "index": i})
    return mine, carla


@pytest.mark.parametrize("rule", PER_KM_RULES)
def test_global_record_is_carlas(rule):
    mine, carla = _fixture_records()
    n = len(mine)
    res = Results(progress=(0, n), extra={"per_km": rule}).merge(mine).finalize()
    assert_same_global(
        res.global_record, cs.global_statistics(carla, n, REVISION[rule])
    )
    assert res.entry_status.value == cs.entry_status(carla, (n, n), n)
    assert res.entry_status.value == "Finished with agent errors"
    # missing routes: CARLA's mean over the planned total, std over the records
    part = Results(progress=(0, n + 2), extra={"per_km": rule}).merge(mine)
    c = cs.global_statistics(carla, n + 2, REVISION[rule])
    assert_same_global(part.global_record, c)
    assert part.finalize().entry_status.value == cs.entry_status(
        carla, (n, n + 2), n + 2
    )


def test_never_driven_route_is_carlas():
    kp = [[2.0, 0.0, 0.0], [200.0, 0.0, 0.0]]
    c = cs.route_statistics(None, False, kp, "Agent couldn't be set up")
    s = score_infractions((), cs.route_length(kp), "lb1")
    assert c["scores"] == {
        "score_route": 0.0,
        "score_penalty": 1.0,
        "score_composed": 0.0,
    }
    assert (s.rc, s.ip, s.ds) == tuple(c["scores"].values())
    assert c["status"] == RouteStatus.AGENT_SETUP.value


def _records_as_carla(d: dict) -> list[dict]:
    return d["_checkpoint"]["records"]


def _events_of(rec: dict) -> tuple[list[dict], bool]:
    """A record's events in CARLA's shape (at most one collision type here)."""
    inf = rec["infractions"]
    evs = []
    if rec["scores"]["score_route"] == 100.0:
        evs.append({"type": "ROUTE_COMPLETED", "message": "", "dict": {}})
    rc = rec["rc_distance"]
    evs.append(
        {"type": "ROUTE_COMPLETION", "message": "", "dict": {"route_completed": rc}}
    )
    typ = {v: k for k, v in cs.KEY.items()}
    for key, msgs in inf.items():
        if key in typ:
            extra = {"percentage": rec["outside_percentage"]}
            for m in msgs:
                evs.append({"type": typ[key], "message": m, "dict": extra})
    return evs, bool(inf["route_timeout"])


def test_real_constant_agent_run_is_carlas(tmp_path):
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, "--scoring", "lb1", "--per-km", "lb1-final")
    assert p.returncode == 0, p.stderr
    d = load(ckpt)
    assert d["per_km"] == "lb1-final" and d["scoring_version"] == "lb1-v2"
    recs = _records_as_carla(d)
    routes = {f"RouteScenario_{r.id}": r for r in read_routes(SMOKE)}
    kinds = set()
    for rec in recs:
        inf = rec["infractions"]
        cols = [k for k in ("collisions_layout", "collisions_vehicle") if inf[k]]
        assert len(cols) <= 1  # so the order of the collision product is known
        evs, timed_out = _events_of(rec)
        c = cs.route_statistics(
            cs.criteria_of(evs), timed_out, routes[rec["route_id"]].waypoints
        )
        assert rec["scores"] == c["scores"]
        assert rec["meta"]["route_length"] == c["meta"]["route_length"]
        assert rec["status"] == c["status"]
        kinds |= {k for k, v in rec["infractions"].items() if v}
    # the run exercises several criteria (not a clean drive)
    assert len(kinds) >= 3 and "route_dev" in kinds
    n = len(recs)
    assert_same_global(
        GlobalRecord.from_json(d["_checkpoint"]["global_record"]),
        cs.global_statistics(recs, n, "final"),
    )
    mine = [RouteRecord.from_json(r) for r in recs]
    for rule in PER_KM_RULES:
        g = GlobalRecord.from_records(mine, n, rule)
        assert_same_global(g, cs.global_statistics(recs, n, REVISION[rule]))
    progress = tuple(d["_checkpoint"]["progress"])
    assert d["entry_status"] == cs.entry_status(recs, progress, n)
    assert d["entry_status"] == "Finished with agent errors"


def test_committed_baseline_is_carlas():
    d = load(BASELINE)
    recs = _records_as_carla(d)
    assert d["per_km"] == "lb1-0.9.10"
    g = GlobalRecord.from_json(d["_checkpoint"]["global_record"])
    assert_same_global(g, cs.global_statistics(recs, len(recs), "0.9.10"))
    routes = {f"RouteScenario_{r.id}": r for r in read_routes(SMOKE)}
    for rec in recs:
        length = cs.route_length(routes[rec["route_id"]].waypoints)
        assert rec["meta"]["route_length"] == length
    assert d["entry_status"] == cs.entry_status(recs, (3, 3), 3) == "Finished"
