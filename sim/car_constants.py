"""Names and dimensions of the ego car (a Lincoln MKZ-sized sedan), in SI units.

Element names are local to the car's MJCF model; once attached into a world, PyMJCF
prefixes them with ``"{car name}/"`` (``"ego/chassis"``, ``"ego/steer_fl"``, ...).

The car frame (the ``chassis`` body, also the sensor mount) has its origin at the centre
of the car's bounding box projected to the ground, as CARLA's vehicle origin, with x
forward, y left and z up.
"""

from __future__ import annotations

# --- Element names (local; prefixed "{name}/" once attached). -----------------------
CHASSIS = "chassis"  # body holding the collision and visual shell; the sensor mount
WHEEL_BODIES = ("wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr")
STEER_JOINTS = ("steer_fl", "steer_fr")  # hinges about the body z axis
SPIN_JOINTS = ("spin_fl", "spin_fr", "spin_rl", "spin_rr")  # hinges about the y axis
STEER_ACTUATORS = ("steer_fl", "steer_fr")  # position servos, ctrl = wheel angle [rad]
DRIVE_ACTUATORS = ("drive_rl", "drive_rr")  # ctrl in [-1, 1], + is forward
BRAKE_ACTUATORS = ("brake_fl", "brake_fr", "brake_rl", "brake_rr")  # dampers, [0, 1]
CHASSIS_GEOMS = ("chassis_lower", "chassis_cabin")  # collision boxes (group 3)
WHEEL_GEOMS = ("wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr")  # collision (group 4)

# --- Bounding box (CARLA vehicle.lincoln.mkz_2017 extent 2.45 x 1.06 x 0.755). ----
LENGTH = 4.90
WIDTH = 2.10
HEIGHT = 1.50
HALF_LENGTH = LENGTH / 2  # 2.45 m, centre to either bumper (CARLA's extent.x)

# --- Running gear. -----------------------------------------------------------------
FRONT_AXLE_X = 1.50  # front axle, ahead of the origin [m]
REAR_AXLE_X = -1.35  # rear axle [m]
WHEELBASE = FRONT_AXLE_X - REAR_AXLE_X  # 2.85 m
TRACK = 1.60  # distance between left and right wheel centres [m]
WHEEL_RADIUS = 0.35
WHEEL_WIDTH = 0.24
GROUND_CLEARANCE = 0.20  # bottom of the chassis collision box [m]

# --- Mass properties. --------------------------------------------------------------
CHASSIS_MASS = 1600.0  # [kg]; with the wheels the car weighs 1,680 kg
CHASSIS_COM = (0.10, 0.0, 0.50)  # centre of mass in the car frame [m] (low CoM)
CHASSIS_INERTIA = (
    600.0,
    2800.0,
    3000.0,
)  # principal moments (roll, pitch, yaw) [kg m^2]
WHEEL_MASS = 20.0
WHEEL_INERTIA = (0.7, 1.2, 0.7)  # about x, spin axis y, z [kg m^2]
STEER_ARMATURE = 1.0  # reflected steering-rack inertia per front wheel [kg m^2]
WHEEL_FRICTION = 1.0  # tyre-road sliding friction coefficient
ROLLING_DAMPING = 0.5  # front wheel-bearing damping [N m s/rad]

# --- Steering (CARLA semantics: steer in [-1, 1], positive turns right). ------------
MAX_STEER_ANGLE = 0.50  # bicycle-model front angle at full steer [rad] (R ~ 5.4 m)
MAX_WHEEL_ANGLE = 0.60  # ctrlrange of each steering servo (inner wheel reaches 0.57)
# Steering servo. Measured under random controls at dt 0.01: kp 3000 with kv 120 (40 ms
# lag, underdamped) hops the car 4.6 cm; kv 240 keeps hops under 2 cm.
STEER_KP = 3000.0  # stiffness [N m/rad]
STEER_KV = 240.0  # damping [N m s/rad]; overdamped, ramp lag kv / kp = 80 ms
# Input rate limits in steer units per second, as UE4's vehicle SteeringInputRate:
# rising (moving away from centre) and falling (towards centre).
STEER_RISE_RATE = 2.5
STEER_FALL_RATE = 5.0
# Max steer multiplier against forward speed [m/s] (CARLA's default steering curve:
# 0, 20, 60, 120 km/h -> 1.0, 0.9, 0.8, 0.7).
STEER_CURVE_SPEEDS = (0.0, 20.0 / 3.6, 60.0 / 3.6, 120.0 / 3.6)
STEER_CURVE_SCALES = (1.0, 0.9, 0.8, 0.7)

# --- Drive (rear-wheel drive, torque falls linearly with wheel speed). ------------
MAX_WHEEL_TORQUE = 820.0  # per driven wheel at standstill [N m]
DRIVE_SPEED_LIMIT = 26.0  # road speed at which full-throttle torque reaches zero [m/s]
REVERSE_THROTTLE_SCALE = 0.4  # reverse torque and top speed as a fraction of forward

# --- Brakes, as damping on the wheel hinges (never a reverse torque). --------------
BRAKE_DAMPING_FRONT = 120.0  # per front wheel at brake = 1 [N m s/rad]
BRAKE_DAMPING_REAR = 80.0  # per rear wheel at brake = 1 [N m s/rad]
# Hand brake, per rear wheel [N m s/rad]: the rear wheels slide at speed (surface speed
# ~1.6 m/s at 10 m/s). Much stiffer damping (dt * kv >> wheel inertia) makes the contact
# solver launch the car: measured at dt 0.01 under random controls, kv 600 hops 5 cm,
# kv 2,000 lifts it 1.2 m and rolls it 37 deg, kv 20,000 flips it.
HAND_BRAKE_DAMPING = 300.0
# Below BRAKE_HOLD_SPEED the damping of every braked wheel rises linearly to
# BRAKE_HOLD_DAMPING at rest (x the brake input), so that a braked car holds on slopes:
# measured creep over 10 s at brake = 1 is 3 cm on a 5% grade and 6 cm on 10% (9 and
# 18 cm with 3,000; at high wheel speed such damping would launch the car, see above).
BRAKE_HOLD_DAMPING = 10000.0  # [N m s/rad]
BRAKE_HOLD_SPEED = 1.0  # [m/s]
