"""Simulation speed in a town: physics only, + the paper's cameras, + 64-ch LiDAR.

Prints frames (control steps) per second and the real-time factor on one core,
with the ego driven through the town by the lane follower at 20 Hz.

    python bench/sim_speed.py --town Town05 --seconds 20
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("LP_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from sim import suites  # noqa: E402
from sim.lane_follower import LaneFollower  # noqa: E402
from sim.world import World  # noqa: E402


def run(town: str, specs, seconds: float, spawn: int) -> tuple[float, float]:
    """Drive for ``seconds`` of simulated time; return (frames/s, real-time factor)."""
    with World(town, sensors=specs) as world:
        obs = world.reset(seed=0, spawn=spawn)
        driver = LaneFollower(world.road_map, np.random.default_rng(0))
        steps = int(seconds / world.config.control_dt)
        for _ in range(20):  # warm-up: renderers, caches
            obs = world.step(driver(obs.ego))
        t0 = time.perf_counter()
        for _ in range(steps):
            if specs:
                obs = world.step(driver(obs.ego))
            else:
                world.step_physics(driver(world.ego.state()))
        wall = time.perf_counter() - t0
        return steps / wall, steps * world.config.control_dt / wall


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--town", default="Town05")
    p.add_argument(
        "--seconds", type=float, default=20.0, help="simulated seconds per case"
    )
    p.add_argument("--spawn", type=int, default=0)
    args = p.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    cases = [
        ("physics only", []),
        ("+ RGB, depth, seg 400x300 @20 Hz", suites.paper_cameras()),
        ("+ LiDAR 64 ch @10 Hz", suites.paper_cameras() + suites.lidar64()),
    ]
    print(
        f"{args.town}, {args.seconds:.0f} s simulated per case, one core, 20 Hz control"
    )
    print(f"{'case':40s} {'frames/s':>10s} {'x real time':>12s}")
    for name, specs in cases:
        fps, rtf = run(args.town, specs, args.seconds, args.spawn)
        print(f"{name:40s} {fps:10.1f} {rtf:12.2f}")


if __name__ == "__main__":
    main()
