"""``policy train``: train a registered model on ``policy collect`` data.

Example::

    policy train --model x13 --data data/clear --config cpu --out runs/x13
    policy train --model x13 --data data/clear --out runs/x13 --resume

``--stationary-keep N`` keeps 1 in N redundant frames of the expert's stationary
waits in the training data (validation data is never thinned; default 1: all);
``--brake-loss l1`` trains x13 / s13's brake unit with the paper code's L1 instead
of the class-balanced logit (``policy.train.brake``).

Without ``--val-data`` the last ``val_fraction`` (10 %) of the training samples (in
route order, so mostly whole routes) is held out for validation.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

from policy.train.config import PRESETS


def register(subparsers) -> None:
    """Add the ``train`` sub-command to the ``policy`` parser."""
    p = subparsers.add_parser(
        "train",
        help="train a model (x13, s13, cilrs, aim, lf, gf, tf) on collected data",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--model", required=True, help="registered model name, e.g. x13")
    p.add_argument("--data", required=True, nargs="+", help="training data folder(s)")
    p.add_argument("--val-data", nargs="+", default=None, help="validation folder(s)")
    p.add_argument("--config", choices=PRESETS, default="paper", help="preset")
    p.add_argument("--out", default=None, help="run folder (default runs/<model>)")
    p.add_argument("--epochs", type=int, default=None, help="max training epochs")
    p.add_argument("--resume", action="store_true", help="continue recent_model.pth")
    p.add_argument("--seed", type=int, default=0, help="torch and shuffle seed")
    p.add_argument("--max-batches", type=int, default=None, help="batches per epoch")
    p.add_argument("--batch-size", type=int, default=None, help="override the preset")
    p.add_argument("--image-size", type=int, default=None, help="model input side")
    p.add_argument("--mgn-variant", choices=("paper", "code"), default=None)
    p.add_argument("--no-mgn", action="store_true", help="fixed loss weights")
    p.add_argument("--device", default=None, help="cpu / cuda (default: auto)")
    p.add_argument("--workers", type=int, default=None, help="DataLoader workers")
    p.add_argument("--threads", type=int, default=None, help="torch CPU threads")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--stationary-keep", type=int, default=None,
                   help="keep 1 in N frames of stationary waits")  # fmt: skip
    p.add_argument("--brake-loss", choices=("bce", "l1"), default=None)
    p.set_defaults(func=run)


def _train_config(args, blob: dict | None):
    from policy.train.config import TrainConfig, train_config

    if blob is not None and blob.get("train_config"):
        cfg = TrainConfig.from_dict(blob["train_config"])
    else:
        cfg = train_config(args.config, seed=args.seed)
    over = {
        "epochs": args.epochs,
        "max_batches": args.max_batches,
        "batch_size": args.batch_size,
        "mgn_variant": args.mgn_variant,
        "device": args.device,
        "num_workers": args.workers,
        "stationary_keep": getattr(args, "stationary_keep", None),
        "brake_loss": getattr(args, "brake_loss", None),
    }
    over = {k: v for k, v in over.items() if v is not None}
    if args.no_mgn:
        over["mgn"] = False
    if args.no_progress:
        over["progress"] = False
    return replace(cfg, **over)


def _build_model(args, blob: dict | None):
    from policy.models import build_model, config_preset
    from policy.train.checkpoint import model_classes

    if blob is not None:
        model_cls, config_cls = model_classes(blob["model"])
        return model_cls(config_cls(**blob["config"]))
    over = {}
    if args.image_size is not None:
        base = config_preset(args.model, args.config)
        over["image_size"] = args.image_size
        if hasattr(base, "sdc_cells"):
            over["sdc_cells"] = args.image_size
    return build_model(args.model, args.config, **over)


def _datasets(args, model, val_fraction: float, stationary_keep: int = 1):
    from torch.utils.data import Subset

    from policy.data.dataset import DrivingDataset

    kw = {"with_lidar": "lidar" in tuple(getattr(model, "INPUTS", ()))}
    keep = stationary_keep if args.val_data else 1  # a held-out tail stays whole
    train_set = DrivingDataset(args.data, model.config, stationary_keep=keep, **kw)
    if train_set.dropped:
        print(
            f"policy train: stationary waits thinned 1 in {keep}: "
            f"{train_set.dropped} frames left out, {len(train_set)} kept",
            file=sys.stderr,
        )
    if args.val_data:
        return train_set, DrivingDataset(args.val_data, model.config, **kw)
    n = len(train_set)
    if n < 2:
        print("policy train: 1 sample: validating on it", file=sys.stderr)
        return train_set, train_set
    k = min(n - 1, max(1, round(n * val_fraction)))
    print(
        f"policy train: no --val-data: holding out the last {k} of {n} samples",
        file=sys.stderr,
    )
    return Subset(train_set, range(n - k)), Subset(train_set, range(n - k, n))


def run(args: argparse.Namespace) -> int:
    """``policy train`` handler; returns the exit code."""
    import torch

    from policy.train.checkpoint import CheckpointError, read_checkpoint
    from policy.train.trainer import RECENT, train

    out = Path(args.out or f"runs/{args.model}")
    if args.threads:
        torch.set_num_threads(args.threads)
    try:
        blob = read_checkpoint(out / RECENT) if args.resume else None
        if blob is not None and blob["model"] != args.model:
            raise ValueError(
                f"--resume: expected a {args.model} run in {out}: got a "
                f"{blob['model']} run; to fix, pass --model {blob['model']}"
            )
        cfg = _train_config(args, blob)
        torch.manual_seed(cfg.seed)
        model = _build_model(args, blob)
        train_set, val_set = _datasets(
            args, model, cfg.val_fraction, cfg.stationary_keep
        )
        res = train(model, train_set, val_set, cfg, out, resume=args.resume)
    except (CheckpointError, FileExistsError, FileNotFoundError, ValueError) as err:
        print(f"policy train: {err}", file=sys.stderr)
        return 2
    sps = [r["train_samples_per_s"] for r in res.history if r["train_samples_per_s"]]
    print(
        f"policy train: {model.name} epoch {res.epoch}, best epoch {res.best_epoch} "
        f"(val total {res.best_val:.4f}), "
        f"{(sum(sps) / len(sps)) if sps else 0.0:.2f} samples/s"
        f"{', early stop' if res.stopped_early else ''} -> {out}"
    )
    return 0
