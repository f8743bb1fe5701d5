"""Traffic: traffic lights, NPC vehicles and pedestrians.

``add_actors`` adds the NPC vehicle and pedestrian mocap bodies to a town's MJCF;
``Traffic`` steps the signals (``signals``), the vehicles (``vehicles``) and the
pedestrians (``pedestrians``) together before the physics substeps.

Example::

    layout = add_actors(root, road_map, config)  # before compiling
    traffic = Traffic(model, data, road_map, layout, config)
    traffic.reset(rng, egos)
    traffic.step(t, 0.05, egos, actions=None)  # before the physics substeps
"""

from sim.traffic.actors import ActorLayout, add_actors
from sim.traffic.config import (
    IDMParams,
    SignalTiming,
    TrafficConfig,
    pedestrian_count,
    vehicle_count,
)
from sim.traffic.manager import Traffic
from sim.traffic.signals import LightState, SignalController
from sim.traffic.vehicles import Vehicles

__all__ = [
    "ActorLayout",
    "IDMParams",
    "LightState",
    "SignalController",
    "SignalTiming",
    "Traffic",
    "TrafficConfig",
    "Vehicles",
    "add_actors",
    "pedestrian_count",
    "vehicle_count",
]
