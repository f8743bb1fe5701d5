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
  ``ReLU(z2)`` to 0/1 (the paper code rounds ``mlp_brake``), i.e. brakes iff
  ``z2 >= 0.5`` iff ``sigmoid(z2 - 0.5) >= 0.5``; ``forward`` is unchanged, so
  checkpoints and agents need nothing new.

TransFuser never regresses brake at all: its agents decide it (a threshold on the
waypoints' desired speed), i.e. brake is a decision, not a quantity; here the MLP
learns that decision directly. ``brake_loss = "l1"`` keeps the paper code's L1.
Validation also reports ``brk_l1`` (the paper's L1 of ``ReLU(z2)``),
``brk_acc`` (accuracy of the rounded brake) and ``brk_std`` (std of ``ReLU(z2)``
over the set: 0 means a collapsed head); they are not part of the total.

The same dead zone kills the other ReLU outputs: steer ``2 ReLU(z0) - 1``,
throttle ``ReLU(z1) max_throttle`` and the traffic-light / stop-sign head
``ReLU(Linear(1536, 2))``. At initialisation ``z`` varies little between frames
(the GRU state is nearly the same for every input), so a unit whose
pre-activation starts below 0 is below 0 on *every* frame: its output is constant
(steer -1 on every frame with the study's seed 0) and its L1 passes no gradient.
With ``TrainConfig.mlp_loss = "preact"`` (the default) training reads those
outputs through ``live(z, t)``: ``ReLU(z)``, except ``z`` itself where ``z < 0``
and the unit's target ``t`` is above 0 (steer: ``(steer + 1) / 2``, throttle:
``throttle / max_throttle``, tls: the 0/1 label). Where the ReLU is active, and
on frames whose target is the dead value 0, that is exactly the paper's L1 (same
value, same gradient); in the dead zone with a positive target the L1 is larger
and its gradient points back to the active side, so a unit can no longer die.
Validation (``model.eval()``) reports the paper's L1 of the real outputs, so val
losses stay comparable with the paper's. ``mlp_loss = "l1"`` keeps the paper
code's losses.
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
MLP_LOSSES = ("preact", "l1")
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


def _tls_linear(model: nn.Module) -> nn.Linear | None:
    """x13 / s13's ``Linear(1536, 2)`` before the tls head's ReLU (None: no such)."""
    tls = getattr(model, "tls_predictor", None)
    if (
        isinstance(tls, nn.Sequential)
        and len(tls) >= 2
        and isinstance(tls[-1], nn.ReLU)
        and isinstance(tls[-2], nn.Linear)
        and tls[-2].out_features == 2
        and {"redl", "stops"} <= set(getattr(model, "TASKS", ()))
    ):
        return tls[-2]
    return None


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
    """``model.losses(model(batch), batch)``, with the head fixes where they apply.

    Args:
        model: a policy model.
        brake_loss: "bce" (module docstring) or "l1" (the paper code's).
        pos_weight: BCE weight of braking frames.
        mlp_loss: "preact" (steer, throttle and tls L1 on the pre-activations
            while the model trains; module docstring) or "l1" (the paper code's).

    Attributes:
        active: the BCE brake loss is in use (x13 / s13 with ``brake_loss="bce"``).
        preact: the pre-activation L1 is in use (x13 / s13 with
            ``mlp_loss="preact"``).
    """

    def __init__(
        self,
        model: nn.Module,
        brake_loss: str = "bce",
        pos_weight=1.0,
        mlp_loss: str = "preact",
    ):
        if brake_loss not in BRAKE_LOSSES:
            raise ValueError(
                f"TrainConfig.brake_loss: expected one of {BRAKE_LOSSES}: got "
                f"{brake_loss!r}; to fix, pass bce or l1"
            )
        if mlp_loss not in MLP_LOSSES:
            raise ValueError(
                f"TrainConfig.mlp_loss: expected one of {MLP_LOSSES}: got "
                f"{mlp_loss!r}; to fix, pass preact or l1"
            )
        self.model = model
        self.pos_weight = float(pos_weight)
        self._z: torch.Tensor | None = None
        self._t: torch.Tensor | None = None
        self._handles: list = []
        lin, tls = _brake_linear(model), _tls_linear(model)
        self.measured = lin is not None
        self.active = self.measured and brake_loss == "bce"
        self.preact = self.measured and mlp_loss == "preact"
        if lin is not None:
            self._handles.append(lin.register_forward_hook(self._hook))
        if tls is not None and self.preact:
            self._handles.append(tls.register_forward_hook(self._tls_hook))

    def _hook(self, module, inputs, output) -> None:
        self._z = output

    def _tls_hook(self, module, inputs, output) -> None:
        self._t = output

    def __call__(
        self, batch: Mapping[str, Any]
    ) -> tuple[dict[str, torch.Tensor], torch.Tensor | None]:
        """(task -> scalar loss, brake pre-activation (B,) or None)."""
        self._z = self._t = None
        out = self.model(batch)
        losses = self.model.losses(out, batch)
        z = self._z
        if self.preact and self.model.training and z is not None:
            mt = float(self.model.config.max_throttle)
            steer = batch["steer"].float().reshape(-1)
            throttle = batch["throttle"].float().reshape(-1)
            o0 = _live(z[:, 0], (steer + 1.0) / 2.0)
            losses["str"] = F.l1_loss(2.0 * o0 - 1.0, steer)
            losses["thr"] = F.l1_loss(_live(z[:, 1], throttle / mt) * mt, throttle)
            t = self._t
            if t is not None:
                for i, (task, key) in enumerate(
                    (("redl", "red_light"), ("stops", "stop_sign"))
                ):
                    y = batch[key].float().reshape(-1)
                    losses[task] = F.l1_loss(_live(t[:, i], y), y)
        zb = None if z is None else z[:, 2]
        if self.active and zb is not None:
            target = batch["brake"].float().reshape(zb.shape)
            w = torch.tensor(self.pos_weight, dtype=zb.dtype, device=zb.device)
            losses["brk"] = F.binary_cross_entropy_with_logits(
                zb - 0.5, target, pos_weight=w
            )
        return losses, zb

    def close(self) -> None:
        """Remove the hooks."""
        for h in self._handles:
            h.remove()
        self._handles = []


def _live(z: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """``ReLU(z)``, but ``z`` itself where ``z < 0`` and the target is above 0.

    The paper's ``|ReLU(z) - t|`` everywhere except in the dead zone with a
    target the ReLU cannot reach from there: there the pre-activation's L1 (its
    gradient points back up). A frame whose target is the dead value (0) keeps
    the paper's zero loss for any ``z <= 0``.
    """
    return torch.where((z >= 0) | (target > 0), z, torch.zeros_like(z))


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
