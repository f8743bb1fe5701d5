"""``ExpertAgent``: TransFuser's privileged autopilot (2021) on mjtown.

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
4. Hazards, one rule each (``policy.expert.hazards``), each with its flag:
   obstacles (vehicles, props, cyclists: anything but pedestrians), pedestrians,
   red or yellow lights, stop signs; plus the junction yield, the creep fallback
   and overtaking (``policy.expert.overtake``). Obstacles and pedestrians come
   from the world's ``actors()`` snapshot: every actor of the town, of any owner
   (traffic, scenario events, authored scenarios, other egos).

Additions to TF's 2021 expert (each switchable in ``ExpertConfig``, documented in
its rule's module): the route corridor instead of TF's cone for vehicles, a
corridor test for standing walkers, stop points before lines and boxes reached
along an approach profile, the junction yield, creeping after a long block,
passing a lane-blocking vehicle, and here:

* ``overspeed_brake``: a gentle brake when more than 0.5 m/s over the target (the
  car coasts at ~0.6 m/s^2), so the 4 m/s in turns is reached. 0 restores TF.
* Lane changes: the dense route's sideways jump is spread over the
  ``lane_change_length`` before it (``smooth_lane_changes``) for steering.
* Route recovery: the planners' ``catch_up`` and a route localisation that
  searches the whole route when the ego is far from its window.
"""

from __future__ import annotations

import math

import numpy as np

from leaderboard.agents import AutonomousAgent, Track
from policy.expert.config import ExpertConfig
from policy.expert.controllers import PIDController
from policy.expert.hazards.creep import CreepRule
from policy.expert.hazards.junction import JunctionYieldRule
from policy.expert.hazards.lights import LightRule
from policy.expert.hazards.obstacles import ObstacleRule
from policy.expert.hazards.scene import Scene, SceneReader
from policy.expert.hazards.stop_signs import StopSignRule
from policy.expert.hazards.walkers import WalkerRule, walker_reach
from policy.expert.overtake import Overtaker
from policy.expert.planner import RoutePlanner, smooth_lane_changes
from policy.expert.route_events import RouteEvents, route_events
from scenarios.routes.planner import GlobalRoutePlanner
from sim.types import Control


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
    ``angle_near`` / ``angle_far`` [deg], ``hazard_vehicle`` (the obstacle braked
    for: any non-pedestrian actor) / ``hazard_walker`` (rows of the world's
    ``actors()`` snapshot, or -1), ``hazard_ids`` (their actor ids, "" for none)
    and ``measurements()`` as a dict. ``is_vehicle_present`` is set for any
    obstacle (TF's name).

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
        self._events: RouteEvents | None = None
        self._idx = 0
        self._far_ready = False
        self._last_t: float | None = None
        self.vehicle_rule = ObstacleRule(cfg)
        self.walker_rule = WalkerRule(cfg)
        self._scenes = SceneReader()
        self.scene: Scene | None = None
        self.light_rule = LightRule(cfg)
        self.sign_rule = StopSignRule(cfg)
        self.yield_rule = JunctionYieldRule(cfg)
        self.creep_rule = CreepRule(cfg)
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
        self.hazard_ids = ("", "")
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
        """The dense route (``scenarios.routes.planner.DenseRoute``). See base class."""
        super().set_route(route)
        self._pts = smooth_lane_changes(
            route.points[:, :2], route.options, self.config.lane_change_length
        )
        self.near_planner.set_route(self._pts, route.options)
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
            pts = np.array([_xy(p) for p, _ in self._dense_plan])
            self.set_route(GlobalRoutePlanner(self.world.road_map).plan(pts))
        if self._events is None:
            self._events = route_events(
                self.world.road_map,
                self.route,
                self.world.traffic,
                self.config.lights.gap,
            )
            self.sign_rule.reset(len(self._events.sign_id))

    def _localise(self, x: float, y: float) -> float:
        """Update the nearest dense index; return the ego's route arc length [m]."""
        r = self.route
        pts = self._pts
        n = len(pts)
        lo, hi = max(self._idx - 5, 0), min(self._idx + 60, n)
        win = pts[lo:hi]  # a 65-point window
        d2 = (win[:, 0] - x) ** 2 + (win[:, 1] - y) ** 2
        k = int(np.argmin(d2))
        best, i = float(d2[k]), lo + k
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

        vc = cfg.vehicles
        s1 = max(vc.min_range, vc.speed_gain * abs(speed))
        reach = walker_reach(s1)  # the farthest any rule looks from the ego
        self.scene = scene = self._scenes.read(self.world, (x, y, yaw), reach)
        veh = self.vehicle_rule.hazard(self, x, y, yaw, s1, s_ego)
        veh = self.overtake.step(self, x, y, yaw, speed, s_ego, s1, veh, t, dt)
        ped = self.walker_rule.hazard(self, x, y, yaw, s1, s_ego, float(st.position[2]))
        light, light_brake, light_cap = self.light_rule.hazard(self, s_ego, speed)
        yv, y_brake, y_cap = self.yield_rule.step(self, x, y, s_ego, speed, dt)
        if veh < 0 and yv >= 0:
            light_cap = y_cap if light_cap is None else min(light_cap, y_cap or 99.0)
            if y_brake:
                veh = scene.vehicle_row(yv)
        sign, sign_cap = self.sign_rule.hazard(self, x, y, yaw, speed, s_ego)
        caps = [c for c in (light_cap, sign_cap) if c is not None]
        stop_cap = min(caps) if caps else None
        if stop_cap is not None:
            target = min(target, stop_cap)

        veh = self.creep_rule.step(self, veh, ped, light, sign, speed, dt, t)
        self.creeping = self.creep_rule.active
        self.is_red_light_present = light
        light = light_brake
        if self.creeping:
            target = min(target, cfg.creep.speed)
            if self.creep_rule.blocked(self, x, y, yaw):
                veh = -2  # the safety box: brake (no particular vehicle)
        brake = veh != -1 or ped >= 0 or light or sign
        self.is_vehicle_present = veh != -1
        self.is_pedestrian_present = ped >= 0
        self.is_stop_sign_present = sign
        self.hazard_vehicle, self.hazard_walker = max(veh, -1), ped
        self.hazard_ids = (scene.actor_id(max(veh, -1)), scene.actor_id(ped))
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
            brake_val = min(cfg.approach.brake_gain * (speed - target), 1.0)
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

    # ------------------------------------------------------------------ corridor
    def corridor_path(self, s_from: float, s_to: float) -> np.ndarray:
        """``(W, 2)`` dense route points with arc length in ``[s_from, s_to]``."""
        r = self.route
        i0 = self._idx
        i1 = min(i0 + int(s_to - float(r.s_cum[i0])) + 3, len(r.points))
        s = r.s_cum[i0:i1]
        sel = (s >= s_from) & (s <= s_to)
        return self._pts[i0:i1][sel]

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
