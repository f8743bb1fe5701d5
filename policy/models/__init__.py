"""Learned driving models and their registry: one table, read by everything else.

`MODELS` maps a model name to its `ModelSpec`: where the classes live (a lazy
"module:ModelClass:ConfigClass" string), its exact trainable parameter count, what
it outputs and how the learned agent drives with it. `policy train --model`, the
checkpoints, the learned agents (`policy.agents.learned`, `--agent NAME`) and the
PID settings (`policy.control.control_for_model`) all read this table; a new model
is one `ModelSpec` here (or `register_model(spec)` from your own code). Importing
`policy.models` imports neither torch nor any model module; `model_classes(name)`
imports the one asked for.

Example:
    >>> from policy.models import MODELS, build_model, count_parameters
    >>> model = build_model("x13", preset="cpu")
    >>> count_parameters(model) == MODELS["x13"].parameters
    True
"""

from __future__ import annotations

import dataclasses
import importlib
import re
from typing import Any

OUTPUTS = ("waypoints", "mlp", "controls")
CONTROLS = ("x13", "tf21")


@dataclasses.dataclass(frozen=True)
class ModelSpec:
    """One registered model.

    Attributes:
        name: the registry key: the model class's ``name``, ``policy train --model``
            and ``leaderboard run --agent`` (lower case, letters, digits, ``_``).
        target: ``"module:ModelClass:ConfigClass"``, imported on first use; the
            config class has ``preset("paper" | "cpu")``.
        title: a human name (the learned agent's docstring, tables).
        parameters: trainable parameters of the "paper" preset (the count its test
            pins), or None when not pinned.
        paper_count: True when ``parameters`` is the count of the paper's Model
            Specifications table (False: this implementation's own count).
        outputs: what the learned agent drives with: "waypoints" (the PID agent
            follows them), "mlp" (steer, throttle, brake fused with the PID's) and
            "controls" (steer, throttle, brake directly: no PID).
        control: the PID agent's settings for the waypoints: "x13" (the paper's
            PID agent) or "tf21" (TransFuser 2021's, which brakes).
        brake_speed: tf21: brake below this desired speed [m/s].
    """

    name: str
    target: str
    title: str
    parameters: int | None = None
    paper_count: bool = False
    outputs: tuple[str, ...] = ("waypoints",)
    control: str = "tf21"
    brake_speed: float = 0.4

    def __post_init__(self) -> None:
        where = f"ModelSpec {self.name!r}"
        if not re.fullmatch(r"[a-z][a-z0-9_]*", self.name):
            raise ValueError(
                f"{where}: field name: expected lower case letters, digits and _: got "
                f"{self.name!r}; to fix, rename it (e.g. 'my_model')"
            )
        if not re.fullmatch(r"[\w.]+:\w+:\w+", self.target):
            raise ValueError(
                f"{where}: field target: expected 'module:ModelClass:ConfigClass': "
                f"got {self.target!r}; to fix, name the module and both classes"
            )
        bad = [o for o in self.outputs if o not in OUTPUTS]
        if not self.outputs or bad:
            raise ValueError(
                f"{where}: field outputs: expected a non-empty subset of {OUTPUTS}: "
                f"got {self.outputs!r}; to fix, list what forward() returns"
            )
        if self.control not in CONTROLS:
            raise ValueError(
                f"{where}: field control: expected one of {CONTROLS}: got "
                f"{self.control!r}; to fix, use 'tf21' (brakes) or 'x13'"
            )


# Parameter counts: the paper's Model Specifications table (s13 is not listed there;
# its count is this implementation's).
MODELS: dict[str, ModelSpec] = {
    spec.name: spec
    for spec in (
        ModelSpec(
            name="x13",
            target="policy.models.x13:X13:X13Config",
            title="paper's x13 (SDC + multi-agent)",
            parameters=20_985_934,
            paper_count=True,
            outputs=("mlp", "waypoints"),
            control="x13",
        ),
        ModelSpec(
            name="s13",
            target="policy.models.s13:S13:S13Config",
            title="s13 ablation (x13 without SDC)",
            parameters=13_975_470,
            outputs=("mlp", "waypoints"),
            control="x13",
        ),
        ModelSpec(
            name="cilrs",
            target="policy.models.cilrs:CILRS:CILRSConfig",
            title="CILRS",
            parameters=12_693_331,
            paper_count=True,
            outputs=("controls",),
        ),
        ModelSpec(
            name="aim",
            target="policy.models.aim:AIM:AIMConfig",
            title="AIM",
            parameters=21_470_722,
            paper_count=True,
        ),
        ModelSpec(
            name="lf",
            target="policy.models.late_fusion:LateFusion:LateFusionConfig",
            title="Late Fusion",
            parameters=32_644_098,
            paper_count=True,
        ),
        ModelSpec(
            name="gf",
            target="policy.models.geometric_fusion:GeometricFusion:GeometricFusionConfig",
            title="Geometric Fusion",
            parameters=40_919_554,
            paper_count=True,
        ),
        ModelSpec(
            name="tf",
            target="policy.models.transfuser:TransFuser:TransFuserConfig",
            title="TransFuser",
            parameters=66_293_634,
            paper_count=True,
            brake_speed=0.1,
        ),
    )
}


def register_model(spec: ModelSpec, replace: bool = False) -> ModelSpec:
    """Add a model to `MODELS` (what a line in the table does, from your own code).

    Args:
        spec: the model's `ModelSpec`.
        replace: allow replacing a registered model of the same name.

    Returns:
        ``spec``.

    Raises:
        ValueError: the name is taken and ``replace`` is False.
    """
    if spec.name in MODELS and not replace and MODELS[spec.name] != spec:
        raise ValueError(
            f"ModelSpec {spec.name!r}: field name: expected a new model name: got one "
            f"registered as {MODELS[spec.name].target}; to fix, pick another name or "
            "pass replace=True"
        )
    MODELS[spec.name] = spec
    return spec


def model_spec(name: str) -> ModelSpec:
    """The `ModelSpec` of a registered model name.

    Raises:
        ValueError: unknown name.
    """
    if name not in MODELS:
        raise ValueError(
            f"expected one of {list(MODELS)}: got {name!r}; to fix, pick a registered "
            "model name"
        )
    return MODELS[name]


def model_classes(name: str) -> tuple[type, type]:
    """Import and return (ModelClass, ConfigClass) for a registered model name.

    Args:
        name: one of `MODELS` ("x13", "s13", "cilrs", "aim", "lf", "gf", "tf", ...).

    Raises:
        ValueError: unknown name.
    """
    module, model_cls, config_cls = model_spec(name).target.split(":")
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
