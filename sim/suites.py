"""Named sensor suites: the paper's RGB-D rig, LiDAR, and the navigation sensors."""

from __future__ import annotations

from sim.sensors import SensorSpec

# The paper's front camera (its code's x13 agent): 400x300, horizontal fov 100 deg,
# mounted 1.3 m ahead of the vehicle origin and 2.3 m up.
CAMERA_MOUNT = dict(x=1.3, y=0.0, z=2.3, roll=0.0, pitch=0.0, yaw=0.0)
CAMERA_SIZE = dict(width=400, height=300, fov=100.0)


def paper_cameras(rate_hz: float = 20.0) -> list[SensorSpec]:
    """RGB, depth and semantic segmentation at the paper's front mount."""
    return [
        SensorSpec(type=t, id=i, rate_hz=rate_hz, **CAMERA_MOUNT, **CAMERA_SIZE)
        for t, i in (
            ("sensor.camera.rgb", "rgb"),
            ("sensor.camera.depth", "depth"),
            ("sensor.camera.semantic_segmentation", "seg"),
        )
    ]


def lidar64(rate_hz: float = 10.0) -> list[SensorSpec]:
    """CARLA's 64-channel LiDAR of TransFuser (range 85 m, fov +10/-30 deg)."""
    return [
        SensorSpec(
            type="sensor.lidar.ray_cast",
            id="lidar",
            x=1.3,
            y=0.0,
            z=2.5,
            channels=64,
            range=85.0,
            upper_fov=10.0,
            lower_fov=-30.0,
            rate_hz=rate_hz,
        )
    ]


def navigation() -> list[SensorSpec]:
    """GNSS, IMU (with compass) and speedometer, at CARLA leaderboard rates."""
    return [
        SensorSpec(type="sensor.other.gnss", id="gps", rate_hz=20.0),
        SensorSpec(type="sensor.other.imu", id="imu", rate_hz=20.0),
        SensorSpec(type="sensor.speedometer", id="speed", rate_hz=20.0),
    ]


SUITES = {
    "none": lambda: [],
    "cameras": paper_cameras,
    "lidar": lidar64,
    "nav": navigation,
    "paper": lambda: paper_cameras() + navigation(),
    "full": lambda: paper_cameras() + lidar64() + navigation(),
}


def load(name: str) -> list[SensorSpec]:
    """Sensor specs of a named suite; ``ValueError`` lists the names."""
    try:
        return SUITES[name]()
    except KeyError:
        raise ValueError(
            f"expected a sensor suite in {sorted(SUITES)}: got {name!r}"
        ) from None
