"""Simulation configuration: control and physics rates."""

from __future__ import annotations

from dataclasses import dataclass

from worlds.errors import TimestepError


@dataclass(frozen=True)
class SimConfig:
    """How the simulation advances.

    Attributes:
        control_dt: control period [s]; 0.05 s = 20 Hz, as the CARLA evaluator.
        physics_dt: MuJoCo timestep [s]; ``control_dt`` must be an integer multiple.
    """

    control_dt: float = 0.05
    physics_dt: float = 0.01

    def __post_init__(self) -> None:
        if self.physics_dt <= 0 or self.control_dt <= 0:
            raise TimestepError(
                f"expected positive timesteps: got control_dt={self.control_dt!r}, "
                f"physics_dt={self.physics_dt!r}"
            )
        ratio = self.control_dt / self.physics_dt
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise TimestepError(
                f"expected control_dt to be an integer multiple of physics_dt: got "
                f"control_dt={self.control_dt} s, physics_dt={self.physics_dt} s "
                f"(ratio {ratio:.4f}); to fix, pick physics_dt = control_dt / N"
            )

    @property
    def substeps(self) -> int:
        """Physics steps per control step."""
        return round(self.control_dt / self.physics_dt)
