"""CILRS baseline as in TF21 (autonomousvision/transfuser cvpr2021, cilrs/model.py).

ResNet-18 image encoder (ImageNet-normalised, ``fc`` removed: 512-d features), a
speed embedding Linear(1, 256)-ReLU-Linear(256, 512) added to the features, six
command branches Linear(512, 256)-ReLU-Linear(256, 256)-ReLU-Linear(256, 3)-Sigmoid
(only the branch of the active command is used), and a speed head
Linear(512, 256)-ReLU-Linear(256, 256)-ReLU-Linear(256, 1). Outputs are
steer = 2 s - 1, throttle = t * max_throttle, brake = b. 12,693,331 parameters.

TF21 quirk kept by default (``speed_head_input="code"``): the speed embedding is
added *in place* to the features, so the speed head sees features + speed embedding.
``"features"`` feeds it the image features alone (the CILRS paper's intent).
Loss (TF21 cilrs/train.py): L1(steer) + L1(throttle) + L1(brake) + 0.05 L1(speed).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import torch
import torch.nn.functional as F
from torch import nn

from policy.models.resnet import ImageCNN, resnet18
from policy.models.waypoints import BaselineConfig, check_batch

SPEED_HEAD_INPUTS = ("code", "features")


@dataclass(frozen=True)
class CILRSConfig(BaselineConfig):
    """CILRS config (TF21 values by default).

    Attributes:
        num_branch: command branches (RoadOption 1..6 -> indices 0..5).
        hidden_size: width of the branch, speed-in and speed-out MLPs.
        speed_loss_weight: weight of the L1 speed loss (TF21: 0.05).
        speed_head_input: "code" (TF21: features + speed embedding) or "features".
    """

    num_branch: int = 6
    hidden_size: int = 256
    speed_loss_weight: float = 0.05
    speed_head_input: str = "code"

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.speed_head_input not in SPEED_HEAD_INPUTS:
            raise ValueError(
                f"expected speed_head_input in {SPEED_HEAD_INPUTS}: got "
                f"{self.speed_head_input!r}; to fix, use 'code'"
            )


def _mlp(sizes: tuple[int, ...], sigmoid: bool = False) -> nn.Sequential:
    mods: list[nn.Module] = []
    for i in range(len(sizes) - 1):
        mods.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2:
            mods.append(nn.ReLU(inplace=True))
    if sigmoid:
        mods.append(nn.Sigmoid())
    return nn.Sequential(*mods)


class Controller(nn.Module):
    """Speed input, speed prediction and command-conditional control branches."""

    def __init__(self, num_branch: int, c_dim: int, hidden: int) -> None:
        super().__init__()
        self.vel_in = _mlp((1, hidden, c_dim))
        self.vel_out = _mlp((c_dim, hidden, hidden, 1))
        self.branches = nn.ModuleList(
            [_mlp((c_dim, hidden, hidden, 3), sigmoid=True) for _ in range(num_branch)]
        )

    def forward(
        self, c: torch.Tensor, speed: torch.Tensor, command: torch.Tensor, code: bool
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Controls in 0..1 (B, 3) and predicted speed (B, 1)."""
        encoding = c + self.vel_in(speed)
        # Every branch runs (as TF21) and the active one is selected by a one-hot.
        all_ctrl = torch.stack([b(encoding) for b in self.branches], dim=1)  # (B,N,3)
        onehot = F.one_hot(command.long(), len(self.branches)).to(all_ctrl.dtype)
        control = (all_ctrl * onehot.unsqueeze(-1)).sum(dim=1)
        speed_pred = self.vel_out(encoding if code else c)
        return control, speed_pred


class CILRS(nn.Module):
    """CILRS: ResNet-18 + speed input + 6 command branches -> [steer, throttle, brake].

    Args:
        config: CILRSConfig.
    """

    name = "cilrs"
    TASKS: tuple[str, ...] = ("controls", "speed")
    INPUTS: tuple[str, ...] = ("rgb", "speed", "command")

    def __init__(self, config: CILRSConfig | None = None) -> None:
        super().__init__()
        self.config = config or CILRSConfig()
        cfg = self.config
        net = resnet18(num_classes=None, weights=cfg.image_weights)
        self.encoder = ImageCNN(net, cfg.rgb_norm)
        self.controller = Controller(cfg.num_branch, 512, cfg.hidden_size)

    def forward(
        self, batch: dict[str, torch.Tensor], with_losses: bool = False
    ) -> dict[str, Any]:
        """Predict controls and speed.

        Args:
            batch: "rgb" (B,3,H,W) 0..255, "speed" (B,1) m/s, "command" (B,) int64 0..5.
            with_losses: also return "losses" (needs steer/throttle/brake/speed).

        Returns:
            {"controls": (B,3) [steer in [-1,1], throttle in [0,max_throttle],
            brake in [0,1]], "speed": (B,1) m/s} (+ "losses").
        """
        check_batch(batch, self.INPUTS, self.name)
        command = batch["command"].reshape(-1)
        if command.numel() and (
            command.min() < 0 or command.max() >= self.config.num_branch
        ):
            raise ValueError(
                f"expected command in 0..{self.config.num_branch - 1}: got "
                f"{command.min().item()}..{command.max().item()}; to fix, pass "
                "RoadOption - 1 (VOID -> 3)"
            )
        c = self.encoder(batch["rgb"])
        speed = batch["speed"].reshape(-1, 1).to(c.dtype)
        ctrl, speed_pred = self.controller(
            c, speed, command, self.config.speed_head_input == "code"
        )
        controls = torch.stack(
            [
                ctrl[:, 0] * 2.0 - 1.0,
                ctrl[:, 1] * self.config.max_throttle,
                ctrl[:, 2],
            ],
            dim=1,
        )
        out: dict[str, Any] = {"controls": controls, "speed": speed_pred}
        if with_losses:
            out["losses"] = self.losses(out, batch)
        return out

    def losses(
        self, outputs: dict[str, Any], batch: dict[str, torch.Tensor]
    ) -> dict[str, torch.Tensor]:
        """TF21 losses.

        Returns:
            {"controls": L1(steer) + L1(throttle) + L1(brake) (each a batch mean),
            "speed": speed_loss_weight * L1(speed) [m/s]}.
        """
        check_batch(batch, ("steer", "throttle", "brake", "speed"), self.name)
        pred = outputs["controls"]
        gt = torch.stack(
            [
                batch[k].reshape(-1).to(pred.dtype)
                for k in ("steer", "throttle", "brake")
            ],
            dim=1,
        )
        controls = F.l1_loss(pred, gt, reduction="none").mean(dim=0).sum()
        speed = F.l1_loss(
            outputs["speed"].reshape(-1), batch["speed"].reshape(-1).to(pred.dtype)
        )
        return {"controls": controls, "speed": self.config.speed_loss_weight * speed}

    def mgn_shared_params(self) -> dict[str, nn.Parameter]:
        """MGN is x13/s13 only: CILRS returns {}."""
        return {}
