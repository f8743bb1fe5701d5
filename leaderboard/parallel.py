"""Route jobs in worker processes (``--workers N``), one route per worker at a time.

Workers are ``multiprocessing`` processes of the *spawn* context (no forked MuJoCo or
GL state), each with its own ``RouteRunner`` (and cached ``World``), fed one job at
a time over a pipe. A worker that dies (segfault, OOM kill) costs only the route it
was running: that route is recorded "Failed - Simulation crashed" and a fresh worker
takes its place. Every job's seed depends on the job alone (``leaderboard.jobs``),
so the records equal those of ``--workers 1``. ``Processes`` is a
``leaderboard.backends.Backend``.
"""

from __future__ import annotations

import dataclasses
import logging
import multiprocessing as mp
from collections import deque
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection, wait

from leaderboard.types import Job, RouteResult, RunConfig

log = logging.getLogger(__name__)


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
            res = runner.run_job_safe(job)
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


class Processes:
    """``workers`` spawned processes, each with its own ``RouteRunner``.

    Args:
        config: the run's configuration (sent to every worker).
        workers: number of processes (>= 1; no more than the jobs are started).
    """

    def __init__(self, config: RunConfig, workers: int) -> None:
        self.config, self.workers = config, int(workers)

    def run(
        self,
        jobs: Sequence[Job],
        on_result: Callable[[RouteResult], bool],
        on_progress: Callable[[int, float, dict], None] | None = None,
        on_crash: Callable[[Job, str], RouteResult] | None = None,
    ) -> None:
        """Run ``jobs`` (``leaderboard.backends.Backend.run``)."""
        _run(self.config, jobs, self.workers, on_result, on_progress, on_crash)


def _run(config, jobs, workers, on_result, on_progress, on_crash) -> None:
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
