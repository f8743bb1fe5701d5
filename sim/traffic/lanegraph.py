"""Packed lane arrays for vectorised traffic: poses by (lane, s), successors, conflicts.

``LaneGraph`` turns a ``RoadMap``'s lanes into flat numpy arrays so that the pose of
every vehicle (or of any ``(K,)`` batch of lane positions) is one ``searchsorted``
and one interpolation, and precomputes the junction-conflict relation between
connector lanes.
"""

from __future__ import annotations

import numpy as np

from worlds.roadmap import RoadMap

_STEP = 1.0  # centre-line resampling step [m]
_SAMPLE = 0.5  # connector sampling step for the conflict test [m]
_MAX_DZ = 2.0  # connectors further apart in height never conflict (flyovers) [m]
_ADJACENT = 4.0  # connectors starting this close come from neighbouring lanes [m]
_MAX_SETBACK = 3.0  # most a stop point moves back from a lane end [m]
_CELL = 4.0  # cell of the spatial index of centre-line points [m]


def _setbacks(road_map: RoadMap, margin: float, clearance: float) -> np.ndarray:
    lanes = road_map.lanes
    out = np.full(len(lanes), margin)
    conns: dict[int, list[np.ndarray]] = {}
    for ln in lanes:
        if ln.junction_id >= 0:
            k = max(2, int(np.ceil(ln.length / _SAMPLE)) + 1)
            pts = ln.position_at(np.linspace(0.0, ln.length, k))[:, :2]
            conns.setdefault(ln.junction_id, []).append((ln.predecessors, pts))
    for ln in lanes:
        if ln.junction_id >= 0 or ln.length < 2 * _MAX_SETBACK:
            continue
        j = {lanes[c].junction_id for c in ln.successors} - {-1}
        others = [
            pts for jid in j for preds, pts in conns.get(jid, ()) if ln.id not in preds
        ]
        if not others:
            continue
        other = np.concatenate(others)
        for back in np.arange(margin, _MAX_SETBACK + 1e-9, 0.25):
            s = ln.length - back
            p = ln.position_at(s)[:2]
            h = ln.heading_at(s)
            nrm = np.array([-np.sin(h), np.cos(h)])
            corners = np.stack([p + 1.0 * nrm, p - 1.0 * nrm])
            d = np.linalg.norm(other[None] - corners[:, None], axis=-1).min()
            if d >= clearance:
                break
        out[ln.id] = back
    return out


def _pad(rows: list[tuple[int, ...]]) -> tuple[np.ndarray, np.ndarray]:
    width = max(1, max((len(r) for r in rows), default=1))
    out = np.full((len(rows), width), -1, dtype=np.int64)
    for i, r in enumerate(rows):
        out[i, : len(r)] = r
    return out, np.array([len(r) for r in rows], dtype=np.int64)


class LaneGraph:
    """Flat arrays describing the lanes of a road map.

    Args:
        road_map: the town.
        conflict_distance: connectors whose centre lines come this close conflict [m].
        stop_margin: default stop distance before a lane end [m].
        clearance: least distance from a stopped front corner to crossing
            connectors' centre lines [m] (a truck's half width plus off-tracking).

    Attributes:
        n: number of lanes.
        length, speed_limit, width: ``(n,)`` per lane [m], [m/s], [m].
        is_conn: ``(n,)`` bool, lane is a junction connector.
        enters_junction: ``(n,)`` bool, a road lane whose successors are connectors.
        junction: ``(n,)`` junction id, -1 outside junctions.
        succ, pred: ``(n, S)`` successor / predecessor ids padded with -1;
            ``n_succ``, ``n_pred``: ``(n,)`` counts.
        left, right: ``(n,)`` the same-direction neighbour lane to the left /
            right outside junctions, -1 if none (lane changes).
        stop_sign: ``(n,)`` id of the stop sign at the lane's end, -1 if none.
        conflict: ``(n, n)`` bool, connectors that cross or come within
            ``conflict_distance`` (diverging connectors from one lane excluded).
        swing: ``(n, n)`` bool, connectors from neighbouring lanes that turn
            differently: they conflict only for long vehicles (tail swing).
        siblings, split: ``(n, K)`` connectors leaving the same lane and the arc
            length [m] at which they separate by ``conflict_distance``.
        setback: ``(n,)`` where a vehicle's front stops before the lane's end [m]:
            ``stop_margin``, or more (up to ``_MAX_SETBACK``) so that the front
            corners of a 2 m wide vehicle stay ``clearance`` from every connector
            of the junction that does not leave this lane.
    """

    def __init__(
        self,
        road_map: RoadMap,
        conflict_distance: float = 3.0,
        stop_margin: float = 0.5,
        clearance: float = 2.2,
    ) -> None:
        lanes = road_map.lanes
        self.n = n = len(lanes)
        self.length = np.array([ln.length for ln in lanes])
        self.speed_limit = np.array([ln.speed_limit for ln in lanes])
        self.width = np.array([ln.width for ln in lanes])
        self.junction = np.array([ln.junction_id for ln in lanes], dtype=np.int64)
        self.is_conn = self.junction >= 0
        self.succ, self.n_succ = _pad([ln.successors for ln in lanes])
        self.pred, self.n_pred = _pad([ln.predecessors for ln in lanes])
        self.left = np.array(
            [ln.left if ln.junction_id < 0 else -1 for ln in lanes], dtype=np.int64
        )
        self.right = np.array(
            [ln.right if ln.junction_id < 0 else -1 for ln in lanes], dtype=np.int64
        )
        first = self.succ[:, 0]
        self.enters_junction = ~self.is_conn & self.is_conn[np.maximum(first, 0)]
        if (self.n_succ == 0).any():
            bad = int(np.argmax(self.n_succ == 0))
            raise ValueError(
                f"expected every lane to have a successor: got lane {bad} without; "
                "to fix, rebuild the town (its lane graph has a dead end)"
            )
        # Centre lines resampled at a uniform arc-length step per lane (<= _STEP),
        # packed: lane l's points are pts[start[l] : start[l] + count[l]].
        counts = np.maximum(2, np.ceil(self.length / _STEP).astype(np.int64) + 1)
        self.step = np.maximum(self.length, 1e-6) / (counts - 1)
        self.inv_step = 1.0 / self.step
        self.start = np.concatenate([[0], np.cumsum(counts)[:-1]])
        self.last = counts - 2  # last segment index within each lane
        self.pts = np.concatenate(
            [
                ln.position_at(np.linspace(0.0, ln.length, c))
                for ln, c in zip(lanes, counts, strict=True)
            ]
        )
        self._dp = np.concatenate([np.diff(self.pts, axis=0), np.zeros((1, 3))])
        self.stop_sign = np.full(n, -1, dtype=np.int64)
        for ss in road_map.stop_signs:
            self.stop_sign[list(ss.lanes)] = ss.id
        self.setback = _setbacks(road_map, stop_margin, clearance)
        lane_of = np.repeat(np.arange(n), counts)
        self.pt_lane = lane_of  # (P,) lane of each resampled point
        self.pt_s = (np.arange(len(self.pts)) - self.start[lane_of]) * self.step[
            lane_of
        ]
        self._build_index()
        self._road = None
        self.conflict = np.zeros((n, n), dtype=bool)
        self.swing = np.zeros((n, n), dtype=bool)
        sib: list[list[tuple[int, float]]] = [[] for _ in range(n)]
        self._build_conflicts(road_map, conflict_distance, sib)
        self.siblings, _ = _pad([tuple(b for b, _ in row) for row in sib])
        self.split = np.zeros(self.siblings.shape)
        for a, row in enumerate(sib):
            for k, (_, d) in enumerate(row):
                self.split[a, k] = d

    def _build_conflicts(self, road_map, dist, sib) -> None:
        lanes = road_map.lanes
        samples = {}
        for ln in lanes:
            if ln.junction_id >= 0:
                k = max(2, int(np.ceil(ln.length / _SAMPLE)) + 1)
                samples[ln.id] = ln.position_at(np.linspace(0.0, ln.length, k))
        for j in road_map.junctions:
            conns = [c for c in j.lanes if c in samples]
            for ia, a in enumerate(conns):
                for b in conns[ia + 1 :]:
                    pa, pb = samples[a], samples[b]
                    d = np.linalg.norm(pa[:, None, :2] - pb[None, :, :2], axis=-1)
                    d = np.where(
                        np.abs(pa[:, None, 2] - pb[None, :, 2]) < _MAX_DZ, d, 1e9
                    )
                    if set(lanes[a].predecessors) & set(lanes[b].predecessors):
                        # Diverging: followed as siblings until they separate.
                        for x, y, m in ((a, b, d.min(1)), (b, a, d.min(0))):
                            far = np.nonzero(m > dist)[0]
                            k = far[0] if len(far) else len(m) - 1
                            sib[x].append((y, lanes[x].length * k / (len(m) - 1)))
                        continue
                    # Side by side at the entry but turning differently: long
                    # vehicles swing their tails into each other.
                    if d.min() < dist:
                        self.conflict[a, b] = self.conflict[b, a] = True
                    elif d[0, 0] < _ADJACENT and lanes[a].turn != lanes[b].turn:
                        self.swing[a, b] = self.swing[b, a] = True

    def _build_index(self) -> None:
        """Grid of ``_CELL`` cells over the points; lists are built per radius."""
        xy = self.pts[:, :2]
        lo = xy.min(0) - 2.0 * _CELL
        nx, ny = (np.floor((xy.max(0) - lo) / _CELL).astype(np.int64) + 2).tolist()
        self._grid = (lo, nx, ny)
        self._lists: dict[float, tuple[np.ndarray, np.ndarray]] = {}

    def _cell_lists(self, radius: float) -> tuple[np.ndarray, np.ndarray]:
        """CSR lists of the points within ``radius`` of each cell's rectangle."""
        got = self._lists.get(radius)
        if got is not None:
            return got
        lo, nx, ny = self._grid
        xy = self.pts[:, :2]
        r = int(np.ceil(radius / _CELL))
        a = np.arange(-r, r + 1)
        off = np.stack(np.meshgrid(a, a, indexing="ij"), -1).reshape(-1, 2)
        ij = np.floor((xy - lo) / _CELL).astype(np.int64)
        c = ij[:, None, :] + off[None]  # (P, M, 2) candidate cells of each point
        rect_lo = lo + c * _CELL
        gap = np.maximum(
            np.maximum(rect_lo - xy[:, None], xy[:, None] - rect_lo - _CELL), 0
        )
        keep = ((gap**2).sum(-1) <= radius**2) & (c >= 0).all(-1)
        keep &= (c[..., 0] < nx) & (c[..., 1] < ny)
        cid = (c[..., 0] * ny + c[..., 1])[keep]
        pid = np.broadcast_to(np.arange(len(xy))[:, None], keep.shape)[keep]
        order = np.argsort(cid, kind="stable")
        counts = np.bincount(cid, minlength=nx * ny + 1)  # last cell: always empty
        got = (pid[order], np.concatenate([[0], np.cumsum(counts)]))
        self._lists[radius] = got
        return got

    def points_near(
        self, xy: np.ndarray, radius: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Centre-line points listed for the cells of query points.

        A superset of the points within ``radius`` [m] of each query (callers
        test exactly): each cell lists the points within ``radius`` of it.

        Args:
            xy: ``(K, 2)`` query points [m].
            radius: search radius [m] (one list set is built per value).

        Returns:
            ``(query, point)``: ``(H,)`` int query index and index into ``pts``.
        """
        pts, start = self._cell_lists(radius)
        lo, nx, ny = self._grid
        ij = ((xy - lo) * (1.0 / _CELL)).astype(np.int64)
        ci, cj = ij[:, 0], ij[:, 1]
        cid = ci * ny + cj
        cid[(ci < 0) | (ci >= nx) | (cj < 0) | (cj >= ny)] = nx * ny
        if len(cid) == 1:
            a, b = int(start[cid[0]]), int(start[cid[0] + 1])
            return np.zeros(b - a, dtype=np.int64), pts[a:b]
        a = start[cid]
        cnt = start[cid + 1] - a
        total = int(cnt.sum())
        first = cnt.cumsum() - cnt
        idx = np.arange(total) + (a - first).repeat(cnt)
        return np.arange(len(cid)).repeat(cnt), pts[idx]

    def on_road(self, xy: np.ndarray) -> np.ndarray:
        """``(K,)`` bool: points within half a lane width + 0.5 m of a centre line.

        A 0.5 m raster of the lanes, built on first use.
        """
        if self._road is None:
            self._build_road_raster()
        lo, res, grid = self._road
        ij = np.floor((np.asarray(xy)[:, :2] - lo) / res).astype(np.int64)
        ok = (ij >= 0).all(1) & (ij[:, 0] < grid.shape[0]) & (ij[:, 1] < grid.shape[1])
        out = np.zeros(len(ij), dtype=bool)
        out[ok] = grid[ij[ok, 0], ij[ok, 1]]
        return out

    def _build_road_raster(self, res: float = 0.5) -> None:
        lane_of = np.repeat(np.arange(self.n), self.last + 2)
        radius = 0.5 * self.width[lane_of] + 0.5
        pts = self.pts[:, :2]
        lo = pts.min(0) - 5.0
        shape = np.ceil((pts.max(0) + 5.0 - lo) / res).astype(np.int64) + 1
        grid = np.zeros(shape, dtype=bool)
        r = int(np.ceil(radius.max() / res))
        centre = np.floor((pts - lo) / res).astype(np.int64)
        for di in range(-r, r + 1):
            for dj in range(-r, r + 1):
                keep = (di * di + dj * dj) * res * res <= radius**2
                c = centre[keep] + (di, dj)
                grid[c[:, 0], c[:, 1]] = True
        self._road = (lo, res, grid)

    def xyz(self, lane: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Centre-line points at arc length ``s`` [m] of ``lane``; any shape ``S``.

        The lane is linear between points resampled every <= 1 m of arc (chord
        error under 2 cm for a 6 m radius).

        Returns:
            ``S + (3,)`` positions [m] (``s`` is clipped to the lane).
        """
        u = np.maximum(s, 0.0) * self.inv_step.take(lane)
        k = np.minimum(u.astype(np.int64), self.last.take(lane))
        w = np.minimum(u - k, 1.0)
        j = self.start.take(lane) + k
        return self.pts.take(j, axis=0) + w[..., None] * self._dp.take(j, axis=0)
