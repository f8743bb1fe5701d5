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
_SUPPORTED_LUT = np.array([t in SUPPORTED for t in range(int(_G.mjNGEOMTYPES) + 1)])
ANGLE_MARGIN = 1e-9  # [rad] on every angular bound (rounding of ray directions)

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
    def _pairs(self, amat, lp, size, corners, kind, gid):
        """Test every (ray, geom) pair in the geoms' angular rectangles.

        Pairs run geom by geom (geoms sorted by type), within a geom azimuth by
        azimuth and within an azimuth channel by channel, so per-geom and
        per-azimuth values reach the pairs by ``repeat``.

        Args:
            amat: ``(B, 3, 3)`` sensor-frame direction -> geom frame.
            lp: ``(B, 3)`` the sensor's position in each geom's frame [m].
            size: ``(B, 3)`` geom sizes.
            corners: ``(B, 8, 3)`` bounding-box corners, sensor frame [m].
            kind: ``(B,)`` geom types, sorted.
            gid: ``(B,)`` geom ids.

        Returns:
            ``(ray, dist, geom)`` per pair (``dist`` inf where it misses or lies
            beyond the cutoff), or None when no pair; and the number of pairs.
        """
        c0, nc, k0, nk = self.bounds(corners)
        cnt = nc * nk
        total = int(cnt.sum())
        if total == 0:
            return None, 0
        keep = np.flatnonzero(cnt)
        c0, nc, k0, nk, cnt = c0[keep], nc[keep], k0[keep], nk[keep], cnt[keep]
        amat, lp, size = amat[keep], lp[keep], size[keep]
        kind, gid = kind[keep], gid[keep]
        # (geom, azimuth) entries: their azimuth index and U_i = A_i0 cos + A_i1 sin.
        kq = _ranges(k0, nk) % self.P
        ca, sa = self.cos_az.take(kq), self.sin_az.take(kq)
        e_nc = nc.repeat(nk)  # channels per entry
        u = [amat[:, i, 0].repeat(nk) * ca + amat[:, i, 1].repeat(nk) * sa
             for i in range(3)]  # fmt: skip
        # One pair per (entry, channel).
        c = _ranges(c0.repeat(nk), e_nc)
        ce, se = self.cos_el.take(c), self.sin_el.take(c)
        v = [ce * u[i].repeat(e_nc) for i in range(3)]
        for i in range(3):
            v[i] += se * amat[:, i, 2].repeat(cnt)
        ray = c * self.P + kq.repeat(e_nc)
        # Pairs of one geom type are contiguous: one slice per type.
        kinds, first = np.unique(kind, return_index=True)
        ends = np.append(first[1:], len(kind))
        pair_end = np.cumsum(cnt)
        dist = np.empty(total)
        for kd, b0, b1 in zip(kinds, first, ends, strict=True):
            sl = slice(int(pair_end[b0] - cnt[b0]), int(pair_end[b1 - 1]))
            bs, reps = slice(b0, b1), cnt[b0:b1]
            vs = tuple(x[sl] for x in v)
            if int(kd) == BOX:  # slab offsets -s - p and s - p, per pair
                lo = [(-size[bs, i] - lp[bs, i]).repeat(reps) for i in range(3)]
                hi = [(size[bs, i] - lp[bs, i]).repeat(reps) for i in range(3)]
                d, ok = primitives.box_slabs(lo, hi, vs, self._inside)
            else:
                ps = tuple(lp[bs, i].repeat(reps) for i in range(3))
                ss = tuple(size[bs, i].repeat(reps) for i in range(3))
                d, ok = ANALYTIC[int(kd)](ps, vs, ss)
            d[~(ok & (d <= self._cutoff))] = np.inf
            dist[sl] = d
        return (ray, dist, gid.repeat(cnt)), total

    def cast(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        pnt: np.ndarray,
        rot: np.ndarray,
        eligible: np.ndarray,
        cutoff: float,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Nearest hit within ``cutoff`` of every ray of the grid.

        Args:
            model: the model.
            data: its data (geom poses current).
            pnt: ``(3,)`` sensor position [m], world frame.
            rot: ``(3, 3)`` sensor orientation (columns: sensor axes in world).
            eligible: ``(ngeom,)`` bool, the geoms rays may hit (``ray_eligible``).
            cutoff: the range [m]; farther hits are reported as none.

        Returns:
            ``geom, dist``: ``(C * P,)`` int64 and float64, channel-major. A ray
            hits iff ``dist <= cutoff``; then ``dist`` is the distance [m] and
            ``geom`` the geom id (the lowest of equally near ones). Elsewhere
            ``dist`` is larger than the cutoff and ``geom`` an id in
            ``[0, ngeom]`` (``ngeom`` itself when no plane is eligible).
            ``last_pairs`` holds the number of (ray, geom) pairs tested (a plane
            counts every ray).

        Raises:
            ValueError: an eligible geom of a type without analytic test (mesh,
                height field, SDF).
        """
        self._cutoff = float(cutoff)
        n = self.n
        gtype = model.geom_type
        ids = np.flatnonzero(eligible)
        kinds = gtype[ids]
        lut = _SUPPORTED_LUT
        bad = np.flatnonzero(~lut[np.minimum(kinds, len(lut) - 1)])
        if len(bad):
            raise ValueError(
                f"RayGrid: geom {int(ids[bad[0]])} of type "
                f"{_G(int(kinds[bad[0]])).name} has no analytic ray test"
            )
        pos = data.geom_xpos
        mat = data.geom_xmat.reshape(-1, 3, 3)
        best = first = None
        self.last_pairs = 0
        for g in ids[kinds == PLANE]:
            d = self._plane(model, g, pos[g], mat[g], pnt, rot)
            self.last_pairs += n
            if best is None:
                best, first = d, np.full(n, g)
                continue
            tie = (d == best) & (d <= cutoff)
            first = np.where(d < best, g, np.where(tie, np.minimum(first, g), first))
            best = np.minimum(best, d)
        if best is None:
            best, first = np.full(n, np.inf), np.full(n, model.ngeom)
        ids = ids[kinds != PLANE]
        rel = pos[ids] - pnt
        near = (rel * rel).sum(axis=1) <= (cutoff + model.geom_rbound[ids]) ** 2
        ids = ids[near]
        ids = ids[np.argsort(gtype[ids], kind="stable")]
        if not len(ids):
            return first, best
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
        hits, pairs = self._pairs(
            amat, lp, model.geom_size[ids], corners, gtype[ids], ids
        )
        self.last_pairs += pairs
        if hits is None:
            return first, best
        r, d, g = hits
        plane_best = best.copy()
        np.minimum.at(best, r, d)
        # The planes' geom stays where no primitive is nearer (ties included);
        # elsewhere the lowest id of the equally near primitives wins.
        kept = plane_best == best
        if first.min() == first.max():  # one plane: first is constant
            first = model.ngeom - (model.ngeom - first[0]) * kept.astype(np.int64)
        else:
            first = np.where(kept, first, model.ngeom)
        win = np.flatnonzero((d == best.take(r)) & (d <= cutoff))
        np.minimum.at(first, r.take(win), g.take(win))
        return first, best

    def dot(self, a: np.ndarray) -> np.ndarray:
        """``(N,)`` dot product of every ray direction with ``a`` (sensor frame)."""
        u = a[0] * self.cos_az + a[1] * self.sin_az  # (P,)
        out = np.multiply.outer(self.cos_el, u)
        out += (a[2] * self.sin_el)[:, None]
        return out.reshape(-1)

    def _plane(self, model, g, pos, mat, pnt, rot):
        """``(N,)`` distance of every ray to plane ``g`` [m]; > cutoff where none."""
        vz = self.dot(np.einsum("i,ij->j", mat[:, 2], rot))  # normal . ray
        lp = np.einsum("ji,j->i", mat, pnt - pos)
        size = model.geom_size[g]
        # Every hit within the cutoff lies within the rectangle: skip its test.
        inside = all(
            size[i] <= 0.0 or abs(lp[i]) + self._cutoff <= size[i] for i in (0, 1)
        )
        if inside and lp[2] > 0.0:
            # Above the plane: a ray hits iff it points down (vz <= -MINVAL), at
            # -lp_z / vz; the others get lp_z / MINVAL, beyond any cutoff.
            return -lp[2] / np.minimum(vz, -primitives.MINVAL)
        if inside:
            vx = vy = vz
        else:
            vx = self.dot(np.einsum("i,ij->j", mat[:, 0], rot))
            vy = self.dot(np.einsum("i,ij->j", mat[:, 1], rot))
        d, ok = primitives.plane(tuple(lp), (vx, vy, vz), tuple(size), not inside)
        return np.where(ok & (d <= self._cutoff), d, np.inf)
