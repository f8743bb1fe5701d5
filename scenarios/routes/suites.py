"""Named route suites: a registry of routes files and tags.

Registered suites:

* ``<town>_<set>`` for every routes file, e.g. ``town05_long`` (the paper's closed-
  loop test: CARLA's ids 16-25), ``town05_short``, ``town05_tiny``, ``town01_long``.
* ``smoke``: three tiny routes in the Tiny town, for CI.
* ``training``: every set of every town but Town05 (the paper's training split).
* ``validation``: Town05 short and tiny (the paper's validation split).
* ``all``: every town set (not ``smoke``).

Example::

    suite = suites.load("town05_long")
    for route, origin in zip(suite.routes, suite.origins):
        dense = planner.plan_route(route)
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from scenarios.routes import route_sets
from scenarios.routes.route_file import Route, read_routes


@dataclass(frozen=True)
class SuiteSpec:
    """What a suite is made of.

    Attributes:
        name: suite name.
        files: routes file names, relative to ``route_sets.DATA_DIR`` (or absolute).
        tags: labels such as "benchmark", "training", "validation", "smoke".
        description: one line.
    """

    name: str
    files: tuple[str, ...]
    tags: frozenset[str] = frozenset()
    description: str = ""


@dataclass(frozen=True)
class Suite:
    """A loaded suite.

    Attributes:
        name: suite name.
        routes: the routes, file by file in file order.
        origins: ``(len(routes),)`` stem of the file each route came from (ids are
            unique only within a file).
        tags: the suite's tags.
        files: the files read.
    """

    name: str
    routes: tuple[Route, ...]
    origins: tuple[str, ...]
    tags: frozenset[str]
    files: tuple[Path, ...]

    @property
    def keypoint_km(self) -> float:
        """Summed keypoint-polyline length of the routes [km]."""
        return sum(r.keypoint_length for r in self.routes) / 1000.0


_REGISTRY: dict[str, SuiteSpec] = {}


def register_suite(
    name: str, files: Iterable[str], tags: Iterable[str] = (), description: str = ""
) -> SuiteSpec:
    """Add a suite to the registry.

    Raises:
        ValueError: the name is taken, or no files are given.
    """
    if name in _REGISTRY:
        raise ValueError(
            f"suite {name!r}: expected a new name: got one already registered; to "
            "fix, pick another name"
        )
    files = tuple(files)
    if not files:
        raise ValueError(f"suite {name!r}: expected at least one routes file")
    spec = SuiteSpec(name, files, frozenset(tags), description)
    _REGISTRY[name] = spec
    return spec


def names(tag: str | None = None) -> list[str]:
    """Registered suite names (those with ``tag`` if given), in registration order."""
    return [n for n, s in _REGISTRY.items() if tag is None or tag in s.tags]


def spec(name: str) -> SuiteSpec:
    """The spec of a registered suite (see ``load`` for the error)."""
    if name not in _REGISTRY:
        raise ValueError(
            f"suite: expected one of {', '.join(_REGISTRY)}: got {name!r}; to fix, "
            "pass one of those names (`python -m scenarios list`)"
        )
    return _REGISTRY[name]


def load(name: str) -> Suite:
    """Read a suite's routes files.

    Raises:
        ValueError: unknown name; the message lists the registered ones.
        RouteFileError: a malformed routes file.
    """
    s = spec(name)
    paths = tuple(route_sets.DATA_DIR / f for f in s.files)
    routes: list[Route] = []
    origins: list[str] = []
    for p in paths:
        got = read_routes(p)
        routes.extend(got)
        origins.extend([p.stem] * len(got))
    return Suite(name, tuple(routes), tuple(origins), s.tags, paths)


def _register_defaults() -> None:
    per_file = []
    for town, set_name, fname in route_sets.all_files():
        if set_name == "smoke":
            continue
        tags = {town.lower(), set_name}
        if town == "Town05":
            tags.add("benchmark" if set_name == "long" else "validation")
        else:
            tags.add("training")
        name = fname.removesuffix(".xml")
        register_suite(name, [fname], tags, f"{town} {set_name} routes")
        per_file.append((name, fname, tags))
    register_suite(
        "smoke",
        ["smoke.xml"],
        {"smoke"},
        "3 tiny routes in Tiny (left, right, straight)",
    )
    register_suite(
        "training",
        [f for _, f, t in per_file if "training" in t],
        {"training"},
        "all towns but Town05, all sets (the paper's training split)",
    )
    register_suite(
        "validation",
        [f for _, f, t in per_file if "validation" in t],
        {"validation"},
        "Town05 short and tiny (the paper's validation split)",
    )
    register_suite(
        "all", [f for _, f, _ in per_file], {"all"}, "every town set (not smoke)"
    )


_register_defaults()
