"""Navigation sensors read from sites and MuJoCo sensors: GNSS, IMU, speedometer."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from sim.sensors.noise import add_gaussian
from sim.sensors.specs import SensorSpec
from worlds.roadmap import GeoReference


def compass(xmat: np.ndarray) -> float:
    """CARLA compass [rad] of a frame: 0 facing north (+y), pi/2 east, clockwise.

    Args:
        xmat: ``(9,)`` or ``(3, 3)`` world rotation of the sensor frame; its x axis
            is the facing direction.

    Returns:
        ``(pi/2 - yaw) mod 2 pi`` with ``yaw = atan2(x_y, x_x)``.
    """
    r = np.asarray(xmat).reshape(3, 3)
    yaw = math.atan2(r[1, 0], r[0, 0])
    return (math.pi / 2.0 - yaw) % (2.0 * math.pi)


def _sensor_slice(model: mujoco.MjModel, name: str) -> slice:
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)
    if sid < 0:
        raise KeyError(name)
    adr, dim = int(model.sensor_adr[sid]), int(model.sensor_dim[sid])
    return slice(adr, adr + dim)


class Gnss:
    """GNSS: the site's position through the town's geo-reference (CARLA's Mercator).

    ``read`` returns ``(3,)`` float64: latitude [deg], longitude [deg], altitude [m].
    """

    def __init__(
        self,
        data: mujoco.MjData,
        spec: SensorSpec,
        site_id: int,
        geo: GeoReference,
        rng: np.random.Generator,
    ) -> None:
        self.data, self.spec, self.site_id, self.geo, self.rng = (
            data,
            spec,
            site_id,
            geo,
            rng,
        )
        self._std = np.array(
            [spec.noise_lat_std, spec.noise_lon_std, spec.noise_alt_std]
        )

    def read(self) -> np.ndarray:
        """Latest reading (see the class docstring)."""
        out = self.geo.to_geodetic(self.data.site_xpos[self.site_id].copy())
        if self._std.any():
            out = out + self.rng.normal(0.0, 1.0, 3) * self._std
        return out


class Imu:
    """IMU: accelerometer and gyro on the site, plus the compass of the site's x axis.

    ``read`` returns ``(7,)`` float64: accel xyz [m/s^2] (specific force in the
    sensor frame, so +9.81 on z at rest, as CARLA), gyro xyz [rad/s] (sensor frame),
    compass [rad] (0 north, clockwise).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        spec: SensorSpec,
        site_id: int,
        accel_name: str,
        gyro_name: str,
        rng: np.random.Generator,
    ) -> None:
        self.data, self.spec, self.site_id, self.rng = data, spec, site_id, rng
        self._acc = _sensor_slice(model, accel_name)
        self._gyro = _sensor_slice(model, gyro_name)

    def read(self) -> np.ndarray:
        """Latest reading (see the class docstring)."""
        s = self.spec
        out = np.empty(7)
        out[0:3] = add_gaussian(
            self.data.sensordata[self._acc], s.noise_accel_std, self.rng
        )
        out[3:6] = add_gaussian(
            self.data.sensordata[self._gyro], s.noise_gyro_std, self.rng
        )
        c = compass(self.data.site_xmat[self.site_id])
        if s.noise_compass_std > 0.0:
            c = (c + self.rng.normal(0.0, s.noise_compass_std)) % (2.0 * math.pi)
        out[6] = c
        return out


class Speedometer:
    """Speedometer: forward speed of the site (velocimeter x) [m/s], negative reversing.

    ``read`` returns ``(1,)`` float64.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        spec: SensorSpec,
        vel_name: str,
        rng: np.random.Generator,
    ) -> None:
        self.data, self.spec, self.rng = data, spec, rng
        self._vel = _sensor_slice(model, vel_name)

    def read(self) -> np.ndarray:
        """Latest reading (see the class docstring)."""
        v = np.array([self.data.sensordata[self._vel][0]], dtype=np.float64)
        return add_gaussian(v, self.spec.noise_std, self.rng)
