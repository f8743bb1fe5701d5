"""TF21's LiDAR 2-bin histogram (TransFuser 2021's ``lidar_to_histogram_features``).

Points come in the collector's LiDAR frame (x forward, y left, z up [m], the
sensor at (1.3, 0, 2.5) m on the ego, yaw 0; ``policy.data.layout``). They are put
in TF's ego frame, ``x`` to the right and ``y`` **backward** (TF's waypoint frame
before its flip): ``x_tf = -y_left``, ``y_tf = -x_forward``, and binned as TF21:

* x edges ``linspace(-32, 33, 257)`` (65 m over 256 bins, 0.254 m/bin, as written),
* y edges ``linspace(-32, 0, 257)`` (the 32 m ahead, 0.125 m/bin),
* "below" ``z <= -2.0`` and "above" ``z > -2.0`` in the LiDAR frame (about 0.5 m
  above the ground), no height cap,
* counts clipped at 5 and divided by 5; channels ``[below, above]``.

Output ``(2, 256, 256)`` float32 indexed ``[channel, x bin, y bin]`` (TF's
``histogramdd`` order then ``transpose(2, 0, 1)``). A point at the right edge of
the last bin counts in it (``histogramdd``'s rule).
"""

from __future__ import annotations

import numpy as np

X_RANGE = (-32.0, 33.0)  # [m] TF21's lateral edges
Y_RANGE = (-32.0, 0.0)  # [m] TF21's longitudinal edges (y backward: ahead < 0)
N_BINS = 256
SPLIT_Z = -2.0  # [m] LiDAR frame: below / above
HIST_MAX = 5  # counts per pixel


def tf_frame(points: np.ndarray) -> np.ndarray:
    """``(N, >=3)`` LiDAR-frame points -> ``(N, 3)`` TF frame (x right, y back, z)."""
    p = np.asarray(points, dtype=np.float32)
    return np.stack([-p[:, 1], -p[:, 0], p[:, 2]], axis=1)


def _bin(v: np.ndarray, lo: float, hi: float, n: int) -> np.ndarray:
    """Bin index of each value, -1 outside ``[lo, hi]`` (the last edge included)."""
    idx = np.floor((v - lo) * (n / (hi - lo))).astype(np.int64)
    idx[v == hi] = n - 1
    idx[(v < lo) | (v > hi)] = -1
    return idx


def histogram_counts(points: np.ndarray) -> np.ndarray:
    """Raw clipped counts ``(2, 256, 256)`` uint8 in 0..5 (``lidar_to_histogram`` x 5).

    Args:
        points: ``(N, >=3)`` float LiDAR-frame points [m].
    """
    out = np.zeros((2, N_BINS, N_BINS), dtype=np.uint8)
    if len(points) == 0:
        return out
    q = tf_frame(points)
    ix = _bin(q[:, 0], *X_RANGE, N_BINS)
    iy = _bin(q[:, 1], *Y_RANGE, N_BINS)
    ok = (ix >= 0) & (iy >= 0)
    above = (q[:, 2] > SPLIT_Z).astype(np.int64)
    flat = (above[ok] * N_BINS + ix[ok]) * N_BINS + iy[ok]
    counts = np.bincount(flat, minlength=2 * N_BINS * N_BINS)
    np.minimum(counts, HIST_MAX, out=counts)
    return counts.reshape(2, N_BINS, N_BINS).astype(np.uint8)


def lidar_to_histogram(points: np.ndarray) -> np.ndarray:
    """TF21's 2-bin histogram of a LiDAR sweep (module docstring).

    Args:
        points: ``(N, >=3)`` LiDAR-frame points [m] (a 4th column is ignored).

    Returns:
        ``(2, 256, 256)`` float32 in [0, 1]: ``[below, above]``.
    """
    return histogram_counts(points).astype(np.float32) / np.float32(HIST_MAX)
