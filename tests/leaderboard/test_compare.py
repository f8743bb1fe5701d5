"""`leaderboard compare`: pairing, the bootstrap interval, the gate, the formats.

Results files are built record by record (real files through ``Results.save``),
the gate runs through the real CLI.
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from leaderboard.compare import Pair, bootstrap_ci, compare_results, keyed
from leaderboard.results import Results, RouteRecord
from leaderboard.scoring import INFRACTION_KEYS
from leaderboard.types import RouteStatus
from tests._support.lb_cli import REPO, lb

N_ROUTES = 20
BASELINE = REPO / "leaderboard" / "baselines" / "smoke_expert.json"


def record(i, ds, length=500.0, rep=0, cond=0, vehicles=0, index=None, status=None):
    """A route record with DS ``ds`` (RC 100 and IP ds / 100, or RC ds if lower)."""
    rc, ip = (100.0, ds / 100.0) if ds >= 50 else (2 * ds, 0.5)
    inf = {k: [] for k in INFRACTION_KEYS}
    inf["collisions_vehicle"] = [f"hit {j}" for j in range(vehicles)]
    st = status or (RouteStatus.COMPLETED if rc == 100 else RouteStatus.TIMED_OUT)
    return RouteRecord(
        route_id=f"RouteScenario_{i}",
        index=i if index is None else index,
        status=st,
        infractions=inf,
        score_route=rc,
        score_penalty=ip,
        score_composed=rc * ip,
        route_length=length,
        rc_distance=rc,
        extra={"repetition": rep, "condition": cond},
    )


def save(path, records, per_km=None):
    extra = {} if per_km is None else {"per_km": per_km}
    res = Results(progress=(0, len(records)), scoring_version="paper-v2", extra=extra)
    res.merge(records).finalize().save(path)
    return path


def noisy_agent_run(seed, drop=0.0):
    """DS of one agent on 20 routes: route difficulty + seed noise (sd 10 points)."""
    difficulty = np.random.default_rng(1234).uniform(40.0, 95.0, N_ROUTES)
    noise = np.random.default_rng(seed).normal(0.0, 10.0, N_ROUTES)
    return np.clip(difficulty + noise - drop, 0.0, 100.0)


def run_file(tmp_path, name, ds):
    return save(tmp_path / name, [record(i, float(d)) for i, d in enumerate(ds)])


def compare_json(new, base, *args):
    p = lb("compare", str(new), str(base), "--format", "json", *args)
    return p.returncode, json.loads(p.stdout), p


def test_two_seeds_of_one_agent_pass_with_zero_in_the_interval(tmp_path):
    a, b = noisy_agent_run(seed=1), noisy_agent_run(seed=2)
    base, new = run_file(tmp_path, "s1.json", a), run_file(tmp_path, "s2.json", b)
    rc, d, _ = compare_json(new, base, "--max-ds-drop", "0")
    assert d["n_pairs"] == 20 and d["n_routes"] == 20
    assert d["mean_ds_diff"] == pytest.approx(float(np.mean(b - a)), abs=1e-9)
    lo, hi = d["ci"]
    assert lo < 0.0 < hi and not d["significant"]
    # the per-route noise is ~10 points: the mean of 20 paired diffs moves ~3
    assert 3.0 < hi - lo < 20.0
    assert rc == 0 and d["passed"] and d["failures"] == []
    # the same seed gives the same interval; another seed a slightly other one
    assert compare_json(new, base)[1]["ci"] == d["ci"]
    other = compare_json(new, base, "--seed", "7")[1]["ci"]
    assert other != d["ci"] and other == pytest.approx(d["ci"], abs=1.0)


def test_a_20_point_drop_fails(tmp_path):
    a, b = noisy_agent_run(seed=1), noisy_agent_run(seed=2, drop=20.0)
    base, new = run_file(tmp_path, "s1.json", a), run_file(tmp_path, "s2.json", b)
    rc, d, _ = compare_json(new, base, "--max-ds-drop", "5")
    assert rc == 1 and not d["passed"]
    assert d["mean_ds_diff"] == pytest.approx(float(np.mean(b - a)))
    assert d["mean_ds_diff"] < -15.0  # 20 points less, a little clipped at 0
    assert d["ci"][1] < 0.0 and d["significant"]
    assert d["failures"][0].startswith("mean DS dropped by")
    p = lb("compare", str(new), str(base), "--max-ds-drop", "5")
    assert p.returncode == 1 and "REGRESSION: mean DS dropped by" in p.stdout
    # the same drop under a larger allowance passes
    assert compare_json(new, base, "--max-ds-drop", "30")[0] == 0


def test_a_large_but_noisy_drop_passes(tmp_path):
    # 3 routes, one drops 30: mean -10 > 5, but the interval (resamples of
    # {0, 0, -30}) reaches 0: not significant.
    base = save(tmp_path / "b.json", [record(i, 90.0) for i in range(3)])
    new = save(tmp_path / "n.json", [record(0, 90.0), record(1, 90.0), record(2, 60.0)])
    rc, d, p = compare_json(new, base, "--max-ds-drop", "5")
    assert d["mean_ds_diff"] == pytest.approx(-10.0)
    assert d["ci"] == pytest.approx([-30.0, 0.0])  # all-drop .. no-drop resamples
    assert rc == 0 and not d["significant"]
    assert any("cannot measure noise" in n for n in d["notes"])
    # the per-route limit is noise-blind by choice: opt-in
    rc, d, _ = compare_json(
        new, base, "--max-ds-drop", "5", "--max-route-ds-drop", "20"
    )
    assert rc == 1 and d["failures"] == ["a route's DS dropped by 30.00 > 20"]


def test_a_small_significant_drop_passes_under_the_allowance(tmp_path):
    base = save(tmp_path / "b.json", [record(i, 80.0) for i in range(8)])
    new = save(tmp_path / "n.json", [record(i, 79.0) for i in range(8)])
    rc, d, _ = compare_json(new, base, "--max-ds-drop", "2")
    assert d["ci"] == pytest.approx([-1.0, -1.0]) and d["significant"]
    assert rc == 0
    assert compare_json(new, base, "--max-ds-drop", "0.5")[0] == 1


def test_pairs_by_route_and_repetition_not_by_index(tmp_path):
    # base: route 0 reps (0, 1) = DS (50, 70); new lists the reps in the other
    # order with the same DS: every pair is equal.
    base = save(
        tmp_path / "b.json",
        [record(0, 50.0, rep=0, index=0), record(0, 70.0, rep=1, index=1)],
    )
    new = save(
        tmp_path / "n.json",
        [record(0, 70.0, rep=1, index=0), record(0, 50.0, rep=0, index=1)],
    )
    rc, d, _ = compare_json(new, base)
    assert rc == 0 and d["mean_ds_diff"] == 0.0 and d["n_pairs"] == 2
    assert [(r["repetition"], r["diff"]) for r in d["routes"]] == [(0, 0.0), (1, 0.0)]
    assert d["n_routes"] == 1


def test_missing_baseline_route_fails_and_no_common_route_is_bad_input(tmp_path):
    base = save(tmp_path / "b.json", [record(i, 80.0) for i in range(3)])
    new = save(tmp_path / "n.json", [record(i, 80.0) for i in range(2)])
    rc, d, _ = compare_json(new, base, "--max-ds-drop", "100")
    assert rc == 1 and d["missing"] == [["RouteScenario_2", 0, 0]]
    other = save(tmp_path / "o.json", [record(7, 80.0)])
    p = lb("compare", str(other), str(base))
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1
    assert "expected routes in common" in p.stderr and "to fix" in p.stderr


def test_infraction_deltas_hand_computed(tmp_path):
    # Route 0: 1000 m at RC 100; base 1 vehicle hit, new 3. Route 1: 500 m at
    # RC 100, no hits in either. Per km (lb1-final): base 1 / 1.0 km, new 3 / 1.0.
    base = save(
        tmp_path / "b.json",
        [record(0, 60.0, 1000.0, vehicles=1), record(1, 100.0)],
        "lb1-final",
    )
    new = save(
        tmp_path / "n.json",
        [record(0, 60.0, 1000.0, vehicles=3), record(1, 100.0)],
        "lb1-final",
    )
    rc, d, _ = compare_json(new, base)
    v = d["infractions"]["collisions_vehicle"]
    assert (v["base_km"], v["new_km"], v["delta_km"]) == (1.0, 3.0, 2.0)
    assert (v["base_route"], v["new_route"], v["delta_route"]) == (0.5, 1.5, 1.0)
    assert d["routes"][0]["infractions"]["collisions_vehicle"] == 2
    assert d["per_km_rule"] == "lb1-final"
    assert d["infractions"]["red_light"]["delta_km"] == 0.0


def test_markdown_and_junit_parse(tmp_path):
    a, b = noisy_agent_run(seed=1), noisy_agent_run(seed=2, drop=20.0)
    base, new = run_file(tmp_path, "s1.json", a), run_file(tmp_path, "s2.json", b)
    md = tmp_path / "summary.md"
    fmt = ("--format", "markdown", "--output", str(md))
    p = lb("compare", str(new), str(base), "--max-ds-drop", "5", *fmt)
    assert p.returncode == 1 and p.stdout.startswith("REGRESSION")
    lines = md.read_text().splitlines()
    assert lines[0] == "## leaderboard compare: FAIL"
    rows = [ln for ln in lines if ln.startswith("|")]
    # three tables; every row has the column count of its header
    blocks, cur = [], []
    for ln in lines + [""]:
        if ln.startswith("|"):
            cur.append(ln)
        elif cur:
            blocks.append(cur)
            cur = []
    assert len(blocks) == 3 and len(rows) == sum(len(b) for b in blocks)
    for blk in blocks:
        n = blk[0].count("|")
        assert all(r.count("|") == n for r in blk)
        assert set(blk[1].replace("|", "").split()) <= {"---", "---:"}
    assert len(blocks[2]) == 2 + N_ROUTES and len(blocks[1]) == 2 + 9
    assert "mean DS (20 routes)" in blocks[0][2]
    p = lb("compare", str(new), str(base), "--max-ds-drop", "5", "--format", "junit")
    assert p.returncode == 1
    root = ET.fromstring(p.stdout)
    (suite,) = root.findall("testsuite")
    cases = suite.findall("testcase")
    assert int(suite.get("tests")) == len(cases) == 2 + N_ROUTES
    assert int(suite.get("failures")) == 1
    failed = [c.get("name") for c in cases if c.find("failure") is not None]
    assert failed == ["mean DS"]
    p = lb("compare", str(base), str(base), "--format", "junit")
    assert p.returncode == 0 and ET.fromstring(p.stdout)[0].get("failures") == "0"


def test_bootstrap_hand_computed():
    rec = RouteRecord("RouteScenario_0", 0)
    pairs = [
        Pair(("a", 0, 0), rec, RouteRecord("a", 0, score_composed=0.0)),
        Pair(("b", 0, 0), rec, RouteRecord("b", 1, score_composed=-10.0)),
    ]
    # resample means of {0, -10}: -10 (1/4), -5 (1/2), 0 (1/4): 2.5 % / 97.5 %
    assert bootstrap_ci(pairs) == (-10.0, 0.0)
    assert bootstrap_ci(pairs[1:]) == (-10.0, -10.0)
    with pytest.raises(ValueError, match="--confidence"):
        bootstrap_ci(pairs, confidence=1.5)


def test_keys_for_carla_files_without_repetition():
    recs = [RouteRecord("RouteScenario_5", i) for i in range(3)]
    assert list(keyed(recs)) == [("RouteScenario_5", 0, r) for r in range(3)]


def test_committed_baseline_against_itself_passes():
    c = compare_results(Results.load(BASELINE), Results.load(BASELINE), 5.0)
    assert c.passed and c.mean_diff == 0.0 and c.ci == (0.0, 0.0)
    p = lb("compare", str(BASELINE), str(BASELINE), "--max-ds-drop", "5")
    assert p.returncode == 0 and p.stdout.rstrip().endswith("OK: no regression")


@pytest.mark.slow
def test_real_runs_two_seeds_pass_and_a_worse_agent_fails(tmp_path):
    # A constant-throttle agent on 20 Town03 tiny routes in traffic: route DS moves
    # by up to 30 points between seeds 0 and 1 (measured: means 46.1 and 51.1).
    runs = {}
    plan = [("c0", "constant", 0), ("c1", "constant", 1), ("e0", "expert", 0)]
    for name, agent, seed in plan:
        runs[name] = tmp_path / f"{name}.json"
        subset = ("--routes", "town03_tiny", "--routes-subset", "0-19")
        ckpt = ("--checkpoint", str(runs[name]), "--workers", "2", "-q")
        args = (*subset, "--agent", agent, "--seed", str(seed), *ckpt)
        p = lb("run", *args, timeout=1500)
        assert p.returncode == 0, p.stderr
    for new, base in (("c1", "c0"), ("c0", "c1")):
        rc, d, _ = compare_json(runs[new], runs[base], "--max-ds-drop", "0")
        assert rc == 0 and d["ci"][0] < 0.0 < d["ci"][1], d["ci"]
        assert max(abs(r["diff"]) for r in d["routes"]) > 10.0  # real noise
    rc, d, _ = compare_json(runs["c0"], runs["e0"], "--max-ds-drop", "20")
    assert rc == 1 and d["mean_ds_diff"] < -20.0 and d["significant"]
