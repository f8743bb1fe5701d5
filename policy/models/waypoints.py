"""Pieces shared by the TF21 baselines: config base, batch checks, GRU waypoint decoder.

TF21 (autonomousvision/transfuser, branch cvpr2021) gives AIM, LF, GF and TF one
decoder: ``join`` = MLP 512-256-128-64 (ReLU after each layer), a ``GRUCell`` with
hidden size 64 whose hidden state starts at the joined features, and ``output`` =
Linear(64, 2) predicting a waypoint *increment*. The GRU input at each step is
``cat([x, target_point])`` for AIM/LF (GRUCell(4, 64)) and ``x + target_point`` for
GF/TF (GRUCell(2, 64)), where x is the previous waypoint (0 at the first step).
Module names (``join``, ``decoder``, ``output``) are TF21's, so TF21 state dicts map
one to one. Waypoints are in the ego frame, x right / y forward [m].
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any, ClassVar

import torch
import torch.nn.functional as F
from torch import nn

from policy.models.resnet import RGB_NORMS

PRESETS = ("paper", "cpu")
GRU_INPUTS = ("concat", "sum")


@dataclass(frozen=True)
class BaselineConfig:
    """Fields shared by the five TF21 baseline configs (all JSON-able).

    Attributes:
        image_size: side of the square RGB input [px] (crop, then resize).
        crop: centre crop of the 400x300 camera image [px] (TF21: 256).
        camera_width: camera image width [px].
        camera_height: camera image height [px].
        camera_fov: horizontal field of view [deg].
        seq_len: input time steps (TF21: 1; only 1 is supported).
        rgb_norm: "imagenet" (x/255, then mean/std) or "code" (TF21: mean/std on
            0..255).
        image_weights: optional local path of a torchvision ImageNet state_dict for the
            image ResNet (TF21 uses ImageNet weights; nothing is downloaded).
        max_throttle: TF21 throttle ceiling (controls and PID).
    """

    image_size: int = 256
    crop: int = 256
    camera_width: int = 400
    camera_height: int = 300
    camera_fov: float = 100.0
    seq_len: int = 1
    rgb_norm: str = "imagenet"
    image_weights: str | None = None
    max_throttle: float = 0.75

    CPU_OVERRIDES: ClassVar[dict[str, Any]] = {"image_size": 128}

    def __post_init__(self) -> None:
        if self.seq_len != 1:
            raise ValueError(
                f"expected seq_len 1: got {self.seq_len}; to fix, use seq_len=1 "
                "(TF21's setting; multi-frame inputs are not implemented)"
            )
        if self.rgb_norm not in RGB_NORMS:
            raise ValueError(
                f"expected rgb_norm in {RGB_NORMS}: got {self.rgb_norm!r}; to fix, "
                "use 'imagenet'"
            )
        if self.image_size < 32 or self.image_size % 32:
            raise ValueError(
                f"expected image_size a multiple of 32: got {self.image_size}; to fix, "
                "use 256 (paper) or 128 (cpu)"
            )

    @classmethod
    def preset(cls, name: str) -> BaselineConfig:
        """Config preset: "paper" (TF21 values) or "cpu" (same net, image 128)."""
        if name not in PRESETS:
            raise ValueError(
                f"expected preset in {PRESETS}: got {name!r}; to fix, use 'paper'"
            )
        cfg = cls()
        if name == "cpu":
            names = {f.name for f in fields(cls)}
            cfg = replace(
                cfg, **{k: v for k, v in cls.CPU_OVERRIDES.items() if k in names}
            )
        return cfg


@dataclass(frozen=True)
class WaypointConfig(BaselineConfig):
    """Fields of the waypoint baselines (AIM, LF, GF, TF).

    Attributes:
        pred_len: waypoints predicted (TF21: 4, 0.5 s apart).
        gru_input: "concat" (GRUCell(4, 64), AIM/LF) or "sum" (GRUCell(2, 64), GF/TF).
        lidar_size: side of the LiDAR histogram [cells] (TF21: 256).
        lidar_channels: histogram channels (TF21: 2, below/above).
        turn_kp, turn_ki, turn_kd, turn_n: TF21 lateral PID gains and window.
        speed_kp, speed_ki, speed_kd, speed_n: TF21 longitudinal PID gains and window.
        brake_speed: desired speed [m/s] below which the PID agent brakes.
        brake_ratio: speed / desired speed above which the PID agent brakes.
        clip_delta: clip of (desired - speed) fed to the speed PID [m/s].
    """

    pred_len: int = 4
    gru_input: str = "concat"
    lidar_size: int = 256
    lidar_channels: int = 2
    turn_kp: float = 1.25
    turn_ki: float = 0.75
    turn_kd: float = 0.3
    turn_n: int = 40
    speed_kp: float = 5.0
    speed_ki: float = 0.5
    speed_kd: float = 1.0
    speed_n: int = 40
    brake_speed: float = 0.4
    brake_ratio: float = 1.1
    clip_delta: float = 0.25

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.gru_input not in GRU_INPUTS:
            raise ValueError(
                f"expected gru_input in {GRU_INPUTS}: got {self.gru_input!r}; to fix, "
                "use 'concat' (AIM/LF) or 'sum' (GF/TF)"
            )
        if self.pred_len < 1:
            raise ValueError(
                f"expected pred_len >= 1: got {self.pred_len}; to fix, use 4"
            )


def check_batch(
    batch: dict[str, torch.Tensor], keys: tuple[str, ...], who: str
) -> None:
    """Raise KeyError naming the missing batch keys of model ``who``."""
    missing = [k for k in keys if k not in batch]
    if missing:
        raise KeyError(
            f"expected batch keys {keys} for {who}: got {sorted(batch)} (missing "
            f"{missing}); to fix, build the dataset with this model's config"
        )


def resize_to(x: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
    """Bilinearly resize (B, C, h, w) to ``like``'s spatial size (no-op if equal).

    TF21 uses ``F.interpolate(scale_factor=s, mode="bilinear")``; at the paper's sizes
    (8x8 anchors to 64/32/16) this is the same map, and it also serves other sizes.
    """
    if x.shape[-2:] == like.shape[-2:]:
        return x
    return F.interpolate(x, size=like.shape[-2:], mode="bilinear", align_corners=False)


class WaypointBaseline(nn.Module):
    """Base of AIM/LF/GF/TF: 512-d features -> GRU waypoints; L1 waypoint loss.

    Subclasses set ``name``, ``INPUTS`` and implement ``features(batch) -> (B, 512)``.
    """

    name: str = ""
    TASKS: tuple[str, ...] = ("wp",)
    INPUTS: tuple[str, ...] = ()

    def _build_decoder(self, config: WaypointConfig) -> None:
        self.join = nn.Sequential(
            nn.Linear(512, 256),
            nn.ReLU(inplace=True),
            nn.Linear(256, 128),
            nn.ReLU(inplace=True),
            nn.Linear(128, 64),
            nn.ReLU(inplace=True),
        )
        gru_in = 4 if config.gru_input == "concat" else 2
        self.decoder = nn.GRUCell(input_size=gru_in, hidden_size=64)
        self.output = nn.Linear(64, 2)

    def features(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """Fused (B, 512) features of the batch (implemented by each model)."""
        raise NotImplementedError

    def decode(
        self, features: torch.Tensor, target_point: torch.Tensor
    ) -> torch.Tensor:
        """Autoregressive GRU waypoints.

        Args:
            features: (B, 512) fused features.
            target_point: (B, 2) ego frame [m].

        Returns:
            (B, pred_len, 2) waypoints, ego frame x right / y forward [m].
        """
        z = self.join(features)
        x = z.new_zeros(z.shape[0], 2)
        tp = target_point.to(z.dtype)
        out = []
        for _ in range(self.config.pred_len):
            x_in = torch.cat([x, tp], dim=1) if self.decoder.input_size == 4 else x + tp
            z = self.decoder(x_in, z)
            x = x + self.output(z)
            out.append(x)
        return torch.stack(out, dim=1)

    def forward(
        self, batch: dict[str, torch.Tensor], with_losses: bool = False
    ) -> dict[str, Any]:
        """Predict waypoints.

        Args:
            batch: dict with this model's ``INPUTS``: rgb (B,3,H,W) 0..255, lidar
                (B,2,256,256), speed (B,1) m/s, target_point (B,2) m.
            with_losses: also put ``losses(outputs, batch)`` under "losses" (needs
                batch["waypoints"]).

        Returns:
            {"waypoints": (B, pred_len, 2)} (+ "losses").
        """
        check_batch(batch, self.INPUTS, self.name)
        out: dict[str, Any] = {
            "waypoints": self.decode(self.features(batch), batch["target_point"])
        }
        if with_losses:
            out["losses"] = self.losses(out, batch)
        return out

    def losses(
        self, outputs: dict[str, Any], batch: dict[str, torch.Tensor]
    ) -> dict[str, torch.Tensor]:
        """TF21 loss: {"wp": mean L1 over (B, pred_len, 2)} [m]."""
        check_batch(batch, ("waypoints",), self.name)
        pred = outputs["waypoints"]
        gt = batch["waypoints"][:, : pred.shape[1]].to(pred.dtype)
        return {"wp": F.l1_loss(pred, gt)}

    def mgn_shared_params(self) -> dict[str, nn.Parameter]:
        """MGN is x13/s13 only: the baselines return {}."""
        return {}
