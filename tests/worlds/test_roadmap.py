"""Tests of the procedural road networks (worlds.towns / worlds.network.build)."""

from __future__ import annotations

import functools
import json
import math

import numpy as np
import pytest

from worlds import towns
from worlds.errors import WorldNotFoundError
from worlds.network import geom as G
from worlds.roadmap import RoadMap

NAMES = towns.TOWN_NAMES
TOWN05_LONG = (1071, 862, 1018, 1651, 1248, 531, 992, 1272, 2101, 1555)  # [m]


@functools.cache
def _gen(name: str, seed: int = 0):
    return towns.generate(name, seed)


def _rm(name: str) -> RoadMap:
    return _gen(name)[0]


def _reach(adj: list[tuple[int, ...]], start: int) -> set[int]:
    seen, stack = {start}, [start]
    while stack:
        u = stack.pop()
        for v in adj[u]:
            if v not in seen:
                seen.add(v)
                stack.append(v)
    return seen


def test_names_and_errors():
    assert towns.TOWN_NAMES == (
        "Town01",
        "Town02",
        "Town03",
        "Town04",
        "Town05",
        "Town06",
        "Town07",
        "Town10",
        "Tiny",
    )
    rm, _ = towns.generate("tiny")
    assert rm.town == "Tiny"
    with pytest.raises(WorldNotFoundError, match="Town05"):
        towns.generate("Town99")
    assert isinstance(towns.GENERATOR_VERSION, str)


@pytest.mark.parametrize("name", NAMES)
def test_deterministic_and_json_round_trip(name):
    a = _rm(name).dumps()
    b = towns.generate(name, 0)[0].dumps()
    assert a == b
    back = RoadMap.from_json(json.loads(a))
    assert back.dumps() == a
    c = towns.generate(name, 7)[0].dumps()
    assert c != a  # the seed jitters junction positions


@pytest.mark.parametrize("name", NAMES)
def test_validate_and_ids(name):
    rm = _rm(name)
    rm.validate()
    for ln in rm.lanes:
        if ln.junction_id >= 0:
            assert ln.road_id == -1 and ln.turn in ("left", "right", "straight")
            assert ln.id in rm.junctions[ln.junction_id].lanes
        else:
            assert ln.turn == "none" and ln.id in rm.roads[ln.road_id].lanes
        for j in ln.predecessors:
            assert ln.id in rm.lanes[j].successors
    for r in rm.roads:
        assert all(rm.lanes[i].road_id == r.id for i in r.lanes)


@pytest.mark.parametrize("name", NAMES)
def test_strongly_connected(name):
    """Every lane reaches every other: by successors alone in the towns without
    highways; with lane changes (left / right neighbours) on highways, whose
    inner lanes reach the exits only by changing lanes."""
    rm = _rm(name)
    n = len(rm.lanes)
    assert all(ln.successors and ln.predecessors for ln in rm.lanes)

    def side(ln):
        return tuple(x for x in (ln.left, ln.right) if x >= 0)

    fwd = [tuple(ln.successors) + side(ln) for ln in rm.lanes]
    bwd = [tuple(ln.predecessors) + side(ln) for ln in rm.lanes]
    assert len(_reach(fwd, 0)) == n
    assert len(_reach(bwd, 0)) == n
    if not any(ln.kind == "highway" for ln in rm.lanes) or name == "Town05":
        assert len(_reach([ln.successors for ln in rm.lanes], 0)) == n
        assert len(_reach([ln.predecessors for ln in rm.lanes], 0)) == n


@pytest.mark.parametrize("name", NAMES)
def test_geometry_of_lanes(name):
    rm = _rm(name)
    worst_gap, worst_r = 0.0, math.inf
    for ln in rm.lanes:
        c = ln.centerline
        step = np.linalg.norm(np.diff(c[:, :2], axis=0), axis=1)
        if ln.junction_id >= 0:
            assert step.max() <= 1.05, (ln.id, step.max())
            worst_r = min(worst_r, G.min_radius(c))
        else:
            assert step.max() <= 2.0 + 1e-3
            assert G.min_radius(c) >= 8.0
            grade = np.abs(np.diff(c[:, 2])) / np.maximum(step, 1e-9)
            assert grade.max() <= 0.06 + 1e-3, (ln.id, grade.max())
        for s in ln.successors:
            worst_gap = max(
                worst_gap, float(np.linalg.norm(c[-1] - rm.lanes[s].centerline[0]))
            )
    assert worst_gap <= 0.05
    assert worst_r >= 6.0, worst_r


@pytest.mark.parametrize("name", NAMES)
def test_turn_rules(name):
    rm = _rm(name)
    for ln in rm.lanes:
        if ln.junction_id < 0:
            continue
        (src,), (dst,) = ln.predecessors, ln.successors
        src, dst = rm.lanes[src], rm.lanes[dst]
        assert src.road_id != dst.road_id  # no U-turns
        if rm.junctions[ln.junction_id].kind in ("roundabout", "merge"):
            continue  # two-lane roundabout entries/exits, lane adds and drops
        if ln.turn == "right":
            assert src.right == -1 and dst.right == -1
        if ln.turn == "left":
            assert src.left == -1 and dst.left == -1
        # Direction change agrees with the label.
        h0 = src.heading_at(src.length)
        h1 = dst.heading_at(0.0)
        dh = math.degrees(G.wrap(h1 - h0))
        if ln.turn == "left":
            assert dh > 0
        elif ln.turn == "right":
            assert dh < 0
        else:
            assert abs(dh) < 40


@pytest.mark.parametrize("name", NAMES)
def test_lane_widths_and_speeds(name):
    rm = _rm(name)
    w = np.array([ln.width for ln in rm.lanes])
    v = np.array([ln.speed_limit for ln in rm.lanes])
    assert w.min() >= 2.9 and w.max() <= 3.8
    assert v.min() >= 8.3 and v.max() <= 25.1
    kinds = {ln.kind for ln in rm.lanes}
    assert kinds <= {"urban", "highway", "rural", "ramp", "bridge"}
    for ln in rm.lanes:
        if ln.kind == "highway" and ln.junction_id < 0:
            assert ln.width == pytest.approx(3.75) and ln.speed_limit == pytest.approx(
                25.0
            )
        if ln.kind == "urban" and ln.junction_id < 0:
            assert ln.width == pytest.approx(3.5) and ln.speed_limit == pytest.approx(
                8.333, abs=0.001
            )


@pytest.mark.parametrize("name", NAMES)
def test_signals_and_stop_lines(name):
    rm = _rm(name)
    by_lane = {sl.lane_id: sl for sl in rm.stop_lines}
    for sl in rm.stop_lines:
        ln = rm.lanes[sl.lane_id]
        mid = (np.array(sl.start) + np.array(sl.end)) / 2
        assert np.linalg.norm(mid - ln.centerline[-1, :2]) < 0.01
        assert np.linalg.norm(np.subtract(sl.end, sl.start)) == pytest.approx(
            ln.width, abs=0.01
        )
        assert rm.lanes[ln.successors[0]].junction_id == sl.junction_id
    lit: dict[int, int] = {}
    for tl in rm.traffic_lights:
        assert tl.lamps == (f"tl{tl.id}_red", f"tl{tl.id}_yellow", f"tl{tl.id}_green")
        assert rm.junctions[tl.junction_id].signalized
        for lid, sid in zip(tl.lanes, tl.stop_lines, strict=True):
            assert rm.stop_lines[sid].lane_id == lid
            lit[lid] = lit.get(lid, 0) + 1
        ln = rm.lanes[tl.lanes[0]]
        end = ln.centerline[-1]
        assert tl.position[2] == pytest.approx(end[2] + 5.0, abs=0.01)
        assert 1.0 < np.linalg.norm(np.subtract(tl.position[:2], end[:2])) < 8.0
        # The head faces the approaching cars.
        assert abs(G.wrap(tl.yaw - ln.heading_at(ln.length) - math.pi)) < 0.05
    for j in rm.junctions:
        incoming = {rm.lanes[c].predecessors[0] for c in j.lanes}
        if j.signalized:
            assert all(lit.get(lid) == 1 for lid in incoming), j.id
            assert all(lid in by_lane for lid in incoming)
            appr = sorted(
                t.approach for t in rm.traffic_lights if t.junction_id == j.id
            )
            assert appr == list(range(len(appr)))
        if j.kind in ("roundabout", "merge"):
            assert not j.signalized
    for ss in rm.stop_signs:
        assert not rm.junctions[ss.junction_id].signalized
        assert ss.trigger.shape == (4, 2)
        for lid in ss.lanes:
            ln = rm.lanes[lid]
            assert lid in by_lane
            s, r = ln.local_coordinates(ss.trigger.mean(0))
            assert ln.length - 4.0 <= s <= ln.length  # box over the last 4 m


@pytest.mark.parametrize("name", NAMES)
def test_spawn_points(name):
    rm = _rm(name)
    assert len(rm.spawn_points) >= 20
    for sp in rm.spawn_points:
        ln = rm.lanes[sp.lane_id]
        assert ln.junction_id < 0
        s, r = ln.local_coordinates(np.array([sp.x, sp.y]))
        assert abs(r) < 0.01
        assert abs(s - sp.s) < 0.01
        assert 10.0 - 1e-6 <= sp.s <= ln.length - 10.0 + 1e-6
        assert sp.z == pytest.approx(ln.position_at(sp.s)[2], abs=0.01)
        assert abs(G.wrap(sp.yaw - ln.heading_at(sp.s))) < 1e-3


def test_town05_has_traffic_room():
    assert len(_rm("Town05").spawn_points) >= 120


@pytest.mark.parametrize("name", NAMES)
def test_junction_polygons_do_not_overlap(name):
    rm = _rm(name)
    js = rm.junctions
    for j in js:
        # Counter-clockwise outline containing its connectors.
        p = j.polygon
        area = 0.5 * np.sum(
            p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]
        )
        assert area > 20.0
    for a in range(len(js)):
        for b in range(a + 1, len(js)):
            assert not G.convex_overlap(js[a].polygon, js[b].polygon, tol=0.05), (a, b)


@pytest.mark.parametrize("name", NAMES)
def test_roads_do_not_overlap(name):
    """Lanes of roads that share no junction keep a lane width apart (same height)."""
    rm = _rm(name)
    touching: dict[int, set[int]] = {r.id: set() for r in rm.roads}
    for j in rm.junctions:
        rs = set()
        for c in j.lanes:
            ln = rm.lanes[c]
            rs.add(rm.lanes[ln.predecessors[0]].road_id)
            rs.add(rm.lanes[ln.successors[0]].road_id)
        for r in rs:
            touching[r] |= rs
    pts = {r.id: np.vstack([rm.lanes[i].centerline for i in r.lanes]) for r in rm.roads}
    for a in rm.roads:
        pa = pts[a.id]
        for b in rm.roads:
            if b.id <= a.id or b.id in touching[a.id]:
                continue
            pb = pts[b.id]
            if (
                pa[:, 0].min() > pb[:, 0].max() + 5
                or pb[:, 0].min() > pa[:, 0].max() + 5
                or pa[:, 1].min() > pb[:, 1].max() + 5
                or pb[:, 1].min() > pa[:, 1].max() + 5
            ):
                continue
            d = np.linalg.norm(pa[:, None, :2] - pb[None, :, :2], axis=-1)
            dz = np.abs(pa[:, None, 2] - pb[None, :, 2])
            d = np.where(dz < 4.0, d, np.inf)
            assert d.min() >= 3.0, (a.id, b.id, d.min())


@pytest.mark.parametrize("name", NAMES)
def test_surfaces(name):
    rm = _rm(name)
    road_ribbons = [s for s in rm.surfaces if s.cls == 7 and s.shape == "ribbon"]
    assert len(road_ribbons) == len(rm.roads)
    fans = [s for s in rm.surfaces if s.cls == 7 and s.shape == "fan"]
    assert len(fans) == len(rm.junctions)
    for s in rm.surfaces:
        assert s.polygon.shape[1] == 3
        if s.shape == "ribbon":
            assert len(s.polygon) % 2 == 0 and len(s.polygon) >= 4
        if s.cls == 8:
            assert s.height == pytest.approx(0.15)
    for r, rib in zip(rm.roads, road_ribbons, strict=True):
        zl = max(rm.lanes[i].centerline[:, 2].max() for i in r.lanes)
        assert rib.polygon[:, 2].max() == pytest.approx(zl, abs=0.05)
        assert r.elevated == (zl > 0.5)
    assert any(s.cls == 8 for s in rm.surfaces)
    for r, rib in zip(rm.roads, road_ribbons, strict=True):
        if r.kind == "highway":  # no sidewalk vertex beside a highway ribbon
            walk = [s for s in rm.surfaces if s.cls == 8]
            edge = rib.polygon[[0, len(rib.polygon) // 2], :2]
            for w in walk:
                assert np.linalg.norm(w.polygon[:, :2] - edge[0], axis=1).min() > 0.5
    x0, y0, x1, y1 = rm.bounds
    allp = np.vstack([ln.centerline[:, :2] for ln in rm.lanes])
    assert allp[:, 0].min() >= x0 and allp[:, 0].max() <= x1
    assert allp[:, 1].min() >= y0 and allp[:, 1].max() <= y1


SIZES = {  # expected drivable extent (x, y) [m], +-30 %
    "Town01": (400, 330),
    "Town02": (200, 200),
    "Town03": (450, 450),
    "Town05": (500, 500),
    "Town10": (350, 300),
    "Tiny": (150, 100),
}


@pytest.mark.parametrize("name", sorted(SIZES))
def test_town_sizes(name):
    x0, y0, x1, y1 = _rm(name).bounds
    ex, ey = SIZES[name]
    assert 0.7 * ex <= x1 - x0 <= 1.3 * ex
    assert 0.7 * ey <= y1 - y0 <= 1.3 * ey


def _find_route(
    rm: RoadMap, target: float, rng: np.random.Generator, tries: int = 4000
):
    """A lane path of ~target metres using no road twice (random restarts)."""
    starts = [ln.id for ln in rm.lanes if ln.junction_id < 0]
    lo, hi = 0.85 * target, 1.15 * target
    for _ in range(tries):
        cur = int(rng.choice(starts))
        path, used, length = [cur], {rm.lanes[cur].road_id}, rm.lanes[cur].length
        while length < lo:
            opts = []
            for c in rm.lanes[cur].successors:
                nxt = rm.lanes[c].successors[0]
                if rm.lanes[nxt].road_id not in used:
                    opts.append((c, nxt))
            if not opts:
                break
            c, nxt = opts[int(rng.integers(len(opts)))]
            path += [c, nxt]
            used.add(rm.lanes[nxt].road_id)
            length += rm.lanes[c].length + rm.lanes[nxt].length
            cur = nxt
        if lo <= length <= hi:
            return path, length
    return None, 0.0


def test_town05_long_routes():
    rm = _rm("Town05")
    rng = np.random.default_rng(2025)
    for target in TOWN05_LONG:
        path, length = _find_route(rm, target, rng)
        assert path is not None, target
        roads = [rm.lanes[i].road_id for i in path if rm.lanes[i].road_id >= 0]
        assert len(roads) == len(set(roads))
        assert abs(length - target) <= 0.15 * target
        # Consecutive lanes are linked.
        for a, b in zip(path[:-1], path[1:], strict=True):
            assert b in rm.lanes[a].successors


def test_town05_elevated_highway():
    rm = _rm("Town05")
    up = [r for r in rm.roads if r.elevated]
    assert up
    zmax = max(rm.lanes[i].centerline[:, 2].max() for r in up for i in r.lanes)
    assert 6.0 <= zmax <= 8.0


def test_report_stats(capsys):
    rows = []
    for name in NAMES:
        rm = _rm(name)
        rows.append(
            f"{name}: junctions {len(rm.junctions)}, lights {len(rm.traffic_lights)}, "
            f"stop signs {len(rm.stop_signs)}, lanes {len(rm.lanes)}, "
            f"{rm.total_lane_length / 1000:.2f} km of lanes, "
            f"{len(rm.spawn_points)} spawn points"
        )
        assert rm.total_lane_length > 500.0
    with capsys.disabled():
        print("\n" + "\n".join(rows))
