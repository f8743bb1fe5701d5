"""x13: the paper's model (RGB + depth -> segmentation, SDC, waypoints, MLP controls).

Architecture (paper §III; the paper code's ``x13/model.py``):

- RGB encoder EfficientNet-B3 (taps f0..f8), U-Net decoder to 23 sigmoid classes.
- tls head GAP(f8) -> Linear(1536, 2) -> ReLU = [red_light, stop_sign];
  tls_biasing Linear(2, 232) is added to the GRU state before the waypoint head and
  before the MLP (not fed back into the recurrence).
- SDC: BEV map of the *predicted* segmentation (argmax, no gradient) and the depth
  input, encoded by an EfficientNet-B1 with a 23-channel stem (Kaiming init).
- Fusion 1x1 conv (1536+1280 -> 384) -> GAP -> Linear(384, 232) = initial GRU hidden.
- GRUCell(5, 232) over [xy, target point, speed] for `pred_len` steps;
  dxy = Linear(232, 2)(h + tls_bias), xy += dxy.
- MLP Linear(232, 136) -> Linear(136, 3) -> ReLU on h + tls_bias:
  steer = 2 o0 - 1, throttle = o1 * max_throttle, brake = o2.

Trainable parameters: 20,985,934 at any image size (the paper's table: 20,985,934).
The s13 ablation (no SDC) lives in `policy.models.s13`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import torch
import torch.nn.functional as F
from torch import nn

from policy.models.blocks import (
    RGB_NORMS,
    ConvBlock,
    RGBNormalize,
    bce_dice_loss,
    one_hot_ignore,
)
from policy.models.efficientnet import PADDINGS, EfficientNetEncoder
from policy.models.sdc import SDC_MODES, derived_fx, sdc_map

TASKS = ("seg", "wp", "str", "thr", "brk", "redl", "stops")
PRESETS = ("paper", "cpu")


def _check_common(cfg) -> None:
    """Validate the fields shared by X13Config and S13Config."""
    if cfg.image_size <= 0 or cfg.image_size % 32:
        raise ValueError(
            f"expected image_size a positive multiple of 32: got {cfg.image_size}; "
            "to fix, use 256 (paper) or 128 (cpu preset)"
        )
    if cfg.rgb_norm not in RGB_NORMS:
        raise ValueError(
            f"expected rgb_norm in {list(RGB_NORMS)}: got {cfg.rgb_norm!r}; to fix, "
            "use 'imagenet' or 'code'"
        )
    if cfg.encoder_padding not in PADDINGS:
        raise ValueError(
            f"expected encoder_padding in {list(PADDINGS)}: got "
            f"{cfg.encoder_padding!r}; to fix, use 'symmetric' or 'tf'"
        )
    if cfg.pred_len < 1 or cfg.n_classes < 1:
        raise ValueError(
            f"expected pred_len >= 1 and n_classes >= 1: got {cfg.pred_len}, "
            f"{cfg.n_classes}; to fix, use pred_len 3 and n_classes 23"
        )


@dataclass(frozen=True)
class S13Config:
    """The fields x13 and its s13 ablation share; the s13 configuration itself.

    Every field is JSON-able (`S13Config(**asdict(c))` rebuilds).

    Attributes:
        image_size: model input side [px] (centre crop `crop` of the camera, resized).
        crop: centre-crop side taken from the camera image [px].
        camera_width: camera image width [px].
        camera_fov: camera horizontal field of view [deg].
        n_classes: segmentation / SDC classes (CARLA 0.9.10 tags 0..22).
        pred_len: predicted waypoints (0.5 s apart).
        max_throttle: MLP throttle scale (throttle = o1 * max_throttle).
        rgb_norm: "imagenet" (x/255 then mean/std) or "code" (mean/std on 0..255).
        rgb_weights: optional local path of ImageNet B3 weights (never downloaded).
        encoder_padding: "symmetric" (torchvision, the paper code) or "tf".
        drop_connect_rate: EfficientNet stochastic depth at the last block.
        batch_size: training batch hint (20 paper, 8 cpu).
        lr: AdamW learning-rate hint.
        weight_decay: AdamW weight-decay hint.
    """

    image_size: int = 256
    crop: int = 256
    camera_width: int = 400
    camera_fov: float = 100.0
    n_classes: int = 23
    pred_len: int = 3
    max_throttle: float = 0.75
    rgb_norm: str = "imagenet"
    rgb_weights: str | None = None
    encoder_padding: str = "symmetric"
    drop_connect_rate: float = 0.2
    batch_size: int = 20
    lr: float = 1e-4
    weight_decay: float = 1e-3

    # Fields the "cpu" preset changes (same architecture, smaller input).
    CPU_PRESET: ClassVar[dict] = {"image_size": 128, "batch_size": 8}

    def __post_init__(self) -> None:
        _check_common(self)

    @classmethod
    def preset(cls, name: str = "paper"):
        """The preset: "paper" (256 px, batch 20) or "cpu" (128 px, batch 8)."""
        if name == "paper":
            return cls()
        if name == "cpu":
            return cls(**cls.CPU_PRESET)
        raise ValueError(
            f"expected preset in {list(PRESETS)}: got {name!r}; to fix, use 'paper' "
            "or 'cpu'"
        )


@dataclass(frozen=True)
class X13Config(S13Config):
    """x13 configuration: the shared fields (`S13Config`) plus the SDC's.

    Attributes:
        sdc_cells: SDC grid side C [cells] (256 paper, 128 in the cpu preset).
        sdc_range: SDC coverage [m] ahead (and across).
        sdc_fx: focal length [px of the model image] for the SDC; None = derived
            true focal (camera_width/2)/tan(fov/2) * image_size/crop; 160 = paper code.
        sdc_mode: "highest" (paper) or "multi_hot" (paper code).
        sdc_max_depth: depths >= this [m] are ignored by the SDC.
    """

    sdc_cells: int = 256
    sdc_range: float = 64.0
    sdc_fx: float | None = None
    sdc_mode: str = "highest"
    sdc_max_depth: float = 1000.0

    CPU_PRESET: ClassVar[dict] = {"image_size": 128, "sdc_cells": 128, "batch_size": 8}

    def __post_init__(self) -> None:
        _check_common(self)
        if self.sdc_mode not in SDC_MODES:
            raise ValueError(
                f"expected sdc_mode in {list(SDC_MODES)}: got {self.sdc_mode!r}; to "
                "fix, use 'highest' (paper) or 'multi_hot' (paper code)"
            )
        if self.sdc_cells <= 0 or self.sdc_cells % 32:
            raise ValueError(
                f"expected sdc_cells a positive multiple of 32: got {self.sdc_cells}; "
                "to fix, use 256 (paper) or 128 (cpu preset)"
            )

    @property
    def fx(self) -> float:
        """SDC focal length [px of the model image]."""
        if self.sdc_fx is not None:
            return float(self.sdc_fx)
        return derived_fx(
            self.image_size, self.crop, self.camera_width, self.camera_fov
        )


class X13(nn.Module):
    """The paper's x13 model; see the module docstring for the architecture.

    Args:
        config: an `X13Config` (default: the paper preset).

    Attributes:
        name: "x13".
        TASKS: loss names in MGN order.
        INPUTS: batch keys read by `forward`.
        TARGETS: batch keys read by `losses`.
    """

    name = "x13"
    TASKS = TASKS
    INPUTS = ("rgb", "depth", "target_point", "speed")
    TARGETS = (
        "seg",
        "waypoints",
        "steer",
        "throttle",
        "brake",
        "red_light",
        "stop_sign",
    )
    WITH_SDC = True

    def __init__(self, config: X13Config | None = None) -> None:
        super().__init__()
        cfg = config if config is not None else type(self).default_config()
        self.config = cfg
        # Registration order follows the paper code, so that list(parameters())
        # index 335 is the RGB head conv and 679 (s13: 380) the fusion conv.
        self.rgb_norm = RGBNormalize(cfg.rgb_norm)
        self.rgb_encoder = EfficientNetEncoder(
            "b3",
            3,
            weights=cfg.rgb_weights,
            padding=cfg.encoder_padding,
            drop_connect_rate=cfg.drop_connect_rate,
        )
        ch = self.rgb_encoder.channels  # 40, 24, 32, 48, 96, 136, 232, 384, 1536
        self.dec_conv3 = ConvBlock(ch[8] + ch[5], ch[5])
        self.dec_conv2 = ConvBlock(ch[5] + ch[3], ch[3])
        self.dec_conv1 = ConvBlock(ch[3] + ch[2], ch[2])
        self.dec_conv0 = ConvBlock(ch[2] + ch[1], ch[0])
        self.dec_final = ConvBlock(ch[0], cfg.n_classes, final=True)
        self.tls_predictor = nn.Sequential(
            nn.AdaptiveAvgPool2d(1), nn.Flatten(), nn.Linear(ch[8], 2), nn.ReLU()
        )
        hidden = ch[6]  # 232
        self.tls_biasing = nn.Linear(2, hidden)
        fused = ch[8]
        if self.WITH_SDC:
            self.sdc_encoder = EfficientNetEncoder(
                "b1",
                cfg.n_classes,
                kaiming=True,
                padding=cfg.encoder_padding,
                drop_connect_rate=cfg.drop_connect_rate,
            )
            fused += self.sdc_encoder.channels[8]  # + 1280
        self.necks_net = nn.Sequential(
            nn.Conv2d(fused, ch[7], kernel_size=1),
            nn.AdaptiveAvgPool2d(1),
            nn.Flatten(),
            nn.Linear(ch[7], hidden),
        )
        self.gru = nn.GRUCell(input_size=5, hidden_size=hidden)
        self.pred_dwp = nn.Linear(hidden, 2)
        self.controller = nn.Sequential(
            nn.Linear(hidden, ch[5]), nn.Linear(ch[5], 3), nn.ReLU()
        )

    @classmethod
    def default_config(cls) -> X13Config:
        """The paper preset."""
        return X13Config.preset("paper")

    @staticmethod
    def _up(x: torch.Tensor) -> torch.Tensor:
        return F.interpolate(x, scale_factor=2.0, mode="bilinear", align_corners=True)

    def compute_sdc(self, depth: torch.Tensor, seg_probs: torch.Tensor) -> torch.Tensor:
        """SDC of the predicted segmentation (argmax, no gradient).

        Args:
            depth: (B, 1, H, W) metres.
            seg_probs: (B, n_classes, H, W) predicted probabilities.

        Returns:
            (B, n_classes, sdc_cells, sdc_cells) in {0, 1}.
        """
        cfg = self.config
        return sdc_map(
            depth,
            seg_probs.detach().argmax(dim=1),
            fx=cfg.fx,
            cells=cfg.sdc_cells,
            coverage=cfg.sdc_range,
            n_classes=cfg.n_classes,
            mode=cfg.sdc_mode,
            max_depth=cfg.sdc_max_depth,
        )

    def _check_batch(self, batch: dict[str, torch.Tensor]) -> None:
        missing = [k for k in self.INPUTS if k not in batch]
        if missing:
            raise KeyError(
                f"expected batch keys {list(self.INPUTS)}: missing {missing}; to fix, "
                "build the batch with policy.data.dataset.DrivingDataset"
            )
        s = self.config.image_size
        shape = tuple(batch["rgb"].shape[1:])
        if shape != (3, s, s):
            raise ValueError(
                f"expected rgb of shape (B, 3, {s}, {s}): got "
                f"{tuple(batch['rgb'].shape)}; to fix, resize the crop to "
                "config.image_size"
            )

    def forward(
        self, batch: dict[str, torch.Tensor], with_losses: bool = False
    ) -> dict[str, torch.Tensor]:
        """Run the model on a batch.

        Args:
            batch: "rgb" (B,3,S,S) 0..255, "depth" (B,1,S,S) m (x13 only),
                "target_point" (B,2) ego frame [m] (x right, y forward), "speed" (B,1)
                m/s; with `with_losses` also the TARGETS keys.
            with_losses: also compute `losses` into outputs["losses"].

        Returns:
            "seg" (B,23,S,S) sigmoid probs, "waypoints" (B,pred_len,2) ego frame [m],
            "tls" (B,2) [red_light, stop_sign] (ReLU), "mlp" (B,3) [steer in [-1,1],
            throttle in [0, max_throttle], brake], x13 also "sdc" (B,23,C,C);
            "losses" (dict of scalars) when `with_losses`.
        """
        self._check_batch(batch)
        cfg = self.config
        f = self.rgb_encoder(self.rgb_norm(batch["rgb"].float()))
        up = self._up
        x = self.dec_conv3(torch.cat([up(f[8]), f[5]], dim=1))
        x = self.dec_conv2(torch.cat([up(x), f[3]], dim=1))
        x = self.dec_conv1(torch.cat([up(x), f[2]], dim=1))
        x = self.dec_conv0(torch.cat([up(x), f[1]], dim=1))
        seg = self.dec_final(up(x))
        tls = self.tls_predictor(f[8])
        tls_bias = self.tls_biasing(tls)
        out = {"seg": seg, "tls": tls}
        feats = f[8]
        if self.WITH_SDC:
            sdc = self.compute_sdc(batch["depth"].float(), seg)
            out["sdc"] = sdc
            feats = torch.cat([feats, self.sdc_encoder(sdc)[8]], dim=1)
        h = self.necks_net(feats)
        b = h.shape[0]
        tp = batch["target_point"].float().reshape(b, 2)
        speed = batch["speed"].float().reshape(b, 1)
        xy = torch.zeros(b, 2, dtype=h.dtype, device=h.device)
        wps = []
        for _ in range(cfg.pred_len):
            h = self.gru(torch.cat([xy, tp, speed], dim=1), h)
            xy = xy + self.pred_dwp(h + tls_bias)
            wps.append(xy)
        out["waypoints"] = torch.stack(wps, dim=1)
        o = self.controller(h + tls_bias)
        out["mlp"] = torch.stack(
            [2.0 * o[:, 0] - 1.0, o[:, 1] * cfg.max_throttle, o[:, 2]], dim=1
        )
        if with_losses:
            out["losses"] = self.losses(out, batch)
        return out

    def losses(
        self, outputs: dict[str, torch.Tensor], batch: dict[str, torch.Tensor]
    ) -> dict[str, torch.Tensor]:
        """Per-task scalar losses in TASKS order.

        seg = BCE + Dice vs the one-hot of batch["seg"] (-1 -> all zero); the others
        are mean L1 on denormalised values: wp vs batch["waypoints"][:, :pred_len],
        str/thr/brk vs steer/throttle/brake, redl/stops vs red_light/stop_sign.

        Args:
            outputs: `forward` outputs.
            batch: the batch with the TARGETS keys.

        Returns:
            dict task -> scalar tensor.
        """
        missing = [k for k in self.TARGETS if k not in batch]
        if missing:
            raise KeyError(
                f"expected target keys {list(self.TARGETS)}: missing {missing}; to "
                "fix, load labels with the dataset"
            )
        n = self.config.pred_len
        target = one_hot_ignore(batch["seg"], self.config.n_classes)
        mlp, tls = outputs["mlp"], outputs["tls"]

        def l1(pred: torch.Tensor, key: str) -> torch.Tensor:
            return F.l1_loss(pred, batch[key].float().reshape(pred.shape))

        wp_gt = batch["waypoints"][:, :n].float()
        return {
            "seg": bce_dice_loss(outputs["seg"], target.to(outputs["seg"].dtype)),
            "wp": F.l1_loss(outputs["waypoints"], wp_gt),
            "str": l1(mlp[:, 0], "steer"),
            "thr": l1(mlp[:, 1], "throttle"),
            "brk": l1(mlp[:, 2], "brake"),
            "redl": l1(tls[:, 0], "red_light"),
            "stops": l1(tls[:, 1], "stop_sign"),
        }

    def mgn_shared_params(self) -> dict[str, nn.Parameter]:
        """Task -> shared weight for MGN gradient norms (the paper's MGN, §III).

        seg/redl/stops -> the RGB encoder's last 1x1 conv weight (paper params[335]);
        wp/str/thr/brk -> the fusion 1x1 conv weight (params[679]; s13: [380]).
        """
        head = self.rgb_encoder.head_conv.weight
        fusion = self.necks_net[0].weight
        return {t: (head if t in ("seg", "redl", "stops") else fusion) for t in TASKS}
