"""The walkway graph of a road map as flat arrays, for vectorised pedestrian lookups."""

from __future__ import annotations

import numpy as np

from sim import semantics
from worlds.roadmap import RoadMap

SIDEWALK_MARGIN = 0.45  # [m] offsets keep this far inside the sidewalk edges
CROSSWALK_MARGIN = 0.3  # [m] and inside the crosswalk's edges
MAX_ROOM = 1.2  # [m] largest lateral offset

# Columns of ``WalkGraph.seg_tab`` (one row per polyline segment).
SEG_CUM = 0  # arc length of the segment start within its walkway [m]
SEG_LEN = 1  # segment length (+1e-12) [m]
SEG_P0 = 2  # start point x, y, z [m]
SEG_P1 = 5  # end point x, y, z [m]
SEG_DIR = 8  # unit direction x, y
SEG_HEADING = 10  # its heading [rad]
SEG_R0 = 11  # unit "right" at the start vertex x, y (mitred)
SEG_R1 = 13  # and at the end vertex
SEG_COLS = 16
# Columns of ``WalkGraph.walk_tab`` (one row per walkway).
WALK_BASE = 0  # global arc length of the walkway start [m]
WALK_LENGTH = 1
WALK_OFF_A = 2  # lateral offsets fade in after this arc length [m]
WALK_OFF_B = 3  # and out before this one
WALK_ROOM = 4  # lateral room [m]
WALK_S_EXIT = 5  # kerb after the road part of a crossing [m]
WALK_GATE_LO = 6  # crossings: s_wait + 1e-9 (kerb gate), else -inf
WALK_S_WAIT = 7  # crossings: s_wait, else +inf
WALK_COLS = 8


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
        self._tables()

    def _tables(self) -> None:
        """Flat per-segment and per-walkway rows, one gather each per lookup.

        ``seg_glob (S,)``: global arc length of each segment's start (the last vertex
        of a walkway starts none); ``seg_tab (S + 1, SEG_COLS)``: row ``k + 1`` is
        segment ``k`` (so ``seg_glob.searchsorted(g, side="right")`` indexes it);
        ``walk_tab (W, WALK_COLS)``: see the ``SEG_*`` and ``WALK_*`` columns.
        """
        last = np.zeros(len(self.xyz), dtype=bool)
        last[self.start + self.count - 1] = True
        i = np.flatnonzero(~last)  # segment start vertices
        self.seg_vertex = i
        self.seg_glob = self.glob[i]
        t = np.zeros((len(i), SEG_COLS))
        t[:, SEG_CUM] = self.cum[i]
        t[:, SEG_LEN] = self.cum[i + 1] - self.cum[i] + 1e-12
        t[:, SEG_P0 : SEG_P0 + 3] = self.xyz[i]
        t[:, SEG_P1 : SEG_P1 + 3] = self.xyz[i + 1]
        t[:, SEG_DIR : SEG_DIR + 2] = self.dir[i]
        t[:, SEG_HEADING] = np.arctan2(self.dir[i, 1], self.dir[i, 0])
        t[:, SEG_R0 : SEG_R0 + 2] = self.vright[i]
        t[:, SEG_R1 : SEG_R1 + 2] = self.vright[i + 1]
        self.seg_tab = np.vstack([np.zeros((1, SEG_COLS)), t])
        n = self.n
        w = np.zeros((n, WALK_COLS))
        w[:, WALK_BASE] = self.base[:n]
        w[:, WALK_LENGTH] = self.length
        w[:, WALK_OFF_A] = self.off_a
        w[:, WALK_OFF_B] = self.off_b
        w[:, WALK_ROOM] = self.room
        w[:, WALK_S_EXIT] = self.s_exit
        # crossings only: the kerb gate and the road part (else never true)
        w[:, WALK_GATE_LO] = np.where(self.is_cross, self.s_wait + 1e-9, -np.inf)
        w[:, WALK_S_WAIT] = np.where(self.is_cross, self.s_wait, np.inf)
        self.walk_tab = w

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
