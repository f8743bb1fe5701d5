"""Everything ``leaderboard run`` was asked to do, checked before its first route.

``check(config)`` loads the suite, plans the jobs, lints every routes file of the
suite (``scenarios.authoring.lint``: what ``python -m scenarios check`` reports),
plans every selected route, reads every scenario file the run uses, checks the
agent against its track and its configuration, and applies the checkpoint rules
(``leaderboard.resume``). Input that would fail every route, or that no route can
run on, is refused here with one ``PreflightError`` line (exit 2): the file and
line where known, the field and the fix; no route runs and no results file is
written or changed. What fails later is the simulator's or the agent's doing.

Refused:

* options that contradict: ``--weather`` or ``--scenarios`` with ``--protocol``
  (the protocol fixes both);
* ``MUJOCO_GL=egl`` without an EGL library;
* the agent: not importable, a declared track that ``--track`` does not give it
  (e.g. the privileged expert on ``rgbd``), NaN/Infinity in a JSON
  ``--agent-config``, or a configuration its ``check_config(config_path)`` class
  hook refuses (a learned agent without ``--agent-config``);
* routes: an empty file, or any problem of the linter (non-finite numbers,
  ``<weather>`` out of range, off-road waypoints, unplannable legs, routes shorter
  than ``scenarios.authoring.lint.MIN_ROUTE_LENGTH``), or a route the planner
  cannot plan whole;
* authored MJCF scenarios (``--scenarios FILE.xml`` or a directory of them): any
  problem of ``python -m scenarios check``, a town that none of the run's routes is
  in, or a placement that does not resolve in the routes' town;
* scenario files: any problem (invalid JSON, NaN/Infinity, unknown towns or types,
  non-numeric transforms; for a user's file also triggers off the lanes);
* the checkpoint: see ``leaderboard.resume``.

Route planning reuses the cached per-town planners the runner uses, so in a
one-process run the extra cost is planning the routes once (town05_long: see
``Plan.seconds``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from leaderboard import agents as ag
from leaderboard import resume
from leaderboard.jobs import load_suite, plan_jobs
from leaderboard.results import Results
from leaderboard.scenario_sets import ScenarioSet, ScenarioSetError
from leaderboard.types import Job, RunConfig
from scenarios import scenario_file
from scenarios.authoring import lint
from scenarios.routes import suites
from scenarios.routes.planner import RoutePlanningError, plan_route, planner_for
from worlds.errors import MjtownError

_TRACK_RANK = {ag.Track.SENSORS: 0, ag.Track.RGBD: 1, ag.Track.PRIVILEGED: 2}


class PreflightError(MjtownError, ValueError):
    """Input refused before the first route: one line naming file, field and fix."""


@dataclass(frozen=True)
class Plan:
    """A checked run.

    Attributes:
        suite: the loaded suite.
        jobs: every job of the run, in index order.
        inputs: the checkpoint's ``inputs`` block (``resume.inputs_block``).
        checkpoint: the checkpoint to continue (``--resume``), else None.
        scenario_files: the scenario files the run reads.
        seconds: wall time the checks took [s].
    """

    suite: suites.Suite
    jobs: list[Job]
    inputs: dict[str, Any]
    checkpoint: Results | None = None
    scenario_files: tuple[Path, ...] = ()
    seconds: float = 0.0


def check(config: RunConfig) -> Plan:
    """Check a run before its first route; see the module docstring.

    Raises:
        PreflightError: (and the ``ValueError`` subclasses of the loaders: a
            malformed routes file, an unknown suite, an agent that cannot be
            imported) one line each.
    """
    t0 = time.perf_counter()
    check_options(config)
    check_gl()
    suite = load_suite(config.routes)
    check_agent(config)
    jobs = plan_jobs(config, suite)
    if not jobs:
        where = ", ".join(str(p) for p in suite.files)
        raise PreflightError(
            f"{where}:1: <routes>: has no <route>: expected at least one route to "
            'run; to fix, add <route id="0" town="..."> with its <waypoint>s'
        )
    positions = sorted({j.route_pos for j in jobs})
    check_routes(suite, positions)
    scen = scenario_paths(config, suite, positions)
    check_scenarios(config, scen)
    check_authored(config, [suite.routes[i].town for i in positions])
    inputs = resume.inputs_block(config, suite.files, scen)
    try:
        ckpt = resume.check_checkpoint(config, inputs, len(jobs))
    except resume.ResumeError as exc:
        raise PreflightError(str(exc)) from None
    return Plan(suite, jobs, inputs, ckpt, tuple(scen), time.perf_counter() - t0)


def check_options(config: RunConfig) -> None:
    """Options that contradict each other."""
    if config.protocol is None:
        return
    if config.weather is not None:
        raise PreflightError(
            f"--weather: expected no --weather with --protocol {config.protocol} (the "
            f"protocol sets the weathers): got {config.weather!r}; to fix, drop "
            "--weather or --protocol"
        )
    if config.scenarios != "none":
        raise PreflightError(
            f"--scenarios: expected no --scenarios with --protocol {config.protocol} "
            f"(-N runs none, -A all): got {config.scenarios!r}; to fix, drop "
            "--scenarios or --protocol"
        )


def check_gl() -> None:
    """Refuse ``MUJOCO_GL=egl`` on a machine without an EGL library."""
    from worlds import gl

    problem = gl.egl_problem()
    if problem:
        raise PreflightError(problem)


def _track_name(track) -> str:
    t = getattr(track, "value", track)
    return str(t).lower() if t is not None else ag.Track.SENSORS


def check_agent(config: RunConfig) -> type:
    """Import the agent class; refuse a track it cannot use or a config it refuses.

    An agent class may define ``check_config(config_path)`` (a classmethod or
    staticmethod) that raises on a configuration every route would fail on; it
    must be cheap and must not load models.

    Returns:
        The agent class.
    """
    cls = ag.load_agent(config.agent)
    declared = _track_name(getattr(cls, "track", ag.Track.SENSORS))
    if config.track and declared in _TRACK_RANK:
        if _TRACK_RANK[config.track] < _TRACK_RANK[declared]:
            raise PreflightError(
                f"--track {config.track}: expected a track agent {config.agent!r} can "
                f"run on: it declares track {declared!r} (its inputs need it); to "
                f"fix, drop --track (the agent's own) or pass --track {declared}"
            )
    check_config_json(config.agent_config)
    hook = getattr(cls, "check_config", None)
    if callable(hook):
        try:
            hook(config.agent_config)
        except Exception as exc:  # the agent's own words, on one line
            text = " ".join(str(exc).split()) or type(exc).__name__
            raise PreflightError(
                f"--agent {config.agent} --agent-config {config.agent_config!r}: {text}"
            ) from None
    return cls


def check_config_json(path: str) -> None:
    """Refuse NaN or Infinity in a JSON ``--agent-config`` (the rest is the agent's)."""
    import json
    import math

    if not path or not str(path).endswith(".json"):
        return
    try:
        text = Path(path).read_text(encoding="utf-8")
        doc = json.loads(text)
    except (OSError, UnicodeDecodeError, ValueError):
        return  # the agent's own set-up reports what it cannot read
    found = list(scenario_file.non_finite_values(doc, ()))
    if found:
        from scenarios.json_lines import LineScanner, field_name

        where, v = found[0]
        line = LineScanner(text).at(where)
        word = "NaN" if math.isnan(v) else ("Infinity" if v > 0 else "-Infinity")
        raise PreflightError(
            f"{path}:{line}: {field_name(where)}: expected a finite number: got "
            f"{word}; to fix, write a finite number in the --agent-config file"
        )


def _first(problems, what: str) -> PreflightError:
    p = problems[0]
    more = (
        f" ({len(problems) - 1} more: `python -m scenarios check {p.file}`)"
        if len(problems) > 1
        else ""
    )
    return PreflightError(f"{what}{p}{more}")


def check_routes(suite: suites.Suite, positions: list[int]) -> None:
    """Lint the suite's routes files, then plan every selected route whole."""
    by_stem = {p.stem: p for p in suite.files}
    lines: dict[str, dict[int, int]] = {}
    for stem in sorted({suite.origins[i] for i in positions}):
        path = by_stem.get(stem)
        if path is None:
            continue
        data = Path(path).read_bytes()
        problems = lint.check_routes_bytes(data, str(path), legs=False)
        if problems:
            raise _first(problems, "")
        lines[stem] = lint.route_lines(data)
    for i in positions:
        route, stem = suite.routes[i], suite.origins[i]
        where = f"{by_stem.get(stem, stem)}:{lines.get(stem, {}).get(route.id, 0)}"
        try:
            dense = plan_route(route)
        except RoutePlanningError as exc:
            if stem in by_stem:  # the linter names the leg and its line
                data = Path(by_stem[stem]).read_bytes()
                problems = lint.check_routes_bytes(data, str(by_stem[stem]))
                if problems:
                    raise _first(problems, "") from None
            raise PreflightError(
                f"{where}: <route>: {' '.join(str(exc).split())}"
            ) from None
        if len(dense.points) < 2 or dense.length < lint.MIN_ROUTE_LENGTH:
            raise PreflightError(
                f"{where}: <route>: route {route.id} is {dense.length:.1f} m long "
                f"once planned: expected at least {lint.MIN_ROUTE_LENGTH:g} m; to "
                "fix, give a goal waypoint farther along the road than the start"
            )


def scenario_paths(
    config: RunConfig, suite: suites.Suite, positions: list[int]
) -> list[Path]:
    """The scenario files the run reads.

    None, each town's generated file, the JSON FILE, or the authored MJCF scenario
    files (one ``.xml`` or a directory's).
    """
    spec = config.scenario_set
    if spec == "none":
        return []
    if spec != "all":
        sset = _scenario_set(spec)
        return list(sset.authored) if sset.authored else [Path(spec)]
    towns = sorted({suite.routes[i].town for i in positions})
    return [p for p in map(scenario_file.all_file, towns) if p.is_file()]


def _scenario_set(spec: str) -> ScenarioSet:
    try:
        return ScenarioSet.parse(spec)
    except ScenarioSetError as exc:
        raise PreflightError(str(exc)) from None


def check_authored(config: RunConfig, towns: list[str]) -> None:
    """Authored scenarios: each loads, fits a town of the run and is placeable."""
    sset = _scenario_set(config.scenario_set)
    if not sset.authored:
        return
    try:
        sset.check(towns, lambda town: planner_for(town).road_map)
    except ScenarioSetError as exc:
        raise PreflightError(str(exc)) from None


def check_scenarios(config: RunConfig, paths: list[Path]) -> None:
    """Read every scenario file; a user's file is also checked against the lanes.

    Authored MJCF scenarios are checked by ``check_authored`` instead.
    """
    own = config.scenario_set not in ("none", "all")
    if own and _scenario_set(config.scenario_set).authored:
        return
    for path in paths:
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise PreflightError(
                f"--scenarios {path}: expected a readable UTF-8 file: {exc}; to fix, "
                "check the path"
            ) from None
        name = str(path) if own else path.name
        _, problems = scenario_file.parse(text, name, lanes=own)
        if problems:
            raise _first(problems, "")
