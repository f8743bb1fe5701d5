"""Vehicle rule: the nearest vehicle in the route corridor ahead of the ego.

``rule="route"`` (default): TF's range ``s1 = max(10, 3 |v|)`` from the ego
centre, but a vehicle counts if its footprint enters the route corridor (ego
half-width + ``corridor_margin``) ahead of the ego, instead of TF's angle cone,
which also brakes for oncoming and adjacent-lane cars on narrow roads.
``rule="tf"`` is TF's cone alone (``geometry.vehicle_cone``).
"""

from __future__ import annotations

import math

import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.hazards import geometry as G
from sim import car_constants as cc


class VehicleRule:
    """The vehicle hazard (module docstring); stateless.

    Args:
        config: the expert's settings (``vehicles`` group).
    """

    def __init__(self, config: ExpertConfig) -> None:
        self.config = config.vehicles

    def hazard(self, agent, x, y, yaw, s1, s_ego, ignore: int = -1) -> int:
        """Index of the nearest vehicle to brake for (not ``ignore``), or -1.

        Args:
            agent: the ``ExpertAgent`` (world, corridor path).
            x: ego position east [m].
            y: ego position north [m].
            yaw: ego heading [rad].
            s1: look-ahead range [m].
            s_ego: ego route arc length [m].
            ignore: a vehicle index to skip (-1: none).
        """
        tr = agent.world.traffic
        if tr is None or tr.vehicles.n == 0:
            return -1
        v = tr.vehicles
        pos = v.pos
        dx, dy = pos[:, 0] - x, pos[:, 1] - y
        dist = np.hypot(dx, dy)
        if self.config.rule == "tf":
            hit = G.vehicle_cone(np.array([x, y]), yaw, s1, pos, v.yaw, v.active)
            hit[ignore] = hit[ignore] and ignore < 0
        else:
            ahead = dx * math.cos(yaw) + dy * math.sin(yaw) > 0.0
            cand = np.flatnonzero(v.active & (dist <= s1) & ahead)
            cand = cand[cand != ignore]
            if not len(cand):
                return -1
            path = agent.corridor_path(s_ego + 1.0, s_ego + s1 + 1.0)
            samples = G.footprint_samples(
                pos[cand], v.yaw[cand], v.length[cand], v.width[cand]
            )
            half = 0.5 * cc.WIDTH + self.config.corridor_margin
            sel = cand[G.in_corridor(samples, path, half)]  # ascending, as hit's
            if not len(sel):
                return -1
            return int(sel[np.argmin(dist[sel])])
        if not hit.any():
            return -1
        return int(np.flatnonzero(hit)[np.argmin(dist[hit])])
