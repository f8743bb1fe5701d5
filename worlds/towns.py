"""The towns: one table of CARLA-like road networks and their dressing styles.

``TOWNS`` maps each town name to its ``Town``: the function that builds its road
graph (``worlds.network``) and its ``TownStyle`` (how ``worlds.dressing`` dresses
it). It is the one place a town is declared; ``register_town`` adds one.
``generate(name, seed)`` is the public entry point: it builds the town's road graph,
jittered by the seed, into a ``RoadMap`` and returns it with the town's style.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

from worlds.errors import WorldNotFoundError
from worlds.network import city_towns, highway_towns, small_towns
from worlds.network.spec import NetworkSpec
from worlds.scenery import TownStyle

if TYPE_CHECKING:
    from worlds.roadmap import RoadMap

GENERATOR_VERSION = "2"


@dataclass(frozen=True)
class Town:
    """One town of the catalogue.

    Attributes:
        name: canonical name, e.g. ``"Town05"`` (lookups are case-insensitive); the
            world is cached under ``<name lower>/``.
        network: builds the town's road graph; called without arguments, it must
            return the same spec every time (the seed's jitter is applied later).
        style: how the town is dressed (buildings, trees, lamps, sidewalk width,
            ground class).
    """

    name: str
    network: Callable[[], NetworkSpec]
    style: TownStyle


TOWNS: dict[str, Town] = {}


def register_town(town: Town) -> Town:
    """Add a town to ``TOWNS`` (after the built-in ones).

    Args:
        town: the town; its name must not match a known one, ignoring case, nor a
            package of ``worlds`` (the built files go to ``worlds/<name lower>/``).

    Returns:
        ``town``, so a module can keep it.

    Raises:
        ValueError: the name is empty or already taken.
    """
    taken = [t for t in TOWNS if t.lower() == town.name.lower()]
    if (Path(__file__).parent / town.name.lower() / "__init__.py").is_file():
        taken.append(f"the package worlds.{town.name.lower()}")
    if not town.name or taken:
        raise ValueError(
            f"town name: expected a new name, got {town.name!r} (taken: {taken}); "
            "to fix, pick another name"
        )
    TOWNS[town.name] = town
    return town


for _town in (
    Town(
        "Town01",
        small_towns.town01,
        TownStyle(
            building_density=0.6,
            building_height=(6.5, 14.0),
            building_depth=(10.0, 18.0),
            frontage=0.75,
            row_width=(8.0, 18.0),
            windows=True,
            regular_trees=True,
        ),
    ),
    Town(
        "Town02",
        small_towns.town02,
        TownStyle(
            building_density=0.7,
            building_height=(6.5, 13.0),
            building_depth=(10.0, 16.0),
            frontage=0.8,
            row_width=(8.0, 16.0),
            windows=True,
            regular_trees=True,
        ),
    ),
    Town(
        "Town03",
        city_towns.town03,
        TownStyle(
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
    ),
    Town(
        "Town04",
        highway_towns.town04,
        TownStyle(
            building_density=0.4,
            building_height=(5.0, 12.0),
            tree_spacing=30.0,
        ),
    ),
    Town(
        "Town05",
        city_towns.town05,
        TownStyle(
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
    ),
    Town(
        "Town06",
        highway_towns.town06,
        TownStyle(
            building_density=0.2,
            building_height=(5.0, 10.0),
            tree_spacing=35.0,
            lamp_spacing=50.0,
        ),
    ),
    Town(
        "Town07",
        small_towns.town07,
        TownStyle(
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
    ),
    Town(
        "Town10",
        city_towns.town10,
        TownStyle(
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
    ),
    Town(
        "Tiny",
        small_towns.tiny,
        TownStyle(
            building_density=0.5,
            building_height=(6.0, 12.0),
        ),
    ),
):
    register_town(_town)

# The built-in towns, in catalogue order (the Gymnasium ids ``mjtown/<name>-v0``).
TOWN_NAMES: tuple[str, ...] = tuple(TOWNS)


def canonical_name(name: str) -> str:
    """The canonical spelling of a town name (case-insensitive lookup).

    Raises:
        WorldNotFoundError: if the name is not a known town.
    """
    for t in TOWNS:
        if t.lower() == str(name).lower():
            return t
    raise WorldNotFoundError(
        f"town: expected one of {', '.join(TOWNS)}, "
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
    # Imported here, not at the top: the Gymnasium hook reads TOWN_NAMES when
    # gymnasium is imported, and the road-map builder would add ~0.1 s to that.
    from worlds.network.build import build_roadmap

    town = TOWNS[canonical_name(name)]
    net = town.network()
    if net.sidewalk_width != town.style.sidewalk_width:
        net = replace(net, sidewalk_width=town.style.sidewalk_width)
    return build_roadmap(net, town.name, int(seed)), town.style
