"""Crossing events never lock the junction: a late NPC waits at its line, and an
NPC left standing inside the junction when the event ends is removed.

Staged on the demo route in Tiny (``event_sheet.demo``): the ego drives straight
through the signalised junction at 7 m/s ignoring everything.
"""

import numpy as np
import pytest

from scenarios.event_sheet import demo
from scenarios.events import EventState
from scenarios.events.crossing import LINE_MARGIN
from sim.car_constants import HALF_LENGTH as EGO_HALF_LENGTH


@pytest.mark.parametrize("name", ["DoubleGreen", "Scenario7"])
def test_a_late_npc_waits_at_its_line_until_the_ego_has_passed(name):
    d = demo(name)
    w, ev = d.world, d.event
    veh = w.traffic.vehicles
    try:
        while ev.state == EventState.WAITING:
            d.step()
        i = ev.vehicle
        ln = ev.road_map.lanes[ev.other_lane]
        half = 0.5 * float(veh.length[i])
        path = (ev.other_connector, ev.exit_lane)
        # Late: out of the way until the ego's front is in the junction, then 12 m
        # before its line at 7 m/s (a stop needs ~2.1 m/s^2 < HOLD_DECEL).
        veh.place(i, ev.other_lane, ln.length - 60.0, speed=0.0, path=path)
        while not ev._ego_committed():
            actions = d.events.step(w)
            actions[veh.names[i]] = np.array([0.0])  # waits there
            w.advance([d.driver(w.ego.state())], actions)
        veh.place(i, ev.other_lane, ln.length - 12.0 - half, speed=7.0, path=path)
        front_gap, held_v, t_passed, t_entered = [], [], None, None
        for _ in range(int(30.0 / w.config.control_dt)):
            d.step()
            if ev.state == EventState.DONE:
                break
            lane, s = int(veh.lane[i]), float(veh.s[i])
            passed = ev.s_ego - EGO_HALF_LENGTH >= ev.s_ego_cross
            if t_passed is None and passed:
                t_passed = w.time
            if lane == ev.other_lane and ev._ego_committed():
                front_gap.append(ln.length - s - half)
                held_v.append(float(veh.speed[i]))
            if t_entered is None and lane == ev.other_connector:
                t_entered = w.time
        assert t_passed is not None and t_entered is not None
        assert t_entered > t_passed  # the NPC crossed only after the ego
        assert min(front_gap) > 0.0  # never over its line while the ego crossed
        assert min(front_gap) == pytest.approx(LINE_MARGIN, abs=0.6)
        assert min(held_v) < 2.0  # it braked from 7 m/s to wait there
        assert ev.state == EventState.DONE  # ... and then left the junction
    finally:
        w.close()


def _finish_with_npc_in_junction(speed: float):
    """DoubleGreen triggered, its NPC put on the crossing connector at ``speed``,
    then the event finished: returns (world, event, vehicles, npc index)."""
    d = demo("DoubleGreen")
    w, ev = d.world, d.event
    veh = w.traffic.vehicles
    while ev.state == EventState.WAITING:
        d.step()
    i = ev.vehicle
    veh.place(i, ev.other_connector, 3.0, speed=speed, path=(ev.exit_lane,))
    ev.finish(w)
    return w, ev, veh, i


def test_an_npc_standing_in_the_junction_at_the_end_is_removed():
    w, ev, veh, i = _finish_with_npc_in_junction(speed=0.0)
    try:
        assert ev.state == EventState.DONE
        assert not veh.active[i]  # removed, not handed back where it stands
        assert i not in ev._taken
    finally:
        w.close()


def test_a_moving_npc_in_the_junction_at_the_end_is_handed_back():
    w, ev, veh, i = _finish_with_npc_in_junction(speed=4.0)
    try:
        assert veh.active[i]
        assert np.isclose(veh.speed[i], 4.0)
        assert bool(veh.law_abiding[i]) == bool(w.traffic.config.law_abiding)
    finally:
        w.close()


def test_a_held_green_is_handed_back_through_yellow_not_straight_to_red():
    d = demo("DoubleGreen")
    w, ev = d.world, d.event
    sig = w.traffic.signals
    dt = w.config.control_dt
    try:
        while ev.state == EventState.WAITING:
            d.step()
        t_end = ev.t_trigger + ev.hold
        states = []
        while w.time < t_end + sig.timing.yellow + 2.0:
            d.step()
            states.append((w.time, int(sig.states[ev.ego_light])))
        t = np.array([s[0] for s in states])
        st = np.array([s[1] for s in states])
        held = t < t_end - dt
        assert (st[held] == 2).all()  # green for the whole hold
        # Every change after the hold is green -> yellow -> red (never green -> red).
        for a, b in zip(st[:-1], st[1:], strict=True):
            assert not (a == 2 and b == 0)
        after = st[t >= t_end + dt]
        assert (after == 0).any()  # seed 0: the plan is red by then
        k = int(np.flatnonzero(after == 0)[0])  # ... and 3 s of yellow came first
        yellow_s = (after[:k] == 1).sum() * dt
        assert yellow_s == pytest.approx(sig.timing.yellow, abs=2 * dt)
    finally:
        w.close()
