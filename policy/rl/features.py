"""The PPO policy's encoder: a small CNN on the BEV and an MLP on the measurements."""

from __future__ import annotations

import gymnasium as gym
import torch
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn


class BevExtractor(BaseFeaturesExtractor):
    """Features of a ``{"bev": (C, H, W) uint8, "measurements": (M,)}`` observation.

    BEV: four convolutions (16, 32, 64, 64 channels, strides 2, 2, 2, 1, ReLU) on
    ``bev / 255``, then ``features_dim - 64`` units; measurements: 64 units.

    Args:
        observation_space: the env's ``Dict`` space.
        features_dim: output size.
    """

    def __init__(self, observation_space: gym.spaces.Dict, features_dim: int = 256):
        super().__init__(observation_space, features_dim)
        c, h, w = observation_space["bev"].shape
        m = observation_space["measurements"].shape[0]
        self.cnn = nn.Sequential(
            nn.Conv2d(c, 16, 5, stride=2),
            nn.ReLU(),
            nn.Conv2d(16, 32, 3, stride=2),
            nn.ReLU(),
            nn.Conv2d(32, 64, 3, stride=2),
            nn.ReLU(),
            nn.Conv2d(64, 64, 3, stride=1),
            nn.ReLU(),
            nn.Flatten(),
        )
        with torch.no_grad():
            n = self.cnn(torch.zeros(1, c, h, w)).shape[1]
        self.bev_fc = nn.Sequential(nn.Linear(n, features_dim - 64), nn.ReLU())
        self.meas = nn.Sequential(nn.Linear(m, 64), nn.ReLU())

    def forward(self, obs: dict[str, torch.Tensor]) -> torch.Tensor:
        """``(B, features_dim)`` features."""
        # SB3 hands uint8 image spaces over as floats scaled to [0, 1] already.
        x = self.bev_fc(self.cnn(obs["bev"].float()))
        return torch.cat([x, self.meas(obs["measurements"].float())], dim=1)
