"""The privileged expert: TransFuser's autopilot (REFERENCE.md §2.4) on mjtown.

``ExpertAgent`` is the leaderboard's default agent (``leaderboard.agents``
built-in "expert"); ``RoutePlanner`` and ``PIDController`` are TF's planner and
controller; ``hazards`` holds the vectorised checks. No torch.
"""

from policy.expert.controllers import PIDController, PIDGains
from policy.expert.expert import ExpertAgent, ExpertConfig
from policy.expert.planner import RoutePlanner

__all__ = ["ExpertAgent", "ExpertConfig", "PIDController", "PIDGains", "RoutePlanner"]
