"""Trainer, checkpoints and ``policy train`` (the paper code's losses, AdamW, MGN)."""

import math

import numpy as np
import pytest

torch = pytest.importorskip("torch")
from torch import nn  # noqa: E402

from policy.train.checkpoint import (  # noqa: E402
    CheckpointError,
    load_checkpoint,
    read_checkpoint,
    save_checkpoint,
)
from policy.train.config import train_config  # noqa: E402
from policy.train.logs import csv_columns, read_csv  # noqa: E402
from policy.train.trainer import BEST, RECENT, train  # noqa: E402

TASKS = ("seg", "wp", "str", "thr", "brk", "redl", "stops")


class Toy(nn.Module):
    """A contract-following 7-task model (shared layers for MGN)."""

    name = "toy"
    TASKS = TASKS
    INPUTS = ("x",)

    def __init__(self):
        super().__init__()
        self.trunk = nn.Linear(4, 16)
        self.shared_a = nn.Linear(16, 16)
        self.shared_b = nn.Linear(16, 16)
        self.head = nn.Linear(32, 7)
        self.config = {"hidden": 16}

    def forward(self, batch):
        h = torch.tanh(self.trunk(batch["x"]))
        a, b = torch.tanh(self.shared_a(h)), torch.tanh(self.shared_b(h))
        return {"y": self.head(torch.cat([a, b], dim=1))}

    def losses(self, outputs, batch):
        d = (outputs["y"] - batch["y"]).abs().mean(0)
        return {t: d[i] for i, t in enumerate(TASKS)}

    def mgn_shared_params(self):
        on_a = ("seg", "redl", "stops")
        return {
            t: (self.shared_a if t in on_a else self.shared_b).weight for t in TASKS
        }


class FixedToy(Toy):
    """A baseline-like model: no mgn_shared_params method -> fixed weights."""

    mgn_shared_params = None


def _data(n, seed):
    g = torch.Generator().manual_seed(seed)
    x = torch.randn(n, 4, generator=g)
    w = torch.randn(4, 7, generator=torch.Generator().manual_seed(42))  # one task
    y = 0.5 * torch.tanh(x @ w) + 0.2
    return [{"x": x[i], "y": y[i]} for i in range(n)]


def _cfg(**kw):
    base = {"lr": 1e-2, "tensorboard": False, "progress": False, "epochs": 4}
    return train_config("cpu", **{**base, **kw})


def _toy(cls=Toy, seed=0):
    torch.manual_seed(seed)
    return cls()


def test_trainer_run_folder_csv_and_falling_val(tmp_path):
    res = train(_toy(), _data(64, 0), _data(16, 1), _cfg(), tmp_path / "run")
    out = tmp_path / "run"
    assert (out / BEST).is_file() and (out / RECENT).is_file()
    rows = read_csv(out / "trainval_log.csv")
    assert list(rows[0]) == csv_columns(TASKS)
    assert list(rows[0])[:4] == ["epoch", "best_model", "val_loss", "val_ss_loss"]
    assert {"lw_ss", "lw_stops", "lgrad_loss", "lrate"} <= set(rows[0])
    assert [r["epoch"] for r in rows] == ["0", "1", "2", "3", "4"]
    assert rows[0]["train_loss"] == "" and rows[0]["best_model"] == ""
    v = [float(r["val_loss"]) for r in rows]
    assert v[-1] < 0.8 * v[0], v  # validation loss falls (epoch 0 = before training)
    for r in rows[1:]:
        lw = [float(r[f"lw_{c}"]) for c in ("ss", "wp", "str", "thr", "brk", "redl")]
        assert sum(lw) + float(r["lw_stops"]) == pytest.approx(7.0, abs=1e-4)
        assert float(r["lgrad_loss"]) > 0.0 and float(r["train_samples_per_s"]) > 0
        assert float(r["lrate"]) == pytest.approx(1e-2)
    assert res.best_epoch == int(np.argmin(v[1:])) + 1
    assert res.best_val == pytest.approx(min(v[1:]), rel=1e-6)
    # the val total is the unweighted sum of the task losses
    parts = [float(rows[-1][f"val_{c}_loss"]) for c in
             ("ss", "wp", "str", "thr", "brk", "redl", "stops")]  # fmt: skip
    assert sum(parts) == pytest.approx(v[-1], rel=1e-6)


def test_resume_equals_an_uninterrupted_run(tmp_path):
    full = train(_toy(), _data(64, 0), _data(16, 1), _cfg(), tmp_path / "a")
    train(_toy(), _data(64, 0), _data(16, 1), _cfg(epochs=2), tmp_path / "b")
    with pytest.raises(FileExistsError, match="pass --resume"):
        train(_toy(), _data(64, 0), _data(16, 1), _cfg(), tmp_path / "b")
    torch.manual_seed(123)  # resume restores the RNG: this must not matter
    res = train(
        _toy(seed=9), _data(64, 0), _data(16, 1), _cfg(), tmp_path / "b", resume=True
    )
    assert res.epoch == 4
    assert [r["val_loss"] for r in res.history] == [r["val_loss"] for r in full.history]
    a = read_checkpoint(tmp_path / "a" / RECENT)
    b = read_checkpoint(tmp_path / "b" / RECENT)
    for k, t in a["state_dict"].items():
        assert torch.equal(t, b["state_dict"][k]), k
    assert a["loss_weights"] == b["loss_weights"]
    with pytest.raises(FileNotFoundError, match="drop --resume"):
        train(_toy(), _data(8, 0), _data(8, 1), _cfg(), tmp_path / "c", resume=True)


def test_seed_changes_the_shuffle(tmp_path):
    a = train(_toy(), _data(64, 0), _data(16, 1), _cfg(epochs=1), tmp_path / "a")
    b = train(
        _toy(), _data(64, 0), _data(16, 1), _cfg(epochs=1, seed=1), tmp_path / "b"
    )
    c = train(_toy(), _data(64, 0), _data(16, 1), _cfg(epochs=1), tmp_path / "c")
    assert a.history[1]["val_loss"] == c.history[1]["val_loss"]
    assert a.history[1]["val_loss"] != b.history[1]["val_loss"]


def test_early_stop_and_plateau_lr(tmp_path):
    # lr 1e-12: no significant improvement; patience 1 halves the lr at epoch 3
    cfg = _cfg(lr=1e-12, min_lr=0.0, lr_patience=1, early_stop=3, epochs=None)
    res = train(_toy(), _data(16, 0), _data(8, 1), cfg, tmp_path / "run")
    assert res.stopped_early and res.epoch == 4  # best at 1, then 3 without a new best
    assert [r["stop_counter"] for r in res.history[1:]] == [3, 2, 1, 0]
    lrs = [r["lrate"] for r in res.history[1:]]
    assert lrs == pytest.approx([1e-12, 1e-12, 5e-13, 5e-13], rel=1e-9)


def test_paper_optimiser_settings_and_fixed_weights(tmp_path):
    cfg = train_config("paper", tensorboard=False, progress=False, epochs=1)
    assert cfg.batch_size == 20 and train_config("cpu").batch_size == 8
    train(_toy(FixedToy), _data(24, 0), _data(8, 1), cfg, tmp_path / "run")
    blob = read_checkpoint(tmp_path / "run" / RECENT)
    group = blob["optimizer"]["param_groups"][0]
    assert group["lr"] == 1e-4 and group["weight_decay"] == 1e-3
    sch = blob["scheduler"]
    assert sch["factor"] == 0.5 and sch["patience"] == 3 and sch["min_lrs"] == [1e-6]
    assert sch["mode"] == "min"
    assert blob["loss_weights"] == [1.0] * 7  # no mgn_shared_params: fixed
    assert blob["history"][1]["lgrad_loss"] == 0.0
    assert blob["train_config"]["batch_size"] == 20


def test_one_batch_overfit_toy():
    model = _toy()
    batch = {k: torch.stack([d[k] for d in _data(8, 0)]) for k in ("x", "y")}
    opt = torch.optim.AdamW(model.parameters(), lr=1e-2, weight_decay=1e-3)
    first = None
    for _ in range(30):
        total = sum(model.losses(model(batch), batch).values())
        first = float(total.detach()) if first is None else first
        opt.zero_grad()
        total.backward()
        opt.step()
    assert float(total.detach()) < 0.5 * first


# ------------------------------------------------------------- x13 and files


@pytest.fixture(scope="module")
def x13_small():
    from policy.models import build_model

    torch.manual_seed(0)
    return build_model("x13", "cpu", image_size=64, sdc_cells=64)


def _x13_batch(b, s=64, seed=0):
    g = torch.Generator().manual_seed(seed)
    return {
        "rgb": torch.rand(b, 3, s, s, generator=g) * 255,
        "depth": torch.rand(b, 1, s, s, generator=g) * 50,
        "seg": torch.randint(0, 23, (b, s, s), generator=g),
        "speed": torch.rand(b, 1, generator=g) * 5,
        "target_point": torch.randn(b, 2, generator=g) * 10,
        "command": torch.full((b,), 3),
        "waypoints": torch.cumsum(torch.rand(b, 4, 2, generator=g), 1) * 2,
        "steer": torch.rand(b, generator=g) - 0.5,
        "throttle": torch.rand(b, generator=g) * 0.75,
        "brake": (torch.rand(b, generator=g) > 0.5).float(),
        "red_light": (torch.rand(b, generator=g) > 0.5).float(),
        "stop_sign": torch.zeros(b),
    }


def _round_trip(model, batch, tmp_path):
    model.eval()
    with torch.no_grad():
        want = model(batch)
    tasks = list(model.TASKS)
    lw = [1.1] + [0.9] * (len(tasks) - 1)
    path = tmp_path / "ck" / "best_model.pth"
    save_checkpoint(path, model, loss_weights=lw, epoch=3, history=[{"epoch": 0}])
    assert sorted(p.name for p in path.parent.iterdir()) == ["best_model.pth"]
    loaded, meta = load_checkpoint(path)
    assert not loaded.training and loaded.config == model.config
    assert meta["model"] == model.name and meta["epoch"] == 3 and meta["format"] == 1
    assert meta["loss_weights"] == pytest.approx(lw) and meta["tasks"] == tasks
    assert meta["history"] == [{"epoch": 0}]
    with torch.no_grad():
        got = loaded(batch)
    assert set(got) == set(want)
    for k in want:
        assert torch.equal(got[k], want[k]), k


def test_checkpoint_round_trip_identical_outputs_cilrs(tmp_path):
    from policy.models import build_model

    torch.manual_seed(0)
    model = build_model("cilrs", "cpu", image_size=64)
    _round_trip(model, _x13_batch(2), tmp_path)


@pytest.mark.slow
def test_checkpoint_round_trip_identical_outputs_x13(x13_small, tmp_path):
    _round_trip(x13_small, _x13_batch(1), tmp_path)


def test_trainer_trains_a_baseline_with_fixed_weights(tmp_path):
    from policy.models import build_model

    torch.manual_seed(0)
    model = build_model("cilrs", "cpu", image_size=64)
    data = [{k: v[0] for k, v in _x13_batch(1, seed=i).items()} for i in range(2)]
    cfg = _cfg(lr=1e-4, epochs=1, batch_size=2)
    res = train(model, data, data[:2], cfg, tmp_path / "run")
    assert [r["epoch"] for r in res.history] == [0, 1]
    assert res.history[1]["lw_controls"] == 1.0 and res.history[1]["lw_speed"] == 1.0


def test_bad_checkpoints_are_one_line_errors(tmp_path):
    junk = tmp_path / "junk.pth"
    junk.write_text("not a checkpoint")
    bare = tmp_path / "bare.pth"
    torch.save({"w": torch.zeros(2)}, bare)
    toy = save_checkpoint(tmp_path / "toy.pth", _toy(), loss_weights=None, epoch=0)
    for path, what in [
        (tmp_path / "missing.pth", "does not exist"),
        (junk, "unreadable file"),
        (bare, "format 1"),
        (toy, "'toy' model"),
    ]:
        with pytest.raises(CheckpointError) as err:
            load_checkpoint(path)
        msg = str(err.value)
        assert "\n" not in msg and str(path) in msg and "to fix" in msg and what in msg


def _write_route(root, n=8):
    from policy.collect.writer import FrameWriter
    from policy.data import layout

    rng = np.random.default_rng(0)
    w = FrameWriter(root / "Town01_tiny" / "r_route0_rep0")
    for i in range(n):
        m = {k: 0 for k in layout.MEASUREMENT_KEYS}
        m.update(x=100.0 + i, y=-40.0, theta=0.0, speed=2.0, x_command=110.0,
                 y_command=-30.0, command=4, steer=0.1, throttle=0.5, brake=0.0,
                 weather={})  # fmt: skip
        rgb = rng.integers(0, 256, (300, 400, 3), dtype=np.uint8)
        depth = rng.uniform(0.5, 99.0, (300, 400)).astype(np.float32)
        seg = rng.integers(0, 23, (300, 400)).astype(np.uint8)
        w.write(i, rgb, depth, seg, None, m)
    w.write_done({"frames": n})


@pytest.mark.parametrize(
    "model", ["cilrs", pytest.param("x13", marks=pytest.mark.slow)]
)
def test_policy_train_cli_on_a_data_folder(tmp_path, capsys, model):
    from policy.cli import main

    _write_route(tmp_path / "data")
    out = tmp_path / "run"
    argv = ["train", "--model", model, "--data", str(tmp_path / "data"), "--config",
            "cpu", "--image-size", "64", "--batch-size", "2", "--epochs", "1",
            "--max-batches", "1", "--out", str(out), "--no-progress"]  # fmt: skip
    assert main(argv) == 0
    assert "best epoch 1" in capsys.readouterr().out
    rows = read_csv(out / "trainval_log.csv")
    assert [r["epoch"] for r in rows] == ["0", "1"]
    assert math.isfinite(float(rows[1]["val_loss"]))
    loaded, meta = load_checkpoint(out / BEST)
    assert loaded.name == model and loaded.config.image_size == 64
    assert meta["train_config"]["batch_size"] == 2
    assert len(meta["loss_weights"]) == len(loaded.TASKS)
    # a second run into the same folder without --resume is a clear error
    assert main(argv) == 2
    assert "pass --resume" in capsys.readouterr().err
    # --resume continues from recent_model.pth to epoch 2
    assert main(_resume(argv)) == 0
    rows = read_csv(out / "trainval_log.csv")
    assert [r["epoch"] for r in rows] == ["0", "1", "2"]


def _resume(argv):
    a = list(argv)
    a[a.index("--epochs") + 1] = "2"
    return [*a, "--resume"]


@pytest.mark.slow
def test_one_batch_overfit_x13(x13_small):
    model = x13_small.train()
    batch = _x13_batch(2)
    opt = torch.optim.AdamW(model.parameters(), lr=1e-3, weight_decay=1e-3)
    totals = []
    for _ in range(30):
        losses = model.losses(model(batch), batch)
        total = sum(losses.values())
        totals.append(float(total.detach()))
        opt.zero_grad()
        total.backward()
        opt.step()
    assert min(totals[-5:]) < 0.6 * totals[0], totals


# ------------------------------------------------------------- brake, checkpoints


def _brake_data(n, seed, s=32):
    """Frames where 40 % brake (standing, red light) and the rest drive at 4-5 m/s:
    the paper's brake share; speed tells the two apart, so a working head learns it."""
    g = torch.Generator().manual_seed(seed)
    torch.manual_seed(seed)
    out = []
    for i in range(n):
        brk = float(i % 5 < 2)
        fwd = torch.tensor([[0.0, 2.0 * (k + 1)] for k in range(4)])
        out.append({
            "rgb": torch.rand(3, s, s, generator=g) * 255,
            "depth": torch.rand(1, s, s, generator=g) * 50,
            "seg": torch.randint(0, 23, (s, s), generator=g),
            "speed": torch.tensor([0.0 if brk else 4.0 + float(torch.rand(1))]),
            "target_point": torch.tensor([0.0, 10.0]),
            "command": torch.tensor(3),
            "waypoints": torch.zeros(4, 2) if brk else fwd,
            "steer": torch.tensor(0.0),
            "throttle": torch.tensor(0.0 if brk else 0.5),
            "brake": torch.tensor(brk),
            "red_light": torch.tensor(brk),
            "stop_sign": torch.tensor(0.0),
        })  # fmt: skip
    return out


def _train_brake(tmp_path, mode):
    from policy.models import build_model

    torch.manual_seed(0)
    model = build_model("x13", "cpu", image_size=32, sdc_cells=32)
    # 4 epochs: with the steer unit alive (mlp_loss "preact") its loss shares the
    # MLP's first layer with brake, and 2 epochs give brake std 0.05 (4: 0.15)
    cfg = _cfg(lr=1e-3, epochs=4, batch_size=8, brake_loss=mode)
    held_out = _brake_data(10, 1)  # 4 of 10 brake
    res = train(model, _brake_data(24, 0), held_out, cfg, tmp_path / mode)
    model.eval()
    batch = {k: torch.stack([d[k] for d in held_out]) for k in held_out[0]}
    with torch.no_grad():
        brake = model(batch)["mlp"][:, 2]
    return res, brake, batch["brake"]


def test_brake_head_learns_to_brake(tmp_path, one_thread):
    # x13's MLP ends in ReLU: at initialisation (and under the paper's L1) the
    # brake output is 0 on every frame. A perfect 0/1 head on a 40 % braking batch
    # has std sqrt(0.4 * 0.6) = 0.49; we require > 0.1 (a fifth of that) after four
    # short epochs, and the held-out braking frames must get more brake than the
    # driving ones.
    res, brake, gt = _train_brake(tmp_path, "bce")
    assert float(res.history[0]["val_brk_std"]) == 0.0  # dead at epoch 0
    assert float(brake.std(unbiased=False)) > 0.1, brake
    assert float(brake[gt > 0.5].mean()) > float(brake[gt < 0.5].mean()) + 0.2
    rows = read_csv(tmp_path / "bce" / "trainval_log.csv")
    cols = list(rows[0])
    assert cols.index("val_brk_std") > cols.index("val_stops_loss")
    assert float(rows[-1]["val_brk_std"]) > 0.1
    assert float(rows[-1]["val_brk_acc"]) > float(rows[0]["val_brk_acc"])  # 0.6


@pytest.mark.slow
def test_brake_head_collapses_under_the_paper_l1(tmp_path, one_thread):
    res, brake, gt = _train_brake(tmp_path, "l1")
    # the defect: brake L1 stays at the share of braking frames, output constant 0
    assert float(brake.std(unbiased=False)) == 0.0
    assert [float(r["val_brk_loss"]) for r in res.history] == pytest.approx([0.4] * 5)


def test_best_checkpoint_holds_weights_only_recent_holds_resume(tmp_path):
    train(_toy(), _data(24, 0), _data(8, 1), _cfg(epochs=1), tmp_path / "run")
    best = read_checkpoint(tmp_path / "run" / BEST)
    recent = read_checkpoint(tmp_path / "run" / RECENT)
    assert best["optimizer"] is None and best["scheduler"] is None
    assert best["history"] == [] and best["extra"] == {}
    assert best["loss_weights"] == recent["loss_weights"] and len(best["tasks"]) == 7
    assert recent["optimizer"]["state"] and recent["scheduler"] is not None
    assert {"mgn", "torch_rng", "loader_rng", "lowest"} <= set(recent["extra"])
    assert [r["epoch"] for r in recent["history"]] == [0, 1]


def test_x13_paper_best_checkpoint_size(tmp_path):
    # 20,985,934 float32 parameters (83.94 MB) + BatchNorm buffers = 84.9 MB
    from policy.models import build_model

    model = build_model("x13", "paper")
    path = save_checkpoint(
        tmp_path / BEST, model, loss_weights=None, epoch=1, weights_only=True
    )
    n = sum(p.numel() for p in model.parameters())
    assert n == 20_985_934
    size = path.stat().st_size / 1e6
    assert size == pytest.approx(84.9, abs=0.3), size
    with_opt = torch.optim.AdamW(model.parameters())
    for p in model.parameters():
        p.grad = torch.zeros_like(p)
    with_opt.step()
    full = save_checkpoint(
        tmp_path / RECENT, model, loss_weights=None, epoch=1, optimizer=with_opt
    )
    assert full.stat().st_size / 1e6 > 2.9 * size  # AdamW's two moments
