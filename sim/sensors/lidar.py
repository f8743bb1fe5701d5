"""Ray-cast LiDAR: one full sweep from a site, points with classes.

Rays see geom groups ``LIDAR_GEOMGROUP`` (ground plane, dynamic actors and the static
collision primitives) and never the merged visual meshes, which are slow to ray-cast.
Hits on plane geoms (the ground) take their class from a ``GroundLabeler`` when one
is given, so road, sidewalk and terrain points are told apart although the rays
cannot see the flat visual surfaces.

Two casters give the same hits: ``"grid"`` (default) tests each geom only against
the rays of its angular footprint, with MuJoCo's formulas vectorised in numpy
(``sim.sensors.raygrid``); ``"multiray"`` is ``mj_multiRay``, every ray against
every geom, kept as the reference and as the fallback for models whose ray-visible
geoms include meshes, height fields or SDFs.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import mujoco
import numpy as np

from sim.sensors.ground import GroundLabeler
from sim.sensors.noise import add_gaussian
from sim.sensors.raygrid import RayGrid, ray_eligible
from sim.sensors.rayscene import RayScene
from sim.sensors.specs import SensorSpec
from worlds.semantics import LIDAR_GEOMGROUP

DEFAULT_THREADS = 1  # one env per core; mj_multiRay releases the GIL if you want 2
METHODS = ("grid", "multiray")
DEFAULT_METHOD = "grid"  # read when a Lidar is built without a method


def channel_elevations(spec: SensorSpec) -> np.ndarray:
    """``(channels,)`` channel elevations [rad], ``upper_fov`` down to ``lower_fov``."""
    if spec.channels == 1:
        return np.array([np.radians(spec.upper_fov)])
    return np.radians(np.linspace(spec.upper_fov, spec.lower_fov, spec.channels))


def ray_directions(spec: SensorSpec) -> np.ndarray:
    """Unit ray directions in the sensor frame (x forward, y left, z up).

    Channels run from ``upper_fov`` down to ``lower_fov``; each has
    ``points_per_channel`` azimuths ``2 pi k / N`` (k = 0 looks forward, increasing
    to the left).

    Returns:
        ``(channels * points_per_channel, 3)`` float64, channel-major.
    """
    el = channel_elevations(spec)
    az = 2.0 * np.pi * np.arange(spec.points_per_channel) / spec.points_per_channel
    ce, se = np.cos(el)[:, None], np.sin(el)[:, None]  # (C, 1)
    d = np.stack(
        [
            ce * np.cos(az)[None],
            ce * np.sin(az)[None],
            np.broadcast_to(se, (len(el), len(az))),
        ],
        axis=-1,
    )  # (C, P, 3)
    return np.ascontiguousarray(d.reshape(-1, 3))


def ground_classes(labeler: GroundLabeler, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``labeler.classify`` of the points ``(x, y)`` [m], from coordinate columns.

    The same cell arithmetic as ``GroundLabeler.classify`` on flat indices (a
    quarter of its cost for a sweep's ~25k ground points).

    Returns:
        ``(K,)`` int32 class ids.
    """
    rows, cols = labeler.grid.shape
    i = np.floor((x - labeler.origin[0]) / labeler.resolution).astype(np.int64)
    j = np.floor((y - labeler.origin[1]) / labeler.resolution).astype(np.int64)
    inside = (i >= 0) & (i < cols) & (j >= 0) & (j < rows)
    out = labeler.grid.ravel()[np.where(inside, j * cols + i, 0)].astype(np.int32)
    out[~inside] = labeler.default
    return out


class Lidar:
    """One LiDAR on a site of a compiled model.

    Args:
        model, data: the compiled model and its data.
        spec: the LiDAR spec.
        site_id: id of its site (``mount.site_name``).
        geom_class: ``(ngeom,)`` int32 class of every geom.
        exclude_body: body whose geoms the rays ignore (the ego chassis); -1 none.
        ground_labeler: labels hits on plane geoms; ``None`` keeps their own class.
        rng: noise generator.
        threads: ``"multiray"`` only: split the rays over this many threads
            (``mj_multiRay`` releases the GIL).
        scene: cast against this LiDAR-only copy of the model (synced before each
            sweep) instead of the full model.
        method: ``"grid"`` or ``"multiray"`` (see the module docstring); None:
            ``DEFAULT_METHOD``. ``"grid"`` falls back to ``"multiray"`` for a sweep
            whose ray-visible geoms include a type it cannot test.

    Raises:
        ValueError: an unknown method.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        spec: SensorSpec,
        site_id: int,
        geom_class: np.ndarray,
        exclude_body: int = -1,
        ground_labeler: GroundLabeler | None = None,
        rng: np.random.Generator | None = None,
        threads: int = DEFAULT_THREADS,
        scene: RayScene | None = None,
        method: str | None = None,
    ) -> None:
        method = DEFAULT_METHOD if method is None else method
        if method not in METHODS:
            raise ValueError(f"Lidar: expected method in {METHODS}: got {method!r}")
        self.method = method
        self.model, self.data, self.spec = model, data, spec
        self.scene = scene
        if scene is not None:
            geom_class = scene.geom_class
        self.site_id = site_id
        self.exclude_body = int(exclude_body)
        self.labeler = ground_labeler
        self.rng = rng
        self.geom_class = geom_class
        ray_model = scene.model if scene is not None else model
        self.is_plane = ray_model.geom_type == mujoco.mjtGeom.mjGEOM_PLANE
        self._planes = np.flatnonzero(self.is_plane)
        # classes by geom id, plus one entry (index ngeom) for rays without a hit
        self._class_table = np.append(geom_class, 0).astype(np.float32)
        self.dirs = ray_directions(spec)  # (N, 3) sensor frame
        self._dir_cols = [np.ascontiguousarray(self.dirs[:, i]) for i in range(3)]
        self.grid = RayGrid(channel_elevations(spec), spec.points_per_channel)
        n = len(self.dirs)
        self._world = np.empty((n, 3))
        self._geomid = np.empty(n, dtype=np.int32)
        self._dist = np.empty(n)
        self._group = np.array(LIDAR_GEOMGROUP, dtype=np.uint8)
        self.threads = max(1, int(threads))
        self._pool = None
        if self.threads > 1 and method == "multiray":
            self._pool = ThreadPoolExecutor(self.threads - 1)
        self.last_method = method  # the caster of the latest sweep
        self.last_pairs = 0  # (ray, geom) pairs the latest grid sweep tested

    def _ray_model(self) -> tuple[mujoco.MjModel, mujoco.MjData]:
        if self.scene is not None:
            return self.scene.model, self.scene.data
        return self.model, self.data

    def _cast(self, pnt: np.ndarray, lo: int, hi: int) -> None:
        m, d = self._ray_model()
        mujoco.mj_multiRay(
            m, d, pnt, self._world[lo:hi].ravel(), self._group, 1,
            self.exclude_body, self._geomid[lo:hi], self._dist[lo:hi], None, hi - lo,
            self.spec.range,
        )  # fmt: skip

    def _multiray(self, pnt: np.ndarray) -> None:
        n = len(self.dirs)
        if self._pool is None:
            self._cast(pnt, 0, n)
            return
        cuts = np.linspace(0, n, self.threads + 1).astype(int)
        futs = [
            self._pool.submit(self._cast, pnt, cuts[i], cuts[i + 1])
            for i in range(1, self.threads)
        ]
        self._cast(pnt, cuts[0], cuts[1])
        for f in futs:
            f.result()

    def _nearest(self, method: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Nearest hit of every ray within range.

        Returns:
            ``geom, dist``: ``(N,)`` int64 and float64. A ray hits iff ``dist <=
            range``: ``dist`` is then its distance [m] and ``geom`` the geom of the
            ray model; elsewhere ``geom`` is some id in ``[0, ngeom]``.
        """
        if self.scene is not None:
            self.scene.sync(self.data)
        m, d = self._ray_model()
        rot = self.data.site_xmat[self.site_id].reshape(3, 3)
        pnt = self.data.site_xpos[self.site_id].copy()
        method = self.method if method is None else method
        if method == "grid":
            eligible = ray_eligible(m, self._group, self.exclude_body)
            try:
                geom, dist = self.grid.cast(m, d, pnt, rot, eligible, self.spec.range)
            except ValueError:  # a mesh, height field or SDF: every ray, every geom
                method = "multiray"
            else:
                self.last_pairs = self.grid.last_pairs
                self.last_method = method
                return geom, dist
        self.last_method = method
        # (N, 3) world directions. einsum, not matmul: a BLAS call here wakes
        # OpenBLAS's worker threads, whose spin-wait then halves mj_multiRay's
        # speed on a 2-core machine (measured 92 -> 40 ms for 64 x 938 rays).
        np.einsum("ij,kj->ik", self.dirs, rot, out=self._world)
        self._multiray(pnt)
        g, r = self._geomid, self._dist
        ok = (g >= 0) & (r >= 0.0) & (r <= self.spec.range)
        return np.where(ok, g, m.ngeom).astype(np.int64), np.where(ok, r, np.inf)

    def cast(self, method: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Nearest hit of every ray at the current state, before noise and labels.

        Args:
            method: override this LiDAR's method for this call.

        Returns:
            ``geomid, dist``: ``(N,)`` int32 geom of the ray model (-1: no hit
            within range) and ``(N,)`` float64 distance [m] (-1 likewise).
        """
        geom, dist = self._nearest(method)
        hit = dist <= self.spec.range
        return np.where(hit, geom, -1).astype(np.int32), np.where(hit, dist, -1.0)

    def sweep(self) -> np.ndarray:
        """Cast one full sweep at the current state.

        Returns:
            ``(K, 4)`` float32 hits: x, y, z [m] in the sensor frame, class id,
            in ray order (channel-major).
        """
        geom, dist = self._nearest()
        ok = dist <= self.spec.range
        hit = np.flatnonzero(ok)
        if self.rng is not None and self.spec.noise_std > 0.0:
            noisy = add_gaussian(dist.take(hit), self.spec.noise_std, self.rng)
            dist[hit] = np.maximum(noisy, 0.0)
        cls = self._class_table.take(geom)
        if self.labeler is not None and len(self._planes):
            ground = geom == self._planes[0]
            for p in self._planes[1:]:
                ground |= geom == p
            ground = np.flatnonzero(ground & ok)
            if len(ground):
                rot = self.data.site_xmat[self.site_id].reshape(3, 3)
                pnt = self.data.site_xpos[self.site_id]
                r = dist.take(ground)
                xy = [pnt[i] + self.grid.dot(rot[i]).take(ground) * r for i in (0, 1)]
                cls[ground] = ground_classes(self.labeler, *xy)
        out = np.empty((len(dist), 4), dtype=np.float32)
        with np.errstate(invalid="ignore", over="ignore"):  # rows of misses: dropped
            for i in range(3):
                np.multiply(self._dir_cols[i], dist, out=out[:, i], casting="unsafe")
        out[:, 3] = cls
        return out.take(hit, axis=0)

    def close(self) -> None:
        """Stop the worker threads."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None
