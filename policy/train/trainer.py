"""The training loop of the paper (its code's ``x13/train.py``), for any policy model.

A model follows the policy contract: ``TASKS``, ``forward(batch)``,
``losses(outputs, batch)`` -> task -> scalar, and optionally
``mgn_shared_params()`` (without it, or with ``mgn=False``, the weights stay fixed).

Per run: validation pass before training (epoch 0); then per epoch: train with
``sum_i w_i L_i`` (AdamW), MGN on the last batch, renormalise the weights, validate
(unweighted total), ReduceLROnPlateau on it, save ``recent_model.pth`` (everything
``resume`` needs) and (new lowest val total) ``best_model.pth`` (weights, config and
loss weights only), append a ``trainval_log.csv`` row; stop after
``early_stop`` epochs without improvement or at ``epochs``.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Iterator, Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import torch
from torch.utils.data import DataLoader, Dataset

from policy.train.brake import (
    EXTRA_METRICS,
    BrakeStats,
    LossFn,
    balanced_pos_weight,
    brake_labels,
)
from policy.train.checkpoint import read_checkpoint, save_checkpoint
from policy.train.config import TrainConfig
from policy.train.logs import CSV_NAME, TensorBoard, epoch_row, write_csv
from policy.train.mgn import MGN

BEST, RECENT = "best_model.pth", "recent_model.pth"


@dataclass
class TrainResult:
    """What ``train`` did.

    Attributes:
        out_dir: the run folder (checkpoints, CSV, TensorBoard events).
        epoch: the last finished epoch.
        best_epoch: epoch of ``best_model.pth`` (0 if none was saved).
        best_val: its validation total.
        stopped_early: early stopping ended the run.
        history: the CSV rows (epoch 0 first).
    """

    out_dir: Path
    epoch: int
    best_epoch: int
    best_val: float
    stopped_early: bool
    history: list[dict[str, Any]] = field(default_factory=list)


def resolve_device(name: str | None) -> torch.device:
    """``name`` or cuda when available, else cpu."""
    if name:
        return torch.device(name)
    return torch.device("cuda" if torch.cuda.is_available() else "cpu")


def to_device(batch: Mapping[str, Any], device: torch.device) -> dict[str, Any]:
    """Move the tensors of a batch to ``device`` (other values are kept)."""
    return {
        k: v.to(device, non_blocking=True) if isinstance(v, torch.Tensor) else v
        for k, v in batch.items()
    }


def make_loader(
    dataset: Dataset,
    cfg: TrainConfig,
    *,
    train: bool,
    generator: torch.Generator | None = None,
) -> DataLoader:
    """The paper's loader: shuffled train set (drop_last only if len % batch == 1)."""
    n = len(dataset)  # type: ignore[arg-type]
    return DataLoader(
        dataset,
        batch_size=cfg.batch_size,
        shuffle=train,
        num_workers=cfg.num_workers,
        drop_last=train and n % cfg.batch_size == 1,
        generator=generator if train else None,
        pin_memory=False,
        persistent_workers=False,
    )


def _limited(loader: DataLoader, cap: int | None) -> tuple[int, Iterator]:
    n = len(loader)
    if cap is not None:
        n = min(n, int(cap))
    it = iter(loader)
    return n, (next(it) for _ in range(n))


def _progress(enabled: bool):
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
    )

    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[sps]:.1f} samples/s"),
        TextColumn("loss {task.fields[loss]:.4f}"),
        TimeElapsedColumn(),
        console=Console(file=sys.stderr),
        disable=not enabled,
        transient=False,
    )


@torch.no_grad()
def evaluate(
    model: torch.nn.Module,
    loader: DataLoader,
    tasks: tuple[str, ...],
    device: torch.device,
    max_batches: int | None = None,
    progress: Any = None,
    label: str = "val",
    loss_fn: LossFn | None = None,
) -> dict[str, float]:
    """Sample-weighted mean losses and their unweighted sum ("total") over a loader.

    With a ``loss_fn`` that measures a brake unit, also brk_l1 / brk_acc / brk_std
    (``policy.train.brake``; not in the total).
    """
    model.eval()
    stats = BrakeStats()
    sums = dict.fromkeys(tasks, 0.0)
    count = 0
    n, batches = _limited(loader, max_batches)
    task_id = progress.add_task(label, total=n, sps=0.0, loss=0.0) if progress else None
    t0 = time.perf_counter()
    for batch in batches:
        batch = to_device(batch, device)
        if loss_fn is not None:
            losses, z = loss_fn(batch)
            stats.add(z, batch)
        else:
            losses = model.losses(model(batch), batch)
        b = int(next(v for v in batch.values() if isinstance(v, torch.Tensor)).shape[0])
        for t in tasks:
            sums[t] += float(losses[t]) * b
        count += b
        if progress:
            tot = sum(sums.values()) / count
            sps = count / max(time.perf_counter() - t0, 1e-9)
            progress.update(task_id, advance=1, sps=sps, loss=tot)
    if count == 0:
        raise ValueError(
            f"evaluate: expected a non-empty {label} set: got 0 samples; to fix, "
            "collect data or pass --val-data"
        )
    out = {t: sums[t] / count for t in tasks}
    out["total"] = sum(out[t] for t in tasks)
    out.update(stats.result())
    return out


def _make_mgn(model: torch.nn.Module, cfg: TrainConfig) -> MGN:
    tasks = tuple(model.TASKS)
    shared = None
    get = getattr(model, "mgn_shared_params", None)
    if cfg.mgn and callable(get):
        shared = get() or None  # baselines return {}: fixed weights
    return MGN(
        tasks,
        shared,
        alpha=cfg.mgn_alpha,
        lr=cfg.lr,
        variant=cfg.mgn_variant,
        enabled=shared is not None,
    )


def train_epoch(
    model: torch.nn.Module,
    loader: DataLoader,
    optimizer: torch.optim.Optimizer,
    mgn: MGN,
    device: torch.device,
    *,
    max_batches: int | None = None,
    progress: Any = None,
    tb: TensorBoard | None = None,
    step0: int = 0,
    label: str = "train",
    loss_fn: LossFn | None = None,
) -> tuple[dict[str, float], float, float]:
    """One training epoch.

    Returns:
        (sample-weighted mean losses with "total" = weighted total, L_grad of the
        last batch, samples/s).
    """
    model.train()
    tasks = mgn.tasks
    sums = dict.fromkeys((*tasks, "total"), 0.0)
    count, lgrad = 0, 0.0
    n, batches = _limited(loader, max_batches)
    task_id = progress.add_task(label, total=n, sps=0.0, loss=0.0) if progress else None
    t0 = time.perf_counter()
    for i, batch in enumerate(batches):
        batch = to_device(batch, device)
        if loss_fn is not None:
            losses = loss_fn(batch)[0]
        else:
            losses = model.losses(model(batch), batch)
        if i == 0:
            mgn.set_initial(losses)
        total = mgn.total(losses)
        optimizer.zero_grad(set_to_none=True)
        if i == n - 1:
            lgrad = mgn.update(losses, total)
        else:
            total.backward()
        optimizer.step()
        b = int(next(v for v in batch.values() if isinstance(v, torch.Tensor)).shape[0])
        vals = {t: float(losses[t].detach()) for t in tasks}
        vals["total"] = float(total.detach())
        for k, v in vals.items():
            sums[k] += v * b
        count += b
        sps = count / max(time.perf_counter() - t0, 1e-9)
        if tb is not None:
            tb.scalars("t_", {f"{k}_l": v for k, v in vals.items()}, step0 + i)
        if progress:
            progress.update(task_id, advance=1, sps=sps, loss=sums["total"] / count)
    if count == 0:
        raise ValueError(
            "train_epoch: expected a non-empty training set: got 0 samples; to fix, "
            "collect data or check --data"
        )
    sps = count / max(time.perf_counter() - t0, 1e-9)
    mgn.end_epoch()
    return {k: v / count for k, v in sums.items()}, lgrad, sps


def train(
    model: torch.nn.Module,
    train_set: Dataset,
    val_set: Dataset,
    cfg: TrainConfig,
    out_dir: str | Path,
    *,
    resume: bool = False,
) -> TrainResult:
    """Train ``model`` (in place) and write the run folder.

    Args:
        model: a policy model (``forward(batch)`` and ``losses(out, batch)``, as
            in policy/models).
        train_set: Dataset of Batch items (no batch dim).
        val_set: validation Dataset.
        cfg: training settings.
        out_dir: run folder: best_model.pth, recent_model.pth, trainval_log.csv,
            TensorBoard events.
        resume: continue from ``out_dir/recent_model.pth`` (weights, optimiser,
            scheduler, loss weights, RNG, history, epoch).

    Returns:
        The ``TrainResult``.

    Raises:
        FileExistsError: ``out_dir`` already holds a run and ``resume`` is False.
        FileNotFoundError: ``resume`` without ``recent_model.pth``.
    """
    out = Path(out_dir)
    recent = out / RECENT
    if recent.exists() and not resume:
        raise FileExistsError(
            f"policy train: expected a new run folder: {out} already has "
            f"{RECENT}; to fix, pass --resume or another --out"
        )
    if resume and not recent.exists():
        raise FileNotFoundError(
            f"policy train --resume: expected {recent}: it does not exist; to fix, "
            "drop --resume or point --out at the earlier run"
        )
    out.mkdir(parents=True, exist_ok=True)
    device = resolve_device(cfg.device)
    model.to(device)
    tasks = tuple(model.TASKS)
    optimizer = torch.optim.AdamW(
        model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay
    )
    scheduler = torch.optim.lr_scheduler.ReduceLROnPlateau(
        optimizer,
        mode="min",
        factor=cfg.lr_factor,
        patience=cfg.lr_patience,
        min_lr=cfg.min_lr,
    )
    mgn = _make_mgn(model, cfg)
    gen = torch.Generator()
    history: list[dict[str, Any]] = []
    epoch, best_epoch, lowest, stop = 0, 0, math.inf, cfg.early_stop
    if resume:
        blob = read_checkpoint(recent, map_location="cpu")
        if blob["model"] != model.name:
            raise ValueError(
                f"policy train --resume: expected a {model.name} run: {recent} is a "
                f"{blob['model']} run; to fix, pass --model {blob['model']}"
            )
        model.load_state_dict(blob["state_dict"])
        optimizer.load_state_dict(blob["optimizer"])
        scheduler.load_state_dict(blob["scheduler"])
        ex = blob["extra"]
        mgn.load_state_dict(ex["mgn"])
        history = list(blob["history"])
        epoch = int(blob["epoch"])
        best_epoch, lowest, stop = (
            int(ex["best_epoch"]),
            float(ex["lowest"]),
            int(ex["stop"]),
        )
        torch.set_rng_state(ex["torch_rng"])
        gen.set_state(ex["loader_rng"])
    else:
        torch.manual_seed(cfg.seed)
        gen.manual_seed(cfg.seed)
    train_loader = make_loader(train_set, cfg, train=True, generator=gen)
    val_loader = make_loader(val_set, cfg, train=False)
    tb = TensorBoard(out, enabled=cfg.tensorboard)
    pos_weight = cfg.brake_pos_weight
    if pos_weight is None:
        pos_weight = balanced_pos_weight(brake_labels(train_set))
    loss_fn = LossFn(model, cfg.brake_loss, pos_weight, cfg.mlp_loss)
    extra_cols = EXTRA_METRICS if loss_fn.measured else ()

    def save(path: Path, ep: int, weights_only: bool = False) -> None:
        save_checkpoint(
            path,
            model,
            weights_only=weights_only,
            loss_weights=mgn.as_list(),
            epoch=ep,
            optimizer=optimizer,
            scheduler=scheduler,
            history=history,
            train_config=asdict(cfg),
            extra={
                "mgn": mgn.state_dict(),
                "best_epoch": best_epoch,
                "lowest": lowest,
                "stop": stop,
                "torch_rng": torch.get_rng_state(),
                "loader_rng": gen.get_state(),
                "brake_pos_weight": pos_weight,
            },
        )

    stopped = False
    with _progress(cfg.progress) as progress:
        if not history:
            t0 = time.perf_counter()
            val = evaluate(
                model,
                val_loader,
                tasks,
                device,
                cfg.max_batches,
                progress,
                "val ep 0",
                loss_fn,
            )
            history.append(
                epoch_row(
                    tasks,
                    epoch=0,
                    best=False,
                    val=val,
                    train=None,
                    lr=optimizer.param_groups[0]["lr"],
                    stop_counter=stop,
                    lgrad=0.0,
                    weights=mgn.as_list(),
                    elapsed=time.perf_counter() - t0,
                    samples_per_s=None,
                )
            )
            tb.scalars("v_", {f"{k}_l": v for k, v in val.items()}, 0)
            write_csv(out / CSV_NAME, tasks, history, extra_cols)
            save(recent, 0)
        while stop > 0 and (cfg.epochs is None or epoch < cfg.epochs):
            epoch += 1
            t0 = time.perf_counter()
            n_train = len(train_loader)
            if cfg.max_batches is not None:
                n_train = min(n_train, cfg.max_batches)
            tr, lgrad, sps = train_epoch(
                model,
                train_loader,
                optimizer,
                mgn,
                device,
                max_batches=cfg.max_batches,
                progress=progress,
                tb=tb,
                step0=(epoch - 1) * n_train,
                label=f"train ep {epoch}",
                loss_fn=loss_fn,
            )
            val = evaluate(
                model,
                val_loader,
                tasks,
                device,
                cfg.max_batches,
                progress,
                f"val ep {epoch}",
                loss_fn,
            )
            scheduler.step(val["total"])
            lr = optimizer.param_groups[0]["lr"]
            mgn.set_lr(lr)
            best = val["total"] < lowest
            if best:
                lowest, best_epoch, stop = val["total"], epoch, cfg.early_stop
            else:
                stop -= 1
            history.append(
                epoch_row(
                    tasks,
                    epoch=epoch,
                    best=best,
                    val=val,
                    train=tr,
                    lr=lr,
                    stop_counter=stop,
                    lgrad=lgrad,
                    weights=mgn.as_list(),
                    elapsed=time.perf_counter() - t0,
                    samples_per_s=sps,
                )
            )
            tb.scalars("v_", {f"{k}_l": v for k, v in val.items()}, epoch)
            tb.scalars("lw_", mgn.as_dict(), epoch)
            tb.scalars(
                "", {"lrate": lr, "lgrad_loss": lgrad, "samples_per_s": sps}, epoch
            )
            write_csv(out / CSV_NAME, tasks, history, extra_cols)
            if best:
                save(out / BEST, epoch, weights_only=True)
            save(recent, epoch)
            stopped = stop == 0
    tb.close()
    loss_fn.close()
    return TrainResult(out, epoch, best_epoch, lowest, stopped, history)
