"""What a leaderboard run executes: its configuration and its list of route jobs.

A run is the suite's routes x conditions x repetitions, in CARLA's order (route
major): ``index = (route * n_conditions + condition) * repetitions + repetition``.
A condition is a weather and a base seed (``--protocol`` makes several; otherwise
one). Every job's episode seed derives from (condition seed, route position,
repetition) only, so a route's result does not depend on which process runs it or
on what ran before it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from scenarios import suites
from scenarios import weather as wx
from scenarios.routes import read_routes

PROTOCOLS = ("1W-N", "1W-A", "AW-N", "AW-A")
SCORINGS = ("paper", "lb1")
ONE_WEATHER = "ClearNoon"
ONE_WEATHER_RUNS = 3  # 1W: three runs, seeds S, S+1, S+2


@dataclass(frozen=True)
class RunConfig:
    """Everything ``leaderboard run`` was asked to do.

    Attributes:
        routes: suite name (``scenarios.suites``) or a routes ``.xml`` path.
        scenarios: "none", "all" or a scenario-file path.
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
        from leaderboard.scoring import check_per_km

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


def load_suite(spec: str) -> suites.Suite:
    """A registered suite by name, or a CARLA-style routes XML file by path.

    Raises:
        ValueError: unknown name (listing the suites) or a malformed file.
    """
    path = Path(spec)
    if str(spec).endswith(".xml"):
        if not path.is_file():
            raise ValueError(
                f"--routes: expected a suite name or an existing routes .xml: got "
                f"{spec!r}; to fix, check the path (`leaderboard list` for names)"
            )
        routes = tuple(read_routes(path))
        return suites.Suite(
            path.stem, routes, (path.stem,) * len(routes), frozenset(), (path,)
        )
    return suites.load(spec)


def episode_seed(base_seed: int, route_pos: int, repetition: int) -> int:
    """The episode seed of a route run, from (base seed, route, repetition)."""
    ss = np.random.SeedSequence([int(base_seed) & 0xFFFFFFFF, route_pos, repetition])
    return int(ss.generate_state(1, dtype=np.uint32)[0])


def parse_subset(text: str | None, n: int) -> list[int]:
    """CARLA's ``--routes-subset`` ("0,3-5") to sorted positions in ``range(n)``.

    Raises:
        ValueError: malformed text or positions out of range.
    """
    if not text:
        return list(range(n))
    out: set[int] = set()
    for part in str(text).split(","):
        part = part.strip()
        try:
            if "-" in part:
                a, b = (int(v) for v in part.split("-", 1))
                out.update(range(a, b + 1))
            else:
                out.add(int(part))
        except ValueError as exc:
            raise ValueError(
                f"--routes-subset: expected e.g. '0,3-5': got {text!r}; to fix, use "
                "route positions and ranges"
            ) from exc
    bad = sorted(i for i in out if not 0 <= i < n)
    if bad:
        raise ValueError(
            f"--routes-subset: expected positions in [0, {n - 1}]: got {bad}"
        )
    return sorted(out)


def conditions(config: RunConfig) -> list[tuple[str | None, int]]:
    """The (weather, base seed) conditions of a run.

    ``1W-*``: ClearNoon with seeds S, S+1, S+2; ``AW-*``: the 14 presets with seed
    S; no protocol: one condition (``config.weather``, S).
    """
    s = int(config.seed)
    if config.protocol is None:
        return [(config.weather, s)]
    if config.protocol.startswith("1W"):
        return [(ONE_WEATHER, s + k) for k in range(ONE_WEATHER_RUNS)]
    return [(name, s) for name in wx.PRESET_NAMES]


def plan_jobs(config: RunConfig, suite: suites.Suite) -> list[Job]:
    """The run's jobs in index order (see the module docstring)."""
    conds = conditions(config)
    reps = config.repetitions
    jobs: list[Job] = []
    for pos in parse_subset(config.routes_subset, len(suite.routes)):
        route = suite.routes[pos]
        for c, (weather, base) in enumerate(conds):
            for r in range(reps):
                index = len(jobs)
                if weather == "all":
                    name = wx.PRESET_NAMES[index % len(wx.PRESET_NAMES)]
                elif weather is None:
                    name = "" if route.weather else ONE_WEATHER
                else:
                    name = wx.preset_name(wx.load(weather)) or str(weather)
                jobs.append(
                    Job(
                        index=index,
                        route_pos=pos,
                        route_id=int(route.id),
                        town=route.town,
                        repetition=r,
                        condition=c,
                        weather=name,
                        seed=episode_seed(base, pos, r),
                        base_seed=base,
                    )
                )
    return jobs
