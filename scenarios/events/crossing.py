"""``CrossingEvent``: base of the junction events (an NPC crossing the ego's path).

The trigger lies before a junction the route enters (within ``MAX_AHEAD``). The
subclass picks the other movement (``_choose``): an incoming lane and a connector
that crosses the ego's connector. When the trigger fires, the subclass sets the
lights (``_signals``) and an NPC is placed on the other incoming lane so that, at its
desired speed, its front reaches the crossing point ``LEAD`` seconds before the ego's
(the ego assumed at its speed, at least ``EGO_MIN_SPEED``). The NPC then drives
itself (IDM, with the subclass's ``law_abiding``); the event is DONE once it has left
the junction (or at the ``timeout``).

Two rules keep a mistimed crossing from locking the junction (an NPC and the ego
stopped nose to side in each other's way, each yielding to the other for ever):

* late NPC: while the ego's front is past its junction entry and its rear not yet
  past the crossing point, an NPC that has not reached its stop line (and can still
  stop there, at most ``HOLD_DECEL``) is braked to wait at the line; it goes on,
  under IDM, once the ego has passed.
* clean-up (CARLA's scenarios destroy their actors when they end): an NPC still
  standing inside the junction when the event ends is removed (parked out of
  sight), not handed back to the traffic script where it stands.

``other_actors`` of the configuration, when given, choose the other incoming lane:
the first actor transform that snaps to a suitable lane wins.

Subclass knobs: ``needs_signal`` / ``no_signal`` (junctions with or without lights
only), ``law_abiding`` (the NPC's rules), ``npc_speed`` (the NPC's IDM desired speed
during the event, its own speed factor restored at the end), ``hold`` (light
overrides), ``_suits`` (which movement) and ``_conflicts`` (crossing paths by
default; Scenario9 adds merging ones).
"""

from __future__ import annotations

import logging
from typing import ClassVar

import numpy as np

from scenarios.events import geometry
from scenarios.events.base import EventNotApplicable, ScenarioEvent
from scenarios.scenario_file import Transform
from sim import car_constants as car

log = logging.getLogger(__name__)

MAX_AHEAD = 60.0  # [m] from the trigger to the junction entry
EGO_MIN_SPEED = 5.0  # [m/s] assumed for timing when the ego is slower
LEAD = 0.8  # [s] the NPC reaches the crossing this much before the ego
HOLD_DECEL = 6.0  # [m/s^2] a late NPC is held at its line if it can stop this hard
LINE_MARGIN = 0.5  # [m] the held NPC's front stops this far before its line
STUCK_SPEED = 0.5  # [m/s] an NPC slower than this in the junction at the end: removed


class CrossingEvent(ScenarioEvent):
    """Base of the junction events (DoubleGreen, Scenario4, 7, 8, 9 and 10).

    Attributes:
        entry: the ego's ``geometry.JunctionEntry``.
        other_lane: the NPC's incoming lane; other_connector: its connector.
        exit_lane: the lane after the NPC's connector.
        ego_light, other_light: light ids of the two approaches (-1: none).
        s_ego_cross: route arc length of the crossing point [m].
        s_other_cross: arc length of the crossing on the NPC's connector [m].
    """

    needs_signal: ClassVar[bool] = False
    no_signal: ClassVar[bool] = False  # only at junctions without lights
    law_abiding: ClassVar[bool] = True
    npc_speed: ClassVar[float | None] = None  # [m/s] None: the IDM desired speed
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
        if self.no_signal and self.ego_light >= 0:
            raise EventNotApplicable(f"{self.name}: the junction has lights")
        options = [
            (lane, c)
            for lane in geometry.incoming(rm, e.junction)
            if lane != e.incoming
            for c in rm.lanes[lane].successors
            if rm.lanes[c].junction_id == e.junction
            and self._conflicts(e.connector, c)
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

    def _conflicts(self, ego_connector: int, connector: int) -> bool:
        """Whether the NPC's connector is in the ego's way (default: they cross)."""
        return geometry.conflicts(self.road_map, ego_connector, connector)

    def _approach_turn(self, lane: int) -> float:
        """Heading of incoming ``lane``'s end relative to the ego's incoming [rad].

        ``pi`` (either sign): oncoming; about ``-pi/2``: from the ego's left;
        about ``+pi/2``: from its right (headings counter-clockwise).
        """
        a, inc = self.road_map.lanes[lane], self.road_map.lanes[self.entry.incoming]
        dh = a.heading_at(a.length) - inc.heading_at(inc.length)
        return float((dh + np.pi) % (2 * np.pi) - np.pi)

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
        t_e = max(self.s_ego_cross - self.s_fired - car.HALF_LENGTH, 0.0) / v_e
        i = self.take_vehicle(world, ego, self.other_lane, ln.length - 20.0)
        self._factor = float(veh.factor[i])
        if self.npc_speed is not None:  # drive at the scenario's speed (IDM v0)
            v0 = float(veh.v0_lane[self.other_lane])
            veh.factor[i] = self.npc_speed / max(v0, 0.1)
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
        self.held = False  # a late NPC waiting at its line for the ego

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
        a = self._late_hold(veh, i, lane)
        return {} if a is None else {self.name_of(world, i): np.array([a])}

    def _ego_committed(self) -> bool:
        """The ego's front is in the junction and its rear not past the crossing."""
        front = self.s_ego + car.HALF_LENGTH
        return front > self.entry.s and self.s_ego - car.HALF_LENGTH < self.s_ego_cross

    def _late_hold(self, veh, i: int, lane: int) -> float | None:
        """Braking [m/s^2] that holds a late NPC at its line, or None (IDM drives)."""
        if lane != self.other_lane or not self._ego_committed():
            self.held = False
            return None
        ln = self.road_map.lanes[self.other_lane]
        d = ln.length - float(veh.s[i]) - 0.5 * float(veh.length[i]) - LINE_MARGIN
        v = float(veh.speed[i])
        if not self.held and (d <= 0.0 or v * v > 2.0 * HOLD_DECEL * d):
            return None  # too close to stop: it crosses (the ego must cope)
        self.held = True
        if v < 1e-3:
            return 0.0
        return -min(v * v / (2.0 * max(d, 0.05)), 8.0)

    def finish(self, world) -> None:
        """DONE; an NPC still standing inside the junction is removed (clean-up)."""
        i = self.vehicle
        if i >= 0 and world.traffic is not None:
            veh = world.traffic.vehicles
            inside = int(veh.lane[i]) == self.other_connector
            if veh.active[i] and inside and float(veh.speed[i]) < STUCK_SPEED:
                log.info("%s: NPC %d stuck in the junction: removed", self.name, i)
                veh.park(i)
            if self.npc_speed is not None and hasattr(self, "_factor"):
                self.set_speed_factor(world, i, self._factor)
        super().finish(world)
