"""The episode record: what the simulator logged, one row per control step.

The simulator records, the leaderboard judges. The runner appends
one row after each ``world.advance(...)``; the criteria and the scoring read the frozen
log (``leaderboard.criteria.detect_all``), and a saved log can be re-scored offline.

Columns (T rows, one per 20 Hz control step):

| column | shape | dtype | unit |
| --- | --- | --- | --- |
| ``t`` | (T,) | float64 | simulation time [s] |
| ``pos`` | (T, 3) | float64 | ego origin [m] |
| ``yaw`` | (T,) | float64 | [rad] |
| ``speed`` | (T,) | float64 | forward speed [m/s] |
| ``vel`` | (T, 3) | float64 | world-frame velocity [m/s] |
| ``control`` | (T, 3) | float64 | steer, throttle, brake as applied |
| ``lights`` | (T, L) | int8 | every traffic light: 0 red, 1 yellow, 2 green |
| ``wall`` | (T,) | float64 | wall-clock seconds in the agent's ``run_step`` |

Contacts are a ragged table (C rows): ``contact_step``, ``contact_geom``,
``contact_class`` (``worlds.semantics.SemanticClass``), ``contact_actor`` (a stable id:
the other party's id in the world's actor snapshot, ``sim.actors``:
``"traffic/vehicle/3"``, ``"authored/broken_truck/truck"``, ..., or
``"static:<geom id>"`` for the town's own geometry; logs written before held body
names such as ``"npc_3"``), ``contact_other`` (the snapshot id too, kept for such
logs) and ``contact_pos`` (C, 3) [m].
Events are ``(step, name)`` pairs (scenario events triggered, for the report).
"""

from __future__ import annotations

import dataclasses
import hashlib
import io
import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from scenarios.routes.planner import DenseRoute
from sim.fileio import atomic_write
from worlds.errors import EpisodeFinishedError

RECORD_FORMAT = 1

RED, YELLOW, GREEN = 0, 1, 2  # light states, as sim.traffic.signals.LightState

_CHUNK = 1024  # rows preallocated at a time (51 s at 20 Hz)
_HASHED = ("t", "pos", "yaw", "speed", "vel", "control", "lights")
_WIDTH = {"t": 0, "pos": 3, "yaw": 0, "speed": 0, "vel": 3, "control": 3, "wall": 0}

__all__ = [
    "GREEN",
    "RED",
    "YELLOW",
    "Contact",
    "EpisodeHeader",
    "EpisodeLog",
    "StepRow",
    "atomic_write_bytes",
]


class StepRow(NamedTuple):
    """One row of the log, as the online criteria read it.

    Attributes:
        step: row index.
        t: simulation time [s].
        pos: ``(3,)`` [m].
        yaw: [rad].
        speed: forward speed [m/s].
        vel: ``(3,)`` world velocity [m/s].
    """

    step: int
    t: float
    pos: np.ndarray
    yaw: float
    speed: float
    vel: np.ndarray


class Contact(NamedTuple):
    """One ego contact in a step.

    Attributes:
        geom: MuJoCo id of the other geom.
        cls: its semantic class (``geom_user[:, 0]``).
        actor: stable actor id, e.g. "npc_3", "ped_7", "static:812".
        pos: ``(3,)`` contact position [m].
    """

    geom: int
    cls: int
    actor: str
    pos: Sequence[float]


@dataclass(frozen=True)
class EpisodeHeader:
    """What identifies an episode; saved as the JSON header of the log.

    Attributes:
        town: town name, e.g. "Town05".
        route_id: route id as in the routes file (CARLA's ``RouteScenario_<id>``
            uses it).
        index: index of the route in the run (file order x repetitions).
        seed: run seed.
        weather: weather preset name.
        scenarios: scenario set name (file stem), "" for none.
        mujoco_version: ``mujoco.__version__`` of the recording.
        world_seed: seed of the town build.
        control_dt: control step [s] (0.05 at 20 Hz).
        ego_length: ego bounding-box length [m].
        ego_width: ego bounding-box width [m].
        track: agent track ("sensors", "rgbd", "privileged").
        agent: agent name or "module:Class".
        extra: free-form JSON-ready metadata.
    """

    town: str
    route_id: str
    index: int = 0
    seed: int = 0
    weather: str = ""
    scenarios: str = ""
    mujoco_version: str = ""
    world_seed: int = 0
    control_dt: float = 0.05
    ego_length: float = 4.90
    ego_width: float = 2.10
    track: str = ""
    agent: str = ""
    extra: Mapping[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict:
        """A JSON-ready dict."""
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        d["route_id"] = str(self.route_id)
        d["extra"] = dict(self.extra)
        return d

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> EpisodeHeader:
        """Inverse of ``to_json``; unknown keys go to ``extra``."""
        names = {f.name for f in dataclasses.fields(cls)}
        kw = {k: v for k, v in d.items() if k in names}
        extra = dict(kw.pop("extra", {}) or {})
        extra.update({k: v for k, v in d.items() if k not in names})
        if "route_id" not in kw or "town" not in kw:
            raise ValueError(
                f"episode header: expected keys 'town' and 'route_id': got "
                f"{sorted(d)!r}; to fix, save the log with EpisodeLog.save"
            )
        kw["route_id"] = str(kw["route_id"])
        return cls(**kw, extra=extra)


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (``sim.fileio.atomic_write``)."""
    atomic_write(path, data)


def _control_row(control: Any) -> tuple[float, float, float]:
    if hasattr(control, "steer"):
        return (float(control.steer), float(control.throttle), float(control.brake))
    c = np.asarray(control, dtype=np.float64).reshape(-1)
    if c.shape != (3,):
        raise ValueError(
            f"control: expected a Control or (steer, throttle, brake): got shape "
            f"{c.shape}; to fix, pass the control as applied"
        )
    return (float(c[0]), float(c[1]), float(c[2]))


class EpisodeLog:
    """Columnar per-step record of one route, appended in place and then frozen.

    Example::

        n = len(road_map.traffic_lights)
        log = EpisodeLog(header, route, keypoints, n_lights=n)
        for each step:
            world.advance(...)
            log.append(t, pos, yaw, speed, vel, control, lights, contacts, wall)
        log.freeze()
        log.save("out/route_16.npz")

    Args:
        header: the episode's identity.
        route: the dense route driven (``scenarios.routes.planner.DenseRoute``).
        keypoints: ``(K, 3)`` sparse route keypoints [m] (CARLA's route_length uses
            their polyline).
        n_lights: number of traffic lights L in the town (columns of ``lights``).
        capacity: rows preallocated at first (grows by chunks of 1024).
    """

    def __init__(
        self,
        header: EpisodeHeader,
        route: DenseRoute,
        keypoints: np.ndarray,
        n_lights: int = 0,
        capacity: int = _CHUNK,
    ) -> None:
        self.header = header
        self.route = route
        self.keypoints = np.asarray(keypoints, dtype=np.float64).reshape(-1, 3)
        self.n_lights = int(n_lights)
        self._n = 0
        self._frozen = False
        cap = max(int(capacity), 1)
        self._cols: dict[str, np.ndarray] = {
            k: np.zeros((cap, w) if w else cap, dtype=np.float64)
            for k, w in _WIDTH.items()
        }
        self._cols["lights"] = np.zeros((cap, self.n_lights), dtype=np.int8)
        self._c_step: list[int] = []
        self._c_geom: list[int] = []
        self._c_class: list[int] = []
        self._c_actor: list[str] = []
        self._c_other: list[str] = []
        self._c_pos: list[tuple[float, float, float]] = []
        self._ev_step: list[int] = []
        self._ev_name: list[str] = []
        self._contacts_cache: dict[str, np.ndarray] | None = None

    # -- writing -------------------------------------------------------------------

    def _grow(self) -> None:
        for k, a in self._cols.items():
            extra = np.zeros((_CHUNK,) + a.shape[1:], dtype=a.dtype)
            self._cols[k] = np.concatenate([a, extra])

    def append(
        self,
        t: float,
        pos: Sequence[float],
        yaw: float,
        speed: float,
        vel: Sequence[float],
        control: Any,
        lights: Sequence[int] | np.ndarray | None = None,
        contacts: Sequence[Contact] | np.ndarray | None = None,
        wall: float = 0.0,
        *,
        actors: Sequence[str] | None = None,
        contact_pos: np.ndarray | None = None,
        others: Sequence[str] | None = None,
    ) -> int:
        """Append one control step; returns its row index.

        Args:
            t: simulation time [s].
            pos: ``(3,)`` ego position [m].
            yaw: ego heading [rad].
            speed: forward speed [m/s].
            vel: ``(3,)`` world velocity [m/s].
            control: ``sim.types.Control`` or ``(steer, throttle, brake)`` as applied.
            lights: ``(L,)`` light states (0 red, 1 yellow, 2 green).
            contacts: this step's ego contacts, either a list of ``Contact`` (or
                4-tuples geom, class, actor, pos) or ``CarHandle.contacts()``'s
                ``(K, 2)`` int array of (geom id, class).
            wall: wall-clock time the agent's ``run_step`` took [s].
            actors: with a ``(K, 2)`` array, the ``(K,)`` actor ids; default
                ``"static:<geom id>"``.
            contact_pos: with a ``(K, 2)`` array, ``(K, 3)`` contact positions [m];
                default the ego position.
            others: with a ``(K, 2)`` array, the ``(K,)`` snapshot ids of the other
                parties; default the actor ids.

        Raises:
            EpisodeFinishedError: the log is frozen.
        """
        if self._frozen:
            raise EpisodeFinishedError(
                f"EpisodeLog.append: expected an open log: got a frozen one with "
                f"{self._n} rows; to fix, append before freeze() or start a new log"
            )
        i = self._n
        if i == len(self._cols["t"]):
            self._grow()
        c = self._cols
        c["t"][i] = t
        c["pos"][i] = pos
        c["yaw"][i] = yaw
        c["speed"][i] = speed
        c["vel"][i] = vel
        c["control"][i] = _control_row(control)
        c["wall"][i] = wall
        if self.n_lights:
            c["lights"][i] = lights
        if contacts is not None and len(contacts):
            self._add_contacts(i, contacts, actors, contact_pos, pos, others)
        self._n = i + 1
        return i

    def _add_contacts(self, i, contacts, actors, contact_pos, pos, others) -> None:
        self._contacts_cache = None
        if isinstance(contacts, np.ndarray):
            arr = np.asarray(contacts, dtype=np.int64).reshape(-1, 2)
            k = len(arr)
            if actors is None:
                actors = [f"static:{int(g)}" for g in arr[:, 0]]
            if contact_pos is None:
                contact_pos = np.tile(np.asarray(pos, dtype=np.float64), (k, 1))
            cp = np.asarray(contact_pos, dtype=np.float64).reshape(k, 3)
            rows = zip(arr[:, 0], arr[:, 1], actors, cp, strict=True)
        else:
            rows = contacts
        if others is None:
            others = [None] * len(contacts)
        for (g, cls, actor, p), other in zip(rows, others, strict=True):
            self._c_step.append(i)
            self._c_geom.append(int(g))
            self._c_class.append(int(cls))
            self._c_actor.append(str(actor))
            self._c_other.append(str(actor if other is None else other))
            self._c_pos.append(tuple(float(v) for v in np.asarray(p).reshape(3)))

    def add_event(self, step: int, name: str) -> None:
        """Record a scenario event triggered at ``step``."""
        self._ev_step.append(int(step))
        self._ev_name.append(str(name))

    def freeze(self) -> EpisodeLog:
        """Trim the buffers, make every array read-only; idempotent. Returns self."""
        if self._frozen:
            return self
        for k, a in self._cols.items():
            a = a[: self._n].copy()
            a.flags.writeable = False
            self._cols[k] = a
        self._frozen = True
        return self

    @property
    def frozen(self) -> bool:
        """True once ``freeze()`` was called."""
        return self._frozen

    # -- reading -------------------------------------------------------------------

    def __len__(self) -> int:
        return self._n

    def _col(self, name: str) -> np.ndarray:
        a = self._cols[name][: self._n]
        if not self._frozen:
            a = a.view()
            a.flags.writeable = False
        return a

    @property
    def t(self) -> np.ndarray:
        """``(T,)`` simulation time [s]."""
        return self._col("t")

    @property
    def pos(self) -> np.ndarray:
        """``(T, 3)`` ego position [m]."""
        return self._col("pos")

    @property
    def yaw(self) -> np.ndarray:
        """``(T,)`` ego heading [rad]."""
        return self._col("yaw")

    @property
    def speed(self) -> np.ndarray:
        """``(T,)`` forward speed [m/s]."""
        return self._col("speed")

    @property
    def vel(self) -> np.ndarray:
        """``(T, 3)`` world-frame velocity [m/s]."""
        return self._col("vel")

    @property
    def control(self) -> np.ndarray:
        """``(T, 3)`` steer, throttle, brake as applied."""
        return self._col("control")

    @property
    def lights(self) -> np.ndarray:
        """``(T, L)`` int8 light states (0 red, 1 yellow, 2 green)."""
        return self._col("lights")

    @property
    def wall(self) -> np.ndarray:
        """``(T,)`` wall-clock seconds in the agent per step (not hashed)."""
        return self._col("wall")

    def _contacts(self) -> dict[str, np.ndarray]:
        if self._contacts_cache is None:
            n = len(self._c_step)
            self._contacts_cache = {
                "contact_step": np.asarray(self._c_step, dtype=np.int64),
                "contact_geom": np.asarray(self._c_geom, dtype=np.int64),
                "contact_class": np.asarray(self._c_class, dtype=np.int64),
                "contact_actor": np.asarray(self._c_actor, dtype=np.str_).reshape(n),
                "contact_other": np.asarray(self._c_other, dtype=np.str_).reshape(n),
                "contact_pos": np.asarray(self._c_pos, dtype=np.float64).reshape(n, 3),
            }
        return self._contacts_cache

    @property
    def contact_step(self) -> np.ndarray:
        """``(C,)`` int64 step of each contact."""
        return self._contacts()["contact_step"]

    @property
    def contact_geom(self) -> np.ndarray:
        """``(C,)`` int64 MuJoCo geom id of the other geom."""
        return self._contacts()["contact_geom"]

    @property
    def contact_class(self) -> np.ndarray:
        """``(C,)`` int64 semantic class of the other geom."""
        return self._contacts()["contact_class"]

    @property
    def contact_actor(self) -> np.ndarray:
        """``(C,)`` str stable actor id of the other object."""
        return self._contacts()["contact_actor"]

    @property
    def contact_other(self) -> np.ndarray:
        """``(C,)`` snapshot id of the other party of each contact (str)."""
        return self._contacts()["contact_other"]

    @property
    def contact_pos(self) -> np.ndarray:
        """``(C, 3)`` contact position [m]."""
        return self._contacts()["contact_pos"]

    def motion(self, i: int) -> tuple[float, np.ndarray, np.ndarray]:
        """``(t [s], pos (3,) [m], vel (3,) [m/s])`` of row ``i`` (0-based).

        ``pos`` and ``vel`` are views into the log (no copies; the online
        monitor's per-step read).
        """
        c = self._cols
        return float(c["t"][i]), c["pos"][i], c["vel"][i]

    def row(self, i: int) -> StepRow:
        """Row ``i`` (negative counts from the end) as a ``StepRow``."""
        n = self._n
        j = i + n if i < 0 else i
        if not 0 <= j < n:
            raise IndexError(
                f"EpisodeLog.row: expected an index in [-{n}, {n}): got {i}; to fix, "
                "append the step first"
            )
        c = self._cols
        return StepRow(
            j,
            float(c["t"][j]),
            c["pos"][j].copy(),
            float(c["yaw"][j]),
            float(c["speed"][j]),
            c["vel"][j].copy(),
        )

    @property
    def events(self) -> list[tuple[int, str]]:
        """Scenario events ``[(step, name), ...]``."""
        return list(zip(self._ev_step, self._ev_name, strict=True))

    @property
    def duration(self) -> float:
        """Simulated time of the episode [s]: last ``t`` (0 for an empty log)."""
        return float(self._cols["t"][self._n - 1]) if self._n else 0.0

    def state_hash(self) -> str:
        """Deterministic sha256 hex digest of the physical record.

        Over the float64 bytes (with names and shapes) of t, pos, yaw, speed, vel,
        control and lights, in that order; ``wall`` is excluded.
        """
        h = hashlib.sha256()
        for k in _HASHED:
            a = np.ascontiguousarray(self._col(k), dtype="<f8")
            h.update(k.encode())
            h.update(np.asarray(a.shape, dtype="<i8").tobytes())
            h.update(a.tobytes())
        return h.hexdigest()

    # -- files ---------------------------------------------------------------------

    def _header_json(self) -> dict:
        return {
            "format": RECORD_FORMAT,
            "header": self.header.to_json(),
            "n_steps": self._n,
            "n_lights": self.n_lights,
            "events": [[s, n] for s, n in self.events],
            "state_hash": self.state_hash(),
        }

    def save(self, path: str | os.PathLike) -> Path:
        """Write the log as one ``.npz`` with its JSON header inside, atomically.

        Returns:
            The path written.
        """
        path = Path(path)
        arrays = {k: self._col(k) for k in (*_HASHED, "wall")}
        arrays.update(self._contacts())
        r = self.route
        arrays.update(
            route_points=np.asarray(r.points, dtype=np.float64).reshape(-1, 3),
            route_yaw=np.asarray(r.yaw, dtype=np.float64),
            route_options=np.asarray(r.options, dtype=np.int64),
            route_lanes=np.asarray(r.lanes, dtype=np.int64),
            route_s_cum=np.asarray(r.s_cum, dtype=np.float64),
            keypoints=self.keypoints,
        )
        text = json.dumps(self._header_json(), sort_keys=True)
        arrays["header_json"] = np.frombuffer(text.encode("utf-8"), dtype=np.uint8)
        buf = io.BytesIO()
        np.savez_compressed(buf, **arrays)
        atomic_write_bytes(path, buf.getvalue())
        return path

    @staticmethod
    def read_header(path: str | os.PathLike) -> dict:
        """The JSON header of a saved log (without loading its columns)."""
        with np.load(path, allow_pickle=False) as z:
            return json.loads(z["header_json"].tobytes().decode("utf-8"))

    @classmethod
    def load(cls, path: str | os.PathLike) -> EpisodeLog:
        """Read a log written by ``save``; returns it frozen.

        Raises:
            ValueError: not an mjtown episode log, or another format version.
        """
        with np.load(path, allow_pickle=False) as z:
            if "header_json" not in z.files:
                raise ValueError(
                    f"episode log {str(path)!r}: expected an .npz written by "
                    f"EpisodeLog.save: got members {sorted(z.files)!r}; to fix, "
                    "re-record the route"
                )
            meta = json.loads(z["header_json"].tobytes().decode("utf-8"))
            if meta.get("format") != RECORD_FORMAT:
                raise ValueError(
                    f"episode log {str(path)!r}: expected format {RECORD_FORMAT}: "
                    f"got {meta.get('format')!r}; to fix, re-record the route"
                )
            a = {k: z[k] for k in z.files}
        route = DenseRoute(
            points=a["route_points"],
            yaw=a["route_yaw"],
            options=a["route_options"],
            lanes=a["route_lanes"],
            s_cum=a["route_s_cum"],
        )
        log = cls(
            EpisodeHeader.from_json(meta["header"]),
            route,
            a["keypoints"],
            n_lights=int(meta["n_lights"]),
            capacity=1,
        )
        n = int(meta["n_steps"])
        for k in (*_HASHED, "wall"):
            log._cols[k] = a[k]
        log._n = n
        log._c_step = a["contact_step"].tolist()
        log._c_geom = a["contact_geom"].tolist()
        log._c_class = a["contact_class"].tolist()
        log._c_actor = [str(x) for x in a["contact_actor"].tolist()]
        other = a["contact_other"] if "contact_other" in a else a["contact_actor"]
        log._c_other = [str(x) for x in other.tolist()]
        log._c_pos = [tuple(p) for p in a["contact_pos"].reshape(-1, 3).tolist()]
        for s, name in meta.get("events", []):
            log.add_event(s, name)
        return log.freeze()

    def __repr__(self) -> str:
        h = self.header
        return (
            f"EpisodeLog(town={h.town!r}, route_id={h.route_id!r}, steps={self._n}, "
            f"contacts={len(self._c_step)}, frozen={self._frozen})"
        )
