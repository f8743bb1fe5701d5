"""Controllers of the learned agents: TransFuser PIDs, the PID agent, fusion policies.

Torch-free (agents and tests import it without the policy extra).
"""

from policy.control.pid import (
    X13_CONTROL,
    PIDController,
    WaypointControlConfig,
    WaypointController,
    control_for_model,
    controller_for,
    tf21_control,
)
from policy.control.policies import (
    MIN_ACTIVE_THROTTLE,
    POLICIES,
    controller_weights,
    fuse,
)

__all__ = [
    "MIN_ACTIVE_THROTTLE",
    "POLICIES",
    "PIDController",
    "WaypointControlConfig",
    "WaypointController",
    "X13_CONTROL",
    "control_for_model",
    "controller_for",
    "controller_weights",
    "fuse",
    "tf21_control",
]
