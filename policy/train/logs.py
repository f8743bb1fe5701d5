"""Training logs: ``trainval_log.csv`` (the paper code's columns) and TensorBoard.

Columns, for x13 (the paper code's ``x13/train.py``; ``seg`` is written ``ss`` as
there)::

    epoch, best_model, val_loss, val_ss_loss, ..., val_stops_loss, train_loss,
    train_ss_loss, ..., lrate, stop_counter, lgrad_loss, lw_ss, ..., lw_stops,
    elapsed_time, train_samples_per_s

Epoch 0 is the validation pass before training (its train columns are empty).
``lw_*`` are the weights after the epoch's MGN step and renormalisation (the ones
its checkpoint stores); the paper code logs the weights used during the epoch, i.e.
our previous row's. ``train_loss`` is the weighted total, ``val_loss`` the
unweighted one; both are sample-weighted means over the epoch.
Other models get the same columns over their own TASKS. Models with an MLP brake
unit (x13, s13) also get ``val_brk_l1``, ``val_brk_acc`` and ``val_brk_std`` after
the per-task validation columns (``policy.train.brake``: the paper's brake L1, the
rounded brake's accuracy, the std of the brake output over the set).
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from sim.fileio import atomic_write

CSV_NAME = "trainval_log.csv"
_ALIAS = {"seg": "ss"}


def column(task: str) -> str:
    """The CSV name of a task (``seg`` -> ``ss``, as the paper's code)."""
    return _ALIAS.get(task, task)


def csv_columns(tasks: Sequence[str], extra: Sequence[str] = ()) -> list[str]:
    """The CSV header for ``tasks`` (``extra``: validation metrics, no suffix)."""
    names = [column(t) for t in tasks]
    return (
        ["epoch", "best_model", "val_loss"]
        + [f"val_{n}_loss" for n in names]
        + [f"val_{m}" for m in extra]
        + ["train_loss"]
        + [f"train_{n}_loss" for n in names]
        + ["lrate", "stop_counter", "lgrad_loss"]
        + [f"lw_{n}" for n in names]
        + ["elapsed_time", "train_samples_per_s"]
    )


def epoch_row(
    tasks: Sequence[str],
    *,
    epoch: int,
    best: bool,
    val: Mapping[str, float],
    train: Mapping[str, float] | None,
    lr: float,
    stop_counter: int,
    lgrad: float,
    weights: Sequence[float],
    elapsed: float,
    samples_per_s: float | None,
) -> dict[str, Any]:
    """One CSV row (also the ``history`` entry of a checkpoint).

    Args:
        tasks: task names.
        epoch: epoch number (0 = before training).
        best: this epoch set a new best validation total.
        val: "total" and per-task validation losses.
        train: "total" (weighted) and per-task training losses; None for epoch 0.
        lr: model learning rate after the scheduler step.
        stop_counter: epochs left before early stop.
        lgrad: MGN ``L_grad`` of the epoch's last batch.
        weights: loss weights used during the epoch, task order.
        elapsed: wall time of the epoch [s].
        samples_per_s: training throughput [samples/s].

    Returns:
        Column -> value (floats, ints, str; None = empty cell).
    """
    row: dict[str, Any] = {"epoch": int(epoch), "best_model": "BEST" if best else ""}
    row["val_loss"] = float(val["total"])
    for t in tasks:
        row[f"val_{column(t)}_loss"] = float(val[t])
    for k, v in val.items():
        if k != "total" and k not in tasks:
            row[f"val_{k}"] = float(v)
    row["train_loss"] = None if train is None else float(train["total"])
    for t in tasks:
        row[f"train_{column(t)}_loss"] = None if train is None else float(train[t])
    row["lrate"] = float(lr)
    row["stop_counter"] = int(stop_counter)
    row["lgrad_loss"] = float(lgrad)
    for t, w in zip(tasks, weights, strict=True):
        row[f"lw_{column(t)}"] = float(w)
    row["elapsed_time"] = float(elapsed)
    row["train_samples_per_s"] = None if samples_per_s is None else float(samples_per_s)
    return row


def write_csv(
    path: str | Path,
    tasks: Sequence[str],
    rows: Sequence[Mapping],
    extra: Sequence[str] = (),
) -> None:
    """Rewrite the whole CSV atomically from ``rows`` (history so far)."""
    cols = csv_columns(tasks, extra)
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in cols})
    atomic_write(Path(path), buf.getvalue())


def read_csv(path: str | Path) -> list[dict[str, str]]:
    """The CSV rows as dicts of strings."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class TensorBoard:
    """A ``SummaryWriter`` if tensorboard imports, else a no-op.

    Args:
        log_dir: event folder.
        enabled: False = no-op.
    """

    def __init__(self, log_dir: str | Path, enabled: bool = True) -> None:
        self.writer = None
        if enabled:
            try:
                from torch.utils.tensorboard import SummaryWriter
            except ImportError:
                return
            self.writer = SummaryWriter(log_dir=str(log_dir))

    def scalars(self, prefix: str, values: Mapping[str, float], step: int) -> None:
        """``add_scalar(prefix + name, value, step)`` for finite values."""
        if self.writer is None:
            return
        for k, v in values.items():
            if v is not None and math.isfinite(float(v)):
                self.writer.add_scalar(f"{prefix}{k}", float(v), step)

    def close(self) -> None:
        """Flush and close the writer."""
        if self.writer is not None:
            self.writer.close()
