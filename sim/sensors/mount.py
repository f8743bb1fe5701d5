"""Mounting sensors on the ego: MJCF cameras, sites and MuJoCo sensors from specs.

``mount_sensors`` adds, to the ego's mount body (a PyMJCF element):

* one ``<camera>`` per distinct (pose, width, height, fov), so RGB, depth and
  segmentation at one pose share one camera and one render;
* one ``<site>`` per LiDAR, GNSS, IMU and speedometer;
* ``<accelerometer>`` + ``<gyro>`` on each IMU site and a ``<velocimeter>`` on each
  speedometer site.

Names derive from the spec ids (``camera_name``, ``site_name``, ...); once the car is
attached they carry its PyMJCF prefix (e.g. ``"ego/"``), which ``SensorSuite`` is told.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np

from sim.sensors.specs import IMU, SPEEDOMETER, SensorSpec
from worlds.errors import InvalidSensorConfigError

# Camera axes (x right, y up, z backwards) in the sensor frame (x fwd, y left, z up).
_CAM_IN_SENSOR = np.array([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def camera_name(spec: SensorSpec) -> str:
    """MJCF name of the camera of a camera group, from its first spec's id."""
    return f"cam_{spec.id}"


def site_name(spec: SensorSpec) -> str:
    """MJCF name of the site of a LiDAR / GNSS / IMU / speedometer spec."""
    return f"site_{spec.id}"


def sensor_names(spec: SensorSpec) -> tuple[str, ...]:
    """MJCF names of the MuJoCo sensors of a spec (IMU: accel, gyro; speedometer)."""
    if spec.type == IMU:
        return (f"{spec.id}_accel", f"{spec.id}_gyro")
    if spec.type == SPEEDOMETER:
        return (f"{spec.id}_vel",)
    return ()


def camera_key(spec: SensorSpec) -> tuple[float, ...]:
    """What makes two camera specs share one MuJoCo camera and render."""
    return (
        spec.x, spec.y, spec.z, spec.roll, spec.pitch, spec.yaw,
        spec.width, spec.height, spec.fov,
    )  # fmt: skip


def camera_groups(specs: Sequence[SensorSpec]) -> list[list[SensorSpec]]:
    """Camera specs grouped by ``camera_key``, in first-appearance order."""
    groups: dict[tuple, list[SensorSpec]] = {}
    for s in specs:
        if s.is_camera:
            groups.setdefault(camera_key(s), []).append(s)
    return list(groups.values())


def check_unique_ids(specs: Sequence[SensorSpec]) -> None:
    """Raise ``InvalidSensorConfigError`` if two specs share an id."""
    seen: set[str] = set()
    for s in specs:
        if not isinstance(s, SensorSpec):
            raise InvalidSensorConfigError(
                f"expected SensorSpec instances: got {type(s).__name__}; to fix, "
                "build specs with SensorSpec(...) or SensorSpec.from_carla(dict)"
            )
        if s.id in seen:
            raise InvalidSensorConfigError(
                f"expected unique sensor ids: got {s.id!r} twice; to fix, rename one"
            )
        seen.add(s.id)


def sensor_rotation(spec: SensorSpec) -> np.ndarray:
    """``(3, 3)`` rotation of the sensor frame in the mount frame.

    ``Rz(yaw) @ Ry(-pitch) @ Rx(roll)``: yaw left-positive, pitch up-positive.
    """
    r, p, y = (math.radians(a) for a in (spec.roll, spec.pitch, spec.yaw))
    cr, sr, cp, sp, cy, sy = (math.cos(r), math.sin(r), math.cos(p), math.sin(p),
                              math.cos(y), math.sin(y))  # fmt: skip
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[cp, 0.0, -sp], [0.0, 1.0, 0.0], [sp, 0.0, cp]])  # Ry(-pitch)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    return rz @ ry @ rx


def _quat(mat: np.ndarray) -> list[float]:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(mat, dtype=np.float64).ravel())
    return [float(v) for v in np.round(q, 12)]


def camera_quat(spec: SensorSpec) -> list[float]:
    """MuJoCo camera quaternion (w, x, y, z) in the mount frame for a camera spec."""
    return _quat(sensor_rotation(spec) @ _CAM_IN_SENSOR)


def mount_sensors(mount_body, specs: Sequence[SensorSpec]) -> None:
    """Add the MJCF elements the specs need to the ego's mount body.

    Args:
        mount_body: a PyMJCF ``<body>`` element (e.g. ``Car().mount``), whose frame is
            the mount frame of the specs.
        specs: the sensor specs; ids must be unique.

    Raises:
        InvalidSensorConfigError: duplicate ids or non-spec items.
    """
    check_unique_ids(specs)
    root = mount_body.root
    for group in camera_groups(specs):
        s = group[0]
        mount_body.add(
            "camera",
            name=camera_name(s),
            pos=[s.x, s.y, s.z],
            quat=camera_quat(s),
            fovy=s.fovy,
        )
    for s in specs:
        if s.is_camera:
            continue
        site = mount_body.add(
            "site",
            name=site_name(s),
            pos=[s.x, s.y, s.z],
            quat=_quat(sensor_rotation(s)),
            size=[0.02],
            group=5,
        )
        if s.type == IMU:
            acc, gyro = sensor_names(s)
            root.sensor.add("accelerometer", name=acc, site=site)
            root.sensor.add("gyro", name=gyro, site=site)
        elif s.type == SPEEDOMETER:
            root.sensor.add("velocimeter", name=sensor_names(s)[0], site=site)
