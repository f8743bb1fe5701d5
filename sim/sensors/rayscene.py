"""A LiDAR-only copy of a model: the same bodies and joints, only ray-visible geoms.

``mj_multiRay`` loops over every geom of the model for every ray, even geoms its
group filter rejects: 60k rays cost ~74 ms in Town05 with only the ground plane
enabled, because Town05 has ~1,400 geoms, half of them merged visual meshes that
rays never see. ``RayScene`` compiles a second model without the render-only geoms
(groups 1 and 2) and without mesh assets, keeps body, joint and mocap layouts
identical, and copies the pose state over before each sweep, so rays cost half.
"""

from __future__ import annotations

import mujoco
import numpy as np
from lxml import etree

from worlds.semantics import GROUP_STATIC_VISUAL, GROUP_VEHICLE_VISUAL

_RENDER_ONLY = {str(GROUP_STATIC_VISUAL), str(GROUP_VEHICLE_VISUAL)}


def _default_groups(root: etree._Element) -> dict[str, str]:
    """Default class name -> geom group, following class inheritance."""
    out: dict[str, str] = {}

    def walk(node: etree._Element, inherited: str) -> None:
        for child in node:
            if child.tag != "default":
                continue
            group = inherited
            g = child.find("geom")
            if g is not None and g.get("group") is not None:
                group = g.get("group")
            out[child.get("class", "main")] = group
            walk(child, group)

    for d in root.findall("default"):
        g = d.find("geom")
        top = g.get("group") if g is not None and g.get("group") else "0"
        out["main"] = top
        walk(d, top)
    return out


def strip_render_only(xml: str) -> str:
    """The MJCF text without geoms of groups 1 and 2 and without mesh assets.

    Geoms in the kept groups must not reference meshes (collision geometry in
    mjtown is primitive; the checks in ``RayScene`` enforce it).
    """
    root = etree.fromstring(xml.encode("utf-8"))
    groups = _default_groups(root)

    def effective_class(geom: etree._Element) -> str:
        if geom.get("class"):
            return geom.get("class")
        node = geom.getparent()
        while node is not None:
            if node.get("childclass"):
                return node.get("childclass")
            node = node.getparent()
        return "main"

    for geom in list(root.iter("geom")):
        if _in_default(geom):
            continue
        group = geom.get("group") or groups.get(effective_class(geom), "0")
        if group in _RENDER_ONLY:
            geom.getparent().remove(geom)
    for asset in root.findall("asset"):
        for mesh in asset.findall("mesh"):
            asset.remove(mesh)
    return etree.tostring(root, encoding="unicode")


def _in_default(el: etree._Element) -> bool:
    node = el.getparent()
    while node is not None:
        if node.tag == "default":
            return True
        node = node.getparent()
    return False


class RayScene:
    """A ray-casting copy of a model, kept in pose sync with the main data.

    Args:
        model: the full model.
        xml: its MJCF text (``root.to_xml_string()``).
        assets: its assets (``root.get_assets()``); meshes are dropped.

    Raises:
        ValueError: the stripped model does not line up with the full one.
    """

    def __init__(self, model: mujoco.MjModel, xml: str, assets: dict) -> None:
        self.full = model
        stripped = strip_render_only(xml)
        self.model = mujoco.MjModel.from_xml_string(stripped, assets)
        self.model.opt.timestep = model.opt.timestep
        for attr in ("nbody", "nq", "nmocap", "njnt"):
            if getattr(self.model, attr) != getattr(model, attr):
                raise ValueError(
                    f"ray scene: expected {attr} = {getattr(model, attr)} as the full "
                    f"model: got {getattr(self.model, attr)}"
                )
        self.data = mujoco.MjData(self.model)
        self._synced_at: float | None = None
        self._src = None

    def sync(self, data: mujoco.MjData) -> None:
        """Copy poses from the main data (once per simulated instant)."""
        if self._src is data and self._synced_at == data.time:
            return
        self.data.qpos[:] = data.qpos
        self.data.mocap_pos[:] = data.mocap_pos
        self.data.mocap_quat[:] = data.mocap_quat
        mujoco.mj_kinematics(self.model, self.data)
        self._synced_at = data.time
        self._src = data

    @property
    def geom_class(self) -> np.ndarray:
        """``(ngeom,)`` int32 semantic class of the ray scene's geoms."""
        if self.model.nuser_geom < 1:
            return np.zeros(self.model.ngeom, dtype=np.int32)
        return self.model.geom_user[:, 0].astype(np.int32)
