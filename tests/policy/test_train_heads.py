"""x13's ReLU output units (steer, throttle, tls) learn (``policy.train.brake``).

At initialisation x13's pre-activations vary little between frames, so a ReLU unit
that starts below 0 is dead on every frame: with seed 0 the steer output is -1 on
every frame and the paper code's L1 passes it no gradient. The pre-activation L1
(``TrainConfig.mlp_loss="preact"``, the default) brings it back.
"""

import pytest

torch = pytest.importorskip("torch")

from policy.train.config import train_config  # noqa: E402
from policy.train.trainer import train  # noqa: E402


def _steer_data(n, seed, s=32):
    """Frames whose expert steer is the target point's lateral offset / 20.

    The target point's x spreads over [-6, 6] m, so the steer labels spread over
    [-0.3, 0.3] (std ~0.17); a working head can read them off the GRU input.
    """
    g = torch.Generator().manual_seed(seed)
    out = []
    for i in range(n):
        x = -6.0 + 12.0 * (i % 7) / 6.0
        red = float(i % 4 == 0)
        out.append({
            "rgb": torch.rand(3, s, s, generator=g) * 255,
            "depth": torch.rand(1, s, s, generator=g) * 50,
            "seg": torch.randint(0, 23, (s, s), generator=g),
            "speed": torch.tensor([4.0]),
            "target_point": torch.tensor([x, 10.0]),
            "command": torch.tensor(3),
            "waypoints": torch.tensor([[x * k / 8.0, 2.0 * k] for k in (1, 2, 3, 4)]),
            "steer": torch.tensor(x / 20.0),
            "throttle": torch.tensor(0.5),
            "brake": torch.tensor(0.0),
            "red_light": torch.tensor(red),
            "stop_sign": torch.tensor(0.0),
        })  # fmt: skip
    return out


def _train_steer(tmp_path, mode, epochs=4):
    from policy.models import build_model

    torch.manual_seed(0)
    model = build_model("x13", "cpu", image_size=32, sdc_cells=32)
    cfg = train_config("cpu", lr=1e-3, epochs=epochs, batch_size=8, mlp_loss=mode,
                       tensorboard=False, progress=False)  # fmt: skip
    held_out = _steer_data(14, 1)
    res = train(model, _steer_data(32, 0), held_out, cfg, tmp_path / mode)
    model.eval()
    batch = {k: torch.stack([d[k] for d in held_out]) for k in held_out[0]}
    with torch.no_grad():
        out = model(batch)
    return res, out, batch


def test_steer_unit_dead_at_init_learns_with_the_preact_loss(tmp_path, one_thread):
    # Held-out steer labels spread over [-0.3, 0.3]: std 0.20, and always
    # predicting 0 scores L1 0.171. At seed 0 the steer unit's pre-activation is
    # below 0 on every frame: steer = 2 ReLU(z0) - 1 = -1 everywhere (val L1 1.0).
    # After 4 epochs of 4 batches with the pre-activation L1 the steer output must
    # follow the labels: std > 0.1 and L1 < 0.1 (measured 0.25 and 0.065).
    res, out, batch = _train_steer(tmp_path, "preact")
    assert res.history[0]["val_str_loss"] == pytest.approx(1.0, abs=1e-6)
    steer, gt = out["mlp"][:, 0], batch["steer"]
    assert float(steer.std(unbiased=False)) > 0.1, steer
    assert float((steer - gt).abs().mean()) < 0.1, steer
    assert float(torch.corrcoef(torch.stack([steer, gt]))[0, 1]) > 0.8
    # validation reports the paper's L1 of the real outputs, not the surrogate
    assert res.history[-1]["val_str_loss"] == pytest.approx(
        float((steer - gt).abs().mean()), abs=1e-5
    )
    # the tls unit (red light on 1 frame in 4, 4 of the 14 held out) keeps a
    # gradient: its val L1 still moves after the first epoch (measured 0.2857,
    # 0.3022, 0.2954, 0.2857), where under the paper's L1 it dies and stays at the
    # red-light share 4/14 (the test below). Its labels are random here, so the
    # L1-optimal output is the median, 0: an output of 0 at the end is no defect.
    redl = [round(r["val_redl_loss"], 6) for r in res.history[1:]]
    assert len(set(redl)) > 1, redl


@pytest.mark.slow
def test_tls_unit_stays_dead_under_the_paper_l1(tmp_path, one_thread):
    # the defect, kept as the paper code's option: once the ReLU tls unit is
    # below 0 on every frame (after the first epoch here) it never moves again:
    # output 0 on every frame, L1 = the red-light share 4/14 at every epoch
    res, out, batch = _train_steer(tmp_path, "l1")
    assert float(out["tls"][:, 0].abs().max()) == 0.0
    share = float(batch["red_light"].mean())
    assert [r["val_redl_loss"] for r in res.history[1:]] == pytest.approx([share] * 4)
