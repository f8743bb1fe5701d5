"""Camera preprocessing shared by the dataset and the agents (the paper code's crop).

``prepare_camera``: the centre ``crop x crop`` window of a 400x300 frame (rows
22..277, cols 72..327 for crop 256), then a resize to ``size x size``: INTER_AREA
for RGB, INTER_NEAREST for depth and segmentation. numpy only (HWC arrays).
"""

from __future__ import annotations

import cv2
import numpy as np

N_CLASSES = 23  # CARLA's 0.9.10 classes; labels >= 23 are ignored (-1)


def crop_box(height: int, width: int, crop: int = 256) -> tuple[int, int]:
    """Top-left ``(row, col)`` of the centre ``crop`` window.

    Raises:
        ValueError: a crop larger than the image.
    """
    if crop > height or crop > width:
        raise ValueError(
            f"expected crop <= image size: got crop {crop} on {width}x{height}; to "
            "fix, pass a smaller crop"
        )
    return (height - crop) // 2, (width - crop) // 2


def _crop(img: np.ndarray | None, crop: int) -> np.ndarray | None:
    if img is None:
        return None
    r, c = crop_box(img.shape[0], img.shape[1], crop)
    return img[r : r + crop, c : c + crop]


def prepare_camera(
    rgb: np.ndarray | None,
    depth_m: np.ndarray | None = None,
    seg: np.ndarray | None = None,
    crop: int = 256,
    size: int | None = None,
):
    """Centre-crop and resize one camera's images (module docstring).

    Args:
        rgb: ``(H, W, 3)`` uint8 RGB, or None.
        depth_m: ``(H, W)`` depth [m], or None.
        seg: ``(H, W)`` integer class ids, or None.
        crop: side of the centre crop [px].
        size: output side [px] (None: ``crop``, no resize).

    Returns:
        ``(rgb (S, S, 3) uint8, depth (S, S) float32, seg (S, S) same dtype)``;
        None where the input was None.
    """
    size = crop if size is None else int(size)
    rgb_c, dep_c, seg_c = _crop(rgb, crop), _crop(depth_m, crop), _crop(seg, crop)
    if dep_c is not None:
        dep_c = np.ascontiguousarray(dep_c, dtype=np.float32)
    if size != crop:
        dim = (size, size)
        if rgb_c is not None:
            rgb_c = cv2.resize(rgb_c, dim, interpolation=cv2.INTER_AREA)
        if dep_c is not None:
            dep_c = cv2.resize(dep_c, dim, interpolation=cv2.INTER_NEAREST)
        if seg_c is not None:
            dt = seg_c.dtype
            small = seg_c.astype(np.uint8 if seg_c.max(initial=0) < 256 else np.int32)
            seg_c = cv2.resize(small, dim, interpolation=cv2.INTER_NEAREST).astype(dt)
    else:
        rgb_c = None if rgb_c is None else np.ascontiguousarray(rgb_c)
        seg_c = None if seg_c is None else np.ascontiguousarray(seg_c)
    return rgb_c, dep_c, seg_c


def seg_labels(seg: np.ndarray) -> np.ndarray:
    """Class ids as int64 training labels: ids >= 23 (or < 0) become -1 (ignored)."""
    s = np.asarray(seg).astype(np.int64)
    s[(s >= N_CLASSES) | (s < 0)] = -1
    return s
