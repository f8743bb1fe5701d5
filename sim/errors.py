"""Errors raised by the simulator: each says what was expected, what came, the fix."""

from __future__ import annotations


class SimError(Exception):
    """Base class of mjtown simulator errors."""


class WorldNotFoundError(SimError, ValueError):
    """An unknown town name, or a world directory without its files."""


class InvalidSensorConfigError(SimError, ValueError):
    """A sensor spec that is malformed or not allowed."""


class TimestepError(SimError, ValueError):
    """The control step is not an integer multiple of the physics step."""


class PhysicsDivergedError(SimError, RuntimeError):
    """MuJoCo reported an unstable simulation (NaN or huge values in the state)."""


class EpisodeFinishedError(SimError, RuntimeError):
    """``step`` was called after the episode ended; call ``reset`` first."""
