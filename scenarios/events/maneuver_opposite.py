"""Scenario6 (CARLA ManeuverOppositeDirection): an oncoming car overtakes at the ego.

Description:
    On a two-way road, when the ego reaches the trigger a broken-down car (a free
    NPC held at a standstill) is placed in the oncoming lane ``OBSTACLE_AHEAD``
    (40 m) along the route, and an oncoming car (the event's own mocap car,
    ``{prefix}_car``) comes down that lane towards the ego at ``SPEED`` (5.56 m/s),
    pulls out into the ego's lane over ``SWERVE`` metres to pass the obstacle,
    and pulls back in once its rear is ``CLEAR`` past it. Until it pulls out its
    speed is synchronised with the ego (as CARLA's ``SyncArrival``) so that its
    footprint enters the ego's lane when the bumper-to-bumper route gap to the ego
    is ``ENTER_GAP`` (35 m; exact for an ego at constant speed). In the ego's lane
    it brakes (``BRAKE``) rather than drive into a stopped ego. The event is DONE
    once the overtaker is ``PAST`` behind the ego (it is then hidden) or after
    ``timeout``; the obstacle NPC is handed back. Tests: vehicle collisions (the
    ego must brake or keep right).

Differs from CARLA 0.9.10 (``srunner/scenarios/maneuver_opposite_direction.py``):
the roles are mirrored. CARLA blocks the *ego's* lane (a barrier 50 m ahead) and
sends oncoming cars at 5.56 m/s, one every 40 m from 110 m ahead, so that the ego
has to pass by the oncoming lane; here the blockage is in the oncoming lane and the
oncoming car is the one that passes, through the ego's lane (the benchmark's case:
a vehicle overtaking into the ego's lane from the opposite direction). CARLA's
speed is kept; its distances (obstacle 50 m, source 110 m ahead) are shortened to
40 m and at most 65 m, as the event needs one straight stretch of lane and the
towns' blocks are 80-90 m long (Town05's avenues). The overtaker is one car,
moved by the event (NPC traffic keeps to its lanes).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from scenarios.events import geometry, props
from scenarios.events.base import EventNotApplicable, ScenarioEvent
from scenarios.events.registry import register_event
from sim import car_constants as car

OBSTACLE_AHEAD = 40.0  # [m] trigger -> obstacle centre along the route (CARLA: 50)
SOURCE_AHEAD = 65.0  # [m] the overtaker starts at most this far ahead (CARLA: 110)
SPEED = 5.56  # [m/s] the overtaker's speed (CARLA's _opposite_speed)
MAX_SPEED = 2.0 * SPEED  # [m/s] while synchronising with the ego
ENTER_GAP = 35.0  # [m] route gap, bumper to bumper, when it enters the ego lane
SWERVE = 8.0  # [m] of travel to move over one lane (out and back)
CLEAR = 1.5  # [m] margin before and past the obstacle
BRAKE = 6.0  # [m/s^2] the overtaker's braking for the ego
STOP_MARGIN = 1.0  # [m] it stops this far from the ego's front
PAST = 15.0  # [m] behind the ego's centre: DONE
EGO_MIN_SPEED = 1.0  # [m/s] for the synchronisation
HIDDEN_Z = -50.0  # [m] where the overtaker waits before and after


def _profile(c: np.ndarray, c_out: float, c_back: float) -> np.ndarray:
    """Fraction of the way across to the oncoming lane (1) from the ego lane (0).

    Args:
        c: ``(M,)`` route arc lengths of the overtaker's centre [m] (it drives
            towards smaller ``c``).
        c_out: where its pull-out into the ego's lane starts [m].
        c_back: where its pull-back into its own lane starts [m].
    """
    c = np.asarray(c, float)
    f = np.ones_like(c)
    u = np.clip((c_out - c) / SWERVE, 0.0, 1.0)
    f = np.where(c < c_out, 0.5 * (1.0 + np.cos(math.pi * u)), f)
    v = np.clip((c_back - c) / SWERVE, 0.0, 1.0)
    return np.where(c < c_back, 0.5 * (1.0 - np.cos(math.pi * v)), f)


@register_event
class ManeuverOppositeDirection(ScenarioEvent):
    """CARLA Scenario 6 (mirrored); see the module docstring.

    Attributes:
        lane: the ego's lane; opposite: the oncoming lane beside it.
        s_obstacle: route arc length of the obstacle's centre [m].
        c_out, c_back: route arc lengths of the overtaker's centre where it starts
            to pull out and to pull back [m].
        c_enter: where its footprint first reaches into the ego's lane [m].
        c: the overtaker centre's route arc length [m]; speed: its speed [m/s].
        entered: ``(t, gap)`` when it entered the ego's lane (gap in metres,
            bumper to bumper along the route), or None.
        car: mocap body name of the overtaker.
    """

    name = "Scenario6"
    description = "an oncoming car overtakes into the ego's lane"
    infractions_tested = ("collisions_vehicle",)
    has_props = True
    timeout = 30.0
    sheet_delay = 1.6

    def _plan(self) -> None:
        r, rm = self.route, self.road_map
        end = self.s_trigger + SOURCE_AHEAD + 5.0
        if float(r.s_cum[-1]) < end:
            raise EventNotApplicable(
                f"{self.name}: expected {SOURCE_AHEAD + 5:.0f} m of route after the "
                "trigger"
            )
        k1 = geometry.index_at(r, end)
        ks = np.arange(self.k, k1 + 1)
        lanes = {int(x) for x in r.lanes[ks]}
        if len(lanes) != 1 or rm.lanes[int(r.lanes[self.k])].junction_id >= 0:
            raise EventNotApplicable(f"{self.name}: expected one road lane ahead")
        self.lane = int(r.lanes[self.k])
        ln = rm.lanes[self.lane]
        if ln.left >= 0:
            raise EventNotApplicable(f"{self.name}: the ego is not beside the centre")
        k_obs = geometry.index_at(r, self.s_trigger + OBSTACLE_AHEAD)
        self.opposite, _ = geometry.opposite_lane(rm, self.lane, r.points[k_obs, :2])
        if self.opposite < 0:
            raise EventNotApplicable(f"{self.name}: expected an oncoming lane")
        opp = rm.lanes[self.opposite]
        so, lat = opp.local_coordinates(r.points[ks, :2])
        if (so < 0.0).any() or (so > opp.length).any() or (lat <= 0.5).any():
            raise EventNotApplicable(f"{self.name}: the oncoming lane does not run on")
        self._ks, self._w = ks, lat  # route indices and lane separation [m]
        self._s, self._pts = r.s_cum[ks], r.points[ks]
        self._yaw = np.unwrap(r.yaw[ks])
        self.s_obstacle = self.s_trigger + OBSTACLE_AHEAD
        half = 0.5 * props.CAR_SIZE[0]
        # Obstacle: an NPC car, assumed up to 4.6 m long (the layout's cars).
        self._obs_half = 2.3
        self.c_out = self.s_obstacle + self._obs_half + CLEAR + SWERVE + half
        self.c_back = self.s_obstacle - self._obs_half - CLEAR - half
        self.c_enter = self._find_enter()
        self.car = f"{self.prefix}_car"

    # ------------------------------------------------------------------ path
    def pose_at(self, c) -> tuple[np.ndarray, np.ndarray]:
        """Overtaker centre ``(M, 3)`` [m] and heading ``(M,)`` [rad] at arc ``c``."""
        c = np.atleast_1d(np.asarray(c, float))
        cc = np.concatenate([c, c - 0.5, c + 0.5])  # centre, ahead, behind
        s = self._s
        w = np.interp(cc, s, self._w) * _profile(cc, self.c_out, self.c_back)
        y = np.interp(cc, s, self._yaw)
        p = np.stack([np.interp(cc, s, self._pts[:, j]) for j in range(3)], axis=1)
        p[:, 0] -= np.sin(y) * w
        p[:, 1] += np.cos(y) * w
        m = len(c)
        d = p[m : 2 * m, :2] - p[2 * m :, :2]
        return p[:m], np.arctan2(d[:, 1], d[:, 0])

    def _xy(self, c: np.ndarray) -> np.ndarray:
        return self.pose_at(c)[0][:, :2]

    def corners(self, c) -> np.ndarray:
        """``(M, 4, 2)`` footprint corners of the overtaker at arc ``c`` [m]."""
        return self._corners(*self.pose_at(c))

    @staticmethod
    def _corners(p: np.ndarray, yaw: np.ndarray) -> np.ndarray:
        length, width, _ = props.CAR_SIZE
        cs, sn = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
        lx = 0.5 * length * np.array([1.0, -1.0, -1.0, 1.0])
        ly = 0.5 * width * np.array([1.0, 1.0, -1.0, -1.0])
        x = p[:, :1] + lx * cs - ly * sn
        y = p[:, 1:2] + lx * sn + ly * cs
        return np.stack([x, y], axis=-1)

    def in_ego_lane(self, c) -> np.ndarray:
        """``(M,)`` bool: the footprint at arc ``c`` reaches into the ego's lane."""
        return self._inside(self.corners(c))

    def _inside(self, q: np.ndarray) -> np.ndarray:
        ln = self.road_map.lanes[self.lane]
        _, lat = ln.local_coordinates(q.reshape(-1, 2))
        return (lat.reshape(-1, 4) < 0.5 * ln.width).any(axis=1)

    def _find_enter(self) -> float:
        c = np.arange(self.c_out, self.c_out - SWERVE, -0.02)
        hit = np.flatnonzero(self.in_ego_lane(c))
        if not len(hit):
            raise EventNotApplicable(f"{self.name}: the pull-out misses the ego lane")
        return float(c[hit[0]])

    def gap(self, c: float, s_ego: float) -> float:
        """Route gap [m], bumper to bumper, from the ego (at ``s_ego``) to arc ``c``."""
        return c - 0.5 * props.CAR_SIZE[0] - s_ego - car.HALF_LENGTH

    # ------------------------------------------------------------------ run
    def add_props(self, root, road_map) -> None:
        """The overtaker: a mocap car, hidden until the trigger."""
        p, yaw = self.pose_at(self.c_out + 10.0)
        xyz = np.array([p[0, 0], p[0, 1], HIDDEN_Z])
        props.add_parked_car(
            root, self.car, xyz, float(yaw[0]), rgba=(0.1, 0.3, 0.7, 1.0), mocap=True
        )

    def _setup(self, world) -> None:
        m = world.model
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, self.car)
        if b < 0:
            raise EventNotApplicable(
                f"{self.name}: expected the car body {self.car!r} in the model: got "
                "none; to fix, build the World with mjcf_hooks=events.mjcf_hooks"
            )
        self._mocap = int(m.body_mocapid[b])
        self.c = self.c_out + 10.0
        self.speed = 0.0
        self.entered: tuple[float, float] | None = None
        self._obstacle = -1
        self._in_lane = False
        self._hide(world)

    def _hide(self, world) -> None:
        p, yaw = self.pose_at(self.c)
        world.data.mocap_pos[self._mocap] = [p[0, 0], p[0, 1], HIDDEN_Z]
        world.data.mocap_quat[self._mocap] = props.quat_yaw(float(yaw[0]))

    def _write(self, world) -> bool:
        """Pose the overtaker at ``self.c``; return whether it is in the ego lane."""
        p, yaw = self.pose_at(self.c)
        world.data.mocap_pos[self._mocap] = p[0]
        world.data.mocap_quat[self._mocap] = props.quat_yaw(float(yaw[0]))
        if self.c > self.c_out:
            return False  # not pulled out yet
        return bool(self._inside(self._corners(p, yaw))[0])

    def _target_s_ego(self, v_ego: float) -> float:
        """Where the ego should be when the overtaker starts to pull out [m]."""
        s_enter = self.c_enter - 0.5 * props.CAR_SIZE[0] - car.HALF_LENGTH - ENTER_GAP
        return s_enter - v_ego * (self.c_out - self.c_enter) / SPEED

    def _start(self, world, t: float, ego) -> None:
        veh = self._vehicles(world)
        rm, r = self.road_map, self.route
        v_e = max(float(ego.speed), EGO_MIN_SPEED)
        t_out = max(self._target_s_ego(v_e) - self.s_fired, 0.0) / v_e
        c_max = min(self.s_trigger + SOURCE_AHEAD, float(r.s_cum[self._ks[-1]]))
        self.c = float(min(self.c_out + SPEED * t_out, c_max))
        self.speed = SPEED
        # The obstacle: a free car held still in the oncoming lane.
        opp = rm.lanes[self.opposite]
        k_obs = geometry.index_at(r, self.s_obstacle)
        s_o = float(opp.local_coordinates(r.points[k_obs, :2][None])[0][0])
        s_c = float(opp.local_coordinates(self._xy(np.array([self.c])))[0][0])
        i = self.take_vehicle(world, ego, car=True)
        self._obstacle = i
        self.place_vehicle(world, self.opposite, s_o, 0.0)
        # Nothing in the overtaker's way: oncoming lane from its start to the
        # obstacle, the ego's lane from the ego to past the overtaker's start.
        self.clear_lane(world, self.opposite, s_c - 15.0, s_o + 1.0)
        ln = rm.lanes[self.lane]
        s_e = float(ln.local_coordinates(r.points[self.k, :2][None])[0][0])
        s_f = float(ln.local_coordinates(r.points[self._ks[-1], :2][None])[0][0])
        self.clear_lane(world, self.lane, s_e + 3.0, s_f)
        del veh
        self._in_lane = self._write(world)

    def _act(self, world, t: float, ego) -> dict[str, np.ndarray]:
        dt = world.config.control_dt
        v_e = max(float(ego.speed), EGO_MIN_SPEED)
        gap = self.gap(self.c, self.s_ego)
        if self.c > self.c_out:  # synchronise the pull-out with the ego
            t_left = (self._target_s_ego(v_e) - self.s_ego) / v_e
            want = (self.c - self.c_out) / t_left if t_left > dt else MAX_SPEED
            self.speed = float(np.clip(want, 0.0, MAX_SPEED))
        else:
            stop_d = self.speed * self.speed / (2.0 * BRAKE) + STOP_MARGIN
            if self._in_lane and -5.0 < gap < stop_d:
                self.speed = max(self.speed - BRAKE * dt, 0.0)
            else:
                self.speed = min(self.speed + 2.0 * dt, SPEED)
        self.c -= self.speed * dt
        self._in_lane = self._write(world)
        if self.entered is None and self._in_lane:
            self.entered = (float(t), self.gap(self.c, self.s_ego))
        out = {}
        if self._obstacle >= 0:
            out[self.name_of(world, self._obstacle)] = np.array([-8.0])
        if self.c < self.s_ego - PAST or self.c < float(self.route.s_cum[self._ks[0]]):
            self.finish(world)
            return {}
        return out

    def showcase_time(self) -> float | None:
        """Just after the overtaker entered the ego's lane."""
        return None if self.entered is None else self.entered[0] + self.sheet_delay

    def finish(self, world) -> None:
        """DONE; the overtaker is hidden and the obstacle handed back."""
        if getattr(self, "_mocap", None) is not None:
            self._hide(world)
        if self._obstacle >= 0 and world.traffic is not None:
            veh = world.traffic.vehicles
            veh.law_abiding[self._obstacle] = world.traffic.config.law_abiding
            self._taken.discard(self._obstacle)
        self.vehicle = -1
        super().finish(world)
