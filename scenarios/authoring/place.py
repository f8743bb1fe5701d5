"""Resolve a scenario placement on a town's road map into a world pose."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from scenarios.authoring.meta import Placement
from scenarios.problems import Problem
from worlds.dressing.surfaces import ROAD_Z
from worlds.errors import MjtownError
from worlds.roadmap import RoadMap

MAX_NEAREST = 10.0  # [m] a "nearest" point farther than this from any lane fails
ROUTES_DIR = Path(__file__).resolve().parents[1] / "data" / "routes"


class PlacementError(MjtownError, ValueError):
    """A placement that does not land on the road map; carries a ``Problem``."""

    def __init__(self, problem: Problem) -> None:
        super().__init__(str(problem))
        self.problem = problem


def _fail(file: str, p: Placement, key: str, message: str, fix: str) -> PlacementError:
    return PlacementError(
        Problem(file, p.line, f"metadata placement.{key}", message, fix)
    )


def _on_lane(road_map: RoadMap, lane_id: int, s: float, p: Placement, file: str):
    """Walk ``s`` metres along the lane (into first successors past its end)."""
    lane = road_map.lanes[lane_id]
    hops = 0
    while s > lane.length and lane.successors and hops < 20:
        s -= lane.length
        lane = road_map.lanes[lane.successors[0]]
        hops += 1
    if s < 0.0 or s > lane.length + 1e-6:
        raise _fail(
            file,
            p,
            "s",
            f"s = {p.s:g} m leaves lane {lane_id} (length "
            f"{road_map.lanes[lane_id].length:.1f} m"
            f" in {road_map.town}) with no lane to continue on",
            f"give s between 0 and {lane.length:.1f}",
        )
    return lane, s


def resolve(
    p: Placement,
    road_map: RoadMap,
    file: str = "<scenario>",
    base_dir: Path | None = None,
) -> tuple[tuple[float, float, float, float], int]:
    """World pose of the placement frame.

    Args:
        p: the placement.
        road_map: the town.
        file: scenario file name, for messages.
        base_dir: directory of the scenario file (routes files may be relative).

    Returns:
        ``((x, y, z, yaw), lane_id)``: metres and radians; the lane the frame
        origin was placed on (-1 for a pose). ``z`` is the road surface, ``ROAD_Z``
        above the lane's centre line (a pose's explicit ``z`` is kept as given).

    Raises:
        PlacementError: the placement does not land on this road map.
    """
    if p.kind == "pose":
        lane_id, s, r = road_map.locate((p.x, p.y))
        z = p.z
        if z is None:
            z = (
                float(road_map.lanes[lane_id].position_at(s)[2]) + ROAD_Z
                if lane_id >= 0 and abs(r) < MAX_NEAREST
                else 0.0
            )
        return (p.x, p.y, float(z), math.radians(p.yaw)), -1
    if p.kind == "route":
        return _resolve_route(p, road_map, file, base_dir)
    if p.kind == "lane":
        if not 0 <= p.lane < len(road_map.lanes):
            raise _fail(
                file,
                p,
                "lane",
                f"expected a lane id below {len(road_map.lanes)} in {road_map.town}: "
                f"got {p.lane}",
                '"lane": "nearest" with x, y finds a lane by position',
            )
        lane, s = _on_lane(road_map, p.lane, p.s, p, file)
    else:
        heading = None if p.heading is None else math.radians(p.heading)
        lane_id, s0, r = road_map.locate((p.x, p.y), heading)
        if lane_id < 0 or abs(r) > MAX_NEAREST:
            raise _fail(
                file,
                p,
                "x",
                f"expected a lane within {MAX_NEAREST:.0f} m of ({p.x:.2f}, "
                f"{p.y:.2f}) in {road_map.town}: got none",
                "move x, y onto a road",
            )
        lane, s = _on_lane(road_map, lane_id, s0 + p.s, p, file)
    return _frame(lane.position_at(s), float(lane.heading_at(s)), p), lane.id


def _frame(
    xyz: np.ndarray, heading: float, p: Placement
) -> tuple[float, float, float, float]:
    x = float(xyz[0]) - math.sin(heading) * p.offset
    y = float(xyz[1]) + math.cos(heading) * p.offset
    return (x, y, float(xyz[2]) + ROAD_Z, heading + math.radians(p.yaw))


def _resolve_route(p: Placement, road_map: RoadMap, file: str, base_dir: Path | None):
    dense = route_of(p, road_map, file, base_dir)
    if not 0.0 <= p.s <= dense.length:
        raise _fail(
            file,
            p,
            "s",
            f"expected s within the route's {dense.length:.1f} m: got {p.s:g}",
            f"give s between 0 and {dense.length:.0f}",
        )
    i = int(np.clip(np.searchsorted(dense.s_cum, p.s), 0, len(dense) - 1))
    return _frame(dense.points[i], float(dense.yaw[i]), p), int(dense.lanes[i])


def route_of(p: Placement, road_map: RoadMap, file: str = "<scenario>", base_dir=None):
    """The dense route a "route" placement names, planned on ``road_map``.

    Returns a ``scenarios.routes.planner.DenseRoute``.

    Raises:
        PlacementError: no such routes file or route, another town, or unplannable.
    """
    from scenarios.routes.planner import GlobalRoutePlanner, RoutePlanningError
    from scenarios.routes.route_file import RouteFileError, read_routes

    cands = [Path(p.route)] if Path(p.route).is_absolute() else []
    if base_dir is not None:
        cands.append(base_dir / p.route)
    cands.append(ROUTES_DIR / p.route)
    path = next((c for c in cands if c.is_file()), None)
    if path is None:
        raise _fail(
            file,
            p,
            "route",
            f"no routes file {p.route!r} (looked in "
            f"{', '.join(str(c.parent) for c in cands)})",
            "name a file of scenarios/data/routes or one beside the scenario",
        )
    try:
        routes = {r.id: r for r in read_routes(path)}
    except RouteFileError as exc:
        raise _fail(
            file,
            p,
            "route",
            f"unreadable routes file: {exc}",
            "lint it with python -m scenarios check",
        ) from exc
    route = routes.get(p.route_id)
    if route is None:
        raise _fail(
            file,
            p,
            "id",
            f"no route {p.route_id} in {path.name}: expected one of "
            f"{sorted(routes)[:10]}",
            "give an id of that file",
        )
    if route.town != road_map.town:
        raise _fail(
            file,
            p,
            "route",
            f"route {p.route_id} is in {route.town}: the world is {road_map.town}",
            "use a route of this town",
        )
    try:
        dense = GlobalRoutePlanner(road_map).plan(route.waypoints, route.yaw)
    except RoutePlanningError as exc:
        raise _fail(
            file,
            p,
            "route",
            f"route {p.route_id} cannot be planned: {exc}",
            "fix the routes file",
        ) from exc
    return dense


def unreachable_triggers(
    meta, pose: tuple, road_map: RoadMap, file: str, base_dir=None
) -> list[Problem]:
    """Distance triggers that can never fire, one problem each.

    An ego drives on lane centre lines (on its route's, for a "route" placement):
    a trigger point farther than its ``distance`` from all of them never fires.

    Args:
        meta: the scenario's ``Meta``.
        pose: the resolved placement frame ``(x, y, z, yaw)`` [m, rad].
        road_map: the town.
        file: the scenario file, for messages.
        base_dir: its directory (a routes file may lie beside it).
    """
    x, y, _, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    p = meta.placement
    route = None
    if p.kind == "route":
        route = route_of(p, road_map, file, base_dir).points[:, :2]
    out = []
    for i, a in enumerate(meta.actors):
        t = a.trigger
        if t.kind != "distance":
            continue
        px, py = t.point
        xy = np.array([x + c * px - s * py, y + s * px + c * py])
        if route is not None:
            d = float(np.min(np.linalg.norm(route - xy, axis=1)))
            where = f"route {p.route_id} of {p.route}"
        else:
            d = abs(road_map.locate(xy)[2])
            where = "every lane centre line"
        if d > t.distance:
            out.append(
                Problem(
                    file,
                    a.line,
                    f"metadata actors[{i}].trigger",
                    f"a trigger that can never fire: its point is {d:.1f} m from "
                    f"{where}, beyond its distance {t.distance:g} m",
                    "move the point towards where the ego drives or raise distance",
                )
            )
    return out
