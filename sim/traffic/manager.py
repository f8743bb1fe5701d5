"""``Traffic``: signals, NPC vehicles and pedestrians of a world, stepped together."""

from __future__ import annotations

import mujoco
import numpy as np

from sim.traffic.actors import ActorLayout
from sim.traffic.config import TrafficConfig
from sim.traffic.culling import CollisionCull
from sim.traffic.pedestrians import Pedestrians
from sim.traffic.signals import SignalController
from sim.traffic.vehicles import Vehicles
from worlds.roadmap import RoadMap

PED_EVERY = 4  # pedestrians are stepped every this many control steps
VEH_EVERY = 3  # vehicles too (between, drawn further along their paths)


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
        pedestrians: ``sim.traffic.pedestrians.Pedestrians`` or None (no
            pedestrian bodies).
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
            self.pedestrians = Pedestrians(
                model, data, road_map, layout.pedestrian_names, config
            )
        self.vehicle_names = tuple(layout.vehicle_names)
        self.pedestrian_names = tuple(layout.pedestrian_names)
        self._ped_rows = np.zeros(0, dtype=np.int64)
        if self.pedestrians is not None:
            ids = [
                mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm)
                for nm in self.pedestrian_names
            ]
            self._ped_rows = model.body_mocapid[np.array(ids, dtype=np.int64)]
        self._tick = 0
        self._vtick = 0
        self._ped_real: np.ndarray | None = None
        self._veh_real: tuple[np.ndarray, ...] | None = None
        bodies = [
            mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm)
            for nm in self.vehicle_names + self.pedestrian_names
        ]
        self.cull = CollisionCull(model, np.array(bodies, dtype=np.int64))
        # An actor put somewhere by hand collides at once (before the next step).
        nv = len(self.vehicle_names)
        self.vehicles.on_place = self.cull.enable
        if self.pedestrians is not None:
            self.pedestrians.on_place = lambda i: self.cull.enable(nv + int(i))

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
        self._tick = 0
        self._vtick = 0
        self._ped_real = None
        self._veh_real = None
        self.signals.reset(r_sig)
        self.vehicles.reset(r_veh, _states(egos))
        if self.pedestrians is not None:
            self.pedestrians.reset(r_ped)
        self.cull.update(self.data.mocap_pos, _states(egos))

    def set_static_obstacles(self, pos, yaw, half_extent) -> int:
        """The static props (oriented boxes) in the town.

        Walkers step around props on the sidewalks, or wait where there is no way
        around (``sim.traffic.pedestrians.props``); NPC vehicles stop behind a
        prop in their lane or pass it by a free neighbour lane
        (``Vehicles.set_static_obstacles``).

        Args:
            pos: ``(K, 3)`` footprint centres [m] (z: the bottom of the prop).
            yaw: ``(K,)`` box headings [rad].
            half_extent: ``(K, 2)`` half length (along yaw) and half width [m].

        Returns:
            The number of sidewalk blocks they make (0: no prop on a sidewalk).
        """
        half = np.asarray(half_extent, dtype=np.float64).reshape(-1, 2)
        length, width = 2.0 * half[:, 0], 2.0 * half[:, 1]
        self.vehicles.set_static_obstacles(pos, yaw, length, width)
        if self.pedestrians is None:
            return 0
        return self.pedestrians.set_props(pos, yaw, half_extent)

    def step(self, t: float, dt: float, egos=(), actions=None) -> None:
        """Advance signals, vehicles and pedestrians by one control step.

        Call before the physics substeps; writes ``data.mocap_pos``/``mocap_quat``
        of every actor and the lamp colours (``model.geom_rgba``), and clears the
        collision bits of actors beyond ``culling.CULL_RADIUS`` of every ego.

        Args:
            t: simulated time at the start of the step [s].
            dt: control period [s].
            egos: ``VehicleState`` of every ego.
            actions: optional per-actor overrides, by body name:
                ``{"npc_3": np.array([accel_mps2]), "ped_7": np.array([vx, vy])}``.
        """
        egos = _states(egos)
        p = self.pedestrians
        if self._veh_real is not None:  # undo last step's pose extrapolation
            v = self.vehicles
            v.pos, v.yaw, v.pitch = self._veh_real
            self._veh_real = None
        self.signals.step(t)
        # The vehicles see the pedestrians where they are drawn now.
        self._step_vehicles(t, dt, egos, p, actions)
        if self._ped_real is not None:
            p.pos[:] = self._ped_real
            self._ped_real = None
        ped_moved = False
        if p is not None:
            ped_moved = self._step_pedestrians(t, dt, egos, actions)
        self._tick += 1
        # Actors far from every ego cannot touch one before the next vehicle or
        # pedestrian step: out of the broadphase (the contacts are exactly the
        # same, the radius covers VEH_EVERY control steps; sim.traffic.culling).
        if self._vtick == 0 or ped_moved:
            self.cull.update(self.data.mocap_pos, egos)

    def _step_vehicles(self, t: float, dt: float, egos, peds, actions) -> None:
        """Step the vehicles every ``VEH_EVERY`` control steps.

        By ``VEH_EVERY * dt`` from the start of the period (sooner, by the time
        since the last vehicle step, when an action drives one).

        In between, the poses written to the mocap bodies (and ``pos``, ``yaw``,
        ``pitch``) are drawn ``speed * (time since the step)`` further along each
        path (``Vehicles.draw_ahead``: no rules, leaders or integration); the lane
        state is untouched and the poses are restored at the start of the next
        ``step``. The rules, leader and obstacle searches keep their rates in
        vehicle steps (``vehicles.RULE_EVERY`` ...).
        """
        v = self.vehicles
        k = self._vtick % VEH_EVERY
        driven = bool(actions) and any(name in v.name_index for name in actions)
        if k == VEH_EVERY - 1 or driven:
            v.step(t - k * dt, dt * (k + 1), self.signals, egos, peds, actions)
            self._vtick = 0
            return
        self._vtick += 1
        self._veh_real = (v.pos, v.yaw, v.pitch)
        v.draw_ahead(dt * (k + 1))

    def _step_pedestrians(self, t: float, dt: float, egos, actions) -> bool:
        """Step the pedestrians every ``PED_EVERY`` control steps.

        They move by ``PED_EVERY * dt`` at once (sooner when an action drives one
        of them). In between, the poses written to the mocap bodies (and ``pos``)
        advance by ``vel * dt`` per step (the vehicles see those); the walkers' own
        state is restored before they next move. Returns True on a real step.
        """
        p = self.pedestrians
        k = self._tick % PED_EVERY
        driven = bool(actions) and any(name in p.name_index for name in actions)
        if k == PED_EVERY - 1 or driven:
            p.step(t, dt * (k + 1), self.signals, self.vehicles, egos, actions)
            self._tick = -1  # the next step starts a new period
            return True
        self._ped_real = p.pos.copy()
        p.pos[:, :2] += p.vel * (dt * (k + 1))
        self.data.mocap_pos[self._ped_rows] = p.pos
        return False
