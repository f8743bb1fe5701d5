"""Scenario3's parked car stands beyond the rightmost lane, never in a lane.

On town05_long route 25 several Scenario3 triggers lie on the left lane of a
two-lane road; the car used to be parked half a lane right of the ego's lane, i.e.
in the middle of the right lane (the expert, blind to props, drove into it).
"""

import numpy as np

from scenarios import scenario_file
from scenarios.events import registry
from scenarios.events.base import EventNotApplicable
from scenarios.events.object_crossing import CAR_OFFSET
from scenarios.events.props import CAR_SIZE
from scenarios.events.runner import match
from scenarios.routes import planner, suites


def test_the_parked_car_is_clear_of_every_lane_on_a_two_lane_road():
    route = suites.load("town05_long").routes[9]  # route id 25
    dense = planner.plan_route(route)
    rm = planner.road_map_for(route.town)
    cls = registry.load("Scenario3")
    seen_two_lane = 0
    for cfg in scenario_file.resolve("all", route.town):
        k = match(dense, cfg) if cfg.type == "Scenario3" else -1
        if k < 0:
            continue
        try:
            ev = cls(cfg, dense, k, rm, np.random.default_rng(0))
        except EventNotApplicable:
            continue
        ego_lane = rm.lanes[ev.lane]
        seen_two_lane += ego_lane.right >= 0
        # Signed lateral offsets of the car centre from every lane centre line.
        for ln in rm.lanes:
            if ln.junction_id >= 0:
                continue
            s, r = ln.local_coordinates(ev.car_xyz[None, :2])
            if not 0.0 <= float(s[0]) <= ln.length:
                continue
            if abs(float(ev.car_xyz[2]) - float(ln.position_at(float(s[0]))[2])) > 2:
                continue  # another level (a bridge above or below)
            clear = abs(float(r[0])) - 0.5 * ln.width - 0.5 * CAR_SIZE[1]
            assert clear >= CAR_OFFSET - 0.4 - 0.05, (k, ln.id, clear)
    assert seen_two_lane >= 3
