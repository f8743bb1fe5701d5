"""Scenario files: where adversarial events happen, in CARLA's leaderboard JSON shape.

::

    {"available_scenarios": [{"Town05": [
        {"scenario_type": "Scenario3",
         "available_event_configurations": [
            {"transform": {"x": 12.5, "y": -40.25, "z": 0.0, "yaw": 90.0, "pitch": 0.0},
             "other_actors": {"left": [{"x": .., "y": .., "z": .., "yaw": ..,
                                        "pitch": ..}]}}
         ]}
    ]}]}

As in CARLA (``leaderboard/data/all_towns_traffic_scenarios_public.json``), each
configuration gives the *trigger* transform of one event and, optionally, where its
other actors come from (``other_actors``: lists under "left", "right", "front").
A route gets an event when the trigger lies within ``MATCH_DISTANCE`` and
``MATCH_YAW`` of one of its dense points (``scenarios.events.ScenarioEvents``).

**Frame.** Unlike CARLA's (left-handed, y south), transforms are in the mjtown world
frame: x east, y north, z up, metres, right-handed; ``yaw`` and ``pitch`` are degrees,
yaw counter-clockwise from +x (CARLA files need y and yaw negated). Values may be JSON
numbers or numeric strings (CARLA writes strings); ``write`` writes numbers.

``check(path)`` lints a file and reports every problem with its line; ``read`` raises
``ScenarioFileError`` on structural problems; ``resolve("all" | "none" | FILE, town)``
is what the leaderboard's ``--scenarios`` option takes.
"""

from __future__ import annotations

import functools
import json
import math
import os
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from scenarios.json_lines import LineScanner, field_name
from scenarios.problems import Problem, ScenarioFileError
from sim.fileio import atomic_write
from worlds.errors import SimError

DATA_DIR = Path(__file__).resolve().parent / "data" / "scenarios"
SIDES: tuple[str, ...] = ("left", "right", "front")
TRANSFORM_FIELDS: tuple[str, ...] = ("x", "y", "z", "yaw", "pitch")
MAX_LANE_OFFSET = 3.0  # [m] a trigger or actor farther than this from every lane fails
MATCH_DISTANCE = 2.0  # [m] CARLA's TRIGGER_THRESHOLD
MATCH_YAW = 15.0  # [deg] CARLA uses 10; our lane headings are sampled coarser


@dataclass(frozen=True)
class Transform:
    """A pose in a scenario file.

    Attributes:
        x, y, z: position [m], mjtown world frame (x east, y north, z up).
        yaw: heading [deg] counter-clockwise from +x.
        pitch: [deg], nose up positive.
    """

    x: float
    y: float
    z: float = 0.0
    yaw: float = 0.0
    pitch: float = 0.0

    @property
    def xyz(self) -> np.ndarray:
        """``(3,)`` position [m]."""
        return np.array([self.x, self.y, self.z])

    @property
    def yaw_rad(self) -> float:
        """Heading [rad]."""
        return math.radians(self.yaw)

    def to_json(self) -> dict[str, float]:
        """JSON-ready dict, rounded (cm, 0.1 deg)."""
        return {
            "x": _round(self.x, 2),
            "y": _round(self.y, 2),
            "z": _round(self.z, 2),
            "yaw": _round((self.yaw + 180.0) % 360.0 - 180.0, 1),
            "pitch": _round(self.pitch, 1),
        }


@dataclass(frozen=True)
class EventConfig:
    """One event configuration of a scenario file.

    Attributes:
        type: scenario type, a name in ``scenarios.events.EVENTS`` ("Scenario3", ...).
        transform: the trigger pose.
        other_actors: ``((side, transforms), ...)`` with side in ``SIDES``.
        town: canonical town name.
        line: line of the configuration in its file (0: not from a file).
    """

    type: str
    transform: Transform
    other_actors: tuple[tuple[str, tuple[Transform, ...]], ...] = ()
    town: str = ""
    line: int = field(default=0, compare=False)

    def actors(self, side: str) -> tuple[Transform, ...]:
        """The other actors on one side ("left", "right", "front"); may be empty."""
        for s, ts in self.other_actors:
            if s == side:
                return ts
        return ()


# -- writing --------------------------------------------------------------------------


def _round(v: float, nd: int) -> float:
    r = round(float(v), nd)
    return 0.0 if r == 0 else r


def _type_key(name: str) -> tuple:
    m = re.fullmatch(r"Scenario(\d+)", name)
    return (0, int(m.group(1)), "") if m else (1, 0, name)


def _config_json(c: EventConfig) -> str:
    d: dict = {"transform": c.transform.to_json()}
    if c.other_actors:
        d["other_actors"] = {
            side: [t.to_json() for t in ts] for side, ts in c.other_actors if ts
        }
    return json.dumps(d, separators=(", ", ": "))


def dumps(configs: Iterable[EventConfig]) -> str:
    """The JSON text of ``configs`` (deterministic).

    Towns are sorted; within a town, scenario types in numeric order (then our own
    types alphabetically); configurations keep their given order, one per line.
    """
    by_town: dict[str, dict[str, list[EventConfig]]] = {}
    for c in configs:
        if not c.town:
            raise ValueError(
                f"EventConfig {c.type} at {c.transform}: expected a town: got none; "
                "to fix, set EventConfig.town"
            )
        by_town.setdefault(c.town, {}).setdefault(c.type, []).append(c)
    out = ['{"available_scenarios": [{']
    towns = sorted(by_town)
    for ti, town in enumerate(towns):
        out.append(f'  "{town}": [')
        types = sorted(by_town[town], key=_type_key)
        for ki, kind in enumerate(types):
            out.append(
                f'    {{"scenario_type": "{kind}", "available_event_configurations": ['
            )
            rows = by_town[town][kind]
            for ri, c in enumerate(rows):
                out.append(
                    "      " + _config_json(c) + ("," if ri < len(rows) - 1 else "")
                )
            out.append("    ]}" + ("," if ki < len(types) - 1 else ""))
        out.append("  ]" + ("," if ti < len(towns) - 1 else ""))
    out.append("}]}")
    return "\n".join(out) + "\n"


def write(path: str | os.PathLike, configs: Iterable[EventConfig]) -> Path:
    """Write a scenario file atomically (temporary file, then rename).

    Args:
        path: destination ``.json``.
        configs: the configurations (each with its ``town``).

    Returns:
        The path written.
    """
    return atomic_write(path, dumps(configs))


# -- reading ------------------------------------------------------------------------


def _event_types() -> list[str]:
    from scenarios.events import registry

    return registry.names()


@functools.lru_cache(maxsize=16)
def _road_map(town: str):
    from scenarios.routes.planner import road_map_for

    return road_map_for(town)


class _Parser:
    def __init__(self, text: str, name: str, lanes: bool) -> None:
        self.name, self.lanes = name, lanes
        self.problems: list[Problem] = []
        self.configs: list[EventConfig] = []
        try:
            self.doc = json.loads(text)
        except json.JSONDecodeError as exc:
            self.doc = None
            self.problems.append(
                Problem(
                    name,
                    exc.lineno,
                    "<document>",
                    f"expected valid JSON: got {exc.msg} at column {exc.colno}",
                    "fix the JSON syntax (quotes, commas, brackets)",
                )
            )
            return
        self.where = LineScanner(text)
        self.types = set(_event_types())
        self.non_finite: set[tuple] = set()
        for path, v in non_finite_values(self.doc, ()):
            self.non_finite.add(path)
            self.bad(
                path,
                f"expected a finite number: got {json.dumps(v)}",
                "write a finite number (NaN and Infinity are not valid JSON)",
            )

    def bad(self, path: tuple, message: str, fix: str) -> None:
        self.problems.append(
            Problem(self.name, self.where.at(path), field_name(path), message, fix)
        )

    def run(self) -> None:
        if self.doc is None:
            return
        doc = self.doc
        shape = 'write {"available_scenarios": [{"Town05": [...]}]}'
        if not isinstance(doc, dict) or "available_scenarios" not in doc:
            got = (
                "an object without it" if isinstance(doc, dict) else type(doc).__name__
            )
            self.bad((), f"expected a key 'available_scenarios': got {got}", shape)
            return
        groups = doc["available_scenarios"]
        if not isinstance(groups, list):
            self.bad(("available_scenarios",), "expected a list", shape)
            return
        for gi, group in enumerate(groups):
            path = ("available_scenarios", gi)
            if not isinstance(group, dict):
                self.bad(
                    path, f"expected an object of towns: got {_kind(group)}", shape
                )
                continue
            for town, scenarios in group.items():
                self.town(town, scenarios, (*path, town))

    def town(self, name: str, scenarios, path: tuple) -> None:
        from worlds import towns

        try:
            town = towns.canonical_name(name)
        except SimError:
            known = ", ".join(towns.TOWN_NAMES)
            self.bad(path, f"expected a town in {known}: got {name!r}", "rename it")
            town = None
        if not isinstance(scenarios, list):
            self.bad(
                path,
                f"expected a list of scenarios: got {_kind(scenarios)}",
                'write [{"scenario_type": ..., '
                '"available_event_configurations": [...]}]',
            )
            return
        for si, sc in enumerate(scenarios):
            self.scenario(town, sc, (*path, si))

    def scenario(self, town: str | None, sc, path: tuple) -> None:
        if not isinstance(sc, dict):
            self.bad(
                path,
                f"expected an object: got {_kind(sc)}",
                'write {"scenario_type": ..., "available_event_configurations": [...]}',
            )
            return
        kind = sc.get("scenario_type")
        if kind is None:
            self.bad(
                path, "missing 'scenario_type'", 'add "scenario_type": "Scenario3"'
            )
        elif kind not in self.types:
            known = sorted(self.types, key=_type_key)
            self.bad(
                (*path, "scenario_type"),
                f"expected a scenario type in {', '.join(known)}: got {kind!r}",
                "use a registered event name (scenarios.events.registry.names())",
            )
            kind = None
        events = sc.get("available_event_configurations")
        if events is None:
            self.bad(
                path,
                "missing 'available_event_configurations'",
                'add "available_event_configurations": [{"transform": {...}}]',
            )
            return
        if not isinstance(events, list):
            self.bad(
                (*path, "available_event_configurations"),
                f"expected a list: got {_kind(events)}",
                "wrap the configurations in [...]",
            )
            return
        for ei, ev in enumerate(events):
            cfg = self.event(
                town, kind, ev, (*path, "available_event_configurations", ei)
            )
            if cfg is not None:
                self.configs.append(cfg)

    def event(self, town, kind, ev, path: tuple) -> EventConfig | None:
        if not isinstance(ev, dict):
            self.bad(
                path,
                f"expected an object: got {_kind(ev)}",
                'write {"transform": {...}}',
            )
            return None
        if "transform" not in ev:
            self.bad(
                path,
                "missing 'transform'",
                'add "transform": {"x": .., "y": .., "z": .., "yaw": .., "pitch": ..}',
            )
            return None
        tf = self.transform(town, ev["transform"], (*path, "transform"))
        actors: list[tuple[str, tuple[Transform, ...]]] = []
        oa = ev.get("other_actors")
        if oa is not None:
            if not isinstance(oa, dict):
                self.bad(
                    (*path, "other_actors"),
                    f"expected an object: got {_kind(oa)}",
                    'write {"left": [...], "right": [...], "front": [...]}',
                )
            else:
                for side, lst in oa.items():
                    p = (*path, "other_actors", side)
                    if side not in SIDES:
                        self.bad(
                            p,
                            f"expected a side in {', '.join(SIDES)}: got {side!r}",
                            "rename the key",
                        )
                        continue
                    if not isinstance(lst, list):
                        self.bad(
                            p,
                            f"expected a list of transforms: got {_kind(lst)}",
                            "wrap the transforms in [...]",
                        )
                        continue
                    ts = [self.transform(town, t, (*p, k)) for k, t in enumerate(lst)]
                    actors.append((side, tuple(t for t in ts if t is not None)))
        if tf is None or kind is None or town is None:
            return None
        return EventConfig(kind, tf, tuple(actors), town, self.where.at(path))

    def transform(self, town, t, path: tuple) -> Transform | None:
        if not isinstance(t, dict):
            self.bad(
                path,
                f"expected an object: got {_kind(t)}",
                'write {"x": .., "y": .., "z": .., "yaw": .., "pitch": ..}',
            )
            return None
        vals, ok = {}, True
        for k in TRANSFORM_FIELDS:
            if k not in t:
                self.bad(path, f"missing field {k!r}", f'add "{k}": <number>')
                ok = False
                continue
            v = _number(t[k])
            if v is None and (*path, k) in self.non_finite:
                ok = False  # reported once, where it was found
            elif v is None:
                self.bad(
                    (*path, k),
                    f"expected a finite number: got {t[k]!r}",
                    f"write {k} as a number ({'m' if k in 'xyz' else 'deg'})",
                )
                ok = False
            vals[k] = v
        if not ok:
            return None
        tf = Transform(**vals)
        if self.lanes and town is not None:
            _, _, r = _road_map(town).locate(np.array([tf.x, tf.y]))
            if not abs(r) <= MAX_LANE_OFFSET:
                self.bad(
                    path,
                    f"expected a point within {MAX_LANE_OFFSET:.0f} m of a lane: "
                    f"got {abs(r):.1f} m from the nearest in {town}",
                    "move it onto a lane centre line",
                )
            elif path[-1] == "transform":
                self.trigger_heading(town, tf, path)
        return tf

    def trigger_heading(self, town: str, tf: Transform, path: tuple) -> None:
        """A trigger no route can match: no lane near it runs along its yaw."""
        rm = _road_map(town)
        xy = np.array([tf.x, tf.y])
        headings = []
        for lid in rm.nearest_lanes(xy, k=8):
            lane = rm.lanes[lid]
            s, r = lane.local_coordinates(xy)
            if abs(r) > MAX_LANE_OFFSET:
                continue
            h = math.degrees(lane.heading_at(s))
            dh = (h - tf.yaw + 180.0) % 360.0 - 180.0
            if abs(dh) <= MATCH_YAW:
                return
            headings.append(h)
        if headings:
            near = ", ".join(f"{h:.0f}" for h in headings)
            self.bad(
                (*path, "yaw"),
                f"expected the heading of a lane within {MAX_LANE_OFFSET:.0f} m "
                f"(+-{MATCH_YAW:.0f} deg), so that a route can match the trigger: got "
                f"{tf.yaw:g} deg, lanes there head {near} deg",
                "set yaw to the heading of the lane the ego drives (deg, "
                "counter-clockwise from east)",
            )


def non_finite_values(v, path: tuple):
    """``(path, value)`` of every NaN or infinite number in a parsed JSON value."""
    if isinstance(v, float) and not math.isfinite(v):
        yield path, v
    elif isinstance(v, dict):
        for k, x in v.items():
            yield from non_finite_values(x, (*path, k))
    elif isinstance(v, list):
        for k, x in enumerate(v):
            yield from non_finite_values(x, (*path, k))


def _kind(v) -> str:
    return {dict: "an object", list: "a list", str: "a string"}.get(type(v), repr(v))


def _number(v) -> float | None:
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        f = float(v)
    elif isinstance(v, str):
        try:
            f = float(v)
        except ValueError:
            return None
    else:
        return None
    return f if math.isfinite(f) else None


def parse(
    text: str, name: str = "<string>", lanes: bool = False
) -> tuple[list[EventConfig], list[Problem]]:
    """Parse scenario-file text; return the valid configurations and every problem.

    Args:
        text: the JSON text.
        name: file name for the problems.
        lanes: also check that every trigger and actor lies on a lane (loads road
            maps).
    """
    p = _Parser(text, name, lanes)
    p.run()
    return p.configs, p.problems


_UNREADABLE_FIX = "give an existing scenario file"


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioFileError(
            [Problem(str(path), 0, "file", f"cannot read ({exc})", _UNREADABLE_FIX)],
            f"{path}: cannot read ({exc}); to fix, {_UNREADABLE_FIX}",
        ) from exc


def check(path: str | os.PathLike) -> list[Problem]:
    """Lint a scenario file: every problem, with its line (empty list: clean).

    Finds invalid JSON, a wrong shape, unknown towns and scenario types, missing or
    non-numeric transform fields, unknown ``other_actors`` sides, triggers or
    actors more than ``MAX_LANE_OFFSET`` from every lane of their town, and
    triggers no route can match (no lane there within ``MATCH_YAW`` of their yaw).
    """
    path = Path(path)
    try:
        text = _read_text(path)
    except ScenarioFileError as exc:
        return [Problem(path.name, 1, "<document>", str(exc), "give a readable file")]
    return parse(text, path.name, lanes=True)[1]


def read(path: str | os.PathLike) -> list[EventConfig]:
    """Read a scenario file (structure checked, lanes not: see ``check``).

    Returns:
        The configurations in file order.

    Raises:
        ScenarioFileError: unreadable file or any structural problem; the message
            lists every problem as ``file:line: field: message; to fix, ...``.
    """
    path = Path(path)
    configs, problems = parse(_read_text(path), path.name)
    if problems:
        raise ScenarioFileError(
            problems,
            f"{path}: {len(problems)} problem(s):\n" + "\n".join(map(str, problems)),
        )
    return configs


def all_file(town: str) -> Path:
    """Path of a town's generated ``<town>_all_scenarios.json``."""
    return DATA_DIR / f"{town.lower()}_all_scenarios.json"


def resolve(spec: str | os.PathLike, town: str) -> list[EventConfig]:
    """The configurations for ``--scenarios none|all|FILE`` in one town.

    Args:
        spec: "none" (no events), "all" (the town's generated file; none if the
            town has no file) or a path to a scenario file.
        town: the route's town; configurations of other towns are dropped.
    """
    from worlds import towns

    town = towns.canonical_name(town)
    if str(spec) == "none":
        return []
    path = all_file(town) if str(spec) == "all" else Path(spec)
    if str(spec) == "all" and not path.is_file():
        return []
    return [c for c in read(path) if c.town == town]


def by_town(configs: Iterable[EventConfig]) -> Mapping[str, list[EventConfig]]:
    """Group configurations by town (file order kept)."""
    out: dict[str, list[EventConfig]] = {}
    for c in configs:
        out.setdefault(c.town, []).append(c)
    return out
