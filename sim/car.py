"""The ego car: its MJCF model (``Car``) and its runtime handle (``CarHandle``).

The car is a free-jointed chassis with four sphere wheels on hinges (no suspension), two
steering hinges under position servos, rear-wheel drive whose torque falls linearly with
wheel speed, and brakes as damping on every wheel hinge. It follows CARLA's control
semantics (``sim.types.Control``): steer in [-1, 1] with positive turning right, a
steering input rate limit and speed-dependent steering curve as CARLA's (UE4) vehicles,
throttle and brake in [0, 1], a hand brake on the rear wheels and a reverse gear. Brake
damping rises steeply as the car comes to rest, so a braked car holds on slopes.

Geom conventions (``worlds.semantics``): every geom carries class 10 (VEHICLE) in
``user``; chassis collision boxes are in group 3 with contype = conaffinity =
GROUND_BIT | OBSTACLE_BIT, wheel collision spheres in group 4 with GROUND_BIT only,
visual shell geoms in group 2 without contacts.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from dm_control import mjcf

from sim import car_constants as cc
from sim.types import Control, Pose2D, VehicleState
from worlds import semantics

__all__ = ["Car", "CarHandle", "SURFACE_CLASSES", "yaw_quat"]

_VEHICLE = int(semantics.SemanticClass.VEHICLE)
_CHASSIS_BITS = semantics.GROUND_BIT | semantics.OBSTACLE_BIT

# Classes of drivable surfaces whose contacts with the wheels are not collisions.
SURFACE_CLASSES = frozenset(
    int(c)
    for c in (
        semantics.SemanticClass.GROUND,
        semantics.SemanticClass.BRIDGE,
        semantics.SemanticClass.ROAD,
        semantics.SemanticClass.ROAD_LINE,
        semantics.SemanticClass.SIDEWALK,
        semantics.SemanticClass.TERRAIN,
        semantics.SemanticClass.RAIL_TRACK,
    )
)

# contacts(): geom labels, and which (label of geom1, label of geom2) pairs to keep.
_OTHER, _SURFACE, _CAR, _WHEEL = 0, 1, 2, 3
_KEY_WEIGHTS = np.array([4, 1])
_KEEP = np.zeros(16, dtype=bool)
_OTHER_SECOND = np.zeros(16, dtype=bool)  # the car's geom is geom1, the other geom2
for _mine in (_CAR, _WHEEL):
    for _theirs in (_OTHER, _SURFACE):
        _keep = not (_mine == _WHEEL and _theirs == _SURFACE)
        _KEEP[4 * _mine + _theirs] = _KEEP[4 * _theirs + _mine] = _keep
        _OTHER_SECOND[4 * _mine + _theirs] = True
_NO_CONTACTS = np.zeros((0, 2), dtype=np.int64)
_NO_CONTACTS.flags.writeable = False

_GLASS_RGBA = (0.08, 0.1, 0.13, 1.0)
_TYRE_RGBA = (0.06, 0.06, 0.06, 1.0)


def yaw_quat(yaw: float) -> list[float]:
    """Quaternion (w, x, y, z) of a rotation by ``yaw`` [rad] about +z."""
    return [math.cos(0.5 * yaw), 0.0, 0.0, math.sin(0.5 * yaw)]


class Car:
    """MJCF model of a Lincoln MKZ-sized ego car (4.9 x 2.1 x 1.5 m, 1,680 kg).

    Attributes:
        name: model name; attached element names get the prefix ``"{name}/"``.
        mjcf_model: the car's ``mjcf.RootElement``.
        mount: the chassis body element, for sensors (``<camera>``, ``<site>``); its
            frame has its origin at the bounding-box centre projected to the ground,
            x forward, y left, z up.
    """

    def __init__(self, name: str = "ego", rgba=(0.15, 0.3, 0.8, 1.0)) -> None:
        self.name = name
        self.mjcf_model = mjcf.RootElement(model=name)
        self.mjcf_model.size.nuser_geom = 1
        self._build_defaults()
        self.mount = self._build_chassis(tuple(rgba))
        self._build_wheels()
        self._build_actuators()

    def _build_defaults(self) -> None:
        default = self.mjcf_model.default
        vis = default.add("default", dclass="visual")
        vis.geom.set_attributes(
            group=semantics.GROUP_VEHICLE_VISUAL,
            contype=0,
            conaffinity=0,
            user=[_VEHICLE],
            mass=0,
        )
        col = default.add("default", dclass="collision")
        col.geom.set_attributes(
            group=semantics.GROUP_STATIC_COLLISION,
            contype=_CHASSIS_BITS,
            conaffinity=_CHASSIS_BITS,
            user=[_VEHICLE],
            friction=[0.5, 0.005, 0.0001],
        )
        wheel = default.add("default", dclass="wheel")
        wheel.geom.set_attributes(
            group=semantics.GROUP_WHEEL_COLLISION,
            contype=semantics.GROUND_BIT,
            conaffinity=semantics.GROUND_BIT,
            user=[_VEHICLE],
            condim=3,
            friction=[cc.WHEEL_FRICTION, 0.005, 0.0001],
        )

    def _build_chassis(self, rgba: tuple) -> mjcf.Element:
        body = self.mjcf_model.worldbody.add("body", name=cc.CHASSIS)
        body.add(
            "inertial",
            pos=cc.CHASSIS_COM,
            mass=cc.CHASSIS_MASS,
            diaginertia=cc.CHASSIS_INERTIA,
        )
        half_l, half_w = 0.5 * cc.LENGTH, 0.5 * cc.WIDTH
        lower_top = 0.95
        lower_h = 0.5 * (lower_top - cc.GROUND_CLEARANCE)
        body.add(
            "geom",
            name=cc.CHASSIS_GEOMS[0],
            dclass="collision",
            type="box",
            size=[half_l, half_w, lower_h],
            pos=[0, 0, cc.GROUND_CLEARANCE + lower_h],
        )
        cabin_h = 0.5 * (cc.HEIGHT - lower_top)
        body.add(
            "geom",
            name=cc.CHASSIS_GEOMS[1],
            dclass="collision",
            type="box",
            size=[1.25, 0.85, cabin_h],
            pos=[-0.25, 0, lower_top + cabin_h],
        )
        # Visual shell: body, glasshouse, roof (boxes).
        body.add(
            "geom",
            name="body_shell",
            dclass="visual",
            type="box",
            rgba=rgba,
            size=[half_l, half_w - 0.075, 0.325],
            pos=[0, 0, 0.625],
        )
        body.add(
            "geom",
            name="glass_shell",
            dclass="visual",
            type="box",
            rgba=_GLASS_RGBA,
            size=[1.2, 0.86, 0.23],
            pos=[-0.25, 0, 1.18],
        )
        body.add(
            "geom",
            name="roof_shell",
            dclass="visual",
            type="box",
            rgba=rgba,
            size=[1.0, 0.87, 0.045],
            pos=[-0.3, 0, cc.HEIGHT - 0.045],
        )
        return body

    def _build_wheels(self) -> None:
        half_t, r = 0.5 * cc.TRACK, cc.WHEEL_RADIUS
        xs = (cc.FRONT_AXLE_X, cc.FRONT_AXLE_X, cc.REAR_AXLE_X, cc.REAR_AXLE_X)
        ys = (half_t, -half_t, half_t, -half_t)
        half_w = 0.5 * cc.WHEEL_WIDTH
        for i, (x, y) in enumerate(zip(xs, ys, strict=True)):
            wheel = self.mount.add("body", name=cc.WHEEL_BODIES[i], pos=[x, y, r])
            wheel.add(
                "inertial",
                pos=[0, 0, 0],
                mass=cc.WHEEL_MASS,
                diaginertia=cc.WHEEL_INERTIA,
            )
            if i < 2:  # steering hinge first, so the spin axis turns with it
                wheel.add(
                    "joint",
                    name=cc.STEER_JOINTS[i],
                    type="hinge",
                    axis=[0, 0, 1],
                    armature=cc.STEER_ARMATURE,
                )
            wheel.add(
                "joint",
                name=cc.SPIN_JOINTS[i],
                type="hinge",
                axis=[0, 1, 0],
                damping=cc.ROLLING_DAMPING if i < 2 else 0.0,
            )
            wheel.add(
                "geom", name=cc.WHEEL_GEOMS[i], dclass="wheel", type="sphere", size=[r]
            )
            wheel.add(
                "geom",
                name=f"{cc.WHEEL_BODIES[i]}_shell",
                dclass="visual",
                type="cylinder",
                size=[r],
                rgba=_TYRE_RGBA,
                fromto=[0, -half_w, 0, 0, half_w, 0],
            )
            self.mjcf_model.contact.add("exclude", body1=self.mount, body2=wheel)

    def _build_actuators(self) -> None:
        act = self.mjcf_model.actuator
        for name in cc.STEER_ACTUATORS:
            act.add(
                "position",
                name=name,
                joint=name,
                kp=cc.STEER_KP,
                kv=cc.STEER_KV,
                ctrlrange=[-cc.MAX_WHEEL_ANGLE, cc.MAX_WHEEL_ANGLE],
            )
        # torque = T0 * ctrl - (T0 / w_max) * w: full throttle falls to zero at w_max;
        # at ctrl = 0 the bias is a gentle engine-braking damping.
        t0 = cc.MAX_WHEEL_TORQUE
        w_max = cc.DRIVE_SPEED_LIMIT / cc.WHEEL_RADIUS
        for name, joint in zip(cc.DRIVE_ACTUATORS, cc.SPIN_JOINTS[2:], strict=True):
            act.add(
                "general",
                name=name,
                joint=joint,
                ctrlrange=[-1, 1],
                forcerange=[-t0, t0],
                gaintype="fixed",
                gainprm=[t0],
                biastype="affine",
                biasprm=[0, 0, -t0 / w_max],
            )
        # ctrl scales the damping: kv = ctrl * BRAKE_HOLD_DAMPING (see CarHandle.apply).
        for name, joint in zip(cc.BRAKE_ACTUATORS, cc.SPIN_JOINTS, strict=True):
            act.add(
                "damper",
                name=name,
                joint=joint,
                kv=cc.BRAKE_HOLD_DAMPING,
                ctrlrange=[0, 1],
            )

    def attach(self, root: mjcf.RootElement, pose: Pose2D) -> mjcf.Element:
        """Attach the car into ``root`` with a free joint, wheels on the ground.

        Args:
            root: the world model.
            pose: where the car origin goes; ``pose.z`` is the road height [m].

        Returns:
            The attachment frame (the free-jointed body named ``"{name}/"``).
        """
        frame = root.attach(self.mjcf_model)
        frame.add("freejoint")
        frame.pos = [pose.x, pose.y, pose.z]
        frame.quat = yaw_quat(pose.yaw)
        return frame


def _steer_scale(speed: float) -> float:
    """Max-steer multiplier at forward ``speed`` [m/s] (CARLA's steering curve)."""
    v = abs(speed)
    xs, ys = cc.STEER_CURVE_SPEEDS, cc.STEER_CURVE_SCALES
    if v >= xs[-1]:
        return ys[-1]
    for i in range(1, len(xs)):
        if v < xs[i]:
            f = (v - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + f * (ys[i] - ys[i - 1])
    return ys[-1]


def _rate_limit(current: float, target: float, dt: float) -> float:
    """Move ``current`` towards ``target`` as UE4's FVehicleInputRate (rise, fall)."""
    delta = target - current
    rising = current == 0.0 or (delta > 0.0) == (current > 0.0)
    max_delta = (cc.STEER_RISE_RATE if rising else cc.STEER_FALL_RATE) * dt
    return current + min(max(delta, -max_delta), max_delta)


class CarHandle:
    """Runtime access to an attached ``Car``: control, state, contacts, teleport.

    All ids are resolved by name once. The handle keeps one piece of Python state, the
    rate-limited steer input; ``set_pose`` resets it.

    Attributes:
        name: the car's model name (element names are ``"{name}/..."``).
        root_body_id: the free-jointed attachment-frame body ``"{name}/"``.
        chassis_body_id: the chassis (mount) body ``"{name}/chassis"``; same pose.
        body_ids: ``(B,)`` int, every body of the car.
        geom_ids: ``(G,)`` int, every geom of the car.
        wheel_geom_ids: ``(4,)`` int, the wheel collision spheres (fl, fr, rl, rr).
        actuator_ids: ``(8,)`` int: steer fl, fr; drive rl, rr; brake fl, fr, rl, rr.
    """

    def __init__(
        self, model: mujoco.MjModel, data: mujoco.MjData, name: str = "ego"
    ) -> None:
        self.model, self.data, self.name = model, data, name

        def find(objtype: mujoco.mjtObj, local: str) -> int:
            full = f"{name}/{local}"
            idx = mujoco.mj_name2id(model, objtype, full)
            if idx < 0:
                raise KeyError(
                    f"expected a {objtype.name} named {full!r} in the model: got none; "
                    f"to fix, attach Car(name={name!r}) before compiling"
                )
            return idx

        body, joint = mujoco.mjtObj.mjOBJ_BODY, mujoco.mjtObj.mjOBJ_JOINT
        self.root_body_id = find(body, "")
        self.chassis_body_id = find(body, cc.CHASSIS)
        if model.body_jntnum[self.root_body_id] != 1:
            raise KeyError(
                f"expected body {name + '/'!r} to carry one free joint: got "
                f"{model.body_jntnum[self.root_body_id]} joints; to fix, use Car.attach"
            )
        free = model.body_jntadr[self.root_body_id]
        self._qadr = int(model.jnt_qposadr[free])
        self._vadr = int(model.jnt_dofadr[free])
        self.body_ids = np.flatnonzero(model.body_rootid == self.root_body_id)
        self.geom_ids = np.flatnonzero(np.isin(model.geom_bodyid, self.body_ids))
        geom = mujoco.mjtObj.mjOBJ_GEOM
        self.wheel_geom_ids = np.array([find(geom, g) for g in cc.WHEEL_GEOMS])
        steer = [find(joint, j) for j in cc.STEER_JOINTS]
        spin = [find(joint, j) for j in cc.SPIN_JOINTS]
        self._steer_qadr = [int(model.jnt_qposadr[j]) for j in steer]
        self._steer_vadr = [int(model.jnt_dofadr[j]) for j in steer]
        self._spin_qadr = [int(model.jnt_qposadr[j]) for j in spin]
        self._spin_vadr = [int(model.jnt_dofadr[j]) for j in spin]
        act = mujoco.mjtObj.mjOBJ_ACTUATOR
        names = cc.STEER_ACTUATORS + cc.DRIVE_ACTUATORS + cc.BRAKE_ACTUATORS
        self.actuator_ids = np.array([find(act, a) for a in names])
        a0 = int(self.actuator_ids[0])
        contiguous = np.array_equal(self.actuator_ids, np.arange(a0, a0 + len(names)))
        self._ctrl_index = (
            slice(a0, a0 + len(names)) if contiguous else self.actuator_ids
        )

        # Contact lookup tables over all model geoms.
        if model.nuser_geom < 1:
            raise ValueError(
                "expected geoms to carry their semantic class in user[0]: got "
                'nuser_geom=0; to fix, set <size nuser_geom="1"/> on the world'
            )
        self._geom_class = model.geom_user[:, 0].astype(np.int64)
        label = np.isin(self._geom_class, sorted(SURFACE_CLASSES)).astype(np.int64)
        label[self.geom_ids] = _CAR
        label[self.wheel_geom_ids] = _WHEEL
        self._label = label

        self._half_track = 0.5 * cc.TRACK
        hold = cc.BRAKE_HOLD_DAMPING
        self._brake_front = cc.BRAKE_DAMPING_FRONT / hold
        self._brake_rear = cc.BRAKE_DAMPING_REAR / hold
        self._hand_brake = cc.HAND_BRAKE_DAMPING / hold
        self._steer = 0.0  # rate-limited steer input, CARLA units
        self._steer_time: float | None = None

    # ------------------------------------------------------------------ control
    def apply(self, control: Control) -> None:
        """Write ``control`` into ``data.ctrl`` (a few microseconds; no MuJoCo call).

        Steer is rate-limited against ``data.time`` since the previous call (UE4 rise
        and fall rates), scaled by the speed-dependent steering curve, and split over
        the two front wheels with Ackermann geometry. The first call after
        ``set_pose`` (or after ``data.time`` went back) sets the steer input without a
        rate limit. Brake damping rises to a hold damping below 1 m/s. Out-of-range
        values are clipped; NaN counts as 0.

        Args:
            control: CARLA-style control; ``steer > 0`` turns right.
        """
        data = self.data
        steer = control.steer if control.steer == control.steer else 0.0
        steer = -1.0 if steer < -1.0 else (1.0 if steer > 1.0 else steer)
        throttle = control.throttle if control.throttle == control.throttle else 0.0
        throttle = 0.0 if throttle < 0.0 else (1.0 if throttle > 1.0 else throttle)
        brake = control.brake if control.brake == control.brake else 0.0
        brake = 0.0 if brake < 0.0 else (1.0 if brake > 1.0 else brake)

        now = data.time
        last = self._steer_time
        if last is None or now < last:
            self._steer = steer
        else:
            self._steer = _rate_limit(self._steer, steer, now - last)
        self._steer_time = now

        qw, qx, qy, qz = data.qpos[self._qadr + 3 : self._qadr + 7].tolist()
        vx, vy, vz = data.qvel[self._vadr : self._vadr + 3].tolist()
        speed = (
            vx * (1.0 - 2.0 * (qy * qy + qz * qz))
            + vy * 2.0 * (qx * qy + qw * qz)
            + vz * 2.0 * (qx * qz - qw * qy)
        )
        delta = -self._steer * cc.MAX_STEER_ANGLE * _steer_scale(speed)
        tan_d = math.tan(delta)
        lt = cc.WHEELBASE * tan_d
        left = math.atan(lt / (cc.WHEELBASE - self._half_track * tan_d))
        right = math.atan(lt / (cc.WHEELBASE + self._half_track * tan_d))

        drive = -cc.REVERSE_THROTTLE_SCALE * throttle if control.reverse else throttle
        # Brake damping, raised to the hold damping as the car comes to rest.
        hold = 1.0 - abs(speed) / cc.BRAKE_HOLD_SPEED
        hold = 0.0 if hold < 0.0 else hold
        front = brake * (self._brake_front + hold * (1.0 - self._brake_front))
        rear = brake * (self._brake_rear + hold * (1.0 - self._brake_rear))
        if control.hand_brake:
            hand = self._hand_brake + hold * (1.0 - self._hand_brake)
            rear = hand if hand > rear else rear
        ctrl = (left, right, drive, drive, front, front, rear, rear)
        data.ctrl[self._ctrl_index] = ctrl

    # -------------------------------------------------------------------- state
    def state(self) -> VehicleState:
        """Read the car's kinematic state from ``data`` (see ``VehicleState``)."""
        data, a, d = self.data, self._qadr, self._vadr
        x, y, z, qw, qx, qy, qz = data.qpos[a : a + 7].tolist()
        vx, vy, vz, wx, wy, wz = data.qvel[d : d + 6].tolist()
        ax, ay, az = data.qacc[d : d + 3].tolist()
        # Rotation matrix (body to world) from the unit quaternion.
        r00 = 1.0 - 2.0 * (qy * qy + qz * qz)
        r01 = 2.0 * (qx * qy - qw * qz)
        r02 = 2.0 * (qx * qz + qw * qy)
        r10 = 2.0 * (qx * qy + qw * qz)
        r11 = 1.0 - 2.0 * (qx * qx + qz * qz)
        r12 = 2.0 * (qy * qz - qw * qx)
        r20 = 2.0 * (qx * qz - qw * qy)
        r21 = 2.0 * (qy * qz + qw * qx)
        r22 = 1.0 - 2.0 * (qx * qx + qy * qy)
        sl, sr = self._steer_qadr
        return VehicleState(
            position=np.array((x, y, z)),
            yaw=math.atan2(r10, r00),
            pitch=math.asin(-r20 if -1.0 < -r20 < 1.0 else math.copysign(1.0, -r20)),
            roll=math.atan2(r21, r22),
            velocity=np.array((vx, vy, vz)),
            angular_velocity=np.array((wx, wy, wz)),
            acceleration=np.array(
                (
                    r00 * ax + r10 * ay + r20 * az,
                    r01 * ax + r11 * ay + r21 * az,
                    r02 * ax + r12 * ay + r22 * az,
                )
            ),
            speed=r00 * vx + r10 * vy + r20 * vz,
            steer_angle=0.5 * float(data.qpos[sl] + data.qpos[sr]),
        )

    def set_pose(self, pose: Pose2D, speed: float = 0.0) -> None:
        """Teleport the car: origin at ``pose``, upright, moving forward at ``speed``.

        Sets the free joint's qpos/qvel, straightens the steering, spins the wheels to
        roll at ``speed``, zeroes the car's controls and resets the steer rate limiter.
        The caller runs ``mujoco.mj_forward`` afterwards.

        Args:
            pose: car origin on the road; ``pose.z`` is the road height [m].
            speed: forward speed [m/s] (negative backwards).
        """
        data = self.data
        data.qpos[self._qadr : self._qadr + 3] = (pose.x, pose.y, pose.z)
        data.qpos[self._qadr + 3 : self._qadr + 7] = yaw_quat(pose.yaw)
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        data.qvel[self._vadr : self._vadr + 6] = (speed * c, speed * s, 0, 0, 0, 0)
        data.qpos[self._steer_qadr] = 0.0
        data.qvel[self._steer_vadr] = 0.0
        data.qvel[self._spin_vadr] = speed / cc.WHEEL_RADIUS
        data.ctrl[self._ctrl_index] = 0.0
        self._steer = 0.0
        self._steer_time = None

    # ----------------------------------------------------------------- contacts
    def contacts(self) -> np.ndarray:
        """Contacts of this car with other geoms, except wheels on drivable surfaces.

        Returns:
            ``(K, 2)`` int64: for each contact, the other geom's id and its semantic
            class (``geom_user[:, 0]``). Wheel contacts with geoms of a class in
            ``SURFACE_CLASSES`` (ground, bridge, road, ...) are left out; chassis
            contacts with the ground (a rolled or grounded car) are kept.
        """
        geom = self.data.contact.geom
        key = self._label[geom] @ _KEY_WEIGHTS
        keep = _KEEP[key]
        if not keep.any():
            return _NO_CONTACTS
        rows = geom[keep]
        other = np.where(_OTHER_SECOND[key[keep]], rows[:, 1], rows[:, 0])
        other = other.astype(np.int64)
        return np.stack([other, self._geom_class[other]], axis=1)
