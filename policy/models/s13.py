"""s13: the paper's ablation of x13 without the depth / SDC branch ("No SDC").

Identical to x13 (the paper code's ``s13/model.py``) except: no depth input, no SDC
and no B1 encoder, and the fusion 1x1 conv takes the RGB features only (1536 -> 384).
Trainable parameters: 13,975,470 (x13's 20,985,934 - B1 6,518,944 - 491,520 fusion
weights); the paper does not list s13's count.
"""

from __future__ import annotations

from policy.models.x13 import X13, S13Config

__all__ = ["S13", "S13Config"]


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
