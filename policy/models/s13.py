"""s13: the paper's ablation of x13 without the depth / SDC branch ("No SDC").

Identical to x13 (E2E:s13/model.py) except: no depth input, no SDC and no B1 encoder,
and the fusion 1x1 conv takes the RGB features only (1536 -> 384). Trainable
parameters: 13,975,470 (x13's 20,985,934 - B1 6,518,944 - 491,520 fusion weights);
the paper does not list s13's count.
"""

from __future__ import annotations

from dataclasses import dataclass

from policy.models.x13 import PRESETS, X13, _check_common


@dataclass(frozen=True)
class S13Config:
    """s13 configuration (x13's fields without the sdc_* ones); JSON-able.

    Attributes: as `policy.models.x13.X13Config`.
    """

    image_size: int = 256
    crop: int = 256
    camera_width: int = 400
    camera_fov: float = 100.0
    n_classes: int = 23
    pred_len: int = 3
    max_throttle: float = 0.75
    rgb_norm: str = "imagenet"
    rgb_weights: str | None = None
    encoder_padding: str = "symmetric"
    drop_connect_rate: float = 0.2
    batch_size: int = 20
    lr: float = 1e-4
    weight_decay: float = 1e-3

    def __post_init__(self) -> None:
        _check_common(self)

    @classmethod
    def preset(cls, name: str = "paper") -> S13Config:
        """The preset: "paper" (256 px, batch 20) or "cpu" (128 px, batch 8)."""
        if name == "paper":
            return cls()
        if name == "cpu":
            return cls(image_size=128, batch_size=8)
        raise ValueError(
            f"expected preset in {list(PRESETS)}: got {name!r}; to fix, use 'paper' "
            "or 'cpu'"
        )


class S13(X13):
    """x13 without SDC: outputs "seg", "waypoints", "tls", "mlp" (no "sdc").

    Args:
        config: an `S13Config` (default: the paper preset).
    """

    name = "s13"
    INPUTS = ("rgb", "target_point", "speed")
    WITH_SDC = False

    def __init__(self, config: S13Config | None = None) -> None:
        super().__init__(config)

    @classmethod
    def default_config(cls) -> S13Config:
        """The paper preset."""
        return S13Config.preset("paper")
