"""Routes files in the CARLA leaderboard-1.0 XML format.

::

    <routes>
      <route id="16" town="Town05">
        <weather cloudiness="30.0" sun_altitude_angle="70.0"/>   (optional)
        <waypoint x="1.50" y="-20.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        ...
      </route>
    </routes>

**Frame.** Unlike CARLA's (left-handed, y south), our waypoints are in the mjtown
world frame: x east, y north, z up, metres, right-handed; ``yaw`` is degrees
counter-clockwise from +x. CARLA files therefore need y and yaw negated before use.
As in the leaderboard, only x, y, z locate a waypoint; our files also write the lane
heading as ``yaw``, which the planner uses as a hint to pick the lane direction
(a route whose ``yaw`` is None is written without pitch, roll and yaw).
"""

from __future__ import annotations

import math
import os
import xml.parsers.expat
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sim.fileio import atomic_write
from worlds import towns
from worlds.errors import SimError

# CARLA's carla.WeatherParameters fields as the leaderboard route parser reads them.
WEATHER_FIELDS: tuple[str, ...] = (
    "cloudiness",
    "precipitation",
    "precipitation_deposits",
    "wind_intensity",
    "sun_azimuth_angle",
    "sun_altitude_angle",
    "wetness",
    "fog_distance",
    "fog_density",
    "fog_falloff",
)


class RouteFileError(SimError, ValueError):
    """A routes XML file that cannot be read: one line naming file, line and fix."""


@dataclass(frozen=True, eq=False)
class Route:
    """One route: sparse keypoints the planner densifies.

    Attributes:
        id: route id (an integer, unique in its file).
        town: canonical town name, e.g. "Town05".
        waypoints: ``(K, 3)`` float64 [m], K >= 2, in the mjtown frame (x east,
            y north, z up; right-handed, unlike CARLA's).
        yaw: ``(K,)`` float64 lane headings [rad] counter-clockwise from +x, or
            None when the file gives none.
        weather: optional CARLA weather parameters (names in ``WEATHER_FIELDS``).
    """

    id: int
    town: str
    waypoints: np.ndarray
    yaw: np.ndarray | None = None
    weather: Mapping[str, float] | None = field(default=None)

    def __post_init__(self) -> None:
        wp = np.asarray(self.waypoints, dtype=np.float64)
        if wp.ndim != 2 or wp.shape[1] != 3 or len(wp) < 2:
            raise ValueError(
                f"Route {self.id} waypoints: expected (K, 3) with K >= 2: got shape "
                f"{wp.shape}; to fix, give a start and a goal at least"
            )
        object.__setattr__(self, "waypoints", wp)
        if self.yaw is not None:
            yaw = np.asarray(self.yaw, dtype=np.float64).reshape(-1)
            if len(yaw) != len(wp):
                raise ValueError(
                    f"Route {self.id} yaw: expected {len(wp)} values: got {len(yaw)}"
                )
            object.__setattr__(self, "yaw", yaw)

    @property
    def keypoint_length(self) -> float:
        """Length of the keypoint polyline [m] (3D; what CARLA files report)."""
        return float(np.linalg.norm(np.diff(self.waypoints, axis=0), axis=1).sum())


def _num(v: float, nd: int) -> str:
    s = f"{v:.{nd}f}"
    return "0." + "0" * nd if s.lstrip("-") == "0." + "0" * nd else s


def dumps(routes: Iterable[Route]) -> str:
    """The XML text of ``routes`` (deterministic: fixed order and rounding)."""
    lines = [
        '<?xml version="1.0" encoding="utf-8"?>',
        "<!-- mjtown routes (CARLA leaderboard-1.0 format). Frame: x east, y north,"
        " z up [m], right-handed; yaw [deg] counter-clockwise from +x. -->",
        "<routes>",
    ]
    for r in routes:
        lines.append(f'  <route id="{int(r.id)}" town="{r.town}">')
        if r.weather:
            attrs = " ".join(
                f'{k}="{_num(float(r.weather[k]), 2)}"'
                for k in WEATHER_FIELDS
                if k in r.weather
            )
            lines.append(f"    <weather {attrs}/>")
        for i, p in enumerate(r.waypoints):
            xyz = f'x="{_num(p[0], 2)}" y="{_num(p[1], 2)}" z="{_num(p[2], 2)}"'
            if r.yaw is None:
                lines.append(f"    <waypoint {xyz}/>")
                continue
            yaw = (math.degrees(float(r.yaw[i])) + 180.0) % 360.0 - 180.0
            lines.append(
                f'    <waypoint {xyz} pitch="0.0" roll="0.0" yaw="{_num(yaw, 1)}"/>'
            )
        lines.append("  </route>")
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def write_routes(path: str | os.PathLike, routes: Iterable[Route]) -> Path:
    """Write a routes file atomically (temporary file, then rename).

    Args:
        path: destination ``.xml``.
        routes: the routes, written in the given order.

    Returns:
        The path written.
    """
    return atomic_write(path, dumps(routes))


class _Reader:
    """Expat handlers that build routes and remember line numbers for errors."""

    def __init__(self, name: str, parser) -> None:
        self.name, self.parser = name, parser
        self.routes: list[Route] = []
        self.stack: list[str] = []
        self.cur: dict | None = None
        self.ids: set[int] = set()

    def fail(self, what: str, fix: str, line: int | None = None) -> None:
        ln = self.parser.CurrentLineNumber if line is None else line
        raise RouteFileError(f"{self.name}:{ln}: {what}; to fix, {fix}")

    def number(self, tag: str, attrs: dict, key: str, fix: str) -> float:
        if key not in attrs:
            self.fail(f"<{tag}> missing attribute {key!r}", fix)
        try:
            v = float(attrs[key])
        except ValueError:
            v = math.nan
        if not math.isfinite(v):
            self.fail(
                f"<{tag}> attribute {key!r}: expected a finite number: got "
                f"{attrs[key]!r}",
                fix,
            )
        return v

    def start(self, tag: str, attrs: dict) -> None:
        parent = self.stack[-1] if self.stack else None
        self.stack.append(tag)
        if parent is None:
            if tag != "routes":
                self.fail(
                    f"root element: expected <routes>: got <{tag}>",
                    "wrap the routes in <routes>...</routes>",
                )
            return
        if tag == "route" and parent == "routes":
            self.open_route(attrs)
        elif tag == "waypoint" and parent == "route":
            fix = "give x, y and z in metres"
            p = [self.number(tag, attrs, k, fix) for k in ("x", "y", "z")]
            self.cur["points"].append(p)
            yaw = attrs.get("yaw")
            self.cur["yaw"].append(
                None
                if yaw is None
                else self.number(tag, attrs, "yaw", "give yaw in degrees")
            )
        elif tag == "weather" and parent == "route":
            bad = sorted(set(attrs) - set(WEATHER_FIELDS))
            if bad:
                self.fail(
                    f"<weather> attribute {bad[0]!r}: expected one of "
                    f"{', '.join(WEATHER_FIELDS)}",
                    "remove or rename it",
                )
            self.cur["weather"] = {
                k: self.number(tag, attrs, k, "give weather values as numbers")
                for k in WEATHER_FIELDS
                if k in attrs
            }
        elif "scenarios" in self.stack[1:]:
            pass  # leaderboard-2.0 <scenarios> blocks: ignored
        else:
            self.fail(
                f"unexpected <{tag}> inside <{parent}>",
                "use <routes><route><waypoint .../></route></routes>",
            )

    def open_route(self, attrs: dict) -> None:
        for key in ("id", "town"):
            if key not in attrs:
                self.fail(
                    f"<route> missing attribute {key!r}",
                    'write <route id="0" town="Town05">',
                )
        try:
            rid = int(attrs["id"])
        except ValueError:
            self.fail(
                f"<route> attribute 'id': expected an integer: got {attrs['id']!r}",
                "number the routes 0, 1, 2, ...",
            )
        if rid in self.ids:
            self.fail(f"<route> id {rid} repeats", "give each route its own id")
        self.ids.add(rid)
        try:
            town = towns.canonical_name(attrs["town"])
        except SimError:
            self.fail(
                f"<route> attribute 'town': expected one of "
                f"{', '.join(towns.TOWN_NAMES)}: got {attrs['town']!r}",
                "use a town mjtown builds",
            )
        self.cur = {
            "id": rid,
            "town": town,
            "points": [],
            "yaw": [],
            "weather": None,
            "line": self.parser.CurrentLineNumber,
        }

    def end(self, tag: str) -> None:
        self.stack.pop()
        if tag == "route" and self.stack == ["routes"]:
            c, self.cur = self.cur, None
            if len(c["points"]) < 2:
                self.fail(
                    f'<route id="{c["id"]}"> has {len(c["points"])} <waypoint>: '
                    "expected at least 2",
                    "give a start and a goal waypoint",
                    c["line"],
                )
            yaws = c["yaw"]
            yaw = (
                np.radians(np.asarray(yaws, dtype=np.float64))
                if all(y is not None for y in yaws)
                else None
            )
            self.routes.append(
                Route(c["id"], c["town"], np.asarray(c["points"]), yaw, c["weather"])
            )


def parse_routes(text: str | bytes, name: str = "<string>") -> list[Route]:
    """Parse routes XML text (see ``read_routes``)."""
    parser = xml.parsers.expat.ParserCreate()
    reader = _Reader(name, parser)
    parser.StartElementHandler = reader.start
    parser.EndElementHandler = reader.end
    try:
        parser.Parse(text, True)
    except xml.parsers.expat.ExpatError as exc:
        raise RouteFileError(
            f"{name}:{exc.lineno}: not well-formed XML "
            f"({xml.parsers.expat.ErrorString(exc.code)} at column {exc.offset}); "
            "to fix, write <routes><route ...><waypoint .../></route></routes>"
        ) from exc
    return reader.routes


def read_routes(path: str | os.PathLike) -> list[Route]:
    """Read a routes XML file.

    Args:
        path: the ``.xml`` file.

    Returns:
        The routes in file order.

    Raises:
        RouteFileError: unreadable or malformed file; the message names the file,
            the line, the field and the fix.
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise RouteFileError(
            f"{path}: cannot read ({exc.strerror}); to fix, give an existing routes "
            "file"
        ) from exc
    return parse_routes(data, path.name)
