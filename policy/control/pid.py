"""PID controllers and the waypoint controller (PID agent) of x13 and TF21.

``PIDController`` is TransFuser's (CVPR 2021, reused as is by the paper's code),
shared with the expert (``policy.expert.controllers``): a zero-filled window of
``n`` errors, integral = mean of the window, derivative = last error minus the
previous one::

    u_k = kp e_k + ki mean(window_k) + kd (e_k - e_{k-1})

``WaypointController.pid_control`` turns predicted waypoints (ego frame, x right /
y forward, metres) and the measured speed into (steer, throttle, brake flag):

- aim = mean(wp1, wp2); angle = (90 - degrees(atan2(aim_y, aim_x))) / 90, so a point
  straight ahead gives 0 and one to the right a positive angle (= steer right);
- desired speed = 2 ||wp1 - wp2|| [m/s] (waypoints are 0.5 s apart);
- throttle = clip(speed_pid(clip(desired - speed, 0, clip_delta)), 0, max_throttle).

``variant="x13"`` is the paper's PID agent (no braking, no angle zeroing);
``variant="tf21"`` is TransFuser 2021's ``control_pid`` used by the AIM/LF/GF/TF
baselines: brake when desired < brake_speed or speed / desired > brake_ratio
(throttle 0 then), and angle 0 when speed < 0.01 m/s. No torch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from policy.expert.controllers import PIDController as _WindowPID
from policy.expert.controllers import PIDGains
from policy.models import MODELS, model_spec

VARIANTS = ("x13", "tf21")


class PIDController(_WindowPID):
    """TransFuser's PID on a zero-filled moving window.

    Args:
        kp: proportional gain.
        ki: gain on the window mean of the error.
        kd: gain on the per-step error difference.
        n: window length [steps].

    Example::

        pid = PIDController(1.25, 0.75, 0.3, 40)
        pid.step(1.0)  # 1.25 + 0.75 * 1/40 + 0.3 = 1.56875
    """

    def __init__(
        self, kp: float = 1.0, ki: float = 0.0, kd: float = 0.0, n: int = 20
    ) -> None:
        super().__init__(PIDGains(float(kp), float(ki), float(kd), int(n)))


@dataclass(frozen=True)
class WaypointControlConfig:
    """Gains and limits of the PID agent (TransFuser 2021's values).

    Attributes:
        turn: lateral PID gains (kp, ki, kd, n).
        speed: longitudinal PID gains.
        max_throttle: throttle ceiling [0, 1].
        clip_delta: ceiling of the speed error fed to the speed PID [m/s].
        brake_speed: tf21 only: brake when the desired speed is below this [m/s].
        brake_ratio: tf21 only: brake when speed / desired exceeds this.
        variant: "x13" (the paper's PID agent) or "tf21" (TransFuser 2021).
    """

    turn: PIDGains = field(default_factory=lambda: PIDGains(1.25, 0.75, 0.3, 40))
    speed: PIDGains = field(default_factory=lambda: PIDGains(5.0, 0.5, 1.0, 40))
    max_throttle: float = 0.75
    clip_delta: float = 0.25
    brake_speed: float = 0.4
    brake_ratio: float = 1.1
    variant: str = "x13"

    def __post_init__(self) -> None:
        if self.variant not in VARIANTS:
            raise ValueError(
                f"WaypointControlConfig.variant: expected one of {VARIANTS}: got "
                f"{self.variant!r}; to fix, pass variant='x13' or 'tf21'"
            )


X13_CONTROL = WaypointControlConfig()
"""x13/s13's PID agent (brake_speed/brake_ratio exist in its config but are unused)."""


def _tf21_models() -> dict[str, float]:
    """Registered waypoint models that drive with TF21's PID: name -> brake speed."""
    return {
        m.name: m.brake_speed
        for m in MODELS.values()
        if m.control == "tf21" and "waypoints" in m.outputs
    }


def tf21_control(model: str = "tf") -> WaypointControlConfig:
    """TF21 ``control_pid`` settings of a waypoint baseline.

    Args:
        model: a registered waypoint model with ``control="tf21"``: "aim", "lf",
            "gf" (brake_speed 0.4) or "tf" (brake_speed 0.1), or one of yours
            (its ``ModelSpec.brake_speed``).

    Returns:
        The config with ``variant="tf21"``.
    """
    speeds = _tf21_models()
    if model not in speeds:
        raise ValueError(
            f"tf21_control: expected a waypoint baseline {tuple(speeds)}: got "
            f"{model!r}; to fix, pass one of those names"
        )
    return WaypointControlConfig(brake_speed=speeds[model], variant="tf21")


def control_for_model(model: str) -> WaypointControlConfig:
    """The PID-agent config a registered model drives with (``ModelSpec.control``)."""
    return X13_CONTROL if model_spec(model).control == "x13" else tf21_control(model)


def controller_for(model: str) -> WaypointController:
    """A fresh ``WaypointController`` for a model name (x13/s13, aim, lf, gf, tf)."""
    return WaypointController(control_for_model(model))


class WaypointController:
    """The PID agent: lateral + longitudinal PID over the first two waypoints.

    Args:
        config: gains, limits and variant.

    Example::

        ctl = WaypointController()  # x13
        steer, throttle, brake, meta = ctl.pid_control([[0, 2], [0, 4]], speed=3.0)
    """

    def __init__(self, config: WaypointControlConfig = X13_CONTROL) -> None:
        self.config = config
        self.turn = PIDController(*_gains(config.turn))
        self.speed = PIDController(*_gains(config.speed))

    def reset(self) -> None:
        """Refill both PID windows with zeros (a new route)."""
        self.turn.reset()
        self.speed.reset()

    def pid_control(
        self, waypoints: Any, speed: float
    ) -> tuple[float, float, bool, dict[str, float]]:
        """One control tick (steps both PIDs once).

        Args:
            waypoints: (P, 2), P >= 2, ego frame x right / y forward [m]; only the
                first two are used.
            speed: measured forward speed [m/s].

        Returns:
            (steer in [-1, 1] positive right, throttle in [0, max_throttle],
            brake flag (always False for x13), meta with aim_x, aim_y, angle,
            desired_speed, delta).
        """
        wp = np.asarray(waypoints, dtype=np.float64)
        if wp.ndim != 2 or wp.shape[0] < 2 or wp.shape[1] != 2:
            raise ValueError(
                f"pid_control: expected waypoints of shape (P>=2, 2): got "
                f"{wp.shape}; to fix, pass one sample's waypoints, e.g. out[0]"
            )
        cfg, v = self.config, float(speed)
        aim = (wp[0] + wp[1]) / 2.0
        angle = math.degrees(math.pi / 2 - math.atan2(aim[1], aim[0])) / 90.0
        if cfg.variant == "tf21" and v < 0.01:
            angle = 0.0
        steer = float(np.clip(self.turn.step(angle), -1.0, 1.0))
        desired = float(np.linalg.norm(wp[0] - wp[1])) * 2.0
        brake = False
        if cfg.variant == "tf21":
            ratio = v / desired if desired > 0.0 else math.inf
            brake = desired < cfg.brake_speed or ratio > cfg.brake_ratio
        delta = float(np.clip(desired - v, 0.0, cfg.clip_delta))
        throttle = float(np.clip(self.speed.step(delta), 0.0, cfg.max_throttle))
        if brake:
            throttle = 0.0
        meta = {
            "aim_x": float(aim[0]),
            "aim_y": float(aim[1]),
            "angle": float(angle),
            "desired_speed": desired,
            "delta": delta,
        }
        return steer, throttle, bool(brake), meta

    def control(
        self, waypoints: Any, speed: float
    ) -> tuple[float, float, float, dict[str, float]]:
        """``pid_control`` with the brake as a float (1.0 / 0.0), for agents."""
        steer, throttle, brake, meta = self.pid_control(waypoints, speed)
        return steer, throttle, 1.0 if brake else 0.0, meta


def _gains(g: PIDGains) -> tuple[float, float, float, int]:
    return g.kp, g.ki, g.kd, g.n
