"""A built town's XML for ``World``: PyMJCF sees the skeleton, MuJoCo the whole town.

Parsing a town into PyMJCF and writing it back out is most of a ``World`` build
(Town05: ~1,600 static geoms and ~570 meshes, both walks in Python). Nothing that
``World`` attaches (cars, traffic, scenario props, weather) reads or edits those
static geoms or meshes, so ``TownXml`` parses only the rest (options, defaults,
textures, materials, lights) and puts the static ``<geom>`` and ``<mesh>`` lines
back, as the town file writes them, into the XML that MuJoCo compiles: at the
start of ``<worldbody>`` and of ``<asset>``, where they are in the town file, so
every geom and mesh keeps its id and the compiled model is the one the full parse
gives (tests/sim/test_town_xml.py compares every model array).

Towns whose world body nests bodies, or whose static elements span lines, are
parsed whole (``split`` returns None).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import mujoco
from dm_control import mjcf

from worlds.errors import SimError

_GEOM = re.compile(r"^\s*<geom\b[^<>]*/>\s*$")
_MESH = re.compile(r"^\s*<mesh\b[^<>]*/>\s*$")
_FILE = re.compile(r' file="([^"]*)"')
_UNNAMED = re.compile(r' name="//unnamed_([a-z]+)_(\d+)"')


def town_text(xml_path: Path) -> str:
    """A built town's XML, as PyMJCF's parser accepts it.

    PyMJCF writes its root default class as "/" and unnamed elements as
    "//unnamed_geom_N", which its own parser refuses; both are renamed. The
    elements keep a name: PyMJCF names unnamed elements at export with a tree search
    each, which is quadratic in the element count.
    """
    text = Path(xml_path).read_text(encoding="utf-8")
    text = text.replace('class="/"', 'class="town"')
    return _UNNAMED.sub(r' name="town_\1_\2"', text)


@dataclass(frozen=True)
class TownXml:
    """A town split into the PyMJCF skeleton and its static geom and mesh lines.

    Attributes:
        skeleton: the town XML without the static geoms and meshes.
        geoms: the world body's ``<geom .../>`` lines, in file order.
        meshes: the ``<mesh .../>`` lines (file attribute: an asset key), in order.
        mesh_files: asset key -> mesh file path.
        model_dir: the town's directory (for the skeleton's own files).
    """

    skeleton: str
    geoms: tuple[str, ...]
    meshes: tuple[str, ...]
    mesh_files: dict[str, Path]
    model_dir: Path

    @classmethod
    def split(cls, xml_path: Path) -> TownXml | None:
        """Split a built town; None when its layout is not the simple one."""
        xml_path = Path(xml_path)
        lines = town_text(xml_path).splitlines()
        keep, geoms, meshes, files = [], [], [], {}
        where = ""
        for line in lines:
            s = line.strip()
            if s in ("<worldbody>", "<asset>"):
                where = s[1:-1]
            elif s in ("</worldbody>", "</asset>"):
                where = ""
            elif where == "worldbody" and s.startswith("<geom"):
                if not _GEOM.match(line):
                    return None
                geoms.append(line)
                continue
            elif where == "worldbody" and s.startswith(("<body", "<frame")):
                return None
            elif where == "asset" and s.startswith("<mesh"):
                m = _FILE.search(line)
                if not _MESH.match(line) or m is None:
                    return None
                path = xml_path.parent / m.group(1)
                key = f"town_{len(meshes)}_{path.name}"
                files[key] = path
                meshes.append(line[: m.start(1)] + key + line[m.end(1) :])
                continue
            keep.append(line)
        return cls("\n".join(keep), tuple(geoms), tuple(meshes), files, xml_path.parent)

    def root(self) -> mjcf.RootElement:
        """The skeleton, parsed into PyMJCF (attach cars, traffic, props to it)."""
        return mjcf.from_xml_string(self.skeleton, model_dir=str(self.model_dir))

    def xml(self, root: mjcf.RootElement) -> tuple[str, dict[str, bytes]]:
        """The whole model's XML and assets: ``root`` exported, the town put back.

        Raises:
            SimError: the export has no ``<worldbody>`` or ``<asset>`` to fill.
        """
        text = root.to_xml_string()
        assets = dict(root.get_assets())
        text = _after(text, "<worldbody>", self.geoms)
        if self.meshes:
            if "<asset>" not in text:
                text = text.replace("<worldbody>", "<asset>\n</asset>\n<worldbody>", 1)
            text = _after(text, "<asset>", self.meshes)
            for key, path in self.mesh_files.items():
                assets[key] = path.read_bytes()
        return text, assets


def _after(text: str, tag: str, lines: tuple[str, ...]) -> str:
    """``text`` with ``lines`` inserted right after the first ``tag``."""
    if not lines:
        return text
    i = text.find(tag)
    if i < 0:
        raise SimError(f"expected {tag} in the exported model: got none")
    j = i + len(tag)
    return text[:j] + "\n" + "\n".join(lines) + text[j:]


def compile_xml(text: str, assets: dict[str, bytes], name: str) -> mujoco.MjModel:
    """Compile model XML (with its assets) into an ``MjModel``.

    Raises:
        SimError: MuJoCo refused it.
    """
    try:
        return mujoco.MjModel.from_xml_string(text, assets)
    except ValueError as exc:
        raise SimError(f"MJCF of {name!r} failed to compile: {exc}") from exc
