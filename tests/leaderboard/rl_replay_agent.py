"""A leaderboard agent that replays a fixed control sequence (``--agent-config``).

The config is a JSON list of ``[steer, throttle, brake]``; after its end the agent
holds the brake.
"""

from __future__ import annotations

import json

from leaderboard.agents import AutonomousAgent, Track
from sim.types import Control


class ReplayAgent(AutonomousAgent):
    track = Track.SENSORS

    def setup(self, config_path: str) -> None:
        with open(config_path) as fh:
            self.controls = [tuple(map(float, c)) for c in json.load(fh)]
        self.k = 0

    def sensors(self) -> list:
        return []

    def run_step(self, input_data, timestamp) -> Control:
        if self.k < len(self.controls):
            c = Control(*self.controls[self.k])
        else:
            c = Control(brake=1.0)
        self.k += 1
        return c
