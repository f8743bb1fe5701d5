"""Results JSON: round trip, CARLA keys and values, atomic writes, resume merge."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
from lb_episodes import build_log, load_fixture, road_map

from leaderboard.criteria import judge
from leaderboard.results import (
    LABELS,
    EntryStatus,
    GlobalRecord,
    Results,
    RouteRecord,
    RouteStatus,
    route_status,
)
from leaderboard.scoring import INFRACTION_KEYS, score_route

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
    res = Results(progress=(0, 3)).merge(three).finalize()
    g = res.global_record
    # DS 100, 42, 81.818 (= 100 x 162 / 198)
    ds = [100.0, 42.0, 100 * 162 / 198]
    mean = sum(ds) / 3  # 74.606
    assert g.score_composed == pytest.approx(mean)
    assert g.std_composed == pytest.approx(
        math.sqrt(sum((x - mean) ** 2 for x in ds) / 2)
    )
    assert g.std_composed == pytest.approx(29.6650, abs=1e-4)  # sum sq 1760.02 / 2
    # per km: the two completed routes drove 0.198 km each, the timeout 0.162 km
    assert g.infractions["collisions_vehicle"] == pytest.approx(1 / 0.198)
    assert g.infractions["route_timeout"] == pytest.approx(1 / 0.162)
    assert g.status == "Failed"
    assert g.exceptions == (("RouteScenario_timeout", 2, "Failed - Agent timed out"),)
    assert res.entry_status == EntryStatus.FINISHED and res.eligible
    d = res.to_json()
    assert d["labels"] == list(LABELS) and len(d["values"]) == 12
    assert d["values"][0] == f"{mean:.3f}" == "74.606"
    assert d["values"][4] == "5.051"  # collisions with vehicles per km
    assert d["_checkpoint"]["progress"] == [3, 3]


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


def test_agent_errors_entry_status(three):
    bad = RouteRecord("RouteScenario_9", 3, RouteStatus.AGENT_SETUP)
    res = Results(progress=(0, 4)).merge([*three, bad]).finalize()
    assert res.entry_status == EntryStatus.FINISHED_AGENT_ERRORS and res.eligible
    assert Results(progress=(0, 4)).merge(three).finalize(
        crashed=True
    ).entry_status == (EntryStatus.CRASHED)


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
    g2 = GlobalRecord.from_records(res.records)
    assert g2.score_composed == pytest.approx(41.0)
    assert g2.infractions["vehicle_blocked"] == pytest.approx(
        1 / (0.4 * 0.862)
    )  # 2.900
    assert g2.values()[11] == "2.900"


def test_unknown_status_is_an_error():
    with pytest.raises(ValueError, match="record status: expected one of"):
        RouteRecord.from_json(
            {"route_id": "RouteScenario_1", "index": 0, "status": "Perfect"}
        )
