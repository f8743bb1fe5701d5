"""Depth helpers: MuJoCo reverse-Z linearisation and CARLA's 24-bit depth encoding."""

from __future__ import annotations

import mujoco
import numpy as np

CARLA_FAR = 1000.0  # [m] CARLA's depth range: 24-bit code 2^24 - 1
SKY_DEPTH = CARLA_FAR  # [m] what sky pixels read in our depth images
_CODE_MAX = float(256**3 - 1)


def clip_planes(model: mujoco.MjModel) -> tuple[float, float]:
    """Near and far clipping distances ``(znear, zfar)`` [m] of a model's cameras."""
    extent = model.stat.extent
    return model.vis.map.znear * extent, model.vis.map.zfar * extent


def linearize_depth(buffer: np.ndarray, znear: float, zfar: float) -> np.ndarray:
    """Turn a reverse-Z depth buffer (``mjDEPTH_ZEROFAR``) into planar depth [m].

    MuJoCo 4 renders with reverse Z: 1 at the near plane, 0 at the far plane. Its
    projection, in float32 as ``glFrustum`` forms it, is inverted exactly as
    ``mujoco.Renderer`` does: ``depth = d / (z + c)`` with
    ``c = 0.5 (f + n) / (f - n) - 0.5`` and ``d = f n / (f - n)``.

    Args:
        buffer: ``(H, W)`` float32 values from ``mjr_readPixels``.
        znear: near clip distance [m] (``clip_planes``).
        zfar: far clip distance [m] the frame was rendered with.

    Returns:
        ``(H, W)`` float32 planar depth [m] (z along the optical axis); the far plane
        (empty pixels) reads ``zfar``.
    """
    f, n = np.float32(zfar), np.float32(znear)
    c = np.float32(-0.5) * (-(f + n) / (f - n)) - np.float32(0.5)
    d = np.float32(-0.5) * (-(np.float32(2) * f * n) / (f - n))
    return (float(d) / (buffer.astype(np.float64) + float(c))).astype(np.float32)


def carla_depth_encode(depth_m: np.ndarray) -> np.ndarray:
    """Encode planar depth as CARLA's depth-camera RGB image.

    ``code = round(depth / 1000 m * (256^3 - 1))`` split into ``R + 256 G + 256^2 B``.

    Args:
        depth_m: ``(H, W)`` depth [m]; clipped to [0, 1000].

    Returns:
        ``(H, W, 3)`` uint8 RGB.
    """
    d = np.clip(np.asarray(depth_m, dtype=np.float64), 0.0, CARLA_FAR)
    code = np.rint(d / CARLA_FAR * _CODE_MAX).astype(np.uint32)  # (H, W)
    out = np.empty((*code.shape, 3), dtype=np.uint8)
    out[..., 0] = code & 0xFF
    out[..., 1] = (code >> 8) & 0xFF
    out[..., 2] = (code >> 16) & 0xFF
    return out


def carla_depth_decode(rgb: np.ndarray) -> np.ndarray:
    """Decode CARLA's depth RGB image: ``(R + 256 G + 256^2 B) / (256^3 - 1) * 1000``.

    Args:
        rgb: ``(H, W, 3)`` uint8 RGB.

    Returns:
        ``(H, W)`` float64 depth [m] (float64 so that an encode/decode round trip
        stays within one code step, 1000 / (2^24 - 1) m, up to 1000 m).
    """
    c = np.asarray(rgb).astype(np.float64)
    code = c[..., 0] + 256.0 * c[..., 1] + 65536.0 * c[..., 2]
    return code / _CODE_MAX * CARLA_FAR
