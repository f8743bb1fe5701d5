"""Task-wise (offline) evaluation on recorded expert drives: ``policy evaluate``.

The paper's "task-wise" tables (its code's ``predict_expert.py``) score each output
of a model against the expert's recording, frame by frame, without closing the loop:

* segmentation: IoU of the thresholded (> 0.5) sigmoid output against the one-hot
  ground truth, all 23 classes together (intersection and union summed over
  pixels and classes of a frame);
* traffic light / stop sign: accuracy ``1 - round(|p - y|)`` of the ``tls`` head
  against the expert's hazard flags;
* waypoints: mean absolute error [m] over the predicted waypoints and both axes;
* steer / throttle / brake: mean absolute error of the model's controls: the MLP
  agent's for x13 and s13, CILRS's own, the PID controller's (driven frame by
  frame along each recorded route, reset per route) for the waypoint models.

Each ``--data`` folder is one *run* (e.g. one expert drive of Town05 short per
seed, or per weather); the report gives every run's frame means and, over the
runs, the mean and sample standard deviation, as the paper's tables do. With one
run the ± column is the standard deviation over frames.

    policy evaluate --ckpt runs/x13/best_model.pth --data data/val --out eval/x13
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from sim.fileio import atomic_write

# Metric name -> (column label, higher is better).
METRICS: dict[str, tuple[str, bool]] = {
    "seg_iou": ("Seg IoU", True),
    "redl_acc": ("Red light acc", True),
    "stops_acc": ("Stop sign acc", True),
    "wp_mae": ("WP MAE [m]", False),
    "steer_mae": ("Steer MAE", False),
    "throttle_mae": ("Throttle MAE", False),
    "brake_mae": ("Brake MAE", False),
}


def seg_iou(
    probs: np.ndarray, labels: np.ndarray, threshold: float = 0.5
) -> np.ndarray:
    """Per-frame IoU of thresholded class probabilities against one-hot labels.

    Args:
        probs: ``(B, C, H, W)`` sigmoid outputs in [0, 1].
        labels: ``(B, H, W)`` class ids; negative ids (ignored pixels) have an
            all-zero one-hot row.
        threshold: probability above which a class is predicted.

    Returns:
        ``(B,)`` IoU in [0, 1] (1.0 for a frame with an empty union).
    """
    pred = probs > threshold
    n_cls = probs.shape[1]
    onehot = labels[:, None, :, :] == np.arange(n_cls)[None, :, None, None]
    inter = (pred & onehot).sum(axis=(1, 2, 3))
    union = (pred | onehot).sum(axis=(1, 2, 3))
    return np.where(union > 0, inter / np.maximum(union, 1), 1.0)


def flag_accuracy(pred: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """The paper code's accuracy ``1 - round(|p - y|)`` per frame, clipped to [0, 1]."""
    return np.clip(1.0 - np.round(np.abs(pred - truth)), 0.0, 1.0)


class _Controls:
    """Controls of a model's outputs for one frame (stateful PID along a route)."""

    def __init__(self, model) -> None:
        self.model = model
        self.pid = None

    def reset(self) -> None:
        self.pid = None

    def __call__(self, out: dict, b: int, speed: float) -> tuple[float, float, float]:
        if "mlp" in out:
            s, t, br = (float(v) for v in out["mlp"][b])
            return s, t, br
        if "controls" in out:
            s, t, br = (float(v) for v in out["controls"][b])
            return s, t, br
        from policy.control import controller_for

        if self.pid is None:
            self.pid = controller_for(self.model.name)
        wp = np.asarray(out["waypoints"][b], dtype=np.float64)
        steer, throttle, brake, _ = self.pid.control(wp, speed)
        return float(steer), float(throttle), float(brake)


def evaluate_run(model, dataset, batch_size: int = 8) -> dict[str, np.ndarray]:
    """Per-frame metrics of ``model`` on one recorded run.

    Args:
        model: a policy model (``policy.models``) in eval mode.
        dataset: a ``policy.data.dataset.DrivingDataset`` over the run's routes.
        batch_size: frames per forward pass.

    Returns:
        ``{metric: (N,) float64}`` for the metrics the model has outputs for.
    """
    import torch

    keys = _route_keys(dataset)
    ctl = _Controls(model)
    got: dict[str, list[float]] = {m: [] for m in METRICS}
    prev_key = None
    with torch.inference_mode():
        for start in range(0, len(dataset), batch_size):
            idx = range(start, min(start + batch_size, len(dataset)))
            items = [dataset[i] for i in idx]
            batch = {k: torch.stack([it[k] for it in items]) for k in items[0]}
            out = {k: v.numpy() for k, v in model(batch).items() if hasattr(v, "numpy")}
            truth = {k: v.numpy() for k, v in batch.items()}
            if "seg" in out:
                got["seg_iou"] += seg_iou(out["seg"], truth["seg"]).tolist()
            if "tls" in out:
                got["redl_acc"] += flag_accuracy(
                    out["tls"][:, 0], truth["red_light"]
                ).tolist()
                got["stops_acc"] += flag_accuracy(
                    out["tls"][:, 1], truth["stop_sign"]
                ).tolist()
            if "waypoints" in out:
                p = out["waypoints"].shape[1]
                err = np.abs(out["waypoints"] - truth["waypoints"][:, :p])
                got["wp_mae"] += err.mean(axis=(1, 2)).tolist()
            if not {"mlp", "controls", "waypoints"} & out.keys():
                continue  # a task-specific comparator: no controls to score
            for j, i in enumerate(idx):
                key = keys[i] if keys is not None else None
                if key != prev_key:
                    ctl.reset()
                    prev_key = key
                s, t, br = ctl(out, j, float(truth["speed"][j, 0]))
                got["steer_mae"].append(abs(s - float(truth["steer"][j])))
                got["throttle_mae"].append(abs(t - float(truth["throttle"][j])))
                got["brake_mae"].append(abs(br - float(truth["brake"][j])))
    return {m: np.asarray(v, dtype=np.float64) for m, v in got.items() if v}


def _route_keys(dataset) -> list | None:
    """The route of each dataset item (to reset the PID per route), if known."""
    samples = getattr(dataset, "samples", None)
    if samples is not None:  # DrivingDataset: (route folder, frame) per item
        return [str(rd) for rd, _ in samples]
    inner = getattr(dataset, "dataset", None)  # torch Subset
    if inner is not None and getattr(inner, "samples", None) is not None:
        return [str(inner.samples[i][0]) for i in dataset.indices]
    return None


def summarise(runs: dict[str, dict[str, np.ndarray]]) -> dict:
    """Per-run frame means and the mean ± sample std over runs (or frames if one)."""
    table: dict = {"runs": {}, "mean": {}, "std": {}, "frames": {}}
    for name, metrics in runs.items():
        table["runs"][name] = {m: float(v.mean()) for m, v in metrics.items()}
        table["frames"][name] = int(max((len(v) for v in metrics.values()), default=0))
    names = [m for m in METRICS if any(m in r for r in runs.values())]
    for m in names:
        means = [float(r[m].mean()) for r in runs.values() if m in r]
        table["mean"][m] = float(np.mean(means))
        if len(means) > 1:
            table["std"][m] = float(np.std(means, ddof=1))
        else:
            only = next(r[m] for r in runs.values() if m in r)
            table["std"][m] = float(np.std(only, ddof=1)) if len(only) > 1 else 0.0
    table["std_over"] = "runs" if len(runs) > 1 else "frames"
    return table


def evaluate_drives(
    net, ckpt: str, drives: Sequence[str], out_dir: Path, name: str
) -> dict:
    """Task-wise metrics of ``net`` on each expert drive, reports in ``out_dir``.

    Args:
        net: a loaded model (its ``config.image_size`` and ``INPUTS`` decide the
            inputs read; LiDAR only if it lists ``"lidar"``).
        ckpt: the checkpoint path the model came from (recorded in the result).
        drives: data folders of collected drives, one run each.
        out_dir: where ``taskwise.json`` and its tables go.
        name: the model's name in the reports.

    Returns:
        ``checkpoint``, ``taskwise`` (the JSON path), ``mean``, ``std``, ``runs``
        and ``std_over`` of the summary.
    """
    from policy.data.dataset import DrivingDataset

    runs: dict[str, dict[str, np.ndarray]] = {}
    for d in drives:
        ds = DrivingDataset(
            [d], image_size=int(getattr(net.config, "image_size", 256)),
            pred_len=4, with_lidar="lidar" in getattr(net, "INPUTS", ()),
            cache=False,
        )  # fmt: skip
        runs[Path(d).parent.name] = evaluate_run(net, ds, 8)
    table = summarise(runs)
    write_reports(table, out_dir, name)
    return {"checkpoint": ckpt, "taskwise": str(out_dir / "taskwise.json"),
            "mean": table["mean"], "std": table["std"],
            "runs": len(runs), "std_over": table["std_over"]}  # fmt: skip


def write_reports(table: dict, out_dir: Path, model_name: str) -> list[Path]:
    """Write ``taskwise.json`` and ``taskwise.csv`` (the paper code's layout)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    names = list(table["mean"])
    rows = [["run", "frames", *names]]
    for run, vals in table["runs"].items():
        rows.append(
            [
                run,
                table["frames"][run],
                *(f"{vals.get(m, math.nan):.6f}" for m in names),
            ]
        )
    rows.append(["mean", "", *(f"{table['mean'][m]:.6f}" for m in names)])
    rows.append(["std", "", *(f"{table['std'][m]:.6f}" for m in names)])
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    csv_path = atomic_write(out_dir / "taskwise.csv", buf.getvalue())
    text = json.dumps({"model": model_name, **table}, indent=1) + "\n"
    json_path = atomic_write(out_dir / "taskwise.json", text)
    return [json_path, csv_path]


def print_table(table: dict, model_name: str) -> None:
    """The paper-style table: one row, every metric as mean ± std."""
    from rich.console import Console
    from rich.table import Table

    t = Table(title=f"task-wise evaluation: {model_name} (± over {table['std_over']})")
    t.add_column("model")
    for m in table["mean"]:
        label, higher = METRICS[m]
        t.add_column(f"{label} {'↑' if higher else '↓'}", justify="right")
    t.add_row(
        model_name,
        *(f"{table['mean'][m]:.4f} ± {table['std'][m]:.4f}" for m in table["mean"]),
    )
    Console().print(t)


def run(args: argparse.Namespace) -> int:
    """``policy evaluate`` handler."""
    import torch

    from policy.data.dataset import DrivingDataset
    from policy.train.checkpoint import load_checkpoint

    torch.set_num_threads(args.threads)
    model, meta = load_checkpoint(args.ckpt)
    model.eval()
    cfg = model.config
    runs: dict[str, dict[str, np.ndarray]] = {}
    for root in args.data:
        path = Path(root)
        if not path.is_dir():
            print(
                f"policy evaluate: --data {root}: expected a folder written by "
                "`policy collect`: it does not exist; to fix, collect it first",
                file=sys.stderr,
            )
            return 2
        try:
            ds = DrivingDataset(
                [path],
                image_size=int(getattr(cfg, "image_size", 256)),
                pred_len=4,
                with_lidar="lidar" in getattr(model, "INPUTS", ()),
                cache=False,
            )
        except ValueError as exc:
            print(f"policy evaluate: --data {root}: {exc}", file=sys.stderr)
            return 2
        if args.max_frames:
            ds = torch.utils.data.Subset(ds, range(min(len(ds), args.max_frames)))
        runs[path.name] = evaluate_run(model, ds, args.batch_size)
    table = summarise(runs)
    out = Path(args.out) if args.out else Path(args.ckpt).parent / "taskwise"
    paths = write_reports(table, out, model.name)
    print_table(table, model.name)
    print(f"wrote {', '.join(str(p) for p in paths)}")
    return 0


def register(subparsers) -> None:
    """Add ``policy evaluate`` to the ``policy`` command."""
    p = subparsers.add_parser(
        "evaluate",
        help="task-wise metrics of a checkpoint on recorded expert drives",
        description=__doc__.split("\n\n")[0],
    )
    p.add_argument("--ckpt", required=True, help="checkpoint (policy train output)")
    p.add_argument(
        "--data", required=True, nargs="+", help="one folder per run (policy collect)"
    )
    p.add_argument("--out", help="report folder (default: <ckpt folder>/taskwise)")
    p.add_argument("--batch-size", type=int, default=8)
    p.add_argument("--max-frames", type=int, default=0, help="per run; 0 = all")
    p.add_argument("--threads", type=int, default=2)
    p.set_defaults(func=run)


def main(argv: Sequence[str] | None = None) -> int:  # pragma: no cover
    """``python -m policy.evaluate``."""
    parser = argparse.ArgumentParser(prog="policy")
    register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(["evaluate", *(argv or sys.argv[1:])])
    return args.func(args)
