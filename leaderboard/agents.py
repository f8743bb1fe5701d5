"""Leaderboard agents: tracks, sensor rules, construction and loading.

An agent is a class with CARLA 1.0's interface (``leaderboard.autoagents.
autonomous_agent.AutonomousAgent``, re-exported here): ``__init__(path_to_conf_file)``
calling ``setup``, ``sensors()``, ``set_global_plan(gps_route, world_route)``,
``run_step(input_data, timestamp)`` and ``destroy()``. The runner builds one
instance per route (as CARLA does; ``construct_agent``), validates its sensors for
its ``track`` and calls ``run_step`` at 20 Hz with
``input_data = {sensor id: (frame, reading)}`` (``carla_reading``: the speedometer
as CARLA's ``{"speed": v}``).

Tracks (``TRACKS``):

* ``"sensors"``: RGB cameras, LiDAR, GNSS, IMU, speedometer (CARLA's SENSORS track).
* ``"rgbd"``: the same plus depth and semantic-segmentation cameras (the paper's
  setting).
* ``"privileged"``: any sensor, plus ground truth: ``set_world(world)`` (road map,
  traffic, signals; read-only use) and ``set_route(dense_route)``. Results are marked
  ``track = "privileged"`` and are not comparable with sensor-only entries.

Agents are named by ``load_agent(spec)``: a built-in (``builtin_agents()``: the
``mjtown.agents`` entry points of the installed packages, e.g. "expert", "dummy",
"constant"), ``"path/to/file.py:Class"`` (or ``"path/to/file.py"`` with a
CARLA-style module-level ``get_entry_point()``), or ``"package.module:Class"``.
Before importing, ``load_agent`` makes ``import carla`` work for agent files
(``use_carla_shim``) when no real CARLA is installed.
"""

from __future__ import annotations

import functools
import importlib
import importlib.metadata
import importlib.util
import inspect
import json
import math
import sys
from collections import Counter
from collections.abc import Mapping, Sequence
from pathlib import Path

from leaderboard.autoagents.autonomous_agent import (
    DOWNSAMPLE_DISTANCE,
    AutonomousAgent,
    GpsPoint,
    Track,
    downsample_route,
)
from sim.sensors import specs as S
from sim.sensors.specs import SensorSpec
from sim.types import Control
from worlds.errors import InvalidSensorConfigError, SimError

__all__ = [
    "AGENT_GROUP",
    "CARLA_SHIM_DIR",
    "DOWNSAMPLE_DISTANCE",
    "MAX_CAMERA_PIXELS",
    "MAX_SENSOR_RADIUS",
    "SENSOR_LIMITS",
    "TRACKS",
    "AgentLoadError",
    "AutonomousAgent",
    "ConstantAgent",
    "DummyAgent",
    "GpsPoint",
    "Track",
    "builtin_agents",
    "carla_reading",
    "construct_agent",
    "downsample_route",
    "load_agent",
    "sensor_specs",
    "use_carla_shim",
    "validate_sensors",
]

TRACKS: tuple[str, ...] = ("sensors", "rgbd", "privileged")

_SENSOR_TYPES = frozenset({S.CAMERA_RGB, S.LIDAR, S.GNSS, S.IMU, S.SPEEDOMETER})
ALLOWED_TYPES: Mapping[str, frozenset[str]] = {
    "sensors": _SENSOR_TYPES,
    "rgbd": _SENSOR_TYPES | {S.CAMERA_DEPTH, S.CAMERA_SEG},
    "privileged": frozenset(S.SENSOR_TYPES),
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
# Camera pixels per step over all the agent's cameras (each image type counted):
# four 1920 x 1080 cameras. Rendering is outside the step budget, so this bounds it.
MAX_CAMERA_PIXELS = 4 * 1920 * 1080
# Where the ``carla`` stand-in lives (a plain directory put on sys.path).
CARLA_SHIM_DIR = Path(__file__).resolve().parent / "compat"

AGENT_GROUP = "mjtown.agents"  # the entry-point group of the built-in agents


@functools.lru_cache(maxsize=1)
def builtin_agents() -> Mapping[str, str]:
    """Name -> ``"module:Class"`` of every agent registered as a built-in.

    Built-ins are the entry points of group ``AGENT_GROUP`` of the installed
    distributions (mjtown's own in its ``pyproject.toml``, under
    ``[project.entry-points."mjtown.agents"]``), read once per process. Every
    metadata copy on ``sys.path`` is read (a stale ``*.egg-info`` in a checkout
    does not hide the installed entry points); when two register one name, the
    first found on ``sys.path`` wins.
    """
    out: dict[str, str] = {}
    for dist in importlib.metadata.distributions():
        for ep in dist.entry_points:
            if ep.group == AGENT_GROUP:
                out.setdefault(ep.name, ep.value)
    return dict(sorted(out.items()))


class AgentLoadError(SimError, ValueError):
    """An agent spec that names no loadable ``AutonomousAgent`` class."""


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
    """Check a sensor suite against a track's rules.

    Rules: types allowed on the track (``ALLOWED_TYPES``), unique ids, every mount
    within ``MAX_SENSOR_RADIUS`` of the car origin, at most ``SENSOR_LIMITS`` of a
    kind (LiDARs counted together), at most ``MAX_CAMERA_PIXELS`` camera pixels
    (width x height summed over every camera).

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
    cams = [s for s in specs if s.is_camera]
    pixels = sum(int(s.width) * int(s.height) for s in cams)
    if pixels > MAX_CAMERA_PIXELS:
        big = max(cams, key=lambda s: int(s.width) * int(s.height))
        raise InvalidSensorConfigError(
            f"expected at most {MAX_CAMERA_PIXELS} camera pixels per step in all: got "
            f"{pixels} ({len(cams)} camera(s), the largest {big.id!r} "
            f"{big.width}x{big.height}); to fix, lower the resolution or drop cameras"
        )


def carla_reading(sensor_type: str, value):
    """A reading as CARLA gives it to ``run_step``: the speedometer as a dict.

    Args:
        sensor_type: the sensor's type (``SensorSpec.type``).
        value: the simulator's reading (``sim.sensors``).

    Returns:
        ``{"speed": v}`` [m/s, a float] for a speedometer; ``value`` otherwise.
    """
    if sensor_type == S.SPEEDOMETER:
        return {"speed": float(value[0])}
    return value


def construct_agent(cls: type, path_to_conf_file: str):
    """Build an agent as CARLA does: ``cls(path_to_conf_file)``.

    A class whose constructor takes no argument (a setup-only class that does not
    subclass ``AutonomousAgent``) is built as ``cls()`` and then given
    ``setup(path_to_conf_file)``.
    """
    try:
        params = inspect.signature(cls).parameters.values()
    except (TypeError, ValueError):  # no signature to read: CARLA's call
        return cls(path_to_conf_file)
    takes_arg = any(
        p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD, p.VAR_POSITIONAL)
        for p in params
    )
    if takes_arg:
        return cls(path_to_conf_file)
    agent = cls()
    setup = getattr(agent, "setup", None)
    if callable(setup):
        setup(path_to_conf_file)
    return agent


def use_carla_shim() -> bool:
    """Make ``import carla`` work for agent files; True if the stand-in is in use.

    Appends ``CARLA_SHIM_DIR`` to ``sys.path`` (once) when no real ``carla``
    package is importable (a directory named ``carla`` without ``__init__.py``
    does not count); a real CARLA always wins.
    """
    shim = str(CARLA_SHIM_DIR)
    if shim in sys.path:
        return True
    spec = importlib.util.find_spec("carla")
    if spec is not None and spec.origin not in (None, "namespace"):
        return False
    sys.path.append(shim)
    return True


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
    use_carla_shim()
    builtins = builtin_agents()
    target = builtins.get(spec, spec)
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
                f"a built-in in {sorted(builtins)}, 'file.py:Class' or "
                f"'module:Class': got {spec!r}",
                "pass one of those forms (no built-ins listed: reinstall the "
                "package, `pip install -e .`, to register them)",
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
