"""CARLA leaderboard 1.0's agent base class, ``Track`` and the plan downsampling.

An agent is constructed as ``Agent(path_to_conf_file)`` (which calls ``setup``),
declares ``sensors()``, receives ``set_global_plan(gps_plan, world_plan)`` (kept
downsampled in ``self._global_plan`` / ``self._global_plan_world_coord``), is called
``run_step(input_data, timestamp)`` at 20 Hz and ``destroy()``-ed after its route.
``leaderboard.agents`` re-exports everything here and adds mjtown's loading and
sensor rules.

What the agent is given (``input_data = {sensor id: (frame, reading)}``): readings as
``sim.sensors`` documents them, except the speedometer, which reads as CARLA's
``{"speed": v}`` [m/s]. The GNSS plan is ``[(GpsPoint, RoadOption), ...]`` (a
``GpsPoint`` also reads as CARLA's ``{"lat", "lon", "z"}`` dict); the world plan is
``[((x, y, z, yaw), RoadOption), ...]`` in mjtown's right-handed frame [m, rad].
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from scenarios.routes.planner import RoadOption
from sim.types import Control

__all__ = [
    "DOWNSAMPLE_DISTANCE",
    "AutonomousAgent",
    "GpsPoint",
    "Track",
    "downsample_route",
]

DOWNSAMPLE_DISTANCE = 50.0  # [m] between plan points the agent sees (CARLA)


class Track(str, enum.Enum):
    """Tracks: CARLA's ``SENSORS`` and ``MAP`` plus mjtown's ``RGBD``, ``PRIVILEGED``.

    Members are strings: ``Track.SENSORS == "sensors"`` and they hash as their
    value, so either form keys the same dict entry. ``MAP`` (CARLA's OpenDRIVE
    track) exists for agent files that name it; the evaluator refuses it.
    """

    SENSORS = "sensors"
    MAP = "map"
    RGBD = "rgbd"
    PRIVILEGED = "privileged"

    def __str__(self) -> str:
        return self.value

    def __hash__(self) -> int:
        return str.__hash__(self.value)


class GpsPoint(NamedTuple):
    """A plan point in GNSS coordinates; also readable as CARLA's dict.

    ``p[0]``/``p.lat`` and ``p["lat"]`` are the same value; ``p["z"]`` is the
    altitude (CARLA's key).

    Attributes:
        lat: latitude [deg].
        lon: longitude [deg].
        alt: altitude [m].
    """

    lat: float
    lon: float
    alt: float

    def __getitem__(self, key):  # type: ignore[override]
        if isinstance(key, str):
            return getattr(self, "alt" if key == "z" else key)
        return tuple.__getitem__(self, key)


class AutonomousAgent:
    """CARLA 1.0's agent base class (see the module docstring).

    Subclasses override ``setup``, ``sensors`` and ``run_step`` (and ``destroy``
    to release resources). The evaluator calls, per route: ``__init__(conf)``
    (which calls ``setup``), ``sensors()``, ``set_world``/``set_route`` (privileged
    track only), ``set_global_plan``, then ``run_step`` every 0.05 s of simulated
    time, then ``destroy()``.

    Attributes:
        track: the track, a class attribute (default ``Track.SENSORS``); an agent may
            also set ``self.track`` in ``setup`` as CARLA agents do.
        config_path: what ``--agent-config`` named ("" if nothing).
        world: the ``sim.world.World`` (privileged agents only, else None).
        route: the dense route (``scenarios.routes.planner.DenseRoute``;
            privileged only).
        _global_plan: ``[(GpsPoint, RoadOption), ...]`` downsampled plan.
        _global_plan_world_coord: ``[((x, y, z, yaw), RoadOption), ...]``
            downsampled plan in the world frame [m, rad].
    """

    track: str = Track.SENSORS

    def __init__(self, path_to_conf_file: str = "") -> None:
        self.config_path = str(path_to_conf_file or "")
        self.world = None
        self.route = None
        self._global_plan: list[tuple[GpsPoint, RoadOption]] | None = None
        self._global_plan_world_coord: list[tuple[tuple, RoadOption]] | None = None
        self.wallclock_t0 = None
        self.setup(self.config_path)

    def setup(self, path_to_conf_file: str) -> None:
        """Initialise the agent from its configuration file (may be "")."""

    def sensors(self) -> list:
        """The sensor suite: CARLA sensor dicts or ``sim.sensors.SensorSpec``."""
        return []

    def run_step(self, input_data: dict[str, tuple[int, Any]], timestamp: float):
        """This step's control: ``sim.types.Control`` or ``carla.VehicleControl``.

        Args:
            input_data: ``{sensor id: (frame, reading)}``; readings as documented in
                ``sim.sensors`` (RGB ``(H, W, 3)`` uint8, depth ``(H, W)`` float32
                [m], LiDAR ``(N, 4)`` float32, GNSS ``(3,)`` lat/lon/alt, IMU
                ``(7,)``), the speedometer as CARLA's ``{"speed": v}`` [m/s].
            timestamp: simulated time [s].
        """
        return Control()

    def destroy(self) -> None:
        """Release resources at the end of a route."""

    def set_global_plan(self, global_plan_gps, global_plan_world_coord) -> None:
        """Receive the dense route; keep it downsampled as CARLA does.

        Args:
            global_plan_gps: ``[(GpsPoint, RoadOption), ...]``, one per dense point.
            global_plan_world_coord: ``[((x, y, z, yaw), RoadOption), ...]`` [m, rad].
        """
        keep = downsample_route(global_plan_world_coord, DOWNSAMPLE_DISTANCE)
        self._global_plan = [global_plan_gps[i] for i in keep]
        self._global_plan_world_coord = [global_plan_world_coord[i] for i in keep]

    def set_world(self, world) -> None:
        """Privileged track: the ``sim.world.World`` (read it, do not step it)."""
        self.world = world

    def set_route(self, route) -> None:
        """Privileged track: the dense route (``planner.DenseRoute``).

        ``planner`` is ``scenarios.routes.planner``.
        """
        self.route = route

    @staticmethod
    def get_ros_version() -> int:
        """CARLA's ROS hook: -1, no ROS."""
        return -1

    def __call__(self, input_data, timestamp):
        """CARLA's agent wrapper call: ``run_step`` (kept for familiarity)."""
        return self.run_step(input_data, timestamp)


def downsample_route(route: Sequence, sample_factor: float = 50.0) -> list[int]:
    """CARLA's ``downsample_route`` on ``[((x, y, z, ...), RoadOption), ...]``.

    Keeps a point at every RoadOption change and every lane-change point, one after
    more than ``sample_factor`` [m] driven since the last kept point, and the last
    point; the same rule as ``DenseRoute.downsample``.

    Returns:
        Increasing indices into ``route``.
    """
    keep: list[int] = []
    dist = 0.0
    prev = None
    change = (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT)
    n = len(route)
    last_xyz = None
    for i, (pt, opt) in enumerate(route):
        xyz = np.asarray(pt[:3], dtype=np.float64)
        step = 0.0 if last_xyz is None else float(np.linalg.norm(xyz - last_xyz))
        last_xyz = xyz
        opt = int(opt)
        if opt in change or opt != prev or dist > sample_factor or i == n - 1:
            keep.append(i)
            dist = 0.0
        else:
            dist += step
        prev = opt
    return keep
