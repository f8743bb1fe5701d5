"""``ExpertAgent``: TransFuser's privileged autopilot (REFERENCE.md §2.4) on mjtown.

Per step (20 Hz):

1. Targets: the near target from ``RoutePlanner(4.0, 50)`` on the dense route, the
   far target (and the command) from ``RoutePlanner(7.5, 25.0)`` on the downsampled
   plan. ``angle`` is the bearing of a target in degrees, positive to the right.
2. Steer ``= clip(turnPID(angle_near / 90), -1, 1)`` rounded to 3 decimals (gains
   1.25 / 0.75 / 0.3, n 40); positive steers right, as ``sim.types.Control``.
3. Target speed 7 m/s; 4 m/s if ``|angle_far| > 45`` or ``|angle_near| > 5`` deg;
   0 if any hazard. Throttle ``= clip(speedPID(clip(target - v, 0, 0.25)), 0,
   0.75)`` (gains 5 / 0.5 / 1, n 40). Braking for a hazard: throttle 0, steer x 0.5,
   brake 1.
4. Hazards (``hazards``), each with its flag: vehicles, pedestrians, red or yellow
   lights, stop signs.

Additions to TF21 (documented, each switchable in ``ExpertConfig``):

* ``vehicle_rule="route"`` (default): TF's range ``s1 = max(10, 3 |v|)`` from the
  ego centre, but a vehicle counts if its footprint enters the route corridor
  (ego half-width + ``corridor_margin``) ahead of the ego instead of TF's angle
  cone, which also brakes for oncoming and adjacent-lane cars on our narrower
  roads. ``"tf"`` is TF's cone alone.
* Pedestrians: TF's segment test, plus the corridor test on the walker's position
  now and 1 s ahead within ``s1`` (TF never sees a standing walker).
* Lights: the light of the route's next stop line, while the ego's front is
  before the line and within ``light_range``; red always, yellow unless the line
  is within braking distance (then the ego commits and goes on). TF brakes once
  inside the light's trigger volume at the line; here the expert approaches a
  stop point ``light_gap`` before the line at most ``sqrt(2 a d)`` fast and brakes
  fully there. ``is_red_light_present`` is set during the approach too.
* Stop signs: approach at most ``sqrt(2 a d)`` to the trigger box, full stop with
  the front in the box until ``v < 0.1 m/s``, then that sign is ignored until it no
  longer affects the ego (TF's "affected": ego or 20 1-m route points ahead in
  the box).
* ``overspeed_brake``: a gentle brake when more than 0.5 m/s over the target (our
  car coasts at ~0.6 m/s^2; CARLA's vehicles lose speed faster), so the 4 m/s in
  turns is reached. 0 restores TF.
* Junction yield: before entering a junction the expert yields to NPCs that
  occupy or hold a grant for a connector crossing its own (the NPCs' admission
  rule does not know the ego); stop points use the NPCs' setback, which keeps
  the front corners clear of crossing connectors.
* Creep (never deadlock, after TF22): stopped > ``creep_after`` s for a vehicle
  hazard only, that vehicle itself stopped and not held by a light, the expert
  ignores vehicle hazards and creeps at ``creep_speed`` while a ``creep_box``
  ahead of its front bumper is clear of vehicles and pedestrians (full brake
  otherwise); creeping ends when the normal rules see no vehicle, the blocking
  vehicle moves, or after ``creep_max`` s.
* Overtaking (``overtake``): a stopped or crawling vehicle that blocks the lane
  (not at a junction, not in a queue) is passed by the neighbour lane, or by the
  opposite lane when it is clear long enough, after ``overtake.wait`` s.
* Lane changes: the dense route's sideways jump is spread over the
  ``lane_change_length`` before it (``smooth_lane_changes``) for steering.
* Route recovery: the planners' ``catch_up`` and a route localisation that
  searches the whole route when the ego is far from its window.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from leaderboard.agents import AutonomousAgent, Track
from policy.expert import hazards as H
from policy.expert.controllers import (
    SPEED_GAINS,
    TURN_GAINS,
    PIDController,
    PIDGains,
)
from policy.expert.overtake import OvertakeConfig, Overtaker
from policy.expert.planner import (
    FAR_PLANNER,
    NEAR_PLANNER,
    RoutePlanner,
    smooth_lane_changes,
)
from sim import car_constants as cc
from sim.types import Control

GREEN = 2
YELLOW = 1


@dataclass(frozen=True)
class ExpertConfig:
    """Tunables of the expert (defaults: TF21's numbers plus the additions).

    Attributes:
        cruise_speed, turn_speed: target speeds [m/s].
        turn_far_angle, turn_near_angle: slow down above these bearings [deg].
        near_planner, far_planner: ``(min_distance, max_distance)`` [m].
        turn_gains, speed_gains: PID gains.
        max_throttle: throttle cap; clip_delta: speed-error cap [m/s].
        brake_steer_damping: steer factor while braking.
        steer_noise: std of execution noise added to the applied steer (TF 0.01;
            0 here for deterministic runs); drawn from ``seed``.
        seed: seed of the noise generator.
        vehicle_rule: "route" or "tf" (module docstring).
        vehicle_min_range [m], vehicle_speed_gain [s]: ``s1 = max(min, gain |v|)``.
        corridor_margin: corridor half-width beyond the ego half-width [m].
        ped_radius: pedestrian footprint radius [m].
        light_range: lights are obeyed this far ahead of the front [m].
        brake_decel: braking deceleration assumed by the yellow rule [m/s^2].
        stop_sign_range: signs farther than this from the ego are ignored [m].
        stop_lookahead: TF's route points ahead for "affected" [1 m points].
        stop_speed: a full stop is slower than this [m/s].
        stop_approach_decel: approach profile to a stop box [m/s^2].
        stop_min_approach: approach speed floor [m/s].
        stop_point_tolerance: full brake this close to a stop point [m].
        stop_profile_brake: brake gain per m/s over an approach profile.
        light_gap: the front stops this far before a stop line [m].
        junction_yield: yield before a junction to NPCs on or granted a crossing
            connector (``_junction_yield``); yield_range: least look-ahead [m];
            yield_patience: after this wait, yield to occupants only [s].
        lane_change_length: lane-change jumps spread over this much route [m]
            (``smooth_lane_changes``; 0: TF's jump).
        overspeed_brake: brake gain per m/s over target + 0.5 (0: off).
        overspeed_max: brake cap of that rule.
        creep_after, creep_max: [s]. creep_speed: [m/s].
        creep_box: length of the creep safety box ahead of the bumper [m];
            creep_box_margin: its half-width beyond the ego half-width [m].
        overtake: passing a blocking vehicle (``policy.expert.overtake``).
    """

    cruise_speed: float = 7.0
    turn_speed: float = 4.0
    turn_far_angle: float = 45.0
    turn_near_angle: float = 5.0
    near_planner: tuple[float, float] = NEAR_PLANNER
    far_planner: tuple[float, float] = FAR_PLANNER
    turn_gains: PIDGains = field(default=TURN_GAINS)
    speed_gains: PIDGains = field(default=SPEED_GAINS)
    max_throttle: float = 0.75
    clip_delta: float = 0.25
    brake_steer_damping: float = 0.5
    steer_noise: float = 0.0
    seed: int = 0
    vehicle_rule: str = "route"
    vehicle_min_range: float = 10.0
    vehicle_speed_gain: float = 3.0
    corridor_margin: float = 0.5
    ped_radius: float = 0.3
    light_range: float = 45.0
    brake_decel: float = 6.0
    stop_sign_range: float = 30.0
    stop_lookahead: int = 20
    stop_speed: float = 0.1
    stop_approach_decel: float = 2.0
    stop_min_approach: float = 1.5
    stop_point_tolerance: float = 0.3
    stop_profile_brake: float = 0.5
    light_gap: float = 1.0
    lane_change_length: float = 12.0
    junction_yield: bool = True
    yield_range: float = 6.0
    yield_patience: float = 8.0
    overspeed_brake: float = 0.3
    overspeed_max: float = 0.5
    creep_after: float = 20.0
    creep_max: float = 10.0
    creep_speed: float = 1.5
    creep_box: float = 2.0
    creep_box_margin: float = 0.05
    overtake: OvertakeConfig = field(default_factory=OvertakeConfig)

    def __post_init__(self) -> None:
        if self.vehicle_rule not in ("route", "tf"):
            raise ValueError(
                f"ExpertConfig.vehicle_rule: expected 'route' or 'tf': got "
                f"{self.vehicle_rule!r}"
            )


def _bearing_deg(x: float, y: float, yaw: float, tx: float, ty: float) -> float:
    """Bearing of ``(tx, ty)`` from the ego [deg], positive to the right (TF)."""
    dx, dy = tx - x, ty - y
    c, s = math.cos(yaw), math.sin(yaw)
    ax, ay = c * dx + s * dy, -s * dx + c * dy  # ego frame, y left
    if ax == 0.0 and ay == 0.0:
        return 0.0
    return -math.degrees(math.atan2(ay, ax))


def _xy(p) -> tuple[float, float]:
    """x, y of a plan pose: a sequence, ``Pose2D``-like or CARLA ``Transform``."""
    if hasattr(p, "location"):
        p = p.location
    if hasattr(p, "x"):
        return float(p.x), float(p.y)
    return float(p[0]), float(p[1])


@dataclass
class _RouteEvents:
    """What the dense route passes: stop lines with lights, stop-sign boxes."""

    light_id: np.ndarray  # (E,) light ids
    light_s: np.ndarray  # (E,) route arc length of each stop line [m]
    sign_id: np.ndarray  # (F,)
    sign_quad: np.ndarray  # (F, 4, 2)
    sign_s: np.ndarray  # (F,) arc length of the first route point in the box [m]
    sign_xy: np.ndarray  # (F, 2) box centres [m]
    entry_s: np.ndarray  # (J,) arc length where the route enters a junction [m]
    entry_gap: np.ndarray  # (J,) stop point before that entry [m]
    entry_conf: list  # J (n_lanes,) bool masks: connectors conflicting with ours


class ExpertAgent(AutonomousAgent):
    """The privileged autopilot (module docstring), leaderboard's default agent.

    Use (the runner does this)::

        agent = ExpertAgent()
        agent.set_world(world)
        agent.set_route(dense_route)
        agent.set_global_plan(gps_route, world_route)
        control = agent.run_step({}, world.time)

    Per-step outputs for data collection (after ``run_step``): the flags
    ``is_vehicle_present``, ``is_pedestrian_present``, ``is_red_light_present``,
    ``is_stop_sign_present``, ``should_brake``, ``should_slow``, ``creeping``; the
    targets ``near_point`` (2,), ``target_point`` (2,) (the far node, TF's
    ``x_command/y_command``), ``command`` (its RoadOption), ``target_speed``,
    ``angle_near`` / ``angle_far`` [deg], ``hazard_vehicle`` / ``hazard_walker``
    (index or -1) and ``measurements()`` as a dict.

    Args:
        config_path: unused ("" or a path); ``config`` sets the tunables.
        config: the expert's settings.
    """

    track = Track.PRIVILEGED
    privileged = True

    def __init__(self, config_path: str = "", config: ExpertConfig | None = None):
        self.config = config or ExpertConfig()
        self._dense_plan = None
        super().__init__(config_path)

    # ------------------------------------------------------------------ lifecycle
    def setup(self, config_path: str) -> None:
        """Reset controllers, planners and per-route state. See base class."""
        cfg = self.config
        self.turn_pid = PIDController(cfg.turn_gains)
        self.speed_pid = PIDController(cfg.speed_gains)
        self.near_planner = RoutePlanner(*cfg.near_planner)
        self.far_planner = RoutePlanner(*cfg.far_planner)
        self._rng = np.random.default_rng(cfg.seed)
        self._events: _RouteEvents | None = None
        self._idx = 0
        self._far_ready = False
        self._last_t: float | None = None
        self._sign_done = np.zeros(0, dtype=bool)
        self._yellow_go = -1
        self._yield_t = 0.0
        self._stuck = 0.0
        self._creep_t = -1.0
        self.overtake = Overtaker(cfg.overtake)
        self._reset_outputs()

    def _reset_outputs(self) -> None:
        self.is_vehicle_present = False
        self.is_pedestrian_present = False
        self.is_red_light_present = False
        self.is_stop_sign_present = False
        self.should_brake = False
        self.should_slow = False
        self.creeping = False
        self.hazard_vehicle = -1
        self.hazard_walker = -1
        self.near_point = np.zeros(2)
        self.target_point = np.zeros(2)
        self.command = 4
        self.target_speed = 0.0
        self.angle_near = 0.0
        self.angle_far = 0.0
        self.steer = 0.0

    def sensors(self) -> list:
        """None: the expert reads the world. See base class."""
        return []

    def set_global_plan(self, global_plan_gps, global_plan_world_coord) -> None:
        """Keep the downsampled plan (far target) and the dense one. See base class."""
        super().set_global_plan(global_plan_gps, global_plan_world_coord)
        self._dense_plan = list(global_plan_world_coord)
        plan = self._global_plan_world_coord
        pts = np.array([_xy(p) for p, _ in plan])
        self.far_planner.set_route(pts, [int(o) for _, o in plan])
        self._far_ready = True

    def set_route(self, route) -> None:
        """The dense route (``scenarios.planner.DenseRoute``). See base class."""
        super().set_route(route)
        self._pts = smooth_lane_changes(
            route.points[:, :2], route.options, self.config.lane_change_length
        )
        self.near_planner.set_route(self._pts, route.options)
        self._px = self._pts[:, 0].tolist()  # Python floats for _localise
        self._py = self._pts[:, 1].tolist()
        self._idx = 0
        self._events = None
        self.overtake.reset()
        if not self._far_ready:
            keep = route.downsample()
            self.far_planner.set_route(route.points[keep, :2], route.options[keep])
            self._far_ready = True

    def destroy(self) -> None:
        """Drop references to the world and the route. See base class."""
        self.world = None

    # ------------------------------------------------------------------ route
    def _ensure_route(self) -> None:
        if self.world is None:
            raise RuntimeError(
                "expected the world before run_step: got none; to fix, call "
                "set_world(world) (the privileged track does)"
            )
        if self.route is None:
            if not self._dense_plan:
                raise RuntimeError(
                    "expected a route before run_step: got none; to fix, call "
                    "set_route(dense_route) or set_global_plan(gps, world)"
                )
            from scenarios.planner import GlobalRoutePlanner

            pts = np.array([_xy(p) for p, _ in self._dense_plan])
            self.set_route(GlobalRoutePlanner(self.world.road_map).plan(pts))
        if self._events is None:
            self._events = self._route_events()
            self._sign_done = np.zeros(len(self._events.sign_id), dtype=bool)

    def _route_events(self) -> _RouteEvents:
        """Stop lines with lights, and stop-sign boxes, along the dense route."""
        rm, r = self.world.road_map, self.route
        lane_light = {ln: t.id for t in rm.traffic_lights for ln in t.lanes}
        line_of = {sl.lane_id: sl for sl in rm.stop_lines}
        lanes = np.asarray(r.lanes)
        ends = np.flatnonzero(lanes[1:] != lanes[:-1])  # last index on a lane
        lid, ls = [], []
        for e in ends:
            lane = int(lanes[e])
            nxt = rm.lanes[int(lanes[e + 1])]
            if lane not in lane_light or nxt.junction_id < 0:
                continue
            sl = line_of.get(lane)
            if sl is not None:
                mid = 0.5 * (np.asarray(sl.start) + np.asarray(sl.end))
            else:
                mid = rm.lanes[lane].centerline[-1, :2]
            h = float(r.yaw[e])
            along = (mid[0] - r.points[e, 0]) * math.cos(h) + (
                mid[1] - r.points[e, 1]
            ) * math.sin(h)
            lid.append(lane_light[lane])
            ls.append(float(r.s_cum[e]) + along)
        sid, quads, ss, cxy = [], [], [], []
        route_lanes = set(lanes.tolist())
        pts = r.points[:, :2]
        for sign in rm.stop_signs:
            if not route_lanes.intersection(sign.lanes):
                continue
            quad = np.asarray(sign.trigger, dtype=np.float64)[:, :2]
            inside = H.points_in_quads(pts, quad[None])[0]
            inside &= np.isin(lanes, sign.lanes)
            if not inside.any():
                continue
            # one event per visit (a route may pass a box twice)
            idx = np.flatnonzero(inside)
            starts = idx[np.r_[True, np.diff(idx) > 1]]
            for i0 in starts:
                sid.append(sign.id)
                quads.append(quad)
                ss.append(float(r.s_cum[i0]))
                cxy.append(quad.mean(0))
        es, eg, ec = [], [], []
        tr = self.world.traffic
        graph = None if tr is None else tr.vehicles.graph
        for e in ends:
            lane, nxt = int(lanes[e]), int(lanes[e + 1])
            if rm.lanes[lane].junction_id >= 0 or rm.lanes[nxt].junction_id < 0:
                continue
            conns = [nxt]
            j = e + 1
            while j + 1 < len(lanes) and rm.lanes[int(lanes[j + 1])].junction_id >= 0:
                j += 1
                if int(lanes[j]) != conns[-1]:
                    conns.append(int(lanes[j]))
            h = float(r.yaw[e])
            end = rm.lanes[lane].centerline[-1, :2]
            along = (end[0] - r.points[e, 0]) * math.cos(h) + (
                end[1] - r.points[e, 1]
            ) * math.sin(h)
            es.append(float(r.s_cum[e]) + along)
            gap = self.config.light_gap
            if graph is not None:
                gap = max(gap, float(graph.setback[lane]))
                ec.append(graph.conflict[conns].any(0))
            else:
                ec.append(np.zeros(len(rm.lanes), dtype=bool))
            eg.append(gap)
        order = np.argsort(ss, kind="stable")
        return _RouteEvents(
            light_id=np.asarray(lid, dtype=np.int64),
            light_s=np.asarray(ls),
            sign_id=np.asarray(sid, dtype=np.int64)[order],
            sign_quad=np.asarray(quads).reshape(-1, 4, 2)[order],
            sign_s=np.asarray(ss)[order],
            sign_xy=np.asarray(cxy).reshape(-1, 2)[order],
            entry_s=np.asarray(es),
            entry_gap=np.asarray(eg),
            entry_conf=ec,
        )

    def _localise(self, x: float, y: float) -> float:
        """Update the nearest dense index; return the ego's route arc length [m]."""
        r = self.route
        pts = self._pts
        n = len(pts)
        lo, hi = max(self._idx - 5, 0), min(self._idx + 60, n)
        px, py = self._px, self._py
        best, i = math.inf, lo
        for k in range(lo, hi):  # a 65-point window: a Python loop is cheaper
            d2 = (px[k] - x) ** 2 + (py[k] - y) ** 2
            if d2 < best:
                best, i = d2, k
        if best > 64.0:  # far from the window (pushed, teleported): search all
            d2 = (pts[:, 0] - x) ** 2 + (pts[:, 1] - y) ** 2
            i = int(np.argmin(d2))
        self._idx = i
        h = float(r.yaw[i])
        along = (x - pts[i, 0]) * math.cos(h) + (y - pts[i, 1]) * math.sin(h)
        return float(r.s_cum[i]) + along

    # ------------------------------------------------------------------ step
    def run_step(self, input_data, timestamp) -> Control:
        """One control step from the world's ground truth. See base class."""
        self._ensure_route()
        cfg = self.config
        t = float(timestamp)
        dt = 0.05 if self._last_t is None else max(t - self._last_t, 0.0)
        self._last_t = t
        read = getattr(self.world, "ego_state", None)  # World's cached read
        st = read() if callable(read) else self.world.ego.state()
        x, y = float(st.position[0]), float(st.position[1])
        yaw, speed = float(st.yaw), float(st.speed)
        s_ego = self._localise(x, y)

        near, _ = self.near_planner.run_step((x, y))
        far, command = self.far_planner.run_step((x, y))
        a_near = _bearing_deg(x, y, yaw, float(near[0]), float(near[1]))
        a_far = _bearing_deg(x, y, yaw, float(far[0]), float(far[1]))
        steer = self.turn_pid.step(a_near / 90.0)
        steer = round(min(max(steer, -1.0), 1.0), 3)
        slow = abs(a_far) > cfg.turn_far_angle or abs(a_near) > cfg.turn_near_angle
        target = cfg.turn_speed if slow else cfg.cruise_speed

        s1 = max(cfg.vehicle_min_range, cfg.vehicle_speed_gain * abs(speed))
        veh = self._vehicle_hazard(x, y, yaw, s1, s_ego)
        veh = self.overtake.step(self, x, y, yaw, speed, s_ego, s1, veh, t, dt)
        ped = self._walker_hazard(x, y, yaw, s1, s_ego, float(st.position[2]))
        light, light_brake, light_cap = self._light_hazard(s_ego, speed)
        yv, y_brake, y_cap = self._junction_yield(x, y, s_ego, speed, dt)
        if veh < 0 and yv >= 0:
            light_cap = y_cap if light_cap is None else min(light_cap, y_cap or 99.0)
            if y_brake:
                veh = yv
        sign, sign_cap = self._stop_sign_hazard(x, y, yaw, speed, s_ego)
        caps = [c for c in (light_cap, sign_cap) if c is not None]
        stop_cap = min(caps) if caps else None
        if stop_cap is not None:
            target = min(target, stop_cap)

        veh = self._creep_logic(veh, ped, light, sign, speed, dt, t)
        self.is_red_light_present = light
        light = light_brake
        if self.creeping:
            target = min(target, cfg.creep_speed)
            if self._creep_blocked(x, y, yaw):
                veh = -2  # the safety box: brake (no particular vehicle)
        brake = veh != -1 or ped >= 0 or light or sign
        self.is_vehicle_present = veh != -1
        self.is_pedestrian_present = ped >= 0
        self.is_stop_sign_present = sign
        self.hazard_vehicle, self.hazard_walker = max(veh, -1), ped
        self.should_brake, self.should_slow = brake, slow
        if brake:
            target = 0.0

        delta = min(max(target - speed, 0.0), cfg.clip_delta)
        throttle = self.speed_pid.step(delta)
        throttle = min(max(throttle, 0.0), cfg.max_throttle)
        brake_val = 0.0
        if brake:
            steer *= cfg.brake_steer_damping
            throttle, brake_val = 0.0, 1.0
        elif stop_cap is not None and speed > target + 0.3:
            # following a stop profile (light, sign): brake as hard as needed
            brake_val = min(cfg.stop_profile_brake * (speed - target), 1.0)
            throttle = 0.0
        elif cfg.overspeed_brake > 0.0 and speed > target + 0.5:
            brake_val = min(cfg.overspeed_brake * (speed - target), cfg.overspeed_max)
            throttle = 0.0
        self.near_point = np.array(near, dtype=np.float64)
        self.target_point = np.array(far, dtype=np.float64)
        self.command = int(command)
        self.target_speed = float(target)
        self.angle_near, self.angle_far = a_near, a_far
        applied = steer
        if cfg.steer_noise > 0.0:
            applied = steer + cfg.steer_noise * float(self._rng.standard_normal())
        self.steer = steer  # recorded steer (pre-noise, as TF)
        return Control(steer=float(applied), throttle=float(throttle), brake=brake_val)

    # ------------------------------------------------------------------ hazards
    def _path(self, s_from: float, s_to: float) -> np.ndarray:
        """``(W, 2)`` dense route points with arc length in ``[s_from, s_to]``."""
        r = self.route
        i0 = self._idx
        i1 = min(i0 + int(s_to - float(r.s_cum[i0])) + 3, len(r.points))
        s = r.s_cum[i0:i1]
        sel = (s >= s_from) & (s <= s_to)
        return self._pts[i0:i1][sel]

    def _vehicle_hazard(self, x, y, yaw, s1, s_ego, ignore: int = -1) -> int:
        """Index of the nearest vehicle to brake for (not ``ignore``), or -1."""
        tr = self.world.traffic
        if tr is None or tr.vehicles.n == 0:
            return -1
        v = tr.vehicles
        pos = v.pos
        dx, dy = pos[:, 0] - x, pos[:, 1] - y
        dist = np.hypot(dx, dy)
        if self.config.vehicle_rule == "tf":
            hit = H.vehicle_cone(np.array([x, y]), yaw, s1, pos, v.yaw, v.active)
            hit[ignore] = hit[ignore] and ignore < 0
        else:
            ahead = dx * math.cos(yaw) + dy * math.sin(yaw) > 0.0
            cand = np.flatnonzero(v.active & (dist <= s1) & ahead)
            cand = cand[cand != ignore]
            if not len(cand):
                return -1
            path = self._path(s_ego + 1.0, s_ego + s1 + 1.0)
            samples = H.footprint_samples(
                pos[cand], v.yaw[cand], v.length[cand], v.width[cand]
            )
            half = 0.5 * cc.WIDTH + self.config.corridor_margin
            sel = cand[H.in_corridor(samples, path, half)]  # ascending, as hit's
            if not len(sel):
                return -1
            return int(sel[np.argmin(dist[sel])])
        if not hit.any():
            return -1
        return int(np.flatnonzero(hit)[np.argmin(dist[hit])])

    def _extra_walker_ids(self) -> np.ndarray:
        """Mocap ids of walkers outside the traffic crowd (scenario-owned, class 4)."""
        model = self.world.model
        if getattr(self, "_ex_key", None) == id(model):
            return self._ex_ids
        import mujoco

        tr = self.world.traffic
        crowd = set(tr.pedestrian_names) if tr is not None else set()
        cls = model.geom_user[:, 0] if model.nuser_geom else np.zeros(model.ngeom)
        ids = []
        for b in range(model.nbody):
            mid = int(model.body_mocapid[b])
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b)
            if mid < 0 or name in crowd:
                continue
            g0, ng = int(model.body_geomadr[b]), int(model.body_geomnum[b])
            if ng and (cls[g0 : g0 + ng] == 4).any():
                ids.append(mid)
        self._ex_key, self._ex_ids, self._ex_prev = id(model), np.array(ids, int), None
        return self._ex_ids

    def _walkers(self):
        """Every walker the world has: the traffic crowd plus scenario-owned ones.

        Scenario walkers (event actors) count only while they move: one waiting
        hidden for its trigger, or standing after its crossing, must not hold the
        ego. Their velocities come from their mocap positions between two steps.

        Returns:
            ``(pos (M, 3), vel (M, 2), yaw (M,), active (M,))`` or None.
        """
        tr = self.world.traffic
        p = None if tr is None or tr.pedestrians is None else tr.pedestrians
        crowd = None if p is None or p.n == 0 else (p.pos, p.vel, p.yaw, p.active)
        ex = self._extra_walker_ids()
        if not len(ex):
            return crowd
        xpos = self.world.data.mocap_pos[ex].copy()  # (E, 3)
        t, prev = self.world.time, self._ex_prev
        vel = np.zeros((len(ex), 2))
        if prev is not None and t > prev[0]:
            vel = (xpos[:, :2] - prev[1][:, :2]) / (t - prev[0])
        self._ex_prev = (t, xpos)
        moving = np.hypot(vel[:, 0], vel[:, 1]) > 0.1
        extra = (xpos, vel, np.arctan2(vel[:, 1], vel[:, 0]), moving)
        if crowd is None:
            return extra
        return tuple(np.concatenate([a, b]) for a, b in zip(crowd, extra, strict=True))

    def _walker_hazard(self, x, y, yaw, s1, s_ego, z_ego=None) -> int:
        """Index of the nearest walker to brake for, or -1.

        Crowd first, then scenario-owned walkers. Walkers on another level (under
        a viaduct the ego drives on, or above it) are ignored; ``z_ego`` is the
        ego's height [m] (read from the world when None).
        """
        walkers = self._walkers()
        if walkers is None:
            return -1
        pos, vel_all, yaw_all, active = walkers
        if z_ego is None:
            z_ego = float(self.world.ego.state().position[2])
        active = active & (np.abs(pos[:, 2] - z_ego) < 3.0)
        dx, dy = pos[:, 0] - x, pos[:, 1] - y
        reach = max(s1, 10.0) + 8.0  # TF's segments reach 10 m + 5 m
        near = (dx * dx + dy * dy < reach * reach) & (
            dx * math.cos(yaw) + dy * math.sin(yaw) > -5.0
        )
        idx = np.flatnonzero(near & active)
        if len(idx) == 0:
            return -1
        dist = np.hypot(dx, dy)
        vel = vel_all[idx]
        spd = np.hypot(vel[:, 0], vel[:, 1])
        hit = H.walker_segments(np.array([x, y]), yaw, pos[idx], yaw_all[idx], spd)
        path = self._path(s_ego + 1.0, s_ego + s1)
        samples = np.stack([pos[idx, :2], pos[idx, :2] + vel], axis=1)  # (C, 2, 2)
        half = 0.5 * cc.WIDTH + self.config.ped_radius + self.config.corridor_margin
        hit |= H.in_corridor(samples, path, half)
        if not hit.any():
            return -1
        return int(idx[hit][np.argmin(dist[idx][hit])])

    def _light_hazard(self, s_ego: float, speed: float):
        """Red or yellow light of the next stop line ahead of the front.

        Returns:
            ``(present, brake, cap)``: the light stops us; brake now (the front is
            at its stop point, ``light_gap`` before the line); approach speed cap
            [m/s] or None.
        """
        tr, ev, cfg = self.world.traffic, self._events, self.config
        if tr is None or len(ev.light_id) == 0:
            return False, False, None
        front = s_ego + 0.5 * cc.LENGTH
        k = int(np.searchsorted(ev.light_s, front, side="right"))
        if k >= len(ev.light_id):
            return False, False, None
        d = float(ev.light_s[k]) - front  # > 0: the line is ahead
        if d > cfg.light_range:
            return False, False, None
        state = int(tr.signals.states[ev.light_id[k]])
        if state == GREEN:
            self._yellow_go = -1
            return False, False, None
        if self._yellow_go == k:
            return False, False, None  # committed on yellow: drive through
        if state == YELLOW:
            stop = speed * speed / (2.0 * cfg.brake_decel) + 0.5
            if speed > 1.0 and d < stop:  # cannot stop before the line: commit
                self._yellow_go = k
                return False, False, None
        brake, cap = self._stop_profile(d - self._entry_gap(float(ev.light_s[k])))
        return True, brake, cap

    def _entry_gap(self, s_line: float) -> float:
        """Stop point before the junction entry at ``s_line`` [m] (NPC setback)."""
        ev = self._events
        if len(ev.entry_s):
            j = int(np.argmin(np.abs(ev.entry_s - s_line)))
            if abs(float(ev.entry_s[j]) - s_line) < 3.0:
                return float(ev.entry_gap[j])
        return self.config.light_gap

    def _junction_yield(self, x: float, y: float, s_ego: float, speed, dt):
        """Yield before entering a junction to NPCs on or granted a crossing connector.

        The NPCs' own admission rule (``sim.traffic.rules``) does not know the ego:
        entering while a crossing NPC holds its grant ends with both stopped in
        the box. Claims count for ``yield_patience`` s of waiting, occupants always.

        Returns:
            ``(vehicle index or -1, brake, cap)``.
        """
        tr, ev, cfg = self.world.traffic, self._events, self.config
        if not cfg.junction_yield or tr is None or len(ev.entry_s) == 0:
            return -1, False, None
        front = s_ego + 0.5 * cc.LENGTH
        k = int(np.searchsorted(ev.entry_s, front, side="right"))
        if k >= len(ev.entry_s):
            return -1, False, None
        d = float(ev.entry_s[k]) - front
        if d > max(cfg.yield_range, speed * speed / (2 * cfg.stop_approach_decel) + 3):
            self._yield_t = 0.0
            return -1, False, None
        from sim.traffic import rules

        v = tr.vehicles
        lanes, owners = rules.claims(v)
        hit = ev.entry_conf[k][lanes]
        if self._yield_t > cfg.yield_patience:  # occupants only
            hit &= (v.lane[owners] == lanes) | (v.prev[owners] == lanes)
        if not hit.any():
            self._yield_t = 0.0
            return -1, False, None
        if speed < cfg.stop_speed:
            self._yield_t += dt
        who = owners[hit]
        near = who[np.argmin(np.hypot(v.pos[who, 0] - x, v.pos[who, 1] - y))]
        brake, cap = self._stop_profile(d - float(ev.entry_gap[k]))
        return int(near), brake, cap

    def _stop_profile(self, d: float):
        """Brake now if ``d`` [m] to the stop point is ~0, else a speed cap [m/s]."""
        cfg = self.config
        if d <= cfg.stop_point_tolerance:
            return True, None
        v = math.sqrt(2.0 * cfg.stop_approach_decel * d)
        return False, max(cfg.stop_min_approach, v)

    def _stop_sign_hazard(self, x, y, yaw, speed, s_ego):
        """(brake for a sign, approach speed cap or None)."""
        ev, cfg = self._events, self.config
        if len(ev.sign_id) == 0:
            return False, None
        lo = np.searchsorted(ev.sign_s, s_ego - 10.0)
        if lo >= len(ev.sign_s) or ev.sign_s[lo] > s_ego + cfg.stop_sign_range + 5:
            return False, None  # no box of the route within reach
        near = (
            np.hypot(ev.sign_xy[:, 0] - x, ev.sign_xy[:, 1] - y) < cfg.stop_sign_range
        )
        if not near.any():
            return False, None
        r, i = self.route, self._idx
        ahead = r.points[i + 1 : i + 1 + cfg.stop_lookahead, :2]
        front = (
            x + 0.5 * cc.LENGTH * math.cos(yaw),
            y + 0.5 * cc.LENGTH * math.sin(yaw),
        )
        pts = np.vstack([[x, y], front, ahead])
        idx = np.flatnonzero(near)
        inside = H.points_in_quads(pts, ev.sign_quad[idx])  # (k, P)
        affected = inside[:, [0] + list(range(2, len(pts)))].any(1)
        brake, cap = False, None
        for k, e in enumerate(idx):
            if not affected[k] or self._sign_done[e]:
                continue
            in_box = bool(inside[k, 0] or inside[k, 1])
            if speed < cfg.stop_speed and in_box:
                self._sign_done[e] = True  # stop completed: ignore this visit
                continue
            d_box = float(ev.sign_s[e]) - (s_ego + 0.5 * cc.LENGTH)
            now, v = self._stop_profile(d_box)
            if in_box or now:
                brake = True
            else:
                cap = v if cap is None else min(cap, v)
        return brake, cap

    # ------------------------------------------------------------------ creep
    def _creep_logic(self, veh, ped, light, sign, speed, dt, t) -> int:
        """Update the stuck timer and creep state; return the vehicle hazard."""
        cfg, v = self.config, None
        tr = self.world.traffic
        if tr is not None:
            v = tr.vehicles
        if self.creeping:
            moving = veh >= 0 and float(v.speed[veh]) > 0.5
            if veh < 0 or moving or t - self._creep_t > cfg.creep_max:
                self.creeping = False
                self._stuck = 0.0
                return veh
            return -1  # creeping: vehicle hazards are ignored (the box protects)
        blocked = veh >= 0 and not (ped >= 0 or light or sign)
        if blocked and speed < cfg.stop_speed:
            lane = int(v.lane[veh])
            held = tr.signals.lane_state[lane] != GREEN
            if float(v.speed[veh]) < cfg.stop_speed and not held:
                self._stuck += dt
            else:
                self._stuck = 0.0
        elif speed >= cfg.stop_speed or not blocked:
            self._stuck = 0.0
        if self._stuck > cfg.creep_after:
            self.creeping = True
            self._creep_t = t
            return -1
        return veh

    def _creep_blocked(self, x, y, yaw) -> bool:
        """Any vehicle or pedestrian in the box ahead of the front bumper."""
        tr = self.world.traffic
        cfg = self.config
        c, s = math.cos(yaw), math.sin(yaw)
        half_l = 0.5 * cfg.creep_box
        off = 0.5 * cc.LENGTH + half_l
        centre = np.array([x + off * c, y + off * s])
        half_w = 0.5 * cc.WIDTH + cfg.creep_box_margin
        v = tr.vehicles
        if (
            v.n
            and H.boxes_overlap(
                centre, yaw, half_l, half_w, v.pos, v.yaw, 0.5 * v.length, 0.5 * v.width
            )[v.active].any()
        ):
            return True
        p = tr.pedestrians
        if p is not None and p.n:
            r = p.radius
            box = H.boxes_overlap(
                centre,
                yaw,
                half_l,
                half_w,
                p.pos,
                p.yaw,
                np.full(p.n, r),
                np.full(p.n, r),
            )
            if (box & p.active).any():
                return True
        return False

    # ------------------------------------------------------------------ output
    def measurements(self) -> dict:
        """This step's expert outputs, TF's ``measurements`` names where they exist."""
        return {
            "x_command": float(self.target_point[0]),
            "y_command": float(self.target_point[1]),
            "command": int(self.command),
            "near_x": float(self.near_point[0]),
            "near_y": float(self.near_point[1]),
            "target_speed": self.target_speed,
            "angle_near": self.angle_near,
            "angle_far": self.angle_far,
            "should_slow": int(self.should_slow),
            "should_brake": int(self.should_brake),
            "is_vehicle_present": int(self.is_vehicle_present),
            "is_pedestrian_present": int(self.is_pedestrian_present),
            "is_red_light_present": int(self.is_red_light_present),
            "is_stop_sign_present": int(self.is_stop_sign_present),
            "creeping": int(self.creeping),
        }
