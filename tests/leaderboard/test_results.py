"""Results JSON: round trip, CARLA keys and values, atomic writes, resume merge."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from leaderboard.criteria import judge
from leaderboard.results import LABELS, GlobalRecord, Results, RouteRecord
from leaderboard.scoring import (
    INFRACTION_KEYS,
    keypoint_length,
    score_infractions,
    score_route,
)
from leaderboard.status import entry_status, route_status
from leaderboard.types import EntryStatus, RouteStatus
from tests._support.lb_episodes import build_log, load_fixture, road_map

REPO = Path(__file__).resolve().parents[2]
CARLA_SAMPLE = Path(__file__).parent / "carla" / "sample_result.json"


def record(name: str, index: int) -> RouteRecord:
    spec = load_fixture(name)
    log = build_log(spec)
    j = judge(log, road_map())
    s = score_route(log, j.infractions)
    return RouteRecord.from_score(
        name,
        index,
        route_status(j),
        s,
        duration_game=float(log.t[j.end_step]),
        duration_system=1.5,
        town=log.header.town,
        seed=7,
        weather="ClearNoon",
        scenarios="none",
        state_hash=log.state_hash(),
    )


@pytest.fixture(scope="module")
def three():
    return [
        record("clean", 0),
        record("collision_and_red_light", 1),
        record("timeout", 2),
    ]


def test_record_carla_keys(three):
    d = three[1].to_json()
    assert d["route_id"] == "RouteScenario_collision_and_red_light"
    assert set(d["infractions"]) == set(INFRACTION_KEYS)
    assert d["scores"] == pytest.approx(
        {"score_route": 100.0, "score_penalty": 0.42, "score_composed": 42.0}
    )
    assert set(d["meta"]) == {"duration_system", "duration_game", "route_length"}
    assert d["meta"]["route_length"] == pytest.approx(198.0)
    assert d["status"] == "Completed" and len(d["state_hash"]) == 64


def test_global_three_routes(three):
    res = Results(progress=(0, 3), extra={"per_km": "lb1-final"}).merge(three)
    res = res.finalize()
    assert res.per_km_rule == "lb1-final"
    g = res.global_record
    # DS 100, 42, 82.323 (= 100 x 163 / 198)
    ds = [100.0, 42.0, 100 * 163 / 198]
    mean = sum(ds) / 3  # 74.774
    assert g.score_composed == pytest.approx(mean)
    assert g.std_composed == pytest.approx(
        math.sqrt(sum((x - mean) ** 2 for x in ds) / 2)
    )
    # deviations 25.226, -32.774, 7.549: sum sq 636.33 + 1074.16 + 56.98 = 1767.47
    assert g.std_composed == pytest.approx(29.7277, abs=1e-4)  # sqrt(1767.47 / 2)
    # per km: the two completed routes drove 0.198 km each, the timeout 0.163 km
    assert g.infractions["collisions_vehicle"] == pytest.approx(1 / 0.198)
    assert g.infractions["route_timeout"] == pytest.approx(1 / 0.163)
    assert g.status == "Failed"
    assert g.exceptions == (("RouteScenario_timeout", 2, "Failed - Agent timed out"),)
    # CARLA: a status containing "Agent" (here a timeout) -> agent errors, eligible
    assert res.entry_status == EntryStatus.FINISHED_AGENT_ERRORS and res.eligible
    d = res.to_json()
    assert d["per_km"] == "lb1-final"
    assert d["labels"] == list(LABELS) and len(d["values"]) == 12
    assert d["values"][0] == f"{mean:.3f}" == "74.774"
    assert d["values"][4] == "5.051"  # collisions with vehicles per km
    assert d["_checkpoint"]["progress"] == [3, 3]
    # The default rule (the paper's code): km = RC [%] x L / 1000, 100x larger.
    old = Results(progress=(0, 3)).merge(three).finalize()
    assert old.per_km_rule == "lb1-0.9.10" and "per_km" not in old.extra
    go = old.global_record
    assert go.score_composed == g.score_composed
    assert go.infractions["collisions_vehicle"] == pytest.approx(1 / 19.8)  # 0.0505
    assert go.infractions["route_timeout"] == pytest.approx(1 / 16.3)  # 0.0613
    assert old.to_json()["values"][4] == "0.051"


def test_json_round_trip(three, tmp_path):
    res = (
        Results(
            progress=(0, 3),
            sensors=("carla_camera",),
            seed=7,
            mujoco_version="4.0.1",
            scoring_version="paper-v1",
            track="sensors",
            weather="ClearNoon",
            scenarios="none",
        )
        .merge(three)
        .finalize()
    )
    p = res.save(tmp_path / "results.json")
    text = p.read_text()
    assert text == res.dumps()
    assert (
        json.loads(text)["_checkpoint"]["records"][2]["status"]
        == "Failed - Agent timed out"
    )
    back = Results.load(p)
    assert back == res
    assert back.dumps() == text


def test_one_route_std_is_nan(three):
    res = Results(progress=(0, 1)).merge(three[:1]).finalize()
    sd = res.to_json()["_checkpoint"]["global_record"]["scores_std_dev"]
    assert sd == {"score_route": "NaN", "score_penalty": "NaN", "score_composed": "NaN"}


def test_merge_resume(three):
    part = Results(progress=(0, 3)).merge(three[:2])
    assert part.progress == (2, 3) and part.done_indices == {0, 1}
    assert part.finalize().entry_status == EntryStatus.FINISHED_MISSING_DATA
    assert not part.finalize().eligible
    # Re-running index 1 overwrites it; index 0 is kept, index 2 added once.
    redo = RouteRecord.from_score(
        "collision_and_red_light", 1, RouteStatus.COMPLETED, three[0].to_score()
    )
    full = part.merge([redo, three[2]])
    assert [r.index for r in full.records] == [0, 1, 2]
    assert full.records[0] == three[0]
    assert full.records[1].score_composed == 100.0
    assert full.progress == (3, 3)


def test_entry_status_carla_rule(three):
    clean = three[0]
    bad = RouteRecord("RouteScenario_9", 1, RouteStatus.AGENT_SETUP)
    res = Results(progress=(0, 2)).merge([clean, bad]).finalize()
    assert res.entry_status == EntryStatus.FINISHED_AGENT_ERRORS and res.eligible
    assert res.to_json()["entry_status"] == "Finished with agent errors"
    # Every status with "Agent" in it counts, a plain "Failed" or a crash does not.
    agent = {s for s in RouteStatus if "Agent" in s.value}
    assert agent == {
        RouteStatus.TIMED_OUT,
        RouteStatus.DEVIATED,
        RouteStatus.BLOCKED,
        RouteStatus.AGENT_CRASHED,
        RouteStatus.AGENT_SETUP,
        RouteStatus.SENSORS_INVALID,
    }
    for st in RouteStatus:
        got = entry_status([RouteStatus.COMPLETED, st], (2, 2))
        want = "Finished with agent errors" if st in agent else "Finished"
        assert got.value == want, st
    assert entry_status([RouteStatus.COMPLETED], (1, 2)).value == (
        "Finished with missing data"
    )
    assert entry_status([RouteStatus.COMPLETED], (1, 1), crashed=True).value == (
        "Crashed"
    )
    assert entry_status([], (0, 1), rejected=True).value == "Rejected"
    assert not EntryStatus.FINISHED_MISSING_DATA.eligible
    assert Results(progress=(0, 4)).merge(three).finalize(
        crashed=True
    ).entry_status == (EntryStatus.CRASHED)


def test_never_driven_route_record_has_ip_one():
    from leaderboard import outcome
    from leaderboard.jobs import plan_jobs
    from leaderboard.types import RunConfig
    from scenarios.routes import suites

    suite = suites.load("smoke")
    config = RunConfig(routes="smoke", scoring="lb1")
    job = plan_jobs(config, suite)[1]
    route = suite.routes[job.route_pos]
    res = outcome.failed(job, route, config, "Agent couldn't be set up", "boom", "")
    rec = RouteRecord.from_json(res.record)
    assert rec.status == RouteStatus.AGENT_SETUP
    assert (rec.score_route, rec.score_penalty, rec.score_composed) == (0.0, 1.0, 0.0)
    assert rec.rc_distance == 0.0 and rec.extra["message"] == "boom"
    assert rec.route_length == keypoint_length(route.waypoints) > 0
    # in a run: the mean IP is not dragged down by the set-up failure
    done = RouteRecord.from_score(
        "RouteScenario_0", 0, RouteStatus.COMPLETED, score_infractions([], 100.0)
    )
    done = replace(done, score_route=100.0, score_composed=100.0)
    res = Results(progress=(0, 2)).merge([done, replace(rec, index=1)]).finalize()
    assert res.global_record.score_penalty == 1.0
    assert res.global_record.score_composed == 50.0
    assert res.entry_status == EntryStatus.FINISHED_AGENT_ERRORS


def test_route_status_carla_precedence():
    from leaderboard.criteria import StopReason as R

    class J:  # a Judgement's two fields route_status reads
        def __init__(self, completed, fired):
            self.completed, self.fired = completed, tuple(fired)

    assert route_status(J(True, [R.COMPLETED, R.TIMEOUT]), "Agent crashed") == (
        RouteStatus.COMPLETED
    )
    assert route_status(J(False, [])) == RouteStatus.FAILED
    assert route_status(J(False, []), "Agent crashed") == RouteStatus.AGENT_CRASHED
    assert route_status(J(False, [R.TIMEOUT])) == RouteStatus.TIMED_OUT
    # CARLA assigns the timeout, then the criteria in order: the last wins.
    assert route_status(J(False, [R.ROUTE_DEVIATION, R.TIMEOUT])) == (
        RouteStatus.DEVIATED
    )
    assert route_status(J(False, [R.BLOCKED, R.ROUTE_DEVIATION, R.TIMEOUT])) == (
        RouteStatus.BLOCKED
    )
    assert route_status(J(False, [R.TIMEOUT]), "Simulation crashed") == (
        RouteStatus.TIMED_OUT
    )
    # a route that never drove
    assert route_status(None, "Agent couldn't be set up") == RouteStatus.AGENT_SETUP
    assert route_status(None, "Simulation crashed") == RouteStatus.SIM_CRASHED


def test_atomic_write_killed_before_replace(three, tmp_path):
    path = tmp_path / "results.json"
    old = Results(progress=(0, 3)).merge(three[:1]).finalize()
    old.save(path)
    before = path.read_bytes()
    code = (
        "import os, sys\n"
        "from leaderboard.record import atomic_write_bytes\n"
        "os.replace = lambda *a: os._exit(9)  # killed between fsync and replace\n"
        f"atomic_write_bytes({str(path)!r}, b'{{\"partial\": ')\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], cwd=REPO, timeout=120)
    assert proc.returncode == 9
    assert path.read_bytes() == before
    assert Results.load(path) == old
    stray = [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    assert len(stray) == 1 and stray[0].read_bytes() == b'{"partial": '


def test_carla_sample_loads():
    res = Results.load(CARLA_SAMPLE)
    assert res.entry_status == EntryStatus.FINISHED and res.eligible
    assert res.progress == (2, 2) and [r.route_id for r in res.records] == [
        "RouteScenario_16",
        "RouteScenario_17",
    ]
    r0, r1 = res.records
    assert r0.score_composed == 42.0 and len(r0.infractions["red_light"]) == 1
    assert r1.status == RouteStatus.BLOCKED
    g = res.global_record
    assert g.std_composed is None and g.score_composed == pytest.approx(46.71)
    # re-aggregating CARLA's records: per km with RC as the km driven
    g2 = GlobalRecord.from_records(res.records, per_km="lb1-final")
    assert g2.score_composed == pytest.approx(41.0)
    assert g2.infractions["vehicle_blocked"] == pytest.approx(
        1 / (0.4 * 0.862)
    )  # 2.900
    assert g2.values()[11] == "2.900"
    g3 = GlobalRecord.from_records(res.records)  # lb1-0.9.10: RC 40 x 0.862 km
    assert g3.infractions["vehicle_blocked"] == pytest.approx(1 / (40 * 0.862))
    assert g3.values()[11] == "0.029"


def test_unknown_status_is_an_error():
    with pytest.raises(ValueError, match="record status: expected one of"):
        RouteRecord.from_json(
            {"route_id": "RouteScenario_1", "index": 0, "status": "Perfect"}
        )
