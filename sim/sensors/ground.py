"""Ground labels from the road map: which class (road, sidewalk, ...) lies at (x, y).

LiDAR rays see the flat ground plane, not the visual-only road and sidewalk meshes
drawn on it (see ``worlds.semantics``: those are in group 1). ``GroundLabeler``
rasterises the road map's ``Surface`` polygons once onto a grid, so a ground hit gets
the class of the surface under it in one table lookup.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import cv2
import numpy as np

from worlds.roadmap import RoadMap, Surface
from worlds.semantics import SemanticClass

_SHIFT = 4  # cv2.fillPoly sub-pixel bits: vertices at 1/16 of a cell
MAX_CELLS = 64_000_000  # grid cells (uint8, i.e. 64 MB) before the grid coarsens


class GroundLabeler:
    """A class grid painted from ground surfaces.

    Surfaces are painted in list order, so a later surface wins where two overlap
    (e.g. lane markings painted after the road they lie on). Both "ribbon" and "fan"
    outlines are simple polygons in their vertex order, so both are filled as given.

    Args:
        surfaces: the road map's ``surfaces``.
        resolution: grid cell size [m] (0.25 m default; coarsened if the grid would
            exceed ``MAX_CELLS``).
        default: class outside every surface (22 TERRAIN).
        margin: grid border around the surfaces' bounding box [m].

    Attributes:
        grid: ``(rows, cols)`` uint8 class ids; row i covers
            ``y in [y0 + i res, y0 + (i + 1) res)``, column j likewise in x.
        origin: ``(x0, y0)`` [m] of the grid corner.
        resolution: cell size [m].
    """

    def __init__(
        self,
        surfaces: Sequence[Surface],
        resolution: float = 0.25,
        default: int = SemanticClass.TERRAIN,
        margin: float = 1.0,
    ) -> None:
        if not resolution > 0.0:
            raise ValueError(f"expected resolution > 0 m: got {resolution!r}")
        self.default = int(default)
        polys = [np.asarray(s.polygon, dtype=np.float64)[:, :2] for s in surfaces]
        polys = [p for p in polys if len(p) >= 3]
        if not polys:
            self.origin = np.zeros(2)
            self.resolution = float(resolution)
            self.grid = np.full((1, 1), self.default, dtype=np.uint8)
            return
        allp = np.concatenate(polys)
        lo = allp.min(0) - margin
        hi = allp.max(0) + margin
        span = hi - lo
        cells = span[0] * span[1] / resolution**2
        if cells > MAX_CELLS:
            resolution = resolution * math.sqrt(cells / MAX_CELLS)
        self.origin = lo
        self.resolution = float(resolution)
        cols, rows = np.ceil(span / resolution).astype(int) + 1
        self.grid = np.full((rows, cols), self.default, dtype=np.uint8)
        scale = (1 << _SHIFT) / resolution
        for s in surfaces:
            p = np.asarray(s.polygon, dtype=np.float64)[:, :2]
            if len(p) < 3:
                continue
            # cv2 puts pixel j's centre at coordinate j: shift by half a cell.
            q = np.rint((p - lo) * scale - (1 << (_SHIFT - 1))).astype(np.int32)
            cv2.fillPoly(self.grid, [q], int(s.cls), lineType=cv2.LINE_8, shift=_SHIFT)

    @classmethod
    def from_roadmap(cls, road_map: RoadMap, **kwargs) -> GroundLabeler:
        """Build from ``road_map.surfaces``; keyword arguments as the constructor."""
        return cls(road_map.surfaces, **kwargs)

    def classify(self, xy: np.ndarray) -> np.ndarray:
        """Class of the ground at world points.

        Args:
            xy: ``(K, 2)`` (or ``(K, 3)``, z ignored) positions [m].

        Returns:
            ``(K,)`` int32 class ids; ``default`` outside the grid.
        """
        p = np.asarray(xy, dtype=np.float64).reshape(-1, np.shape(xy)[-1])[:, :2]
        ij = np.floor((p - self.origin) / self.resolution).astype(np.int64)  # (K, 2)
        rows, cols = self.grid.shape
        inside = (
            (ij[:, 0] >= 0) & (ij[:, 0] < cols) & (ij[:, 1] >= 0) & (ij[:, 1] < rows)
        )
        out = np.full(len(p), self.default, dtype=np.int32)
        out[inside] = self.grid[ij[inside, 1], ij[inside, 0]]
        return out
