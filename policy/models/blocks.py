"""Building blocks shared by the x13/s13 models (and usable by the baselines).

- `ConvBNRelu`, `ConvBlock`: the paper code's U-Net decoder blocks
  (``x13/model.py``), Kaiming-normal (relu) initialised like there.
- `RGBNormalize`: ImageNet normalisation of a 0..255 RGB tensor inside the model.
- `one_hot_ignore`, `bce_dice_loss`: the segmentation target and loss (BCE +
  Dice over all pixels and classes).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
RGB_NORMS = ("imagenet", "code")


def kaiming_init(module: nn.Module) -> None:
    """Kaiming-normal (fan_in, relu) init of Conv2d and Linear weights (biases kept).

    Use with `nn.Module.apply`, as the paper code does for its decoder and SDC encoder.

    Args:
        module: any module; only `nn.Conv2d` and `nn.Linear` are touched.
    """
    if isinstance(module, (nn.Conv2d, nn.Linear)):
        nn.init.kaiming_normal_(module.weight, nonlinearity="relu")


class ConvBNRelu(nn.Module):
    """Conv2d(k3, s1, p1, with bias) -> BatchNorm2d -> ReLU.

    Args:
        c_in: input channels.
        c_out: output channels.
    """

    def __init__(self, c_in: int, c_out: int) -> None:
        super().__init__()
        self.conv = nn.Conv2d(c_in, c_out, kernel_size=3, stride=1, padding=1)
        self.bn = nn.BatchNorm2d(c_out)
        self.relu = nn.ReLU()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, c_in, H, W) -> (B, c_out, H, W)."""
        return self.relu(self.bn(self.conv(x)))


class ConvBlock(nn.Module):
    """Two ConvBNRelu (c_in->c_out->c_out), or the final head when `final=True`.

    The final variant is ConvBNRelu(c_in, c_in) -> Conv2d(k1, c_in->c_out) -> Sigmoid
    (per-class probabilities). Both are Kaiming-initialised.

    Args:
        c_in: input channels.
        c_out: output channels (classes for the final block).
        final: build the sigmoid head instead of the second ConvBNRelu.
    """

    def __init__(self, c_in: int, c_out: int, final: bool = False) -> None:
        super().__init__()
        if final:
            self.conv_block0 = ConvBNRelu(c_in, c_in)
            self.conv_block1 = nn.Sequential(
                nn.Conv2d(c_in, c_out, kernel_size=1), nn.Sigmoid()
            )
        else:
            self.conv_block0 = ConvBNRelu(c_in, c_out)
            self.conv_block1 = ConvBNRelu(c_out, c_out)
        self.apply(kaiming_init)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, c_in, H, W) -> (B, c_out, H, W)."""
        return self.conv_block1(self.conv_block0(x))


class RGBNormalize(nn.Module):
    """ImageNet normalisation of a (B, 3, H, W) float RGB tensor in 0..255.

    Args:
        mode: "imagenet" (x / 255, then (x - mean) / std: what the pretrained weights
            expect) or "code" (the paper code's quirk: (x - mean) / std applied to the
            0..255 values, no /255).
    """

    def __init__(self, mode: str = "imagenet") -> None:
        super().__init__()
        if mode not in RGB_NORMS:
            raise ValueError(
                f"expected rgb_norm in {list(RGB_NORMS)}: got {mode!r}; to fix, "
                "use 'imagenet' (x/255 then mean/std) or 'code' (mean/std on 0..255)"
            )
        self.mode = mode
        scale = 255.0 if mode == "imagenet" else 1.0
        mean = torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1) * scale
        std = torch.tensor(IMAGENET_STD).view(1, 3, 1, 1) * scale
        self.register_buffer("mean", mean, persistent=False)
        self.register_buffer("std", std, persistent=False)

    def forward(self, rgb: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) 0..255 -> normalised (B, 3, H, W)."""
        return (rgb - self.mean) / self.std


def one_hot_ignore(seg: torch.Tensor, n_classes: int) -> torch.Tensor:
    """One-hot of class ids with ignored pixels (< 0 or >= n_classes) all zero.

    Args:
        seg: (B, H, W) int class ids; -1 marks ignored pixels.
        n_classes: number of classes C.

    Returns:
        (B, C, H, W) float32 in {0, 1}.
    """
    valid = (seg >= 0) & (seg < n_classes)
    ids = torch.where(valid, seg, torch.zeros_like(seg)).long()
    hot = F.one_hot(ids, n_classes).permute(0, 3, 1, 2).float()
    return hot * valid.unsqueeze(1).float()


def bce_dice_loss(
    probs: torch.Tensor, target: torch.Tensor, eps: float = 1e-7
) -> torch.Tensor:
    """BCE (mean) + Dice loss over all pixels and classes flattened (paper eq. BCEDice).

    dice = 1 - (2 sum(p t) + eps) / (sum p + sum t + eps).

    Args:
        probs: (B, C, H, W) sigmoid probabilities.
        target: (B, C, H, W) one-hot target in {0, 1} (same shape).
        eps: Dice smoothing term.

    Returns:
        scalar loss (0 for a perfect 0/1 prediction).
    """
    if probs.shape != target.shape:
        raise ValueError(
            f"expected seg target of shape {tuple(probs.shape)}: got "
            f"{tuple(target.shape)}; to fix, one-hot the (B,H,W) ids with "
            "one_hot_ignore at the model's image_size"
        )
    bce = F.binary_cross_entropy(probs, target)
    inter = (probs * target).sum()
    dice = 1.0 - (2.0 * inter + eps) / (probs.sum() + target.sum() + eps)
    return bce + dice
