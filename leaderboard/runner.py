"""``RouteRunner``: one route at a time, CARLA 1.0's loop on an mjtown ``World``.

Per route (``RouteRunner.run_job``): plan the dense route, build the agent
(``Agent(conf)``, in its own process unless ``--agent-in-process`` or the privileged
track: ``leaderboard.agent_process``), validate its sensors for its track, build (or
reuse) the ``World`` for the route's town, weather and sensors, resolve and build the
scenario events, reset the world at the route's first dense point with the job's
seed, give the agent its plan, then loop at 20 Hz: ``run_step`` (under a wall-clock
budget) -> ``events.step`` ->
``world.advance`` -> ``EpisodeLog.append`` -> ``OnlineMonitor.update``. The frozen log
is judged by ``leaderboard.criteria`` and ``leaderboard.scoring`` into a
``RouteRecord``.

Failure classes (STYLE.md rule 24, REFERENCE.md §3.5):

* agent raises (any ``BaseException``), exits, dies, returns NaN / out-of-range
  control, or runs over its budget or memory: "Failed - Agent crashed", scored with
  what was reached; next route.
* agent set-up (``__init__``, ``setup``, ``sensors``, ``set_global_plan``) raises:
  "Failed - Agent couldn't be set up"; next route.
* invalid sensors: "Failed - Agent's sensors were invalid"; entry Rejected, stop.
* physics divergence: "Failed - Physics diverged" (counted apart); next route.
* world or scenario build failure, simulator error: "Failed - Simulation crashed";
  entry Crashed, stop.
"""

from __future__ import annotations

import contextlib
import logging
import math
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from leaderboard import agents as ag
from leaderboard.agent_process import (  # noqa: F401 - re-exported names
    AgentError,
    AgentProcess,
    AgentSetupError,
    _BudgetExceeded,
    budget_alarm,
    open_agent,
    runs_in_process,
)
from leaderboard.jobs import Job, RunConfig, load_suite
from leaderboard.record import EpisodeHeader, EpisodeLog
from scenarios import planner, scenario_file, suites
from scenarios import weather as wx
from scenarios.events.runner import ScenarioEvents
from sim import car_constants as cc
from sim.sensors.specs import CAMERA_RGB, CAMERA_SEG, SensorSpec
from sim.types import Control, Pose2D
from worlds.errors import MjtownError, PhysicsDivergedError

log = logging.getLogger(__name__)

# Failure texts (CARLA 1.0's, plus divergence; REFERENCE.md §3.3).
AGENT_CRASHED = "Agent crashed"
AGENT_SETUP = "Agent couldn't be set up"
SENSORS_INVALID = "Agent's sensors were invalid"
SIM_CRASHED = "Simulation crashed"
DIVERGED = "Physics diverged"

REC_PREFIX = "_rec_"  # ids of the recorder's own cameras (never shown to the agent)
REC_EVERY = 2  # the recorder renders every 2nd control step (10 fps)


class SimulationCrash(MjtownError):
    """The simulator failed (world or scenario build, or a step); the run stops."""


@dataclass
class RouteResult:
    """What one route produced (picklable; crosses process boundaries).

    Attributes:
        index: the job's index.
        record: the ``RouteRecord`` as JSON (``RouteRecord.to_json``).
        fatal: "" to go on, "Rejected" or "Crashed" to stop the run.
        state_hash: the EpisodeLog's hash ("" if no log).
        steps: control steps simulated.
        message: a one-line description of a failure ("" if none).
    """

    index: int
    record: dict
    fatal: str = ""
    state_hash: str = ""
    steps: int = 0
    message: str = ""
    extra: dict = field(default_factory=dict)


@contextlib.contextmanager
def step_budget(seconds: float):
    """Interrupt the block after ``seconds`` of wall-clock time (main thread, POSIX).

    Raises ``_BudgetExceeded`` inside the block; elsewhere (threads, Windows) it is a
    no-op and the caller checks the elapsed time afterwards.
    """
    with budget_alarm() as arm:
        arm(seconds)
        try:
            yield
        finally:
            arm(0.0)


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


def actor_names(model: mujoco.MjModel) -> list[str]:
    """Stable actor id of every geom (the ``EpisodeLog`` contact actor).

    Moving bodies (NPCs, pedestrians, event actors: mocap or free-jointed) give
    their body name ("npc_3", "ped_7"); the static world gives ``"static:<geom>"``.
    """
    root = model.body_rootid
    out = []
    for g in range(model.ngeom):
        b = int(model.geom_bodyid[g])
        r = int(root[b])
        moving = model.body_mocapid[b] >= 0 or (r > 0 and model.body_jntnum[r] > 0)
        if moving:
            top = b if model.body_mocapid[b] >= 0 else r
            out.append(model.body(top).name or f"body:{top}")
        else:
            out.append(f"static:{g}")
    return out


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


def _recorder_specs() -> list[SensorSpec]:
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


class RouteRunner:
    """Runs the jobs of one leaderboard run, one route at a time.

    The ``World`` is kept between routes and reused (reset) when the next route has
    the same town, weather, sensors, traffic and no scenario props.

    Args:
        config: the run's configuration.
        suite: the loaded suite (``scenarios.suites.load(config.routes)``).
        progress: optional ``callback(job, fraction, info)`` called about once a
            simulated second (fraction of the route completed, 0..1).
    """

    def __init__(
        self,
        config: RunConfig,
        suite: suites.Suite | None = None,
        progress: Callable[[Job, float, dict], None] | None = None,
    ) -> None:
        self.config = config
        self.suite = suite if suite is not None else load_suite(config.routes)
        self.agent_cls = ag.load_agent(config.agent)
        # The child process that hosts the agents (None: they run in this one).
        self.agent_process = (
            None
            if runs_in_process(self.agent_cls, config)
            else AgentProcess(config.agent, config.agent_memory)
        )
        self.progress = progress
        self._world = None
        self._world_key: tuple | None = None
        self._actors: list[str] = []
        # Town -> road map, loaded once per runner: the criteria's lane index and
        # light geometry are cached per road map object, so they are built once too.
        self._road_maps: dict[str, Any] = {}

    # ------------------------------------------------------------------ world
    def _road_map(self, town: str):
        """The town's road map (``planner.road_map_for``), loaded once.

        The route planner's (``planner.planner_for``, cached per process, which
        ``plan_route`` has just used): the same seed-0 road map, not read again.
        """
        rm = self._road_maps.get(town)
        if rm is None:
            rm = self._road_maps[town] = planner.planner_for(town).road_map
        return rm

    def _world_for(self, key: tuple, build: Callable[[], Any]):
        if self._world is not None and self._world_key == key:
            return self._world
        self.close_world()
        self._world = build()
        self._world_key = key
        self._actors = actor_names(self._world.model)
        return self._world

    def close_world(self) -> None:
        """Release the cached world (renderers, GL contexts)."""
        if self._world is not None:
            with contextlib.suppress(Exception):
                self._world.close()
        self._world = None
        self._world_key = None

    def close(self) -> None:
        """Release everything held between routes (the world, the agent process)."""
        self.close_world()
        if self.agent_process is not None:
            self.agent_process.close()

    # ----------------------------------------------------------------- a route
    def run_job(self, job: Job) -> RouteResult:
        """Run one route and judge it (see the module docstring for failures)."""
        from leaderboard import outcome as judge

        cfg = self.config
        route = self.suite.routes[job.route_pos]
        t_wall = time.perf_counter()
        try:
            dense = planner.plan_route(route)
            road_map = self._road_map(route.town)
        except Exception as exc:
            return judge.failed(
                job, route, cfg, SIM_CRASHED, f"route planning failed: {exc}", "Crashed"
            )
        # -- the agent
        try:
            agent, specs, track = self._build_agent()
        except ag.InvalidSensorConfigError as exc:
            return judge.failed(job, route, cfg, SENSORS_INVALID, str(exc), "Rejected")
        except AgentSetupError as exc:
            return judge.failed(job, route, cfg, AGENT_SETUP, str(exc), "")
        try:
            return self._drive(job, route, dense, road_map, agent, specs, track, t_wall)
        finally:
            with contextlib.suppress(Exception):
                agent.destroy()

    def _build_agent(self):
        cfg = self.config
        try:
            agent = open_agent(self.agent_cls, cfg, self.agent_process)
        except AgentSetupError as exc:
            raise AgentSetupError(f"{cfg.agent}: {exc}") from exc
        track = cfg.track or agent.track
        track = getattr(track, "value", track)
        if isinstance(track, str):
            track = track.lower()
        try:
            specs = ag.sensor_specs(agent.sensors())
            ag.validate_sensors(specs, str(track))
        except BaseException:
            agent.destroy()
            raise
        return agent, specs, str(track)

    def _weather(self, job: Job, route):
        if job.weather:
            return job.weather, wx.load(job.weather)
        w = wx.Weather.from_dict(route.weather)
        return wx.preset_name(w) or "route", w

    def _drive(self, job, route, dense, road_map, agent, specs, track, t_wall):
        from leaderboard import outcome as judge
        from sim.traffic import TrafficConfig
        from sim.world import World

        cfg = self.config
        rng = np.random.default_rng(job.seed)
        r_events = rng.spawn(1)[0]
        weather_name, weather = self._weather(job, route)
        scen = cfg.scenario_set
        try:
            configs = scenario_file.resolve(scen, route.town)
            mode = "normal" if scen == "none" else "adversarial"
            events = ScenarioEvents.build(dense, configs, route.town, r_events, mode)
        except Exception as exc:
            return judge.failed(
                job, route, cfg, SIM_CRASHED, f"scenario build failed: {exc}", "Crashed"
            )
        world_specs = list(specs) + (_recorder_specs() if cfg.record else [])
        traffic = (
            TrafficConfig(n_vehicles=cfg.n_vehicles, n_pedestrians=cfg.n_pedestrians)
            if cfg.traffic
            else None
        )
        hooks = events.mjcf_hooks
        key = (route.town, weather, tuple(world_specs), traffic)

        def build():
            return World(
                route.town,
                sensors=world_specs,
                traffic=traffic,
                weather=weather,
                mjcf_hooks=hooks,
            )

        try:
            if hooks:  # scenario props change the MJCF: never reuse such a world
                self.close_world()
                key = ("props", id(events))
            world = self._world_for(key, build)
            p0, yaw0 = dense.points[0], float(dense.yaw[0])
            obs = world.reset(
                seed=job.seed,
                spawn=Pose2D(float(p0[0]), float(p0[1]), yaw0, float(p0[2])),
            )
            events.setup(world)
        except Exception as exc:
            self.close_world()
            log.error("world build failed: %s", traceback.format_exc())
            return judge.failed(
                job,
                route,
                cfg,
                SIM_CRASHED,
                f"world build failed: {type(exc).__name__}: {exc}",
                "Crashed",
            )

        header = EpisodeHeader(
            town=road_map.town,
            route_id=str(route.id),
            index=job.index,
            seed=job.seed,
            weather=weather_name,
            scenarios=_scenario_name(scen),
            mujoco_version=mujoco.__version__,
            world_seed=0,
            control_dt=world.config.control_dt,
            ego_length=cc.LENGTH,
            ego_width=cc.WIDTH,
            track=track,
            agent=cfg.agent,
            extra={"repetition": job.repetition, "condition": job.condition},
        )
        n_lights = len(road_map.traffic_lights)
        ep = EpisodeLog(header, dense, route.waypoints, n_lights=n_lights)
        try:
            from leaderboard.criteria import OnlineMonitor
        except ImportError:  # pragma: no cover - until it lands
            OnlineMonitor = None  # noqa: N806
        monitor = OnlineMonitor(dense, road_map) if OnlineMonitor else None

        # -- the plan, as CARLA gives it
        try:
            if track == ag.Track.PRIVILEGED:
                agent.set_world(world)
                agent.set_route(dense)
            set_info = getattr(agent, "set_route_info", None)
            if callable(set_info):  # optional hook (data collection names folders)
                set_info(
                    {
                        "index": job.index,
                        "route_id": route.id,
                        "town": route.town,
                        "suite": self.suite.name,
                        "routes_file": str(self.suite.origins[job.route_pos]),
                        "repetition": job.repetition,
                        "seed": job.seed,
                        "weather": weather_name,
                        "scenarios": scen,
                    }
                )
            pairs = dense.as_pairs()
            geo = road_map.geo.to_geodetic(dense.points)
            gps = [
                (ag.GpsPoint(*map(float, g)), o)
                for g, (_, o) in zip(geo, pairs, strict=True)
            ]
            agent.set_global_plan(gps, pairs)
        except Exception as exc:
            return judge.failed(
                job, route, cfg, AGENT_SETUP, f"set_global_plan: {exc}", ""
            )

        recorder = None
        if cfg.record:
            from leaderboard.video import RouteVideo

            recorder = RouteVideo(
                Path(cfg.record) / f"route_{job.index:03d}_{route.id}.mp4", world, dense
            )
        failure, message = "", ""
        stop = None
        frame = 0
        # Without traffic the signals do not cycle: every light logs green.
        lights_off = np.full(n_lights, 2, dtype=np.int8)
        ego_geoms = world.ego.geom_ids
        budget = cfg.step_budget
        last_report = -1.0
        has_events = bool(events.events)
        # The loop's per-step calls, bound once (the loop is the evaluation's hot
        # path: about 20 steps a simulated second).
        clock = time.perf_counter
        agent_step, advance, observe = agent.step, world.advance, world.observe
        append, motion = ep.append, ep.motion
        update = monitor.update_values if monitor is not None else None
        signals = world.traffic.signals if world.traffic is not None else None
        progress = self.progress
        agent.begin(specs)  # in process: the SIGALRM budget, installed once per route
        try:
            while True:
                t0 = clock()
                out = agent_step(obs.sensors, frame, obs.time)  # AgentError
                wall = clock() - t0
                if wall > budget:
                    raise AgentError(
                        f"run_step took {wall:.2f} s: more than its {budget:g} s budget"
                    )
                control = check_control(out)
                actions = events.step(world) if has_events else None
                if has_events:  # an event may perturb the ego (Scenario1's noise)
                    control = events.change_control(control)
                advance([control], actions or None)
                frame += 1
                obs = observe()
                st = obs.ego
                lights = signals.states if signals is not None else lights_off
                contacts = obs.contacts
                actors = cpos = None
                if len(contacts):
                    actors = [self._actors[int(g)] for g in contacts[:, 0]]
                    cpos = contact_positions(world.data, ego_geoms, contacts[:, 0])
                    bad = ~np.isfinite(cpos).all(axis=1)
                    cpos[bad] = st.position
                row = append(
                    obs.time,
                    st.position,
                    st.yaw,
                    st.speed,
                    st.velocity,
                    control,
                    lights if n_lights else None,
                    contacts,
                    wall,
                    actors=actors,
                    contact_pos=cpos,
                )
                if has_events:
                    _log_events(ep, events, row)
                if recorder is not None and frame % REC_EVERY == 0:
                    recorder.add(obs, world)
                if update is not None:  # judge.monitor_update, inlined
                    stop = update(*motion(row))
                    if stop is not None:
                        break
                if progress is not None and obs.time - last_report >= 1.0:
                    last_report = obs.time
                    progress(job, judge.fraction(monitor), {"t": obs.time})
        except AgentError as exc:
            failure, message = AGENT_CRASHED, str(exc)
        except PhysicsDivergedError as exc:
            failure, message = DIVERGED, str(exc)
        except Exception as exc:
            log.error("simulation error: %s", traceback.format_exc())
            self.close_world()
            failure, message = SIM_CRASHED, f"{type(exc).__name__}: {exc}"
        finally:
            agent.end()
            if recorder is not None:
                recorder.close()
        ep.freeze()
        if failure == DIVERGED or hooks:
            self.close_world()  # never reuse a world whose physics blew up
        if cfg.record:
            ep.save(Path(cfg.record) / f"route_{job.index:03d}_{route.id}.npz")
        result = judge.judge(
            job,
            route,
            cfg,
            ep,
            road_map,
            stop,
            failure,
            message,
            wall=time.perf_counter() - t_wall,
            monitor=monitor,
        )
        if failure == SIM_CRASHED:
            result.fatal = "Crashed"
        from leaderboard.evaluate import sensor_icons

        result.extra.update(sensors=sensor_icons(specs), track=track)
        if has_events:  # the scenario events that fired, in order
            result.record["scenario_events"] = [name for _, name in ep.events]
        return result


def _scenario_name(spec: str) -> str:
    s = str(spec)
    return s if s in ("none", "all") else Path(s).stem


def _log_events(ep: EpisodeLog, events: ScenarioEvents, row: int) -> None:
    seen = getattr(events, "_lb_logged", None)
    if seen is None:
        seen = set()
        events._lb_logged = seen
    for k, e in enumerate(events.events):
        if k not in seen and e.t_trigger is not None:
            seen.add(k)
            ep.add_event(row, e.name)
