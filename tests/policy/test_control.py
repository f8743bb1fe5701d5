"""PID, waypoint controller and control-policy numbers (x13, TransFuser 2021 gains)."""

import math

import pytest

from policy.control import (
    PIDController,
    WaypointController,
    controller_for,
    controller_weights,
    fuse,
    tf21_control,
)

# ---------------------------------------------------------------------- PID


def test_pid_constant_error_step_response():
    pid = PIDController(1.25, 0.75, 0.3, 40)
    got = [pid.step(1.0) for _ in range(50)]
    # u_k = kp + ki * min(k, n) / n + kd * [k == 1]
    want = [
        1.25 + 0.75 * min(k, 40) / 40 + (0.3 if k == 1 else 0.0) for k in range(1, 51)
    ]
    assert got == pytest.approx(want, abs=1e-12)
    assert got[0] == pytest.approx(1.56875, abs=1e-12)
    assert got[4] == pytest.approx(1.34375, abs=1e-12)
    assert got[39] == pytest.approx(2.0, abs=1e-12)
    assert got[49] == pytest.approx(2.0, abs=1e-12)


def test_pid_error_drop_and_window_forgetting():
    pid = PIDController(5.0, 0.5, 1.0, 4)
    for _ in range(3):
        pid.step(1.0)
    # window [1, 1, 1, 0]: 0 + 0.5 * 3/4 + 1.0 * (0 - 1)
    assert pid.step(0.0) == pytest.approx(0.375 - 1.0, abs=1e-12)
    # window [1, 1, 0, 0] then [1, 0, 0, 0] then [0, 0, 0, 0]
    assert pid.step(0.0) == pytest.approx(0.25, abs=1e-12)
    assert pid.step(0.0) == pytest.approx(0.125, abs=1e-12)
    assert pid.step(0.0) == pytest.approx(0.0, abs=1e-12)
    pid.step(2.0)
    pid.reset()
    assert pid.window == (0.0,) * 4


# --------------------------------------------------------- waypoint controller


def test_x13_waypoint_controller_numbers():
    ctl = WaypointController()
    steer, thr, brake, meta = ctl.pid_control([[1.0, 1.0], [1.0, 3.0], [9, 9]], 3.9)
    angle = (90.0 - math.degrees(math.atan2(2.0, 1.0))) / 90.0
    assert meta["aim_x"] == 1.0 and meta["aim_y"] == 2.0
    assert meta["angle"] == pytest.approx(angle, abs=1e-12)
    assert angle == pytest.approx(0.2951672, abs=1e-6)  # right of straight: steer right
    assert steer == pytest.approx(angle * (1.25 + 0.75 / 40 + 0.3), abs=1e-12)
    assert steer == pytest.approx(0.4630436, abs=1e-6)
    assert meta["desired_speed"] == pytest.approx(4.0, abs=1e-12)  # 2 * ||wp1 - wp2||
    assert meta["delta"] == pytest.approx(0.1, abs=1e-12)
    assert thr == pytest.approx(0.1 * (5.0 + 0.5 / 40 + 1.0), abs=1e-12)  # 0.60125
    assert brake is False


def test_x13_waypoint_controller_left_straight_and_clips():
    ctl = WaypointController()
    steer, thr, _, meta = ctl.pid_control([[-1.0, 1.0], [-1.0, 3.0]], 0.0)
    assert meta["angle"] == pytest.approx(-0.2951672, abs=1e-6)
    assert steer == pytest.approx(-0.4630436, abs=1e-6)
    # delta clipped at 0.25 -> 0.25 * 6.0125 = 1.503 -> throttle clipped at 0.75
    assert meta["delta"] == 0.25 and thr == 0.75
    ctl.reset()
    steer, thr, brake, meta = ctl.pid_control([[0.0, 2.0], [0.0, 4.0]], 5.0)
    assert steer == pytest.approx(0.0, abs=1e-12) and meta["angle"] == pytest.approx(
        0.0
    )
    assert meta["delta"] == 0.0 and thr == 0.0 and brake is False  # x13 never brakes
    # far right (aim behind-right) saturates the steer at +1
    ctl.reset()
    steer, *_ = ctl.pid_control([[3.0, 0.0], [3.0, 0.0]], 1.0)
    assert steer == 1.0


def test_x13_no_angle_zeroing_at_standstill_but_tf21_does():
    wps = [[1.0, 1.0], [1.0, 3.0]]
    x13, _, _, _ = WaypointController().pid_control(wps, 0.0)
    tf, _, _, meta = controller_for("tf").pid_control(wps, 0.0)
    assert x13 == pytest.approx(0.4630436, abs=1e-6)
    assert tf == 0.0 and meta["angle"] == 0.0


def test_tf21_brake_rules():
    slow = [[0.0, 0.1], [0.0, 0.25]]  # desired 0.3 m/s
    s, t, b, m = controller_for("tf").pid_control(slow, 0.2)  # brake_speed 0.1
    assert m["desired_speed"] == pytest.approx(0.3) and b is False
    assert t == pytest.approx(0.1 * 6.0125, abs=1e-9)
    s, t, b, _ = controller_for("aim").pid_control(slow, 0.2)  # brake_speed 0.4
    assert b is True and t == 0.0
    fast = [[0.0, 2.0], [0.0, 4.0]]  # desired 4.0
    _, t, b, _ = controller_for("lf").pid_control(fast, 4.5)  # 4.5 / 4 = 1.125 > 1.1
    assert b is True and t == 0.0
    _, t, b, _ = controller_for("gf").pid_control(fast, 4.3)  # 1.075: no brake
    assert b is False and t == 0.0  # delta clipped to 0
    _, t, b, _ = controller_for("tf").pid_control([[0, 0], [0, 0]], 0.0)  # desired 0
    assert b is True and t == 0.0
    _, _, br, _ = controller_for("aim").control(slow, 0.2)
    assert br == 1.0
    assert (
        tf21_control("tf").brake_speed == 0.1 and tf21_control("gf").brake_speed == 0.4
    )
    with pytest.raises(ValueError, match="expected a waypoint baseline"):
        tf21_control("x13")


def test_waypoint_shape_error():
    with pytest.raises(ValueError, match=r"expected waypoints of shape \(P>=2, 2\)"):
        WaypointController().pid_control([[0.0, 1.0]], 0.0)


# ----------------------------------------------------------------- policies

CP, CM = (0.6, 0.7, 0.8), (0.4, 0.3, 0.2)
PID_ON, PID_OFF = (0.5, 0.6, 0.0), (0.5, 0.1, 0.0)
MLP_ON, MLP_OFF = (-0.3, 0.4, 0.9), (-0.3, 0.15, 0.9)
BLEND_S = 0.6 * 0.5 + 0.4 * -0.3  # 0.18
BLEND_T = 0.7 * 0.6 + 0.3 * 0.4  # 0.54
STOP_B = 0.8 * 1.0 + 0.2 * 0.9  # 0.98


def _f(policy, pid, mlp, **kw):
    return fuse(policy, pid, mlp, CP, CM, **kw)


def test_one_of_every_branch():
    assert _f("one_of", PID_ON, MLP_ON) == pytest.approx((BLEND_S, BLEND_T, 0.0))
    assert _f("one_of", PID_ON, MLP_OFF) == pytest.approx((0.5, 0.6, 0.0))
    assert _f("one_of", PID_OFF, MLP_ON) == pytest.approx((-0.3, 0.4, 0.0))
    assert _f("one_of", PID_OFF, MLP_OFF) == pytest.approx((BLEND_S, 0.0, STOP_B))
    assert BLEND_S == pytest.approx(0.18) and BLEND_T == pytest.approx(0.54)
    assert STOP_B == pytest.approx(0.98)
    # the threshold is inclusive: throttle 0.2 is active
    assert _f("one_of", (0.5, 0.2, 0.0), MLP_OFF) == pytest.approx((0.5, 0.2, 0.0))
    # Algorithm 2's text: steer 0 on a stop
    got = _f("one_of", PID_OFF, MLP_OFF, zero_steer_on_stop=True)
    assert got == pytest.approx((0.0, 0.0, STOP_B))
    # default weights 0.5: neither active -> brake 0.5 + 0.5 * mlp brake
    assert fuse("one_of", PID_OFF, (0.0, 0.0, 0.0)) == pytest.approx((0.25, 0.0, 0.5))
    assert fuse("one_of", PID_OFF, (0.0, 0.0, 1.0)) == pytest.approx((0.25, 0.0, 1.0))


def test_both_must_every_branch():
    assert _f("both_must", PID_ON, MLP_ON) == pytest.approx((BLEND_S, BLEND_T, 0.0))
    assert _f("both_must", PID_OFF, MLP_ON) == pytest.approx((BLEND_S, 0.0, STOP_B))
    assert _f("both_must", PID_ON, MLP_OFF) == pytest.approx((BLEND_S, 0.0, STOP_B))
    assert _f("both_must", PID_OFF, MLP_OFF) == pytest.approx((BLEND_S, 0.0, STOP_B))


def test_pid_only_and_mlp_only_every_branch():
    assert _f("pid_only", PID_ON, MLP_OFF) == pytest.approx((0.5, 0.6, 0.0))
    assert _f("pid_only", PID_OFF, MLP_ON) == pytest.approx((0.5, 0.0, 1.0))
    assert _f("mlp_only", PID_OFF, MLP_ON) == pytest.approx((-0.3, 0.4, 0.0))
    assert _f("mlp_only", PID_ON, MLP_OFF) == pytest.approx((-0.3, 0.0, 0.9))


def test_blends_are_clipped():
    ones = (1.0, 1.0, 1.0)
    got = fuse("one_of", (1.0, 0.7, 0.0), (1.0, 0.7, 0.9), ones, ones)
    assert got == pytest.approx((1.0, 0.75, 0.0))  # steer 2 -> 1, throttle 1.4 -> 0.75
    got = fuse("one_of", (-1.0, 0.0, 0.0), (-1.0, 0.0, 0.9), ones, ones)
    assert got == pytest.approx((-1.0, 0.0, 1.0))  # brake 1.9 -> 1
    with pytest.raises(ValueError, match="expected a control policy"):
        fuse("both", PID_ON, MLP_ON)


def test_controller_weights():
    pid, mlp = controller_weights([1, 1, 1, 1])
    assert pid == pytest.approx((0.5, 0.5, 0.5)) and mlp == pytest.approx(
        (0.5, 0.5, 0.5)
    )
    pid, mlp = controller_weights([2.0, 1.0, 3.0, 1.0])  # wp, str, thr, brk
    assert pid == pytest.approx((2 / 3, 2 / 5, 2 / 3))
    assert mlp == pytest.approx((1 / 3, 3 / 5, 1 / 3))
    assert controller_weights([9, 2.0, 1.0, 3.0, 1.0, 9, 9]) == (pid, mlp)
    assert controller_weights({"wp": 2.0, "str": 1.0, "thr": 3.0, "brk": 1.0}) == (
        pid,
        mlp,
    )
    # the paper code's converged weights give ~0.5
    pid, _ = controller_weights([0.999884, 1.000058, 0.999974, 1.000024])
    assert pid == pytest.approx((0.49996, 0.49998, 0.49997), abs=1e-5)
    with pytest.raises(ValueError, match="expected 4 weights"):
        controller_weights([1.0, 1.0])
