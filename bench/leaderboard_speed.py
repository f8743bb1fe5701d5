"""Leaderboard speed: wall-clock time and real-time factor of whole evaluations.

1. the expert on ``town05_long`` (no scenarios, ClearNoon, default traffic), one
   worker: target >= 50x real time per worker (the ~12 km evaluation in minutes);
   a privileged agent, so it always runs in the evaluator's process;
2. a dummy agent that requests the rgbd camera suite (front RGB, depth and
   segmentation, 400x300, 20 Hz) and stands still, on one route until the
   blocked-agent criterion stops it (180 s simulated): target >= 1x real time;
   run with the agent in its own process (the default: readings by shared memory)
   and with ``--agent-in-process``, alternating ``--repeats`` times; target: the
   agent process keeps >= 90 % of the in-process rate;
3. the agent-process round trip alone: one ``run_step`` of that dummy with fresh
   rgbd readings (1.3 MB a step through shared memory) against the same call in
   process, no simulation (``--steps`` calls).

The real-time factor is simulated seconds (``duration_game``) over wall seconds:
"overall" over the wall time of the whole command (start-up and world builds
included), "in the loops" over ``duration_system`` summed over the routes of the
results file (each route's planning, reset, loop and judging). The command runs
pinned to one core (``--cpu``, ``taskset``-like); on a shared machine wall time
includes waiting for that core, so the CPU time the command used (user + system)
and its real-time factor are printed too, with the load average before and after.

    python bench/leaderboard_speed.py [--routes town05_long] [--subset 0-9] [--cpu 0]
        [--repeats 1] [--steps 2000] [--no-expert] [--no-rgbd] [--workers 1,2]
        [--learned x13 [--learned-ckpt CKPT] [--model-every 1] [--lanes 4]]

``--learned x13`` also runs that learned agent on the whole machine and prints
"x13 (cpu preset) closed loop: N x real time": one process per core, each
running ``--lanes`` routes in lockstep so that the network runs on a batch
(``policy.agents.lockstep``; ``--lanes 1``: the plain leaderboard run with one
worker per core).

``--workers 1,2`` runs the expert once per count (N workers pinned to N cores from
``--cpu``) and prints the wall-clock speed-up over the first count; on a loaded
machine compare the CPU seconds per simulated second instead (printed per run), and
the speed-up they bound. Linux's scheduler autogroup shares the CPU per session, so
on a busy machine N workers of one command get about the CPU time of one: the
wall-clock speed-up is only meaningful on idle cores.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LB = [sys.executable, "-m", "leaderboard"]

RGBD = [
    {"type": f"sensor.camera.{t}", "id": i, "x": 1.3, "y": 0.0, "z": 2.3,
     "roll": 0.0, "pitch": 0.0, "yaw": 0.0, "width": 400, "height": 300, "fov": 100}
    for t, i in (("rgb", "rgb"), ("depth", "depth"),
                 ("semantic_segmentation", "seg"))
]  # fmt: skip


def _cores(cpu: int, workers: int) -> set[int]:
    """``workers`` cores from ``cpu`` on (wrapping), among those allowed here."""
    avail = sorted(os.sched_getaffinity(0))
    k = avail.index(cpu) if cpu in avail else 0
    return {avail[(k + i) % len(avail)] for i in range(min(workers, len(avail)))}


def run(args: list[str], out: Path, cpu: int, workers: int = 1) -> tuple:
    """Run the CLI on core ``cpu`` (``workers`` > 1: on that many cores from it).

    The CPU time is the children's (the CLI and its worker processes).

    Returns:
        ``(wall s, CPU s, summed game s, summed system s, results)``.
    """
    env = dict(os.environ, MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    env.setdefault("LP_NUM_THREADS", "1")
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(
        [*LB, "run", *args, "--workers", str(workers), "--checkpoint", str(out),
         "-q"],
        check=True, cwd=ROOT, env=env,
        preexec_fn=lambda: os.sched_setaffinity(0, _cores(cpu, workers)),
    )  # fmt: skip
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu_s = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    res = json.loads(out.read_text())
    recs = res["_checkpoint"]["records"]
    game = sum(r["meta"]["duration_game"] for r in recs)
    system = sum(r["meta"]["duration_system"] for r in recs)
    return wall, cpu_s, game, system, res


def _load() -> str:
    return "load average " + " ".join(f"{x:.2f}" for x in os.getloadavg())


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--routes", default="town05_long")
    p.add_argument("--subset", default=None, help="route positions, e.g. 0,3-5")
    p.add_argument("--cpu", type=int, default=0, help="core to pin the runs to")
    p.add_argument("--no-rgbd", action="store_true", help="skip the camera run")
    p.add_argument("--no-expert", action="store_true", help="skip the expert run")
    p.add_argument("--repeats", type=int, default=1, help="camera runs per mode")
    p.add_argument("--steps", type=int, default=2000, help="round trips to time")
    p.add_argument("--workers", default="1",
                   help="expert run with each of these worker counts, e.g. 1,2 "
                   "(prints the speed-up over the first)")  # fmt: skip
    p.add_argument("--learned", default=None, help="a learned agent too, e.g. x13")
    p.add_argument("--learned-ckpt", default=None,
                   help="its checkpoint (default: untrained cpu preset)")  # fmt: skip
    p.add_argument("--model-every", type=int, default=1, help="learned agent cadence")
    p.add_argument("--lanes", type=int, default=4,
                   help="learned agent: lockstep lanes per process (1: the "
                   "unbatched leaderboard run)")  # fmt: skip
    args = p.parse_args()
    print(f"{os.cpu_count()} cores, runs pinned to core {args.cpu}; {_load()}")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        extra = ["--routes-subset", args.subset] if args.subset else []
        if not args.no_expert:
            expert(args, tmp, extra)
        if not args.no_rgbd:
            rgbd(args, tmp)
        if args.learned:
            learned(args, tmp, extra)
        round_trip(args, tmp)


def learned(args, tmp: Path, extra: list[str]) -> None:
    """A learned agent (``--learned``) on the whole machine: one worker per core.

    Without ``--learned-ckpt`` the model is the cpu preset with seed-0 weights
    (untrained: it drives badly, but its per-tick cost is a trained one's).
    """
    import torch

    sys.path.insert(0, str(ROOT))
    from policy.models import build_model
    from policy.train.checkpoint import save_checkpoint

    name = args.learned
    ckpt = args.learned_ckpt
    if ckpt is None:
        torch.manual_seed(0)
        ckpt = str(tmp / f"{name}.pth")
        save_checkpoint(ckpt, build_model(name, "cpu"), loss_weights=None, epoch=0)
    cfg = tmp / f"{name}_agent.json"
    cfg.write_text(json.dumps({"checkpoint": ckpt, "model_every": args.model_every,
                               "threads": 1}))  # fmt: skip
    n = len(os.sched_getaffinity(0))
    if args.lanes <= 1:
        wall, cpu_s, game, system, res = run(
            ["--routes", args.routes, "--agent", name, "--agent-config", str(cfg),
             *extra], tmp / f"{name}.json", args.cpu, n,
        )  # fmt: skip
        how = f"{n} workers, unbatched"
    else:
        wall, cpu_s, game = lockstep(args, name, cfg, tmp, n)
        how = f"{n} processes x {args.lanes} lockstep lanes"
    print(f"{name} (cpu preset) closed loop: {game / wall:.2f} x real time with "
          f"{how} ({game:.0f} s simulated in {wall:.1f} s wall, {cpu_s:.1f} s "
          f"CPU, {game / cpu_s:.2f}x per CPU second, network every "
          f"{args.model_every} tick(s)); {_load()}")  # fmt: skip


def lockstep(args, name: str, cfg: Path, tmp: Path, n: int) -> tuple:
    """The learned agent in ``n`` processes of ``--lanes`` lockstep lanes.

    One leaderboard run per route of the suite (``--subset``), run ``k`` in
    process ``k % n`` (``policy.agents.lockstep``): the lanes of a process share
    the network's batch.

    Returns:
        ``(wall s, CPU s of this process and its children, summed game s)``.
    """
    from leaderboard.jobs import load_suite, parse_subset
    from leaderboard.types import RunConfig
    from policy.agents.lockstep import evaluate_runs_in_processes

    os.environ.setdefault("MUJOCO_GL", "egl")
    n_routes = len(load_suite(args.routes).routes)
    pos = parse_subset(args.subset, n_routes) if args.subset else range(n_routes)
    configs = [
        RunConfig(routes=args.routes, routes_subset=str(p), agent=name,
                  agent_config=str(cfg), checkpoint=str(tmp / f"{name}_r{p}.json"),
                  agent_process=False)
        for p in pos
    ]  # fmt: skip
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    s0 = resource.getrusage(resource.RUSAGE_SELF)
    t0 = time.perf_counter()
    evaluate_runs_in_processes(configs, processes=n, lanes=args.lanes)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    s1 = resource.getrusage(resource.RUSAGE_SELF)
    cpu_s = sum(
        (b.ru_utime - a.ru_utime) + (b.ru_stime - a.ru_stime)
        for a, b in ((r0, r1), (s0, s1))
    )
    game = 0.0
    for c in configs:
        recs = json.loads(Path(c.checkpoint).read_text())["_checkpoint"]["records"]
        game += sum(r["meta"]["duration_game"] for r in recs)
    return wall, cpu_s, game


def expert(args, tmp: Path, extra: list[str]) -> None:
    """The expert (privileged: in the evaluator's process) on the suite.

    With several ``--workers`` counts: one run each, then the wall-clock speed-up
    over the first count, the CPU seconds per simulated second of each (the cost,
    which parallelism should leave unchanged) and whether the state hashes agree.
    """
    counts = [int(w) for w in str(args.workers).split(",") if w.strip()]
    runs = []
    for n in counts:
        wall, cpu_s, game, system, res = run(
            ["--routes", args.routes, "--agent", "expert", *extra],
            tmp / f"expert_w{n}.json",
            args.cpu,
            n,
        )
        recs = res["_checkpoint"]["records"]
        runs.append((n, wall, cpu_s, game, [r["state_hash"] for r in recs]))
        g = res["_checkpoint"]["global_record"]["scores"]
        print(f"expert on {args.routes}, {n} worker(s) on cores "
              f"{sorted(_cores(args.cpu, n))}: {len(recs)} routes, "
              f"{game:.0f} s simulated in {wall:.1f} s wall "
              f"({system:.1f} s in the route loops, {cpu_s:.1f} s CPU): "
              f"{game / wall:.1f}x real time overall, {game / system:.1f}x in the "
              f"loops (per worker), {game / cpu_s:.1f}x per CPU second "
              f"({1000 * cpu_s / game:.2f} ms CPU per simulated s); DS "
              f"{g['score_composed']:.2f}, RC {g['score_route']:.2f}, "
              f"IP {g['score_penalty']:.3f}; {_load()}")  # fmt: skip
    n0, wall0, cpu0, _, h0 = runs[0]
    for n, wall, cpu_s, _, h in runs[1:]:
        print(f"speed-up {n} workers over {n0}: {wall0 / wall:.2f}x wall clock "
              f"(ideal {n / n0:.0f}x on idle cores), CPU per simulated second "
              f"{cpu_s / cpu0:.2f}x of {n0} worker(s), so at most "
              f"{n * cpu0 / (n0 * cpu_s):.2f}x on {n} idle cores (routes perfectly "
              f"balanced); state hashes "
              f"{'identical' if h == h0 else 'DIFFER'}")  # fmt: skip


def rgbd(args, tmp: Path) -> None:
    """The standing rgbd dummy, agent process on and off."""
    cfg = tmp / "rgbd.json"
    cfg.write_text(json.dumps({"throttle": 0.0, "brake": 1.0, "track": "rgbd",
                               "sensors": RGBD}))  # fmt: skip
    modes = {"agent process": [], "in process": ["--agent-in-process"]}
    rates: dict[str, list[tuple[float, float, float]]] = {m: [] for m in modes}
    hashes: dict[str, set] = {m: set() for m in modes}
    for k in range(max(1, args.repeats)):
        for mode, flag in modes.items():
            out = tmp / f"rgbd_{k}_{mode.replace(' ', '_')}.json"
            wall, cpu_s, game, system, res = run(
                ["--routes", args.routes, "--routes-subset", "5", "--agent",
                 "constant", "--agent-config", str(cfg), *flag],
                out, args.cpu,
            )  # fmt: skip
            rates[mode].append((game / wall, game / system, game / cpu_s))
            hashes[mode].update(r["state_hash"] for r in res["_checkpoint"]["records"])
            print(f"dummy agent with the rgbd cameras, {mode}: {game:.0f} s simulated "
                  f"in {wall:.1f} s wall ({cpu_s:.1f} s CPU): {game / wall:.2f}x "
                  f"real time overall, {game / system:.2f}x in the route loop, "
                  f"{game / cpu_s:.2f}x per CPU second; {_load()}")  # fmt: skip
    best = {m: [max(r[i] for r in v) for i in range(3)] for m, v in rates.items()}
    on, off = best["agent process"], best["in process"]
    same = hashes["agent process"] == hashes["in process"]
    print(f"rgbd dummy, agent process / in process (best of {args.repeats}): "
          f"{100 * on[0] / off[0]:.1f} % overall, {100 * on[1] / off[1]:.1f} % in "
          f"the route loop, {100 * on[2] / off[2]:.1f} % per CPU second (target >= "
          f"90 %); state hashes {'identical' if same else 'DIFFER'}")  # fmt: skip


def round_trip(args, tmp: Path) -> None:
    """``run_step`` with fresh rgbd readings: agent process vs in process [us]."""
    import numpy as np

    sys.path.insert(0, str(ROOT))
    from leaderboard.agent_process import AgentProcess, LocalAgent, RemoteAgent
    from leaderboard.agents import ConstantAgent, sensor_specs

    cfg = tmp / "rgbd.json"
    cfg.write_text(json.dumps({"throttle": 0.0, "brake": 1.0, "track": "rgbd",
                               "sensors": RGBD}))  # fmt: skip
    specs = sensor_specs(RGBD)
    rng = np.random.default_rng(0)
    frames = [
        {"rgb": rng.integers(0, 255, (300, 400, 3), dtype=np.uint8),
         "depth": rng.random((300, 400), dtype=np.float32),
         "seg": rng.integers(0, 23, (300, 400), dtype=np.int32)}
        for _ in range(4)
    ]  # fmt: skip
    proc = AgentProcess("constant", memory_mb=8192)
    out = {}
    try:
        for name, agent in (
            ("agent process", RemoteAgent(proc, str(cfg), 20.0)),
            ("in process", LocalAgent(ConstantAgent, str(cfg), 20.0)),
        ):
            agent.begin(specs)
            for k in range(20):  # warm-up
                agent.step(dict(frames[k % 4]), k, 0.05 * k)
            t0 = time.perf_counter()
            for k in range(args.steps):
                agent.step({s: a.copy() for s, a in frames[k % 4].items()}, k, 0.0)
            out[name] = (time.perf_counter() - t0) / args.steps
            agent.end()
            agent.destroy()
    finally:
        proc.close()
    on, off = out["agent process"], out["in process"]
    mb = sum(a.nbytes for a in frames[0].values()) / 1e6
    print(f"run_step round trip with fresh rgbd readings ({mb:.2f} MB): agent "
          f"process {1e6 * on:.0f} us, in process {1e6 * off:.0f} us (both include "
          f"copying the readings), {1e6 * (on - off):.0f} us more a step; "
          f"{_load()}")  # fmt: skip


if __name__ == "__main__":
    main()
