"""Ego-car dynamics and contacts, in plain numbers (sim/car.py)."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from sim import car_constants as cc
from sim.car import Car, CarHandle
from sim.types import Control, Pose2D
from tests._support.flat_world import flat_world
from worlds import semantics

SUBSTEPS_PER_CONTROL_S = 0.05  # 20 Hz control
DTS = (0.01, 0.005)


ORIGIN = Pose2D(0.0, 0.0, 0.0)


def make(walls=(), dt=0.01, pose=ORIGIN):
    root = flat_world(walls=walls, timestep=dt)
    Car().attach(root, pose)
    model = mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data, CarHandle(model, data)


def drive(model, data, car, control, seconds, record=None):
    """Apply ``control`` at 20 Hz for ``seconds``; optionally record states."""
    substeps = round(SUBSTEPS_PER_CONTROL_S / model.opt.timestep)
    for _ in range(round(seconds / SUBSTEPS_PER_CONTROL_S)):
        car.apply(control(data.time) if callable(control) else control)
        for _ in range(substeps):
            mujoco.mj_step(model, data)
        if record is not None:
            record.append(car.state())


def warnings(data):
    return [data.warning[i].number for i in range(len(data.warning))]


def fit_circle(xy):
    """Least-squares circle (Kasa fit): returns centre (2,) and radius."""
    x, y = xy[:, 0], xy[:, 1]
    a = np.stack([x, y, np.ones_like(x)], axis=1)
    sol, *_ = np.linalg.lstsq(a, x * x + y * y, rcond=None)
    cx, cy = sol[0] / 2, sol[1] / 2
    return np.array([cx, cy]), math.sqrt(sol[2] + cx * cx + cy * cy)


def time_to_speed(dt, target=7.0):
    model, data, car = make(dt=dt)
    states = []
    drive(model, data, car, Control(throttle=1.0), 6.0, states)
    speeds = np.array([s.speed for s in states])
    i = int(np.argmax(speeds >= target))
    assert speeds[i] >= target
    return (i + 1) * SUBSTEPS_PER_CONTROL_S, warnings(data)


# ------------------------------------------------------------------ model layout
def test_model_layout_and_conventions():
    model, data, car = make()
    assert model.nu == 8 and model.nv == 6 + 4 + 2
    total = model.body_subtreemass[car.root_body_id]
    assert 1500.0 <= total <= 1800.0
    user = model.geom_user[car.geom_ids, 0]
    assert np.all(user == semantics.SemanticClass.VEHICLE)
    groups = model.geom_group[car.geom_ids]
    for gid, group in zip(car.geom_ids, groups, strict=True):
        ct, ca = model.geom_contype[gid], model.geom_conaffinity[gid]
        if group == semantics.GROUP_VEHICLE_VISUAL:
            assert ct == ca == 0
        elif group == semantics.GROUP_STATIC_COLLISION:
            assert ct == ca == semantics.GROUND_BIT | semantics.OBSTACLE_BIT
        else:
            assert group == semantics.GROUP_WHEEL_COLLISION
            assert ct == ca == semantics.GROUND_BIT
    assert np.sum(groups == semantics.GROUP_WHEEL_COLLISION) == 4
    # Collision boxes span the MKZ bounding box (4.9 x 2.1 x 1.5 m) about the origin.
    mujoco.mj_forward(model, data)
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for gid in car.geom_ids[groups == semantics.GROUP_STATIC_COLLISION]:
        c, h = data.geom_xpos[gid], model.geom_size[gid]
        lo, hi = np.minimum(lo, c - h), np.maximum(hi, c + h)
    np.testing.assert_allclose(hi[:2], [2.45, 1.05], atol=1e-6)
    np.testing.assert_allclose(lo[:2], [-2.45, -1.05], atol=1e-6)
    assert hi[2] == pytest.approx(1.5, abs=1e-6)


def test_wheels_rest_on_ground_at_pose():
    model, data, car = make(pose=Pose2D(3.0, -4.0, yaw=2.0, z=0.7))
    for gid in car.wheel_geom_ids:  # spawn geometry: wheel bottoms at pose.z
        assert data.geom_xpos[gid][2] - cc.WHEEL_RADIUS == pytest.approx(0.7, abs=1e-9)
    model, data, car = make(pose=Pose2D(3.0, -4.0, yaw=2.0))
    drive(model, data, car, Control(brake=1.0), 2.0)
    s = car.state()
    np.testing.assert_allclose(s.position, [3.0, -4.0, 0.0], atol=2e-3)
    assert s.yaw == pytest.approx(2.0, abs=1e-4)
    assert abs(s.roll) < 1e-3 and abs(s.pitch) < 1e-3


# ---------------------------------------------------------------- longitudinal
@pytest.mark.parametrize("dt", DTS)
def test_zero_to_7_mps_in_about_3_s(dt):
    t7, warn = time_to_speed(dt)
    print(f"dt={dt}: 0 -> 7 m/s in {t7:.2f} s")
    assert 2.3 <= t7 <= 3.7
    assert warn == [0] * len(warn)


@pytest.mark.parametrize("dt", DTS)
def test_top_speed_about_25_mps(dt):
    model, data, car = make(dt=dt)
    drive(model, data, car, Control(throttle=1.0), 30.0)
    speed = car.state().speed
    print(f"dt={dt}: speed after 30 s full throttle {speed:.2f} m/s")
    assert 22.0 <= speed <= 28.0
    assert warnings(data) == [0] * len(data.warning)


@pytest.mark.parametrize("dt", DTS)
def test_full_brake_from_7_mps_stops_within_6_m(dt):
    model, data, car = make(dt=dt)
    car.set_pose(Pose2D(0.0, 0.0, 0.0), speed=7.0)
    mujoco.mj_forward(model, data)
    states, power = [], []
    for _ in range(160):  # 8 s
        drive(model, data, car, Control(brake=1.0), 0.05, states)
        brakes = car.actuator_ids[4:]
        mujoco.mj_forward(model, data)  # actuator forces at the current velocities
        power.append(data.actuator_force[brakes] * data.qvel[car._spin_vadr])
    assert np.max(power) <= 0.0  # brakes only ever oppose the wheel spin (damping)
    speeds = np.array([s.speed for s in states])
    stop = int(np.argmax(speeds < 0.1))
    dist = float(np.linalg.norm(states[-1].position[:2]))
    print(
        f"dt={dt}: full brake from 7 m/s: {dist:.2f} m, "
        f"< 0.1 m/s after {(stop + 1) * 0.05:.2f} s"
    )
    assert 2.0 < dist < 6.0
    assert speeds[stop] < 0.1 and abs(speeds[-1]) < 0.01
    assert warnings(data) == [0] * len(data.warning)


def test_reverse_drives_backwards():
    model, data, car = make()
    drive(model, data, car, Control(throttle=1.0, reverse=True), 4.0)
    s = car.state()
    print(f"reverse: speed after 4 s {s.speed:.2f} m/s, x {s.position[0]:.2f} m")
    assert s.speed < -2.0 and s.position[0] < -3.0
    drive(model, data, car, Control(throttle=1.0, reverse=True), 26.0)
    assert -cc.REVERSE_THROTTLE_SCALE * cc.DRIVE_SPEED_LIMIT <= car.state().speed


def test_hand_brake_locks_rear_wheels():
    model, data, car = make()
    car.set_pose(Pose2D(0.0, 0.0, 0.0), speed=10.0)
    mujoco.mj_forward(model, data)
    drive(model, data, car, Control(hand_brake=True), 0.5)
    rear = [abs(data.qvel[a]) * cc.WHEEL_RADIUS for a in car._spin_vadr[2:]]
    speed = car.state().speed
    print(
        f"hand brake at 10 m/s: after 0.5 s car {speed:.2f} m/s, rear wheel surface "
        f"{max(rear):.2f} m/s"
    )
    assert speed > 3.0
    assert max(rear) < 0.3 * speed  # the rear wheels slide
    drive(model, data, car, Control(hand_brake=True), 6.0)
    assert abs(car.state().speed) < 0.05


@pytest.mark.parametrize("control", [Control(brake=1.0), Control(hand_brake=True)])
def test_car_at_rest_stays_put(control):
    model, data, car = make()
    drive(model, data, car, control, 1.0)
    start = car.state().position.copy()
    drive(model, data, car, control, 10.0)
    drift = np.linalg.norm(car.state().position - start)
    print(f"at rest, {control}: drift over 10 s {drift * 1000:.3f} mm")
    assert drift < 0.01
    assert warnings(data) == [0] * len(data.warning)


@pytest.mark.parametrize(
    ("grade", "control", "limit"),
    [
        (0.05, Control(brake=1.0), 0.05),
        (0.10, Control(brake=1.0), 0.10),
        (0.05, Control(hand_brake=True), 0.10),
    ],
)
def test_braked_car_holds_on_a_slope(grade, control, limit):
    model, data, car = make()
    slope = math.atan(grade)  # tilt gravity: downhill is -x
    model.opt.gravity[:] = [-9.81 * math.sin(slope), 0.0, -9.81 * math.cos(slope)]
    drive(model, data, car, control, 1.0)
    start = car.state().position.copy()
    drive(model, data, car, control, 10.0)
    drift = float(np.linalg.norm(car.state().position - start))
    print(f"{grade:.0%} grade, {control}: drift over 10 s {drift:.3f} m")
    assert drift < limit
    assert warnings(data) == [0] * len(data.warning)


# ------------------------------------------------------------------ steering
@pytest.mark.parametrize("dt", DTS)
def test_min_turning_radius_about_5_5_m(dt):
    model, data, car = make(dt=dt)

    def control(t):
        # Hold about 3 m/s with a proportional throttle, full right steer.
        speed = car.state().speed
        return Control(steer=1.0, throttle=float(np.clip(0.5 * (3.0 - speed), 0, 1)))

    states = []
    drive(model, data, car, control, 16.0, states)
    xy = np.array([s.position[:2] for s in states[-200:]])  # last 10 s
    centre, radius = fit_circle(xy)
    residual = np.abs(np.linalg.norm(xy - centre, axis=1) - radius).max()
    speed = np.mean([s.speed for s in states[-200:]])
    print(
        f"dt={dt}: turning radius {radius:.2f} m at {speed:.2f} m/s "
        f"(fit residual {residual:.3f} m)"
    )
    assert 4.5 <= radius <= 6.5
    assert residual < 0.1
    assert centre[1] < 0  # a right turn from heading +x circles a centre at -y
    assert warnings(data) == [0] * len(data.warning)


def test_positive_steer_turns_right():
    model, data, car = make()
    car.set_pose(Pose2D(0.0, 0.0, 0.0), speed=5.0)
    mujoco.mj_forward(model, data)
    drive(model, data, car, Control(steer=0.5, throttle=0.3), 2.0)
    s = car.state()
    assert s.yaw < -0.3 and s.position[1] < -0.5 and s.steer_angle < -0.1
    car.set_pose(Pose2D(0.0, 0.0, 0.0), speed=5.0)
    mujoco.mj_forward(model, data)
    drive(model, data, car, Control(steer=-0.5, throttle=0.3), 2.0)
    s = car.state()
    assert s.yaw > 0.3 and s.position[1] > 0.5 and s.steer_angle > 0.1


def bicycle_angle(left):
    """Front-axle angle whose Ackermann left-wheel angle is ``left`` [rad]."""
    t = math.tan(left)
    return math.atan(cc.WHEELBASE * t / (cc.WHEELBASE + 0.5 * cc.TRACK * t))


def test_steering_is_rate_limited_and_ackermann():
    model, data, car = make()
    steer_fl, steer_fr = car.actuator_ids[:2]
    drive(model, data, car, Control(), 0.1)  # applies at t = 0, 0.05
    # Four applies 0.05 s apart rise at 2.5 /s: steer input -0.5, i.e. 0.25 rad left.
    drive(model, data, car, Control(steer=-1.0), 0.2)
    left, right = data.ctrl[steer_fl], data.ctrl[steer_fr]
    assert left == pytest.approx(0.2684, abs=1e-4)  # inner wheel
    assert right == pytest.approx(0.2339, abs=1e-4)  # outer wheel
    assert bicycle_angle(left) == pytest.approx(0.25, abs=1e-6)
    drive(model, data, car, Control(steer=-0.5), 0.3)  # hold: the servos settle
    assert car.state().steer_angle == pytest.approx(0.5 * (left + right), abs=2e-3)
    # Back towards the centre at the fall rate, 5 /s: -0.5 -> -0.25 in one apply.
    drive(model, data, car, Control(steer=0.0), 0.05)
    assert bicycle_angle(data.ctrl[steer_fl]) == pytest.approx(0.125, abs=1e-6)
    # At speed the steering curve scales the lock: 0.8 at 60 km/h.
    car.set_pose(ORIGIN, speed=60 / 3.6)
    mujoco.mj_forward(model, data)
    car.apply(Control(steer=1.0))  # first apply after set_pose: no rate limit
    expected = -cc.MAX_STEER_ANGLE * 0.8
    assert bicycle_angle(data.ctrl[steer_fl]) == pytest.approx(expected, abs=1e-9)


# ------------------------------------------------------------------ contacts
@pytest.mark.parametrize(
    "cls", [semantics.SemanticClass.BUILDING, semantics.SemanticClass.VEHICLE]
)
def test_collision_reported_with_class(cls):
    wall = (10.0, 0.0, 1.0, 0.5, 3.0, 1.0, int(cls))
    model, data, car = make(walls=[wall])
    assert car.contacts().shape == (0, 2)  # wheels on the ground are not contacts
    car.set_pose(Pose2D(0.0, 0.0, 0.0), speed=5.0)
    mujoco.mj_forward(model, data)
    seen = []
    for _ in range(60):
        drive(model, data, car, Control(throttle=0.5), 0.05)
        seen.append(car.contacts())
    hits = np.concatenate(seen)
    wall_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "wall_0")
    assert hits.shape[1] == 2 and len(hits) > 0
    assert set(hits[:, 0].tolist()) == {wall_id}
    assert set(hits[:, 1].tolist()) == {int(cls)}
    assert car.state().position[0] < 10.0 - 0.5 - 2.45 + 0.05
    assert warnings(data) == [0] * len(data.warning)


def test_rolled_car_rests_on_its_roof_and_reports_ground():
    model, data, car = make()
    q = car._qadr
    data.qpos[q + 2] = 2.0
    data.qpos[q + 3 : q + 7] = [0.0, 1.0, 0.0, 0.0]  # upside down
    mujoco.mj_forward(model, data)
    drive(model, data, car, Control(), 3.0)
    s = car.state()
    assert s.position[2] > 1.4  # resting on the cabin box, not through the plane
    hits = car.contacts()
    assert len(hits) > 0
    assert set(hits[:, 1].tolist()) == {int(semantics.SemanticClass.GROUND)}


@pytest.mark.parametrize("dt", DTS)
def test_no_tunnelling_at_top_speed(dt):
    wall_x = 30.0
    model, data, car = make(walls=[(wall_x, 0.0, 1.5, 0.15, 5.0, 1.5)], dt=dt)
    car.set_pose(Pose2D(0.0, 0.0, 0.0), speed=25.0)
    mujoco.mj_forward(model, data)
    states = []
    drive(model, data, car, Control(throttle=1.0), 3.0, states)
    xs = np.array([s.position[0] for s in states])
    front = xs.max() + 0.5 * cc.LENGTH
    print(
        f"dt={dt}: 25 m/s into a 0.3 m wall: bumper {front - wall_x + 0.15:.3f} "
        f"m into it, final x {xs[-1]:.2f}"
    )
    assert front < wall_x + 0.15  # never beyond the far face
    assert xs[-1] < wall_x - 0.15 - 0.5 * cc.LENGTH + 0.05
    assert warnings(data) == [0] * len(data.warning)


# ------------------------------------------------------------------ stability
@pytest.mark.parametrize("dt", DTS)
def test_no_flip_under_random_controls(dt):
    model, data, car = make(dt=dt)
    rng = np.random.default_rng(1234)
    controls = [
        Control(
            steer=float(rng.uniform(-1, 1)),
            throttle=float(rng.uniform(0, 1)),
            brake=float(rng.uniform(0, 1) * (rng.uniform() < 0.2)),
            hand_brake=bool(rng.uniform() < 0.05),
            reverse=bool(rng.uniform() < 0.1),
        )
        for _ in range(200)
    ]
    car.set_pose(Pose2D(0.0, 0.0, 0.0), speed=10.0)
    mujoco.mj_forward(model, data)
    states = []
    for c in controls:
        drive(model, data, car, c, 0.05, states)
    roll = np.degrees(np.abs([s.roll for s in states])).max()
    pitch = np.degrees(np.abs([s.pitch for s in states])).max()
    z = np.array([s.position[2] for s in states])
    print(
        f"dt={dt}: random controls: max |roll| {roll:.2f} deg, |pitch| {pitch:.2f} "
        f"deg, z in [{z.min():.4f}, {z.max():.4f}] m"
    )
    assert roll < 10.0 and pitch < 10.0
    assert np.all(np.abs(z) < 0.05)
    assert warnings(data) == [0] * len(data.warning)


def test_state_and_set_pose_round_trip():
    model, data, car = make()
    car.set_pose(Pose2D(5.0, 6.0, yaw=-1.0), speed=4.0)
    mujoco.mj_forward(model, data)
    s = car.state()
    np.testing.assert_allclose(s.position, [5.0, 6.0, 0.0], atol=1e-12)
    assert s.yaw == pytest.approx(-1.0) and s.speed == pytest.approx(4.0)
    np.testing.assert_allclose(s.velocity, [4 * math.cos(-1), 4 * math.sin(-1), 0])
    # Rolling wheels: after 1 s coasting the car keeps going near 4 m/s.
    drive(model, data, car, Control(), 1.0)
    s = car.state()
    assert 3.0 < s.speed < 4.0
    np.testing.assert_allclose(s.yaw, -1.0, atol=1e-3)
    # Accelerating forward: body-frame acceleration is positive in x.
    drive(model, data, car, Control(throttle=1.0), 0.5)
    assert car.state().acceleration[0] > 1.0


def test_apply_clips_and_ignores_nan():
    model, data, car = make()
    car.apply(Control(steer=float("nan"), throttle=5.0, brake=float("nan")))
    ctrl = data.ctrl[car.actuator_ids]
    np.testing.assert_allclose(ctrl, [0, 0, 1, 1, 0, 0, 0, 0], atol=1e-12)
    car.apply(Control(steer=-7.0, throttle=1.0, reverse=True, brake=-1.0))
    lo, hi = model.actuator_ctrlrange[car.actuator_ids].T
    ctrl = data.ctrl[car.actuator_ids]
    assert np.all((lo <= ctrl) & (ctrl <= hi))
    assert ctrl[2] == pytest.approx(-cc.REVERSE_THROTTLE_SCALE)


def test_flat_world_rejects_malformed_wall():
    with pytest.raises(ValueError, match="expected a wall"):
        flat_world(walls=[(1.0, 2.0, 3.0)])
