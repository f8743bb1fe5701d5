"""Training the MLP brake head of x13 / s13 so that it learns to brake.

The paper's code ends the MLP agent in ``Linear(136, 3) -> ReLU`` and trains the
brake output ``o2 = ReLU(z2)`` with L1 against the expert's brake, which is 0 or 1.
Two things make that head collapse to a constant 0 (brake L1 then stays at the
share of braking frames): the L1 optimum of an uninformed output is the median
label, 0 whenever fewer than half of the frames brake, and once ``z2 <= 0`` on
every frame the ReLU passes no gradient, so the head never recovers.

What mjtown does instead (``TrainConfig.brake_loss = "bce"``, the default), with
the architecture and parameter count untouched:

* brake is learned as the binary decision it is: the logit is the brake unit's
  pre-activation ``z2 - 0.5`` (read with a forward hook on the ``Linear`` before
  the ReLU, so the dead zone passes gradients), the loss is
  ``BCEWithLogits(z2 - 0.5, brake, pos_weight)``;
* ``pos_weight`` balances the classes: ``n_no_brake / n_brake`` of the training
  set (clamped to [0.1, 10]), or ``TrainConfig.brake_pos_weight``;
* the 0.5 shift makes the classifier's boundary the agent's: the agent rounds
  ``ReLU(z2)`` to 0/1 (REFERENCE: mlp_brake rounded), i.e. brakes iff
  ``z2 >= 0.5`` iff ``sigmoid(z2 - 0.5) >= 0.5``; ``forward`` is unchanged, so
  checkpoints and agents need nothing new.

TransFuser never regresses brake at all: its agents decide it (a threshold on the
waypoints' desired speed), i.e. brake is a decision, not a quantity; here the MLP
learns that decision directly. ``brake_loss = "l1"`` keeps the paper code's L1.
Validation also reports ``brk_l1`` (the paper's L1 of ``ReLU(z2)``),
``brk_acc`` (accuracy of the rounded brake) and ``brk_std`` (std of ``ReLU(z2)``
over the set: 0 means a collapsed head); they are not part of the total.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn
from torch.utils.data import Dataset, Subset

BRAKE_LOSSES = ("bce", "l1")
EXTRA_METRICS = ("brk_l1", "brk_acc", "brk_std")


def brake_labels(dataset: Dataset) -> np.ndarray | None:
    """(N,) expert brake of a dataset; None when it cannot tell.

    Args:
        dataset: a ``DrivingDataset``, a ``Subset`` of one, or a sequence of dicts
            with "brake".
    """
    if isinstance(dataset, Subset):
        inner = brake_labels(dataset.dataset)
        return None if inner is None else inner[np.asarray(dataset.indices)]
    get = getattr(dataset, "brake_labels", None)
    if callable(get):
        return np.asarray(get(), dtype=np.float32)
    if isinstance(dataset, Sequence) and dataset and isinstance(dataset[0], Mapping):
        if all("brake" in d for d in dataset):
            return np.array([float(d["brake"]) for d in dataset], dtype=np.float32)
    return None


def balanced_pos_weight(labels: np.ndarray | None) -> float:
    """``n_neg / n_pos`` of 0/1 brake labels, clamped to [0.1, 10] (1 if unknown)."""
    if labels is None or len(labels) == 0:
        return 1.0
    pos = float((np.asarray(labels) >= 0.5).sum())
    neg = float(len(labels)) - pos
    if pos == 0 or neg == 0:
        return 1.0
    return float(np.clip(neg / pos, 0.1, 10.0))


def _brake_linear(model: nn.Module) -> nn.Linear | None:
    ctrl = getattr(model, "controller", None)
    if (
        isinstance(ctrl, nn.Sequential)
        and len(ctrl) >= 2
        and isinstance(ctrl[-1], nn.ReLU)
        and isinstance(ctrl[-2], nn.Linear)
        and ctrl[-2].out_features == 3
        and "brk" in tuple(getattr(model, "TASKS", ()))
    ):
        return ctrl[-2]
    return None


class LossFn:
    """``model.losses(model(batch), batch)``, with the brake fix where it applies.

    Args:
        model: a policy model.
        brake_loss: "bce" (module docstring) or "l1" (the paper code's).
        pos_weight: BCE weight of braking frames.

    Attributes:
        active: the BCE brake loss is in use (x13 / s13 with ``brake_loss="bce"``).
    """

    def __init__(self, model: nn.Module, brake_loss: str = "bce", pos_weight=1.0):
        if brake_loss not in BRAKE_LOSSES:
            raise ValueError(
                f"TrainConfig.brake_loss: expected one of {BRAKE_LOSSES}: got "
                f"{brake_loss!r}; to fix, pass bce or l1"
            )
        self.model = model
        self.pos_weight = float(pos_weight)
        self._z: torch.Tensor | None = None
        self._handle = None
        lin = _brake_linear(model)
        self.measured = lin is not None
        self.active = self.measured and brake_loss == "bce"
        if lin is not None:
            self._handle = lin.register_forward_hook(self._hook)

    def _hook(self, module, inputs, output) -> None:
        self._z = output[:, 2]

    def __call__(
        self, batch: Mapping[str, Any]
    ) -> tuple[dict[str, torch.Tensor], torch.Tensor | None]:
        """(task -> scalar loss, brake pre-activation (B,) or None)."""
        self._z = None
        out = self.model(batch)
        losses = self.model.losses(out, batch)
        z = self._z
        if self.active and z is not None:
            target = batch["brake"].float().reshape(z.shape)
            w = torch.tensor(self.pos_weight, dtype=z.dtype, device=z.device)
            losses["brk"] = F.binary_cross_entropy_with_logits(
                z - 0.5, target, pos_weight=w
            )
        return losses, z

    def close(self) -> None:
        """Remove the hook."""
        if self._handle is not None:
            self._handle.remove()
            self._handle = None


class BrakeStats:
    """Accumulates the brake metrics of a validation pass (``EXTRA_METRICS``)."""

    def __init__(self) -> None:
        self.out: list[np.ndarray] = []
        self.gt: list[np.ndarray] = []

    def add(self, z: torch.Tensor | None, batch: Mapping[str, Any]) -> None:
        """Add a batch: ``z`` the brake pre-activation (B,)."""
        if z is None or "brake" not in batch:
            return
        self.out.append(torch.relu(z.detach()).cpu().numpy().astype(np.float64))
        self.gt.append(batch["brake"].detach().cpu().numpy().reshape(-1))

    def result(self) -> dict[str, float]:
        """brk_l1, brk_acc, brk_std over everything added ({} if nothing)."""
        if not self.out:
            return {}
        o, g = np.concatenate(self.out), np.concatenate(self.gt)
        return {
            "brk_l1": float(np.abs(o - g).mean()),
            "brk_acc": float(((o >= 0.5) == (g >= 0.5)).mean()),
            "brk_std": float(o.std()),
        }
