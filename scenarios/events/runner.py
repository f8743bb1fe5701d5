"""``ScenarioEvents``: the events of one route, matched from a scenario file.

Example::

    configs = scenario_file.resolve("all", route.town)
    events = ScenarioEvents.build(dense, configs, route.town, rng, mode="adversarial")
    world = World(route.town, traffic=TrafficConfig(), mjcf_hooks=events.mjcf_hooks)
    world.reset(seed, spawn=pose)
    events.setup(world)                      # after every reset
    while ...:
        actions = events.step(world)         # before advancing
        control = events.change_control(control)   # Scenario1's noise
        world.advance([control], actions)

Matching follows the leaderboard (``RouteParser.scan_route_for_scenarios``): a
configuration applies when its trigger lies within ``MATCH_DISTANCE`` (2 m) and
``MATCH_YAW`` of a dense route point; the first such point is its trigger. Events
whose triggers lie within ``MIN_SPACING`` of each other along the route compete, and
one of them (drawn with the rng) is kept, so events never overlap; candidates that
do not fit the route (``EventNotApplicable``) give way to the next.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterable, Sequence

import numpy as np

from scenarios.events import geometry, registry
from scenarios.events.base import EventNotApplicable, EventState, ScenarioEvent
from scenarios.routes.planner import DenseRoute, road_map_for
from scenarios.scenario_file import MATCH_DISTANCE, MATCH_YAW, EventConfig

log = logging.getLogger(__name__)

MODES = ("normal", "adversarial")
MIN_SPACING = 40.0  # [m] along the route between two events' triggers
JAYWALK_PROBABILITY = (
    0.05  # adversarial mode: chance a pedestrian crosses off-crosswalk
)


def match(route: DenseRoute, config: EventConfig) -> int:
    """Index of the first route point the trigger matches, -1 if none."""
    tf = config.transform
    d = np.hypot(route.points[:, 0] - tf.x, route.points[:, 1] - tf.y)
    dz = np.abs(route.points[:, 2] - tf.z)
    dyaw = np.abs((route.yaw - tf.yaw_rad + math.pi) % (2 * math.pi) - math.pi)
    ok = (d <= MATCH_DISTANCE) & (dyaw <= math.radians(MATCH_YAW)) & (dz <= 3.0)
    hits = np.flatnonzero(ok)
    return int(hits[0]) if len(hits) else -1


class ScenarioEvents:
    """The events of a route and how they are stepped.

    Attributes:
        route: the dense route.
        events: the ``ScenarioEvent`` instances, in trigger order.
        mode: "normal" (no events, law-abiding actors) or "adversarial".
        progress: the ego's ``geometry.Progress`` along the route.
    """

    def __init__(
        self, route: DenseRoute, events: Sequence[ScenarioEvent], mode: str
    ) -> None:
        if mode not in MODES:
            raise ValueError(
                f"ScenarioEvents mode: expected one of {', '.join(MODES)}: got {mode!r}"
            )
        self.route, self.events, self.mode = route, list(events), mode
        self.progress = geometry.Progress(route)
        self._taken: set[int] = set()

    @classmethod
    def build(
        cls,
        route: DenseRoute,
        configs: Iterable[EventConfig],
        town: str,
        rng: np.random.Generator,
        mode: str = "adversarial",
    ) -> ScenarioEvents:
        """Match scenario-file configurations to a route and build the events.

        Args:
            route: the dense route (``scenarios.routes.planner``).
            configs: configurations (other towns' are ignored).
            town: the route's town.
            rng: draws the choice among competing events and each event's
                parameters.
            mode: "normal" builds no events; "adversarial" every one that fits.
        """
        if mode == "normal":
            return cls(route, [], mode)
        road_map = road_map_for(town)
        known = set(registry.names())
        cands = []
        for c in configs:
            if c.town and c.town.lower() != town.lower():
                continue
            if c.type not in known:
                log.warning("scenario type %r is not implemented: skipped", c.type)
                continue
            k = match(route, c)
            if k >= 0:
                cands.append((float(route.s_cum[k]), k, c))
        cands.sort(key=lambda e: (e[0], e[2].type))
        clusters: list[list] = []
        for cand in cands:
            if clusters and cand[0] - clusters[-1][0][0] < MIN_SPACING:
                clusters[-1].append(cand)
            else:
                clusters.append([cand])
        events: list[ScenarioEvent] = []
        for group in clusters:
            for j in rng.permutation(len(group)):
                _, k, c = group[int(j)]
                try:
                    ev = registry.load(c.type)(
                        c, route, k, road_map, rng.spawn(1)[0], uid=len(events)
                    )
                except EventNotApplicable as exc:
                    log.info("%s", exc)
                    continue
                events.append(ev)
                break
        return cls(route, events, mode)

    @property
    def mjcf_hooks(self) -> list:
        """``hook(root, road_map)`` callables for ``World(mjcf_hooks=...)``."""
        return [e.add_props for e in self.events if e.has_props]

    def setup(self, world) -> None:
        """Reset every event for a new episode; call after every ``World.reset``."""
        self._taken.clear()
        self.progress.reset(world.ego.state().position)
        if world.traffic is not None:
            veh, peds = world.traffic.vehicles, world.traffic.pedestrians
            veh.law_abiding[:] = True if self.mode == "normal" else veh.law_abiding
            if peds is not None:
                peds.allow_jaywalk = (
                    JAYWALK_PROBABILITY if self.mode == "adversarial" else 0.0
                )
        for e in self.events:
            e.setup(world, self._taken)

    def step(self, world) -> dict[str, np.ndarray]:
        """Advance every event one control step; return the merged NPC actions."""
        ego = world.ego.state()
        s = self.progress.update(ego.position)
        out: dict[str, np.ndarray] = {}
        for e in self.events:
            out.update(e.update(world, world.time, ego, s))
        return out

    def change_control(self, control):
        """The ego's control after every event's ``change_control`` (in order).

        Call after ``step`` and before ``World.advance``; the result is clipped to
        the control ranges.

        Args:
            control: the agent's ``sim.types.Control``.

        Returns:
            The ``Control`` to apply.
        """
        out = control
        for e in self.events:
            out = e.change_control(out)
        return out if out is control else out.clipped()

    @property
    def done(self) -> bool:
        """True when every event is DONE."""
        return all(e.state == EventState.DONE for e in self.events)
