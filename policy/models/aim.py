"""AIM baseline as in TF21 (autonomousvision/transfuser cvpr2021, aim/model.py).

ResNet-34 image encoder (ImageNet-normalised, ``fc`` removed: 512-d features) ->
join MLP 512-256-128-64 -> GRUCell(4, 64) fed ``cat([x, target_point])`` ->
Linear(64, 2) increments; 4 waypoints. No speed input. 21,470,722 parameters.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from policy.models.resnet import ImageCNN, resnet34
from policy.models.waypoints import WaypointBaseline, WaypointConfig


@dataclass(frozen=True)
class AIMConfig(WaypointConfig):
    """AIM config: TF21 aim/config.py (GRU input concat, brake_speed 0.4)."""


class AIM(WaypointBaseline):
    """Auto-regressive IMage-based waypoint model.

    Args:
        config: AIMConfig.
    """

    name = "aim"
    INPUTS: tuple[str, ...] = ("rgb", "target_point")

    def __init__(self, config: AIMConfig | None = None) -> None:
        super().__init__()
        self.config = config or AIMConfig()
        net = resnet34(num_classes=None, weights=self.config.image_weights)
        self.image_encoder = ImageCNN(net, self.config.rgb_norm)
        self._build_decoder(self.config)

    def features(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """(B, 512) ResNet-34 features of batch["rgb"] (0..255)."""
        return self.image_encoder(batch["rgb"])
