"""Weather that changes during a route (the paper's 14-weather data collection).

The paper's data were recorded by TF's autopilot, which switches to a random one of
the 14 presets every 10 simulator ticks ("the weather is changed dynamically").
``WeatherSwitcher`` does that on a running mjtown ``World`` without rebuilding it:
``sim.weather.render.apply_to_model`` (with ``previous``, so the road's dry
colours come back first) recolours fog, lights, sky and wet roads in the model;
then every camera's GL context gets the new fog range and colour and the new sky
texels (``mjr_uploadTexture``: a renderer copies both when it is built), its fog
flag, and the RGB suites the new rain / tone overlay.

The presets come from ``weather_sequence(seed)``: a ``numpy`` generator seeded with
the route's episode seed, one draw per switch, so a resumed or re-run collection
gets the same weathers. Puddle patches exist only where the route's first preset
(the one the world was built with) placed them; switching shows or hides them.
``restore`` puts the world's own weather back (the runner reuses worlds).
"""

from __future__ import annotations

import mujoco
import numpy as np

from scenarios import weather as wx

SALT = 0x57E4  # separates the switch draws from the route's other seeded draws


def weather_sequence(seed: int, n: int) -> list[str]:
    """The first ``n`` preset names a route with episode seed ``seed`` switches to."""
    rng = np.random.default_rng([int(seed), SALT])
    k = len(wx.PRESET_NAMES)
    return [wx.PRESET_NAMES[int(rng.integers(k))] for _ in range(int(n))]


class WeatherSwitcher:
    """Switches a world's weather every ``every`` ticks (module docstring).

    Args:
        world: the running ``sim.world.World`` (built with a weather).
        seed: the route's episode seed.
        every: ticks between switches (10 in the paper's data; 0 = never).
    """

    def __init__(self, world, seed: int, every: int) -> None:
        self.world = world
        self.seed = int(seed)
        self.every = int(every)
        self._rng = np.random.default_rng([self.seed, SALT])
        self.original = world.weather
        self.name = wx.preset_name(world.weather) if world.weather else None
        self.switches = 0

    def due(self, tick: int) -> bool:
        """A switch is due after the frame of ``tick`` (not at tick 0)."""
        return self.every > 0 and tick > 0 and tick % self.every == 0

    def switch(self) -> str:
        """Draw the next preset and apply it; returns its name."""
        k = len(wx.PRESET_NAMES)
        name = wx.PRESET_NAMES[int(self._rng.integers(k))]
        self.apply(wx.load(name))
        self.name = name
        self.switches += 1
        return name

    def apply(self, weather) -> None:
        """Put ``weather`` on the model, the cameras and the RGB overlays."""
        from sim.weather.render import apply_to_model

        w = self.world
        m = w.model
        state = apply_to_model(weather, m, w.data, previous=w.weather_state)
        w.weather, w.weather_state = weather, state
        ext = float(m.stat.extent)
        skies = [
            t
            for t in range(m.ntex)
            if m.tex_type[t] == mujoco.mjtTexture.mjTEXTURE_SKYBOX
        ]
        for i, suite in enumerate(getattr(w, "_suites", ())):
            suite.rgb_filter = state.rgb_filter(self.seed * 1000 + self.switches + i)
            for cam, _ in getattr(suite, "_cameras", ()):
                ctx = cam.renderer._mjr_context
                ctx.fogStart = ext * float(m.vis.map.fogstart)
                ctx.fogEnd = ext * float(m.vis.map.fogend)
                ctx.fogRGBA[:] = m.vis.rgba.fog
                cam.fog = bool(state.fog)
                flags = cam.renderer.scene.flags
                flags[mujoco.mjtRndFlag.mjRND_FOG] = int(cam.fog)
                for t in skies:
                    mujoco.mjr_uploadTexture(m, ctx, t)

    def restore(self) -> None:
        """Back to the weather the world was built with."""
        if self.switches and self.original is not None:
            self.apply(self.original)
            self.switches = 0
