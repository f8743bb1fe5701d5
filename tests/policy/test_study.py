"""``policy study``: jobs and resume, the preset guard, the verdicts, the tiny study."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from policy.study.findings import FAILS, HOLDS, OPEN, compare, overall
from policy.study.jobs import Job, JobError, JobRunner, read_log
from policy.study.presets import MODELS, PRESETS, SCENARIOS, get_preset
from policy.study.run import PRESET_FILE, StudyError, check_folder, plan


def _job(jid, value, calls, fail=False, **cfg):
    def run(folder: Path):
        calls.append(jid)
        (folder / "out.txt").write_text(str(value))
        if fail:
            raise RuntimeError("killed")
        return {"value": value}

    return Job(jid, "test", {"value": value, **cfg}, run)


def test_jobs_run_once_resume_and_refuse_changed_inputs(tmp_path):
    calls = []
    r = JobRunner(tmp_path, echo=False)
    assert r.run(_job("a", 1, calls)) == {"value": 1}
    assert r.run(_job("a", 1, calls)) == {"value": 1}  # finished: skipped
    assert calls == ["a"]
    # a job killed half way leaves no done.json: its folder is emptied, it reruns
    with pytest.raises(RuntimeError):
        r.run(_job("b", 2, calls, fail=True))
    (tmp_path / "jobs" / "b" / "junk").write_text("x")
    assert r.run(_job("b", 2, calls)) == {"value": 2}
    assert not (tmp_path / "jobs" / "b" / "junk").exists()
    assert calls == ["a", "b", "b"]
    # the same id with other inputs under a finished job is refused
    with pytest.raises(JobError, match="inputs changed"):
        r.run(_job("a", 3, calls))
    events = [(e["event"], e["job"]) for e in read_log(tmp_path)]
    assert events == [("start", "a"), ("done", "a"), ("skip", "a"), ("start", "b"),
                      ("start", "b"), ("done", "b")]  # fmt: skip
    done = json.loads((tmp_path / "jobs" / "a" / "done.json").read_text())
    assert done["hash"] == _job("a", 1, []).hash and len(done["hash"]) == 16


def test_a_changed_preset_is_refused_in_one_line(tmp_path):
    check_folder(get_preset("tiny"), tmp_path)
    check_folder(get_preset("tiny"), tmp_path)  # the same preset continues
    with pytest.raises(StudyError, match="pass the same --preset"):
        check_folder(get_preset("cpu"), tmp_path)
    p = subprocess.run(
        [sys.executable, "-m", "policy", "study", "--preset", "cpu", "--out",
         str(tmp_path)],  # fmt: skip
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert p.returncode == 2
    err = p.stderr.strip()
    assert "\n" not in err and str(tmp_path / PRESET_FILE) in err and "to fix" in err
    assert json.loads((tmp_path / PRESET_FILE).read_text())["name"] == "tiny"


def test_plan_covers_every_stage_and_cell(tmp_path):
    for name, preset in PRESETS.items():
        jobs = plan(preset, tmp_path / name)
        ids = [j.id for j in jobs]
        assert len(set(ids)) == len(ids)
        n1, naw = preset.runs_1w, len(preset.weathers_aw)
        stages = {s: sum(1 for j in jobs if j.stage == s) for s in
                  ("collect", "train", "eval", "taskwise", "specs")}  # fmt: skip
        assert stages["train"] == 14 and stages["taskwise"] == 28
        # models + expert per run, ablation 3 policies on the 1W runs
        assert stages["eval"] == 2 * (n1 + naw) * 8 + 2 * n1 * 3
        assert stages["collect"] == 4 + 2 * (n1 + naw)  # data sets + task-wise drives
        assert stages["specs"] == 1
    paper = PRESETS["paper"]
    assert paper.runs_1w == 3 and len(paper.weathers_aw) == 14
    assert paper.eval_routes == "town05_long" and paper.eval_subset is None
    assert paper.model_preset == "paper" and paper.image_size is None
    # a job's hash is independent of where the study folder is
    a = {j.id: j.hash for j in plan(PRESETS["cpu"], tmp_path / "x")}
    b = {j.id: j.hash for j in plan(PRESETS["cpu"], tmp_path / "y")}
    assert a == b


def test_verdicts_from_intervals():
    assert compare((50.0, 1.0, 3), (40.0, 2.0, 3), "")["verdict"] == HOLDS
    assert compare((40.0, 2.0, 3), (50.0, 1.0, 3), "")["verdict"] == FAILS
    assert compare((50.0, 6.0, 3), (40.0, 5.0, 3), "")["verdict"] == OPEN  # overlap
    assert compare((50.0, 0.0, 1), (40.0, 0.0, 1), "")["verdict"] == OPEN  # 1 run
    assert compare(None, (40.0, 0.0, 3), "")["verdict"] == OPEN  # not run
    h, f, o = ({"verdict": v} for v in (HOLDS, FAILS, OPEN))
    assert overall([h, h]) == HOLDS and overall([h, o]) == OPEN
    assert overall([h, o, f]) == FAILS


@pytest.fixture(scope="module")
def tiny_study(tmp_path_factory):
    pytest.importorskip("torch")
    from tests.policy.test_collect import _gl_or_skip

    _gl_or_skip()
    from policy.study.run import run_study

    out = tmp_path_factory.mktemp("study")
    first = run_study(get_preset("tiny"), out)
    return out, first


@pytest.mark.slow
@pytest.mark.render
def test_tiny_study_end_to_end_and_resume(tiny_study):
    out, first = tiny_study
    study = json.loads((out / "study.json").read_text())
    cells = [(sc, m) for sc in SCENARIOS for m in MODELS
             if "ds" in study["driving"][sc][m]]  # fmt: skip
    assert len(cells) == 28
    for sc in SCENARIOS:
        for m in (*MODELS, "expert"):
            c = study["driving"][sc][m]
            assert 0.0 <= c["ds"] <= 100.0 and 0.0 <= c["ip"] <= 1.0
            assert c["runs"] == 1 and len(c["sources"]) == 1
            assert Path(c["sources"][0]).is_file()
            if m != "expert":
                assert Path(c["checkpoint"]).is_file()
    assert set(study["ablation"]) == {"1W-N", "1W-A"}
    for sc in ("1W-N", "1W-A"):
        assert set(study["ablation"][sc]) == {
            "s13",
            "one_of",
            "mlp_only",
            "pid_only",
            "both_must",
            "expert",
        }
    for sc in SCENARIOS:
        tw = study["taskwise"][sc]
        assert 0.0 <= tw["x13"]["seg_iou"][0] <= 1.0 and "wp_mae" in tw["aim"]
        assert "steer_mae" in tw["cilrs"]
        assert tw["deeplabv3plus"]["status"].startswith("not run")
    assert study["models"]["x13"]["params"] == 20_985_934
    assert len(study["findings"]) == 7
    assert {f["verdict"] for f in study["findings"]} <= {HOLDS, FAILS, OPEN}
    for name in ("driving", "ablation", "taskwise", "models"):
        assert (out / f"{name}.md").is_file() and (out / f"{name}.csv").is_file()
    for png in ("ds.png", "rc_ip.png"):
        assert (out / "plots" / png).read_bytes()[:4] == b"\x89PNG"
    assert "## 7." in (out / "findings.md").read_text()
    # resume: drop two later jobs' markers; a rerun redoes exactly those
    n_before = len(read_log(out))
    gone = ["eval-aim-AW-AW-A-0", "taskwise-tf-AW-N"]
    for jid in gone:
        (out / "jobs" / jid / "done.json").unlink()
    from policy.study.run import run_study

    again = run_study(get_preset("tiny"), out)
    assert sorted(again["ran"]) == sorted(gone)
    new = read_log(out)[n_before:]
    assert sorted(e["job"] for e in new if e["event"] == "start") == sorted(gone)
    assert sum(1 for e in new if e["event"] == "skip") == len(first["ran"]) - 2
