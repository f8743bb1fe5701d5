"""Learned driving models and their registry.

`MODELS` maps a model name to a lazy "module:ModelClass:ConfigClass" string: importing
`policy.models` imports neither torch nor any model module; `model_classes(name)`
imports the one asked for.

Example:
    >>> from policy.models import build_model, count_parameters
    >>> model = build_model("x13", preset="cpu")
    >>> count_parameters(model)
    20985934
"""

from __future__ import annotations

import dataclasses
import importlib
from typing import Any

MODELS: dict[str, str] = {
    "x13": "policy.models.x13:X13:X13Config",
    "s13": "policy.models.s13:S13:S13Config",
    "cilrs": "policy.models.cilrs:CILRS:CILRSConfig",
    "aim": "policy.models.aim:AIM:AIMConfig",
    "lf": "policy.models.late_fusion:LateFusion:LateFusionConfig",
    "gf": "policy.models.geometric_fusion:GeometricFusion:GeometricFusionConfig",
    "tf": "policy.models.transfuser:TransFuser:TransFuserConfig",
}

# Trainable parameter counts from the paper's Model Specifications table (s13 is not
# listed there; its count is this implementation's).
PAPER_PARAMETERS: dict[str, int] = {
    "x13": 20_985_934,
    "cilrs": 12_693_331,
    "aim": 21_470_722,
    "lf": 32_644_098,
    "gf": 40_919_554,
    "tf": 66_293_634,
}


def model_classes(name: str) -> tuple[type, type]:
    """Import and return (ModelClass, ConfigClass) for a registered model name.

    Args:
        name: one of `MODELS` ("x13", "s13", "cilrs", "aim", "lf", "gf", "tf").

    Raises:
        ValueError: unknown name.
    """
    if name not in MODELS:
        raise ValueError(
            f"expected one of {list(MODELS)}: got {name!r}; to fix, pick a registered "
            "model name"
        )
    module, model_cls, config_cls = MODELS[name].split(":")
    mod = importlib.import_module(module)
    return getattr(mod, model_cls), getattr(mod, config_cls)


def config_preset(name: str, preset: str = "paper") -> Any:
    """The model's config preset ("paper" or "cpu": same architecture, smaller inputs).

    Args:
        name: registered model name.
        preset: "paper" or "cpu".
    """
    _, config_cls = model_classes(name)
    return config_cls.preset(preset)


def build_config(name: str, preset: str = "paper", **overrides: Any) -> Any:
    """A preset config with `overrides` applied (unknown fields raise ValueError)."""
    cfg = config_preset(name, preset)
    names = {f.name for f in dataclasses.fields(cfg)}
    bad = sorted(set(overrides) - names)
    if bad:
        raise ValueError(
            f"expected fields of {type(cfg).__name__} {sorted(names)}: got {bad}; to "
            "fix, drop or rename them"
        )
    return dataclasses.replace(cfg, **overrides)


def build_model(name: str, preset: str = "paper", **overrides: Any):
    """Build a model from a config preset plus field overrides.

    `build_model(name, **asdict(config))` rebuilds a model from a saved config.

    Args:
        name: registered model name.
        preset: "paper" or "cpu".
        **overrides: config fields to replace.

    Returns:
        the `nn.Module`.
    """
    model_cls, _ = model_classes(name)
    return model_cls(build_config(name, preset, **overrides))


def count_parameters(model) -> int:
    """Number of trainable parameters (requires_grad) of an `nn.Module`."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad)
