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

A static obstacle that is not an NPC vehicle (a prop, a broken-down truck, a
cone: not ``moving``, slower than 0.1 m/s) counts from ``STANDOFF`` farther,
so the ego stops about that much farther behind it, with room to pull out
around it (``policy.expert.overtake``).

``rule="tf"`` is TF's cone alone (``geometry.vehicle_cone``) over the obstacles'
centres.
"""

from __future__ import annotations

import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.hazards import geometry as G
from policy.expert.hazards.scene import box_distance
from sim import car_constants as cc

PREDICT = 1.0  # [s] a moving non-NPC obstacle also counts where it is then
STANDOFF = 4.0  # [m] a static non-NPC obstacle counts from this farther


class ObstacleRule:
    """The obstacle hazard (module docstring); stateless.

    Args:
        config: the expert's settings (``vehicles`` group).
    """

    def __init__(self, config: ExpertConfig) -> None:
        self.config = config.vehicles

    def hazard(self, agent, x, y, yaw, s1, s_ego, ignore=-1) -> int:
        """Snapshot row of the nearest obstacle to brake for (not ``ignore``), or -1.

        Args:
            agent: the ``ExpertAgent`` (its ``scene`` this step, corridor path).
            x: ego position east [m].
            y: ego position north [m].
            yaw: ego heading [rad].
            s1: look-ahead range [m].
            s_ego: ego route arc length [m].
            ignore: a snapshot row to skip (-1: none), or an array of rows.
        """
        ix = agent.scene.index
        scene = agent.scene.at((x, y, yaw), s1 + ix.max_reach + STANDOFF + 1.0)
        snap = scene.snap
        if self.config.rule == "tf":
            rows = np.flatnonzero(ix.obstacle & scene.active)
            rows = rows[~np.isin(rows, ignore)]
            hit = G.vehicle_cone(
                np.array([x, y]), yaw, s1, snap.pos[rows], snap.yaw[rows]
            )
            if not hit.any():
                return -1
            dist = np.hypot(snap.pos[rows, 0] - x, snap.pos[rows, 1] - y)
            return int(rows[np.flatnonzero(hit)[np.argmin(dist[hit])]])
        near = scene.near
        vel = snap.vel[near, :2]
        still = ~ix.traffic[near] & ~np.asarray(snap.moving)[near]
        still &= np.hypot(vel[:, 0], vel[:, 1]) < 0.1
        m = ix.obstacle[near]
        m &= scene.dist <= s1 + ix.reach[near] + np.where(still, STANDOFF, 0.0)
        m &= scene.along > ix.neg_reach[near]
        if np.any(np.asarray(ignore) >= 0):
            m &= ~np.isin(near, ignore)
        k = np.flatnonzero(m)
        if not len(k):
            return -1
        cand, cdist, cstill = near[k], scene.dist[k], still[k]
        path = agent.corridor_path(s_ego + 1.0, s_ego + s1 + 1.0)
        far = path
        if cstill.any():
            far = agent.corridor_path(s_ego + 1.0, s_ego + s1 + STANDOFF + 1.0)
        half = 0.5 * cc.WIDTH + self.config.corridor_margin
        hit = np.zeros(len(cand), dtype=bool)
        tv = ix.traffic[cand]
        if tv.any():
            r = cand[tv]
            he = snap.half_extent[r]
            samples = G.footprint_samples(
                snap.pos[r], snap.yaw[r], 2.0 * he[:, 0], 2.0 * he[:, 1]
            )
            hit[tv] = G.in_corridor(samples, path, half)
        if not tv.all() and len(far):
            r = cand[~tv]
            he, yw, pos = snap.half_extent[r], snap.yaw[r], snap.pos[r]
            d = box_distance(far, pos, yw, he)
            if len(far) > len(path):  # beyond the range only for static ones
                d[~cstill[~tv], len(path) :] = np.inf
            close = (d <= half).any(1)
            vel = snap.vel[r, :2]
            mv = np.flatnonzero(np.hypot(vel[:, 0], vel[:, 1]) > 0.1)
            if len(mv):
                ahead = pos[mv, :2] + PREDICT * vel[mv]
                later = box_distance(path, ahead, yw[mv], he[mv]) <= half
                close[mv] |= later.any(1)
            hit[~tv] = close
        if not hit.any():
            return -1
        sel = cand[hit]  # ascending rows
        return int(sel[np.argmin(cdist[hit])])
