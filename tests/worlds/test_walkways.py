"""Tests of the pedestrian walkway graph (worlds.network.walkways, RoadMap.walkways)."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from sim.sensors import GroundLabeler
from worlds import towns
from worlds.network import walkways as NW
from worlds.roadmap import RoadMap
from worlds.semantics import SemanticClass

CITY = ("Tiny", "Town01", "Town03", "Town05", "Town10")
SOME = ("Tiny", "Town04", "Town05", "Town07")
KERB_TOL = 0.25  # [m] zebra end to corner kerb: the measured gap is <= 0.22 m


@functools.cache
def _rm(name: str) -> RoadMap:
    return towns.generate(name, 0)[0]


@functools.cache
def _labeler(name: str) -> GroundLabeler:
    return GroundLabeler(_rm(name).surfaces, resolution=0.05)


def _dist_to_convex(pts: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """``(K,)`` distance [m] from points to a convex polygon (0 inside)."""
    a = poly
    d = np.roll(poly, -1, axis=0) - a
    rel = pts[:, None, :] - a[None]
    cross = d[None, :, 0] * rel[..., 1] - d[None, :, 1] * rel[..., 0]
    inside = (cross >= 0).all(1) | (cross <= 0).all(1)
    t = np.clip((rel * d[None]).sum(2) / (d**2).sum(1)[None], 0.0, 1.0)
    foot = a[None] + t[..., None] * d[None]
    dist = np.linalg.norm(pts[:, None, :] - foot, axis=2).min(1)
    return np.where(inside, 0.0, dist)


def _dense(line: np.ndarray, step: float = 0.05) -> np.ndarray:
    s = np.concatenate(
        [[0.0], np.cumsum(np.linalg.norm(np.diff(line[:, :2], axis=0), axis=1))]
    )
    t = np.linspace(0.0, s[-1], max(2, int(s[-1] / step) + 1))
    return np.stack([np.interp(t, s, line[:, k]) for k in range(line.shape[1])], 1)


@pytest.mark.parametrize("name", SOME)
def test_ids_twins_and_successors(name):
    ws = _rm(name).walkways
    assert len(ws) % 2 == 0 and len(ws) > 0
    for i, w in enumerate(ws):
        assert w.id == i
        t = ws[NW.twin(i)]
        assert t.kind == w.kind and t.crosswalk_id == w.crosswalk_id
        np.testing.assert_array_equal(t.polyline, w.polyline[::-1])
        assert w.polyline.shape[1] == 3 and len(w.polyline) >= 2
        assert NW.twin(i) in w.successors
        for k in w.successors:
            # every successor starts where this walkway ends (exactly: shared node)
            gap = np.linalg.norm(ws[k].polyline[0] - w.polyline[-1])
            assert gap < 0.3, (name, i, k, gap)
            assert gap < 1e-6
        if w.kind == "crosswalk":
            # crossings start and end on sidewalks
            assert any(ws[k].kind == "sidewalk" for k in w.successors)
            assert w.junction_id == _rm(name).crosswalks[w.crosswalk_id].junction_id
        else:
            assert w.crosswalk_id == -1 and w.junction_id == -1 and w.lanes == ()


@pytest.mark.parametrize("name", SOME)
def test_points_on_sidewalks_or_crosswalks(name):
    rm = _rm(name)
    lab = _labeler(name)
    polys = [np.asarray(c.polygon)[:, :2] for c in rm.crosswalks]
    worst = 0.0
    for w in rm.walkways[::2]:
        if w.kind == "sidewalk":
            cls = lab.classify(w.polyline)
            assert (cls == SemanticClass.SIDEWALK).all(), (name, w.id)
            dense = _dense(w.polyline)
            assert (lab.classify(dense) == SemanticClass.SIDEWALK).all(), (name, w.id)
            continue
        poly = polys[w.crosswalk_id]
        v = w.polyline  # A, B on the sidewalk; the two road points inside the zebra
        assert (lab.classify(v[[0, 1, 4, 5]]) == SemanticClass.SIDEWALK).all()
        assert (_dist_to_convex(v[2:4, :2], poly) == 0.0).all()
        dense = _dense(v)
        on_sw = lab.classify(dense) == SemanticClass.SIDEWALK
        d = _dist_to_convex(dense[:, :2], poly)
        off = np.where(on_sw, 0.0, d)
        worst = max(worst, float(off.max()))
        assert off.max() <= KERB_TOL, (name, w.id, off.max())
    print(f"{name}: largest kerb gap walked off both surfaces {worst:.3f} m")


@pytest.mark.parametrize("name", ("Tiny", "Town05"))
def test_heights(name):
    rm = _rm(name)
    lane_pts = np.vstack([ln.centerline for ln in rm.lanes])
    for w in rm.walkways[::2]:  # the twins are the same points
        if w.kind == "sidewalk":
            p = w.polyline
            d = np.linalg.norm(p[:, None, :2] - lane_pts[None, :, :2], axis=2)
            dz = p[:, None, 2] - 0.15 - lane_pts[None, :, 2]
            # the nearest lane point at (about) the same level is 0.15 m below
            near = np.where(np.abs(dz) < 1.0, d, np.inf).argmin(1)
            np.testing.assert_allclose(
                p[:, 2] - 0.15, lane_pts[near, 2], atol=0.1, err_msg=f"{w.id}"
            )
        else:
            top, road = w.polyline[[0, 1, 4, 5], 2], w.polyline[2:4, 2]
            assert np.all(np.abs(top - road.mean() - 0.15) < 0.05)
    if name == "Tiny":  # flat town: sidewalks at 0.15 m, crossings on the road
        for w in rm.walkways:
            z = w.polyline[:, 2]
            if w.kind == "sidewalk":
                np.testing.assert_allclose(z, 0.15, atol=1e-9)
            else:
                np.testing.assert_allclose(z[2:4], 0.0, atol=1e-9)


@pytest.mark.parametrize("name", ("Tiny", "Town05"))
def test_crossing_lanes(name):
    rm = _rm(name)
    dense = [_dense(ln.centerline, 0.05)[:, :2] for ln in rm.lanes]
    pts = np.vstack(dense)
    owner = np.repeat(np.arange(len(rm.lanes)), [len(d) for d in dense])
    n_cross = 0
    for w in rm.walkways:
        if w.kind != "crosswalk":
            continue
        n_cross += 1
        poly = np.asarray(rm.crosswalks[w.crosswalk_id].polygon)[:, :2]
        near = ((pts >= poly.min(0) - 0.1) & (pts <= poly.max(0) + 0.1)).all(1)
        inside = _dist_to_convex(pts[near], poly) == 0.0
        expect = sorted(set(owner[near][inside].tolist()))
        assert w.lanes == tuple(expect), (w.id, w.lanes, expect)
        assert len(w.lanes) >= 2
        for lid in w.lanes:
            ln = rm.lanes[lid]
            assert ln.junction_id == w.junction_id
            # the lane runs along the road, across the pedestrian's line
            a, b = w.polyline[2, :2], w.polyline[3, :2]
            u = (b - a) / np.linalg.norm(b - a)
            s, _ = ln.local_coordinates(0.5 * (a + b))
            h = ln.heading_at(s)
            assert abs(np.cos(h) * u[0] + np.sin(h) * u[1]) < 0.5
    assert n_cross == 2 * len(
        {w.crosswalk_id for w in rm.walkways if w.crosswalk_id >= 0}
    )


@pytest.mark.parametrize("name", towns.TOWN_NAMES)
def test_connected(name):
    ws = _rm(name).walkways
    comps = NW.components(ws)
    assert sum(len(c) for c in comps) == len(ws)
    for comp in comps:
        members = set(comp)
        for start in comp[:: max(1, len(comp) // 5)]:
            seen, stack = {start}, [start]
            while stack:
                u = stack.pop()
                for v in ws[u].successors:
                    if v not in seen:
                        seen.add(v)
                        stack.append(v)
            assert seen == members, (name, start)
    if name in CITY:
        assert len(comps) == 1
    n_cw = len({w.crosswalk_id for w in ws if w.crosswalk_id >= 0})
    print(f"{name}: {len(ws)} walkways, {len(comps)} components, {n_cw} crossings")


def test_crossings_per_town():
    """Every crosswalk of a city town gets a crossing (their corners have kerbs)."""
    for name in CITY:
        rm = _rm(name)
        got = {w.crosswalk_id for w in rm.walkways if w.kind == "crosswalk"}
        assert got == set(range(len(rm.crosswalks))) or name == "Town05"
    rm = _rm("Town05")  # 4 crosswalks next to arms without a sidewalk get none
    got = {w.crosswalk_id for w in rm.walkways if w.kind == "crosswalk"}
    assert len(got) == len(rm.crosswalks) - 4


def test_deterministic_and_json():
    a = towns.generate("Tiny", 0)[0]
    b = towns.generate("Tiny", 0)[0]
    assert a.dumps() == b.dumps()
    back = RoadMap.from_json(a.to_json())
    assert len(back.walkways) == len(a.walkways)
    for wa, wb in zip(a.walkways, back.walkways, strict=True):
        np.testing.assert_array_equal(wa.polyline, wb.polyline)
        assert wa.successors == wb.successors and wa.lanes == wb.lanes
        assert (wa.kind, wa.crosswalk_id, wa.junction_id) == (
            wb.kind,
            wb.crosswalk_id,
            wb.junction_id,
        )
    c = towns.generate("Tiny", 3)[0]
    assert len(c.walkways) == len(a.walkways)  # same graph, jittered geometry
    assert not np.allclose(c.walkways[0].polyline[0], a.walkways[0].polyline[0])
