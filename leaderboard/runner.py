"""``RouteRunner``: one route at a time, CARLA 1.0's loop on an mjtown ``World``.

Per route (``RouteRunner.run_job``), in one top-down pass: plan the dense route on
the town's road map, build the agent (``Agent(conf)``, in its own process unless
``--agent-in-process`` or the privileged track: ``leaderboard.agent_process``) and
validate its sensors for its track, build the route's scenario events, build (or
reuse) the ``World`` for the route's town, weather and sensors and reset it at the
route's first dense point with the job's seed, give the agent its plan, drive
(``leaderboard.episode``: 20 Hz until a route-ending criterion fires or a failure),
and judge the frozen log (``leaderboard.outcome``) into a ``RouteResult``.

Failure classes (CARLA 1.0's, plus physics divergence):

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
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from leaderboard import agents as ag
from leaderboard import outcome
from leaderboard.agent_process import (
    AgentProcess,
    AgentSetupError,
    open_agent,
    runs_in_process,
)
from leaderboard.criteria import OnlineMonitor
from leaderboard.episode import Drive, Episode, actor_names, recorder_specs
from leaderboard.jobs import load_suite
from leaderboard.record import EpisodeHeader, EpisodeLog
from leaderboard.scenario_sets import ScenarioSet
from leaderboard.types import (
    AGENT_SETUP,
    DIVERGED,
    SENSORS_INVALID,
    SIM_CRASHED,
    Job,
    RouteResult,
    RunConfig,
)
from scenarios import scenario_file
from scenarios import weather as wx
from scenarios.events.runner import ScenarioEvents
from scenarios.routes import planner, suites
from sim import car_constants as cc
from sim.traffic import TrafficConfig
from sim.types import Pose2D
from sim.world import World
from worlds.errors import MjtownError

log = logging.getLogger(__name__)


class NotDriven(MjtownError):
    """A route that cannot drive: its failure text, a message and the run's fate.

    Args:
        reason: the failure text after "Failed - ".
        message: one line on what happened.
        fatal: "" to go on with the next route, "Rejected" or "Crashed" to stop.
    """

    def __init__(self, reason: str, message: str, fatal: str = "") -> None:
        super().__init__(message)
        self.reason, self.message, self.fatal = reason, message, fatal


class RouteRunner:
    """Runs the jobs of one leaderboard run, one route at a time.

    The ``World`` is kept between routes and reused (reset) when the next route has
    the same town, weather, sensors, traffic and no scenario props.

    Args:
        config: the run's configuration.
        suite: the loaded suite (``scenarios.routes.suites.load(config.routes)``).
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

    # ------------------------------------------------------------------ world
    @staticmethod
    def road_map(town: str):
        """The town's road map: the route planner's (cached per process).

        The one road map of a town the runner uses: routes are planned on it and
        judged on it (the criteria's lane index and light geometry are cached per
        road map object, so they are built once per town too).
        """
        return planner.planner_for(town).road_map

    def _world_for(self, key: tuple, build: Callable[[], Any]):
        if self._world is not None and self._world_key == key:
            return self._world
        self.close_world()
        self._world = build()
        self._world_key = key
        self._actors = actor_names(self._world)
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
        route = self.suite.routes[job.route_pos]
        try:
            return self._run(job, route, time.perf_counter())
        except NotDriven as exc:
            return outcome.failed(
                job, route, self.config, exc.reason, exc.message, exc.fatal
            )

    def run_job_safe(self, job: Job) -> RouteResult:
        """``run_job``, with a bug of the runner itself recorded as a crash.

        For the worker processes and actors, which must report every job.
        """
        try:
            return self.run_job(job)
        except BaseException as exc:  # a bug in the runner: report, keep going
            route = self.suite.routes[job.route_pos]
            return outcome.failed(
                job,
                route,
                self.config,
                SIM_CRASHED,
                f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}",
                "Crashed",
            )

    def _run(self, job: Job, route, t_wall: float) -> RouteResult:
        try:
            dense = planner.plan_route(route)
            road_map = self.road_map(route.town)
        except Exception as exc:
            raise NotDriven(
                SIM_CRASHED, f"route planning failed: {exc}", "Crashed"
            ) from exc
        agent, specs, track = self._build_agent()
        try:
            events, authored = self._build_events(job, route, dense)
            weather_name, weather = self._weather(job, route)
            world, obs = self._reset_world(
                job, route, dense, specs, events, authored, weather
            )
            ep = self._episode_log(
                job, route, dense, road_map, world, weather_name, track
            )
            self._give_plan(
                agent, job, route, dense, road_map, world, track, weather_name
            )
            recorder = None
            if self.config.record:
                from leaderboard.video import RouteVideo

                recorder = RouteVideo(
                    Path(self.config.record) / f"route_{job.index:03d}_{route.id}.mp4",
                    world,
                    dense,
                )
            monitor = OnlineMonitor(dense, road_map)
            progress = None
            if self.progress is not None:

                def progress(frac: float, info: dict) -> None:
                    self.progress(job, frac, info)

            episode = Episode(
                world, obs, agent, specs, events, ep, monitor, self._actors,
                self.config.step_budget, recorder, progress, authored,
            )  # fmt: skip
            drive = episode.drive()
            return self._finish(
                job, route, ep, road_map, monitor, events, authored, drive, specs,
                track, t_wall,
            )  # fmt: skip
        finally:
            with contextlib.suppress(Exception):
                agent.destroy()

    def _build_agent(self):
        """The route's agent, its sensor specs and track (``NotDriven`` if not)."""
        cfg = self.config
        try:
            agent = open_agent(self.agent_cls, cfg, self.agent_process)
        except AgentSetupError as exc:
            raise NotDriven(AGENT_SETUP, f"{cfg.agent}: {exc}") from exc
        track = cfg.track or agent.track
        track = getattr(track, "value", track)
        if isinstance(track, str):
            track = track.lower()
        try:
            specs = ag.sensor_specs(agent.sensors())
            ag.validate_sensors(specs, str(track))
        except ag.InvalidSensorConfigError as exc:
            agent.destroy()
            raise NotDriven(SENSORS_INVALID, str(exc), "Rejected") from exc
        except AgentSetupError as exc:
            agent.destroy()
            raise NotDriven(AGENT_SETUP, str(exc)) from exc
        except BaseException:
            agent.destroy()
            raise
        return agent, specs, str(track)

    def _build_events(self, job: Job, route, dense):
        """The route's scenario events (seeded from the job) and authored scenarios.

        Returns ``(ScenarioEvents, Authored)``; ``NotDriven`` if they cannot be built.
        """
        r_events = np.random.default_rng(job.seed).spawn(1)[0]
        try:
            sset = ScenarioSet.parse(self.config.scenario_set)
            configs = scenario_file.resolve(sset.events, route.town)
            mode = "normal" if sset.events == "none" else "adversarial"
            events = ScenarioEvents.build(dense, configs, route.town, r_events, mode)
            return events, sset.attached(route.town)
        except Exception as exc:
            raise NotDriven(
                SIM_CRASHED, f"scenario build failed: {exc}", "Crashed"
            ) from exc

    def _weather(self, job: Job, route):
        if job.weather:
            return job.weather, wx.load(job.weather)
        w = wx.Weather.from_dict(route.weather)
        return wx.preset_name(w) or "route", w

    def _reset_world(self, job: Job, route, dense, specs, events, authored, weather):
        """The route's world (built or reused), reset at the route's start."""
        cfg = self.config
        world_specs = list(specs) + (recorder_specs() if cfg.record else [])
        traffic = (
            TrafficConfig(n_vehicles=cfg.n_vehicles, n_pedestrians=cfg.n_pedestrians)
            if cfg.traffic
            else None
        )
        hooks = list(events.mjcf_hooks) + authored.mjcf_hooks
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
            authored.setup(world)
        except Exception as exc:
            self.close_world()
            log.error("world build failed: %s", traceback.format_exc())
            raise NotDriven(
                SIM_CRASHED,
                f"world build failed: {type(exc).__name__}: {exc}",
                "Crashed",
            ) from exc
        return world, obs

    def _episode_log(self, job, route, dense, road_map, world, weather_name, track):
        cfg = self.config
        header = EpisodeHeader(
            town=road_map.town,
            route_id=str(route.id),
            index=job.index,
            seed=job.seed,
            weather=weather_name,
            scenarios=_scenario_name(cfg.scenario_set),
            mujoco_version=mujoco.__version__,
            world_seed=0,
            control_dt=world.config.control_dt,
            ego_length=cc.LENGTH,
            ego_width=cc.WIDTH,
            track=track,
            agent=cfg.agent,
            extra={"repetition": job.repetition, "condition": job.condition},
        )
        return EpisodeLog(
            header, dense, route.waypoints, n_lights=len(road_map.traffic_lights)
        )

    def _give_plan(self, agent, job, route, dense, road_map, world, track, weather):
        """The plan, as CARLA gives it (``NotDriven`` if the agent refuses it)."""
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
                        "weather": weather,
                        "scenarios": self.config.scenario_set,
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
            raise NotDriven(AGENT_SETUP, f"set_global_plan: {exc}") from exc

    def _finish(
        self, job, route, ep, road_map, monitor, events, authored, drive: Drive,
        specs, track, t_wall: float,
    ) -> RouteResult:  # fmt: skip
        """Freeze the log, release what must not be reused, judge the route."""
        cfg = self.config
        if drive.failure == SIM_CRASHED:
            self.close_world()
        ep.freeze()
        if drive.failure == DIVERGED or events.mjcf_hooks or authored:
            self.close_world()  # never reuse a world whose physics blew up
        if cfg.record:
            ep.save(Path(cfg.record) / f"route_{job.index:03d}_{route.id}.npz")
        result = outcome.judge(
            job,
            route,
            cfg,
            ep,
            road_map,
            drive.stop,
            drive.failure,
            drive.message,
            wall=time.perf_counter() - t_wall,
            monitor=monitor,
        )
        if drive.failure == SIM_CRASHED:
            result.fatal = "Crashed"
        result.extra.update(sensors=outcome.sensor_icons(specs), track=track)
        if events.events:  # the scenario events that fired, in order
            result.record["scenario_events"] = [
                name for _, name in ep.events if "/" not in name
            ]
        if authored:  # the authored scenarios attached, and their fired triggers
            result.record["authored_scenarios"] = authored.describe(ep)
        return result


def _scenario_name(spec: str) -> str:
    s = str(spec)
    return s if s in ("none", "all") else Path(s).stem
