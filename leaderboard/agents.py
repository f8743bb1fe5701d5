"""Leaderboard agents: CARLA's ``AutonomousAgent``, tracks, sensor rules, loading.

An agent is a class with CARLA 1.0's interface (``leaderboard/autoagents/
autonomous_agent.py``): ``setup(config_path)``, ``sensors()``,
``set_global_plan(gps_route, world_route)``, ``run_step(input_data, timestamp)`` and
``destroy()``. The runner builds one instance per route (as CARLA does), validates
its sensors for its ``track`` and calls ``run_step`` at 20 Hz with
``input_data = {sensor id: (frame, reading)}``.

Tracks (``TRACKS``):

* ``"sensors"``: RGB cameras, LiDAR, GNSS, IMU, speedometer (CARLA's SENSORS track).
* ``"rgbd"``: the same plus depth and semantic-segmentation cameras (the paper's
  setting).
* ``"privileged"``: any sensor, plus ground truth: ``set_world(world)`` (road map,
  traffic, signals; read-only use) and ``set_route(dense_route)``. Results are marked
  ``track = "privileged"`` and are not comparable with sensor-only entries.

Agents are named by ``load_agent(spec)``: a built-in (``BUILTIN_AGENTS``: "expert",
"dummy", "constant"), ``"path/to/file.py:Class"`` (or ``"path/to/file.py"`` with a
CARLA-style module-level ``get_entry_point()``), or ``"package.module:Class"``.
"""

from __future__ import annotations

import importlib
import importlib.util
import json
import math
import sys
from collections import Counter
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from scenarios.planner import RoadOption
from sim.errors import InvalidSensorConfigError, SimError
from sim.sensors import specs as S
from sim.sensors.specs import SensorSpec
from sim.types import Control

__all__ = [
    "BUILTIN_AGENTS",
    "MAX_SENSOR_RADIUS",
    "SENSOR_LIMITS",
    "TRACKS",
    "AgentLoadError",
    "AutonomousAgent",
    "ConstantAgent",
    "DummyAgent",
    "GpsPoint",
    "Track",
    "downsample_route",
    "load_agent",
    "sensor_specs",
    "validate_sensors",
]


class Track:
    """Track names (CARLA's ``Track`` enum, plus mjtown's ``rgbd``)."""

    SENSORS = "sensors"
    RGBD = "rgbd"
    PRIVILEGED = "privileged"


TRACKS: tuple[str, ...] = (Track.SENSORS, Track.RGBD, Track.PRIVILEGED)

_SENSOR_TYPES = frozenset({S.CAMERA_RGB, S.LIDAR, S.GNSS, S.IMU, S.SPEEDOMETER})
ALLOWED_TYPES: Mapping[str, frozenset[str]] = {
    Track.SENSORS: _SENSOR_TYPES,
    Track.RGBD: _SENSOR_TYPES | {S.CAMERA_DEPTH, S.CAMERA_SEG},
    Track.PRIVILEGED: frozenset(S.SENSOR_TYPES),
}
# At most this many sensors of a kind per agent (cameras counted per image type).
SENSOR_LIMITS: Mapping[str, int] = {
    S.CAMERA_RGB: 4,
    S.CAMERA_DEPTH: 4,
    S.CAMERA_SEG: 4,
    "lidar": 1,
    S.GNSS: 1,
    S.IMU: 1,
    S.SPEEDOMETER: 1,
}
MAX_SENSOR_RADIUS = 3.0  # [m] from the car origin (CARLA's MAX_ALLOWED_RADIUS_SENSOR)
DOWNSAMPLE_DISTANCE = 50.0  # [m] between plan points the agent sees (CARLA)

BUILTIN_AGENTS: Mapping[str, str] = {
    "expert": "policy.expert:ExpertAgent",
    "dummy": "leaderboard.agents:DummyAgent",
    "constant": "leaderboard.agents:ConstantAgent",
    # Learned agents (need the policy extra; --agent-config names the checkpoint).
    "x13": "policy.agents.learned:X13Agent",
    "s13": "policy.agents.learned:S13Agent",
    "cilrs": "policy.agents.learned:CILRSAgent",
    "aim": "policy.agents.learned:AIMAgent",
    "lf": "policy.agents.learned:LFAgent",
    "gf": "policy.agents.learned:GFAgent",
    "tf": "policy.agents.learned:TFAgent",
}


class AgentLoadError(SimError, ValueError):
    """An agent spec that names no loadable ``AutonomousAgent`` class."""


class GpsPoint(NamedTuple):
    """A plan point in GNSS coordinates; also readable as CARLA's dict.

    ``p[0]``/``p.lat`` and ``p["lat"]`` are the same value; ``p["z"]`` is the
    altitude (CARLA's key).

    Attributes:
        lat: latitude [deg].
        lon: longitude [deg].
        alt: altitude [m].
    """

    lat: float
    lon: float
    alt: float

    def __getitem__(self, key):  # type: ignore[override]
        if isinstance(key, str):
            return getattr(self, "alt" if key == "z" else key)
        return tuple.__getitem__(self, key)


# --------------------------------------------------------------------- the base class
class AutonomousAgent:
    """CARLA 1.0's agent base class (see the module docstring).

    Subclasses override ``setup``, ``sensors`` and ``run_step`` (and ``destroy``
    to release resources). The runner calls, per route: ``__init__(config_path)``
    (which calls ``setup``), ``sensors()``, ``set_world``/``set_route`` (privileged
    track only), ``set_global_plan``, then ``run_step`` every 0.05 s of simulated
    time, then ``destroy()``.

    Attributes:
        track: "sensors", "rgbd" or "privileged".
        config_path: what ``--agent-config`` named ("" if nothing).
        world: the ``sim.world.World`` (privileged agents only, else None).
        route: the dense route (``scenarios.planner.DenseRoute``; privileged only).
        _global_plan: ``[(GpsPoint, RoadOption), ...]`` downsampled plan.
        _global_plan_world_coord: ``[((x, y, z, yaw), RoadOption), ...]``
            downsampled plan in the world frame [m, rad].
    """

    track: str = Track.SENSORS

    def __init__(self, config_path: str = "") -> None:
        self.config_path = str(config_path or "")
        self.world = None
        self.route = None
        self._global_plan: list[tuple[GpsPoint, RoadOption]] | None = None
        self._global_plan_world_coord: list[tuple[tuple, RoadOption]] | None = None
        self.setup(self.config_path)

    def setup(self, config_path: str) -> None:
        """Initialise the agent from its configuration file (may be "")."""

    def sensors(self) -> list[dict | SensorSpec]:
        """The sensor suite: CARLA sensor dicts or ``SensorSpec`` objects."""
        return []

    def run_step(self, input_data: dict[str, tuple[int, Any]], timestamp: float):
        """Return this step's ``sim.types.Control``.

        Args:
            input_data: ``{sensor id: (frame, reading)}``; readings as documented in
                ``sim.sensors`` (RGB ``(H, W, 3)`` uint8, depth ``(H, W)`` float32
                [m], LiDAR ``(N, 4)`` float32, GNSS ``(3,)`` lat/lon/alt, IMU
                ``(7,)``, speedometer ``(1,)`` [m/s]).
            timestamp: simulated time [s].
        """
        return Control()

    def destroy(self) -> None:
        """Release resources at the end of a route."""

    def set_global_plan(self, global_plan_gps, global_plan_world_coord) -> None:
        """Receive the dense route; keep it downsampled as CARLA does.

        Args:
            global_plan_gps: ``[(GpsPoint, RoadOption), ...]``, one per dense point.
            global_plan_world_coord: ``[((x, y, z, yaw), RoadOption), ...]`` [m, rad].
        """
        keep = downsample_route(global_plan_world_coord, DOWNSAMPLE_DISTANCE)
        self._global_plan = [global_plan_gps[i] for i in keep]
        self._global_plan_world_coord = [global_plan_world_coord[i] for i in keep]

    def set_world(self, world) -> None:
        """Privileged track: the ``sim.world.World`` (read it, do not step it)."""
        self.world = world

    def set_route(self, route) -> None:
        """Privileged track: the dense route (``scenarios.planner.DenseRoute``)."""
        self.route = route

    def __call__(self, input_data, timestamp):
        """CARLA's agent wrapper call: ``run_step`` (kept for familiarity)."""
        return self.run_step(input_data, timestamp)


def downsample_route(route: Sequence, sample_factor: float = 50.0) -> list[int]:
    """CARLA's ``downsample_route`` on ``[((x, y, z, ...), RoadOption), ...]``.

    Keeps a point at every RoadOption change and every lane-change point, one after
    more than ``sample_factor`` [m] driven since the last kept point, and the last
    point; the same rule as ``DenseRoute.downsample``.

    Returns:
        Increasing indices into ``route``.
    """
    keep: list[int] = []
    dist = 0.0
    prev = None
    change = (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT)
    n = len(route)
    last_xyz = None
    for i, (pt, opt) in enumerate(route):
        xyz = np.asarray(pt[:3], dtype=np.float64)
        step = 0.0 if last_xyz is None else float(np.linalg.norm(xyz - last_xyz))
        last_xyz = xyz
        opt = int(opt)
        if opt in change or opt != prev or dist > sample_factor or i == n - 1:
            keep.append(i)
            dist = 0.0
        else:
            dist += step
        prev = opt
    return keep


# ------------------------------------------------------------------ sensor validation
def sensor_specs(items: Sequence[dict | SensorSpec]) -> list[SensorSpec]:
    """Convert an agent's ``sensors()`` output to specs.

    Dicts are CARLA sensor dicts (``SensorSpec.from_carla``: left-handed y and yaw);
    ``SensorSpec`` objects pass through.

    Raises:
        InvalidSensorConfigError: an entry that is neither, or a malformed dict.
    """
    if isinstance(items, (str, bytes, Mapping)) or not isinstance(items, Sequence):
        raise InvalidSensorConfigError(
            f"expected sensors() to return a list of dicts or SensorSpec: got "
            f"{type(items).__name__}; to fix, return a list"
        )
    out = []
    for k, item in enumerate(items):
        if isinstance(item, SensorSpec):
            out.append(item)
        elif isinstance(item, Mapping):
            out.append(SensorSpec.from_carla(item))
        else:
            raise InvalidSensorConfigError(
                f"expected sensors()[{k}] to be a CARLA dict or SensorSpec: got "
                f"{type(item).__name__}; to fix, return dicts with 'type' and 'id'"
            )
    return out


def validate_sensors(specs: Sequence[SensorSpec], track: str) -> None:
    """Check a sensor suite against a track's rules (STYLE.md rule 12).

    Rules: types allowed on the track (``ALLOWED_TYPES``), unique ids, every mount
    within ``MAX_SENSOR_RADIUS`` of the car origin, at most ``SENSOR_LIMITS`` of a
    kind (LiDARs counted together).

    Raises:
        InvalidSensorConfigError: the first broken rule, naming the sensor.
    """
    if track not in TRACKS:
        raise InvalidSensorConfigError(
            f"expected a track in {list(TRACKS)}: got {track!r}; to fix, set the "
            "agent's track attribute or pass --track"
        )
    allowed = ALLOWED_TYPES[track]
    ids = Counter(s.id for s in specs)
    dup = sorted(i for i, n in ids.items() if n > 1)
    if dup:
        raise InvalidSensorConfigError(
            f"expected unique sensor ids: got {dup!r} more than once; to fix, rename "
            "the duplicates"
        )
    kinds: Counter = Counter()
    for s in specs:
        if s.type not in allowed:
            raise InvalidSensorConfigError(
                f"expected sensor types {sorted(allowed)} on track {track!r}: got "
                f"{s.type!r} (id {s.id!r}); to fix, drop it or run another track"
            )
        r = math.sqrt(s.x * s.x + s.y * s.y + s.z * s.z)
        if r > MAX_SENSOR_RADIUS:
            raise InvalidSensorConfigError(
                f"expected sensor {s.id!r} mounted within {MAX_SENSOR_RADIUS} m of "
                f"the car origin: got {r:.2f} m at ({s.x}, {s.y}, {s.z}); to fix, "
                "move it closer"
            )
        kinds["lidar" if s.is_lidar else s.type] += 1
    for kind, n in kinds.items():
        limit = SENSOR_LIMITS[kind]
        if n > limit:
            raise InvalidSensorConfigError(
                f"expected at most {limit} sensor(s) of kind {kind!r}: got {n}; to "
                "fix, remove some"
            )


# ------------------------------------------------------------------------ built-ins
class DummyAgent(AutonomousAgent):
    """CARLA's dummy agent: declares cheap sensors and never moves (zero control)."""

    track = Track.SENSORS

    def sensors(self) -> list[dict]:
        """GNSS, IMU and speedometer (CARLA dicts). See base class."""
        return [
            {"type": S.GNSS, "id": "GPS", "x": 0.0, "y": 0.0, "z": 1.6},
            {"type": S.IMU, "id": "IMU", "x": 0.0, "y": 0.0, "z": 1.6},
            {"type": S.SPEEDOMETER, "id": "SPEED", "reading_frequency": 20},
        ]

    def run_step(self, input_data, timestamp) -> Control:
        """Zero steer, throttle and brake. See base class."""
        return Control(steer=0.0, throttle=0.0, brake=0.0)


class ConstantAgent(AutonomousAgent):
    """Applies one constant control; configurable by a JSON file.

    Config keys (all optional): ``steer`` (0), ``throttle`` (0.5), ``brake`` (0),
    ``track`` ("sensors"), ``sensors`` (a list of CARLA sensor dicts; default a
    speedometer only).
    """

    track = Track.SENSORS
    DEFAULTS = {"steer": 0.0, "throttle": 0.5, "brake": 0.0}

    def setup(self, config_path: str) -> None:
        """Read the optional JSON config. See base class."""
        cfg: dict = {}
        if config_path:
            try:
                cfg = json.loads(Path(config_path).read_text(encoding="utf-8"))
            except (OSError, ValueError) as exc:
                raise ValueError(
                    f"constant agent config {config_path!r}: expected a JSON object: "
                    f'{exc}; to fix, write e.g. {{"throttle": 0.5}}'
                ) from exc
        vals = {k: float(cfg.get(k, v)) for k, v in self.DEFAULTS.items()}
        self.control = Control(**vals)
        self.track = str(cfg.get("track", self.track))
        self._sensors = list(
            cfg.get("sensors", [{"type": S.SPEEDOMETER, "id": "speed"}])
        )

    def sensors(self) -> list[dict]:
        """See base class."""
        return list(self._sensors)

    def run_step(self, input_data, timestamp) -> Control:
        """The configured control. See base class."""
        return self.control


# -------------------------------------------------------------------------- loading
def _fail(spec: str, got: str, fix: str) -> AgentLoadError:
    return AgentLoadError(f"agent {spec!r}: expected {got}; to fix, {fix}")


def _import_file(path: Path, spec: str):
    name = "mjtown_agent_" + "".join(c if c.isalnum() else "_" for c in str(path))
    mod_spec = importlib.util.spec_from_file_location(name, path)
    if mod_spec is None or mod_spec.loader is None:
        raise _fail(spec, f"an importable Python file: got {str(path)!r}", "check it")
    module = importlib.util.module_from_spec(mod_spec)
    sys.modules[name] = module
    try:
        mod_spec.loader.exec_module(module)
    except Exception as exc:
        del sys.modules[name]
        raise _fail(
            spec,
            f"{path} to import: it raised {type(exc).__name__}: {exc}",
            "fix the error in that file",
        ) from exc
    return module


def load_agent(spec: str) -> type[AutonomousAgent]:
    """Resolve an agent spec to its class (imported lazily; see the module docstring).

    Raises:
        AgentLoadError: unknown built-in, missing file or module, import error,
            missing class, or a class that is not an ``AutonomousAgent``-like class.
    """
    spec = str(spec)
    target = BUILTIN_AGENTS.get(spec, spec)
    path_part, sep, cls_name = target.rpartition(":")
    if not sep:
        path_part, cls_name = target, ""
    # A Windows-free heuristic: a file path ends in .py (possibly with a directory).
    if path_part.endswith(".py") or ("/" in path_part and not sep):
        path = Path(path_part)
        if not path.is_file():
            raise _fail(
                spec, f"an existing agent file: got {str(path)!r}", "check the path"
            )
        module = _import_file(path.resolve(), spec)
    else:
        if not sep:
            raise _fail(
                spec,
                f"a built-in in {sorted(BUILTIN_AGENTS)}, 'file.py:Class' or "
                f"'module:Class': got {spec!r}",
                "pass one of those forms",
            )
        try:
            module = importlib.import_module(path_part)
        except ModuleNotFoundError as exc:
            raise _fail(
                spec,
                f"an importable module {path_part!r}: {exc}",
                "install it or put it on PYTHONPATH",
            ) from exc
        except Exception as exc:
            raise _fail(
                spec,
                f"module {path_part!r} to import: it raised "
                f"{type(exc).__name__}: {exc}",
                "fix the error in that module",
            ) from exc
    if not cls_name:
        entry = getattr(module, "get_entry_point", None)
        if entry is None:
            raise _fail(
                spec,
                "'file.py:Class' or a module-level get_entry_point()",
                "append ':ClassName' to the path",
            )
        cls_name = str(entry())
    cls = getattr(module, cls_name, None)
    if cls is None:
        names = sorted(
            n for n, v in vars(module).items() if isinstance(v, type) and n[0] != "_"
        )
        raise _fail(
            spec, f"a class {cls_name!r} in it: got only {names}", "fix the class name"
        )
    if not isinstance(cls, type) or not callable(getattr(cls, "run_step", None)):
        raise _fail(
            spec,
            f"{cls_name!r} to be an agent class with run_step: got {cls!r}",
            "subclass leaderboard.agents.AutonomousAgent",
        )
    return cls
