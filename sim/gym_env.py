"""Gymnasium single-ego environment over a town with scripted traffic.

Description:
    One ego car driven by the agent in a town with NPC vehicles, pedestrians and
    cycling traffic lights (``sim.traffic``). Registered as ``mjtown/<Town>-v0``
    for every town, e.g. ``gymnasium.make("mjtown/Town05-v0", sensors="cameras")``
    (on ``import sim.gym_env``, and without any import through the installed
    ``mjtown-gymnasium.pth``).

Action space:
    ``Box(3)`` float32: steer [-1, 1] (positive right), throttle [0, 1], brake [0, 1].

Observation space:
    ``Dict``: ``"state"`` ``(9,)`` float64 (x, y, z [m], yaw [rad], speed [m/s], vx,
    vy [m/s], yaw rate [rad/s], steering angle [rad]) and one entry per sensor id of
    the suite (see ``sim.spaces``).

Rewards:
    metres driven forward in the step, minus 1 for a step with a collision.

Termination:
    physics divergence, or a collision if ``terminate_on_collision``.

Truncation:
    after ``max_steps`` control steps at 20 Hz.

Arguments:
    town, sensors (suite name or specs), traffic (a ``TrafficConfig``, ``"default"``
    for the town's densities, or None), max_steps, terminate_on_collision,
    world_seed, render_mode.

Version History:
    v0: first release.
"""

from __future__ import annotations

from collections.abc import Sequence

import gymnasium as gym
import numpy as np

from sim import spaces as sp
from sim.env import DrivingParallelEnv
from sim.sensors import SensorSpec


class DrivingEnv(gym.Env):
    """See the module docstring."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        town: str = "Town05",
        sensors: str | Sequence[SensorSpec] = "none",
        traffic="default",
        max_steps: int = 1000,
        terminate_on_collision: bool = False,
        world_seed: int = 0,
        render_mode: str | None = None,
    ) -> None:
        if isinstance(traffic, str) and traffic == "default":
            from sim.traffic import TrafficConfig

            traffic = TrafficConfig()
        from sim.env import _resolve_sensors

        specs = _resolve_sensors(sensors)
        self._kwargs = dict(
            town=town,
            n_egos=1,
            sensors=specs,
            traffic=traffic,
            max_steps=max_steps,
            terminate_on_collision=terminate_on_collision,
            world_seed=world_seed,
            render_mode=render_mode,
        )
        # The World (and its GL contexts) is built on the first reset, so a vector
        # env's parent, which builds one env to read the spaces, holds no GL
        # context when it forks the workers.
        self._env: DrivingParallelEnv | None = None
        self.render_mode = render_mode
        self.observation_space = sp.ego_observation_space(specs)
        self.action_space = sp.ego_action_space()

    def _inner(self) -> DrivingParallelEnv:
        if self._env is None:
            self._env = DrivingParallelEnv(**self._kwargs)
        return self._env

    @property
    def world(self):
        """The underlying ``sim.world.World`` (built on first use)."""
        return self._inner().world

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """See base class."""
        super().reset(seed=seed)
        if seed is None:
            seed = int(self.np_random.integers(2**31))
        obs, infos = self._inner().reset(seed=seed, options=options)
        return obs["ego_0"], infos["ego_0"]

    def step(self, action: np.ndarray):
        """See base class."""
        obs, rew, term, trunc, info = self._inner().step({"ego_0": action})
        return obs["ego_0"], rew["ego_0"], term["ego_0"], trunc["ego_0"], info["ego_0"]

    def render(self):
        """See base class."""
        return self._inner().render()

    def close(self) -> None:
        """See base class."""
        if self._env is not None:
            self._env.close()
            self._env = None


def register_envs() -> None:
    """Register ``mjtown/<Town>-v0`` for every town (idempotent)."""
    from gymnasium.envs.registration import register, registry

    from worlds.towns import TOWN_NAMES

    for town in TOWN_NAMES:
        env_id = f"mjtown/{town}-v0"
        if env_id not in registry:
            register(
                id=env_id,
                entry_point="sim.gym_env:DrivingEnv",
                kwargs={"town": town},
                max_episode_steps=None,
            )


register_envs()
