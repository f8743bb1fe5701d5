"""Weather onto MuJoCo: the MJCF before compiling, the ``MjModel`` before renderers.

Two entry points (both idempotent for the same weather):

* ``apply_to_mjcf(weather, root, road_map=None)``: before ``compile_model``. Writes
  fog, haze, headlight, sun light and skybox colours into the PyMJCF root, adds the
  wet-road and puddle materials and, when ``road_map`` is given and the weather has
  deposits, flat puddle patches on the lanes (transparent geoms of class ROAD in
  group 1: transparent geoms write no depth and puddles sit only where road is
  drawn, so depth and segmentation stay exact).
* ``apply_to_model(weather, model, data=None, previous=None)``: after compiling and
  before building renderers (``mujoco.Renderer`` copies fog and textures into its
  GL context when built). Sets ``model.vis`` fog / haze / headlight, the sun light,
  the skybox texels, the wet look of road geoms (material and darker rgba), and
  shows or hides (alpha 0) the puddles. Returns the ``WeatherState`` the cameras
  need.

Road geoms are the geoms of class ROAD (7) or ROAD_LINE (6) in
``model.geom_user[:, 0]`` (merged static meshes in group 1; puddles excluded).
Cameras must set ``scene.flags[mjRND_FOG] = 1`` to draw fog (``SensorSuite(...,
fog=state.fog)``); MuJoCo draws no fog in segmentation mode, and depth is read from
the depth buffer, so neither changes with the weather.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from dm_control import mjcf

from sim.sensors.rain import RainOverlay
from sim.weather import Weather, WeatherError
from sim.weather.look import Look, derive_look, tone_lut
from worlds.dressing.surfaces import ROAD_Z
from worlds.semantics import GROUP_STATIC_VISUAL, SemanticClass

WET_MATERIAL = "wx_wet_road"
PUDDLE_MATERIAL = "wx_puddle"
PUDDLE_PREFIX = "wx_puddle_"
PUDDLE_RGBA = (0.10, 0.11, 0.13, 0.55)
PUDDLE_LIFT = 0.008  # [m] puddle centre above the road surface
ROAD_CLASSES = (int(SemanticClass.ROAD), int(SemanticClass.ROAD_LINE))
# Share of ``Look.road_darken`` each wet class gets.
_DARKEN = {
    int(SemanticClass.ROAD): 1.0,
    int(SemanticClass.ROAD_LINE): 0.6,
    int(SemanticClass.SIDEWALK): 0.35,
}


@dataclass(frozen=True)
class WeatherState:
    """What cameras need after ``apply_to_model``.

    Attributes:
        fog: draw fog (set ``scene.flags[mjRND_FOG]`` on every RGB renderer).
        fog_start, fog_end: linear fog distances [m].
        rain_intensity: rain-streak intensity [0, 1].
        wind_tilt: rain-streak tilt [deg].
        tone: ``(256, 3)`` uint8 per-channel tone table, or None for identity.
        wet: road wetness [0, 1].
        geoms: ids of the geoms whose rgba / material were changed.
        dry_rgba: ``(len(geoms), 4)`` their rgba before (to restore).
        dry_matid: ``(len(geoms),)`` their material ids before.
    """

    fog: bool
    fog_start: float
    fog_end: float
    rain_intensity: float
    wind_tilt: float
    tone: np.ndarray | None
    wet: float
    geoms: np.ndarray
    dry_rgba: np.ndarray
    dry_matid: np.ndarray

    def rgb_filter(self, seed: int = 0) -> RainOverlay | None:
        """The RGB overlay (streaks + tone), or None when it would do nothing."""
        if self.rain_intensity <= 0.0 and self.tone is None:
            return None
        return RainOverlay(
            self.rain_intensity, np.random.default_rng(seed), self.wind_tilt, self.tone
        )


# ---------------------------------------------------------------------- MJCF
def _find(root: mjcf.RootElement, kind: str, pred):
    return [e for e in root.find_all(kind) if pred(e)]


def _sun(root: mjcf.RootElement):
    named = root.find("light", "sun")
    if named is not None:
        return named
    lights = _find(root, "light", lambda e: bool(e.directional))
    return lights[0] if lights else None


def apply_to_mjcf(
    weather: Weather, root: mjcf.RootElement, road_map=None, seed: int = 0
) -> int:
    """Write a weather into a town's PyMJCF root (before compiling).

    Args:
        weather: the weather.
        root: the town root (``sim.world.load_town_mjcf``), cars may be attached.
        road_map: the town's ``RoadMap``; puddles are placed on its lanes (none
            without it).
        seed: puddle placement seed.

    Returns:
        The number of puddles added.

    Raises:
        WeatherError: ``weather`` is not a ``Weather``.
    """
    if not isinstance(weather, Weather):
        raise WeatherError(
            f"expected a sim.weather.Weather: got {weather!r}; to fix, pass "
            "scenarios.weather.load(NAME) for a CARLA preset"
        )
    look = derive_look(weather)
    ext = float(root.statistic.extent or 1.0)
    vis = root.visual
    vis.map.fogstart = look.fog_start / ext
    vis.map.fogend = look.fog_end / ext if look.fog else 1e6
    vis.rgba.fog = [*look.fog_rgb, 1.0]
    vis.rgba.haze = [*look.fog_rgb, 1.0]
    vis.headlight.ambient = list(look.ambient)
    vis.headlight.diffuse = list(look.headlight_diffuse)
    vis.headlight.specular = list(look.headlight_specular)
    sun = _sun(root)
    if sun is not None:
        sun.dir = list(look.sun_dir)
        sun.diffuse = list(look.sun_diffuse)
        sun.specular = list(look.sun_specular)
    for tex in _find(root, "texture", lambda e: e.type == "skybox"):
        if tex.builtin == "gradient":
            tex.rgb1 = list(look.sky_top)
            tex.rgb2 = list(look.sky_horizon)
    for name, spec, shin, refl in (
        (WET_MATERIAL, look.wet_specular, look.wet_shininess, look.wet_reflectance),
        (PUDDLE_MATERIAL, 0.9, 0.95, 0.5),
    ):
        mat = root.asset.find("material", name)
        if mat is None:
            mat = root.asset.add("material", name=name)
        mat.specular, mat.shininess, mat.reflectance = spec, shin, refl
    for g in _find(root, "geom", lambda e: (e.name or "").startswith(PUDDLE_PREFIX)):
        g.remove()
    if road_map is None or look.puddle_density <= 0.0:
        return 0
    return _add_puddles(root, road_map, look, seed)


def puddle_boxes(road_map, look: Look, seed: int = 0) -> np.ndarray:
    """Puddle boxes on the lanes: ``(P, 5)`` x, y, z [m], yaw [rad], length [m].

    Puddles are on non-junction lanes only, at least 10 m from lane ends and 8 m
    from crosswalks, near the lane centre, on flat stretches; their width is
    ``0.45 * length`` (capped to half the lane width). Deterministic for a seed.
    """
    rng = np.random.default_rng(seed)
    cw = [np.asarray(c.polygon, dtype=np.float64)[:, :2] for c in road_map.crosswalks]
    cw_c = np.array([p.mean(0) for p in cw]) if cw else np.empty((0, 2))
    cw_r = np.array([np.linalg.norm(p - p.mean(0), axis=1).max() for p in cw])
    out = []
    for lane in road_map.lanes:
        if lane.junction_id >= 0 or lane.length < 25.0:
            continue
        n = rng.poisson(look.puddle_density * (lane.length - 20.0) / 100.0)
        for s in rng.uniform(10.0, lane.length - 10.0, n):
            ln = rng.uniform(1.2, 3.2)
            p = lane.position_at(s)
            z0, z1 = lane.position_at(s - 2.0)[2], lane.position_at(s + 2.0)[2]
            if abs(z1 - z0) > 0.02:  # not on ramps
                continue
            if len(cw_c) and (np.linalg.norm(cw_c - p[:2], axis=1) < cw_r + 8.0).any():
                continue
            h = lane.heading_at(s)
            off = rng.uniform(-0.08, 0.08) * lane.width
            x, y = p[0] - off * np.sin(h), p[1] + off * np.cos(h)
            out.append((x, y, p[2], h, ln))
    return np.array(out, dtype=np.float64).reshape(-1, 5)


def _add_puddles(root: mjcf.RootElement, road_map, look: Look, seed: int) -> int:
    boxes = puddle_boxes(road_map, look, seed)
    widths = {lane.id: lane.width for lane in road_map.lanes}
    half_w = 0.25 * min(widths.values()) if widths else 0.8
    for i, (x, y, z, yaw, ln) in enumerate(boxes):
        root.worldbody.add(
            "geom",
            name=f"{PUDDLE_PREFIX}{i}",
            type="box",
            pos=[float(x), float(y), float(z) + ROAD_Z + PUDDLE_LIFT],
            quat=[float(np.cos(yaw / 2)), 0.0, 0.0, float(np.sin(yaw / 2))],
            size=[float(ln / 2), float(min(0.45 * ln / 2, half_w)), 0.002],
            rgba=list(PUDDLE_RGBA),
            material=PUDDLE_MATERIAL,
            group=GROUP_STATIC_VISUAL,
            contype=0,
            conaffinity=0,
            user=[int(SemanticClass.ROAD)],
        )
    return len(boxes)


# --------------------------------------------------------------------- model
def find_road_geoms(model: mujoco.MjModel, classes=ROAD_CLASSES) -> np.ndarray:
    """Ids of the geoms of the given classes (``geom_user[:, 0]``), puddles excluded."""
    if model.nuser_geom < 1:
        return np.empty(0, dtype=np.int64)
    ids = np.flatnonzero(np.isin(model.geom_user[:, 0].astype(np.int64), classes))
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, int(i)) or ""
             for i in ids]  # fmt: skip
    return ids[[not n.startswith(PUDDLE_PREFIX) for n in names]].astype(np.int64)


def puddle_geoms(model: mujoco.MjModel) -> np.ndarray:
    """Ids of the puddle geoms ``apply_to_mjcf`` added."""
    names = (mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) or ""
             for i in range(model.ngeom))  # fmt: skip
    return np.array(
        [i for i, n in enumerate(names) if n.startswith(PUDDLE_PREFIX)], dtype=np.int64
    )


def _sky_texture(model: mujoco.MjModel, top, horizon) -> None:
    """Recolour a gradient skybox texture in place, keeping its blend weights."""
    for t in range(model.ntex):
        if model.tex_type[t] != mujoco.mjtTexture.mjTEXTURE_SKYBOX:
            continue
        n = int(model.tex_width[t] * model.tex_height[t] * model.tex_nchannel[t])
        nch = int(model.tex_nchannel[t])
        if nch < 3:
            continue
        a = int(model.tex_adr[t])
        data = model.tex_data[a : a + n].reshape(-1, nch)
        px = data[:, :3].astype(np.float64) / 255.0
        lo, hi = px.min(0), px.max(0)
        k = int(np.argmax(hi - lo))
        if hi[k] - lo[k] < 0.05:  # a flat sky: nothing to recover weights from
            continue
        # Texel = u * c_lo + (1 - u) * c_hi along the channel with most range.
        u = ((hi[k] - px[:, k]) / (hi[k] - lo[k]))[:, None]
        c_lo, c_hi = px[np.argmin(px[:, k])], px[np.argmax(px[:, k])]
        # Which end is the zenith: the centre texel of face 2 (up) of the cube.
        side = int(model.tex_width[t])
        zen_is_lo = True
        if int(model.tex_height[t]) == 6 * side:
            top_face = px[(2 * side + side // 2) * side + side // 2]
            zen_is_lo = np.abs(top_face - c_lo).sum() <= np.abs(top_face - c_hi).sum()
        new_lo, new_hi = (top, horizon) if zen_is_lo else (horizon, top)
        rgb = u * np.asarray(new_lo) + (1.0 - u) * np.asarray(new_hi)
        data[:, :3] = np.clip(np.rint(rgb * 255.0), 0, 255).astype(np.uint8)


def apply_to_model(
    weather: Weather,
    model: mujoco.MjModel,
    data: mujoco.MjData | None = None,
    previous: WeatherState | None = None,
) -> WeatherState:
    """Write a weather into a compiled model; call before building renderers.

    Args:
        weather: the weather.
        model: the compiled model (fog, lights, skybox texels, road geoms change).
        data: if given, ``mj_kinematics`` runs so the new sun direction is live.
        previous: the state of an earlier ``apply_to_model`` on this model; its dry
            road colours are restored first (to switch weathers).

    Returns:
        The ``WeatherState`` for the cameras.
    """
    look = derive_look(weather)
    ext = float(model.stat.extent) or 1.0
    vm = model.vis
    vm.map.fogstart = look.fog_start / ext
    vm.map.fogend = (look.fog_end if look.fog else 1e6 * ext) / ext
    vm.rgba.fog[:] = [*look.fog_rgb, 1.0]
    vm.rgba.haze[:] = [*look.fog_rgb, 1.0]
    vm.headlight.ambient[:] = look.ambient
    vm.headlight.diffuse[:] = look.headlight_diffuse
    vm.headlight.specular[:] = look.headlight_specular
    sun = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_LIGHT, "sun")
    if sun < 0:
        directional = np.flatnonzero(
            model.light_type == mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
        )
        sun = int(directional[0]) if len(directional) else -1
    if sun >= 0:
        model.light_dir[sun] = look.sun_dir
        model.light_diffuse[sun] = look.sun_diffuse
        model.light_specular[sun] = look.sun_specular
    _sky_texture(model, look.sky_top, look.sky_horizon)

    if previous is not None and len(previous.geoms):
        model.geom_rgba[previous.geoms] = previous.dry_rgba
        model.geom_matid[previous.geoms] = previous.dry_matid
    cls_all = tuple(_DARKEN)
    geoms = find_road_geoms(model, cls_all)
    dry_rgba = model.geom_rgba[geoms].copy()
    dry_matid = model.geom_matid[geoms].copy()
    if look.wet > 0.0 and len(geoms):
        cls = model.geom_user[geoms, 0].astype(np.int64)
        share = np.array([_DARKEN[int(c)] for c in cls])
        k = 1.0 - share * (1.0 - look.road_darken)
        model.geom_rgba[geoms, :3] = dry_rgba[:, :3] * k[:, None]
        wet_mat = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_MATERIAL, WET_MATERIAL)
        if wet_mat >= 0:
            road = np.isin(cls, ROAD_CLASSES)
            model.geom_matid[geoms[road]] = wet_mat
            model.mat_specular[wet_mat] = look.wet_specular
            model.mat_shininess[wet_mat] = look.wet_shininess
            model.mat_reflectance[wet_mat] = look.wet_reflectance
    puddles = puddle_geoms(model)
    model.geom_rgba[puddles, 3] = PUDDLE_RGBA[3] if look.puddle_density > 0 else 0.0
    if data is not None:
        mujoco.mj_kinematics(model, data)
    tone = tone_lut(look)
    identity = np.arange(256, dtype=np.uint8)[:, None].repeat(3, 1)
    return WeatherState(
        fog=look.fog,
        fog_start=look.fog_start,
        fog_end=look.fog_end,
        rain_intensity=look.rain,
        wind_tilt=look.wind_tilt,
        tone=None if np.array_equal(tone, identity) else tone,
        wet=look.wet,
        geoms=geoms,
        dry_rgba=dry_rgba,
        dry_matid=dry_matid,
    )
