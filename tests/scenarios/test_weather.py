"""CARLA weather presets on MuJoCo: values, mapping, rain overlay, rendered numbers."""

from __future__ import annotations

import cv2
import mujoco
import numpy as np
import pytest

from scenarios.weather import PRESETS, load
from sim.sensors.rain import RainOverlay
from sim.weather import FIELDS, Weather, WeatherError
from sim.weather.look import derive_look, tone_lut
from sim.weather.render import (
    PUDDLE_PREFIX,
    apply_to_mjcf,
    apply_to_model,
    find_road_geoms,
    puddle_boxes,
)
from sim.world import compile_model, load_town_mjcf
from worlds import catalog
from worlds.semantics import SemanticClass as C

# CARLA 0.9.10 LibCarla WeatherParameters.cpp: cloudiness, precipitation,
# precipitation_deposits, wind_intensity, sun_azimuth_angle, sun_altitude_angle.
CARLA_0910 = {
    "ClearNoon": (15, 0, 0, 0.35, 0, 75),
    "CloudyNoon": (80, 0, 0, 0.35, 0, 75),
    "WetNoon": (20, 0, 50, 0.35, 0, 75),
    "WetCloudyNoon": (80, 0, 50, 0.35, 0, 75),
    "MidRainyNoon": (80, 30, 50, 0.40, 0, 75),
    "HardRainNoon": (90, 60, 100, 1.00, 0, 75),
    "SoftRainNoon": (70, 15, 50, 0.35, 0, 75),
    "ClearSunset": (15, 0, 0, 0.35, 0, 15),
    "CloudySunset": (80, 0, 0, 0.35, 0, 15),
    "WetSunset": (20, 0, 50, 0.35, 0, 15),
    "WetCloudySunset": (90, 0, 50, 0.35, 0, 15),
    "MidRainSunset": (80, 30, 50, 0.40, 0, 15),
    "HardRainSunset": (80, 60, 100, 1.00, 0, 15),
    "SoftRainSunset": (90, 15, 50, 0.35, 0, 15),
}
FOG = PRESETS["ClearNoon"].replace(fog_density=60.0, fog_distance=10.0)
SPAWN = 8  # Tiny: looking west down a street, buildings 80-110 m away


# ----------------------------------------------------------------- parameters
def test_the_14_presets_have_carla_0910_values():
    assert list(PRESETS) == list(CARLA_0910)
    for name, vals in CARLA_0910.items():
        w = PRESETS[name]
        got = (w.cloudiness, w.precipitation, w.precipitation_deposits,
               w.wind_intensity, w.sun_azimuth_angle, w.sun_altitude_angle)  # fmt: skip
        assert got == pytest.approx(vals, abs=1e-12), name
        assert (w.fog_density, w.fog_distance, w.wetness, w.fog_falloff) == (0,) * 4


def test_load_is_case_insensitive_and_lists_names_on_error():
    assert load("hardrainnoon") is PRESETS["HardRainNoon"]
    assert load("CLEARSUNSET") is PRESETS["ClearSunset"]
    with pytest.raises(ValueError) as e:
        load("Snowy")
    assert "ClearNoon" in str(e.value) and "SoftRainSunset" in str(e.value)


def test_dict_round_trip_and_xml_strings():
    for w in PRESETS.values():
        d = w.to_dict()
        assert list(d) == list(FIELDS)
        assert Weather.from_dict(d) == w
        assert Weather.from_dict({k: str(v) for k, v in d.items()}) == w
    w = Weather.from_dict({"id": "x", "cloudiness": "30", "fog_density": "5.5"})
    assert (w.cloudiness, w.fog_density, w.precipitation) == (30.0, 5.5, 0.0)
    with pytest.raises(WeatherError, match="cloudyness"):
        Weather.from_dict({"cloudyness": 3})
    with pytest.raises(WeatherError, match=r"\[0, 100\]"):
        Weather(cloudiness=101.0)
    with pytest.raises(WeatherError, match="finite"):
        Weather(precipitation=float("nan"))


# -------------------------------------------------------------------- mapping
def test_look_sun_fog_and_wetness_follow_the_parameters():
    noon, sunset = derive_look(load("ClearNoon")), derive_look(load("ClearSunset"))
    assert -noon.sun_dir[2] == pytest.approx(np.sin(np.radians(75)), abs=1e-9)
    assert -sunset.sun_dir[2] == pytest.approx(np.sin(np.radians(15)), abs=1e-9)
    # warm low sun: red/blue ratio higher at sunset
    assert sunset.sun_diffuse[0] / sunset.sun_diffuse[2] > 2.0
    assert noon.sun_diffuse[0] / noon.sun_diffuse[2] < 1.2
    # no fog in clear / cloudy presets; rain fog ends nearer with more rain
    for n in ("ClearNoon", "CloudyNoon", "WetNoon", "ClearSunset"):
        assert not derive_look(load(n)).fog, n
    ends = [derive_look(load(n)).fog_end for n in
            ("SoftRainNoon", "MidRainyNoon", "HardRainNoon")]  # fmt: skip
    assert ends[0] > ends[1] > ends[2] and 100.0 < ends[2] < 250.0
    assert derive_look(FOG).fog_end == pytest.approx(10.0 + 2.6 / (0.036 + 0.00018))
    assert derive_look(load("ClearNoon")).wet == 0.0
    assert derive_look(load("WetNoon")).wet == 0.5
    assert derive_look(load("HardRainNoon")).wet == 1.0
    assert derive_look(load("HardRainNoon")).rain == 0.6


def test_tone_is_identity_for_clear_noon_and_flattens_rain():
    assert np.array_equal(
        tone_lut(derive_look(load("ClearNoon")))[:, 0], np.arange(256)
    )
    lut = tone_lut(derive_look(load("HardRainNoon")))
    assert lut[0, 0] > 15 and lut[255, 0] < 235  # lifted blacks, dimmer whites


# ---------------------------------------------------------------------- rain
def _grey(h=300, w=400, v=90):
    return np.full((h, w, 3), v, dtype=np.uint8)


def test_rain_overlay_is_seeded_and_scales_with_intensity():
    img = _grey()
    a = RainOverlay(0.6, np.random.default_rng(3), tilt_deg=10)(img)
    b = RainOverlay(0.6, np.random.default_rng(3), tilt_deg=10)(img)
    c = RainOverlay(0.6, np.random.default_rng(4), tilt_deg=10)(img)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert np.array_equal(img, _grey())  # input untouched
    lit = [
        int((RainOverlay(p, np.random.default_rng(0))(img) > 90).any(-1).sum())
        for p in (0.15, 0.3, 0.6)
    ]
    assert 0 < lit[0] < lit[1] < lit[2]
    assert lit[2] > 3000  # hard rain: thousands of streak pixels at 400x300
    assert RainOverlay(0.6, np.random.default_rng(0)).streak_count(300, 400) == 720


def test_no_rain_at_zero_precipitation():
    img = _grey()
    r = RainOverlay(0.0, np.random.default_rng(0))
    assert not r.active and r(img) is img
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        RainOverlay(60.0, np.random.default_rng(0))


def test_rain_streaks_tilt_with_wind():
    for tilt in (0.0, 15.0):
        img = _grey(900, 1200, 0)  # streaks scale with height: ~16 px long
        out = RainOverlay(0.02, np.random.default_rng(1), tilt_deg=tilt)(img)
        # median x(y) slope of the streaks is their angle from vertical
        n, lab, stats, _ = cv2.connectedComponentsWithStats(
            (out[..., 0] > 0).astype(np.uint8)
        )
        slopes = []
        for k in range(1, n):
            x, y, w, h, _ = stats[k]
            if h >= 8:
                ys, xs = np.nonzero(lab[y : y + h, x : x + w] == k)
                slopes.append(np.polyfit(ys.astype(float), xs.astype(float), 1)[0])
        assert len(slopes) >= 20
        assert np.degrees(np.arctan(np.median(slopes))) == pytest.approx(tilt, abs=3.0)


# ------------------------------------------------------------------- puddles
def test_puddles_lie_on_straight_lanes_only_with_deposits():
    rm = catalog.load_roadmap("Tiny")
    assert len(puddle_boxes(rm, derive_look(load("ClearNoon")))) == 0
    wet = puddle_boxes(rm, derive_look(load("WetNoon")), seed=1)
    hard = puddle_boxes(rm, derive_look(load("HardRainNoon")), seed=1)
    assert 5 <= len(wet) < len(hard)
    assert np.array_equal(hard, puddle_boxes(rm, derive_look(load("HardRainNoon")), 1))
    for x, y, _, _, _ in hard:
        lane = rm.lanes[rm.locate((x, y))[0]]
        assert lane.junction_id < 0
        s, r = lane.local_coordinates(np.array([[x, y]]))
        assert abs(r[0]) <= 0.1 * lane.width


def test_apply_to_model_switches_and_restores_road_colours():
    root = load_town_mjcf(catalog.ensure_built("Tiny"))
    apply_to_mjcf(load("HardRainNoon"), root, catalog.load_roadmap("Tiny"))
    model = compile_model(root)
    roads = find_road_geoms(model)
    cls = model.geom_user[roads, 0]
    assert len(roads) > 0 and set(cls) <= {C.ROAD, C.ROAD_LINE}
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) or "" for i in
             range(model.ngeom)]  # fmt: skip
    puddles = [i for i, n in enumerate(names) if n.startswith(PUDDLE_PREFIX)]
    assert len(puddles) > 5 and set(model.geom_user[puddles, 0]) == {C.ROAD}
    assert (model.geom_rgba[puddles, 3] < 1).all()  # transparent: no depth write
    dry = model.geom_rgba.copy()
    s1 = apply_to_model(load("HardRainNoon"), model)
    assert s1.fog and s1.rain_intensity == 0.6 and s1.tone is not None
    road = roads[cls == C.ROAD]
    assert model.geom_rgba[road, :3] == pytest.approx(dry[road, :3] * 0.6, abs=1e-6)
    s2 = apply_to_model(load("ClearNoon"), model, previous=s1)
    assert np.array_equal(model.geom_rgba[roads], dry[roads])
    assert not s2.fog and s2.rgb_filter() is None
    assert (model.geom_rgba[puddles, 3] == 0).all()  # hidden in dry weather
    apply_to_model(load("WetNoon"), model, previous=s2)
    assert np.allclose(model.geom_rgba[puddles, 3], 0.55)
    assert model.vis.map.fogend * model.stat.extent > 1e5


# ------------------------------------------------------------------ rendered
@pytest.fixture(scope="module")
def frames():
    """RGB / depth / seg of every preset (and a fog weather) from one viewpoint."""
    from scenarios.weather.sheet import build_view, image_stats

    out = {}
    for name, w in [*PRESETS.items(), ("Fog", FOG)]:
        try:
            view = build_view("Tiny", SPAWN, w)
        except (mujoco.FatalError, RuntimeError, AttributeError, ImportError) as e:
            pytest.skip(f"no GL context: {e}")
        try:
            r = view.read(seed=0)
            again = view.read(seed=0)["rgb"]
            other = view.read(seed=7)["rgb"]
        finally:
            view.close()
        out[name] = dict(r, again=again, other=other, stats=image_stats(
            r["rgb"], r["depth"], r["seg"]), fog=view.state.fog)  # fmt: skip
    return out


def _mad(a, b):
    return float(np.abs(a.astype(np.int64) - b.astype(np.int64)).mean())


@pytest.mark.render
def test_every_preset_changes_the_image(frames):
    base = frames["ClearNoon"]["stats"]
    assert frames["ClearNoon"]["stats"]["far_px"] > 200  # far buildings in view
    for name in PRESETS:
        if name == "ClearNoon":
            continue
        st = frames[name]["stats"]
        d = _mad(frames[name]["rgb"], frames["ClearNoon"]["rgb"])
        assert d > 4.0, name
        assert (abs(st["brightness"] - base["brightness"]) > 3.0
                or abs(st["contrast"] - base["contrast"]) > 3.0), name  # fmt: skip


@pytest.mark.render
def test_presets_differ_pairwise(frames):
    names = list(PRESETS)
    d = [_mad(frames[a]["rgb"], frames[b]["rgb"])
         for i, a in enumerate(names) for b in names[i + 1:]]  # fmt: skip
    assert min(d) > 1.0  # closest pair: CloudyNoon / WetCloudyNoon (wet road)


@pytest.mark.render
def test_sunsets_are_darker_than_noons(frames):
    pairs = [("ClearNoon", "ClearSunset"), ("CloudyNoon", "CloudySunset"),
             ("WetNoon", "WetSunset"), ("WetCloudyNoon", "WetCloudySunset"),
             ("MidRainyNoon", "MidRainSunset"), ("HardRainNoon", "HardRainSunset"),
             ("SoftRainNoon", "SoftRainSunset")]  # fmt: skip
    for noon, sunset in pairs:
        b_noon = frames[noon]["stats"]["brightness"]
        b_sun = frames[sunset]["stats"]["brightness"]
        assert b_sun < b_noon - 15.0, (noon, b_noon, sunset, b_sun)


@pytest.mark.render
def test_far_buildings_fade_in_rain_and_fog(frames):
    vis = {n: frames[n]["stats"]["far_vis"] for n in frames}
    assert vis["ClearNoon"] > 0.3
    assert vis["HardRainNoon"] < 0.6 * vis["ClearNoon"]
    assert vis["HardRainSunset"] < 0.7 * vis["CloudySunset"]
    assert vis["HardRainNoon"] < vis["MidRainyNoon"] < vis["SoftRainNoon"]
    assert vis["Fog"] < 0.05  # 60 % fog ends at 82 m: far buildings vanish
    assert frames["HardRainNoon"]["stats"]["contrast"] < (
        0.75 * frames["ClearNoon"]["stats"]["contrast"]
    )


@pytest.mark.render
def test_wet_roads_are_darker(frames):
    def road_luma(name):
        f = frames[name]
        return float(f["rgb"][f["seg"] == C.ROAD].mean())

    assert road_luma("WetNoon") < 0.85 * road_luma("ClearNoon")
    assert road_luma("WetCloudyNoon") < 0.9 * road_luma("CloudyNoon")


@pytest.mark.render
def test_rain_is_seeded_and_absent_without_precipitation(frames):
    for name, f in frames.items():
        assert np.array_equal(f["rgb"], f["again"]), name
        rainy = PRESETS[name].precipitation > 0 if name in PRESETS else False
        assert (_mad(f["rgb"], f["other"]) > 0.1) == rainy, name


@pytest.mark.render
def test_depth_and_segmentation_do_not_change_with_weather(frames):
    ref = frames["ClearNoon"]
    assert frames["HardRainNoon"]["fog"] and frames["Fog"]["fog"]
    for name, f in frames.items():
        assert np.array_equal(f["seg"], ref["seg"]), name
        assert np.array_equal(f["depth"], ref["depth"]), name
