"""Ray-cast LiDAR: one full sweep of ``mj_multiRay`` from a site, points with classes.

Rays see geom groups ``LIDAR_GEOMGROUP`` (ground plane, dynamic actors and the static
collision primitives) and never the merged visual meshes, which are slow to ray-cast
(RENDERING.md §5). Hits on plane geoms (the ground) take their class from a
``GroundLabeler`` when one is given, so road, sidewalk and terrain points are told
apart although the rays cannot see the flat visual surfaces.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import mujoco
import numpy as np

from sim.semantics import LIDAR_GEOMGROUP
from sim.sensors.ground import GroundLabeler
from sim.sensors.noise import add_gaussian
from sim.sensors.rayscene import RayScene
from sim.sensors.specs import SensorSpec

DEFAULT_THREADS = 1  # one env per core; mj_multiRay releases the GIL if you want 2


def ray_directions(spec: SensorSpec) -> np.ndarray:
    """Unit ray directions in the sensor frame (x forward, y left, z up).

    Channels run from ``upper_fov`` down to ``lower_fov``; each has
    ``points_per_channel`` azimuths ``2 pi k / N`` (k = 0 looks forward, increasing
    to the left).

    Returns:
        ``(channels * points_per_channel, 3)`` float64, channel-major.
    """
    if spec.channels == 1:
        el = np.array([np.radians(spec.upper_fov)])
    else:
        el = np.radians(np.linspace(spec.upper_fov, spec.lower_fov, spec.channels))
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
        threads: split the rays over this many threads (``mj_multiRay`` releases
            the GIL).
        scene: cast against this LiDAR-only copy of the model (synced before each
            sweep) instead of the full model: rays then cost about half in a town.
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
    ) -> None:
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
        self.dirs = ray_directions(spec)  # (N, 3) sensor frame
        n = len(self.dirs)
        self._world = np.empty((n, 3))
        self._geomid = np.empty(n, dtype=np.int32)
        self._dist = np.empty(n)
        self._group = np.array(LIDAR_GEOMGROUP, dtype=np.uint8)
        self.threads = max(1, int(threads))
        self._pool = ThreadPoolExecutor(self.threads - 1) if self.threads > 1 else None

    def _cast(self, pnt: np.ndarray, lo: int, hi: int) -> None:
        m, d = (
            (self.scene.model, self.scene.data)
            if self.scene is not None
            else (self.model, self.data)
        )
        mujoco.mj_multiRay(
            m, d, pnt, self._world[lo:hi].ravel(), self._group, 1,
            self.exclude_body, self._geomid[lo:hi], self._dist[lo:hi], None, hi - lo,
            self.spec.range,
        )  # fmt: skip

    def sweep(self) -> np.ndarray:
        """Cast one full sweep at the current state.

        Returns:
            ``(K, 4)`` float32 hits: x, y, z [m] in the sensor frame, class id.
        """
        if self.scene is not None:
            self.scene.sync(self.data)
        rot = self.data.site_xmat[self.site_id].reshape(3, 3)
        pnt = self.data.site_xpos[self.site_id].copy()
        # (N, 3) world directions. einsum, not matmul: a BLAS call here wakes
        # OpenBLAS's worker threads, whose spin-wait then halves mj_multiRay's speed
        # on a 2-core machine (measured 92 -> 40 ms for 64 x 938 rays).
        np.einsum("ij,kj->ik", self.dirs, rot, out=self._world)
        n = len(self.dirs)
        if self._pool is None:
            self._cast(pnt, 0, n)
        else:
            cuts = np.linspace(0, n, self.threads + 1).astype(int)
            futs = [
                self._pool.submit(self._cast, pnt, cuts[i], cuts[i + 1])
                for i in range(1, self.threads)
            ]
            self._cast(pnt, cuts[0], cuts[1])
            for f in futs:
                f.result()
        hit = (
            (self._geomid >= 0) & (self._dist >= 0.0) & (self._dist <= self.spec.range)
        )
        dist = self._dist[hit]
        gid = self._geomid[hit]
        if self.rng is not None and self.spec.noise_std > 0.0:
            dist = np.maximum(add_gaussian(dist, self.spec.noise_std, self.rng), 0.0)
        cls = self.geom_class[gid]
        if self.labeler is not None:
            ground = self.is_plane[gid]
            if ground.any():
                w = pnt + self._world[hit][ground] * dist[ground, None]  # (G, 3)
                cls = cls.copy()
                cls[ground] = self.labeler.classify(w[:, :2])
        out = np.empty((len(dist), 4), dtype=np.float32)
        out[:, :3] = self.dirs[hit] * dist[:, None]
        out[:, 3] = cls
        return out

    def close(self) -> None:
        """Stop the worker threads."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None
