"""Resume of the study's collect and train stages (the tiny preset's real jobs).

The end-to-end tiny study test drops the markers of an eval and a task-wise job
and checks a rerun redoes exactly those; here the collect stage (a finished
collection rerun: every route is skipped, the same frames) and the train stage
(a killed or rerun training continues from ``recent_model.pth``: nothing is
trained again) on the tiny preset's own jobs.
"""

import json
import os

import pytest

torch = pytest.importorskip("torch")

from policy.study import stages  # noqa: E402
from policy.study.jobs import JobRunner, read_log  # noqa: E402
from policy.study.presets import get_preset  # noqa: E402

pytestmark = [pytest.mark.render, pytest.mark.usefixtures("one_thread")]


@pytest.fixture(scope="module")
def tiny_jobs(tmp_path_factory):
    import mujoco

    try:
        mujoco.Renderer(mujoco.MjModel.from_xml_string("<mujoco/>"), 8, 8).close()
    except Exception as exc:  # noqa: BLE001 - any GL failure means no context
        pytest.skip(f"no GL context: {exc}")
    out = tmp_path_factory.mktemp("study")
    preset = get_preset("tiny")
    collect = {j.id: j for j in stages.collect_jobs(preset)}
    train = {j.id: j for j in stages.train_jobs(preset, out, collect)}
    runner = JobRunner(out, echo=False)
    for jid in ("collect-1W-train", "collect-1W-val"):
        runner.run(collect[jid])
    return out, runner, collect, train


def test_collect_stage_resumes_without_driving_again(tiny_jobs):
    out, runner, collect, _ = tiny_jobs
    job = collect["collect-1W-train"]
    first = runner.done(job)["result"]
    assert first["frames"] == 8 and first["routes_run"] == 1
    (out / "jobs" / job.id / "done.json").unlink()  # killed after its last route
    again = runner.run(job)
    assert again["frames"] == 8 and again["routes_run"] == 0  # route skipped
    assert again["data"] == first["data"]


def test_train_stage_resumes_from_recent_model(tiny_jobs):
    out, runner, _, train = tiny_jobs
    job = train["train-x13-1W"]
    first = runner.run(job)
    run = out / "jobs" / job.id / "run"
    recent = run / "recent_model.pth"
    stamp = os.stat(recent).st_mtime_ns
    rows = (run / "trainval_log.csv").read_text().splitlines()
    assert first["epochs"] == 1 and len(rows) == 3  # header, epoch 0, epoch 1
    (out / "jobs" / job.id / "done.json").unlink()  # killed before the marker
    n = len(read_log(out))
    again = runner.run(job)
    # kept folder, resumed at epoch 1 of 1: no epoch trained or saved again
    assert [e["event"] for e in read_log(out)[n:]] == ["start", "done"]
    assert os.stat(recent).st_mtime_ns == stamp
    assert (run / "trainval_log.csv").read_text().splitlines() == rows
    assert again["best_val"] == first["best_val"] and again["epochs"] == 1
    done = json.loads((out / "jobs" / job.id / "done.json").read_text())
    assert done["hash"] == job.hash
