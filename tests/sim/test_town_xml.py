"""``World`` parses only the town's skeleton: the compiled model is the full parse's.

Tiny with traffic, a weather with puddles, Scenario3's props and an authored
scenario, built with ``sim.world.SPLIT_TOWN`` on and off: every numeric array of
the two ``MjModel`` is equal (except ``mesh_pathadr``, the mesh file name lengths)
and 100 control steps end in the same state, bit for bit.
"""

import numpy as np
import pytest

import sim.world as sw
from scenarios.authoring.loader import load_scenario
from scenarios.event_sheet import demo_config, demo_route
from scenarios.events import ScenarioEvents
from scenarios.weather import load as load_weather
from sim.town_xml import TownXml
from sim.traffic import TrafficConfig
from sim.types import Control
from worlds import catalog

ONLY_PATHS = {"mesh_pathadr"}


def _world(split: bool, monkeypatch):
    monkeypatch.setattr(sw, "SPLIT_TOWN", split)
    route = demo_route("Scenario3")
    events = ScenarioEvents.build(
        route, [demo_config("Scenario3", route)], "Tiny", np.random.default_rng(0)
    )
    scn = load_scenario("scenarios/examples/roadworks.xml", {"x": 0.0, "y": 30.0})
    return sw.World(
        "Tiny",
        traffic=TrafficConfig(n_vehicles=4, n_pedestrians=2),
        weather=load_weather("WetCloudyNoon"),
        mjcf_hooks=[*events.mjcf_hooks, scn.mjcf_hook],
    )


def test_split_town_compiles_to_the_same_model(monkeypatch):
    a = _world(True, monkeypatch)
    b = _world(False, monkeypatch)
    try:
        assert a.model.ngeom == b.model.ngeom > 100 and a.model.nmesh == b.model.nmesh
        differ = []
        for k in dir(a.model):
            if k.startswith("_"):
                continue
            va = getattr(a.model, k, None)
            if isinstance(va, np.ndarray):
                vb = getattr(b.model, k)
                if va.shape != vb.shape or not np.array_equal(va, vb, equal_nan=True):
                    differ.append(k)
        assert set(differ) <= ONLY_PATHS, differ
        for w in (a, b):
            w.reset(seed=3, spawn=2)
            for _ in range(100):
                w.step_physics(Control(throttle=0.5, steer=0.1))
        np.testing.assert_array_equal(a.data.qpos, b.data.qpos)
        np.testing.assert_array_equal(a.data.mocap_pos, b.data.mocap_pos)
    finally:
        a.close()
        b.close()


@pytest.mark.parametrize("town", ["Tiny", "Town05"])
def test_built_towns_split(town):
    t = TownXml.split(catalog.ensure_built(town))
    assert t is not None and len(t.geoms) > 50
    assert "<geom" not in t.skeleton and "<mesh" not in t.skeleton
    assert all(p.is_file() for p in t.mesh_files.values())
