"""``ScenarioEvent``: one adversarial event on a route, from a scenario-file entry.

Life cycle (``state``): WAITING until the trigger fires (the ego reaches the trigger
point's route distance), TRIGGERED for the step it fires (``_start`` runs: place NPCs,
override lights), RUNNING while it plays out, DONE when it has (or after
``timeout``); controlled NPCs are then given back to the traffic script.

Hooks a subclass implements:

* ``_plan()`` at construction: route geometry; raise ``EventNotApplicable`` when the
  event cannot happen on this route at this trigger.
* ``add_props(root, road_map)``: optional MJCF before compile (``has_props = True``).
* ``_setup(world)``: after every ``World.reset`` (resolve ids, reset props).
* ``_start(world, t, ego)`` and ``_act(world, t, ego) -> actions``: per-step NPC
  actions for ``World.advance(controls, npc_actions)``, light overrides; call
  ``self.finish(world)`` when done.
* ``change_control(control) -> control``: optional, perturbs the ego's control
  (Scenario1's noise); the default returns it unchanged.
"""

from __future__ import annotations

import enum
import logging
import math
from typing import ClassVar

import numpy as np

from scenarios.events.triggers import RouteDistanceTrigger
from scenarios.routes.planner import DenseRoute
from scenarios.scenario_file import EventConfig
from worlds.errors import SimError
from worlds.roadmap import RoadMap

log = logging.getLogger(__name__)

HIDDEN_DISTANCE = 60.0  # [m] an NPC taken for an event should be this far ...
HIDDEN_HALF_ANGLE = math.radians(60.0)  # ... or outside the ego's forward cone
RELEASE_BACKSTOP = 5.0  # [s] a held light's override ends on its own this late
_RED, _YELLOW = 0, 1  # sim.traffic.signals.LightState values


class EventState(enum.IntEnum):
    """Where an event is in its life cycle."""

    WAITING = 0
    TRIGGERED = 1
    RUNNING = 2
    DONE = 3


class EventNotApplicable(SimError, ValueError):
    """The event cannot happen on this route at this trigger (wrong geometry)."""


class ScenarioEvent:
    """Base class of the adversarial events (see the module docstring).

    Args:
        config: the scenario-file entry (type, trigger transform, other actors).
        route: the dense route the ego drives.
        k: index of the route point the trigger matched.
        road_map: the town.
        rng: the event's generator (timings, choices).
        uid: unique index among the route's events (names its MJCF props).

    Attributes:
        state: ``EventState``.
        trigger: the ``RouteDistanceTrigger`` at the matched point.
        s_trigger: route arc length of the trigger [m].
        t_trigger: simulated time it fired [s] (None before).
        s_fired: the ego's route arc length when it fired [m].
        s_ego: the ego's route arc length at the latest ``update`` [m].
        vehicle: index of the NPC vehicle the event controls (-1: none).
    """

    name: ClassVar[str] = ""
    description: ClassVar[str] = ""
    infractions_tested: ClassVar[tuple[str, ...]] = ()
    has_props: ClassVar[bool] = False
    timeout: ClassVar[float] = 20.0  # [s] after the trigger
    sheet_delay: ClassVar[float] = (
        0.5  # [s] after the trigger: best contact-sheet frame
    )

    def __init__(
        self,
        config: EventConfig,
        route: DenseRoute,
        k: int,
        road_map: RoadMap,
        rng: np.random.Generator,
        uid: int = 0,
    ) -> None:
        self.config, self.route, self.k, self.road_map = config, route, int(k), road_map
        self.rng, self.uid = rng, int(uid)
        self.prefix = f"ev{self.uid}_{self.name.lower()}"
        self.s_trigger = float(route.s_cum[self.k])
        self.trigger = RouteDistanceTrigger(self.s_trigger)
        self.state = EventState.WAITING
        self.t_trigger: float | None = None
        self.s_fired: float | None = None
        self.s_ego = 0.0
        self.vehicle = -1
        self._taken: set[int] = set()
        self._plan()

    # ------------------------------------------------------------------ hooks
    def _plan(self) -> None:
        """Route geometry; raise ``EventNotApplicable`` if it does not fit."""

    def add_props(self, root, road_map: RoadMap) -> None:
        """Add the event's MJCF props to the PyMJCF root (before compiling)."""

    def _setup(self, world) -> None:
        """Per-episode set-up after ``World.reset``."""

    def _start(self, world, t: float, ego) -> None:
        """The trigger fired at ``t`` [s]."""

    def _act(self, world, t: float, ego) -> dict[str, np.ndarray]:
        """Per-step NPC actions while TRIGGERED or RUNNING."""
        return {}

    def change_control(self, control):
        """The ego's control as this event lets it through (CARLA's hook).

        Called every control step after ``update``; the default passes it on.

        Args:
            control: the agent's ``sim.types.Control``.

        Returns:
            The ``Control`` to apply.
        """
        return control

    def showcase_time(self) -> float | None:
        """When the event is best seen (contact sheet) [s]; None: not yet known."""
        if self.t_trigger is None:
            return None
        return self.t_trigger + self.sheet_delay

    # ------------------------------------------------------------------ driver
    def setup(self, world, taken: set[int] | None = None) -> None:
        """Reset for a new episode (call after every ``World.reset``).

        Args:
            world: the ``sim.world.World``.
            taken: NPC vehicle indices other events control (shared, updated).
        """
        self.state = EventState.WAITING
        self.t_trigger = self.s_fired = None
        self.s_ego = 0.0
        self.vehicle = -1
        self._held_lights: list[tuple[int, int, float]] = []
        self._taken = set() if taken is None else taken
        self._setup(world)

    def update(self, world, t: float, ego, s_ego: float) -> dict[str, np.ndarray]:
        """Advance the event by one control step.

        Args:
            world: the world.
            t: simulated time [s].
            ego: ``VehicleState`` of the ego.
            s_ego: the ego's route arc length [m].

        Returns:
            Per-actor actions by body name (empty when the event is idle).
        """
        if self.state == EventState.DONE:
            self._release_lights(world, t)
            return {}
        self.s_ego = float(s_ego)
        if self.state == EventState.WAITING:
            if not self.trigger.fired(s_ego, ego.position[:2]):
                return {}
            self.state = EventState.TRIGGERED
            self.t_trigger, self.s_fired = float(t), float(s_ego)
            log.info("%s triggered at t=%.2f s, s=%.1f m", self.name, t, s_ego)
            self._start(world, t, ego)
        elif self.state == EventState.TRIGGERED:
            self.state = EventState.RUNNING
        if self.state == EventState.DONE:  # _start may give up at once
            return {}
        actions = self._act(world, t, ego)
        if self.state != EventState.DONE and t - self.t_trigger > self.timeout:
            self.finish(world)
        self._release_lights(world, t)
        return actions if self.state != EventState.DONE else {}

    # ------------------------------------------------------------------ lights
    def hold_light(self, world, light: int, state, until: float) -> None:
        """Force ``light`` to ``state`` until ``until`` [s], then hand it back.

        The hand-back is a real signal change: a light forced green (or yellow)
        whose own plan is red by then shows yellow for the plan's yellow time
        first (a bare override end would jump from green to red under the ego).
        The override itself expires ``RELEASE_BACKSTOP`` s later on its own, should
        the event stop being stepped.
        """
        if light < 0:
            return
        sig = world.traffic.signals
        sig.override(light, state, until=until + RELEASE_BACKSTOP)
        self._held_lights = [h for h in self._held_lights if h[0] != light]
        self._held_lights.append((int(light), int(state), float(until)))

    def _release_lights(self, world, t: float) -> None:
        if not self._held_lights or world.traffic is None:
            return
        sig = world.traffic.signals
        keep = []
        for light, state, until in self._held_lights:
            if t < until:
                keep.append((light, state, until))
                continue
            sig.override(light, None)
            if state != _RED and int(sig.states[light]) == _RED:
                sig.override(light, _YELLOW, until=t + float(sig.timing.yellow))
        self._held_lights = keep

    def finish(self, world) -> None:
        """Mark DONE and give controlled NPCs back to the traffic script."""
        if self.vehicle >= 0 and world.traffic is not None:
            veh = world.traffic.vehicles
            veh.law_abiding[self.vehicle] = world.traffic.config.law_abiding
            self._taken.discard(self.vehicle)
        self.state = EventState.DONE

    # ------------------------------------------------------------------ NPC help
    @staticmethod
    def _vehicles(world):
        if world.traffic is None or world.traffic.n_vehicles == 0:
            raise SimError(
                "expected a World with NPC vehicles: got traffic=None or none; to fix, "
                "build the World with traffic=TrafficConfig(n_vehicles>=1)"
            )
        return world.traffic.vehicles

    def take_vehicle(
        self, world, ego, lane: int = -1, s: float = 0.0, car: bool = False
    ) -> int:
        """Claim an NPC vehicle for this event.

        A free car already on ``lane`` within 15 m of ``s`` is taken first (no jump);
        otherwise a car out of the ego's view (far, or outside its forward cone), the
        farthest first; with ``car`` a car (kind 0) even if in view.

        Returns:
            The vehicle index (also in ``self.vehicle``).
        """
        veh = self._vehicles(world)
        free = np.array([i not in self._taken for i in range(veh.n)])
        near = free & veh.active & (veh.lane == lane) & (np.abs(veh.s - s) < 15.0)
        if lane >= 0 and near.any():
            i = int(np.flatnonzero(near)[np.argmin(np.abs(veh.s[near] - s))])
        else:
            p = np.asarray(ego.position)[:2]
            rel = veh.pos[:, :2] - p
            dist = np.hypot(rel[:, 0], rel[:, 1])
            bearing = np.arctan2(rel[:, 1], rel[:, 0]) - ego.yaw
            bearing = np.abs((bearing + np.pi) % (2 * np.pi) - np.pi)
            hidden = (
                ~veh.active | (dist > HIDDEN_DISTANCE) | (bearing > HIDDEN_HALF_ANGLE)
            )
            score = (
                1000.0 * free
                + 100.0 * hidden
                + (200.0 if car else 50.0) * (veh.kind == 0)
                + np.minimum(dist, 99.0)
            )
            i = int(np.argmax(score))
            if not free[i]:
                raise SimError(
                    f"{self.name}: expected a free NPC vehicle: got all {veh.n} taken; "
                    "to fix, raise TrafficConfig.n_vehicles"
                )
        self._taken.add(i)
        self.vehicle = i
        return i

    def clear_lane(self, world, lane: int, s0: float, s1: float) -> None:
        """Park other free NPCs centred on ``lane`` between ``s0`` and ``s1`` [m]."""
        veh = world.traffic.vehicles
        on = veh.active & (veh.lane == lane) & (veh.s >= s0) & (veh.s <= s1)
        for j in np.flatnonzero(on):
            if j != self.vehicle and int(j) not in self._taken:
                veh.park(int(j))

    def place_vehicle(self, world, lane: int, s: float, speed: float, path=()) -> None:
        """Place the claimed NPC at ``(lane, s)`` and clear room around it."""
        veh = world.traffic.vehicles
        i = self.vehicle
        half = 0.5 * veh.length[i] + 4.0
        self.clear_lane(world, lane, s - half, s + half)
        veh.place(i, lane, s, speed=speed, path=tuple(path))

    def set_speed_factor(self, world, i: int, factor: float) -> None:
        """Set vehicle ``i``'s desired-speed factor and apply it at once.

        Only the desired speeds are recomputed (the vehicle keeps its lane, junction
        grant and plan); ``Vehicles`` applies a factor on its next lane otherwise.
        """
        veh = world.traffic.vehicles
        veh.factor[i] = float(factor)
        refresh = getattr(veh, "_refresh_v0", None)  # no public hook in sim.traffic
        if callable(refresh):
            refresh()

    def desired_speed(self, world, i: int, lane: int) -> float:
        """The IDM desired speed of vehicle ``i`` on ``lane`` [m/s]."""
        veh = world.traffic.vehicles
        v = veh.v0_lane[lane] * veh.factor[i]
        return float(max(min(v, veh.max_speed[i]), 0.5))

    def name_of(self, world, i: int) -> str:
        """Mocap body name of vehicle ``i`` (the action key)."""
        return world.traffic.vehicles.names[i]
