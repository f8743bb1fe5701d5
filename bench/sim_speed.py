"""Simulation speed in a town: physics only, + the paper's cameras, + 64-ch LiDAR.

Prints frames (control steps) per second and the real-time factor on one core,
with the ego driven through the town by the lane follower at 20 Hz, then the cost
of one LiDAR sweep (median and p90 over the drive) for the grid caster and
``mj_multiRay``. Wall time and CPU time are both printed: on a shared machine the
CPU-time figures are the steadier ones; the load average says what else ran.

    python bench/sim_speed.py --town Town05 --seconds 20 [--traffic]
        [--lidar-method grid|multiray]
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
from sim.sensors import lidar as lidar_mod  # noqa: E402
from sim.world import World  # noqa: E402


def _load() -> str:
    return "load average " + " ".join(f"{x:.2f}" for x in os.getloadavg())


def _traffic(on: bool):
    if not on:
        return None
    from sim.traffic import TrafficConfig

    return TrafficConfig()


def run(town: str, specs, seconds: float, spawn: int, traffic: bool) -> tuple:
    """Drive for ``seconds`` of simulated time.

    Returns:
        ``(frames/s, real-time factor, real-time factor per CPU second)``.
    """
    with World(town, sensors=specs, traffic=_traffic(traffic)) as world:
        obs = world.reset(seed=0, spawn=spawn)
        driver = LaneFollower(world.road_map, np.random.default_rng(0))
        steps = int(seconds / world.config.control_dt)
        for _ in range(20):  # warm-up: renderers, caches
            obs = world.step(driver(obs.ego))
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(steps):
            if specs:
                obs = world.step(driver(obs.ego))
            else:
                world.step_physics(driver(world.ego.state()))
        wall = time.perf_counter() - t0
        cpu = time.process_time() - c0
        sim_s = steps * world.config.control_dt
        return steps / wall, sim_s / wall, sim_s / cpu


def sweep_costs(town: str, seconds: float, spawn: int, traffic: bool) -> dict:
    """Per-sweep wall and CPU milliseconds of both casters along one drive.

    Every 10th control step (10 Hz) both casters sweep the same state.

    Returns:
        ``{method: (wall_ms array, cpu_ms array)}`` and ``"pairs"``: (ray, geom)
        pairs the grid tested per sweep.
    """
    out: dict = {m: ([], []) for m in lidar_mod.METHODS}
    pairs = []
    with World(town, sensors=suites.lidar64(), traffic=_traffic(traffic)) as world:
        world.reset(seed=0, spawn=spawn)
        lidar = next(
            r for s in world._suites for _, r in s._others
            if isinstance(r, lidar_mod.Lidar)
        )  # fmt: skip
        driver = LaneFollower(world.road_map, np.random.default_rng(0))
        for step in range(int(seconds / world.config.control_dt)):
            world.step_physics(driver(world.ego.state()))
            if step % 10:
                continue
            for method in lidar_mod.METHODS:
                lidar.method = method
                lidar.scene._synced_at = None  # time the pose copy too
                t0, c0 = time.perf_counter(), time.thread_time()
                lidar.sweep()
                out[method][0].append(1e3 * (time.perf_counter() - t0))
                out[method][1].append(1e3 * (time.thread_time() - c0))
            pairs.append(lidar.last_pairs)
    res = {m: tuple(np.array(x) for x in v) for m, v in out.items()}
    res["pairs"] = np.array(pairs)
    return res


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--town", default="Town05")
    p.add_argument(
        "--seconds", type=float, default=20.0, help="simulated seconds per case"
    )
    p.add_argument("--spawn", type=int, default=0)
    p.add_argument("--traffic", action="store_true", help="the town's default traffic")
    p.add_argument(
        "--lidar-method", choices=lidar_mod.METHODS, default=lidar_mod.DEFAULT_METHOD,
        help="LiDAR caster of the real-time cases",
    )  # fmt: skip
    p.add_argument(
        "--sweeps-only", action="store_true", help="only the per-sweep costs"
    )
    args = p.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    lidar_mod.DEFAULT_METHOD = args.lidar_method
    cases = [
        ("physics only", []),
        ("+ RGB, depth, seg 400x300 @20 Hz", suites.paper_cameras()),
        ("+ LiDAR 64 ch @10 Hz", suites.paper_cameras() + suites.lidar64()),
        ("LiDAR 64 ch @10 Hz, no cameras", suites.lidar64()),
    ]
    traffic = ", default traffic" if args.traffic else ""
    print(
        f"{args.town}{traffic}, {args.seconds:.0f} s simulated per case, one core, "
        f"20 Hz control, LiDAR caster {args.lidar_method}; {_load()}"
    )
    if not args.sweeps_only:
        print(
            f"{'case':40s} {'frames/s':>10s} {'x real time':>12s} {'x per CPU s':>12s}"
        )
        for name, specs in cases:
            fps, rtf, rtf_cpu = run(
                args.town, specs, args.seconds, args.spawn, args.traffic
            )
            print(f"{name:40s} {fps:10.1f} {rtf:12.2f} {rtf_cpu:12.2f}")
    costs = sweep_costs(args.town, args.seconds, args.spawn, args.traffic)
    pairs = costs.pop("pairs")
    print(
        f"LiDAR sweep 64 x 938 rays, {len(pairs)} sweeps along the drive "
        f"(grid: median {np.median(pairs):.0f} (ray, geom) pairs):"
    )
    for method, (wall, cpu) in costs.items():
        print(
            f"  {method:9s} wall median {np.median(wall):7.2f} ms "
            f"p90 {np.percentile(wall, 90):7.2f} ms | CPU median "
            f"{np.median(cpu):7.2f} ms p90 {np.percentile(cpu, 90):7.2f} ms"
        )
    print(_load())


if __name__ == "__main__":
    main()
