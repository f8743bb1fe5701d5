"""An occupancy raster of the town on a regular grid, for placing scenery.

Each cell holds bit flags saying what covers it (road, sidewalk, building, ...);
placement code asks whether a footprint touches any forbidden flag and marks the
cells it takes.
"""

from __future__ import annotations

import cv2
import numpy as np

ROAD = 1  # ground-level road, junction and lane areas
SIDEWALK = 2
ELEVATED = 4  # footprint of elevated roads (nothing may stand under a deck)
WATER = 8
BUILDING = 16
PROP = 32  # poles, trunks, signals
JUNCTION = 64  # junction areas, dilated (keep street furniture out)
FIELD = 128

_SHIFT = 2  # cv2 fixed-point bits: quarter-cell vertex precision


class Raster:
    """Bit-flag occupancy grid over ``bounds``.

    Args:
        bounds: ``(xmin, ymin, xmax, ymax)`` [m].
        res: cell size [m].
    """

    def __init__(self, bounds: tuple[float, float, float, float], res: float = 0.5):
        self.res = float(res)
        self.x0, self.y0 = float(bounds[0]), float(bounds[1])
        w = int(np.ceil((bounds[2] - bounds[0]) / res)) + 1
        h = int(np.ceil((bounds[3] - bounds[1]) / res)) + 1
        self.grid = np.zeros((h, w), dtype=np.uint8)

    def _pix(self, xy: np.ndarray) -> np.ndarray:
        p = (np.asarray(xy, dtype=np.float64)[..., :2] - (self.x0, self.y0)) / self.res
        return np.round(p * (1 << _SHIFT)).astype(np.int32)

    def fill(self, polygon: np.ndarray, flag: int) -> None:
        """Mark the cells of a polygon ``(K, 2+)`` with ``flag``."""
        pix = self._pix(polygon)
        h, w = self.grid.shape
        lo = np.maximum((pix.min(axis=0) >> _SHIFT) - 1, 0)
        hi = np.minimum((pix.max(axis=0) >> _SHIFT) + 2, (w, h))
        if np.any(hi <= lo):
            return
        sub = self.grid[lo[1] : hi[1], lo[0] : hi[0]]
        mask = np.zeros_like(sub)
        cv2.fillPoly(mask, [pix - (lo << _SHIFT)], 1, shift=_SHIFT)
        sub |= mask * np.uint8(flag)

    def fill_many(self, polygons: list[np.ndarray], flag: int) -> None:
        """Mark several polygons at once (each filled separately)."""
        mask = np.zeros_like(self.grid)
        for poly in polygons:
            cv2.fillPoly(mask, [self._pix(poly)], 1, shift=_SHIFT)
        self.grid |= mask * np.uint8(flag)

    def hits(self, polygon: np.ndarray, flags: int) -> bool:
        """True if the polygon ``(K, 2+)`` touches a cell with any of ``flags``.

        Footprints outside the grid count as hitting (nothing is placed there).
        """
        pix = self._pix(polygon)
        lo = (pix.min(axis=0) >> _SHIFT) - 1
        hi = (pix.max(axis=0) >> _SHIFT) + 2
        h, w = self.grid.shape
        if lo[0] < 0 or lo[1] < 0 or hi[0] > w or hi[1] > h:
            return True
        sub = self.grid[lo[1] : hi[1], lo[0] : hi[0]]
        mask = np.zeros_like(sub)
        local = pix - (lo << _SHIFT)
        cv2.fillPoly(mask, [local], 1, shift=_SHIFT)
        return bool(((sub & np.uint8(flags)) * mask).any())

    def at(self, xy: np.ndarray) -> np.ndarray:
        """Flags at points ``(K, 2+)``: ``(K,)`` uint8 (0 outside the grid)."""
        p = np.asarray(xy, dtype=np.float64).reshape(-1, np.shape(xy)[-1])
        ij = np.round((p[:, :2] - (self.x0, self.y0)) / self.res).astype(np.int64)
        h, w = self.grid.shape
        ok = (ij[:, 0] >= 0) & (ij[:, 0] < w) & (ij[:, 1] >= 0) & (ij[:, 1] < h)
        out = np.zeros(len(p), dtype=np.uint8)
        out[ok] = self.grid[ij[ok, 1], ij[ok, 0]]
        return out

    def dilate(self, flag: int, radius: float, into: int | None = None) -> None:
        """Grow the cells of ``flag`` by ``radius`` [m], marking them ``into``."""
        k = 2 * int(np.ceil(radius / self.res)) + 1
        src = ((self.grid & np.uint8(flag)) > 0).astype(np.uint8)
        grown = cv2.dilate(src, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
        self.grid |= grown * np.uint8(flag if into is None else into)
