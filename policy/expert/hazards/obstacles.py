"""Obstacle rule: the nearest obstacle in the route corridor ahead of the ego.

Obstacles are every actor of the world's snapshot that is not a pedestrian
(``scene``): NPC vehicles, scenario-event cars, authored props and cyclists,
other egos, static or moving, whoever owns them.

``rule="route"`` (default): TF's range ``s1 = max(10, 3 |v|)`` from the ego
centre; an obstacle counts if its footprint enters the route corridor (ego
half-width + ``corridor_margin``) ahead of the ego, instead of TF's angle cone,
which also brakes for oncoming and adjacent-lane cars on narrow roads:

* an NPC vehicle: points on its footprint's long edges and axis
  (``geometry.footprint_samples``) within the half-width of a route point;
* any other obstacle: its oriented footprint box (``scene.box_distance``, any
  size) now, and for a moving one also where it will be in ``predict`` s at
  its velocity, within the half-width of a route point.

``rule="tf"`` is TF's cone alone (``geometry.vehicle_cone``) over the obstacles'
centres.
"""

from __future__ import annotations

import math

import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.hazards import geometry as G
from policy.expert.hazards.scene import box_distance
from sim import car_constants as cc

PREDICT = 1.0  # [s] a moving non-NPC obstacle also counts where it is then


class ObstacleRule:
    """The obstacle hazard (module docstring); stateless.

    Args:
        config: the expert's settings (``vehicles`` group).
    """

    def __init__(self, config: ExpertConfig) -> None:
        self.config = config.vehicles

    def hazard(self, agent, x, y, yaw, s1, s_ego, ignore: int = -1) -> int:
        """Snapshot row of the nearest obstacle to brake for (not ``ignore``), or -1.

        Args:
            agent: the ``ExpertAgent`` (its ``scene`` this step, corridor path).
            x: ego position east [m].
            y: ego position north [m].
            yaw: ego heading [rad].
            s1: look-ahead range [m].
            s_ego: ego route arc length [m].
            ignore: a snapshot row to skip (-1: none).
        """
        scene = agent.scene
        rows = scene.obstacles
        if not len(rows):
            return -1
        snap = scene.snap
        pos = snap.pos[rows]
        dx, dy = pos[:, 0] - x, pos[:, 1] - y
        dist = np.hypot(dx, dy)
        if self.config.rule == "tf":
            hit = G.vehicle_cone(np.array([x, y]), yaw, s1, pos, snap.yaw[rows])
            hit &= rows != ignore
            if not hit.any():
                return -1
            return int(rows[np.flatnonzero(hit)[np.argmin(dist[hit])]])
        along = dx * math.cos(yaw) + dy * math.sin(yaw)
        npc = scene.is_traffic[rows]
        reach = np.where(npc, 0.0, snap.half_extent[rows, 0])
        cand = np.flatnonzero(
            (dist <= s1 + reach) & (along > -reach) & (rows != ignore)
        )
        if not len(cand):
            return -1
        path = agent.corridor_path(s_ego + 1.0, s_ego + s1 + 1.0)
        half = 0.5 * cc.WIDTH + self.config.corridor_margin
        hit = np.zeros(len(cand), dtype=bool)
        tv = npc[cand]
        if tv.any():
            c = cand[tv]
            r = rows[c]
            he = snap.half_extent[r]
            samples = G.footprint_samples(
                pos[c], snap.yaw[r], 2.0 * he[:, 0], 2.0 * he[:, 1]
            )
            hit[tv] = G.in_corridor(samples, path, half)
        if (~tv).any() and len(path):
            c = cand[~tv]
            r = rows[c]
            he, yw = snap.half_extent[r], snap.yaw[r]
            near = (box_distance(path, pos[c], yw, he) <= half).any(1)
            vel = snap.vel[r, :2]
            mv = np.flatnonzero(np.hypot(vel[:, 0], vel[:, 1]) > 0.1)
            if len(mv):
                ahead = pos[c[mv], :2] + PREDICT * vel[mv]
                later = box_distance(path, ahead, yw[mv], he[mv]) <= half
                near[mv] |= later.any(1)
            hit[~tv] = near
        sel = cand[hit]  # ascending rows, as before
        if not len(sel):
            return -1
        return int(rows[sel[np.argmin(dist[sel])]])
