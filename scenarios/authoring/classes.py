"""The semantic class names an authored MJCF scenario may give its geoms.

A geom says what it is with ``class="NAME"`` (on the geom, or ``childclass`` on a
body above it) or with ``user="ID"``; the loader turns that into the geom's
``user`` (the class id that segmentation and LiDAR read), its geom groups and its
contact bits (``worlds.semantics``). Names are the 23 CARLA 0.9.10 tags in snake case
(``traffic_sign``, ``guard_rail``, ...; ``unlabeled`` and ``sky`` excepted: no
prop is either) plus a few prop aliases, which also pick a default colour:

| alias | class | id | default rgba |
| --- | --- | --- | --- |
| cone | static | 19 | orange |
| barrier | static | 19 | red |
| sign | traffic_sign | 12 | yellow |
| car, truck | vehicle | 10 | white |
| person | pedestrian | 4 | dark blue |

Cones and barriers are **static (19)**: CARLA tags a mesh by the folder it lives
in, and its traffic cones and street barriers are immovable props under
``Static/Static`` ("fire hydrants, fixed benches, ..."); ``dynamic`` (20) is for
props that move ("movable trash bins, buggies, ..."). Here props do not move
unless they are scripted actors, so cones are static.
"""

from __future__ import annotations

from dataclasses import dataclass

from worlds import semantics
from worlds.semantics import PALETTE, SemanticClass

# Classes whose surfaces wheels drive on: their collision geoms carry the ground
# bit as well as the obstacle bit (as the town's bridge decks do).
GROUND_CLASSES = frozenset(
    {
        SemanticClass.ROAD,
        SemanticClass.ROAD_LINE,
        SemanticClass.SIDEWALK,
        SemanticClass.GROUND,
        SemanticClass.BRIDGE,
        SemanticClass.RAIL_TRACK,
        SemanticClass.TERRAIN,
        SemanticClass.WATER,
    }
)
_NOT_PROPS = frozenset({SemanticClass.UNLABELED, SemanticClass.SKY})


@dataclass(frozen=True)
class ClassInfo:
    """What a semantic class name means for a geom.

    Attributes:
        name: the name written in ``class=`` (a CARLA tag or an alias).
        cls: semantic class id (``worlds.semantics.SemanticClass``).
        rgba: default colour when the geom gives none.
        bits: contype = conaffinity of its collision geom (``worlds.semantics``).
    """

    name: str
    cls: int
    rgba: tuple[float, float, float, float]
    bits: int


def _palette_rgba(cls: SemanticClass) -> tuple[float, float, float, float]:
    r, g, b = (float(c) / 255.0 for c in PALETTE[int(cls)])
    return (round(r, 3), round(g, 3), round(b, 3), 1.0)


def _bits(cls: SemanticClass) -> int:
    if cls in GROUND_CLASSES:
        return semantics.GROUND_BIT | semantics.OBSTACLE_BIT
    return semantics.OBSTACLE_BIT


def _build() -> dict[str, ClassInfo]:
    out: dict[str, ClassInfo] = {}
    for c in SemanticClass:
        if c in _NOT_PROPS:
            continue
        name = c.name.lower()
        out[name] = ClassInfo(name, int(c), _palette_rgba(c), _bits(c))
    aliases = {
        "cone": (SemanticClass.STATIC, (1.0, 0.42, 0.0, 1.0)),
        "barrier": (SemanticClass.STATIC, (0.85, 0.1, 0.08, 1.0)),
        "sign": (SemanticClass.TRAFFIC_SIGN, (0.95, 0.8, 0.1, 1.0)),
        "car": (SemanticClass.VEHICLE, (0.9, 0.9, 0.9, 1.0)),
        "truck": (SemanticClass.VEHICLE, (0.9, 0.9, 0.9, 1.0)),
        "person": (SemanticClass.PEDESTRIAN, (0.15, 0.2, 0.4, 1.0)),
    }
    for name, (c, rgba) in aliases.items():
        out[name] = ClassInfo(name, int(c), rgba, _bits(c))
    return out


CLASSES: dict[str, ClassInfo] = _build()
"""Every name ``class=`` and ``childclass=`` accept, with what it sets."""

_BY_ID = {
    info.cls: info
    for info in CLASSES.values()
    if info.name == SemanticClass(info.cls).name.lower()
}


def by_id(cls: int) -> ClassInfo | None:
    """The ``ClassInfo`` of a class id given as ``user="ID"`` (None: not a prop)."""
    return _BY_ID.get(int(cls))


def names() -> str:
    """The accepted class names, comma-separated, for error messages."""
    return ", ".join(sorted(CLASSES))
