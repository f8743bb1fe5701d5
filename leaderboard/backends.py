"""Where a run's route jobs execute: in this process, worker processes, or Ray.

Every backend has one method, ``run(jobs, on_result, on_progress, on_crash)``
(``Backend``): it runs the jobs in dispatch order, calls ``on_result`` with each
``RouteResult`` as it finishes (``False`` stops dispatching; jobs already running
finish and are reported), forwards ``(index, fraction, info)`` progress reports,
and turns a job whose worker or actor died into ``on_crash(job, message)``.

* ``InProcess``: one ``RouteRunner`` in this process, the jobs in order.
* ``leaderboard.parallel.Processes``: ``--workers N`` spawned processes.
* ``leaderboard.ray_backend.RayActors``: ``--backend ray``, N Ray actors (ray is
  an optional extra: asking for it without ray installed is a clear error).

Every job's seed depends on the job alone (``leaderboard.jobs``), so every backend
gives the same records.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Protocol

from leaderboard import outcome
from leaderboard.runner import RouteRunner
from leaderboard.types import SIM_CRASHED, Job, RouteResult, RunConfig
from worlds.errors import MjtownError

BACKENDS = ("process", "ray")

OnResult = Callable[[RouteResult], bool]
OnProgress = Callable[[int, float, dict], None]
OnCrash = Callable[[Job, str], RouteResult]


class BackendError(MjtownError, RuntimeError):
    """A parallel backend that cannot be used here."""


class Backend(Protocol):
    """Runs route jobs (see the module docstring)."""

    def run(
        self,
        jobs: Sequence[Job],
        on_result: OnResult,
        on_progress: OnProgress | None,
        on_crash: OnCrash,
    ) -> None:
        """Run ``jobs``; report each result, progress and crash as described."""


def check_backend(name: str) -> None:
    """Raise ``BackendError`` unless ``name`` is usable (ray only when installed)."""
    if name not in BACKENDS:
        raise BackendError(f"--backend: expected one of {list(BACKENDS)}: got {name!r}")
    if name == "ray":
        try:
            import ray  # noqa: F401
        except ImportError as exc:
            raise BackendError(
                "--backend ray: expected the 'ray' package: it is not installed; to "
                "fix, `pip install -e '.[ray]'` or use the default --backend process"
            ) from exc


class InProcess:
    """The jobs in this process, in order, with one ``RouteRunner``.

    Args:
        config: the run's configuration.
        suite: the loaded suite the jobs index into.
    """

    def __init__(self, config: RunConfig, suite) -> None:
        self.config, self.suite = config, suite

    def run(self, jobs, on_result, on_progress, on_crash) -> None:
        """See ``Backend.run`` (nothing can die apart from this process)."""

        def progress(job, frac, info):
            if on_progress is not None:
                on_progress(job.index, frac, info)

        runner = RouteRunner(self.config, self.suite, progress=progress)
        try:
            for job in jobs:
                if not on_result(runner.run_job(job)):
                    break
        finally:
            runner.close()


def backend_for(
    config: RunConfig,
    suite,
    n_jobs: int,
    name: str = "process",
    ray_address: str | None = None,
) -> Backend:
    """The backend of a run: Ray actors, worker processes, or this process.

    ``config.workers > 1`` (and more than one job) uses worker processes; one worker
    runs the jobs here.

    Args:
        config: the run's configuration.
        suite: the loaded suite the jobs index into.
        n_jobs: how many jobs will run.
        name: "process" or "ray".
        ray_address: the cluster to join (ray only; None starts a local one).
    """
    if name == "ray":
        from leaderboard.ray_backend import RayActors

        return RayActors(config, config.workers, address=ray_address)
    if config.workers > 1 and n_jobs > 1:
        from leaderboard.parallel import Processes

        return Processes(config, config.workers)
    return InProcess(config, suite)


def run_jobs(
    config: RunConfig,
    suite,
    jobs: Sequence[Job],
    on_result: OnResult,
    on_progress: OnProgress | None = None,
    backend: str = "process",
    ray_address: str | None = None,
) -> None:
    """Run ``jobs`` on the chosen backend (``backend_for``).

    A job whose worker or actor dies is recorded "Failed - Simulation crashed".

    Args:
        config: the run's configuration.
        suite: the loaded suite the jobs index into.
        jobs: the jobs, in dispatch order.
        on_result: called with each ``RouteResult``; return False to stop.
        on_progress: ``(index, fraction, info)`` from the running routes.
        backend: "process" or "ray".
        ray_address: the cluster to join (ray only; None starts a local one).
    """
    if not jobs:
        return

    def on_crash(job: Job, message: str) -> RouteResult:
        route = suite.routes[job.route_pos]
        return outcome.failed(job, route, config, SIM_CRASHED, message, "")

    runner = backend_for(config, suite, len(jobs), backend, ray_address)
    runner.run(jobs, on_result, on_progress, on_crash)
