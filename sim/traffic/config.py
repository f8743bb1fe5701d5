"""Traffic configuration: densities, signal timing, IDM car-following parameters.

Vehicle density rule (``vehicle_count``): a town gets the CARLA leaderboard's NPC
count (Town01 120, Town02 100, Town03 120, Town04 200, Town05 120, Town06 150,
Town07 110, Town10 120; Tiny 6), capped so that there is at most one vehicle per
``TrafficConfig.lane_spacing`` (37.5 m) of lane outside junctions
(``RoadMap.total_lane_length``), because our towns are smaller than CARLA's. For
the canonical towns this gives Town01 117, Town02 53, Town03 120, Town04 200,
Town05 120, Town06 150, Town07 107, Town10 120 and Tiny 6.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from worlds.roadmap import RoadMap

# CARLA leaderboard NPC vehicle counts per town (before the lane-length cap).
CARLA_VEHICLES = {
    "Tiny": 6,
    "Town01": 120,
    "Town02": 100,
    "Town03": 120,
    "Town04": 200,
    "Town05": 120,
    "Town06": 150,
    "Town07": 110,
    "Town10": 120,
}
# Pedestrians per town when the road map has walkways (a few dozen; Tiny a handful).
DEFAULT_PEDESTRIANS = {"Tiny": 6}
DEFAULT_PEDESTRIANS_OTHER = 40


@dataclass(frozen=True)
class VehicleType:
    """One NPC vehicle type.

    Attributes:
        kind: 0 car, 1 van, 2 truck, 3 motorbike, 4 bicycle.
        name: type name.
        length, width, height: bounding box [m].
        weight: relative frequency in the mix.
        max_speed: cap on the desired speed [m/s] (bicycles are slow).
    """

    kind: int
    name: str
    length: float
    width: float
    height: float
    weight: float
    max_speed: float = math.inf


VEHICLE_TYPES = (
    VehicleType(0, "car", 4.5, 1.9, 1.5, 0.62),
    VehicleType(1, "van", 5.2, 2.0, 2.2, 0.14),
    VehicleType(2, "truck", 8.0, 2.5, 3.2, 0.08),
    VehicleType(3, "motorbike", 2.1, 0.8, 1.4, 0.08),
    VehicleType(4, "bicycle", 1.8, 0.6, 1.6, 0.08, max_speed=6.0),
)


@dataclass(frozen=True)
class SignalTiming:
    """Fixed-time signal plan of every signalised junction.

    Each approach in turn gets ``green``, ``yellow`` then ``all_red``; after the last
    approach comes the pedestrian phase (``walk``, every vehicle light red) and one
    more ``all_red``. Durations in seconds.
    """

    green: float = 10.0
    yellow: float = 3.0
    all_red: float = 1.0
    walk: float = 6.0

    def __post_init__(self) -> None:
        for name in ("green", "yellow", "all_red", "walk"):
            v = getattr(self, name)
            if not v >= 0.0:
                raise ValueError(
                    f"SignalTiming.{name}: expected a duration >= 0 s: got {v!r}"
                )
        if self.green <= 0.0:
            raise ValueError(f"SignalTiming.green: expected > 0 s: got {self.green!r}")


@dataclass(frozen=True)
class IDMParams:
    """Intelligent Driver Model parameters of the NPC vehicles.

    Attributes:
        accel: maximum acceleration [m/s^2].
        comfort_decel: comfortable deceleration [m/s^2]; also the yellow-light rule
            (stop if the stop line can be reached braking at most this hard).
        max_decel: hardest braking [m/s^2].
        min_gap: standstill gap to the vehicle ahead [m].
        headway: desired time headway [s].
        delta: acceleration exponent.
        speed_factor: desired speed = lane speed limit x a per-vehicle factor drawn
            uniformly from this range.
        stop_margin: where the front stops before a stop line [m].
    """

    accel: float = 2.0
    comfort_decel: float = 3.0
    max_decel: float = 8.0
    min_gap: float = 2.0
    headway: float = 1.5
    delta: float = 4.0
    speed_factor: tuple[float, float] = (0.8, 1.0)
    stop_margin: float = 0.5


@dataclass(frozen=True)
class TrafficConfig:
    """What traffic a world gets.

    Attributes:
        n_vehicles: NPC vehicles; None = the town default (``vehicle_count``).
        n_pedestrians: pedestrians; None = the town default (``pedestrian_count``).
        layout_seed: seed of the MJCF-time choices (vehicle types and colours).
        timing: signal plan.
        idm: car-following parameters.
        law_abiding: False makes every NPC ignore lights and stop signs (a hook for
            adversarial events; per-vehicle flags live in ``Vehicles.law_abiding``).
        lane_spacing: at most one default vehicle per this much lane [m].
        ego_clearance: no NPC spawns within this distance of an ego [m].
        stuck_time: a vehicle that has made less than ``stuck_progress`` of
            progress for this long (not counting time held by a red light) is
            respawned [s].
        stuck_progress: progress that resets the stuck timer [m].
        ego_block_time: an ego standing still this long blocks its lanes for
            route choices (NPCs plan around it) [s].
        removal_clearance: a stuck vehicle outside every ego's forward camera
            cone may be removed (respawned elsewhere) when farther than this from
            every ego [m]; inside the cone it must be beyond ``view_range``.
        respawn_clearance: respawns happen only this far from every ego [m].
        view_range: an ego's cameras see this far [m] (respawn visibility rule).
        view_half_angle: half-angle of the ego's forward camera cone [rad].
        conflict_distance: two junction connectors conflict when their centre lines
            come this close [m] (2.5 m, plus room for trucks).
    """

    n_vehicles: int | None = None
    n_pedestrians: int | None = None
    layout_seed: int = 0
    timing: SignalTiming = field(default_factory=SignalTiming)
    idm: IDMParams = field(default_factory=IDMParams)
    law_abiding: bool = True
    lane_spacing: float = 37.5
    ego_clearance: float = 15.0
    stuck_time: float = 60.0
    stuck_progress: float = 5.0
    ego_block_time: float = 10.0
    removal_clearance: float = 12.0
    respawn_clearance: float = 80.0
    view_range: float = 250.0
    view_half_angle: float = math.radians(60.0)
    conflict_distance: float = 3.0

    def __post_init__(self) -> None:
        for name in ("n_vehicles", "n_pedestrians"):
            v = getattr(self, name)
            if v is not None and (not isinstance(v, int) or v < 0):
                raise ValueError(
                    f"TrafficConfig.{name}: expected None or an int >= 0: got {v!r}"
                )
        if not self.lane_spacing > 0:
            raise ValueError(
                f"TrafficConfig.lane_spacing: expected > 0 m: got {self.lane_spacing!r}"
            )


def vehicle_count(road_map: RoadMap, config: TrafficConfig) -> int:
    """Number of NPC vehicles for a town (see the module docstring for the rule)."""
    if config.n_vehicles is not None:
        return config.n_vehicles
    carla = CARLA_VEHICLES.get(road_map.town, 120)
    cap = int(road_map.total_lane_length // config.lane_spacing)
    return max(0, min(carla, cap))


def pedestrian_count(road_map: RoadMap, config: TrafficConfig) -> int:
    """Number of pedestrians: the config's, else 0 without walkways, else default."""
    if config.n_pedestrians is not None:
        return config.n_pedestrians
    if not road_map.walkways:
        return 0
    return DEFAULT_PEDESTRIANS.get(road_map.town, DEFAULT_PEDESTRIANS_OTHER)
