"""Env steps per second of mjtown/Route-v0 with the BEV and the town's traffic.

    python bench/rl_speed.py [--routes town05_tiny] [--steps 3000] [--procs 1 2]

1. One process pinned to one core: steps/s of wall time and per CPU second (the
   rate a free core gives), for the BEV at 192 px / 5 px/m (the env default) and at
   64 px / 2 px/m (``policy rl-train``'s), with resets every route end included. The
   actions keep the car moving along the route (a pure-pursuit driver, its cost
   excluded from the rate).
2. ``gymnasium.vector.AsyncVectorEnv`` with N worker processes (default context):
   env steps/s of all workers together, the scaling over N = 1, and env steps per
   CPU second of all processes (flat in N: the wall rate scales with free cores).

Also prints the load average and the CPUs, since other jobs share the machine.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def pursuit(env, speed: float = 6.0) -> np.ndarray:
    """(steer, throttle, brake) following the route at ``speed`` [m/s]."""
    st, d = env.world.ego_state(0), env.task.dense
    k = min(max(env.task.monitor.index, 0) + 5, len(d.points) - 1)
    dx, dy = d.points[k, :2] - st.position[:2]
    c, s = np.cos(st.yaw), np.sin(st.yaw)
    lat, fwd = -dx * s + dy * c, dx * c + dy * s
    steer = float(np.clip(-2.0 * np.arctan2(5.8 * lat, fwd**2 + lat**2), -1, 1))
    e = speed - st.speed
    return np.array([steer, np.clip(0.3 * e, 0, 0.8), np.clip(-0.3 * e, 0, 1)])


def single(routes: str, steps: int, size: int, ppm: float) -> dict:
    """Steps/s of one env in this process (pinned to one CPU)."""
    from leaderboard.rl.route_env import RouteEnv

    env = RouteEnv(routes=routes, obs="bev", bev_size=size, px_per_m=ppm)
    env.reset(seed=0)  # build the world and caches outside the timing
    n, ep, drive_cpu = 0, 0, 0.0
    w0, c0 = time.perf_counter(), time.process_time()
    env.reset(seed=1)
    while n < steps:
        t = time.process_time()
        a = pursuit(env).astype(np.float32)
        drive_cpu += time.process_time() - t
        _, _, term, trunc, _ = env.step(a)
        n += 1
        if term or trunc:
            ep += 1
            env.reset(seed=1 + ep)
    wall = time.perf_counter() - w0
    cpu = time.process_time() - c0 - drive_cpu
    env.close()
    return {"steps": n, "episodes": ep, "wall_rate": n / wall, "cpu_rate": n / cpu}


def _make(routes: str, size: int, ppm: float):
    def thunk():
        import gymnasium

        return gymnasium.make(
            "mjtown/Route-v0", routes=routes, obs="bev", bev_size=size, px_per_m=ppm,
            action="accel",
        )  # fmt: skip

    return thunk


def vector(routes: str, steps: int, procs: int, size: int, ppm: float):
    """``(env steps/s, env steps per CPU second)`` of AsyncVectorEnv, ``procs`` workers.

    The CPU seconds are the workers' (counted when they exit) plus this process's,
    set-up and warm-up excluded by subtracting a run of the same set-up without the
    timed steps; equal per-CPU-second rates for 1 and N workers mean the work per
    step does not grow with N, i.e. the wall rate scales with free cores.
    """
    import resource

    from gymnasium.vector import AsyncVectorEnv

    def run(k: int) -> tuple[float, float]:
        ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        c0 = time.process_time()
        venv = AsyncVectorEnv([_make(routes, size, ppm) for _ in range(procs)])
        venv.reset(seed=0)
        act = np.tile(np.array([0.0, 0.4], np.float32), (procs, 1))
        for _ in range(20):
            venv.step(act)
        t0 = time.perf_counter()
        for _ in range(k):
            venv.step(act)
        wall = time.perf_counter() - t0
        venv.close()
        ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (ru1.ru_utime + ru1.ru_stime - ru0.ru_utime - ru0.ru_stime) + (
            time.process_time() - c0
        )
        return wall, cpu

    k = max(steps // procs, 1)
    wall, cpu = run(k)
    _, cpu0 = run(0)  # the same set-up and warm-up, no timed steps
    n = k * procs
    return n / wall, n / max(cpu - cpu0, 1e-9)


def main() -> int:
    """Run the benchmark and print the rates."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default="town05_tiny")
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--procs", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--cpu", type=int, default=0, help="core for the 1-process runs")
    a = ap.parse_args()
    import cv2

    cv2.setNumThreads(1)
    print(f"load average {os.getloadavg()}, {os.cpu_count()} CPUs; other jobs share")
    if hasattr(os, "sched_setaffinity"):
        allowed = os.sched_getaffinity(0)
        os.sched_setaffinity(0, {a.cpu})
    for size, ppm in ((192, 5.0), (64, 2.0)):
        r = single(a.routes, a.steps, size, ppm)
        print(
            f"1 process, BEV {size} px at {ppm:g} px/m, traffic on, {a.routes}: "
            f"{r['cpu_rate']:.0f} steps per CPU second, {r['wall_rate']:.0f} "
            f"steps/s wall ({r['steps']} steps, {r['episodes']} routes ended)"
        )
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, allowed)
    base = None
    for n in a.procs:
        rate, per_cpu = vector(a.routes, a.steps, n, 64, 2.0)
        base = base or rate
        print(
            f"AsyncVectorEnv, {n} process(es), BEV 64 px: {rate:.0f} env steps/s "
            f"(x{rate / base:.2f} over 1), {per_cpu:.0f} env steps per CPU second "
            f"of all processes; load average {os.getloadavg()[0]:.1f}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
