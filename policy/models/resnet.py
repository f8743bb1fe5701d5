"""ResNet-18/34 (BasicBlock), parameter-for-parameter as torchvision's.

torchvision does not import beside the CPU torch build used here, so the baselines
(TF21 CILRS, AIM, LF, GF, TF) use this in-repo ResNet. Module and parameter names
match ``torchvision.models.resnet`` (``conv1``, ``bn1``, ``layer1.0.conv1``,
``layer1.0.downsample.0``, ``fc`` ...), so a torchvision ImageNet ``state_dict`` loads
unchanged. Weights are never downloaded: pass a local file path.

Counts with the 1000-class head: ResNet-18 11,689,512, ResNet-34 21,797,672.
"""

from __future__ import annotations

import os

import torch
from torch import nn

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
RGB_NORMS = ("imagenet", "code")


class BasicBlock(nn.Module):
    """Two 3x3 convolutions with an identity (or 1x1-projected) shortcut."""

    expansion = 1

    def __init__(
        self,
        inplanes: int,
        planes: int,
        stride: int = 1,
        downsample: nn.Module | None = None,
    ) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(inplanes, planes, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(planes)
        self.relu = nn.ReLU(inplace=True)
        self.conv2 = nn.Conv2d(planes, planes, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(planes)
        self.downsample = downsample
        self.stride = stride

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Apply the block: (B, inplanes, H, W) -> (B, planes, H/stride, W/stride)."""
        identity = x if self.downsample is None else self.downsample(x)
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.bn2(self.conv2(out))
        return self.relu(out + identity)


class ResNet(nn.Module):
    """torchvision's ResNet with BasicBlocks, an ``in_channels`` stem and optional head.

    Args:
        layers: blocks per stage: (2, 2, 2, 2) ResNet-18, (3, 4, 6, 3) ResNet-34.
        in_channels: input channels (3 for RGB, 2 for the TF21 LiDAR histogram).
        num_classes: output size of ``fc``; None replaces ``fc`` by an identity
            (TF21's ``fc = nn.Sequential()``): ``forward`` returns (B, 512) features.
    """

    def __init__(
        self,
        layers: tuple[int, int, int, int],
        in_channels: int = 3,
        num_classes: int | None = 1000,
    ) -> None:
        super().__init__()
        if in_channels < 1:
            raise ValueError(
                f"expected in_channels >= 1: got {in_channels}; to fix, pass 3 for RGB"
            )
        self.inplanes = 64
        self.conv1 = nn.Conv2d(in_channels, 64, 7, 2, 3, bias=False)
        self.bn1 = nn.BatchNorm2d(64)
        self.relu = nn.ReLU(inplace=True)
        self.maxpool = nn.MaxPool2d(kernel_size=3, stride=2, padding=1)
        self.layer1 = self._make_layer(64, layers[0], 1)
        self.layer2 = self._make_layer(128, layers[1], 2)
        self.layer3 = self._make_layer(256, layers[2], 2)
        self.layer4 = self._make_layer(512, layers[3], 2)
        self.avgpool = nn.AdaptiveAvgPool2d((1, 1))
        self.fc: nn.Module = (
            nn.Identity() if num_classes is None else nn.Linear(512, num_classes)
        )
        for m in self.modules():  # torchvision's initialisation
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
            elif isinstance(m, nn.BatchNorm2d):
                nn.init.constant_(m.weight, 1)
                nn.init.constant_(m.bias, 0)

    def _make_layer(self, planes: int, blocks: int, stride: int) -> nn.Sequential:
        downsample = None
        if stride != 1 or self.inplanes != planes:
            downsample = nn.Sequential(
                nn.Conv2d(self.inplanes, planes, 1, stride, bias=False),
                nn.BatchNorm2d(planes),
            )
        mods = [BasicBlock(self.inplanes, planes, stride, downsample)]
        self.inplanes = planes
        mods += [BasicBlock(planes, planes) for _ in range(1, blocks)]
        return nn.Sequential(*mods)

    def stem(self, x: torch.Tensor) -> torch.Tensor:
        """conv1 + bn1 + relu + maxpool: (B, C, H, W) -> (B, 64, H/4, W/4)."""
        return self.maxpool(self.relu(self.bn1(self.conv1(x))))

    def head(self, x: torch.Tensor) -> torch.Tensor:
        """Average-pool, flatten, fc: (B, 512, h, w) -> (B, 512 | num_classes)."""
        return self.fc(torch.flatten(self.avgpool(x), 1))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Classify or embed: (B, in_channels, H, W) -> (B, num_classes or 512)."""
        x = self.stem(x)
        x = self.layer4(self.layer3(self.layer2(self.layer1(x))))
        return self.head(x)


def _resnet(
    layers: tuple[int, int, int, int],
    in_channels: int,
    num_classes: int | None,
    weights: str | None,
) -> ResNet:
    model = ResNet(layers, in_channels, num_classes)
    if weights is not None:
        load_torchvision_weights(model, weights)
    return model


def resnet18(
    in_channels: int = 3,
    num_classes: int | None = 1000,
    weights: str | None = None,
) -> ResNet:
    """ResNet-18 (11,689,512 parameters with the 1000-class head).

    Args:
        in_channels: input channels of ``conv1``.
        num_classes: ``fc`` size, or None for an identity head (512-d features).
        weights: optional path of a torchvision ``resnet18`` state_dict file.
    """
    return _resnet((2, 2, 2, 2), in_channels, num_classes, weights)


def resnet34(
    in_channels: int = 3,
    num_classes: int | None = 1000,
    weights: str | None = None,
) -> ResNet:
    """ResNet-34 (21,797,672 parameters with the 1000-class head).

    Args:
        in_channels: input channels of ``conv1``.
        num_classes: ``fc`` size, or None for an identity head (512-d features).
        weights: optional path of a torchvision ``resnet34`` state_dict file.
    """
    return _resnet((3, 4, 6, 3), in_channels, num_classes, weights)


def load_torchvision_weights(model: ResNet, path: str) -> None:
    """Load a torchvision ResNet ``state_dict`` saved with ``torch.save``.

    ``fc.*`` keys are dropped when the model's head is an identity. Every other key
    must match in name and shape.

    Args:
        model: the ResNet to fill in place.
        path: local file (e.g. ``resnet34-b627a593.pth``); nothing is downloaded.

    Raises:
        FileNotFoundError: no such file.
        ValueError: keys or shapes do not match.
    """
    if not os.path.isfile(path):
        raise FileNotFoundError(
            f"expected a torchvision ResNet state_dict file: got {path!r}, which does "
            "not exist; to fix, download it yourself and pass its path"
        )
    state = torch.load(path, map_location="cpu", weights_only=True)
    if isinstance(state, dict) and "state_dict" in state:
        state = state["state_dict"]
    if isinstance(model.fc, nn.Identity):
        state = {k: v for k, v in state.items() if not k.startswith("fc.")}
    own = model.state_dict()
    missing = sorted(set(own) - set(state))
    unexpected = sorted(set(state) - set(own))
    shapes = [k for k in own if k in state and own[k].shape != state[k].shape]
    if missing or unexpected or shapes:
        raise ValueError(
            f"expected a torchvision ResNet state_dict matching this model: got "
            f"missing {missing[:5]}, unexpected {unexpected[:5]}, shape mismatch "
            f"{shapes[:5]}; to fix, pass resnet18 weights to resnet18 (resnet34 to "
            "resnet34) and in_channels=3"
        )
    model.load_state_dict(state)


def normalize_rgb(rgb: torch.Tensor, mode: str = "imagenet") -> torch.Tensor:
    """ImageNet-normalise an RGB batch given in 0..255.

    Args:
        rgb: (B, 3, H, W) float, values 0..255.
        mode: "imagenet" divides by 255 and then applies the ImageNet mean/std;
            "code" applies mean/std to the 0..255 values (TF21's ``normalize_imagenet``
            as its data loader feeds it: no /255).

    Returns:
        (B, 3, H, W) normalised tensor.
    """
    if mode not in RGB_NORMS:
        raise ValueError(
            f"expected rgb_norm in {RGB_NORMS}: got {mode!r}; to fix, use 'imagenet'"
        )
    mean = rgb.new_tensor(IMAGENET_MEAN).view(1, 3, 1, 1)
    std = rgb.new_tensor(IMAGENET_STD).view(1, 3, 1, 1)
    x = rgb / 255.0 if mode == "imagenet" else rgb
    return (x - mean) / std


class ImageCNN(nn.Module):
    """TF21's image encoder: normalise, then a ResNet with ``fc`` removed -> (B, 512).

    Args:
        features: the ResNet (``num_classes=None``); kept as ``.features`` (TF21 name).
        rgb_norm: see ``normalize_rgb``.
    """

    def __init__(self, features: ResNet, rgb_norm: str = "imagenet") -> None:
        super().__init__()
        self.features = features
        self.rgb_norm = rgb_norm

    def normalize(self, rgb: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) 0..255 -> ImageNet-normalised."""
        return normalize_rgb(rgb, self.rgb_norm)

    def forward(self, rgb: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) 0..255 -> (B, 512)."""
        return self.features(self.normalize(rgb))


class LidarEncoder(nn.Module):
    """TF21's LiDAR encoder: ResNet-18 with an ``in_channels`` stem (no bias), no fc.

    The ResNet is kept as ``._model`` (TF21 name); it has no ImageNet weights.
    """

    def __init__(self, in_channels: int = 2) -> None:
        super().__init__()
        self._model = resnet18(in_channels=in_channels, num_classes=None)

    def forward(self, lidar: torch.Tensor) -> torch.Tensor:
        """(B, in_channels, H, W) -> (B, 512)."""
        return self._model(lidar)
