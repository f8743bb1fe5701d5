"""Sensor specs: what an agent asks for, as frozen, validated data (CARLA-named types).

A ``SensorSpec`` names a sensor type, an id, a mount pose on the ego and the type's
parameters. One class serves every type (as CARLA's sensor dicts do); fields that do
not apply to a type keep their defaults and are left out of ``to_dict``.

Mount frame: the ego's mount body, origin at the bounding-box centre at ground level,
x forward, y left, z up (right-handed). Angles are degrees: yaw turns left
(counter-clockwise seen from above), pitch tilts the sensor up, roll turns it about
its forward axis (right-handed). CARLA dicts are left-handed; ``from_carla`` converts
``y -> -y`` and ``yaw -> -yaw``.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from worlds.errors import InvalidSensorConfigError

CAMERA_RGB = "sensor.camera.rgb"
CAMERA_DEPTH = "sensor.camera.depth"
CAMERA_SEG = "sensor.camera.semantic_segmentation"
LIDAR = "sensor.lidar.ray_cast"
LIDAR_SEMANTIC = "sensor.lidar.ray_cast_semantic"
GNSS = "sensor.other.gnss"
IMU = "sensor.other.imu"
SPEEDOMETER = "sensor.speedometer"

CAMERA_TYPES = (CAMERA_RGB, CAMERA_DEPTH, CAMERA_SEG)
LIDAR_TYPES = (LIDAR, LIDAR_SEMANTIC)
SENSOR_TYPES = (*CAMERA_TYPES, *LIDAR_TYPES, GNSS, IMU, SPEEDOMETER)

# Default mount positions [m] in the vehicle frame: the paper's rig (its code's
# x13 agent: cameras at (1.3, 0, 2.3), LiDAR at (1.3, 0, 2.5) as TransFuser's).
_DEFAULT_POS = {
    **{t: (1.3, 0.0, 2.3) for t in CAMERA_TYPES},
    **{t: (1.3, 0.0, 2.5) for t in LIDAR_TYPES},
}
MAX_IMAGE_SIZE = 4096  # [px] per side
MAX_LIDAR_RAYS = 1 << 21  # rays per sweep

_ID_RE = re.compile(r"^[A-Za-z0-9_.\-]{1,64}$")

_COMMON = ("type", "id", "x", "y", "z", "roll", "pitch", "yaw", "rate_hz")
_CAMERA = ("width", "height", "fov")
_LIDAR = (
    "channels",
    "range",
    "upper_fov",
    "lower_fov",
    "points_per_channel",
    "rotation_frequency",
)
# Fields each type uses besides the common ones.
_TYPE_FIELDS = {
    CAMERA_RGB: (*_CAMERA, "noise_std"),
    CAMERA_DEPTH: (*_CAMERA, "noise_std"),
    CAMERA_SEG: _CAMERA,
    LIDAR: (*_LIDAR, "noise_std"),
    LIDAR_SEMANTIC: (*_LIDAR, "noise_std"),
    GNSS: ("noise_lat_std", "noise_lon_std", "noise_alt_std"),
    IMU: ("noise_accel_std", "noise_gyro_std", "noise_compass_std"),
    SPEEDOMETER: ("noise_std",),
}
_NOISE_FIELDS = (
    "noise_std",
    "noise_lat_std",
    "noise_lon_std",
    "noise_alt_std",
    "noise_accel_std",
    "noise_gyro_std",
    "noise_compass_std",
)


def _bad(expected: str, got: Any, fix: str) -> InvalidSensorConfigError:
    return InvalidSensorConfigError(f"expected {expected}: got {got!r}; to fix, {fix}")


@dataclass(frozen=True, repr=False)
class SensorSpec:
    """One sensor on the ego: type, id, mount pose, parameters, rate and noise.

    Attributes:
        type: one of ``SENSOR_TYPES`` (CARLA blueprint names).
        id: unique name of the sensor; the key of its reading.
        x, y, z: mount position [m] in the mount frame; ``None`` picks the type's
            default (cameras (1.3, 0, 2.3), LiDAR (1.3, 0, 2.5), others the origin).
        roll, pitch, yaw: mount orientation [deg] (see the module docstring).
        rate_hz: refresh rate [Hz] (CARLA's ``1 / sensor_tick``); 0 refreshes on
            every read. ``None``: LiDAR uses ``rotation_frequency`` (one full sweep per
            rotation), every other type 0.
        width, height: camera image size [px].
        fov: camera HORIZONTAL field of view [deg], as CARLA.
        channels: LiDAR lasers (rows), spread evenly from ``upper_fov`` down to
            ``lower_fov`` [deg].
        range: LiDAR maximum distance [m].
        upper_fov, lower_fov: LiDAR elevation of the top and bottom laser [deg].
        points_per_channel: LiDAR rays per laser per full rotation (horizontal
            resolution); CARLA's ``points_per_second / (rotation_frequency *
            channels)``; the default is the paper's 600000 / (10 * 64).
        rotation_frequency: LiDAR rotations per second [Hz].
        noise_std: Gaussian noise std: RGB [0-255 levels], depth [m], LiDAR range
            [m], speedometer [m/s].
        noise_lat_std, noise_lon_std: GNSS noise std [deg]; noise_alt_std [m].
        noise_accel_std [m/s^2], noise_gyro_std [rad/s], noise_compass_std [rad]:
            IMU noise std.
    """

    type: str
    id: str
    x: float | None = None
    y: float | None = None
    z: float | None = None
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0
    rate_hz: float | None = None
    width: int = 400
    height: int = 300
    fov: float = 100.0
    channels: int = 64
    range: float = 85.0
    upper_fov: float = 10.0
    lower_fov: float = -30.0
    points_per_channel: int = 938
    rotation_frequency: float = 10.0
    noise_std: float = 0.0
    noise_lat_std: float = 0.0
    noise_lon_std: float = 0.0
    noise_alt_std: float = 0.0
    noise_accel_std: float = 0.0
    noise_gyro_std: float = 0.0
    noise_compass_std: float = 0.0

    def __post_init__(self) -> None:
        if self.type not in SENSOR_TYPES:
            raise _bad(
                f"a sensor type in {list(SENSOR_TYPES)}",
                self.type,
                "use one of the CARLA blueprint names listed",
            )
        if not isinstance(self.id, str) or not _ID_RE.match(self.id):
            raise _bad(
                "an id of 1-64 letters, digits, '_', '.' or '-'",
                self.id,
                "rename the sensor (ids become MJCF element names)",
            )
        pos = _DEFAULT_POS.get(self.type, (0.0, 0.0, 0.0))
        for k, default in zip(("x", "y", "z"), pos, strict=True):
            if getattr(self, k) is None:
                object.__setattr__(self, k, default)
        if self.rate_hz is None:
            rate = self.rotation_frequency if self.is_lidar else 0.0
            object.__setattr__(self, "rate_hz", rate)
        for k in ("x", "y", "z", "roll", "pitch", "yaw"):
            _finite(self, k)
        _nonneg(self, "rate_hz")
        for k in _NOISE_FIELDS:
            _nonneg(self, k)
            if getattr(self, k) != 0.0 and k not in _TYPE_FIELDS[self.type]:
                raise _bad(
                    f"{k} = 0 on a {self.type} (it has no such noise)",
                    getattr(self, k),
                    f"drop {k} or use one of {self.fields()}",
                )
        if self.is_camera:
            self._check_camera()
        if self.is_lidar:
            self._check_lidar()

    def _check_camera(self) -> None:
        for k in ("width", "height"):
            v = getattr(self, k)
            if not _is_int(v) or not 1 <= v <= MAX_IMAGE_SIZE:
                raise _bad(
                    f"{k} an integer in [1, {MAX_IMAGE_SIZE}] px on {self.id!r}",
                    v,
                    "pass a whole number of pixels",
                )
        _finite(self, "fov")
        if not 0.0 < self.fov < 180.0:
            raise _bad(
                f"a horizontal fov in (0, 180) deg on {self.id!r}",
                self.fov,
                "pass CARLA's horizontal fov in degrees, e.g. 100",
            )

    def _check_lidar(self) -> None:
        for k in ("channels", "points_per_channel"):
            v = getattr(self, k)
            if not _is_int(v) or v < 1:
                raise _bad(f"{k} a positive integer on {self.id!r}", v, "pass >= 1")
        for k in ("range", "rotation_frequency", "upper_fov", "lower_fov"):
            _finite(self, k)
        if self.range <= 0.0 or self.rotation_frequency <= 0.0:
            raise _bad(
                f"range and rotation_frequency > 0 on {self.id!r}",
                (self.range, self.rotation_frequency),
                "pass e.g. range=85 m, rotation_frequency=10 Hz",
            )
        ok = -90.0 <= self.lower_fov <= self.upper_fov <= 90.0
        if not ok or (self.channels > 1 and self.lower_fov == self.upper_fov):
            raise _bad(
                f"-90 <= lower_fov < upper_fov <= 90 deg on {self.id!r}",
                (self.lower_fov, self.upper_fov),
                "pass e.g. upper_fov=10, lower_fov=-30 (equal only with channels=1)",
            )
        n = self.channels * self.points_per_channel
        if n > MAX_LIDAR_RAYS:
            raise _bad(
                f"channels * points_per_channel <= {MAX_LIDAR_RAYS} on {self.id!r}",
                n,
                "lower the horizontal resolution or the channel count",
            )

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self.to_dict().items())
        return f"SensorSpec({args})"

    @property
    def is_camera(self) -> bool:
        """True for the three camera types."""
        return self.type in CAMERA_TYPES

    @property
    def is_lidar(self) -> bool:
        """True for the ray-cast LiDAR types."""
        return self.type in LIDAR_TYPES

    @property
    def period(self) -> float:
        """Refresh period [s]; 0 means every read."""
        return 0.0 if self.rate_hz == 0.0 else 1.0 / self.rate_hz

    @property
    def fovy(self) -> float:
        """MuJoCo's vertical fov [deg]: ``2 atan(tan(fov / 2) H / W)``."""
        t = math.tan(math.radians(self.fov) / 2.0) * self.height / self.width
        return math.degrees(2.0 * math.atan(t))

    def fields(self) -> tuple[str, ...]:
        """Names of the fields this spec's type uses (the keys of ``to_dict``)."""
        return (*_COMMON, *_TYPE_FIELDS[self.type])

    def to_dict(self) -> dict[str, Any]:
        """The fields of this type as a JSON-ready dict (``from_dict`` inverts it)."""
        return {k: getattr(self, k) for k in self.fields()}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> SensorSpec:
        """Build a spec from ``to_dict`` output; unknown keys are an error.

        Raises:
            InvalidSensorConfigError: unknown keys or invalid values.
        """
        names = {f.name for f in dataclasses.fields(cls)}
        extra = sorted(set(d) - names)
        if extra:
            raise _bad(
                f"only SensorSpec fields {sorted(names)}",
                extra,
                "remove the unknown keys (CARLA dicts go through from_carla)",
            )
        if "type" not in d or "id" not in d:
            raise _bad("'type' and 'id' keys", sorted(d), "add both")
        return cls(**dict(d))

    @classmethod
    def from_carla(cls, d: Mapping[str, Any]) -> SensorSpec:
        """See ``from_carla``."""
        return from_carla(d)


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _finite(spec: SensorSpec, k: str) -> None:
    v = getattr(spec, k)
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
        raise _bad(f"{k} a finite number on {spec.id!r}", v, f"pass a float {k}")


def _nonneg(spec: SensorSpec, k: str) -> None:
    _finite(spec, k)
    if getattr(spec, k) < 0.0:
        raise _bad(f"{k} >= 0 on {spec.id!r}", getattr(spec, k), "pass 0 or more")


def _num(d: Mapping[str, Any], key: str, cast=float):
    try:
        return cast(d[key])
    except (TypeError, ValueError) as exc:
        raise _bad(f"a number for CARLA key {key!r}", d[key], "fix the value") from exc


def from_carla(d: Mapping[str, Any]) -> SensorSpec:
    """Convert a CARLA leaderboard sensor dict to a ``SensorSpec``.

    CARLA's frame is left-handed (y right): ``y`` and ``yaw`` change sign. Keys:
    ``type, id, x, y, z, roll, pitch, yaw, width, height, fov, sensor_tick``
    (-> ``rate_hz = 1 / sensor_tick``), ``reading_frequency`` (speedometer),
    ``channels, range, upper_fov, lower_fov, rotation_frequency,
    points_per_second`` (-> ``points_per_channel``), ``noise_stddev``,
    ``noise_lat_stddev``, ``noise_lon_stddev``, ``noise_alt_stddev``,
    ``noise_accel_stddev_{x,y,z}``, ``noise_gyro_stddev_{x,y,z}`` (the largest axis
    is used). Other CARLA attributes (lens, dropoff, ...) are ignored.

    Example:
        >>> from_carla({'type': 'sensor.camera.rgb', 'x': 1.3, 'y': 0.0, 'z': 2.3,
        ...             'roll': 0.0, 'pitch': 0.0, 'yaw': 0.0, 'width': 400,
        ...             'height': 300, 'fov': 100, 'id': 'rgb'}).fovy
        83.58165703059892

    Raises:
        InvalidSensorConfigError: missing type/id or invalid values.
    """
    if "type" not in d or "id" not in d:
        raise _bad("a CARLA sensor dict with 'type' and 'id'", dict(d), "add both keys")
    kw: dict[str, Any] = {"type": str(d["type"]), "id": str(d["id"])}
    for k in ("x", "z", "roll", "pitch", "fov", "range", "upper_fov", "lower_fov"):
        if k in d:
            kw[k] = _num(d, k)
    for k in ("y", "yaw"):
        if k in d:
            kw[k] = -_num(d, k)
    for k in ("width", "height", "channels"):
        if k in d:
            kw[k] = _num(d, k, lambda v: int(float(v)))
    if "rotation_frequency" in d:
        kw["rotation_frequency"] = _num(d, "rotation_frequency")
    tick = _num(d, "sensor_tick") if "sensor_tick" in d else 0.0
    if tick > 0.0:
        kw["rate_hz"] = 1.0 / tick
    if "reading_frequency" in d:
        kw["rate_hz"] = _num(d, "reading_frequency")
    if "points_per_second" in d and kw["type"] in LIDAR_TYPES:
        rot = kw.get("rotation_frequency", SensorSpec.rotation_frequency)
        ch = kw.get("channels", SensorSpec.channels)
        pps = _num(d, "points_per_second")
        kw["points_per_channel"] = max(1, round(pps / (rot * ch)))
    pairs = {
        "noise_stddev": "noise_std",
        "noise_lat_stddev": "noise_lat_std",
        "noise_lon_stddev": "noise_lon_std",
        "noise_alt_stddev": "noise_alt_std",
    }
    for src, dst in pairs.items():
        if src in d:
            kw[dst] = _num(d, src)
    for src, dst in (
        ("noise_accel_stddev", "noise_accel_std"),
        ("noise_gyro_stddev", "noise_gyro_std"),
    ):
        axes = [_num(d, f"{src}_{a}") for a in "xyz" if f"{src}_{a}" in d]
        if axes:
            kw[dst] = max(axes)
    return SensorSpec(**kw)
