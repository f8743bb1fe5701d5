"""Weather as CARLA 0.9.10 describes it: ``carla.WeatherParameters``' ten numbers.

A ``Weather`` holds CARLA's ten parameters under CARLA's names (the attributes of a
leaderboard routes file's ``<weather .../>``). ``sim.weather.look`` derives the render
numbers from them (a pure function) and ``sim.weather.render`` writes those into the
MJCF and the ``MjModel``: fog, sun, sky, ambient light, wet roads and puddles; the
RGB image-space part (rain streaks, tone) is ``sim.sensors.rain``. CARLA's 14 named
presets are ``scenarios.weather``.

Example::

    from scenarios import weather as presets
    from sim.weather import render

    w = presets.load("hardrainnoon")           # a Weather, case-insensitive name
    root = load_town_mjcf(xml_path)
    ...                                        # attach cars, mount sensors
    render.apply_to_mjcf(w, root, road_map)    # fog, sky, sun, wet material, puddles
    model = compile_model(root)
    state = render.apply_to_model(w, model)    # before building renderers
    suite = SensorSuite(model, data, specs, fog=state.fog,
                        rgb_filter=state.rgb_filter())
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass

from worlds.errors import MjtownError

# CARLA's attribute names, in carla.WeatherParameters' constructor order.
FIELDS = (
    "cloudiness",
    "precipitation",
    "precipitation_deposits",
    "wind_intensity",
    "sun_azimuth_angle",
    "sun_altitude_angle",
    "fog_density",
    "fog_distance",
    "wetness",
    "fog_falloff",
)
# Attributes a routes file's <weather> may carry that are not weather parameters of
# CARLA 0.9.10 (ids, leaderboard 2.0 percentages, later CARLA versions' scattering).
IGNORED_KEYS = frozenset(
    {
        "id",
        "route_percentage",
        "scattering_intensity",
        "mie_scattering_scale",
        "rayleigh_scattering_scale",
        "dust_storm",
    }
)
_PERCENT = ("cloudiness", "precipitation", "precipitation_deposits", "fog_density",
            "wetness")  # fmt: skip


class WeatherError(MjtownError, ValueError):
    """A malformed weather: unknown preset, unknown key or out-of-range value."""


@dataclass(frozen=True)
class Weather:
    """CARLA 0.9.10 ``carla.WeatherParameters``.

    Attributes:
        cloudiness: cloud cover [0, 100] %.
        precipitation: rain intensity [0, 100] %.
        precipitation_deposits: puddles on the road [0, 100] %.
        wind_intensity: wind (tilts the rain) >= 0; CARLA's presets use 0.35-1.
        sun_azimuth_angle: sun azimuth [deg], counter-clockwise from the world +x
            axis (mjtown's convention; CARLA's is Unreal's yaw).
        sun_altitude_angle: sun elevation [-90, 90] deg; 90 is overhead, < 0 night.
        fog_density: fog thickness [0, 100] %.
        fog_distance: where fog starts [m] >= 0.
        wetness: surface wetness [0, 100] % (darker, glossier roads).
        fog_falloff: fog height fall-off >= 0 (higher keeps fog lower); MuJoCo fog
            is not height-dependent, so it thins the horizontal fog instead.

    Raises:
        WeatherError: a value out of range or not finite.
    """

    cloudiness: float = 0.0
    precipitation: float = 0.0
    precipitation_deposits: float = 0.0
    wind_intensity: float = 0.0
    sun_azimuth_angle: float = 0.0
    sun_altitude_angle: float = 0.0
    fog_density: float = 0.0
    fog_distance: float = 0.0
    wetness: float = 0.0
    fog_falloff: float = 0.0

    def __post_init__(self) -> None:
        for name in FIELDS:
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                raise WeatherError(
                    f"expected a finite number for {name}: got {v!r}; to fix, pass "
                    "a float"
                )
            object.__setattr__(self, name, float(v))
        for name in _PERCENT:
            v = getattr(self, name)
            if not 0.0 <= v <= 100.0:
                raise WeatherError(
                    f"expected {name} in [0, 100]: got {v}; to fix, pass a percentage"
                )
        for name in ("wind_intensity", "fog_distance", "fog_falloff"):
            if getattr(self, name) < 0.0:
                raise WeatherError(
                    f"expected {name} >= 0: got {getattr(self, name)}; to fix, pass "
                    "a non-negative value"
                )
        if not -90.0 <= self.sun_altitude_angle <= 90.0:
            raise WeatherError(
                f"expected sun_altitude_angle in [-90, 90] deg: got "
                f"{self.sun_altitude_angle}; to fix, pass an elevation in degrees"
            )

    def to_dict(self) -> dict[str, float]:
        """CARLA's attribute names -> values (a routes file's ``<weather>``)."""
        return {name: getattr(self, name) for name in FIELDS}

    @classmethod
    def from_dict(cls, d: Mapping[str, object]) -> Weather:
        """Build from CARLA-named values (floats or strings, as XML attributes).

        Missing parameters take CARLA's defaults (0); ``IGNORED_KEYS`` are skipped.

        Raises:
            WeatherError: an unknown key or a value that is not a number.
        """
        unknown = sorted(set(d) - set(FIELDS) - IGNORED_KEYS)
        if unknown:
            raise WeatherError(
                f"expected weather keys in {list(FIELDS)}: got {unknown}; to fix, use "
                "carla.WeatherParameters' attribute names"
            )
        kw = {}
        for k in FIELDS:
            if k in d:
                try:
                    kw[k] = float(d[k])  # type: ignore[arg-type]
                except (TypeError, ValueError):
                    raise WeatherError(
                        f"expected a number for {k}: got {d[k]!r}; to fix, write "
                        "a decimal value"
                    ) from None
        return cls(**kw)

    def replace(self, **changes: float) -> Weather:
        """A copy with some parameters changed."""
        return dataclasses.replace(self, **changes)

    @property
    def is_sunset(self) -> bool:
        """Low sun (altitude below 30 deg)."""
        return self.sun_altitude_angle < 30.0
