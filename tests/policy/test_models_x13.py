"""x13 / s13: parameter counts vs the paper, shapes, SDC wiring, losses, registry."""

import json
import subprocess
import sys
from dataclasses import asdict

import pytest

torch = pytest.importorskip("torch")

from policy.models import (  # noqa: E402
    MODELS,
    build_model,
    config_preset,
    count_parameters,
    model_classes,
)
from policy.models.blocks import one_hot_ignore  # noqa: E402
from policy.models.efficientnet import EfficientNetEncoder  # noqa: E402
from policy.models.s13 import S13Config  # noqa: E402
from policy.models.sdc import sdc_map  # noqa: E402
from policy.models.x13 import TASKS, X13Config  # noqa: E402

S = 64  # small input for speed (same architecture and parameters)
B = 2


pytestmark = pytest.mark.usefixtures("one_thread")


@pytest.fixture(scope="module")
def x13():
    torch.manual_seed(0)
    return build_model("x13", "cpu", image_size=S, sdc_cells=S).eval()


@pytest.fixture(scope="module")
def s13():
    torch.manual_seed(0)
    return build_model("s13", "cpu", image_size=S).eval()


def _batch(seed=0):
    g = torch.Generator().manual_seed(seed)
    depth = 2.0 + 60.0 * torch.rand(B, 1, S, S, generator=g)
    depth[:, :, : S // 4] = 1000.0  # sky rows
    seg = torch.randint(-1, 23, (B, S, S), generator=g)
    return {
        "rgb": 255.0 * torch.rand(B, 3, S, S, generator=g),
        "depth": depth,
        "seg": seg,
        "speed": torch.tensor([[3.0], [0.0]]),
        "target_point": torch.tensor([[1.0, 20.0], [-4.0, 30.0]]),
        "command": torch.tensor([3, 3]),
        "waypoints": torch.randn(B, 4, 2, generator=g),
        "steer": torch.tensor([0.1, -0.2]),
        "throttle": torch.tensor([0.5, 0.0]),
        "brake": torch.tensor([0.0, 1.0]),
        "red_light": torch.tensor([0.0, 1.0]),
        "stop_sign": torch.tensor([0.0, 0.0]),
    }


def test_parameter_counts_match_the_paper(x13, s13):
    n = count_parameters(x13)
    assert n == 20_985_934
    assert n == MODELS["x13"].parameters and MODELS["x13"].paper_count
    # s13 = x13 - B1 (6,518,944) - fusion conv input 1280 * 384 (491,520)
    assert count_parameters(s13) == 13_975_470
    assert count_parameters(x13.rgb_encoder) == 10_696_232
    assert count_parameters(x13.sdc_encoder) == 6_518_944


def test_encoder_taps_and_sdc_stem(x13):
    enc = x13.rgb_encoder
    assert enc.channels == (40, 24, 32, 48, 96, 136, 232, 384, 1536)
    assert x13.sdc_encoder.channels == (32, 16, 24, 40, 80, 112, 192, 320, 1280)
    with torch.no_grad():
        taps = enc(torch.zeros(1, 3, S, S))
    sides = [t.shape[-1] for t in taps]
    assert sides == [32, 32, 16, 8, 4, 4, 2, 2, 2]
    stem = x13.sdc_encoder.net._conv_stem
    assert (stem.in_channels, stem.out_channels, stem.bias) == (23, 32, None)
    assert stem.kernel_size == (3, 3) and stem.stride == (2, 2)
    assert stem.padding == (1, 1)
    # Kaiming normal (relu, fan_in): std = sqrt(2 / (23 * 9)) = 0.0983
    assert stem.weight.std().item() == pytest.approx(0.0983, rel=0.1)


def test_output_shapes_and_ranges(x13, s13):
    batch = _batch()
    with torch.no_grad():
        out = x13(batch)
        out_s = s13(batch)
    assert out["seg"].shape == (B, 23, S, S)
    assert out["waypoints"].shape == (B, 3, 2)
    assert out["tls"].shape == (B, 2)
    assert out["mlp"].shape == (B, 3)
    assert out["sdc"].shape == (B, 23, S, S)
    assert 0.0 <= out["seg"].min() and out["seg"].max() <= 1.0
    assert out["tls"].min() >= 0.0
    assert out["mlp"][:, 0].min() >= -1.0 and out["mlp"][:, 1:].min() >= 0.0
    assert set(out_s) == {"seg", "waypoints", "tls", "mlp"}
    assert out_s["waypoints"].shape == (B, 3, 2)
    assert out_s["seg"].shape == (B, 23, S, S)


def test_sdc_is_the_map_of_the_predicted_segmentation(x13):
    batch = _batch(1)
    with torch.no_grad():
        out = x13(batch)
    cfg = x13.config
    ref = sdc_map(
        batch["depth"], out["seg"].argmax(1), fx=cfg.fx, cells=S, n_classes=23
    )
    assert torch.equal(out["sdc"], ref)
    assert out["sdc"].sum(1).max().item() == 1.0  # "highest": one class per cell
    assert out["sdc"].sum().item() > 0


def test_no_gradient_flows_into_the_decoder_through_the_sdc(x13):
    x13.zero_grad(set_to_none=True)
    out = x13(_batch(2))
    assert not out["sdc"].requires_grad
    out["waypoints"].sum().backward()  # waypoints see seg only through the SDC
    for name in ("dec_conv3", "dec_conv2", "dec_conv1", "dec_conv0", "dec_final"):
        grads = [p.grad for p in getattr(x13, name).parameters()]
        assert all(g is None for g in grads), name
    stem_grad = x13.sdc_encoder.net._conv_stem.weight.grad
    assert stem_grad is not None and stem_grad.abs().sum() > 0
    x13.zero_grad(set_to_none=True)


def test_losses_finite_and_perfect_prediction_is_zero(x13):
    batch = _batch(3)
    out = x13(batch, with_losses=True)
    losses = out["losses"]
    assert tuple(losses) == TASKS
    assert all(torch.isfinite(v) and v.dim() == 0 for v in losses.values())
    assert losses["seg"].item() > 0.5  # random net: BCE ~0.7 + Dice ~0.9
    perfect = {
        "seg": one_hot_ignore(batch["seg"], 23),
        "waypoints": batch["waypoints"][:, :3].clone(),
        "tls": torch.stack([batch["red_light"], batch["stop_sign"]], 1),
        "mlp": torch.stack(
            [batch["steer"] + 0.5, batch["throttle"], batch["brake"]], 1
        ),
    }
    ls = x13.losses(perfect, batch)
    assert ls["seg"].item() == pytest.approx(0.0, abs=1e-6)
    assert ls["wp"].item() == 0.0 and ls["thr"].item() == 0.0
    assert ls["str"].item() == pytest.approx(0.5)
    assert ls["redl"].item() == 0.0 and ls["stops"].item() == 0.0


def test_mgn_shared_params_are_the_paper_code_indices(x13, s13):
    params = list(x13.parameters())
    shared = x13.mgn_shared_params()
    assert set(shared) == set(TASKS)
    assert shared["seg"] is shared["redl"] is shared["stops"] is params[335]
    assert shared["wp"] is shared["str"] is shared["brk"] is params[679]
    assert tuple(params[335].shape) == (1536, 384, 1, 1)
    assert tuple(params[679].shape) == (384, 2816, 1, 1)
    s_params = list(s13.parameters())
    assert s13.mgn_shared_params()["thr"] is s_params[380]
    assert tuple(s_params[380].shape) == (384, 1536, 1, 1)


def test_configs_round_trip_and_focal_length():
    for cls in (X13Config, S13Config):
        for preset in ("paper", "cpu"):
            cfg = cls.preset(preset)
            assert cls(**json.loads(json.dumps(asdict(cfg)))) == cfg
    paper, cpu = X13Config.preset("paper"), X13Config.preset("cpu")
    assert (paper.image_size, paper.sdc_cells, paper.batch_size) == (256, 256, 20)
    assert (cpu.image_size, cpu.sdc_cells, cpu.batch_size) == (128, 128, 8)
    assert (paper.pred_len, paper.n_classes, paper.max_throttle) == (3, 23, 0.75)
    assert paper.fx == pytest.approx(167.82, abs=0.01)
    assert cpu.fx == pytest.approx(83.91, abs=0.01)
    assert X13Config(sdc_fx=160.0).fx == 160.0
    with pytest.raises(ValueError, match="expected sdc_mode"):
        X13Config(sdc_mode="count")
    with pytest.raises(ValueError, match="multiple of 32"):
        X13Config(image_size=100)
    with pytest.raises(ValueError, match="expected preset"):
        X13Config.preset("gpu")


def test_rgb_norm_modes(x13):
    from policy.models.blocks import RGBNormalize

    x = torch.full((1, 3, 1, 1), 255.0)
    a = RGBNormalize("imagenet")(x).flatten()
    b = RGBNormalize("code")(x).flatten()
    assert a.tolist() == pytest.approx([2.2489, 2.4286, 2.64], abs=1e-3)
    assert b[0].item() == pytest.approx((255 - 0.485) / 0.229, rel=1e-5)


def test_encoder_weights_load_from_a_local_file(tmp_path):
    torch.manual_seed(1)
    src = EfficientNetEncoder("b0")
    path = tmp_path / "b0.pth"
    torch.save(src.net.state_dict(), path)
    dst = EfficientNetEncoder("b0", weights=str(path))
    assert torch.equal(dst.head_conv.weight, src.head_conv.weight)
    # torchvision naming is mapped by order (classifier dropped)
    tv = {
        f"features.{i}.{k}": v for i, (k, v) in enumerate(src.net.state_dict().items())
    }
    tv["classifier.1.weight"] = torch.zeros(1000, 1280)
    torch.save(tv, tmp_path / "tv.pth")
    dst2 = EfficientNetEncoder("b0", weights=str(tmp_path / "tv.pth"))
    assert torch.equal(
        dst2.net._blocks[3]._depthwise_conv.weight,
        src.net._blocks[3]._depthwise_conv.weight,
    )
    with pytest.raises(ValueError, match="expected"):
        EfficientNetEncoder("b0", 23, weights=str(path))
    with pytest.raises(FileNotFoundError, match="never downloaded"):
        EfficientNetEncoder("b0", weights=str(tmp_path / "missing.pth"))


def test_registry():
    assert set(MODELS) == {"x13", "s13", "cilrs", "aim", "lf", "gf", "tf"}
    assert model_classes("x13")[1] is X13Config
    assert config_preset("s13", "cpu").image_size == 128
    with pytest.raises(ValueError, match=r"expected one of \[.*\]: got 'x'; to fix"):
        model_classes("x")
    with pytest.raises(ValueError, match="expected fields of X13Config"):
        build_model("x13", "cpu", imagesize=64)


def test_importing_the_registry_imports_no_model_or_torch():
    code = (
        "import sys, policy.models\n"
        "mods = [m for m in sys.modules\n"
        "        if m == 'torch' or m.startswith('policy.models.')]\n"
        "print(','.join(sorted(mods)) or 'none')"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert out.stdout.strip() == "none"
