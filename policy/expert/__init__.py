"""The privileged expert: TransFuser's 2021 autopilot on mjtown.

``ExpertAgent`` is the leaderboard's default agent (``leaderboard.agents``
built-in "expert"); ``ExpertConfig`` its tunables, nested by rule;
``RoutePlanner`` and ``PIDController`` are TF's planner and controller;
``hazards`` holds one module per rule and the vectorised geometry. No torch.
"""

from policy.expert.config import ExpertConfig
from policy.expert.controllers import PIDController, PIDGains
from policy.expert.expert import ExpertAgent
from policy.expert.planner import RoutePlanner

__all__ = ["ExpertAgent", "ExpertConfig", "PIDController", "PIDGains", "RoutePlanner"]
