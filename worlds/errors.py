"""The project's errors: one root, ``MjtownError``; each says expected, got, the fix.

Every error class of mjtown derives from ``MjtownError``, so a caller can catch all
of them in one clause. ``SimError`` is the root of the errors raised while building
or running a world (and of the file errors of the scenario layer above it); errors
specific to a higher layer derive from ``MjtownError`` where they are defined.
"""

from __future__ import annotations


class MjtownError(Exception):
    """Base class of every mjtown error."""


class SimError(MjtownError):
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
