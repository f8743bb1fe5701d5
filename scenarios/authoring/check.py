"""Read and check an authored MJCF scenario file, collecting every problem.

``check_file(path)`` parses the XML (keeping line numbers), checks the structure,
the semantic class of every geom, the metadata (``scenarios.authoring.meta``) and
the actor bodies, builds the PyMJCF fragments (``scenarios.authoring.build``, which
reports bad attributes per element) and compiles them alone with MuJoCo, mapping
compile errors back to file lines. ``load_scenario`` and the linter share it.
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from xml.sax.saxutils import unescape

from lxml import etree

from scenarios.authoring.build import compile_check
from scenarios.authoring.classes import CLASSES, ClassInfo, by_id, names
from scenarios.authoring.meta import Meta, MetaReader
from scenarios.authoring.parsed import GeomInfo, Parsed, child_elements
from scenarios.problems import Problem, read

META_NAME = "mjtown"
PRIMITIVES = ("box", "sphere", "capsule", "cylinder", "ellipsoid")
_TOP_ALLOWED = {"worldbody", "asset", "custom"}
_TOP_SET_BY_TOWN = {"compiler", "option", "size", "visual", "statistic"}
_BODY_CHILDREN = {"body", "geom", "site", "inertial"}
_SET_BY_CLASS = ("group", "contype", "conaffinity")
_POSE_ATTRS = ("pos", "quat", "euler", "axisangle", "xyaxes", "zaxis")
_NAME_RE = re.compile(r"^[A-Za-z0-9_\-.]+$")


class _Checker:
    def __init__(self, name: str, text: str) -> None:
        self.name, self.text = name, text
        self.problems: list[Problem] = []

    def bad(self, line: int | None, fld: str, message: str, fix: str) -> None:
        self.problems.append(Problem(self.name, int(line or 0), fld, message, fix))

    # -- metadata ------------------------------------------------------------
    def meta(self, root: etree._Element) -> Meta | None:
        texts = [
            t
            for c in root.findall("custom")
            for t in c.findall("text")
            if t.get("name") == META_NAME
        ]
        fix = (
            'add <custom><text name="mjtown" data=\'{"name": "...", "description": '
            '"...", "placement": {...}}\'/></custom>'
        )
        if not texts:
            self.bad(root.sourceline, "metadata", "missing", fix)
            return None
        if len(texts) > 1:
            self.bad(texts[1].sourceline, "metadata", "given twice", "keep one")
        el = texts[0]
        raw, line = self._raw_attr(el, "data")
        if raw is None:
            self.bad(el.sourceline, "metadata", "expected a data attribute", fix)
            return None
        reader = MetaReader(self.name, raw, line)
        meta = reader.parse()
        self.problems.extend(reader.problems)
        return meta

    def _raw_attr(self, el: etree._Element, attr: str) -> tuple[str | None, int]:
        """The attribute's text as written (line breaks kept) and its first line."""
        value = el.get(attr)
        if value is None:
            return None, el.sourceline
        lines = self.text.splitlines(keepends=True)
        # libxml2 gives the line where a multi-line start tag ends: search back.
        end = sum(len(x) for x in lines[: el.sourceline])
        start = max(self.text.rfind(f"<{el.tag}", 0, end), 0)
        m = re.compile(rf"\b{attr}\s*=\s*(['\"])(.*?)\1", re.S).search(self.text, start)
        if m is None:
            return value, el.sourceline
        raw = unescape(m.group(2), {"&quot;": '"', "&apos;": "'"})
        return raw, self.text.count("\n", 0, m.start(2)) + 1

    # -- structure -------------------------------------------------------------
    def top(self, root: etree._Element) -> tuple[etree._Element | None, list]:
        wb, assets = None, []
        for el in child_elements(root):
            if el.tag == "worldbody":
                if wb is not None:
                    self.bad(el.sourceline, "<worldbody>", "given twice", "merge them")
                wb = el
            elif el.tag == "asset":
                assets.extend(self.assets(el))
            elif el.tag in _TOP_SET_BY_TOWN:
                self.bad(
                    el.sourceline,
                    f"<{el.tag}>",
                    "not allowed in a scenario: the town sets it",
                    f"remove <{el.tag}>",
                )
            elif el.tag == "default":
                self.bad(
                    el.sourceline,
                    "<default>",
                    "not allowed: the semantic classes are the defaults",
                    f"remove it and use class= with one of {names()}",
                )
            elif el.tag not in _TOP_ALLOWED:
                self.bad(
                    el.sourceline,
                    f"<{el.tag}>",
                    "not supported in a scenario",
                    "use <worldbody>, <asset> and <custom> only",
                )
        if wb is None:
            self.bad(
                root.sourceline,
                "<worldbody>",
                "missing",
                "put the bodies and geoms in <worldbody>",
            )
        return wb, assets

    def assets(self, asset: etree._Element) -> list:
        out = []
        for el in child_elements(asset):
            if el.tag == "material":
                out.append(el)
            elif el.tag == "texture" and el.get("builtin") and not el.get("file"):
                out.append(el)
            else:
                self.bad(
                    el.sourceline,
                    f"<asset><{el.tag}>",
                    "not supported: only materials and builtin textures",
                    "remove it (meshes and files are not supported)",
                )
        return out

    def worldbody(self, wb: etree._Element) -> tuple[list[GeomInfo], dict]:
        geoms: list[GeomInfo] = []
        top_bodies = {}
        for el in child_elements(wb):
            if el.tag == "body" and el.get("name"):
                top_bodies[el.get("name")] = el
        self._walk(wb, None, "", geoms, top=True)
        return geoms, top_bodies

    def _walk(
        self, parent, cls: ClassInfo | None, actor: str, geoms, top=False
    ) -> None:
        allowed = {"body", "geom", "site"} if top else _BODY_CHILDREN
        for el in child_elements(parent):
            name = el.get("name")
            if name is not None and not _NAME_RE.match(name):
                self.bad(
                    el.sourceline,
                    f"<{el.tag}> name",
                    f"expected letters, digits, '_', '-' or '.': got {name!r}",
                    "rename it",
                )
            if el.tag in ("joint", "freejoint"):
                self.bad(
                    el.sourceline,
                    f"<{el.tag}>",
                    "not allowed: props are static and actors are scripted",
                    "remove the joint; script motion with an actor",
                )
                continue
            if el.tag not in allowed:
                self.bad(
                    el.sourceline,
                    f"<{el.tag}>",
                    f"not supported inside <{parent.tag}>",
                    f"use {', '.join(sorted(allowed))}",
                )
                continue
            if el.tag == "body":
                sub = cls
                if el.get("childclass") is not None:
                    sub = self._class(el, el.get("childclass"), "childclass")
                self._walk(el, sub, actor, geoms)
            elif el.tag == "geom":
                g = self.geom(el, cls, actor)
                if g is not None:
                    geoms.append(g)

    def _class(self, el, value: str, attr: str) -> ClassInfo | None:
        info = CLASSES.get(value)
        if info is None:
            self.bad(
                el.sourceline,
                f"<{el.tag}> {attr}",
                f"unknown semantic class {value!r}",
                f"use one of {names()}",
            )
        return info

    def geom(self, el, inherited: ClassInfo | None, actor: str) -> GeomInfo | None:
        info, n0 = inherited, len(self.problems)
        if el.get("class") is not None:
            info = self._class(el, el.get("class"), "class")
            if info is None:
                return None
        user = el.get("user")
        if user is not None:
            try:
                uid = int(user.split()[0])
            except (ValueError, IndexError):
                uid = -1
            byu = by_id(uid) if uid >= 0 else None
            if byu is None:
                self.bad(
                    el.sourceline,
                    "<geom> user",
                    f"expected one semantic class id (1-22 but 13): got {user!r}",
                    f'use class= with one of {names()}, or user="19"',
                )
                return None
            if info is not None and el.get("class") is not None and info.cls != byu.cls:
                self.bad(
                    el.sourceline,
                    "<geom> user",
                    f"class {info.name!r} is id {info.cls}: got user={user!r}",
                    "remove user= or make them agree",
                )
                return None
            if el.get("class") is None:
                info = byu
        if info is None:
            self.bad(
                el.sourceline,
                "<geom> class",
                "geom without a semantic class",
                f'give class= (one of {names()}) or user="ID", or childclass= on '
                "its body",
            )
            return None
        gtype = el.get("type", "sphere")
        if gtype not in PRIMITIVES:
            self.bad(
                el.sourceline,
                "<geom> type",
                f"expected one of {', '.join(PRIMITIVES)}: got {gtype!r}",
                "build props from primitive shapes",
            )
        visual_only = el.get("contype") == "0" and el.get("conaffinity") == "0"
        if not visual_only:
            for a in _SET_BY_CLASS:
                if el.get(a) is not None:
                    self.bad(
                        el.sourceline,
                        f"<geom> {a}",
                        "set by the semantic class",
                        f'remove {a}= (contype="0" conaffinity="0" together make a '
                        "visual-only geom)",
                    )
        elif el.get("group") is not None:
            self.bad(
                el.sourceline,
                "<geom> group",
                "set by the semantic class",
                "remove group=",
            )
        if actor and visual_only:
            self.bad(
                el.sourceline,
                "<geom> contype",
                "actor geoms always collide",
                "remove contype= and conaffinity=",
            )
        return (
            GeomInfo(el, info, visual_only, actor) if len(self.problems) == n0 else None
        )

    def actors(self, meta: Meta, top_bodies: dict, geoms: list[GeomInfo]) -> dict:
        out = {}
        for i, a in enumerate(meta.actors):
            body = top_bodies.get(a.body)
            if body is None:
                self.bad(
                    a.line,
                    f"metadata actors[{i}].body",
                    f"no top-level <body name={a.body!r}> in <worldbody>",
                    f'add <body name="{a.body}"> with its geoms directly in '
                    "<worldbody>",
                )
                continue
            for attr in _POSE_ATTRS:
                if body.get(attr) is not None:
                    self.bad(
                        body.sourceline,
                        f"<body> {attr}",
                        f"actor body {a.body!r}: its pose comes from the path",
                        f"remove {attr}=; the body origin starts at path[0]",
                    )
            if not any(True for _ in body.iter("geom")):
                self.bad(
                    body.sourceline,
                    "<body>",
                    f"actor body {a.body!r} has no geoms",
                    "give it geoms",
                )
            out[a.body] = body
        members = {id(g): name for name, b in out.items() for g in b.iter("geom")}
        for g in geoms:
            g.actor = members.get(id(g.el), "")
        return out


def check_text(
    text: str, name: str, path: Path | None = None
) -> tuple[Parsed | None, list[Problem]]:
    """Check the text of an MJCF scenario; see ``check_file``."""
    ck = _Checker(name, text)
    try:
        root = etree.fromstring(
            text.encode("utf-8"),
            etree.XMLParser(remove_blank_text=False, resolve_entities=False),
        )
    except etree.XMLSyntaxError as exc:
        line = exc.lineno or (exc.position[0] if exc.position else 0)
        ck.bad(
            line,
            "xml",
            f"not well-formed XML ({exc.msg})",
            "close every tag and quote every attribute",
        )
        return None, ck.problems
    if root.tag != "mujoco":
        ck.bad(
            root.sourceline,
            "xml",
            f"expected a <mujoco> root: got <{root.tag}>",
            'write <mujoco model="...">...</mujoco>',
        )
        return None, ck.problems
    meta = ck.meta(root)
    wb, assets = ck.top(root)
    geoms, top_bodies = ck.worldbody(wb) if wb is not None else ([], {})
    actor_bodies = ck.actors(meta, top_bodies, geoms) if meta is not None else {}
    if wb is not None and not geoms and not ck.problems:
        ck.bad(
            wb.sourceline,
            "<worldbody>",
            "has no geoms",
            "add the props as <geom class=...>",
        )
    if ck.problems or meta is None or wb is None:
        return None, ck.problems
    parsed = Parsed(Path(path or name), meta, wb, assets, geoms, actor_bodies)
    problems = compile_check(parsed)
    if not problems and meta.town:
        problems = _placement_problems(parsed)
    return (None if problems else parsed), problems


def _placement_problems(parsed: Parsed) -> list[Problem]:
    """The placement's problems on its town's road map (the file names the town).

    Also the distance triggers that could never fire there.
    """
    from scenarios.authoring.place import PlacementError, resolve, unreachable_triggers
    from scenarios.routes.planner import road_map_for

    rm = road_map_for(parsed.meta.town)
    file, base = str(parsed.path), parsed.path.parent
    try:
        pose, _ = resolve(parsed.meta.placement, rm, file, base)
        return unreachable_triggers(parsed.meta, pose, rm, file, base)
    except PlacementError as exc:
        return [exc.problem]


def check_file(path: str | os.PathLike) -> tuple[Parsed | None, list[Problem]]:
    """Check an MJCF scenario file, collecting every problem.

    Args:
        path: the ``.xml`` file.

    Returns:
        ``(parsed, problems)``: ``parsed`` is None when there is any problem.

    Raises:
        UnreadableFileError: the file cannot be read.
    """
    data = read(path)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        return None, [
            Problem(
                str(path),
                0,
                "file",
                f"not UTF-8 ({exc.reason} at byte {exc.start})",
                "save the file as UTF-8",
            )
        ]
    return check_text(text, str(Path(path)), Path(path))
