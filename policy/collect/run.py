"""``collect(options)``: expert data collection through the leaderboard runner.

The run is a leaderboard run of ``CollectorAgent`` (``leaderboard.jobs.plan_jobs``
for the jobs and their seeds, ``leaderboard.runner.RouteRunner`` or
``leaderboard.backends.run_jobs`` for ``--workers``, background traffic on),
driven here so that it can stop at ``max_frames`` and show frames per second:

1. Jobs: the suite's routes (``routes_subset``) x ``repetitions``. ``weather="clear"``
   runs ClearNoon everywhere; ``"all"`` gives every route one of the 14 presets,
   drawn from its episode seed (``weather_for_seed``), so the choice survives
   resumes and subsets; that is the route's first weather, and every
   ``weather_every`` ticks (10, TF's autopilot's cadence) the collector switches
   to a new preset drawn from the same seed (``policy.collect.weather_switch``:
   the world is re-coloured in place, not rebuilt). Jobs are dispatched grouped
   by (town, weather) so the runner reuses its world.
2. Resume: a job whose route folder has ``done.json`` is skipped; a folder without
   one (half-written) is removed and the route runs again. Re-running the same
   command continues where it stopped.
3. ``max_frames``: counts every finished frame under ``out``; once reached, no
   more routes start and the running route stops at the cap. The collector ends
   it by raising ``FrameBudgetReached`` (an agent has no other way to end a route
   early), which the runner files as "Failed - Agent crashed"; ``collect`` turns
   that back into a normal end: the record's status becomes ``"Failed"`` (the
   route did not complete, no agent error; ``"Completed"`` if it had), its
   message ``"stopped at max_frames"``, and ``done.json`` says ``"end":
   "max_frames"`` with that status.
   With ``workers > 1`` routes already running finish their own count, so the
   total may overshoot by what they write.
4. After each route its ``done.json`` gets the leaderboard status, and the
   leaderboard record goes to ``<out>/collect_results.json``.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from leaderboard import scoring
from leaderboard.jobs import ONE_WEATHER, load_suite, plan_jobs
from leaderboard.results import Results, RouteRecord
from leaderboard.types import Job, RouteStatus, RunConfig
from policy.collect.collector import frames_done
from policy.collect.writer import read_done, write_done
from policy.data import layout
from scenarios import weather as wx
from sim.fileio import atomic_write

log = logging.getLogger(__name__)

AGENT = "policy.collect.collector:CollectorAgent"
WEATHER_MODES = ("clear", "all")


@dataclass(frozen=True)
class CollectOptions:
    """What ``policy collect`` was asked to do.

    Attributes:
        suite: suite name (``scenarios.routes.suites``) or a routes ``.xml`` path.
        out: output directory.
        weather: "clear" (ClearNoon), "all" (one of 14 presets per route) or one
            preset name (every route starts in it; e.g. the task-wise drives).
        workers: route processes.
        seed: base seed (episode seeds derive from it, ``leaderboard.jobs``).
        routes_subset: CARLA's "0,3-5" selection of route positions, or None.
        max_frames: stop once this many frames exist under ``out`` (None: all).
        route_frames: frames of one route at most (None: the whole route); with
            it set, routes run round-robin over the towns (the first route of
            every town, then the second, ...), so a ``max_frames`` budget spreads
            over every town of the suite instead of filling up on the first one.
        repetitions: runs of every route.
        traffic: spawn background traffic.
        lidar: record the LiDAR.
        steer_noise: the expert's execution noise std (TF 0.01).
        step_budget: wall-clock budget of one agent step [s].
        progress: show the progress bar (a TTY) or log lines.
        agent: the agent spec (a ``CollectorAgent`` or a subclass of it).
        scenarios: the leaderboard's scenario set ("none", "all" or a file): the
            adversarial events the expert meets.
        weather_every: ticks between in-route weather changes (None: 10 under
            ``weather="all"``, as the paper's 14-weather data, 0 under "clear").
    """

    suite: str
    out: str
    weather: str = "clear"
    workers: int = 1
    seed: int = 0
    routes_subset: str | None = None
    max_frames: int | None = None
    route_frames: int | None = None
    repetitions: int = 1
    traffic: bool = True
    lidar: bool = True
    steer_noise: float = 0.0
    step_budget: float = 60.0
    progress: bool = True
    agent: str = AGENT
    weather_every: int | None = None
    scenarios: str = "none"

    def __post_init__(self) -> None:
        if self.weather not in WEATHER_MODES and self.weather not in wx.PRESET_NAMES:
            raise ValueError(
                f"--weather: expected one of {list(WEATHER_MODES)} or a preset name: "
                f"got {self.weather!r}; to fix, pass clear, all or e.g. WetNoon"
            )
        if self.max_frames is not None and self.max_frames < 1:
            raise ValueError(f"--max-frames: expected >= 1: got {self.max_frames}")
        if self.route_frames is not None and self.route_frames < 1:
            raise ValueError(
                f"--route-frames: expected >= 1: got {self.route_frames}; to fix, "
                "pass a positive frame count or leave it out"
            )


@dataclass
class CollectSummary:
    """What ``collect`` did.

    Attributes:
        frames: frames written by this call.
        frames_total: finished frames under ``out`` now.
        routes_run: routes driven by this call; routes_skipped: already done.
        wall: seconds spent running routes.
        fatal: "" or the entry status that stopped the run.
        per_route: ``[(folder, frames, status), ...]`` of the routes run.
    """

    frames: int = 0
    frames_total: int = 0
    routes_run: int = 0
    routes_skipped: int = 0
    wall: float = 0.0
    fatal: str = ""
    per_route: list = field(default_factory=list)

    @property
    def fps(self) -> float:
        """Frames written per wall-clock second."""
        return self.frames / self.wall if self.wall > 0 else 0.0


def weather_for_seed(seed: int) -> str:
    """The preset of a route under ``--weather all``: drawn from its episode seed."""
    rng = np.random.default_rng(int(seed))
    return wx.PRESET_NAMES[int(rng.integers(len(wx.PRESET_NAMES)))]


MAX_FRAMES_END = "stopped at max_frames"


def capped_record(rec: RouteRecord) -> RouteRecord:
    """A route stopped by the frame cap as a normal end (module docstring, 3.)."""
    if rec.status != RouteStatus.AGENT_CRASHED:
        return rec
    done = rec.score_route >= 100.0
    extra = dict(rec.extra)
    extra["message"] = MAX_FRAMES_END
    return dataclasses.replace(
        rec,
        status=RouteStatus.COMPLETED if done else RouteStatus.FAILED,
        extra=extra,
    )


def run_config(opts: CollectOptions) -> RunConfig:
    """The leaderboard ``RunConfig`` of a collection (writes the agent config)."""
    out = Path(opts.out)
    out.mkdir(parents=True, exist_ok=True)
    agent_cfg = {
        "out": str(out.resolve()),
        "max_frames": opts.max_frames,
        "route_frames": opts.route_frames,
        "lidar": opts.lidar,
        "steer_noise": opts.steer_noise,
        "frame_every": layout.FRAME_EVERY,
        "weather_every": (
            opts.weather_every
            if opts.weather_every is not None
            else (10 if opts.weather == "all" else 0)
        ),
    }
    path = atomic_write(out / layout.CONFIG_FILE, json.dumps(agent_cfg, indent=1))
    return RunConfig(
        routes=opts.suite,
        agent=opts.agent,
        agent_config=str(path.resolve()),
        weather=ONE_WEATHER if opts.weather == "clear" else opts.weather,
        scenarios=opts.scenarios,
        seed=opts.seed,
        checkpoint=str(out / layout.RESULTS_FILE),
        routes_subset=opts.routes_subset,
        workers=opts.workers,
        repetitions=opts.repetitions,
        traffic=opts.traffic,
        step_budget=opts.step_budget,
    )


def plan(opts: CollectOptions, config: RunConfig, suite) -> list[tuple[Job, Path]]:
    """Every job of the run with its route folder (weather set per the mode)."""
    out = []
    for job in plan_jobs(config, suite):
        if opts.weather == "all":
            job = dataclasses.replace(job, weather=weather_for_seed(job.seed))
        origin = suite.origins[job.route_pos]
        folder = layout.route_folder(
            opts.out, origin, job.town, job.route_id, job.repetition
        )
        out.append((job, folder))
    return out


def _results(config: RunConfig, total: int) -> Results:
    path = Path(config.checkpoint)
    if path.exists():
        try:
            res = Results.load(path)
            if res.progress[1] == total:
                return res
        except (OSError, ValueError):
            pass
    return Results(
        progress=(0, total),
        seed=config.seed,
        mujoco_version=mujoco.__version__,
        scoring_version=scoring.scoring_tag(config.scoring),
        track="privileged",
        weather=config.weather or "",
        scenarios=config.scenario_set,
        extra={"collect": {"routes": config.routes, "agent": config.agent}},
    )


class _Ui:
    """A rich progress bar of frames (and frames per second), or log lines."""

    def __init__(self, target: int | None, done: int, enabled: bool) -> None:
        self.enabled = enabled and sys.stderr.isatty()
        self.t0 = time.perf_counter()
        self.base, self.frames, self.live = done, 0, {}
        self.target = target
        self._p = None
        if self.enabled:
            from leaderboard.evaluate import progress_bar

            self._p = progress_bar("{task.fields[count]} frames", "{task.fields[fps]}")
            self._task = self._p.add_task(
                "collect", total=target, completed=done, fps="", count=self._count(done)
            )
            self._p.start()

    def _count(self, done: int) -> str:
        return f"{done}" if self.target is None else f"{done}/{self.target}"

    def fps(self) -> float:
        now = self.frames + sum(self.live.values())
        return now / max(time.perf_counter() - self.t0, 1e-9)

    def running(self, index: int, info: dict) -> None:
        self.live[index] = int(float(info.get("t", 0.0)) / layout.FRAME_DT) + 1
        self._refresh(f"routes {', '.join(f'#{i}' for i in self.live)}")

    def _refresh(self, text: str) -> None:
        if self._p is not None:
            done = self.base + self.frames + sum(self.live.values())
            self._p.update(
                self._task,
                completed=done,
                description=text,
                fps=f"{self.fps():.2f} fps",
                count=self._count(done),
            )

    def finished(self, index: int, line: str, frames: int) -> None:
        self.live.pop(index, None)
        self.frames += frames
        if self._p is not None:
            self._p.console.print(line)
            self._refresh("collect")
        else:
            log.info("%s", line)

    def close(self) -> None:
        if self._p is not None:
            self._p.stop()


def _round_robin(jobs: list[Job]) -> list[Job]:
    """``jobs`` (sorted by town) reordered: every town's first, then second, ..."""
    rank: dict[str, int] = {}
    keyed = []
    for pos, job in enumerate(jobs):
        k = rank.get(job.town, 0)
        rank[job.town] = k + 1
        keyed.append((k, job.town, pos, job))
    return [job for *_, job in sorted(keyed, key=lambda t: t[:3])]


def collect(opts: CollectOptions) -> CollectSummary:
    """Run (or continue) a collection; see the module docstring.

    Raises:
        ValueError: unknown suite, bad options.
        AgentLoadError: the collector cannot be imported.
    """
    config = run_config(opts)
    suite = load_suite(config.routes)
    jobs = plan(opts, config, suite)
    summary = CollectSummary()
    todo: list[Job] = []
    folders: dict[int, Path] = {}
    for job, folder in jobs:
        if layout.is_done(folder):
            summary.routes_skipped += 1
            continue
        if folder.exists():
            shutil.rmtree(folder)  # half-written: redo
        todo.append(job)
        folders[job.index] = folder
    todo.sort(key=lambda j: (j.town, j.weather, j.index))
    if opts.route_frames is not None:
        todo = _round_robin(todo)
    total = frames_done(opts.out)
    cap = opts.max_frames
    summary.frames_total = total
    if cap is not None and total >= cap:
        return summary
    state = {"res": _results(config, len(jobs)), "total": total}
    ui = _Ui(cap, total, opts.progress)
    t0 = time.perf_counter()

    def on_result(result) -> bool:
        rec = RouteRecord.from_json(result.record)
        folder = folders.get(rec.index)
        info = read_done(folder) if folder is not None else None
        frames = 0
        if info is not None and info.get("end") == "max_frames":
            rec = capped_record(rec)
        if info is not None:
            frames = int(info.get("frames", 0))
            info.update(
                status=rec.status.value,
                steps=int(result.steps),
                route_completion=float(rec.score_route),
            )
            write_done(folder, info)
        state["total"] += frames
        state["res"] = state["res"].merge([rec], len(jobs))
        state["res"].save(config.checkpoint)
        summary.frames += frames
        summary.routes_run += 1
        summary.per_route.append((str(folder), frames, rec.status.value))
        name = folder.name if folder is not None else str(rec.index)
        ui.finished(
            rec.index,
            f"{name}: {frames} frames, {rec.status.value}, RC {rec.score_route:.1f} "
            f"({ui.fps():.2f} fps, {state['total']} frames in all)",
            frames,
        )
        if result.fatal:
            summary.fatal = result.fatal
            return False
        return cap is None or state["total"] < cap

    try:
        from leaderboard import backends

        backends.run_jobs(
            config, suite, todo, on_result, lambda i, f, info: ui.running(i, info)
        )
    finally:
        ui.close()
        summary.wall = time.perf_counter() - t0
    summary.frames_total = state["total"]
    return summary
