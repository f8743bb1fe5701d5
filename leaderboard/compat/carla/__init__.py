"""A minimal ``carla`` module for agent files, used when no real CARLA is installed.

``leaderboard.agents.load_agent`` puts ``leaderboard/compat/`` (a plain directory,
not a package) at the end of ``sys.path`` before importing an agent, so an agent
file's ``import carla`` finds this module when no ``carla`` package exists, and the
real one otherwise. Import it as ``carla`` (never as ``leaderboard.compat.carla``).

It holds the value types agent files touch: ``Vector3D``, ``Location``,
``Rotation``, ``Transform``, ``GeoLocation`` and ``VehicleControl`` (what
``run_step`` returns; the evaluator reads its ``steer``, ``throttle``, ``brake``,
``hand_brake`` and ``reverse``). Conventions are CARLA's: metres, degrees,
left-handed (x forward, y right, z up; positive yaw turns clockwise seen from
above), rotations applied roll, then pitch, then yaw. Values are Python floats
(CARLA stores float32), so ``VehicleControl(steer=0.1).steer == 0.1`` here.
There is no client, world or actor: an agent that calls ``carla.Client`` needs
the privileged track's ``set_world`` instead.
"""

from __future__ import annotations

import math

__all__ = [
    "GeoLocation",
    "Location",
    "Rotation",
    "Transform",
    "Vector3D",
    "VehicleControl",
]


class Vector3D:
    """A 3-vector [m or m/s] with CARLA's arithmetic (+, -, * and / by a scalar)."""

    __slots__ = ("x", "y", "z")

    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> None:
        self.x, self.y, self.z = float(x), float(y), float(z)

    def _new(self, x: float, y: float, z: float):
        return type(self)(x, y, z)

    def __add__(self, o):
        return self._new(self.x + o.x, self.y + o.y, self.z + o.z)

    def __sub__(self, o):
        return self._new(self.x - o.x, self.y - o.y, self.z - o.z)

    def __mul__(self, k: float):
        return self._new(self.x * k, self.y * k, self.z * k)

    __rmul__ = __mul__

    def __truediv__(self, k: float):
        return self._new(self.x / k, self.y / k, self.z / k)

    def __neg__(self):
        return self._new(-self.x, -self.y, -self.z)

    def __eq__(self, o) -> bool:
        return isinstance(o, Vector3D) and (self.x, self.y, self.z) == (o.x, o.y, o.z)

    def __hash__(self) -> int:
        return hash((self.x, self.y, self.z))

    def __repr__(self) -> str:
        return f"{type(self).__name__}(x={self.x:g}, y={self.y:g}, z={self.z:g})"

    def length(self) -> float:
        """Euclidean norm."""
        return math.sqrt(self.x * self.x + self.y * self.y + self.z * self.z)

    def squared_length(self) -> float:
        """Squared Euclidean norm."""
        return self.x * self.x + self.y * self.y + self.z * self.z

    def distance(self, o) -> float:
        """Distance to another vector [m]."""
        return (self - o).length()

    def distance_2d(self, o) -> float:
        """Distance to another vector in the x-y plane [m]."""
        return math.hypot(self.x - o.x, self.y - o.y)

    def dot(self, o) -> float:
        """Dot product."""
        return self.x * o.x + self.y * o.y + self.z * o.z

    def cross(self, o):
        """Cross product."""
        return self._new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )

    def make_unit_vector(self):
        """This vector scaled to length 1 (zero stays zero)."""
        n = self.length()
        return self._new(0.0, 0.0, 0.0) if n == 0.0 else self / n


class Location(Vector3D):
    """A position [m] (CARLA frame)."""

    __slots__ = ()


class Rotation:
    """Pitch, yaw, roll [deg] (CARLA order of the constructor)."""

    __slots__ = ("pitch", "yaw", "roll")

    def __init__(self, pitch: float = 0.0, yaw: float = 0.0, roll: float = 0.0):
        self.pitch, self.yaw, self.roll = float(pitch), float(yaw), float(roll)

    def __eq__(self, o) -> bool:
        return isinstance(o, Rotation) and (self.pitch, self.yaw, self.roll) == (
            o.pitch,
            o.yaw,
            o.roll,
        )

    def __hash__(self) -> int:
        return hash((self.pitch, self.yaw, self.roll))

    def __repr__(self) -> str:
        return f"Rotation(pitch={self.pitch:g}, yaw={self.yaw:g}, roll={self.roll:g})"

    def _matrix(self) -> list[list[float]]:
        cp, sp = math.cos(math.radians(self.pitch)), math.sin(math.radians(self.pitch))
        cy, sy = math.cos(math.radians(self.yaw)), math.sin(math.radians(self.yaw))
        cr, sr = math.cos(math.radians(self.roll)), math.sin(math.radians(self.roll))
        return [
            [cp * cy, cy * sp * sr - sy * cr, -cy * sp * cr - sy * sr],
            [cp * sy, sy * sp * sr + cy * cr, -sy * sp * cr + cy * sr],
            [sp, -cp * sr, cp * cr],
        ]

    def get_forward_vector(self) -> Vector3D:
        """Unit x axis of the rotated frame."""
        m = self._matrix()
        return Vector3D(m[0][0], m[1][0], m[2][0])

    def get_right_vector(self) -> Vector3D:
        """Unit y axis (right) of the rotated frame."""
        m = self._matrix()
        return Vector3D(m[0][1], m[1][1], m[2][1])

    def get_up_vector(self) -> Vector3D:
        """Unit z axis of the rotated frame."""
        m = self._matrix()
        return Vector3D(m[0][2], m[1][2], m[2][2])


class Transform:
    """A pose: ``location`` [m] and ``rotation`` [deg]."""

    __slots__ = ("location", "rotation")

    def __init__(self, location: Location | None = None, rotation=None) -> None:
        self.location = location if location is not None else Location()
        self.rotation = rotation if rotation is not None else Rotation()

    def __eq__(self, o) -> bool:
        return (
            isinstance(o, Transform)
            and self.location == o.location
            and self.rotation == o.rotation
        )

    def __hash__(self) -> int:
        return hash((self.location, self.rotation))

    def __repr__(self) -> str:
        return f"Transform({self.location!r}, {self.rotation!r})"

    def transform(self, point: Vector3D) -> Location:
        """A point given in this pose's frame, in the parent frame [m]."""
        m = self.rotation._matrix()
        p = (point.x, point.y, point.z)
        out = [sum(m[i][j] * p[j] for j in range(3)) for i in range(3)]
        loc = self.location
        return Location(out[0] + loc.x, out[1] + loc.y, out[2] + loc.z)

    def get_forward_vector(self) -> Vector3D:
        """See ``Rotation.get_forward_vector``."""
        return self.rotation.get_forward_vector()

    def get_right_vector(self) -> Vector3D:
        """See ``Rotation.get_right_vector``."""
        return self.rotation.get_right_vector()

    def get_up_vector(self) -> Vector3D:
        """See ``Rotation.get_up_vector``."""
        return self.rotation.get_up_vector()


class GeoLocation:
    """Latitude, longitude [deg] and altitude [m]."""

    __slots__ = ("latitude", "longitude", "altitude")

    def __init__(self, latitude: float = 0.0, longitude: float = 0.0, altitude=0.0):
        self.latitude = float(latitude)
        self.longitude = float(longitude)
        self.altitude = float(altitude)

    def __repr__(self) -> str:
        return (
            f"GeoLocation(latitude={self.latitude:g}, longitude={self.longitude:g}, "
            f"altitude={self.altitude:g})"
        )


class VehicleControl:
    """CARLA's vehicle control (keyword order as CARLA's constructor).

    Attributes:
        throttle: [0, 1].
        steer: [-1, 1]; positive steers right.
        brake: [0, 1].
        hand_brake, reverse: flags.
        manual_gear_shift, gear: accepted and ignored (automatic gearbox).
    """

    __slots__ = ("throttle", "steer", "brake", "hand_brake", "reverse",
                 "manual_gear_shift", "gear")  # fmt: skip

    def __init__(
        self,
        throttle: float = 0.0,
        steer: float = 0.0,
        brake: float = 0.0,
        hand_brake: bool = False,
        reverse: bool = False,
        manual_gear_shift: bool = False,
        gear: int = 0,
    ) -> None:
        self.throttle, self.steer = float(throttle), float(steer)
        self.brake = float(brake)
        self.hand_brake, self.reverse = bool(hand_brake), bool(reverse)
        self.manual_gear_shift, self.gear = bool(manual_gear_shift), int(gear)

    def __eq__(self, o) -> bool:
        return isinstance(o, VehicleControl) and all(
            getattr(self, k) == getattr(o, k) for k in self.__slots__
        )

    def __repr__(self) -> str:
        return (
            f"VehicleControl(throttle={self.throttle:g}, steer={self.steer:g}, "
            f"brake={self.brake:g}, hand_brake={self.hand_brake}, "
            f"reverse={self.reverse}, manual_gear_shift={self.manual_gear_shift}, "
            f"gear={self.gear})"
        )
