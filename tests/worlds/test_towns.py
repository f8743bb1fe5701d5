"""The town table (``worlds.towns.TOWNS``) and the "Add a town" recipe of
docs/extending.md, followed with a toy town that is registered, built and driven."""

import json

import mujoco
import numpy as np
import pytest

from worlds import catalog, towns
from worlds.errors import MjtownError, WorldNotFoundError
from worlds.network.spec import NetworkSpec, NodeSpec, RoadSpec
from worlds.scenery import TownStyle


def toy_network() -> NetworkSpec:
    """Two junctions 80 m apart: a straight road and a loop back (350 m of lanes)."""
    nodes = (
        NodeSpec("A", 0.0, 0.0, control="signal"),
        NodeSpec("B", 80.0, 0.0, control="stop"),
    )
    roads = (
        RoadSpec("A", "B"),
        RoadSpec("B", "A", via=((80.0, 40.0), (0.0, 40.0)), radius=15.0),
    )
    return NetworkSpec(nodes, roads)


TOY = towns.Town(
    "Toy", toy_network, TownStyle(building_density=0.5, building_height=(6.0, 10.0))
)


@pytest.fixture
def toy_town(monkeypatch, tmp_path):
    """The toy town registered (in a copy of the table) and built under tmp_path."""
    monkeypatch.setattr(towns, "TOWNS", dict(towns.TOWNS))
    monkeypatch.setenv(catalog.ENV_DIR, str(tmp_path))
    towns.register_town(TOY)
    return TOY


def test_one_table_holds_every_town():
    assert towns.TOWN_NAMES == tuple(towns.TOWNS)
    assert len(towns.TOWN_NAMES) == 9
    for name, town in towns.TOWNS.items():
        assert town.name == name
        assert isinstance(town.network(), NetworkSpec)
        assert isinstance(town.style, TownStyle)
    assert towns.TOWNS["Town07"].style.ground_class == 22
    assert towns.TOWNS["Tiny"].network.__name__ == "tiny"


def test_register_town_rejects_a_taken_name(monkeypatch):
    monkeypatch.setattr(towns, "TOWNS", dict(towns.TOWNS))
    with pytest.raises(ValueError, match=r"town name: expected a new name, got 'tiny'"):
        towns.register_town(towns.Town("tiny", toy_network, TownStyle()))
    with pytest.raises(ValueError, match=r"taken: \['the package worlds.network'\]"):
        towns.register_town(towns.Town("Network", toy_network, TownStyle()))
    with pytest.raises(ValueError, match="got ''"):
        towns.register_town(towns.Town("", toy_network, TownStyle()))
    assert len(towns.TOWNS) == 9


def test_unknown_town_is_a_mjtown_error():
    with pytest.raises(WorldNotFoundError, match="expected one of Town01, Town02") as e:
        towns.canonical_name("Toy")
    assert isinstance(e.value, MjtownError) and isinstance(e.value, ValueError)


def test_a_registered_toy_town_builds(toy_town, tmp_path):
    assert towns.canonical_name("TOY") == "Toy"
    assert towns.TOWN_NAMES[-1] == "Tiny"  # the built-in names stay as they were
    xml = catalog.ensure_built("toy")
    assert xml == tmp_path / "toy" / "toy.xml"
    man = json.loads((xml.parent / "MANIFEST.json").read_text())
    assert man["town"] == "Toy" and man["seed"] == 0
    assert man["counts"]["geoms"] == 57 and man["counts"]["collision_prims"] == 30
    model = mujoco.MjModel.from_xml_path(str(xml))
    assert model.ngeom == 57
    rm = catalog.load_roadmap("Toy")
    assert rm.town == "Toy"
    assert (len(rm.lanes), len(rm.junctions), len(rm.spawn_points)) == (8, 2, 13)
    assert len(rm.traffic_lights) == 2 and len(rm.stop_signs) == 2
    assert rm.total_lane_length == pytest.approx(350.23, abs=0.01)
    # The same (name, seed) gives the same road map.
    assert towns.generate("Toy", 0)[0].dumps() == rm.dumps()


def test_a_registered_toy_town_drives(toy_town):
    from sim.types import Control
    from sim.world import World

    with World(town="Toy") as world:
        world.reset(seed=0, spawn=0)
        start = world.ego_state().position.copy()
        for _ in range(40):  # 2 s at 20 Hz
            world.step(Control(throttle=0.6))
        end = world.ego_state()
    moved = float(np.hypot(*(end.position[:2] - start[:2])))
    assert 2.5 < moved < 4.0  # 3.06 m from rest in 2 s at throttle 0.6
    assert 2.5 < end.speed < 3.5
