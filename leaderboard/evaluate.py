"""A whole leaderboard run: jobs, checkpoint, resume, workers, entry status.

``run(config)`` is ``leaderboard run``'s body (CARLA's ``LeaderboardEvaluator.run``):
it checks the whole run first (``leaderboard.preflight``: bad input is refused
before any route, and the checkpoint rules of ``leaderboard.resume`` apply), plans
the jobs, starts a fresh checkpoint (``progress = [0, total]``, with the ``inputs``
hashes) or, with ``resume``, continues it and skips every index that has a record
(a route that was interrupted has none and runs again; records of "Simulation
crashed" routes run again too), runs the rest in this process or in ``--workers``
processes, and writes the results atomically after every route. A Rejected or
Crashed entry stops the run.
"""

from __future__ import annotations

import logging
import sys
from dataclasses import dataclass, replace
from pathlib import Path

import mujoco

from leaderboard import agents as ag
from leaderboard import backends, scoring
from leaderboard.results import Results, RouteRecord
from leaderboard.types import EntryStatus, RouteStatus, RunConfig

log = logging.getLogger(__name__)

# The run's options as given, kept in the checkpoint for reading (``--resume``
# compares the ``inputs`` hashes of ``leaderboard.resume`` instead).
_RUN_KEYS = (
    "routes",
    "agent",
    "seed",
    "scenarios",
    "weather",
    "protocol",
    "repetitions",
    "track",
    "scoring",
    "per_km",
    "routes_subset",
)


@dataclass
class RunOutcome:
    """What ``run`` returns.

    Attributes:
        results: the final results (also on disk at ``config.checkpoint``).
        fatal: "" or the entry status that stopped the run ("Rejected", "Crashed").
        ran: indices run by this call.
    """

    results: Results
    fatal: str
    ran: list[int]


def _fresh(config: RunConfig, total: int, inputs: dict) -> Results:
    return Results(
        progress=(0, total),
        seed=config.seed,
        mujoco_version=mujoco.__version__,
        scoring_version=scoring.scoring_tag(config.scoring),
        track=config.track or "",
        weather=config.weather or ("protocol" if config.protocol else "route"),
        scenarios=config.scenario_set,
        extra={
            "run": {k: getattr(config, k) for k in _RUN_KEYS}
            | {"record": str(Path(config.record).resolve()) if config.record else None},
            "inputs": dict(inputs),
            "per_km": config.per_km,
        },
    )


def _continued(res: Results, total: int) -> Results:
    """The checkpoint to continue (``preflight`` compared it with this run).

    Its records are kept, less the "Simulation crashed" ones (they run again).
    """
    keep = [r for r in res.records if r.status != RouteStatus.SIM_CRASHED]
    return Results(
        records=(),
        progress=(0, total),
        seed=res.seed,
        mujoco_version=res.mujoco_version,
        scoring_version=res.scoring_version,
        track=res.track,
        weather=res.weather,
        scenarios=res.scenarios,
        sensors=res.sensors,
        extra=dict(res.extra),
    ).merge(keep, total)


def progress_bar(*fields: str):
    """A rich bar: description, bar, one text column per field format, elapsed time.

    Args:
        *fields: rich ``TextColumn`` formats, e.g. ``"{task.fields[ds]}"``.
    """
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        *(TextColumn(f) for f in fields),
        TimeElapsedColumn(),
        transient=False,
    )


class _Progress:
    """The rich progress bar (route, % complete, live DS), or log lines."""

    def __init__(self, total: int, done: int, enabled: bool) -> None:
        self.enabled = enabled and sys.stderr.isatty()
        self.total, self.done = total, done
        self.ds: list[float] = []
        self.frac: dict[int, float] = {}
        self._p = None
        if self.enabled:
            self._p = progress_bar("{task.percentage:>5.1f}%", "{task.fields[ds]}")
            self._task = self._p.add_task("routes", total=total, completed=done, ds="")
            self._p.start()

    def _ds_text(self) -> str:
        if not self.ds:
            return "DS -"
        return f"DS {sum(self.ds) / len(self.ds):6.2f} ({len(self.ds)} routes)"

    def running(self, index: int, frac: float, info: dict) -> None:
        self.frac[index] = frac
        self._refresh()

    def _refresh(self) -> None:
        if self._p is not None:
            running = ", ".join(f"#{i} {100 * f:3.0f}%" for i, f in self.frac.items())
            self._p.update(
                self._task,
                completed=self.done + sum(self.frac.values()),
                description=f"route {running or '-'}",
                ds=self._ds_text(),
            )

    def finished(self, rec: RouteRecord) -> None:
        self.frac.pop(rec.index, None)
        self.done += 1
        self.ds.append(rec.score_composed)
        line = (
            f"route {rec.index} {rec.route_id}: {rec.status.value}; DS "
            f"{rec.score_composed:.2f} RC {rec.score_route:.2f} IP "
            f"{rec.score_penalty:.3f}"
        )
        if self._p is not None:
            self._p.console.print(line)
            self._refresh()
        else:
            log.info("%s (%d/%d)", line, self.done, self.total)

    def close(self) -> None:
        if self._p is not None:
            self._p.stop()


def check_agent(config: RunConfig) -> type:
    """Import the agent class up front (``AgentLoadError`` names the fix)."""
    return ag.load_agent(config.agent)


def run(
    config: RunConfig,
    show_progress: bool = True,
    backend: str = "process",
    ray_address: str | None = None,
) -> RunOutcome:
    """Run (or resume) a leaderboard evaluation; see the module docstring.

    Args:
        config: the run.
        show_progress: a progress bar on a terminal (log lines otherwise).
        backend: "process" (``--workers`` > 1: spawned processes; 1: this
            process) or "ray" (``--workers`` Ray actors, even for 1).
        ray_address: None (a local Ray) or "auto" / "HOST:PORT" (``ray`` only).

    Raises:
        PreflightError: bad input, before any route (``leaderboard.preflight``):
            bad options or files, an agent that cannot run, a checkpoint of
            another run, an existing results file without ``overwrite``.
        ValueError: unknown suite, a malformed routes file.
        AgentLoadError: the agent cannot be imported.
    """
    from leaderboard import preflight

    plan = preflight.check(config)
    suite, jobs = plan.suite, plan.jobs
    log.debug("preflight: %d jobs checked in %.2f s", len(jobs), plan.seconds)
    total = len(jobs)
    path = Path(config.checkpoint)
    if plan.checkpoint is not None:
        res = _continued(plan.checkpoint, total)
    else:
        res = _fresh(config, total, plan.inputs)
        names = sorted({j.weather or "route" for j in jobs})
        res = replace(res, weather=names[0] if len(names) == 1 else "mixed")
    res.save(path)
    done = res.done_indices
    todo = [j for j in jobs if j.index not in done]
    state = {"res": res, "fatal": ""}
    ui = _Progress(total, len(done), show_progress)
    ran: list[int] = []

    def on_result(result) -> bool:
        rec = RouteRecord.from_json(result.record)
        r = state["res"].merge([rec], total)
        if not r.sensors and result.extra.get("sensors"):
            r = replace(r, sensors=tuple(result.extra["sensors"]))
        if not r.track and result.extra.get("track"):
            r = replace(r, track=str(result.extra["track"]))
        state["res"] = r
        r.save(path)  # atomic: a kill leaves the previous checkpoint
        ran.append(rec.index)
        ui.finished(rec)
        if result.fatal:
            state["fatal"] = result.fatal
            return False
        return True

    try:
        backends.run_jobs(
            config,
            suite,
            todo,
            on_result,
            ui.running if (ui.enabled or backend != "ray") else None,
            backend=backend,
            ray_address=ray_address,
        )
    finally:
        ui.close()
    res = state["res"].finalize(
        crashed=state["fatal"] == EntryStatus.CRASHED.value,
        rejected=state["fatal"] == EntryStatus.REJECTED.value,
    )
    res.save(path)
    return RunOutcome(res, state["fatal"], ran)
