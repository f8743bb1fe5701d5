"""TransFuser baseline as in TF21 (autonomousvision/transfuser cvpr2021, transfuser/).

ResNet-34 image branch and ResNet-18 LiDAR branch (2-channel stem), fused after each
of the four stages by a GPT over 8x8 + 8x8 average-pooled tokens (n_embd = stage
width 64/128/256/512, 8 layers, 4 heads, MLP x4 with ReLU, dropout 0.1, learnable
positional embedding, Linear(1, n_embd) speed embedding added to every token, final
LayerNorm). Each GPT output is bilinearly upsampled and added back to its branch.
The pooled image and LiDAR features are summed (512) -> join MLP 512-256-128-64 ->
GRUCell(2, 64) fed ``x + target_point`` -> Linear(64, 2). 66,293,634 parameters.

Module names follow TF21 (``encoder.transformer1.blocks.0.attn.key`` ...), so TF21
state dicts map one to one. Image and LiDAR may differ in size (TF21 requires equal
sizes): both are pooled to the same anchors and resized back to their own grids.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from policy.models.resnet import ImageCNN, LidarEncoder, resnet34
from policy.models.waypoints import WaypointBaseline, WaypointConfig, resize_to


@dataclass(frozen=True)
class TransFuserConfig(WaypointConfig):
    """TransFuser config: TF21 transfuser/config.py.

    Attributes:
        vert_anchors, horz_anchors: token grid per modality and scale.
        n_head: attention heads. block_exp: MLP expansion. n_layer: blocks per GPT.
        embd_pdrop, attn_pdrop, resid_pdrop: dropout probabilities.
    """

    gru_input: str = "sum"
    brake_speed: float = 0.1
    vert_anchors: int = 8
    horz_anchors: int = 8
    n_head: int = 4
    block_exp: int = 4
    n_layer: int = 8
    embd_pdrop: float = 0.1
    attn_pdrop: float = 0.1
    resid_pdrop: float = 0.1


class SelfAttention(nn.Module):
    """Multi-head self-attention with separate key/query/value/proj Linears (TF21)."""

    def __init__(self, n_embd: int, n_head: int, attn_pdrop: float, resid_pdrop: float):
        super().__init__()
        if n_embd % n_head:
            raise ValueError(
                f"expected n_embd divisible by n_head: got {n_embd} and {n_head}; "
                "to fix, use n_head=4"
            )
        self.key = nn.Linear(n_embd, n_embd)
        self.query = nn.Linear(n_embd, n_embd)
        self.value = nn.Linear(n_embd, n_embd)
        self.attn_pdrop = attn_pdrop
        self.resid_drop = nn.Dropout(resid_pdrop)
        self.proj = nn.Linear(n_embd, n_embd)
        self.n_head = n_head

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, T, C) -> (B, T, C); softmax(q k^T / sqrt(C/heads)) v, no mask."""
        b, t, c = x.shape

        def heads(y: torch.Tensor) -> torch.Tensor:
            return y.view(b, t, self.n_head, c // self.n_head).transpose(1, 2)

        y = F.scaled_dot_product_attention(
            heads(self.query(x)),
            heads(self.key(x)),
            heads(self.value(x)),
            dropout_p=self.attn_pdrop if self.training else 0.0,
            scale=1.0 / math.sqrt(c // self.n_head),
        )
        y = y.transpose(1, 2).reshape(b, t, c)
        return self.resid_drop(self.proj(y))


class Block(nn.Module):
    """Pre-LN transformer block: x + attn(ln1 x), then x + mlp(ln2 x) (ReLU MLP)."""

    def __init__(
        self,
        n_embd: int,
        n_head: int,
        block_exp: int,
        attn_pdrop: float,
        resid_pdrop: float,
    ):
        super().__init__()
        self.ln1 = nn.LayerNorm(n_embd)
        self.ln2 = nn.LayerNorm(n_embd)
        self.attn = SelfAttention(n_embd, n_head, attn_pdrop, resid_pdrop)
        self.mlp = nn.Sequential(
            nn.Linear(n_embd, block_exp * n_embd),
            nn.ReLU(True),
            nn.Linear(block_exp * n_embd, n_embd),
            nn.Dropout(resid_pdrop),
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, T, C) -> (B, T, C)."""
        x = x + self.attn(self.ln1(x))
        return x + self.mlp(self.ln2(x))


class GPT(nn.Module):
    """TF21's fusion GPT over image + LiDAR anchor tokens (one view, seq_len 1).

    Args:
        n_embd: token width (the stage's channels).
        config: TransFuserConfig (heads, layers, anchors, dropout).
    """

    def __init__(self, n_embd: int, config: TransFuserConfig) -> None:
        super().__init__()
        self.n_embd = n_embd
        self.vert_anchors = config.vert_anchors
        self.horz_anchors = config.horz_anchors
        n_tok = 2 * config.seq_len * config.vert_anchors * config.horz_anchors
        self.pos_emb = nn.Parameter(torch.zeros(1, n_tok, n_embd))
        self.vel_emb = nn.Linear(1, n_embd)
        self.drop = nn.Dropout(config.embd_pdrop)
        self.blocks = nn.Sequential(
            *[
                Block(
                    n_embd,
                    config.n_head,
                    config.block_exp,
                    config.attn_pdrop,
                    config.resid_pdrop,
                )
                for _ in range(config.n_layer)
            ]
        )
        self.ln_f = nn.LayerNorm(n_embd)
        self.apply(self._init_weights)

    @staticmethod
    def _init_weights(module: nn.Module) -> None:
        if isinstance(module, nn.Linear):
            module.weight.data.normal_(mean=0.0, std=0.02)
            if module.bias is not None:
                module.bias.data.zero_()
        elif isinstance(module, nn.LayerNorm):
            module.bias.data.zero_()
            module.weight.data.fill_(1.0)

    def forward(
        self, image: torch.Tensor, lidar: torch.Tensor, speed: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Fuse pooled maps.

        Args:
            image: (B, C, va, ha) pooled image features.
            lidar: (B, C, va, ha) pooled LiDAR features.
            speed: (B, 1) m/s.

        Returns:
            (image_out, lidar_out), each (B, C, va, ha).
        """
        b, c, h, w = image.shape
        tokens = torch.stack([image, lidar], dim=1).permute(0, 1, 3, 4, 2)
        tokens = tokens.reshape(b, -1, c)  # (B, 2*h*w, C): image tokens, then LiDAR
        x = self.drop(self.pos_emb + tokens + self.vel_emb(speed).unsqueeze(1))
        x = self.ln_f(self.blocks(x))
        x = x.view(b, 2, h, w, c).permute(0, 1, 4, 2, 3)
        return x[:, 0].contiguous(), x[:, 1].contiguous()


class Encoder(nn.Module):
    """Multi-scale image + LiDAR fusion with four GPTs (TF21 ``Encoder``)."""

    def __init__(self, config: TransFuserConfig) -> None:
        super().__init__()
        self.config = config
        self.avgpool = nn.AdaptiveAvgPool2d((config.vert_anchors, config.horz_anchors))
        self.image_encoder = ImageCNN(
            resnet34(num_classes=None, weights=config.image_weights), config.rgb_norm
        )
        self.lidar_encoder = LidarEncoder(config.lidar_channels)
        self.transformer1 = GPT(64, config)
        self.transformer2 = GPT(128, config)
        self.transformer3 = GPT(256, config)
        self.transformer4 = GPT(512, config)

    def forward(
        self, rgb: torch.Tensor, lidar: torch.Tensor, speed: torch.Tensor
    ) -> torch.Tensor:
        """(B,3,H,W) 0..255, (B,2,L,L), (B,1) m/s -> (B, 512) fused features."""
        img_net = self.image_encoder.features
        lid_net = self.lidar_encoder._model
        img = img_net.stem(self.image_encoder.normalize(rgb))
        lid = lid_net.stem(lidar)
        stages = zip(
            (img_net.layer1, img_net.layer2, img_net.layer3, img_net.layer4),
            (lid_net.layer1, lid_net.layer2, lid_net.layer3, lid_net.layer4),
            (
                self.transformer1,
                self.transformer2,
                self.transformer3,
                self.transformer4,
            ),
            strict=True,
        )
        for img_layer, lid_layer, gpt in stages:
            img = img_layer(img)
            lid = lid_layer(lid)
            img_f, lid_f = gpt(self.avgpool(img), self.avgpool(lid), speed)
            img = img + resize_to(img_f, img)
            lid = lid + resize_to(lid_f, lid)
        return img_net.head(img) + lid_net.head(lid)


class TransFuser(WaypointBaseline):
    """TransFuser: GPT-fused image + LiDAR encoders, GRU waypoints.

    Args:
        config: TransFuserConfig.
    """

    name = "tf"
    INPUTS: tuple[str, ...] = ("rgb", "lidar", "speed", "target_point")

    def __init__(self, config: TransFuserConfig | None = None) -> None:
        super().__init__()
        self.config = config or TransFuserConfig()
        self.encoder = Encoder(self.config)
        self._build_decoder(self.config)

    def features(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """(B, 512) fused features."""
        rgb = batch["rgb"]
        speed = batch["speed"].reshape(-1, 1).to(rgb.dtype)
        return self.encoder(rgb, batch["lidar"].to(rgb.dtype), speed)
