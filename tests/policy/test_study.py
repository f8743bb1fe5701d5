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


def test_a_half_done_job_resumes_only_under_its_own_inputs(tmp_path):
    r = JobRunner(tmp_path, echo=False)
    job = _job("t", 1, [], fail=True)
    job = Job(job.id, job.stage, job.config, job.run, keep_partial=True)
    with pytest.raises(RuntimeError):
        r.run(job)
    folder = tmp_path / "jobs" / "t"
    (folder / "recent_model.pth").write_text("epoch 3")
    seen = []

    def resume(f):
        seen.append((f / "recent_model.pth").exists())
        return {"ok": 1}

    # the same inputs: the partial folder is kept (training resumes in it)
    with pytest.raises(RuntimeError):
        r.run(job)
    assert (folder / "recent_model.pth").read_text() == "epoch 3"
    # other inputs (changed code or preset): the old partial state is dropped
    other = Job("t", "test", {"value": 2}, resume, keep_partial=True)
    assert r.run(other) == {"ok": 1} and seen == [False]
    assert json.loads((folder / "started.json").read_text())["hash"] == other.hash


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
        # 7 policies + 2 task-specific comparators on each data set; each model
        # scored task-wise per scenario
        assert stages["train"] == 18 and stages["taskwise"] == 36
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
    import mujoco

    try:
        mujoco.Renderer(mujoco.MjModel.from_xml_string("<mujoco/>"), 8, 8).close()
    except Exception as exc:  # noqa: BLE001 - any GL failure means no context
        pytest.skip(f"no GL context: {exc}")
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
        assert 0.0 <= tw["deeplabv3plus"]["seg_iou"][0] <= 1.0
        assert "wp_mae" not in tw["deeplabv3plus"]
        assert 0.0 <= tw["efficientnet_b7"]["redl_acc"][0] <= 1.0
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


def _fake_results(preset, root, ds_of):
    """Job results of a whole study with DS drawn from ``ds_of(model, run)``."""
    params = {"x13": 20_985_934, "s13": 13_975_470, "cilrs": 12_693_331,
              "aim": 21_470_722, "lf": 32_644_098, "gf": 40_919_554,
              "tf": 66_293_634}  # fmt: skip
    out = {}
    for job in plan(preset, root):
        jid = job.id
        if job.stage == "eval":
            parts = jid.split("-")
            # ablation-x13-<policy>-...: the policy; eval-<model>-...: the model
            model = parts[2] if parts[0] == "ablation" else parts[1]
            k = int(parts[-1])
            ds = ds_of(model, k)
            rc = min(100.0, 1.5 * ds)
            out[jid] = {"results": f"{jid}/results.json", "checkpoint": "ck",
                        "ds": ds, "rc": rc, "ip": ds / max(rc, 1.0),
                        "per_km": {"red_light": 0.1}, "routes": 2, "statuses": [],
                        "duration_game": 1.0}  # fmt: skip
        elif job.stage == "taskwise" and job.config["model"] == "deeplabv3plus":
            out[jid] = {"checkpoint": "ck", "taskwise": "t.json", "runs": 3,
                        "std_over": "runs", "mean": {"seg_iou": 0.5},
                        "std": {"seg_iou": 0.01}}  # fmt: skip
        elif job.stage == "taskwise" and job.config["model"] == "efficientnet_b7":
            out[jid] = {"checkpoint": "ck", "taskwise": "t.json", "runs": 3,
                        "std_over": "runs",
                        "mean": {"redl_acc": 0.9, "stops_acc": 0.95},
                        "std": {"redl_acc": 0.01, "stops_acc": 0.01}}  # fmt: skip
        elif job.stage == "taskwise":
            m = job.config["model"]
            good = m == "x13"
            out[jid] = {"checkpoint": "ck", "taskwise": "t.json", "runs": 3,
                        "std_over": "runs",
                        "mean": {"wp_mae": 0.1 if good else 0.3,
                                 "steer_mae": 0.03 if good else 0.02},
                        "std": {"wp_mae": 0.01, "steer_mae": 0.001}}  # fmt: skip
        elif job.stage == "specs":
            out[jid] = {"models": {m: {"params": params[m], "size_mb": 1.0,
                                       "latency_ms": 1.0, "image_size": 128,
                                       "memory_mb": None, "checkpoint": "ck"}
                                   for m in MODELS}, "memory": "n/a"}  # fmt: skip
        else:
            out[jid] = {}
    return out


def test_report_tables_plots_and_verdicts_on_known_numbers(tmp_path):
    pytest.importorskip("torch")
    from policy.study import report

    preset = get_preset("cpu")  # 3 runs in 1W, 4 weathers in AW
    level = {"x13": 50.0, "one_of": 50.0, "s13": 30.0, "mlp_only": 35.0,
             "pid_only": 40.0, "both_must": 33.0, "cilrs": 8.0, "aim": 40.0,
             "lf": 20.0, "gf": 15.0, "tf": 10.0, "expert": 90.0}  # fmt: skip
    res = _fake_results(preset, tmp_path, lambda m, k: level[m] + 0.5 * k)
    paths = report.write_all(preset, tmp_path, res, {"a": "b"})
    study = json.loads((tmp_path / "study.json").read_text())
    cell = study["driving"]["1W-N"]["x13"]
    assert cell["runs"] == 3 and cell["ds"] == pytest.approx(50.5)
    assert cell["ds_std"] == pytest.approx(0.5)  # sample std of 50, 50.5, 51
    assert cell["sources"] == [f"eval-x13-1W-1W-N-{k}/results.json" for k in range(3)]
    aw = study["driving"]["AW-A"]["aim"]
    assert aw["runs"] == 4 and aw["ds"] == pytest.approx(40.75)
    assert study["ablation"]["1W-A"]["mlp_only"]["ds"] == pytest.approx(35.5)
    verdict = {f["n"]: f["verdict"] for f in study["findings"]}
    # x13 is best everywhere, its ablations below it, fewer params than AIM
    assert verdict[2] == HOLDS and verdict[6] == HOLDS and verdict[3] == HOLDS
    # same DS in every scenario: "all models suffer" has only overlaps
    assert verdict[1] == OPEN
    # RC 1.5 DS: x13's RC (75) beats AIM's (60): AIM is not the highest
    assert verdict[4] == FAILS
    # waypoints better (holds), steer worse than CILRS (holds), comparators not run
    f7 = study["findings"][6]
    assert f7["verdict"] == OPEN and f7["counts"][FAILS] == 0
    assert f7["counts"][HOLDS] == 4 * 4 + 4  # wp vs 4 models + steer, per scenario
    rows = (tmp_path / "driving.csv").read_text().splitlines()
    assert rows[0].startswith("scenario,row,DS,DS_std,runs,RC,IP")
    assert len(rows) == 1 + 4 * 8
    first = rows[1].split(",")
    assert first[:5] == ["1W-N", "x13", "50.500", "0.500", "3"]
    assert first[-4:] == ["48.428", "1.467", "84.270", "0.625"]  # the paper's
    tw_md = (tmp_path / "taskwise.md").read_text()
    assert "| 1W-N | deeplabv3plus | 0.500 ± 0.010 [0.888] |" in tw_md
    assert "| AW-A | efficientnet_b7 | — | 0.900 ± 0.010 [0.979] |" in tw_md
    assert study["comparators"]["settings"]["image_size"] == 64
    assert any(p.endswith("ds.png") for p in paths)
    assert (tmp_path / "plots" / "rc_ip.png").read_bytes()[:4] == b"\x89PNG"
    assert "**Verdict: holds**" in (tmp_path / "findings.md").read_text()
