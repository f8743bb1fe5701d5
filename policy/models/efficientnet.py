"""EfficientNet encoders with torchvision-style stage taps f0..f8.

The paper code (``x13/model.py``) taps torchvision's `efficientnet_b3().features[0..8]`:
f0 = stem (conv s2 + BN + SiLU), f1..f7 = the seven MBConv stages, f8 = the 1x1 head
conv + BN + SiLU. torchvision is not installed here, so this wraps
`efficientnet_pytorch.EfficientNet.from_name` (same blocks, same parameter shapes and
order, hence the same parameter counts: B3 10,696,232; B1 with a 23-channel stem
6,518,944) and groups its flat `_blocks` list into torchvision's stages.

To match torchvision numerically by default the wrapper:
- replaces efficientnet_pytorch's TensorFlow "SAME" padding convs by plain `nn.Conv2d`
  with symmetric padding (k // 2), as torchvision (`padding="tf"` keeps the TF padding);
- uses torchvision's B0-B4 BatchNorm (eps 1e-5, momentum 0.1) and `nn.SiLU`.

Pretrained weights are never downloaded: pass a local file (`weights=`) holding a state
dict in either efficientnet_pytorch naming (`_conv_stem.weight`, ...) or torchvision
naming (`features.0.0.weight`, ...); the latter is mapped by parameter order, with
every shape checked. Classifier keys (`_fc.*`, `classifier.*`) are dropped.
"""

from __future__ import annotations

import os

import torch
from efficientnet_pytorch import EfficientNet
from efficientnet_pytorch.utils import (
    Conv2dDynamicSamePadding,
    Conv2dStaticSamePadding,
    round_repeats,
)
from torch import nn

from policy.models.blocks import kaiming_init

VARIANTS = ("b0", "b1", "b2", "b3")
PADDINGS = ("symmetric", "tf")


def _symmetric_conv(conv: nn.Conv2d) -> nn.Conv2d:
    """A plain nn.Conv2d with symmetric padding holding `conv`'s parameters."""
    k = conv.kernel_size[0]
    new = nn.Conv2d(
        conv.in_channels,
        conv.out_channels,
        kernel_size=conv.kernel_size,
        stride=tuple(conv.stride),
        padding=(k - 1) // 2 * conv.dilation[0],
        dilation=conv.dilation,
        groups=conv.groups,
        bias=conv.bias is not None,
    )
    new.weight = conv.weight
    if conv.bias is not None:
        new.bias = conv.bias
    return new


def _replace_modules(root: nn.Module) -> None:
    """Swap TF "SAME"-padding convs for symmetric-padding convs, in place."""
    for parent in list(root.modules()):
        for name, child in list(parent.named_children()):
            if isinstance(child, (Conv2dDynamicSamePadding, Conv2dStaticSamePadding)):
                setattr(parent, name, _symmetric_conv(child))


def _use_silu(root: nn.Module) -> None:
    for module in root.modules():
        if hasattr(module, "_swish"):
            module._swish = nn.SiLU()


class EfficientNetEncoder(nn.Module):
    """EfficientNet feature extractor returning the nine torchvision stage taps.

    For B3 at a 256x256 input the taps are (channels@side) f0 40@128, f1 24@128,
    f2 32@64, f3 48@32, f4 96@16, f5 136@16, f6 232@8, f7 384@8, f8 1536@8; for B1
    f0 32, f1 16, f2 24, f3 40, f4 80, f5 112, f6 192, f7 320, f8 1280 channels.

    Args:
        variant: "b0".."b3".
        in_channels: input channels (3 for RGB; 23 for the SDC: the stem becomes
            Conv2d(in_channels, stem, k3, s2, p1, bias=False)).
        kaiming: re-initialise every Conv2d/Linear weight Kaiming-normal (relu), as
            the paper does for its SDC encoder.
        weights: optional path to a local state-dict file (see module doc).
        padding: "symmetric" (torchvision) or "tf" (efficientnet_pytorch's SAME).
        drop_connect_rate: stochastic depth at the last block (linear in block index).

    Attributes:
        channels: tuple of the nine tap channel counts.
        stage_ends: index (exclusive) into `net._blocks` where each stage 1..7 ends.
        net: the wrapped `efficientnet_pytorch.EfficientNet` (no classifier).
    """

    def __init__(
        self,
        variant: str = "b3",
        in_channels: int = 3,
        *,
        kaiming: bool = False,
        weights: str | None = None,
        padding: str = "symmetric",
        drop_connect_rate: float = 0.2,
    ) -> None:
        super().__init__()
        if variant not in VARIANTS:
            raise ValueError(
                f"expected variant in {list(VARIANTS)}: got {variant!r}; to fix, "
                "use 'b3' (RGB encoder) or 'b1' (SDC encoder)"
            )
        if padding not in PADDINGS:
            raise ValueError(
                f"expected padding in {list(PADDINGS)}: got {padding!r}; to fix, "
                "use 'symmetric' (torchvision) or 'tf' (efficientnet_pytorch SAME)"
            )
        self.net = EfficientNet.from_name(
            f"efficientnet-{variant}",
            in_channels=in_channels,
            include_top=False,
            batch_norm_momentum=0.9,  # torch momentum = 1 - 0.9 = 0.1 (torchvision)
            batch_norm_epsilon=1e-5,
            drop_connect_rate=drop_connect_rate,
        )
        if padding == "symmetric":
            _replace_modules(self.net)
        _use_silu(self.net)
        gp = self.net._global_params
        ends, total = [], 0
        for args in self.net._blocks_args:
            total += round_repeats(args.num_repeat, gp)
            ends.append(total)
        if total != len(self.net._blocks):
            raise RuntimeError(
                f"expected {total} MBConv blocks from the stage table: got "
                f"{len(self.net._blocks)}; to fix, use efficientnet_pytorch 0.7.1"
            )
        self.stage_ends = tuple(ends)
        blocks = self.net._blocks
        self.channels = (
            self.net._bn0.num_features,
            *(blocks[e - 1]._block_args.output_filters for e in ends),
            self.net._bn1.num_features,
        )
        if kaiming:
            self.net.apply(kaiming_init)
        if weights is not None:
            load_encoder_weights(self, weights)

    @property
    def head_conv(self) -> nn.Conv2d:
        """The last 1x1 conv (torchvision `features[8][0]`; the MGN bottleneck)."""
        return self.net._conv_head

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        """Run the encoder.

        Args:
            x: (B, in_channels, H, W) float input (H, W multiples of 32).

        Returns:
            [f0, ..., f8]: nine (B, channels[i], H/s, W/s) maps, s = 2,2,4,8,16,16,
            32,32,32.
        """
        net = self.net
        x = net._swish(net._bn0(net._conv_stem(x)))
        taps = [x]
        n = len(net._blocks)
        rate = net._global_params.drop_connect_rate
        start = 0
        for end in self.stage_ends:
            for idx in range(start, end):
                x = net._blocks[idx](x, drop_connect_rate=rate * idx / n if rate else 0)
            taps.append(x)
            start = end
        taps.append(net._swish(net._bn1(net._conv_head(x))))
        return taps


def load_encoder_weights(encoder: EfficientNetEncoder, path: str | os.PathLike) -> None:
    """Load a local ImageNet state dict into `encoder` (never downloads).

    Args:
        encoder: the encoder to fill.
        path: a `torch.save`d state dict (optionally under a "state_dict" key) in
            efficientnet_pytorch or torchvision naming; classifier keys are dropped.

    Raises:
        FileNotFoundError: no file at `path`.
        ValueError: keys or shapes do not match the encoder.
    """
    if not os.path.isfile(path):
        raise FileNotFoundError(
            f"expected an EfficientNet state-dict file: got {str(path)!r} (missing); "
            "to fix, pass a local .pth path or None (weights are never downloaded)"
        )
    sd = torch.load(path, map_location="cpu", weights_only=True)
    if isinstance(sd, dict) and "state_dict" in sd:
        sd = sd["state_dict"]
    own = encoder.net.state_dict()
    if any(k.startswith("features.") for k in sd):
        src = [(k, v) for k, v in sd.items() if not k.startswith("classifier.")]
        if len(src) != len(own):
            raise ValueError(
                f"expected {len(own)} torchvision tensors: got {len(src)} in {path}; "
                "to fix, pass weights of the same EfficientNet variant"
            )
        sd = dict(zip(own, (v for _, v in src), strict=True))
        names = dict(zip(own, (k for k, _ in src), strict=True))
    else:
        sd = {k: v for k, v in sd.items() if not k.startswith("_fc.")}
        names = {k: k for k in own}
    missing = sorted(set(own) - set(sd))
    extra = sorted(set(sd) - set(own))
    if missing or extra:
        raise ValueError(
            f"expected the encoder's {len(own)} keys: got missing {missing[:3]} and "
            f"unexpected {extra[:3]} in {path}; to fix, pass efficientnet_pytorch or "
            "torchvision weights of the same variant"
        )
    for k, v in own.items():
        if sd[k].shape != v.shape:
            raise ValueError(
                f"expected {k} of shape {tuple(v.shape)}: got {tuple(sd[k].shape)} "
                f"({names[k]}) in {path}; to fix, pass weights of the same variant "
                "and input channels"
            )
    encoder.net.load_state_dict(sd, strict=True)
