"""Authored MJCF scenarios look as written: own colours win, z = 0 is the road surface,
and a built town loads standalone in PyMJCF."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from dm_control import mjcf

from scenarios.authoring.loader import load_scenario
from sim.world import World
from worlds import catalog
from worlds.dressing.surfaces import ROAD_Z
from worlds.semantics import GROUP_STATIC_VISUAL
from worlds.semantics import SemanticClass as C

# Tiny's lane 0 is a straight 74.5 m lane at z = 0; the frame is 20 m along it.
SCENARIO = """<mujoco model="fidelity">
  <custom>
    <text name="mjtown" data='{"name": "fidelity", "town": "Tiny",
      "description": "colours, a decal and cones on the road",
      "placement": {"lane": 0, "s": 20.0, "offset": 0.0}}'/>
  </custom>
  <asset>
    <material name="hazard_orange" rgba="1 0.45 0 1"/>
  </asset>
  <worldbody>
    <geom name="cone_mat" class="cone" type="cylinder" size="0.2 0.4" pos="0 0 0.4"
          material="hazard_orange"/>
    <geom name="cone_rgba" class="cone" type="cylinder" size="0.2 0.4" pos="2 0 0.4"
          rgba="0 0 1 1"/>
    <geom name="cone_both" class="cone" type="cylinder" size="0.2 0.4" pos="4 0 0.4"
          material="hazard_orange" rgba="0 1 0 1"/>
    <geom name="cone_plain" class="cone" type="cylinder" size="0.2 0.4" pos="6 0 0.4"/>
    <geom name="decal" class="road_line" type="box" size="0.5 0.5 0.005"
          pos="-6 0 0.01" contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
"""


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    path = tmp_path_factory.mktemp("fidelity") / "fidelity.xml"
    path.write_text(SCENARIO)
    scn = load_scenario(path)
    world = World("Tiny", mjcf_hooks=[scn.mjcf_hook])
    yield scn, world
    world.close()


def _gid(model, name: str) -> int:
    g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"fidelity/{name}")
    assert g >= 0, name
    return g


def test_an_authored_material_or_rgba_wins_over_the_class_colour(scene):
    _, world = scene
    m = world.model
    mat = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_MATERIAL, "fidelity/hazard_orange")
    assert mat >= 0
    np.testing.assert_allclose(m.mat_rgba[mat], [1.0, 0.45, 0.0, 1.0], atol=1e-6)
    # Material only: the geom keeps MuJoCo's default rgba, so the material colours it.
    g = _gid(m, "cone_mat")
    assert m.geom_matid[g] == mat
    np.testing.assert_allclose(m.geom_rgba[g], [0.5, 0.5, 0.5, 1.0], atol=1e-6)
    # rgba only, and rgba with a material: the authored rgba.
    g = _gid(m, "cone_rgba")
    assert m.geom_matid[g] == -1
    np.testing.assert_allclose(m.geom_rgba[g], [0.0, 0.0, 1.0, 1.0], atol=1e-6)
    np.testing.assert_allclose(
        m.geom_rgba[_gid(m, "cone_both")], [0.0, 1.0, 0.0, 1.0], atol=1e-6
    )
    # Neither: the class colour (cone orange); the class stays in geom_user.
    g = _gid(m, "cone_plain")
    np.testing.assert_allclose(m.geom_rgba[g], [1.0, 0.42, 0.0, 1.0], atol=1e-6)
    for name in ("cone_mat", "cone_rgba", "cone_both", "cone_plain"):
        assert m.geom_user[_gid(m, name), 0] == C.STATIC
        assert m.geom_user[_gid(m, f"{name}_col"), 0] == C.STATIC
    # The collision twin of a material geom is opaque (rays see it).
    assert m.geom_rgba[_gid(m, "cone_mat_col"), 3] == 1.0


def _ray_down(world, xy) -> tuple[float, int]:
    """(hit z [m], geom id) of a ray cast down at ``xy`` onto the static visuals."""
    groups = np.zeros(6, dtype=np.uint8)
    groups[GROUP_STATIC_VISUAL] = 1
    geomid = np.array([-1], dtype=np.int32)
    top = 10.0
    d = mujoco.mj_ray(
        world.model, world.data, np.array([xy[0], xy[1], top]),
        np.array([0.0, 0.0, -1.0]), groups, 1, -1, geomid,
    )  # fmt: skip
    return top - d, int(geomid[0])


def test_the_placement_origin_is_the_road_surface(scene):
    scn, world = scene
    x, y, z, yaw = scn.pose
    lane = world.road_map.lanes[0]
    assert z == pytest.approx(float(lane.position_at(20.0)[2]) + ROAD_Z) == 0.02
    # The road next to the scenario: its top is the frame's z = 0.
    road_z, road_g = _ray_down(world, (x - 12.0 * np.cos(yaw), y - 12.0 * np.sin(yaw)))
    assert road_z == pytest.approx(z, abs=1e-6)
    assert world.model.geom_user[road_g, 0] == C.ROAD
    # A decal 1 cm up (0.5 cm thick) lies on top of the road, seen from above.
    dx, dy = x - 6.0 * np.cos(yaw), y - 6.0 * np.sin(yaw)
    hit_z, g = _ray_down(world, (dx, dy))
    assert g == _gid(world.model, "decal")
    assert hit_z == pytest.approx(road_z + 0.015, abs=1e-6)
    # A cone stands on the road: its bottom is at the surface.
    g = _gid(world.model, "cone_plain")
    assert world.data.geom_xpos[g, 2] - 0.4 == pytest.approx(road_z, abs=1e-6)


def test_a_built_town_loads_standalone_in_pymjcf(tmp_path):
    xml, _ = catalog.build("Tiny", 0, tmp_path)
    root = mjcf.from_path(str(xml))
    assert 'class="/"' not in xml.read_text()
    geoms = root.find_all("geom")
    assert len(geoms) > 100
    model = mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    assert model.ngeom == len(geoms)
