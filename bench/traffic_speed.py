"""Traffic speed in Town05 at full density, on one core.

Prints
1. the real-time factor (median of ``--repeats`` runs) of physics alone, physics +
   vehicles and physics + vehicles + pedestrians (no cameras), the ego driven by the
   lane follower (target: >= 70x with full traffic), and the CPU time of the
   process per simulated second (what other jobs on the machine skew least);
2. the cost of ``Traffic.step`` per control step (mean, median, p99) [ms];
3. the mean NPC speed in every 60 s window of a long run (ego parked at its spawn,
   braked), how many vehicles were respawned (target: never below 2 m/s) and how
   many lane changes the NPCs made (per km of multi-lane road);
4. the load average of the machine before and after (other processes skew times).

    python bench/traffic_speed.py --town Town05 --minutes 30
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from sim.lane_follower import LaneFollower  # noqa: E402
from sim.traffic import TrafficConfig  # noqa: E402
from sim.types import Control  # noqa: E402
from sim.world import World  # noqa: E402


def realtime_factor(town: str, traffic, seconds: float) -> tuple[float, float]:
    """Physics (+ traffic), ego on the lane follower.

    Returns:
        Simulated over wall time, and CPU time per simulated second [ms].
    """
    with World(town, traffic=traffic) as world:
        world.reset(seed=0, spawn=0)
        driver = LaneFollower(world.road_map, np.random.default_rng(0))
        steps = int(seconds / world.config.control_dt)
        for _ in range(20):
            world.step_physics(driver(world.ego.state()))
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(steps):
            world.step_physics(driver(world.ego.state()))
        sim = steps * world.config.control_dt
        cpu = time.process_time() - c0
        return sim / (time.perf_counter() - t0), 1e3 * cpu / sim


def long_run(town: str, minutes: float) -> dict:
    """Ego parked; time ``Traffic.step``; mean NPC speed per 60 s window."""
    world = World(town, traffic=TrafficConfig())
    world.reset(seed=0, spawn=0)
    tr, v = world.traffic, world.traffic.vehicles
    step = tr.step
    cost: list[float] = []

    def timed(*args, **kw):
        t0 = time.perf_counter()
        step(*args, **kw)
        cost.append(time.perf_counter() - t0)

    tr.step = timed
    brake = Control(brake=1.0)
    dt = world.config.control_dt
    per_window = int(round(60.0 / dt))
    windows, speeds = [], []
    t0 = time.perf_counter()
    for k in range(int(round(minutes * 60.0 / dt))):
        world.step_physics(brake)
        speeds.append(float(v.speed[v.active].mean()) if v.active.any() else 0.0)
        if (k + 1) % per_window == 0:
            windows.append(float(np.mean(speeds[-per_window:])))
    wall = time.perf_counter() - t0
    c = np.array(cost) * 1e3
    g = v.graph
    multi = ((g.left >= 0) | (g.right >= 0)) & ~g.is_conn
    out = dict(
        n_vehicles=v.n,
        n_pedestrians=tr.n_pedestrians,
        windows=windows,
        respawns=v.respawns,
        lane_changes=v.lc.count,
        multi_lane_km=float(g.length[multi].sum()) / 1000.0,
        cost_mean=float(c.mean()),
        cost_median=float(np.median(c)),
        cost_p99=float(np.percentile(c, 99)),
        rtf=minutes * 60.0 / wall,
    )
    world.close()
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--town", default="Town05")
    p.add_argument("--minutes", type=float, default=30.0, help="long-run length")
    p.add_argument("--rtf-seconds", type=float, default=60.0)
    p.add_argument("--repeats", type=int, default=3, help="RTF runs (median)")
    args = p.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    print(f"{args.town}, one core, 20 Hz control, 10 ms physics (SimConfig default)")
    print("load average before: " + " ".join(f"{x:.2f}" for x in os.getloadavg()))
    cases = (
        ("physics only", None),
        ("physics + vehicles", TrafficConfig(n_pedestrians=0)),
        ("physics + vehicles + pedestrians", TrafficConfig()),
    )
    for name, cfg in cases:
        runs = [
            realtime_factor(args.town, cfg, args.rtf_seconds)
            for _ in range(args.repeats)
        ]
        rtf = [r[0] for r in runs]
        cpu = float(np.median([r[1] for r in runs]))
        spread = " ".join(f"{x:.1f}" for x in rtf)
        print(
            f"real-time factor, {name:33s} {np.median(rtf):7.1f}x  ({spread}); "
            f"CPU {cpu:.2f} ms per simulated s ({1e3 / cpu:.1f}x)"
        )
    r = long_run(args.town, args.minutes)
    print(
        f"{r['n_vehicles']} vehicles, {r['n_pedestrians']} pedestrians; "
        f"Traffic.step {r['cost_mean']:.3f} ms mean, {r['cost_median']:.3f} median, "
        f"{r['cost_p99']:.3f} p99; long run (ego parked) {r['rtf']:.1f}x real time"
    )
    w = r["windows"]
    print(f"mean NPC speed per 60 s window over {args.minutes:.0f} min [m/s]:")
    print("  " + " ".join(f"{x:.2f}" for x in w))
    print(f"  min {min(w):.2f}, mean {np.mean(w):.2f}  (target: never below 2 m/s)")
    print(f"respawned vehicles: {r['respawns']}")
    km = r["multi_lane_km"]
    per = r["lane_changes"] / km if km > 0 else 0.0
    print(
        f"lane changes: {r['lane_changes']} ({per:.1f} per km of the {km:.1f} km "
        f"of multi-lane road)"
    )
    print("load average after: " + " ".join(f"{x:.2f}" for x in os.getloadavg()))


if __name__ == "__main__":
    main()
