"""Walker rule: the nearest pedestrian crossing or standing on the ego's path.

TF's segment test (``geometry.walker_segments``), plus the corridor test on the
walker's position now and 1 s ahead within ``s1`` (TF never sees a standing
walker). Walkers on another level (under a viaduct the ego drives on, or above
it: more than 3 m apart in height) are ignored.

The walkers are the traffic crowd plus scenario-owned ones (mocap bodies with a
pedestrian-class geom, not in the crowd); a scenario walker counts only while it
moves (one waiting hidden for its trigger, or standing after its crossing, must
not hold the ego), its velocity taken from its positions between two steps.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.hazards import geometry as G
from sim import car_constants as cc


class WalkerRule:
    """The walker hazard (module docstring).

    State: the scenario walkers' mocap ids (per model) and their last positions.

    Args:
        config: the expert's settings (``walkers`` and ``vehicles`` groups).
    """

    def __init__(self, config: ExpertConfig) -> None:
        self.config = config.walkers
        self._ex_key = None
        self._ex_ids = np.zeros(0, dtype=int)
        self._ex_prev = None

    def _extra_ids(self, world) -> np.ndarray:
        """Mocap ids of walkers outside the traffic crowd (scenario-owned, class 4)."""
        model = world.model
        if self._ex_key == id(model):
            return self._ex_ids
        tr = world.traffic
        crowd = set(tr.pedestrian_names) if tr is not None else set()
        cls = model.geom_user[:, 0] if model.nuser_geom else np.zeros(model.ngeom)
        ids = []
        for b in range(model.nbody):
            mid = int(model.body_mocapid[b])
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b)
            if mid < 0 or name in crowd:
                continue
            g0, ng = int(model.body_geomadr[b]), int(model.body_geomnum[b])
            if ng and (cls[g0 : g0 + ng] == 4).any():
                ids.append(mid)
        self._ex_key, self._ex_ids, self._ex_prev = id(model), np.array(ids, int), None
        return self._ex_ids

    def walkers(self, world):
        """Every walker the world has: the traffic crowd plus scenario-owned ones.

        Returns:
            ``(pos (M, 3), vel (M, 2), yaw (M,), active (M,))`` or None.
        """
        tr = world.traffic
        p = None if tr is None or tr.pedestrians is None else tr.pedestrians
        crowd = None if p is None or p.n == 0 else (p.pos, p.vel, p.yaw, p.active)
        ex = self._extra_ids(world)
        if not len(ex):
            return crowd
        xpos = world.data.mocap_pos[ex].copy()  # (E, 3)
        t, prev = world.time, self._ex_prev
        vel = np.zeros((len(ex), 2))
        if prev is not None and t > prev[0]:
            vel = (xpos[:, :2] - prev[1][:, :2]) / (t - prev[0])
        self._ex_prev = (t, xpos)
        moving = np.hypot(vel[:, 0], vel[:, 1]) > 0.1
        extra = (xpos, vel, np.arctan2(vel[:, 1], vel[:, 0]), moving)
        if crowd is None:
            return extra
        return tuple(np.concatenate([a, b]) for a, b in zip(crowd, extra, strict=True))

    def hazard(self, agent, x, y, yaw, s1, s_ego, z_ego=None) -> int:
        """Index of the nearest walker to brake for, or -1.

        Args:
            agent: the ``ExpertAgent`` (world, corridor path).
            x: ego position east [m].
            y: ego position north [m].
            yaw: ego heading [rad].
            s1: look-ahead range [m].
            s_ego: ego route arc length [m].
            z_ego: the ego's height [m] (read from the world when None).
        """
        walkers = self.walkers(agent.world)
        if walkers is None:
            return -1
        pos, vel_all, yaw_all, active = walkers
        if z_ego is None:
            z_ego = float(agent.world.ego.state().position[2])
        active = active & (np.abs(pos[:, 2] - z_ego) < 3.0)
        dx, dy = pos[:, 0] - x, pos[:, 1] - y
        reach = max(s1, 10.0) + 8.0  # TF's segments reach 10 m + 5 m
        near = (dx * dx + dy * dy < reach * reach) & (
            dx * math.cos(yaw) + dy * math.sin(yaw) > -5.0
        )
        idx = np.flatnonzero(near & active)
        if len(idx) == 0:
            return -1
        dist = np.hypot(dx, dy)
        vel = vel_all[idx]
        spd = np.hypot(vel[:, 0], vel[:, 1])
        hit = G.walker_segments(np.array([x, y]), yaw, pos[idx], yaw_all[idx], spd)
        path = agent.corridor_path(s_ego + 1.0, s_ego + s1)
        samples = np.stack([pos[idx, :2], pos[idx, :2] + vel], axis=1)  # (C, 2, 2)
        half = 0.5 * cc.WIDTH + self.config.radius + self.config.corridor_margin
        hit |= G.in_corridor(samples, path, half)
        if not hit.any():
            return -1
        return int(idx[hit][np.argmin(dist[idx][hit])])
