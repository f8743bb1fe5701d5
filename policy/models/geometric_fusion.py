"""Geometric Fusion baseline as in TF21 (autonomousvision/transfuser cvpr2021, GF).

ResNet-34 image branch and ResNet-18 LiDAR branch, fused after each of the four
stages (``n_scale`` 4) by geometric projections on an 8x8 grid:

* image -> BEV: ``image_conv{s}`` (1x1 to 512) + average pool to 8x8; for each BEV
  cell gather the image cells that its points project to (up to 5, summed), MLP
  ``image_projection{s}`` (3 x Linear(512, 512) + ReLU), upsample to the LiDAR grid,
  ``lidar_deconv{s}`` (1x1 back to the stage width), add to the LiDAR features;
* BEV -> image: the same with ``lidar_conv{s}``, ``lidar_projection{s}``,
  ``image_deconv{s}``.

Pooled image + LiDAR features are summed (512) -> join MLP -> GRUCell(2, 64) fed
``x + target_point`` -> Linear(64, 2). 40,919,554 parameters.

Correspondences: TF21's data loader computes them per frame from the LiDAR cloud
(``lidar_bev_cam_correspondences``: each point's ground footprint, camera height
2.3 m, projected into the 256 crop). A batch may carry them as "bev_points" and
"cam_points" (B, 8, 8, 5, 2) int64 (``bev_cam_correspondences`` computes them from a
cloud); otherwise the model uses fixed ones from a dense flat-ground grid.
``correspondence="geometric"`` (default) indexes our tensors as they are laid out
(image [row, col]; LiDAR [x bin, y bin] of ``policy.data.lidar_bev``, true focal,
empty slots masked); ``"code"`` reproduces TF21's index maths (fx = 1.1 f, image
indexed [u, v], BEV cells over +-16 m x 0..32 m nearest-first, empty slots -> cell
(0, 0)). ``tf21_quirks=True`` (default) keeps two TF21 index slips: scale 2 uses
``image_projection1`` and the scale-4 BEV -> image path reads the scale-3 LiDAR
embedding.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from policy.data import lidar_bev
from policy.models.resnet import ImageCNN, LidarEncoder, resnet34
from policy.models.waypoints import (
    WaypointBaseline,
    WaypointConfig,
    check_batch,
    resize_to,
)

CORRESPONDENCES = ("geometric", "code")
WIDTHS = (64, 128, 256, 512)


@dataclass(frozen=True)
class GeometricFusionConfig(WaypointConfig):
    """Geometric Fusion config: TF21 geometric_fusion/config.py.

    Attributes:
        n_embd: projection width (TF21: 512; the projection MLPs need 512).
        n_scale: fused stages, counted from the last (4 = all).
        anchors: pooled grid side (TF21 vert/horz_anchors 8).
        n_points: correspondences per cell (TF21: 5).
        cam_height: camera height above the ground [m] (TF21: 2.3).
        correspondence: "geometric" or "code" (module docstring).
        tf21_quirks: keep TF21's two index slips (module docstring).
    """

    gru_input: str = "sum"
    n_embd: int = 512
    n_scale: int = 4
    anchors: int = 8
    n_points: int = 5
    cam_height: float = 2.3
    correspondence: str = "geometric"
    tf21_quirks: bool = True

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.n_embd != 512:
            raise ValueError(
                f"expected n_embd 512: got {self.n_embd}; to fix, use 512 (TF21's "
                "projection MLPs are Linear(512, 512))"
            )
        if self.correspondence not in CORRESPONDENCES:
            raise ValueError(
                f"expected correspondence in {CORRESPONDENCES}: got "
                f"{self.correspondence!r}; to fix, use 'geometric'"
            )
        if not 0 <= self.n_scale <= 4:
            raise ValueError(
                f"expected n_scale in 0..4: got {self.n_scale}; to fix, use 4"
            )


def _bin(v: np.ndarray, lo: float, hi: float, n: int) -> np.ndarray:
    """Histogram bin of in-range values (``lidar_bev``'s rule: last edge included)."""
    return np.minimum(np.floor((v - lo) * (n / (hi - lo))).astype(np.int64), n - 1)


def _pick(
    cell: np.ndarray,
    value: np.ndarray,
    n_cells: int,
    k: int,
    pad: int,
    rng: np.random.Generator,
) -> np.ndarray:
    """Up to k random ``value`` rows per ``cell`` id: (n_cells, k, 2), else ``pad``."""
    out = np.full((n_cells, k, 2), pad, dtype=np.int64)
    if len(cell) == 0:
        return out
    order = rng.permutation(len(cell))
    cell, value = cell[order], value[order]
    s = np.argsort(cell, kind="stable")
    cell, value = cell[s], value[s]
    rank = np.arange(len(cell)) - np.searchsorted(cell, cell, side="left")
    keep = rank < k
    out[cell[keep], rank[keep]] = value[keep]
    return out


def bev_cam_correspondences(
    points: np.ndarray,
    config: GeometricFusionConfig,
    rng: np.random.Generator | None = None,
    dedupe: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """BEV <-> image cell correspondences of points' ground footprints (TF21 GF data).

    Args:
        points: (N, >=2) ground positions relative to the LiDAR/camera mount, x right,
            y forward [m] (z, if any, is ignored: TF21 projects every point onto the
            ground ``cam_height`` below the camera).
        config: camera, grid and ``correspondence`` mode.
        rng: picks up to ``n_points`` per cell (TF21: ``random.sample``); default
            ``np.random.default_rng(0)``.
        dedupe: drop repeated (cell, cell) pairs before picking.

    Returns:
        (bev_points, cam_points), each (g, g, n_points, 2) int64, g = anchors:
        bev_points[i, j] = image cells (indices into the pooled image map) whose
        footprints fall in BEV cell (i, j); cam_points[i, j] = BEV cells seen by image
        cell (i, j). Empty slots: -1 ("geometric") or 0 ("code", TF21).
    """
    rng = np.random.default_rng(0) if rng is None else rng
    cfg = config
    g, k, crop = cfg.anchors, cfg.n_points, cfg.crop
    w, h = cfg.camera_width, cfg.camera_height
    f = w / (2.0 * math.tan(math.radians(cfg.camera_fov) / 2.0))
    p = np.asarray(points, dtype=np.float64)
    p = p.reshape(-1, p.shape[-1])
    x, fwd = p[:, 0], p[:, 1]
    code = cfg.correspondence == "code"
    if code:
        ok = (np.abs(x) < 16) & (fwd < 32) & (fwd > 0)
    else:
        (x_lo, x_hi), (y_lo, y_hi) = lidar_bev.X_RANGE, lidar_bev.Y_RANGE
        ok = (x >= x_lo) & (x < x_hi) & (-fwd >= y_lo) & (-fwd < y_hi)
    x, fwd = x[ok], fwd[ok]
    fx = 1.1 * f if code else f
    u = np.clip(fx * x / fwd + w / 2, 0, w - 1)
    v = np.clip(f * cfg.cam_height / fwd + h / 2, 0, h - 1)
    sx, sy = w // 2 - crop // 2, h // 2 - crop // 2
    inside = (u >= sx) & (u < sx + crop) & (v >= sy) & (v < sy + crop)
    u, v, x, fwd = u[inside] - sx, v[inside] - sy, x[inside], fwd[inside]
    scale = crop / g
    col = np.minimum((u // scale).astype(np.int64), g - 1)
    row = np.minimum((v // scale).astype(np.int64), g - 1)
    if code:  # TF21: 8 px/m over 256 px, cells of 32 px; image cell (u, v) as (H, W)
        bx = np.minimum(((x + 16) * 8).astype(np.int64), crop - 1) // (crop // g)
        by = np.minimum((fwd * 8).astype(np.int64), crop - 1) // (crop // g)
        cam = np.stack([col, row], 1)
    else:  # lidar_bev layout [x bin, y bin], y backward; image [row, col]
        n = lidar_bev.N_BINS
        xb = _bin(x, *lidar_bev.X_RANGE, n)
        yb = _bin(-fwd, *lidar_bev.Y_RANGE, n)
        bx, by = xb * g // n, yb * g // n
        cam = np.stack([row, col], 1)
    bev = np.stack([bx, by], 1)
    if dedupe and len(bev):
        pairs = np.unique(np.concatenate([bev, cam], 1), axis=0)
        bev, cam = pairs[:, :2], pairs[:, 2:]
    pad = 0 if code else -1
    bev_points = _pick(bev[:, 0] * g + bev[:, 1], cam, g * g, k, pad, rng)
    cam_points = _pick(cam[:, 0] * g + cam[:, 1], bev, g * g, k, pad, rng)
    return bev_points.reshape(g, g, k, 2), cam_points.reshape(g, g, k, 2)


def ground_correspondences(
    config: GeometricFusionConfig, step: float = 0.125
) -> tuple[np.ndarray, np.ndarray]:
    """Fixed correspondences of a dense flat-ground grid (every ``step`` m).

    Used when a batch carries none; deterministic (rng seed 0, pairs deduplicated).
    """
    xs = np.arange(-32.0, 33.0, step) + step / 2
    ys = np.arange(0.0, 32.0, step) + step / 2
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    pts = np.stack([gx.ravel(), gy.ravel()], 1)
    return bev_cam_correspondences(pts, config, np.random.default_rng(0), dedupe=True)


def gather_cells(src: torch.Tensor, idx: torch.Tensor) -> torch.Tensor:
    """Sum of source cells per target cell.

    Args:
        src: (B, C, h, w) pooled map.
        idx: (B, g, g, k, 2) int64 [i, j] into src's (h, w); i < 0 marks an empty slot.

    Returns:
        (B, g, g, C): for each target cell, the sum of its k gathered source vectors
        (TF21's advanced indexing + diagonal + sum, per sample).
    """
    b, c, h, w = src.shape
    _, g1, g2, k, _ = idx.shape
    flat = src.flatten(2).transpose(1, 2)  # (B, h*w, C)
    valid = (idx[..., 0] >= 0).to(src.dtype)
    lin = idx[..., 0].clamp(0, h - 1) * w + idx[..., 1].clamp(0, w - 1)
    got = torch.gather(flat, 1, lin.reshape(b, -1, 1).expand(-1, -1, c))
    got = got.view(b, g1, g2, k, c) * valid.unsqueeze(-1)
    return got.sum(dim=3)


def _projection() -> nn.Sequential:
    return nn.Sequential(
        nn.Linear(512, 512),
        nn.ReLU(True),
        nn.Linear(512, 512),
        nn.ReLU(True),
        nn.Linear(512, 512),
        nn.ReLU(True),
    )


class Encoder(nn.Module):
    """Multi-scale image + LiDAR fusion by geometric projections (TF21 ``Encoder``)."""

    def __init__(self, config: GeometricFusionConfig) -> None:
        super().__init__()
        self.config = config
        e = config.n_embd
        self.avgpool = nn.AdaptiveAvgPool2d((config.anchors, config.anchors))
        self.image_encoder = ImageCNN(
            resnet34(num_classes=None, weights=config.image_weights), config.rgb_norm
        )
        self.lidar_encoder = LidarEncoder(config.lidar_channels)
        for s, c in enumerate(WIDTHS, start=1):
            setattr(self, f"image_conv{s}", nn.Conv2d(c, e, 1))
            setattr(self, f"image_deconv{s}", nn.Conv2d(e, c, 1))
            setattr(self, f"lidar_conv{s}", nn.Conv2d(c, e, 1))
            setattr(self, f"lidar_deconv{s}", nn.Conv2d(e, c, 1))
        for s in range(1, 5):
            setattr(self, f"image_projection{s}", _projection())
        for s in range(1, 5):
            setattr(self, f"lidar_projection{s}", _projection())

    def forward(
        self,
        rgb: torch.Tensor,
        lidar: torch.Tensor,
        bev_points: torch.Tensor,
        cam_points: torch.Tensor,
    ) -> torch.Tensor:
        """(B,3,H,W) 0..255, (B,2,L,L), 2 x (B,g,g,k,2) -> (B, 512) fused features."""
        cfg = self.config
        img_net = self.image_encoder.features
        lid_net = self.lidar_encoder._model
        img = img_net.stem(self.image_encoder.normalize(rgb))
        lid = lid_net.stem(lidar)
        img_layers = (img_net.layer1, img_net.layer2, img_net.layer3, img_net.layer4)
        lid_layers = (lid_net.layer1, lid_net.layer2, lid_net.layer3, lid_net.layer4)
        lid_embd_prev = None
        for s in range(1, 5):
            img = img_layers[s - 1](img)
            lid = lid_layers[s - 1](lid)
            if cfg.n_scale < 5 - s:
                continue
            img_embd = self.avgpool(getattr(self, f"image_conv{s}")(img))
            lid_embd = self.avgpool(getattr(self, f"lidar_conv{s}")(lid))
            quirk = cfg.tf21_quirks
            proj = getattr(self, f"image_projection{1 if quirk and s == 2 else s}")
            bev = proj(gather_cells(img_embd, bev_points)).permute(0, 3, 1, 2)
            lid = lid + getattr(self, f"lidar_deconv{s}")(resize_to(bev, lid))
            src = lid_embd_prev if quirk and s == 4 else lid_embd
            cam = getattr(self, f"lidar_projection{s}")(gather_cells(src, cam_points))
            cam = cam.permute(0, 3, 1, 2)
            img = img + getattr(self, f"image_deconv{s}")(resize_to(cam, img))
            lid_embd_prev = lid_embd
        return img_net.head(img) + lid_net.head(lid)


class GeometricFusion(WaypointBaseline):
    """Geometric Fusion: projection-fused image + LiDAR encoders, GRU waypoints.

    Args:
        config: GeometricFusionConfig.
    """

    name = "gf"
    INPUTS: tuple[str, ...] = ("rgb", "lidar", "target_point")
    OPTIONAL_INPUTS: tuple[str, ...] = ("bev_points", "cam_points")

    def __init__(self, config: GeometricFusionConfig | None = None) -> None:
        super().__init__()
        self.config = config or GeometricFusionConfig()
        self.encoder = Encoder(self.config)
        self._build_decoder(self.config)
        bev, cam = ground_correspondences(self.config)
        self.register_buffer("ground_bev_points", torch.from_numpy(bev), False)
        self.register_buffer("ground_cam_points", torch.from_numpy(cam), False)

    def _points(self, batch: dict[str, torch.Tensor], key: str, b: int) -> torch.Tensor:
        if key not in batch:
            return getattr(self, f"ground_{key}").unsqueeze(0).expand(b, -1, -1, -1, -1)
        pts = batch[key].long()
        g, k = self.config.anchors, self.config.n_points
        if tuple(pts.shape) != (b, g, g, k, 2):
            raise ValueError(
                f"expected batch[{key!r}] of shape {(b, g, g, k, 2)}: got "
                f"{tuple(pts.shape)}; to fix, use bev_cam_correspondences per sample"
            )
        return pts

    def features(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """(B, 512) fused features (batch correspondences, else the ground ones)."""
        check_batch(batch, self.INPUTS, self.name)
        rgb = batch["rgb"]
        b = rgb.shape[0]
        return self.encoder(
            rgb,
            batch["lidar"].to(rgb.dtype),
            self._points(batch, "bev_points", b),
            self._points(batch, "cam_points", b),
        )
