"""Exact nearest hits of a LiDAR's ray grid against a model's primitive geoms.

A spinning LiDAR's rays form a regular grid in its own frame: ``C`` channels at fixed
elevations times ``P`` azimuths ``2 pi k / P``. Instead of testing every ray against
every geom (``mj_multiRay``: 60k rays x ~1,100 geoms in Town05 with traffic), each
geom within range is bounded in the sensor's (elevation, azimuth) coordinates by a
conservative angular rectangle, only the rays inside that rectangle are tested, and
those tests are MuJoCo's own analytic formulas (``sim.sensors.primitives``),
vectorised over all (ray, geom) pairs of a sweep. Planes are tested against every
ray. The nearest hit per ray wins, ties going to the lower geom id as in
``mj_multiRay``, so ids and distances are ``mj_multiRay``'s to rounding.

Everything is computed in the sensor frame, where the ray directions are fixed:
a ray of channel ``c`` and azimuth ``k`` has direction
``(cos e_c cos a_k, cos e_c sin a_k, sin e_c)``, so its direction in a geom's frame
``A d`` is ``cos e_c (A_0 cos a_k + A_1 sin a_k) + sin e_c A_2`` (``A_j``: columns):
one table per (geom, azimuth) and per (geom, channel), combined per pair.

The angular rectangle of a geom comes from the 8 corners of its local bounding box
(``geom_aabb``) in the sensor frame: azimuths of a convex body whose ground
projection misses the sensor's vertical axis span the wedge of its corners; its
elevations lie between ``atan2(z_min, r)`` and ``atan2(z_max, r)`` for the extreme
corner heights and the nearest / farthest horizontal distance ``r`` (the nearest
from the projected box edges). Both bounds are exact for boxes and conservative for
the other types.
"""

from __future__ import annotations

import mujoco
import numpy as np

from sim.sensors import primitives

_G = mujoco.mjtGeom
ANALYTIC = {
    int(_G.mjGEOM_BOX): primitives.box,
    int(_G.mjGEOM_SPHERE): primitives.sphere,
    int(_G.mjGEOM_CAPSULE): primitives.capsule,
    int(_G.mjGEOM_CYLINDER): primitives.cylinder,
    int(_G.mjGEOM_ELLIPSOID): primitives.ellipsoid,
}
BOX = int(_G.mjGEOM_BOX)
PLANE = int(_G.mjGEOM_PLANE)
SUPPORTED = frozenset(ANALYTIC) | {PLANE}
ANGLE_MARGIN = 1e-9  # [rad] on every angular bound (rounding of ray directions)
_NO_GEOM = np.iinfo(np.int64).max

# Box corners: bit 0 -> x, bit 1 -> y, bit 2 -> z (sign -1 when clear).
_SIGNS = np.array(
    [[1 if v & b else -1 for b in (1, 2, 4)] for v in range(8)], dtype=np.float64
)
# The 12 box edges: corner pairs that differ in one bit.
_EDGES = np.array([(v, v | b) for v in range(8) for b in (1, 2, 4) if not v & b])


def ray_eligible(model: mujoco.MjModel, geomgroup, exclude_body: int) -> np.ndarray:
    """``(ngeom,)`` bool: the geoms ``mj_multiRay`` tests (static ones included).

    Rejected as ``mj_multiRay`` does: geoms of ``exclude_body``, geoms invisible by
    their alpha (or their material's), and geoms outside the enabled groups.

    Args:
        model: the model.
        geomgroup: ``(6,)`` 0/1 per geom group.
        exclude_body: body id whose geoms are skipped; -1 none.
    """
    matid = model.geom_matid
    alpha = model.geom_rgba[:, 3].copy()
    if model.nmat:
        has = matid >= 0
        alpha[has] = model.mat_rgba[matid[has], 3]
    group = np.clip(model.geom_group, 0, len(geomgroup) - 1)
    return (
        (model.geom_bodyid != exclude_body)
        & (alpha != 0.0)
        & (np.asarray(geomgroup)[group] != 0)
    )


def _ranges(start: np.ndarray, count: np.ndarray) -> np.ndarray:
    """``concatenate([arange(s, s + n) for s, n in zip(start, count)])``."""
    total = int(count.sum())
    first = np.cumsum(count) - count
    return np.arange(total) + np.repeat(start - first, count)


class RayGrid:
    """The ray grid of one LiDAR and its caster.

    Args:
        elevations: ``(C,)`` channel elevations [rad], strictly decreasing.
        points_per_channel: azimuths per channel ``P``.
    """

    def __init__(self, elevations: np.ndarray, points_per_channel: int) -> None:
        el = np.asarray(elevations, dtype=np.float64)
        if len(el) > 1 and not np.all(np.diff(el) < 0):
            raise ValueError("RayGrid: expected strictly decreasing elevations")
        self.C, self.P = len(el), int(points_per_channel)
        self.n = self.C * self.P
        self.el_up = el[::-1].copy()  # rising, for searchsorted
        self.cos_el, self.sin_el = np.cos(el), np.sin(el)
        az = 2.0 * np.pi * np.arange(self.P) / self.P
        self.cos_az, self.sin_az = np.cos(az), np.sin(az)
        self.d_az = 2.0 * np.pi / self.P

    # ------------------------------------------------------------------ culling
    def bounds(
        self, corners: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Channel and azimuth index ranges that can see each box.

        Args:
            corners: ``(B, 8, 3)`` box corners in the sensor frame [m].

        Returns:
            ``c0, nc, k0, nk``: ``(B,)`` int64 first channel and channel count, first
            azimuth index (may be negative or >= P: wraps) and azimuth count.
        """
        cen = corners.mean(axis=1)  # (B, 3)
        az_c = np.arctan2(cen[:, 1], cen[:, 0])
        rel = np.arctan2(corners[..., 1], corners[..., 0]) - az_c[:, None]
        rel = (rel + np.pi) % (2.0 * np.pi) - np.pi
        lo, hi = rel.min(axis=1), rel.max(axis=1)
        rho = np.hypot(cen[:, 0], cen[:, 1])
        full = (hi - lo >= np.pi - 1e-6) | (rho < 1e-9)
        xy = corners[..., :2]
        a, b = xy[:, _EDGES[:, 0]], xy[:, _EDGES[:, 1]]  # (B, 12, 2)
        e = b - a
        ee = (e * e).sum(axis=2)
        t = np.clip(-(a * e).sum(axis=2) / np.maximum(ee, 1e-300), 0.0, 1.0)
        near = a + t[..., None] * e
        r_min = np.sqrt((near * near).sum(axis=2).min(axis=1))
        r_min = np.where(full, 0.0, r_min)
        r_max = np.sqrt((xy * xy).sum(axis=2).max(axis=1))
        z_lo, z_hi = corners[..., 2].min(axis=1), corners[..., 2].max(axis=1)
        el_hi = np.arctan2(z_hi, np.where(z_hi >= 0.0, r_min, r_max)) + ANGLE_MARGIN
        el_lo = np.arctan2(z_lo, np.where(z_lo < 0.0, r_min, r_max)) - ANGLE_MARGIN
        i0 = np.searchsorted(self.el_up, el_lo, side="left")
        i1 = np.searchsorted(self.el_up, el_hi, side="right")
        nc = i1 - i0
        c0 = self.C - i1
        k0 = np.ceil((az_c + lo - ANGLE_MARGIN) / self.d_az).astype(np.int64)
        k1 = np.floor((az_c + hi + ANGLE_MARGIN) / self.d_az).astype(np.int64)
        nk = np.clip(k1 - k0 + 1, 0, self.P)
        return c0, nc, np.where(full, 0, k0), np.where(full, self.P, nk)

    # ------------------------------------------------------------------ casting
    def _pairs(self, amat, lp, size, corners, kind):
        """Test every (ray, geom) pair in the geoms' angular rectangles.

        Args:
            amat: ``(B, 3, 3)`` sensor-frame direction -> geom frame.
            lp: ``(B, 3)`` the sensor's position in each geom's frame [m].
            size: ``(B, 3)`` geom sizes.
            corners: ``(B, 8, 3)`` bounding-box corners, sensor frame [m].
            kind: ``(B,)`` geom types, sorted.

        Returns:
            ``(ray, dist, geom)`` of the hits within the cutoff (``geom`` indexes
            the B geoms), and the number of pairs tested.
        """
        c0, nc, k0, nk = self.bounds(corners)
        cnt = nc * nk
        total = int(cnt.sum())
        if total == 0:
            return None, 0
        boxes = np.flatnonzero(cnt)
        c0, nc, k0, nk = c0[boxes], nc[boxes], k0[boxes], nk[boxes]
        amat, lp, size, kind = amat[boxes], lp[boxes], size[boxes], kind[boxes]
        # (geom, azimuth) table: U_i = A_i0 cos a + A_i1 sin a.
        kq = _ranges(k0, nk) % self.P
        ca, sa = self.cos_az[kq], self.sin_az[kq]
        u = [np.repeat(amat[:, i, 0], nk) * ca + np.repeat(amat[:, i, 1], nk) * sa
             for i in range(3)]  # fmt: skip
        # (geom, channel) rows, then one pair per (row, azimuth).
        row_box = np.repeat(np.arange(len(boxes)), nc)
        row_c = _ranges(c0, nc)
        row_len = nk[row_box]
        q0 = np.cumsum(nk) - nk  # first table entry of each geom
        qp = _ranges(q0[row_box], row_len)  # per pair: its (geom, azimuth) entry
        ce = np.repeat(self.cos_el[row_c], row_len)
        se = np.repeat(self.sin_el[row_c], row_len)
        v = tuple(
            ce * u[i][qp] + se * np.repeat(amat[row_box, i, 2], row_len)
            for i in range(3)
        )
        # Pairs run geom by geom and geoms type by type: one slice per type.
        kinds, first = np.unique(kind, return_index=True)
        cuts = np.append(np.cumsum(cnt[boxes])[first] - cnt[boxes][first], total)
        dist = np.empty(total)
        ok = np.empty(total, dtype=bool)
        for j, kd in enumerate(kinds):
            sl = slice(int(cuts[j]), int(cuts[j + 1]))
            rows = slice(*np.searchsorted(row_box, [first[j], len(boxes) if
                         j + 1 == len(kinds) else first[j + 1]]))  # fmt: skip
            rb, rl = row_box[rows], row_len[rows]
            vs = tuple(x[sl] for x in v)
            if int(kd) == BOX:
                # slab bounds -s - p and s - p, per pair
                lo = tuple(np.repeat(-size[rb, i] - lp[rb, i], rl) for i in range(3))
                hi = tuple(np.repeat(size[rb, i] - lp[rb, i], rl) for i in range(3))
                dist[sl], ok[sl] = primitives.box_slabs(lo, hi, vs, self._inside)
            else:
                ps = tuple(np.repeat(lp[rb, i], rl) for i in range(3))
                ss = tuple(np.repeat(size[rb, i], rl) for i in range(3))
                dist[sl], ok[sl] = ANALYTIC[int(kd)](ps, vs, ss)
        hit = np.flatnonzero(ok & (dist <= self._cutoff))
        ray = np.repeat(row_c * self.P, row_len)[hit] + kq[qp[hit]]
        geom = boxes[np.repeat(row_box, row_len)[hit]]
        return (ray, dist[hit], geom), total

    def cast(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        pnt: np.ndarray,
        rot: np.ndarray,
        eligible: np.ndarray,
        cutoff: float,
        geomid: np.ndarray,
        dist: np.ndarray,
    ) -> int:
        """Nearest hit within ``cutoff`` of every ray of the grid.

        Args:
            model: the model.
            data: its data (geom poses current).
            pnt: ``(3,)`` sensor position [m], world frame.
            rot: ``(3, 3)`` sensor orientation (columns: sensor axes in world).
            eligible: ``(ngeom,)`` bool, the geoms rays may hit (``ray_eligible``).
            cutoff: the range [m]; farther hits are reported as none.
            geomid: ``(C * P,)`` int32 out: hit geom, -1 where none.
            dist: ``(C * P,)`` float64 out: distance [m], -1 where none.

        Returns:
            The number of (ray, geom) pairs tested (a plane counts every ray).

        Raises:
            ValueError: an eligible geom of a type without analytic test (mesh,
                height field, SDF).
        """
        self._cutoff = float(cutoff)
        n = self.n
        gtype = model.geom_type
        ids = np.flatnonzero(eligible)
        kinds = gtype[ids]
        bad = ~np.isin(kinds, list(SUPPORTED))
        if bad.any():
            raise ValueError(
                f"RayGrid: geom {int(ids[bad][0])} of type "
                f"{_G(int(kinds[bad][0])).name} has no analytic ray test"
            )
        pos = data.geom_xpos
        mat = data.geom_xmat.reshape(-1, 3, 3)
        best = np.full(n, np.inf)  # nearest distance so far
        first = np.full(n, _NO_GEOM, dtype=np.int64)  # its geom
        tested = 0
        for g in ids[kinds == PLANE]:
            d = self._plane(model, g, pos[g], mat[g], pnt, rot)
            first[d < best] = g
            tie = (d == best) & (d < np.inf)
            first[tie] = np.minimum(first[tie], g)
            best = np.minimum(best, d)
            tested += n
        ids = ids[kinds != PLANE]
        rel = pos[ids] - pnt
        near = (rel * rel).sum(axis=1) <= (cutoff + model.geom_rbound[ids]) ** 2
        ids = ids[near]
        ids = ids[np.argsort(gtype[ids], kind="stable")]
        if len(ids):
            m = mat[ids]  # (B, 3, 3) geom axes in world
            amat = np.einsum("bji,jk->bik", m, rot)  # sensor dir -> geom frame
            lp = np.einsum("bji,bj->bi", m, pnt - pos[ids])  # sensor, geom frame
            aabb = model.geom_aabb[ids]
            local = aabb[:, None, :3] + _SIGNS[None] * aabb[:, None, 3:]  # (B, 8, 3)
            # corners in the sensor frame: R^T (pos + M local - pnt)
            corners = np.einsum("bij,bvj->bvi", np.transpose(amat, (0, 2, 1)),
                                local - lp[:, None])  # fmt: skip
            self._inside = bool(
                np.any(np.all(np.abs(lp - aabb[:, :3]) <= aabb[:, 3:], axis=1))
            )
            hits, k = self._pairs(amat, lp, model.geom_size[ids], corners, gtype[ids])
            tested += k
            if hits is not None:
                r, d, box = hits
                plane_best = best.copy()
                np.minimum.at(best, r, d)
                # the planes' winner stays where no primitive is nearer
                first = np.where(plane_best == best, first, _NO_GEOM)
                win = d == best[r]
                np.minimum.at(first, r[win], ids[box[win]])
        hit = first != _NO_GEOM
        geomid[:] = -1
        dist[:] = -1.0
        geomid[hit] = first[hit]
        dist[hit] = best[hit]
        return tested

    def _dot(self, a: np.ndarray) -> np.ndarray:
        """``(N,)`` dot product of every ray direction with ``a`` (sensor frame)."""
        u = a[0] * self.cos_az + a[1] * self.sin_az  # (P,)
        out = np.multiply.outer(self.cos_el, u)
        out += (a[2] * self.sin_el)[:, None]
        return out.reshape(-1)

    def _plane(self, model, g, pos, mat, pnt, rot):
        """``(N,)`` distance of every ray to plane ``g`` [m], inf where none."""
        a2 = np.einsum("i,ij->j", mat[:, 2], rot)  # plane normal, sensor frame
        lp = np.einsum("ji,j->i", mat, pnt - pos)
        vz = self._dot(a2)
        size = model.geom_size[g]
        # Every hit within the cutoff lies within the rectangle: skip its test.
        bounded = not all(
            size[i] <= 0.0 or abs(lp[i]) + self._cutoff <= size[i] for i in (0, 1)
        )
        if bounded:
            vx = self._dot(np.einsum("i,ij->j", mat[:, 0], rot))
            vy = self._dot(np.einsum("i,ij->j", mat[:, 1], rot))
        else:
            vx = vy = vz
        d, ok = primitives.plane(tuple(lp), (vx, vy, vz), tuple(size), bounded)
        return np.where(ok & (d <= self._cutoff), d, np.inf)
