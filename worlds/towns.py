"""The towns: CARLA-like road networks and their dressing styles.

``generate(name, seed)`` is the public entry point: it builds the town's road graph
(``worlds.network``), jittered by the seed, into a ``RoadMap`` and returns it with the
town's ``TownStyle``.
"""

from __future__ import annotations

from collections.abc import Callable

from worlds import net_towns, net_towns_city, net_towns_highway
from worlds.errors import WorldNotFoundError
from worlds.network import NetworkSpec, build_roadmap
from worlds.roadmap import RoadMap
from worlds.scenery import TownStyle

GENERATOR_VERSION = "2"

from worlds import TOWN_NAMES  # noqa: E402 - the catalogue order lives there

_SPECS: dict[str, Callable[[], NetworkSpec]] = {
    "Town01": net_towns.town01,
    "Town02": net_towns.town02,
    "Town03": net_towns_city.town03,
    "Town04": net_towns_highway.town04,
    "Town05": net_towns_city.town05,
    "Town06": net_towns_highway.town06,
    "Town07": net_towns.town07,
    "Town10": net_towns_city.town10,
    "Tiny": net_towns.tiny,
}

_STYLES: dict[str, TownStyle] = {
    "Town01": TownStyle(
        building_density=0.6,
        building_height=(6.5, 14.0),
        building_depth=(10.0, 18.0),
        frontage=0.75,
        row_width=(8.0, 18.0),
        windows=True,
        regular_trees=True,
    ),
    "Town02": TownStyle(
        building_density=0.7,
        building_height=(6.5, 13.0),
        building_depth=(10.0, 16.0),
        frontage=0.8,
        row_width=(8.0, 16.0),
        windows=True,
        regular_trees=True,
    ),
    "Town03": TownStyle(
        building_density=0.85,
        building_height=(8.0, 30.0),
        building_depth=(12.0, 22.0),
        setback=0.5,
        tree_spacing=16.0,
        lamp_spacing=32.0,
        frontage=0.95,
        row_width=(10.0, 24.0),
        paved_blocks=True,
        windows=True,
        regular_trees=True,
    ),
    "Town04": TownStyle(
        building_density=0.4, building_height=(5.0, 12.0), tree_spacing=30.0
    ),
    "Town05": TownStyle(
        building_density=0.75,
        building_height=(7.0, 17.0),
        building_depth=(12.0, 20.0),
        setback=0.5,
        tree_spacing=20.0,
        frontage=0.85,
        row_width=(10.0, 22.0),
        paved_blocks=True,
        windows=True,
        regular_trees=True,
    ),
    "Town06": TownStyle(
        building_density=0.2,
        building_height=(5.0, 10.0),
        tree_spacing=35.0,
        lamp_spacing=50.0,
    ),
    "Town07": TownStyle(
        building_density=0.2,
        building_height=(4.0, 9.0),
        building_depth=(8.0, 14.0),
        setback=4.0,
        tree_spacing=15.0,
        lamp_spacing=0.0,
        fences=True,
        rural=True,
        sidewalk_width=1.5,
        ground_class=22,
    ),
    "Town10": TownStyle(
        building_density=0.95,
        building_height=(12.0, 60.0),
        building_depth=(14.0, 24.0),
        setback=0.5,
        tree_spacing=12.5,
        lamp_spacing=25.0,
        downtown=True,
        sidewalk_width=4.0,
        ground_class=14,
        frontage=1.0,
        row_width=(12.0, 26.0),
        paved_blocks=True,
        windows=True,
        regular_trees=True,
    ),
    "Tiny": TownStyle(building_density=0.5, building_height=(6.0, 12.0)),
}


def canonical_name(name: str) -> str:
    """The canonical spelling of a town name (case-insensitive lookup).

    Raises:
        WorldNotFoundError: if the name is not a known town.
    """
    for t in TOWN_NAMES:
        if t.lower() == str(name).lower() and t in _SPECS:
            return t
    raise WorldNotFoundError(
        f"town: expected one of {', '.join(t for t in TOWN_NAMES if t in _SPECS)}, "
        f"got {name!r}; to fix, pass one of those names"
    )


def generate(name: str, seed: int = 0) -> tuple[RoadMap, TownStyle]:
    """Generate a town's road map and style.

    Deterministic: the same ``(name, seed)`` gives a byte-identical
    ``roadmap.dumps()``; another seed jitters junction positions by a few metres.

    Args:
        name: town name, case-insensitive (e.g. "Town05", "town05", "Tiny").
        seed: jitter seed.

    Returns:
        ``(roadmap, style)``.

    Raises:
        WorldNotFoundError: for an unknown town name.
    """
    town = canonical_name(name)
    net = _SPECS[town]()
    style = _STYLES[town]
    if net.sidewalk_width != style.sidewalk_width:
        from dataclasses import replace

        net = replace(net, sidewalk_width=style.sidewalk_width)
    return build_roadmap(net, town, int(seed)), style
