"""The scenario linter: every problem of a routes XML, scenario JSON or MJCF scenario.

``python -m scenarios check FILE [FILE ...]`` prints one line per problem::

    FILE:LINE: FIELD: MESSAGE; to fix, FIX

and exits 0 when every file is clean, 1 when any has a problem, 2 when a file
cannot be read. The kind of a file comes from its content: ``<routes>`` (CARLA
leaderboard routes, ``scenarios.routes.route_file``), ``<mujoco>`` (an authored MJCF
scenario, ``scenarios.authoring.loader``), or a ``.json`` file (a scenario JSON, checked
by ``scenarios.scenario_file.check``).

Routes checks (all collected, not just the first): well-formed XML, missing or
non-numeric (NaN, infinite) attributes, unknown towns, a file without routes,
routes with fewer than two waypoints, duplicate ids, ``<weather>`` values out of
CARLA's ranges, waypoints more than ``OFF_ROAD_TOLERANCE`` from the nearest lane's
edge (on the town's road map), legs the ``GlobalRoutePlanner`` cannot plan, and
routes shorter than ``MIN_ROUTE_LENGTH`` once planned. MJCF scenarios also get
every NaN or infinite number in an attribute or in the metadata reported.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import xml.parsers.expat
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np

from scenarios.problems import Problem, UnreadableFileError, read

OFF_ROAD_TOLERANCE = 3.0  # [m] beyond the nearest lane's edge
MIN_ROUTE_LENGTH = 1.0  # [m] planned; a shorter route would score without driving


# ---------------------------------------------------------------- dispatch


def root_tag(data: bytes) -> str | None:
    """Name of the first element of XML ``data`` (None if there is none)."""
    found: list[str] = []

    def start(tag, attrs):
        found.append(tag)
        raise StopIteration

    p = xml.parsers.expat.ParserCreate()
    p.StartElementHandler = start
    try:
        p.Parse(data, True)
    except StopIteration:
        pass
    except xml.parsers.expat.ExpatError:
        pass
    return found[0] if found else None


def check(path: str | os.PathLike) -> list[Problem]:
    """Every problem of one file, of whatever kind.

    Raises:
        UnreadableFileError: the file cannot be read.
    """
    name = str(path)
    data = read(path)
    if Path(path).suffix.lower() == ".json":
        return check_scenario_json(path)
    tag = root_tag(data)
    if tag == "routes":
        return check_routes_bytes(data, name)
    if tag == "mujoco":
        from scenarios.authoring.check import check_file

        # NaN or inf make MuJoCo's compile checks meaningless: those first.
        return non_finite_problems(data, name) or check_file(path)[1]
    if tag is None:
        return xml_syntax_problems(data, name) or [
            Problem(
                name,
                1,
                "xml",
                "expected an XML document: got no element",
                "write <routes> or <mujoco>",
            )
        ]
    return [
        Problem(
            name,
            1,
            "kind",
            "expected a <routes> file, a <mujoco> scenario or a .json scenario: "
            f"got <{tag}>",
            "lint routes XML, MJCF scenarios or scenario JSON files",
        )
    ]


def xml_syntax_problems(data: bytes, name: str) -> list[Problem]:
    """The expat syntax error of ``data`` as a problem (empty if well-formed)."""
    p = xml.parsers.expat.ParserCreate()
    try:
        p.Parse(data, True)
    except xml.parsers.expat.ExpatError as exc:
        return [
            Problem(
                name,
                exc.lineno,
                "xml",
                f"not well-formed XML ({xml.parsers.expat.ErrorString(exc.code)} at "
                f"column {exc.offset})",
                "close every tag and quote every attribute",
            )
        ]
    return []


# Attributes that hold names or words, never numbers (a geom may be named "inf").
_WORD_ATTRS = frozenset(
    {"name", "class", "childclass", "type", "material", "mesh", "texture", "hfield",
     "file", "content_type", "joint", "body", "site", "geom", "target", "objname",
     "prefix", "model", "mode", "builtin", "data", "key", "tendon", "actuator"}
)  # fmt: skip


def non_finite_problems(data: bytes, name: str) -> list[Problem]:
    """Every NaN or infinite number of an MJCF document, with its line.

    Numeric attributes (every space-separated token a number) and the JSON metadata
    block (``<text name="mjtown" data='...'>``) are searched; MuJoCo itself accepts
    "nan" in a ``pos``, which then poisons the whole simulation.
    """
    import json

    from scenarios.scenario_file import non_finite_values

    found: list[Problem] = []
    parser = xml.parsers.expat.ParserCreate()
    fix = "write a finite number (NaN and inf are not positions or sizes)"

    def start(tag: str, attrs: dict) -> None:
        line = parser.CurrentLineNumber
        for key, text in attrs.items():
            if key == "data" and tag == "text" and attrs.get("name") == "mjtown":
                try:
                    doc = json.loads(text)
                except ValueError:
                    continue  # the metadata check reports the syntax
                for path, v in non_finite_values(doc, ()):
                    where = ".".join(map(str, path)) or "<document>"
                    found.append(
                        Problem(
                            name,
                            line,
                            f"metadata {where}",
                            f"expected a finite number: got {json.dumps(v)}",
                            fix,
                        )
                    )
                continue
            if key in _WORD_ATTRS:
                continue
            try:
                vals = [float(t) for t in text.split()]
            except ValueError:
                continue  # not a numeric attribute
            if vals and not all(math.isfinite(v) for v in vals):
                found.append(
                    Problem(
                        name,
                        line,
                        f"<{tag}> {key}",
                        f"expected finite numbers: got {text!r}",
                        fix,
                    )
                )

    parser.StartElementHandler = start
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError:
        pass  # the syntax problem is reported by the MJCF check
    return found


def check_scenario_json(path: str | os.PathLike) -> list[Problem]:
    """Problems of a scenario JSON file, from ``scenarios.scenario_file.check``.

    Each problem names the file as given (``path``), like the other checks.
    """
    from scenarios.scenario_file import check as check_json

    return [dataclasses.replace(p, file=str(path)) for p in check_json(path)]


# ---------------------------------------------------------------- routes


class _RoutesLint:
    """Expat handlers that keep reading after a problem, noting every one."""

    def __init__(self, name: str, parser) -> None:
        self.name, self.parser = name, parser
        self.problems: list[Problem] = []
        self.stack: list[str] = []
        self.ids: dict[int, int] = {}
        self.cur: dict | None = None
        self.routes: list[dict] = []
        self.root_line = 1

    def bad(self, field: str, message: str, fix: str, line: int | None = None) -> None:
        ln = self.parser.CurrentLineNumber if line is None else line
        self.problems.append(Problem(self.name, ln, field, message, fix))

    def number(self, tag: str, attrs: dict, key: str, fix: str) -> float | None:
        if key not in attrs:
            self.bad(f"<{tag}> {key}", f"missing attribute {key!r}", fix)
            return None
        try:
            v = float(attrs[key])
        except ValueError:
            v = math.nan
        if not math.isfinite(v):
            self.bad(
                f"<{tag}> {key}", f"expected a finite number: got {attrs[key]!r}", fix
            )
            return None
        return v

    def start(self, tag: str, attrs: dict) -> None:
        from scenarios.routes.route_file import WEATHER_FIELDS

        parent = self.stack[-1] if self.stack else None
        self.stack.append(tag)
        if parent is None:
            self.root_line = self.parser.CurrentLineNumber
            return  # the root is <routes> (see check)
        if tag == "route" and parent == "routes":
            self.open_route(attrs)
        elif tag == "waypoint" and parent == "route":
            fix = 'give x, y and z in metres, e.g. <waypoint x="1.5" y="-20" z="0"/>'
            p = [self.number(tag, attrs, k, fix) for k in ("x", "y", "z")]
            yaw = None
            if "yaw" in attrs:
                yaw = self.number(tag, attrs, "yaw", "give yaw in degrees")
            if self.cur is not None:
                self.cur["points"].append((p, yaw, self.parser.CurrentLineNumber))
        elif tag == "weather" and parent == "route":
            for k in sorted(set(attrs) - set(WEATHER_FIELDS)):
                self.bad(
                    f"<weather> {k}",
                    f"unknown attribute: expected one of {', '.join(WEATHER_FIELDS)}",
                    "remove or rename it",
                )
            for k in sorted(set(attrs) & set(WEATHER_FIELDS)):
                v = self.number(tag, attrs, k, "give weather values as numbers")
                problem = None if v is None else weather_problem(k, v)
                if problem is not None:
                    self.bad(f"<weather> {k}", *problem)
        elif "scenarios" in self.stack[1:]:
            pass  # leaderboard-2.0 <scenarios> blocks: not checked here
        else:
            self.bad(
                f"<{tag}>",
                f"unexpected element inside <{parent}>",
                "use <routes><route><waypoint .../></route></routes>",
            )

    def open_route(self, attrs: dict) -> None:
        from worlds import towns
        from worlds.errors import SimError

        line = self.parser.CurrentLineNumber
        self.cur = {"id": None, "town": None, "points": [], "line": line}
        if "id" not in attrs:
            self.bad(
                "<route> id",
                "missing attribute 'id'",
                'write <route id="0" town="Town05">',
            )
        else:
            try:
                rid = int(attrs["id"])
            except ValueError:
                self.bad(
                    "<route> id",
                    f"expected an integer: got {attrs['id']!r}",
                    "number the routes 0, 1, 2, ...",
                )
            else:
                if rid in self.ids:
                    self.bad(
                        "<route> id",
                        f"id {rid} repeats (first on line {self.ids[rid]})",
                        "give each route its own id",
                    )
                else:
                    self.ids[rid] = line
                self.cur["id"] = rid
        if "town" not in attrs:
            self.bad(
                "<route> town",
                "missing attribute 'town'",
                'write <route id="0" town="Town05">',
            )
        else:
            try:
                self.cur["town"] = towns.canonical_name(attrs["town"])
            except SimError:
                self.bad(
                    "<route> town",
                    f"expected one of {', '.join(towns.TOWN_NAMES)}: got "
                    f"{attrs['town']!r}",
                    "use a town mjtown builds",
                )

    def end(self, tag: str) -> None:
        self.stack.pop()
        if tag == "route" and self.stack == ["routes"] and self.cur is not None:
            c, self.cur = self.cur, None
            if len(c["points"]) < 2:
                self.bad(
                    "<route>",
                    f"has {len(c['points'])} <waypoint>: expected at least 2",
                    "give a start and a goal waypoint",
                    c["line"],
                )
            self.routes.append(c)


def check_routes_bytes(data: bytes, name: str, legs: bool = True) -> list[Problem]:
    """Every problem of a routes XML document (see the module docstring).

    Args:
        data: the document.
        name: the file name the problems carry.
        legs: also plan every leg between consecutive waypoints (unplannable legs,
            routes shorter than ``MIN_ROUTE_LENGTH``); a caller that plans the
            routes itself may skip it.
    """
    parser = xml.parsers.expat.ParserCreate()
    lint = _RoutesLint(name, parser)
    parser.StartElementHandler = lint.start
    parser.EndElementHandler = lint.end
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError as exc:
        lint.problems.append(
            Problem(
                name,
                exc.lineno,
                "xml",
                f"not well-formed XML ({xml.parsers.expat.ErrorString(exc.code)} "
                f"at column {exc.offset})",
                "write <routes><route ...><waypoint .../></route></routes>",
            )
        )
        return lint.problems
    if not lint.routes:
        lint.bad(
            "<routes>",
            "has no <route>: expected at least one",
            'add <route id="0" town="..."> with its <waypoint>s',
            lint.root_line,
        )
    by_town: dict[str, list[dict]] = {}
    for r in lint.routes:
        if r["town"] is not None:
            by_town.setdefault(r["town"], []).append(r)
    for town, rs in by_town.items():
        lint.problems.extend(_check_on_map(name, town, rs, legs))
    return sorted(lint.problems, key=lambda p: p.line)


def weather_problem(field: str, value: float) -> tuple[str, str] | None:
    """``(message, fix)`` if one ``<weather>`` value is out of CARLA's range."""
    from scenarios.weather import Weather, WeatherError

    try:
        Weather(**{field: value})
    except WeatherError as exc:
        message, _, fix = str(exc).partition("; to fix, ")
        return message, fix or "pass a value in range"
    return None


def route_lines(data: bytes) -> dict[int, int]:
    """Line of each ``<route id=N>`` of a well-formed routes document (id -> line)."""
    parser = xml.parsers.expat.ParserCreate()
    out: dict[int, int] = {}

    def start(tag: str, attrs: dict) -> None:
        if tag == "route":
            try:
                out.setdefault(int(attrs.get("id", "")), parser.CurrentLineNumber)
            except ValueError:
                pass

    parser.StartElementHandler = start
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError:
        pass
    return out


def off_road_distance(road_map, xy: np.ndarray) -> np.ndarray:
    """Distance [m] from each point to the nearest lane's edge (0 on a lane).

    Args:
        road_map: the town's ``RoadMap``.
        xy: ``(K, 2)`` points [m].

    Returns:
        ``(K,)`` float64 [m].
    """
    best = np.full(len(xy), np.inf)
    for lane in road_map.lanes:
        _, r = lane.local_coordinates(xy)
        best = np.minimum(best, np.abs(np.atleast_1d(r)) - 0.5 * lane.width)
    return np.maximum(best, 0.0)


def _check_on_map(
    name: str, town: str, routes: Sequence[dict], legs: bool = True
) -> Iterable[Problem]:
    """Off-road waypoints (and, with ``legs``, unplannable legs) of one town."""
    from scenarios.routes.planner import RoutePlanningError, planner_for

    planner = planner_for(town)
    pts = [
        (r, i, w) for r in routes for i, w in enumerate(r["points"]) if None not in w[0]
    ]
    if not pts:
        return
    xy = np.array([w[0][:2] for _, _, w in pts])
    off = off_road_distance(planner.road_map, xy)
    bad = set()
    for (r, i, w), d in zip(pts, off, strict=True):
        if d > OFF_ROAD_TOLERANCE:
            bad.add((id(r), i))
            yield Problem(
                name,
                w[2],
                "<waypoint> x, y",
                f"waypoint {i} of route {r['id']} at ({w[0][0]:.2f}, {w[0][1]:.2f}) is "
                f"{d:.1f} m off the road in {town}: expected within "
                f"{OFF_ROAD_TOLERANCE:.0f} m",
                "move it onto a lane",
            )
    for r in routes if legs else ():
        w = r["points"]
        length, planned = 0.0, len(w) >= 2
        for i in range(len(w) - 1):
            a, b = w[i], w[i + 1]
            if None in a[0] or None in b[0] or {(id(r), i), (id(r), i + 1)} & bad:
                planned = False
                continue
            yaws = None if a[1] is None or b[1] is None else np.radians([a[1], b[1]])
            try:
                length += planner.plan([a[0], b[0]], yaws).length
            except RoutePlanningError as exc:
                planned = False
                msg = re.sub(
                    r"keypoint (\d+)",
                    lambda m, i=i: f"waypoint {i + int(m.group(1))}",
                    str(exc).split("; to fix, ")[0],
                )
                yield Problem(
                    name,
                    b[2],
                    "<waypoint>",
                    f"route {r['id']}: leg {i} -> {i + 1} cannot be planned ({msg})",
                    "check the driving direction (yaw) or add a waypoint on the "
                    "intended road",
                )
        if planned and length < MIN_ROUTE_LENGTH:
            yield Problem(
                name,
                r["line"],
                "<route>",
                f"route {r['id']} is {length:.1f} m long once planned: expected at "
                f"least {MIN_ROUTE_LENGTH:g} m",
                "give a goal waypoint farther along the road than the start",
            )


# ---------------------------------------------------------------- command line


def run(paths: Sequence[str], out=None) -> int:
    """Lint ``paths`` and print the problems; returns the exit status (0, 1 or 2)."""
    import sys

    out = out or sys.stdout
    status = 0
    for path in paths:
        try:
            problems = check(path)
        except UnreadableFileError as exc:
            print(str(exc), file=out)
            status = 2
            continue
        for p in problems:
            print(str(p), file=out)
        if problems and status == 0:
            status = 1
    return status
