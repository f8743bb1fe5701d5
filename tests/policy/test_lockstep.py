"""Lockstep batching (``policy.agents.lockstep``): the network on the lanes' batch."""

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from policy.agents.learned import X13Agent  # noqa: E402
from policy.agents.lockstep import Lockstep, current_lane, evaluate_runs  # noqa: E402

pytestmark = pytest.mark.usefixtures("one_thread")


class DumpX13(X13Agent):
    """x13 that appends every step's control to the file in its config's "dump"."""

    def run_step(self, input_data, timestamp):
        c = super().run_step(input_data, timestamp)
        with open(self.settings["dump"], "a") as f:
            f.write(json.dumps([self.step, c.steer, c.throttle, c.brake]) + "\n")
        return c


class Affine(torch.nn.Module):
    name = "affine"

    def __init__(self):
        super().__init__()
        torch.manual_seed(0)
        self.lin = torch.nn.Linear(4, 3)

    def forward(self, batch):
        return {"y": self.lin(batch["x"]), "n": torch.full((1,), 0.0)}


def test_lanes_take_turns_and_share_one_batch():
    # three lanes ask for 4, 2 and 3 network calls: the scheduler batches what
    # waits together (3, 3, 2, 1 samples) and hands each lane its own row
    model = Affine()
    seen = []

    def task(k, n):
        def run():
            outs = []
            for i in range(n):
                x = torch.full((1, 4), float(10 * k + i))
                seen.append((k, i))
                outs.append(current_lane().infer(model, {"x": x}, "m")["y"])
            return torch.cat(outs)

        return run

    ls = Lockstep(lanes=3)
    res = ls.run([task(0, 4), task(1, 2), task(2, 3)])
    assert ls.batches == [3, 3, 2, 1]
    # turns in lane order: every lane runs to its next network call
    assert seen[:3] == [(0, 0), (1, 0), (2, 0)] and seen[3:6] == [
        (0, 1),
        (1, 1),
        (2, 1),
    ]
    for k, n in enumerate((4, 2, 3)):
        x = torch.tensor([[float(10 * k + i)] * 4 for i in range(n)])
        want = model({"x": x})["y"]
        assert res[k].shape == (n, 3)
        assert torch.allclose(res[k], want, atol=1e-6, rtol=0)
    assert current_lane() is None


def test_more_tasks_than_lanes_and_a_failing_task():
    model = Affine()

    def ok(v):
        def run():
            out = current_lane().infer(model, {"x": torch.ones(1, 4) * v})
            return float(out["y"][0, 0])

        return run

    def bad():
        raise RuntimeError("boom")

    res = Lockstep(lanes=2).run([ok(1.0), bad, ok(2.0), ok(3.0)])
    assert isinstance(res[1], RuntimeError)
    for i, v in ((0, 1.0), (2, 2.0), (3, 3.0)):
        with torch.no_grad():
            want = float(model({"x": torch.ones(1, 4) * v})["y"][0, 0])
        assert res[i] == pytest.approx(want, abs=1e-6)


@pytest.fixture(scope="module")
def x13_runs(tmp_path_factory):
    """Two closed-loop runs (seeds 0, 1) of an untrained 32 px x13 on the tiny
    study's 16 m stretch: unbatched, lockstep (batch of 2) and lockstep exact
    (per-sample network)."""
    from leaderboard.types import RunConfig
    from policy.models import build_model
    from policy.study.presets import TINY_ROUTE_XML
    from policy.train.checkpoint import save_checkpoint

    tmp = tmp_path_factory.mktemp("lockstep")
    torch.manual_seed(0)
    ckpt = tmp / "x13.pth"
    save_checkpoint(ckpt, build_model("x13", "cpu", image_size=32, sdc_cells=32),
                    loss_weights=None, epoch=0)  # fmt: skip
    routes = tmp / "tiny.xml"
    routes.write_text(TINY_ROUTE_XML)

    def configs(mode):
        out = []
        for seed in (0, 1):
            dump = tmp / f"{mode}_{seed}.jsonl"
            ac = tmp / f"{mode}_{seed}.json"
            ac.write_text(json.dumps({"checkpoint": str(ckpt), "model_every": 5,
                                      "dump": str(dump)}))  # fmt: skip
            out.append(RunConfig(
                routes=str(routes), agent=f"{__file__}:DumpX13", agent_config=str(ac),
                seed=seed, traffic=False, agent_process=False,
                checkpoint=str(tmp / f"{mode}_{seed}_results.json"),
            ))  # fmt: skip
        return out

    from leaderboard import evaluate

    for cfg in configs("single"):
        evaluate.run(cfg, show_progress=False)
    evaluate_runs(configs("batched"), lanes=2)
    evaluate_runs(configs("exact"), lanes=2, exact=True)

    def read(mode, seed):
        text = (tmp / f"{mode}_{seed}.jsonl").read_text()
        rows = [json.loads(x) for x in text.split("\n") if x]
        res = json.loads((tmp / f"{mode}_{seed}_results.json").read_text())
        recs = res["_checkpoint"]["records"]
        return np.array([r[1:] for r in rows]), [r["state_hash"] for r in recs], recs

    return {(m, s): read(m, s) for m in ("single", "batched", "exact") for s in (0, 1)}


def test_lockstep_exact_is_bit_for_bit_the_unbatched_run(x13_runs):
    # the lanes' turns change nothing in the simulation: with the network per
    # sample every control and every state hash equals the ordinary run's
    for s in (0, 1):
        c1, h1, r1 = x13_runs["single", s]
        c2, h2, r2 = x13_runs["exact", s]
        assert len(c1) > 100 and np.array_equal(c1, c2)
        assert h1 == h2 and h1[0]
        assert r1[0]["scores"] == r2[0]["scores"]


def test_lockstep_batched_controls_within_float_rounding(x13_runs):
    # batched, the network's convolutions sum in another order: its outputs
    # differ by float32 rounding (~1e-7); the controls stay within 1e-4 of the
    # unbatched run's at every step (measured 3.4e-6 over 313 steps) and the
    # routes end alike
    for s in (0, 1):
        c1, _, r1 = x13_runs["single", s]
        c2, _, r2 = x13_runs["batched", s]
        assert c1.shape == c2.shape
        assert float(np.abs(c1 - c2).max()) < 1e-4
        assert r1[0]["status"] == r2[0]["status"]
        assert r1[0]["scores"]["score_route"] == pytest.approx(
            r2[0]["scores"]["score_route"], abs=0.5
        )
