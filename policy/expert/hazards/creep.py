"""Creep (never deadlock): move on slowly after a long block by a stopped vehicle.

Stopped longer than ``after`` s for a vehicle hazard only (no walker, light or
sign), that obstacle itself stopped and (an NPC vehicle) not held by a light,
the expert ignores obstacle hazards and creeps at ``speed`` while a box of
``box`` m ahead of its front bumper is clear of every actor of the snapshot
(obstacles by their footprint, pedestrians by at least ``walkers.radius``; full
brake otherwise); creeping ends when the normal rules see no obstacle, the
blocking one moves, or after ``max`` s.
"""

from __future__ import annotations

import math

import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.hazards import geometry as G
from sim import car_constants as cc
from sim.traffic.signals import LightState


class CreepRule:
    """The creep fallback (module docstring).

    Attributes:
        active: creeping now.

    Args:
        config: the expert's settings (``creep`` and ``approach`` groups).
    """

    def __init__(self, config: ExpertConfig) -> None:
        self.config = config.creep
        self.stop_speed = config.approach.stop_speed
        self.walker_radius = config.walkers.radius
        self.reset()

    def reset(self) -> None:
        """Not creeping, not stuck (a new route)."""
        self.active = False
        self._stuck = 0.0
        self._t0 = -1.0

    def step(self, agent, veh, ped, light, sign, speed, dt, t) -> int:
        """Update the stuck timer and creep state; return the obstacle hazard.

        Args:
            agent: the ``ExpertAgent`` (world, its ``scene`` this step).
            veh: the obstacle hazard, a snapshot row (-1: none).
            ped: the walker hazard (-1: none).
            light: a light stops the ego.
            sign: a stop sign stops the ego.
            speed: ego speed [m/s].
            dt: control step [s].
            t: time [s].

        Returns:
            The obstacle hazard to brake for (-1 while creeping).
        """
        cfg, scene, tr = self.config, agent.scene, agent.world.traffic
        if self.active:
            moving = veh >= 0 and scene.speed(veh, tr) > 0.5
            if veh < 0 or moving or t - self._t0 > cfg.max:
                self.active = False
                self._stuck = 0.0
                return veh
            return -1  # creeping: obstacle hazards are ignored (the box protects)
        blocked = veh >= 0 and not (ped >= 0 or light or sign)
        if blocked and speed < self.stop_speed:
            k = int(scene.traffic_k[veh])
            held = False
            if k >= 0 and tr is not None:
                lane = int(tr.vehicles.lane[k])
                held = scene.snap.signals.lane_state[lane] != LightState.GREEN
            if scene.speed(veh, tr) < self.stop_speed and not held:
                self._stuck += dt
            else:
                self._stuck = 0.0
        elif speed >= self.stop_speed or not blocked:
            self._stuck = 0.0
        if self._stuck > cfg.after:
            self.active = True
            self._t0 = t
            return -1
        return veh

    def blocked(self, agent, x, y, yaw) -> bool:
        """Any actor of the snapshot in the box ahead of the front bumper.

        Args:
            agent: the ``ExpertAgent`` (its ``scene`` this step).
            x: ego position east [m].
            y: ego position north [m].
            yaw: ego heading [rad].
        """
        scene, cfg = agent.scene, self.config
        c, s = math.cos(yaw), math.sin(yaw)
        half_l = 0.5 * cfg.box
        off = 0.5 * cc.LENGTH + half_l
        centre = np.array([x + off * c, y + off * s])
        half_w = 0.5 * cc.WIDTH + cfg.box_margin
        snap = scene.snap
        for rows, floor in (
            (scene.obstacles, 0.0),
            (scene.walkers, self.walker_radius),
        ):
            if not len(rows):
                continue
            he = np.maximum(snap.half_extent[rows], floor)
            hit = G.boxes_overlap(
                centre, yaw, half_l, half_w, snap.pos[rows], snap.yaw[rows],
                he[:, 0], he[:, 1],
            )  # fmt: skip
            if hit.any():
                return True
        return False
