"""Training configuration (the paper code's x13 config) and its presets."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any

PRESETS = ("paper", "cpu")


@dataclass(frozen=True)
class TrainConfig:
    """How a model is trained. All fields are JSON-able.

    Attributes:
        preset: the preset name this came from ("paper" or "cpu"); also the model
            config preset (``policy.models.config_preset(name, preset)``).
        batch_size: samples per batch (paper 20, cpu 8).
        lr: AdamW learning rate (1e-4).
        weight_decay: AdamW decoupled weight decay (1e-3).
        lr_factor: ReduceLROnPlateau factor (0.5).
        lr_patience: ReduceLROnPlateau patience [epochs] (3).
        min_lr: ReduceLROnPlateau floor (1e-6).
        early_stop: stop after this many epochs without a new best val total (15).
        epochs: at most this many training epochs (None = until early stop).
        mgn: adapt the loss weights with MGN (models with ``mgn_shared_params``).
        mgn_alpha: MGN target exponent (1.5).
        mgn_variant: "paper" (GradNorm-style, default) or "code" (see train.mgn).
        num_workers: DataLoader workers (0 = in the main process).
        seed: seeds torch and the DataLoader shuffle.
        max_batches: cap on batches per epoch, train and val (None = all).
        val_fraction: hold-out tail of the training set used for validation when no
            validation data is given.
        tensorboard: also write TensorBoard scalars (if the package imports).
        progress: show a rich progress bar.
        device: "cpu", "cuda", ... (None = cuda if available, else cpu).
        brake_loss: "bce" (x13 / s13 brake unit as a class-balanced logit,
            ``policy.train.brake``) or "l1" (the paper code's L1 on ReLU output).
        brake_pos_weight: BCE weight of braking frames (None = n_no_brake /
            n_brake of the training set).
        mlp_loss: "preact" (x13 / s13 steer, throttle and traffic-light / stop-sign
            L1 on the pre-activations of their ReLU units while training, so a unit
            cannot die; ``policy.train.brake``) or "l1" (the paper code's).
        stationary_keep: ``policy train`` keeps 1 in N redundant frames of a
            stationary wait in the training set (``DrivingDataset``; 1 = all).
    """

    preset: str = "paper"
    batch_size: int = 20
    lr: float = 1e-4
    weight_decay: float = 1e-3
    lr_factor: float = 0.5
    lr_patience: int = 3
    min_lr: float = 1e-6
    early_stop: int = 15
    epochs: int | None = None
    mgn: bool = True
    mgn_alpha: float = 1.5
    mgn_variant: str = "paper"
    num_workers: int = 0
    seed: int = 0
    max_batches: int | None = None
    val_fraction: float = 0.1
    tensorboard: bool = True
    progress: bool = True
    device: str | None = None
    brake_loss: str = "bce"
    brake_pos_weight: float | None = None
    mlp_loss: str = "preact"
    stationary_keep: int = 1

    def __post_init__(self) -> None:
        if self.batch_size < 1:
            raise ValueError(
                f"TrainConfig.batch_size: expected >= 1: got {self.batch_size}; to "
                "fix, pass a positive batch size"
            )
        if self.mgn_variant not in ("paper", "code"):
            raise ValueError(
                f"TrainConfig.mgn_variant: expected 'paper' or 'code': got "
                f"{self.mgn_variant!r}; to fix, pass one of those"
            )
        if self.brake_loss not in ("bce", "l1"):
            raise ValueError(
                f"TrainConfig.brake_loss: expected 'bce' or 'l1': got "
                f"{self.brake_loss!r}; to fix, pass one of those"
            )
        if self.mlp_loss not in ("preact", "l1"):
            raise ValueError(
                f"TrainConfig.mlp_loss: expected 'preact' or 'l1': got "
                f"{self.mlp_loss!r}; to fix, pass one of those"
            )
        if self.stationary_keep < 1:
            raise ValueError(
                f"TrainConfig.stationary_keep: expected >= 1: got "
                f"{self.stationary_keep}; to fix, pass 1 (all frames) or more"
            )

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> TrainConfig:
        """Rebuild from ``asdict`` output (unknown keys are ignored)."""
        names = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in d.items() if k in names})


def train_config(preset: str = "paper", **overrides: Any) -> TrainConfig:
    """A preset with overrides.

    Args:
        preset: "paper" (batch 20) or "cpu" (batch 8; model cpu preset).
        **overrides: any ``TrainConfig`` field.

    Returns:
        The config.
    """
    if preset not in PRESETS:
        raise ValueError(
            f"train_config: expected a preset in {PRESETS}: got {preset!r}; to fix, "
            "pass --config paper or --config cpu"
        )
    base = TrainConfig(preset=preset, batch_size=20 if preset == "paper" else 8)
    return replace(base, **overrides)
