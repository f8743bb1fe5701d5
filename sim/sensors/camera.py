"""A fixed camera on the ego: RGB + depth in one pass, segmentation in a second.

One ``mujoco.Renderer`` per distinct camera, built once (building one takes about
0.3 s); shadows off (they re-render the scene from the light, about 5x slower) and
reflections off; geom groups ``RENDER_GEOMGROUP``; ``mjr_render`` then
``mjr_readPixels(rgb, depth)`` with the reverse-Z depth linearised exactly; an IDCOLOR
pass decoded to segment ids, mapped to classes through a lookup table built each frame
from ``scene.geoms`` (read as a numpy view of the ``mjvGeom`` array, no Python loop);
static geoms beyond ``cull_distance`` or behind the camera hidden (alpha 0) for the
render and restored afterwards.
"""

from __future__ import annotations

import ctypes

import mujoco
import numpy as np

from sim.sensors.depth import SKY_DEPTH, clip_planes, linearize_depth
from worlds.semantics import GROUP_STATIC_VISUAL, RENDER_GEOMGROUP, SemanticClass

# Byte offsets in mjvGeom (mujoco/mjvisualize.h, MuJoCo 4.0): 10 ints, then floats.
_OFF_OBJTYPE, _OFF_OBJID, _OFF_SEGID, _OFF_POS = 8, 12, 36, 52
_GEOM = int(mujoco.mjtObj.mjOBJ_GEOM)
RENDER_FAR = 1.0e5  # [m] far plane the cameras render with (see Camera.__init__)


class _SceneGeomView:
    """Numpy views of ``objtype``, ``objid`` and ``segid`` of every scene geom.

    ``MjvScene.geoms`` is a tuple of wrappers, one attribute read at a time (about
    2.5 ms per 3,000 geoms in Python). The geoms are one C array, so we address it
    directly: ``geoms[0].pos`` is a view into the first struct, and the distance
    between ``geoms[0].pos`` and ``geoms[1].pos`` is ``sizeof(mjvGeom)``. ``check``
    compares the view with the wrappers; on any mismatch the suite falls back to
    the loop.
    """

    def __init__(self, scene: mujoco.MjvScene) -> None:
        g = scene.geoms
        a0 = g[0].pos.__array_interface__["data"][0]
        stride = g[1].pos.__array_interface__["data"][0] - a0
        base = a0 - _OFF_POS
        buf = (ctypes.c_char * (stride * scene.maxgeom)).from_address(base)
        ints = np.ndarray((scene.maxgeom, stride // 4), dtype=np.int32, buffer=buf)
        self.objtype = ints[:, _OFF_OBJTYPE // 4]
        self.objid = ints[:, _OFF_OBJID // 4]
        self.segid = ints[:, _OFF_SEGID // 4]
        self._scene = scene  # keeps the memory alive

    def check(self) -> bool:
        n = self._scene.ngeom
        gs = self._scene.geoms[:n]
        return (
            all(self.objtype[i] == g.objtype for i, g in enumerate(gs))
            and all(self.objid[i] == g.objid for i, g in enumerate(gs))
            and all(self.segid[i] == g.segid for i, g in enumerate(gs))
        )


class Camera:
    """One MuJoCo camera with its renderer.

    Args:
        model, data: compiled model and data.
        camera_id: MuJoCo camera id.
        width, height: image size [px].
        geom_class: ``(ngeom,)`` int32 class of every geom.
        cull_distance: hide static visual geoms (group 1, world body) farther than
            this [m] from the camera or entirely behind it; 0 disables.
        fog: draw the model's fog (``model.vis.map.fogstart/fogend``, copied into
            the GL context when the renderer is built) in RGB; never in
            segmentation, and depth is unaffected.

    Raises:
        mujoco.FatalError, RuntimeError: no GL context (set ``MUJOCO_GL=egl``).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        camera_id: int,
        width: int,
        height: int,
        geom_class: np.ndarray,
        cull_distance: float = 120.0,
        fog: bool = False,
    ) -> None:
        self.model, self.data = model, data
        self.camera_id = int(camera_id)
        self.width, self.height = int(width), int(height)
        self.renderer = mujoco.Renderer(
            model, height=self.height, width=self.width, max_geom=model.ngeom + 1000
        )
        scene = self.renderer.scene
        scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
        scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        scene.flags[mujoco.mjtRndFlag.mjRND_FOG] = int(bool(fog))
        self.fog = bool(fog)
        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = RENDER_GEOMGROUP
        self.option.sitegroup[:] = 0
        self.mjv_camera = mujoco.MjvCamera()
        self.mjv_camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self.mjv_camera.fixedcamid = self.camera_id
        # MuJoCo draws the skybox as a coarse sphere at 0.7 zfar, whose faces come
        # as near as ~0.44 zfar (131 m for zfar = 300 m): it would hide far objects
        # and give the sky a finite, direction-dependent depth. Rendering with a far
        # plane of RENDER_FAR puts the sky kilometres away, so depth >= SKY_DEPTH is
        # sky, exactly, in the same single pass (reverse-Z keeps full precision).
        self.znear, zfar = clip_planes(model)
        self.zfar = max(zfar, RENDER_FAR)
        self.geom_class = np.asarray(geom_class, dtype=np.int32)
        self.cull_distance = float(cull_distance)
        static = np.flatnonzero(
            (model.geom_group == GROUP_STATIC_VISUAL) & (model.geom_bodyid == 0)
        )
        self._static = static
        self._static_pos = data.geom_xpos[static].copy()  # world-body geoms never move
        self._static_rb = model.geom_rbound[static].copy()
        self._rgb = np.empty((self.height, self.width, 3), dtype=np.uint8)
        self._idc = np.empty((self.height, self.width, 3), dtype=np.uint8)
        self._depth = np.empty((self.height, self.width), dtype=np.float32)
        self._view: _SceneGeomView | None = None
        self._view_checked = False

    # ------------------------------------------------------------------ scene
    def _update_scene(self) -> None:
        """``mjv_updateScene`` with distant / behind static geoms hidden."""
        hide = np.empty(0, dtype=np.int64)
        if self.cull_distance > 0.0 and len(self._static):
            cpos = self.data.cam_xpos[self.camera_id]
            fwd = -self.data.cam_xmat[self.camera_id].reshape(3, 3)[:, 2]
            v = self._static_pos - cpos  # (S, 3)
            dist = np.sqrt((v * v).sum(1))
            far = dist - self._static_rb > self.cull_distance
            behind = np.einsum("ij,j->i", v, fwd) < -self._static_rb  # no BLAS
            hide = self._static[far | behind]
        alpha = self.model.geom_rgba[hide, 3].copy()
        self.model.geom_rgba[hide, 3] = 0.0
        try:
            mujoco.mjv_updateScene(
                self.model, self.data, self.option, None, self.mjv_camera,
                mujoco.mjtCatBit.mjCAT_ALL, self.renderer.scene,
            )  # fmt: skip
            for cam in self.renderer.scene.camera:
                cam.frustum_far = self.zfar
        finally:
            self.model.geom_rgba[hide, 3] = alpha  # rays skip alpha-0 geoms too

    def _class_lut(self) -> np.ndarray:
        """``(ngeom + 1,)`` class of each IDCOLOR code (code = segid + 1; 0 = sky)."""
        scene = self.renderer.scene
        n = scene.ngeom
        if self._view is None and not self._view_checked and n >= 1:
            try:
                view = _SceneGeomView(scene)
                self._view = view if view.check() else None
            except (AttributeError, ValueError, IndexError, TypeError):
                self._view = None
            self._view_checked = True
        if self._view is not None:
            objtype = self._view.objtype[:n]
            objid = self._view.objid[:n]
            segid = self._view.segid[:n]
        else:  # fallback: the Python loop over the wrappers
            gs = scene.geoms[:n]
            objtype = np.array([g.objtype for g in gs], dtype=np.int32)
            objid = np.array([g.objid for g in gs], dtype=np.int32)
            segid = np.array([g.segid for g in gs], dtype=np.int32)
        lut = np.full(n + 2, SemanticClass.UNLABELED, dtype=np.int32)
        lut[0] = SemanticClass.SKY
        ok = (objtype == _GEOM) & (segid >= 0) & (segid <= n)
        lut[segid[ok] + 1] = self.geom_class[objid[ok]]
        return lut

    # ----------------------------------------------------------------- render
    def render(
        self, rgb: bool = True, depth: bool = False, seg: bool = False
    ) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray | None]:
        """Render the requested images at the current state.

        Returns:
            ``(rgb, depth, seg)``, each ``None`` unless requested: ``(H, W, 3)``
            uint8; ``(H, W)`` float32 planar depth [m], sky ``SKY_DEPTH``; ``(H, W)``
            int32 class ids, sky 13. Top row first.
        """
        r = self.renderer
        ctx = r._mjr_context  # raw mjr_*: RGB + depth in one render
        if ctx is None:
            raise RuntimeError("expected an open camera: got a closed one")
        self._update_scene()
        if r._gl_context is not None:
            r._gl_context.make_current()
        out_rgb = out_depth = out_seg = None
        if rgb or depth:
            mujoco.mjr_render(r._rect, r.scene, ctx)
            mujoco.mjr_readPixels(
                self._rgb if rgb else None, self._depth if depth else None, r._rect, ctx
            )
            if rgb:
                out_rgb = self._rgb[::-1].copy()
            if depth:
                d = linearize_depth(self._depth[::-1], self.znear, self.zfar)
                np.minimum(d, SKY_DEPTH, out=d)  # sky and anything past 1 km
                out_depth = d
        if seg:
            flags = r.scene.flags
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
            flags[mujoco.mjtRndFlag.mjRND_FOG] = 0
            try:
                mujoco.mjr_render(r._rect, r.scene, ctx)
                mujoco.mjr_readPixels(self._idc, None, r._rect, ctx)
            finally:
                flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
                flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0
                flags[mujoco.mjtRndFlag.mjRND_FOG] = int(self.fog)
            lut = self._class_lut()
            img = self._idc[::-1]
            code = img[..., 0].astype(np.int32)
            if len(lut) > 256:
                code |= img[..., 1].astype(np.int32) << 8
                code |= img[..., 2].astype(np.int32) << 16
            np.minimum(code, len(lut) - 1, out=code)
            out_seg = lut[code]
        return out_rgb, out_depth, out_seg

    def close(self) -> None:
        """Free the renderer and its GL context."""
        if self.renderer is not None:
            self.renderer.close()
            self.renderer = None
