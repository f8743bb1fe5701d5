"""The paper's task-specific comparators, trained on the policies' data.

A DeepLabV3+ segmenter and an EfficientNet-B7 traffic-light / stop-sign
classifier.

Both follow the policy contract far enough for ``policy.evaluate.evaluate_run``
(``name``, ``config``, ``INPUTS``, ``forward(batch)``): ``forward`` returns
``"seg"`` (B, 23, S, S) probabilities or ``"tls"`` (B, 2) [red_light,
stop_sign] probabilities, so the task-wise table scores them with the policies'
own metrics (segmentation IoU, TL / SS accuracy). Random initialisation: no
weights are ever downloaded.

* ``DeepLabV3Plus``: ResNet-34 encoder (``policy.models.resnet``) with layer4
  dilated (output stride 16, as DeepLabV3+'s), ASPP (1x1 and 3x3 at rates 6, 12,
  18, image pooling; 256 channels), the decoder's 48-channel projection of the
  stride-4 features, two 3x3 convolutions, bilinear upsampling to the input.
* ``TLSClassifier``: ``efficientnet_pytorch``'s EfficientNet-B7 with a 2-way
  head (sigmoid), the paper's TL/SS comparator.

``train_comparator`` trains either with AdamW on the task's loss (BCE + Dice for
the segmentation as x13's, BCE for the flags) and writes ``model.pth`` (weights
and config) in its folder.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import torch
import torch.nn.functional as F
from torch import nn

from policy.models.blocks import RGBNormalize, bce_dice_loss, one_hot_ignore
from policy.models.resnet import resnet34

COMPARATORS = ("deeplabv3plus", "efficientnet_b7")


@dataclass(frozen=True)
class ComparatorConfig:
    """A comparator's settings (JSON-able).

    Attributes:
        image_size: input side [px] (the policies' crop resized).
        n_classes: segmentation classes (CARLA's 23).
    """

    image_size: int = 256
    n_classes: int = 23


def _conv(cin: int, cout: int, k: int = 3, d: int = 1) -> nn.Sequential:
    pad = d * (k // 2)
    return nn.Sequential(
        nn.Conv2d(cin, cout, k, padding=pad, dilation=d, bias=False),
        nn.BatchNorm2d(cout),
        nn.ReLU(inplace=True),
    )


class _ASPP(nn.Module):
    def __init__(self, cin: int, cout: int = 256, rates=(6, 12, 18)) -> None:
        super().__init__()
        self.branches = nn.ModuleList(
            [_conv(cin, cout, 1), *(_conv(cin, cout, 3, r) for r in rates)]
        )
        self.pool = nn.Sequential(
            nn.AdaptiveAvgPool2d(1), nn.Conv2d(cin, cout, 1, bias=False), nn.ReLU()
        )
        self.project = _conv(cout * (len(rates) + 2), cout, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        size = x.shape[-2:]
        pooled = F.interpolate(self.pool(x), size=size, mode="bilinear")
        return self.project(torch.cat([b(x) for b in self.branches] + [pooled], 1))


class DeepLabV3Plus(nn.Module):
    """DeepLabV3+ on a dilated ResNet-34 (module docstring).

    Args:
        config: a ``ComparatorConfig``.
    """

    name = "deeplabv3plus"
    TASKS = ("seg",)
    INPUTS = ("rgb",)

    def __init__(self, config: ComparatorConfig | None = None) -> None:
        super().__init__()
        self.config = config or ComparatorConfig()
        self.norm = RGBNormalize("imagenet")
        enc = resnet34()
        # output stride 16: layer4 at stride 1, its 3x3 convolutions dilated by 2
        first = enc.layer4[0]
        first.conv1.stride = (1, 1)
        if first.downsample is not None:
            first.downsample[0].stride = (1, 1)
        for m in enc.layer4.modules():
            if isinstance(m, nn.Conv2d) and m.kernel_size == (3, 3):
                m.dilation, m.padding = (2, 2), (2, 2)
        self.enc = enc
        self.aspp = _ASPP(512)
        self.low = _conv(64, 48, 1)
        self.decoder = nn.Sequential(_conv(256 + 48, 256), _conv(256, 256))
        self.head = nn.Conv2d(256, self.config.n_classes, 1)

    def forward(self, batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """``batch["rgb"]`` (B, 3, S, S) 0..255 -> ``"seg"`` (B, 23, S, S) probs."""
        x = self.norm(batch["rgb"].float())
        e = self.enc
        x = e.maxpool(e.relu(e.bn1(e.conv1(x))))
        low = e.layer1(x)  # stride 4
        x = e.layer4(e.layer3(e.layer2(low)))  # stride 16
        x = F.interpolate(self.aspp(x), size=low.shape[-2:], mode="bilinear")
        x = self.decoder(torch.cat([x, self.low(low)], 1))
        x = F.interpolate(self.head(x), size=batch["rgb"].shape[-2:], mode="bilinear")
        return {"seg": torch.sigmoid(x)}

    def losses(self, out: dict, batch: dict) -> dict[str, torch.Tensor]:
        """BCE + Dice against the one-hot labels (x13's segmentation loss)."""
        target = one_hot_ignore(batch["seg"], self.config.n_classes)
        return {"seg": bce_dice_loss(out["seg"], target.to(out["seg"].dtype))}


class TLSClassifier(nn.Module):
    """EfficientNet-B7 with a 2-way sigmoid head: [red_light, stop_sign].

    Args:
        config: a ``ComparatorConfig``.
    """

    name = "efficientnet_b7"
    TASKS = ("tls",)
    INPUTS = ("rgb",)

    def __init__(self, config: ComparatorConfig | None = None) -> None:
        super().__init__()
        from efficientnet_pytorch import EfficientNet

        self.config = config or ComparatorConfig()
        self.norm = RGBNormalize("imagenet")
        # torchvision's BatchNorm momentum (0.1) rather than efficientnet_pytorch's
        # TF default (0.01), as the in-repo encoders
        self.net = EfficientNet.from_name(
            "efficientnet-b7", num_classes=2, batch_norm_momentum=0.9
        )

    def forward(self, batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """``batch["rgb"]`` (B, 3, S, S) 0..255 -> ``"tls"`` (B, 2) probabilities."""
        return {"tls": torch.sigmoid(self.net(self.norm(batch["rgb"].float())))}

    def losses(self, out: dict, batch: dict) -> dict[str, torch.Tensor]:
        """BCE of both flags."""
        y = torch.stack(
            [
                batch["red_light"].float().reshape(-1),
                batch["stop_sign"].float().reshape(-1),
            ],
            1,
        )
        return {"tls": F.binary_cross_entropy(out["tls"].clamp(1e-6, 1 - 1e-6), y)}


def build_comparator(name: str, image_size: int = 256) -> nn.Module:
    """A comparator by name ("deeplabv3plus" or "efficientnet_b7"), random weights."""
    cfg = ComparatorConfig(image_size=int(image_size))
    if name == "deeplabv3plus":
        return DeepLabV3Plus(cfg)
    if name == "efficientnet_b7":
        return TLSClassifier(cfg)
    raise ValueError(
        f"comparator: expected one of {list(COMPARATORS)}: got {name!r}; to fix, "
        "pass deeplabv3plus or efficientnet_b7"
    )


def save_comparator(path: str | Path, model: nn.Module) -> Path:
    """Write ``{"name", "config", "state_dict"}`` (weights only) to ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    blob = {"name": model.name, "config": asdict(model.config),
            "state_dict": model.state_dict()}  # fmt: skip
    torch.save(blob, tmp)
    tmp.replace(path)
    return path


def load_comparator(path: str | Path) -> nn.Module:
    """The comparator saved at ``path`` (eval mode)."""
    blob = torch.load(path, map_location="cpu", weights_only=False)
    model = build_comparator(blob["name"], blob["config"]["image_size"])
    model.load_state_dict(blob["state_dict"])
    return model.eval()


def train_comparator(
    model: nn.Module,
    train_set,
    out_dir: str | Path,
    *,
    epochs: int = 1,
    batch_size: int = 8,
    lr: float = 1e-4,
    max_batches: int | None = None,
    seed: int = 0,
) -> dict[str, Any]:
    """Train a comparator with AdamW on its loss; write ``out_dir/model.pth``.

    Args:
        model: a comparator.
        train_set: a ``DrivingDataset`` (items with "rgb", "seg", the flags).
        out_dir: folder for ``model.pth`` and ``train_log.json``.
        epochs: passes over the training set.
        batch_size: samples per step.
        lr: AdamW learning rate (weight decay 1e-3 as the policies').
        max_batches: cap on steps per epoch (None: all).
        seed: torch seed of the initialisation-independent shuffle.

    Returns:
        {"checkpoint", "epochs", "steps", "loss" (per epoch, sample mean),
        "samples_per_s"}.
    """
    from torch.utils.data import DataLoader

    out = Path(out_dir)
    gen = torch.Generator().manual_seed(seed)
    loader = DataLoader(train_set, batch_size=batch_size, shuffle=True, generator=gen)
    opt = torch.optim.AdamW(model.parameters(), lr=lr, weight_decay=1e-3)
    task = model.TASKS[0]
    losses, steps, n, t0 = [], 0, 0, time.perf_counter()
    model.train()
    for _ in range(int(epochs)):
        tot, cnt = 0.0, 0
        for i, batch in enumerate(loader):
            if max_batches is not None and i >= max_batches:
                break
            loss = model.losses(model(batch), batch)[task]
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            b = int(batch["rgb"].shape[0])
            tot, cnt, steps, n = tot + loss.item() * b, cnt + b, steps + 1, n + b
        losses.append(tot / max(cnt, 1))
    model.eval()
    ckpt = save_comparator(out / "model.pth", model)
    sps = n / max(time.perf_counter() - t0, 1e-9)
    res = {"checkpoint": str(ckpt), "epochs": int(epochs), "steps": steps,
           "loss": losses, "samples_per_s": sps}  # fmt: skip
    (out / "train_log.json").write_text(json.dumps(res, indent=1) + "\n")
    return res
