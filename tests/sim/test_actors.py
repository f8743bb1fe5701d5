"""``World.actors()``: one snapshot of traffic, event actors, authored actors and props.

Tiny with 4 NPC vehicles and 2 pedestrians, Scenario3 (a parked car and a walker)
staged on its demo route, and an authored scenario placed by pose at (10, -20),
30 deg: a 2 x 1 m crate, a two-board barrier body, a decal (visual only) and a
walker that starts at once.
"""

import math
import textwrap

import numpy as np
import pytest

from scenarios.authoring.loader import load_scenario
from scenarios.event_sheet import demo_config, demo_route
from scenarios.events import ScenarioEvents
from sim.actors import Owner
from sim.traffic import TrafficConfig
from sim.types import Control, Pose2D
from sim.world import World

YAW = math.radians(30.0)
FRAME = np.array([10.0, -20.0])
SCENARIO = textwrap.dedent(
    """\
    <mujoco model="boxes">
      <custom>
        <text name="mjtown" data='{
          "name": "boxes", "description": "A crate, a barrier, a walker.",
          "town": "Tiny", "placement": {"x": 10.0, "y": -20.0, "yaw": 30.0},
          "actors": [{"body": "walker", "path": [[0.0, 3.0], [6.0, 3.0]],
                      "speed": 1.5, "trigger": {"distance": 500.0, "point": [0, 0]}}]
        }'/>
      </custom>
      <worldbody>
        <geom name="crate" class="static" type="box" size="1.0 0.5 0.4" pos="0 0 0.4"/>
        <geom name="decal" class="road_line" type="box" size="0.3 0.3 0.001"
              pos="3 0 0.005" contype="0" conaffinity="0"/>
        <body name="barrier" childclass="static" pos="0 -4 0">
          <geom name="b1" type="box" size="0.2 1.5 0.5" pos="0 0 0.5"/>
          <geom name="b2" type="box" size="0.2 1.5 0.5" pos="1.0 0 0.5"/>
        </body>
        <body name="walker" childclass="person">
          <geom name="torso" type="capsule" size="0.2 0.45" pos="0 0 1.05"/>
          <geom name="head" type="sphere" size="0.12" pos="0 0 1.7"/>
        </body>
      </worldbody>
    </mujoco>
    """
)


def _rot(v) -> np.ndarray:
    c, s = math.cos(YAW), math.sin(YAW)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


@pytest.fixture(scope="module")
def town(tmp_path_factory):
    path = tmp_path_factory.mktemp("scn") / "boxes.xml"
    path.write_text(SCENARIO, encoding="utf-8")
    scn = load_scenario(path)
    route = demo_route("Scenario3")
    events = ScenarioEvents.build(
        route, [demo_config("Scenario3", route)], "Tiny", np.random.default_rng(0)
    )
    w = World(
        "Tiny",
        traffic=TrafficConfig(n_vehicles=4, n_pedestrians=2),
        mjcf_hooks=[*events.mjcf_hooks, scn.mjcf_hook],
    )
    p, yaw = route.points[0], float(route.yaw[0])
    w.reset(seed=0, spawn=Pose2D(float(p[0]), float(p[1]), yaw, float(p[2])))
    events.setup(w)
    scn.setup(w)
    yield w, events, scn
    w.close()


def _step(w, events, scn) -> None:
    actions = events.step(w)
    scn.step(w, w.time, w.ego.state())
    w.advance([Control(throttle=0.3)], actions)


def test_every_object_listed_with_class_owner_and_footprint(town):
    w, _, _ = town
    s = w.actors()
    assert s.ids == (
        "ego/0",
        *(f"traffic/vehicle/{i}" for i in range(4)),
        "traffic/walker/0",
        "traffic/walker/1",
        "event/Scenario3/walker",
        "authored/boxes/walker",
        "event/Scenario3/car",
        "authored/boxes/crate",
        "authored/boxes/barrier",
    )
    E, T, V, A = Owner.EGO, Owner.TRAFFIC, Owner.EVENT, Owner.AUTHORED
    assert s.owner.tolist() == [E, T, T, T, T, T, T, V, A, V, A, A]
    assert s.semantic.tolist() == [10, 10, 10, 10, 10, 4, 4, 4, 4, 10, 19, 19]
    assert s.moving.tolist() == [True] * 9 + [False] * 3
    crate, barrier, car = (
        s.index("authored/boxes/crate"),
        s.index("authored/boxes/barrier"),
        s.index("event/Scenario3/car"),
    )
    # The 2 x 1 m crate at the frame's pose.
    np.testing.assert_allclose(s.half_extent[crate], [1.0, 0.5], atol=1e-12)
    np.testing.assert_allclose(s.pos[crate, :2], FRAME, atol=1e-9)
    assert s.yaw[crate] == pytest.approx(YAW, abs=1e-12)
    # Two 0.4 x 3 m boards 1 m apart in a body 4 m to the right: one 1.4 x 3 m box.
    np.testing.assert_allclose(s.half_extent[barrier], [0.7, 1.5], atol=1e-12)
    np.testing.assert_allclose(s.pos[barrier, :2], FRAME + _rot([0.5, -4.0]), atol=1e-9)
    # The event's parked car: 4.5 x 1.9 m; NPCs: the layout's sizes exactly.
    np.testing.assert_allclose(s.half_extent[car], [2.25, 0.95], atol=1e-12)
    v = w.traffic.vehicles
    np.testing.assert_array_equal(s.half_extent[1:5, 0], 0.5 * v.length)
    np.testing.assert_array_equal(s.half_extent[1:5, 1], 0.5 * v.width)
    # Walkers: the pedestrian capsules' radius.
    np.testing.assert_allclose(s.half_extent[5:7], 0.25, atol=1e-12)
    np.testing.assert_allclose(s.half_extent[s.index("authored/boxes/walker")], 0.2)
    # The decal is visual only: no actor owns it.
    geom_row = w.actor_table.geom_row
    import mujoco

    decal = mujoco.mj_name2id(w.model, mujoco.mjtObj.mjOBJ_GEOM, "boxes/decal")
    assert decal >= 0 and geom_row[decal] == -1
    col = mujoco.mj_name2id(w.model, mujoco.mjtObj.mjOBJ_GEOM, "boxes/crate_col")
    assert geom_row[col] == crate


def test_npc_velocity_is_speed_along_yaw_and_ids_are_stable(town):
    w, events, scn = town
    s0 = w.actors()
    assert w.actors() is s0  # once per control step
    for _ in range(10):
        _step(w, events, scn)
    s = w.actors()
    assert s is not s0 and s.ids is s0.ids
    assert s.time == pytest.approx(w.time)
    v = w.traffic.vehicles
    rows = slice(1, 5)
    assert (v.speed > 0.5).sum() >= 2
    np.testing.assert_array_equal(s.pos[rows], v.pos)
    np.testing.assert_array_equal(s.speed[rows], v.speed)
    expect = np.column_stack([v.speed * np.cos(v.yaw), v.speed * np.sin(v.yaw)])
    assert np.abs(s.vel[rows, :2] - expect).max() < 1e-9
    assert (s.vel[rows, 2] == 0.0).all()
    p = w.traffic.pedestrians
    np.testing.assert_array_equal(s.pos[5:7], p.pos)
    np.testing.assert_array_equal(s.vel[5:7, :2], p.vel)
    ego = w.ego.state()
    np.testing.assert_array_equal(s.pos[0], ego.position)
    assert s.speed[0] == ego.speed
    with pytest.raises(ValueError):
        s.pos[0, 0] = 1.0  # read-only


def test_authored_walker_velocity_and_where(town):
    w, events, scn = town
    _step(w, events, scn)
    s = w.actors()
    k = s.index("authored/boxes/walker")
    # 1.5 m/s along the frame's x (the path's direction), by finite difference.
    want = 1.5 * np.array([math.cos(YAW), math.sin(YAW)])
    assert np.abs(s.vel[k, :2] - want).max() < 1e-9
    assert s.speed[k] == pytest.approx(1.5, abs=1e-9)
    static = s.where(~s.moving)
    assert static.ids == s.ids[-3:] and static.row.tolist() == [9, 10, 11]
    np.testing.assert_array_equal(static.pos, s.pos[-3:])
    np.testing.assert_array_equal(s.signals.state, w.traffic.signals.states)
    assert len(s.signals.light_ids) == len(w.road_map.traffic_lights) > 0


def test_event_mocap_car_hidden_until_its_trigger():
    from scenarios.event_sheet import demo

    d = demo("Scenario6", n_vehicles=2)
    try:
        w = d.world
        s = w.actors()
        k = s.index("event/Scenario6/car")
        assert (s.owner[k], s.semantic[k], bool(s.moving[k])) == (Owner.EVENT, 10, True)
        np.testing.assert_allclose(s.half_extent[k], [2.25, 0.95], atol=1e-12)
        assert not s.active[k] and s.speed[k] == 0.0  # waiting below the town
        seen = []
        for _ in range(400):
            d.step()
            s = w.actors()
            if s.active[k]:
                seen.append((s.pos[k, :2].copy(), s.vel[k, :2].copy(), s.time))
            if len(seen) >= 5:
                break
        assert len(seen) >= 5, "expected the overtaker to come out"
        (p0, _, t0), (p1, v1, t1) = seen[-2], seen[-1]
        np.testing.assert_allclose(v1, (p1 - p0) / (t1 - t0), atol=1e-9)
        assert np.hypot(*v1) > 1.0
    finally:
        d.world.close()


def test_bev_actors_include_scenario_vehicles_and_walkers(town):
    from sim.bev import world_actors

    w, _, _ = town
    s = w.actors()
    veh, wlk = world_actors(w)
    # Active NPCs, then the event's parked car (4.5 x 1.9 m); no ego.
    npc = np.flatnonzero(s.active[1:5]) + 1
    assert len(veh) == len(npc) + 1
    np.testing.assert_array_equal(veh[: len(npc), :2], s.pos[npc, :2])
    car = s.index("event/Scenario3/car")
    np.testing.assert_allclose(veh[-1], [*s.pos[car, :2], s.yaw[car], 4.5, 1.9])
    # The crowd's walkers, then the event's and the authored walker.
    walkers = [s.index(i) for i in ("event/Scenario3/walker", "authored/boxes/walker")]
    assert len(wlk) == int(s.active[5:7].sum()) + 2
    np.testing.assert_array_equal(wlk[-2:, :2], s.pos[walkers, :2])


def test_declared_and_undeclared_hook_bodies():
    from sim.actors import declare

    def hook(root, road_map):
        b = root.worldbody.add("body", name="thing", mocap="true", pos=[5, 6, 0])
        b.add("geom", name="thing_g", type="box", size=[0.5, 0.25, 0.5], user=[19])
        declare(root, "thing", "event/Custom/thing", Owner.EVENT)
        p = root.worldbody.add("body", name="post", pos=[1, 2, 0], euler=[0, 0, 90])
        p.add("geom", name="post_g", type="box", size=[1.5, 0.1, 1.0], user=[5])

    w = World("Tiny", mjcf_hooks=[hook])
    try:
        s = w.actors()
        assert s.ids == ("ego/0", "event/Custom/thing", "authored/post")
        assert s.owner.tolist() == [Owner.EGO, Owner.EVENT, Owner.AUTHORED]
        assert s.semantic.tolist() == [10, 19, 5]
        assert s.moving.tolist() == [True, True, False]
        np.testing.assert_allclose(s.pos[1], [5, 6, 0], atol=1e-12)
        np.testing.assert_allclose(
            s.half_extent[1:], [[0.5, 0.25], [1.5, 0.1]], atol=1e-12
        )
        np.testing.assert_allclose(s.pos[2], [1, 2, -1.0], atol=1e-12)  # base z
        assert s.yaw[2] == pytest.approx(math.pi / 2, abs=1e-12)
        assert len(s.signals.state) == 0  # no traffic: no signal cycling
        assert w.actors() is s
        w.data.mocap_pos[0] = [7.0, 8.0, 0.0]  # moved by hand between two steps
        s2 = w.actors()
        assert s2 is not s and s2.pos[1].tolist() == [7.0, 8.0, 0.0]
        assert s2.vel[1].tolist() == [0.0, 0.0, 0.0]  # no step yet
    finally:
        w.close()


def test_free_jointed_prop_moves_with_the_physics():
    def hook(root, road_map):
        b = root.worldbody.add("body", name="crate", pos=[8, -6, 1.0])
        b.add("freejoint", name="crate_free")
        b.add("geom", name="crate_g", type="box", size=[0.4, 0.3, 0.3], user=[19])

    w = World("Tiny", mjcf_hooks=[hook])
    try:
        for _ in range(4):  # falling
            w.step_physics(Control(brake=1.0))
        s = w.actors()
        k = s.index("authored/crate")
        assert bool(s.moving[k]) and s.owner[k] == Owner.AUTHORED
        np.testing.assert_allclose(s.half_extent[k], [0.4, 0.3], atol=1e-12)
        b = w.model.body("crate").id
        q = w.model.jnt_qposadr[w.model.body_jntadr[b]]
        v = w.model.jnt_dofadr[w.model.body_jntadr[b]]
        np.testing.assert_array_equal(s.pos[k], w.data.qpos[q : q + 3])
        np.testing.assert_array_equal(s.vel[k], w.data.qvel[v : v + 3])
        assert s.vel[k, 2] < -1.0  # about g * 0.2 s down
    finally:
        w.close()


def test_contact_geoms_name_their_actor(town):
    w, _, _ = town
    tab = w.actor_table
    import mujoco

    g = [
        mujoco.mj_name2id(w.model, mujoco.mjtObj.mjOBJ_GEOM, n)
        for n in ("npc_2_g0", "ev0_scenario3_car_g1", "boxes/crate_col", "ground")
    ]
    rows = tab.rows_of_geoms(g)
    assert [tab.ids[r] if r >= 0 else "" for r in rows] == [
        "traffic/vehicle/2",
        "event/Scenario3/car",
        "authored/boxes/crate",
        "",
    ]


def test_snapshot_pickles_with_its_velocities(town):
    import pickle

    w, _, _ = town
    s = w.actors()
    back = pickle.loads(pickle.dumps(s))
    assert back.ids == s.ids
    np.testing.assert_array_equal(back.vel, s.vel)
    np.testing.assert_array_equal(back.pos, s.pos)


def test_a_park_between_steps_shows_at_once():
    w = World("Tiny", traffic=TrafficConfig(n_vehicles=2, n_pedestrians=0))
    try:
        w.reset(seed=0, spawn=0)
        w.advance([Control(throttle=0.3)])
        s0 = w.actors()
        row = s0.index("traffic/vehicle/0")
        assert bool(s0.active[row])
        w.traffic.vehicles.park(0)  # moves the NPC only at the next step
        s1 = w.actors()
        assert s1 is not s0 and not bool(s1.active[row])
        assert w.actors() is s1  # nothing changed since: cached again
    finally:
        w.close()
