"""Merge static visual geometry into a few meshes per (class, colour bin, tile).

Primitives become coarse meshes (box: 24 vertices with flat normals; cylinder:
8-sided prism; sphere: icosahedron), every part gets per-vertex normals, and the
triangles are bucketed by the 100 m x 100 m tile of their centroid so a renderer
can cull far tiles. Pure numpy; ``worlds.builder`` writes the result to MJCF.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass

import numpy as np

from worlds.scenery import MeshPart, Prim

TILE = 100.0  # [m]
COLOR_STEPS = 10  # colour channels quantised to multiples of 1/COLOR_STEPS


@dataclass(frozen=True, eq=False)
class MergedMesh:
    """One merged mesh.

    Attributes:
        name: unique asset name, e.g. "road_c0_t3_2".
        cls: semantic class id.
        rgba: colour of the bin.
        vertices: ``(N, 3)`` float32 [m].
        normals: ``(N, 3)`` float32 unit normals.
        faces: ``(M, 3)`` int32.
    """

    name: str
    cls: int
    rgba: tuple[float, float, float, float]
    vertices: np.ndarray
    normals: np.ndarray
    faces: np.ndarray

    def msh_bytes(self) -> bytes:
        """MuJoCo's binary ``.msh`` encoding (little-endian, deterministic)."""
        head = struct.pack(
            "<4i", len(self.vertices), len(self.normals), 0, len(self.faces)
        )
        return (
            head
            + self.vertices.astype("<f4").tobytes()
            + self.normals.astype("<f4").tobytes()
            + self.faces.astype("<i4").tobytes()
        )


def quantize(rgba) -> tuple[float, float, float, float]:
    """Colour bin of ``rgba``: channels rounded to multiples of 1/COLOR_STEPS."""
    q = np.round(np.asarray(rgba, dtype=np.float64)[:3] * COLOR_STEPS) / COLOR_STEPS
    return (*(round(float(c), 3) for c in q), 1.0)


def vertex_normals(v: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Area-weighted per-vertex normals ``(N, 3)`` (+z where undefined)."""
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    n = np.zeros_like(v)
    for k in range(3):
        np.add.at(n, f[:, k], fn)
    ln = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.where(ln > 1e-12, n / np.maximum(ln, 1e-12), np.array([0.0, 0.0, 1.0]))
    return n


def _unit_box() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    vs, ns, fs = [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = np.zeros(3)
            n[axis] = sign
            u, w = [a for a in range(3) if a != axis]
            quad = []
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = np.zeros(3)
                p[axis], p[u], p[w] = sign, a, b
                quad.append(p)
            quad = np.array(quad)
            base = len(vs) * 4
            tri = np.array([[0, 1, 2], [0, 2, 3]]) + base
            if np.cross(quad[1] - quad[0], quad[2] - quad[0]) @ n < 0:
                tri = tri[:, ::-1]
            vs.append(quad)
            ns.append(np.tile(n, (4, 1)))
            fs.append(tri)
    return np.concatenate(vs), np.concatenate(ns), np.concatenate(fs)


def _unit_cylinder(k: int = 8) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    a = 2 * np.pi * (np.arange(k) + 0.5) / k
    ring = np.stack([np.cos(a), np.sin(a)], 1)
    side_v = np.concatenate(
        [np.c_[ring, -np.ones(k)], np.c_[ring, np.ones(k)]]
    )  # bottom ring 0..k-1, top ring k..2k-1
    side_n = np.concatenate([np.c_[ring, np.zeros(k)]] * 2)
    i = np.arange(k)
    j = (i + 1) % k
    side_f = np.concatenate(
        [np.stack([i, j, k + j], 1), np.stack([i, k + j, k + i], 1)]
    )
    cap_v, cap_n, cap_f = [], [], []
    base = 2 * k
    for sign in (-1.0, 1.0):
        cap_v.append(np.c_[ring, np.full(k, sign)])
        cap_v.append(np.array([[0.0, 0.0, sign]]))
        cap_n.append(np.tile([0.0, 0.0, sign], (k + 1, 1)))
        c = base + k
        tri = np.stack([base + i, base + j, np.full(k, c)], 1)
        cap_f.append(tri if sign > 0 else tri[:, ::-1])
        base += k + 1
    v = np.concatenate([side_v, *cap_v])
    n = np.concatenate([side_n, *cap_n])
    f = np.concatenate([side_f, *cap_f])
    return v, n, f


def _unit_sphere() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    t = (1 + math.sqrt(5)) / 2
    v = np.array(
        [
            [-1, t, 0],
            [1, t, 0],
            [-1, -t, 0],
            [1, -t, 0],
            [0, -1, t],
            [0, 1, t],
            [0, -1, -t],
            [0, 1, -t],
            [t, 0, -1],
            [t, 0, 1],
            [-t, 0, -1],
            [-t, 0, 1],
        ],
        dtype=np.float64,
    )
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    f = np.array(
        [
            [0, 11, 5],
            [0, 5, 1],
            [0, 1, 7],
            [0, 7, 10],
            [0, 10, 11],
            [1, 5, 9],
            [5, 11, 4],
            [11, 10, 2],
            [10, 7, 6],
            [7, 1, 8],
            [3, 9, 4],
            [3, 4, 2],
            [3, 2, 6],
            [3, 6, 8],
            [3, 8, 9],
            [4, 9, 5],
            [2, 4, 11],
            [6, 2, 10],
            [8, 6, 7],
            [9, 8, 1],
        ]
    )
    return v, v.copy(), f


_UNIT = {"box": _unit_box(), "cylinder": _unit_cylinder(), "sphere": _unit_sphere()}


def _rotmat(q) -> np.ndarray:
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def prim_mesh(p: Prim) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Coarse world-frame mesh ``(V, N, F)`` of a primitive (capsule as cylinder)."""
    kind = "cylinder" if p.kind == "capsule" else p.kind
    v, n, f = _UNIT[kind]
    if kind == "box":
        scale = np.asarray(p.size[:3], dtype=np.float64)
    elif kind == "cylinder":
        r, h = p.size[0], p.size[1]
        if p.kind == "capsule":
            h = h + r
        scale = np.array([r, r, h])
    else:
        scale = np.full(3, p.size[0])
    rot = _rotmat(p.quat)
    vw = (v * scale) @ rot.T + np.asarray(p.pos)
    nw = (n / scale) @ rot.T
    nw /= np.maximum(np.linalg.norm(nw, axis=1, keepdims=True), 1e-12)
    return vw, nw, f


def merge(
    meshes: list[MeshPart],
    prims: list[Prim],
    origin: tuple[float, float],
    class_names: dict[int, str],
) -> list[MergedMesh]:
    """Merge visual parts into one mesh per (class, colour bin, tile).

    Args:
        meshes: mesh parts.
        prims: visual primitives to fold in (unnamed, ``visual=True``).
        origin: ``(x, y)`` [m] of tile (0, 0)'s lower-left corner.
        class_names: class id -> lower-case name, for asset names.

    Returns:
        Merged meshes in a deterministic order (class, bin, tile).
    """
    buckets: dict[tuple, list] = {}

    def add(v, n, f, cls, rgba):
        cen = v[f].mean(axis=1)[:, :2]
        tile = np.floor((cen - np.asarray(origin)) / TILE).astype(np.int64)
        key_rgba = quantize(rgba)
        tiles, inv = np.unique(tile, axis=0, return_inverse=True)
        inv = inv.reshape(-1)
        for t, (tx, ty) in enumerate(tiles):
            ff = f[inv == t]
            buckets.setdefault((cls, key_rgba, int(tx), int(ty)), []).append((v, n, ff))

    for m in meshes:
        if len(m.faces):
            v = np.asarray(m.vertices, dtype=np.float64)
            f = np.asarray(m.faces, dtype=np.int64)
            add(v, vertex_normals(v, f), f, int(m.cls), m.rgba)
    by_key: dict[tuple, list] = {}
    for p in prims:
        by_key.setdefault((int(p.cls), quantize(p.rgba)), []).append(p)
    for (cls, rgba), group in by_key.items():
        parts = [prim_mesh(p) for p in group]
        vs, ns, fs, off = [], [], [], 0
        for v, n, f in parts:
            vs.append(v)
            ns.append(n)
            fs.append(f + off)
            off += len(v)
        add(np.concatenate(vs), np.concatenate(ns), np.concatenate(fs), cls, rgba)

    bins: dict[int, list] = {}
    for cls, rgba, _, _ in buckets:
        if rgba not in bins.setdefault(cls, []):
            bins[cls].append(rgba)
    out = []
    for key in sorted(
        buckets, key=lambda k: (k[0], sorted(bins[k[0]]).index(k[1]), k[2], k[3])
    ):
        cls, rgba, tx, ty = key
        vs, ns, fs, off = [], [], [], 0
        for v, n, f in buckets[key]:
            used, remap = np.unique(f, return_inverse=True)
            vs.append(v[used])
            ns.append(n[used])
            fs.append(remap.reshape(-1, 3) + off)
            off += len(used)
        v, n, f = np.concatenate(vs), np.concatenate(ns), np.concatenate(fs)
        if len(v) < 4:  # MuJoCo wants >= 4 vertices; pad with an unused copy
            pad = 4 - len(v)
            v = np.concatenate([v, np.repeat(v[:1], pad, 0)])
            n = np.concatenate([n, np.repeat(n[:1], pad, 0)])
        b = sorted(bins[cls]).index(rgba)
        name = f"{class_names.get(cls, f'c{cls}')}_c{b}_t{tx}_{ty}"
        out.append(
            MergedMesh(
                name,
                cls,
                rgba,
                v.astype(np.float32),
                n.astype(np.float32),
                f.astype(np.int32),
            )
        )
    return out
