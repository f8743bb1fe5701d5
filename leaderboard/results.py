"""Results JSON, schema-compatible with CARLA leaderboard 1.0, plus mjtown's fields.

``Results`` holds ``_checkpoint`` {progress, records, global_record}, ``values`` /
``labels`` (12 each), ``entry_status``, ``eligible`` and ``sensors`` as CARLA writes
them (indent 4, sorted keys), and adds ``seed``, ``mujoco_version``,
``scoring_version``, ``track``, ``weather``, ``scenarios``, ``per_km`` (the
per-km rule; absent: ``scoring.PER_KM_DEFAULT``) at the top level and
``state_hash`` (and town, seed, weather, physics_diverged, ...) per record.
Typed records, explicit ``to_json`` / ``from_json``; written atomically after every
route; ``merge`` resumes (a finished route is never lost or repeated; re-running an
index overwrites its record). ``Results.load`` also reads CARLA-produced files.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from leaderboard.record import atomic_write_bytes
from leaderboard.scoring import (
    INFRACTION_KEYS,
    PER_KM_DEFAULT,
    RouteScore,
    aggregate,
    check_per_km,
)
from leaderboard.status import entry_status
from leaderboard.types import EntryStatus, RouteStatus

RESULTS_FORMAT = 1

LABELS = (
    "Avg. driving score",
    "Avg. route completion",
    "Avg. infraction penalty",
    "Collisions with pedestrians",
    "Collisions with vehicles",
    "Collisions with layout",
    "Red lights infractions",
    "Stop sign infractions",
    "Off-road infractions",
    "Route deviations",
    "Route timeouts",
    "Agent blocked",
)
_VALUE_KEYS = (
    "collisions_pedestrian",
    "collisions_vehicle",
    "collisions_layout",
    "red_light",
    "stop_infraction",
    "outside_route_lanes",
    "route_dev",
    "route_timeout",
    "vehicle_blocked",
)


def _status(cls, value: str, what: str):
    try:
        return cls(value)
    except ValueError as exc:
        raise ValueError(
            f"{what}: expected one of {[s.value for s in cls]}: got {value!r}; to fix, "
            "write the results with mjtown or CARLA leaderboard 1.0"
        ) from exc


def _nan(x: float | None) -> float | str:
    return "NaN" if x is None or (isinstance(x, float) and math.isnan(x)) else x


def _un_nan(x) -> float | None:
    if x is None or x == "NaN":
        return None
    x = float(x)
    return None if math.isnan(x) else x


@dataclass(frozen=True)
class RouteRecord:
    """One route's record (CARLA ``_checkpoint.records[i]``).

    Attributes:
        route_id: "RouteScenario_<id>".
        index: position in the run (file order x repetitions).
        status: the route's status.
        infractions: CARLA key -> message strings (all 9 keys present).
        score_route, score_penalty, score_composed: RC [%], IP, DS [%].
        duration_system: wall-clock time of the route [s].
        duration_game: simulated time [s].
        route_length: keypoint polyline length [m].
        rc_distance: route completion by distance [%] (for km driven; defaults to
            score_route in CARLA files).
        outside_percentage: off-route-lane share [%].
        town, seed, weather, scenarios: what ran.
        state_hash: ``EpisodeLog.state_hash()`` of the route ("" if none).
        physics_diverged: the route ended on a physics divergence.
        extra: other keys of the record, kept as read.
    """

    route_id: str
    index: int
    status: RouteStatus = RouteStatus.STARTED
    infractions: Mapping[str, list[str]] = field(default_factory=dict)
    score_route: float = 0.0
    score_penalty: float = 0.0
    score_composed: float = 0.0
    duration_system: float = 0.0
    duration_game: float = 0.0
    route_length: float = 0.0
    rc_distance: float | None = None
    outside_percentage: float = 0.0
    town: str = ""
    seed: int | None = None
    weather: str = ""
    scenarios: str = ""
    state_hash: str = ""
    physics_diverged: bool = False
    extra: Mapping[str, Any] = field(default_factory=dict)

    @classmethod
    def from_score(
        cls,
        route_id: str | int,
        index: int,
        status: RouteStatus,
        score: RouteScore,
        **kw,
    ) -> RouteRecord:
        """A record from a ``RouteScore`` (``kw``: durations, town, state_hash...)."""
        rid = str(route_id)
        if not rid.startswith("RouteScenario_"):
            rid = f"RouteScenario_{rid}"
        return cls(
            route_id=rid,
            index=int(index),
            status=RouteStatus(status),
            infractions={k: list(score.messages.get(k, [])) for k in INFRACTION_KEYS},
            score_route=score.rc,
            score_penalty=score.ip,
            score_composed=score.ds,
            route_length=score.route_length,
            rc_distance=score.rc_distance,
            outside_percentage=score.outside_percentage,
            **kw,
        )

    def to_score(self) -> RouteScore:
        """The record's scores as a ``RouteScore`` (for ``aggregate``)."""
        rc_d = self.score_route if self.rc_distance is None else self.rc_distance
        return RouteScore(
            rc=self.score_route,
            ip=self.score_penalty,
            ds=self.score_composed,
            rc_distance=rc_d,
            outside_percentage=self.outside_percentage,
            completed=self.status == RouteStatus.COMPLETED,
            route_length=self.route_length,
            counts={k: len(self.infractions.get(k, [])) for k in INFRACTION_KEYS},
            messages={k: list(self.infractions.get(k, [])) for k in INFRACTION_KEYS},
        )

    def to_json(self) -> dict:
        """CARLA's record dict plus mjtown's keys."""
        d = dict(self.extra)
        d.update(
            route_id=self.route_id,
            index=self.index,
            status=self.status.value,
            infractions={k: list(self.infractions.get(k, [])) for k in INFRACTION_KEYS},
            scores={
                "score_route": self.score_route,
                "score_penalty": self.score_penalty,
                "score_composed": self.score_composed,
            },
            meta={
                "duration_system": self.duration_system,
                "duration_game": self.duration_game,
                "route_length": self.route_length,
            },
            rc_distance=self.rc_distance,
            outside_percentage=self.outside_percentage,
            town=self.town,
            seed=self.seed,
            weather=self.weather,
            scenarios=self.scenarios,
            state_hash=self.state_hash,
            physics_diverged=self.physics_diverged,
        )
        return d

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> RouteRecord:
        """Inverse of ``to_json``; also reads CARLA's records (missing keys default)."""
        known = {
            "route_id",
            "index",
            "status",
            "infractions",
            "scores",
            "meta",
            "rc_distance",
            "outside_percentage",
            "town",
            "seed",
            "weather",
            "scenarios",
            "state_hash",
            "physics_diverged",
        }
        scores = d.get("scores") or {}
        meta = d.get("meta") or {}
        inf = d.get("infractions") or {}
        infractions = {k: [str(m) for m in inf.get(k, [])] for k in INFRACTION_KEYS}
        for k, v in inf.items():
            if k not in infractions:
                infractions[k] = [str(m) for m in v]
        rc_d = d.get("rc_distance")
        return cls(
            route_id=str(d["route_id"]),
            index=int(d["index"]),
            status=_status(RouteStatus, d.get("status", "Started"), "record status"),
            infractions=infractions,
            score_route=float(scores.get("score_route", 0.0)),
            score_penalty=float(scores.get("score_penalty", 0.0)),
            score_composed=float(scores.get("score_composed", 0.0)),
            duration_system=float(meta.get("duration_system", 0.0)),
            duration_game=float(meta.get("duration_game", 0.0)),
            route_length=float(meta.get("route_length", 0.0)),
            rc_distance=None if rc_d is None else float(rc_d),
            outside_percentage=float(d.get("outside_percentage", 0.0)),
            town=str(d.get("town", "")),
            seed=d.get("seed"),
            weather=str(d.get("weather", "")),
            scenarios=str(d.get("scenarios", "")),
            state_hash=str(d.get("state_hash", "")),
            physics_diverged=bool(d.get("physics_diverged", False)),
            extra={k: v for k, v in d.items() if k not in known},
        )


@dataclass(frozen=True)
class GlobalRecord:
    """The global record (CARLA ``_checkpoint.global_record``).

    Attributes:
        status: "Completed" if every route completed, else "Failed".
        infractions: CARLA key -> infractions per km.
        score_route, score_penalty, score_composed: means over the routes.
        std_route, std_penalty, std_composed: sample std (None -> "NaN").
        total_length: summed route lengths [m].
        duration_game, duration_system: summed durations [s].
        exceptions: ``(route_id, index, status)`` of every non-completed route.
        physics_diverged: number of routes that ended on a physics divergence.
    """

    status: str = "Completed"
    infractions: Mapping[str, float] = field(default_factory=dict)
    score_route: float = 0.0
    score_penalty: float = 0.0
    score_composed: float = 0.0
    std_route: float | None = None
    std_penalty: float | None = None
    std_composed: float | None = None
    total_length: float = 0.0
    duration_game: float = 0.0
    duration_system: float = 0.0
    exceptions: tuple[tuple[str, int, str], ...] = ()
    physics_diverged: int = 0

    @classmethod
    def from_records(
        cls,
        records: Sequence[RouteRecord],
        total_routes: int | None = None,
        per_km: str = PER_KM_DEFAULT,
    ) -> GlobalRecord:
        """Compute the global record (``scoring.aggregate`` on the records)."""
        g = aggregate([r.to_score() for r in records], total_routes, per_km)
        exc = tuple(
            (r.route_id, r.index, r.status.value)
            for r in records
            if r.status != RouteStatus.COMPLETED
        )
        return cls(
            status="Failed" if exc else "Completed",
            infractions=dict(g.per_km),
            score_route=g.rc,
            score_penalty=g.ip,
            score_composed=g.ds,
            std_route=g.rc_std,
            std_penalty=g.ip_std,
            std_composed=g.ds_std,
            total_length=g.total_length,
            duration_game=float(sum(r.duration_game for r in records)),
            duration_system=float(sum(r.duration_system for r in records)),
            exceptions=exc,
            physics_diverged=sum(r.physics_diverged for r in records),
        )

    def values(self) -> list[str]:
        """CARLA's 12 ``values`` strings ('%.3f')."""
        nums = [self.score_composed, self.score_route, self.score_penalty]
        nums += [self.infractions.get(k, 0.0) for k in _VALUE_KEYS]
        return [f"{float(v):.3f}" for v in nums]

    def to_json(self) -> dict:
        """CARLA's global record dict (plus ``physics_diverged``)."""
        return {
            "route_id": -1,
            "index": -1,
            "status": self.status,
            "infractions": {k: self.infractions.get(k, 0.0) for k in INFRACTION_KEYS},
            "scores": {
                "score_route": self.score_route,
                "score_penalty": self.score_penalty,
                "score_composed": self.score_composed,
            },
            "scores_std_dev": {
                "score_route": _nan(self.std_route),
                "score_penalty": _nan(self.std_penalty),
                "score_composed": _nan(self.std_composed),
            },
            "meta": {
                "total_length": self.total_length,
                "duration_game": self.duration_game,
                "duration_system": self.duration_system,
                "exceptions": [list(e) for e in self.exceptions],
            },
            "physics_diverged": self.physics_diverged,
        }

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> GlobalRecord:
        """Inverse of ``to_json``; reads CARLA's global records too."""
        sc = d.get("scores") or {}
        sd = d.get("scores_std_dev") or {}
        meta = d.get("meta") or {}
        inf = d.get("infractions") or {}
        return cls(
            status=str(d.get("status", "Completed")),
            infractions={
                k: float(v) if not isinstance(v, list) else float(len(v))
                for k, v in inf.items()
            },
            score_route=float(sc.get("score_route", 0.0)),
            score_penalty=float(sc.get("score_penalty", 0.0)),
            score_composed=float(sc.get("score_composed", 0.0)),
            std_route=_un_nan(sd.get("score_route")),
            std_penalty=_un_nan(sd.get("score_penalty")),
            std_composed=_un_nan(sd.get("score_composed")),
            total_length=float(meta.get("total_length", 0.0)),
            duration_game=float(meta.get("duration_game", 0.0)),
            duration_system=float(meta.get("duration_system", 0.0)),
            exceptions=tuple(
                (str(e[0]), int(e[1]), str(e[2])) for e in meta.get("exceptions", [])
            ),
            physics_diverged=int(d.get("physics_diverged", 0)),
        )


@dataclass(frozen=True)
class Results:
    """A results file.

    Attributes:
        records: route records, sorted by index.
        progress: ``(next route index, total routes)``.
        global_record: the global record (None until computed).
        entry_status: the entry's status (``eligible`` derives from it).
        sensors: CARLA sensor icon names ("carla_camera", ...).
        seed, mujoco_version, scoring_version, track, weather, scenarios: mjtown's.
        extra: other top-level keys, kept as read.
    """

    records: tuple[RouteRecord, ...] = ()
    progress: tuple[int, int] = (0, 0)
    global_record: GlobalRecord | None = None
    entry_status: EntryStatus = EntryStatus.STARTED
    sensors: tuple[str, ...] = ()
    seed: int | None = None
    mujoco_version: str = ""
    scoring_version: str = ""
    track: str = ""
    weather: str = ""
    scenarios: str = ""
    extra: Mapping[str, Any] = field(default_factory=dict)

    @property
    def eligible(self) -> bool:
        """Derived from ``entry_status``."""
        return self.entry_status.eligible

    @property
    def per_km_rule(self) -> str:
        """The per-km rule of the run (top-level "per_km"; CARLA files: default)."""
        return check_per_km(str(self.extra.get("per_km", PER_KM_DEFAULT)))

    @property
    def done_indices(self) -> frozenset[int]:
        """Indices of the routes with a record (skipped on resume)."""
        return frozenset(r.index for r in self.records)

    def to_json(self) -> dict:
        """CARLA's results dict plus mjtown's keys."""
        d = dict(self.extra)
        g = self.global_record
        d.update(
            _checkpoint={
                "progress": list(self.progress),
                "records": [r.to_json() for r in self.records],
                "global_record": g.to_json() if g is not None else {},
            },
            values=g.values() if g is not None else [],
            labels=list(LABELS) if g is not None else [],
            entry_status=self.entry_status.value,
            eligible=self.eligible,
            sensors=list(self.sensors),
            format=RESULTS_FORMAT,
            seed=self.seed,
            mujoco_version=self.mujoco_version,
            scoring_version=self.scoring_version,
            track=self.track,
            weather=self.weather,
            scenarios=self.scenarios,
        )
        return d

    def dumps(self) -> str:
        """JSON text as CARLA writes it (indent 4, sorted keys)."""
        return json.dumps(self.to_json(), indent=4, sort_keys=True) + "\n"

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> Results:
        """Inverse of ``to_json``; reads CARLA leaderboard 1.0 files."""
        if "_checkpoint" not in d:
            raise ValueError(
                f"results: expected a '_checkpoint' key: got {sorted(d)!r}; to fix, "
                "pass a leaderboard results (checkpoint) file"
            )
        ck = d["_checkpoint"] or {}
        recs = tuple(
            sorted(
                (RouteRecord.from_json(r) for r in ck.get("records", [])),
                key=lambda r: r.index,
            )
        )
        prog = list(ck.get("progress") or [])
        progress = (
            (int(prog[0]), int(prog[1])) if len(prog) >= 2 else (len(recs), len(recs))
        )
        g = ck.get("global_record") or None
        known = {
            "_checkpoint",
            "values",
            "labels",
            "entry_status",
            "eligible",
            "sensors",
            "format",
            "seed",
            "mujoco_version",
            "scoring_version",
            "track",
            "weather",
            "scenarios",
        }
        return cls(
            records=recs,
            progress=progress,
            global_record=GlobalRecord.from_json(g) if g else None,
            entry_status=_status(
                EntryStatus, d.get("entry_status", "Started"), "entry_status"
            ),
            sensors=tuple(d.get("sensors") or ()),
            seed=d.get("seed"),
            mujoco_version=str(d.get("mujoco_version", "")),
            scoring_version=str(d.get("scoring_version", "")),
            track=str(d.get("track", "")),
            weather=str(d.get("weather", "")),
            scenarios=str(d.get("scenarios", "")),
            extra={k: v for k, v in d.items() if k not in known},
        )

    def save(self, path: str | os.PathLike) -> Path:
        """Write atomically (tmp file, flush, fsync, ``os.replace``)."""
        path = Path(path)
        atomic_write_bytes(path, self.dumps().encode("utf-8"))
        return path

    @classmethod
    def load(cls, path: str | os.PathLike) -> Results:
        """Read a results file (mjtown's or CARLA's)."""
        with open(path, encoding="utf-8") as f:
            return cls.from_json(json.load(f))

    @classmethod
    def load_checked(cls, path: str | os.PathLike) -> Results:
        """``load`` with a one-line ``ValueError`` naming the file and the fix."""
        try:
            return cls.load(path)
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise ValueError(
                f"results file {str(path)!r}: expected a leaderboard results JSON: "
                f"{' '.join(str(exc).split())}; to fix, pass the --checkpoint file "
                "of a run"
            ) from exc

    def merge(self, new: Iterable[RouteRecord], total: int | None = None) -> Results:
        """Add route records (resume): a new record for an index replaces the old.

        Records of other indices are kept; progress becomes (first index without a
        record, total); the global record is recomputed over all records.
        """
        by_index = {r.index: r for r in self.records}
        for r in new:
            by_index[r.index] = r
        recs = tuple(by_index[i] for i in sorted(by_index))
        total = self.progress[1] if total is None else int(total)
        total = max(total, len(recs))
        nxt = 0
        while nxt in by_index:
            nxt += 1
        return replace(
            self,
            records=recs,
            progress=(nxt, total),
            global_record=(
                GlobalRecord.from_records(recs, total, self.per_km_rule)
                if recs
                else None
            ),
        )

    def finalize(self, crashed: bool = False, rejected: bool = False) -> Results:
        """Set the final entry status (CARLA's rules) and the global record.

        Crashed or Rejected if so; "Finished with missing data" if fewer records
        than routes; "Finished with agent errors" if any route's status contains "Agent"
        (eligible all the same); else "Finished".
        """
        total = self.progress[1]
        statuses = [r.status for r in self.records]
        st = entry_status(statuses, self.progress, crashed, rejected)
        recs, rule = self.records, self.per_km_rule
        g = GlobalRecord.from_records(recs, total, rule) if recs else None
        return replace(self, entry_status=st, global_record=g)
