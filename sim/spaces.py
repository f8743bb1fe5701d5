"""Observation and action spaces of mjtown agents, and the arrays that fill them.

Ego observations are a ``Dict``: ``"state"`` plus one entry per sensor id. NPC
vehicles and pedestrians observe a small state vector.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from gymnasium import spaces

from sim.sensors import SensorSpec
from sim.types import Control, VehicleState
from worlds.semantics import NUM_CLASSES

# ego "state": x, y, z [m], yaw [rad], speed [m/s], vx, vy [m/s], yaw rate [rad/s],
# steering angle [rad].
EGO_STATE_SIZE = 9
# NPC vehicle: x, y [m], yaw [rad], speed [m/s], lane id, s along the lane [m].
NPC_STATE_SIZE = 6
# pedestrian: x, y [m], vx, vy [m/s], yaw [rad], on a crosswalk (0/1).
PED_STATE_SIZE = 6


def ego_action_space() -> spaces.Box:
    """Ego action: (steer, throttle, brake) with CARLA's ranges."""
    return spaces.Box(
        low=np.array([-1.0, 0.0, 0.0], np.float32),
        high=np.array([1.0, 1.0, 1.0], np.float32),
        dtype=np.float32,
    )


def npc_action_space() -> spaces.Box:
    """NPC vehicle action: longitudinal acceleration [m/s^2] along its lane path."""
    return spaces.Box(-8.0, 3.0, shape=(1,), dtype=np.float32)


def pedestrian_action_space() -> spaces.Box:
    """Pedestrian action: world-frame velocity (vx, vy) [m/s]."""
    return spaces.Box(-2.5, 2.5, shape=(2,), dtype=np.float32)


def _inf_box(n: int) -> spaces.Box:
    return spaces.Box(-np.inf, np.inf, shape=(n,), dtype=np.float64)


def lidar_rays(spec: SensorSpec) -> int:
    """Number of rays of a LiDAR sweep (the padded observation length)."""
    return int(spec.channels) * int(spec.points_per_channel)


def sensor_space(spec: SensorSpec) -> spaces.Space:
    """The observation space of one sensor's reading."""
    t = spec.type
    if t == "sensor.camera.rgb":
        return spaces.Box(0, 255, (spec.height, spec.width, 3), np.uint8)
    if t == "sensor.camera.depth":
        return spaces.Box(0.0, 1000.0, (spec.height, spec.width), np.float32)
    if t == "sensor.camera.semantic_segmentation":
        return spaces.Box(0, NUM_CLASSES - 1, (spec.height, spec.width), np.int32)
    if t.startswith("sensor.lidar"):
        r = float(spec.range)
        low = np.tile(np.array([-r, -r, -r, -1.0], np.float32), (lidar_rays(spec), 1))
        high = np.tile(
            np.array([r, r, r, NUM_CLASSES - 1], np.float32), (lidar_rays(spec), 1)
        )
        return spaces.Box(low, high, dtype=np.float32)
    if t == "sensor.other.gnss":
        return _inf_box(3)
    if t == "sensor.other.imu":
        return _inf_box(7)
    if t == "sensor.speedometer":
        return _inf_box(1)
    raise ValueError(f"no observation space for sensor type {t!r}")


def ego_observation_space(specs: Sequence[SensorSpec]) -> spaces.Dict:
    """``Dict`` with ``"state"`` and one key per sensor id."""
    d = {"state": _inf_box(EGO_STATE_SIZE)}
    for spec in specs:
        d[spec.id] = sensor_space(spec)
    return spaces.Dict(d)


def ego_state_vector(state: VehicleState) -> np.ndarray:
    """The ``"state"`` entry: ``(9,)`` float64 (see ``EGO_STATE_SIZE``)."""
    v = np.empty(EGO_STATE_SIZE)
    v[0:3] = state.position
    v[3] = state.yaw
    v[4] = state.speed
    v[5:7] = state.velocity[:2]
    v[7] = state.angular_velocity[2]
    v[8] = state.steer_angle
    return v


def ego_observation(
    state: VehicleState, readings: dict[str, np.ndarray], specs: Sequence[SensorSpec]
) -> dict[str, np.ndarray]:
    """Fill an ego observation; LiDAR sweeps are padded to a fixed length.

    Padded LiDAR rows (rays that hit nothing) are zeros with class -1.
    """
    obs = {"state": ego_state_vector(state)}
    for spec in specs:
        r = readings[spec.id]
        if spec.type.startswith("sensor.lidar"):
            n = lidar_rays(spec)
            out = np.zeros((n, 4), np.float32)
            out[:, 3] = -1.0
            k = min(len(r), n)
            out[:k] = r[:k]
            r = out
        elif spec.type == "sensor.camera.depth":
            r = np.minimum(r, 1000.0).astype(np.float32, copy=False)
        obs[spec.id] = r
    return obs


def control_from_action(action: np.ndarray) -> Control:
    """An ego action array ``(3,)`` (steer, throttle, brake) to a clipped Control."""
    a = np.asarray(action, dtype=np.float64).reshape(3)
    return Control(float(a[0]), float(a[1]), float(a[2])).clipped()
