"""Checkpoints of the learned policies: atomic save, rebuild-from-file load.

A checkpoint is a ``torch.save`` dict (only tensors and plain Python values, so it
loads with ``weights_only=True``)::

    {"format": 1, "model": "x13", "config": asdict(model.config),
     "state_dict": ..., "loss_weights": [w_i in model.TASKS order], "tasks": [...],
     "epoch": int, "history": [epoch rows], "optimizer": ..., "scheduler": ...,
     "train_config": asdict(TrainConfig) | None, "extra": {...}}

``load_checkpoint`` rebuilds the model from ``model`` and ``config`` alone, through
the ``policy.models`` registry.

``weights_only=True`` (``best_model.pth``) drops optimizer, scheduler, history and
extra (stored as None / [] / {}): the file is the weights plus the small JSON-able
entries, e.g. x13 at the paper preset 84.9 MB (20,985,934 float32 parameters plus
the BatchNorm buffers), against about 3x that with AdamW's two moments
(``recent_model.pth``, which keeps everything ``--resume`` needs).
"""

from __future__ import annotations

import dataclasses
import io
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import torch

from sim.fileio import atomic_write
from worlds.errors import MjtownError

FORMAT = 1
_FIX = "to fix, pass a best_model.pth / recent_model.pth written by `policy train`"


class CheckpointError(MjtownError, ValueError):
    """A file that is not a loadable policy checkpoint."""


def _plain(value: Any) -> Any:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return dataclasses.asdict(value)
    return value


def save_checkpoint(
    path: str | os.PathLike,
    model: torch.nn.Module,
    *,
    loss_weights: Sequence[float] | Mapping[str, float] | None,
    epoch: int,
    optimizer: torch.optim.Optimizer | None = None,
    scheduler: Any = None,
    history: Sequence[Mapping[str, Any]] | None = None,
    train_config: Any = None,
    extra: Mapping[str, Any] | None = None,
    weights_only: bool = False,
) -> Path:
    """Write a checkpoint atomically (``sim.fileio.atomic_write``: tmp, fsync, replace).

    Args:
        path: destination file (its folder is created).
        model: a ``policy.models`` model (has ``name`` and a dataclass ``config``).
        loss_weights: the task weights, in ``model.TASKS`` order or task -> weight
            (None = all 1).
        epoch: the last finished epoch (0 = before training).
        optimizer: model optimiser whose state is stored (for ``--resume``).
        scheduler: LR scheduler whose state is stored.
        history: the per-epoch log rows so far.
        train_config: the ``TrainConfig`` (stored as a dict).
        extra: more JSON-able values (e.g. MGN state, RNG states, best val).
        weights_only: leave out optimizer, scheduler, history and extra.

    Returns:
        The path written.
    """
    path = Path(path)
    tasks = list(getattr(model, "TASKS", ()))
    if loss_weights is None:
        weights = [1.0] * len(tasks)
    elif isinstance(loss_weights, Mapping):
        weights = [float(loss_weights[t]) for t in tasks]
    else:
        weights = [float(w) for w in loss_weights]
    if weights_only:
        optimizer = scheduler = None
        history, extra = None, None
    blob = {
        "format": FORMAT,
        "model": str(model.name),
        "config": _plain(model.config),
        "state_dict": model.state_dict(),
        "loss_weights": weights,
        "tasks": tasks,
        "epoch": int(epoch),
        "history": [dict(r) for r in (history or [])],
        "optimizer": optimizer.state_dict() if optimizer is not None else None,
        "scheduler": scheduler.state_dict() if scheduler is not None else None,
        "train_config": _plain(train_config),
        "extra": dict(extra or {}),
    }
    buf = io.BytesIO()
    torch.save(blob, buf)
    return atomic_write(path, buf.getvalue())


def read_checkpoint(path: str | os.PathLike, map_location: Any = "cpu") -> dict:
    """The raw checkpoint dict, validated (format, model, config, state_dict).

    Raises:
        CheckpointError: missing file, not a torch file, or not our format; the
            message is one line naming the file and the fix.
    """
    p = Path(path)
    if not p.is_file():
        raise CheckpointError(
            f"checkpoint {p}: expected a file: it does not exist; {_FIX}"
        )
    try:
        blob = torch.load(p, map_location=map_location, weights_only=True)
    except Exception as err:  # noqa: BLE001 - any unreadable file is the same error
        kind = type(err).__name__
        raise CheckpointError(
            f"checkpoint {p}: expected a torch checkpoint: got an unreadable file "
            f"({kind}); {_FIX}"
        ) from None
    if not isinstance(blob, dict) or blob.get("format") != FORMAT:
        got = blob.get("format") if isinstance(blob, dict) else type(blob).__name__
        raise CheckpointError(
            f"checkpoint {p}: expected a policy checkpoint of format {FORMAT}: got "
            f"{got!r} (a bare state_dict?); {_FIX}"
        )
    missing = [k for k in ("model", "config", "state_dict") if k not in blob]
    if missing:
        raise CheckpointError(
            f"checkpoint {p}: expected keys {missing}: missing; {_FIX}"
        )
    return blob


def model_classes(name: str) -> tuple[type, type]:
    """(ModelClass, ConfigClass) of a registered model name (``policy.models``)."""
    from policy.models import model_classes as registry

    return registry(name)


def load_checkpoint(
    path: str | os.PathLike, map_location: Any = "cpu"
) -> tuple[torch.nn.Module, dict[str, Any]]:
    """Rebuild the model of a checkpoint and load its weights.

    Args:
        path: a file written by ``save_checkpoint``.
        map_location: torch device for the tensors.

    Returns:
        (model on ``map_location``, in eval mode; meta = every checkpoint entry
        except ``state_dict``: model, config, loss_weights, tasks, epoch, history,
        optimizer, scheduler, train_config, extra).

    Raises:
        CheckpointError: the file is not a loadable checkpoint.
    """
    blob = read_checkpoint(path, map_location)
    name = blob["model"]
    try:
        model_cls, config_cls = model_classes(name)
        model = model_cls(config_cls(**blob["config"]))
        model.load_state_dict(blob["state_dict"])
    except (KeyError, TypeError, ValueError, RuntimeError) as err:
        first = str(err).strip().splitlines()[0] if str(err).strip() else ""
        raise CheckpointError(
            f"checkpoint {path}: expected a {name!r} model matching this code: got "
            f"{type(err).__name__}: {first[:200]}; to fix, retrain with `policy "
            "train` or use the code version that wrote it"
        ) from None
    model.to(map_location)
    model.eval()
    meta = {k: v for k, v in blob.items() if k != "state_dict"}
    return model, meta
