"""``CrossingEvent``: base of the junction events (an NPC crossing the ego's path).

The trigger lies before a junction the route enters (within ``MAX_AHEAD``). The
subclass picks the other movement (``_choose``): an incoming lane and a connector
that crosses the ego's connector. When the trigger fires, the subclass sets the
lights (``_signals``) and an NPC is placed on the other incoming lane so that, at its
desired speed, its front reaches the crossing point ``LEAD`` seconds before the ego's
(the ego assumed at its speed, at least ``EGO_MIN_SPEED``). The NPC then drives
itself (IDM, with the subclass's ``law_abiding``); the event is DONE once it has left
the junction.

``other_actors`` of the configuration, when given, choose the other incoming lane:
the first actor transform that snaps to a suitable lane wins.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from scenarios.events import geometry
from scenarios.events.base import EventNotApplicable, ScenarioEvent
from scenarios.scenario_file import Transform

MAX_AHEAD = 60.0  # [m] from the trigger to the junction entry
EGO_MIN_SPEED = 5.0  # [m/s] assumed for timing when the ego is slower
LEAD = 0.8  # [s] the NPC reaches the crossing this much before the ego


class CrossingEvent(ScenarioEvent):
    """Base of DoubleGreen, Scenario4 and Scenario7 (see the module docstring).

    Attributes:
        entry: the ego's ``geometry.JunctionEntry``.
        other_lane: the NPC's incoming lane; other_connector: its connector.
        exit_lane: the lane after the NPC's connector.
        ego_light, other_light: light ids of the two approaches (-1: none).
        s_ego_cross: route arc length of the crossing point [m].
        s_other_cross: arc length of the crossing on the NPC's connector [m].
    """

    needs_signal: ClassVar[bool] = False
    law_abiding: ClassVar[bool] = True
    hold: ClassVar[float] = 15.0  # [s] light overrides last this long

    def _plan(self) -> None:
        rm = self.road_map
        entries = [
            e
            for e in geometry.junction_entries(self.route, rm)
            if 0.0 < e.s - self.s_trigger <= MAX_AHEAD
        ]
        if not entries:
            raise EventNotApplicable(
                f"{self.name}: expected a junction within {MAX_AHEAD:.0f} m after the "
                "trigger"
            )
        self.entry = e = entries[0]
        self.ego_light = geometry.light_of(rm, e.incoming)
        if self.needs_signal and self.ego_light < 0:
            raise EventNotApplicable(f"{self.name}: the junction has no lights")
        options = [
            (lane, c)
            for lane in geometry.incoming(rm, e.junction)
            if lane != e.incoming
            for c in rm.lanes[lane].successors
            if rm.lanes[c].junction_id == e.junction
            and geometry.conflicts(rm, e.connector, c)
            and self._suits(lane, c)
        ]
        if not options:
            raise EventNotApplicable(f"{self.name}: no suitable crossing movement")
        options = self._prefer_actors(options)
        self.other_lane, self.other_connector = options[0]
        self.other_light = geometry.light_of(rm, self.other_lane)
        self.exit_lane = int(rm.lanes[self.other_connector].successors[0])
        s_e, s_o, _ = geometry.crossing(rm, e.connector, self.other_connector)
        self.s_ego_cross = e.s + s_e
        self.s_other_cross = s_o

    def _suits(self, lane: int, connector: int) -> bool:
        """Whether the movement ``lane -> connector`` fits this event."""
        return True

    def _prefer_actors(self, options: list[tuple[int, int]]) -> list[tuple[int, int]]:
        want = []
        for side in ("left", "right", "front"):
            for tf in self.config.actors(side):
                lane, _, r = self.road_map.locate(np.array([tf.x, tf.y]), tf.yaw_rad)
                if abs(r) < 3.0:
                    want.append(lane)
        ranked = [o for w in want for o in options if o[0] == w]
        return ranked + [o for o in options if o not in ranked]

    def other_actor_transforms(self) -> dict[str, list[Transform]]:
        """Where the NPC comes from, as scenario-file ``other_actors``."""
        ln = self.road_map.lanes[self.other_lane]
        s = max(ln.length - 15.0, 0.5 * ln.length)
        p = ln.position_at(s)
        side = geometry.side_of(
            float(self.route.yaw[self.entry.k]), self.route.points[self.entry.k], p
        )
        yaw = float(np.degrees(ln.heading_at(s)))
        return {side: [Transform(*map(float, p), yaw=yaw)]}

    def showcase_time(self) -> float | None:
        """Half a second after the NPC entered the junction."""
        crossed = getattr(self, "crossed_on", None)
        return crossed[0][0] + 0.5 if crossed else None

    # ------------------------------------------------------------------ run
    def _signals(self, world, t: float) -> None:
        """Set the light overrides at the trigger."""

    def _start(self, world, t: float, ego) -> None:
        veh = self._vehicles(world)
        self._signals(world, t)
        ln = self.road_map.lanes[self.other_lane]
        v_e = max(float(ego.speed), EGO_MIN_SPEED)
        t_e = max(self.s_ego_cross - self.s_fired - 2.45, 0.0) / v_e
        i = self.take_vehicle(world, ego, self.other_lane, ln.length - 20.0)
        v_n = self.desired_speed(world, i, self.other_lane)
        v_c = min(v_n, self.desired_speed(world, i, self.other_connector))
        t_conn = self.s_other_cross / v_c
        d_in = v_n * max(t_e - LEAD - t_conn, 0.0) + 0.5 * veh.length[i]
        s = float(np.clip(ln.length - d_in, 0.5 * veh.length[i], ln.length - 0.1))
        veh.law_abiding[i] = self.law_abiding
        self.place_vehicle(
            world, self.other_lane, s, v_n, (self.other_connector, self.exit_lane)
        )
        self.clear_lane(world, self.other_lane, s, ln.length + 1.0)
        self.t_expected = t + t_e
        self.crossed_on: list[tuple[float, int]] = []  # (t, light state) at the line

    def _act(self, world, t: float, ego) -> dict[str, np.ndarray]:
        veh = world.traffic.vehicles
        i = self.vehicle
        lane = int(veh.lane[i])
        if lane == self.other_connector and not self.crossed_on:
            st = world.traffic.signals.states
            light = int(st[self.other_light]) if self.other_light >= 0 else -1
            self.crossed_on.append((t, light))
        left = lane == self.exit_lane and veh.s[i] > 0.5 * veh.length[i]
        if left or not veh.active[i]:
            self.finish(world)
        return {}
