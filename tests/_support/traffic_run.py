"""A Traffic run without the ego for the traffic tests, with per-step checks.

``simulate`` steps a world's ``Traffic`` directly for a number of seconds (the ego
stays parked at its spawn) and counts red-light and green crossings, overlaps,
red stops and the largest offset from the lane centre.
"""

import numpy as np

from sim.traffic.geometry import overlapping_pairs
from sim.traffic.manager import VEH_EVERY
from sim.traffic.signals import RED

DT = 0.05  # [s] the control step


def egos_of(world):
    return [e.state() for e in world.egos]


def simulate(world, seconds, seed, checks=False):
    """Drive the world's Traffic directly (the ego stays parked at its spawn)."""
    tr = world.traffic
    v, g, sig = tr.vehicles, tr.vehicles.graph, tr.signals
    egos = egos_of(world)
    tr.reset(np.random.default_rng(seed), egos)
    n_steps = int(round(seconds / DT))
    pos = np.zeros((n_steps, v.n, 3))
    out = dict(red_cross=0, green_cross=0, overlaps=0, max_r=0.0, red_stops=0)
    speeds = []
    front = g.length[v.lane] - v.s - 0.5 * v.length
    lane = v.lane.copy()
    waiting = np.zeros(v.n, dtype=bool)
    for k in range(n_steps):
        tr.step(k * DT, DT, egos)
        pos[k] = v.pos
        speeds.append(v.speed[v.active].mean())
        if not checks:
            continue
        # Stop lines: the front passes the lane end while the light is red.
        d = g.length[v.lane] - v.s - 0.5 * v.length
        light = sig.lane_light[v.lane]
        crossed = (v.lane == lane) & (front > 0) & (d <= 0) & (light >= 0)
        red = crossed & (sig.states[np.maximum(light, 0)] == RED)
        out["red_cross"] += int(red.sum())
        out["green_cross"] += int((crossed & ~red).sum())
        now_wait = (light >= 0) & (v.speed < 0.1) & (d < 3.0)
        now_wait &= sig.states[np.maximum(light, 0)] == RED
        out["red_stops"] += int((now_wait & ~waiting).sum())
        waiting, front, lane = now_wait, d, v.lane.copy()
        # No two NPCs overlap (oriented boxes, same level: not under a bridge).
        pairs = overlapping_pairs(v.corners(), v.active)
        if len(pairs):
            dz = np.abs(v.pos[pairs[:, 0], 2] - v.pos[pairs[:, 1], 2])
            out["overlaps"] += int((dz < 2.0).sum())
        # On their lanes: lateral offset from the centre line, on a step where the
        # vehicles were stepped (in between, poses move on along the heading:
        # test_poses_between_vehicle_steps_stay_on_the_path).
        if (k + 1) % (10 * VEH_EVERY) == 0:
            for i in np.nonzero(v.active)[0]:
                lane_i = world.road_map.lanes[v.lane[i]]
                _, r = lane_i.local_coordinates(v.pos[i, :2])
                # Off the centre line only by the drawn lane-change offset.
                r = float(r) - float(v.lane_offset[i])
                out["max_r"] = max(out["max_r"], abs(r))
    out["mean_speed"] = float(np.mean(speeds))
    out["pos"] = pos
    return out
