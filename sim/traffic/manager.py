"""``Traffic``: signals, NPC vehicles and pedestrians of a world, stepped together."""

from __future__ import annotations

import logging

import mujoco
import numpy as np

from sim.traffic.actors import ActorLayout
from sim.traffic.config import TrafficConfig
from sim.traffic.signals import SignalController
from sim.traffic.vehicles import Vehicles
from worlds.roadmap import RoadMap

log = logging.getLogger(__name__)


def _states(egos) -> list:
    """Accept ``VehicleState`` objects or handles with a ``state()`` method."""
    return [e.state() if callable(getattr(e, "state", None)) else e for e in egos or ()]


class Traffic:
    """Everything that moves in a town besides the egos.

    Args:
        model, data: the compiled world, built with ``add_actors``.
        road_map: the town.
        layout: what ``add_actors`` returned.
        config: traffic settings.

    Attributes:
        signals: the ``SignalController``.
        vehicles: the ``Vehicles`` (arrays ``pos``, ``yaw``, ``speed``, ...).
        pedestrians: ``sim.traffic.pedestrians.Pedestrians`` or None (no module or
            no pedestrian bodies).
        vehicle_names, pedestrian_names: mocap body names.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        road_map: RoadMap,
        layout: ActorLayout,
        config: TrafficConfig,
    ) -> None:
        self.model, self.data = model, data
        self.road_map = road_map
        self.config = config
        self.layout = layout
        self.signals = SignalController(model, road_map, config.timing)
        self.vehicles = Vehicles(model, data, road_map, layout, config)
        self.pedestrians = None
        if layout.pedestrian_names:
            try:
                from sim.traffic.pedestrians import Pedestrians
            except ImportError:
                log.warning("sim.traffic.pedestrians.Pedestrians missing: parked")
            else:
                self.pedestrians = Pedestrians(
                    model, data, road_map, layout.pedestrian_names, config
                )
        self.vehicle_names = tuple(layout.vehicle_names)
        self.pedestrian_names = tuple(layout.pedestrian_names)

    @property
    def n_vehicles(self) -> int:
        """Number of NPC vehicles."""
        return len(self.vehicle_names)

    @property
    def n_pedestrians(self) -> int:
        """Number of pedestrians."""
        return len(self.pedestrian_names)

    def reset(self, rng: np.random.Generator, egos=()) -> None:
        """Start an episode: signal offsets, vehicle and pedestrian placement.

        Args:
            rng: the episode generator; child generators are spawned from it.
            egos: ``VehicleState`` of every ego, already placed.
        """
        r_sig, r_veh, r_ped = rng.spawn(3)
        self.signals.reset(r_sig)
        self.vehicles.reset(r_veh, _states(egos))
        if self.pedestrians is not None:
            self.pedestrians.reset(r_ped)

    def step(self, t: float, dt: float, egos=(), actions=None) -> None:
        """Advance signals, vehicles and pedestrians by one control step.

        Call before the physics substeps; writes ``data.mocap_pos``/``mocap_quat``
        of every actor and the lamp colours (``model.geom_rgba``).

        Args:
            t: simulated time at the start of the step [s].
            dt: control period [s].
            egos: ``VehicleState`` of every ego.
            actions: optional per-actor overrides, by body name:
                ``{"npc_3": np.array([accel_mps2]), "ped_7": np.array([vx, vy])}``.
        """
        egos = _states(egos)
        self.signals.step(t)
        self.vehicles.step(t, dt, self.signals, egos, self.pedestrians, actions)
        if self.pedestrians is not None:
            self.pedestrians.step(t, dt, self.signals, self.vehicles, egos, actions)
