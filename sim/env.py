"""PettingZoo parallel environment: egos, NPC vehicles and pedestrians as agents.

Description:
    A town with one or more ego cars driven by the caller and scripted traffic.
    Every NPC vehicle and pedestrian is an agent too: it follows its script unless
    the caller supplies its action for the step, so a multi-agent learner can take
    over any subset of the traffic. Several egos share one town (the CARLA
    leaderboard evaluates one ego only).

Agents:
    ``ego_0 ... ego_{n-1}``, ``npc_0 ... npc_{N-1}`` (vehicles), ``ped_0 ...
    ped_{M-1}`` (pedestrians). Egos leave ``agents`` when terminated or
    truncated; when every ego is done, the episode ends for all.

Action space:
    ego: ``Box(3)`` float32 (steer [-1, 1], throttle [0, 1], brake [0, 1]).
    npc: ``Box(1)`` longitudinal acceleration [m/s^2] in [-8, 3].
    ped: ``Box(2)`` world-frame velocity [m/s] in [-2.5, 2.5].

Observation space:
    ego: ``Dict`` with ``"state"`` ``(9,)`` (x, y, z, yaw, speed, vx, vy, yaw rate,
    steering angle) and one entry per sensor id (see ``sim.spaces``).
    npc: ``(6,)`` x, y, yaw, speed, lane id, s. ped: ``(6,)`` x, y, vx, vy, yaw,
    on-crosswalk flag. ``state()`` concatenates every agent's state vector.

Rewards:
    ego: metres driven forward in the step, minus 1 for a step with a collision
    (vehicle, pedestrian or static object). NPCs and pedestrians: 0.

Termination:
    an ego terminates when the physics diverges, or on a collision if
    ``terminate_on_collision``.

Truncation:
    every agent after ``max_steps`` control steps (20 Hz).

Arguments:
    town (default Town05, as the Gym env), n_egos, sensors (a suite name of
    ``sim.suites`` or a list of specs), traffic (``"default"``: the town's
    densities, as the Gym env; a ``sim.traffic.TrafficConfig``; or None),
    max_steps, terminate_on_collision, world_seed, render_mode ("rgb_array": a
    chase view), render_ego (whose chase view), render_size ((height, width) px),
    render_distance (camera distance [m]).

Spawns:
    ``reset(seed)`` draws ego_0's spawn point uniformly from all the town's spawn
    points (``options["spawn"]`` picks one, or one per ego).

Version History:
    v0: first release.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import mujoco
import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from sim import spaces as sp
from sim import suites
from sim.sensors import SensorSpec
from sim.types import Control
from sim.world import World
from worlds.errors import PhysicsDivergedError
from worlds.semantics import SemanticClass

# Classes whose contact with an ego counts as a collision for the reward.
COLLISION_CLASSES = np.array(
    sorted(
        set(range(len(SemanticClass)))
        - {
            SemanticClass.ROAD,
            SemanticClass.ROAD_LINE,
            SemanticClass.SIDEWALK,
            SemanticClass.GROUND,
            SemanticClass.TERRAIN,
            SemanticClass.BRIDGE,
        }
    )
)


def _resolve_sensors(sensors: str | Sequence[SensorSpec]) -> list[SensorSpec]:
    return suites.load(sensors) if isinstance(sensors, str) else list(sensors)


_GL_PID: int | None = None  # the process whose envs opened GL contexts


def gl_fork_guard(specs: Sequence[SensorSpec]) -> None:
    """Refuse to open GL contexts in a process forked after its parent opened some.

    A forked copy of an EGL context hangs on its first render (no error). Call
    before building a World with cameras: raises ``RuntimeError`` naming the fix
    when this process is a fork of one whose envs already hold GL contexts.
    """
    global _GL_PID
    if not any(s.type.startswith("sensor.camera") for s in specs):
        return
    pid = os.getpid()
    if _GL_PID is not None and _GL_PID != pid:
        raise RuntimeError(
            f"expected a process that did not inherit GL contexts: process {pid} was "
            f"forked from {_GL_PID}, which had built camera envs (a forked EGL "
            "context hangs); to fix, build the envs only in the workers (mjtown "
            "envs build their worlds on the first reset) or use "
            "AsyncVectorEnv(..., context='spawn')"
        )
    _GL_PID = pid


class DrivingParallelEnv(ParallelEnv):
    """See the module docstring."""

    metadata = {
        "name": "mjtown_driving_v0",
        "render_modes": ["rgb_array"],
        "render_fps": 20,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        town: str = "Town05",
        n_egos: int = 1,
        sensors: str | Sequence[SensorSpec] = "none",
        traffic="default",
        max_steps: int = 1000,
        terminate_on_collision: bool = False,
        world_seed: int = 0,
        render_mode: str | None = None,
        render_ego: str = "ego_0",
        render_size: tuple[int, int] = (240, 320),
        render_distance: float = 12.0,
    ) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(
                f"expected render_mode None or 'rgb_array': got {render_mode!r}"
            )
        if isinstance(traffic, str) and traffic == "default":
            from sim.traffic import TrafficConfig

            traffic = TrafficConfig()
        self.render_mode = render_mode
        self.render_size = (int(render_size[0]), int(render_size[1]))
        self.render_distance = float(render_distance)
        self.specs = _resolve_sensors(sensors)
        gl_fork_guard(self.specs)
        self.world = World(
            town,
            sensors=self.specs,
            n_egos=n_egos,
            traffic=traffic,
            world_seed=world_seed,
        )
        self.max_steps = int(max_steps)
        self.terminate_on_collision = terminate_on_collision
        self.ego_ids = list(self.world.ego_names)
        if render_ego not in self.ego_ids:
            raise ValueError(
                f"render_ego: expected one of {self.ego_ids}: got {render_ego!r}"
            )
        self.render_ego = render_ego
        tr = self.world.traffic
        self.npc_ids = list(tr.vehicle_names) if tr is not None else []
        self.ped_ids = list(tr.pedestrian_names) if tr is not None else []
        self.possible_agents = self.ego_ids + self.npc_ids + self.ped_ids
        self.agents: list[str] = []
        # One space object per agent (seeding one agent's space must not move
        # another's), the same object on every call.
        self._obs_spaces = {a: self._make_obs_space(a) for a in self.possible_agents}
        self._act_spaces = {a: self._make_act_space(a) for a in self.possible_agents}
        size = (
            len(self.ego_ids) * sp.EGO_STATE_SIZE
            + len(self.npc_ids) * sp.NPC_STATE_SIZE
            + len(self.ped_ids) * sp.PED_STATE_SIZE
        )
        self.state_space = spaces.Box(-np.inf, np.inf, (size,), np.float64)
        self._steps = 0
        self._renderer = None

    # -------------------------------------------------------------- spaces
    def _make_obs_space(self, agent: str) -> spaces.Space:
        if agent.startswith("ego_"):
            return sp.ego_observation_space(self.specs)
        size = sp.NPC_STATE_SIZE if agent.startswith("npc_") else sp.PED_STATE_SIZE
        return spaces.Box(-np.inf, np.inf, (size,), np.float64)

    def _make_act_space(self, agent: str) -> spaces.Space:
        if agent.startswith("ego_"):
            return sp.ego_action_space()
        if agent.startswith("npc_"):
            return sp.npc_action_space()
        return sp.pedestrian_action_space()

    def observation_space(self, agent: str) -> spaces.Space:
        """See base class."""
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        """See base class."""
        return self._act_spaces[agent]

    # -------------------------------------------------------------- episode
    def reset(self, seed: int | None = None, options: dict | None = None):
        """See base class. ``options["spawn"]``: spawn index or one per ego."""
        if seed is None:
            seed = int(np.random.SeedSequence().entropy % (2**31))
        spawn = (options or {}).get("spawn")
        if spawn is None:  # uniform over every spawn point of the town
            n = max(len(self.world.road_map.spawn_points), 1)
            spawn = int(np.random.default_rng(int(seed)).integers(n))
        self.world.reset(seed=int(seed), spawn=spawn)
        self.agents = list(self.possible_agents)
        self._alive_egos = set(self.ego_ids)
        self._steps = 0
        obs = self._observations(self.agents)
        return obs, {a: {} for a in self.agents}

    def step(self, actions: dict[str, np.ndarray]):
        """See base class. Agents missing from ``actions`` follow their script."""
        controls = []
        for ego in self.ego_ids:
            a = actions.get(ego)
            if ego not in self._alive_egos or a is None:
                controls.append(Control(brake=1.0))
            else:
                controls.append(sp.control_from_action(a))
        npc_actions = {
            k: np.asarray(v, dtype=np.float64)
            for k, v in actions.items()
            if not k.startswith("ego_") and k in self.agents
        }
        diverged = False
        x_before = [e.state() for e in self.world.egos]
        try:
            self.world.advance(controls, npc_actions or None)
        except PhysicsDivergedError:
            diverged = True
        self._steps += 1
        truncated = self._steps >= self.max_steps
        rewards, terms, truncs, infos = {}, {}, {}, {}
        for i, ego in enumerate(self.ego_ids):
            if ego not in self.agents:
                continue
            st = self.world.egos[i].state()
            d = st.position[:2] - x_before[i].position[:2]
            fwd = float(d[0] * np.cos(st.yaw) + d[1] * np.sin(st.yaw))
            contacts = self.world.egos[i].contacts()
            hit = (
                bool(np.isin(contacts[:, 1], COLLISION_CLASSES).any())
                if len(contacts)
                else False
            )
            rewards[ego] = fwd - (1.0 if hit else 0.0)
            terms[ego] = diverged or (hit and self.terminate_on_collision)
            truncs[ego] = truncated
            infos[ego] = {
                "collision": hit,
                "collision_classes": sorted({int(c) for c in contacts[:, 1]}),
                "speed": st.speed,
            }
        for a in self.agents:
            if a not in rewards:
                rewards[a], terms[a], truncs[a], infos[a] = 0.0, diverged, truncated, {}
        live = [a for a in self.agents if not (terms[a] or truncs[a])]
        for e in self.ego_ids:
            if e in self._alive_egos and e not in live:
                self._alive_egos.discard(e)
        if not self._alive_egos:  # every ego done: the episode ends for all
            for a in self.agents:
                truncs[a] = truncs[a] or not terms[a]
            live = []
        obs = self._observations(self.agents)
        self.agents = live
        return obs, rewards, terms, truncs, infos

    # -------------------------------------------------------------- observations
    def _npc_vectors(self) -> np.ndarray:
        s, r = self.world.actors(), self.world.actor_table.vehicle_rows
        v = self.world.traffic.vehicles  # the lane state is the traffic's own
        return np.column_stack(
            [s.pos[r, 0], s.pos[r, 1], s.yaw[r], s.speed[r], v.lane, v.s]
        ).astype(np.float64)

    def _ped_vectors(self) -> np.ndarray:
        s, r = self.world.actors(), self.world.actor_table.walker_rows
        p = self.world.traffic.pedestrians
        return np.column_stack(
            [
                s.pos[r, 0],
                s.pos[r, 1],
                s.vel[r, 0],
                s.vel[r, 1],
                s.yaw[r],
                p.on_crosswalk,
            ]
        ).astype(np.float64)

    def _observations(self, agents: Sequence[str]) -> dict[str, object]:
        out: dict[str, object] = {}
        for i, ego in enumerate(self.ego_ids):
            if ego in agents:
                o = self.world.observe(i)
                out[ego] = sp.ego_observation(o.ego, o.sensors, self.specs)
        if self.npc_ids:
            vec = self._npc_vectors()
            for i, a in enumerate(self.npc_ids):
                if a in agents:
                    out[a] = vec[i].copy()
        if self.ped_ids:
            vec = self._ped_vectors()
            for i, a in enumerate(self.ped_ids):
                if a in agents:
                    out[a] = vec[i].copy()
        return out

    def state(self) -> np.ndarray:
        """Global state: every ego's, NPC's and pedestrian's state vector."""
        parts = [sp.ego_state_vector(e.state()) for e in self.world.egos]
        if self.npc_ids:
            parts.append(self._npc_vectors().ravel())
        if self.ped_ids:
            parts.append(self._ped_vectors().ravel())
        return np.concatenate(parts) if parts else np.zeros(0)

    # -------------------------------------------------------------- rendering
    def render(self) -> np.ndarray | None:
        """A chase view of ``render_ego`` (``(*render_size, 3)`` uint8), rgb_array."""
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            h, w = self.render_size
            vis = self.world.model.vis.global_
            vis.offheight, vis.offwidth = max(vis.offheight, h), max(vis.offwidth, w)
            self._renderer = mujoco.Renderer(self.world.model, h, w)
            self._renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
            self._cam = mujoco.MjvCamera()
            self._opt = mujoco.MjvOption()
            self._opt.geomgroup[:] = (1, 1, 1, 0, 0, 0)
        st = self.world.egos[self.ego_ids.index(self.render_ego)].state()
        self._cam.lookat[:] = st.position + np.array([0.0, 0.0, 1.0])
        self._cam.distance = self.render_distance
        self._cam.elevation = -20.0
        self._cam.azimuth = float(np.degrees(st.yaw))
        self._renderer.update_scene(self.world.data, self._cam, scene_option=self._opt)
        return self._renderer.render()

    def close(self) -> None:
        """See base class."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self.world.close()


def parallel_env(**kwargs) -> DrivingParallelEnv:
    """Factory in PettingZoo's style: ``sim.env.parallel_env(town="Town05")``."""
    return DrivingParallelEnv(**kwargs)
