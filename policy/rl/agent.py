"""The leaderboard agent of a PPO policy trained by ``policy rl-train``.

``leaderboard run --agent policy.rl.agent:RLAgent --agent-config RUN/final.zip``
(or any ``ckpt_<steps>.zip``). Privileged track: it reads the World and the dense
route like the expert and builds the very observation of ``mjtown/Route-v0``
(``leaderboard.rl.observation``) from the ``rl_config.json`` next to the checkpoint.
The route index is the leaderboard's route-completion tracker on the ego position
(the runner's monitor runs the same code); actions are the policy's mean.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from leaderboard.agents import AutonomousAgent, Track
from leaderboard.criteria.route_completion import RouteCompletionTracker
from leaderboard.rl.observation import RouteObservation
from leaderboard.rl.route_env import control_from, make_bev
from sim.types import Control


class RLAgent(AutonomousAgent):
    """A PPO checkpoint driving on the privileged track (see the module docstring).

    Args:
        config_path: the ``.zip`` checkpoint; ``rl_config.json`` lies beside it.
    """

    track = Track.PRIVILEGED
    privileged = True

    def setup(self, config_path: str) -> None:
        """Load the checkpoint and the env settings. See base class."""
        import torch
        from stable_baselines3 import PPO

        torch.set_num_threads(1)
        path = Path(config_path)
        if not path.is_file():
            raise FileNotFoundError(
                f"--agent-config: expected a PPO checkpoint .zip: got {str(path)!r}; "
                "to fix, pass RUN/final.zip of policy rl-train"
            )
        cfg_file = path.parent / "rl_config.json"
        if not cfg_file.is_file():
            raise FileNotFoundError(
                f"{cfg_file}: expected the run's rl_config.json beside the checkpoint"
            )
        env = json.loads(cfg_file.read_text())["env"]
        self.action_mode = env.get("action", "accel")
        self.bev = make_bev(env.get("obs", "bev"), env["bev_size"], env["px_per_m"])
        self.model = PPO.load(path, device="cpu")
        self.world = None
        self.route = None
        self._obs = None

    def sensors(self) -> list:
        """No sensors: the privileged track reads the World. See base class."""
        return []

    def set_route(self, route) -> None:
        """The dense route. See base class."""
        self.route = route
        self._tracker = RouteCompletionTracker(route)
        self._obs = None
        self._last = np.zeros(3, np.float32)

    def run_step(self, input_data, timestamp) -> Control:
        """One control from the policy's mean action. See base class."""
        world = self.world
        st = world.ego_state(0)
        if self._obs is None:  # the first step: the state at the route's start
            self._obs = RouteObservation(world.road_map, self.route, self.bev)
            self._obs.reset()
        else:  # the runner's monitor saw this state after the previous step
            self._tracker.update(st.position)
        obs = self._obs(world, st, self._tracker.index, self._last)
        action, _ = self.model.predict(obs, deterministic=True)
        c = control_from(action, self.action_mode)
        self._last = np.array([c.steer, c.throttle, c.brake], np.float32)
        return c
