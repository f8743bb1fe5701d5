"""Frozen dataclasses shared across mjtown: controls, poses and vehicle states."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Control:
    """A vehicle control with CARLA's semantics.

    Attributes:
        steer: [-1, 1]; positive steers right, as in CARLA (a positive steer turns
            the car clockwise seen from above).
        throttle: [0, 1].
        brake: [0, 1].
        hand_brake: locks the rear wheels.
        reverse: drive backwards (throttle then accelerates in reverse).
    """

    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0
    hand_brake: bool = False
    reverse: bool = False

    def clipped(self) -> Control:
        """Return the control with every field clipped to its range."""
        return Control(
            float(np.clip(self.steer, -1.0, 1.0)),
            float(np.clip(self.throttle, 0.0, 1.0)),
            float(np.clip(self.brake, 0.0, 1.0)),
            bool(self.hand_brake),
            bool(self.reverse),
        )

    def is_finite(self) -> bool:
        """True if steer, throttle and brake are finite numbers."""
        return all(math.isfinite(v) for v in (self.steer, self.throttle, self.brake))


@dataclass(frozen=True)
class Pose2D:
    """A planar pose on the road surface.

    Attributes:
        x, y: position [m] in the world frame (x east, y north).
        yaw: heading [rad], counter-clockwise from +x.
        z: height of the road surface [m].
    """

    x: float
    y: float
    yaw: float
    z: float = 0.0


@dataclass(frozen=True)
class VehicleState:
    """Kinematic state of a vehicle, read from the simulation.

    Attributes:
        position: ``(3,)`` [m], the vehicle origin (bounding-box centre at ground).
        yaw: heading [rad].
        pitch, roll: [rad].
        velocity: ``(3,)`` world-frame linear velocity [m/s].
        angular_velocity: ``(3,)`` body-frame angular velocity [rad/s].
        acceleration: ``(3,)`` body-frame linear acceleration [m/s^2] (gravity
            excluded).
        speed: forward speed [m/s] (negative when reversing).
        steer_angle: front-wheel steering angle [rad], positive to the left.
    """

    position: np.ndarray
    yaw: float
    pitch: float
    roll: float
    velocity: np.ndarray
    angular_velocity: np.ndarray
    acceleration: np.ndarray
    speed: float
    steer_angle: float
