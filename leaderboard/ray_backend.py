"""Route jobs on Ray actors (``--backend ray``), one route per actor at a time.

The same job list and the same per-route ``RouteRunner`` as ``--workers N`` with the
process backend (``leaderboard.parallel``), run by ``N`` Ray actors instead of
``N`` spawned processes (``RayActors`` is a ``leaderboard.backends.Backend``).
Each actor holds one ``RouteRunner`` for its whole life, so its cached ``World``
is reused between routes of the same town, exactly as in a worker process.
Results come back as they finish and go to ``on_result`` (which merges them into
the checkpoint by index: the same order and shape as the other backends). An
actor that dies (segfault, OOM kill, node loss: any
``ray.exceptions.RayActorError``) costs only the route it was running: that route
is recorded "Failed - Simulation crashed" through ``on_crash`` and a fresh actor
takes the slot while jobs remain.

Cluster: ``address=None`` starts a private local Ray instance sized for the run
(``num_cpus = workers``, no dashboard, a 200 MB object store, worker logs not
forwarded to the driver) and shuts it down afterwards; ``"auto"`` or
``"HOST:PORT"`` joins a running cluster (``ray start --head``), whose nodes must
have this package installed and see the same paths (routes, agent files,
``--record`` and checkpoint directories).

Ray is optional: this module imports it lazily, and only the standard library at
module level (actor processes import it before MuJoCo is loaded).
"""

from __future__ import annotations

import logging
import os
import re
from collections import deque
from collections.abc import Callable, Sequence

log = logging.getLogger(__name__)

OBJECT_STORE_BYTES = 200 * 1024 * 1024  # results are small dicts: keep the store tiny
PROGRESS_POLL_S = 1.0  # how often the driver drains progress reports [s]
_ADDRESS = re.compile(r"^(auto|(ray://)?[A-Za-z0-9_.\-\[\]:]+:\d{1,5})$")


def check_address(address: str | None) -> None:
    """Raise ``ValueError`` unless ``address`` is None, "auto" or "[ray://]HOST:PORT"."""
    if address is not None and not _ADDRESS.match(address):
        raise ValueError(
            f"--ray-address: expected 'auto' or HOST:PORT (e.g. 10.0.0.5:6379): got "
            f"{address!r}; to fix, pass the address `ray start --head` printed, or "
            "drop --ray-address to start a local Ray"
        )


class _RouteActor:
    """A Ray actor running routes with one long-lived ``RouteRunner``.

    Args:
        config: ``dataclasses.asdict(RunConfig)``.
        cwd: the driver's working directory (relative paths in the config resolve
            against it when it exists on this node).
        sink: optional progress sink actor handle (``_ProgressSink``).
    """

    def __init__(self, config: dict, cwd: str, sink=None) -> None:
        from worlds import gl

        gl.default_egl()  # MUJOCO_GL / PYOPENGL_PLATFORM, before mujoco is imported
        if os.path.isdir(cwd):
            os.chdir(cwd)
        from leaderboard.runner import RouteRunner
        from leaderboard.types import RunConfig

        self._cfg = RunConfig(**config)
        self._sink = sink
        progress = self._progress if sink is not None else None
        self._runner = RouteRunner(self._cfg, progress=progress)

    def _progress(self, job, frac: float, info: dict) -> None:
        self._sink.put.remote((job.index, float(frac), dict(info)))

    def ready(self) -> int:
        """The actor's process id (a cheap call that waits for ``__init__``)."""
        return os.getpid()

    def run(self, job: dict):
        """Run one job (``dataclasses.asdict(Job)``); returns its ``RouteResult``."""
        from leaderboard.types import Job

        return self._runner.run_job_safe(Job(**job))

    def close(self) -> None:
        """Release the cached world (renderers, GL contexts)."""
        self._runner.close()


class _ProgressSink:
    """Collects ``(index, fraction, info)`` reports from the actors."""

    def __init__(self) -> None:
        self._items: list[tuple] = []

    def put(self, item: tuple) -> None:
        self._items.append(item)

    def drain(self) -> list[tuple]:
        out, self._items = self._items, []
        return out


def _init_ray(ray, workers: int, address: str | None) -> bool:
    """Connect to (or start) Ray; True when this call started it (and must stop it)."""
    if ray.is_initialized():
        return False
    common = {
        "include_dashboard": False,
        "log_to_driver": False,
        "logging_level": logging.WARNING,
        "configure_logging": True,
    }
    if address is None:
        ray.init(
            num_cpus=workers,
            object_store_memory=OBJECT_STORE_BYTES,
            **common,
        )
    else:
        common.pop("include_dashboard")
        ray.init(address=address, **common)
    return True


class RayActors:
    """``workers`` Ray actors, each with its own ``RouteRunner``.

    A ``leaderboard.backends.Backend``.

    Args:
        config: the run's ``RunConfig`` (sent to every actor).
        workers: number of actors (>= 1), one CPU each.
        address: None (start a local Ray), "auto" or "HOST:PORT" (join a cluster).
    """

    def __init__(self, config, workers: int, address: str | None = None) -> None:
        check_address(address)
        self.config, self.workers, self.address = config, int(workers), address

    def run(self, jobs, on_result, on_progress=None, on_crash=None) -> None:
        """Run ``jobs`` (``leaderboard.backends.Backend.run``; see ``run_ray``)."""
        run_ray(
            self.config,
            jobs,
            self.workers,
            on_result,
            on_progress,
            on_crash,
            address=self.address,
        )


def run_ray(
    config,
    jobs: Sequence,
    workers: int,
    on_result: Callable[[object], bool],
    on_progress: Callable[[int, float, dict], None] | None = None,
    on_crash: Callable[[object, str], object] | None = None,
    address: str | None = None,
) -> None:
    """Run ``jobs`` on ``workers`` Ray actors.

    Args:
        config: the run's ``RunConfig`` (sent to every actor).
        jobs: the jobs to run, dispatched in order.
        workers: number of actors (>= 1), one CPU each.
        on_result: called with each ``RouteResult`` in the driver as routes finish;
            return False to stop dispatching (jobs already running finish and are
            reported).
        on_progress: ``(index, fraction, info)`` from the running routes (polled
            about once a second; None: no progress traffic at all).
        on_crash: ``(job, message) -> RouteResult`` for a job whose actor died; its
            result goes to ``on_result``.
        address: None (start a local Ray), "auto" or "HOST:PORT" (join a cluster).

    Raises:
        ValueError: a malformed ``address``.
        ImportError: ray is not installed.
    """
    import dataclasses

    import ray
    from ray.exceptions import RayActorError, RayError

    check_address(address)
    pending = deque(jobs)
    if not pending:
        return
    n = max(1, min(workers, len(pending)))
    started = _init_ray(ray, n, address)
    cfg = dataclasses.asdict(config)
    cwd = os.getcwd()
    actor_cls = ray.remote(num_cpus=1, max_restarts=0, max_task_retries=0)(_RouteActor)
    sink = None
    if on_progress is not None:
        sink = ray.remote(num_cpus=0)(_ProgressSink).remote()
    actors = [actor_cls.remote(cfg, cwd, sink) for _ in range(n)]
    running: dict = {}  # ObjectRef -> (slot, job)
    go_on = True

    def drain_progress() -> None:
        if sink is None:
            return
        try:
            for item in ray.get(sink.drain.remote()):
                on_progress(*item)
        except RayError:  # progress is best effort
            pass

    try:
        while True:
            for slot, actor in enumerate(actors):
                busy = any(s == slot for s, _ in running.values())
                if actor is not None and not busy and pending and go_on:
                    job = pending.popleft()
                    running[actor.run.remote(dataclasses.asdict(job))] = (slot, job)
            if not running:
                break
            timeout = PROGRESS_POLL_S if sink is not None else None
            done, _ = ray.wait(list(running), num_returns=1, timeout=timeout)
            drain_progress()
            for ref in done:
                slot, job = running.pop(ref)
                try:
                    result = ray.get(ref)
                except (RayActorError, RayError) as exc:
                    kind = type(exc).__name__
                    msg = f"ray actor died ({kind}) on route {job.index}"
                    log.error("%s: %s", msg, " ".join(str(exc).split())[:300])
                    ray.kill(actors[slot], no_restart=True)
                    actors[slot] = None
                    if on_crash is not None:
                        go_on = on_result(on_crash(job, msg)) and go_on
                    if pending and go_on:
                        actors[slot] = actor_cls.remote(cfg, cwd, sink)
                    continue
                go_on = on_result(result) and go_on
    finally:
        _close(ray, [a for a in actors if a is not None], sink, started)


def _close(ray, actors: list, sink, started: bool) -> None:
    """Close the actors (release their worlds), then kill them; stop a local Ray."""
    from ray.exceptions import GetTimeoutError, RayError

    try:
        refs = [a.close.remote() for a in actors]
        ray.get(refs, timeout=10)
    except (GetTimeoutError, RayError):
        pass
    for a in [*actors, *([sink] if sink is not None else [])]:
        try:
            ray.kill(a, no_restart=True)
        except (RayError, ValueError):
            pass
    if started:
        ray.shutdown()
