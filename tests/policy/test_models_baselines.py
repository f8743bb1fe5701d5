"""TF21 baselines (CILRS, AIM, LF, GF, TF) and the in-repo ResNet, in numbers."""

import json
import math
from dataclasses import asdict, replace

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from policy.models import MODELS  # noqa: E402
from policy.models.aim import AIM, AIMConfig  # noqa: E402
from policy.models.cilrs import CILRS, CILRSConfig  # noqa: E402
from policy.models.geometric_fusion import (  # noqa: E402
    GeometricFusion,
    GeometricFusionConfig,
    bev_cam_correspondences,
    gather_cells,
)
from policy.models.late_fusion import LateFusion, LateFusionConfig  # noqa: E402
from policy.models.resnet import (  # noqa: E402
    normalize_rgb,
    resnet18,
    resnet34,
)
from policy.models.transfuser import (  # noqa: E402
    SelfAttention,
    TransFuser,
    TransFuserConfig,
)

PAPER = {
    "cilrs": 12_693_331,
    "aim": 21_470_722,
    "lf": 32_644_098,
    "gf": 40_919_554,
    "tf": 66_293_634,
}
CLASSES = {
    "cilrs": (CILRS, CILRSConfig),
    "aim": (AIM, AIMConfig),
    "lf": (LateFusion, LateFusionConfig),
    "gf": (GeometricFusion, GeometricFusionConfig),
    "tf": (TransFuser, TransFuserConfig),
}


def n_params(m) -> int:
    return sum(p.numel() for p in m.parameters() if p.requires_grad)


@pytest.fixture(scope="module")
def models():
    torch.manual_seed(0)
    return {k: cls(cfg.preset("cpu")).eval() for k, (cls, cfg) in CLASSES.items()}


def make_batch(b=2, size=64, lidar=64, seed=0):
    """Inputs smaller than the cpu preset (the nets take any multiple of 32)."""
    g = torch.Generator().manual_seed(seed)
    return {
        "rgb": torch.rand(b, 3, size, size, generator=g) * 255.0,
        "lidar": torch.rand(b, 2, lidar, lidar, generator=g),
        "speed": torch.tensor([[3.0], [6.0]])[:b],
        "target_point": torch.tensor([[1.5, 20.0], [-3.0, 12.0]])[:b],
        "command": torch.tensor([3, 0])[:b],
        "waypoints": torch.rand(b, 4, 2, generator=g) * 8.0,
        "steer": torch.tensor([0.1, -0.3])[:b],
        "throttle": torch.tensor([0.5, 0.0])[:b],
        "brake": torch.tensor([0.0, 1.0])[:b],
    }


# --- ResNet ---


def test_resnet_counts_equal_torchvision():
    assert n_params(resnet18()) == 11_689_512
    assert n_params(resnet34()) == 21_797_672
    # TF21 LiDAR encoder: 2-channel stem without bias, fc removed.
    assert n_params(resnet18(in_channels=2, num_classes=None)) == 11_173_376
    keys = resnet18().state_dict()
    assert keys["layer2.0.downsample.0.weight"].shape == (128, 64, 1, 1)
    assert keys["layer4.1.bn2.running_var"].shape == (512,)
    assert keys["fc.weight"].shape == (1000, 512)
    assert len(keys) == 122  # torchvision resnet18 state_dict entries


def test_resnet_loads_torchvision_state_dict(tmp_path):
    torch.manual_seed(1)
    src = resnet18()
    path = tmp_path / "resnet18.pth"
    torch.save(src.state_dict(), path)
    dst = resnet18(num_classes=None, weights=str(path))  # fc.* dropped
    x = torch.rand(1, 3, 64, 64)
    src.eval()
    dst.eval()
    feats = torch.flatten(
        src.avgpool(src.layer4(src.layer3(src.layer2(src.layer1(src.stem(x)))))), 1
    )
    assert torch.allclose(dst(x), feats, atol=1e-6)
    with pytest.raises(ValueError, match="resnet18 weights to resnet18"):
        resnet34(num_classes=None, weights=str(path))
    with pytest.raises(FileNotFoundError):
        resnet18(weights=str(tmp_path / "none.pth"))


def test_rgb_normalisation_modes():
    mean = torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1)
    std = torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1)
    x = (mean * 255.0).expand(1, 3, 2, 2)
    assert torch.allclose(normalize_rgb(x), torch.zeros(1, 3, 2, 2), atol=1e-6)
    white = torch.full((1, 3, 1, 1), 255.0)
    assert torch.allclose(normalize_rgb(white), (1 - mean) / std)
    # TF21 code: mean/std on 0..255 (red channel: (255 - 0.485) / 0.229 = 1111.42)
    assert normalize_rgb(white, "code")[0, 0, 0, 0].item() == pytest.approx(
        1111.419, abs=1e-2
    )
    with pytest.raises(ValueError, match="rgb_norm"):
        normalize_rgb(white, "caffe")


# --- Parameter counts (the paper's table) ---


@pytest.mark.parametrize("name", list(PAPER))
def test_parameter_count_matches_paper(models, name):
    count = n_params(models[name])
    assert abs(count - PAPER[name]) / PAPER[name] < 0.01
    assert count == PAPER[name]  # exact: same modules as TF21
    assert count == MODELS[name].parameters and MODELS[name].paper_count


def test_paper_and_cpu_presets_share_the_architecture(models):
    # image_size changes no parameter (pooling to anchors), so counts are preset-free
    for name, (_, cfg_cls) in CLASSES.items():
        paper, cpu = cfg_cls.preset("paper"), cfg_cls.preset("cpu")
        assert (paper.image_size, cpu.image_size) == (256, 128)
        assert asdict(replace(paper, image_size=128)) == asdict(cpu)
        assert models[name].config == cpu


# --- Configs ---


@pytest.mark.parametrize("name", list(CLASSES))
def test_config_round_trip_and_json(name):
    cfg_cls = CLASSES[name][1]
    for preset in ("paper", "cpu"):
        cfg = cfg_cls.preset(preset)
        d = json.loads(json.dumps(asdict(cfg)))
        assert cfg_cls(**d) == cfg
        assert cfg.pred_len == 4 if hasattr(cfg, "pred_len") else True
        assert cfg.seq_len == 1
    with pytest.raises(ValueError, match="preset"):
        cfg_cls.preset("gpu")
    with pytest.raises(ValueError, match="seq_len"):
        cfg_cls(seq_len=3)


def test_tf21_config_values():
    assert TransFuserConfig().brake_speed == 0.1
    assert AIMConfig().brake_speed == 0.4
    assert GeometricFusionConfig().brake_speed == 0.4
    tf = TransFuserConfig()
    assert (tf.n_layer, tf.n_head, tf.block_exp, tf.vert_anchors) == (8, 4, 4, 8)
    assert (tf.embd_pdrop, tf.attn_pdrop, tf.resid_pdrop) == (0.1, 0.1, 0.1)
    assert CILRSConfig().speed_loss_weight == 0.05


# --- Forward and losses ---


@pytest.mark.parametrize("name", ["aim", "lf", "gf", "tf"])
def test_waypoint_models_forward_and_loss(models, name):
    m = models[name]
    batch = make_batch()
    with torch.no_grad():
        out = m(batch, with_losses=True)
    assert out["waypoints"].shape == (2, 4, 2)
    assert set(out["losses"]) == set(m.TASKS) == {"wp"}
    wp = out["losses"]["wp"].item()
    assert math.isfinite(wp)
    ref = (out["waypoints"] - batch["waypoints"]).abs().mean().item()
    assert wp == pytest.approx(ref, rel=1e-6)
    assert m.mgn_shared_params() == {}
    assert set(m.INPUTS) <= set(batch)


def test_cilrs_forward_ranges_and_branch(models):
    m = models["cilrs"]
    batch = make_batch()
    with torch.no_grad():
        out = m(batch, with_losses=True)
        c = m.encoder(batch["rgb"])
        enc = c + m.controller.vel_in(batch["speed"])
        manual = torch.stack(
            [m.controller.branches[int(k)](enc[i]) for i, k in enumerate([3, 0])]
        )
        speed_code = m.controller.vel_out(enc)
    ctrl = out["controls"]
    assert ctrl.shape == (2, 3) and out["speed"].shape == (2, 1)
    assert torch.allclose(ctrl[:, 0], manual[:, 0] * 2 - 1, atol=1e-6)
    assert torch.allclose(ctrl[:, 1], manual[:, 1] * 0.75, atol=1e-6)
    assert torch.allclose(ctrl[:, 2], manual[:, 2], atol=1e-6)
    assert torch.allclose(out["speed"], speed_code, atol=1e-6)  # TF21 in-place quirk
    assert ((ctrl[:, 0] >= -1) & (ctrl[:, 0] <= 1)).all()
    assert ((ctrl[:, 1] >= 0) & (ctrl[:, 1] <= 0.75)).all()
    assert set(out["losses"]) == set(m.TASKS) == {"controls", "speed"}
    assert all(math.isfinite(v.item()) for v in out["losses"].values())
    bad = dict(batch, command=torch.tensor([6, 0]))
    with pytest.raises(ValueError, match="command in 0..5"):
        m(bad)


def test_cilrs_losses_numbers(models):
    m = models["cilrs"]
    outputs = {"controls": torch.zeros(2, 3), "speed": torch.zeros(2, 1)}
    batch = {
        "steer": torch.tensor([0.5, -0.5]),
        "throttle": torch.tensor([0.25, 0.25]),
        "brake": torch.tensor([1.0, 0.0]),
        "speed": torch.tensor([[4.0], [2.0]]),
    }
    loss = m.losses(outputs, batch)
    # 0.5 + 0.25 + 0.5 (batch means, summed); 0.05 * mean(|4|, |2|) = 0.15
    assert loss["controls"].item() == pytest.approx(1.25)
    assert loss["speed"].item() == pytest.approx(0.15)


def test_missing_batch_key_is_named(models):
    batch = make_batch()
    del batch["lidar"]
    with pytest.raises(KeyError, match="missing \\['lidar'\\]"):
        models["lf"](batch)


def test_gru_decoder_accumulates_increments():
    # AIM/LF: GRUCell(4, 64) on cat([x, tp]); GF/TF: GRUCell(2, 64) on x + tp.
    for cls, cfg_cls, gru_in in (
        (AIM, AIMConfig, 4),
        (TransFuser, TransFuserConfig, 2),
    ):
        m = cls.__new__(cls)
        torch.nn.Module.__init__(m)
        m.config = cfg_cls.preset("cpu")
        m._build_decoder(m.config)
        assert m.decoder.input_size == gru_in
        with torch.no_grad():
            m.output.weight.zero_()
            m.output.bias.copy_(torch.tensor([0.5, 2.0]))
            wp = m.decode(torch.randn(3, 512), torch.randn(3, 2))
        # each step adds output(z) = (0.5, 2.0) to the previous waypoint
        expect = torch.tensor([[0.5, 2.0], [1.0, 4.0], [1.5, 6.0], [2.0, 8.0]])
        assert torch.allclose(wp, expect.expand(3, 4, 2))


# --- TransFuser ---


def test_tf_attention_matches_explicit_formula():
    torch.manual_seed(0)
    att = SelfAttention(64, 4, 0.1, 0.1).eval()
    x = torch.randn(2, 10, 64)

    def split(y):
        return y.view(2, 10, 4, 16).transpose(1, 2)

    q, k, v = split(att.query(x)), split(att.key(x)), split(att.value(x))
    w = torch.softmax(q @ k.transpose(-2, -1) / math.sqrt(16), dim=-1)
    ref = att.proj((w @ v).transpose(1, 2).reshape(2, 10, 64))
    assert torch.allclose(att(x), ref, atol=1e-5)


def test_tf21_state_dict_names(models):
    sd = models["tf"].state_dict()
    assert sd["encoder.lidar_encoder._model.conv1.weight"].shape == (64, 2, 7, 7)
    assert sd["encoder.transformer1.pos_emb"].shape == (1, 128, 64)
    assert sd["encoder.transformer4.blocks.7.attn.key.weight"].shape == (512, 512)
    assert sd["encoder.transformer4.vel_emb.weight"].shape == (512, 1)
    assert sd["decoder.weight_ih"].shape == (192, 2)
    gf = models["gf"].state_dict()
    assert gf["encoder.image_projection4.4.weight"].shape == (512, 512)
    assert gf["encoder.lidar_deconv1.weight"].shape == (64, 512, 1, 1)
    assert "ground_bev_points" not in gf  # fixed correspondences are not saved
    assert models["aim"].state_dict()["decoder.weight_ih"].shape == (192, 4)
    assert "controller.branches.5.4.weight" in models["cilrs"].state_dict()


# --- Geometric Fusion ---


def test_gf_gather_equals_tf21_diagonal_indexing():
    torch.manual_seed(0)
    b, c, g, k = 3, 16, 8, 5
    src = torch.randn(b, c, g, g)
    idx = torch.randint(0, g, (b, g, g, k, 2))
    # TF21: index every sample with every sample's points, take the diagonal, sum k
    flat = idx.view(b * g * g * k, 2)
    enc = src.permute(0, 2, 3, 1)[:, flat[:, 0], flat[:, 1]].view(b, b, g, g, k, -1)
    enc = torch.diagonal(enc, 0).permute(4, 3, 0, 1, 2).sum(-1)  # (B, C, g, g)
    ours = gather_cells(src, idx).permute(0, 3, 1, 2)
    assert torch.allclose(ours, enc, atol=1e-5)
    masked = idx.clone()
    masked[..., 1:, :] = -1  # only slot 0 counts
    only0 = gather_cells(src, masked)
    ref = src.permute(0, 2, 3, 1)[
        torch.arange(b)[:, None, None], idx[..., 0, 0], idx[..., 0, 1]
    ]
    assert torch.allclose(only0, ref, atol=1e-6)


def test_gf_correspondence_of_a_ground_point():
    # x = 0.1 m, 16.1 m ahead: u = 200 + 167.8*0.1/16.1 -> crop col 4; v = 150 +
    # 167.8*2.3/16.1 = 173.97 -> crop row 4; lidar_bev x bin 126 -> cell 3, y bin
    # (32 - 16.1) * 8 = 127 -> cell 3.
    pts = np.array([[0.1, 16.1, -2.4]])
    cfg = GeometricFusionConfig.preset("cpu")
    bev, cam = bev_cam_correspondences(pts, cfg)
    assert bev.shape == cam.shape == (8, 8, 5, 2)
    assert bev[3, 3, 0].tolist() == [4, 4] and (bev[3, 3, 1:] == -1).all()
    assert cam[4, 4, 0].tolist() == [3, 3]
    assert (bev >= 0).all(-1).sum() == 1 and (cam >= 0).all(-1).sum() == 1
    # TF21 maths: fx = 1.1 f, image cell as (u, v), BEV cell (x+16)*8//32, y*8//32
    bev_c, cam_c = bev_cam_correspondences(pts, replace(cfg, correspondence="code"))
    assert bev_c[4, 4, 0].tolist() == [4, 4] and cam_c[4, 4, 0].tolist() == [4, 4]
    assert (bev_c[4, 4, 1:] == 0).all()  # TF21 pads with cell (0, 0)


def test_gf_uses_batch_correspondences(models):
    m = models["gf"]
    batch = make_batch()
    g = m.config.anchors
    with torch.no_grad():
        fixed = m(batch)["waypoints"]
        pts = {
            k: getattr(m, f"ground_{k}").unsqueeze(0).expand(2, g, g, 5, 2)
            for k in ("bev_points", "cam_points")
        }
        same = m(dict(batch, **pts))["waypoints"]
        empty = torch.full((2, g, g, 5, 2), -1, dtype=torch.long)
        other = m(dict(batch, bev_points=empty, cam_points=empty))["waypoints"]
    assert torch.allclose(fixed, same)
    assert (fixed - other).abs().max().item() > 1e-6
    with pytest.raises(ValueError, match="bev_points"):
        m(dict(batch, bev_points=empty[:, :4]))
