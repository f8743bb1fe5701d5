"""Problems found in scenario-layer files, and the errors that carry them.

Every checker of the scenario layer (routes XML, scenario JSON, authored MJCF
scenarios) reports a list of ``Problem``; a loader that cannot go on raises a
``ScenarioFileError`` holding them. Printed, a problem is one line::

    FILE:LINE: FIELD: MESSAGE; to fix, FIX
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from worlds.errors import MjtownError, SimError


@dataclass(frozen=True)
class Problem:
    """One problem in one file.

    Attributes:
        file: the file as given.
        line: 1-based line (0 when the problem is the whole file).
        field: what is wrong, e.g. "<waypoint> x", "metadata placement.lane" or a
            JSON path such as ``available_scenarios[0].Town05[1].transform.x``.
        message: what was expected and what came ("expected X: got Y").
        fix: how to fix it.
    """

    file: str
    line: int
    field: str
    message: str
    fix: str

    def __str__(self) -> str:
        return (
            f"{self.file}:{self.line}: {self.field}: {self.message}; to fix, {self.fix}"
        )


class ScenarioFileError(SimError, ValueError):
    """A scenario file (MJCF or JSON) that cannot be used.

    The message is the first problem as ``FILE:LINE: FIELD: MESSAGE; to fix, FIX``
    (plus how many more there are), unless ``message`` is given.

    Args:
        problems: every problem found (at least one).
        message: the error text; None builds it from the first problem.

    Attributes:
        file, line, field, fix: of the first problem.
        problems: every problem found.
    """

    def __init__(self, problems: Sequence[Problem], message: str | None = None) -> None:
        first = problems[0]
        if message is None:
            more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
            message = f"{first}{more}"
        super().__init__(message)
        self.problems = list(problems)
        self.file, self.line, self.field, self.fix = (
            first.file,
            first.line,
            first.field,
            first.fix,
        )


class UnreadableFileError(MjtownError, OSError):
    """A file that does not exist or cannot be read (exit status 2)."""


def read(path: str | os.PathLike) -> bytes:
    """The bytes of ``path``.

    Raises:
        UnreadableFileError: the file does not exist or cannot be read.
    """
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise UnreadableFileError(
            f"{path}:0: file: cannot read ({exc.strerror or exc}); to fix, give an "
            "existing, readable file"
        ) from exc
