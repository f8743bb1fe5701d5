"""The route task's observation: a BEV raster and a measurement vector.

Shared by the route environments and the leaderboard's ``rl`` agent, so a policy
sees the same arrays in training and in ``leaderboard run``.

``"bev"``: ``(7, H, W)`` uint8 (``sim.bev.CHANNELS``), ego-centred, forward up.

``"measurements"``: ``(MEASUREMENTS,)`` float32:

====  =======================================================================
 0    speed / 10 [10 m/s]
 1    steering angle [rad]
 2-4  the previous control: steer, throttle, brake
 5-14 five route points 4, 8, ..., 20 m ahead of the route index, in the ego
      frame (x forward, y left) / 20 m (the last point once past the end)
====  =======================================================================
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from sim.bev import CHANNELS, BevConfig, BevRenderer, world_actors

ROUTE_AHEAD = (4, 8, 12, 16, 20)  # [m] (dense route points are 1 m apart)
MEASUREMENTS = 5 + 2 * len(ROUTE_AHEAD)


def observation_space(bev: BevConfig | None) -> spaces.Dict:
    """The ``Dict`` space: ``"bev"`` (omitted when ``bev`` is None), measurements."""
    d: dict[str, spaces.Space] = {}
    if bev is not None:
        d["bev"] = spaces.Box(0, 255, (len(CHANNELS), bev.size, bev.size), np.uint8)
    d["measurements"] = spaces.Box(-np.inf, np.inf, (MEASUREMENTS,), np.float32)
    return spaces.Dict(d)


class RouteObservation:
    """Builds one ego's observation on its dense route.

    Args:
        road_map: the town's road map.
        route: the dense route (``scenarios.routes.planner.DenseRoute``).
        bev: raster geometry, or None for measurements only.
    """

    def __init__(self, road_map, route, bev: BevConfig | None = None) -> None:
        self.route = route
        self.points = np.asarray(route.points, dtype=np.float64)
        self.renderer = BevRenderer(road_map, bev) if bev is not None else None
        self.bev = bev

    def reset(self) -> None:
        """A new episode on the route."""
        if self.renderer is not None:
            self.renderer.reset()

    def measurements(self, state, route_index: int, last_control) -> np.ndarray:
        """The ``(MEASUREMENTS,)`` float32 vector (see the module docstring)."""
        m = np.zeros(MEASUREMENTS, np.float32)
        m[0] = state.speed / 10.0
        m[1] = state.steer_angle
        m[2:5] = last_control
        n = len(self.points)
        idx = np.minimum(int(max(route_index, 0)) + np.array(ROUTE_AHEAD), n - 1)
        d = self.points[idx, :2] - state.position[:2]
        c, s = np.cos(state.yaw), np.sin(state.yaw)
        m[5::2] = (d[:, 0] * c + d[:, 1] * s) / 20.0
        m[6::2] = (-d[:, 0] * s + d[:, 1] * c) / 20.0
        return m

    def __call__(
        self, world, state, route_index: int, last_control, ego_index: int = 0
    ) -> dict[str, np.ndarray]:
        """The observation after a step.

        Args:
            world: the ``sim.world.World``.
            state: the ego's ``VehicleState``.
            route_index: dense-route index passed so far.
            last_control: ``(3,)`` the control just applied (steer, throttle, brake).
            ego_index: which ego (other egos show as vehicles).
        """
        out = {}
        if self.renderer is not None:
            veh, wlk = world_actors(world)
            others = [e.state() for i, e in enumerate(world.egos) if i != ego_index]
            if others:
                from sim import car_constants as cc

                extra = np.array(
                    [
                        [o.position[0], o.position[1], o.yaw, cc.LENGTH, cc.WIDTH]
                        for o in others
                    ]
                )
                veh = np.concatenate([veh, extra])
            self.renderer.push(veh, wlk)
            k = int(max(route_index, 0))
            ahead = self.points[k : k + self.bev.route_points, :2]
            lights = world.actors().signals.state if world.traffic is not None else None
            out["bev"] = self.renderer.render(
                state.position[:2], state.yaw, ahead, lights
            )
        out["measurements"] = self.measurements(state, route_index, last_control)
        return out
