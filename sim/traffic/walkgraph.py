"""The walkway graph of a road map as flat arrays, for vectorised pedestrian lookups."""

from __future__ import annotations

import numpy as np

from worlds import semantics
from worlds.roadmap import RoadMap

SIDEWALK_MARGIN = 0.45  # [m] offsets keep this far inside the sidewalk edges
CROSSWALK_MARGIN = 0.3  # [m] and inside the crosswalk's edges
MAX_ROOM = 1.2  # [m] largest lateral offset

OFFSET_RAMP = 1.5  # [m] lateral offsets fade in and out over this at walkway ends
POSE_TOL = 5e-4  # [m] tabulated poses (``seg_tab``) are this close to ``pose``

# Columns of ``WalkGraph.seg_tab`` (one row per pose piece, see ``_tables``).
SEG_CUM = 0  # arc length of the segment start within its walkway [m]
SEG_INV = 1  # 1 / (segment length + 1e-12) [1/m]
SEG_P0 = 2  # start point x, y, z [m]
SEG_DP = 5  # end point - start point x, y, z [m]
SEG_DIR = 8  # unit direction x, y
SEG_HEADING = 10  # its heading [rad]
SEG_R0 = 11  # unit "right" at the start x, y (mitred at vertices)
SEG_DR = 13  # that at the end - that at the start
SEG_RR0 = 15  # lateral room x offset ramp at the start [m]
SEG_DRR = 16  # that at the end - that at the start [m]
SEG_COLS = 17
# Columns of ``WalkGraph.walk_tab`` (one row per walkway).
WALK_BASE = 0  # global arc length of the walkway start [m]
WALK_LENGTH = 1
WALK_S_EXIT = 2  # kerb after the road part of a crossing [m]
WALK_GATE_LO = 3  # crossings: s_wait + 1e-9 (kerb gate), else -inf
WALK_S_WAIT = 4  # crossings: s_wait, else +inf
WALK_COLS = 5


class WalkGraph:
    """The walkway graph as flat arrays, for vectorised lookups.

    Attributes:
        n: number of walkways W.
        length: ``(W,)`` [m].
        start, count: ``(W,)`` first vertex and vertex count of each walkway.
        xyz: ``(P, 3)`` all vertices; cum: ``(P,)`` arc length within the walkway.
        succ: ``(W, K)`` successor ids padded with -1; n_succ: ``(W,)``.
        is_cross: ``(W,)`` crossing walkways; junction: ``(W,)`` their junction.
        signalised: ``(W,)`` crossing of a signalised junction.
        s_wait, s_exit: ``(W,)`` arc length of the kerb points (on the sidewalk)
            before and after the road part of a crossing.
        room: ``(W,)`` lateral offset [m] available to the right of the line.
        off_a, off_b: ``(W,)`` arc lengths between which the offset is full
            (it fades in and out over ``OFFSET_RAMP``).
        walk_junction: ``(W,)`` index into ``(*walk_open, True)``: the junction
            of a signalised crossing, else the always-open last entry.
        unsignalised: ``(W,)`` crossings of junctions without signals.
        cw_origin, cw_u, cw_box: crossings' crosswalk frame (origin, unit ``u``
            along the walk, ``v`` to its right) and box ``(u lo, u hi, v lo, v hi)``.
        cw_centre, cw_radius, cw_z: a circle around the box grown by 0.3 m (the
            gap acceptance margin) [m] and its height [m].
        seg_glob, seg_tab, walk_tab: flat pose tables (see ``_tables``).
    """

    def __init__(self, road_map: RoadMap) -> None:
        ws = road_map.walkways
        self.n = n = len(ws)
        lens = [np.linalg.norm(np.diff(w.polyline[:, :2], axis=0), axis=1) for w in ws]
        self.count = np.array([len(w.polyline) for w in ws], dtype=np.int64)
        self.start = np.concatenate([[0], np.cumsum(self.count)[:-1]]).astype(np.int64)
        self.xyz = (
            np.vstack([w.polyline for w in ws]) if n else np.zeros((0, 3))
        ).astype(np.float64)
        self.cum = (
            np.concatenate([np.concatenate([[0.0], np.cumsum(d)]) for d in lens])
            if n
            else np.zeros(0)
        )
        self.length = np.array([d.sum() for d in lens]) if n else np.zeros(0)
        self.base = np.concatenate([[0.0], np.cumsum(self.length + 1.0)[:-1]])
        owner = np.repeat(np.arange(n), self.count)
        self.glob = self.base[owner] + self.cum  # increasing over all vertices
        d = np.diff(self.xyz[:, :2], axis=0)
        d = np.vstack([d, d[-1:]]) if len(d) else np.zeros((len(self.xyz), 2))
        last = self.start + self.count - 1
        d[last] = d[last - 1]  # the last vertex keeps its segment's direction
        d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)
        self.dir = d  # (P, 2) direction of the segment leaving each vertex
        right = np.stack([d[:, 1], -d[:, 0]], axis=1)
        prev = right.copy()
        prev[1:] = right[:-1]
        prev[self.start] = right[self.start]
        vr = prev + right
        vr[last] = right[last - 1]
        self.vright = vr / np.maximum(np.linalg.norm(vr, axis=1, keepdims=True), 1e-9)
        k = max([len(w.successors) for w in ws], default=1)
        self.succ = np.full((n, k), -1, dtype=np.int64)
        for w in ws:
            self.succ[w.id, : len(w.successors)] = w.successors
        self.n_succ = (self.succ >= 0).sum(1)
        self.twin = np.arange(n) ^ 1
        self.is_cross = np.array([w.kind == "crosswalk" for w in ws], dtype=bool)
        self.junction = np.array([w.junction_id for w in ws], dtype=np.int64)
        sig = np.array([j.signalized for j in road_map.junctions] + [False])
        self.signalised = self.is_cross & sig[self.junction]
        self.s_wait = np.zeros(n)
        self.s_exit = self.length.copy()
        self.off_a = np.zeros(n)
        self.off_b = self.length.copy()
        self.room = np.full(n, self._sidewalk_room(road_map))
        self.cw_origin = np.zeros((n, 2))
        self.cw_u = np.zeros((n, 2))
        self.cw_box = np.zeros((n, 4))  # along u (lo, hi), along v (lo, hi)
        for w in ws:
            if w.kind != "crosswalk":
                continue
            c = self.cum[self.start[w.id] : self.start[w.id] + self.count[w.id]]
            self.s_wait[w.id], self.s_exit[w.id] = c[1], c[4]
            self.off_a[w.id], self.off_b[w.id] = c[2], c[3]
            e1, e2 = w.polyline[2, :2], w.polyline[3, :2]
            u = (e2 - e1) / max(float(np.linalg.norm(e2 - e1)), 1e-9)
            v = np.array([u[1], -u[0]])  # right of the walking direction
            poly = np.asarray(road_map.crosswalks[w.crosswalk_id].polygon)[:, :2]
            pu, pv = (poly - e1) @ u, (poly - e1) @ v
            self.cw_origin[w.id], self.cw_u[w.id] = e1, u
            self.cw_box[w.id] = (pu.min(), pu.max(), pv.min(), pv.max())
            self.room[w.id] = float(np.clip(pv.max() - CROSSWALK_MARGIN, 0.0, MAX_ROOM))
        self.sidewalk_ids = np.flatnonzero(~self.is_cross)
        # crossings: index into (walk_open..., True) and bounding circles
        nj = len(road_map.junctions)
        self.walk_junction = np.where(self.signalised, self.junction, nj)
        self.unsignalised = self.is_cross & ~self.signalised
        mid_u = 0.5 * (self.cw_box[:, 0] + self.cw_box[:, 1])
        mid_v = 0.5 * (self.cw_box[:, 2] + self.cw_box[:, 3])
        v = np.stack([self.cw_u[:, 1], -self.cw_u[:, 0]], 1)
        self.cw_centre = (
            self.cw_origin + self.cw_u * mid_u[:, None] + v * mid_v[:, None]
        )
        size = np.hypot(  # with the gap acceptance margin, 0.3 m on every side
            self.cw_box[:, 1] - self.cw_box[:, 0] + 0.6,
            self.cw_box[:, 3] - self.cw_box[:, 2] + 0.6,
        )
        self.cw_radius = 0.5 * size + 1e-6
        self.cw_z = self.xyz[np.minimum(self.start + 2, len(self.xyz) - 1), 2]
        self._tables()

    def _tables(self) -> None:
        """Flat pose pieces and per-walkway rows, one gather each per lookup.

        The walkways are cut into pieces at their vertices, at the kinks of the
        lateral-offset ramp and where the mitred "right" direction turns by more
        than the offset can follow linearly within ``POSE_TOL``: on a piece the
        feet point ``P0 + f DP + lateral (RR0 + f DRR) (R0 + f DR)`` is linear in
        the fraction ``f`` but for the last product (the same as ``pose`` within
        ``POSE_TOL``).

        ``seg_glob (S,)``: global arc length of each piece's start;
        ``seg_tab (S + 1, SEG_COLS)``: row ``k + 1`` is piece ``k`` (so
        ``seg_glob.searchsorted(g, side="right")`` indexes it);
        ``walk_tab (W, WALK_COLS)``: see the ``SEG_*`` and ``WALK_*`` columns.
        """
        n = self.n
        owner = np.repeat(np.arange(n), self.count)
        last = np.zeros(len(self.xyz), dtype=bool)
        last[self.start + self.count - 1] = True
        i = np.flatnonzero(~last)  # segment start vertices
        # cuts: vertices, ramp kinks, and splits of segments whose mitre turns
        a, b = self.off_a, self.off_b
        kinks = np.stack([a, a + OFFSET_RAMP, 0.5 * (a + b), b - OFFSET_RAMP, b], 1)
        kinks = np.clip(kinks, 0.0, self.length[:, None])
        c = np.einsum("ij,ij->i", self.vright[i], self.vright[i + 1])
        turn = np.arccos(np.clip(c, -1.0, 1.0))
        step = 2.0 * np.arccos(1.0 - POSE_TOL / np.maximum(self.room[owner[i]], 1e-3))
        parts = np.maximum(np.ceil(turn / step), 1).astype(np.int64)
        k = np.repeat(np.arange(len(i)), parts - 1)
        j = np.arange(len(k)) - np.repeat(np.cumsum(parts - 1) - (parts - 1), parts - 1)
        ii = i[k]
        frac = (j + 1) / parts[k]
        split = self.cum[ii] + (self.cum[ii + 1] - self.cum[ii]) * frac
        cw = np.concatenate([owner, np.repeat(np.arange(n), 5), owner[ii]])
        cs = np.concatenate([self.cum, kinks.ravel(), split])
        order = np.lexsort((cs, cw))
        cw, cs = cw[order], cs[order]
        keep = np.ones(len(cs), dtype=bool)
        keep[1:] = (cw[1:] != cw[:-1]) | (cs[1:] - cs[:-1] > 1e-9)
        cw, cs = cw[keep], cs[keep]
        piece = np.flatnonzero(cw[1:] == cw[:-1])  # from cut p to cut p + 1
        pw, sa, sb = cw[piece], cs[piece], cs[piece + 1]
        # the segment under each piece, and the exact pose terms at its ends
        seg, _, _, d = self.locate(pw, 0.5 * (sa + sb))
        ends = [self._terms(pw, seg, x) for x in (sa, sb)]
        t = np.zeros((len(piece), SEG_COLS))
        t[:, SEG_CUM] = sa
        t[:, SEG_INV] = 1.0 / (sb - sa + 1e-12)
        t[:, SEG_P0 : SEG_P0 + 3] = ends[0][0]
        t[:, SEG_DP : SEG_DP + 3] = ends[1][0] - ends[0][0]
        t[:, SEG_DIR : SEG_DIR + 2] = d
        t[:, SEG_HEADING] = np.arctan2(d[:, 1], d[:, 0])
        t[:, SEG_R0 : SEG_R0 + 2] = ends[0][1]
        t[:, SEG_DR : SEG_DR + 2] = ends[1][1] - ends[0][1]
        t[:, SEG_RR0] = ends[0][2]
        t[:, SEG_DRR] = ends[1][2] - ends[0][2]
        self.seg_glob = self.base[pw] + sa
        self.seg_tab = np.vstack([np.zeros((1, SEG_COLS)), t])
        w = np.zeros((n, WALK_COLS))
        w[:, WALK_BASE] = self.base[:n]
        w[:, WALK_LENGTH] = self.length
        w[:, WALK_S_EXIT] = self.s_exit
        # crossings only: the kerb gate and the road part (else never true)
        w[:, WALK_GATE_LO] = np.where(self.is_cross, self.s_wait + 1e-9, -np.inf)
        w[:, WALK_S_WAIT] = np.where(self.is_cross, self.s_wait, np.inf)
        self.walk_tab = w

    def _terms(self, w, i, s) -> tuple[np.ndarray, ...]:
        """Pose terms on segment ``i`` of walkway ``w`` at ``s``.

        Returns the line point ``(K, 3)``, the unit right ``(K, 2)`` and room x
        ramp ``(K,)`` [m].
        """
        f = (s - self.cum[i]) / (self.cum[i + 1] - self.cum[i] + 1e-12)
        f = np.clip(f, 0.0, 1.0)[:, None]
        xyz = self.xyz[i] * (1.0 - f) + self.xyz[i + 1] * f
        r = self.vright[i] * (1.0 - f) + self.vright[i + 1] * f
        r /= np.sqrt((r * r).sum(1, keepdims=True)) + 1e-12
        ramp = np.minimum(s - self.off_a[w], self.off_b[w] - s) / OFFSET_RAMP
        return xyz, r, self.room[w] * np.clip(ramp, 0.0, 1.0)

    def pose(
        self, w: np.ndarray, s: np.ndarray, lateral: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Feet points ``(K, 3)`` and walking directions ``(K, 2)`` at ``(w, s)``.

        The reference form of the pedestrian pose (what ``seg_tab`` tabulates):
        the walkway point plus ``lateral x room`` to the right (mitred at the
        vertices), faded in and out over ``OFFSET_RAMP`` at the ``off_a`` /
        ``off_b`` ends.
        """
        i, _, _, d = self.locate(w, s)
        xyz, r, rr = self._terms(w, i, s)
        xyz[:, :2] += r * (rr * lateral)[:, None]
        return xyz, d

    @staticmethod
    def _sidewalk_room(road_map: RoadMap) -> float:
        widths = []
        for srf in road_map.surfaces:
            if srf.cls == semantics.SemanticClass.SIDEWALK and srf.shape == "ribbon":
                p = np.asarray(srf.polygon)[:, :2]
                m = len(p) // 2
                widths.append(np.linalg.norm(p[:m] - p[m:][::-1], axis=1))
        if not widths:
            return 0.0
        half = 0.5 * float(np.median(np.concatenate(widths)))
        return float(np.clip(half - SIDEWALK_MARGIN, 0.0, MAX_ROOM))

    def locate(self, w: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, ...]:
        """Points on walkways: ``(vertex index, fraction, xyz (K,3), dir (K,2))``."""
        g = self.base[w] + s
        i = np.searchsorted(self.glob, g, side="right") - 1
        i = np.minimum(np.maximum(i, self.start[w]), self.start[w] + self.count[w] - 2)
        seg = self.cum[i + 1] - self.cum[i] + 1e-12
        f = np.minimum(np.maximum((s - self.cum[i]) / seg, 0.0), 1.0)
        f1 = f[:, None]
        xyz = self.xyz[i] * (1.0 - f1) + self.xyz[i + 1] * f1
        return i, f, xyz, self.dir[i]

    def nearest_sidewalk(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Nearest sidewalk walkway point to each of ``(K, 2)`` points: ``(w, s)``."""
        if not hasattr(self, "_sw_seg"):
            last = np.zeros(len(self.xyz), dtype=bool)
            last[self.start + self.count - 1] = True
            owner = np.repeat(np.arange(self.n), self.count)
            keep = ~last & ~self.is_cross[owner]
            idx = np.flatnonzero(keep)
            self._sw_seg = (idx, owner[idx])
        idx, own = self._sw_seg
        a = self.xyz[idx, :2]
        d = self.xyz[idx + 1, :2] - a
        dd = np.maximum((d**2).sum(1), 1e-12)
        rel = xy[:, None, :] - a[None]
        t = np.clip((rel * d[None]).sum(2) / dd[None], 0.0, 1.0)
        e = rel - t[..., None] * d[None]
        j = (e**2).sum(2).argmin(1)
        k = np.arange(len(xy))
        s = self.cum[idx[j]] + t[k, j] * np.sqrt(dd[j])
        return own[j], s

    def across(
        self, w: np.ndarray, road_map: RoadMap, reach: float = 40.0
    ) -> tuple[np.ndarray, np.ndarray]:
        """Jaywalk targets: the nearest sidewalk vertex straight across the road.

        For pedestrians at the end of sidewalk walkways ``w``, crossing the road
        at right angles to the walkway.

        Returns:
            ``(K, 3)`` targets and ``(K,)`` bool, False where no sidewalk lies
            3 m to ``reach`` [m] across (within 1.5 m of the straight line).
        """
        side = self._kerb_side(road_map)
        end = self.start[w] + self.count[w] - 1
        p = self.xyz[end]
        d = self.dir[end - 1]
        jd = np.stack([d[:, 1], -d[:, 0]], 1) * side[w][:, None]  # towards the road
        cand = self.xyz[self._sw_vertices]
        rel = cand[None, :, :2] - p[:, None, :2]
        along = (rel * jd[:, None]).sum(-1)
        lat = np.abs(rel[..., 0] * jd[:, None, 1] - rel[..., 1] * jd[:, None, 0])
        fit = (along > 3.0) & (along < reach) & (lat < 1.5)
        fit &= np.abs(cand[None, :, 2] - p[:, None, 2]) < 1.0
        best = np.where(fit, along, np.inf).argmin(1)
        ok = fit[np.arange(len(w)), best]
        return cand[best], ok

    def _kerb_side(self, road_map: RoadMap) -> np.ndarray:
        """``(W,)`` +1 where the road is right of a walkway (nearest lane), else -1."""
        if getattr(self, "_side", None) is None:
            lane_xy = np.vstack([ln.centerline[:, :2] for ln in road_map.lanes])
            mid = self.start + np.maximum(self.count // 2 - 1, 0)
            p, d = self.xyz[mid, :2], self.dir[mid]
            side = np.ones(self.n)
            for k in range(0, self.n, 256):  # chunks bound the (k, lanes) matrix
                sl = slice(k, k + 256)
                q = lane_xy[((p[sl, None] - lane_xy[None]) ** 2).sum(-1).argmin(1)]
                rel = q - p[sl]
                right = rel[:, 0] * d[sl, 1] - rel[:, 1] * d[sl, 0]
                side[sl] = np.where(right >= 0.0, 1.0, -1.0)
            owner = np.repeat(np.arange(self.n), self.count)
            self._sw_vertices = np.flatnonzero(~self.is_cross[owner])
            self._side = side
        return self._side
