"""Lockstep batching: several routes in one process, the network on a batch.

A learned agent's network costs more per sample at batch 1 than in a batch (x13 at
the cpu preset: 82 ms at batch 1, 43 ms a sample at batch 8, 2 cores). ``Lockstep``
runs several *lanes* in one process, each a thread that runs ordinary leaderboard
code (``leaderboard.evaluate.run`` of one run, or ``RouteRunner.run_job`` of
route jobs, with the agent in process), and one at a time: a lane holds the baton
until its agent asks for the network (``LearnedAgent.run_step`` calls
``current_lane().infer``), then the next lane runs; once every lane waits for the
network (or has finished), the waiting inputs are stacked into one batch per
checkpoint, the network runs once on it, and the lanes go on in lane order.

So exactly one thread runs at any time, in an order fixed by the lanes and the
simulation alone (never by wall time): the simulation of each route is the same
as in an ordinary run. What can differ is the network's arithmetic: a batched
convolution sums in another order than a batch of one (oneDNN's blocking), so
outputs differ by float32 rounding (measured below 1e-5 on x13's outputs) and a
route's controls may differ by as much at a step. ``Lockstep(exact=True)`` runs
the network on each sample alone instead (bit for bit the unbatched agent).

The agent's wall time per ``run_step`` includes the other lanes' simulation, so a
lane's ``step_budget`` is the configured one times the number of lanes
(``lane_budget``); the leaderboard's results do not depend on it.

Example::

    ls = Lockstep(lanes=4)
    outs = ls.run([lambda c=c: evaluate.run(c, show_progress=False) for c in cfgs])
"""

from __future__ import annotations

import threading
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

_LOCAL = threading.local()


def current_lane() -> Lane | None:
    """The lane this thread runs (None outside a ``Lockstep`` run)."""
    return getattr(_LOCAL, "lane", None)


def lane_budget(step_budget: float, lanes: int) -> float:
    """A lane's ``run_step`` budget [s]: the configured one times the lanes."""
    return float(step_budget) * max(1, int(lanes))


@dataclass
class _Request:
    key: str
    batch: dict
    out: dict | None = None


@dataclass
class Lane:
    """One lane: a thread that runs its tasks one after the other.

    Attributes:
        index: lane position (the order lanes run in).
        results: what each of its tasks returned (or the exception it raised).
    """

    index: int
    sched: Lockstep
    results: list = field(default_factory=list)
    request: _Request | None = None
    state: str = "ready"  # ready | waiting | done
    go: threading.Event = field(default_factory=threading.Event)

    def infer(self, model, batch: dict, key: str | None = None) -> dict:
        """The network's outputs for one sample, computed in the lanes' batch.

        Args:
            model: the agent's model (its ``name`` and ``checkpoint`` key group
                the batch; the scheduler runs the first lane's model object).
            batch: the model's inputs, each tensor with batch dimension 1.
            key: what groups samples into one batch (default: ``id(model)``'s
                checkpoint path when known).

        Returns:
            The model's output dict, tensors with batch dimension 1.
        """
        k = key or getattr(model, "_lockstep_key", None) or str(id(model))
        self.sched._models.setdefault(k, model)
        self.request = _Request(k, batch)
        self.state = "waiting"
        self._yield()
        req, self.request = self.request, None
        if isinstance(req.out, BaseException):
            raise req.out
        return req.out

    def _yield(self) -> None:
        self.go.clear()
        self.sched._baton_back.set()
        self.go.wait()

    def _main(self) -> None:
        _LOCAL.lane = self
        self.go.wait()
        try:
            while True:
                task = self.sched._next_task()
                if task is None:
                    break
                try:
                    self.results.append((task[0], task[1]()))
                except BaseException as exc:  # noqa: BLE001 - reported to run()
                    self.results.append((task[0], exc))
                    traceback.print_exc()
        finally:
            self.state = "done"
            self.sched._baton_back.set()


class Lockstep:
    """Runs tasks in ``lanes`` threads in lockstep (module docstring).

    Args:
        lanes: threads (the batch size while every lane drives).
        exact: run the network per sample (bit for bit the unbatched outputs)
            instead of on the stacked batch.
    """

    def __init__(self, lanes: int = 4, exact: bool = False) -> None:
        if int(lanes) < 1:
            raise ValueError(
                f"Lockstep: expected lanes >= 1: got {lanes}; to fix, pass 1 or more"
            )
        self.n_lanes = int(lanes)
        self.exact = bool(exact)
        self._models: dict[str, Any] = {}
        self._tasks: list[tuple[int, Callable[[], Any]]] = []
        self._baton_back = threading.Event()
        self.batches: list[int] = []  # batch size of every network call

    def _next_task(self):
        return self._tasks.pop(0) if self._tasks else None

    def run(self, tasks: Sequence[Callable[[], Any]]) -> list[Any]:
        """Run every task (in lanes, lockstep) and return their results in order.

        A task that raised has its exception in its place.
        """
        import torch

        self._tasks = list(enumerate(tasks))
        lanes = [Lane(i, self) for i in range(min(self.n_lanes, len(tasks)))]
        threads = [
            threading.Thread(target=ln._main, daemon=True, name=f"lane{i}")
            for i, ln in enumerate(lanes)
        ]
        for t in threads:
            t.start()
        while True:
            for ln in lanes:  # every ready lane runs until it waits or ends
                if ln.state == "ready":
                    self._baton_back.clear()
                    ln.go.set()
                    self._baton_back.wait()
            waiting = [ln for ln in lanes if ln.state == "waiting"]
            if not waiting:
                break
            with torch.inference_mode():
                self._infer(waiting)
            for ln in waiting:
                ln.state = "ready"
        for t in threads:
            t.join()
        out: dict[int, Any] = {}
        for ln in lanes:
            out.update(dict(ln.results))
        return [out[i] for i in range(len(tasks))]

    def _infer(self, waiting: list[Lane]) -> None:
        import torch

        groups: dict[str, list[Lane]] = {}
        for ln in waiting:
            groups.setdefault(ln.request.key, []).append(ln)
        for key, group in groups.items():
            model = self._models[key]
            try:
                if self.exact or len(group) == 1:
                    outs = [model(ln.request.batch) for ln in group]
                    self.batches.extend([1] * len(group))
                else:
                    batch = stack([ln.request.batch for ln in group])
                    full = model(batch)
                    self.batches.append(len(group))
                    outs = [
                        {k: v[i : i + 1] for k, v in full.items()
                         if isinstance(v, torch.Tensor)}
                        for i in range(len(group))
                    ]  # fmt: skip
            except Exception as exc:  # noqa: BLE001 - every lane's agent fails
                outs = [exc] * len(group)
            for ln, o in zip(group, outs, strict=True):
                ln.request.out = o


def stack(items: Sequence[dict]) -> dict:
    """Concatenate per-sample batches (tensors with batch dimension 1) on dim 0."""
    import torch

    first = items[0]
    return {
        k: torch.cat([it[k] for it in items], dim=0)
        if isinstance(first[k], torch.Tensor) else first[k]
        for k in first
    }  # fmt: skip


def in_lane(config):
    """``config`` as a lane runs it: in this process, one worker, the lane budget.

    Args:
        config: a ``leaderboard.types.RunConfig``.
    """
    lane = current_lane()
    n = lane.sched.n_lanes if lane is not None else 1
    return replace(
        config,
        workers=1,
        agent_process=False,
        step_budget=lane_budget(config.step_budget, n),
    )


def evaluate_runs(configs: Sequence, lanes: int = 4, exact: bool = False) -> list:
    """``leaderboard.evaluate.run`` of every config, in ``lanes`` lockstep lanes.

    Each run writes its results file (``config.checkpoint``) as ``leaderboard run``
    would; the agents run in this process (``in_lane``).

    Returns:
        Each run's ``RunOutcome`` (or the exception it raised), in order.
    """
    from leaderboard import evaluate

    def task(cfg):
        return lambda: evaluate.run(in_lane(cfg), show_progress=False)

    return Lockstep(lanes, exact).run([task(c) for c in configs])


def _child(configs: list, lanes: int, exact: bool, threads: int | None) -> list[dict]:
    import torch

    if threads is not None:
        torch.set_num_threads(threads)
    out = []
    for r in evaluate_runs(configs, lanes, exact):
        if isinstance(r, BaseException):
            out.append({"error": f"{type(r).__name__}: {r}"})
        else:
            out.append({"fatal": r.fatal, "ran": list(r.ran)})
    return out


def evaluate_runs_in_processes(
    configs: Sequence, processes: int = 1, lanes: int = 4, exact: bool = False
) -> list[dict]:
    """``evaluate_runs`` split over ``processes`` spawned processes (one per core).

    Run ``k`` goes to process ``k % processes``; each process runs its share in
    ``lanes`` lockstep lanes with one torch thread.

    Returns:
        Per run (in order): {"fatal": ..., "ran": [...]} or {"error": message}.
    """
    import multiprocessing as mp

    configs = list(configs)
    p = max(1, min(int(processes), len(configs)))
    shares = [configs[i::p] for i in range(p)]
    if p == 1:
        parts = [_child(shares[0], lanes, exact, None)]
    else:
        with mp.get_context("spawn").Pool(p) as pool:
            parts = pool.starmap(_child, [(sh, lanes, exact, 1) for sh in shares])
    out: list[dict] = [{}] * len(configs)
    for i, part in enumerate(parts):
        for j, r in enumerate(part):
            out[i + j * p] = r
    return out
