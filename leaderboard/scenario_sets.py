"""What ``--scenarios`` names: scenario events (JSON) and authored MJCF scenarios.

``--scenarios`` is "none", "all" (each town's generated events), a scenario JSON
file (events), an authored MJCF scenario ``.xml`` (``scenarios/README.md``), or a
directory of such ``.xml`` files. ``ScenarioSet.parse`` tells them apart;
``attached`` loads, per route, the authored scenarios written for the route's town
(a scenario without a town goes to every route); ``check`` refuses, before the
first route, an authored scenario that no route of the run can take (its town is
none of the routes' towns, or its placement does not resolve there), with one line
naming file, field and fix.

At run time an ``Authored`` list drives the attached scenarios' actors each step
(``step``), notes the rows where their triggers fired, and describes them for the
results JSON (``describe``).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from scenarios.authoring.loader import AuthoredScenario, load_scenario
from scenarios.problems import Problem, ScenarioFileError
from worlds.errors import MjtownError

EVENT_SETS = ("none", "all")


class ScenarioSetError(MjtownError, ValueError):
    """A ``--scenarios`` argument the run cannot use (one line: file, field, fix)."""


@dataclass(frozen=True)
class ScenarioSet:
    """The parsed ``--scenarios`` argument.

    Attributes:
        spec: the argument as given.
        events: what the scenario-event builder reads ("none", "all" or a JSON
            path): "none" when the argument names authored scenarios.
        authored: the authored MJCF scenario files, in name order.
    """

    spec: str
    events: str
    authored: tuple[Path, ...] = ()

    @classmethod
    def parse(cls, spec: str) -> ScenarioSet:
        """Tell events from authored scenarios (``ScenarioSetError`` if neither).

        Args:
            spec: "none", "all", a ``.json`` file, an ``.xml`` file or a directory.
        """
        spec = str(spec)
        if spec in EVENT_SETS:
            return cls(spec, spec)
        path = Path(spec)
        if path.is_dir():
            files = tuple(sorted(path.glob("*.xml")))
            if not files:
                raise ScenarioSetError(
                    f"--scenarios {spec}: expected authored MJCF scenario .xml files "
                    "in the directory: got none; to fix, pass a directory of "
                    "scenario .xml files, one .xml, a scenario .json, none or all"
                )
            return cls(spec, "none", files)
        if path.suffix.lower() == ".xml":
            if not path.is_file():
                raise ScenarioSetError(
                    f"--scenarios {spec}: expected an existing MJCF scenario file: "
                    "it does not exist; to fix, check the path"
                )
            return cls(spec, "none", (path,))
        return cls(spec, spec)

    @property
    def files(self) -> tuple[Path, ...]:
        """The authored scenario files (hashed into the checkpoint's inputs)."""
        return self.authored

    def attached(self, town: str) -> Authored:
        """Freshly loaded authored scenarios for a route in ``town``.

        Raises:
            ScenarioFileError: a file that does not load.
        """
        scns, files = [], []
        for path in self.authored:
            scn = load_scenario(path)
            if not scn.town or _same_town(scn.town, town):
                scns.append(scn)
                files.append(path)
        return Authored(scns, files)

    def check(self, towns: Iterable[str], road_map_of) -> None:
        """Refuse authored scenarios no route of the run can take.

        Args:
            towns: the towns of the run's routes.
            road_map_of: ``town -> road map`` (the placement is resolved on it).

        Raises:
            ScenarioSetError: the first problem, as one line.
        """
        towns = sorted(set(towns))
        for path in self.authored:
            try:
                scn = load_scenario(path)
            except ScenarioFileError as exc:
                raise ScenarioSetError(_line(exc.problems)) from None
            ok = [t for t in towns if not scn.town or _same_town(scn.town, t)]
            if not ok:
                line = scn.placement.line if scn.placement is not None else 0
                raise ScenarioSetError(
                    str(
                        Problem(
                            str(path),
                            line,
                            "metadata town",
                            f"the scenario is written for {scn.town}: the run's "
                            f"routes are in {', '.join(towns)}",
                            f"run it on routes in {scn.town} (--routes with "
                            f'{scn.town} routes) or change "town" and "placement" '
                            f"to {towns[0]}",
                        )
                    )
                )
            for town in ok:
                try:
                    scn._resolve(road_map_of(town))
                except ScenarioFileError as exc:
                    raise ScenarioSetError(_line(exc.problems)) from None


def _same_town(a: str, b: str) -> bool:
    return a.lower() == b.lower()


def _line(problems: Sequence[Problem]) -> str:
    p = problems[0]
    more = (
        f" ({len(problems) - 1} more: `python -m scenarios check {p.file}`)"
        if len(problems) > 1
        else ""
    )
    return f"{p}{more}"


class Authored:
    """The authored scenarios attached to one route, during its drive.

    Args:
        scenarios: the loaded scenarios (``ScenarioSet.attached``).
        files: their files, in the same order.
    """

    def __init__(self, scenarios: Sequence[AuthoredScenario], files) -> None:
        self.scenarios = list(scenarios)
        self.files = [str(f) for f in files]
        self._rows: list[dict[str, int]] = [{} for _ in self.scenarios]

    def __bool__(self) -> bool:
        return bool(self.scenarios)

    @property
    def mjcf_hooks(self) -> list:
        """Their ``hook(root, road_map)`` callables, in order."""
        return [s.mjcf_hook for s in self.scenarios]

    def setup(self, world) -> None:
        """Bind every scenario to the reset world (actors at their starts)."""
        for s in self.scenarios:
            s.setup(world)

    def step(self, world, t: float, ego) -> None:
        """Fire triggers and move the actors to where they are at ``t`` [s]."""
        for s in self.scenarios:
            s.step(world, t, ego)

    def mark(self, ep, row: int) -> None:
        """Note (and add to the log's events) the triggers that fired by ``row``."""
        for s, rows in zip(self.scenarios, self._rows, strict=True):
            for actor, fired in s.triggered.items():
                if fired and actor not in rows:
                    rows[actor] = row
                    ep.add_event(row, f"{s.name}/{actor}")

    def describe(self, ep) -> list[dict]:
        """Per scenario: name, file, town, and the triggers that fired.

        Each trigger is ``{"actor", "step", "t"}``: the log row it fired on (the
        step after which the actor started moving) and the scenario's trigger
        time [s].
        """
        out = []
        for s, f, rows in zip(self.scenarios, self.files, self._rows, strict=True):
            times = s.trigger_times
            fired = [
                {"actor": a, "step": int(r), "t": _num(times.get(a, math.nan))}
                for a, r in sorted(rows.items(), key=lambda kv: kv[1])
            ]
            out.append(
                {
                    "name": s.name,
                    "file": f,
                    "town": s.town or ep.header.town,
                    "actors": [a.body for a in s.actors],
                    "triggers": fired,
                }
            )
        return out


def _num(x: float) -> float | None:
    return None if not math.isfinite(x) else round(float(x), 4)
