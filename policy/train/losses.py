"""Generic losses of the paper (its code's ``x13/train.py``): BCE + Dice and L1 helpers.

Models may define their own ``losses``; these are the shared building blocks.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import torch
import torch.nn.functional as F

N_CLASSES = 23


def bce_dice(
    pred: torch.Tensor, target: torch.Tensor, smooth: float = 1e-7
) -> torch.Tensor:
    """BCE (mean) + Dice loss over all elements flattened (E2E ``BCEDice``).

    ``dice = 1 - (2 sum(p t) + smooth) / (sum p + sum t + smooth)``.

    Args:
        pred: probabilities in [0, 1], any shape, e.g. (B, 23, H, W).
        target: same shape, values in [0, 1] (one-hot).
        smooth: Dice smoothing.

    Returns:
        A scalar tensor.
    """
    if pred.shape != target.shape:
        raise ValueError(
            f"bce_dice: expected pred and target of one shape: got {tuple(pred.shape)}"
            f" and {tuple(target.shape)}; to fix, one-hot the labels (seg_one_hot)"
        )
    p, t = pred.reshape(-1), target.reshape(-1).to(pred.dtype)
    bce = F.binary_cross_entropy(p, t, reduction="mean")
    inter = (p * t).sum()
    dice = 1.0 - (2.0 * inter + smooth) / (p.sum() + t.sum() + smooth)
    return bce + dice


def seg_one_hot(seg: torch.Tensor, n_classes: int = N_CLASSES) -> torch.Tensor:
    """One-hot of class ids; ignored pixels (< 0 or >= n_classes) are all zero.

    Args:
        seg: (B, H, W) int64 class ids, -1 = ignore.
        n_classes: number of classes (23).

    Returns:
        (B, n_classes, H, W) float32.
    """
    valid = (seg >= 0) & (seg < n_classes)
    ids = torch.where(valid, seg, torch.zeros_like(seg))
    oh = F.one_hot(ids.long(), n_classes).permute(0, 3, 1, 2).to(torch.float32)
    return oh * valid.unsqueeze(1).to(torch.float32)


def l1(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean absolute error; ``target`` is reshaped to ``pred``'s shape.

    Args:
        pred: any shape, e.g. (B,) or (B, 3, 2).
        target: same number of elements.

    Returns:
        A scalar tensor.
    """
    return F.l1_loss(pred, target.reshape(pred.shape).to(pred.dtype))


def weighted_total(
    losses: Mapping[str, torch.Tensor],
    weights: torch.Tensor | Sequence[float],
    tasks: Sequence[str],
) -> torch.Tensor:
    """``sum_i w_i L_i`` over ``tasks`` (in that order).

    Args:
        losses: task -> scalar loss.
        weights: (T,) weights in task order.
        tasks: the task names.

    Returns:
        A scalar tensor.
    """
    stacked = torch.stack([losses[t] for t in tasks])
    w = torch.as_tensor(weights, dtype=stacked.dtype, device=stacked.device)
    return (w * stacked).sum()


def unweighted_total(
    losses: Mapping[str, torch.Tensor], tasks: Sequence[str]
) -> torch.Tensor:
    """``sum_i L_i`` (the paper's validation total)."""
    return torch.stack([losses[t] for t in tasks]).sum()
