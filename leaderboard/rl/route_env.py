"""``mjtown/Route-v0``: drive the leaderboard's routes, judged by its criteria.

Description:
    Each episode one route of a suite (``routes="town05_tiny"``, any suite name or a
    routes ``.xml``), picked by the reset seed uniformly over the whole suite (or
    ``routes_subset``), in its town with the town's traffic (on by default) and
    optionally the scenario events (``scenarios="all"``). The episode is the
    leaderboard's: the ego starts at the route's first dense point, the same seed
    derivation (``reset(seed=S, options={"route": p})`` is ``leaderboard run --seed
    S``'s job of route position ``p``), the same per-step log and ``OnlineMonitor``.

Action space:
    ``action="control"``: ``Box(3)`` float32 steer [-1, 1], throttle [0, 1], brake
    [0, 1]. ``action="accel"``: ``Box(2)`` in [-1, 1]: steer, and an acceleration
    command (> 0 throttle, < 0 brake).

Observation space:
    ``Dict`` (``leaderboard.rl.observation``): ``"bev"`` ``(7, H, W)`` uint8 (with
    ``obs="bev"``; ``bev_size``, ``px_per_m``), ``"measurements"`` ``(15,)`` float32,
    and with ``sensors`` a suite name, one entry per sensor id as ``sim.spaces``.

Rewards:
    ``leaderboard.rl.task``: CaRL's simple reward by default (route progress scaled
    by the infraction penalty); every term in ``info["terms"]``.

Termination:
    the leaderboard's stops (route completed, deviation > 30 m, blocked 180 s,
    timeout), an infraction in ``terminate_on`` (default: any collision), or a
    physics divergence. The last step's ``info["route_score"]`` is the route record
    ``leaderboard run`` writes for the same drive (DS, RC, IP, infractions).

Truncation:
    after ``max_steps`` control steps if given (the route timeout ends every route).

Version History:
    v0: first release.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from leaderboard.episode import EventMarks, actor_names, contact_positions
from leaderboard.jobs import ONE_WEATHER, episode_seed, load_suite, parse_subset
from leaderboard.rl import observation as ob
from leaderboard.rl.task import RewardConfig, RouteTask
from leaderboard.types import Job, RunConfig
from scenarios import scenario_file
from scenarios import weather as wx
from scenarios.events.runner import ScenarioEvents
from scenarios.routes import planner
from sim import spaces as sp
from sim import suites as sensor_suites
from sim.bev import BevConfig
from sim.env import gl_fork_guard
from sim.types import Control, Pose2D
from worlds.errors import PhysicsDivergedError

DIVERGED = "Physics diverged"


def control_from(action, mode: str) -> Control:
    """An action array to a clipped ``Control`` (``mode``: "control" or "accel")."""
    a = np.asarray(action, dtype=np.float64).reshape(-1)
    if mode == "accel":
        steer = float(np.clip(a[0], -1.0, 1.0))
        acc = float(np.clip(a[1], -1.0, 1.0))
        return Control(steer, max(acc, 0.0), max(-acc, 0.0))
    return sp.control_from_action(a)


def action_space(mode: str) -> gym.spaces.Box:
    """The action space of an action mode."""
    if mode == "accel":
        return gym.spaces.Box(-1.0, 1.0, (2,), np.float32)
    if mode == "control":
        return sp.ego_action_space()
    raise ValueError(
        f"action: expected 'control' or 'accel': got {mode!r}; to fix, pass one"
    )


class RouteSet:
    """A suite's routes, their dense plans (cached) and the leaderboard's jobs.

    Args:
        routes: suite name or routes ``.xml`` path.
        routes_subset: CARLA's "0,3-5" selection of route positions (None: all).
    """

    def __init__(self, routes: str, routes_subset: str | None = None) -> None:
        try:
            self.suite = load_suite(routes)
        except ValueError as exc:
            raise ValueError(f"routes={routes!r}: {exc}") from None
        self.positions = parse_subset(routes_subset, len(self.suite.routes))
        self._dense: dict[int, object] = {}
        self._maps: dict[str, object] = {}

    def road_map(self, town: str):
        """The town's road map (loaded once)."""
        m = self._maps.get(town)
        if m is None:
            m = self._maps[town] = planner.road_map_for(town)
        return m

    def pick(self, rng: np.random.Generator) -> int:
        """A route position drawn uniformly from the set."""
        return int(self.positions[int(rng.integers(len(self.positions)))])

    def dense(self, pos: int):
        """The dense route of position ``pos`` (planned once)."""
        d = self._dense.get(pos)
        if d is None:
            d = self._dense[pos] = planner.plan_route(self.suite.routes[pos])
        return d

    def job(self, pos: int, base_seed: int, weather: str | None) -> Job:
        """The leaderboard's job for route ``pos`` under ``--seed base_seed``."""
        route = self.suite.routes[pos]
        if weather is None:
            name = "" if route.weather else ONE_WEATHER
        else:
            name = wx.preset_name(wx.load(weather)) or str(weather)
        return Job(
            index=0, route_pos=pos, route_id=int(route.id), town=route.town,
            repetition=0, condition=0, weather=name,
            seed=episode_seed(base_seed, pos, 0), base_seed=base_seed,
        )  # fmt: skip


class WorldCache:
    """Builds the World of a route, reused across episodes like ``RouteRunner``'s.

    Args:
        config: traffic switches and counts.
        specs: sensor specs mounted on every ego.
        n_egos: egos in the world.
    """

    def __init__(self, config: RunConfig, specs, n_egos: int = 1) -> None:
        self.config, self.specs, self.n_egos = config, list(specs), n_egos
        self.world = None
        self.key = None
        self.actors: list[str] = []

    def get(self, town: str, weather, hooks):
        """The World for (town, weather, scenario props); rebuilt when they change."""
        from sim.traffic import TrafficConfig
        from sim.world import World

        cfg = self.config
        traffic = (
            TrafficConfig(n_vehicles=cfg.n_vehicles, n_pedestrians=cfg.n_pedestrians)
            if cfg.traffic
            else None
        )
        key = (town, weather, traffic) if not hooks else ("props", id(hooks))
        if self.world is None or key != self.key:
            self.close()
            gl_fork_guard(self.specs)
            self.world = World(
                town, sensors=self.specs, traffic=traffic, weather=weather,
                mjcf_hooks=hooks, n_egos=self.n_egos,
            )  # fmt: skip
            self.key = key
            self.actors = actor_names(self.world)
        return self.world

    def close(self) -> None:
        """Release the world."""
        if self.world is not None:
            self.world.close()
        self.world, self.key = None, None


def weather_of(job: Job, route):
    """``(name, Weather)`` of a job, as ``RouteRunner._weather``."""
    if job.weather:
        return job.weather, wx.load(job.weather)
    w = wx.Weather.from_dict(route.weather)
    return wx.preset_name(w) or "route", w


def build_events(job: Job, dense, town: str, scenarios: str):
    """The route's ``ScenarioEvents`` with the runner's seed stream."""
    rng = np.random.default_rng(job.seed)
    r_events = rng.spawn(1)[0]
    configs = scenario_file.resolve(scenarios, town)
    mode = "normal" if scenarios == "none" else "adversarial"
    return ScenarioEvents.build(dense, configs, town, r_events, mode)


def make_bev(obs: str, bev_size: int, px_per_m: float) -> BevConfig | None:
    """The raster geometry for ``obs`` ("bev" or "measurements")."""
    if obs == "bev":
        return BevConfig(size=int(bev_size), px_per_m=float(px_per_m))
    if obs == "measurements":
        return None
    raise ValueError(f"obs: expected 'bev' or 'measurements': got {obs!r}")


class RouteEnv(gym.Env):
    """See the module docstring."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        routes: str = "town05_tiny",
        routes_subset: str | None = None,
        obs: str = "bev",
        bev_size: int = 192,
        px_per_m: float = 5.0,
        sensors: str = "none",
        action: str = "control",
        reward="carl",
        terminate_on=None,
        terminal_penalty: float = 0.0,
        traffic: bool = True,
        n_vehicles: int | None = None,
        n_pedestrians: int | None = None,
        scenarios: str = "none",
        weather: str | None = None,
        scoring: str = "paper",
        max_steps: int | None = None,
        render_mode: str | None = None,
    ) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(
                f"render_mode: expected None or 'rgb_array': got {render_mode!r}"
            )
        self.render_mode = render_mode
        self.routes = RouteSet(routes, routes_subset)
        self.config = RunConfig(
            routes=routes, scenarios=scenarios, weather=weather, agent="rl-env",
            traffic=traffic, n_vehicles=n_vehicles, n_pedestrians=n_pedestrians,
            scoring=scoring,
        )  # fmt: skip
        self.reward_config = RewardConfig.make(reward, terminate_on, terminal_penalty)
        self.action_mode = action
        self.action_space = action_space(action)
        self.bev = make_bev(obs, bev_size, px_per_m)
        self.specs = sensor_suites.load(sensors)
        space = ob.observation_space(self.bev)
        for spec in self.specs:
            space.spaces[spec.id] = sp.sensor_space(spec)
        self.observation_space = space
        self.max_steps = max_steps
        self._worlds = WorldCache(self.config, self.specs)
        self.task: RouteTask | None = None
        self._obs_builder = None
        self._last = np.zeros(3, np.float32)

    @property
    def world(self):
        """The ``sim.world.World`` of the current episode."""
        return self._worlds.world

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start a route. ``options``: ``route`` (a suite position), ``seed_base``."""
        super().reset(seed=seed)
        options = options or {}
        base = int(seed) if seed is not None else int(self.np_random.integers(2**31))
        pos = options.get("route")
        pos = self.routes.pick(self.np_random) if pos is None else int(pos)
        route = self.routes.suite.routes[pos]
        dense = self.routes.dense(pos)
        road_map = self.routes.road_map(route.town)
        job = self.routes.job(pos, base, self.config.weather)
        _, weather = weather_of(job, route)
        self.events = build_events(job, dense, route.town, self.config.scenario_set)
        self._marks = EventMarks(self.events)
        world = self._worlds.get(route.town, weather, self.events.mjcf_hooks)
        p0, yaw0 = dense.points[0], float(dense.yaw[0])
        world.reset(
            seed=job.seed, spawn=Pose2D(float(p0[0]), float(p0[1]), yaw0, float(p0[2]))
        )
        self.events.setup(world)
        self.task = RouteTask(
            job, route, dense, road_map, self.config, self.reward_config,
            self._worlds.actors, world.ego.geom_ids, world.config.control_dt,
        )  # fmt: skip
        if self._obs_builder is None or self._obs_builder.route is not dense:
            self._obs_builder = ob.RouteObservation(road_map, dense, self.bev)
        self._obs_builder.reset()
        self._last = np.zeros(3, np.float32)
        self._steps = 0
        info = {"route": pos, "route_id": int(route.id), "seed": job.seed}
        return self._observe(world), info

    def _observe(self, world) -> dict:
        st = world.ego_state(0)
        obs = self._obs_builder(world, st, self.task.monitor.index, self._last)
        if self.specs:
            o = world.observe(0)
            obs.update(sp.ego_observation(o.ego, o.sensors, self.specs))
            obs.pop("state", None)
        return obs

    def step(self, action):
        """See base class."""
        if self.task is None or self.task.done or self.task.result is not None:
            raise RuntimeError("step() after the episode ended: call reset() first")
        control = control_from(action, self.action_mode)
        world, task = self.world, self.task
        acts = self.events.step(world) if self.events.events else None
        try:
            world.advance([control], acts or None)
        except PhysicsDivergedError as exc:
            rec = task.finish(DIVERGED, str(exc))
            obs = self._observe_safe()
            return obs, 0.0, True, False, {"route_score": rec, "diverged": True}
        self._steps += 1
        self._last = np.array(
            [control.steer, control.throttle, control.brake], np.float32
        )
        contacts = world.egos[0].contacts()
        cpos = None
        if len(contacts):
            cpos = contact_positions(world.data, task.ego_geoms, contacts[:, 0])
            bad = ~np.isfinite(cpos).all(axis=1)
            cpos[bad] = world.ego_state(0).position
        reward, terms = task.step(world, 0, control, contacts, cpos)
        if self.events.events:
            self._marks.mark(task.log, len(task.log) - 1)
        terminated = task.done
        truncated = (
            not terminated and self.max_steps is not None
            and self._steps >= self.max_steps
        )  # fmt: skip
        info = {"terms": terms, "rc": task.rc, "ip": task.ip}
        if terminated or truncated:
            info["ended_by"] = task.ended_by or "max_steps"
            info["route_score"] = task.finish()
        return self._observe(world), reward, terminated, truncated, info

    def _observe_safe(self):
        return {
            k: np.zeros(s.shape, s.dtype) for k, s in self.observation_space.items()
        }

    def render(self):
        """An RGB picture of the BEV (``sim.bev.colorize``), in rgb_array mode."""
        if self.render_mode != "rgb_array":
            return None
        from sim.bev import colorize

        if self.bev is None:
            raise ValueError("render: needs obs='bev'")
        world = self.world
        st = world.ego_state(0)
        obs = self._obs_builder.renderer.render(
            st.position[:2], st.yaw,
            self._obs_builder.points[max(self.task.monitor.index, 0):][:80, :2],
            world.actors().signals.state if world.traffic is not None else None,
        )  # fmt: skip
        return colorize(obs, self.bev)

    def close(self) -> None:
        """See base class."""
        self._worlds.close()


def register_envs() -> None:
    """Register ``mjtown/Route-v0`` (idempotent; also done on gymnasium's import)."""
    from gymnasium.envs import registration

    from mjtown_gym_autoload import register_all

    register_all(registration)


register_envs()
