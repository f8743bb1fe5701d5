"""CARLA 0.9.10's 14 weather presets (``carla.WeatherParameters.ClearNoon`` ...).

Each preset is a ``sim.weather.Weather`` (CARLA's ten parameters), which the
simulator renders (``sim.weather.render``). Values are LibCarla's
``WeatherParameters.cpp`` of CARLA 0.9.10 (fog, wetness and fog fall-off are 0 in
every preset there; rain and cloud haze are derived from precipitation and
cloudiness instead, see ``sim.weather.look.derive_look``).

Example::

    from scenarios import weather

    w = weather.load("hardrainnoon")          # case-insensitive
    world = World("Town05", weather=w)
    weather.preset_name(w)                    # "HardRainNoon"
"""

from __future__ import annotations

from sim.weather import Weather, WeatherError


def _wp(c, p, dep, wind, az, alt, fog_d=0.0, fog_dist=0.0, fall=0.0, wet=0.0):
    # Argument order of WeatherParameters.cpp's table (fog fall-off before wetness).
    return Weather(c, p, dep, wind, az, alt, fog_d, fog_dist, wet, fall)


# CARLA 0.9.10, LibCarla/source/carla/rpc/WeatherParameters.cpp.
#                cloudiness precip. prec.dep. wind azimuth altitude
PRESETS: dict[str, Weather] = {
    "ClearNoon": _wp(15.0, 0.0, 0.0, 0.35, 0.0, 75.0),
    "CloudyNoon": _wp(80.0, 0.0, 0.0, 0.35, 0.0, 75.0),
    "WetNoon": _wp(20.0, 0.0, 50.0, 0.35, 0.0, 75.0),
    "WetCloudyNoon": _wp(80.0, 0.0, 50.0, 0.35, 0.0, 75.0),
    "MidRainyNoon": _wp(80.0, 30.0, 50.0, 0.40, 0.0, 75.0),
    "HardRainNoon": _wp(90.0, 60.0, 100.0, 1.00, 0.0, 75.0),
    "SoftRainNoon": _wp(70.0, 15.0, 50.0, 0.35, 0.0, 75.0),
    "ClearSunset": _wp(15.0, 0.0, 0.0, 0.35, 0.0, 15.0),
    "CloudySunset": _wp(80.0, 0.0, 0.0, 0.35, 0.0, 15.0),
    "WetSunset": _wp(20.0, 0.0, 50.0, 0.35, 0.0, 15.0),
    "WetCloudySunset": _wp(90.0, 0.0, 50.0, 0.35, 0.0, 15.0),
    "MidRainSunset": _wp(80.0, 30.0, 50.0, 0.40, 0.0, 15.0),
    "HardRainSunset": _wp(80.0, 60.0, 100.0, 1.00, 0.0, 15.0),
    "SoftRainSunset": _wp(90.0, 15.0, 50.0, 0.35, 0.0, 15.0),
}
PRESET_NAMES = tuple(PRESETS)  # Noon presets first, then Sunset, as in CARLA


def load(name: str) -> Weather:
    """A preset by name, case-insensitive (``"clearnoon"``, ``"HardRainSunset"``).

    Raises:
        WeatherError: (a ``ValueError``) unknown name; the message lists the presets.
    """
    key = str(name).replace("_", "").replace(" ", "").lower()
    for n, w in PRESETS.items():
        if n.lower() == key:
            return w
    raise WeatherError(
        f"expected a weather preset in {list(PRESETS)}: got {name!r}; to fix, use one "
        "of these names (case-insensitive)"
    )


def preset_name(w: Weather) -> str | None:
    """The preset equal to ``w``, or None."""
    for n, p in PRESETS.items():
        if p == w:
            return n
    return None
