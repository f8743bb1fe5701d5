"""Dress a town: ``RoadMap`` + ``TownStyle`` + seed -> ``Scenery``.

Ground surfaces and markings become ``MeshPart``s; buildings, trees, street
furniture, signals, fences, guard rails and bridge decks become ``Prim``s with
their semantic classes. Placement uses an occupancy raster of the road surfaces
(``worlds.dressing.raster``), so nothing stands on a road, junction or sidewalk.
All randomness comes from ``np.random.default_rng(seed)``: the same inputs always
give the same scenery.

Example::

    road_map, style = towns.generate("Town05")
    road_map = with_lamp_names(road_map)
    scenery = dress(road_map, style, seed=0)
"""

from __future__ import annotations

import dataclasses

import numpy as np

from worlds.dressing import geom as g
from worlds.dressing import raster as R
from worlds.dressing.blocks import block_rows, find_blocks, paving
from worlds.dressing.bridges import bridges
from worlds.dressing.buildings import buildings
from worlds.dressing.props import (
    bushes,
    fences_and_rails,
    frontages,
    stop_sign,
    traffic_light,
    trees_and_lamps,
)
from worlds.dressing.rural import gable_roofs, hay_bales
from worlds.dressing.surfaces import lane_markings, stop_and_crosswalks, surface_meshes
from worlds.dressing.windows import house_windows
from worlds.roadmap import RoadMap
from worlds.scenery import Scenery, TownStyle
from worlds.semantics import SemanticClass as C

# Collision-primitive budgets (the whole town stays under ~1,500 geoms).
MAX_BUILDINGS = 420
MAX_TREES = 260
MAX_LAMPS = 160
MARGIN = 40.0  # [m] raster margin around the road-map bounds


def lamp_names(tl_id: int) -> tuple[str, str, str]:
    """Default MJCF geom names of a signal's (red, yellow, green) lamps."""
    return (f"tl{tl_id}_red", f"tl{tl_id}_yellow", f"tl{tl_id}_green")


def with_lamp_names(rm: RoadMap) -> RoadMap:
    """The road map with every traffic light's empty lamp names filled in."""
    if all(all(tl.lamps) for tl in rm.traffic_lights):
        return rm
    tls = tuple(
        tl if all(tl.lamps) else dataclasses.replace(tl, lamps=lamp_names(tl.id))
        for tl in rm.traffic_lights
    )
    return dataclasses.replace(rm, traffic_lights=tls)


def scenery_bounds(rm: RoadMap) -> tuple[float, float, float, float]:
    """Bounds [m] of everything the dressing may place: road-map bounds + margin."""
    pts = [np.asarray(rm.bounds, dtype=np.float64).reshape(2, 2)]
    for s in rm.surfaces:
        pts.append(np.asarray(s.polygon)[:, :2])
    for ln in rm.lanes:
        pts.append(ln.centerline[:, :2])
    p = np.concatenate(pts)
    lo, hi = p.min(axis=0) - MARGIN, p.max(axis=0) + MARGIN
    return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))


def _lane_polygon(ln) -> np.ndarray:
    left = g.offset(ln.centerline, ln.width / 2)
    right = g.offset(ln.centerline, -ln.width / 2)
    return np.concatenate([left, right[::-1]])[:, :2]


def occupancy(rm: RoadMap, bounds) -> R.Raster:
    """Raster of roads, decks, sidewalks, water, fields and junction zones."""
    ras = R.Raster(bounds, 0.5)
    elevated = {r.id for r in rm.roads if r.elevated}
    ground_roads, decks = [], []
    for ln in rm.lanes:
        high = ln.road_id in elevated and ln.centerline[:, 2].max() > 0.5
        (decks if high else ground_roads).append(_lane_polygon(ln))
    by_flag: dict[int, list[np.ndarray]] = {}
    for s in rm.surfaces:
        poly = np.asarray(s.polygon)
        z = float(poly[:, 2].mean()) if poly.shape[1] > 2 else 0.0
        cls = int(s.cls)
        if cls == C.ROAD:
            flag = R.ELEVATED if z > 1.0 else R.ROAD
        elif cls == C.SIDEWALK:
            flag = R.ELEVATED if z > 1.0 else R.SIDEWALK
        elif cls == C.WATER:
            flag = R.WATER
        elif cls in (C.TERRAIN, C.GROUND):
            flag = R.FIELD
        else:
            continue
        by_flag.setdefault(flag, []).append(poly[:, :2])
    ras.fill_many(ground_roads, R.ROAD)
    ras.fill_many(decks, R.ELEVATED)
    for flag, polys in sorted(by_flag.items()):
        ras.fill_many(polys, flag)
    ras.fill_many([np.asarray(j.polygon)[:, :2] for j in rm.junctions], R.JUNCTION)
    ras.dilate(R.JUNCTION, 4.0)
    ras.dilate(R.ELEVATED, 1.5)
    return ras


def dress(rm: RoadMap, style: TownStyle, seed: int = 0) -> Scenery:
    """Build the static scenery of a town.

    Args:
        rm: the road map (with lamp names set; see ``with_lamp_names``).
        style: how to dress it.
        seed: scenery seed; same inputs give the same ``Scenery``.

    Returns:
        Surfaces and markings as meshes; buildings, vegetation, poles, signals,
        signs, fences, guard rails and bridges as primitives.
    """
    rng = np.random.default_rng(seed)
    bounds = scenery_bounds(rm)
    ras = occupancy(rm, bounds)
    sc = Scenery()
    sc.meshes += surface_meshes(rm, rng)
    sc.meshes += lane_markings(rm)
    sc.meshes += stop_and_crosswalks(rm)
    for tl in rm.traffic_lights:
        names = tl.lamps if all(tl.lamps) else lamp_names(tl.id)
        sc.prims += traffic_light(rm, tl, names)
    for ss in rm.stop_signs:
        sc.prims += stop_sign(ss)
    for p in sc.prims:
        if p.collide:
            ras.fill(g.rect(p.pos, 0.0, (1.0, 1.0)), R.PROP)
    sc.prims += bridges(rm, ras)
    fronts = frontages(rm, ras)
    street = [f for f in fronts if not f.elevated and f.kind not in ("highway", "ramp")]
    total = sum(f.length for f in street)
    trees = style.tree_spacing
    if trees > 0:
        trees = max(trees, total / MAX_TREES * (0.5 if style.rural else 0.8))
    lamps = style.lamp_spacing
    if lamps > 0:
        lamps = max(lamps, sum(f.length for f in fronts if not f.elevated) / MAX_LAMPS)
    sc.prims += trees_and_lamps(
        fronts, ras, rng, trees, lamps, style.rural, regular=style.regular_trees
    )
    center = np.array([(bounds[0] + bounds[2]) / 2, (bounds[1] + bounds[3]) / 2])
    radius = 0.5 * float(np.hypot(bounds[2] - bounds[0], bounds[3] - bounds[1]))
    if style.frontage > 0 and not style.rural:
        blocks = find_blocks(ras)
        if style.paved_blocks:
            sc.meshes += paving(blocks)
        rows, windows = block_rows(blocks, ras, style, rng, center, radius)
        sc.prims += rows
        sc.meshes += windows
    mean_w = 30.0 if style.rural else 14.0
    expected = total * style.building_density / mean_w
    if style.rural:
        expected *= 0.4
    scale = max(1.0, expected / MAX_BUILDINGS)
    houses = buildings(
        fronts,
        ras,
        style,
        rng,
        center=center,
        radius=radius,
        width_scale=scale,
    )
    sc.prims += houses
    if not style.downtown:
        sc.meshes += gable_roofs(houses, 11.0 if style.rural else 9.0)
    if style.windows:
        sc.meshes += house_windows(houses)
    if style.rural:
        sc.prims += hay_bales(ras, rng)
    sc.prims += bushes(fronts, ras, rng, style.setback)
    sc.prims += fences_and_rails(fronts, ras, style.fences)
    return sc
