"""The multi-ego counterpart of ``mjtown/Route-v0``: a PettingZoo parallel env.

Description:
    ``n_egos`` egos share one town with its traffic (on by default, as the Gym
    env); each drives its own route of the suite, all drawn by the reset seed
    (distinct routes of one town whose start points lie at least ``min_gap`` m
    apart). Each ego is judged by its own leaderboard log, monitor and criteria
    (``leaderboard.rl.task``); other egos count as vehicles for its collisions
    and show on its BEV. NPC vehicles and pedestrians follow their scripts.

Agents:
    ``ego_0 ... ego_{n-1}``. An ego leaves ``agents`` when its route ends (its car
    then holds the brake where it stopped); the episode ends when every ego is done.

Action, observation, reward, termination:
    per ego as ``mjtown/Route-v0`` (``leaderboard.rl.route_env``), with each ego's
    route record in its last ``info["route_score"]``.

Arguments:
    routes, routes_subset, n_egos, min_gap, obs, bev_size, px_per_m, action,
    reward, terminate_on, terminal_penalty, traffic, n_vehicles, n_pedestrians,
    weather, scoring, render_mode ("rgb_array": the BEVs of the egos side by side,
    ``render_egos`` of them), render_scale (pixels per BEV pixel).

Version History:
    v0: first release.
"""

from __future__ import annotations

import numpy as np
from pettingzoo import ParallelEnv

from leaderboard.episode import contact_positions
from leaderboard.rl import observation as ob
from leaderboard.rl.route_env import (
    DIVERGED,
    RouteSet,
    WorldCache,
    action_space,
    control_from,
    make_bev,
    weather_of,
)
from leaderboard.rl.task import RewardConfig, RouteTask
from leaderboard.types import RunConfig
from sim.types import Control, Pose2D
from worlds.errors import PhysicsDivergedError


class MultiRouteEnv(ParallelEnv):
    """See the module docstring."""

    metadata = {
        "name": "mjtown_multi_route_v0",
        "render_modes": ["rgb_array"],
        "render_fps": 20,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        routes: str = "town05_tiny",
        routes_subset: str | None = None,
        n_egos: int = 2,
        min_gap: float = 15.0,
        obs: str = "bev",
        bev_size: int = 192,
        px_per_m: float = 5.0,
        action: str = "control",
        reward="carl",
        terminate_on=None,
        terminal_penalty: float = 0.0,
        traffic: bool = True,
        n_vehicles: int | None = None,
        n_pedestrians: int | None = None,
        weather: str | None = None,
        scoring: str = "paper",
        render_mode: str | None = None,
        render_egos: int | None = None,
        render_scale: int = 1,
    ) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(
                f"render_mode: expected None or 'rgb_array': got {render_mode!r}"
            )
        if int(n_egos) < 1:
            raise ValueError(f"n_egos: expected >= 1: got {n_egos}")
        self.render_mode = render_mode
        self.render_egos = int(render_egos or n_egos)
        self.render_scale = max(1, int(render_scale))
        self.routes = RouteSet(routes, routes_subset)
        towns = {self.routes.suite.routes[p].town for p in self.routes.positions}
        if len(towns) != 1:
            raise ValueError(
                f"routes={routes!r}: expected the routes of one town for shared "
                f"egos: got {sorted(towns)}; to fix, pass routes_subset"
            )
        self.town = towns.pop()
        self.config = RunConfig(
            routes=routes, weather=weather, agent="rl-env", traffic=traffic,
            n_vehicles=n_vehicles, n_pedestrians=n_pedestrians, scoring=scoring,
        )  # fmt: skip
        self.reward_config = RewardConfig.make(reward, terminate_on, terminal_penalty)
        self.action_mode = action
        self.bev = make_bev(obs, bev_size, px_per_m)
        self.n_egos = int(n_egos)
        self.min_gap = float(min_gap)
        self.possible_agents = [f"ego_{i}" for i in range(self.n_egos)]
        self.agents: list[str] = []
        self._obs_spaces = {
            a: ob.observation_space(self.bev) for a in self.possible_agents
        }
        self._act_spaces = {a: action_space(action) for a in self.possible_agents}
        self._worlds = WorldCache(self.config, [], n_egos=self.n_egos)
        self._starts = {
            p: self.routes.dense(p).points[0] for p in self.routes.positions
        }

    def observation_space(self, agent: str):
        """See base class."""
        return self._obs_spaces[agent]

    def action_space(self, agent: str):
        """See base class."""
        return self._act_spaces[agent]

    @property
    def world(self):
        """The shared ``sim.world.World``."""
        return self._worlds.world

    def _pick(self, rng: np.random.Generator) -> list[int]:
        order = rng.permutation(self.routes.positions)
        out: list[int] = []
        for p in order.tolist():
            s = self._starts[p]
            if all(np.linalg.norm(s - self._starts[q]) >= self.min_gap for q in out):
                out.append(int(p))
                if len(out) == self.n_egos:
                    return out
        raise ValueError(
            f"routes: expected {self.n_egos} routes starting {self.min_gap} m apart: "
            f"found {len(out)}; to fix, lower n_egos or min_gap"
        )

    def reset(self, seed: int | None = None, options: dict | None = None):
        """Start every ego on its route. ``options["routes"]``: positions, one each."""
        if seed is None:
            seed = int(np.random.SeedSequence().entropy % (2**31))
        rng = np.random.default_rng(int(seed))
        picks = (options or {}).get("routes")
        pos = [int(p) for p in picks] if picks is not None else self._pick(rng)
        if len(pos) != self.n_egos:
            raise ValueError(f"options['routes']: expected {self.n_egos} positions")
        jobs = [self.routes.job(p, int(seed), self.config.weather) for p in pos]
        route0 = self.routes.suite.routes[pos[0]]
        _, weather = weather_of(jobs[0], route0)
        world = self._worlds.get(self.town, weather, [])
        dense = [self.routes.dense(p) for p in pos]
        spawns = [
            Pose2D(float(d.points[0, 0]), float(d.points[0, 1]), float(d.yaw[0]),
                   float(d.points[0, 2]))
            for d in dense
        ]  # fmt: skip
        world.reset(seed=jobs[0].seed, spawn=spawns)
        road_map = self.routes.road_map(self.town)
        self.tasks, self.builders = {}, {}
        for i, a in enumerate(self.possible_agents):
            route = self.routes.suite.routes[pos[i]]
            self.tasks[a] = RouteTask(
                jobs[i], route, dense[i], road_map, self.config, self.reward_config,
                self._worlds.actors, world.egos[i].geom_ids, world.config.control_dt,
            )  # fmt: skip
            self.builders[a] = ob.RouteObservation(road_map, dense[i], self.bev)
            self.builders[a].reset()
        self._last = {a: np.zeros(3, np.float32) for a in self.possible_agents}
        self.agents = list(self.possible_agents)
        obs = {a: self._observe(a) for a in self.agents}
        infos = {
            a: {"route": pos[i], "route_id": int(self.tasks[a].route.id)}
            for i, a in enumerate(self.agents)
        }
        return obs, infos

    def _observe(self, agent: str) -> dict:
        i = self.possible_agents.index(agent)
        st = self.world.ego_state(i)
        idx = self.tasks[agent].monitor.index
        return self.builders[agent](self.world, st, idx, self._last[agent], i)

    def step(self, actions: dict):
        """See base class. A live ego missing from ``actions`` holds the brake."""
        world = self.world
        controls = []
        for a in self.possible_agents:
            act = actions.get(a) if a in self.agents else None
            controls.append(
                control_from(act, self.action_mode) if act is not None
                else Control(brake=1.0)
            )  # fmt: skip
        rewards, terms, truncs, infos = {}, {}, {}, {}
        try:
            world.advance(controls)
        except PhysicsDivergedError as exc:
            for a in self.agents:
                rec = self.tasks[a].finish(DIVERGED, str(exc))
                rewards[a], terms[a], truncs[a] = 0.0, True, False
                infos[a] = {"route_score": rec, "diverged": True}
            obs = {a: self._zero_obs(a) for a in self.agents}
            self.agents = []
            return obs, rewards, terms, truncs, infos
        for i, a in enumerate(self.possible_agents):
            if a not in self.agents:
                continue
            c = controls[i]
            self._last[a] = np.array([c.steer, c.throttle, c.brake], np.float32)
            task = self.tasks[a]
            contacts = world.egos[i].contacts()
            cpos = None
            if len(contacts):
                cpos = contact_positions(world.data, task.ego_geoms, contacts[:, 0])
                bad = ~np.isfinite(cpos).all(axis=1)
                cpos[bad] = world.ego_state(i).position
            r, t = task.step(world, i, c, contacts, cpos)
            rewards[a], terms[a], truncs[a] = r, task.done, False
            infos[a] = {"terms": t, "rc": task.rc, "ip": task.ip}
            if task.done:
                infos[a]["ended_by"] = task.ended_by
                infos[a]["route_score"] = task.finish()
        obs = {a: self._observe(a) for a in self.agents}
        self.agents = [a for a in self.agents if not terms[a]]
        return obs, rewards, terms, truncs, infos

    def _zero_obs(self, agent: str) -> dict:
        sp = self._obs_spaces[agent]
        return {k: np.zeros(s.shape, s.dtype) for k, s in sp.items()}

    def state(self) -> np.ndarray:
        """Every ego's (x, y, yaw, speed) concatenated."""
        out = []
        for i in range(self.n_egos):
            st = self.world.ego_state(i)
            out += [st.position[0], st.position[1], st.yaw, st.speed]
        return np.asarray(out, dtype=np.float64)

    def render(self):
        """The first ``render_egos`` egos' BEVs side by side, in rgb_array mode."""
        if self.render_mode != "rgb_array":
            return None
        if self.bev is None:
            raise ValueError("render: needs obs='bev'")
        from sim.bev import colorize

        tiles = []
        w = self.world
        lights = w.actors().signals.state if w.traffic is not None else None
        for i, a in enumerate(self.possible_agents[: self.render_egos]):
            b = self.builders[a]
            st = self.world.ego_state(i)
            k = max(self.tasks[a].monitor.index, 0)
            bev = b.renderer.render(
                st.position[:2], st.yaw, b.points[k : k + 80, :2], lights
            )
            img = colorize(bev, self.bev)
            tiles.append(img)
        img = np.concatenate(tiles, axis=1)
        s = self.render_scale
        return np.repeat(np.repeat(img, s, 0), s, 1) if s > 1 else img

    def close(self) -> None:
        """See base class."""
        self._worlds.close()


def parallel_env(**kwargs) -> MultiRouteEnv:
    """Factory in PettingZoo's style."""
    return MultiRouteEnv(**kwargs)
