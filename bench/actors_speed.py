"""Cost of the actors' snapshot (``World.actors()``) in a full town, on one core.

Prints
1. snapshot builds per second (the cache cleared before each build) in Town05 with
   its default traffic (120 NPC vehicles, 40 pedestrians) and the time per build;
2. the real-time factor (simulated over CPU seconds) of physics + traffic with and
   without one snapshot per control step (the ego braked at its spawn), and the
   overhead in per cent;
3. the load average before and after (other processes skew times).

    python bench/actors_speed.py [--town Town05] [--builds 5000] [--seconds 30]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sim.traffic import TrafficConfig  # noqa: E402
from sim.types import Control  # noqa: E402
from sim.world import World  # noqa: E402


def builds_per_second(world: World, n: int) -> tuple[float, float]:
    """Snapshots built per wall second and per CPU second (each a fresh build)."""
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(n):
        world._actors = None  # drop the per-step cache
        world.actors()
    return n / (time.perf_counter() - t0), n / (time.process_time() - c0)


def realtime(world: World, seconds: float, snapshot: bool) -> float:
    """Simulated / CPU time of ``step_physics`` (+ one snapshot per step)."""
    world.reset(seed=0, spawn=0)
    brake = Control(brake=1.0)
    steps = int(seconds / world.config.control_dt)
    c0 = time.process_time()
    for _ in range(steps):
        world.step_physics(brake)
        if snapshot:
            world.actors()
    return steps * world.config.control_dt / (time.process_time() - c0)


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--town", default="Town05")
    p.add_argument("--builds", type=int, default=5000)
    p.add_argument("--seconds", type=float, default=30.0, help="simulated per run")
    p.add_argument("--repeats", type=int, default=3, help="alternating runs")
    args = p.parse_args(argv)
    load0 = os.getloadavg()
    with World(args.town, traffic=TrafficConfig()) as world:
        world.reset(seed=0, spawn=0)
        for _ in range(40):
            world.step_physics(Control(brake=1.0))
        tab = world.actor_table
        rate, cpu = builds_per_second(world, args.builds)
        print(
            f"{args.town}: {len(tab.ids)} actors ({tab.n_vehicles} vehicles, "
            f"{tab.n_walkers} pedestrians): {rate:,.0f} snapshot builds/s "
            f"({1e6 / rate:.1f} us each), {cpu:,.0f} per CPU second "
            f"({1e6 / cpu:.1f} us)"
        )
        plain, snap = [], []
        for _ in range(args.repeats):
            plain.append(realtime(world, args.seconds, False))
            snap.append(realtime(world, args.seconds, True))
        a, b = max(plain), max(snap)
        print(
            f"physics + traffic: {a:.1f}x real time per CPU second; with a snapshot "
            "per step: "
            f"{b:.1f}x ({100.0 * (a / b - 1.0):+.1f} % time); best of {args.repeats}"
        )
    print(f"load average before {load0[0]:.2f}, after {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
