"""Creep (never deadlock): move on slowly after a long block by a stopped vehicle.

Stopped longer than ``after`` s for a vehicle hazard only (no walker, light or
sign), that vehicle itself stopped and not held by a light, the expert ignores
vehicle hazards and creeps at ``speed`` while a box of ``box`` m ahead of its
front bumper is clear of vehicles and pedestrians (full brake otherwise);
creeping ends when the normal rules see no vehicle, the blocking vehicle moves,
or after ``max`` s.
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
        self.reset()

    def reset(self) -> None:
        """Not creeping, not stuck (a new route)."""
        self.active = False
        self._stuck = 0.0
        self._t0 = -1.0

    def step(self, agent, veh, ped, light, sign, speed, dt, t) -> int:
        """Update the stuck timer and creep state; return the vehicle hazard.

        Args:
            agent: the ``ExpertAgent`` (world).
            veh: the vehicle hazard (-1: none).
            ped: the walker hazard (-1: none).
            light: a light stops the ego.
            sign: a stop sign stops the ego.
            speed: ego speed [m/s].
            dt: control step [s].
            t: time [s].

        Returns:
            The vehicle hazard to brake for (-1 while creeping).
        """
        cfg, v = self.config, None
        tr = agent.world.traffic
        if tr is not None:
            v = tr.vehicles
        if self.active:
            moving = veh >= 0 and float(v.speed[veh]) > 0.5
            if veh < 0 or moving or t - self._t0 > cfg.max:
                self.active = False
                self._stuck = 0.0
                return veh
            return -1  # creeping: vehicle hazards are ignored (the box protects)
        blocked = veh >= 0 and not (ped >= 0 or light or sign)
        if blocked and speed < self.stop_speed:
            lane = int(v.lane[veh])
            held = tr.signals.lane_state[lane] != LightState.GREEN
            if float(v.speed[veh]) < self.stop_speed and not held:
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
        """Any vehicle or pedestrian in the box ahead of the front bumper.

        Args:
            agent: the ``ExpertAgent`` (world).
            x: ego position east [m].
            y: ego position north [m].
            yaw: ego heading [rad].
        """
        tr = agent.world.traffic
        cfg = self.config
        c, s = math.cos(yaw), math.sin(yaw)
        half_l = 0.5 * cfg.box
        off = 0.5 * cc.LENGTH + half_l
        centre = np.array([x + off * c, y + off * s])
        half_w = 0.5 * cc.WIDTH + cfg.box_margin
        v = tr.vehicles
        if (
            v.n
            and G.boxes_overlap(
                centre, yaw, half_l, half_w, v.pos, v.yaw, 0.5 * v.length, 0.5 * v.width
            )[v.active].any()
        ):
            return True
        p = tr.pedestrians
        if p is not None and p.n:
            r = p.radius
            box = G.boxes_overlap(
                centre,
                yaw,
                half_l,
                half_w,
                p.pos,
                p.yaw,
                np.full(p.n, r),
                np.full(p.n, r),
            )
            if (box & p.active).any():
                return True
        return False
