"""The ego's sensor suite at run time: every spec's reading, refreshed at its rate."""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np

from sim.sensors.camera import Camera
from sim.sensors.ground import GroundLabeler
from sim.sensors.lidar import DEFAULT_THREADS, Lidar
from sim.sensors.mount import (
    camera_groups,
    camera_name,
    camera_quat,
    check_unique_ids,
    sensor_names,
    site_name,
)
from sim.sensors.navigation import Gnss, Imu, Speedometer
from sim.sensors.noise import add_gaussian, sensor_rng
from sim.sensors.specs import (
    CAMERA_DEPTH,
    CAMERA_RGB,
    CAMERA_SEG,
    GNSS,
    IMU,
    SPEEDOMETER,
    SensorSpec,
)
from worlds.errors import InvalidSensorConfigError
from worlds.roadmap import GeoReference

_EPS = 1e-6  # [s] slack on refresh times (reads at float multiples of the step)


class _Schedule:
    """CARLA-like refresh: due on the first read, then once per period."""

    def __init__(self, period: float) -> None:
        self.period = period
        self.next_due: float | None = None
        self.last_t = -math.inf

    def due(self, t: float) -> bool:
        if t < self.last_t - _EPS:  # time went back: a new episode on the same data
            self.next_due = None
        self.last_t = t
        if self.next_due is None or self.period == 0.0:
            self.next_due = t + self.period
            return True
        if t + _EPS < self.next_due:
            return False
        while self.next_due <= t + _EPS:
            self.next_due += self.period
        return True


def _geom_classes(model: mujoco.MjModel) -> np.ndarray:
    if model.nuser_geom < 1:
        return np.zeros(model.ngeom, dtype=np.int32)
    return model.geom_user[:, 0].astype(np.int32)


class SensorSuite:
    """Reads every sensor of the ego's specs from a compiled model.

    Build it after ``mount_sensors(car.mount, specs)`` and compiling; it looks the
    elements up by ``prefix + name``. It builds one renderer per distinct camera
    (about 0.3 s each) and may enlarge ``model.vis.global_.offwidth/offheight`` to
    fit the images.

    Readings (``read``), by sensor id:

    | type | dtype | shape | content |
    | --- | --- | --- | --- |
    | sensor.camera.rgb | uint8 | (H, W, 3) | RGB, top row first |
    | sensor.camera.depth | float32 | (H, W) | planar z-depth [m]; sky 1000 m |
    | sensor.camera.semantic_segmentation | int32 | (H, W) | class ids; sky 13 |
    | sensor.lidar.ray_cast(_semantic) | float32 | (N, 4) | x, y, z [m], class |
    | sensor.other.gnss | float64 | (3,) | lat [deg], lon [deg], alt [m] |
    | sensor.other.imu | float64 | (7,) | accel [m/s^2], gyro [rad/s], compass [rad] |
    | sensor.speedometer | float64 | (1,) | forward speed [m/s] |

    Depth is exact planar depth (one RGB + depth pass; cameras render with a far
    plane of 100 km so the skybox lies beyond everything), capped at 1000 m, which
    is also what sky pixels read (CARLA's depth range).

    Args:
        model, data: the compiled model and its data (read, never stepped here).
        specs: the mounted specs.
        prefix: PyMJCF namescope of the car (``"ego/"``); ``""`` for raw XML.
        geo: GNSS geo-reference (``RoadMap.geo``); default lat = lon = 0.
        ground_labeler: labels LiDAR hits on the ground plane; ``None`` keeps the
            plane's own class.
        exclude_body: body the LiDAR rays ignore (the ego chassis); -1 none.
        seed: noise seed; each sensor draws from ``sensor_rng(seed, id)``.
        cull_distance: camera culling distance for static visual geoms [m].
        ray_scene: a ``RayScene`` (LiDAR-only copy of the model) for LiDAR rays.
        fog: cameras draw the model's fog in RGB (weather; see
            ``sim.weather``); depth and segmentation are unaffected.
        rgb_filter: ``f(rgb, rng) -> rgb`` applied to every fresh RGB frame before
            its noise (e.g. ``sim.sensors.rain.RainOverlay``), drawing from the RGB
            sensor's noise generator; None for none.

    Raises:
        InvalidSensorConfigError: duplicate ids, or a spec whose elements are not in
            the model (``mount_sensors`` not called, or another prefix).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        specs: Sequence[SensorSpec],
        prefix: str = "ego/",
        geo: GeoReference | None = None,
        ground_labeler: GroundLabeler | None = None,
        exclude_body: int = -1,
        seed: int = 0,
        cull_distance: float = 120.0,
        ray_scene=None,
        fog: bool = False,
        rgb_filter=None,
    ) -> None:
        self.model, self.data = model, data
        self.rgb_filter = rgb_filter
        self.specs = tuple(specs)
        check_unique_ids(self.specs)
        self.prefix = prefix
        self.geo = geo or GeoReference()
        self.seed = int(seed)
        self._rngs = {s.id: sensor_rng(self.seed, s.id) for s in self.specs}
        self._sched = {s.id: _Schedule(s.period) for s in self.specs}
        self._latest: dict[str, np.ndarray] = {}
        self._by_id = {s.id: s for s in self.specs}
        geom_class = _geom_classes(model)
        self._cameras: list[tuple[Camera, list[SensorSpec]]] = []
        self._others: list[tuple[SensorSpec, object]] = []
        try:
            groups = camera_groups(self.specs)
            if groups:
                self._fit_offscreen(groups)
            for group in groups:
                cid = self._camera_id(group)
                cam = Camera(
                    model, data, cid, group[0].width, group[0].height, geom_class,
                    cull_distance, fog,
                )  # fmt: skip
                self._cameras.append((cam, group))
            for s in self.specs:
                if s.is_camera:
                    continue
                site = self._id(mujoco.mjtObj.mjOBJ_SITE, site_name(s))
                rng = self._rngs[s.id]
                if s.is_lidar:
                    reader = Lidar(
                        model, data, s, site, geom_class, exclude_body,
                        ground_labeler, rng, DEFAULT_THREADS, ray_scene,
                    )  # fmt: skip
                elif s.type == GNSS:
                    reader = Gnss(data, s, site, self.geo, rng)
                elif s.type == IMU:
                    acc, gyro = (prefix + n for n in sensor_names(s))
                    self._id(mujoco.mjtObj.mjOBJ_SENSOR, sensor_names(s)[0])
                    reader = Imu(model, data, s, site, acc, gyro, rng)
                else:
                    assert s.type == SPEEDOMETER
                    self._id(mujoco.mjtObj.mjOBJ_SENSOR, sensor_names(s)[0])
                    reader = Speedometer(
                        model, data, s, prefix + sensor_names(s)[0], rng
                    )
                self._others.append((s, reader))
        except BaseException:
            self.close()
            raise

    def _id(self, objtype: mujoco.mjtObj, name: str) -> int:
        i = mujoco.mj_name2id(self.model, objtype, self.prefix + name)
        if i < 0:
            kind = mujoco.mjtObj(objtype).name.removeprefix("mjOBJ_").lower()
            raise InvalidSensorConfigError(
                f"expected {kind} {self.prefix + name!r} in the model: got none; to "
                "fix, call mount_sensors(car.mount, specs) with these specs before "
                "compiling, and pass the car's namescope as prefix "
                f"(now {self.prefix!r})"
            )
        return i

    def _camera_id(self, group: list[SensorSpec]) -> int:
        """The camera ``mount_sensors`` made for this group.

        It is named after the first id of its group in the mounted specs; this
        suite's specs may be a subset, so try every id, then match by pose.
        """
        for s in group:
            i = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA,
                                  self.prefix + camera_name(s))  # fmt: skip
            if i >= 0 and self._camera_matches(i, group[0]):
                return i
        for i in range(self.model.ncam):
            name = mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_CAMERA, i) or ""
            if name.startswith(self.prefix + "cam_") and self._camera_matches(
                i, group[0]
            ):
                return i
        return self._id(mujoco.mjtObj.mjOBJ_CAMERA, camera_name(group[0]))  # raises

    def _camera_matches(self, cam_id: int, spec: SensorSpec) -> bool:
        m = self.model
        q = np.array(camera_quat(spec))
        same_q = min(
            np.abs(m.cam_quat[cam_id] - q).max(), np.abs(m.cam_quat[cam_id] + q).max()
        )
        return bool(
            np.allclose(m.cam_pos[cam_id], [spec.x, spec.y, spec.z], atol=1e-6)
            and same_q < 1e-6
            and abs(m.cam_fovy[cam_id] - spec.fovy) < 1e-6
        )

    def _fit_offscreen(self, groups: list[list[SensorSpec]]) -> None:
        g = self.model.vis.global_
        g.offwidth = max(g.offwidth, *(grp[0].width for grp in groups))
        g.offheight = max(g.offheight, *(grp[0].height for grp in groups))

    # ------------------------------------------------------------------ reading
    def read(self, t: float) -> dict[str, np.ndarray]:
        """Latest reading of every sensor at simulated time ``t`` [s].

        A sensor refreshes (from the current ``data``) when its period has elapsed
        since its last refresh (every read if ``rate_hz`` is 0); otherwise its
        previous reading is returned again, as CARLA's ``sensor_tick`` does.

        Returns:
            ``{sensor id: array}`` (see the class docstring for dtypes and shapes).
            The arrays are fresh on refresh; do not modify them in place.
        """
        for cam, group in self._cameras:
            due = [s for s in group if self._sched[s.id].due(t)]
            if not due:
                continue
            types = {s.type for s in due}
            rgb, depth, seg = cam.render(
                rgb=CAMERA_RGB in types,
                depth=CAMERA_DEPTH in types,
                seg=CAMERA_SEG in types,
            )
            for s in due:
                rng = self._rngs[s.id]
                if s.type == CAMERA_RGB:
                    img = rgb if self.rgb_filter is None else self.rgb_filter(rgb, rng)
                    self._latest[s.id] = add_gaussian(img, s.noise_std, rng)
                elif s.type == CAMERA_DEPTH:
                    d = add_gaussian(depth, s.noise_std, rng)
                    self._latest[s.id] = np.maximum(d, 0.0) if s.noise_std else d
                else:
                    self._latest[s.id] = seg
        for s, reader in self._others:
            if self._sched[s.id].due(t):
                self._latest[s.id] = reader.sweep() if s.is_lidar else reader.read()
        return dict(self._latest)

    def reset(self, seed: int | None = None) -> None:
        """Start a new episode on the same model without rebuilding renderers.

        Clears the latest readings and refresh schedules, and re-seeds every
        sensor's noise stream (``seed`` or the suite's seed). Cheaper than a new
        suite, which builds one renderer per camera (about 0.3 s each).
        """
        if seed is not None:
            self.seed = int(seed)
        self._rngs = {s.id: sensor_rng(self.seed, s.id) for s in self.specs}
        self._sched = {s.id: _Schedule(s.period) for s in self.specs}
        self._latest = {}
        for s, reader in self._others:
            reader.rng = self._rngs[s.id]

    def camera_intrinsics(self, sensor_id: str) -> np.ndarray:
        """Pinhole matrix of a camera sensor.

        ``fx = fy = W / (2 tan(fov / 2))``, ``cx = W / 2``, ``cy = H / 2``, in
        continuous pixel coordinates (pixel column ``j`` spans ``[j, j + 1)``, its
        centre at ``j + 0.5``; rows top-down). A point at camera-frame ``(X right,
        Y down, Z forward)`` images at ``u = fx X / Z + cx``, ``v = fy Y / Z + cy``.

        Returns:
            ``(3, 3)`` float64 K.

        Raises:
            InvalidSensorConfigError: ``sensor_id`` is not a camera of the suite.
        """
        s = self._by_id.get(sensor_id)
        if s is None or not s.is_camera:
            cams = [x.id for x in self.specs if x.is_camera]
            raise InvalidSensorConfigError(
                f"expected a camera sensor id in {cams}: got {sensor_id!r}; to fix, "
                "pass the id of a camera spec"
            )
        f = s.width / (2.0 * math.tan(math.radians(s.fov) / 2.0))
        return np.array(
            [[f, 0.0, s.width / 2.0], [0.0, f, s.height / 2.0], [0.0, 0.0, 1.0]]
        )

    def close(self) -> None:
        """Free renderers, GL contexts and LiDAR threads (idempotent)."""
        for cam, _ in self._cameras:
            cam.close()
        self._cameras = []
        for s, reader in self._others:
            if s.is_lidar:
                reader.close()
        self._others = []

    def __enter__(self) -> SensorSuite:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown
            pass
