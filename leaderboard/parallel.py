"""Route jobs in worker processes (``--workers N``), one route per worker at a time.

Workers are ``multiprocessing`` processes of the *spawn* context (no forked MuJoCo or
GL state), each with its own ``RouteRunner`` (and cached ``World``), fed one job at
a time over a pipe. A worker that dies (segfault, OOM kill) costs only the route it
was running: that route is recorded "Failed - Simulation crashed" and a fresh worker
takes its place. Every job's seed depends on the job alone (``leaderboard.jobs``),
so the records equal those of ``--workers 1``.

``--backend ray`` runs the same jobs on Ray actors (``leaderboard.ray_backend``);
ray is an optional extra (``pip install -e '.[ray]'``): asking for it without ray
installed is a clear error.
"""

from __future__ import annotations

import dataclasses
import logging
import multiprocessing as mp
import traceback
from collections import deque
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection, wait

from leaderboard.jobs import Job, RunConfig
from worlds.errors import MjtownError

log = logging.getLogger(__name__)

BACKENDS = ("process", "ray")


class BackendError(MjtownError, RuntimeError):
    """A parallel backend that cannot be used here."""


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


def _worker(conn: Connection, config: dict) -> None:
    """Worker entry point: run the jobs sent over ``conn`` until told to stop."""
    from worlds import gl

    gl.default_egl()  # MUJOCO_GL / PYOPENGL_PLATFORM, before mujoco is imported
    from leaderboard.runner import RouteRunner

    cfg = RunConfig(**config)

    def progress(job, frac, info):
        conn.send(("progress", job.index, frac, info))

    runner = RouteRunner(cfg, progress=progress)
    try:
        while True:
            msg = conn.recv()
            if msg is None:
                break
            job = Job(**msg)
            try:
                res = runner.run_job(job)
            except BaseException as exc:  # a bug in the runner: report, keep going
                from leaderboard import outcome

                route = runner.suite.routes[job.route_pos]
                res = outcome.failed(
                    job,
                    route,
                    cfg,
                    "Simulation crashed",
                    f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}",
                    "Crashed",
                )
            conn.send(("result", res))
    finally:
        runner.close()
        conn.close()


class _Slot:
    def __init__(self, ctx, config: dict) -> None:
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker, args=(child, config), daemon=True)
        self.proc.start()
        child.close()
        self.job: Job | None = None

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except (OSError, BrokenPipeError):
            pass
        self.proc.join(timeout=10)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join()
        self.conn.close()


def run_parallel(
    config: RunConfig,
    jobs: Sequence[Job],
    workers: int,
    on_result: Callable[[object], bool],
    on_progress: Callable[[int, float, dict], None] | None = None,
    on_crash: Callable[[Job, str], object] | None = None,
) -> None:
    """Run ``jobs`` over ``workers`` processes.

    Args:
        config: the run's configuration (sent to every worker).
        jobs: the jobs to run, dispatched in order.
        workers: number of processes (>= 1).
        on_result: called with each ``RouteResult`` in the parent; return False to
            stop dispatching (a Rejected or Crashed entry); jobs already running
            finish and are reported.
        on_progress: ``(index, fraction, info)`` from the running routes.
        on_crash: ``(job, message) -> RouteResult`` for a job whose worker died;
            its result goes to ``on_result``.
    """
    ctx = mp.get_context("spawn")
    cfg = dataclasses.asdict(config)
    pending = deque(jobs)
    slots = [_Slot(ctx, cfg) for _ in range(max(1, min(workers, len(pending))))]
    go_on = True
    try:
        while True:
            for s in slots:
                if s.job is None and pending and go_on:
                    s.job = pending.popleft()
                    s.conn.send(dataclasses.asdict(s.job))
            busy = [s for s in slots if s.job is not None]
            if not busy:
                break
            ready = wait([s.conn for s in busy] + [s.proc.sentinel for s in busy])
            for s in list(busy):
                if s.conn in ready:
                    try:
                        while s.conn.poll():
                            msg = s.conn.recv()
                            if msg[0] == "progress":
                                if on_progress is not None:
                                    on_progress(*msg[1:])
                            else:
                                s.job = None
                                go_on = on_result(msg[1]) and go_on
                                break
                    except (EOFError, OSError):
                        pass  # died mid-message: the sentinel handles it below
                if s.job is not None and not s.proc.is_alive():
                    code = s.proc.exitcode
                    job, s.job = s.job, None
                    msg = f"worker process died (exit code {code}) on route {job.index}"
                    log.error("%s", msg)
                    if on_crash is not None:
                        go_on = on_result(on_crash(job, msg)) and go_on
                    s.conn.close()
                    i = slots.index(s)
                    if pending and go_on:
                        slots[i] = _Slot(ctx, cfg)
                    else:
                        del slots[i]
    finally:
        for s in slots:
            if s.proc.is_alive():
                s.stop()


def run_jobs(
    config: RunConfig,
    suite,
    jobs: Sequence[Job],
    on_result: Callable[[object], bool],
    on_progress: Callable[[int, float, dict], None] | None = None,
    backend: str = "process",
    ray_address: str | None = None,
) -> None:
    """Run ``jobs`` on the chosen backend: Ray actors, worker processes, or in-process.

    ``config.workers > 1`` (and more than one job) uses worker processes; one worker
    runs the jobs here, in order, with one ``RouteRunner``. A job whose worker or
    actor dies is recorded "Failed - Simulation crashed".

    Args:
        config: the run's configuration.
        suite: the loaded suite the jobs index into.
        jobs: the jobs, in dispatch order.
        on_result: called with each ``RouteResult``; return False to stop.
        on_progress: ``(index, fraction, info)`` from the running routes.
        backend: "process" or "ray".
        ray_address: the cluster to join (ray only; None starts a local one).
    """
    from leaderboard import outcome

    def on_crash(job: Job, message: str):
        route = suite.routes[job.route_pos]
        return outcome.failed(job, route, config, "Simulation crashed", message, "")

    if backend == "ray" and jobs:
        from leaderboard import ray_backend

        ray_backend.run_ray(
            config,
            jobs,
            config.workers,
            on_result,
            on_progress,
            on_crash,
            address=ray_address,
        )
    elif config.workers > 1 and len(jobs) > 1:
        run_parallel(config, jobs, config.workers, on_result, on_progress, on_crash)
    else:
        from leaderboard.runner import RouteRunner

        def progress(job, frac, info):
            if on_progress is not None:
                on_progress(job.index, frac, info)

        runner = RouteRunner(config, suite, progress=progress)
        try:
            for job in jobs:
                if not on_result(runner.run_job(job)):
                    break
        finally:
            runner.close()
