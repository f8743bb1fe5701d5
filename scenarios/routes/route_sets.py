"""The route sets: long, short and tiny routes of every town, as the paper's splits.

Deterministic: each (town, set) draws from its own seeded ``np.random.Generator``.
A route is an *intended* lane path (a random walk on the lane graph), reduced to
sparse keypoints, about one every 50-100 m and never inside a junction, such that
``GlobalRoutePlanner.plan`` turns the keypoints back into that same path (a leg
whose shortest path differs gets more keypoints). ``keypoints.densify_keypoints``
then adds keypoints on that same path, about as dense as CARLA's route files (at
most 45 m apart, closer in turns and at lane changes; 25-33 m on average): the
keypoint polyline, whose length the per-km rates use, is within 1.2 % of the dense
route's length, and the planned dense route is bit-identical to the sparse
keypoints'.

* long: 1-2 km, about 10 junctions (Town01-06). ``town05_long`` copies the lengths
  of CARLA's ``routes_town05_long.xml`` (ids 16-25) and never repeats a road.
* short: 100-500 m, about 3 junctions (all towns).
* tiny: one movement (turn or straight) through one junction, 20-30 m either side.

Regenerate with ``python -m scenarios routes --regenerate``.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from scenarios.routes.keypoints import densify_keypoints
from scenarios.routes.planner import DenseRoute, GlobalRoutePlanner, Piece, RoadOption
from scenarios.routes.route_file import Route

DATA_DIR = Path(__file__).resolve().parents[1] / "data" / "routes"
GENERATOR_SEED = 2024

# The paper's route counts (long, short, tiny); None: no such set for the town.
PAPER_COUNTS: dict[str, tuple[int | None, int, int]] = {
    "Town01": (10, 23, 292),
    "Town02": (6, 15, 129),
    "Town03": (20, 22, 442),
    "Town04": (20, 24, 358),
    "Town05": (10, 32, 338),
    "Town06": (10, 18, 294),
    "Town07": (None, 14, 142),
    "Town10": (None, 9, 117),
}
SETS: tuple[str, ...] = ("long", "short", "tiny")

# CARLA routes_town05_long.xml: route id -> keypoint-polyline length [m].
TOWN05_LONG_CARLA: dict[int, float] = {
    16: 1071.0,
    17: 862.0,
    18: 1018.0,
    19: 1651.0,
    20: 1248.0,
    21: 531.0,
    22: 992.0,
    23: 1272.0,
    24: 2101.0,
    25: 1555.0,
}

KEYPOINT_MIN_GAP = 50.0  # [m] along the route between sparse keypoints
KEYPOINT_MAX_GAP = 100.0  # [m]
CANDIDATE_SPACING = 25.0  # [m] between keypoint candidates along a lane
END_MARGIN = 5.0  # [m] keypoints stay this far from lane ends (junction overlap)


@dataclass(frozen=True)
class _Move:
    """One step of a walk: finish the current lane, or change lanes."""

    pieces: tuple[Piece, ...]  # pieces appended (the current lane's rest first)
    lane: int  # lane the walk continues on
    s: float  # position on it [m]
    road: int  # road entered (-1: none new)


class _Walker:
    """Randomised depth-first walks on the lane graph with a length target."""

    def __init__(self, planner: GlobalRoutePlanner, rng: np.random.Generator):
        self.grp, self.rng = planner, rng
        self.lanes = planner.road_map.lanes

    def moves(self, lane: int, s: float, changed: bool) -> list[_Move]:
        ln = self.lanes[lane]
        out = []
        for c in ln.successors:
            con = self.lanes[c]
            for q in con.successors if con.junction_id >= 0 else (c,):
                pieces = [Piece(lane, s, ln.length)]
                if q != c:
                    pieces.append(Piece(c, 0.0, con.length))
                out.append(_Move(tuple(pieces), q, 0.0, self.lanes[q].road_id))
        if not changed:
            opts = [e for e in self.grp.lane_changes(lane) if e[0] > s + 5.0]
            if opts:
                sa, b, sb, opt = opts[int(self.rng.integers(len(opts)))]
                out.append(
                    _Move(
                        (Piece(lane, s, sa), Piece(b, sb, sb, RoadOption(opt))),
                        b,
                        sb,
                        -1,
                    )
                )
        self.rng.shuffle(out)
        return out

    def walk(
        self,
        start: tuple[int, float],
        length: float,
        no_repeat: bool,
        budget: int = 4000,
    ) -> list[Piece] | None:
        """A lane path from ``start`` of exactly ``length`` [m], ending off junctions.

        Returns None when the search budget runs out (no_repeat on a small town).
        """
        lane0, s0 = start
        road0 = self.lanes[lane0].road_id
        # stack frames: (lane, s, driven, pieces, roads, changed, moves iterator)
        stack = [(lane0, s0, 0.0, [], frozenset([road0]), False, None)]
        expansions = 0
        while stack and expansions < budget:
            lane, s, driven, pieces, roads, changed, it = stack[-1]
            ln = self.lanes[lane]
            end = s + (length - driven)
            if ln.junction_id < 0 and END_MARGIN <= end <= ln.length - END_MARGIN:
                return [*pieces, Piece(lane, s, end)]
            if end < s + 1.0:  # overshot: the target fell in a junction or a margin
                stack.pop()
                continue
            if it is None:
                it = iter(self.moves(lane, s, changed))
                stack[-1] = (lane, s, driven, pieces, roads, changed, it)
            mv = next(it, None)
            if mv is None:
                stack.pop()
                continue
            expansions += 1
            if no_repeat and mv.road >= 0 and mv.road in roads:
                continue
            d = sum(p.s1 - p.s0 for p in mv.pieces)
            new_roads = roads | {mv.road} if mv.road >= 0 else roads
            stack.append(
                (
                    mv.lane,
                    mv.s,
                    driven + d,
                    [*pieces, *mv.pieces],
                    new_roads,
                    mv.road < 0,
                    None,
                )
            )
        return None


def _lane_seq(pieces: Sequence[Piece]) -> list[int]:
    seq: list[int] = []
    for p in pieces:
        if not seq or seq[-1] != p.lane:
            seq.append(p.lane)
    return seq


def route_length(pieces: Sequence[Piece]) -> float:
    """Arc length [m] of a piece list (lane changes count zero)."""
    return float(sum(p.s1 - p.s0 for p in pieces))


def _cut(pieces: Sequence[Piece], d0: float, d1: float) -> list[Piece]:
    """The part of a path between distances ``d0`` and ``d1`` [m] from its start."""
    out, driven = [], 0.0
    for p in pieces:
        span = p.s1 - p.s0
        a, b = max(d0 - driven, 0.0), min(d1 - driven, span)
        if b >= a - 1e-9 and driven + span >= d0 - 1e-9 and driven <= d1 + 1e-9:
            out.append(Piece(p.lane, p.s0 + a, p.s0 + max(a, b), p.change))
        driven += span
    return out


def _candidates(planner: GlobalRoutePlanner, pieces: Sequence[Piece]) -> list[tuple]:
    """Keypoint candidates ``(distance, lane, s)`` off junctions that snap back."""
    lanes = planner.road_map.lanes
    out, driven = [], 0.0
    for p in pieces:
        ln = lanes[p.lane]
        lo, hi = max(p.s0, END_MARGIN), min(p.s1, ln.length - END_MARGIN)
        if ln.junction_id < 0 and hi > lo:
            n = max(1, int(np.ceil((hi - lo) / CANDIDATE_SPACING)))
            for k in range(n):
                s = lo + (hi - lo) * (k + 0.5) / n
                if _snaps(planner, p.lane, s):
                    out.append((driven + s - p.s0, p.lane, s))
        driven += p.s1 - p.s0
    return out


def _snaps(planner: GlobalRoutePlanner, lane: int, s: float) -> bool:
    ln = planner.road_map.lanes[lane]
    got = planner.match(ln.position_at(s), ln.heading_at(s))
    return got[0] == lane and abs(got[1] - s) < 0.05


def _point(planner: GlobalRoutePlanner, cand: tuple) -> tuple[np.ndarray, float]:
    ln = planner.road_map.lanes[cand[1]]
    return ln.position_at(cand[2]), float(ln.heading_at(cand[2]))


def keypoints_for(
    planner: GlobalRoutePlanner, pieces: Sequence[Piece]
) -> tuple[np.ndarray, np.ndarray, DenseRoute]:
    """Sparse keypoints from which the planner reproduces ``pieces``.

    Keypoints are about ``KEYPOINT_MIN_GAP``-``KEYPOINT_MAX_GAP`` apart; a leg whose
    shortest path is not the intended one gets one more keypoint, until all agree.

    Returns:
        ``(waypoints (K, 3) [m], yaw (K,) [rad], planned DenseRoute)``.

    Raises:
        RuntimeError: no keypoints reproduce the path (the caller draws another).
    """
    first, last = pieces[0], pieces[-1]
    if not (
        _snaps(planner, first.lane, first.s0) and _snaps(planner, last.lane, last.s1)
    ):
        raise RuntimeError("route_sets: the start or goal snaps to another lane")
    total = route_length(pieces)
    cands = [(0.0, first.lane, first.s0)]
    cands += [c for c in _candidates(planner, pieces) if 1.0 < c[0] < total - 1.0]
    cands.append((total, last.lane, last.s1))
    keep = [0]
    for i in range(1, len(cands) - 1):
        gap = cands[i][0] - cands[keep[-1]][0]
        nxt = cands[i + 1][0] - cands[keep[-1]][0]
        if gap >= KEYPOINT_MIN_GAP and (nxt > KEYPOINT_MAX_GAP or gap >= 75.0):
            keep.append(i)
    keep.append(len(cands) - 1)
    j = 0
    while j < len(keep) - 1:
        a, b = cands[keep[j]], cands[keep[j + 1]]
        want = _cut(pieces, a[0], b[0])
        (pa, ya), (pb, yb) = _point(planner, a), _point(planner, b)
        got = planner.plan([pa, pb], [ya, yb]).pieces
        if (
            _lane_seq(got) == _lane_seq(want)
            and abs(route_length(got) - route_length(want))
            <= 0.005 * route_length(want) + 0.5
        ):
            j += 1
            continue
        inner = list(range(keep[j] + 1, keep[j + 1]))
        if not inner:
            raise RuntimeError("route_sets: a leg has no room for another keypoint")
        keep.insert(j + 1, inner[len(inner) // 2])
    xyz, yaw = zip(*(_point(planner, cands[i]) for i in keep), strict=True)
    route = planner.plan(np.array(xyz), np.array(yaw))
    return np.array(xyz), np.array(yaw), route


def _route(rid: int, town: str, planner, xyz, yaw) -> Route:
    """A routes-file entry: the sparse keypoints densified (``keypoints``)."""
    return Route(rid, town, *densify_keypoints(planner, xyz, yaw))


# -- the sets ------------------------------------------------------------------------


def set_names(town: str) -> tuple[str, ...]:
    """The sets a town has (``long`` only for Town01-06, as in the paper)."""
    counts = PAPER_COUNTS[town]
    return tuple(n for n, c in zip(SETS, counts, strict=True) if c is not None)


def file_name(town: str, set_name: str) -> str:
    """Routes file name of a set, e.g. ``town05_long.xml``."""
    return f"{town.lower()}_{set_name}.xml"


def _rng(town: str, set_name: str) -> np.random.Generator:
    key = zlib.crc32(f"{town}/{set_name}".encode())
    return np.random.default_rng([GENERATOR_SEED, key])


def _junctions(planner: GlobalRoutePlanner, route: DenseRoute) -> int:
    lanes = planner.road_map.lanes
    return sum(1 for p in route.pieces if lanes[p.lane].junction_id >= 0)


def _roads(planner: GlobalRoutePlanner, pieces: Iterable[Piece]) -> list[int]:
    """Road ids driven, in order (consecutive repeats merged, junctions skipped)."""
    out: list[int] = []
    for p in pieces:
        r = planner.road_map.lanes[p.lane].road_id
        if r >= 0 and (not out or out[-1] != r):
            out.append(r)
    return out


def repeats_a_road(planner: GlobalRoutePlanner, route: DenseRoute) -> bool:
    """True if the route drives some road twice (in either direction)."""
    roads = _roads(planner, route.pieces)
    return len(set(roads)) != len(roads)


def _random_start(walker: _Walker, rng: np.random.Generator) -> tuple[int, float]:
    lanes = [
        ln for ln in walker.lanes if ln.junction_id < 0 and ln.length > 3 * END_MARGIN
    ]
    ln = lanes[int(rng.integers(len(lanes)))]
    return ln.id, float(rng.uniform(END_MARGIN, ln.length - 2 * END_MARGIN))


def _walk_route(
    planner: GlobalRoutePlanner,
    walker: _Walker,
    rng: np.random.Generator,
    length: float,
    junctions: tuple[int, int] | None,
    no_repeat: bool,
    tries: int = 60,
) -> tuple[np.ndarray, np.ndarray, DenseRoute]:
    """Draw walks until one fits; the best of them if none meets ``junctions``."""
    fallback, miss = None, math.inf
    for _ in range(tries):
        pieces = walker.walk(_random_start(walker, rng), length, no_repeat)
        if pieces is None:
            continue
        try:
            xyz, yaw, route = keypoints_for(planner, pieces)
        except RuntimeError:
            continue
        want = planner.densify(pieces).length
        if abs(route.length - want) > 0.01 * want:
            continue
        if no_repeat and repeats_a_road(planner, route):
            continue
        nj = _junctions(planner, route)
        if junctions is None or junctions[0] <= nj <= junctions[1]:
            return xyz, yaw, route
        off = max(junctions[0] - nj, nj - junctions[1])  # junctions away from range
        if off < miss:
            fallback, miss = (xyz, yaw, route), off
    if fallback is None and no_repeat:
        return _walk_route(planner, walker, rng, length, junctions, False, tries)
    if fallback is None:
        raise RuntimeError(f"route_sets: no {length:.0f} m route found")
    return fallback


def long_routes(town: str, planner: GlobalRoutePlanner) -> list[Route]:
    """The ``long`` set: 1-2 km routes (Town05: CARLA's ids and lengths)."""
    rng = _rng(town, "long")
    walker = _Walker(planner, rng)
    if town == "Town05":
        targets = dict(TOWN05_LONG_CARLA)
    else:
        n = PAPER_COUNTS[town][0] or 0
        targets = {i: float(rng.uniform(1000.0, 2000.0)) for i in range(n)}
    out = []
    for rid, length in targets.items():
        junctions = (max(2, round(length / 200.0)), round(length / 70.0))
        xyz, yaw, _ = _walk_route(planner, walker, rng, length, junctions, True)
        out.append(_route(rid, town, planner, xyz, yaw))
    return out


def short_routes(town: str, planner: GlobalRoutePlanner) -> list[Route]:
    """The ``short`` set: 100-500 m routes through about 3 junctions."""
    rng = _rng(town, "short")
    walker = _Walker(planner, rng)
    out = []
    for rid in range(PAPER_COUNTS[town][1]):
        length = float(rng.uniform(150.0, 450.0))
        xyz, yaw, _ = _walk_route(planner, walker, rng, length, (2, 4), True)
        out.append(_route(rid, town, planner, xyz, yaw))
    return out


def movements(planner: GlobalRoutePlanner) -> list[int]:
    """Junction connector lanes (one per distinct movement), sorted by id."""
    return [ln.id for ln in planner.road_map.lanes if ln.junction_id >= 0]


def tiny_route(
    planner: GlobalRoutePlanner, connector: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, DenseRoute]:
    """A route through one movement: 45-65 m before and after the connector.

    Long enough that the route timeout (0.8 s/m + 5 s, CARLA's) outlasts a full
    red phase of the signal cycle (about 60 s at a four-way junction).
    """
    lanes = planner.road_map.lanes
    con = lanes[connector]
    p, q = lanes[con.predecessors[0]], lanes[con.successors[0]]
    s0 = p.length - float(rng.uniform(45.0, 65.0))
    s1 = float(rng.uniform(45.0, 65.0))
    s0 = float(np.clip(s0, END_MARGIN, max(p.length - END_MARGIN, END_MARGIN)))
    s1 = float(np.clip(s1, min(END_MARGIN, q.length / 2), q.length - END_MARGIN))
    if p.length < 2 * END_MARGIN:
        s0 = p.length / 2
    pieces = [Piece(p.id, s0, p.length), Piece(con.id, 0.0, con.length)]
    pieces.append(Piece(q.id, 0.0, s1))
    return keypoints_for(planner, pieces)


def tiny_routes(town: str, planner: GlobalRoutePlanner) -> list[Route]:
    """The ``tiny`` set: one route per movement, capped at the paper's count."""
    rng = _rng(town, "tiny")
    cons = movements(planner)
    cap = PAPER_COUNTS[town][2]
    if len(cons) > cap:
        cons = sorted(int(c) for c in rng.choice(cons, cap, replace=False))
    out = []
    for c in cons:
        try:
            xyz, yaw, route = tiny_route(planner, c, rng)
        except RuntimeError:
            continue
        if c not in {p.lane for p in route.pieces}:
            continue
        out.append(_route(len(out), town, planner, xyz, yaw))
    return out


def smoke_routes(planner: GlobalRoutePlanner) -> list[Route]:
    """Three tiny routes in the Tiny town: a left turn, a right turn, a straight."""
    rng = _rng("Tiny", "smoke")
    lanes = planner.road_map.lanes
    out = []
    for turn in ("left", "right", "straight"):
        c = next(i for i in movements(planner) if lanes[i].turn == turn)
        xyz, yaw, _ = tiny_route(planner, c, rng)
        out.append(_route(len(out), "Tiny", planner, xyz, yaw))
    return out


_MAKERS = {"long": long_routes, "short": short_routes, "tiny": tiny_routes}


def generate(town: str, set_name: str, planner: GlobalRoutePlanner) -> list[Route]:
    """The routes of one set of a town (deterministic).

    Args:
        town: canonical town name (a key of ``PAPER_COUNTS``), or "Tiny" with
            ``set_name="smoke"``.
        set_name: "long", "short", "tiny" or "smoke".
        planner: the town's planner.
    """
    if set_name == "smoke":
        return smoke_routes(planner)
    if set_name not in set_names(town):
        raise ValueError(
            f"route set: expected one of {', '.join(set_names(town))} for {town}: "
            f"got {set_name!r}"
        )
    return _MAKERS[set_name](town, planner)


def all_files() -> list[tuple[str, str, str]]:
    """``(town, set_name, file name)`` of every generated routes file."""
    out = [
        (town, name, file_name(town, name))
        for town in PAPER_COUNTS
        for name in set_names(town)
    ]
    return [*out, ("Tiny", "smoke", "smoke.xml")]
