"""Global route planner: A* on the lane graph, dense 1 m routes with RoadOptions.

The equivalent of CARLA's ``GlobalRoutePlanner`` (``hop_resolution=1.0``) and the
leaderboard's ``interpolate_trajectory`` / ``downsample_route``, on a
``worlds.roadmap.RoadMap``.

Graph: nodes are *stations* (a lane and an arc length on it). Edges follow a lane
to its next station (cost = distance), continue from a lane's end to each successor
(cost 0), and change lanes to the left or right neighbour of a non-junction lane
(cost = lateral jump + ``lane_change_cost``). Lane changes are needed on the
highways: Town04 and Town06 are strongly connected only with them.

Coordinates are the mjtown world frame (x east, y north, z up, right-handed);
yaw is radians counter-clockwise from +x.
"""

from __future__ import annotations

import enum
import functools
import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from worlds.errors import SimError
from worlds.roadmap import Lane, RoadMap

HOP_RESOLUTION = 1.0  # [m] spacing of dense route points, as CARLA's planner
LANE_CHANGE_COST = 30.0  # [m] extra cost of one lane change
LANE_CHANGE_SPACING = 10.0  # [m] between stations where a lane change may start
LANE_CHANGE_MARGIN = 10.0  # [m] no lane change this close to a lane's ends
MAX_SNAP_DISTANCE = 10.0  # [m] a keypoint farther than this from any lane fails
_GRID = 8.0  # [m] cell of the lane lookup grid


class RoutePlanningError(SimError, ValueError):
    """A keypoint that matches no lane, or two keypoints with no path between."""


class RoadOption(enum.IntEnum):
    """CARLA's ``RoadOption`` (agents/navigation/local_planner.py), same values."""

    VOID = -1
    LEFT = 1
    RIGHT = 2
    STRAIGHT = 3
    LANEFOLLOW = 4
    CHANGELANELEFT = 5
    CHANGELANERIGHT = 6


_TURN_OPTION = {
    "left": RoadOption.LEFT,
    "right": RoadOption.RIGHT,
    "straight": RoadOption.STRAIGHT,
}


def lane_option(lane: Lane) -> RoadOption:
    """The RoadOption of driving along ``lane``: its turn in a junction, else follow."""
    if lane.junction_id >= 0:
        return _TURN_OPTION.get(lane.turn, RoadOption.STRAIGHT)
    return RoadOption.LANEFOLLOW


@dataclass(frozen=True)
class Piece:
    """A stretch of one lane on a route.

    Attributes:
        lane: lane id.
        s0: start arc length on the lane [m].
        s1: end arc length [m], ``s1 >= s0``.
        change: ``RoadOption.CHANGELANE*`` if a lane change jumps onto this piece
            from the previous one, else ``RoadOption.VOID``.
    """

    lane: int
    s0: float
    s1: float
    change: RoadOption = RoadOption.VOID


@dataclass(frozen=True, eq=False)
class DenseRoute:
    """A route densified at 1 m, as the leaderboard's ``interpolate_trajectory``.

    Attributes:
        points: ``(N, 3)`` float64 [m] on lane centre lines.
        yaw: ``(N,)`` float64 [rad], the lane heading at each point.
        options: ``(N,)`` int64 ``RoadOption`` values.
        lanes: ``(N,)`` int64 lane id of each point.
        s_cum: ``(N,)`` float64 [m] cumulative 3D distance from the first point.
        pieces: the lane stretches the route drives, in order.
    """

    points: np.ndarray
    yaw: np.ndarray
    options: np.ndarray
    lanes: np.ndarray
    s_cum: np.ndarray
    pieces: tuple[Piece, ...] = ()

    @property
    def length(self) -> float:
        """Total 3D length [m] (CARLA's accumulated route length)."""
        return float(self.s_cum[-1]) if len(self.s_cum) else 0.0

    def __len__(self) -> int:
        return len(self.points)

    def as_pairs(self) -> list[tuple[tuple[float, float, float, float], RoadOption]]:
        """``[((x, y, z, yaw), RoadOption), ...]`` as CARLA's ``trace_route``."""
        return [
            ((float(p[0]), float(p[1]), float(p[2]), float(h)), RoadOption(int(o)))
            for p, h, o in zip(self.points, self.yaw, self.options, strict=True)
        ]

    def downsample(self, min_distance: float = 50.0) -> np.ndarray:
        """Indices of the plan the agent sees (CARLA's ``downsample_route``).

        A point at every RoadOption change (including the return to lane following
        after a lane change, which CARLA skips) and at every lane-change point, a
        point whenever more than ``min_distance`` [m] were driven since the last
        kept one, and the last point.

        Returns:
            ``(M,)`` int64 increasing indices into ``points``.
        """
        keep: list[int] = []
        dist = 0.0
        prev = None
        step = np.diff(self.s_cum, prepend=self.s_cum[:1])
        change = (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT)
        n = len(self.options)
        for i in range(n):
            opt = int(self.options[i])
            if opt in change or opt != prev or dist > min_distance or i == n - 1:
                keep.append(i)
                dist = 0.0
            else:
                dist += float(step[i])
            prev = opt
        return np.asarray(keep, dtype=np.int64)


class GlobalRoutePlanner:
    """A* route planning on a town's lane graph.

    Example::

        grp = GlobalRoutePlanner(catalog.load_roadmap("Town05"))
        route = grp.plan([(x0, y0, z0), (x1, y1, z1), (x2, y2, z2)])
        route.points, route.options, route.length

    Args:
        road_map: the town's road map.
        lane_change_cost: extra cost of one lane change [m].
        hop_resolution: spacing of dense points [m].
    """

    def __init__(
        self,
        road_map: RoadMap,
        lane_change_cost: float = LANE_CHANGE_COST,
        hop_resolution: float = HOP_RESOLUTION,
    ) -> None:
        self.road_map = road_map
        self.lane_change_cost = float(lane_change_cost)
        self.hop = float(hop_resolution)
        self._build()

    # -- graph -------------------------------------------------------------------

    def _build(self) -> None:
        lanes = self.road_map.lanes
        stations: list[set[float]] = [{0.0, ln.length} for ln in lanes]
        departures: list[list[float]] = [[] for _ in lanes]
        for ln in lanes:
            if ln.junction_id >= 0 or (ln.left < 0 and ln.right < 0):
                continue
            lo, hi = LANE_CHANGE_MARGIN, ln.length - LANE_CHANGE_MARGIN
            if hi - lo < LANE_CHANGE_SPACING:
                deps = [0.5 * ln.length]
            else:
                deps = list(np.arange(lo, hi + 1e-9, LANE_CHANGE_SPACING))
            departures[ln.id] = [round(float(s), 3) for s in deps]
            stations[ln.id].update(departures[ln.id])
        # landing points on the neighbours
        changes: list[tuple[int, float, int, float, float, RoadOption]] = []
        for ln in lanes:
            for nb, opt in (
                (ln.left, RoadOption.CHANGELANELEFT),
                (ln.right, RoadOption.CHANGELANERIGHT),
            ):
                if nb < 0 or lanes[nb].junction_id >= 0:
                    continue
                other = lanes[nb]
                for s in departures[ln.id]:
                    p = ln.position_at(s)
                    sb, rb = other.local_coordinates(p[:2])
                    gap = 0.5 * (ln.width + other.width)
                    if not (0.5 * gap < abs(rb) < 1.5 * gap):
                        continue  # the lanes diverge here
                    if not (1.0 < sb < other.length - 1.0):
                        continue
                    sb = round(float(sb), 3)
                    stations[nb].add(sb)
                    jump = float(np.linalg.norm(other.position_at(sb) - p))
                    changes.append((ln.id, s, nb, sb, jump, opt))
        self._station_s: list[np.ndarray] = []
        self._first: list[int] = []
        node_lane, node_s = [], []
        for ln in lanes:
            ss = np.array(sorted(stations[ln.id]), dtype=np.float64)
            self._first.append(len(node_lane))
            self._station_s.append(ss)
            node_lane.extend([ln.id] * len(ss))
            node_s.extend(ss.tolist())
        self._node_lane = np.asarray(node_lane, dtype=np.int64)
        self._node_s = np.asarray(node_s, dtype=np.float64)
        self._node_xy = np.zeros((len(node_lane), 2))
        adj: list[list[tuple[int, float, int]]] = [[] for _ in node_lane]
        for ln in lanes:
            f, ss = self._first[ln.id], self._station_s[ln.id]
            self._node_xy[f : f + len(ss)] = ln.position_at(ss)[:, :2]
            for k in range(len(ss) - 1):
                adj[f + k].append((f + k + 1, float(ss[k + 1] - ss[k]), 0))
            for succ in ln.successors:
                adj[f + len(ss) - 1].append((self._first[succ], 0.0, 0))
        self._changes: dict[int, list[tuple[float, int, float, RoadOption]]] = {}
        for a, sa, b, sb, jump, opt in changes:
            u, v = self._node(a, sa), self._node(b, sb)
            adj[u].append((v, jump + self.lane_change_cost, int(opt)))
            self._changes.setdefault(a, []).append(
                (float(self._node_s[u]), b, float(self._node_s[v]), opt)
            )
        self._adj = adj
        self._build_grid()

    def _build_grid(self) -> None:
        """Index every centre-line segment by the grid cell of its start."""
        a, d, lane, s0 = [], [], [], []
        for ln in self.road_map.lanes:
            c = ln.centerline
            a.append(c[:-1])
            d.append(c[1:] - c[:-1])
            lane.append(np.full(len(c) - 1, ln.id))
            s0.append(ln.s[:-1])
        self._seg_a = np.concatenate(a)  # (M, 3) segment starts [m]
        self._seg_d = np.concatenate(d)  # (M, 3) segment vectors [m]
        self._seg_dd = np.maximum((self._seg_d[:, :2] ** 2).sum(1), 1e-12)
        self._seg_lane = np.concatenate(lane)
        self._seg_s0 = np.concatenate(s0)
        self._seg_yaw = np.arctan2(self._seg_d[:, 1], self._seg_d[:, 0])
        cells = np.floor(self._seg_a[:, :2] / _GRID).astype(np.int64)
        grid: dict[tuple[int, int], list[int]] = {}
        for k, (i, j) in enumerate(cells.tolist()):
            grid.setdefault((i, j), []).append(k)
        self._grid = {c: np.asarray(v, dtype=np.int64) for c, v in grid.items()}

    def _project(self, xy: np.ndarray) -> tuple[np.ndarray, ...]:
        """Foot points on every lane near ``xy``: ``(lane, s, r, z, yaw)`` arrays."""
        reach = MAX_SNAP_DISTANCE + 2.0  # segments are at most ~2 m long
        lo = np.floor((xy - reach) / _GRID).astype(int)
        hi = np.floor((xy + reach) / _GRID).astype(int)
        parts = [
            self._grid[(i, j)]
            for i in range(lo[0], hi[0] + 1)
            for j in range(lo[1], hi[1] + 1)
            if (i, j) in self._grid
        ]
        if not parts:
            return tuple(np.zeros(0) for _ in range(5))
        k = np.concatenate(parts)  # (M,) segment ids
        a, d, dd = self._seg_a[k], self._seg_d[k], self._seg_dd[k]
        rx, ry = xy[0] - a[:, 0], xy[1] - a[:, 1]
        t = np.clip((rx * d[:, 0] + ry * d[:, 1]) / dd, 0.0, 1.0)
        ex, ey = rx - t * d[:, 0], ry - t * d[:, 1]
        dist2 = ex * ex + ey * ey
        lanes = self._seg_lane[k]
        order = np.lexsort((dist2, lanes))  # by lane, nearest segment first
        first = order[np.r_[True, lanes[order][1:] != lanes[order][:-1]]]
        cross = d[first, 0] * ey[first] - d[first, 1] * ex[first]
        return (
            lanes[first],
            self._seg_s0[k[first]] + t[first] * np.sqrt(dd[first]),
            np.copysign(np.sqrt(dist2[first]), cross),
            a[first, 2] + t[first] * d[first, 2],
            self._seg_yaw[k[first]],
        )

    def _node(self, lane: int, s: float) -> int:
        ss = self._station_s[lane]
        k = int(np.argmin(np.abs(ss - s)))
        return self._first[lane] + k

    def lane_changes(self, lane: int) -> list[tuple[float, int, float, RoadOption]]:
        """Where the planner may change lanes from ``lane``.

        Returns:
            ``[(s_from [m], to_lane, s_to [m], RoadOption.CHANGELANE*), ...]``
            sorted by ``s_from`` (left before right at the same station).
        """
        return sorted(self._changes.get(lane, ()), key=lambda e: e[0])

    # -- matching ------------------------------------------------------------------

    def match(
        self, xyz: Sequence[float], yaw: float | None = None, index: int = 0
    ) -> tuple[int, float]:
        """Snap a point to a lane (CARLA's ``map.get_waypoint``).

        As ``RoadMap.locate``, and the height counts too: a point on a street under
        a viaduct snaps to the street. The nearest lane by lateral offset plus
        height difference wins, among those along ``yaw`` if any is.

        Args:
            xyz: ``(2,)`` or ``(3,)`` point [m].
            yaw: optional heading hint [rad]; lanes pointing against it lose to any
                lane within ``MAX_SNAP_DISTANCE`` that agrees with it.
            index: keypoint index, for the error message.

        Returns:
            ``(lane_id, s)``.

        Raises:
            RoutePlanningError: no lane within ``MAX_SNAP_DISTANCE``.
        """
        p = np.asarray(xyz, dtype=np.float64).reshape(-1)
        xy, z = p[:2], (p[2] if len(p) > 2 else None)
        lane, sl, r, zl, hl = self._project(xy)
        dz = np.zeros_like(r) if z is None else np.abs(zl - z)
        dist = np.abs(r) + dz
        ok = (np.abs(r) <= MAX_SNAP_DISTANCE) & (dz <= MAX_SNAP_DISTANCE)
        nearest = float(np.hypot(r, dz).min()) if len(r) else math.inf
        best = (-1, 0.0)
        if ok.any():
            against = np.zeros(len(r), dtype=bool)
            if yaw is not None:
                dh = (hl - yaw + math.pi) % (2 * math.pi) - math.pi
                against = np.abs(dh) > math.pi / 2
            i = np.lexsort((lane, dist, against, ~ok))[0]
            best = (int(lane[i]), float(sl[i]))
        if best[0] < 0:
            if not math.isfinite(nearest):  # nothing in the grid: ask the map
                nearest = abs(self.road_map.locate(xy)[2])
            raise RoutePlanningError(
                f"keypoint {index} at ({xy[0]:.2f}, {xy[1]:.2f}): expected a lane "
                f"within {MAX_SNAP_DISTANCE:.0f} m: got the nearest "
                f"{nearest:.1f} m away in {self.road_map.town}; to fix, move the "
                "keypoint onto a road"
            )
        return best

    # -- search ----------------------------------------------------------------------

    def _search(
        self, start: tuple[int, float], goal: tuple[int, float]
    ) -> list[Piece] | None:
        """Shortest lane path from ``start`` to ``goal`` as pieces, None if none."""
        (la, sa), (lb, sb) = start, goal
        goal_lane = self.road_map.lanes[lb]
        goal_xy = goal_lane.position_at(sb)[:2]
        ss_b = self._station_s[lb]
        kb = int(np.searchsorted(ss_b, sb + 1e-9, side="right")) - 1
        goal_pred = self._first[lb] + max(kb, 0)  # last station at or before sb
        ss_a = self._station_s[la]
        ka = int(np.searchsorted(ss_a, sa - 1e-9, side="left"))
        ka = min(ka, len(ss_a) - 1)
        first_node = self._first[la] + ka
        goal_id = -2
        best_direct = sb - sa if (la == lb and sb >= sa - 1e-9) else math.inf

        def h(node: int) -> float:
            d = self._node_xy[node] - goal_xy
            return math.hypot(d[0], d[1])

        g: dict[int, float] = {first_node: max(float(ss_a[ka]) - sa, 0.0)}
        parent: dict[int, tuple[int, int]] = {}
        heap = [(g[first_node] + h(first_node), 0, first_node)]
        counter = 1
        closed: set[int] = set()
        found = math.inf
        while heap:
            f, _, u = heapq.heappop(heap)
            if f >= best_direct:
                break
            if u == goal_id:
                found = f
                break
            if u in closed:
                continue
            closed.add(u)
            if u == goal_pred:
                cost = g[u] + max(sb - float(self._node_s[u]), 0.0)
                heapq.heappush(heap, (cost, counter, goal_id))
                counter += 1
            for v, c, opt in self._adj[u]:
                nv = g[u] + c
                if nv < g.get(v, math.inf) - 1e-9:
                    g[v] = nv
                    parent[v] = (u, opt)
                    heapq.heappush(heap, (nv + h(v), counter, v))
                    counter += 1
        if best_direct < math.inf and best_direct <= found:
            return [Piece(la, sa, sb)]
        if found == math.inf:
            return None
        nodes, edge_opts = [goal_pred], []
        while nodes[-1] != first_node:
            u, opt = parent[nodes[-1]]
            nodes.append(u)
            edge_opts.append(opt)
        nodes.reverse()
        edge_opts.reverse()  # edge_opts[i]: option of the edge nodes[i] -> nodes[i+1]
        return self._pieces(start, goal, nodes, edge_opts)

    def _pieces(
        self,
        start: tuple[int, float],
        goal: tuple[int, float],
        nodes: list[int],
        edge_opts: list[int],
    ) -> list[Piece]:
        """Turn a station chain into lane pieces."""
        pieces: list[Piece] = []
        lane, s0, change = start[0], start[1], RoadOption.VOID
        for i, opt in enumerate(edge_opts):
            u, v = nodes[i], nodes[i + 1]
            lv = int(self._node_lane[v])
            if int(self._node_lane[u]) == lv and opt == 0:
                continue
            pieces.append(Piece(lane, s0, float(self._node_s[u]), change))
            lane, s0 = lv, float(self._node_s[v])
            change = RoadOption(opt) if opt else RoadOption.VOID
        pieces.append(Piece(lane, s0, goal[1], change))
        return [p for p in pieces if p.s1 - p.s0 > 1e-9 or p.change != RoadOption.VOID]

    # -- public API ------------------------------------------------------------------

    def plan(
        self,
        keypoints: Sequence[Sequence[float]],
        yaws: Sequence[float] | None = None,
    ) -> DenseRoute:
        """Densify sparse keypoints into a 1 m route (``interpolate_trajectory``).

        Each keypoint snaps to the nearest lane (in its direction when ``yaws``
        gives one); consecutive keypoints are joined by the shortest lane path.

        Args:
            keypoints: ``(K, 3)`` or ``(K, 2)`` [m], K >= 2.
            yaws: optional ``(K,)`` heading hints [rad] for the matching.

        Returns:
            The dense route.

        Raises:
            RoutePlanningError: fewer than 2 keypoints, a keypoint off the roads, or
                no path between two consecutive keypoints.
        """
        kp = np.asarray(keypoints, dtype=np.float64)
        if kp.ndim != 2 or len(kp) < 2 or kp.shape[1] not in (2, 3):
            raise RoutePlanningError(
                f"keypoints: expected (K, 3) with K >= 2: got shape {kp.shape}; "
                "to fix, give at least a start and a goal"
            )
        matched = [
            self.match(p, None if yaws is None else float(yaws[i]), i)
            for i, p in enumerate(kp)
        ]
        pieces: list[Piece] = []
        for i in range(len(kp) - 1):
            leg = self._search(matched[i], matched[i + 1])
            if leg is None:
                a, b = kp[i], kp[i + 1]
                raise RoutePlanningError(
                    f"keypoint {i + 1} at ({b[0]:.2f}, {b[1]:.2f}): expected a lane "
                    f"path from keypoint {i} at ({a[0]:.2f}, {a[1]:.2f}): got none "
                    f"in {self.road_map.town} (lanes {matched[i][0]} -> "
                    f"{matched[i + 1][0]}); to fix, check the driving direction or "
                    "add a keypoint on the intended road"
                )
            pieces.extend(leg)
        return self.densify(_merge(pieces))

    def trace_route(
        self, start_xy: Sequence[float], end_xy: Sequence[float]
    ) -> list[tuple[tuple[float, float, float, float], RoadOption]]:
        """CARLA's ``trace_route``: dense ``[((x, y, z, yaw), RoadOption), ...]``.

        Args:
            start_xy: start point ``(2,)`` or ``(3,)`` [m].
            end_xy: goal point [m].
        """
        s = np.asarray(start_xy, dtype=np.float64)[:2]
        e = np.asarray(end_xy, dtype=np.float64)[:2]
        return self.plan([s, e]).as_pairs()

    def densify(self, pieces: Sequence[Piece]) -> DenseRoute:
        """Sample pieces every ``hop_resolution`` metres of arc length.

        Arc length carries across lane boundaries, so points stay 1 m apart; a lane
        change restarts the spacing at the landing point, and the last point before
        and the first after the jump carry the CHANGELANE option.
        """
        lanes = self.road_map.lanes
        pts, yaw, opts, ids = [], [], [], []
        marks: list[tuple[int, int]] = []  # (index of first sample, change option)
        count = 0
        offset = 0.0  # distance from the piece start to its first sample [m]
        for p in pieces:
            lane = lanes[p.lane]
            if p.change != RoadOption.VOID:
                offset = 0.0
                marks.append((count, int(p.change)))
            span = p.s1 - p.s0
            n = max(int(math.floor((span - offset) / self.hop + 1e-6)) + 1, 0)
            s = p.s0 + offset + self.hop * np.arange(n)
            pts.append(lane.position_at(s).reshape(-1, 3))
            yaw.append(np.atleast_1d(lane.heading_at(s)).astype(np.float64))
            opts.append(np.full(n, int(lane_option(lane)), dtype=np.int64))
            ids.append(np.full(n, p.lane, dtype=np.int64))
            offset = offset + self.hop * n - span
            count += n
        points = np.concatenate(pts) if pts else np.zeros((0, 3))
        options = np.concatenate(opts) if opts else np.zeros(0, np.int64)
        for j, opt in marks:  # the points either side of a lane-change jump
            options[max(j - 1, 0) : min(j + 1, len(options))] = opt
        step = np.linalg.norm(np.diff(points, axis=0), axis=1)
        return DenseRoute(
            points=points,
            yaw=np.concatenate(yaw) if yaw else np.zeros(0),
            options=options,
            lanes=np.concatenate(ids) if ids else np.zeros(0, np.int64),
            s_cum=np.concatenate([[0.0], np.cumsum(step)]),
            pieces=tuple(pieces),
        )


def _merge(pieces: Sequence[Piece]) -> list[Piece]:
    """Join consecutive pieces on the same lane with no lane change between."""
    out: list[Piece] = []
    for p in pieces:
        if out and p.lane == out[-1].lane and p.change == RoadOption.VOID:
            if abs(p.s0 - out[-1].s1) < 1e-6:
                out[-1] = Piece(p.lane, out[-1].s0, p.s1, out[-1].change)
                continue
        out.append(p)
    return out


@functools.lru_cache(maxsize=16)
def planner_for(town: str) -> GlobalRoutePlanner:
    """The (cached) planner of a town's seed-0 road map (``road_map_for``).

    Args:
        town: town name, case-insensitive.
    """
    return GlobalRoutePlanner(road_map_for(town))


def road_map_for(town: str) -> RoadMap:
    """A town's seed-0 road map: the built world's if current, else generated.

    Generating the road map alone takes well under a second, while building the
    world takes several; the lanes are the same either way.
    """
    from worlds import catalog, towns

    name = catalog.canonical(town)
    if catalog.is_current(catalog.world_dir(name), 0):
        return catalog.load_roadmap(name)
    return towns.generate(name, 0)[0]


def plan_route(route) -> DenseRoute:
    """Densify a ``route_file.Route`` on its town (keypoints and yaw hints).

    Raises:
        RoutePlanningError: as ``GlobalRoutePlanner.plan``, prefixed with the route.
    """
    try:
        return planner_for(route.town).plan(route.waypoints, route.yaw)
    except RoutePlanningError as exc:
        raise RoutePlanningError(f"route {route.id} ({route.town}): {exc}") from exc
