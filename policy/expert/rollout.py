"""Drive the expert along a route in a World: a quick closed-loop check.

Not the leaderboard (``leaderboard/`` judges with its criteria); this is the
expert's own measurement for tests and reports: completion, time, contacts and
red lights crossed, and the agent's per-step cost.

Example::

    world = World("Tiny", traffic=TrafficConfig())
    result = drive_route(world, planner.plan_route(route), seed=0)
    result.completed, result.collisions, result.red_lights
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from policy.expert.config import ExpertConfig
from policy.expert.expert import ExpertAgent
from sim import car_constants as cc
from sim.types import Pose2D
from worlds.semantics import SemanticClass

_DRIVABLE = {
    int(SemanticClass.ROAD),
    int(SemanticClass.ROAD_LINE),
    int(SemanticClass.GROUND),
    int(SemanticClass.BRIDGE),
    int(SemanticClass.SIDEWALK),
    int(SemanticClass.TERRAIN),
}


@dataclass(frozen=True)
class DriveResult:
    """What one drive measured.

    Attributes:
        completed: the ego reached the last route point (within 2 m of it, or its
            route index at the end).
        completion: share of the dense route passed [0, 1].
        sim_time: simulated time [s]; steps: control steps.
        timeout: the route's time budget ``int(0.8 s/m x length + 5)`` [s].
        wall_time: wall-clock time of the whole loop [s].
        agent_ms: median wall time of ``run_step`` [ms]; agent_ms_p95: 95th pct.
        collisions: ``((step, other geom, class), ...)``, one per new contact
            (a geom touched again after 5 s counts again).
        red_lights: ``((step, light id), ...)``: the ego's rear crossed a stop line
            of its route while that light was red.
        red_fronts: the same for the front bumper (stricter).
    """

    completed: bool
    completion: float
    sim_time: float
    steps: int
    timeout: float
    wall_time: float
    agent_ms: float
    agent_ms_p95: float
    collisions: tuple
    red_lights: tuple
    red_fronts: tuple


def route_start_pose(route) -> Pose2D:
    """Spawn pose at the first dense route point, along the route."""
    p = route.points[0]
    return Pose2D(float(p[0]), float(p[1]), float(route.yaw[0]), float(p[2]))


def drive_route(
    world,
    route,
    seed: int = 0,
    agent: ExpertAgent | None = None,
    config: ExpertConfig | None = None,
    max_time: float | None = None,
    callback=None,
    setup=None,
    npc_actions=None,
) -> DriveResult:
    """Reset the world at the route start and drive the expert to the end.

    Args:
        world: a ``sim.world.World``.
        route: ``scenarios.routes.planner.DenseRoute``.
        seed: episode seed (traffic).
        agent: an expert to use (a new one otherwise).
        config: settings of the new expert.
        max_time: stop after this much simulated time [s] (default: the timeout).
        callback: ``callback(step, agent, world)`` after each step (tests).
        setup: ``setup(world)`` after the reset, before the first step (place
            actors, override lights).
        npc_actions: per-step actor overrides for ``World.advance``: a dict, or
            ``npc_actions(step, world) -> dict | None``.

    Returns:
        The ``DriveResult``.
    """
    world.reset(seed=seed, spawn=route_start_pose(route))
    if setup is not None:
        setup(world)
    agent = agent or ExpertAgent(config=config)
    agent.set_world(world)
    agent.set_route(route)
    agent.set_global_plan(
        world.road_map.geo.to_geodetic(route.points).tolist(),
        [
            ((*p, h), int(o))
            for p, h, o in zip(route.points, route.yaw, route.options, strict=True)
        ],
    )
    timeout = float(int(0.8 * route.length + 5.0))
    limit = timeout if max_time is None else max_time
    goal = route.points[-1, :2]
    n = len(route.points)
    agent_t: list[float] = []
    collisions, reds, red_fronts = [], [], []
    last_touch: dict[int, float] = {}
    prev_s = None
    step = 0
    t0 = time.perf_counter()
    completed = False
    best_idx = 0
    while world.time < limit:
        a = time.perf_counter()
        control = agent.run_step({}, world.time)
        agent_t.append(time.perf_counter() - a)
        acts = npc_actions(step, world) if callable(npc_actions) else npc_actions
        world.advance([control], acts)
        step += 1
        if callback is not None:
            callback(step, agent, world)
        for geom, cls in world.ego.contacts().tolist():
            if cls in _DRIVABLE:
                continue
            if world.time - last_touch.get(geom, -math.inf) > 5.0:
                collisions.append((step, int(geom), int(cls)))
            last_touch[geom] = world.time
        s_now = agent._localise(*world.ego.state().position[:2])
        ev = agent._events
        if prev_s is not None and world.traffic is not None and len(ev.light_id):
            st = world.traffic.signals.states
            for off, out in ((-0.5 * cc.LENGTH, reds), (0.5 * cc.LENGTH, red_fronts)):
                crossed = (ev.light_s > prev_s + off) & (ev.light_s <= s_now + off)
                for k in np.flatnonzero(crossed):
                    if st[ev.light_id[k]] == 0:
                        out.append((step, int(ev.light_id[k])))
        prev_s = s_now
        best_idx = max(best_idx, agent._idx)
        pos = world.ego.state().position[:2]
        if best_idx >= n - 1 or (
            best_idx >= n - 5 and float(np.hypot(*(pos - goal))) < 2.0
        ):
            completed = True
            break
    wall = time.perf_counter() - t0
    ms = np.asarray(agent_t) * 1e3
    return DriveResult(
        completed=completed,
        completion=min(1.0, (best_idx + 1) / n) if completed else best_idx / n,
        sim_time=world.time,
        steps=step,
        timeout=timeout,
        wall_time=wall,
        agent_ms=float(np.median(ms)) if len(ms) else 0.0,
        agent_ms_p95=float(np.percentile(ms, 95)) if len(ms) else 0.0,
        collisions=tuple(collisions),
        red_lights=tuple(reds),
        red_fronts=tuple(red_fronts),
    )
