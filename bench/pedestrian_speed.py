"""Pedestrian step rate on Town05, without and with static props on the sidewalks.

40 pedestrians among 120 moving NPC vehicle footprints (the traffic test's set-up);
then the same with ``--props`` boxes (0.6 x 0.5 m, random headings) on random
sidewalk points, half of them where the walkers walk. Prints the milliseconds per
``Pedestrians.step`` and the steps per second of each::

    python bench/pedestrian_speed.py [--props 40] [--steps 400]
"""

from __future__ import annotations

import argparse
import time
from types import SimpleNamespace

import mujoco
import numpy as np
from dm_control import mjcf

from sim.traffic.actors import add_pedestrian_bodies
from sim.traffic.pedestrians import Pedestrians
from sim.traffic.signals import SignalController
from worlds import towns

DT = 0.05


def _setup(n_peds: int):
    rm = towns.generate("Town05", 0)[0]
    root = mjcf.RootElement(model="peds")
    root.size.nuser_geom = 1
    names = add_pedestrian_bodies(root, n_peds, np.random.default_rng(0))
    model = mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    p = Pedestrians(model, mujoco.MjData(model), rm, names)
    p.reset(np.random.default_rng(0))
    sig = SignalController(None, rm)
    sig.reset(np.random.default_rng(0))
    rng = np.random.default_rng(0)
    sp = [rm.spawn_points[i] for i in rng.choice(len(rm.spawn_points), 120)]
    cars = SimpleNamespace(
        pos=np.array([[s.x, s.y, s.z] for s in sp]),
        yaw=np.array([s.yaw for s in sp]),
        speed=np.full(120, 8.0),
        length=np.full(120, 4.5),
        width=np.full(120, 1.9),
    )
    return p, sig, cars


def _props(p: Pedestrians, n: int, rng):
    g = p.graph
    w = rng.choice(g.sidewalk_ids, n)
    s = rng.uniform(0.0, 1.0, n) * g.length[w]
    _, _, xyz, d = g.locate(w, s)
    right = np.stack([d[:, 1], -d[:, 0]], 1)
    xyz[:, :2] += right * rng.uniform(-0.8, 0.8, n)[:, None]
    yaw = rng.uniform(-np.pi, np.pi, n)
    return xyz, yaw, np.tile([0.3, 0.25], (n, 1))


def _rate(p, sig, cars, steps: int) -> float:
    for k in range(100):
        p.step(k * DT, DT, sig, cars, [], None)
    t0 = time.perf_counter()
    for k in range(steps):
        p.step(k * DT, DT, sig, cars, [], None)
    return (time.perf_counter() - t0) / steps


def main() -> None:
    """Run the benchmark and print the rates."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--props", type=int, default=40, help="static props [count]")
    ap.add_argument("--steps", type=int, default=400, help="timed steps")
    a = ap.parse_args()
    p, sig, cars = _setup(40)
    base = _rate(p, sig, cars, a.steps)
    p, sig, cars = _setup(40)
    blocks = p.set_props(*_props(p, a.props, np.random.default_rng(1)))
    with_props = _rate(p, sig, cars, a.steps)
    print(
        f"Pedestrians.step, 40 pedestrians, 120 vehicles: {base * 1e3:.3f} ms "
        f"({1.0 / base:.0f} steps/s) without props; {with_props * 1e3:.3f} ms "
        f"({1.0 / with_props:.0f} steps/s) with {a.props} props ({blocks} blocks)"
    )


if __name__ == "__main__":
    main()
