"""mjtown's sensors, declared as data: specs, mounting, and the run-time suite.

Typical use::

    specs = [SensorSpec(type="sensor.camera.rgb", id="rgb"),
             SensorSpec.from_carla({"type": "sensor.other.gnss", "id": "gps"})]
    mount_sensors(car.mount, specs)          # before compiling the MJCF
    suite = SensorSuite(model, data, specs, prefix="ego/", geo=road_map.geo,
                        ground_labeler=GroundLabeler(road_map.surfaces),
                        exclude_body=chassis_body_id, seed=seed)
    readings = suite.read(data.time)         # {"rgb": (300, 400, 3) uint8, ...}
"""

from sim.sensors.depth import (
    CARLA_FAR,
    SKY_DEPTH,
    carla_depth_decode,
    carla_depth_encode,
    linearize_depth,
)
from sim.sensors.ground import GroundLabeler
from sim.sensors.mount import mount_sensors, sensor_rotation
from sim.sensors.navigation import compass
from sim.sensors.specs import (
    CAMERA_TYPES,
    LIDAR_TYPES,
    SENSOR_TYPES,
    SensorSpec,
    from_carla,
)
from sim.sensors.suite import SensorSuite

__all__ = [
    "CAMERA_TYPES",
    "CARLA_FAR",
    "GroundLabeler",
    "LIDAR_TYPES",
    "SENSOR_TYPES",
    "SKY_DEPTH",
    "SensorSpec",
    "SensorSuite",
    "carla_depth_decode",
    "carla_depth_encode",
    "compass",
    "from_carla",
    "linearize_depth",
    "mount_sensors",
    "sensor_rotation",
]
