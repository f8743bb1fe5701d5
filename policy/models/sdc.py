"""Semantic depth cloud (SDC) mapping: front-view depth + class ids -> BEV class grid.

Paper (§III-A, eqs. px/zx): every pixel is projected with the camera's focal length,
lateral X = depth * (u - W/2) / fx and forward Z = depth (CARLA depth is planar z), then
rasterised on a C x C grid covering `coverage` metres ahead and +-coverage/2 to the
sides, ego at the bottom centre:

    column = round((X + coverage/2) * (C - 1) / coverage)
    row    = round((C - 1) - Z * (C - 1) / coverage)

Points outside the grid, with depth >= `max_depth` (or not finite) or with an ignored
label (< 0 or >= n_classes) are dropped. Two cell rules:

- "highest" (the paper, default): each cell keeps the class of its highest point, the
  height being Y_up = depth * (H/2 - v) / fy with fy = fx (v = pixel row), then one-hot.
  Ties at the same height go to the lowest class id (deterministic).
- "multi_hot" (the paper code, ``x13/model.py`` `gen_top_view_sc`): every class that
  lands in a cell is set to 1.

`torch.round` rounds half to even, as the paper code. Everything is batched and
vectorised (scatter_reduce), no Python loop over pixels; no gradient flows.
"""

from __future__ import annotations

import math

import torch

SDC_MODES = ("highest", "multi_hot")


def derived_fx(
    image_size: int, crop: int = 256, camera_width: int = 400, fov_deg: float = 100.0
) -> float:
    """True focal length [px] of the resized centre crop.

    fx = (camera_width / 2) / tan(fov / 2) * image_size / crop; 167.8 px for the
    paper's 400 px, 100 deg camera and a 256 crop kept at 256.

    Args:
        image_size: side of the model's input image [px].
        crop: side of the centre crop taken from the camera image [px].
        camera_width: camera image width [px].
        fov_deg: horizontal field of view [deg].
    """
    focal = camera_width / 2.0 / math.tan(math.radians(fov_deg) / 2.0)
    return focal * image_size / crop


@torch.no_grad()
def sdc_map(
    depth: torch.Tensor,
    classes: torch.Tensor,
    *,
    fx: float,
    cells: int = 256,
    coverage: float = 64.0,
    n_classes: int = 23,
    mode: str = "highest",
    max_depth: float = 1000.0,
) -> torch.Tensor:
    """Rasterise a batch of depth maps and class ids into BEV SDC tensors.

    Args:
        depth: (B, 1, H, W) or (B, H, W) float planar depth [m].
        classes: (B, H, W) int class ids 0..n_classes-1; -1 (or any id outside the
            range) is ignored.
        fx: focal length [px] of the H x W image (fy = fx; principal point W/2, H/2).
        cells: grid side C [cells] (256 in the paper: 0.251 m per cell over 64 m).
        coverage: metres covered ahead (and in total across) by the grid.
        n_classes: number of class channels.
        mode: "highest" (paper) or "multi_hot" (paper code).
        max_depth: depths >= this [m] are ignored (CARLA's sky is 1000 m).

    Returns:
        (B, n_classes, C, C) float tensor in {0, 1} (depth's dtype and device); row 0
        is `coverage` metres ahead, row C-1 at the ego, column (C-1)/2 straight ahead.
    """
    if mode not in SDC_MODES:
        raise ValueError(
            f"expected sdc mode in {list(SDC_MODES)}: got {mode!r}; to fix, use "
            "'highest' (paper) or 'multi_hot' (paper code)"
        )
    if depth.dim() == 4:
        if depth.shape[1] != 1:
            raise ValueError(
                f"expected depth of shape (B,1,H,W): got {tuple(depth.shape)}; to fix, "
                "pass one depth channel in metres"
            )
        depth = depth[:, 0]
    if depth.shape != classes.shape:
        raise ValueError(
            f"expected classes of shape {tuple(depth.shape)} like depth: got "
            f"{tuple(classes.shape)}; to fix, argmax the segmentation over channels "
            "at the depth's resolution"
        )
    b, h, w = depth.shape
    dev, dtype = depth.device, depth.dtype
    c = int(cells)
    u = torch.arange(w, device=dev, dtype=dtype) - w / 2.0
    v = h / 2.0 - torch.arange(h, device=dev, dtype=dtype)
    d = depth
    lateral = d * (u / fx).view(1, 1, w)
    col = torch.round((lateral + coverage / 2.0) * (c - 1) / coverage)
    row = torch.round((c - 1) - d * (c - 1) / coverage)
    cls = classes.long()
    valid = (
        torch.isfinite(d)
        & (d < max_depth)
        & (col >= 0)
        & (col <= c - 1)
        & (row >= 0)
        & (row <= c - 1)
        & (cls >= 0)
        & (cls < n_classes)
    )
    bidx = torch.arange(b, device=dev).view(b, 1, 1).expand(b, h, w)
    bk, ck = bidx[valid], cls[valid]
    cell = (row[valid] * c + col[valid]).long()  # 0..C*C-1 within a sample
    out = torch.zeros(b, n_classes, c * c, device=dev, dtype=dtype)
    if mode == "multi_hot":
        out[bk, ck, cell] = 1.0
        return out.view(b, n_classes, c, c)
    height = (d * (v / fx).view(1, h, 1))[valid]
    flat = bk * (c * c) + cell
    best = torch.full((b * c * c,), -math.inf, device=dev, dtype=dtype)
    best = best.scatter_reduce(0, flat, height, reduce="amax", include_self=True)
    win = height >= best[flat]
    winner = torch.full((b * c * c,), n_classes, device=dev, dtype=torch.long)
    winner = winner.scatter_reduce(
        0, flat[win], ck[win], reduce="amin", include_self=True
    )
    occ = (winner < n_classes).nonzero().squeeze(1)
    out[occ // (c * c), winner[occ], occ % (c * c)] = 1.0
    return out.view(b, n_classes, c, c)
