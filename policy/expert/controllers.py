"""TransFuser's PID controller (a moving-window integral), as the paper's code uses.

``PIDController`` is TF21's ``PIDController``: the error
window is a deque of length ``n`` pre-filled with zeros; each step appends the
error, the integral is the mean of the whole window (zeros included until it
fills) and the derivative is the last error minus the previous one::

    u_k = KP e_k + KI mean(window_k) + KD (e_k - e_{k-1})

So a constant error 1.0 from a fresh controller gives
``u_k = KP + KI min(k, n) / n + KD [k == 1]``.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass


@dataclass(frozen=True)
class PIDGains:
    """Gains of one PID loop.

    Attributes:
        kp, ki, kd: proportional, integral (on the window mean) and derivative
            (per step, not per second) gains.
        n: window length [steps].
    """

    kp: float = 1.0
    ki: float = 0.0
    kd: float = 0.0
    n: int = 20

    def __post_init__(self) -> None:
        if not (isinstance(self.n, int) and self.n >= 1):
            raise ValueError(
                f"PIDGains.n: expected an int >= 1 (window steps): got {self.n!r}"
            )


# TF's published gains of the expert and of the x13 model's controller.
TURN_GAINS = PIDGains(1.25, 0.75, 0.3, 40)
SPEED_GAINS = PIDGains(5.0, 0.5, 1.0, 40)


class PIDController:
    """A PID on a zero-filled moving window (TransFuser semantics).

    Args:
        gains: the loop's gains and window length.

    Example::

        pid = PIDController(PIDGains(1.25, 0.75, 0.3, 40))
        u = pid.step(0.1)  # 1.25*0.1 + 0.75*0.1/40 + 0.3*0.1
    """

    def __init__(self, gains: PIDGains = PIDGains()) -> None:
        self.gains = gains
        self._window: deque[float] = deque([0.0] * gains.n, maxlen=gains.n)

    def reset(self) -> None:
        """Refill the window with zeros."""
        n = self.gains.n
        self._window = deque([0.0] * n, maxlen=n)

    @property
    def window(self) -> tuple[float, ...]:
        """The last ``n`` errors, oldest first."""
        return tuple(self._window)

    def step(self, error: float) -> float:
        """Append ``error`` and return the control output.

        Args:
            error: this step's error (any unit; the output is in gain x error units).

        Returns:
            ``KP e + KI mean(window) + KD (e - e_prev)``. With ``n == 1`` the
            integral and derivative are 0, as TransFuser's ``len(window) >= 2`` test.
        """
        g, w = self.gains, self._window
        e = float(error)
        w.append(e)
        if g.n < 2:
            return g.kp * e
        integral = sum(w) / g.n
        derivative = e - w[-2]
        return g.kp * e + g.ki * integral + g.kd * derivative
