"""The metadata of an authored MJCF scenario: name, placement and actors, validated.

The metadata is JSON in ``<custom><text name="mjtown" data='{...}'/></custom>`` of
the scenario file (see ``scenarios/README.md``). ``parse_meta`` checks every field
and returns every problem at once, each with the file line of the offending field.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from scenarios.problems import Problem

NAME_RE = re.compile(r"^[A-Za-z][A-Za-z0-9_\-]{0,63}$")
PLACEMENT_KINDS = ("pose", "lane", "nearest", "route")


@dataclass(frozen=True)
class Placement:
    """Where the scenario's frame lands in a town.

    The frame's x axis points along the lane's driving direction (or ``yaw`` for a
    pose), y to its left, z up; its origin is on the road surface.

    Attributes:
        kind: "pose" (x, y, yaw in the town frame), "lane" (lane id, s, offset),
            "nearest" (the lane nearest (x, y), then s further along it, offset)
            or "route" (s metres along a planned route of a routes file, offset).
        x, y: town-frame point [m] ("pose", "nearest").
        z: height [m] ("pose"; None: the nearest lane's height).
        yaw: heading [deg] counter-clockwise: absolute for "pose", added to the
            lane or route heading otherwise.
        lane: lane id ("lane").
        s: arc length [m] along the lane or route (for "nearest": from the
            projection of (x, y)).
        offset: lateral offset [m], positive to the left of the driving direction.
        heading: optional driving-direction hint [deg] ("nearest").
        route: routes file name in ``scenarios/data/routes`` or a path relative
            to the scenario file ("route").
        route_id: route id in that file ("route").
        line: file line of the placement block (for messages).
    """

    kind: str
    x: float = 0.0
    y: float = 0.0
    z: float | None = None
    yaw: float = 0.0
    lane: int = -1
    s: float = 0.0
    offset: float = 0.0
    heading: float | None = None
    route: str = ""
    route_id: int = -1
    line: int = 0


@dataclass(frozen=True)
class Trigger:
    """When an actor starts moving.

    Attributes:
        kind: "distance" (an ego within ``distance`` of ``point``) or "time".
        distance: trigger radius [m] ("distance").
        point: ``(2,)`` trigger point [m] in the placement frame ("distance").
        time: simulated time [s] ("time").
    """

    kind: str = "time"
    distance: float = 0.0
    point: tuple[float, float] = (0.0, 0.0)
    time: float = 0.0


@dataclass(frozen=True, eq=False)
class ActorSpec:
    """A scripted body that follows a path once triggered.

    Attributes:
        body: name of a top-level ``<body>`` of the file.
        path: ``(K, 3)`` float64 [m], K >= 2, in the placement frame; the body
            origin waits at ``path[0]`` and stops at ``path[-1]``.
        speed: [m/s] along the path.
        trigger: when it starts.
        line: file line of the actor's entry (for messages).
    """

    body: str
    path: np.ndarray
    speed: float
    trigger: Trigger = field(default_factory=Trigger)
    line: int = 0


@dataclass(frozen=True, eq=False)
class Meta:
    """Validated metadata.

    Attributes:
        name: scenario name; the MJCF namescope of its elements.
        description: one or more sentences for people.
        town: the town the placement is written for ("" if any).
        placement: where the frame lands.
        actors: the scripted bodies.
    """

    name: str
    description: str
    town: str
    placement: Placement
    actors: tuple[ActorSpec, ...] = ()


def json_offsets(text: str) -> dict[tuple, int]:
    """Character offset of every value in well-formed JSON, by path.

    Args:
        text: JSON text that ``json.loads`` accepts.

    Returns:
        ``{(): 0, ("placement",): 120, ("actors", 0, "speed"): 300, ...}``.
    """
    dec = json.JSONDecoder()
    ws = re.compile(r"\s*")
    out: dict[tuple, int] = {}

    def walk(i: int, path: tuple) -> int:
        i = ws.match(text, i).end()
        out[path] = i
        c = text[i]
        if c not in "{[":
            return dec.raw_decode(text, i)[1]
        close, k = ("}" if c == "{" else "]"), 0
        i = ws.match(text, i + 1).end()
        while text[i] != close:
            if c == "{":
                key, i = json.decoder.scanstring(text, i + 1)
                i = ws.match(text, i).end() + 1  # the colon
                i = walk(i, (*path, key))
            else:
                i = walk(i, (*path, k))
                k += 1
            i = ws.match(text, i).end()
            if text[i] == ",":
                i = ws.match(text, i + 1).end()
        return i + 1

    walk(0, ())
    return out


class MetaReader:
    """Checks the metadata JSON, collecting problems with file lines.

    Args:
        file: file name for the problems.
        text: the JSON text (entities already decoded, line breaks kept).
        first_line: file line where ``text`` starts.
    """

    def __init__(self, file: str, text: str, first_line: int) -> None:
        self.file, self.text, self.first_line = file, text, first_line
        self.problems: list[Problem] = []
        self.offsets: dict[tuple, int] = {}

    def line(self, path: tuple) -> int:
        """File line of the value at ``path`` (or of its nearest parent)."""
        while path not in self.offsets and path:
            path = path[:-1]
        return self.first_line + self.text[: self.offsets.get(path, 0)].count("\n")

    def bad(self, path: tuple, message: str, fix: str) -> None:
        """Record a problem at the value ``path``."""
        name = "".join(
            f"[{p}]" if isinstance(p, int) else (f".{p}" if i else p)
            for i, p in enumerate(path)
        )
        self.problems.append(
            Problem(
                self.file, self.line(path), f"metadata {name}".strip(), message, fix
            )
        )

    def number(
        self,
        d: dict,
        key: str,
        path: tuple,
        default: float | None = None,
        check: Callable[[float], bool] = math.isfinite,
        want: str = "a finite number",
        fix: str = "give a number",
    ) -> float | None:
        """``d[key]`` as a float (``default`` if absent); None after a problem."""
        if key not in d:
            if default is None:
                self.bad((*path, key), f"missing: expected {want}", fix)
            return default
        v = d[key]
        ok = isinstance(v, (int, float)) and not isinstance(v, bool)
        if not ok or not math.isfinite(float(v)) or not check(float(v)):
            self.bad((*path, key), f"expected {want}: got {json.dumps(v)}", fix)
            return None
        return float(v)

    def points(self, v, path: tuple, min_len: int, fix: str) -> np.ndarray | None:
        """A list of [x, y] or [x, y, z] points as ``(K, 3)``; None after a problem."""
        ok = isinstance(v, list) and all(
            isinstance(p, list)
            and len(p) in (2, 3)
            and all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in p)
            for p in v
        )
        if not ok:
            self.bad(
                path, f"expected a list of [x, y] points [m]: got {json.dumps(v)}", fix
            )
            return None
        if len(v) < min_len:
            self.bad(path, f"expected at least {min_len} points: got {len(v)}", fix)
            return None
        pts = np.array([[*p, 0.0][:3] for p in v], dtype=np.float64)
        if not np.isfinite(pts).all():
            self.bad(path, "expected finite coordinates", fix)
            return None
        return pts

    def parse(self) -> Meta | None:
        """Decode and check everything; None when a required part is unusable."""
        try:
            d = json.loads(self.text)
        except json.JSONDecodeError as exc:
            self.problems.append(
                Problem(
                    self.file,
                    self.first_line + exc.lineno - 1,
                    "metadata",
                    f"not valid JSON ({exc.msg} at column {exc.colno})",
                    'write data=\'{"name": ..., "placement": {...}}\' with double-'
                    "quoted keys and no trailing commas",
                )
            )
            return None
        self.offsets = json_offsets(self.text)
        if not isinstance(d, dict):
            self.bad(
                (), f"expected a JSON object: got {type(d).__name__}", "write {...}"
            )
            return None
        known = {"name", "description", "town", "placement", "actors"}
        for k in sorted(set(d) - known):
            self.bad(
                (k,),
                f"unknown key {k!r}: expected one of {sorted(known)}",
                "remove or rename it",
            )
        name = d.get("name")
        if not isinstance(name, str) or not NAME_RE.match(name):
            self.bad(
                ("name",),
                "expected a name of letters, digits, '_' or '-': got "
                f"{json.dumps(name)}",
                'give "name": "roadworks"',
            )
            name = None
        desc = d.get("description")
        if not isinstance(desc, str) or not desc.strip():
            self.bad(
                ("description",),
                "expected a non-empty string",
                'give "description": "..."',
            )
        town = d.get("town", "")
        if not isinstance(town, str):
            self.bad(
                ("town",),
                f"expected a town name: got {json.dumps(town)}",
                'give "town": "Town05"',
            )
            town = ""
        elif town:
            from worlds import towns

            try:
                town = towns.canonical_name(town)
            except Exception:
                self.bad(
                    ("town",),
                    f"expected one of {', '.join(towns.TOWN_NAMES)}: got {town!r}",
                    "use a town mjtown builds",
                )
                town = ""
        placement = self.placement(d.get("placement"))
        actors = self.actors(d.get("actors", []))
        if name is None or placement is None or actors is None:
            return None
        return Meta(name, str(desc or ""), town, placement, actors)

    def placement(self, p) -> Placement | None:
        """Check the placement block (one of the four kinds)."""
        path = ("placement",)
        fix = (
            'give {"lane": "nearest", "x": ..., "y": ..., "s": 0, "offset": 0}, '
            '{"lane": ID, "s": ...}, {"x": ..., "y": ..., "yaw": ...} or '
            '{"route": "FILE.xml", "id": ..., "s": ...}'
        )
        if not isinstance(p, dict):
            self.bad(path, f"expected an object: got {json.dumps(p)}", fix)
            return None
        n0 = len(self.problems)
        if "route" in p:
            kind = "route"
        elif p.get("lane") == "nearest":
            kind = "nearest"
        elif "lane" in p:
            kind = "lane"
        elif "x" in p or "y" in p:
            kind = "pose"
        else:
            self.bad(path, "expected a pose, a lane or a route placement", fix)
            return None
        keys = {
            "pose": {"x", "y", "z", "yaw"},
            "lane": {"lane", "s", "offset", "yaw"},
            "nearest": {"lane", "x", "y", "s", "offset", "yaw", "heading"},
            "route": {"route", "id", "s", "offset", "yaw"},
        }[kind]
        for k in sorted(set(p) - keys):
            self.bad(
                (*path, k),
                f"unknown key {k!r} for a {kind} placement: expected {sorted(keys)}",
                "remove it",
            )
        kw: dict = {"kind": kind}
        num = self.number
        if kind in ("pose", "nearest"):
            kw["x"] = num(p, "x", path, fix="give x [m] in the town frame")
            kw["y"] = num(p, "y", path, fix="give y [m] in the town frame")
        if kind == "pose":
            kw["z"] = num(p, "z", path, fix="give z [m]") if "z" in p else None
        if kind == "lane":
            lane = p.get("lane")
            if not isinstance(lane, int) or isinstance(lane, bool) or lane < 0:
                self.bad(
                    (*path, "lane"),
                    f'expected a lane id >= 0 or "nearest": got {json.dumps(lane)}',
                    'give "lane": 23 or "lane": "nearest"',
                )
            else:
                kw["lane"] = lane
        if kind == "nearest" and "heading" in p:
            kw["heading"] = num(
                p, "heading", path, fix="give the driving direction in degrees"
            )
        if kind == "route":
            r = p.get("route")
            if not isinstance(r, str) or not r:
                self.bad(
                    (*path, "route"),
                    f"expected a routes file name: got {json.dumps(r)}",
                    'give "route": "town05_short.xml"',
                )
            else:
                kw["route"] = r
            rid = p.get("id")
            if not isinstance(rid, int) or isinstance(rid, bool):
                self.bad(
                    (*path, "id"),
                    f"expected a route id (integer): got {json.dumps(rid)}",
                    'give "id": 0',
                )
            else:
                kw["route_id"] = rid
        if kind != "pose":
            kw["s"] = num(p, "s", path, default=0.0, fix="give s [m] along the lane")
            kw["offset"] = num(
                p, "offset", path, default=0.0, fix="give offset [m], left positive"
            )
        kw["yaw"] = num(p, "yaw", path, default=0.0, fix="give yaw in degrees")
        if len(self.problems) > n0 or any(
            v is None for k, v in kw.items() if k not in ("z", "heading")
        ):
            return None
        return Placement(**kw, line=self.line(path))

    def actors(self, v) -> tuple[ActorSpec, ...] | None:
        """Check the actors list."""
        if not isinstance(v, list):
            self.bad(
                ("actors",),
                f"expected a list: got {json.dumps(v)}",
                'give "actors": [{"body": ..., "path": ..., "speed": ...}]',
            )
            return None
        out, n0, seen = [], len(self.problems), set()
        for i, a in enumerate(v):
            path = ("actors", i)
            if not isinstance(a, dict):
                self.bad(
                    path,
                    f"expected an object: got {json.dumps(a)}",
                    'give {"body": ..., "path": ..., "speed": ...}',
                )
                continue
            known = {"body", "path", "speed", "trigger"}
            for k in sorted(set(a) - known):
                self.bad(
                    (*path, k),
                    f"unknown key {k!r}: expected {sorted(known)}",
                    "remove it",
                )
            body = a.get("body")
            if not isinstance(body, str) or not body:
                self.bad(
                    (*path, "body"),
                    f"expected the name of a top-level <body>: got {json.dumps(body)}",
                    'give "body": "walker"',
                )
            elif body in seen:
                self.bad(
                    (*path, "body"),
                    f"body {body!r} is scripted twice",
                    "give each actor its own body",
                )
            seen.add(body)
            pts = None
            if "path" not in a:
                self.bad(
                    (*path, "path"),
                    "missing: expected at least 2 points",
                    'give "path": [[0, 0], [5, 0]]',
                )
            else:
                pts = self.points(
                    a["path"],
                    (*path, "path"),
                    2,
                    'give "path": [[x0, y0], [x1, y1], ...] in metres',
                )
            if (
                pts is not None
                and float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()) < 1e-3
            ):
                self.bad(
                    (*path, "path"),
                    "expected a path of positive length: all points coincide",
                    "move the last point",
                )
            speed = self.number(
                a,
                "speed",
                path,
                check=lambda x: x > 0,
                want="a speed > 0 [m/s]",
                fix='give "speed": 1.4',
            )
            trig = self.trigger(a.get("trigger", {"time": 0.0}), (*path, "trigger"))
            line = self.line(path)
            if isinstance(body, str) and pts is not None and speed is not None and trig:
                out.append(ActorSpec(body, pts, speed, trig, line))
        return tuple(out) if len(self.problems) == n0 else None

    def trigger(self, t, path: tuple) -> Trigger | None:
        """Check one trigger: {"time": s} or {"distance": m, "point": [x, y]}."""
        fix = 'give {"distance": 20, "point": [0, 0]} or {"time": 2.0}'
        if not isinstance(t, dict) or ("time" in t) == ("distance" in t):
            self.bad(
                path, f"expected a time or a distance trigger: got {json.dumps(t)}", fix
            )
            return None
        extra = set(t) - ({"time"} if "time" in t else {"distance", "point"})
        for k in sorted(extra):
            self.bad((*path, k), f"unknown key {k!r}", fix)
        if "time" in t:
            v = self.number(
                t, "time", path, check=lambda x: x >= 0, want="a time >= 0 [s]", fix=fix
            )
            return None if v is None or extra else Trigger("time", time=v)
        d = self.number(
            t,
            "distance",
            path,
            check=lambda x: x > 0,
            want="a distance > 0 [m]",
            fix=fix,
        )
        pt = (0.0, 0.0)
        if "point" in t:
            p = t["point"]
            if not (
                isinstance(p, list)
                and len(p) == 2
                and all(
                    isinstance(c, (int, float)) and not isinstance(c, bool) for c in p
                )
            ):
                self.bad(
                    (*path, "point"),
                    f"expected [x, y] [m] in the placement frame: got {json.dumps(p)}",
                    fix,
                )
                return None
            pt = (float(p[0]), float(p[1]))
        return None if d is None or extra else Trigger("distance", distance=d, point=pt)
