"""Build the PyMJCF parts of an authored scenario and attach them to a town.

Static geometry becomes one fragment, attached at the placement frame: each geom
is a visual (group 1, no contacts) plus a collision twin ``NAME_col`` (group 3,
``OBSTACLE_BIT``, plus ``GROUND_BIT`` for drivable classes), both with the
geom's class in ``user``. A geom's own ``rgba`` or ``material`` is its colour; the
class colour only fills in when it gives neither. Each actor body becomes a mocap
body ``SCENARIO_BODY`` in the world body, with its geoms (group 0: rendered,
LiDAR-visible and colliding, as NPC pedestrians) in an attached fragment. Elements
are added one attribute at a time so that every bad attribute is reported with its
line.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import mujoco
import numpy as np
from dm_control import mjcf

from scenarios.authoring.parsed import GeomInfo, Parsed, child_elements
from scenarios.problems import Problem
from worlds import semantics

_SKIP = {"class", "childclass"}
_ELEMENT_NAME = re.compile(r"Element name '([^']*)'")
_IN_TAG = re.compile(r" in (\w+)\s*$", re.M)


@dataclass
class Built:
    """The result of a build: what was added, and every problem met.

    Attributes:
        frame: the attachment frame of the static fragment (None if no statics).
        mocap: mocap body element per actor body name.
        lines: element name (as written in the fragment) -> file line.
        problems: attribute problems, with lines.
    """

    frame: object = None
    mocap: dict = field(default_factory=dict)
    lines: dict[str, int] = field(default_factory=dict)
    problems: list[Problem] = field(default_factory=list)


def yaw_quat(yaw: float) -> np.ndarray:
    """``(4,)`` unit quaternion (w, x, y, z) of a rotation by ``yaw`` [rad] about z."""
    return np.array([math.cos(0.5 * yaw), 0.0, 0.0, math.sin(0.5 * yaw)])


class _Builder:
    def __init__(self, parsed: Parsed, built: Built) -> None:
        self.parsed, self.built = parsed, built
        self.name = str(parsed.path)
        self.geoms = {id(g.el): g for g in parsed.geoms}
        self.counts: dict[str, int] = {}

    def auto_name(self, el) -> str:
        name = el.get("name")
        if name:
            return name
        base = f"{el.tag}_L{el.sourceline}"
        k = self.counts.get(base, 0)
        self.counts[base] = k + 1
        return base if k == 0 else f"{base}_{k}"

    def add(self, parent, tag: str, name: str, line: int, attrs: dict):
        """Add one element, setting attributes one by one; None on a bad name."""
        try:
            el = parent.add(tag, name=name)
        except (AttributeError, ValueError) as exc:
            self.problem(line, f"<{tag}> name", exc, "give each element its own name")
            return None
        self.built.lines[name] = line
        for k, v in attrs.items():
            try:
                el.set_attributes(**{k: v})
            except (AttributeError, ValueError) as exc:
                self.problem(line, f"<{tag}> {k}", exc, "see the MuJoCo XML reference")
        return el

    def problem(self, line: int, fld: str, exc: Exception, fix: str) -> None:
        msg = str(exc).replace("\n", " ")
        if "is not a valid attribute" in msg:
            fix = "remove it or check the spelling"
        p = Problem(self.name, line, fld, msg, fix)
        if p not in self.built.problems:  # a geom's visual and collision twins
            self.built.problems.append(p)

    def assets(self, frag) -> None:
        for el in self.parsed.assets:
            attrs = {k: v for k, v in el.attrib.items() if k not in _SKIP | {"name"}}
            self.add(frag.asset, el.tag, self.auto_name(el), el.sourceline, attrs)

    def children(self, src, dst, actor: bool) -> None:
        for el in child_elements(src):
            if (
                el.tag == "body"
                and el.get("name") in self.parsed.actor_bodies
                and not actor
            ):
                continue  # actors are built apart, as mocap bodies
            attrs = {k: v for k, v in el.attrib.items() if k not in _SKIP | {"name"}}
            if el.tag == "geom":
                self.geom(dst, self.geoms[id(el)], attrs, actor)
                continue
            out = self.add(dst, el.tag, self.auto_name(el), el.sourceline, attrs)
            if out is not None and el.tag == "body":
                self.children(el, out, actor)

    def geom(self, dst, g: GeomInfo, attrs: dict, actor: bool) -> None:
        name, line = self.auto_name(g.el), g.el.sourceline
        attrs.pop("user", None)
        for k in ("group", "contype", "conaffinity"):
            attrs.pop(k, None)
        if "rgba" not in attrs and "material" not in attrs:
            attrs["rgba"] = list(g.info.rgba)  # the class colour, unless authored
        cls = [g.info.cls]
        if actor:
            bits = semantics.OBSTACLE_BIT
            self.add(
                dst,
                "geom",
                name,
                line,
                {
                    **attrs,
                    "user": cls,
                    "group": semantics.GROUP_DYNAMIC,
                    "contype": bits,
                    "conaffinity": bits,
                },
            )
            return
        vis = {
            **attrs,
            "user": cls,
            "group": semantics.GROUP_STATIC_VISUAL,
            "contype": 0,
            "conaffinity": 0,
        }
        self.add(dst, "geom", name, line, vis)
        if g.visual_only:
            return
        col = {
            **attrs,
            "user": cls,
            "group": semantics.GROUP_STATIC_COLLISION,
            "contype": g.info.bits,
            "conaffinity": g.info.bits,
        }
        col.pop("material", None)
        # Alpha 0 would hide it from rays; a material's colour stays on the visual.
        col["rgba"] = _opaque(attrs.get("rgba", g.info.rgba))
        self.add(dst, "geom", f"{name}_col", line, col)


def _opaque(rgba) -> list[float]:
    v = rgba.split() if isinstance(rgba, str) else list(rgba)
    v = [float(x) for x in v] if len(v) == 4 else [0.5, 0.5, 0.5, 1.0]
    return [*v[:3], 1.0]


def attach(root: mjcf.RootElement, parsed: Parsed, pose: tuple, paths: dict) -> Built:
    """Add the scenario to a town's PyMJCF root.

    Args:
        root: the town model (before compiling).
        parsed: the checked scenario.
        pose: ``(x, y, z, yaw)`` of the placement frame [m, rad].
        paths: per actor body, its ``(K, 3)`` path in the world frame [m].

    Returns:
        What was built (problems are attribute errors with their lines).
    """
    built = Built()
    b = _Builder(parsed, built)
    name = parsed.meta.name
    x, y, z, yaw = pose
    statics = [g for g in parsed.geoms if not g.actor]
    if statics:
        frag = mjcf.RootElement(model=name)
        b.assets(frag)
        b.children(parsed.worldbody, frag.worldbody, actor=False)
        built.frame = root.attach(frag)
        built.frame.pos = [x, y, z]
        built.frame.quat = yaw_quat(yaw)
    for actor in parsed.meta.actors:
        body = parsed.actor_bodies[actor.body]
        p = paths[actor.body]
        d = p[1] - p[0]
        mb = root.worldbody.add(
            "body",
            name=f"{name}_{actor.body}",
            mocap=True,
            pos=list(p[0]),
            quat=yaw_quat(math.atan2(d[1], d[0])),
        )
        built.lines[mb.name] = body.sourceline
        frag = mjcf.RootElement(model=f"{name}_{actor.body}")
        b.assets(frag)
        b.children(body, frag.worldbody, actor=True)
        site = mb.add("site", name=f"{name}_{actor.body}_origin", group=5)
        site.attach(frag)
        built.mocap[actor.body] = mb
    return built


def local_paths(parsed: Parsed) -> dict[str, np.ndarray]:
    """Actor paths in the placement frame (identity placement)."""
    return {a.body: np.asarray(a.path) for a in parsed.meta.actors}


def compile_check(parsed: Parsed) -> list[Problem]:
    """Build the scenario into an empty host model and compile it with MuJoCo.

    Returns:
        Attribute problems, else the compile error mapped to its file line.
    """
    host = mjcf.RootElement(model="check")
    host.size.nuser_geom = 1
    built = attach(host, parsed, (0.0, 0.0, 0.0, 0.0), local_paths(parsed))
    if built.problems:
        return built.problems
    try:
        mujoco.MjModel.from_xml_string(host.to_xml_string(), host.get_assets())
    except ValueError as exc:
        return [compile_problem(str(parsed.path), str(exc), built.lines)]
    return []


def compile_problem(file: str, msg: str, lines: dict[str, int]) -> Problem:
    """A MuJoCo compile error as a problem at the line of the element it names."""
    m = _ELEMENT_NAME.search(msg)
    line = 0
    if m:
        leaf = m.group(1).split("/")[-1]
        line = lines.get(leaf, lines.get(leaf.removesuffix("_col"), 0))
        if not line:
            line = lines.get(m.group(1), 0)
    first = msg.strip().splitlines()[0].removeprefix("Error: ").strip()
    tag = _IN_TAG.search(first)
    fld = f"<{tag.group(1)}>" if tag else "mujoco"
    return Problem(
        file,
        line,
        fld,
        f"MuJoCo cannot compile it: {first}",
        "see the MuJoCo XML reference for this element",
    )
