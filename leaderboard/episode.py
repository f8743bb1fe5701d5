"""One route's drive: the 20 Hz loop of a built world, agent, events and log.

``Episode`` holds what one route needs while it drives (the world, the agent, the
scenario events, the ``EpisodeLog`` and the ``OnlineMonitor``); ``tick`` is one
control step: ``run_step`` (under a wall-clock budget) -> ``events.step`` ->
``world.advance`` -> ``EpisodeLog.append`` -> ``OnlineMonitor.update``; ``drive``
ticks until the monitor stops the route or a failure ends it, and says which.
Building the pieces and judging the log are ``leaderboard.runner``'s.
"""

from __future__ import annotations

import logging
import math
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from leaderboard.agent_process import AgentError
from leaderboard.criteria import OnlineMonitor, StopReason
from leaderboard.record import EpisodeLog
from leaderboard.types import AGENT_CRASHED, DIVERGED, SIM_CRASHED
from scenarios.events.runner import ScenarioEvents
from sim.sensors.specs import CAMERA_RGB, CAMERA_SEG, SensorSpec
from sim.types import Control
from worlds.errors import PhysicsDivergedError

log = logging.getLogger(__name__)

REC_PREFIX = "_rec_"  # ids of the recorder's own cameras (never shown to the agent)
REC_EVERY = 2  # the recorder renders every 2nd control step (10 fps)


def check_control(control: Any) -> Control:
    """The agent's output as a ``Control``, or ``AgentError``.

    Accepts ``sim.types.Control`` or anything with steer/throttle/brake attributes
    (CARLA's ``VehicleControl``). Rejects NaN/inf and values outside steer [-1, 1],
    throttle and brake [0, 1].
    """
    if type(control) is Control:  # the common case, checked without copies
        st, th, br = control.steer, control.throttle, control.brake
        if (
            type(st) is float
            and type(th) is float
            and type(br) is float
            and -1.0 <= st <= 1.0
            and 0.0 <= th <= 1.0
            and 0.0 <= br <= 1.0
            and type(control.hand_brake) is bool
            and type(control.reverse) is bool
        ):
            return control  # in range, hence finite
    try:
        vals = [float(getattr(control, k)) for k in ("steer", "throttle", "brake")]
    except (AttributeError, TypeError, ValueError) as exc:
        raise AgentError(
            f"expected run_step to return a Control: got {type(control).__name__}"
        ) from exc
    steer, throttle, brake = vals
    if not all(math.isfinite(v) for v in vals):
        raise AgentError(f"expected a finite control: got {vals}")
    if not (-1.0 <= steer <= 1.0 and 0.0 <= throttle <= 1.0 and 0.0 <= brake <= 1.0):
        raise AgentError(
            f"expected steer in [-1, 1], throttle and brake in [0, 1]: got {vals}"
        )
    return Control(
        steer,
        throttle,
        brake,
        bool(getattr(control, "hand_brake", False)),
        bool(getattr(control, "reverse", False)),
    )


def actor_names(world) -> list[str]:
    """Stable actor id of every geom of a ``World`` (the ``EpisodeLog`` contact actor).

    A geom of an actor in the world's snapshot (``sim.actors``: egos, NPC vehicles
    and pedestrians, scenario event actors, authored actors and props) gives that
    actor's id (``"traffic/vehicle/3"``, ``"event/Scenario3/walker"``,
    ``"authored/broken_truck/truck"``); the town's own geometry gives
    ``"static:<geom id>"``.

    Args:
        world: the ``World`` (its ``actor_table``).

    Returns:
        ``model.ngeom`` ids, in geom order.
    """
    ngeom = world.model.ngeom
    table = getattr(world, "actor_table", None)
    if table is None:
        return [f"static:{g}" for g in range(ngeom)]
    rows = table.rows_of_geoms(np.arange(ngeom)).tolist()
    ids = table.ids
    return [ids[r] if r >= 0 else f"static:{g}" for g, r in enumerate(rows)]


def contact_positions(data: mujoco.MjData, ego_geoms: np.ndarray, others: np.ndarray):
    """``(K, 3)`` position of the first contact between the ego and each other geom."""
    ncon = data.ncon
    geom = data.contact.geom[:ncon]
    pos = data.contact.pos[:ncon]
    is_ego = np.isin(geom, ego_geoms)
    out = np.zeros((len(others), 3))
    for k, g in enumerate(others):
        hit = ((geom[:, 0] == g) & is_ego[:, 1]) | ((geom[:, 1] == g) & is_ego[:, 0])
        rows = np.flatnonzero(hit)
        out[k] = pos[rows[0]] if len(rows) else np.nan
    return out


def snapshot_ids(world, geoms: np.ndarray, actors: list[str]) -> list[str]:
    """The actor-snapshot id (``sim.actors``) of the body each geom belongs to.

    Args:
        world: the ``World`` (its ``actor_table``).
        geoms: ``(K,)`` geom ids.
        actors: ``(K,)`` their ``actor_names`` ids, used for geoms that belong to
            no listed actor (the town's own geometry).
    """
    table = getattr(world, "actor_table", None)
    if table is None:
        return list(actors)
    rows = table.rows_of_geoms(geoms)
    ids = table.ids
    return [ids[r] if r >= 0 else a for r, a in zip(rows.tolist(), actors, strict=True)]


def recorder_specs() -> list[SensorSpec]:
    """The recorder's own RGB and segmentation cameras (320 x 240, 10 fps)."""
    return [
        SensorSpec(
            type=CAMERA_RGB,
            id=REC_PREFIX + "rgb",
            width=320,
            height=240,
            rate_hz=20.0 / REC_EVERY,
        ),
        SensorSpec(
            type=CAMERA_SEG,
            id=REC_PREFIX + "seg",
            width=320,
            height=240,
            rate_hz=20.0 / REC_EVERY,
        ),
    ]


class EventMarks:
    """Marks in an ``EpisodeLog`` the row where each scenario event triggered.

    Args:
        events: the route's scenario events.
    """

    def __init__(self, events: ScenarioEvents) -> None:
        self.events = events
        self._seen: set[int] = set()

    def mark(self, ep: EpisodeLog, row: int) -> None:
        """Add ``(row, name)`` for every event that triggered since the last call."""
        for k, e in enumerate(self.events.events):
            if k not in self._seen and e.t_trigger is not None:
                self._seen.add(k)
                ep.add_event(row, e.name)


@dataclass
class Drive:
    """How a drive ended.

    Attributes:
        stop: the monitor's stop reason (None: a failure ended it first).
        failure: "" or the failure text after "Failed - ".
        message: one line on the failure ("" if none).
    """

    stop: StopReason | None
    failure: str = ""
    message: str = ""


class Episode:
    """One route's loop over a built and reset world.

    Args:
        world: the ``World``, reset at the route's start (``obs`` its observation).
        obs: the reset's observation.
        agent: the agent (``LocalAgent`` or a proxy of the agent process).
        specs: the agent's sensor specs.
        events: the route's scenario events (set up on ``world``).
        ep: the route's ``EpisodeLog`` (empty).
        monitor: the route's ``OnlineMonitor``.
        actors: actor id of every geom of ``world.model`` (``actor_names``).
        step_budget: wall-clock budget of one ``run_step`` call [s].
        recorder: None or a ``RouteVideo`` fed every ``REC_EVERY`` steps.
        progress: None or ``callback(fraction, info)`` about once a simulated
            second (fraction of the route completed, 0..1).
        authored: None or the route's authored scenarios
            (``scenario_sets.Authored``), stepped before each advance.
    """

    def __init__(
        self,
        world,
        obs,
        agent,
        specs,
        events: ScenarioEvents,
        ep: EpisodeLog,
        monitor: OnlineMonitor,
        actors: list[str],
        step_budget: float,
        recorder=None,
        progress: Callable[[float, dict], None] | None = None,
        authored=None,
    ) -> None:
        self.world, self.obs, self.agent, self.specs = world, obs, agent, specs
        self.events, self.ep, self.monitor = events, ep, monitor
        self.actors = actors
        self.budget = float(step_budget)
        self.recorder = recorder
        self.progress = progress
        self.frame = 0
        self.n_lights = ep.n_lights
        # Without traffic the signals do not cycle: every light logs green.
        self._lights_off = np.full(self.n_lights, 2, dtype=np.int8)
        self._signals = world.traffic is not None and self.n_lights > 0
        self._ego_geoms = world.ego.geom_ids
        self._has_events = bool(events.events)
        self._marks = EventMarks(events) if self._has_events else None
        self._last_report = -1.0
        self._authored = authored if authored else None

    def tick(self) -> StopReason | None:
        """One control step; the monitor's stop reason, or None to go on.

        Raises:
            AgentError: the agent failed (raised, died, over budget, bad control).
            PhysicsDivergedError: the physics blew up.
        """
        world, ep, events, has_events = (
            self.world,
            self.ep,
            self.events,
            self._has_events,
        )
        t0 = time.perf_counter()
        out = self.agent.step(self.obs.sensors, self.frame, self.obs.time)
        wall = time.perf_counter() - t0
        if wall > self.budget:
            raise AgentError(
                f"run_step took {wall:.2f} s: more than its {self.budget:g} s budget"
            )
        control = check_control(out)
        actions = events.step(world) if has_events else None
        if has_events:  # an event may perturb the ego (Scenario1's noise)
            control = events.change_control(control)
        authored = self._authored
        if authored is not None:  # triggers on the ego's pose, actors to time t
            authored.step(world, self.obs.time, self.obs.ego)
        world.advance([control], actions or None)
        self.frame += 1
        obs = self.obs = world.observe()
        st = obs.ego
        # The light states from the world's actor snapshot (built once a step).
        lights = world.actors().signals.state if self._signals else self._lights_off
        contacts = obs.contacts
        actors = cpos = others = None
        if len(contacts):
            actors = [self.actors[int(g)] for g in contacts[:, 0]]
            others = snapshot_ids(world, contacts[:, 0], actors)
            cpos = contact_positions(world.data, self._ego_geoms, contacts[:, 0])
            bad = ~np.isfinite(cpos).all(axis=1)
            cpos[bad] = st.position
        row = ep.append(
            obs.time,
            st.position,
            st.yaw,
            st.speed,
            st.velocity,
            control,
            lights if self.n_lights else None,
            contacts,
            wall,
            actors=actors,
            contact_pos=cpos,
            others=others,
        )
        if has_events:
            self._marks.mark(ep, row)
        if authored is not None:
            authored.mark(ep, row)
        if self.recorder is not None and self.frame % REC_EVERY == 0:
            self.recorder.add(obs, world)
        stop = self.monitor.update_values(*ep.motion(row))
        if stop is None and self.progress is not None:
            if obs.time - self._last_report >= 1.0:
                self._last_report = obs.time
                self.progress(float(self.monitor.rc) / 100.0, {"t": obs.time})
        return stop

    def drive(self) -> Drive:
        """Tick until the route stops or fails; the log is left unfrozen."""
        self.agent.begin(self.specs)  # in process: the SIGALRM budget, per route
        tick = self.tick
        try:
            while True:
                stop = tick()
                if stop is not None:
                    return Drive(stop)
        except AgentError as exc:
            return Drive(None, AGENT_CRASHED, str(exc))
        except PhysicsDivergedError as exc:
            return Drive(None, DIVERGED, str(exc))
        except Exception as exc:
            log.error("simulation error: %s", traceback.format_exc())
            return Drive(None, SIM_CRASHED, f"{type(exc).__name__}: {exc}")
        finally:
            self.agent.end()
            if self.recorder is not None:
                self.recorder.close()
