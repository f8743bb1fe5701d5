"""Authored MJCF scenarios: placement, classes in seg and LiDAR, scripted actors.

They look as written: own colours win, z = 0 is the road surface.
"""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from scenarios.authoring.loader import load_scenario
from scenarios.authoring.meta import Placement
from scenarios.authoring.place import resolve
from scenarios.problems import ScenarioFileError
from sim.sensors import SensorSpec
from sim.types import Control, Pose2D
from sim.world import World
from worlds.dressing.surfaces import ROAD_Z
from worlds.semantics import GROUP_DYNAMIC, GROUP_STATIC_COLLISION, GROUP_STATIC_VISUAL
from worlds.semantics import SemanticClass as C

EXAMPLES = Path(__file__).resolve().parents[2] / "scenarios" / "examples"
ROADWORKS = EXAMPLES / "roadworks.xml"
TRUCK = EXAMPLES / "broken_truck.xml"
SEG = "sensor.camera.semantic_segmentation"


def _geoms(model, prefix):
    """(name, group, class, contype) of every geom whose name starts with prefix."""
    out = []
    for g in range(model.ngeom):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        if name.startswith(prefix):
            out.append(
                (name, int(model.geom_group[g]), int(model.geom_user[g, 0]),
                 int(model.geom_contype[g]))
            )  # fmt: skip
    return out


def _behind(scn, dist):
    """Ego pose ``dist`` metres behind the placement frame, facing along it."""
    x, y, z, yaw = scn.pose
    return Pose2D(x - dist * math.cos(yaw), y - dist * math.sin(yaw), yaw, z)


@pytest.fixture(scope="module")
def scenarios():
    return load_scenario(ROADWORKS), load_scenario(TRUCK)


@pytest.fixture(scope="module")
def world(scenarios):
    rw, tr = scenarios
    w = World("Town05", mjcf_hooks=[rw.mjcf_hook, tr.mjcf_hook])
    yield w
    w.close()


def test_examples_attach_with_their_declared_classes(scenarios, world):
    rw, tr = scenarios
    assert (rw.name, rw.town, tr.name) == ("roadworks", "Town05", "broken_truck")
    geoms = _geoms(world.model, "roadworks/")
    # 9 cones, sign pole + plate, 3 barrier boxes: a visual and a collision twin
    # each; the stripe is visual only.
    assert len(geoms) == 2 * (9 + 2 + 3) + 1 == 29
    by_name = {n: (g, c, t) for n, g, c, t in geoms}
    for k in range(9):
        assert by_name[f"roadworks/cone_{k}"] == (GROUP_STATIC_VISUAL, C.STATIC, 0)
        assert by_name[f"roadworks/cone_{k}_col"] == (
            GROUP_STATIC_COLLISION,
            C.STATIC,
            2,
        )
    assert by_name["roadworks/sign_plate"][1] == C.TRAFFIC_SIGN == 12
    assert by_name["roadworks/sign_pole_col"][1] == C.POLE
    assert "roadworks/barrier_stripe_col" not in by_name
    truck = _geoms(world.model, "broken_truck/")
    assert {c for _, _, c, _ in truck} == {C.VEHICLE}
    assert len(truck) == 3 * 2 + 2
    walker = _geoms(world.model, "broken_truck_walker/")
    assert [(g, c, t) for _, g, c, t in walker] == [
        (GROUP_DYNAMIC, C.PEDESTRIAN, 2)
    ] * 3
    bid = mujoco.mj_name2id(
        world.model, mujoco.mjtObj.mjOBJ_BODY, "broken_truck_walker"
    )
    assert world.model.body_mocapid[bid] >= 0


def test_lane_relative_placements_land_on_their_lanes(scenarios, world):
    rm = world.road_map
    rw, tr = scenarios
    for scn, xy in ((rw, (-90.0, -51.4)), (tr, (-90.0, 40.3))):
        lane_id, s, r = rm.locate(xy)
        lane = rm.lanes[lane_id]
        assert scn.lane == lane_id
        x, y, z, yaw = scn.pose
        assert np.allclose((x, y, z - ROAD_Z), lane.position_at(s), atol=1e-6)
        assert yaw == pytest.approx(lane.heading_at(s), abs=1e-9)
    # Lane id, s and a 1 m offset to the left; a yaw of 90 deg on top.
    lane = rm.lanes[rw.lane]
    p = Placement(kind="lane", lane=lane.id, s=10.0, offset=1.0, yaw=90.0)
    (x, y, z, yaw), lid = resolve(p, rm)
    h = lane.heading_at(10.0)
    want = lane.position_at(10.0)[:2] + np.array([-math.sin(h), math.cos(h)])
    assert lid == lane.id
    assert np.allclose((x, y), want, atol=1e-9)
    assert yaw == pytest.approx(h + math.pi / 2)
    assert lane.local_coordinates(np.array([x, y]))[1] == pytest.approx(1.0, abs=1e-6)


def test_blocked_lanes_cover_the_props_and_spare_the_open_lane(scenarios, world):
    rm = world.road_map
    rw, tr = scenarios
    s_rw = rm.lanes[rw.lane].local_coordinates(np.array(rw.pose[:2]))[0]
    got = rw.blocked_lanes(world)
    assert list(got) == [rw.lane]  # the left lane stays open
    lo, hi = got[rw.lane]
    assert lo == pytest.approx(s_rw - 12.18, abs=0.05)  # first cone: x=-12, r 0.18
    assert hi == pytest.approx(s_rw + 12.18, abs=0.05)  # last cone: x=12
    s_tr = rm.lanes[tr.lane].local_coordinates(np.array(tr.pose[:2]))[0]
    got = tr.blocked_lanes(world)
    assert list(got) == [tr.lane]  # 2.5 m wide truck inside a 3.5 m lane
    assert got[tr.lane][0] == pytest.approx(s_tr - 4.0, abs=0.05)
    assert got[tr.lane][1] == pytest.approx(s_tr + 4.0, abs=0.05)


def test_pedestrian_walks_only_after_the_ego_comes_within_20m(scenarios, world):
    _, tr = scenarios
    world.reset(seed=0, spawn=_behind(tr, 40.0))
    tr.setup(world)
    truck_xy = np.array(tr.pose[:2])
    start = tr.actor_positions(world)[0].copy()
    lane_h = tr.pose[3]
    want_start = truck_xy + 4.8 * np.array([math.cos(lane_h), math.sin(lane_h)])
    want_start += -1.2 * np.array([-math.sin(lane_h), math.cos(lane_h)])
    assert np.allclose(start[:2], want_start, atol=1e-9)
    dist_before = np.inf
    for _ in range(400):
        ego = world.ego.state()
        tr.step(world, world.time, ego)
        dist = float(np.linalg.norm(np.asarray(ego.position[:2]) - truck_xy))
        if tr.triggered["walker"]:
            break
        assert np.array_equal(tr.actor_positions(world)[0], start)  # waiting
        dist_before = dist
        world.step_physics(Control(throttle=0.6))
    assert tr.triggered["walker"]
    assert dist <= 20.0 < dist_before  # fired on the first step within 20 m
    t0 = tr.trigger_times["walker"]
    assert t0 == pytest.approx(world.time)
    for _ in range(40):  # 2 s at 20 Hz, braking
        world.step_physics(Control(brake=1.0))
        tr.step(world, world.time, world.ego.state())
    assert world.time - t0 == pytest.approx(2.0)
    walked = 1.4 * 2.0  # speed [m/s] x 2 s along +y of the frame
    want = want_start + walked * np.array([-math.sin(lane_h), math.cos(lane_h)])
    got = tr.actor_positions(world)[0]
    assert np.linalg.norm(got[:2] - want) < 0.1
    assert np.linalg.norm(got[:2] - want) < 1e-6  # in fact exact
    # The body follows its mocap target after the physics step.
    world.step_physics(Control(brake=1.0))
    bid = mujoco.mj_name2id(
        world.model, mujoco.mjtObj.mjOBJ_BODY, "broken_truck_walker"
    )
    assert np.allclose(world.data.xpos[bid], got, atol=1e-9)
    # A reset (time goes back) clears the trigger.
    world.reset(seed=0, spawn=_behind(tr, 40.0))
    tr.step(world, world.time, world.ego.state())
    assert tr.triggered == {"walker": False}
    assert np.allclose(tr.actor_positions(world)[0], start)


TIME_ACTOR = """<mujoco model="crossing">
  <custom><text name="mjtown" data='{
    "name": "crossing", "description": "A walker crossing on a timer.",
    "placement": {"lane": 0, "s": 20.0},
    "actors": [{"body": "w", "path": [[0, -3], [0, 0], [4, 0]], "speed": 2.0,
                "trigger": {"time": 1.0}}]
  }'/></custom>
  <worldbody>
    <geom name="post" class="pole" type="cylinder" size="0.1 1" pos="0 -3 1"/>
    <body name="w" childclass="pedestrian">
      <geom type="capsule" size="0.2 0.5" pos="0 0 1"/>
    </body>
  </worldbody>
</mujoco>
"""


def test_time_trigger_and_a_polyline_path_in_tiny(tmp_path):
    path = tmp_path / "crossing.xml"
    path.write_text(TIME_ACTOR)
    scn = load_scenario(path)
    world = World("Tiny", mjcf_hooks=[scn.mjcf_hook])
    scn.setup(world)
    x, y, _, yaw = scn.pose
    c, s = math.cos(yaw), math.sin(yaw)
    to_world = lambda p: np.array([x + c * p[0] - s * p[1], y + s * p[0] + c * p[1]])  # noqa: E731
    for _ in range(20):  # t = 0 ... 0.95 s: waiting
        scn.step(world, world.time, None)
        world.step_physics(Control(brake=1.0))
    assert not scn.triggered["w"]
    assert np.allclose(scn.actor_positions(world)[0, :2], to_world((0, -3)))
    for _ in range(40):  # t = 1.0 ... 2.95 s
        scn.step(world, world.time, None)
        world.step_physics(Control(brake=1.0))
    assert scn.trigger_times["w"] == pytest.approx(1.0)
    # 1.95 s x 2 m/s = 3.9 m: 3 m up the first leg, then 0.9 m along the second.
    assert np.allclose(scn.actor_positions(world)[0, :2], to_world((0.9, 0)), atol=1e-6)
    q = world.data.mocap_quat[
        world.model.body_mocapid[
            mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_BODY, "crossing_w")
        ]
    ]
    assert 2 * math.atan2(q[3], q[0]) == pytest.approx(yaw, abs=1e-9)  # facing +x
    world.close()


def test_town_mismatch_and_placement_override(tmp_path):
    scn = load_scenario(TRUCK)
    with pytest.raises(ScenarioFileError, match=r"broken_truck.xml:\d+: metadata town"):
        World("Tiny", mjcf_hooks=[scn.mjcf_hook])
    scn = load_scenario(TRUCK, placement={"lane": 0, "s": 30.0})
    world = World("Tiny", mjcf_hooks=[scn.mjcf_hook])
    assert scn.lane == 0
    assert list(scn.blocked_lanes(world)) == [0]
    world.close()


# ------------------------------------------------------------------ sensors
def _world_or_skip(hooks, specs):
    try:
        return World("Town05", sensors=specs, mjcf_hooks=hooks)
    except (mujoco.FatalError, RuntimeError, AttributeError, ImportError) as exc:
        pytest.skip(f"no GL context: {exc}")


def _pixel_rays(world, cam, w, h, step):
    """Which geom each sampled pixel centre sees: (v, u, geom id) arrays."""
    m, d = world.model, world.data
    f = 0.5 * h / math.tan(math.radians(m.cam_fovy[cam]) / 2)
    u, v = np.meshgrid(np.arange(0, w, step), np.arange(0, h, step))
    u, v = u.ravel(), v.ravel()
    dirs = np.stack(
        [(u + 0.5 - w / 2) / f, -(v + 0.5 - h / 2) / f, -np.ones(len(u))], 1
    )
    dirs = dirs @ d.cam_xmat[cam].reshape(3, 3).T
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    geom = np.zeros(len(u), np.int32)
    dist = np.zeros(len(u))
    group = np.array([1, 1, 1, 0, 0, 0], np.uint8)
    mujoco.mj_multiRay(
        m, d, d.cam_xpos[cam].copy(), dirs.ravel(), group, 1, world.ego.chassis_body_id,
        geom, dist, None, len(u), 500.0,
    )  # fmt: skip
    return v, u, geom


@pytest.mark.render
def test_segmentation_at_the_props_is_their_declared_class(scenarios):
    rw, tr = scenarios
    spec = SensorSpec(type=SEG, id="seg", width=400, height=300, fov=90)
    world = _world_or_skip([rw.mjcf_hook, tr.mjcf_hook], [spec])
    cam = mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_CAMERA, "ego_0/cam_seg")
    seen: dict[int, list[int]] = {}
    for scn, dist in ((rw, 30.0), (rw, 14.0), (tr, 14.0)):
        obs = world.reset(seed=0, spawn=_behind(scn, dist))
        seg = obs.sensors["seg"]
        v, u, geom = _pixel_rays(world, cam, 400, 300, 1)
        g2 = geom.reshape(300, 400)
        # Interior pixels: their 4 neighbours see the same geom (the renderer's
        # coarse tessellation moves curved silhouettes by a pixel or so).
        inner = np.zeros_like(g2, dtype=bool)
        c = g2[1:-1, 1:-1]
        inner[1:-1, 1:-1] = (
            (c == g2[:-2, 1:-1]) & (c == g2[2:, 1:-1])
            & (c == g2[1:-1, :-2]) & (c == g2[1:-1, 2:])
        )  # fmt: skip
        for vi, ui, g in zip(v, u, geom, strict=True):
            if g < 0 or not inner[vi, ui]:
                continue
            name = (
                mujoco.mj_id2name(world.model, mujoco.mjtObj.mjOBJ_GEOM, int(g)) or ""
            )
            if name.startswith(scn.name):
                cls = int(world.model.geom_user[g, 0])
                seen.setdefault(cls, []).append(int(seg[vi, ui] == cls))
    world.close()
    # Pixels whose centre ray hits a prop inside its outline carry its class;
    # every declared class shows up.
    assert set(seen) == {C.POLE, C.TRAFFIC_SIGN, C.STATIC, C.VEHICLE}
    for cls, hits in seen.items():
        assert len(hits) >= 10, (cls, len(hits))
        assert np.mean(hits) >= 0.99, (cls, np.mean(hits))


def test_lidar_rays_hit_the_truck_and_the_barrier_with_their_classes(scenarios):
    rw, tr = scenarios
    # Barrier board centre (x = -0.1 face, z = 0.85) from a LiDAR 20 m behind the
    # frame: mounted 1.3 m ahead of the ego origin, 2.5 m up.
    run, drop = 20.0 - 1.3 - 0.1, 2.5 - 0.85
    el = -math.degrees(math.atan2(drop, run))
    spec = SensorSpec(
        type="sensor.lidar.ray_cast_semantic", id="lidar", channels=2, upper_fov=0.0,
        lower_fov=el, points_per_channel=720, range=60.0, rotation_frequency=20.0,
    )  # fmt: skip
    world = World("Town05", sensors=[spec], mjcf_hooks=[rw.mjcf_hook, tr.mjcf_hook])

    def forward(points, elev):
        r = np.linalg.norm(points[:, :3], axis=1)
        e = np.degrees(np.arcsin(points[:, 2] / r))
        az = np.degrees(np.arctan2(points[:, 1], points[:, 0]))
        k = np.nonzero((np.abs(e - elev) < 0.05) & (np.abs(az) < 0.05))[0]
        assert len(k) == 1
        return r[k[0]], int(points[k[0], 3])

    obs = world.reset(seed=0, spawn=_behind(tr, 20.0))
    rng, cls = forward(obs.sensors["lidar"], 0.0)
    assert cls == C.VEHICLE
    assert rng == pytest.approx(20.0 - 4.0 - 1.3, abs=0.02)  # truck rear at x=-4
    obs = world.reset(seed=0, spawn=_behind(rw, 20.0))
    rng, cls = forward(obs.sensors["lidar"], el)
    assert cls == C.STATIC
    assert rng == pytest.approx(math.hypot(run, drop), abs=0.02)
    world.close()


def test_pose_and_route_placements():
    from scenarios.routes.planner import plan_route, road_map_for
    from scenarios.routes.route_file import read_routes

    rm = road_map_for("Tiny")
    (x, y, z, yaw), lid = resolve(Placement(kind="pose", x=1.5, y=-2.0, yaw=30.0), rm)
    assert (x, y, z, lid) == (1.5, -2.0, ROAD_Z, -1)  # on the road surface
    assert yaw == pytest.approx(math.radians(30.0))
    p = Placement(kind="route", route="smoke.xml", route_id=0, s=12.0, offset=-0.5)
    (x, y, z, yaw), lid = resolve(p, rm)
    dense = plan_route(
        read_routes(Path(__file__).parents[2] / "scenarios/data/routes/smoke.xml")[0]
    )
    i = int(np.searchsorted(dense.s_cum, 12.0))
    h = dense.yaw[i]
    want = dense.points[i, :2] + 0.5 * np.array([math.sin(h), -math.cos(h)])
    assert np.allclose((x, y), want, atol=1e-9)
    assert (yaw, lid) == (pytest.approx(h), int(dense.lanes[i]))


USER_IDS = """<mujoco>
  <custom><text name="mjtown" data='{"name": "ids", "description": "Ids.",
    "placement": {"x": 0, "y": 0, "yaw": 0}}'/></custom>
  <worldbody>
    <geom type="box" size="1 1 1" pos="0 0 1" user="20"/>
    <body childclass="guard_rail"><geom type="box" size="2 0.1 0.4" pos="0 3 0.4"/>
      <geom class="wall" type="box" size="2 0.1 1" pos="0 5 1"/></body>
  </worldbody>
</mujoco>
"""


def test_user_ids_childclass_and_auto_names(tmp_path):
    path = tmp_path / "ids.xml"
    path.write_text(USER_IDS)
    scn = load_scenario(path)
    world = World("Tiny", mjcf_hooks=[scn.mjcf_hook])
    got = sorted((n, c) for n, g, c, _ in _geoms(world.model, "ids/") if g == 3)
    assert got == [
        ("ids/geom_L5_col", C.DYNAMIC),
        ("ids/geom_L6_col", C.GUARD_RAIL),
        ("ids/geom_L7_col", C.WALL),
    ]
    world.close()


def test_the_ego_collides_with_a_static_prop_and_reads_its_class(scenarios, world):
    _, tr = scenarios
    obs = world.reset(seed=0, spawn=_behind(tr, 10.0))
    classes = set()
    for _ in range(60):  # 3 s at full throttle: the truck's rear is 3.75 m ahead
        obs = world.step(Control(throttle=1.0))
        classes |= set(obs.contacts[:, 1].tolist())
    assert C.VEHICLE in classes
    # The ego's front stops at the truck's rear (x = -4 in the frame).
    x, y, _, yaw = tr.pose
    ahead = (obs.ego.position[0] - x) * math.cos(yaw) + (
        obs.ego.position[1] - y
    ) * math.sin(yaw)
    from sim.car_constants import LENGTH

    assert ahead + 0.5 * LENGTH == pytest.approx(-4.0, abs=0.1)  # front at the rear


def _at(pose, x: float, y: float) -> np.ndarray:
    """World (x, y) of a placement-frame point."""
    px, py, _, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([px + c * x - s * y, py + s * x + c * y])


def test_the_new_examples_lie_on_their_routes():
    from scenarios.routes.planner import plan_route, road_map_for
    from scenarios.routes.route_file import read_routes

    rm = road_map_for("Town05")
    routes = read_routes(EXAMPLES.parents[0] / "data" / "routes" / "town05_tiny.xml")
    ped = load_scenario(EXAMPLES / "pedestrian_behind_car.xml")
    closure = load_scenario(EXAMPLES / "lane_closure.xml")
    # Pedestrian: route 9 drives lane 86; the car is parked in lane 87 on its right,
    # the walker crosses lane 86 into the oncoming lane 84.
    pose, lane = resolve(ped.placement, rm, "ped", EXAMPLES)
    dense = plan_route(routes[9])
    assert lane == 86 == int(dense.lanes[np.searchsorted(dense.s_cum, 35.0)])
    assert rm.locate(_at(pose, 0.0, -3.5))[0] == 87
    assert rm.locate(_at(pose, 3.1, 0.0))[0] == 86
    assert rm.locate(_at(pose, 3.1, 3.2))[0] == 84
    # Lane closure: route 185 drives lane 45, closed from s = 15 to 37 m; the
    # left lane 44 stays open.
    pose, lane = resolve(closure.placement, rm, "closure", EXAMPLES)
    dense = plan_route(routes[185])
    assert lane == 45 == int(dense.lanes[np.searchsorted(dense.s_cum, 25.0)])
    for x in (-10.0, 0.0, 7.0, 12.0):
        lid, _, r = rm.locate(_at(pose, x, 0.0))
        assert lid == 45 and abs(r) < 0.01
    assert rm.locate(_at(pose, 0.0, 3.5))[0] == 44


# -- authored scenarios look as written ------------------------------------------------

# Tiny's lane 0 is a straight 74.5 m lane at z = 0; the frame is 20 m along it.
FIDELITY = """<mujoco model="fidelity">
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
    path.write_text(FIDELITY)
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
