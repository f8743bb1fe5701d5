"""What a leaderboard run executes: the list of route jobs of a ``RunConfig``.

A run is the suite's routes x conditions x repetitions, in CARLA's order (route
major): ``index = (route * n_conditions + condition) * repetitions + repetition``.
A condition is a weather and a base seed (``--protocol`` makes several; otherwise
one). Every job's episode seed derives from (condition seed, route position,
repetition) only, so a route's result does not depend on which process runs it or
on what ran before it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from leaderboard.types import Job, RunConfig
from scenarios import weather as wx
from scenarios.routes import suites
from scenarios.routes.route_file import read_routes

ONE_WEATHER = "ClearNoon"
ONE_WEATHER_RUNS = 3  # 1W: three runs, seeds S, S+1, S+2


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
