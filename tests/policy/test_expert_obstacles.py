"""The expert brakes for every actor of the world's snapshot, whoever owns it.

Tiny, lane 3 (straight east, s 30 -> 100 m): an authored 0.6 m warning triangle
standing in the lane at s 65 m; an authored walker crossing the lane at s 65 m
when the ego comes within 22 m; Scenario3's walker (an event actor) on its demo
route; Scenario6's overtaking car (an event mocap car driving into the ego's
lane). Stop distances are bumper to footprint along the lane [m].
"""

import json
import math

import numpy as np
import pytest

from policy.expert import ExpertConfig
from policy.expert.overtake import OvertakeConfig
from policy.expert.rollout import drive_route
from scenarios.authoring.loader import load_scenario
from scenarios.event_sheet import demo_config, demo_route
from scenarios.events import ScenarioEvents
from scenarios.routes import planner
from sim import car_constants as cc
from sim.traffic import TrafficConfig
from sim.world import World

HALF_L = 0.5 * cc.LENGTH
NO_PASSING = ExpertConfig(overtake=OvertakeConfig(enabled=False))
S_OBJ = 65.0  # [m] along lane 3


def _authored(tmp_path, name: str, body: str, actors: list) -> object:
    """An authored scenario placed on Tiny's lane 3 at ``S_OBJ`` (x along the lane)."""
    from scenarios.routes.planner import planner_for

    lane = planner_for("Tiny").road_map.lanes[3]
    p = lane.position_at(S_OBJ)
    meta = {
        "name": name,
        "description": "expert test",
        "town": "Tiny",
        "placement": {
            "x": float(p[0]),
            "y": float(p[1]),
            "yaw": math.degrees(lane.heading_at(S_OBJ)),
        },
        "actors": actors,
    }
    xml = (
        f'<mujoco model="{name}"><custom><text name="mjtown" '
        f"data='{json.dumps(meta)}'/></custom><worldbody>{body}</worldbody></mujoco>"
    )
    path = tmp_path / f"{name}.xml"
    path.write_text(xml, encoding="utf-8")
    return load_scenario(path)


def _lane_s(w, lane_id=3) -> float:
    s, _ = w.road_map.lanes[lane_id].local_coordinates(w.ego.state().position[:2])
    return float(s)


def _drive_authored(scn, config, max_time):
    w = World(
        "Tiny",
        traffic=TrafficConfig(n_vehicles=1, n_pedestrians=1),
        mjcf_hooks=[scn.mjcf_hook],
    )
    try:
        lane = w.road_map.lanes[3]
        route = planner.GlobalRoutePlanner(w.road_map).plan(
            [lane.position_at(30.0), lane.position_at(100.0)]
        )
        rows = []

        def setup(world):
            world.traffic.vehicles.park(0)
            world.traffic.pedestrians.park(0)
            scn.setup(world)

        def move(step, world):
            scn.step(world, world.time, world.ego.state())

        def log(step, agent, world):
            rows.append((_lane_s(world), world.ego.state().speed, agent.hazard_ids))

        res = drive_route(
            w,
            route,
            setup=setup,
            callback=log,
            npc_actions=move,
            max_time=max_time,
            config=config,
        )
        positions = scn.actor_positions(w)
    finally:
        w.close()
    return res, rows, positions


def test_stops_for_an_authored_prop_in_its_lane(tmp_path):
    scn = _authored(
        tmp_path,
        "tri",
        '<geom name="triangle" class="static" type="box" size="0.3 0.3 0.3" '
        'pos="0 0 0.3"/>',
        [],
    )
    res, rows, _ = _drive_authored(scn, NO_PASSING, 15.0)
    s = np.array([r[0] for r in rows])
    v = np.array([r[1] for r in rows])
    gap = (S_OBJ - 0.3) - (s + HALF_L)
    assert res.collisions == ()
    # A static prop counts from STANDOFF (4 m) beyond the range: stops ~10 m back.
    assert abs(v[-1]) < 0.1 and 6.0 < gap[-1] < 12.0 and gap.min() > 6.0
    assert rows[-1][2][0] == "authored/tri/triangle"


def test_passes_an_authored_prop_by_the_opposite_lane(tmp_path):
    scn = _authored(
        tmp_path,
        "crate",
        '<geom name="crate" class="static" type="box" size="1.0 0.6 0.5" '
        'pos="0 0 0.5"/>',
        [],
    )
    res, rows, _ = _drive_authored(scn, ExpertConfig(), 30.0)
    s = np.array([r[0] for r in rows])
    assert res.collisions == ()
    assert s.max() > S_OBJ + 10.0  # passed it


def test_stops_for_an_authored_walker_crossing(tmp_path):
    scn = _authored(
        tmp_path,
        "cross",
        '<body name="walker" childclass="person">'
        '<geom name="torso" type="capsule" size="0.2 0.45" pos="0 0 1.05"/></body>',
        [
            {
                "body": "walker",
                "path": [[0.0, 6.0], [0.0, -6.0]],
                "speed": 1.4,
                "trigger": {"distance": 22.0, "point": [0.0, 0.0]},
            }
        ],
    )
    res, rows, _ = _drive_authored(scn, NO_PASSING, 25.0)
    s = np.array([r[0] for r in rows])
    v = np.array([r[1] for r in rows])
    seen = np.array([r[2][1].startswith("authored/cross") for r in rows])
    assert res.collisions == ()
    assert seen.any()
    k = int(np.flatnonzero(seen)[0])
    stop = k + int(np.argmax(v[k:] < 0.1))
    assert v[stop] < 0.1  # stood while the walker crossed
    gap = (S_OBJ - 0.2) - (s[stop] + HALF_L)
    assert 1.0 < gap < 12.0
    assert s.max() > S_OBJ + 10.0  # went on once it had crossed


def _drive_event(name: str, n_vehicles: int, max_time: float):
    route = demo_route(name)
    events = ScenarioEvents.build(
        route, [demo_config(name, route)], "Tiny", np.random.default_rng(0)
    )
    w = World(
        "Tiny",
        traffic=TrafficConfig(n_vehicles=n_vehicles, n_pedestrians=0),
        mjcf_hooks=events.mjcf_hooks,
    )
    rows = []
    try:
        res = drive_route(
            w,
            route,
            setup=events.setup,
            callback=lambda step, agent, world: rows.append(
                (world.ego.state().speed, agent.hazard_ids, agent.scene.snap)
            ),
            npc_actions=lambda step, world: events.step(world),
            max_time=max_time,
        )
    finally:
        w.close()
    return res, rows


def test_stops_for_the_scenario3_walker():
    res, rows = _drive_event("Scenario3", 0, 12.0)
    seen = np.array([r[1][1] == "event/Scenario3/walker" for r in rows])
    v = np.array([r[0] for r in rows])
    assert res.collisions == ()
    assert seen.sum() >= 5
    k = int(np.flatnonzero(seen)[0])
    snap = rows[k][2]
    ego, walker = snap.pos[snap.index("ego/0")], snap.pos[snap.index(rows[k][1][1])]
    # Seen crossing ahead (the demo route runs west), then braked to walking pace.
    assert 5.0 < ego[0] - walker[0] < 20.0
    assert v[k:].min() < 1.5
    end = rows[-1][2]
    assert end.pos[end.index("ego/0"), 0] < walker[0] - 10.0  # went on past it


def test_brakes_for_the_scenario6_overtaker():
    res, rows = _drive_event("Scenario6", 2, 40.0)
    seen = np.array([r[1][0] == "event/Scenario6/car" for r in rows])
    assert seen.sum() >= 5
    assert res.collisions == ()


@pytest.mark.parametrize("rule", ["route", "tf"])
def test_config_rules_accepted(rule):
    from policy.expert.config import VehicleRuleConfig

    assert ExpertConfig(vehicles=VehicleRuleConfig(rule=rule)).vehicles.rule == rule
    with pytest.raises(ValueError, match="vehicles.rule"):
        VehicleRuleConfig(rule="cone")


def test_box_distance_to_oriented_boxes():
    from policy.expert.hazards.scene import box_distance

    pts = np.array([[0.0, 0.0], [3.0, 0.0], [0.0, 2.0], [3.0, 2.0]])
    pos = np.array([[0.0, 0.0], [0.0, 0.0]])
    yaw = np.array([0.0, math.pi / 2])
    half = np.array([[2.0, 1.0], [2.0, 1.0]])
    d = box_distance(pts, pos, yaw, half)
    # Box 0 along x: inside, 1 m beyond its end, on its side, at a corner's
    # diagonal; box 1 (turned 90 deg): 2 m beyond its side, on its end.
    np.testing.assert_allclose(d[0], [0.0, 1.0, 1.0, math.sqrt(2.0)], atol=1e-12)
    np.testing.assert_allclose(d[1], [0.0, 2.0, 0.0, 2.0], atol=1e-12)
