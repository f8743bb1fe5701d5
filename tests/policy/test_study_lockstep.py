"""The study's lockstep groups (``policy.study.run.run_group``)."""

from pathlib import Path

import pytest

torch = pytest.importorskip("torch")

from policy.agents.lockstep import current_lane  # noqa: E402
from policy.study.jobs import Job, JobRunner, read_log  # noqa: E402
from policy.study.presets import PRESETS  # noqa: E402
from policy.study.run import lanes_of, plan, run_group  # noqa: E402


class _Net(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.lin = torch.nn.Linear(2, 1)

    def forward(self, batch):
        return {"y": self.lin(batch["x"])}


def _net_job(jid, steps, calls, fail=False):
    lin = _Net()

    def run(folder: Path):
        lane = current_lane()
        calls.append((jid, lane is not None))
        for _ in range(steps):
            lane.infer(lin, {"x": torch.ones(1, 2)}, "ckpt")
        if fail:
            raise RuntimeError("not scored")
        return {"steps": steps}

    return Job(jid, "eval", {"steps": steps}, run, group="lockstep-c")


def test_a_group_runs_in_lanes_and_keeps_its_hashes(tmp_path):
    calls = []
    jobs = [_net_job("e0", 3, calls), _net_job("e1", 2, calls),
            _net_job("e2", 4, calls, fail=True)]  # fmt: skip
    hashes = [j.hash for j in jobs]
    # the group is not part of the hash: a grouped job is the ungrouped one
    assert hashes[0] == Job("e0", "eval", {"steps": 3}, jobs[0].run).hash
    runner = JobRunner(tmp_path, echo=False)
    run_group(PRESETS["tiny"], tmp_path, {"workers": 1, "lanes": 3}, runner, jobs)
    assert calls == [("e0", True), ("e1", True), ("e2", True)]
    assert runner.done(jobs[0])["result"] == {"steps": 3}
    assert runner.done(jobs[1])["result"] == {"steps": 2}
    assert runner.done(jobs[2]) is None  # failed in its lane: left undone
    # the caller's ordinary run: finished ones are skipped, the failed one redone
    assert runner.run(jobs[0]) == {"steps": 3}
    with pytest.raises(AttributeError):  # alone, outside a lane (no current_lane)
        runner.run(jobs[2])
    events = [(e["event"], e["job"]) for e in read_log(tmp_path)]
    assert events[:3] == [("start", "e0"), ("start", "e1"), ("start", "e2")]
    assert ("skip", "e0") in events


def test_study_eval_jobs_grouped_by_checkpoint(tmp_path):
    jobs = plan(PRESETS["cpu"], tmp_path)
    evals = [j for j in jobs if j.stage == "eval"]
    learned = [j for j in evals if "expert" not in j.id]
    assert all(j.group.startswith("lockstep-") for j in learned)
    assert all(j.group == "" for j in evals if "expert" in j.id)
    x13 = {j.id for j in learned if j.group == learned[0].group}
    # x13 1W: 3 runs x (1W-N, 1W-A) x (one_of + 3 ablation policies)
    assert len(x13) == 24 and all("x13" in i for i in x13)
    assert len({j.group for j in learned}) == 14  # 7 models x 2 data sets
    assert lanes_of({"lanes": 4}) == 4 and lanes_of({"lanes": 4, "backend": "ray"}) == 1
    assert lanes_of(None) == 1
