"""docs/extending.md "Add a scenario event", followed: a toy event registered,
placed in a scenario JSON, matched to a Tiny route and triggered by the ego."""

from __future__ import annotations

import json

import numpy as np
import pytest

from scenarios import scenario_file
from scenarios.authoring import lint
from scenarios.event_sheet import RouteFollower, demo_route
from scenarios.events import (
    EventNotApplicable,
    EventState,
    ScenarioEvent,
    ScenarioEvents,
    register_event,
    registry,
)
from sim.types import Control, Pose2D
from sim.world import World

HOLD = 1.5  # [s] the toy event brakes the ego this long
TRIGGER_S = 30.0  # [m] along the route


class ToyBrake(ScenarioEvent):
    """A toy event: at the trigger, the ego's brakes are applied for ``HOLD``."""

    name = "ToyBrake"
    description = "the ego's brakes are applied for 1.5 s"
    infractions_tested = ()
    timeout = 5.0

    def _plan(self) -> None:
        if self.route.s_cum[-1] - self.s_trigger < 20.0:
            raise EventNotApplicable(f"{self.name}: expected 20 m after the trigger")

    def _start(self, world, t: float, ego) -> None:
        self.t_start = t

    def _act(self, world, t: float, ego) -> dict[str, np.ndarray]:
        if t - self.t_start >= HOLD:
            self.finish(world)
        return {}  # no NPC actions

    def change_control(self, control: Control) -> Control:
        if self.state in (EventState.TRIGGERED, EventState.RUNNING):
            return Control(steer=control.steer, throttle=0.0, brake=1.0)
        return control


@pytest.fixture
def toy_event():
    register_event(ToyBrake)
    yield ToyBrake
    registry.EVENTS.pop(ToyBrake.name)


def _scenario_json(path, route, s: float) -> None:
    k = int(np.searchsorted(route.s_cum, s))
    x, y, z = (round(float(v), 3) for v in route.points[k])
    yaw = round(float(np.degrees(route.yaw[k])), 2)
    doc = {
        "available_scenarios": [
            {
                "Tiny": [
                    {
                        "scenario_type": "ToyBrake",
                        "available_event_configurations": [
                            {
                                "transform": {
                                    "x": x, "y": y, "z": z, "yaw": yaw, "pitch": 0.0
                                }
                            }
                        ],
                    }
                ]
            }
        ]
    }  # fmt: skip
    path.write_text(json.dumps(doc, indent=2))


def test_a_toy_event_follows_the_recipe(toy_event, tmp_path):
    route = demo_route()
    path = tmp_path / "toy.json"
    _scenario_json(path, route, TRIGGER_S)
    # The checker knows the registered type, and the trigger lies on a lane.
    assert lint.check(path) == []
    configs = scenario_file.resolve(path, "Tiny")
    assert [c.type for c in configs] == ["ToyBrake"]
    events = ScenarioEvents.build(route, configs, "Tiny", np.random.default_rng(0))
    (ev,) = events.events
    assert isinstance(ev, ToyBrake)
    assert ev.s_trigger == pytest.approx(TRIGGER_S, abs=1.0)

    world = World("Tiny", mjcf_hooks=events.mjcf_hooks)
    p, yaw = route.points[0], float(route.yaw[0])
    world.reset(seed=0, spawn=Pose2D(float(p[0]), float(p[1]), yaw, float(p[2])))
    events.setup(world)
    driver = RouteFollower(route)
    dt = world.config.control_dt
    rec = []
    for _ in range(int(15.0 / dt)):
        t = world.time
        actions = events.step(world)
        control = events.change_control(driver(world.ego.state()))
        world.advance([control], actions)
        rec.append((t, int(ev.state), control.brake, world.ego.state().speed))
        if ev.state == EventState.DONE:
            break
    world.close()
    t, state, brake, speed = (np.array(c) for c in zip(*rec, strict=True))
    braking = (state == EventState.TRIGGERED) | (state == EventState.RUNNING)
    k0 = int(np.flatnonzero(braking)[0])
    # Fired on the step the ego's route distance reached the trigger (at ~7 m/s).
    assert 0.0 <= ev.s_fired - ev.s_trigger <= 7.5 * dt + 0.05
    assert ev.t_trigger == pytest.approx(t[k0])
    assert speed[k0 - 1] > 6.0
    # Full brake on every step while it runs, for HOLD seconds, then DONE.
    assert np.all(brake[braking] == 1.0)
    assert np.all(brake[:k0] < 1.0)
    assert braking.sum() * dt == pytest.approx(HOLD + dt, abs=1e-6)
    assert state[-1] == EventState.DONE
    # The ego slowed down hard: 7.0 -> 0.2 m/s in the 1.55 s.
    assert speed[-1] < 1.0
