"""An authored MJCF scenario file once checked: its geoms and their classes.

``scenarios.authoring.check`` produces a ``Parsed``; ``scenarios.authoring.build``
turns it into PyMJCF fragments.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from lxml import etree

from scenarios.authoring.classes import ClassInfo
from scenarios.authoring.meta import Meta


@dataclass(eq=False)
class GeomInfo:
    """One geom of the file with its resolved class.

    Attributes:
        el: the lxml element.
        info: its semantic class.
        visual_only: ``contype="0" conaffinity="0"`` given: no collision twin.
        actor: body name of the actor it belongs to ("" for static geometry).
    """

    el: etree._Element
    info: ClassInfo
    visual_only: bool = False
    actor: str = ""


@dataclass(eq=False)
class Parsed:
    """A scenario file that passed the checks, ready to build.

    Attributes:
        path: the file.
        meta: its metadata.
        worldbody: the ``<worldbody>`` element.
        assets: ``<asset>`` children (materials, builtin textures).
        geoms: every geom with its class, in file order.
        actor_bodies: top-level ``<body>`` elements scripted by actors, by name.
    """

    path: Path
    meta: Meta
    worldbody: etree._Element
    assets: list = field(default_factory=list)
    geoms: list[GeomInfo] = field(default_factory=list)
    actor_bodies: dict[str, etree._Element] = field(default_factory=dict)


def child_elements(parent):
    """Child elements, without comments and processing instructions."""
    return [c for c in parent if isinstance(c.tag, str)]
