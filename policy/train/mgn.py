"""Modified gradient normalisation (MGN), the paper's adaptive loss weighting.

As in the paper code's ``x13/train.py``. Per epoch:

1. first batch: store ``L_i(0)`` (the losses of that batch; reset every epoch);
2. every batch: the model is trained on ``sum_i w_i L_i``;
3. last batch: ``G_i`` = L2 norm of the gradient of task ``i``'s loss w.r.t. its
   shared parameter (``model.mgn_shared_params()[task]``);
   ``G_avg = mean G_i``; ``r_i = Lhat_i / mean Lhat`` with ``Lhat_i = L_i / L_i(0)``;
   targets ``C_i = (G_avg r_i) ** alpha`` (detached, alpha 1.5);
   ``L_grad = sum_i |G_i - C_i|``; one SGD step on the weights (lr = the model lr);
4. after the epoch: renormalise ``w_i <- w_i T / sum_j w_j`` (T = sum of the initial
   weights = number of tasks, 7 for x13).

Two variants of step 3:

- ``"paper"`` (default): the paper's intent, GradNorm-style. ``G_i`` is the norm of
  the gradient of the **weighted** loss ``w_i L_i``, i.e. ``G_i = w_i ||dL_i/dW||``,
  so ``L_grad`` moves the weights; the weights get only ``dL_grad/dw`` and the model
  only the gradient of the total loss (as GradNorm). Since ``dL_i/dW`` does not
  depend on ``w``, its norm is taken without ``create_graph`` (same gradient, cheaper).
- ``"code"``: the paper code's behaviour. ``G_i`` is from the **unweighted** ``L_i``
  (``create_graph=True``), so ``L_grad`` has no path to ``w``: the weights only get
  ``dTotal/dw_i = L_i`` from the last batch's total-loss backward (``w_i -= lr L_i``,
  then renormalisation: they stay ~1), and ``L_grad.backward`` adds second-order
  terms to the model gradients before the model step.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import torch

MGN_VARIANTS = ("paper", "code")


class MGN:
    """Loss weights and their MGN update.

    Args:
        tasks: loss names in weight order (e.g. x13's 7 TASKS).
        shared: task -> shared parameter for ``G_i``; None (or ``enabled=False``)
            keeps the weights fixed (models without ``mgn_shared_params``).
        init_weights: initial weights (default all 1); their sum is the
            renormalisation target.
        alpha: target exponent (1.5).
        lr: SGD learning rate of the weights (kept equal to the model lr).
        variant: "paper" (default) or "code", see the module docstring.
        enabled: False = fixed weights.

    Example::

        mgn = MGN(model.TASKS, model.mgn_shared_params())
        total = mgn.total(losses)             # every batch
        lgrad = mgn.update(losses, total)     # last batch, instead of total.backward()
        mgn.end_epoch()
    """

    def __init__(
        self,
        tasks: Sequence[str],
        shared: Mapping[str, torch.nn.Parameter] | None = None,
        *,
        init_weights: Sequence[float] | None = None,
        alpha: float = 1.5,
        lr: float = 1e-4,
        variant: str = "paper",
        enabled: bool = True,
    ) -> None:
        if variant not in MGN_VARIANTS:
            raise ValueError(
                f"MGN: expected variant in {MGN_VARIANTS}: got {variant!r}; to fix, "
                "pass mgn_variant='paper' (default) or 'code'"
            )
        self.tasks = tuple(tasks)
        init = [1.0] * len(self.tasks) if init_weights is None else list(init_weights)
        if len(init) != len(self.tasks):
            raise ValueError(
                f"MGN: expected {len(self.tasks)} initial weights: got {len(init)}; "
                "to fix, give one weight per task"
            )
        if enabled and shared is not None:
            missing = [t for t in self.tasks if t not in shared]
            if missing:
                raise ValueError(
                    f"MGN: expected a shared parameter for every task: missing "
                    f"{missing}; to fix, complete the model's mgn_shared_params()"
                )
        self.shared = dict(shared) if shared is not None else {}
        self.enabled = bool(enabled and shared is not None)
        self.alpha = float(alpha)
        self.variant = variant
        self.target_sum = float(sum(init))
        self.weights = torch.tensor(init, dtype=torch.float32, requires_grad=True)
        self.optimizer = torch.optim.SGD([self.weights], lr=lr)
        self.initial: torch.Tensor | None = None
        self.last_lgrad = 0.0

    # -- per batch ---------------------------------------------------------------
    def stack(self, losses: Mapping[str, torch.Tensor]) -> torch.Tensor:
        """The task losses as a (T,) tensor in task order."""
        return torch.stack([losses[t].reshape(()) for t in self.tasks])

    def set_initial(self, losses: Mapping[str, torch.Tensor]) -> None:
        """Store ``L_i(0)`` (call on the first batch of every epoch)."""
        self.initial = self.stack(losses).detach().clone()

    def total(self, losses: Mapping[str, torch.Tensor]) -> torch.Tensor:
        """``sum_i w_i L_i`` with the weights as constants (scalar tensor)."""
        vec = self.stack(losses)
        return (self.weights.detach().to(vec) * vec).sum()

    def update(self, losses: Mapping[str, torch.Tensor], total: torch.Tensor) -> float:
        """Last batch of an epoch: backward of ``total`` plus the weight step.

        Replaces ``total.backward()`` on that batch; the caller then steps the model
        optimiser (whose gradients this filled). Without MGN it is a plain backward.

        Args:
            losses: task -> scalar loss of the batch (graph attached).
            total: ``self.total(losses)``.

        Returns:
            ``L_grad`` (0.0 when MGN is off).
        """
        if not self.enabled:
            total.backward()
            return 0.0
        vec = self.stack(losses)
        if self.initial is None:
            self.initial = vec.detach().clone()
        self.optimizer.zero_grad(set_to_none=True)
        create = self.variant == "code"
        norms = []
        for task, loss in zip(self.tasks, vec, strict=True):
            (g,) = torch.autograd.grad(
                loss,
                self.shared[task],
                retain_graph=True,
                create_graph=create,
                allow_unused=True,
            )
            norms.append(
                loss.new_zeros(()) if g is None else torch.linalg.vector_norm(g)
            )
        norm = torch.stack(norms)
        w = self.weights.to(vec)
        g_i = w * norm.detach() if self.variant == "paper" else norm
        g_avg = g_i.mean()
        lhat = vec / self.initial.to(vec).clamp_min(1e-12)
        rate = lhat / lhat.mean()
        target = ((g_avg * rate) ** self.alpha).detach()
        lgrad = (g_i - target).abs().sum()
        if self.variant == "paper":
            total.backward()
            (gw,) = torch.autograd.grad(lgrad, self.weights)
            self.weights.grad = gw
        else:
            total.backward(retain_graph=True)
            self.weights.grad = vec.detach().to(self.weights).clone()
            lgrad.backward()
        self.optimizer.step()
        self.last_lgrad = float(lgrad.detach())
        return self.last_lgrad

    # -- per epoch ---------------------------------------------------------------
    def end_epoch(self) -> None:
        """Renormalise the weights to sum to the initial sum; forget ``L_i(0)``."""
        if self.enabled:
            with torch.no_grad():
                self.weights.mul_(self.target_sum / self.weights.sum())
        self.initial = None

    def set_lr(self, lr: float) -> None:
        """Keep the weight lr equal to the model lr (after a scheduler step)."""
        for group in self.optimizer.param_groups:
            group["lr"] = float(lr)

    def as_dict(self) -> dict[str, float]:
        """Task -> current weight."""
        return {
            t: float(w) for t, w in zip(self.tasks, self.weights.detach(), strict=True)
        }

    def as_list(self) -> list[float]:
        """The current weights in task order."""
        return [float(w) for w in self.weights.detach()]

    def state_dict(self) -> dict[str, Any]:
        """JSON-able state (weights, variant, alpha, lr, target sum)."""
        return {
            "tasks": list(self.tasks),
            "weights": self.as_list(),
            "variant": self.variant,
            "alpha": self.alpha,
            "lr": float(self.optimizer.param_groups[0]["lr"]),
            "target_sum": self.target_sum,
            "enabled": self.enabled,
        }

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        """Restore ``state_dict()`` output (weights and lr)."""
        if list(state["tasks"]) != list(self.tasks):
            raise ValueError(
                f"MGN: expected tasks {self.tasks}: got {state['tasks']}; to fix, "
                "resume with the model the checkpoint was trained with"
            )
        with torch.no_grad():
            self.weights.copy_(torch.tensor(state["weights"], dtype=torch.float32))
        self.target_sum = float(state["target_sum"])
        self.set_lr(state["lr"])
