"""Physics cost of the ego car: mj_step in a flat world, with and without static boxes.

Usage: python bench/vehicle_speed.py [--steps 4000] [--boxes 1000]

Prints microseconds per mj_step (best of 3 runs) at dt 0.005 and 0.01 while the car
drives a circle, the real-time factor of physics alone at 20 Hz control, and the cost
of CarHandle.apply / state / contacts.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import mujoco
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # tests._support

from sim.car import Car, CarHandle  # noqa: E402
from sim.types import Control, Pose2D  # noqa: E402
from tests._support.flat_world import flat_world  # noqa: E402
from worlds import semantics  # noqa: E402


def build(dt: float, boxes: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    walls = []
    while len(walls) < boxes:
        x, y = rng.uniform(-200, 200, size=2)
        if np.hypot(x, y) < 60:  # keep the car's circle (radius ~20 m) clear
            continue
        hx, hy, hz = rng.uniform(0.2, 8.0, size=3)
        walls.append((x, y, hz, hx, hy, hz, int(semantics.SemanticClass.BUILDING)))
    root = flat_world(size=400.0, walls=walls, timestep=dt)
    Car().attach(root, Pose2D(0.0, 0.0, 0.0))
    model = mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data, CarHandle(model, data)


def time_steps(model, data, car, steps: int) -> float:
    """Best-of-3 microseconds per mj_step with 20 Hz control."""
    substeps = round(0.05 / model.opt.timestep)
    control = Control(steer=0.3, throttle=0.5)
    best = np.inf
    for _ in range(3):
        car.set_pose(Pose2D(0.0, 0.0, 0.0), speed=5.0)
        mujoco.mj_forward(model, data)
        t0 = time.perf_counter()
        for _ in range(steps // substeps):
            car.apply(control)
            mujoco.mj_step(model, data, nstep=substeps)
        best = min(best, (time.perf_counter() - t0) / (steps // substeps * substeps))
    return best * 1e6


def time_call(fn, n: int = 20000) -> float:
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=4000)
    parser.add_argument("--boxes", type=int, default=1000)
    args = parser.parse_args()
    print(f"mujoco {mujoco.__version__}")
    for boxes in (0, args.boxes):
        for dt in (0.005, 0.01):
            model, data, car = build(dt, boxes)
            us = time_steps(model, data, car, args.steps)
            rt = 1.0 / (us * 1e-6 / dt)
            print(
                f"ngeom {model.ngeom:5d} dt {dt:.3f}: {us:6.1f} us/step, "
                f"physics {rt:6.0f}x real time, ncon {data.ncon}"
            )
    model, data, car = build(0.01, 0)
    c = Control(steer=0.3, throttle=0.5)
    print(f"apply    {time_call(lambda: car.apply(c)):5.2f} us")
    print(f"state    {time_call(car.state):5.2f} us")
    print(f"contacts {time_call(car.contacts):5.2f} us")


if __name__ == "__main__":
    main()
