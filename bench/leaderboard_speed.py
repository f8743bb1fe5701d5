"""Leaderboard speed: wall-clock time and real-time factor of whole evaluations.

1. the expert on ``town05_long`` (no scenarios, ClearNoon, default traffic), one
   worker: target >= 50x real time per worker (the ~12 km evaluation in minutes);
2. a dummy agent that requests the rgbd camera suite (front RGB, depth and
   segmentation, 400x300, 20 Hz) and stands still, on one route until the
   blocked-agent criterion stops it (180 s simulated): target >= 1x real time.

The real-time factor is simulated seconds (``duration_game``) over wall seconds:
"overall" over the wall time of the whole command (start-up and world builds
included), "in the loops" over ``duration_system`` summed over the routes of the
results file (each route's planning, reset, loop and judging). The command runs
pinned to one core (``--cpu``, ``taskset``-like); on a shared machine wall time
includes waiting for that core, so the CPU time the command used (user + system)
and its real-time factor are printed too, with the load average before and after.

    python bench/leaderboard_speed.py [--routes town05_long] [--subset 0-9] [--cpu 0]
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


def run(args: list[str], out: Path, cpu: int) -> tuple:
    """Run the CLI on core ``cpu``.

    Returns:
        ``(wall s, CPU s, summed game s, summed system s, results)``.
    """
    env = dict(os.environ, MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    env.setdefault("LP_NUM_THREADS", "1")
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(
        [*LB, "run", *args, "--workers", "1", "--checkpoint", str(out), "-q"],
        check=True, cwd=ROOT, env=env,
        preexec_fn=lambda: os.sched_setaffinity(0, {cpu}),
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
    args = p.parse_args()
    print(f"{os.cpu_count()} cores, runs pinned to core {args.cpu}; {_load()}")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        extra = ["--routes-subset", args.subset] if args.subset else []
        wall, cpu_s, game, system, res = run(
            ["--routes", args.routes, "--agent", "expert", *extra],
            tmp / "expert.json",
            args.cpu,
        )
        g = res["_checkpoint"]["global_record"]["scores"]
        print(f"expert on {args.routes}: {len(res['_checkpoint']['records'])} routes, "
              f"{game:.0f} s simulated in {wall:.1f} s wall "
              f"({system:.1f} s in the route loops, {cpu_s:.1f} s CPU): "
              f"{game / wall:.1f}x real time overall, {game / system:.1f}x in the "
              f"loops, {game / cpu_s:.1f}x per CPU second; DS "
              f"{g['score_composed']:.2f}, RC {g['score_route']:.2f}, "
              f"IP {g['score_penalty']:.3f}; {_load()}")  # fmt: skip
        if args.no_rgbd:
            return
        cfg = tmp / "rgbd.json"
        cfg.write_text(json.dumps({"throttle": 0.0, "brake": 1.0, "track": "rgbd",
                                   "sensors": RGBD}))  # fmt: skip
        wall, cpu_s, game, system, _ = run(
            ["--routes", args.routes, "--routes-subset", "5", "--agent", "constant",
             "--agent-config", str(cfg)],
            tmp / "rgbd_results.json",
            args.cpu,
        )  # fmt: skip
        print(f"dummy agent with the rgbd cameras: {game:.0f} s simulated in "
              f"{wall:.1f} s wall ({cpu_s:.1f} s CPU): {game / wall:.2f}x real time "
              f"overall, {game / system:.2f}x in the route loop, "
              f"{game / cpu_s:.2f}x per CPU second; {_load()}")  # fmt: skip


if __name__ == "__main__":
    main()
