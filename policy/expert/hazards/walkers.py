"""Walker rule: the nearest pedestrian crossing or standing on the ego's path.

TF's segment test (``geometry.walker_segments``), plus the corridor test on the
walker's position now and 1 s ahead within ``s1`` (TF never sees a standing
walker). Walkers on another level (under a viaduct the ego drives on, or above
it: more than 3 m apart in height) are ignored.

The walkers are every active pedestrian of the world's snapshot (``scene``): the
NPC crowd, scenario-event walkers (a walker hidden until its trigger is out of
play) and authored walkers, standing or moving, with the snapshot's velocities.
"""

from __future__ import annotations

import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.hazards import geometry as G
from sim import car_constants as cc


class WalkerRule:
    """The walker hazard (module docstring); stateless.

    Args:
        config: the expert's settings (``walkers`` group).
    """

    def __init__(self, config: ExpertConfig) -> None:
        self.config = config.walkers

    def hazard(self, agent, x, y, yaw, s1, s_ego, z_ego=None) -> int:
        """Snapshot row of the nearest walker to brake for, or -1.

        Args:
            agent: the ``ExpertAgent`` (its ``scene`` this step, corridor path).
            x: ego position east [m].
            y: ego position north [m].
            yaw: ego heading [rad].
            s1: look-ahead range [m].
            s_ego: ego route arc length [m].
            z_ego: the ego's height [m] (read from the world when None).
        """
        scene = agent.scene.at((x, y, yaw), walker_reach(s1))
        snap, near = scene.snap, scene.near
        if z_ego is None:
            z_ego = float(agent.world.ego.state().position[2])
        dx, dy = scene.dx, scene.dy
        reach = walker_reach(s1)
        m = scene.index.walker[near]
        m &= np.abs(snap.pos[near, 2] - z_ego) < 3.0
        m &= dx * dx + dy * dy < reach * reach
        m &= scene.along > -5.0
        k = np.flatnonzero(m)
        if len(k) == 0:
            return -1
        idx = near[k]
        p2 = snap.pos[idx, :2]
        vel = snap.vel[idx, :2]
        spd = np.hypot(vel[:, 0], vel[:, 1])
        hit = G.walker_segments(np.array([x, y]), yaw, p2, snap.yaw[idx], spd)
        path = agent.corridor_path(s_ego + 1.0, s_ego + s1)
        samples = np.stack([p2, p2 + vel], axis=1)  # (C, 2, 2)
        half = 0.5 * cc.WIDTH + self.config.radius + self.config.corridor_margin
        hit |= G.in_corridor(samples, path, half)
        if not hit.any():
            return -1
        return int(idx[hit][np.argmin(scene.dist[k][hit])])


def walker_reach(s1: float) -> float:
    """How far from the ego walkers are looked at [m], for the range ``s1`` [m]."""
    return max(s1, 10.0) + 8.0  # TF's segments reach 10 m + 5 m
