"""The static scenery of a town, as data: primitives and meshes with semantic classes.

``worlds.dressing`` turns a ``RoadMap`` and a ``TownStyle`` into a ``Scenery``;
``worlds.builder`` turns a ``Scenery`` into MJCF (merging static visuals into a few
meshes per class and tile, keeping collision primitives in a hidden group).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


def yaw_quat(yaw: float) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z) of a rotation by ``yaw`` [rad] about +z."""
    return (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


@dataclass(frozen=True)
class TownStyle:
    """How a town is dressed beyond its roads.

    Attributes:
        building_density: share of road frontage lined with buildings, 0..1.
        building_height: (min, max) building height [m].
        building_depth: (min, max) building footprint depth from the street [m].
        setback: gap between sidewalk edge and building front [m].
        tree_spacing: mean distance between street trees [m]; 0 for none.
        lamp_spacing: distance between street lamps [m]; 0 for none.
        fences: fences along rural roads and fields.
        rural: barns and fields instead of blocks of houses.
        downtown: tall towers near the centre.
        sidewalk_width: [m].
        ground_class: semantic class of the open ground (TERRAIN or GROUND).
        frontage: share of each enclosed block's perimeter lined with a
            continuous row of buildings (perimeter blocks), 0..1; 0 keeps the
            scattered frontage buildings only.
        row_width: (min, max) width [m] of one row building along the street.
        paved_blocks: block interiors are paved (class GROUND, grey), not grass.
        windows: window quads on the street facades of row buildings.
        regular_trees: street trees and lamps at a fixed rhythm (no jitter).
    """

    building_density: float = 0.7
    building_height: tuple[float, float] = (6.0, 18.0)
    building_depth: tuple[float, float] = (10.0, 20.0)
    setback: float = 1.0
    tree_spacing: float = 25.0
    lamp_spacing: float = 30.0
    fences: bool = False
    rural: bool = False
    downtown: bool = False
    sidewalk_width: float = 3.0
    ground_class: int = 22
    frontage: float = 0.0
    row_width: tuple[float, float] = (10.0, 22.0)
    paved_blocks: bool = False
    windows: bool = False
    regular_trees: bool = False


@dataclass(frozen=True)
class Prim:
    """One static primitive part of the scenery.

    Attributes:
        kind: "box", "cylinder", "sphere" or "capsule".
        pos: centre [m].
        size: MuJoCo half-sizes [m] (box: 3; cylinder / capsule: radius, half-length;
            sphere: radius).
        cls: semantic class id.
        rgba: colour.
        quat: orientation (w, x, y, z).
        collide: also an obstacle collision primitive (group 3, obstacle bit).
        ground: the collision primitive carries the ground bit too, so wheels drive
            on it (bridge decks, ramps).
        name: if set, the part stays its own named geom instead of being merged
            (signal lamps, whose colour changes at run time).
        visual: False for a collision-only part (no render geometry), e.g. the
            solid box standing in for a see-through fence.
    """

    kind: str
    pos: tuple[float, float, float]
    size: tuple[float, ...]
    cls: int
    rgba: tuple[float, float, float, float] = (0.5, 0.5, 0.5, 1.0)
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    collide: bool = False
    ground: bool = False
    name: str = ""
    visual: bool = True


@dataclass(frozen=True, eq=False)
class MeshPart:
    """A triangle mesh of static visual geometry (roads, markings, sidewalks, ...).

    Attributes:
        vertices: ``(N, 3)`` float64 [m].
        faces: ``(M, 3)`` int32 vertex indices, counter-clockwise seen from outside.
        cls: semantic class id.
        rgba: colour.
    """

    vertices: np.ndarray
    faces: np.ndarray
    cls: int
    rgba: tuple[float, float, float, float] = (0.5, 0.5, 0.5, 1.0)


@dataclass
class Scenery:
    """All static geometry of a town."""

    prims: list[Prim] = field(default_factory=list)
    meshes: list[MeshPart] = field(default_factory=list)
