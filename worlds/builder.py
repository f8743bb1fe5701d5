"""Scenery + RoadMap -> a PyMJCF model -> world files. All PyMJCF calls of a town.

Laid out to render fast on a CPU (worlds/README.md, "Model conventions"): static
visuals merged into one mesh per (class, colour bin, 100 m tile) in group 1 with
contype 0; collision primitives in group 3 with the obstacle bit (plus the ground
bit for decks); signal lamps as their own named geoms; a coarse-grid ground plane;
MSAA off; coarse tessellation; explicit ``<statistic>`` so znear is 0.1 m and zfar
covers the town.

Files written by ``write_world`` (byte-identical for the same inputs)::

    <dir>/<town_lower>.xml
    <dir>/<town_lower>.roadmap.json
    <dir>/assets/<mesh>-<sha1>.msh
    <dir>/MANIFEST.json
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from dm_control import mjcf

from worlds import semantics as S
from worlds.meshmerge import MergedMesh, merge
from worlds.roadmap import RoadMap
from worlds.scenery import Prim, Scenery, TownStyle

BUILDER_VERSION = "5"  # bump whenever dressing or building output changes
ZNEAR = 0.1  # [m]
ZFAR_MIN = 600.0  # [m]
FOG = (30.0, 120.0)  # [m] fog start / end (drawn only when fog is enabled)
GROUND_RGBA = {
    int(S.SemanticClass.TERRAIN): (0.42, 0.52, 0.3, 1.0),
    int(S.SemanticClass.GROUND): (0.52, 0.52, 0.5, 1.0),  # paved open ground
}
CLASS_NAMES = {int(c): c.name.lower() for c in S.SemanticClass}


@dataclass(frozen=True)
class BuildStats:
    """Counts of a built model.

    Attributes:
        geoms: all geoms.
        merged_meshes: merged visual mesh geoms (group 1).
        triangles: triangles of the merged meshes.
        collision_prims: collision primitives (group 3).
        named: named visual geoms (signal lamps).
    """

    geoms: int
    merged_meshes: int
    triangles: int
    collision_prims: int
    named: int


def _fmt(x: float) -> float:
    return float(np.round(x, 6))


def _add_prim_geom(body, p: Prim, **kw) -> None:
    size = [_fmt(s) for s in p.size]
    body.add(
        "geom",
        type=p.kind,
        pos=[_fmt(c) for c in p.pos],
        quat=[_fmt(c) for c in p.quat],
        size=size,
        user=[int(p.cls)],
        **kw,
    )


def build_model(
    scenery: Scenery, rm: RoadMap, style: TownStyle
) -> tuple[mjcf.RootElement, BuildStats]:
    """Turn a town's scenery into a PyMJCF model.

    Args:
        scenery: static geometry (``worlds.dressing.dress``).
        rm: the road map (bounds, town name).
        style: the town style (ground class).

    Returns:
        The root element (root-level names stay unprefixed, e.g. ``"tl3_red"``)
        and its counts.
    """
    pts = [np.asarray(rm.bounds, dtype=np.float64).reshape(2, 2)]
    pts += [np.asarray(p.pos)[None, :2] for p in scenery.prims]
    pts += [np.asarray(m.vertices)[:, :2] for m in scenery.meshes if len(m.vertices)]
    allp = np.concatenate(pts)
    lo, hi = allp.min(axis=0) - 20.0, allp.max(axis=0) + 20.0
    center = 0.5 * (lo + hi)
    half = 0.5 * (hi - lo)
    extent = float(max(100.0, math.ceil(float(np.hypot(*half)) / 10.0) * 10.0))
    zfar = max(ZFAR_MIN, 2.4 * extent) + 1.0  # +1 m: float32 rounding stays >= 600

    root = mjcf.RootElement(model=rm.town.lower())
    root.size.nuser_geom = 1
    root.option.timestep = 0.01
    root.option.integrator = "implicitfast"
    root.statistic.center = [_fmt(center[0]), _fmt(center[1]), 0.0]
    root.statistic.extent = extent
    vis = root.visual
    vis.__getattr__("global").offwidth = 800
    vis.__getattr__("global").offheight = 600
    vis.quality.offsamples = 0
    vis.quality.numslices = 8
    vis.quality.numstacks = 3
    vis.quality.shadowsize = 1024
    vis.map.znear = float(np.round(ZNEAR / extent, 10))
    vis.map.zfar = _fmt(zfar / extent)
    vis.map.fogstart = _fmt(FOG[0] / extent)
    vis.map.fogend = _fmt(FOG[1] / extent)
    vis.headlight.ambient = [0.35, 0.35, 0.35]
    vis.headlight.diffuse = [0.4, 0.4, 0.4]
    vis.headlight.specular = [0.1, 0.1, 0.1]
    vis.rgba.fog = [0.75, 0.78, 0.82, 1.0]
    vis.rgba.haze = [0.8, 0.85, 0.9, 1.0]

    root.asset.add(
        "texture",
        name="sky",
        type="skybox",
        builtin="gradient",
        rgb1=[0.42, 0.62, 0.88],
        rgb2=[0.88, 0.92, 0.96],
        width=256,
        height=256,
    )
    root.asset.add("material", name="matte", specular=0.05, shininess=0.1)

    # Explicit attributes rather than default classes: PyMJCF resolves class
    # references with a tree search per geom, which is quadratic in the geom count.
    vis_kw = dict(
        group=S.GROUP_STATIC_VISUAL, contype=0, conaffinity=0, material="matte"
    )
    col_kw = dict(group=S.GROUP_STATIC_COLLISION)

    wb = root.worldbody
    wb.add(
        "light",
        name="sun",
        directional=True,
        castshadow=False,
        pos=[_fmt(center[0]), _fmt(center[1]), 300.0],
        dir=[0.3, 0.2, -1.0],
        diffuse=[0.55, 0.55, 0.52],
        specular=[0.1, 0.1, 0.1],
    )
    gcls = int(style.ground_class)
    wb.add(
        "geom",
        name="ground",
        type="plane",
        pos=[_fmt(center[0]), _fmt(center[1]), 0.0],
        size=[_fmt(half[0] + 60.0), _fmt(half[1] + 60.0), 50.0],
        rgba=list(GROUND_RGBA.get(gcls, (0.45, 0.5, 0.35, 1.0))),
        contype=S.GROUND_BIT,
        conaffinity=S.GROUND_BIT,
        group=S.GROUP_DYNAMIC,
        material="matte",
        user=[gcls],
    )

    visual = [p for p in scenery.prims if p.visual and not p.name]
    origin = (float(lo[0]), float(lo[1]))
    merged: list[MergedMesh] = merge(scenery.meshes, visual, origin, CLASS_NAMES)
    for m in merged:
        root.asset.add(
            "mesh",
            name=m.name,
            inertia="shell",
            file=mjcf.Asset(m.msh_bytes(), ".msh", prefix=f"assets/{m.name}"),
        )
        wb.add(
            "geom",
            name=m.name,
            type="mesh",
            mesh=m.name,
            rgba=[float(c) for c in m.rgba],
            user=[m.cls],
            **vis_kw,
        )
    named = 0
    for p in scenery.prims:
        if p.name:
            _add_prim_geom(wb, p, name=p.name, rgba=list(p.rgba), **vis_kw)
            named += 1
    ncol = 0
    for p in scenery.prims:
        if p.collide:
            bits = S.OBSTACLE_BIT | (S.GROUND_BIT if p.ground else 0)
            rgba = [*p.rgba[:3], 1.0]  # alpha 0 would hide it from rays
            # Named, because PyMJCF numbers unnamed elements by a tree search.
            name = f"col_{CLASS_NAMES.get(int(p.cls), 'c')}_{ncol}"
            _add_prim_geom(
                wb, p, name=name, contype=bits, conaffinity=bits, rgba=rgba, **col_kw
            )
            ncol += 1
    stats = BuildStats(
        geoms=1 + len(merged) + named + ncol,
        merged_meshes=len(merged),
        triangles=int(sum(len(m.faces) for m in merged)),
        collision_prims=ncol,
        named=named,
    )
    return root, stats


def _sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def write_world(
    out_dir: Path,
    root: mjcf.RootElement,
    rm: RoadMap,
    stats: BuildStats,
    *,
    version: str,
    seed: int,
) -> Path:
    """Write the world files into ``out_dir`` (created) and return the XML path."""
    out_dir = Path(out_dir)
    (out_dir / "assets").mkdir(parents=True, exist_ok=True)
    stem = rm.town.lower()
    files: dict[str, bytes] = {
        # PyMJCF names the root default class "/", which its own parser refuses:
        # "town" keeps the file loadable with dm_control.mjcf.from_path.
        f"{stem}.xml": root.to_xml_string(precision=8)
        .replace('class="/"', 'class="town"')
        .encode("utf-8"),
        f"{stem}.roadmap.json": rm.dumps().encode("utf-8"),
    }
    for name, data in sorted(root.get_assets().items()):
        files[name] = data if isinstance(data, bytes) else data.encode("utf-8")
    for name, data in files.items():
        (out_dir / name).write_bytes(data)
    manifest = {
        "town": rm.town,
        "seed": int(seed),
        "version": version,
        "xml": f"{stem}.xml",
        "roadmap": f"{stem}.roadmap.json",
        "counts": {
            "geoms": stats.geoms,
            "merged_meshes": stats.merged_meshes,
            "triangles": stats.triangles,
            "collision_prims": stats.collision_prims,
            "named": stats.named,
        },
        "files": {name: _sha(data) for name, data in sorted(files.items())},
    }
    (out_dir / "MANIFEST.json").write_text(
        json.dumps(manifest, indent=1, sort_keys=True) + "\n", encoding="utf-8"
    )
    return out_dir / f"{stem}.xml"
