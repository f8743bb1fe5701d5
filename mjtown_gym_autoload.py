"""Make ``gymnasium.make("mjtown/...")`` work without importing mjtown first.

Gymnasium 1.x dropped its ``gymnasium.envs`` entry-point plugins, so mjtown ships
``mjtown-gymnasium.pth``: at interpreter start it runs ``install()``, which only
puts a one-shot finder on ``sys.meta_path`` (nothing is imported). When
``gymnasium.envs.registration`` is first imported, the finder lets it load, then
registers ``mjtown/<Town>-v0`` (``sim.gym_env``) and ``mjtown/Route-v0``
(``leaderboard.rl.route_env``) by entry-point strings, so the simulator itself is
imported only by ``gymnasium.make`` (registering reads the town names from
``worlds.towns``, which imports no simulator and no gymnasium).
"""

from __future__ import annotations

import importlib.machinery
import sys

TARGET = "gymnasium.envs.registration"


def register_all(registration) -> None:
    """Register every mjtown env id on a ``gymnasium.envs.registration`` module."""
    from worlds.towns import TOWN_NAMES

    ids = {
        f"mjtown/{t}-v0": ("sim.gym_env:DrivingEnv", {"town": t}) for t in TOWN_NAMES
    }
    ids["mjtown/Route-v0"] = ("leaderboard.rl.route_env:RouteEnv", {})
    for env_id, (entry, kwargs) in ids.items():
        if env_id not in registration.registry:
            registration.register(
                id=env_id, entry_point=entry, kwargs=kwargs, max_episode_steps=None
            )


class _Finder:  # a meta-path finder (importlib.abc would cost 25 ms at start-up)
    def find_spec(self, name, path, target=None):
        if name != TARGET:
            return None
        if self in sys.meta_path:
            sys.meta_path.remove(self)  # one shot
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is None or spec.loader is None:
            return spec
        run = spec.loader.exec_module

        def exec_module(module):
            run(module)
            try:
                register_all(module)
            except Exception as exc:  # never break gymnasium's import
                print(f"mjtown: env registration failed: {exc}", file=sys.stderr)

        spec.loader.exec_module = exec_module
        return spec


def install() -> None:
    """Register on gymnasium's import (or now, if it is imported already)."""
    mod = sys.modules.get(TARGET)
    if mod is not None:
        register_all(mod)
    elif not any(isinstance(f, _Finder) for f in sys.meta_path):
        sys.meta_path.insert(0, _Finder())
