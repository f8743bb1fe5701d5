"""What a ``Weather`` looks like in MuJoCo terms: a pure function, no GL, no model.

``derive_look`` turns CARLA's parameters into the numbers ``sim.weather.render`` writes
into the MJCF / ``MjModel`` (fog, sun, sky, ambient, wet roads, puddles) and those
the RGB overlay uses (rain streaks, tone). All colours are linear RGB in [0, 1].

The mapping (hand-tuned against CARLA 0.9.10 frames, not measured from them):

* Sun: a directional light from (azimuth, altitude); warm orange below ~20 deg,
  white-yellow at noon; dimmed by cloud cover and rain. MuJoCo's Lambert term
  already darkens the ground under a low sun.
* Sky: a gradient skybox, clear blue (noon) or dusk blue over orange (sunset),
  blended towards overcast grey with cloudiness and darkened with rain.
* Fog: linear fog from ``fog_distance``; its end comes from an extinction
  coefficient summing CARLA fog, rain (precipitation) and a little cloud haze,
  so rainy presets lose far contrast although CARLA's presets have no fog.
* Wet roads: darker asphalt and a glossier material with ``max(deposits, wetness,
  1.5 * precipitation)``; puddles from ``precipitation_deposits`` above 20 %.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sim.weather import Weather

Rgb = tuple[float, float, float]

SKY_CLEAR_NOON = ((0.40, 0.60, 0.88), (0.86, 0.91, 0.97))  # (top, horizon)
SKY_CLEAR_SUNSET = ((0.33, 0.38, 0.62), (1.00, 0.55, 0.20))
SKY_OVERCAST_NOON = ((0.58, 0.60, 0.64), (0.80, 0.81, 0.83))
SKY_OVERCAST_SUNSET = ((0.30, 0.30, 0.34), (0.66, 0.52, 0.44))
SUN_NOON: Rgb = (1.0, 0.97, 0.90)
SUN_LOW: Rgb = (1.0, 0.55, 0.25)
# [m] fog ending farther than this is not drawn. MuJoCo fogs the skybox fully
# whenever fog is on (cameras draw it kilometres away), so weak haze would flatten
# a clear sky into the fog colour: clear and cloudy skies stay fog-free.
FOG_OFF_END = 2000.0
HAZE_CLOUD = 0.0012  # [1/m] extinction of full cloud cover (aerial haze)
HAZE_RAIN = 0.024  # [1/m] extinction of 100 % precipitation
HAZE_FOG = 0.06  # [1/m] extinction of 100 % CARLA fog density
FOG_END_K = 2.6  # linear fog ends at FOG_END_K / extinction (~93 % of exp fog)


def _lerp(a, b, t: float) -> tuple[float, ...]:
    return tuple(float(x + (y - x) * t) for x, y in zip(a, b, strict=True))


def _smooth(e0: float, e1: float, x: float) -> float:
    t = min(1.0, max(0.0, (x - e0) / (e1 - e0)))
    return t * t * (3.0 - 2.0 * t)


def _scale(c, k: float) -> Rgb:
    return tuple(float(min(1.0, max(0.0, x * k))) for x in c)  # type: ignore[return-value]


@dataclass(frozen=True)
class Look:
    """Render parameters of one weather (see the module docstring).

    Attributes:
        sun_dir: ``(3,)`` unit direction the sunlight travels (world frame).
        sun_diffuse, sun_specular: directional light colours.
        ambient, headlight_diffuse, headlight_specular: ``vis.headlight`` colours.
        sky_top, sky_horizon: skybox gradient ``rgb1`` / ``rgb2``.
        fog: whether fog is drawn.
        fog_start, fog_end: linear fog distances [m].
        fog_rgb: fog colour (also the horizon haze colour).
        wet: road wetness [0, 1].
        road_darken: multiplier on asphalt / marking RGB (1 = dry).
        wet_specular, wet_shininess, wet_reflectance: the wet road material.
        puddle_density: puddles per 100 m of lane.
        rain: rain-streak intensity [0, 1] (precipitation / 100).
        wind_tilt: rain tilt from vertical [deg].
        tone_gain, tone_offset: per-channel image tone ``out = gain * in + offset``
            (0-255 units for the offset): overcast / rain contrast loss.
    """

    sun_dir: tuple[float, float, float]
    sun_diffuse: Rgb
    sun_specular: Rgb
    ambient: Rgb
    headlight_diffuse: Rgb
    headlight_specular: Rgb
    sky_top: Rgb
    sky_horizon: Rgb
    fog: bool
    fog_start: float
    fog_end: float
    fog_rgb: Rgb
    wet: float
    road_darken: float
    wet_specular: float
    wet_shininess: float
    wet_reflectance: float
    puddle_density: float
    rain: float
    wind_tilt: float
    tone_gain: Rgb
    tone_offset: Rgb


def sun_direction(
    azimuth_deg: float, altitude_deg: float
) -> tuple[float, float, float]:
    """Unit direction sunlight travels, from the sun's azimuth and altitude [deg].

    Below the horizon the light is clamped to graze at 2 deg (a dim twilight).
    """
    az = math.radians(azimuth_deg)
    alt = math.radians(max(altitude_deg, 2.0))
    to_sun = (math.cos(alt) * math.cos(az), math.cos(alt) * math.sin(az), math.sin(alt))
    return (-to_sun[0], -to_sun[1], -to_sun[2])


def derive_look(w: Weather) -> Look:
    """The render parameters of a weather (deterministic, pure)."""
    c = w.cloudiness / 100.0
    p = w.precipitation / 100.0
    alt = w.sun_altitude_angle
    day = _smooth(-6.0, 40.0, alt)  # 0 at dusk, 1 by 40 deg
    warm = 1.0 - _smooth(5.0, 45.0, alt)  # 1 for a low sun
    overcast = _smooth(0.1, 0.95, c)

    # Sun: colour by altitude, strength by altitude, clouds and rain.
    sun_rgb = _lerp(SUN_NOON, SUN_LOW, warm)
    sun_rgb = _lerp(sun_rgb, (0.8, 0.8, 0.8), 0.6 * overcast)
    direct = 0.62 * (1.0 - 0.8 * overcast) * (1.0 - 0.5 * p) * (0.35 + 0.65 * day)
    if alt < 0.0:
        direct *= max(0.0, 1.0 + alt / 6.0)
    sun_diffuse = _scale(sun_rgb, direct)
    sun_specular = _scale(sun_rgb, 0.25 * direct)

    # Sky light (headlight ambient) and the camera fill light.
    sky_level = (0.31 + 0.08 * day) * (1.0 - 0.12 * overcast) * (1.0 - 0.3 * p)
    amb_tint = _lerp((1.0, 1.0, 1.0), (1.05, 0.9, 0.85), warm * (1.0 - overcast))
    ambient = _scale(amb_tint, sky_level)
    fill = (0.27 + 0.15 * day) * (1.0 - 0.15 * overcast) * (1.0 - 0.35 * p)
    headlight_diffuse = _scale(_lerp((1, 1, 1), (1.0, 0.85, 0.75), 0.6 * warm), fill)
    headlight_specular = _scale((1.0, 1.0, 1.0), 0.1 * fill)

    # Sky gradient.
    clear = [
        _lerp(n, s, warm) for n, s in zip(SKY_CLEAR_NOON, SKY_CLEAR_SUNSET, strict=True)
    ]
    grey = [
        _lerp(n, s, warm)
        for n, s in zip(SKY_OVERCAST_NOON, SKY_OVERCAST_SUNSET, strict=True)
    ]
    top, hor = (_lerp(a, b, overcast) for a, b in zip(clear, grey, strict=True))
    dim = (1.0 - 0.4 * p) * (0.75 + 0.25 * max(day, 0.3))
    top, hor = _scale(top, dim), _scale(hor, dim)

    # Fog: CARLA fog + rain + cloud haze as one extinction coefficient.
    fog_d = w.fog_density / 100.0 / (1.0 + 0.2 * w.fog_falloff)
    beta = HAZE_FOG * fog_d + HAZE_RAIN * p + HAZE_CLOUD * c
    start = w.fog_distance if fog_d > 0.0 else 2.0
    end = start + FOG_END_K / beta if beta > 0.0 else math.inf
    fog = end < FOG_OFF_END
    fog_rgb = _lerp(hor, top, 0.15)
    if fog_d > 0.0:  # real fog is whiter than the sky
        fog_rgb = _lerp(fog_rgb, _scale((0.78, 0.8, 0.82), dim), fog_d)

    # Wet roads and puddles.
    wet = min(
        1.0, max(w.precipitation_deposits, w.wetness, 1.5 * w.precipitation) / 100
    )
    deposits = w.precipitation_deposits / 100.0
    puddles = 0.0 if deposits < 0.2 else 6.0 * (deposits - 0.1) / 0.9

    # Image tone: overcast and rain flatten contrast a little.
    flat = 0.12 * overcast + 0.18 * p
    mean = 110.0 * (0.6 + 0.4 * day)
    gain = 1.0 - flat
    tone_gain = (gain, gain, gain)
    tone_offset = (flat * mean, flat * mean, flat * mean * 1.03)

    return Look(
        sun_dir=sun_direction(w.sun_azimuth_angle, alt),
        sun_diffuse=sun_diffuse,
        sun_specular=sun_specular,
        ambient=ambient,
        headlight_diffuse=headlight_diffuse,
        headlight_specular=headlight_specular,
        sky_top=top,
        sky_horizon=hor,
        fog=fog,
        fog_start=float(start),
        fog_end=float(min(end, 1e9)),
        fog_rgb=fog_rgb,
        wet=float(wet),
        road_darken=float(1.0 - 0.4 * wet),
        wet_specular=float(0.05 + 0.6 * wet),
        wet_shininess=float(0.1 + 0.7 * wet),
        wet_reflectance=float(0.3 * wet),
        puddle_density=float(puddles),
        rain=float(p),
        wind_tilt=float(18.0 * (1.0 - math.exp(-w.wind_intensity / 0.5))),
        tone_gain=tone_gain,
        tone_offset=tone_offset,
    )


def tone_lut(look: Look) -> np.ndarray:
    """``(256, 3)`` uint8 per-channel lookup table of the image tone."""
    x = np.arange(256, dtype=np.float64)[:, None]
    y = x * np.asarray(look.tone_gain)[None, :] + np.asarray(look.tone_offset)[None]
    return np.clip(np.rint(y), 0, 255).astype(np.uint8)
