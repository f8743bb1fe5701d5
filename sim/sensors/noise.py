"""Sensor noise: one Gaussian stream per sensor, seeded from the suite seed and id."""

from __future__ import annotations

import zlib

import numpy as np


def sensor_rng(seed: int, sensor_id: str) -> np.random.Generator:
    """A generator that depends only on ``seed`` and ``sensor_id`` (stable across runs).

    The id is hashed with CRC-32 (not Python's salted ``hash``), so two sensors of one
    suite draw independent streams, and adding a sensor leaves the others unchanged.
    """
    return np.random.default_rng(
        [int(seed) & 0xFFFFFFFF, zlib.crc32(sensor_id.encode())]
    )


def add_gaussian(
    x: np.ndarray, std: float, rng: np.random.Generator, out_dtype=None
) -> np.ndarray:
    """Return ``x + N(0, std)`` (``x`` itself when ``std == 0``: no draw, exact values).

    Args:
        x: values of any shape.
        std: standard deviation, in the units of ``x``.
        rng: the sensor's generator.
        out_dtype: dtype of the result (default: ``x``'s; integers are rounded and
            clipped to their range, e.g. uint8 images).
    """
    if std == 0.0:
        return x
    dtype = np.dtype(out_dtype or x.dtype)
    y = x.astype(np.float64) + rng.normal(0.0, std, size=np.shape(x))
    if np.issubdtype(dtype, np.integer):
        info = np.iinfo(dtype)
        y = np.clip(np.rint(y), info.min, info.max)
    return y.astype(dtype)
