"""The leaderboard's plain types: a run's configuration, its jobs, their results.

``RunConfig`` (what ``leaderboard run`` was asked to do), ``Job`` (one route run),
``RouteResult`` (what a route produced, picklable across processes), and the route
and entry statuses with CARLA leaderboard 1.0's strings. Every other leaderboard
module builds on these; this module imports none of the orchestration modules
(runner, backends, evaluation), so they can all import it.
"""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field

from leaderboard.scoring import check_per_km
from scenarios import weather as wx

PROTOCOLS = ("1W-N", "1W-A", "AW-N", "AW-A")
SCORINGS = ("paper", "lb1")

# Failure texts after "Failed - " (CARLA 1.0's, plus physics divergence).
AGENT_CRASHED = "Agent crashed"
AGENT_SETUP = "Agent couldn't be set up"
SENSORS_INVALID = "Agent's sensors were invalid"
SIM_CRASHED = "Simulation crashed"
DIVERGED = "Physics diverged"


@dataclass(frozen=True)
class RunConfig:
    """Everything ``leaderboard run`` was asked to do.

    Attributes:
        routes: suite name (``scenarios.routes.suites``) or a routes ``.xml`` path.
        scenarios: "none", "all", a scenario JSON path, an authored MJCF scenario
            ``.xml`` or a directory of them.
        weather: None (the route file's weather, else ClearNoon), a preset name, or
            "all" (cycle the 14 presets over the jobs).
        agent: agent spec (``leaderboard.agents.load_agent``).
        agent_config: path given to the agent's ``setup`` ("" for none).
        track: None (the agent's ``track``) or a track name that overrides it.
        repetitions: runs of every route per condition.
        seed: base seed.
        checkpoint: results JSON path.
        resume: continue the checkpoint instead of starting over.
        overwrite: a run without ``resume`` may replace an existing checkpoint.
        record: directory for per-route logs and videos (None: no recording).
        scoring: "paper" or "lb1".
        per_km: the infractions-per-km rule (``scoring.PER_KM_RULES``).
        protocol: None or one of ``PROTOCOLS``.
        step_budget: wall-clock budget of one ``run_step`` call [s].
        traffic: spawn the town's background traffic.
        n_vehicles, n_pedestrians: traffic counts (None: the town default).
        routes_subset: None or CARLA's "0,3-5" selection of route positions.
        workers: processes running routes.
        agent_process: run the agent in its own process (``leaderboard.
            agent_process``; privileged agents always run in the evaluator's).
        agent_memory: the agent process's memory limit [MiB] (``RLIMIT_DATA``;
            0 for none).
    """

    routes: str = "smoke"
    scenarios: str = "none"
    weather: str | None = None
    agent: str = "dummy"
    agent_config: str = ""
    track: str | None = None
    repetitions: int = 1
    seed: int = 0
    checkpoint: str = "results.json"
    resume: bool = False
    overwrite: bool = False
    record: str | None = None
    scoring: str = "paper"
    per_km: str = "lb1-0.9.10"
    protocol: str | None = None
    step_budget: float = 20.0
    traffic: bool = True
    n_vehicles: int | None = None
    n_pedestrians: int | None = None
    routes_subset: str | None = None
    workers: int = 1
    agent_process: bool = True
    agent_memory: float = 8192.0

    def __post_init__(self) -> None:
        if self.repetitions < 1:
            raise ValueError(
                f"--repetitions: expected >= 1: got {self.repetitions}; to fix, pass 1+"
            )
        if self.scoring not in SCORINGS:
            raise ValueError(
                f"--scoring: expected one of {list(SCORINGS)}: got {self.scoring!r}"
            )
        check_per_km(self.per_km)
        if self.protocol is not None and self.protocol not in PROTOCOLS:
            raise ValueError(
                f"--protocol: expected one of {list(PROTOCOLS)}: got {self.protocol!r}"
            )
        if not self.agent_memory >= 0:
            raise ValueError(
                f"--agent-memory: expected >= 0 MiB (0: no limit): got "
                f"{self.agent_memory!r}"
            )
        if not self.step_budget > 0:
            raise ValueError(
                f"--agent-budget: expected > 0 s: got {self.step_budget!r}"
            )
        if self.weather not in (None, "all"):
            wx.load(self.weather)  # raises WeatherError naming the presets

    @property
    def scenario_set(self) -> str:
        """The scenario set actually used (a protocol fixes it)."""
        if self.protocol is not None:
            return "all" if self.protocol.endswith("-A") else "none"
        return str(self.scenarios)


@dataclass(frozen=True)
class Job:
    """One route run.

    Attributes:
        index: position in the run (the results' record index).
        route_pos: position of the route in the suite.
        route_id: the route's id in its file.
        town: the route's town.
        repetition: repetition number.
        condition: condition number (protocol run).
        weather: preset name, or "" for the route file's own weather.
        seed: episode seed (traffic, sensors, events).
        base_seed: the condition's seed.
    """

    index: int
    route_pos: int
    route_id: int
    town: str
    repetition: int
    condition: int
    weather: str
    seed: int
    base_seed: int
    extra: dict = field(default_factory=dict, compare=False)


@dataclass
class RouteResult:
    """What one route produced (picklable; crosses process boundaries).

    Attributes:
        index: the job's index.
        record: the ``RouteRecord`` as JSON (``RouteRecord.to_json``).
        fatal: "" to go on, "Rejected" or "Crashed" to stop the run.
        state_hash: the EpisodeLog's hash ("" if no log).
        steps: control steps simulated.
        message: a one-line description of a failure ("" if none).
        extra: what the run's header takes from its routes (``sensors``: CARLA
            sensor icon names, ``track``).
    """

    index: int
    record: dict
    fatal: str = ""
    state_hash: str = ""
    steps: int = 0
    message: str = ""
    extra: dict = field(default_factory=dict)


class RouteStatus(str, enum.Enum):
    """A route's status, CARLA leaderboard 1.0's strings (plus physics divergence)."""

    STARTED = "Started"
    COMPLETED = "Completed"
    FAILED = "Failed"
    TIMED_OUT = "Failed - Agent timed out"
    DEVIATED = "Failed - Agent deviated from the route"
    BLOCKED = "Failed - Agent got blocked"
    AGENT_CRASHED = "Failed - Agent crashed"
    AGENT_SETUP = "Failed - Agent couldn't be set up"
    SENSORS_INVALID = "Failed - Agent's sensors were invalid"
    SIM_CRASHED = "Failed - Simulation crashed"
    PHYSICS_DIVERGED = "Failed - Physics diverged"
    REJECTED = "Rejected"
    CRASHED = "Crashed"

    @property
    def is_agent_error(self) -> bool:
        """CARLA's entry-status test: the status contains "Agent".

        True for a timeout, a deviation or a block as well as for a crash, a
        set-up failure or invalid sensors.
        """
        return "Agent" in self.value


class EntryStatus(str, enum.Enum):
    """The entry's status; eligibility derives from it (``ELIGIBLE``)."""

    STARTED = "Started"
    FINISHED = "Finished"
    FINISHED_MISSING_DATA = "Finished with missing data"
    FINISHED_AGENT_ERRORS = "Finished with agent errors"
    REJECTED = "Rejected"
    CRASHED = "Crashed"
    INVALID = "Invalid"

    @property
    def eligible(self) -> bool:
        """CARLA's ``ELIGIBLE_VALUES``."""
        return ELIGIBLE[self]


ELIGIBLE: Mapping[EntryStatus, bool] = {
    EntryStatus.STARTED: False,
    EntryStatus.FINISHED: True,
    EntryStatus.FINISHED_MISSING_DATA: False,
    EntryStatus.FINISHED_AGENT_ERRORS: True,
    EntryStatus.REJECTED: False,
    EntryStatus.CRASHED: False,
    EntryStatus.INVALID: False,
}
