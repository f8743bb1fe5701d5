"""Late Fusion baseline as in TF21 (autonomousvision/transfuser cvpr2021, late_fusion).

ResNet-34 image features (512) + ResNet-18 LiDAR features (512; ``conv1`` takes the
2-channel histogram, no bias, no ImageNet weights), summed -> join MLP
512-256-128-64 -> GRUCell(4, 64) fed ``cat([x, target_point])`` -> Linear(64, 2).
No speed input. 32,644,098 parameters.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from policy.models.resnet import ImageCNN, LidarEncoder, resnet34
from policy.models.waypoints import WaypointBaseline, WaypointConfig


@dataclass(frozen=True)
class LateFusionConfig(WaypointConfig):
    """Late Fusion config: TF21 late_fusion/config.py (GRU concat, brake_speed 0.4)."""


class LateFusion(WaypointBaseline):
    """Image + LiDAR BEV encoders, features summed, GRU waypoints.

    Args:
        config: LateFusionConfig.
    """

    name = "lf"
    INPUTS: tuple[str, ...] = ("rgb", "lidar", "target_point")

    def __init__(self, config: LateFusionConfig | None = None) -> None:
        super().__init__()
        self.config = config or LateFusionConfig()
        cfg = self.config
        self.image_encoder = ImageCNN(
            resnet34(num_classes=None, weights=cfg.image_weights), cfg.rgb_norm
        )
        self.lidar_encoder = LidarEncoder(cfg.lidar_channels)
        self._build_decoder(cfg)

    def features(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """(B, 512) sum of image and LiDAR features."""
        img = self.image_encoder(batch["rgb"])
        return img + self.lidar_encoder(batch["lidar"].to(img.dtype))
