"""The study's task-specific comparators: train them and score them task-wise.

DeepLabV3+ (segmentation) and EfficientNet-B7 (traffic light / stop sign,
``policy.comparators``) are trained on each data set's training frames, like the
policies, and scored on the same expert drives with the same metrics
(``policy.evaluate``): seg IoU, red-light and stop-sign accuracy. Their training
settings per preset (``SETTINGS``, listed in study.json) are reduced where the
cpu preset's budget needs it: 64 px input and one epoch (EfficientNet-B7 has
63.8 M parameters), stated in ``REDUCTIONS``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from policy.study.jobs import Job
from policy.study.presets import SCENARIOS, StudyPreset

NAMES = ("deeplabv3plus", "efficientnet_b7")
# Training settings per preset: input side [px], epochs, batches cap, batch size.
SETTINGS: dict[str, dict[str, Any]] = {
    "tiny": {"image_size": 32, "epochs": 1, "max_batches": 1, "batch_size": 2},
    "cpu": {"image_size": 64, "epochs": 1, "max_batches": None, "batch_size": 8},
    "paper": {"image_size": 256, "epochs": 15, "max_batches": None, "batch_size": 20},
}
REDUCTIONS = {
    "tiny": "comparators: 32 px, 1 batch of 2",
    "cpu": "comparators (DeepLabV3+, EfficientNet-B7): 64 px input, 1 epoch, "
    "batch 8, random initialisation",
    "paper": "comparators: 256 px, 15 epochs, batch 20, random initialisation "
    "(no ImageNet weights)",
}


def _dir(root: Path, job: Job | str) -> Path:
    return Path(root) / "jobs" / (job if isinstance(job, str) else job.id)


def _train(name: str, preset: StudyPreset, train_dir: str):
    def run(folder: Path) -> dict[str, Any]:
        import torch

        from policy.comparators import build_comparator, train_comparator
        from policy.data.dataset import DrivingDataset

        st = SETTINGS[preset.name]
        torch.manual_seed(preset.seed)
        net = build_comparator(name, st["image_size"])
        ds = DrivingDataset(train_dir, image_size=st["image_size"],
                            stationary_keep=preset.stationary_keep)  # fmt: skip
        res = train_comparator(
            net, ds, folder / "run", epochs=st["epochs"],
            batch_size=st["batch_size"], max_batches=st["max_batches"],
            seed=preset.seed,
        )  # fmt: skip
        return {**res, "train_samples": len(ds), "settings": st}

    return run


def train_jobs(preset: StudyPreset, root: Path, collected: dict[str, Job]) -> list[Job]:
    """Each comparator on each data set's training frames."""
    jobs = []
    for ds in ("1W", "AW"):
        tj = collected[f"collect-{ds}-train"]
        for name in NAMES:
            cfg = {"model": name, "dataset": ds, "data": tj.hash,
                   "settings": SETTINGS[preset.name], "seed": preset.seed,
                   "stationary_keep": preset.stationary_keep}  # fmt: skip
            run = _train(name, preset, str(_dir(root, tj) / "data"))
            jobs.append(Job(f"train-{name}-{ds}", "train", cfg, run))
    return jobs


def _taskwise(name: str, ckpt: str, drives: list[str]):
    def run(folder: Path) -> dict[str, Any]:
        from policy.comparators import load_comparator
        from policy.evaluate import evaluate_drives

        return evaluate_drives(load_comparator(ckpt), ckpt, drives, folder, name)

    return run


def taskwise_jobs(
    preset: StudyPreset, root: Path, trained: dict[str, Job], drives: dict[str, Job]
) -> list[Job]:
    """Each comparator on the drives of each scenario (its data set's weights)."""
    jobs = []
    for sc in SCENARIOS:
        dj = [drives[f"drive-{sc}-{k}"] for k in range(len(preset.conditions(sc)))]
        dirs = [str(_dir(root, j) / "data") for j in dj]
        for name in NAMES:
            t = trained[f"train-{name}-{sc[:2]}"]
            ckpt = str((_dir(root, t) / "run" / "model.pth").resolve())
            cfg = {"model": name, "scenario": sc, "checkpoint_job": t.hash,
                   "drives": [j.hash for j in dj]}  # fmt: skip
            jobs.append(Job(f"taskwise-{name}-{sc}", "taskwise", cfg,
                            _taskwise(name, ckpt, dirs)))  # fmt: skip
    return jobs
