"""The pedestrian walkway graph: sidewalks joined at corners, crossings over crosswalks.

Sidewalks are "ribbon" surfaces of class 8: their centre line (the midpoints of the
paired edge points, at the sidewalk top) is a walkway. Road sidewalks and the corner
pieces around a junction meet end to end; ends closer than ``JOIN_TOL`` become one
graph node. Each ``Crosswalk`` gets a crossing walkway from one sidewalk to the
opposite one: it leaves the sidewalk centre line at the point nearest the
crosswalk's end, steps down the kerb, crosses ``CROSS_INSET`` inside the
crosswalk's outer edge (where the zebra comes closest to the corner kerbs) and
climbs onto the opposite sidewalk. The sidewalks are split at those points.

Every walkway comes with its reverse twin: walkway ``2k`` is a piece walked one way
and ``2k + 1`` the same piece walked back, so ``twin(i) == i ^ 1``. The successors of
a walkway are all walkways leaving its end node, its twin included (turning back),
so a pedestrian can reach every walkway of its connected part of the graph.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from worlds.roadmap import Crosswalk, Junction, Lane, Surface, Walkway

SIDEWALK = 8
JOIN_TOL = 0.3  # [m] sidewalk ends closer than this are one node
CROSS_INSET = 0.5  # [m] crossing line inside the crosswalk's outer edge
END_INSET = 0.05  # [m] crossing ends inside the crosswalk's kerb-side edges
MAX_KERB_GAP = 0.35  # [m] crossing end to sidewalk edge; farther = no crossing
KERB_BACK = 0.25  # [m] the kerb point sits this far onto the sidewalk
SNAP = 0.3  # [m] a split this close to a sidewalk end uses the end node
DEAD_END_BACK = 0.3  # [m] dead ends stop this far short of the sidewalk's end


@dataclass
class _Chain:
    """One sidewalk ribbon: centre line at the top, and its two edges."""

    centre: np.ndarray  # (N, 3) at the sidewalk top
    left: np.ndarray  # (N, 3) edge points on the surface (road height)
    right: np.ndarray  # (N, 3)
    s: np.ndarray  # (N,) arc length of the centre line


def twin(walkway_id: int) -> int:
    """Id of the reverse twin of a walkway (the same path walked back)."""
    return walkway_id ^ 1


def sidewalk_chains(surfaces: tuple[Surface, ...] | list[Surface]) -> list[_Chain]:
    """Centre lines and edges of every sidewalk ribbon, in surface order."""
    out = []
    for srf in surfaces:
        if srf.cls != SIDEWALK or srf.shape != "ribbon":
            continue
        p = np.asarray(srf.polygon, dtype=np.float64)
        m = len(p) // 2
        if m < 2:
            continue
        left, right = p[:m], p[m:][::-1]
        centre = 0.5 * (left + right)
        centre[:, 2] += srf.height
        seg = np.linalg.norm(np.diff(centre[:, :2], axis=0), axis=1)
        keep = np.concatenate([[True], seg > 1e-6])
        left, right, centre = left[keep], right[keep], centre[keep]
        if len(centre) < 2:
            continue
        s = np.concatenate(
            [[0.0], np.cumsum(np.linalg.norm(np.diff(centre[:, :2], axis=0), axis=1))]
        )
        out.append(_Chain(centre, left, right, s))
    return out


def crossing_line(
    crosswalk: Crosswalk, junction_center: np.ndarray
) -> tuple[np.ndarray, np.ndarray, float]:
    """The line a pedestrian walks over a crosswalk.

    The crosswalk is a quadrilateral: two "across" edges spanning the road (the
    outer one farther from the junction centre) and two short kerb-side edges.

    Args:
        crosswalk: the crosswalk.
        junction_center: ``(2,)`` centre of its junction [m] (for a mid-block
            crossing any point on the road axis away from it).

    Returns:
        ``(e1, e2, depth)``: ``(2,)`` end points [m] on the line ``CROSS_INSET``
        inside the outer edge, ``END_INSET`` inside the kerb-side edges, and the
        crosswalk depth along the road [m].
    """
    poly = np.asarray(crosswalk.polygon, dtype=np.float64)[:, :2]
    if len(poly) != 4:
        raise ValueError(
            f"crosswalk {crosswalk.id}: expected a 4-corner polygon, got {len(poly)} "
            "corners; to fix, give crosswalks a (4, 2) polygon"
        )
    cen = poly.mean(0)
    to_j = np.asarray(junction_center, dtype=np.float64) - cen
    to_j /= max(float(np.linalg.norm(to_j)), 1e-9)
    edges = [(poly[i], poly[(i + 1) % 4]) for i in range(4)]

    def along(k: int) -> float:  # how much edges k and k+2 run towards the junction
        tot = 0.0
        for a, b in (edges[k], edges[k + 2]):
            d = b - a
            tot += abs(float(d @ to_j)) / max(float(np.linalg.norm(d)), 1e-9)
        return tot

    k = 0 if along(0) <= along(1) else 1
    ea, eb = edges[k], edges[k + 2]
    da = np.linalg.norm(0.5 * (ea[0] + ea[1]) - junction_center)
    db = np.linalg.norm(0.5 * (eb[0] + eb[1]) - junction_center)
    (o1, o2), (i2, i1) = (ea, eb) if da >= db else (eb, ea)
    depth = 0.5 * float(np.linalg.norm(i1 - o1) + np.linalg.norm(i2 - o2))
    t = min(CROSS_INSET, 0.5 * depth) / max(depth, 1e-9)
    e1 = o1 + (i1 - o1) * t
    e2 = o2 + (i2 - o2) * t
    u = (e2 - e1) / max(float(np.linalg.norm(e2 - e1)), 1e-9)
    return e1 + u * END_INSET, e2 - u * END_INSET, depth


def _point_in_convex(pts: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """``(K,)`` bool: points ``(K, 2)`` inside a convex polygon ``(P, 2)``."""
    a = poly
    b = np.roll(poly, -1, axis=0)
    d = b - a  # (P, 2)
    rel = pts[:, None, :] - a[None]  # (K, P, 2)
    cross = d[None, :, 0] * rel[..., 1] - d[None, :, 1] * rel[..., 0]
    return (cross >= 0).all(1) | (cross <= 0).all(1)


def _segments_cross(a0, a1, b0, b1) -> np.ndarray:
    """``(K, P)`` bool: segment k of (a0, a1) properly crosses segment p of (b0, b1)."""

    def orient(p, q, r):
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (
            q[..., 1] - p[..., 1]
        ) * (r[..., 0] - p[..., 0])

    A0, A1 = a0[:, None], a1[:, None]
    B0, B1 = b0[None], b1[None]
    o1, o2 = orient(A0, A1, B0), orient(A0, A1, B1)
    o3, o4 = orient(B0, B1, A0), orient(B0, B1, A1)
    return (o1 * o2 < 0) & (o3 * o4 < 0)


def crossed_lanes(
    polygon: np.ndarray,
    lanes: tuple[Lane, ...] | list[Lane],
    boxes: np.ndarray | None = None,
) -> tuple[int, ...]:
    """Ids of the lanes whose centre lines enter a (convex) crosswalk polygon.

    Args:
        polygon: ``(K, 2)`` convex outline [m].
        lanes: all lanes.
        boxes: optional ``(L, 4)`` lane bounding boxes (xmin, ymin, xmax, ymax),
            precomputed by ``lane_boxes`` when testing many polygons.
    """
    poly = np.asarray(polygon, dtype=np.float64)[:, :2]
    lo, hi = poly.min(0), poly.max(0)
    if boxes is None:
        boxes = lane_boxes(lanes)
    near = np.flatnonzero(
        (boxes[:, 0] <= hi[0])
        & (boxes[:, 1] <= hi[1])
        & (boxes[:, 2] >= lo[0])
        & (boxes[:, 3] >= lo[1])
    )
    out = []
    for i in near.tolist():
        c = lanes[i].centerline[:, :2]
        if (
            _point_in_convex(c, poly).any()
            or _segments_cross(c[:-1], c[1:], poly, np.roll(poly, -1, axis=0)).any()
        ):
            out.append(lanes[i].id)
    return tuple(sorted(out))


def lane_boxes(lanes: tuple[Lane, ...] | list[Lane]) -> np.ndarray:
    """``(L, 4)`` xy bounding boxes (xmin, ymin, xmax, ymax) of the lanes [m]."""
    if not lanes:
        return np.zeros((0, 4))
    return np.array(
        [(*ln.centerline[:, :2].min(0), *ln.centerline[:, :2].max(0)) for ln in lanes]
    )


class _EdgeIndex:
    """All sidewalk edge segments, for nearest-kerb queries."""

    def __init__(self, chains: list[_Chain]) -> None:
        a, b, owner, seg, side = [], [], [], [], []
        for ci, ch in enumerate(chains):
            n = len(ch.centre) - 1
            for si, edge in enumerate((ch.left, ch.right)):
                a.append(edge[:-1, :2])
                b.append(edge[1:, :2])
                owner.append(np.full(n, ci))
                seg.append(np.arange(n))
                side.append(np.full(n, si))
        self.a = np.concatenate(a)
        self.d = np.concatenate(b) - self.a
        self.dd = np.maximum((self.d**2).sum(1), 1e-12)
        self.owner = np.concatenate(owner)
        self.seg = np.concatenate(seg)
        self.side = np.concatenate(side)
        lo = np.minimum(self.a, self.a + self.d)
        hi = np.maximum(self.a, self.a + self.d)
        self.box = np.array(
            [
                (*lo[self.owner == c].min(0), *hi[self.owner == c].max(0))
                for c in range(len(chains))
            ]
        )

    def nearest(self, p: np.ndarray, reach: float) -> tuple[float, int, float, int]:
        """``(distance, chain, param, side)`` of the edge point nearest ``p``.

        Only chains whose bounding box lies within ``reach`` [m] of ``p`` are
        searched; with none, the distance is infinite.
        """
        b = self.box
        near = np.flatnonzero(
            (b[:, 0] - reach <= p[0])
            & (b[:, 1] - reach <= p[1])
            & (b[:, 2] + reach >= p[0])
            & (b[:, 3] + reach >= p[1])
        )
        if len(near) == 0:
            return np.inf, -1, 0.0, 0
        sel = np.flatnonzero(np.isin(self.owner, near))
        a, d, dd = self.a[sel], self.d[sel], self.dd[sel]
        t = np.clip(((p - a) * d).sum(1) / dd, 0.0, 1.0)
        q = a + t[:, None] * d
        dist = np.linalg.norm(q - p, axis=1)
        j = int(dist.argmin())
        k = int(sel[j])
        t = t[j:]
        dist = dist[j:]
        return (
            float(dist[0]),
            int(self.owner[k]),
            float(self.seg[k] + t[0]),
            int(self.side[k]),
        )


def _at(arr: np.ndarray, param: float) -> np.ndarray:
    i = min(int(np.floor(param)), len(arr) - 2)
    f = param - i
    return arr[i] * (1.0 - f) + arr[i + 1] * f


def _s_at(ch: _Chain, param: float) -> float:
    i = min(int(np.floor(param)), len(ch.s) - 2)
    return float(ch.s[i] + (param - i) * (ch.s[i + 1] - ch.s[i]))


def _trim(ch: _Chain, at_start: bool, dist: float) -> None:
    """Shorten a chain by ``dist`` [m] at one end (in place)."""
    s = ch.s if at_start else ch.s[-1] - ch.s[::-1]
    i = int(np.searchsorted(s, dist, side="right")) - 1
    f = (dist - s[i]) / max(s[i + 1] - s[i], 1e-12)
    for name in ("centre", "left", "right"):
        arr = getattr(ch, name)
        a = arr if at_start else arr[::-1]
        cut = np.vstack([a[i] * (1 - f) + a[i + 1] * f, a[i + 1 :]])
        setattr(ch, name, cut if at_start else cut[::-1].copy())
    c = ch.centre
    ch.s = np.concatenate(
        [[0.0], np.cumsum(np.linalg.norm(np.diff(c[:, :2], axis=0), axis=1))]
    )


def _dedupe(pts: np.ndarray, tol: float = 1e-3) -> np.ndarray:
    """Drop points closer than ``tol`` [m] (xy) to the previous kept one; keep ends."""
    keep = [0]
    for i in range(1, len(pts)):
        if np.linalg.norm(pts[i, :2] - pts[keep[-1], :2]) > tol:
            keep.append(i)
    if keep[-1] != len(pts) - 1:
        if len(keep) > 1:
            keep[-1] = len(pts) - 1
        else:
            keep.append(len(pts) - 1)
    out = pts[keep]
    return (
        out
        if np.linalg.norm(out[-1, :2] - out[0, :2]) > tol or len(out) > 2
        else out[:0]
    )


def _cluster_ends(chains: list[_Chain]) -> tuple[np.ndarray, np.ndarray]:
    """Node index of each chain end ``(C, 2)`` and node positions ``(K, 3)``."""
    ends = np.array([[ch.centre[0], ch.centre[-1]] for ch in chains]).reshape(-1, 3)
    n = len(ends)
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    dxy = np.linalg.norm(ends[:, None, :2] - ends[None, :, :2], axis=2)
    dz = np.abs(ends[:, None, 2] - ends[None, :, 2])
    ii, jj = np.nonzero(np.triu((dxy < JOIN_TOL) & (dz < 0.5), 1))
    for i, j in zip(ii.tolist(), jj.tolist(), strict=True):
        ri, rj = find(i), find(j)
        if ri != rj:
            parent[max(ri, rj)] = min(ri, rj)
    roots = [find(i) for i in range(n)]
    uniq = sorted(set(roots))
    index = {r: k for k, r in enumerate(uniq)}
    node = np.array([index[r] for r in roots]).reshape(-1, 2)
    pos = np.array([ends[np.array(roots) == r].mean(0) for r in uniq])
    return node, pos


def build_walkways(
    surfaces: tuple[Surface, ...] | list[Surface],
    crosswalks: tuple[Crosswalk, ...] | list[Crosswalk],
    junctions: tuple[Junction, ...] | list[Junction],
    lanes: tuple[Lane, ...] | list[Lane],
) -> tuple[Walkway, ...]:
    """The walkway graph of a town.

    Args:
        surfaces: the road map's surfaces (sidewalks: class 8 ribbons).
        crosswalks: its crosswalks.
        junctions: its junctions (for the crosswalks' orientation).
        lanes: its lanes (for the lanes a crossing crosses).

    Returns:
        Walkways with ``walkways[i].id == i``; ``2k`` and ``2k + 1`` are twins.
        Sidewalk pieces come first, then one crossing per crosswalk whose both
        ends lie within ``MAX_KERB_GAP`` of a sidewalk (the others get none).
    """
    chains = sidewalk_chains(surfaces)
    if not chains:
        return ()
    end_node, node_pos = _cluster_ends(chains)
    degree = np.bincount(end_node.ravel(), minlength=len(node_pos))
    for ci, ch in enumerate(chains):  # dead ends stop short of the end cap
        for k in (0, 1):
            if degree[end_node[ci, k]] == 1 and ch.s[-1] > 4 * DEAD_END_BACK:
                _trim(ch, at_start=k == 0, dist=DEAD_END_BACK)
                node_pos[end_node[ci, k]] = ch.centre[-k]
    for ci, ch in enumerate(chains):  # snap ends onto their node
        ch.centre[0] = node_pos[end_node[ci, 0]]
        ch.centre[-1] = node_pos[end_node[ci, 1]]
    nodes: list[np.ndarray] = list(node_pos)
    index = _EdgeIndex(chains)

    # Crossings: where each end attaches to a sidewalk.
    cuts: list[list[tuple[float, int]]] = [[] for _ in chains]  # (param, node)
    crossings = []
    for cw in crosswalks:
        jc = (
            np.asarray(junctions[cw.junction_id].center, dtype=np.float64)
            if cw.junction_id >= 0
            else np.asarray(cw.polygon, dtype=np.float64).mean(0) + 100.0
        )
        e1, e2, _ = crossing_line(cw, jc)
        att = [index.nearest(e, MAX_KERB_GAP) for e in (e1, e2)]
        if max(a[0] for a in att) > MAX_KERB_GAP:
            continue
        ends = []
        for e, (_, ci, param, side) in zip((e1, e2), att, strict=True):
            ch = chains[ci]
            s = _s_at(ch, param)
            if s < SNAP:
                node = int(end_node[ci, 0])
                param = 0.0
            elif s > ch.s[-1] - SNAP:
                node = int(end_node[ci, 1])
                param = float(len(ch.s) - 1)
            else:
                node = -1
                for p0, n0 in cuts[ci]:
                    if abs(_s_at(ch, p0) - s) < 0.1:
                        node, param = n0, p0
                if node < 0:
                    node = len(nodes)
                    nodes.append(_at(ch.centre, param))
                    cuts[ci].append((param, node))
            a = nodes[node]
            kerb = _at(ch.left if side == 0 else ch.right, param)
            back = a[:2] - kerb[:2]
            nb = float(np.linalg.norm(back))
            b_xy = kerb[:2] + back * min(KERB_BACK, 0.5 * nb) / max(nb, 1e-9)
            b = np.array([b_xy[0], b_xy[1], a[2]])
            road = np.array([e[0], e[1], kerb[2]])
            ends.append((node, a, b, road))
        (n1, a1, b1, r1), (n2, a2, b2, r2) = ends
        line = np.array([a1, b1, r1, r2, b2, a2])
        crossings.append((n1, n2, line, cw))

    # Sidewalk pieces between cuts.
    pieces: list[tuple[int, int, np.ndarray]] = []
    for ci, ch in enumerate(chains):
        marks = sorted(cuts[ci])
        params = (
            [(0.0, int(end_node[ci, 0]))]
            + marks
            + [(float(len(ch.s) - 1), int(end_node[ci, 1]))]
        )
        for (pa, na), (pb, nb) in zip(params[:-1], params[1:], strict=True):
            inner = ch.centre[int(np.floor(pa)) + 1 : int(np.ceil(pb))]
            pts = _dedupe(np.vstack([nodes[na], inner, nodes[nb]]))
            if len(pts) < 2:
                continue
            pieces.append((na, nb, pts))

    # Walkways: each piece both ways.
    raw: list[dict] = []
    for na, nb, pts in pieces:
        raw.append(dict(kind="sidewalk", a=na, b=nb, line=pts))
        raw.append(dict(kind="sidewalk", a=nb, b=na, line=pts[::-1]))
    boxes = lane_boxes(lanes)
    for n1, n2, line, cw in crossings:
        lanes_x = crossed_lanes(cw.polygon, lanes, boxes)
        for a, b, ln in ((n1, n2, line), (n2, n1, line[::-1])):
            raw.append(
                dict(
                    kind="crosswalk",
                    a=a,
                    b=b,
                    line=ln,
                    cw=cw.id,
                    j=cw.junction_id,
                    lanes=lanes_x,
                )
            )
    starts: dict[int, list[int]] = {}
    for i, r in enumerate(raw):
        starts.setdefault(r["a"], []).append(i)
    out = []
    for i, r in enumerate(raw):
        out.append(
            Walkway(
                id=i,
                polyline=np.round(np.ascontiguousarray(r["line"]), 3),
                kind=r["kind"],
                successors=tuple(sorted(starts[r["b"]])),
                crosswalk_id=r.get("cw", -1),
                junction_id=r.get("j", -1),
                lanes=r.get("lanes", ()),
            )
        )
    return tuple(out)


def components(walkways: tuple[Walkway, ...] | list[Walkway]) -> list[list[int]]:
    """Strongly connected parts of the walkway graph, largest first.

    Every walkway has its twin, so these are also the weakly connected parts.
    """
    n = len(walkways)
    seen = np.full(n, -1)
    comps: list[list[int]] = []
    for w0 in range(n):
        if seen[w0] >= 0:
            continue
        stack, comp = [w0], []
        seen[w0] = len(comps)
        while stack:
            w = stack.pop()
            comp.append(w)
            for k in (*walkways[w].successors, twin(w)):
                if seen[k] < 0:
                    seen[k] = len(comps)
                    stack.append(k)
        comps.append(sorted(comp))
    return sorted(comps, key=lambda c: (-len(c), c[0]))
