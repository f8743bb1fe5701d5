"""Generate the ``<town>_all_scenarios.json`` files: event triggers along every route.

As CARLA's ``town05_all_scenarios.json`` lists trigger points along the towns' roads,
these files list, for every town with routes, where each registered event can
happen on some route of its route sets (``scenarios.routes.route_sets``):

* junction events (``JUNCTION_TYPES``: ``DoubleGreen``, ``Scenario4``, 7, 8, 9 and
  10): on every incoming lane a route drives into a junction, ``JUNCTION_TRIGGER``
  metres before the lane's end, for each type that fits at least one route through
  it (``other_actors`` give the approach of the crossing NPC);
* straight-road events (``STRAIGHT_TYPES``: ``Scenario1``, 2, 3, 5 and 6): on every
  road lane a route drives, every ``STRAIGHT_SPACING`` metres from
  ``STRAIGHT_FIRST``, each type that fits the route there.

Every type a route passes a fitting trigger of is thus in the file; at one trigger
position (several types) the leaderboard draws one per route, as CARLA does.

Positions are lane-based, so routes sharing a road share its triggers; the output is
deterministic. Regenerate with ``python -m scenarios generate-scenarios``.
"""

from __future__ import annotations

import numpy as np

from scenarios import scenario_file
from scenarios.events import geometry, registry
from scenarios.events.base import EventNotApplicable
from scenarios.events.runner import match
from scenarios.routes import route_sets
from scenarios.routes.planner import DenseRoute, plan_route, road_map_for
from scenarios.routes.route_file import read_routes
from scenarios.scenario_file import EventConfig, Transform
from worlds.roadmap import RoadMap

JUNCTION_TRIGGER = 18.0  # [m] before the incoming lane's end
STRAIGHT_FIRST = 12.0  # [m] from a lane's start to its first straight-road trigger
STRAIGHT_SPACING = 70.0  # [m] between straight-road triggers on a lane
JUNCTION_TYPES = (
    "DoubleGreen",
    "Scenario4",
    "Scenario7",
    "Scenario8",
    "Scenario9",
    "Scenario10",
)
STRAIGHT_TYPES = ("Scenario3", "Scenario2", "Scenario1", "Scenario5", "Scenario6")


def _pose(road_map: RoadMap, lane: int, s: float) -> Transform:
    ln = road_map.lanes[lane]
    p = ln.position_at(s)
    yaw = float(np.degrees(ln.heading_at(s)))
    return Transform(float(p[0]), float(p[1]), float(p[2]), yaw, 0.0)


def fit_config(
    kind: str, tf: Transform, route: DenseRoute, road_map: RoadMap, town: str
) -> EventConfig | None:
    """The configuration of event ``kind`` triggered at ``tf`` if it fits ``route``.

    Returns:
        The configuration (rounded as written, with ``other_actors`` for the
        junction events), or None when the trigger is off the route or the event
        does not fit there.
    """
    cfg = EventConfig(kind, tf, (), town)
    k = match(route, cfg)
    if k < 0:
        return None
    try:
        ev = registry.load(kind)(cfg, route, k, road_map, np.random.default_rng(0))
    except EventNotApplicable:
        return None
    other = getattr(ev, "other_actor_transforms", None)
    actors = ()
    if other is not None:
        actors = tuple((side, tuple(map(_rounded, ts))) for side, ts in other().items())
    return EventConfig(kind, _rounded(tf), actors, town)


def _rounded(tf: Transform) -> Transform:
    d = tf.to_json()
    return Transform(d["x"], d["y"], d["z"], d["yaw"], d["pitch"])


def route_candidates(
    route: DenseRoute, road_map: RoadMap, town: str
) -> list[EventConfig]:
    """Event configurations that fit one dense route, in route order."""
    lanes = road_map.lanes
    out: list[EventConfig] = []
    for e in geometry.junction_entries(route, road_map):
        ln = lanes[e.incoming]
        tf = _pose(road_map, e.incoming, max(ln.length - JUNCTION_TRIGGER, 1.0))
        for kind in JUNCTION_TYPES:
            cfg = fit_config(kind, tf, route, road_map, town)
            if cfg is not None:
                out.append(cfg)
    seen: list[int] = []
    for lid in route.lanes:
        lid = int(lid)
        if lid in seen or lanes[lid].junction_id >= 0:
            continue
        seen.append(lid)
        n = (
            int(max(0.0, lanes[lid].length - STRAIGHT_FIRST - 5.0) // STRAIGHT_SPACING)
            + 1
        )
        for m in range(n):
            s = STRAIGHT_FIRST + m * STRAIGHT_SPACING
            if s > lanes[lid].length - 5.0:
                break
            tf = _pose(road_map, lid, s)
            for kind in STRAIGHT_TYPES:
                cfg = fit_config(kind, tf, route, road_map, town)
                if cfg is not None:
                    out.append(cfg)
    return out


def town_routes(town: str) -> list[DenseRoute]:
    """Dense routes of every route set of a town (the smoke set for Tiny)."""
    out = []
    for t, _, fname in route_sets.all_files():
        if t == town:
            out.extend(plan_route(r) for r in read_routes(route_sets.DATA_DIR / fname))
    return out


def generate_town(town: str) -> list[EventConfig]:
    """Every configuration of a town, deduplicated (first occurrence kept)."""
    road_map = road_map_for(town)
    out: dict[tuple, EventConfig] = {}
    for route in town_routes(town):
        for c in route_candidates(route, road_map, town):
            key = (c.type, c.transform.x, c.transform.y, c.transform.yaw)
            out.setdefault(key, c)
    return list(out.values())


def towns_with_routes() -> list[str]:
    """Towns that have routes files, in catalogue order."""
    seen: list[str] = []
    for t, _, _ in route_sets.all_files():
        if t not in seen:
            seen.append(t)
    return seen


def generate(towns: list[str] | None = None, write: bool = True) -> dict[str, list]:
    """Generate (and write) the files of ``towns`` (default: all with routes).

    Returns:
        ``{town: configurations}``.
    """
    out = {}
    for town in towns or towns_with_routes():
        configs = generate_town(town)
        if write:
            scenario_file.write(scenario_file.all_file(town), configs)
        out[town] = configs
    return out
